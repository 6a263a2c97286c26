"""Every program of the manifest, in every option of its enums (and, with glslang, every
benchmark peer shader), compiles as WebGL2 (GLSL ES 3.00, checked by glslang, which is
stricter than a desktop driver) and as GLSL 3.30 (glslang and the real GL driver), and
declares only uniforms the manifest knows. Enums are compiled in (Pass.option_defines):
each program is built at the defaults and with each option changed alone, which reaches
every option's code without building every combination."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest

from py_reference.errors import HarnessError
from py_reference.gl_passes import GLPasses
from py_reference.glsl_include import build_source, flatten
from py_reference.manifest import load_manifest
from py_reference.pass_graph import choose_by_rays
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
# A program is compiled for a screen: an option the screen chooses (resolution auto) is
# compiled as its choice there, here the benchmark's smaller size (half); its other
# choices are options of their own below.
SCREEN = (640, 360)


def settled(values: dict) -> dict:
    return choose_by_rays(MANIFEST, values, SCREEN)


def defaults(pass_name: str) -> dict:
    return settled(MANIFEST.defaults(pass_name))


def option_values(pass_) -> list[tuple[str, dict]]:
    """(label, values): the defaults, then each enum option alone."""
    default = defaults(pass_.name)
    variants = [("defaults", default)]
    for name, param in pass_.all_params.items():
        if param.type == "enum":
            variants += [
                (f"{name}={o}", settled(dict(default, **{name: o}))) for o in param.options if o != param.default
            ]
    return variants


VARIANTS = [
    (p.name, role, label, values)
    for p in MANIFEST.passes.values()
    for role in p.programs
    for label, values in option_values(p)
]
VARIANT_IDS = [f"{p}.{r}[{label}]" for p, r, label, _ in VARIANTS]
# The benchmark's peer methods (shaders/peers/) are built by the same resolver, without options.
PEERS = sorted(f"peers/{f.name}" for f in (SHADERS_DIR / "peers").glob("*.frag"))
SOURCES = sorted(
    {
        (prog.vertex, pass_name, label)
        for pass_name, role, label, _ in VARIANTS
        for prog in [MANIFEST.passes[pass_name].programs[role]]
    }
    | {
        (prog.fragment, pass_name, label)
        for pass_name, role, label, _ in VARIANTS
        for prog in [MANIFEST.passes[pass_name].programs[role]]
    }
    | {(peer, "", "") for peer in PEERS}
)
GLSLANG = shutil.which("glslangValidator")


def glslang(source: str, stage: str) -> subprocess.CompletedProcess:
    return subprocess.run([GLSLANG, "--stdin", "-S", stage], input=source, capture_output=True, text=True)


@pytest.mark.skipif(GLSLANG is None, reason="glslang-tools is installed by `make test`")
@pytest.mark.parametrize("dialect", ["webgl2", "gl330"])
@pytest.mark.parametrize(
    "file, pass_name, label", SOURCES, ids=[f"{f}[{label}]" if label else f for f, _, label in SOURCES]
)
def test_glslang_accepts(file, pass_name, label, dialect):
    options = {}
    if pass_name:
        pass_ = MANIFEST.passes[pass_name]
        options = pass_.option_defines(dict(option_values(pass_))[label])
    source = build_source(SHADERS_DIR, file, dialect, {**MANIFEST.glsl_defines(), **options})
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


@pytest.mark.parametrize("pass_name, role, label, values", VARIANTS, ids=VARIANT_IDS)
def test_gl_driver_builds_program_with_only_manifest_uniforms(gl, pass_name, role, label, values):
    program = gl.program(pass_name, role, values)
    assert program.glo > 0


@pytest.mark.parametrize("pass_name", [p.name for p in MANIFEST.passes.values() if p.params])
def test_every_parameter_reaches_a_shader(gl, pass_name):
    """A slider whose uniform no program reads would do nothing; an option whose define
    no file reads would too. The programs of the passes that read this one's values
    (reads_params_of: the froxel grid's passes read the fog's) count."""
    pass_ = MANIFEST.passes[pass_name]
    readers = [pass_] + [p for p in MANIFEST.passes.values() if pass_name in dict(p.reads_params_of)]
    default = defaults(pass_name)
    # A uniform may serve one option only (accumulate_frames, with accumulate on): the
    # programs at the defaults and with each option alone.
    values = [default] + [
        dict(default, **{name: option}) for name, p in pass_.params.items() if p.type == "enum" for option in p.options
    ]
    active = {
        name
        for v in values
        for reader in readers
        for role in reader.programs
        for name in gl.program(reader.name, role, settled(dict(MANIFEST.defaults(reader.name), **v)))
    }
    uniforms = {name for name, p in pass_.params.items() if p.type != "enum"}
    assert uniforms <= active, f"unused: {uniforms - active}"
    text = "\n".join(
        flatten(SHADERS_DIR, f).text
        for reader in readers
        for prog in reader.programs.values()
        for f in (prog.vertex, prog.fragment)
    )
    code = re.sub(r"//.*", "", text)
    for name, param in pass_.params.items():
        if param.type == "enum":
            # The divisor's option acts through OUTPUT_DIVISOR, the manifest's value for it.
            reads = {param.option_define} | (
                {"OUTPUT_DIVISOR"} if (pass_.output_divisor or ("",))[0] == name else set()
            )
            assert any(re.search(rf"\b{d}\b", code) for d in reads), f"option {name}: no code reads {reads}"


def test_each_option_builds_its_own_program(gl):
    """Enums pick programs: two values, two programs; the same values, the same one."""
    defaults = MANIFEST.defaults("composite")
    one = gl.program("composite", "main", defaults)
    other = gl.program("composite", "main", dict(defaults, rays_upsample="depth_aware"))
    assert one is not other and gl.program("composite", "main", dict(defaults)) is one


def test_an_option_as_a_uniform_is_refused(gl_ctx, tmp_path):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    frag = tmp_path / "shaders" / "display.frag"
    frag.write_text(
        frag.read_text()
        .replace("if (TONEMAP == TONEMAP_REINHARD)", "if (tonemap == TONEMAP_REINHARD)")
        .replace("uniform float display_exposure;", "uniform float display_exposure;\nuniform int tonemap;")
    )
    with pytest.raises(HarnessError, match="compiled in: read the define TONEMAP"):
        GLPasses(gl_ctx, tmp_path / "shaders").program("display", "main", MANIFEST.defaults("display"))


def test_a_program_without_its_options_is_refused(gl):
    with pytest.raises(HarnessError, match='no value for its option "tonemap"'):
        gl.program("display", "main", {})


def test_compile_error_names_original_file_and_line(gl_ctx, tmp_path):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    lib = tmp_path / "shaders" / "lib" / "srgb_encode.glsl"
    lines = lib.read_text().split("\n")
    broken = next(i for i, line in enumerate(lines) if "vec3 low" in line)
    lines[broken] = "    vec3 low = linear * undefined_name;"
    lib.write_text("\n".join(lines))
    with pytest.raises(HarnessError) as error:
        GLPasses(gl_ctx, tmp_path / "shaders").program("display", "main", MANIFEST.defaults("display"))
    assert f"lib/srgb_encode.glsl:{broken + 1}" in str(error.value)


def test_uniform_unknown_to_manifest_is_refused(gl_ctx, tmp_path):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    frag = tmp_path / "shaders" / "composite.frag"
    frag.write_text(
        frag.read_text()
        .replace("uniform sampler2D rays;", "uniform sampler2D rays;\nuniform float gain;")
        .replace(": vec4(color, 1.0);", ": vec4(color * gain, 1.0);")
    )
    with pytest.raises(HarnessError, match="uniform 'gain'"):
        GLPasses(gl_ctx, tmp_path / "shaders").program("composite", "main", MANIFEST.defaults("composite"))
