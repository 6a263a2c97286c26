"""The command line: real renders and passes through files, and every kind of bad input
answered with one clear message, exit status 2 and no output file."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest
from image_checks import assert_informative
from support.scenes import SCENE_FILES

from py_reference.cli import main
from py_reference.image_io import read_image, write_image
from py_reference.manifest import load_manifest
from py_reference.paths import REPO_ROOT, SHADERS_DIR
from py_reference.scene_file import load_scene

SCENE = str(SCENE_FILES[0])


def run_ok(args, capsys):
    code = main(args)
    captured = capsys.readouterr()
    assert code == 0, captured.err
    return captured


def run_bad(args, capsys, message, out=None):
    code = main(args)
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: ") and message in err, err
    if out is not None:
        assert not out.exists(), f"{out} was written by a failing run"
        assert not list(out.parent.glob(f".{out.stem}.*")), "a temporary file was left behind"
    return err


@pytest.fixture
def images(tmp_path):
    """An occlusion EXR, a scene EXR and some broken inputs."""
    made = {}
    rng = np.random.default_rng(0)
    good = np.ones((30, 40, 4), np.float32)
    good[..., :3] = rng.random((30, 40, 3)) * 5
    write_image(tmp_path / "good.exr", good)
    write_image(tmp_path / "small.exr", good[:20, :20])
    nan = good.copy()
    nan[3, 7, 1] = np.nan
    write_image(tmp_path / "nan.exr", nan)
    inf = good.copy()
    inf[0, 0, 0] = np.inf
    write_image(tmp_path / "inf.exr", inf)
    import OpenImageIO as oiio

    two = oiio.ImageBuf(oiio.ImageSpec(8, 8, 2, oiio.FLOAT))
    two.write(str(tmp_path / "two.exr"))
    (tmp_path / "text.exr").write_text("not an image")
    for name in ("good", "small", "nan", "inf", "two", "text"):
        made[name] = tmp_path / f"{name}.exr"
    return made


def test_render_writes_exr_and_png_with_visible_rays(tmp_path, capsys):
    run_ok(["render", SCENE, "--size", "160x90", "--out", str(tmp_path / "c.exr")], capsys)
    run_ok(["render", SCENE, "--size", "160x90", "--out", str(tmp_path / "c.png")], capsys)
    run_ok(["render", SCENE, "--size", "160x90", "--stage", "scene", "--out", str(tmp_path / "s.exr")], capsys)
    composite, scene_only = read_image(tmp_path / "c.exr"), read_image(tmp_path / "s.exr")
    assert composite.shape == (90, 160, 4)
    assert_informative(composite - scene_only, "rays added by the composite")
    png = read_image(tmp_path / "c.png")
    assert_informative(png, "png")
    assert png.max() <= 1.0


def test_pass_on_files_equals_the_render_graph(tmp_path, capsys):
    """render --stage occlusion, then `pass radial_blur` on that file with the scene's
    light position and disc radius, gives what render --stage rays gives: files keep
    orientation."""
    scene = load_scene(SCENE)
    light = scene.light_uv(120, 80)[0]
    radius = scene.from_scene("light_radius", 120, 80, load_manifest(SHADERS_DIR / "manifest.json").constants)
    occ, rays, again = (tmp_path / n for n in ("occ.exr", "rays.exr", "again.exr"))
    run_ok(["render", SCENE, "--size", "120x80", "--stage", "occlusion", "--out", str(occ)], capsys)
    run_ok(["render", SCENE, "--size", "120x80", "--stage", "rays", "--out", str(rays)], capsys)
    run_ok(
        [
            "pass",
            "radial_blur",
            "--in",
            f"occlusion={occ}",
            "--set",
            f"light_uv={float(light[0])!r},{float(light[1])!r}",
            "--set",
            f"light_radius={radius!r}",
            "--out",
            str(again),
        ],
        capsys,
    )
    expected = read_image(rays)
    assert_informative(expected, "rays")
    np.testing.assert_allclose(read_image(again), expected, rtol=0, atol=1e-6 * expected.max())


def test_set_changes_the_output(tmp_path, capsys):
    a, b = tmp_path / "a.exr", tmp_path / "b.exr"
    run_ok(["render", SCENE, "--size", "64x36", "--stage", "rays", "--out", str(a)], capsys)
    run_ok(
        [
            "render",
            SCENE,
            "--size",
            "64x36",
            "--stage",
            "rays",
            "--set",
            "mode=classic",
            "--set",
            "samples=8",
            "--out",
            str(b),
        ],
        capsys,
    )
    assert np.abs(read_image(a) - read_image(b)).max() > 1e-3


def test_frames_accumulate_the_jittered_march(tmp_path, capsys):
    one, many = tmp_path / "one.exr", tmp_path / "many.exr"
    common = ["render", SCENE, "--size", "48x27", "--stage", "volumetric", "--set", "steps=4"]
    common += ["--set", "integration=per_pixel"]  # the default, the sun in spans, has no jitter to average
    run_ok(common + ["--out", str(one)], capsys)
    run_ok(common + ["--frames", "6", "--out", str(many)], capsys)
    assert_informative(read_image(many), "accumulated fog")
    assert np.abs(read_image(one) - read_image(many)).max() > 1e-4


def test_params_lists_every_parameter(capsys):
    out = run_ok(["params"], capsys).out
    for name in ("density", "weight", "decay", "exposure", "samples", "light_uv", "mode", "sky", "tonemap"):
        assert name in out


@pytest.mark.parametrize(
    "case, message",
    [
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['good'].parent / 'missing.exr'}"], "does not exist"),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['text']}"], "cannot read image"),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['two']}"], "has 2 channel(s)"),
        (
            lambda i: [
                "pass",
                "composite",
                "--in",
                f"scene={i['good']}",
                "--in",
                f"rays={i['small']}",
                "--in",
                f"occlusion={i['good']}",
            ],
            "input sizes differ",
        ),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['nan']}"], "NaN or Inf, the first at x=7, y=3"),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['inf']}"], "NaN or Inf"),
        (lambda i: ["pass", "blur", "--in", f"occlusion={i['good']}"], "unknown pass 'blur'"),
        (lambda i: ["pass", "occlusion"], "draws scene geometry"),
        (lambda i: ["pass", "radial_blur", "--in", f"occ={i['good']}"], "no input slot 'occ'"),
        (lambda i: ["pass", "composite", "--in", f"scene={i['good']}"], "needs input slot 'rays'"),
        (
            lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['good']}", "--set", "dekay=0.9"],
            'unknown parameter "dekay"',
        ),
        (
            lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['good']}", "--set", "decay=1.5"],
            "outside its range",
        ),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['good']}", "--set", "decay"], "expected NAME=VALUE"),
        (lambda i: ["pass", "radial_blur", "--in", f"occlusion={i['good']}", "--set", "sky=0.1"], "not run here"),
        (lambda i: ["render", SCENE, "--set", "light_uv=0.5,0.5"], "comes from the scene"),
        (lambda i: ["render", SCENE, "--size", "0x10"], "at least 1"),
        (lambda i: ["render", SCENE, "--size", "big"], "expected WIDTHxHEIGHT"),
        (lambda i: ["render", SCENE, "--size", "99999x10"], "outside 1.."),
        (lambda i: ["render", SCENE, "--stage", "glow"], "unknown stage 'glow'"),
        (lambda i: ["render", str(i["good"].parent / "none.json")], "cannot read scene"),
        (lambda i: ["render", str(i["text"])], "not valid JSON"),
        (lambda i: ["render", SCENE, "--stage", "rays", "--set", "tonemap=aces"], "only apply to .png"),
        (lambda i: ["render", SCENE, "--frames", "0"], "at least 1"),
        (lambda i: ["render", SCENE, "--reference", "--stage", "volumetric"], "does not rasterise"),
        (lambda i: ["pass", "volumetric", "--in", f"depth={i['good']}"], "needs a scene"),
    ],
)
def test_bad_input_is_refused_without_output(images, tmp_path, capsys, case, message):
    out = tmp_path / "out.exr"
    run_bad(case(images) + ["--out", str(out)], capsys, message, out)


def test_bad_output_paths_are_refused(tmp_path, capsys):
    run_bad(["render", SCENE, "--out", str(tmp_path / "x.jpg")], capsys, "use .exr for data or .png")
    run_bad(["render", SCENE, "--out", str(tmp_path / "no" / "x.exr")], capsys, "does not exist")


def test_failed_run_leaves_an_existing_output_untouched(images, tmp_path, capsys):
    out = tmp_path / "keep.exr"
    write_image(out, read_image(images["good"]))
    before = out.read_bytes()
    run_bad(["pass", "radial_blur", "--in", f"occlusion={images['nan']}", "--out", str(out)], capsys, "NaN")
    assert out.read_bytes() == before


def test_shader_that_does_not_compile_names_file_and_line(tmp_path, capsys):
    shaders = tmp_path / "shaders"
    shutil.copytree(SHADERS_DIR, shaders)
    blur = shaders / "lib" / "radial_blur_sum.glsl"
    lines = blur.read_text().split("\n")
    line = next(i for i, text in enumerate(lines) if "illumination *= tapDecay" in text)
    lines[line] = "        illumination *= tapDecay"  # missing semicolon
    blur.write_text("\n".join(lines))
    out = tmp_path / "rays.exr"
    err = run_bad(
        ["--shaders", str(shaders), "render", SCENE, "--size", "32x18", "--stage", "rays", "--out", str(out)],
        capsys,
        "does not build",
        out,
    )
    assert f"lib/radial_blur_sum.glsl:{line + 2}" in err or f"lib/radial_blur_sum.glsl:{line + 1}" in err, err


def test_module_entry_point_exits_non_zero(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "py_reference", "pass", "nope", "--out", str(tmp_path / "x.exr")],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
    )
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: unknown pass 'nope'; passes are scene, occlusion"), lines


def test_goldens_check_takes_an_edited_shader_folder(tmp_path, capsys):
    """A shader folder as the Shader Sandbox downloads it: unedited, it passes `goldens
    check --shaders DIR`; with the blur's output scaled, it fails naming the stages that
    changed (the rays, and the composite that adds them) and leaves their diff images."""
    from py_reference import goldens

    shaders = tmp_path / "shaders"
    shutil.copytree(SHADERS_DIR, shaders)
    scene = SCENE_FILES[0].stem
    out = run_ok(["goldens", "check", "--shaders", str(shaders), "--scene", scene], capsys).out
    assert f"{scene}/rays: ok" in out
    blur = shaders / "radial_blur.frag"
    text = blur.read_text()
    assert "fragColor = vec4(radialBlurRays(occlusion, uv, gl_FragCoord.xy), 1.0);" in text
    blur.write_text(
        text.replace(
            "radialBlurRays(occlusion, uv, gl_FragCoord.xy)", "1.1 * radialBlurRays(occlusion, uv, gl_FragCoord.xy)"
        )
    )
    err = run_bad(["goldens", "check", "--shaders", str(shaders), "--scene", scene], capsys, "differ")
    assert f"{scene}/rays" in err and f"{scene}/composite" in err and f"{scene}/occlusion" not in err, err
    for stage in ("rays", "composite"):
        assert (goldens.FAILURE_DIR / scene / stage / "diff.exr").is_file()


def test_goldens_update_refuses_another_shader_folder(tmp_path, capsys):
    shaders = tmp_path / "shaders"
    shutil.copytree(SHADERS_DIR, shaders)
    run_bad(["goldens", "update", "--shaders", str(shaders)], capsys, "never made them")


@pytest.mark.parametrize("size, blocks", [((640, 360), (320, 180)), ((320, 180), (320, 180))])
def test_pass_chooses_resolution_auto_by_its_inputs(tmp_path, capsys, size, blocks):
    """`pass march_depth` at the defaults: resolution auto is chosen from the full-size
    input's size, as a frame would choose it (half at 640x360, full at 320x180), and the
    depth blocks are those `render --stage march_depth` draws at that size."""
    depth, blocks_file, rendered = (tmp_path / n for n in ("depth.exr", "blocks.exr", "rendered.exr"))
    at = f"{size[0]}x{size[1]}"
    run_ok(["render", SCENE, "--size", at, "--stage", "depth", "--out", str(depth)], capsys)
    run_ok(["render", SCENE, "--size", at, "--stage", "march_depth", "--out", str(rendered)], capsys)
    run_ok(["pass", "march_depth", "--in", f"depth={depth}", "--out", str(blocks_file)], capsys)
    made = read_image(blocks_file)
    assert made.shape[1::-1] == blocks
    # The blocks' depth, in red: at full resolution a frame passes the depth map on (the
    # pass's identity_when), whose alpha the pass's own program does not keep.
    np.testing.assert_array_equal(made[..., 0], read_image(rendered)[..., 0])
    assert made[..., 0].max() > 0
