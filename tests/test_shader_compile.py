"""Every program of the manifest (and, with glslang, every benchmark peer shader) compiles as WebGL2 (GLSL ES 3.00, checked by glslang,
which is stricter than a desktop driver) and as GLSL 3.30 (glslang and the real GL
driver), and declares only uniforms the manifest knows."""
from __future__ import annotations

import shutil
import subprocess

import pytest

from py_reference.errors import HarnessError
from py_reference.gl_passes import GLPasses
from py_reference.glsl_include import build_source
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
PROGRAMS = [(p.name, role) for p in MANIFEST.passes.values() for role in p.programs]
# The benchmark's peer methods (shaders/peers/) are built by the same resolver.
PEERS = sorted(f"peers/{f.name}" for f in (SHADERS_DIR / "peers").glob("*.frag"))
FILES = sorted({f for p in MANIFEST.passes.values() for prog in p.programs.values() for f in (prog.vertex, prog.fragment)}
               | set(PEERS))
GLSLANG = shutil.which("glslangValidator")


def glslang(source: str, stage: str) -> subprocess.CompletedProcess:
    return subprocess.run([GLSLANG, "--stdin", "-S", stage], input=source, capture_output=True, text=True)


@pytest.mark.skipif(GLSLANG is None, reason="glslang-tools is installed by `make test`")
@pytest.mark.parametrize("dialect", ["webgl2", "gl330"])
@pytest.mark.parametrize("file", FILES)
def test_glslang_accepts(file, dialect):
    source = build_source(SHADERS_DIR, file, dialect, MANIFEST.glsl_defines())
    result = glslang(source.text, file.rsplit(".", 1)[1])
    assert result.returncode == 0, source.remap_log(result.stdout + result.stderr)


def test_glslang_is_required():
    assert GLSLANG is not None, "glslangValidator missing: run `make test`, which installs glslang-tools"


@pytest.mark.skipif(GLSLANG is None, reason="glslang-tools is installed by `make test`")
def test_es_check_catches_implicit_int_to_float(tmp_path):
    """The ES check has teeth: what desktop GLSL accepts, ES 3.00 refuses, and the
    message names the original file and line."""
    (tmp_path / "bad.frag").write_text("out highp vec4 c;\nvoid main() {\n    float x = 1;\n    c = vec4(x);\n}\n")
    es = build_source(tmp_path, "bad.frag", "webgl2", {})
    desktop = build_source(tmp_path, "bad.frag", "gl330", {})
    es_result = glslang(es.text, "frag")
    assert es_result.returncode != 0
    assert "bad.frag:3" in es.remap_log(es_result.stdout)
    assert glslang(desktop.text, "frag").returncode == 0


@pytest.mark.parametrize("pass_name, role", PROGRAMS)
def test_gl_driver_builds_program_with_only_manifest_uniforms(gl, pass_name, role):
    program = gl.program(pass_name, role)
    assert program.glo > 0


@pytest.mark.parametrize("pass_name", [p.name for p in MANIFEST.passes.values() if p.params])
def test_every_parameter_reaches_a_shader(gl, pass_name):
    """A slider whose uniform no program reads would do nothing."""
    pass_ = MANIFEST.passes[pass_name]
    active = {name for role in pass_.programs for name in gl.program(pass_name, role)}
    assert set(pass_.params) <= active, f"unused: {set(pass_.params) - active}"


def test_compile_error_names_original_file_and_line(gl_ctx, tmp_path):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    lib = tmp_path / "shaders" / "lib" / "srgb_encode.glsl"
    lines = lib.read_text().split("\n")
    broken = next(i for i, line in enumerate(lines) if "vec3 low" in line)
    lines[broken] = "    vec3 low = linear * undefined_name;"
    lib.write_text("\n".join(lines))
    with pytest.raises(HarnessError) as error:
        GLPasses(gl_ctx, tmp_path / "shaders").program("display", "main")
    assert f"lib/srgb_encode.glsl:{broken + 1}" in str(error.value)


def test_uniform_unknown_to_manifest_is_refused(gl_ctx, tmp_path):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    frag = tmp_path / "shaders" / "composite.frag"
    frag.write_text(frag.read_text().replace(
        "uniform sampler2D rays;", "uniform sampler2D rays;\nuniform float gain;"
    ).replace("fragColor = vec4(color, 1.0);", "fragColor = vec4(color * gain, 1.0);"))
    with pytest.raises(HarnessError, match="uniform 'gain'"):
        GLPasses(gl_ctx, tmp_path / "shaders").program("composite", "main")
