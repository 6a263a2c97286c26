"""NumPy twin of shaders/lib/scene_through_fog.glsl."""

from __future__ import annotations

import numpy as np


def scene_through_fog(color: np.ndarray, fog: np.ndarray) -> np.ndarray:
    """The scene's colour dimmed by the fog's transmittance (alpha), plus the light it scatters in."""
    return color * fog[..., 3:4] + fog[..., :3]
