"""The site's JavaScript include resolver gives exactly the Python resolver's text and
line map for every shader file, in both dialects, and the same option #defines (which
pick a pass's program) for every pass."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from py_reference.glsl_include import build_source
from py_reference.manifest import load_manifest
from py_reference.paths import REPO_ROOT, SHADERS_DIR

NODE = shutil.which("node")


@pytest.mark.skipif(NODE is None, reason="node is needed for the site")
def test_js_and_python_resolvers_agree_on_every_file():
    result = subprocess.run([NODE, "site/tools/flatten_shaders.mjs"], cwd=REPO_ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    from_js = json.loads(result.stdout)["files"]
    files = sorted(
        str(p.relative_to(SHADERS_DIR)) for p in SHADERS_DIR.rglob("*") if p.suffix in {".glsl", ".vert", ".frag"}
    )
    assert sorted(from_js) == files
    defines = load_manifest(SHADERS_DIR / "manifest.json").glsl_defines()
    for file in files:
        for dialect in ("webgl2", "gl330"):
            python = build_source(SHADERS_DIR, file, dialect, defines)
            js = from_js[file][dialect]
            assert js["text"] == python.text, f"{file} ({dialect}) flattens differently"
            assert [tuple(x) for x in js["lineMap"]] == list(python.line_map), f"{file} ({dialect}) line map differs"


@pytest.mark.skipif(NODE is None, reason="node is needed for the site")
def test_js_and_python_agree_on_option_defines():
    result = subprocess.run([NODE, "site/tools/flatten_shaders.mjs"], cwd=REPO_ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    manifest = load_manifest(SHADERS_DIR / "manifest.json")
    cases = json.loads(result.stdout)["options"]
    assert sorted(cases) == sorted(manifest.passes)
    for pass_name, variants in cases.items():
        for variant in variants:
            python = manifest.passes[pass_name].option_defines(variant["values"])
            assert list(variant["defines"].items()) == list(python.items()), f"{pass_name} {variant['values']}"
