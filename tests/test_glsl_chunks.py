"""Every shaders/lib/ chunk stands alone: its header names what it needs (the files it
includes and the prelude's constants it reads) and the options it reads, each option
falls back on the manifest's default (#ifndef, MODE_DEFAULT from the prelude), and the
chunk compiles by itself with nothing but the prelude."""

from __future__ import annotations

import re

import moderngl
import pytest

from py_reference.glsl_include import build_source
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
CHUNKS = sorted((SHADERS_DIR / "lib").glob("*.glsl"))
OPTIONS = {p.option_define: p for p in MANIFEST.params.values() if p.type == "enum"}
VERTEX = "#version 330 core\nin vec3 position;\nvoid main() { gl_Position = vec4(position, 1.0); }\n"


def header_field(text: str, field: str) -> str:
    """A field of the leading comment (`// Needs: ...`, continued on `//   ` lines)."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if not line.startswith("//"):
            break
        if line.startswith(f"// {field}: "):
            parts = [line[len(f"// {field}: ") :]]
            for more in lines[i + 1 :]:
                if not more.startswith("//   "):
                    break
                parts.append(more[len("//   ") :])
            return " ".join(parts).rstrip(".")
    raise AssertionError(f"no '// {field}:' line in the header")


def code_lines(text: str) -> list[str]:
    return [line.split("//")[0] for line in text.splitlines()]


def code_names(text: str) -> set[str]:
    return set(re.findall(r"\b[A-Z][A-Z0-9_]+\b", "\n".join(code_lines(text))))


@pytest.mark.parametrize("chunk", CHUNKS, ids=[c.name for c in CHUNKS])
def test_header_names_what_the_chunk_needs_and_its_options(chunk):
    text = chunk.read_text()
    includes = re.findall(r'^\s*#\s*include\s+"([^"]+)"', text, re.M)
    constants = sorted(code_names(text) & set(MANIFEST.constants))
    needs = header_field(text, "Needs")
    assert needs == (", ".join(includes + [f"constant {c}" for c in constants]) or "nothing")
    read = sorted(code_names(text) & set(OPTIONS))
    listed = re.findall(r"\b([A-Z][A-Z0-9_]+) \(", header_field(text, "Options"))
    assert listed == read
    for option in read:
        fallback = f"#ifndef {option}\n#define {option} {OPTIONS[option].default_define}\n#endif"
        assert fallback in text, f"{chunk.name} reads {option} with no default of its own"
        first = next(line for line in code_lines(text) if re.search(rf"\b{option}\b", line))
        assert first == f"#ifndef {option}", f"{chunk.name} reads {option} before its fallback"


@pytest.mark.parametrize("chunk", CHUNKS, ids=[c.name for c in CHUNKS])
def test_chunk_compiles_by_itself(gl_ctx, chunk):
    source = build_source(SHADERS_DIR, f"lib/{chunk.name}", "gl330", MANIFEST.glsl_defines())
    try:
        program = gl_ctx.program(vertex_shader=VERTEX, fragment_shader=source.text + "\nvoid main() {}\n")
    except moderngl.Error as error:
        pytest.fail(f"lib/{chunk.name} does not compile by itself:\n{source.remap_log(str(error))}")
    program.release()


def test_a_chunk_missing_a_default_is_caught(gl_ctx):
    """The compile check bites: scene_through_fog.glsl without its fallback reads an
    undefined METHOD."""
    text = (SHADERS_DIR / "lib" / "scene_through_fog.glsl").read_text()
    broken = text.replace("#ifndef METHOD\n#define METHOD METHOD_DEFAULT\n#endif", "")
    assert broken != text
    head = build_source(SHADERS_DIR, "lib/srgb_encode.glsl", "gl330", MANIFEST.glsl_defines()).text.split("\n")
    prelude = "\n".join(line for line in head if line.startswith("#"))
    with pytest.raises(moderngl.Error):
        gl_ctx.program(vertex_shader=VERTEX, fragment_shader=prelude + "\n" + broken + "\nvoid main() {}\n")
