"""Occlusion pass: the shader's rasterised tessellation against the NumPy ray cast of
the analytic primitives, on every scene."""

from __future__ import annotations

import numpy as np
from image_checks import assert_informative, peak
from synthetic import ODD_SIZE, edge_classes
from thresholds import OCCLUSION_DIFFER, OCCLUSION_MAX_DIFFERING_PERCENT

from py_reference import frame_loop
from py_reference.reference.lib.sun_disc import sun_disc
from py_reference.reference.raycast import primary_hits


def test_shader_matches_ray_cast_except_at_edges(gl, ref, scene):
    width, height = ODD_SIZE
    shader = frame_loop.render(gl, scene, ODD_SIZE, "occlusion", {})
    expected = frame_loop.render(ref, scene, ODD_SIZE, "occlusion", {})
    assert_informative(expected, "reference occlusion")
    hits = primary_hits(scene, width, height)
    edges = edge_classes(hits.index, sun_disc(hits.directions, scene))
    error = np.abs(shader[..., :3] - expected[..., :3]).max(axis=-1) / peak(expected)
    differing = error > OCCLUSION_DIFFER
    percent = 100 * differing.mean()
    assert percent <= OCCLUSION_MAX_DIFFERING_PERCENT, f"{percent:.3f}% of pixels differ"
    assert not (differing & ~edges).any(), f"{int((differing & ~edges).sum())} differing pixels are off any edge"


def test_sun_sky_and_occluders_all_appear(gl, scene):
    occlusion = frame_loop.render(gl, scene, ODD_SIZE, "occlusion", {})
    rgb = occlusion[..., :3]
    sun = scene.sun_color * scene.sun_intensity
    sky = scene.sun_color * gl.manifest.defaults("occlusion")["sky"]
    assert np.isclose(rgb, sun, rtol=1e-6).all(axis=-1).any(), "the sun disc is not visible"
    assert np.isclose(rgb, sky, rtol=1e-6).all(axis=-1).any(), "no open sky"
    assert (rgb == 0).all(axis=-1).mean() > 0.1, "hardly any occluder"


def test_sky_level_scales_only_the_open_sky(gl, scene):
    low = frame_loop.render(gl, scene, (96, 54), "occlusion", {"sky": 0.0})
    high = frame_loop.render(gl, scene, (96, 54), "occlusion", {"sky": 0.5})
    sky_pixels = np.isclose(high[..., :3], scene.sun_color * 0.5, rtol=1e-6).all(axis=-1)
    assert sky_pixels.any()
    assert (low[sky_pixels][:, :3] == 0).all()
    unchanged = ~sky_pixels
    np.testing.assert_array_equal(low[unchanged], high[unchanged])
