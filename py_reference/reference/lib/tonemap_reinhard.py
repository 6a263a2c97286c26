"""NumPy twin of shaders/lib/tonemap_reinhard.glsl."""

from __future__ import annotations

import numpy as np


def tonemap_reinhard(x: np.ndarray) -> np.ndarray:
    return x / (1 + x)
