"""NumPy twin of shaders/lib/henyey_greenstein.glsl, float64."""

from __future__ import annotations

import numpy as np


def henyey_greenstein(g: float, a: np.ndarray, b: np.ndarray, max_anisotropy: float) -> np.ndarray:
    """p(theta) for the angle between unit vectors a and b (broadcast over leading axes),
    with 1 - s cos(theta) = |a - s b|^2 / 2, s the sign of g, so the lobe keeps its digits."""
    k = min(abs(float(g)), max_anisotropy)
    gap = np.asarray(a) - np.asarray(b) if g >= 0 else np.asarray(a) + np.asarray(b)
    d = (1 - k) ** 2 + k * np.einsum("...i,...i->...", gap, gap)
    return (1 - k * k) / (4 * np.pi * d * np.sqrt(d))
