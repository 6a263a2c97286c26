"""NumPy twin of shaders/lib/froxel_sample.glsl: a froxel grid read between its texels."""

from __future__ import annotations

import numpy as np


def froxel_bilinear(grid: np.ndarray, uv: np.ndarray, slice_: np.ndarray) -> np.ndarray:
    """As froxelBilinear: grid (slices, height, width, 4); uv (n, 2); slice_ (n,) ints."""
    _, height, width, _ = grid.shape
    position = np.clip(uv * [width, height] - 0.5, 0, [width - 1, height - 1])
    low = np.floor(position).astype(int)
    high = np.minimum(low + 1, [width - 1, height - 1])
    f = position - low
    at = lambda x, y: grid[slice_, y, x]  # noqa: E731
    bottom = at(low[:, 0], low[:, 1]) * (1 - f[:, :1]) + at(high[:, 0], low[:, 1]) * f[:, :1]
    top = at(low[:, 0], high[:, 1]) * (1 - f[:, :1]) + at(high[:, 0], high[:, 1]) * f[:, :1]
    return bottom * (1 - f[:, 1:]) + top * f[:, 1:]


def froxel_trilinear(grid: np.ndarray, uv: np.ndarray, s: np.ndarray) -> np.ndarray:
    """As froxelTrilinear: slice k's texels at s = k, clamped to the grid."""
    slices = grid.shape[0]
    position = np.clip(s, 0, slices - 1)
    low = np.floor(position).astype(int)
    high = np.minimum(low + 1, slices - 1)
    f = (position - low)[:, None]
    return froxel_bilinear(grid, uv, low) * (1 - f) + froxel_bilinear(grid, uv, high) * f
