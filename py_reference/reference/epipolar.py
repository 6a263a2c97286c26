"""The epipolar half of the fog's reference (lib/epipolar_lines.glsl): the rays of
volumetric.frag's INTEGRATION epipolar, one per sample of the lines from the sun's
point, and volumetric_upsample.frag's unwarp of them back to the screen. Images in image
rows (top first) as every reference takes them; the samples' target in GL rows inside."""

from __future__ import annotations

import numpy as np

from ..sizes import reduced
from .lib import epipolar_lines as el
from .lib.depth_gap import depth_gap
from .lib.view_ray import view_directions_at


def lines_for(bindings: dict, screen: tuple[int, int], target: tuple[int, int], params: dict, constants: dict):
    """The lines of this camera and sun for a screen of `screen` pixels whose samples
    fill a target of `target` texels."""
    to_sun = np.asarray(bindings["sunDirection"], float)
    to_sun = to_sun / np.linalg.norm(to_sun)
    clip = np.asarray(bindings["viewProjectionMatrix"]) @ np.append(to_sun, 0.0)
    slices, samples = el.layout(screen, target, params["epipolar_slice_gap"])
    return el.lines(clip, screen, slices, samples, float(constants["EPIPOLAR_REACH"]))


def depth_at(full_depth: np.ndarray, position: np.ndarray) -> np.ndarray:
    """The depth map (image rows) at screen positions (GL pixels): the texel they fall in."""
    height, width = full_depth.shape
    x = np.clip(np.floor(position[..., 0]).astype(int), 0, width - 1)
    y = np.clip(np.floor(position[..., 1]).astype(int), 0, height - 1)
    return full_depth[height - 1 - y, x]


def sample_rays(full_depth: np.ndarray, bindings: dict, params: dict, constants: dict, divisor: int):
    """The march's rays under epipolar integration, one per texel of its target (image
    rows, flattened): directions (n, 3), the surface depth each stops at (n,), which texels
    hold a sample (n,), the target's (width, height), and each ray's slice (n,) of the
    lines (el.Lines, the last)."""
    screen = full_depth.shape[::-1]
    width, height = reduced(screen, divisor)
    lines = lines_for(bindings, screen, (width, height), params, constants)
    rows, xs = np.mgrid[0:height, 0:width]
    index = ((height - 1 - rows) * width + xs).reshape(-1)  # the texel's index, counted in GL rows
    used = index < lines.slices * lines.samples
    slices = np.minimum(index // lines.samples, lines.slices - 1)
    position = el.sample_positions(lines, slices, index % lines.samples)
    uv = position / lines.size
    directions = view_directions_at(bindings["projectionMatrixInverse"], bindings["cameraMatrixWorld"], uv)
    return directions, depth_at(full_depth, position), used, (width, height), slices, lines


def unwarp_taps(lines: el.Lines, position: np.ndarray) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The unwarp's four samples for each screen position (..., 2): (slice, sample,
    bilinear weight) for the two samples about its distance from the origin on each of the
    two slices about it (wrapping all round the origin, clamped off it), each
    weight held above 0 as the shader holds it."""
    slice_ = el.slice_at(lines, position)
    first = np.floor(slice_).astype(int)
    across = slice_ - first
    taps = []
    for side in (0, 1):
        j = (first + side) % lines.slices if lines.around else np.clip(first + side, 0, lines.slices - 1)
        enter, leave, _ = el.segment(lines, el.end(lines, j))
        along = el.sample_at(lines, enter, leave, position)
        before = np.floor(along).astype(int)
        f = along - before
        for step in (0, 1):
            i = np.clip(before + step, 0, lines.samples - 1)
            taps.append((j, i, np.maximum((across if side else 1 - across) * (f if step else 1 - f), 1e-6)))
    return taps


def unwarp(raw: np.ndarray, depth: np.ndarray, bindings: dict, params: dict, constants: dict) -> np.ndarray:
    """As volumetric_upsample.frag under epipolar integration: each pixel from its four
    samples (unwarp_taps), bilinear weights times the depth weights of the bilateral
    upsample (each sample's depth the map's where it lies)."""
    full = depth[..., 0].astype(np.float64)
    height, width = full.shape
    low_h, low_w = raw.shape[:2]
    lines = lines_for(bindings, (width, height), (low_w, low_h), params, constants)
    gl_raw = np.flipud(raw.astype(np.float64))
    ys, xs = np.mgrid[0:height, 0:width]
    position = np.stack([xs + 0.5, (height - 1 - ys) + 0.5], axis=-1)  # pixel centres, GL's way up
    values, gaps, weights = [], [], []
    for j, i, weight in unwarp_taps(lines, position):
        tx, ty = el.texel(j, i, lines.samples, low_w)
        values.append(gl_raw[ty, tx])
        gaps.append(depth_gap(depth_at(full, el.sample_positions(lines, j, i)), full))
        weights.append(weight)
    if params["upsample"] == "bilateral":
        best = np.minimum.reduce(gaps)
        weights = [w * np.exp(-(g - best) / constants["BILATERAL_DEPTH_SIGMA"]) for w, g in zip(weights, gaps)]
    total = sum(weights)
    return sum(w[..., None] * v for w, v in zip(weights, values)) / total[..., None]
