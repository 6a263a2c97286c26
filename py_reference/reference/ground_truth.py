"""Ground truth of the volumetric light, for error figures: the single-scattering
integral with exact visibility (shadow rays cast against the analytic primitives, no
shadow map), the exact scene depth (analytic ray cast, no tessellation), many steps at
their midpoints, no jitter and no early termination."""

from __future__ import annotations

import numpy as np

from ..scene import Scene
from .lib.fog_lights import lights
from .raycast import occluded, primary_distances, view_directions
from .volumetric import march

GROUND_TRUTH_STEPS = 2048


def ground_truth(
    scene: Scene, size: tuple[int, int], params: dict, constants: dict, steps: int = GROUND_TRUTH_STEPS
) -> np.ndarray:
    width, height = size
    bindings = scene.bindings(width, height)
    directions = view_directions(scene, width, height).reshape(-1, 3)
    surface = primary_distances(scene, width, height).reshape(-1)
    ray_end = np.minimum(surface, params["max_distance"])
    to_sun = scene.sun_direction
    light_at = lights(
        bindings,
        params,
        directions,
        constants["HG_MAX_ANISOTROPY"],
        lambda p: (~occluded(scene, p, to_sun, np.inf)).astype(float),
        lambda p, to_spot, d2: (~occluded(scene, p, to_spot / np.sqrt(d2)[:, None], np.sqrt(d2))).astype(float),
    )
    offsets = np.full(len(directions), 0.5)
    inscattered, _, density_depth = march(
        scene.camera_position, directions, ray_end, offsets, params, light_at, to_sun, steps=steps, cutoff=0.0
    )
    out = np.concatenate([inscattered, density_depth[:, None]], axis=1)
    return out.reshape(height, width, 4)
