"""NumPy twin of shaders/lib/interleaved_gradient_noise.glsl (Jimenez 2014)."""

from __future__ import annotations

import numpy as np


def interleaved_gradient_noise(x, y) -> np.ndarray:
    """lib/interleaved_gradient_noise.glsl, in float32 as the shader computes it."""
    f32 = np.float32
    inner = np.mod(np.asarray(x, f32) * f32(0.06711056) + np.asarray(y, f32) * f32(0.00583715), f32(1.0))
    return np.mod(f32(52.9829189) * inner, f32(1.0)).astype(np.float64)
