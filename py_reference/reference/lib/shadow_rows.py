"""NumPy twin of shaders/lib/shadow_rows.glsl, float64: each epipolar slice's row of the
sun's orthographic shadow map, the half-line from the eye's point in the map along which
the slice's plane meets it, sampled a texel apart from where it enters the map."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import shadow_rows
from . import epipolar_lines as el
from .view_ray import view_directions_at


@dataclass
class Rows:
    origin: np.ndarray  # (2,) the eye's point in the map, in texels
    direction: np.ndarray  # (slices, 2) unit
    start: np.ndarray  # (slices,) where each half-line enters the map (inf: never)
    samples: int


def map_point(point, view, projection, map_size) -> np.ndarray:
    """A world point's place in an orthographic map, in texels (shadowMapPoint)."""
    clip = (np.asarray(projection) @ (np.asarray(view) @ np.append(np.asarray(point, float), 1.0)))[:2]
    return (clip * 0.5 + 0.5) * np.asarray(map_size, float)


def rows_of(lines: el.Lines, bindings: dict, map_size: tuple[int, int]) -> Rows:
    """Every slice's row for the camera and sun of `bindings` (shadowRowOf)."""
    view, projection = np.asarray(bindings["sunShadowViewMatrix"]), np.asarray(bindings["sunShadowProjectionMatrix"])
    size = np.asarray(map_size, float)
    origin = map_point(bindings["cameraPosition"], view, projection, map_size)
    ends = el.end(lines, np.arange(lines.slices)) / lines.size
    rays = view_directions_at(bindings["projectionMatrixInverse"], bindings["cameraMatrixWorld"], ends)
    rate = (rays @ view[:3, :3].T) @ projection[:2, :3].T * 0.5 * size
    length = np.linalg.norm(rate, axis=1)
    direction = np.where((length > 1e-12)[:, None], rate / np.maximum(length, 1e-300)[:, None], [1.0, 0.0])
    enter = np.zeros(lines.slices)
    for axis in range(2):
        d, o = direction[:, axis], origin[axis]
        moving = np.abs(d) >= 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            near = np.minimum((0.0 - o) / d, (size[axis] - o) / d)
        outside = o < 0 or o >= size[axis]
        enter = np.where(moving, np.maximum(enter, near), np.inf if outside else enter)
    return Rows(origin, direction, enter, shadow_rows.row_samples(map_size))


def row_samples(rows: Rows, shadow_map: np.ndarray, empty: float) -> np.ndarray:
    """(slices, samples) the occluder of every sample of every row (shadowRowSample):
    the map's texel at its centre, `empty` past the map or where nothing was drawn. The
    map in image rows (top first) as every image here."""
    height, width = shadow_map.shape[:2]
    k = np.arange(rows.samples) + 0.5
    with np.errstate(invalid="ignore"):
        at = rows.origin + (rows.start[:, None] + k)[..., None] * rows.direction[:, None, :]
    at = np.nan_to_num(at, nan=-1.0, posinf=-1.0, neginf=-1.0)
    x, y = np.floor(at[..., 0]).astype(np.int64), np.floor(at[..., 1]).astype(np.int64)
    inside = (x >= 0) & (y >= 0) & (x < width) & (y < height) & np.isfinite(rows.start)[:, None]
    occluder = shadow_map[height - 1 - np.clip(y, 0, height - 1), np.clip(x, 0, width - 1), 0].astype(np.float64)
    return np.where(inside & (occluder > 0), occluder, empty)
