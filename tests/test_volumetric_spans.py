"""The sun in spans (the volumetric pass with integration spans): its light exact over
each span of a ray that the sun's shadow map lights or shadows throughout
(lib/sun_spans.glsl, the walk of lib/shadow_walk.glsl). Against its same-inputs reference
on every scene, against homogeneous fog's closed form with the sun's light undimmed and
dimmed, and the march converging on it as its steps grow. The article's equation these
tests hold the shader to: index.html#eq-sun-span."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_informative, peak
from support.scenes import shipped_scene
from support.uniform_fog import SIGMA_A, SIGMA_S, closed_form, uniform_layer
from thresholds import SPANS_CLOSED_FORM_P99, SPANS_RELATIVE, SPANS_WALKED_TEXELS

from py_reference import frame_loop, image_pass
from py_reference.reference.lib.scene_through_fog import fog_transmittance

SIZE = (96, 54)
SLOTS = ("depth", "march_depth", "sun_shadow", "sun_shadow_tiles", "spot_shadow")
SUN_ONLY = {"integration": "spans", "spot_light": "off"}
CONFIGS = {
    "half resolution": SUN_ONLY,
    "sun dimmed, full resolution": dict(SUN_ONLY, sun_transmittance="on", resolution="full"),
    "ground fog below the eye": dict(SUN_ONLY, fog_top=1.0, resolution="full"),
    "steps view (texels walked)": dict(SUN_ONLY, march_view="steps", resolution="full"),
}


@pytest.mark.parametrize("config", list(CONFIGS))
def test_matches_same_inputs_reference(gl, ref, scene, config):
    overrides = CONFIGS[config]
    slots = frame_loop.render_slots(gl, scene, SIZE, "volumetric", overrides)
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    expected = image_pass.run_image_pass(ref, "volumetric", {k: slots[k] for k in SLOTS if k in slots}, params, scene)
    assert_informative(expected, "reference spans")
    shader = slots["volumetric_raw"]
    error = np.abs(shader - expected)[..., :3].max(axis=-1) / peak(expected)
    if overrides.get("march_view") == "steps":
        texels = error.max() * peak(expected) * gl.manifest.constants["SHADOW_MAP_SIZE"]
        assert texels <= SPANS_WALKED_TEXELS + 1e-3, f"walks differ by {texels:.2f} texels"
        return
    assert error.max() <= SPANS_RELATIVE, f"worst {error.max():.3g} of peak"
    extinction = np.add(params["sigma_s"], params["sigma_a"])
    behind = fog_transmittance(shader, extinction) - fog_transmittance(expected, extinction)
    assert np.abs(behind).max() <= 1e-5  # exp of a closed form: measured 1.6e-6


@pytest.mark.parametrize("sun_transmittance", ["off", "on"])
def test_homogeneous_fog_matches_the_closed_form(gl, open_sky, sun_transmittance):
    """Uniform fog in a layer whose top cuts the climbing rays short (support/uniform_fog.py):
    one span per ray, exact up to float32, with the sun's light undimmed and dimmed."""
    size = (48, 27)
    overrides = dict(uniform_layer(open_sky, 1, sun_transmittance), integration="spans")
    shader = frame_loop.render(gl, open_sky, size, "volumetric", overrides).astype(np.float64)
    g = gl.manifest.defaults("volumetric")["g"]
    closed = closed_form(open_sky, size, g, gl.manifest.constants["HG_MAX_ANISOTROPY"], sun_transmittance == "on")
    assert closed.cut_short > 0.2, "the layer's top should cut some rays short"
    error = np.abs(shader[..., :3] - closed.inscattered).max(axis=-1) / closed.inscattered.max()
    assert np.percentile(error, 99) <= SPANS_CLOSED_FORM_P99, f"p99 {np.percentile(error, 99):.3g} of peak"
    # Each channel dimmed by its own extinction (coloured fog); float32 exp: a few ulps.
    np.testing.assert_allclose(fog_transmittance(shader, SIGMA_S + SIGMA_A), closed.transmittance, rtol=1e-5)


@pytest.fixture(scope="module")
def window_wall():
    return shipped_scene("window_wall")


def test_the_march_converges_on_the_spans(gl, window_wall):
    """The march samples the same shadow map at its steps' middles, so as its steps grow it
    comes to the spans' light: each shadow edge a ray crosses costs it up to half a step's
    share, so its error falls as 1/steps; an edge the walk put in the wrong place would
    leave an error that does not fall. Measured (window_wall, 96x54, sun only, fractions of
    the peak, mean over the pixels): 64 steps 1.2e-3, 256 steps 3.0e-4, 1024 steps 7.3e-5."""
    exact = frame_loop.render(gl, window_wall, SIZE, "volumetric", dict(SUN_ONLY, resolution="full"))
    assert_informative(exact, "spans")
    errors = []
    for steps in (64, 256, 1024):
        marched = frame_loop.render(
            gl,
            window_wall,
            SIZE,
            "volumetric",
            dict(
                SUN_ONLY,
                integration="per_pixel",
                steps=steps,
                jitter="none",
                resolution="full",
                transmittance_cutoff=0.0,
            ),
        )
        errors.append(float(np.abs(marched - exact)[..., :3].mean()) / peak(exact))
    assert errors[1] < 0.5 * errors[0] and errors[2] < 0.5 * errors[1], errors
    assert errors[2] < 2e-4, errors
