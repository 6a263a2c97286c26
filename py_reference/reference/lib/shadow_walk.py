"""NumPy twin of shaders/lib/shadow_walk.glsl, float64, vectorised over rays: where each
ray's walk through an orthographic depth shadow map begins (shadow_walk_tiles.py walks)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_FLAT = 1e-20  # a rate below this is a ray that does not move across the map in that axis


@dataclass
class ShadowWalk:
    texel0: np.ndarray  # (n, 2) the ray's position in the map at t = 0, in texels
    texel_rate: np.ndarray  # (n, 2)
    depth0: np.ndarray  # (n,) distance along the light's view axis at t = 0
    depth_rate: np.ndarray
    texel: np.ndarray  # (n, 2) int
    step: np.ndarray  # (n, 2) +1 or -1
    t: np.ndarray
    t_end: np.ndarray
    size: tuple[int, int]  # (width, height)


def shadow_walk_begin(shadow_map, view, projection, origin, directions, t_start, t_end):
    """The walks over [t_start, t_end] (per ray) and the part of each inside the map,
    (enter, leave); enter >= leave for a ray that never meets it (shadowWalkBegin)."""
    height, width = shadow_map.shape[:2]
    size = np.array([width, height], float)
    n = len(directions)
    view0 = view[:3, :3] @ np.asarray(origin, float) + view[:3, 3]
    view_rate = directions @ view[:3, :3].T
    clip0 = projection[:2, :3] @ view0 + projection[:2, 3]
    clip_rate = view_rate @ projection[:2, :3].T
    texel0 = np.broadcast_to((clip0 * 0.5 + 0.5) * size, (n, 2)).copy()
    texel_rate = clip_rate * 0.5 * size
    enter = np.array(t_start, float, copy=True)
    leave = np.array(t_end, float, copy=True)
    never = np.zeros(n, bool)
    for axis in range(2):
        at, rate = texel0[:, axis], texel_rate[:, axis]
        flat = np.abs(rate) < _FLAT
        never |= flat & ((at < 0) | (at >= size[axis]))
        with np.errstate(divide="ignore", invalid="ignore"):
            a = (0.0 - at) / rate
            b = (size[axis] - at) / rate
        enter = np.where(flat, enter, np.maximum(enter, np.minimum(a, b)))
        leave = np.where(flat, leave, np.minimum(leave, np.maximum(a, b)))
    missed = never | (enter >= leave)
    enter = np.where(missed, t_end, enter)
    leave = np.where(missed, t_end, leave)
    first = texel0 + texel_rate * (enter + 1e-6 * (leave - enter))[:, None]
    texel = np.clip(np.floor(np.nan_to_num(first)), 0, size - 1).astype(np.int64)
    texel[missed] = -1
    step = np.where(texel_rate >= 0, 1, -1)
    walk = ShadowWalk(
        texel0, texel_rate, np.full(n, -view0[2]), -view_rate[:, 2], texel, step, enter.copy(), leave, (width, height)
    )
    return walk, enter, leave
