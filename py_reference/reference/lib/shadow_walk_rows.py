"""NumPy twin of shaders/lib/shadow_walk_rows.glsl, float64, vectorised over rays: each
ray's walk along its epipolar slice's row of the sun's shadow map and the row's min/max
tree (sun_shadow_rows.frag's texture), one fetch per call as the shader's loop makes
them; and which rays follow their row closely enough to walk it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import shadow_rows
from . import shadow_rows as row_lib
from .shadow_walk import ShadowWalk

_FLAT = 1e-20  # a rate below this is a ray that does not move along its row


@dataclass
class RowWalk:
    rows: row_lib.Rows
    slices: np.ndarray  # each ray's slice
    t: np.ndarray
    t_end: np.ndarray
    x0: np.ndarray  # the ray's major coordinate in the map: x0 + x_rate t
    x_rate: np.ndarray
    depth0: np.ndarray
    depth_rate: np.ndarray
    level: np.ndarray
    node: np.ndarray
    levels: int
    done: np.ndarray


def row_walk_begin(walk: ShadowWalk, rows: row_lib.Rows, slices: np.ndarray, levels: int, drift: float):
    """The walks of the rays of shadow_walk_begin's `walk` along the rows of their
    slices (rowWalkBegin), and which rays follow their rows (the others take the tiles)."""
    swap = (rows.major[slices] == 1)[:, None]
    at0 = np.where(swap, walk.texel0[:, ::-1], walk.texel0)
    rate = np.where(swap, walk.texel_rate[:, ::-1], walk.texel_rate)
    ends = np.stack([walk.t, walk.t_end], axis=1)
    with np.errstate(invalid="ignore"):
        line = (
            rows.origin[slices, 1, None]
            + (at0[:, :1] + rate[:, :1] * ends - rows.origin[slices, 0, None]) * (rows.slope[slices, None])
        )
        off = np.abs(at0[:, 1:] + rate[:, 1:] * ends - line).max(axis=1)
    step = rows.step[slices]
    back = -step * rate[:, 0] * (walk.t_end - walk.t)
    meets = walk.t < walk.t_end
    follows = ~meets | ((off <= drift) & (back <= drift))
    against = step * rate[:, 0] < 0
    x0 = np.where(against, at0[:, 0] + rate[:, 0] * walk.t, at0[:, 0])
    x_rate = np.where(against, 0.0, rate[:, 0])
    x = x0 + x_rate * walk.t
    column = np.clip(step * (np.floor(np.nan_to_num(x)).astype(np.int64) - rows.first[slices]), 0, rows.samples - 1)
    n = len(walk.t)
    node = np.where(meets, column >> levels, 0)
    row_walk = RowWalk(
        rows, slices, walk.t.copy(), walk.t_end.copy(), x0, x_rate, walk.depth0, walk.depth_rate,
        np.full(n, levels), node, levels, ~follows,
    )  # fmt: skip
    return row_walk, follows


def row_node(texture: np.ndarray, slices, samples: int, levels: int, level, node) -> np.ndarray:
    """(n, 2) each node of the rows (shadowRowNode): at level 0 a column's occluders A
    and B, above its nearest and farthest; levels 0 and 1 from the columns' texels, from 2
    on two nodes to a texel."""
    offsets = np.array([0, 0] + [shadow_rows.level_offset(samples, m) for m in range(2, levels + 1)])
    x = np.where(level == 0, node >> 1, np.where(level == 1, node, offsets[np.minimum(level, levels)] + (node >> 1)))
    height, width = texture.shape[:2]
    texel = texture[height - 1 - np.clip(slices, 0, height - 1), np.clip(x, 0, width - 1)].astype(np.float64)
    half = np.where(((node & 1) == 0)[:, None], texel[:, :2], texel[:, 2:])
    both = np.stack([texel.min(1), texel.max(1)], 1)
    return np.where((level == 1)[:, None], both, half)


def _texel(walk: RowWalk, occluder, bias, t_start, t_next):
    """rowWalkTexel: a piece's lit at its start and end, and where that changes."""
    limit = occluder + bias
    lit_first = walk.depth0 + walk.depth_rate * t_start <= limit
    lit_second = walk.depth0 + walk.depth_rate * t_next <= limit
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = np.clip((limit - walk.depth0) / walk.depth_rate, t_start, t_next)
    return np.where(lit_first == lit_second, t_next, crossing), lit_first, lit_second


def row_walk_next(walk: RowWalk, texture: np.ndarray, bias: float):
    """One fetch of every walk still going (rowWalkNext): (going, moved, and the two
    pieces: (t_start, t_split, lit_first, lit_second) and (t_middle, t_split2, lit_third,
    lit_fourth)), each (n,). `texture`: the rows, image rows (top first)."""
    rows, s = walk.rows, walk.slices
    level = walk.level
    scale = 1 << level
    going = ~walk.done & (walk.t < walk.t_end) & (walk.node * scale < rows.samples)
    moving = np.abs(walk.x_rate) >= _FLAT
    bound = row_lib.column_bounds(rows, s, (walk.node + 1) * scale - 1)[1]
    with np.errstate(divide="ignore", invalid="ignore"):
        leave = np.where(moving, np.clip((bound - walk.x0) / walk.x_rate, walk.t, walk.t_end), walk.t_end)
    ranges = row_node(texture, s, rows.samples, walk.levels, level, walk.node)
    depth_in = walk.depth0 + walk.depth_rate * walk.t
    depth_out = walk.depth0 + walk.depth_rate * leave
    all_lit = np.maximum(depth_in, depth_out) <= ranges.min(1) + bias
    all_shadowed = np.minimum(depth_in, depth_out) > ranges.max(1) + bias
    moved = going & (all_lit | all_shadowed | (level == 0))
    down = going & ~moved
    cross_at = row_lib.crossing(rows, s, walk.node)
    x = walk.x0 + walk.x_rate * walk.t
    with np.errstate(divide="ignore", invalid="ignore"):
        t_cross = np.where(
            moving,
            np.clip((cross_at - walk.x0) / walk.x_rate, walk.t, leave),
            np.where(rows.step[s] * (x - cross_at) < 0, leave, walk.t),
        )
    t_middle = np.where(level == 0, t_cross, leave)
    t_start = walk.t.copy()
    t_split, lit_first, lit_second = _texel(walk, ranges[:, 0], bias, walk.t, t_middle)
    second = np.where(level == 0, ranges[:, 1], ranges[:, 0])
    t_split2, lit_third, lit_fourth = _texel(walk, second, bias, t_middle, leave)
    up = moved & (level < walk.levels)
    stepped = np.where(moved, walk.node + 1, walk.node)
    stepped = np.where(up, stepped >> 1, stepped)
    middle = row_lib.column_bounds(rows, s, (2 * walk.node + 1) * np.maximum(scale >> 1, 1))[0]
    with np.errstate(divide="ignore", invalid="ignore"):
        upper = np.where(moving, walk.t >= (middle - walk.x0) / walk.x_rate, rows.step[s] * (x - middle) >= 0)
    walk.node = np.where(down, 2 * walk.node + upper, stepped)
    walk.t = np.where(moved, leave, walk.t)
    walk.level = np.where(up, level + 1, np.where(down, level - 1, level))
    walk.done = walk.done | ~going
    return going, moved, (t_start, t_split, lit_first, lit_second), (t_middle, t_split2, lit_third, lit_fourth)
