"""Reference of the composite pass (composite.frag, lib/upsample_rays.glsl): scene
through the fog plus rays, the rays upsampled when they were made at a lower resolution."""
from __future__ import annotations

import numpy as np

from .depth_gap import depth_gap
from .sampling import bilinear, rgba


def composite(scene: np.ndarray, rays: np.ndarray, volumetric: np.ndarray, depth: np.ndarray | None,
              params: dict, constants: dict) -> np.ndarray:
    method = params["method"]
    color = scene[..., :3].astype(np.float64)
    if method != "screen":
        color = color * volumetric[..., 3:4] + volumetric[..., :3]
    if method != "volumetric":
        color = color + upsample_rays(rays, depth, scene.shape[:2], params["rays_upsample"] == "depth_aware",
                                      constants["BILATERAL_DEPTH_SIGMA"])
    return rgba(color)


def upsample_rays(rays: np.ndarray, depth: np.ndarray | None, full_shape, depth_aware: bool, sigma: float) -> np.ndarray:
    """As lib/upsample_rays.glsl; rows top-down. Low texel i holds the ray of full
    position (i + 0.5) divisor."""
    full_h, full_w = full_shape
    low_h, low_w = rays.shape[:2]
    values = rays[..., :3].astype(np.float64)
    if (low_h, low_w) == (full_h, full_w):
        return values
    divisor = -(-full_w // low_w)
    x = (np.arange(full_w) + 0.5) / divisor  # in low texels, GL order
    y = (np.arange(full_h) + 0.5) / divisor
    if not depth_aware:
        u, v = np.broadcast_arrays((x / low_w)[None, :], (y[::-1] / low_h)[:, None])
        return bilinear(values, u, v)
    x, y = x - 0.5, y - 0.5
    bx, by = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = x - bx, y - by
    full = np.flipud(depth[..., 0].astype(np.float64))  # GL rows
    gl_values = np.flipud(values)
    taps, gaps, weights = [], [], []
    for j in (0, 1):
        for i in (0, 1):
            lx = np.clip(bx + i, 0, low_w - 1)
            ly = np.clip(by + j, 0, low_h - 1)
            sx = np.minimum(lx * divisor + divisor // 2, full_w - 1)
            sy = np.minimum(ly * divisor + divisor // 2, full_h - 1)
            gaps.append(depth_gap(full[np.ix_(sy, sx)], full))
            weights.append(np.outer(fy if j else 1 - fy, fx if i else 1 - fx))
            taps.append(gl_values[np.ix_(ly, lx)])
    best = np.minimum.reduce(gaps)
    weights = [w * np.exp(-(g - best) / sigma) for w, g in zip(weights, gaps)]
    total = sum(weights)
    return np.flipud(sum(w[..., None] * t for w, t in zip(weights, taps)) / total[..., None])
