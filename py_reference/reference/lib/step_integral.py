"""NumPy twin of shaders/lib/step_integral.glsl, float64: expm1 in place of the
shader's series, which exists for float32."""

from __future__ import annotations

import numpy as np


def step_integral(sigma_t: np.ndarray, dt) -> np.ndarray:
    """Integral over [0, dt] of exp(-sigma_t s) ds; expm1 keeps every digit as sigma_t -> 0."""
    dt = np.asarray(dt, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        exact = -np.expm1(-sigma_t * dt) / sigma_t
    return np.where(sigma_t > 0, exact, dt)
