"""Stress: every pass at the corners of its parameter ranges and a little beyond, at odd
and extreme sizes, with HDR inputs up to 1e4. Each output must be finite, non-negative,
within what its inputs allow, and still agree with the NumPy reference."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from image_checks import assert_close_to_peak
from support.scenes import SCENE_FILES
from synthetic import hdr_noise
from thresholds import RADIAL_BLUR_RELATIVE, SPANS_GRAZING_RELATIVE, SPANS_RELATIVE, VOLUMETRIC_RELATIVE

from py_reference import frame_loop, image_pass
from py_reference.reference.lib.scene_through_fog import fog_transmittance
from py_reference.reference.radial_blur import tap_weight_and_decay
from py_reference.scene_file import load_scene

HDR_PEAK = 1e4


def blur_bound(params, reference_samples, peak_in):
    """No pixel can exceed exposure * (sum of tap weights) * the brightest input texel."""
    weight, decay = tap_weight_and_decay(params, reference_samples)
    return params["exposure"] * weight * float(np.sum(decay ** np.arange(params["samples"]))) * peak_in


BLUR_CORNERS = [
    {"decay": 0.0},
    {"decay": 1.0},
    {"density": 0.0},
    {"density": 2.0},
    {"density": 2.5},
    {"samples": 1},
    {"samples": 4096},
    {"weight": 0.0},
    {"weight": 4.0},
    {"exposure": 0.0},
    {"exposure": 4.0},
    {"light_uv": [-8.0, 8.0]},
    {"light_uv": [0.0, 0.0]},
    {"light_uv": [1.0, 1.0]},
    {"light_uv": [0.5, 0.5], "density": 1.0},
]


@pytest.mark.parametrize("mode", ["classic", "invariant"])
@pytest.mark.parametrize("corner", BLUR_CORNERS, ids=lambda c: ",".join(f"{k}={v}" for k, v in c.items()))
def test_radial_blur_at_the_corners(gl, ref, mode, corner):
    image = hdr_noise(21, size=(40, 23), peak=HDR_PEAK)
    params = dict(gl.manifest.defaults("radial_blur"), mode=mode, rays_resolution="full", **corner)
    shader = gl.run_image("radial_blur", {"occlusion": image}, params)  # past the manifest's range on purpose
    assert np.isfinite(shader).all() and (shader[..., :3] >= 0).all()
    bound = blur_bound(params, gl.manifest.constants["REFERENCE_SAMPLES"], HDR_PEAK)
    assert shader[..., :3].max() <= bound * (1 + 1e-5) + 1e-30
    expected = ref.run_image("radial_blur", {"occlusion": image}, params)
    if np.abs(expected[..., :3]).max() == 0:
        assert shader[..., :3].max() == 0
    else:
        assert_close_to_peak(shader, expected, RADIAL_BLUR_RELATIVE, f"stress/blur-{mode}-{corner}")


def test_rays_fall_as_decay_falls(gl):
    image = hdr_noise(22, size=(40, 23), peak=100.0)
    totals = [
        gl.run_image(
            "radial_blur",
            {"occlusion": image},
            dict(gl.manifest.defaults("radial_blur"), decay=d, rays_resolution="full"),
        )[..., :3].sum()
        for d in (0.0, 0.5, 0.9, 0.99, 1.0)
    ]
    assert all(a < b for a, b in zip(totals, totals[1:])), totals


@pytest.mark.parametrize("size", [(1, 1), (3, 7), (4096, 16), (1024, 1024)])
def test_every_stage_at_extreme_sizes(gl, size):
    scene = load_scene(SCENE_FILES[0])
    slots = frame_loop.render_slots(gl, scene, size, "composite", {"method": "both", "steps": 8, "samples": 16})
    for slot, image in slots.items():
        assert np.isfinite(image).all(), f"{slot} at {size}"
        assert (image[..., :3] >= 0).all(), f"{slot} at {size}"
    assert slots["composite"].shape[:2] == size[::-1]


FOG_INPUTS = ("depth", "march_depth", "sun_shadow", "sun_shadow_tiles", "spot_shadow")  # the march's maps


@pytest.mark.parametrize("sigma", [0.0, 1e-9, 1e-6, 1.0, 1e3])
@pytest.mark.parametrize("steps", [1, 7, 1024])
def test_march_at_extreme_extinction(gl, ref, open_sky, sigma, steps):
    """sigma_t from none to opaque (1e3 /m is past the manifest's range) and 1 to 1024
    steps: light finite, non-negative, never above sigma_s / sigma_t * E * p_max;
    transmittance in [0, 1]; the reference agrees."""
    overrides = {
        "integration": "per_pixel",
        "sigma_s": [sigma] * 3,
        "sigma_a": [sigma / 2] * 3,
        "steps": steps,
        "height_falloff": 0.0,
        "resolution": "full",
        "jitter": "none",
    }
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    size = (24, 14)
    depth = frame_loop.render(gl, open_sky, size, "depth", {})
    inputs = {"depth": depth, "march_depth": depth, "sun_shadow": image_pass.black(1, 1)}  # full resolution
    inputs["spot_shadow"] = image_pass.black(1, 1)
    shader = image_pass.run_image_pass(gl, "volumetric", inputs, params, open_sky)
    expected = image_pass.run_image_pass(ref, "volumetric", inputs, params, open_sky)
    assert np.isfinite(shader).all() and (shader >= 0).all()
    extinction = np.add(params["sigma_s"], params["sigma_a"])
    behind, expected_behind = fog_transmittance(shader, extinction), fog_transmittance(expected, extinction)
    assert (behind <= 1).all()
    g = params["g"]
    p_max = (1 - g * g) / (4 * np.pi * (1 - abs(g)) ** 3)
    if sigma > 0:
        assert shader[..., :3].max() <= float(open_sky.sun_color.max()) * p_max / 1.5 * (1 + 1e-5)
    scale = max(float(np.abs(expected[..., :3]).max()), 1e-30)
    # A float32 running sum of `steps` terms: up to 2 ulps per term (measured 4e-5 of the
    # value at 1024 steps and sigma 1e-9).
    relative = max(VOLUMETRIC_RELATIVE, 2 * steps * 2.0**-24)
    assert np.abs(shader - expected)[..., :3].max() <= relative * scale
    # The density integral (alpha) is the same float32 running sum, and the transmittance
    # exp(-extinction x that sum): a few ulps at any step count. (As a running product it
    # was 6e-5 off at 1024 steps; the stress suite found that.)
    assert np.abs(shader - expected)[..., 3].max() <= relative * max(float(expected[..., 3].max()), 1e-30)
    assert np.abs(behind - expected_behind).max() <= 1e-6


def test_sun_behind_the_camera_throws_no_rays(gl, tmp_path):
    """The projected position of a sun behind the camera lies on the opposite side of the
    screen; blurring toward it would draw rays there. Screen space must add nothing."""
    raw = json.loads(SCENE_FILES[0].read_text())
    raw["camera"]["position"], raw["camera"]["target"] = [0.0, 2.0, -2.0], [0.0, 2.0, 6.0]
    path = tmp_path / "turned.json"
    path.write_text(json.dumps(raw))
    scene = load_scene(path)
    assert scene.light_uv(64, 36)[1] <= 0
    slots = frame_loop.render_slots(gl, scene, (64, 36), "composite", {"method": "screen"})
    assert (slots["rays"][..., :3] == 0).all()
    np.testing.assert_array_equal(slots["composite"][..., :3], slots["scene"][..., :3])


def test_sun_in_the_camera_plane(gl):
    """A sun at right angles to the view projects with clip w = 0 (at the camera, in
    screen terms): no division by zero, no rays, and the rest of the frame intact."""
    scene = load_scene(SCENE_FILES[0])
    right = scene.camera_to_world()[:3, 0]
    edge = dataclasses.replace(scene, sun_direction=right / np.linalg.norm(right))
    assert abs(edge.light_uv(64, 36)[1]) < 1e-12
    slots = frame_loop.render_slots(gl, edge, (64, 36), "composite", {"method": "both", "steps": 8})
    for slot, image in slots.items():
        assert np.isfinite(image).all(), slot
    assert not slots["rays"][..., :3].any()


SPANS_SUNS = {
    "overhead": [0.0, 1.0, 0.0],  # the map looks straight down: view rays cross it slowly
    "along the map's axes": [1.0, 1.0, 0.0],
    "grazing the horizon": [1.0, 1e-4, -1.0],
    "on the horizon": [1.0, 0.0, -1.0],  # its light dimmed through an endless layer: none
}


@pytest.mark.parametrize("sun", list(SPANS_SUNS))
@pytest.mark.parametrize("sun_transmittance", ["off", "on"])
def test_the_sun_in_spans_at_extreme_suns(gl, ref, sun, sun_transmittance):
    """The span walk where its rates are near zero (a ray that crosses the map slowly, or
    along a row of its texels) and the closed form where the sun's path has no end: every
    pixel finite and non-negative, the walk within its bound (it ends: the pass returns),
    and the light the reference's, whose walk is the same in float64."""
    scene = load_scene(SCENE_FILES[0])
    scene = dataclasses.replace(scene, sun_direction=np.array(SPANS_SUNS[sun]) / np.linalg.norm(SPANS_SUNS[sun]))
    overrides = dict(integration="spans", spot_light="off", resolution="full", sun_transmittance=sun_transmittance)
    slots = frame_loop.render_slots(gl, scene, (48, 27), "volumetric", overrides)
    shader = slots["volumetric_raw"]
    assert np.isfinite(shader).all() and (shader >= 0).all()
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    inputs = {k: slots[k] for k in FOG_INPUTS if k in slots}
    expected = image_pass.run_image_pass(ref, "volumetric", inputs, params, scene)
    peak = float(np.abs(expected[..., :3]).max())
    if peak == 0:
        assert not shader[..., :3].any()
    else:
        grazing = sun == "grazing the horizon" and sun_transmittance == "on"  # tau0 + rate du cancels
        bound = SPANS_GRAZING_RELATIVE if grazing else SPANS_RELATIVE
        assert np.abs(shader - expected)[..., :3].max() <= bound * peak
    extinction = np.add(params["sigma_s"], params["sigma_a"])
    behind = fog_transmittance(shader, extinction) - fog_transmittance(expected, extinction)
    assert np.abs(behind).max() <= 1e-5  # exp of a closed form, as test_volumetric_spans


def test_the_sun_in_spans_with_a_channel_of_no_fog(gl, ref):
    """sigma_t zero in one channel (green: neither scattered nor dimmed): the closed form's
    rate is 0 there, where it takes its series, never 0/0."""
    scene = load_scene(SCENE_FILES[0])
    overrides = {
        "integration": "spans",
        "resolution": "full",
        "sigma_s": [0.02, 0.0, 0.05],
        "sigma_a": [0.01, 0.0, 0.0],
        "sun_transmittance": "on",
    }
    slots = frame_loop.render_slots(gl, scene, (48, 27), "volumetric", overrides)
    shader = slots["volumetric_raw"]
    assert np.isfinite(shader).all() and (shader >= 0).all()
    assert not shader[..., 1].any() and shader[..., 0].max() > 0
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    inputs = {k: slots[k] for k in FOG_INPUTS if k in slots}
    expected = image_pass.run_image_pass(ref, "volumetric", inputs, params, scene)
    assert np.abs(shader - expected)[..., :3].max() <= SPANS_RELATIVE * float(expected[..., :3].max())
