"""The fog's optical depth in closed form (lib/fog_optical_depth.glsl and its NumPy twin):
against a dense quadrature of the density itself, against each other (float32 against
float64), and at its limits: level and vertical segments, no falloff, a segment that
crosses the ground and the top, a sun at or below the horizon, a channel that does not
attenuate. These are the pieces of the sun's transmittance on its way in (issue 22)."""

from __future__ import annotations

import numpy as np
import pytest
from glsl_eval import evaluate_glsl

from py_reference.reference.lib.fog_density import fog_density
from py_reference.reference.lib.fog_optical_depth import fog_column, fog_optical_depth, sun_transmittance

TOP = 20.0
FALLOFFS = (0.0, 0.05, 0.5)


def segments(n: int, seed: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Random segments from below the ground to above the top, some of them level."""
    rng = np.random.default_rng(seed)
    a = rng.uniform([-30, -4, -30], [30, 28, 30], (n, 3))
    b = rng.uniform([-30, -4, -30], [30, 28, 30], (n, 3))
    b[: n // 8, 1] = a[: n // 8, 1]  # level
    b[n // 8 : n // 4, [0, 2]] = a[n // 8 : n // 4, [0, 2]]  # vertical
    return a, b


def quadrature(a, b, falloff: float, steps: int = 400_000) -> np.ndarray:
    """Midpoint rule over the density of fog_density.glsl's twin (no noise)."""
    params = {"fog_top": TOP, "height_falloff": falloff, "noise_amount": 0.0, "noise_scale": 1.0}
    t = (np.arange(steps) + 0.5) / steps
    out = []
    for p, q in zip(a, b):
        points = p + t[:, None] * (q - p)
        out.append(fog_density(points, params).mean() * np.linalg.norm(q - p))
    return np.array(out)


@pytest.mark.parametrize("falloff", FALLOFFS)
def test_segment_depth_is_the_integral_of_the_density(falloff):
    """The closed form against 400 000 midpoint samples of the density. The density jumps
    to 0 at the top, where the midpoint rule errs by at most one sample's share of the
    segment (density <= 1): |error| <= length / steps; elsewhere it is smooth."""
    a, b = segments(48)
    exact = fog_optical_depth(a, b, TOP, falloff)
    numeric = quadrature(a, b, falloff)
    bound = np.linalg.norm(b - a, axis=1) / 400_000 + 1e-9 * numeric
    assert np.all(np.abs(exact - numeric) <= bound), np.max(np.abs(exact - numeric) / bound)
    assert np.any(exact > 1.0) and np.any(exact == 0.0)  # segments inside the fog and above it


@pytest.mark.parametrize("falloff", FALLOFFS)
def test_a_column_is_a_vertical_segment_to_the_top(falloff):
    """fog_column(y) is the depth of the segment straight up from y past the top, to
    float64 rounding (1e-12 of the value)."""
    y = np.linspace(-5.0, 25.0, 61)
    a = np.stack([np.zeros_like(y), y, np.zeros_like(y)], axis=1)
    b = a + np.array([0.0, 40.0, 0.0])
    column = fog_column(y, TOP, falloff)
    np.testing.assert_allclose(column, fog_optical_depth(a, b, TOP, falloff), rtol=1e-12, atol=1e-12)
    assert np.all(column[y >= TOP] == 0) and np.all(np.diff(column) <= 0)


def test_the_sun_dims_as_the_column_over_its_height():
    """exp(-sigma_t column / L_y): the same as the segment toward the sun through the top;
    a sun at or below the horizon reaches no point inside the layer, except in a channel
    with no extinction, and every point above the layer."""
    to_sun = np.array([0.6, 0.2, 0.2])
    to_sun /= np.linalg.norm(to_sun)
    points = np.array([[0.0, y, 0.0] for y in (-1.0, 0.0, 3.0, 19.9, 20.0, 25.0)])
    sigma_t = np.array([0.035, 0.01, 0.0])
    along = fog_optical_depth(points, points + to_sun * (TOP + 10 - points[:, 1:2]) / to_sun[1], TOP, 0.05)
    expected = np.exp(-sigma_t * along[:, None])
    np.testing.assert_allclose(sun_transmittance(points, to_sun, sigma_t, TOP, 0.05), expected, rtol=1e-12)
    flat = sun_transmittance(points, np.array([1.0, 0.0, 0.0]), sigma_t, TOP, 0.05)
    assert np.all(flat[:4, :2] == 0) and np.all(flat[:, 2] == 1) and np.all(flat[4:] == 1)


# float32 against float64: the largest error is lib/expm1.glsl's, 3.3e-6 relative where
# it switches from its series to exp(x) - 1 (|x| = 0.03, its header), which phi inherits;
# the few other float32 operations (an exp, a product, a quotient) add about 4 ulps (5e-7).
# Measured on Mesa llvmpipe: at most 3.6e-6 relative (the column and a segment of depth
# over 1e-3; shorter ones within 3e-10 absolute), 1.9e-6 (the sun's transmittance).
FLOAT32 = 5e-6


@pytest.mark.parametrize("falloff", FALLOFFS)
def test_glsl_column_and_segment_agree_with_the_reference(gl, falloff):
    a, b = segments(256, seed=3)
    data = np.zeros((16, 16, 4), np.float32)
    data[..., 0] = a[:, 1].reshape(16, 16)
    column = evaluate_glsl(gl, "lib/fog_optical_depth.glsl", f"fogColumn(q.x, {TOP:.1f}, {falloff:.6f})", data)
    expected = fog_column(data[..., 0].astype(np.float64), TOP, falloff)
    np.testing.assert_allclose(column, expected, rtol=FLOAT32, atol=1e-30)
    a32, b32 = a.astype(np.float32), b.astype(np.float32)
    grid = np.concatenate([a32, b32], axis=1)  # 16 segments per draw: a in the texel, b in the expression
    out = []
    for row in grid.reshape(16, 16, 6):
        data = np.zeros((1, 16, 4), np.float32)
        data[0, :, :3] = row[:, :3]
        ends = ", ".join(f"vec3({float(x)!r}, {float(y)!r}, {float(z)!r})" for x, y, z in row[:, 3:])
        expression = f"fogSegmentDepth(q.xyz, vec3[16]({ends})[int(gl_FragCoord.x)], {TOP:.1f}, {falloff:.6f})"
        out.append(evaluate_glsl(gl, "lib/fog_optical_depth.glsl", expression, data)[0])
    expected = fog_optical_depth(a32.astype(np.float64), b32.astype(np.float64), TOP, falloff)
    np.testing.assert_allclose(np.concatenate(out), expected, rtol=FLOAT32, atol=1e-9)  # short ones: 3e-10 measured


def test_glsl_sun_transmittance_agrees_with_the_reference(gl):
    y = np.linspace(-2.0, 24.0, 64, dtype=np.float32)
    data = np.zeros((1, 64, 4), np.float32)
    data[0, :, 1] = y
    for to_sun in ((0.6, 0.2, 0.2), (0.8, 0.0, 0.6), (0.3, 0.9, 0.3)):
        d = np.array(to_sun) / np.linalg.norm(to_sun)
        for channel, sigma in enumerate((0.035, 0.2, 0.0)):
            sun = ", ".join(repr(float(c)) for c in d)
            expression = f"sunTransmittance(q.xyz, vec3({sun}), vec3({sigma!r}), {TOP:.1f}, 0.05).x"
            got = evaluate_glsl(gl, "lib/fog_optical_depth.glsl", expression, data)[0]
            expected = sun_transmittance(data[0, :, :3].astype(np.float64), d, np.full(3, sigma), TOP, 0.05)[:, 0]
            np.testing.assert_allclose(got, expected, rtol=FLOAT32, atol=1e-30, err_msg=f"{to_sun} {sigma}")
            assert np.all(np.isfinite(got)), channel
