"""Temporal accumulation: against its reference, toward the ground truth on a held
camera, and a camera cut that leaves no trace of the old view."""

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
    shots = [moved(colonnade, 0.0), moved(colonnade, 0.1)]
    frames = frame_loop.render_sequence(gl, shots, SIZE, "volumetric", FEW_STEPS)
    last, before = frames[-1], frames[0]
    bindings = {
        "previousViewMatrix": shots[0].view(),
        "previousProjectionMatrix": shots[0].projection(*SIZE),
        "historyValid": 1,
    }
    inputs = {"volumetric_frame": last["volumetric_frame"], "history": before["volumetric"], "depth": last["depth"]}
    expected = image_pass.run_image_pass(
        ref, "temporal", inputs, dict(gl.manifest.defaults("temporal"), temporal="on"), shots[1], bindings
    )
    assert_informative(expected, "temporal reference")
    # Reprojection, a bilinear history tap, clamp and blend in float32: measured 2.6e-6 of
    # the light's peak; the density integral in alpha against its own peak (metres).
    error = np.abs(last["volumetric"] - expected)
    assert error[..., :3].max() <= 1e-5 * peak(expected)
    assert error[..., 3].max() <= 1e-5 * np.abs(expected[..., 3]).max()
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


def test_accumulation_on_a_short_camera_path(gl, colonnade):
    """32 frames sliding 5 mm each: still well under one frame's error, though above the
    held camera's. Measured RMSE: 2.5e-2 one frame, 1.1e-2 accumulated. (Reprojecting
    in-scattered light by the surface depth is only approximate: shafts float in front
    of the surfaces; see the note on the issue.)"""
    shots = [moved(colonnade, 0.005 * (i - 31)) for i in range(32)]
    params = dict(gl.manifest.defaults("volumetric"), jitter="none", resolution="full")
    truth = ground_truth(shots[-1], SIZE, params, gl.manifest.constants, steps=256)
    error = lambda image: float(np.sqrt(((image - truth)[..., :3] ** 2).mean())) / peak(truth)  # noqa: E731
    frames = frame_loop.render_sequence(gl, shots, SIZE, "volumetric", FEW_STEPS)
    assert error(frames[-1]["volumetric"]) < 0.6 * error(frames[-1]["volumetric_frame"])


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
    bindings = {
        "previousViewMatrix": colonnade.view(),
        "previousProjectionMatrix": colonnade.projection(*SIZE),
        "historyValid": 1,
    }
    frame = frames[-1]["volumetric_frame"]
    history = frame[..., :3].max() - frame  # a history unlike the frame at every pixel
    history[..., 3] = 1.0
    inputs = {"volumetric_frame": frame, "history": history, "depth": frames[-1]["depth"]}
    values = gl.manifest.defaults("temporal")
    off = image_pass.run_image_pass(gl, "temporal", inputs, dict(values, temporal="off"), colonnade, bindings)
    on = image_pass.run_image_pass(gl, "temporal", inputs, dict(values, temporal="on"), colonnade, bindings)
    np.testing.assert_array_equal(off, frame)
    assert np.abs(on - frame).max() > 1e-3 * peak(frame), "with the blend on the history had no effect"
