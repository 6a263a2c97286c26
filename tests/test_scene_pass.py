"""Scene pass (lit colour): shader against the analytic ray cast, away from edges."""

from __future__ import annotations

import numpy as np
from image_checks import assert_close_to_peak, peak
from synthetic import ODD_SIZE, edge_classes
from thresholds import OCCLUSION_MAX_DIFFERING_PERCENT, scene_shading_tolerance

from py_reference import frame_loop
from py_reference.reference.lib.sun_disc import sun_disc
from py_reference.reference.raycast import primary_hits


def test_shader_matches_analytic_shading(gl, ref, scene):
    width, height = ODD_SIZE
    shader = frame_loop.render(gl, scene, ODD_SIZE, "scene", {})
    expected = frame_loop.render(ref, scene, ODD_SIZE, "scene", {})
    hits = primary_hits(scene, width, height)
    edges = edge_classes(hits.index, sun_disc(hits.directions, scene))
    tolerance = scene_shading_tolerance(scene)
    assert_close_to_peak(shader, expected, tolerance / peak(expected), f"scene_pass/{scene.path.stem}", mask=~edges)
    differing = np.abs(shader - expected)[..., :3].max(axis=-1) > tolerance
    assert 100 * differing.mean() <= OCCLUSION_MAX_DIFFERING_PERCENT


def test_geometry_is_lit_and_sky_is_behind_it(gl, scene):
    image = frame_loop.render(gl, scene, (96, 54), "scene", {})
    rgb = image[..., :3]
    assert np.isclose(rgb, scene.sky_color, rtol=1e-6).all(axis=-1).any(), "no sky"
    lit = ~np.isclose(rgb, scene.sky_color, rtol=1e-6).all(axis=-1) & (rgb.max(axis=-1) < scene.sun_intensity)
    assert lit.mean() > 0.2 and np.unique(rgb[lit].round(4), axis=0).shape[0] >= 4, "flat or missing geometry"
