"""Reference of the composite pass (composite.frag): scene through the fog plus rays."""
from __future__ import annotations

import numpy as np

from .sampling import rgba


def composite(scene: np.ndarray, rays: np.ndarray, volumetric: np.ndarray, method: str) -> np.ndarray:
    color = scene[..., :3].astype(np.float64)
    if method != "screen":
        color = color * volumetric[..., 3:4] + volumetric[..., :3]
    if method != "volumetric":
        color = color + rays[..., :3]
    return rgba(color)
