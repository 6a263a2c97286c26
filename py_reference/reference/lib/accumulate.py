"""NumPy twin of shaders/lib/accumulate.glsl."""

from __future__ import annotations

import numpy as np


def accumulate(color: np.ndarray, history: np.ndarray, max_frames: int) -> np.ndarray:
    """lib/accumulate.glsl: the frame blended into the mean of the frames before it."""
    count = np.minimum(history[..., 3:4].astype(np.float64), max_frames - 1)
    mean = history[..., :3] + (color - history[..., :3]) / (count + 1)
    return np.concatenate([mean, count + 1], axis=-1)
