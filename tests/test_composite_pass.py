"""Composite pass: scene + rays, per pixel, in linear HDR."""
from __future__ import annotations

import numpy as np
import pytest

from py_reference import pass_graph
from synthetic import hdr_noise
from image_checks import assert_informative
from thresholds import COMPOSITE_RELATIVE, RAYS_UPSAMPLE_RELATIVE


def params_of(gl, **overrides):
    return dict(gl.manifest.defaults("composite"), **overrides)


def test_shader_adds_exactly_on_hdr_noise(gl, ref):
    fog = hdr_noise(4, peak=1.0)  # alpha: a transmittance in [0, 1]
    for method in ("screen", "volumetric", "both"):
        inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2), "volumetric": fog}
        params = params_of(gl, method=method)
        shader = pass_graph.run_image_pass(gl, "composite", inputs, params)
        expected = pass_graph.run_image_pass(ref, "composite", inputs, params)
        assert_informative(expected, "composite")
        # One multiply-add and one add: a few ulps of the result.
        relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
        assert relative.max() <= 3 * COMPOSITE_RELATIVE, (method, relative.max())


def test_screen_method_adds_exactly(gl, ref):
    inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2)}
    shader = pass_graph.run_image_pass(gl, "composite", inputs, params_of(gl, method="screen"))
    expected = pass_graph.run_image_pass(ref, "composite", inputs, params_of(gl, method="screen"))
    assert_informative(expected, "composite")
    relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE, relative.max()


def test_shader_matches_reference_on_scenes(gl, ref, scene):
    # Full-resolution rays: each pixel adds its own texel (reduced ones are tested below).
    slots = pass_graph.render_slots(gl, scene, (160, 90), "composite", {"rays_resolution": "full"})
    inputs = {"scene": slots["scene"], "rays": slots["rays"]}
    expected = pass_graph.run_image_pass(ref, "composite", inputs, params_of(gl, method="screen"))
    relative = np.abs(slots["composite"] - expected)[..., :3] / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE
    assert (slots["rays"][..., :3] > 0.01).mean() > 0.05, "the rays add next to nothing"


@pytest.mark.parametrize("resolution", ["half", "quarter"])
@pytest.mark.parametrize("upsample", ["bilinear", "depth_aware"])
def test_reduced_resolution_rays_are_upsampled_as_the_reference_does(gl, ref, scene, resolution, upsample):
    """Rays blurred at half or quarter resolution (sizes that do not divide evenly, so
    the last block is partial) and upsampled in the composite."""
    size = (157, 91)
    settings = {"rays_resolution": resolution, "rays_upsample": upsample}
    slots = pass_graph.render_slots(gl, scene, size, "composite", settings)
    divisor = {"half": 2, "quarter": 4}[resolution]
    assert slots["rays"].shape[:2] == (-(-size[1] // divisor), -(-size[0] // divisor))
    inputs = {k: slots[k] for k in ("scene", "rays", "depth") if k in slots}
    assert ("depth" in inputs) == (upsample == "depth_aware"), "depth is drawn only for the depth-aware upsample"
    expected = pass_graph.run_image_pass(ref, "composite", inputs, params_of(gl, **{"rays_upsample": upsample}))
    rays_peak = float(slots["rays"][..., :3].max())
    error = np.abs(slots["composite"] - expected)[..., :3].max() / rays_peak
    assert error <= RAYS_UPSAMPLE_RELATIVE, f"{error:.3g} of the rays' peak"


@pytest.mark.parametrize("upsample", ["bilinear", "depth_aware"])
def test_reduced_resolution_rays_approach_the_full_resolution_ones(gl, scene, upsample):
    """Against rays blurred at full resolution: quarter resolution is further off than half.
    (Depth weights do not help these rays: they run on across silhouettes, so the
    benchmark shows the depth-aware upsample losing to the bilinear one.)"""
    size = (160, 90)
    full = pass_graph.render(gl, scene, size, "composite", {"rays_resolution": "full"})
    errors = []
    for resolution in ("half", "quarter"):
        low = pass_graph.render(gl, scene, size, "composite", {"rays_resolution": resolution, "rays_upsample": upsample})
        errors.append(float(np.sqrt(np.mean((low - full)[..., :3] ** 2))))
    assert 0 < errors[0] < errors[1], errors
