"""NumPy twin of shaders/lib/epipolar_lines.glsl: lines on the screen from the sun's
projection to points spread evenly along the part of the screen's border where they
leave it, each sampled evenly over its part on the screen, laid out slice after slice in
a target of the march's size. Positions in pixels, GL's way up; the border measured
counter-clockwise from the bottom-left corner; float64 throughout."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...epipolar_layout import layout  # noqa: F401 (epipolarLayout's twin, read by the planner's sizes too)


@dataclass(frozen=True)
class Lines:
    size: np.ndarray  # (2,) the screen in pixels
    origin: np.ndarray  # (2,) where the lines meet
    first: float  # the border coordinate where the slices' share of the border begins
    span: float  # its length
    around: bool  # the point on the screen: slices all round it, wrapping
    slices: int
    samples: int

    @property
    def perimeter(self) -> float:
        return 2.0 * float(self.size.sum())


def lines(sun_clip, size: tuple[int, int], slices: int, samples: int, reach: float) -> Lines:
    """As epipolarLines: sun_clip = projection @ view @ (to_sun, 0)."""
    sun_clip = np.asarray(sun_clip, float)
    held = max(abs(sun_clip[3]), float(np.hypot(*sun_clip[:2])) / reach)
    ndc = sun_clip[:2] / (-held if sun_clip[3] < 0 else held)
    size_ = np.asarray(size, float)
    origin = (ndc * 0.5 + 0.5) * size_
    w, h = size_
    # The sides a line leaves across (bottom, right, top, left): those whose inner
    # half-plane holds the point; off the screen they are consecutive.
    leaves = [origin[1] > 0, origin[0] < w, origin[1] < h, origin[0] > 0]
    starts, lengths = [0.0, w, w + h, 2 * w + h], [w, h, w, h]
    around = all(leaves)
    first = 0.0
    if not around:
        first = next(starts[k] for k in range(4) if leaves[k] and not leaves[(k + 3) % 4])
    span = float(sum(length for length, leave in zip(lengths, leaves) if leave))
    return Lines(size_, origin, first, span, around, slices, samples)


def border_point(size: np.ndarray, at) -> np.ndarray:
    """(..., 2) the border's points at border coordinates `at` (modulo the perimeter)."""
    w, h = size
    p = np.mod(np.asarray(at, float), 2 * (w + h))
    x = np.select([p < w, p < w + h, p < 2 * w + h], [p, np.full_like(p, w), w - (p - w - h)], 0.0)
    y = np.select([p < w, p < w + h, p < 2 * w + h], [np.zeros_like(p), p - w, np.full_like(p, h)], h - (p - 2 * w - h))
    return np.stack([x, y], axis=-1)


def end(lines_: Lines, slice_) -> np.ndarray:
    """(..., 2) slices' border points (real numbers: centres at integers)."""
    return border_point(lines_.size, lines_.first + (np.asarray(slice_, float) + 0.5) * lines_.span / lines_.slices)


def segment(lines_: Lines, end_: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(enter, leave, direction): where each line from the origin to its border point is on
    the screen, as distances from the origin, and its unit direction (..., 2)."""
    offset = end_ - lines_.origin
    leave = np.linalg.norm(offset, axis=-1)
    direction = offset / np.maximum(leave, 1e-30)[..., None]
    safe = np.where(np.abs(direction) < 1e-8, np.where(direction + 1e-30 >= 0, 1e-8, -1e-8), direction)
    a = -lines_.origin / safe
    b = (lines_.size - lines_.origin) / safe
    near = np.minimum(a, b)
    enter = np.clip(np.maximum(near[..., 0], near[..., 1]), 0.0, leave)
    return enter, leave, direction


def point(lines_: Lines, enter, leave, direction, sample) -> np.ndarray:
    """(..., 2) screen positions of samples of the lines of these segments."""
    along = enter + (np.asarray(sample, float) + 0.5) / lines_.samples * (leave - enter)
    return lines_.origin + along[..., None] * direction


def sample_positions(lines_: Lines, slice_, sample) -> np.ndarray:
    """(..., 2) the screen position of sample i of slice j (integer arrays)."""
    return point(lines_, *segment(lines_, end(lines_, slice_)), sample)


def exit_coordinate(lines_: Lines, position: np.ndarray) -> np.ndarray:
    """(...) the border coordinate where the ray from the origin through each position
    leaves the screen."""
    w, h = lines_.size
    d = position - lines_.origin
    bound = np.where(d > 0, lines_.size, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(d != 0, (bound - lines_.origin) / d, 1e30)
    across_x = t[..., 0] < t[..., 1]
    y = np.clip(lines_.origin[1] + t[..., 0] * d[..., 1], 0, h)
    x = np.clip(lines_.origin[0] + t[..., 1] * d[..., 0], 0, w)
    sides = np.where(d[..., 0] > 0, w + y, 2 * w + h + (h - y))
    tops = np.where(d[..., 1] > 0, w + h + (w - x), x)
    return np.where(across_x, sides, tops)


def slice_at(lines_: Lines, position: np.ndarray) -> np.ndarray:
    """(...) each position's slice coordinate (centres at integers)."""
    along = np.mod(exit_coordinate(lines_, position) - lines_.first, lines_.perimeter)
    return along / lines_.span * lines_.slices - 0.5


def sample_at(lines_: Lines, enter, leave, position) -> np.ndarray:
    """(...) each position's sample coordinate along the line of that segment."""
    along = np.linalg.norm(position - lines_.origin, axis=-1)
    return (along - enter) / np.maximum(leave - enter, 1e-6) * lines_.samples - 0.5


def texel(slice_, sample, samples: int, target_width: int) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) of the target texel (GL rows) holding sample i of slice j."""
    index = np.asarray(slice_) * samples + np.asarray(sample)
    return index % target_width, index // target_width
