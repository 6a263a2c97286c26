"""GL texture sampling in NumPy: texel centres at (i + 0.5) / size, bilinear, clamp to
edge. Images are (height, width, channels) with rows top-down; uv follows GL, v up."""

from __future__ import annotations

import numpy as np


def pixel_centres(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """u, v of every pixel centre, as (height, width) arrays in image row order."""
    u = (np.arange(width) + 0.5) / width
    v = (np.arange(height)[::-1] + 0.5) / height  # top row has the largest v
    return np.broadcast_to(u[None, :], (height, width)), np.broadcast_to(v[:, None], (height, width))


def bilinear(image: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """image sampled at (u, v) the way GL_LINEAR with GL_CLAMP_TO_EDGE does."""
    height, width = image.shape[:2]
    x = u * width - 0.5
    y = v * height - 0.5  # from the bottom
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[..., None], (y - y0)[..., None]
    xi0 = np.clip(x0, 0, width - 1).astype(np.intp)
    xi1 = np.clip(x0 + 1, 0, width - 1).astype(np.intp)
    # GL row y (from the bottom) is image row height - 1 - y.
    ri0 = height - 1 - np.clip(y0, 0, height - 1).astype(np.intp)
    ri1 = height - 1 - np.clip(y0 + 1, 0, height - 1).astype(np.intp)
    bottom = image[ri0, xi0] * (1 - fx) + image[ri0, xi1] * fx
    top = image[ri1, xi0] * (1 - fx) + image[ri1, xi1] * fx
    return bottom * (1 - fy) + top * fy


def rgba(rgb: np.ndarray) -> np.ndarray:
    """RGB with alpha 1, as every pass writes."""
    return np.concatenate([rgb, np.ones(rgb.shape[:-1] + (1,), rgb.dtype)], axis=-1)
