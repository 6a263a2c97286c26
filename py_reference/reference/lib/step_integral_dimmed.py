"""NumPy twin of shaders/lib/step_integral_dimmed.glsl, float64: the integral over a
step of exp(-(tau0 + rate s)), rate of either sign; expm1 in place of the shader's
series, which exists for float32."""

from __future__ import annotations

import numpy as np


def step_integral_dimmed(rate: np.ndarray, dt, tau0: np.ndarray) -> np.ndarray:
    """Integral over [0, dt] of exp(-(tau0 + rate s)) ds: exp(-tau0) (1 - exp(-rate dt)) / rate,
    dt exp(-tau0) where rate is 0. Where |rate dt| is large it is the difference of the two
    ends' exponentials, each taken alone, as the shader takes it: with the rate negative
    (light that grows along the ray, a sun near the horizon) exp(-tau0) may underflow
    while the far end's does not, and exp(-tau0) times expm1 would be 0 x inf."""
    dt = np.asarray(dt, dtype=np.float64)
    rate = np.asarray(rate, dtype=np.float64)
    tau0 = np.asarray(tau0, dtype=np.float64)
    x = rate * dt
    start = np.exp(-tau0)
    near = np.abs(x) < 0.1  # the ends' exponentials within 11 % of each other: expm1 keeps the digits
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        close = start * -np.expm1(-x) / rate
        apart = (start - np.exp(-(tau0 + x))) / rate
    return np.where(rate != 0, np.where(near, close, apart), start * dt)
