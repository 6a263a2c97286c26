"""NumPy twin of shaders/lib/view_ray.glsl: view rays through pixel centres."""

from __future__ import annotations

import numpy as np

from ..sampling import pixel_centres


def view_directions_from(
    projection_inverse,
    camera_to_world,
    width: int,
    height: int,
    scale: int = 1,
    full_size: tuple[int, int] | None = None,
) -> np.ndarray:
    """Rays through pixel centres; at reduced resolution (scale > 1) through the centres
    of scale x scale blocks of a full_size image, as volumetric.frag computes them."""
    u, v = pixel_centres(width, height)
    if scale > 1:
        full_w, full_h = full_size
        x = (np.arange(width) + 0.5) * scale / full_w
        y = (np.arange(height)[::-1] + 0.5) * scale / full_h
        u, v = np.broadcast_to(x[None, :], (height, width)), np.broadcast_to(y[:, None], (height, width))
    return view_directions_at(projection_inverse, camera_to_world, np.stack([u, v], axis=-1))


def view_directions_at(projection_inverse, camera_to_world, uv: np.ndarray) -> np.ndarray:
    """(..., 3) rays through screen points uv (..., 2) in [0, 1]^2, GL's way up."""
    u, v = uv[..., 0], uv[..., 1]
    ndc = np.stack([u * 2 - 1, v * 2 - 1, np.ones_like(u), np.ones_like(u)], axis=-1)
    far_point = ndc @ np.asarray(projection_inverse).T
    view_dir = far_point[..., :3] / far_point[..., 3:]
    world = view_dir @ np.asarray(camera_to_world)[:3, :3].T
    return world / np.linalg.norm(world, axis=-1, keepdims=True)
