"""The include resolver: expansion, include guard, cycles, bad paths, the line map."""

from __future__ import annotations

import pytest

from py_reference.errors import HarnessError
from py_reference.glsl_include import PRELUDE_FILE, build_source, flatten


def write(root, files: dict[str, str]):
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)


def test_expands_relative_includes_once_and_maps_every_line(tmp_path):
    write(
        tmp_path,
        {
            "main.frag": '#include "lib/a.glsl"\n#include "lib/b.glsl"\nvoid main() {}\n',
            "lib/a.glsl": "float a() { return 1.0; }\n",
            "lib/b.glsl": '#include "a.glsl"  // b needs a\nfloat b() { return a(); }\n',
        },
    )
    flat = flatten(tmp_path, "main.frag")
    lines = flat.text.split("\n")
    assert lines.count("float a() { return 1.0; }") == 1, "a.glsl must be emitted once"
    assert lines.index("float a() { return 1.0; }") < lines.index("float b() { return a(); }")
    assert flat.origin(lines.index("float b() { return a(); }") + 1) == ("lib/b.glsl", 2)
    assert flat.origin(lines.index("void main() {}") + 1) == ("main.frag", 3)
    assert len(flat.line_map) == len(lines)


def test_crlf_sources_flatten_like_lf_ones(tmp_path):
    write(tmp_path, {"x.frag": "a\nb\n", "y.frag": "a\r\nb\r\n"})
    assert flatten(tmp_path, "x.frag").text == flatten(tmp_path, "y.frag").text


def test_cycle_is_an_error_naming_the_chain(tmp_path):
    write(tmp_path, {"a.glsl": '#include "b.glsl"\n', "b.glsl": '#include "a.glsl"\n'})
    with pytest.raises(HarnessError, match=r"cycle: a\.glsl -> b\.glsl -> a\.glsl"):
        flatten(tmp_path, "a.glsl")


@pytest.mark.parametrize(
    "line, message",
    [
        ('#include "missing.glsl"', "cannot read shader missing.glsl"),
        ('#include "../outside.glsl"', "leaves"),
        ("#include <system.glsl>", r'only #include "relative/path"'),
        ("#version 330 core", "carry no #version line"),
    ],
)
def test_bad_lines_are_errors_with_file_and_line(tmp_path, line, message):
    write(tmp_path, {"main.frag": f"// first\n{line}\n"})
    with pytest.raises(HarnessError, match=message) as error:
        flatten(tmp_path, "main.frag")
    if "version" in line or "<" in line or ".." in line:
        assert "main.frag:2" in str(error.value)


def test_prelude_comes_first_and_compiler_lines_map_back(tmp_path):
    write(tmp_path, {"main.frag": '#include "lib.glsl"\nvoid main() { float x = 1; }\n', "lib.glsl": "// lib\n"})
    source = build_source(tmp_path, "main.frag", "webgl2", {"ANSWER": 42})
    lines = source.text.split("\n")
    assert lines[0] == "#version 300 es" and "precision highp float;" in lines
    assert "#define ANSWER 42" in lines
    assert source.origin(1) == (PRELUDE_FILE, 1)
    broken = lines.index("void main() { float x = 1; }") + 1
    log = f"ERROR: 0:{broken}: '=' : cannot convert"
    assert source.remap_log(log) == "ERROR: main.frag:2: '=' : cannot convert"


def test_unknown_dialect_is_an_error(tmp_path):
    write(tmp_path, {"main.frag": "void main() {}\n"})
    with pytest.raises(HarnessError, match="unknown GLSL dialect"):
        build_source(tmp_path, "main.frag", "gles2", {})
