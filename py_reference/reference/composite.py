"""Reference of the composite pass (composite.frag): a plain sum in linear HDR."""
from __future__ import annotations

import numpy as np

from .sampling import rgba


def composite(scene: np.ndarray, rays: np.ndarray) -> np.ndarray:
    return rgba(scene[..., :3].astype(np.float64) + rays[..., :3])
