"""Volumetric pass (ray-marched single scattering): against its same-inputs reference on
every scene, against the closed form of homogeneous fog, against the ground truth with
the sun behind the camera, and the phase function's normalisation in GLSL.

The article's equations these tests hold the shaders to: index.html#eq-vre (the volume
rendering equation), #eq-step-integral and #eq-march-order (the step's integral and the
march's order), #eq-beer-lambert (homogeneous fog's closed form) and
#eq-henyey-greenstein (the phase function)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from glsl_eval import evaluate_glsl
from image_checks import assert_informative, peak
from support.scenes import SCENE_FILES, scene_file, shipped_scene
from support.uniform_fog import SIGMA_A, SIGMA_S, closed_form, uniform_layer
from thresholds import (
    CLOSED_FORM_RELATIVE,
    GROUND_TRUTH_RMSE,
    PHASE_NORMALISATION,
    STEP_INTEGRAL_DIMMED_RELATIVE,
    STEP_INTEGRAL_RELATIVE,
    VOLUMETRIC_OUTLIER_PERCENT,
    VOLUMETRIC_OUTLIER_STEPS,
    VOLUMETRIC_RELATIVE,
)

from py_reference import frame_loop, image_pass
from py_reference.reference.ground_truth import ground_truth
from py_reference.reference.lib.henyey_greenstein import henyey_greenstein
from py_reference.reference.lib.scene_through_fog import fog_transmittance
from py_reference.reference.lib.step_integral import step_integral
from py_reference.reference.lib.step_integral_dimmed import step_integral_dimmed
from py_reference.scene_file import load_scene

SIZE = (96, 54)
SLOTS = ("depth", "march_depth", "sun_shadow", "sun_shadow_tiles", "spot_shadow")
MARCH = {"integration": "per_pixel"}  # the default is the sun in spans
CONFIGS = {
    "sun+spot, half resolution": {**MARCH},
    "sun only, noisy, no jitter, full resolution": {
        **MARCH,
        "spot_light": "off",
        "noise_amount": 0.8,
        "jitter": "none",
        "resolution": "full",
    },
    "7 steps, frame 3": {**MARCH, "steps": 7, "frame": 3},
    "7 steps, naive step integration": {**MARCH, "steps": 7, "step_integration": "naive", "resolution": "full"},
    "ground fog below the eye": {**MARCH, "fog_top": 1.0, "resolution": "full"},  # rays that climb are not marched
    "lights dimmed on their way in": {**MARCH, "sun_transmittance": "on"},
    "lights dimmed, 7 naive steps": {**MARCH, "sun_transmittance": "on", "steps": 7, "step_integration": "naive"},
    # The spans' march (test_volumetric_spans.py holds the sun's exact part closer).
    "sun in spans, spot marched": {"integration": "spans"},
    "spans with noise: all marched": {"integration": "spans", "noise_amount": 0.8, "spot_light": "off"},
}
FULL = {**MARCH, "resolution": "full"}  # for the tests of the march itself


def volumetric_params(gl, overrides):
    return dict(gl.manifest.defaults("volumetric"), **overrides)


@pytest.mark.parametrize("config", list(CONFIGS))
def test_matches_same_inputs_reference(gl, ref, scene, config):
    overrides = CONFIGS[config]
    slots = frame_loop.render_slots(gl, scene, SIZE, "volumetric", overrides)
    params = volumetric_params(gl, overrides)
    expected = image_pass.run_image_pass(ref, "volumetric", {k: slots[k] for k in SLOTS if k in slots}, params, scene)
    shader = slots["volumetric_raw"]
    assert_informative(expected, "reference in-scattering")
    error = np.abs(shader - expected)[..., :3].max(axis=-1) / peak(expected)
    outliers = 100 * (error > VOLUMETRIC_RELATIVE).mean()
    assert outliers <= VOLUMETRIC_OUTLIER_PERCENT, f"{outliers:.2f}% of pixels off by more than {VOLUMETRIC_RELATIVE}"
    assert error.max() <= VOLUMETRIC_OUTLIER_STEPS / params["steps"], f"worst {error.max():.3g} of peak"
    # What lies behind, per channel, from the density integrals (alpha): float32 sums of
    # `steps` terms against float64, measured 1e-6 at most.
    extinction = np.add(params["sigma_s"], params["sigma_a"])
    behind = np.abs(fog_transmittance(shader, extinction) - fog_transmittance(expected, extinction))
    assert behind.max() <= 1e-5


def test_spot_light_adds_light(gl):
    lit = [s for s in map(load_scene, SCENE_FILES) if s.spot is not None]
    assert lit, "no shipped scene has a spot light"
    for scene in lit:
        on = frame_loop.render(gl, scene, SIZE, "volumetric", FULL)
        off = frame_loop.render(gl, scene, SIZE, "volumetric", dict(FULL, spot_light="off"))
        assert (on[..., :3] - off[..., :3]).max() > 0.05 * peak(on)
        assert (on[..., :3] >= off[..., :3] - 1e-6).all()


@pytest.mark.parametrize("steps", [1, 3, 64, 1000])
def test_homogeneous_fog_matches_the_closed_form(gl, open_sky, steps):
    """A uniform fog layer with its top a few metres above the eye: rays that climb leave
    it early, so the closed form's path length is each ray's own (the layer clip)."""
    # the view ray's integral alone; the sun's path: the test below
    size = (48, 27)
    overrides = uniform_layer(open_sky, steps, "off")
    shader = frame_loop.render(gl, open_sky, size, "volumetric", overrides).astype(np.float64)
    params = volumetric_params(gl, overrides)
    closed = closed_form(open_sky, size, params["g"], gl.manifest.constants["HG_MAX_ANISOTROPY"], dimmed=False)
    assert closed.cut_short > 0.2, "the layer's top should cut some rays short"
    np.testing.assert_allclose(shader[..., :3], closed.inscattered, rtol=CLOSED_FORM_RELATIVE, atol=0)
    # Coloured fog: each channel dimmed by its own extinction (Done-when: "what lies behind
    # the fog tinted per channel").
    behind = fog_transmittance(shader, SIGMA_S + SIGMA_A)
    np.testing.assert_allclose(behind, closed.transmittance, rtol=CLOSED_FORM_RELATIVE)
    assert np.ptp(behind, axis=-1).max() > 0.1, "the channels should be dimmed differently"


@pytest.mark.parametrize("steps", [1, 3, 64])
def test_the_suns_dimmed_light_matches_the_closed_form_at_any_step_count(gl, open_sky, steps):
    """sun_transmittance on, a uniform layer with its top above the eye (support/uniform_fog.py
    has the closed form). The march's step integral uses the depths' joint rate
    (lib/step_integral_dimmed.glsl), so even one step is exact: the article's light
    arriving (index.html#eq-light-in, with T_sun), within the same 0.1 %."""
    size = (48, 27)
    overrides = uniform_layer(open_sky, steps, "on")
    shader = frame_loop.render(gl, open_sky, size, "volumetric", overrides).astype(np.float64)
    params = volumetric_params(gl, overrides)
    to_sun = open_sky.sun_direction / np.linalg.norm(open_sky.sun_direction)
    assert 0.05 < to_sun[1] < 0.9, "the test needs a sun well above the horizon"
    closed = closed_form(open_sky, size, params["g"], gl.manifest.constants["HG_MAX_ANISOTROPY"], dimmed=True)
    undimmed = frame_loop.render(gl, open_sky, size, "volumetric", dict(overrides, sun_transmittance="off"))
    assert (shader[..., :3] < 0.9 * undimmed[..., :3]).all(), "the sun's light should arrive dimmed"
    np.testing.assert_allclose(shader[..., :3], closed.inscattered, rtol=CLOSED_FORM_RELATIVE, atol=0)
    np.testing.assert_array_equal(shader[..., 3], undimmed[..., 3])  # what lies behind is dimmed the same


def test_the_spots_light_is_dimmed_along_its_segment(gl):
    """sun_transmittance on dims the spot's light by its segment's optical depth. In a
    uniform layer every point the spot lights is within D = |eye - spot| + max_distance
    of it, so its share of the light (spot on less spot off) is between exp(-sigma_t D)
    and 1 of the undimmed share, and below it wherever the spot lights the fog. (The
    segment's depth itself is held to a quadrature in test_fog_optical_depth.py.)"""
    lit = next(s for s in map(load_scene, SCENE_FILES) if s.spot is not None)
    sigma, distance = 0.08, 60.0
    overrides = dict(
        FULL, sigma_s=[sigma] * 3, sigma_a=[0.0] * 3, height_falloff=0.0, fog_top=500.0, jitter="none", steps=128
    )
    overrides["max_distance"] = distance

    def spot_share(transmittance):
        values = dict(overrides, sun_transmittance=transmittance)
        on = frame_loop.render(gl, lit, SIZE, "volumetric", values)[..., :3].astype(np.float64)
        return on - frame_loop.render(gl, lit, SIZE, "volumetric", dict(values, spot_light="off"))[..., :3]

    dimmed, undimmed = spot_share("on"), spot_share("off")
    lit_by_spot = undimmed.max(axis=-1) > 0.05 * peak(undimmed)
    assert lit_by_spot.mean() > 0.01, "the spot should light some of the view"
    ratio = dimmed[lit_by_spot] / undimmed[lit_by_spot]
    farthest = np.linalg.norm(np.asarray(lit.camera_position) - np.asarray(lit.spot.position)) + distance
    assert ratio.max() < 1 - 1e-3, f"the spot's light arrives undimmed somewhere (ratio {ratio.max():.6f})"
    assert ratio.min() > np.exp(-sigma * farthest), f"dimmed past any segment in view (ratio {ratio.min():.3g})"


def test_naive_step_integration_overestimates_as_predicted(gl, open_sky):
    """Light at the sample times the step, dimmed by the transmittance at the step's
    start: each step adds S T(t0) dt where the exact integral is S T(t0) (1 - e^-x) / sigma.
    In uniform fog every step is off by the same factor x / (1 - e^-x) - 1 ~ x / 2, so
    the whole ray is too bright by about tau / (2n) (BRIEF section 3)."""
    sigma, distance, steps = 0.1, 40.0, 8
    overrides = {
        **FULL,
        "steps": steps,
        "sigma_s": [sigma] * 3,
        "sigma_a": [0.0] * 3,
        "height_falloff": 0.0,
        "noise_amount": 0.0,
        "jitter": "none",
        "transmittance_cutoff": 0.0,
        "max_distance": distance,
        "fog_top": 500.0,
        "sun_transmittance": "off",  # the prediction is the view ray's alone
    }
    analytic = frame_loop.render(gl, open_sky, (16, 9), "volumetric", overrides).astype(np.float64)
    naive = frame_loop.render(gl, open_sky, (16, 9), "volumetric", dict(overrides, step_integration="naive"))
    x = sigma * distance / steps
    per_step = x / -np.expm1(-x) - 1
    ratio = naive[..., :3] / analytic[..., :3] - 1
    np.testing.assert_allclose(ratio, per_step, rtol=1e-3, atol=1e-5)
    np.testing.assert_array_equal(naive[..., 3], analytic[..., 3])  # the transmittance is the same


@pytest.mark.parametrize("sigma", [1e-9, 1e-6])
def test_thin_fog_keeps_its_digits(gl, open_sky, sigma):
    """sigma_t * step -> 0: the series takes over where (1 - exp(-x)) / sigma loses all."""
    overrides = {
        **FULL,
        "steps": 64,
        "sigma_s": [sigma] * 3,
        "sigma_a": [0.0] * 3,
        "height_falloff": 0.0,
        "jitter": "none",
        "max_distance": 50.0,
        "fog_top": 500.0,
        "sun_transmittance": "off",  # first order in the view ray's path alone
    }  # no ray leaves the layer
    shader = frame_loop.render(gl, open_sky, (16, 9), "volumetric", overrides).astype(np.float64)
    from py_reference.reference.raycast import view_directions

    phase = henyey_greenstein(
        volumetric_params(gl, {})["g"],
        open_sky.sun_direction,
        view_directions(open_sky, 16, 9),
        gl.manifest.constants["HG_MAX_ANISOTROPY"],
    )[..., None]
    first_order = open_sky.sun_color * phase * sigma * 50.0
    np.testing.assert_allclose(shader[..., :3], first_order, rtol=CLOSED_FORM_RELATIVE)


def phase_in_glsl(gl, g_values, theta) -> np.ndarray:
    """lib/henyey_greenstein.glsl evaluated by the GL driver for each g and each angle
    theta between a = +z and b = (sin theta, 0, cos theta), vectors made in float64."""
    g_grid, t_grid = np.meshgrid(np.asarray(g_values, np.float64), np.asarray(theta, np.float64), indexing="ij")
    data = np.zeros(g_grid.shape + (4,), np.float32)
    data[..., 0], data[..., 1], data[..., 2] = g_grid, np.sin(t_grid), np.cos(t_grid)
    return evaluate_glsl(
        gl, "lib/henyey_greenstein.glsl", "henyeyGreenstein(q.x, vec3(0.0, 0.0, 1.0), vec3(q.y, 0.0, q.z))", data
    )


def test_step_integral_keeps_its_digits_for_any_optical_depth(gl):
    """(1 - exp(-x)) / sigma in float32 cancels for small x = sigma dt (6e-5 relative at
    x = 1e-3, where a ground fog's steps live); the series must cover that range."""
    x = np.geomspace(1e-9, 50.0, 4000).astype(np.float32)
    dt = np.float32(0.25)
    data = np.zeros((1, len(x), 4), np.float32)
    data[..., 0], data[..., 1] = x / dt, dt
    shader = evaluate_glsl(gl, "lib/step_integral.glsl", "stepIntegral(vec3(q.x), q.y).r", data)[0].astype(np.float64)
    sigma = data[0, :, 0].astype(np.float64)
    exact = step_integral(sigma, float(dt))
    relative = np.abs(shader / exact - 1)
    assert relative.max() <= STEP_INTEGRAL_RELATIVE, f"{relative.max():.3g} at x = {x[relative.argmax()]:.3g}"


@pytest.mark.parametrize("tau0", [0.0, 0.5, 3.0])
def test_dimmed_step_integral_keeps_its_digits_for_either_sign(gl, tau0):
    """lib/step_integral_dimmed.glsl against its float64 twin, for rates of either sign
    (a ray climbing toward the sun faster than its light descends gains light along the
    step) and sun depths where the step starts: the series below |x| = 0.1, one exponent
    each above it. Its error is stepIntegral's plus exp(-tau0)'s, a few ulps of tau0."""
    magnitude = np.geomspace(1e-9, 20.0, 2000)
    x = np.concatenate([-magnitude[::-1], magnitude]).astype(np.float32)
    dt = np.float32(0.25)
    data = np.zeros((1, len(x), 4), np.float32)
    data[..., 0], data[..., 1], data[..., 2] = x / dt, dt, tau0
    shader = evaluate_glsl(
        gl, "lib/step_integral_dimmed.glsl", "stepIntegralDimmed(vec3(q.x), q.y, vec3(q.z)).r", data
    )[0].astype(np.float64)
    rate = data[0, :, 0].astype(np.float64)
    exact = step_integral_dimmed(rate, float(dt), np.float64(np.float32(tau0)))
    relative = np.abs(shader / exact - 1)
    assert relative.max() <= STEP_INTEGRAL_DIMMED_RELATIVE, f"{relative.max():.3g} at x = {x[relative.argmax()]:.3g}"


def test_phase_function_integrates_to_one(gl):
    """2 pi times the integral of p(theta) sin(theta) over [0, pi], on angles log-spaced
    toward both ends, where the lobes of |g| -> 1 live."""
    near = np.geomspace(1e-7, np.pi / 2, 3000)
    theta = np.unique(np.concatenate([[0.0], near, np.pi - near, [np.pi]]))
    g_values = [-0.999, -0.99, -0.9, -0.5, 0.0, 0.3, 0.9, 0.99, 0.999]
    values = phase_in_glsl(gl, g_values, theta).astype(np.float64)
    for g, row in zip(g_values, values):
        total = 2 * np.pi * np.trapezoid(row * np.sin(theta), theta)
        assert abs(total - 1) <= PHASE_NORMALISATION, f"g = {g}: integrates to {total!r}"


def test_phase_function_is_finite_at_the_extremes(gl):
    g_values = [-1.0, -0.9999, -0.99, 0.0, 0.99, 0.9999, 1.0]
    theta = [0.0, 1e-6, np.pi / 2, np.pi - 1e-6, np.pi]
    values = phase_in_glsl(gl, g_values, theta)
    assert np.isfinite(values).all() and (values >= 0).all(), values
    # Forward peak at g = 0.9999 and the mirrored backward one at g = -0.9999, against float64.
    a, b = np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, 1.0])
    expected = henyey_greenstein(0.9999, a, b, 0.9999)
    assert abs(values[5, 0] / expected - 1) < 1e-3
    assert abs(values[1, 4] / expected - 1) < 1e-3


def turned(tmp_path, edit) -> object:
    raw = json.loads(scene_file("window_wall").read_text())
    edit(raw)
    path = tmp_path / "turned.json"
    path.write_text(json.dumps(raw))
    return load_scene(path)


@pytest.mark.parametrize("where", ["behind the camera", "outside the frame"])
def test_off_screen_sun_still_lights_the_fog(gl, tmp_path, where):
    """Ray marching lights the fog where the ground truth says it is lit, with the sun
    behind the camera or beside the frame; the screen-space method adds nothing there."""

    def edit(raw):
        cam = raw["camera"]
        if where == "behind the camera":
            cam["position"], cam["target"] = [0.0, 2.0, -2.0], [0.0, 2.0, 6.0]  # back to the windows
        else:
            cam["position"], cam["target"] = [0.0, 2.0, 3.0], [6.0, 2.0, -1.0]  # the sun left of the frame
        raw.pop("spot_lights", None)

    scene = turned(tmp_path, edit)
    size = (48, 27)
    uv, w = scene.light_uv(*size)
    assert (w <= 0) if where == "behind the camera" else (w > 0 and not ((0 <= uv) & (uv <= 1)).all())
    # Enough steps that what remains is the shadow map's and the tessellation's error.
    params = volumetric_params(gl, {**FULL, "jitter": "none", "steps": 256})
    slots = frame_loop.render_slots(
        gl, scene, size, "composite", {**FULL, "method": "both", "jitter": "none", "steps": 256}
    )
    truth = ground_truth(scene, size, params, gl.manifest.constants, steps=256)
    assert_informative(truth, "ground truth")
    rmse = float(np.sqrt(((slots["volumetric"] - truth)[..., :3] ** 2).mean())) / peak(truth)
    assert rmse <= GROUND_TRUTH_RMSE, f"{rmse:.3g} of peak from the ground truth"
    if where == "behind the camera":
        assert (slots["rays"][..., :3] == 0).all(), "screen space should add nothing"


def test_more_steps_approach_the_ground_truth(gl):
    scene = shipped_scene("colonnade")
    size = (48, 27)
    truth = ground_truth(scene, size, volumetric_params(gl, {"jitter": "none"}), gl.manifest.constants, steps=256)
    errors = []
    for steps in (8, 64):
        shader = frame_loop.render(gl, scene, size, "volumetric", {**FULL, "steps": steps, "jitter": "none"})
        errors.append(float(np.sqrt(((shader - truth)[..., :3] ** 2).mean())))
    assert errors[1] < 0.7 * errors[0], errors


def test_early_termination_skips_only_what_cannot_be_seen(gl, scene):
    """Past the point where transmittance T_c < cutoff, the rest of the ray adds at most
    T_c * sigma_s / sigma_t * E_sun * p(theta): the bound, per pixel, on what stopping costs."""
    from py_reference.reference.raycast import view_directions

    thick = {
        **FULL,
        "sigma_s": [0.3] * 3,
        "sigma_a": [0.1] * 3,
        "height_falloff": 0.0,
        "spot_light": "off",
        "jitter": "none",
    }
    size = (48, 27)
    full = frame_loop.render(gl, scene, size, "volumetric", dict(thick, transmittance_cutoff=0.0))
    cut = frame_loop.render(gl, scene, size, "volumetric", dict(thick, transmittance_cutoff=0.01))
    phase = henyey_greenstein(
        volumetric_params(gl, {})["g"],
        scene.sun_direction,
        view_directions(scene, *size),
        gl.manifest.constants["HG_MAX_ANISOTROPY"],
    )[..., None]
    bound = 0.01 * 0.3 / 0.4 * scene.sun_color * phase
    assert_informative(full, "thick fog")
    assert (np.abs(full - cut)[..., :3] <= bound * (1 + 1e-5) + 1e-7).all()
    assert (np.abs(full - cut)[..., :3] > 0).any(), "the cutoff never fired: the test proves nothing"


def test_upsample_matches_reference(gl, ref, scene):
    slots = frame_loop.render_slots(gl, scene, (97, 55), "volumetric", {})  # odd: edge blocks clamp
    fog = {k: gl.manifest.defaults("volumetric")[k] for k in ("integration", "resolution", "epipolar_slice_gap")}
    for mode in ("bilateral", "bilinear"):
        inputs = {k: slots[k] for k in ("depth", "march_depth", "volumetric_raw")}
        values = dict(fog, upsample=mode)
        shader = image_pass.run_image_pass(gl, "volumetric_upsample", inputs, values, scene)
        expected = image_pass.run_image_pass(ref, "volumetric_upsample", inputs, values, scene)
        assert_informative(expected, "upsampled")
        # Weights are float32 exp() of the same depths: the light (measured 1.3e-7 of its
        # peak) and the density integral in alpha (its own peak: metres, not a fraction)
        # each within 1e-5 of their peaks.
        for part in (slice(0, 3), slice(3, 4)):
            error = np.abs(shader - expected)[..., part].max(axis=-1) / np.abs(expected[..., part]).max()
            assert error.max() <= 1e-5, f"{mode}, channels {part}: {error.max():.3g}"


def test_bilateral_upsample_keeps_fog_off_foreground_edges(gl, scene):
    """Against the full-resolution march, on pixels next to a depth edge, the bilateral
    upsample is closer than plain bilinear."""
    size = (160, 90)
    common = {"jitter": "none", "steps": 48}
    full = frame_loop.render_slots(gl, scene, size, "volumetric", {**common, "resolution": "full"})
    depth = full["depth"][..., 0]
    padded = np.pad(np.where(depth > 0, depth, 1e6), 1, mode="edge")
    ratio = np.ones_like(depth)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            ratio = np.maximum(
                ratio, padded[1 + dy : 1 + dy + depth.shape[0], 1 + dx : 1 + dx + depth.shape[1]] / padded[1:-1, 1:-1]
            )
    edges = ratio > 1.3
    assert edges.mean() > 0.01
    errors = {}
    for mode in ("bilateral", "bilinear"):
        half = frame_loop.render(gl, scene, size, "volumetric", {**common, "upsample": mode, "resolution": "half"})
        errors[mode] = float(np.sqrt(((half - full["volumetric"])[..., :3][edges] ** 2).mean()))
    assert errors["bilateral"] < errors["bilinear"], errors


def test_steps_view_shows_early_termination(gl, ref, scene):
    thick = {**FULL, "sigma_s": [0.3] * 3, "sigma_a": [0.1] * 3, "height_falloff": 0.0, "march_view": "steps"}
    slots = frame_loop.render_slots(gl, scene, (48, 27), "volumetric", thick)
    shader = slots["volumetric_raw"]
    expected = image_pass.run_image_pass(
        ref, "volumetric", {k: slots[k] for k in SLOTS if k in slots}, volumetric_params(gl, thick), scene
    )
    assert_informative(shader, "steps taken")
    assert shader[..., :3].min() < 0.5 and shader[..., :3].max() == 1.0  # some rays stop early, some do not
    # Counts of whole steps agree except where a step's transmittance sits at the cutoff.
    assert (np.abs(shader - expected)[..., :3] > 1.5 / 64).mean() < 0.01
