"""Triangle meshes of the unit primitives, laid out as three.js builds them.

Unit shapes: box [-0.5, 0.5]^3; sphere of radius 1; cylinder of radius 1 along Y from
-0.5 to 0.5; plane [-0.5, 0.5]^2 in XY facing +Z. A primitive's model matrix scales them.
Every triangle winds counter-clockwise seen from the side its normals point to, so
gl_FrontFacing tells the outside.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .paths import SCENES_DIR


@dataclass(frozen=True)
class Mesh:
    positions: np.ndarray  # (n, 3) float32
    normals: np.ndarray  # (n, 3) float32
    indices: np.ndarray  # (m, 3) uint32


def tessellation() -> dict:
    return json.loads((SCENES_DIR / "format" / "tessellation.json").read_text())


def _grid_triangles(rows: int, cols: int) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex grid."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = r * (cols + 1) + c
    b, d = a + 1, a + cols + 1
    e = d + 1
    return np.concatenate([np.stack([a, d, b], -1), np.stack([b, d, e], -1)]).reshape(-1, 3)


def _finish(positions, normals, triangles) -> Mesh:
    """Drop degenerate triangles (sphere poles) and wind the rest to face their normals."""
    positions = np.asarray(positions, dtype=np.float64)
    normals = np.asarray(normals, dtype=np.float64)
    tri = np.asarray(triangles, dtype=np.int64)
    a, b, c = positions[tri[:, 0]], positions[tri[:, 1]], positions[tri[:, 2]]
    face = np.cross(b - a, c - a)
    area2 = np.linalg.norm(face, axis=1)
    tri = tri[area2 > 1e-12]
    face = face[area2 > 1e-12]
    outward = normals[tri].sum(axis=1)
    flip = np.einsum("ij,ij->i", face, outward) < 0
    tri[flip] = tri[flip][:, [0, 2, 1]]
    return Mesh(positions.astype(np.float32), normals.astype(np.float32), tri.astype(np.uint32))


def _sphere(width: int, height: int) -> Mesh:
    phi = np.linspace(0.0, 2.0 * np.pi, width + 1)
    theta = np.linspace(0.0, np.pi, height + 1)
    t, p = np.meshgrid(theta, phi, indexing="ij")
    n = np.stack([-np.cos(p) * np.sin(t), np.cos(t), np.sin(p) * np.sin(t)], -1).reshape(-1, 3)
    return _finish(n, n, _grid_triangles(height, width))


def _cylinder(segments: int) -> Mesh:
    phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)
    y = np.array([0.5, -0.5])
    yy, pp = np.meshgrid(y, phi, indexing="ij")
    side = np.stack([np.sin(pp), yy, np.cos(pp)], -1).reshape(-1, 3)
    side_n = side * np.array([1.0, 0.0, 1.0])
    positions, normals = [side], [side_n]
    triangles = [_grid_triangles(1, segments)]
    count = len(side)
    for cap_y in (0.5, -0.5):
        rim = np.stack([np.sin(phi[:-1]), np.full(segments, cap_y), np.cos(phi[:-1])], -1)
        ring = np.vstack([[0.0, cap_y, 0.0], rim])
        positions.append(ring)
        normals.append(np.tile([0.0, np.sign(cap_y), 0.0], (len(ring), 1)))
        k = np.arange(segments)
        triangles.append(np.stack([np.zeros(segments, int), 1 + k, 1 + (k + 1) % segments], -1) + count)
        count += len(ring)
    return _finish(np.vstack(positions), np.vstack(normals), np.vstack(triangles))


def _box() -> Mesh:
    positions, normals, triangles = [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            u, v = [(axis + 1) % 3, (axis + 2) % 3]
            corners = np.zeros((4, 3))
            corners[:, axis] = 0.5 * sign
            corners[:, u] = [-0.5, 0.5, 0.5, -0.5]
            corners[:, v] = [-0.5, -0.5, 0.5, 0.5]
            normal = np.zeros(3)
            normal[axis] = sign
            base = len(positions) * 4
            positions.append(corners)
            normals.append(np.tile(normal, (4, 1)))
            triangles.append(np.array([[0, 1, 2], [0, 2, 3]]) + base)
    return _finish(np.vstack(positions), np.vstack(normals), np.vstack(triangles))


def _plane() -> Mesh:
    corners = np.array([[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [-0.5, 0.5, 0.0]])
    return _finish(corners, np.tile([0.0, 0.0, 1.0], (4, 1)), [[0, 1, 2], [0, 2, 3]])


@lru_cache(maxsize=None)
def unit_mesh(kind: str) -> Mesh:
    t = tessellation()
    if kind == "sphere":
        return _sphere(t["sphere_width_segments"], t["sphere_height_segments"])
    if kind == "cylinder":
        return _cylinder(t["cylinder_radial_segments"])
    if kind == "box":
        return _box()
    if kind == "plane":
        return _plane()
    raise ValueError(f"no mesh for primitive type {kind!r}")
