"""Composite pass: scene + rays, per pixel, in linear HDR."""
from __future__ import annotations

import numpy as np

from py_reference import pass_graph
from synthetic import hdr_noise
from image_checks import assert_informative
from thresholds import COMPOSITE_RELATIVE


def test_shader_adds_exactly_on_hdr_noise(gl, ref):
    fog = hdr_noise(4, peak=1.0)  # alpha: a transmittance in [0, 1]
    for method in ("screen", "volumetric", "both"):
        inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2), "volumetric": fog}
        params = {"method": method}
        shader = pass_graph.run_image_pass(gl, "composite", inputs, params)
        expected = pass_graph.run_image_pass(ref, "composite", inputs, params)
        assert_informative(expected, "composite")
        # One multiply-add and one add: a few ulps of the result.
        relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
        assert relative.max() <= 3 * COMPOSITE_RELATIVE, (method, relative.max())


def test_screen_method_adds_exactly(gl, ref):
    inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2)}
    shader = pass_graph.run_image_pass(gl, "composite", inputs, {"method": "screen"})
    expected = pass_graph.run_image_pass(ref, "composite", inputs, {"method": "screen"})
    assert_informative(expected, "composite")
    relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE, relative.max()


def test_shader_matches_reference_on_scenes(gl, ref, scene):
    slots = pass_graph.render_slots(gl, scene, (160, 90), "composite", {})
    inputs = {"scene": slots["scene"], "rays": slots["rays"]}
    expected = pass_graph.run_image_pass(ref, "composite", inputs, {"method": "screen"})
    relative = np.abs(slots["composite"] - expected)[..., :3] / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE
    assert (slots["rays"][..., :3] > 0.01).mean() > 0.05, "the rays add next to nothing"
