"""Exact camera rays against the scene's analytic primitives (not their tessellation),
float64, vectorised over pixels. GL rasterises triangles clipped to the near and far
planes with no culling, so a surface crossing counts when its view depth lies in
[near, far], entering or leaving a shape."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..scene import Scene
from .lib.view_ray import view_directions_from

BACKGROUND = -1


@dataclass(frozen=True)
class Hits:
    directions: np.ndarray  # (h, w, 3) unit world directions of the pixel rays
    index: np.ndarray  # (h, w) primitive index, BACKGROUND where nothing is hit
    normal: np.ndarray  # (h, w, 3) unit world normal facing the camera, where hit
    distance: np.ndarray  # (h, w) distance to the hit along the ray, inf where none


def view_directions(scene: Scene, width: int, height: int) -> np.ndarray:
    """As background.vert/view_ray.glsl: unproject the far-plane point, rotate to world."""
    return view_directions_from(np.linalg.inv(scene.projection(width, height)), scene.camera_to_world(), width, height)


def _crossings(kind: str, o: np.ndarray, d: np.ndarray):
    """Candidate (t, local outward normal, valid) surface crossings of a unit shape
    along o + t d; o and d are (n, 3) or broadcast to it."""
    o, d = np.broadcast_arrays(np.atleast_2d(o), np.atleast_2d(d))
    dot = lambda a, b: np.einsum("ij,ij->i", a, b)  # noqa: E731
    out = []
    with np.errstate(divide="ignore", invalid="ignore"):
        if kind == "sphere":
            a = dot(d, d)
            b = 2 * dot(d, o)
            c = dot(o, o) - 1
            disc = b * b - 4 * a * c
            root = np.sqrt(np.maximum(disc, 0))
            for t in ((-b - root) / (2 * a), (-b + root) / (2 * a)):
                out.append((t, o + t[:, None] * d, disc >= 0))
        elif kind == "box":
            for axis in range(3):
                for sign in (-1.0, 1.0):
                    t = (0.5 * sign - o[:, axis]) / d[:, axis]
                    p = o + t[:, None] * d
                    others = [k for k in range(3) if k != axis]
                    inside = np.all(np.abs(p[:, others]) <= 0.5, axis=1)
                    n = np.zeros_like(p)
                    n[:, axis] = sign
                    out.append((t, n, inside & np.isfinite(t)))
        elif kind == "cylinder":
            a = d[:, 0] ** 2 + d[:, 2] ** 2
            b = 2 * (o[:, 0] * d[:, 0] + o[:, 2] * d[:, 2])
            c = o[:, 0] ** 2 + o[:, 2] ** 2 - 1
            disc = b * b - 4 * a * c
            root = np.sqrt(np.maximum(disc, 0))
            for t in ((-b - root) / (2 * a), (-b + root) / (2 * a)):
                p = o + t[:, None] * d
                n = p * np.array([1.0, 0.0, 1.0])
                out.append((t, n, (disc >= 0) & (a > 0) & (np.abs(p[:, 1]) <= 0.5)))
            for sign in (-1.0, 1.0):
                t = (0.5 * sign - o[:, 1]) / d[:, 1]
                p = o + t[:, None] * d
                n = np.zeros_like(p)
                n[:, 1] = sign
                out.append((t, n, (p[:, 0] ** 2 + p[:, 2] ** 2 <= 1) & np.isfinite(t)))
        elif kind == "plane":
            t = -o[:, 2] / d[:, 2]
            p = o + t[:, None] * d
            n = np.zeros_like(p)
            n[:, 2] = 1.0
            out.append((t, n, np.all(np.abs(p[:, :2]) <= 0.5, axis=1) & np.isfinite(t)))
        else:
            raise ValueError(kind)
    return out


def occluded(scene: Scene, points: np.ndarray, directions: np.ndarray, max_t: np.ndarray | float) -> np.ndarray:
    """Whether anything lies on each segment points + t directions, 0 < t < max_t:
    exact shadow rays for the ground truth."""
    points = np.atleast_2d(points)
    directions = np.broadcast_to(directions, points.shape)
    blocked = np.zeros(len(points), bool)
    for primitive in scene.primitives:
        inverse = np.linalg.inv(primitive.model)
        o = points @ inverse[:3, :3].T + inverse[:3, 3]
        d = directions @ inverse[:3, :3].T
        for t, _, valid in _crossings(primitive.type, o, d):
            blocked |= valid & (t > 1e-6) & (t < max_t)
    return blocked


def primary_distances(scene: Scene, width: int, height: int) -> np.ndarray:
    """Distance from the camera to the nearest surface through each pixel (inf: none)."""
    return primary_hits(scene, width, height).distance


def primary_hits(scene: Scene, width: int, height: int) -> Hits:
    directions = view_directions(scene, width, height)
    flat = directions.reshape(-1, 3)
    forward = -scene.camera_to_world()[:3, 2]
    depth_per_t = flat @ forward  # view depth of the point at distance t along the ray
    best_t = np.full(len(flat), np.inf)
    index = np.full(len(flat), BACKGROUND)
    normal = np.zeros_like(flat)
    origin = np.append(scene.camera_position, 1.0)
    for i, primitive in enumerate(scene.primitives):
        inverse = np.linalg.inv(primitive.model)
        o = (inverse @ origin)[:3]
        d = flat @ inverse[:3, :3].T
        for t, n_local, valid in _crossings(primitive.type, o, d):
            depth = t * depth_per_t
            take = valid & (depth >= scene.near) & (depth <= scene.far) & (t < best_t)
            best_t[take] = t[take]
            index[take] = i
            normal[take] = n_local[take] @ primitive.normal_matrix.T
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    # Light the side in view, as scene_lit.frag does with gl_FrontFacing.
    facing_away = np.einsum("ij,ij->i", normal, flat) > 0
    normal[facing_away] *= -1
    h, w = height, width
    return Hits(directions, index.reshape(h, w), normal.reshape(h, w, 3), best_t.reshape(h, w))


def primitive_colors(scene: Scene) -> np.ndarray:
    return np.array([p.color for p in scene.primitives] or [[0.0, 0.0, 0.0]])
