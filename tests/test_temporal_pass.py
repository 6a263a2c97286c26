"""Temporal accumulation on a held view: against its reference, toward the ground truth,
and a moved view, a moved sun or a camera cut that leaves no trace of the old one."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from image_checks import assert_informative, peak
from support.scenes import shipped_scene

from py_reference import frame_loop, image_pass
from py_reference.reference.ground_truth import ground_truth

SIZE = (64, 36)
# The history is off by default (it loses under motion); these tests are of the history,
# over the jittered march (the default fog is the sun in spans, which has no noise).
FEW_STEPS = {"integration": "per_pixel", "steps": 8, "resolution": "full", "temporal": "on"}


@pytest.fixture(scope="module")
def colonnade():
    return shipped_scene("colonnade")


def moved(scene, dx):
    return dataclasses.replace(scene, camera_position=scene.camera_position + np.array([dx, 0.0, 0.0]))


def test_shader_matches_reference(gl, ref, colonnade):
    # Two jittered frames of a held view: the second reads the first as its history.
    frames = frame_loop.render_sequence(gl, [colonnade] * 2, SIZE, "volumetric", FEW_STEPS)
    last, before = frames[-1], frames[0]
    inputs = {"volumetric_frame": last["volumetric_frame"], "history": before["volumetric"]}
    values = dict(gl.manifest.defaults("temporal"), temporal="on")
    expected = image_pass.run_image_pass(ref, "temporal", inputs, values, colonnade, {"historyValid": 1})
    assert_informative(expected, "temporal reference")
    # A clamp and a blend in float32, against float64: measured 5.5e-8 of the light's peak
    # (a unit or so in the last place), 3.2e-8 of the density integral's in alpha (metres).
    error = np.abs(last["volumetric"] - expected)
    assert error[..., :3].max() <= 1e-6 * peak(expected)
    assert error[..., 3].max() <= 1e-6 * np.abs(expected[..., 3]).max()
    assert np.abs(last["volumetric"] - last["volumetric_frame"]).max() > 1e-3 * peak(expected), "history had no effect"


def test_accumulated_jitter_approaches_the_ground_truth(gl, colonnade):
    """8 jittered steps per frame, 32 frames on a held camera: closer to the 256-step
    ground truth than one frame of 8 steps, and than one frame of 64 steps. Measured
    RMSE, fractions of peak: 2.5e-2 one frame, 4.3e-3 at 64 steps, 3.7e-3 accumulated."""
    params = dict(gl.manifest.defaults("volumetric"), jitter="none", resolution="full")
    truth = ground_truth(colonnade, SIZE, params, gl.manifest.constants, steps=256)
    error = lambda image: float(np.sqrt(((image - truth)[..., :3] ** 2).mean())) / peak(truth)  # noqa: E731
    frames = frame_loop.render_sequence(gl, [colonnade] * 32, SIZE, "volumetric", FEW_STEPS)
    single = error(frames[-1]["volumetric_frame"])
    dense = error(
        frame_loop.render(gl, colonnade, SIZE, "volumetric", dict(FEW_STEPS, steps=64, jitter="none", temporal="off"))
    )
    accumulated = error(frames[-1]["volumetric"])
    assert accumulated < 0.25 * single and accumulated < dense, (single, dense, accumulated)


@pytest.mark.parametrize(
    "label, shots",
    [
        ("the eye slid 5 mm", lambda scene: [scene, moved(scene, 0.005)]),
        (
            "the view turned about the eye",
            lambda scene: [scene, dataclasses.replace(scene, camera_target=scene.camera_target + (0.05, 0.0, 0.0))],
        ),
    ],
)
def test_a_view_that_moved_starts_its_history_again(gl, colonnade, label, shots):
    """The history is of a held view (the manifest's held_view_history): a pixel's light
    was gathered along its whole ray, which no reprojection by one depth follows (the
    manifest says what that cost under each motion tried). On the frame after any move
    the output is that frame alone, as after a cut; the next held frame blends again."""
    moving = shots(colonnade)
    frames = frame_loop.render_sequence(gl, moving + [moving[-1]], SIZE, "volumetric", FEW_STEPS)
    assert_informative(frames[1]["volumetric"], label)
    np.testing.assert_array_equal(frames[1]["volumetric"], frames[1]["volumetric_frame"])
    assert np.abs(frames[2]["volumetric"] - frames[2]["volumetric_frame"]).max() > 1e-3 * peak(frames[2]["volumetric"])


def test_camera_cut_leaves_no_trace(gl, colonnade, tmp_path):
    other = shipped_scene("window_wall")
    other = dataclasses.replace(other, primitives=colonnade.primitives)  # same world, another view
    shots = [colonnade] * 4 + [other]
    frames = frame_loop.render_sequence(gl, shots, SIZE, "volumetric", FEW_STEPS, cuts={4})
    fresh = frame_loop.render(gl, other, SIZE, "volumetric", dict(FEW_STEPS, frame=4))
    assert_informative(fresh, "after the cut")
    np.testing.assert_array_equal(frames[-1]["volumetric"], fresh)


def test_a_moving_sun_starts_the_history_again(gl, colonnade):
    """The history holds the light of one sun (the manifest's light_history): on the frame
    after the sun moved, the temporal pass reads none, and its output is that frame alone,
    as after a cut; the next frame blends again."""
    turned = dataclasses.replace(colonnade, sun_direction=colonnade.sun_direction + np.array([0.05, 0.0, 0.0]))
    frames = frame_loop.render_sequence(gl, [colonnade] * 3 + [turned] * 2, SIZE, "volumetric", FEW_STEPS)
    fresh = frame_loop.render(gl, turned, SIZE, "volumetric", dict(FEW_STEPS, frame=3))
    assert_informative(fresh, "after the sun moved")
    np.testing.assert_array_equal(frames[3]["volumetric"], fresh)
    assert np.abs(frames[4]["volumetric"] - frames[4]["volumetric_frame"]).max() > 1e-3 * peak(fresh)


def test_temporal_off_passes_the_frame_through(gl, colonnade):
    """The shader's own pass-through, drawn (the planner makes the pass an identity and
    never draws it, so a sequence with the blend off cannot show it): with a valid
    history that differs everywhere, TEMPORAL off returns this frame exactly, and on
    blends the history in."""
    frames = frame_loop.render_sequence(gl, [colonnade] * 2, SIZE, "volumetric", FEW_STEPS)
    bindings = {"historyValid": 1}
    frame = frames[-1]["volumetric_frame"]
    history = frame[..., :3].max() - frame  # a history unlike the frame at every pixel
    history[..., 3] = 1.0
    inputs = {"volumetric_frame": frame, "history": history}
    values = gl.manifest.defaults("temporal")
    off = image_pass.run_image_pass(gl, "temporal", inputs, dict(values, temporal="off"), colonnade, bindings)
    on = image_pass.run_image_pass(gl, "temporal", inputs, dict(values, temporal="on"), colonnade, bindings)
    np.testing.assert_array_equal(off, frame)
    assert np.abs(on - frame).max() > 1e-3 * peak(frame), "with the blend on the history had no effect"
