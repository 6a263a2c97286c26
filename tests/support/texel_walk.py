"""The texel-by-texel shadow walk, the oracle of the tiled walk
(py_reference/reference/lib/shadow_walk_tiles.py): every texel of each ray's projection
through the map in turn, with no tiles, and the lit runs it gives. The tiled walk's runs
must be these (its pieces are these merged where their light is the same)."""

from __future__ import annotations

import numpy as np

from py_reference.reference.lib.shadow_walk import _FLAT, ShadowWalk, shadow_walk_begin


def texel_walk_next(walk: ShadowWalk, shadow_map, bias: float):
    """One texel of every walk still going (the walk without tiles): (going, t_start, t_split,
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


def texel_runs(shadow_map, view, projection, origin, directions, enter, exit_, bias):
    """Each ray's lit runs inside the map, [(start, end), ...], and the texels it walked."""
    walk, _, _ = shadow_walk_begin(shadow_map, view, projection, origin, directions, enter, exit_)
    n = len(directions)
    runs: list[list[tuple[float, float]]] = [[] for _ in range(n)]
    lit_from = np.full(n, np.nan)
    walked = np.zeros(n, np.int64)
    width, height = walk.size
    for _ in range(width + height + 2):  # a line crosses at most width + height texels
        going, t_start, t_split, t_next, lit_first, lit_second = texel_walk_next(walk, shadow_map, bias)
        if not going.any():
            break
        walked += going
        close_runs(runs, lit_from, going, t_start, lit_first)
        close_runs(runs, lit_from, going, t_split, lit_second)
    close_runs(runs, lit_from, np.ones(n, bool), walk.t_end, np.zeros(n, bool))
    return runs, walked


def close_runs(runs, lit_from, going, at, lit) -> None:
    """A stretch from `at` of each going ray, lit or not: a lit run begins, or one ends
    (runs of zero length are left out, as they add no light)."""
    for i in np.flatnonzero(going & ~lit & ~np.isnan(lit_from)):
        if at[i] > lit_from[i]:
            runs[i].append((float(lit_from[i]), float(at[i])))
        lit_from[i] = np.nan
    starts = going & lit & np.isnan(lit_from)
    lit_from[starts] = at[starts]
