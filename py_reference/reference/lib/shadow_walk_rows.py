"""NumPy twin of shaders/lib/shadow_walk_rows.glsl, float64, vectorised over rays: each
ray's walk along its epipolar slice's row of the sun's shadow map and the row's min/max
tree (sun_shadow_rows.frag's texture), one fetch per call as the shader's loop makes
them; and which rays follow their row closely enough to walk it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import shadow_rows
from .shadow_rows import Rows
from .shadow_walk import ShadowWalk

_FLAT = 1e-20  # a rate below this is a ray that does not move along its row


@dataclass
class RowWalk:
    t: np.ndarray
    t_end: np.ndarray
    v0: np.ndarray  # the place along the row, in samples from its start: v0 + v_rate t
    v_rate: np.ndarray
    depth0: np.ndarray
    depth_rate: np.ndarray
    level: np.ndarray
    node: np.ndarray
    row: np.ndarray  # each ray's slice
    levels: int
    samples: int
    done: np.ndarray


def row_walk_begin(walk: ShadowWalk, rows: Rows, slices: np.ndarray, levels: int, drift: float):
    """The walks of the rays of shadow_walk_begin's `walk` along the rows of their
    slices (rowWalkBegin), and which rays follow their rows (the others take the tiles)."""
    direction = rows.direction[slices]
    offset = walk.texel0 - rows.origin
    across0 = offset[:, 0] * direction[:, 1] - offset[:, 1] * direction[:, 0]
    across_rate = walk.texel_rate[:, 0] * direction[:, 1] - walk.texel_rate[:, 1] * direction[:, 0]
    off = np.maximum(np.abs(across0 + across_rate * walk.t), np.abs(across0 + across_rate * walk.t_end))
    v_rate = np.einsum("ij,ij->i", walk.texel_rate, direction)
    start = np.where(np.isfinite(rows.start[slices]), rows.start[slices], 1e30)
    v0 = np.einsum("ij,ij->i", offset, direction) - start
    back = -v_rate * (walk.t_end - walk.t)
    meets = walk.t < walk.t_end
    follows = ~meets | ((off <= drift) & (back <= drift))
    # One that goes back less than the drift stays where it starts.
    v0 = np.where(v_rate < 0, v0 + v_rate * walk.t, v0)
    v_rate = np.maximum(v_rate, 0.0)
    first = np.clip(np.floor(v0 + v_rate * walk.t), 0, rows.samples - 1).astype(np.int64)
    n = len(walk.t)
    node = np.where(meets, first >> levels, 0)
    row_walk = RowWalk(
        walk.t.copy(), walk.t_end.copy(), v0, v_rate, walk.depth0, walk.depth_rate, np.full(n, levels), node,
        slices, levels, rows.samples, ~follows,
    )  # fmt: skip
    return row_walk, follows


def row_node(texture: np.ndarray, row, samples: int, levels: int, level, node) -> np.ndarray:
    """(n, 2) the nearest and farthest occluder of each node (shadowRowNode): levels 0 to
    2 from the samples' texels, four samples to a texel; from 3 on two nodes to a texel."""
    offsets = np.array([0, 0, 0] + [shadow_rows.level_offset(samples, m) for m in range(3, levels + 1)])
    packed = level <= 2
    first = node << level
    x = np.where(packed, first >> 2, offsets[np.minimum(level, levels)] + (node >> 1))
    height, width = texture.shape[:2]
    texel = texture[height - 1 - np.clip(row, 0, height - 1), np.clip(x, 0, width - 1)].astype(np.float64)
    pair = np.where(((first & 2) == 0)[:, None], texel[:, :2], texel[:, 2:])
    one = np.where((first & 1) == 0, pair[:, 0], pair[:, 1])
    sample_range = np.select(
        [(level == 0)[:, None], (level == 1)[:, None]],
        [np.stack([one, one], 1), np.stack([pair.min(1), pair.max(1)], 1)],
        np.stack([texel.min(1), texel.max(1)], 1),
    )
    node_range = np.where(((node & 1) == 0)[:, None], texel[:, :2], texel[:, 2:])
    return np.where(packed[:, None], sample_range, node_range)


def row_walk_next(walk: RowWalk, texture: np.ndarray, bias: float):
    """One fetch of every walk still going (rowWalkNext): (going, moved, t_start, t_split,
    t_next, lit_first, lit_second), each (n,). `texture`: the rows, image rows (top first)."""
    level = walk.level
    scale = 1 << level
    going = ~walk.done & (walk.t < walk.t_end) & (walk.node * scale < walk.samples)
    boundary = ((walk.node + 1) * scale).astype(float)
    moving = walk.v_rate >= _FLAT
    with np.errstate(divide="ignore", invalid="ignore"):
        leave = np.where(moving, np.clip((boundary - walk.v0) / walk.v_rate, walk.t, walk.t_end), walk.t_end)
    ranges = row_node(texture, walk.row, walk.samples, walk.levels, level, walk.node)
    depth_in = walk.depth0 + walk.depth_rate * walk.t
    depth_out = walk.depth0 + walk.depth_rate * leave
    all_lit = np.maximum(depth_in, depth_out) <= ranges[:, 0] + bias
    all_shadowed = np.minimum(depth_in, depth_out) > ranges[:, 1] + bias
    moved = going & (all_lit | all_shadowed | (level == 0))
    down = going & ~moved
    limit = ranges[:, 0] + bias
    lit_first = depth_in <= limit
    lit_second = depth_out <= limit
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = np.clip((limit - walk.depth0) / walk.depth_rate, walk.t, leave)
    t_start = walk.t.copy()
    t_next = np.where(moved, leave, walk.t)
    t_split = np.where(moved & (lit_first != lit_second), crossing, t_next)
    up = moved & (level < walk.levels)
    stepped = np.where(moved, walk.node + 1, walk.node)
    stepped = np.where(up, stepped >> 1, stepped)
    middle = ((2 * walk.node + 1) * np.maximum(scale >> 1, 1)).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        upper = np.where(moving, walk.t >= (middle - walk.v0) / walk.v_rate, walk.v0 >= middle)
    walk.node = np.where(down, 2 * walk.node + upper, stepped)
    walk.t = np.where(moved, leave, walk.t)
    walk.level = np.where(up, level + 1, np.where(down, level - 1, level))
    walk.done = walk.done | ~going
    return going, moved, t_start, t_split, t_next, lit_first, lit_second
