"""NumPy twin of shaders/lib/shadow_lookup.glsl, vectorised over points."""

from __future__ import annotations

import numpy as np


def shadow_visibility(shadow_map: np.ndarray, view: np.ndarray, projection: np.ndarray, points, bias: float):
    """As lib/shadow_lookup.glsl: nearest texel of a linear-depth shadow map."""
    view_points = points @ view[:3, :3].T + view[:3, 3]
    clip = view_points @ projection[:3, :3].T + projection[:3, 3]
    w = view_points @ projection[3, :3] + projection[3, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = clip[:, :2] / w[:, None] * 0.5 + 0.5
    height, width = shadow_map.shape[:2]
    outside = (w <= 0) | np.any(~np.isfinite(uv) | (uv < 0) | (uv >= 1), axis=1)
    ix = np.clip(np.floor(np.nan_to_num(uv[:, 0]) * width), 0, width - 1).astype(np.intp)
    iy = np.clip(np.floor(np.nan_to_num(uv[:, 1]) * height), 0, height - 1).astype(np.intp)
    occluder = shadow_map[height - 1 - iy, ix, 0].astype(np.float64)
    return (outside | (occluder <= 0) | (-view_points[:, 2] <= occluder + bias)).astype(np.float64)
