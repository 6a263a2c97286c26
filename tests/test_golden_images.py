"""Shader regression: every stage of every scene against its golden EXR, through
OpenImageIO's compare with the thresholds declared once in py_reference/goldens.py.
Goldens change only through `make update-goldens`; a failure leaves actual, expected
and diff images under tests/output/golden/."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_informative
from support.scenes import SCENE_FILES

from py_reference import goldens
from py_reference.errors import HarnessError
from py_reference.image_io import read_image
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
STAGES = goldens.golden_stages(MANIFEST)


@pytest.fixture(scope="module")
def rendered(gl):
    return {f.stem: goldens.render_stages(gl, f) for f in SCENE_FILES}


@pytest.mark.parametrize("stage", STAGES)
@pytest.mark.parametrize("scene_name", [f.stem for f in SCENE_FILES])
def test_matches_golden(rendered, scene_name, stage):
    path = goldens.golden_path(scene_name, stage)
    assert path.is_file(), f"no golden image {path}: run `make update-goldens` and review the images"
    expected = read_image(path)
    actual = rendered[scene_name][stage]
    assert_informative(expected, f"golden {scene_name}/{stage}")
    result = goldens.compare(actual, expected)
    if not result.passed:
        folder = goldens.write_failure(f"{scene_name}/{stage}", actual, expected)
        pytest.fail(f"{scene_name}/{stage} differs from its golden: {result}; images in {folder}")


def test_every_stage_is_covered(gl):
    from py_reference import pass_graph

    # Checked through the fog that reads them: the fixed-size shadow maps, the sun's
    # tiles (which the spans' goldens read) and its rows (the epipolar goldens').
    fixed = {
        slot
        for p in gl.manifest.passes.values()
        if p.size is not None or p.tiles_of is not None or p.rows_of is not None
        for slot in p.outputs
    }
    kept = {slot for _, slots in goldens.golden_runs(gl.manifest) for slot in slots}
    assert kept | fixed == set(pass_graph.stages(gl.manifest))
    assert len(STAGES) == len(set(STAGES))  # no two goldens of one name


def test_compare_catches_a_changed_parameter(gl, rendered):
    """The comparison has teeth: rays with decay 0.97 instead of 0.975 fail it."""
    from py_reference import frame_loop
    from py_reference.scene_file import load_scene

    scene = load_scene(SCENE_FILES[0])
    changed = frame_loop.render(gl, scene, goldens.GOLDEN_SIZE, "rays", {"decay": 0.97})
    assert not goldens.compare(changed, rendered[SCENE_FILES[0].stem]["rays"]).passed


def test_compare_catches_one_moved_occluder_pixel_block(rendered):
    expected = rendered["window_wall"]["occlusion"]
    actual = expected.copy()
    actual[10:14, 10:14, :3] = expected[..., :3].max()  # a 4x4 hole in the wall
    assert not goldens.compare(actual, expected).passed


def test_compare_refuses_a_black_expected_image():
    black = np.zeros((4, 4, 4), np.float32)
    with pytest.raises(HarnessError, match="black"):
        goldens.compare(black, black)


def test_goldens_are_informative():
    for f in SCENE_FILES:
        for stage in STAGES:
            assert_informative(read_image(goldens.golden_path(f.stem, stage)), f"{f.stem}/{stage}")
