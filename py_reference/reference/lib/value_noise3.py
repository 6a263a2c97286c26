"""NumPy twin of shaders/lib/value_noise3.glsl: the same lattice hash in wrapping
uint32 arithmetic, the same smoothstep weights, float64."""

from __future__ import annotations

import numpy as np


def _lattice(cells: np.ndarray) -> np.ndarray:
    """Hash of integer lattice points, in wrapping uint32 arithmetic like the shader's."""
    u = (cells + 65536).astype(np.uint32) * np.array([1597334677, 3812015801, 2798796415], dtype=np.uint32)
    h = (u[..., 0] ^ u[..., 1] ^ u[..., 2]) * np.uint32(1597334677)
    h ^= h >> np.uint32(16)
    h *= np.uint32(2246822519)
    h ^= h >> np.uint32(13)
    return (h >> np.uint32(8)).astype(np.float64) / 16777216.0


def value_noise3(p: np.ndarray) -> np.ndarray:
    cell = np.floor(p)
    f = p - cell
    w = f * f * (3 - 2 * f)
    c = cell.astype(np.int64)
    corner = lambda dx, dy, dz: _lattice(c + np.array([dx, dy, dz]))  # noqa: E731
    lerp = lambda a, b, t: a + (b - a) * t  # noqa: E731
    x00 = lerp(corner(0, 0, 0), corner(1, 0, 0), w[..., 0])
    x10 = lerp(corner(0, 1, 0), corner(1, 1, 0), w[..., 0])
    x01 = lerp(corner(0, 0, 1), corner(1, 0, 1), w[..., 0])
    x11 = lerp(corner(0, 1, 1), corner(1, 1, 1), w[..., 0])
    return lerp(lerp(x00, x10, w[..., 1]), lerp(x01, x11, w[..., 1]), w[..., 2])
