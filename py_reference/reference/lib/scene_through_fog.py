"""NumPy twin of shaders/lib/scene_through_fog.glsl."""

from __future__ import annotations

import numpy as np


def fog_transmittance(fog: np.ndarray, extinction) -> np.ndarray:
    """What each channel keeps behind the fog, exp(-extinction D) (..., 3): D is the density
    integrated along the ray, the fog pass's alpha; extinction, sigma_s + sigma_a."""
    return np.exp(-np.asarray(extinction, float) * np.asarray(fog, float)[..., 3:4])


def scene_through_fog(color: np.ndarray, fog: np.ndarray, extinction) -> np.ndarray:
    """The scene's colour dimmed per channel by the fog's transmittance, plus the light it
    scatters in."""
    return color * fog_transmittance(fog, extinction) + fog[..., :3]
