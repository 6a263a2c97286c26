"""The site's JavaScript include resolver gives exactly the Python resolver's text and
line map for every shader file, in both dialects, and the same option #defines (which
pick a pass's program) for every pass."""

from __future__ import annotations

from support.node import run_node

from py_reference.glsl_include import build_source
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR


def test_js_and_python_resolvers_agree_on_every_file():
    from_js = run_node("site/tools/flatten_shaders.mjs")["files"]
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


def test_js_and_python_agree_on_option_defines():
    manifest = load_manifest(SHADERS_DIR / "manifest.json")
    cases = run_node("site/tools/flatten_shaders.mjs")["options"]
    assert sorted(cases) == sorted(manifest.passes)
    for pass_name, variants in cases.items():
        for variant in variants:
            python = manifest.passes[pass_name].option_defines(variant["values"])
            assert list(variant["defines"].items()) == list(python.items()), f"{pass_name} {variant['values']}"
