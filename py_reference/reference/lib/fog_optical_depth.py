"""NumPy twin of shaders/lib/fog_optical_depth.glsl, float64: the fog's height profile
(rho = exp(-h max(y, 0)) up to the top, nothing above; no noise) integrated in closed
form over a column, along a segment, and the sun's transmittance down to a point.
Vectorised over leading axes. Written from the integrals, not from the GLSL: a segment
is cut at the ground and the top, and each part integrated exactly."""

from __future__ import annotations

import numpy as np


def _phi(x):
    """(1 - exp(-x)) / x for x >= 0; 1 at 0."""
    x = np.asarray(x, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(x > 0, -np.expm1(-x) / np.where(x > 0, x, 1.0), 1.0)


def fog_column(y, fog_top: float, height_falloff: float):
    """Integral of rho over heights [y, fog_top] (0 at or above the top)."""
    y = np.asarray(y, np.float64)
    y0 = np.minimum(np.maximum(y, 0.0), fog_top)
    inside = np.exp(-height_falloff * y0) * (fog_top - y0) * _phi(height_falloff * (fog_top - y0))
    return np.where(y >= fog_top, 0.0, inside + np.maximum(-y, 0.0))


def fog_optical_depth(a, b, fog_top: float, height_falloff: float):
    """Integral of rho along each segment from a to b (arrays of points, (..., 3))."""
    a, b = np.asarray(a, np.float64), np.asarray(b, np.float64)
    length = np.linalg.norm(b - a, axis=-1)
    ya, yb = a[..., 1], b[..., 1]
    low, high = np.minimum(ya, yb), np.maximum(ya, yb)
    span = high - low
    # Path length per unit of height, for the parts below the ground and inside the layer.
    with np.errstate(divide="ignore", invalid="ignore"):
        per_height = np.where(span > 0, length / np.where(span > 0, span, 1.0), 0.0)  # 0: level (below)
    level = span <= 1e-12 * np.maximum(length, 1.0)
    below = np.where(level, np.where(ya < 0, length, 0.0), np.clip(np.minimum(high, 0.0) - low, 0.0, None) * per_height)
    in_low, in_high = np.maximum(low, 0.0), np.minimum(high, fog_top)
    inside_span = np.clip(in_high - in_low, 0.0, None)
    inside = np.where(
        level,
        np.where((ya >= 0) & (ya < fog_top), length * np.exp(-height_falloff * np.maximum(ya, 0.0)), 0.0),
        np.exp(-height_falloff * in_low)
        * inside_span
        * _phi(height_falloff * inside_span)
        * np.where(level, 0.0, per_height),
    )
    return np.where(length > 0, below + inside, 0.0)


def sun_path_depth(points, to_sun, fog_top: float, height_falloff: float):
    """The fog the sun's light crosses down to points (..., 3), per unit of extinction:
    the column above over to_sun.y; inf where a sun at or below the horizon would cross
    the infinitely wide layer (0 where the column is empty)."""
    column = fog_column(np.asarray(points)[..., 1], fog_top, height_falloff)
    if to_sun[1] > 0:
        return column / to_sun[1]
    return np.where(column > 0, np.inf, 0.0)


def sun_transmittance(points, to_sun, sigma_t, fog_top: float, height_falloff: float):
    """exp(-sigma_t tau_sun) at points (..., 3) for a sun in unit direction to_sun, per
    channel of sigma_t (3,): tau_sun = column above / to_sun.y; no light reaches a point
    inside the layer from a sun at or below the horizon (a channel with sigma_t 0 passes
    all)."""
    path = sun_path_depth(points, to_sun, fog_top, height_falloff)[..., None]
    sigma_t = np.asarray(sigma_t, np.float64)
    with np.errstate(invalid="ignore"):
        depth = np.where(sigma_t > 0, sigma_t * path, 0.0)
    return np.exp(-depth)
