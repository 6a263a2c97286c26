"""NumPy twin of shaders/lib/tonemap_aces.glsl: Narkowicz's fit of the ACES curve."""

from __future__ import annotations

import numpy as np


def tonemap_aces(x: np.ndarray) -> np.ndarray:
    return np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0, 1)
