"""Reference of the occlusion pass (occluder_black.frag + occlusion_sky.frag)."""

from __future__ import annotations

import numpy as np

from ..scene import Scene
from .lib.sun_disc import sun_disc
from .raycast import BACKGROUND, primary_hits
from .sampling import rgba


def occlusion(scene: Scene, size: tuple[int, int], params: dict) -> np.ndarray:
    width, height = size
    hits = primary_hits(scene, width, height)
    disc = sun_disc(hits.directions, scene)[..., None]
    sky = scene.sun_color * (params["sky"] * (1 - disc) + scene.sun_intensity * disc)
    open_sky = (hits.index == BACKGROUND)[..., None]
    return rgba(np.where(open_sky, sky, 0.0))
