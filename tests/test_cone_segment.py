"""The part of a ray inside a spot light's cone (lib/cone_segment.glsl and its NumPy twin):
against the cone's own test at points along random rays, and the shader against the twin.
Under integration spans the spot's steps cover only that part."""

from __future__ import annotations

import numpy as np
import pytest
from glsl_eval import evaluate_glsl

from py_reference.reference.lib.cone_segment import cone_segment

RANGE = (0.0, 40.0)


def random_cones(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        axis = rng.normal(size=3)
        yield rng.uniform(-5, 5, 3), axis / np.linalg.norm(axis), float(np.cos(np.radians(rng.uniform(3, 85))))


def random_rays(rng, count: int):
    directions = rng.normal(size=(count, 3))
    return rng.uniform(-8, 8, 3), directions / np.linalg.norm(directions, axis=1, keepdims=True)


@pytest.mark.parametrize("seed", range(4))
def test_the_segment_is_where_the_cone_test_holds(seed):
    """At 4001 points of each ray in [0, 40], a point the spot's own test puts inside lies
    in the segment, and a point of the segment (a sample's spacing in from its ends) is
    inside: nothing of the cone is cut off, nothing outside it is marched."""
    rng = np.random.default_rng(100 + seed)
    t = np.linspace(*RANGE, 4001)
    spacing = t[1] - t[0]
    hits = 0
    for apex, axis, cos_cone in random_cones(seed, 25):
        origin, directions = random_rays(rng, 200)
        start, end = np.full(len(directions), RANGE[0]), np.full(len(directions), RANGE[1])
        t0, t1 = cone_segment(origin, directions, apex, axis, cos_cone, start, end)
        points = origin + t[None, :, None] * directions[:, None, :] - apex
        distance = np.linalg.norm(points, axis=-1)
        inside = points @ axis >= cos_cone * distance
        present = t0 < t1
        hits += int(present.sum())
        within = (t[None, :] >= t0[:, None] - spacing) & (t[None, :] <= t1[:, None] + spacing) & present[:, None]
        assert not (inside & ~within).any(), "a point inside the cone lies outside the segment"
        deep = (t[None, :] > t0[:, None] + spacing) & (t[None, :] < t1[:, None] - spacing) & present[:, None]
        assert inside[deep].all(), "a point of the segment is outside the cone"
    assert hits > 200, f"only {hits} rays met a cone: the test says little"


def test_a_cone_wider_than_a_half_space_returns_the_whole_range():
    """Past 90 degrees the cone is no longer convex: nothing is clipped (never too little)."""
    origin, directions = np.zeros(3), np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    start, end = np.array([0.0, 0.0]), np.array([5.0, 5.0])
    t0, t1 = cone_segment(origin, directions, np.zeros(3), np.array([0.0, 1.0, 0.0]), -0.2, start, end)
    np.testing.assert_array_equal(t0, start)
    np.testing.assert_array_equal(t1, end)


@pytest.mark.parametrize("seed", range(3))
def test_the_shader_matches_its_twin(gl, seed):
    """float32 against float64 over 4096 rays a cone: the ends agree within 2 mm. Measured
    6.8e-4 m at worst, on rays that graze the cone, where the two roots nearly meet and
    float32 keeps about half its digits of them (sqrt(6e-8) of a 10 m scale is 2.4e-3).
    Such a ray may meet the cone in one and miss it in the other (measured: none of
    15660 hits; bound 1 %)."""
    rng = np.random.default_rng(200 + seed)
    for apex, axis, cos_cone in random_cones(seed, 4):
        origin, directions = random_rays(rng, 4096)
        data = np.zeros((64, 64, 4), np.float32)
        data[..., :3] = directions.reshape(64, 64, 3)
        vec = lambda v: "vec3({:.9g}, {:.9g}, {:.9g})".format(*v)  # noqa: E731
        call = f"coneSegment({vec(origin)}, q.xyz, {vec(apex)}, {vec(axis)}, {cos_cone:.9g}, vec2{RANGE})"
        shader = [evaluate_glsl(gl, "lib/cone_segment.glsl", f"{call}.{c}", data).reshape(-1) for c in "xy"]
        start, end = np.full(4096, RANGE[0]), np.full(4096, RANGE[1])
        t0, t1 = cone_segment(origin, directions.astype(np.float32).astype(float), apex, axis, cos_cone, start, end)
        hit, shader_hit = t0 < t1, shader[0] < shader[1]
        assert (hit != shader_hit).mean() <= 0.01
        both = hit & shader_hit
        assert np.abs(shader[0][both] - t0[both]).max(initial=0) <= 2e-3
        assert np.abs(shader[1][both] - t1[both]).max(initial=0) <= 2e-3
