"""NumPy twin of shaders/lib/shadow_walk.glsl, float64, vectorised over rays: the walk of
each ray's projection through an orthographic depth shadow map, texel by texel, and
where on the ray the light is seen."""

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


def shadow_walk_next(walk: ShadowWalk, shadow_map, bias: float):
    """One texel of every walk still going (shadowWalkNext): (going, t_start, t_split,
    t_next, lit_first, lit_second), each (n,); a ray not going has nothing to add."""
    width, height = walk.size
    inside = np.all((walk.texel >= 0) & (walk.texel < np.array([width, height])), axis=1)
    going = (walk.t < walk.t_end) & inside
    boundary = (walk.texel + np.maximum(walk.step, 0)).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        leave_at = np.where(np.abs(walk.texel_rate) >= _FLAT, (boundary - walk.texel0) / walk.texel_rate, 1e30)
    t_start = walk.t.copy()
    t_next = np.clip(leave_at.min(axis=1), walk.t, walk.t_end)
    ix = np.clip(walk.texel[:, 0], 0, width - 1)
    iy = np.clip(walk.texel[:, 1], 0, height - 1)
    occluder = shadow_map[height - 1 - iy, ix, 0].astype(np.float64)
    limit = occluder + bias
    empty = occluder <= 0
    lit_first = empty | (walk.depth0 + walk.depth_rate * t_start <= limit)
    lit_second = empty | (walk.depth0 + walk.depth_rate * t_next <= limit)
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = np.clip((limit - walk.depth0) / walk.depth_rate, t_start, t_next)
    t_split = np.where(lit_first == lit_second, t_next, crossing)
    across_x = leave_at[:, 0] <= leave_at[:, 1]
    moved = going[:, None] & np.stack([across_x, ~across_x], axis=1)
    walk.texel = walk.texel + np.where(moved, walk.step, 0)
    walk.t = np.where(going, t_next, walk.t)
    return going, t_start, t_split, t_next, lit_first, lit_second
