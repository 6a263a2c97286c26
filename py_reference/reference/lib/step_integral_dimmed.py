"""NumPy twin of shaders/lib/step_integral_dimmed.glsl, float64: the integral over a
step of exp(-(tau0 + rate s)), rate of either sign; expm1 in place of the shader's
series, which exists for float32."""

from __future__ import annotations

import numpy as np


def step_integral_dimmed(rate: np.ndarray, dt, tau0: np.ndarray) -> np.ndarray:
    """Integral over [0, dt] of exp(-(tau0 + rate s)) ds: exp(-tau0) (1 - exp(-rate dt)) / rate,
    dt exp(-tau0) where rate is 0."""
    dt = np.asarray(dt, dtype=np.float64)
    rate = np.asarray(rate, dtype=np.float64)
    start = np.exp(-np.asarray(tau0, dtype=np.float64))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        exact = start * -np.expm1(-rate * dt) / rate
    return np.where(rate != 0, np.where(start > 0, exact, 0.0), start * dt)
