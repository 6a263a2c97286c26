"""NumPy twin of shaders/lib/cone_segment.glsl, float64, vectorised over rays: the part of
each ray inside a light's cone."""

from __future__ import annotations

import numpy as np

FAR = 1e30


def cone_segment(origin, directions, apex, axis, cos_cone: float, start, end):
    """(t0, t1) per ray: the part of [start, end] of origin + t directions inside the cone
    dot(p - apex, axis) >= cos_cone |p - apex|; t0 >= t1 where it misses. A cone of
    cos_cone <= 0 returns [start, end]."""
    start = np.asarray(start, float)
    end = np.asarray(end, float)
    if cos_cone <= 0:
        return start.copy(), end.copy()
    v = np.asarray(origin, float) - np.asarray(apex, float)
    d_a = directions @ axis
    v_a = float(v @ axis)
    c2 = cos_cone * cos_cone
    a = d_a * d_a - c2
    b = v_a * d_a - c2 * (directions @ v)
    c = v_a * v_a - c2 * float(v @ v)
    with np.errstate(divide="ignore", invalid="ignore"):
        crossing = -v_a / d_a
        moving = np.abs(d_a) > 1e-12
        half_low = np.where(moving & (d_a > 0), crossing, -FAR)
        half_high = np.where(moving & (d_a < 0), crossing, FAR)
        behind = ~moving & (v_a < 0)
        disc = b * b - a * c
        root = np.sqrt(np.maximum(disc, 0.0))
        q = -(b + np.where(b >= 0, root, -root))
        r0 = q / a
        r1 = np.where(q != 0, c / q, r0)
        low, high = np.minimum(r0, r1), np.maximum(r0, r1)
        linear_at = -c / (2 * b)
    flat = np.abs(a) < 1e-9
    # Where q >= 0 (see the shader): between the roots for a < 0; for a > 0 the light's
    # side of them; linear for a cone's surface direction.
    in_low = np.where(a < 0, low, np.where(d_a > 0, high, -FAR))
    in_high = np.where(a < 0, high, np.where(d_a > 0, FAR, low))
    no_roots = disc < 0
    in_low = np.where(no_roots, np.where(a < 0, FAR, half_low), in_low)
    in_high = np.where(no_roots, np.where(a < 0, -FAR, half_high), in_high)
    level = np.abs(b) < 1e-20
    lin_low = np.where(level, np.where(c >= 0, half_low, FAR), np.where(b > 0, linear_at, -FAR))
    lin_high = np.where(level, np.where(c >= 0, half_high, -FAR), np.where(b > 0, FAR, linear_at))
    in_low = np.where(flat, lin_low, in_low)
    in_high = np.where(flat, lin_high, in_high)
    t0 = np.maximum(np.maximum(in_low, half_low), start)
    t1 = np.minimum(np.minimum(in_high, half_high), end)
    missed = behind | ~(t0 < t1)
    return np.where(missed, end, t0), np.where(missed, end, t1)
