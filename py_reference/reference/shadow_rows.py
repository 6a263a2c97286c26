"""Reference of the sun's shadow rows (sun_shadow_rows.frag): for each epipolar slice of
the march's lines, its row of the map's texels column by column and the row's min/max
tree, laid out as py_reference/shadow_rows.py says."""

from __future__ import annotations

import warnings

import numpy as np

from .. import shadow_rows
from ..sizes import ceil_div, reduced
from .epipolar import lines_for
from .lib.shadow_rows import column_occluders, rows_of


def rows_texture(columns: np.ndarray, levels: int, empty: float) -> np.ndarray:
    """The texture (rows top to bottom, as every image here) of the rows' columns
    (slices, n, 2: A and B): row j the slice's columns two to a texel, then levels
    2..levels of its tree, two nodes (nearest, farthest) to a texel."""
    slices, n, _ = columns.shape
    out = np.full((slices, shadow_rows.level_offset(n, levels + 1), 4), empty)
    pairs = shadow_rows.pair_texels(n)
    padded = np.full((slices, 2 * pairs, 2), empty)
    padded[:, :n] = columns
    out[:, :pairs] = padded.reshape(slices, pairs, 4)
    for level in range(2, levels + 1):
        side, nodes = 1 << level, shadow_rows.level_nodes(n, level)
        blocks = np.full((slices, 2 * ceil_div(nodes, 2) * side, 2), np.nan)
        blocks[:, :n] = columns
        blocks = blocks.reshape(slices, -1, 2 * side)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # a node past the row's end: all nan
            nearest, farthest = np.nanmin(blocks, axis=2), np.nanmax(blocks, axis=2)
        nearest, farthest = np.nan_to_num(nearest, nan=empty), np.nan_to_num(farthest, nan=empty)
        at = shadow_rows.level_offset(n, level)
        nodes_ = np.stack([nearest, farthest], axis=-1).reshape(slices, -1, 4)
        out[:, at : at + nodes_.shape[1]] = nodes_
    return out[::-1].astype(np.float32)


def rows_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    constants = manifest.constants
    screen = inputs["depth"].shape[1::-1]
    lines = lines_for(bindings, screen, reduced(screen, pass_.lines_divisor_of(values)), values, constants)
    map_size = inputs["sun_shadow"].shape[1::-1]
    empty = float(constants["SHADOW_TILE_EMPTY"])
    columns = column_occluders(rows_of(lines, bindings, map_size), inputs["sun_shadow"], empty)
    return rows_texture(columns, int(constants["SHADOW_ROW_LEVELS"]), empty)
