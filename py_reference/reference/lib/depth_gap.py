"""NumPy twin of shaders/lib/depth_gap.glsl: how unlike two view depths are, for depth-aware upsampling."""

from __future__ import annotations

import numpy as np


def depth_gap(there: np.ndarray, here: np.ndarray) -> np.ndarray:
    """Relative depth difference; sky (0) is infinitely far: alike with sky, unlike anything else."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((here <= 0) | (there <= 0), np.where(here == there, 0.0, 1e30), np.abs(there - here) / here)
