"""Deterministic synthetic inputs: HDR images with texel-to-texel jumps as large as the
values themselves, at odd sizes, so that the image passes are tested off the scenes."""

from __future__ import annotations

import numpy as np

ODD_SIZE = (317, 191)  # width, height


def hdr_noise(seed: int, size=ODD_SIZE, peak: float = 1e3) -> np.ndarray:
    """Mostly dim texels with rare bright ones (x^8 spreads [0,1) over 8 decades)."""
    rng = np.random.default_rng(seed)
    width, height = size
    image = (rng.random((height, width, 4)) ** 8 * peak).astype(np.float32)
    image[..., 3] = 1.0
    return image


def edge_classes(hits_index: np.ndarray, disc: np.ndarray) -> np.ndarray:
    """True where a pixel's 3x3 neighbourhood sees more than one thing (a primitive, the
    sun, the open sky): the pixels where rasterised and ray-cast shapes may disagree."""
    classes = np.where(hits_index < 0, -1 - disc.astype(int), hits_index)
    height, width = classes.shape
    padded = np.pad(classes, 1, mode="edge")
    edge = np.zeros_like(classes, dtype=bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            edge |= padded[1 + dy : 1 + dy + height, 1 + dx : 1 + dx + width] != classes
    return edge
