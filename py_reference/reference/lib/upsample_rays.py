"""NumPy twin of shaders/lib/upsample_rays.glsl."""

from __future__ import annotations

import numpy as np

from ..depth_weighted import depth_weighted
from ..sampling import bilinear


def upsample_rays(
    rays: np.ndarray, depth: np.ndarray | None, full_shape, depth_aware: bool, sigma: float, divisor: int
) -> np.ndarray:
    """As lib/upsample_rays.glsl; rows top-down. Low texel i holds the ray of full
    position (i + 0.5) divisor."""
    full_h, full_w = full_shape
    low_h, low_w = rays.shape[:2]
    values = rays[..., :3].astype(np.float64)
    if divisor == 1:
        return values
    x = (np.arange(full_w) + 0.5) / divisor  # in low texels, GL order
    y = (np.arange(full_h) + 0.5) / divisor
    if not depth_aware:
        u, v = np.broadcast_arrays((x / low_w)[None, :], (y[::-1] / low_h)[:, None])
        return bilinear(values, u, v)
    full = np.flipud(depth[..., 0].astype(np.float64))  # GL rows
    # Each low texel's depth: the full-resolution depth where its ray was made.
    sy = np.minimum(np.arange(low_h) * divisor + divisor // 2, full_h - 1)
    sx = np.minimum(np.arange(low_w) * divisor + divisor // 2, full_w - 1)
    return np.flipud(depth_weighted(np.flipud(values), full[np.ix_(sy, sx)], full, divisor, sigma))
