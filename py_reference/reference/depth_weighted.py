"""The depth-weighted bilinear upsample shared by two references: the ray-marched light
(volumetric_upsample.frag) and reduced-resolution rays (lib/upsample_rays.glsl). A
full-resolution pixel reads its four nearest low texels, each with its bilinear weight
times exp(-(gap - best gap) / sigma), the gap being how far the texel's depth is from the
pixel's (depth_gap.py); the texels' depths are the caller's (each shader has its own
rule for them). Arrays in GL row order, bottom first."""

from __future__ import annotations

import numpy as np

from .lib.depth_gap import depth_gap


def depth_weighted(
    values: np.ndarray, low_depth: np.ndarray, full_depth: np.ndarray, divisor: int, sigma: float | None
) -> np.ndarray:
    """values (low_h, low_w, c), low_depth (low_h, low_w), full_depth (full_h, full_w);
    sigma None: bilinear weights alone."""
    full_h, full_w = full_depth.shape
    low_h, low_w = low_depth.shape
    x = (np.arange(full_w) + 0.5) / divisor - 0.5
    y = (np.arange(full_h) + 0.5) / divisor - 0.5
    bx, by = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = x - bx, y - by
    taps, gaps, weights = [], [], []
    for j in (0, 1):
        for i in (0, 1):
            lx = np.clip(bx + i, 0, low_w - 1)
            ly = np.clip(by + j, 0, low_h - 1)
            gaps.append(depth_gap(low_depth[np.ix_(ly, lx)], full_depth))
            # Held above 0 as volumetric_upsample.frag holds it: at an odd divisor a pixel can
            # sit on a texel's centre, where two of the four have no bilinear weight (at 2
            # and 4 the least weight is 1/64, and this changes nothing).
            weights.append(np.maximum(np.outer(fy if j else 1 - fy, fx if i else 1 - fx), 1e-6))
            taps.append(values[np.ix_(ly, lx)])
    if sigma is not None:
        # Relative to the best match: where every neighbour lies across an edge, the least
        # different one still counts fully, so nothing underflows to 0/0.
        best = np.minimum.reduce(gaps)
        weights = [w * np.exp(-(g - best) / sigma) for w, g in zip(weights, gaps)]
    total = sum(weights)
    return sum(w[..., None] * t for w, t in zip(weights, taps)) / total[..., None]
