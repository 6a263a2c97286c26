"""The JS include resolver refuses what the Python one refuses, with the same words."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from py_reference.errors import HarnessError
from py_reference.glsl_include import flatten
from py_reference.paths import REPO_ROOT

NODE = shutil.which("node")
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
const cases = JSON.parse(process.argv[1]);
const out = {};
for (const [name, [files, entry]] of Object.entries(cases)) {
  try { flatten(files, entry); out[name] = null; } catch (e) { out[name] = e.message; }
}
console.log(JSON.stringify(out));
"""


@pytest.mark.skipif(NODE is None, reason="node is needed for the site")
def test_js_resolver_errors_match_python(tmp_path):
    result = subprocess.run(
        [NODE, "--input-type=module", "-e", SCRIPT, json.dumps(CASES)], cwd=REPO_ROOT, capture_output=True, text=True
    )
    assert result.returncode == 0, result.stderr
    js = json.loads(result.stdout)
    for name, (files, entry, phrase) in CASES.items():
        folder = tmp_path / name
        for file, text in files.items():
            (folder / file).parent.mkdir(parents=True, exist_ok=True)
            (folder / file).write_text(text)
        with pytest.raises(HarnessError) as python_error:
            flatten(folder, entry)
        assert phrase in str(python_error.value), (name, str(python_error.value))
        assert js[name] is not None and phrase in js[name], (name, js[name])
