"""NumPy twin of shaders/lib/sun_disc.glsl."""

from __future__ import annotations

import numpy as np


def sun_disc(directions: np.ndarray, scene) -> np.ndarray:
    """1 inside the sun disc, as lib/sun_disc.glsl (chord-length form)."""
    chord = 2 * np.sin(np.radians(0.25 * scene.sun_angular_diameter_deg))
    gap = directions - scene.sun_direction
    return (np.einsum("...i,...i->...", gap, gap) <= chord * chord).astype(np.float64)
