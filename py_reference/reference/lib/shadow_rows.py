"""NumPy twin of shaders/lib/shadow_rows.glsl, float64, vectorised over slices: each
epipolar slice's row of the sun's orthographic shadow map, the texels that the half-line
from the eye's point in the map (along which the slice's plane meets it) crosses, column
by column of the map along the half-line's major axis: A where it enters a column, B
where it leaves it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import shadow_rows
from . import epipolar_lines as el
from .view_ray import view_directions_at


@dataclass
class Rows:
    origin: np.ndarray  # (slices, 2) the eye's point in the map, (major, minor)
    slope: np.ndarray  # (slices,) the minor coordinate's change per unit of the major one
    major: np.ndarray  # (slices,) 0: x, 1: y
    step: np.ndarray  # (slices,) +1 or -1
    first: np.ndarray  # (slices,) the column where the half-line enters the map
    meets: np.ndarray  # (slices,) whether it meets the map at all
    size: np.ndarray  # (slices, 2) the map's, (major, minor)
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
    major = np.where(np.abs(direction[:, 0]) >= np.abs(direction[:, 1]), 0, 1)
    swap = (major == 1)[:, None]
    o = np.where(swap, origin[::-1], origin)
    d = np.where(swap, direction[:, ::-1], direction)
    sizes = np.where(swap, size[::-1], size)
    enter, leave = np.zeros(lines.slices), np.full(lines.slices, 1e30)
    for axis in range(2):
        v, at = d[:, axis], o[:, axis]
        moving = np.abs(v) >= 1e-12
        with np.errstate(divide="ignore", invalid="ignore"):
            a, b = (0.0 - at) / v, (sizes[:, axis] - at) / v
        enter = np.where(moving, np.maximum(enter, np.minimum(a, b)), enter)
        outside = (at < 0) | (at >= sizes[:, axis])
        leave = np.where(moving, np.minimum(leave, np.maximum(a, b)), np.where(outside, -1.0, leave))
    meets = enter < leave
    with np.errstate(invalid="ignore", over="ignore"):
        entry = o[:, 0] + (enter + 1e-4) * d[:, 0]
    first = np.clip(np.floor(np.nan_to_num(entry)), 0, sizes[:, 0] - 1).astype(np.int64)
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = d[:, 1] / d[:, 0]
    step = np.where(d[:, 0] >= 0, 1, -1)
    return Rows(o, slope, major, step, first, meets, sizes.astype(np.int64), shadow_rows.row_samples(map_size))


def column_bounds(rows: Rows, slices, k) -> tuple[np.ndarray, np.ndarray]:
    """Column k's major coordinates where the line enters it and leaves it (shadowRowColumnBounds)."""
    c = (rows.first[slices] + rows.step[slices] * k).astype(float)
    forward = rows.step[slices] > 0
    return np.where(forward, c, c + 1.0), np.where(forward, c + 1.0, c)


def minor_at(rows: Rows, slices, at) -> np.ndarray:
    """The line's minor coordinate at major coordinate `at` (shadowRowMinorAt)."""
    return rows.origin[slices, 1] + (at - rows.origin[slices, 0]) * rows.slope[slices]


def across(rows: Rows, slices, k) -> tuple[np.ndarray, np.ndarray]:
    """Column k's minor indices where the line enters and leaves it (shadowRowAcross)."""
    enter, leave = column_bounds(rows, slices, k)
    return np.floor(minor_at(rows, slices, enter)).astype(np.int64), np.floor(minor_at(rows, slices, leave)).astype(
        np.int64
    )


def crossing(rows: Rows, slices, k) -> np.ndarray:
    """Where in column k (a major coordinate) the line crosses from A to B (shadowRowCrossing)."""
    a, b = across(rows, slices, k)
    boundary = np.maximum(a, b).astype(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        at = rows.origin[slices, 0] + (boundary - rows.origin[slices, 1]) / rows.slope[slices]
    return np.where(a == b, column_bounds(rows, slices, k)[1], at)


def column_occluders(rows: Rows, shadow_map: np.ndarray, empty: float) -> np.ndarray:
    """(slices, samples, 2) the occluders A and B of every column of every row
    (shadowRowColumnOccluders): SHADOW_TILE_EMPTY past the map or where nothing was drawn.
    The map in image rows (top first) as every image here."""
    height = shadow_map.shape[0]
    slices = np.arange(len(rows.first))[:, None]
    k = np.arange(rows.samples)[None, :]
    column = rows.first[slices] + rows.step[slices] * k
    out = np.full((len(rows.first), rows.samples, 2), empty)
    for side, minor in enumerate(across(rows, slices, k)):
        inside = (
            rows.meets[slices]
            & (column >= 0)
            & (column < rows.size[slices, 0])
            & (minor >= 0)
            & (minor < rows.size[slices, 1])
        )
        x = np.where(rows.major[slices] == 0, column, minor)
        y = np.where(rows.major[slices] == 0, minor, column)
        occluder = shadow_map[height - 1 - np.clip(y, 0, height - 1), np.clip(x, 0, shadow_map.shape[1] - 1), 0]
        out[..., side] = np.where(inside & (occluder > 0), occluder.astype(np.float64), empty)
    return out
