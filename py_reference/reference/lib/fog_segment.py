"""NumPy twin of shaders/lib/fog_segment.glsl, vectorised over rays."""

from __future__ import annotations

import numpy as np


def fog_segment(origin, directions, ray_end, fog_top):
    """As lib/fog_segment.glsl: (enter, exit) of each ray's part inside y <= fog_top,
    within [0, ray_end]; enter >= exit where the ray misses the layer."""
    above = origin[1] - fog_top
    dy = directions[:, 1]
    level = np.abs(dy) < 1e-12
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = np.where(level, np.inf, -above / np.where(level, 1.0, dy))
    if above > 0:
        enter = np.where(~level & (dy < 0), np.minimum(crossing, ray_end), ray_end)
        return enter, np.broadcast_to(np.asarray(ray_end, float), enter.shape).copy()
    exit_ = np.where(~level & (dy > 0), np.minimum(crossing, ray_end), ray_end)
    return np.zeros_like(exit_), exit_
