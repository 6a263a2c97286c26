"""Reference of the scene pass (scene_lit.frag on geometry, scene_sky.frag behind it).
Normals are the analytic ones; the shader interpolates the tessellation's."""

from __future__ import annotations

import numpy as np

from ..scene import Scene
from .lib.sun_disc import sun_disc
from .raycast import BACKGROUND, primary_hits, primitive_colors
from .sampling import rgba


def scene_colour(scene: Scene, size: tuple[int, int], params: dict) -> np.ndarray:
    width, height = size
    hits = primary_hits(scene, width, height)
    n = hits.normal
    sun_cosine = np.maximum(n @ scene.sun_direction, 0.0)[..., None]
    sky_fraction = (0.5 + 0.5 * n[..., 1])[..., None]
    albedo = primitive_colors(scene)[np.maximum(hits.index, 0)]
    lit = albedo * (scene.sun_color * sun_cosine + scene.sky_color * sky_fraction)
    disc = sun_disc(hits.directions, scene)[..., None]
    background = scene.sky_color + scene.sun_color * (scene.sun_intensity * disc)
    return rgba(np.where((hits.index == BACKGROUND)[..., None], background, lit))
