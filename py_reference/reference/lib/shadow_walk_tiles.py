"""NumPy twin of shaders/lib/shadow_walk_tiles.glsl, float64, vectorised over rays: the
walk of each ray's projection through an orthographic depth shadow map, taking whole
tiles of the map's tiles (shadow_tiles.frag's atlas) where they are all lit or all
shadowed, one fetch per call as the shader's loop makes them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import shadow_tiles
from .shadow_walk import _FLAT, ShadowWalk


@dataclass
class TileWalk:
    walk: ShadowWalk  # walk.texel: the index of a tile of each ray's level
    level: np.ndarray  # (n,) int
    levels: int
    offsets: np.ndarray  # where each level starts in the atlas (index L; 0 unused)
    empty: float  # SHADOW_TILE_EMPTY
    done: np.ndarray  # (n,) the walks that have ended (where the shader's loop breaks)


def tile_walk_begin(walk: ShadowWalk, levels: int, empty: float) -> TileWalk:
    """The walk from shadow_walk_begin's, at the top level (tileWalkBegin)."""
    n = len(walk.t)
    walk.texel = walk.texel >> levels  # floor division: -1 stays -1
    offsets = np.array([0, *shadow_tiles.level_offsets(walk.size, levels)])
    return TileWalk(walk, np.full(n, levels), levels, offsets, empty, np.zeros(n, bool))


def tile_walk_next(tiles: TileWalk, shadow_map, atlas, bias: float):
    """One fetch of every walk still going (tileWalkNext): (going, moved, t_start,
    t_split, t_next, lit_first, lit_second), each (n,); `moved` where the fetch gave a
    part of the ray rather than a step down a level."""
    walk, level = tiles.walk, tiles.level
    width, height = walk.size
    scale = 1 << level
    texel = walk.texel
    inside = np.all(texel >= 0, axis=1) & (texel[:, 0] * scale < width) & (texel[:, 1] * scale < height)
    going = ~tiles.done & (walk.t < walk.t_end) & inside
    boundary = ((texel + np.maximum(walk.step, 0)) * scale[:, None]).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        leave_at = np.where(np.abs(walk.texel_rate) >= _FLAT, (boundary - walk.texel0) / walk.texel_rate, 1e30)
    leave = np.clip(leave_at.min(axis=1), walk.t, walk.t_end)
    # The nearest and farthest occluder of each ray's tile (a texel's own at level 0).
    mx = np.clip(texel[:, 0], 0, width - 1)
    my = np.clip(texel[:, 1], 0, height - 1)
    occluder = shadow_map[height - 1 - my, mx, 0].astype(np.float64)
    ax = np.clip(tiles.offsets[level] + texel[:, 0], 0, atlas.shape[1] - 1)
    ay = np.clip(texel[:, 1], 0, atlas.shape[0] - 1)
    ranges = atlas[atlas.shape[0] - 1 - ay, ax, :2].astype(np.float64)
    own = np.where(occluder > 0, occluder, tiles.empty)
    nearest = np.where(level == 0, own, ranges[:, 0])
    farthest = np.where(level == 0, own, ranges[:, 1])
    depth_in = walk.depth0 + walk.depth_rate * walk.t
    depth_out = walk.depth0 + walk.depth_rate * leave
    all_lit = np.maximum(depth_in, depth_out) <= nearest + bias
    all_shadowed = np.minimum(depth_in, depth_out) > farthest + bias
    moved = going & (all_lit | all_shadowed | (level == 0))
    down = going & ~moved
    # A part taken: split where a texel's occluder crosses it.
    limit = nearest + bias
    lit_first = depth_in <= limit
    lit_second = depth_out <= limit
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = np.clip((limit - walk.depth0) / walk.depth_rate, walk.t, leave)
    t_start = walk.t.copy()
    t_next = np.where(moved, leave, walk.t)
    t_split = np.where(moved & (lit_first != lit_second), crossing, t_next)
    across_x = leave_at[:, 0] <= leave_at[:, 1]
    stepped = texel + np.where(moved[:, None] & np.stack([across_x, ~across_x], axis=1), walk.step, 0)
    up = moved & (level < tiles.levels)
    stepped = np.where(up[:, None], stepped >> 1, stepped)
    # Down: the child the walk is in, past a middle line once t reaches its crossing.
    middle = ((2 * texel + 1) * np.maximum(scale >> 1, 1)[:, None]).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        past = walk.t[:, None] >= (middle - walk.texel0) / walk.texel_rate
    upper = np.where(np.abs(walk.texel_rate) >= _FLAT, np.where(walk.step > 0, past, ~past), walk.texel0 >= middle)
    walk.texel = np.where(down[:, None], 2 * texel + upper, stepped)
    walk.t = np.where(moved, leave, walk.t)
    tiles.level = np.where(up, level + 1, np.where(down, level - 1, level))
    tiles.done = tiles.done | ~going
    return going, moved, t_start, t_split, t_next, lit_first, lit_second
