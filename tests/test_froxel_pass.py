"""The froxel grid (froxel_scatter, froxel_integrate and the volumetric pass's lookup):
each pass against its same-inputs reference on every scene, homogeneous fog against the
closed form, a history that follows a moving camera, the grid's size checks, and the
skipping: no medium runs no grid pass, a grid nothing changed for is not drawn again."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from image_checks import assert_informative, peak
from support.scenes import shipped_scene
from test_skipping import Recording
from thresholds import (
    FROXEL_CLOSED_FORM_EVERYWHERE,
    FROXEL_CLOSED_FORM_LAYER,
    FROXEL_INTEGRATE_RELATIVE,
    FROXEL_LOOKUP_RELATIVE,
    FROXEL_SCATTER_RELATIVE,
    VOLUMETRIC_OUTLIER_PERCENT,
)

from py_reference import frame_loop, image_pass
from py_reference.errors import HarnessError
from py_reference.froxel_grid import atlas_size, check_grid
from py_reference.reference.lib.henyey_greenstein import henyey_greenstein
from py_reference.reference.lib.scene_through_fog import fog_transmittance
from py_reference.reference.raycast import view_directions

SIZE = (96, 54)
SMALL_GRID = {"integration": "froxel", "froxel_width": 24, "froxel_height": 14, "froxel_slices": 20}
HISTORY = {"integration": "froxel", "froxel_history": "on"}  # the grid's history, off by default
CONFIGS = {
    "jitter and history across a 30 cm step": {"froxel_history": "on"},
    "no jitter, noisy density, naive steps, no spot": {
        "jitter": "none",
        "noise_amount": 0.7,
        "step_integration": "naive",
        "spot_light": "off",
    },
    "the lights dimmed on their way in": {"sun_transmittance": "on"},
}


def moved(scene, dx, dy=0.0):
    return dataclasses.replace(scene, camera_position=scene.camera_position + np.array([dx, dy, 0.0]))


def channel_errors(shader, expected):
    """|shader - expected| per channel over that channel's peak; a channel that is zero in
    the reference must be zero in the shader too."""
    scale = np.abs(expected).max(axis=(0, 1))
    for c in np.flatnonzero(scale == 0):
        assert not np.abs(shader[..., c]).any(), f"channel {c} should be empty"
    return np.abs(shader - expected)[..., scale > 0] / scale[scale > 0]


@pytest.mark.parametrize("config", list(CONFIGS))
def test_each_pass_matches_its_reference(gl, ref, scene, config):
    values = dict(SMALL_GRID, **CONFIGS[config])
    shots = [scene, moved(scene, 0.3, 0.05)]
    frames = frame_loop.render_sequence(gl, shots, SIZE, "volumetric", values)
    slots = frames[-1]
    params = dict(gl.manifest.defaults("volumetric"), **values, frame=1)
    previous = {
        "previousViewMatrix": shots[0].view(),
        "previousProjectionMatrix": shots[0].projection(*SIZE),
        "historyValid": 1,
    }
    inputs = {k: slots[k] for k in ("sun_shadow", "spot_shadow") if k in slots}
    inputs["froxel_scattering_history"] = frames[0]["froxel_scattering"]
    expected = image_pass.run_image_pass(ref, "froxel_scatter", inputs, params, shots[1], previous, SIZE)
    assert expected.shape[1::-1] == atlas_size(24, 14, 20)
    assert_informative(expected[..., :1], "froxels' sunlight")
    error = channel_errors(slots["froxel_scattering"], expected).max(axis=-1)
    outliers = 100 * (error > FROXEL_SCATTER_RELATIVE).mean()
    assert outliers <= VOLUMETRIC_OUTLIER_PERCENT, f"scatter: {outliers:.2f}% of froxels off, worst {error.max():.3g}"

    grid = {"froxel_scattering": slots["froxel_scattering"]}
    expected = image_pass.run_image_pass(ref, "froxel_integrate", grid, params, shots[1], None, SIZE)
    worst = channel_errors(slots["froxel_integrated"], expected).max()
    assert worst <= FROXEL_INTEGRATE_RELATIVE, f"integrate: {worst:.3g} of peak"

    lookup = {k: slots[k] for k in ("depth", "march_depth", "froxel_integrated")}
    expected = image_pass.run_image_pass(ref, "volumetric", lookup, params, shots[1])
    assert_informative(expected, "froxel lookup")
    worst = channel_errors(slots["volumetric_raw"], expected).max()
    assert worst <= FROXEL_LOOKUP_RELATIVE, f"lookup: {worst:.3g} of peak"


@pytest.mark.parametrize(
    "case, above_eye, bound",
    [
        ("fog everywhere", 500.0, FROXEL_CLOSED_FORM_EVERYWHERE),
        ("layer top 3 m over the eye", 3.0, FROXEL_CLOSED_FORM_LAYER),
    ],
)
def test_homogeneous_fog_matches_the_closed_form(gl, open_sky, case, above_eye, bound):
    sigma_s, sigma_a, distance = np.array([0.02, 0.05, 0.1]), np.array([0.01, 0.0, 0.03]), 40.0
    top = open_sky.camera_position[1] + above_eye if above_eye < 100 else above_eye
    values = {
        "integration": "froxel",
        "sigma_s": sigma_s.tolist(),
        "sigma_a": sigma_a.tolist(),
        "height_falloff": 0.0,
        "noise_amount": 0.0,
        "jitter": "none",
        "max_distance": distance,
        "fog_top": top,
        "sun_transmittance": "off",  # the view ray's integral alone (the march's tests hold the sun's path)
    }
    width, height = 320, 180
    shader = frame_loop.render(gl, open_sky, (width, height), "volumetric", values).astype(np.float64)
    directions = view_directions(open_sky, width, height)
    params = dict(gl.manifest.defaults("volumetric"), **values)
    phase = henyey_greenstein(
        params["g"], open_sky.sun_direction, directions, gl.manifest.constants["HG_MAX_ANISOTROPY"]
    )[..., None]
    climb = directions[..., 1]
    with np.errstate(divide="ignore"):
        length = np.where(climb > 0, np.minimum(distance, (top - open_sky.camera_position[1]) / climb), distance)
    sigma_t = sigma_s + sigma_a
    closed = open_sky.sun_color * phase * sigma_s / sigma_t * -np.expm1(-sigma_t * length[..., None])
    error = np.abs(shader[..., :3] - closed) / closed.max()
    assert np.percentile(error, 99) <= bound, f"{case}: 99th percentile {np.percentile(error, 99):.3g} of peak"
    transmitted = np.exp(-sigma_t * length[..., None])  # per channel
    assert np.percentile(np.abs(fog_transmittance(shader, sigma_t) - transmitted), 99) <= bound


def test_history_follows_a_moving_camera(gl):
    """The colonnade, the camera sliding 5 mm a frame: the grid with its history (jittered,
    reprojected in the grid) against each frame's truth (the march of the same shadow maps,
    256 steps), closer than the same grid without history. Measured RMSE over frames 8-11
    (fractions of peak): 3.3e-3 with the history, 4.2e-3 without (0.79; 0.57 when
    FROXEL_HISTORY_MOTION was a whole froxel, not a twentieth); the benchmark measures 5 cm
    and 30 cm as well."""
    scene = shipped_scene("colonnade")
    size = (160, 90)
    shots = [moved(scene, 0.005 * i) for i in range(12)]
    truth = {
        i: frame_loop.render(
            gl,
            shots[i],
            size,
            "volumetric",
            {"steps": 256, "resolution": "full", "jitter": "none", "transmittance_cutoff": 0.0},
        )
        for i in range(8, 12)
    }

    def error(values):
        frames = frame_loop.render_sequence(gl, shots, size, "volumetric", dict(values, integration="froxel"))
        return float(
            np.mean(
                [np.sqrt(np.mean((frames[i]["volumetric"] - truth[i])[..., :3] ** 2)) / peak(truth[i]) for i in truth]
            )
        )

    with_history, without = error(HISTORY), error({"froxel_history": "off"})
    assert with_history < 0.9 * without, f"history {with_history:.3g}, none {without:.3g}"


def test_a_held_view_converges_with_the_history(gl):
    """32 jittered frames of a held view blended in the grid: nearer the truth than one
    frame without jitter (the froxels' centres alone). Measured RMSE: 8.7e-4 against
    3.0e-3 (0.29)."""
    scene = shipped_scene("colonnade")
    size = (160, 90)
    truth = frame_loop.render(
        gl,
        scene,
        size,
        "volumetric",
        {"steps": 256, "resolution": "full", "jitter": "none", "transmittance_cutoff": 0.0},
    )
    error = lambda image: float(np.sqrt(np.mean((image - truth)[..., :3] ** 2))) / peak(truth)  # noqa: E731
    held = frame_loop.render_sequence(gl, [scene] * 32, size, "volumetric", HISTORY)[-1]["volumetric"]
    centres = frame_loop.render(gl, scene, size, "volumetric", {"integration": "froxel", "jitter": "none"})
    assert error(held) < 0.7 * error(centres), (error(held), error(centres))


def test_a_grid_over_the_texture_limit_names_the_largest_that_fits(gl):
    values = dict(gl.manifest.defaults("volumetric"), froxel_width=256, froxel_height=144, froxel_slices=256)
    grid = gl.manifest.get_pass("froxel_scatter").grid
    check_grid(grid, values, 4096)  # 4096 x 2304: fits
    with pytest.raises(HarnessError) as error:
        check_grid(grid, values, 2048)
    message = str(error.value)
    assert "256x144x256 needs a 4096x2304 texture atlas" in message and "(2048)" in message
    assert "froxel_slices 64 at 256x144" in message and "128x72 columns at 256 slices" in message
    for fit in ((256, 144, 64), (128, 72, 256)):
        assert max(atlas_size(*fit)) <= 2048


def test_a_first_slice_beyond_the_far_end_is_refused(gl, scene):
    with pytest.raises(HarnessError, match="froxel_near .* must be less than max_distance"):
        frame_loop.render(
            gl, scene, (32, 18), "volumetric", {"integration": "froxel", "froxel_near": 20.0, "max_distance": 10.0}
        )


def test_no_medium_runs_no_grid_pass(gl, scene):
    recording = Recording(gl)
    out = frame_loop.render(
        recording, scene, (32, 18), "volumetric", {"integration": "froxel", "sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3}
    )
    assert not {"froxel_scatter", "froxel_integrate", "volumetric"} & set(recording.ran), recording.ran
    assert (out == np.float32([0, 0, 0, 0])).all()  # no light, no fog in the way


def test_the_per_pixel_history_and_upsample_stand_aside(gl, scene):
    """Under a froxel grid the lookup is at full resolution and its history is the grid's:
    the upsample and the temporal pass pass it on untouched."""
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, scene, (32, 18), "volumetric", dict(SMALL_GRID, resolution="half"))
    assert slots["volumetric_raw"].shape[:2] == (18, 32)
    assert slots["volumetric"] is slots["volumetric_raw"]
    assert "temporal" not in recording.ran and "volumetric_upsample" not in recording.ran


def test_a_grid_nothing_changed_for_is_not_drawn_again(gl):
    scene = shipped_scene("window_wall")
    still = dict(SMALL_GRID, jitter="none", froxel_history="off")
    for shots, values, drawn in (
        ([scene] * 3, still, 1),  # held, nothing moves: drawn once
        ([moved(scene, 0.1 * i) for i in range(3)], still, 3),  # the camera moves: every frame
        ([scene] * 3, dict(SMALL_GRID, froxel_history="off"), 3),  # the jitter moves with the frame
        ([scene] * 3, dict(SMALL_GRID, jitter="none", froxel_history="on"), 3),  # a history is blended in: it moves on
    ):
        recording = Recording(gl)
        frames = frame_loop.render_sequence(recording, shots, (32, 18), "volumetric", values)
        assert recording.ran.count("froxel_scatter") == drawn, (values, recording.ran)
        assert recording.ran.count("froxel_integrate") == drawn
        fresh = frame_loop.render(gl, shots[-1], (32, 18), "volumetric", dict(values, frame=2))
        if values.get("froxel_history") == "off":
            np.testing.assert_array_equal(frames[-1]["volumetric"], fresh)  # what is kept is what would be drawn


def test_a_held_view_approaches_the_ground_truth(gl):
    """Against the ground truth (exact shadow rays cast at the analytic primitives, 256
    midpoint steps; ground_truth.py), 32 frames of the default grid with its history on a
    held colonnade view come closer than 64 march steps per pixel at full resolution (the
    grid's shadow lookups are the same maps' texels). Measured RMSE (of peak): grid 2.3e-3,
    march 4.3e-3 (0.54)."""
    from py_reference.reference.ground_truth import ground_truth

    scene = shipped_scene("colonnade")
    size = (64, 36)
    params = dict(gl.manifest.defaults("volumetric"), jitter="none")
    truth = ground_truth(scene, size, params, gl.manifest.constants, steps=256)
    error = lambda image: float(np.sqrt(np.mean((image - truth)[..., :3] ** 2))) / peak(truth)  # noqa: E731
    grid = error(frame_loop.render_sequence(gl, [scene] * 32, size, "volumetric", HISTORY)[-1]["volumetric"])
    march = error(
        frame_loop.render(
            gl, scene, size, "volumetric", dict(integration="per_pixel", steps=64, resolution="full", jitter="none")
        )
    )
    assert grid < 0.8 * march, f"grid {grid:.3g}, march {march:.3g} of peak from the ground truth"
