"""The JS include resolver refuses what the Python one refuses, with the same words."""

from __future__ import annotations

import pytest
from support.node import run_node

from py_reference.errors import HarnessError
from py_reference.glsl_include import flatten

CASES = {
    "cycle": (
        {"a.glsl": '#include "b.glsl"\n', "b.glsl": '#include "a.glsl"\n'},
        "a.glsl",
        "cycle: a.glsl -> b.glsl -> a.glsl",
    ),
    "missing": ({"a.glsl": '#include "nope.glsl"\n'}, "a.glsl", "cannot read shader nope.glsl"),
    "outside": ({"a.glsl": '#include "../x.glsl"\n'}, "a.glsl", "a.glsl:1: include"),
    "angle": ({"a.glsl": "#include <x.glsl>\n"}, "a.glsl", 'a.glsl:1: only #include "relative/path"'),
    "version": ({"a.glsl": "\n#version 300 es\n"}, "a.glsl", "a.glsl:2: shared shader files carry no #version line"),
}
SCRIPT = """
import { flatten } from './site/src/core/glsl_include.js';
import { readFileSync } from 'node:fs';
const cases = JSON.parse(readFileSync(0, 'utf8'));
const out = {};
for (const [name, [files, entry]] of Object.entries(cases)) {
  try { flatten(files, entry); out[name] = null; } catch (e) { out[name] = e.message; }
}
console.log(JSON.stringify(out));
"""


def test_js_resolver_errors_match_python(tmp_path):
    js = run_node(SCRIPT, CASES, inline=True)
    for name, (files, entry, phrase) in CASES.items():
        folder = tmp_path / name
        for file, text in files.items():
            (folder / file).parent.mkdir(parents=True, exist_ok=True)
            (folder / file).write_text(text)
        with pytest.raises(HarnessError) as python_error:
            flatten(folder, entry)
        assert phrase in str(python_error.value), (name, str(python_error.value))
        assert js[name] is not None and phrase in js[name], (name, js[name])
