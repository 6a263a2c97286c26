"""NumPy twin of shaders/lib/fog_density.glsl, float64."""

from __future__ import annotations

import numpy as np

from .value_noise3 import value_noise3


def fog_density(p: np.ndarray, params: dict) -> np.ndarray:
    """Relative density: exp(-falloff * height above y = 0) up to fog_top (0 above it),
    times 1 + a (2 noise - 1)."""
    height = np.exp(-params["height_falloff"] * np.maximum(p[..., 1], 0))
    height = np.where(p[..., 1] > params["fog_top"], 0.0, height)
    amount = params["noise_amount"]
    if amount <= 0:
        return height
    return height * (1 + amount * (2 * value_noise3(p * params["noise_scale"]) - 1))
