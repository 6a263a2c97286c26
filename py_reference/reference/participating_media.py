"""The medium's pieces in float64: phase function, step integral, density, noise.
Written from the formulas, not from the GLSL; the tests hold the two together."""

from __future__ import annotations

import numpy as np


def henyey_greenstein(g: float, a: np.ndarray, b: np.ndarray, max_anisotropy: float) -> np.ndarray:
    """p(theta) for the angle between unit vectors a and b (broadcast over leading axes),
    with 1 - s cos(theta) = |a - s b|^2 / 2, s the sign of g, so the lobe keeps its digits."""
    k = min(abs(float(g)), max_anisotropy)
    gap = np.asarray(a) - np.asarray(b) if g >= 0 else np.asarray(a) + np.asarray(b)
    d = (1 - k) ** 2 + k * np.einsum("...i,...i->...", gap, gap)
    return (1 - k * k) / (4 * np.pi * d * np.sqrt(d))


def step_integral(sigma_t: np.ndarray, dt) -> np.ndarray:
    """Integral over [0, dt] of exp(-sigma_t s) ds; expm1 keeps every digit as sigma_t -> 0."""
    dt = np.asarray(dt, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        exact = -np.expm1(-sigma_t * dt) / sigma_t
    return np.where(sigma_t > 0, exact, dt)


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


def fog_density(p: np.ndarray, params: dict) -> np.ndarray:
    """Relative density: exp(-falloff * height above y = 0) up to fog_top (0 above it),
    times 1 + a (2 noise - 1)."""
    height = np.exp(-params["height_falloff"] * np.maximum(p[..., 1], 0))
    height = np.where(p[..., 1] > params["fog_top"], 0.0, height)
    amount = params["noise_amount"]
    if amount <= 0:
        return height
    return height * (1 + amount * (2 * value_noise3(p * params["noise_scale"]) - 1))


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
