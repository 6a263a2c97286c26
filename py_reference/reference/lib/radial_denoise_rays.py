"""NumPy twin of shaders/lib/radial_denoise_rays.glsl."""

from __future__ import annotations

import numpy as np

from ..sampling import bilinear


def radial_denoise_rays(rays: np.ndarray, full_shape, light_uv, divisor: int, taps: int) -> np.ndarray:
    """lib/radial_denoise_rays.glsl: the mean of `taps` bilinear reads along the line to
    the light, one rays texel apart; rows top-down."""
    full_h, full_w = full_shape
    low_h, low_w = rays.shape[:2]
    x, y = np.broadcast_arrays((np.arange(full_w) + 0.5)[None, :], (np.arange(full_h)[::-1] + 0.5)[:, None])  # GL
    dx, dy = light_uv[0] * full_w - x, light_uv[1] * full_h - y
    distance = np.hypot(dx, dy)
    safe = np.where(distance > 0, distance, 1.0)
    ax, ay = np.where(distance > 0, dx / safe, 0.0), np.where(distance > 0, dy / safe, 0.0)
    values = rays[..., :3].astype(np.float64)
    total = np.zeros(x.shape + (3,))
    for i in range(taps):
        k = i - 0.5 * (taps - 1)
        total += bilinear(values, (x / divisor + k * ax) / low_w, (y / divisor + k * ay) / low_h)
    return total / taps
