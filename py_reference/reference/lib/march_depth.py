"""NumPy twin of shaders/lib/march_depth.glsl."""

from __future__ import annotations

import numpy as np

from ...sizes import reduced


def march_depth(depth: np.ndarray, divisor: int) -> np.ndarray:
    """As lib/march_depth.glsl: per low-resolution pixel, the nearest surface among the
    full-resolution texels it covers (0, sky, loses to any surface). Image rows top-down;
    blocks are counted from the bottom row, as GL counts them."""
    if divisor == 1:
        return depth
    height, width = depth.shape
    low_w, low_h = reduced((width, height), divisor)
    gl = np.flipud(depth)  # GL rows, bottom first
    nearest = np.zeros((low_h, low_w))
    for dy in range(divisor):
        for dx in range(divisor):
            ys = np.minimum(np.arange(low_h) * divisor + dy, height - 1)
            xs = np.minimum(np.arange(low_w) * divisor + dx, width - 1)
            d = gl[np.ix_(ys, xs)]
            take = (d > 0) & ((nearest == 0) | (d < nearest))
            nearest = np.where(take, d, nearest)
    return np.flipud(nearest)
