"""NumPy twin of shaders/lib/froxel_grid.glsl: slice boundaries along view depth, and
the grid laid out as its atlas (the tiling rules are py_reference/froxel_grid.py's,
which the harness sizes targets by)."""

from __future__ import annotations

import numpy as np

from ...froxel_grid import atlas_size, atlas_tiles


def boundary_depth(b, slices: int, near: float, far: float):
    """View depth of slice boundary b (lib/froxel_grid.glsl): linear in slice 0, exponential after."""
    b = np.asarray(b, float)
    return np.where(b <= 1, b * near, near * (far / near) ** ((np.maximum(b, 1) - 1) / (slices - 1)))


def boundary_coordinate(depth, slices: int, near: float, far: float):
    depth = np.asarray(depth, float)
    with np.errstate(divide="ignore"):
        beyond = 1 + (slices - 1) * np.log(np.maximum(depth, near) / near) / np.log(far / near)
    return np.where(depth <= near, depth / near, beyond)


def to_atlas(grid: np.ndarray, width: int, height: int, slices: int) -> np.ndarray:
    """(slices, height, width, 4), rows bottom first -> the atlas as an image, top-down."""
    atlas_w, atlas_h = atlas_size(width, height, slices)
    tiles = atlas_tiles(slices)
    out = np.zeros((atlas_h, atlas_w, 4))
    for k in range(slices):
        x0, y0 = (k % tiles) * width, (k // tiles) * height
        out[y0 : y0 + height, x0 : x0 + width] = grid[k]
    return np.flipud(out)


def from_atlas(atlas: np.ndarray, width: int, height: int, slices: int) -> np.ndarray:
    gl = np.flipud(np.asarray(atlas, float))
    tiles = atlas_tiles(slices)
    return np.stack(
        [
            gl[(k // tiles) * height : (k // tiles + 1) * height, (k % tiles) * width : (k % tiles + 1) * width]
            for k in range(slices)
        ]
    )
