"""Reference of the volumetric pass (volumetric.frag): the same march over the same
inputs (scene depth, shadow maps, blue noise, frame), float64, vectorised over pixels.
`march` is shared with the ground truth (ground_truth.py), which swaps the shadow-map
visibility for exact shadow rays and the depth image for the analytic ray cast."""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..sizes import ceil_div, reduced
from .depth_weighted import depth_weighted
from .participating_media import fog_density, fog_segment, henyey_greenstein, step_integral
from .raycast import view_directions_from


def march(
    origin,
    directions,
    ray_end,
    offsets,
    params,
    light_at: Callable,
    steps: int | None = None,
    cutoff: float | None = None,
    clip_to_fog: bool = True,
):
    """In-scattered radiance and transmittance (n, 3) of rays origin + t directions,
    t in [enter, exit], sampled at enter + (i + offset) dt. [enter, exit] is the part of
    [0, ray_end] inside the fog layer (as the shader marches), or all of it when
    clip_to_fog is False (the same integral, for checking the clip).
    light_at(points, active) -> (n, 3)."""
    steps = params["steps"] if steps is None else steps
    cutoff = params["transmittance_cutoff"] if cutoff is None else cutoff
    sigma_s, sigma_a = np.asarray(params["sigma_s"], float), np.asarray(params["sigma_a"], float)
    ray_end = np.asarray(ray_end, float)
    if clip_to_fog:
        enter, exit_ = fog_segment(origin, directions, ray_end, params["fog_top"])
    else:
        enter, exit_ = np.zeros_like(ray_end), ray_end
    missed = enter >= exit_  # the shader returns before its loop
    dt = np.where(missed, 0.0, exit_ - enter) / steps
    transmittance = np.ones((len(directions), 3))
    optical_depth = np.zeros((len(directions), 3))
    inscattered = np.zeros((len(directions), 3))
    taken = np.zeros(len(directions))
    for i in range(steps):
        active = (transmittance.max(axis=1) >= cutoff) & ~missed
        if not active.any():
            break
        taken += active
        points = origin + (enter + (i + offsets) * dt)[:, None] * directions
        density = fog_density(points, params)[:, None]
        extinction = (sigma_s + sigma_a) * density
        light = light_at(points, active)
        weight = dt[:, None] if params["step_integration"] == "naive" else step_integral(extinction, dt[:, None])
        add = transmittance * (sigma_s * density) * light * weight
        inscattered += np.where(active[:, None], add, 0.0)
        optical_depth = np.where(active[:, None], optical_depth + extinction * dt[:, None], optical_depth)
        transmittance = np.exp(-optical_depth)
    march.taken = taken  # steps each ray took, for the steps view
    return inscattered, transmittance


def shadow_visibility(shadow_map: np.ndarray, view: np.ndarray, projection: np.ndarray, points, bias: float):
    """As lib/shadow_lookup.glsl: nearest texel of a linear-depth shadow map."""
    view_points = points @ view[:3, :3].T + view[:3, 3]
    clip = view_points @ projection[:3, :3].T + projection[:3, 3]
    w = view_points @ projection[3, :3] + projection[3, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = clip[:, :2] / w[:, None] * 0.5 + 0.5
    height, width = shadow_map.shape[:2]
    outside = (w <= 0) | np.any(~np.isfinite(uv) | (uv < 0) | (uv >= 1), axis=1)
    ix = np.clip(np.floor(np.nan_to_num(uv[:, 0]) * width), 0, width - 1).astype(np.intp)
    iy = np.clip(np.floor(np.nan_to_num(uv[:, 1]) * height), 0, height - 1).astype(np.intp)
    occluder = shadow_map[height - 1 - iy, ix, 0].astype(np.float64)
    return (outside | (occluder <= 0) | (-view_points[:, 2] <= occluder + bias)).astype(np.float64)


def jitter_offsets(params: dict, noise: np.ndarray, width: int, height: int, golden: float) -> np.ndarray:
    """Per-pixel step offset, rows top-down, flattened."""
    if params["jitter"] == "none":
        return np.full(width * height, 0.5)
    size = noise.shape[0]
    y_gl = np.arange(height)[::-1]  # GL row of each image row
    rows = noise[size - 1 - (y_gl % size)][:, np.arange(width) % size, 0].astype(np.float64)
    return np.mod(rows + params["frame"] * golden, 1.0).reshape(-1)


def lights(
    bindings: dict,
    params: dict,
    directions: np.ndarray,
    max_anisotropy: float,
    sun_visible: Callable,
    spot_visible: Callable,
) -> Callable:
    """light_at(points, active): sun and spot radiance arriving at points, phase applied."""
    to_sun = bindings["sunDirection"] / np.linalg.norm(bindings["sunDirection"])
    sun_phase = henyey_greenstein(params["g"], to_sun, directions, max_anisotropy)[:, None]
    sun = np.asarray(bindings["sunColor"], float) * sun_phase
    spot_on = params["spot_light"] == "on" and bindings["spotIntensity"] > 0
    axis = bindings["spotDirection"] / np.linalg.norm(bindings["spotDirection"])
    cos_cone = np.cos(np.radians(bindings["spotConeAngle"]))

    def light_at(points, active):
        light = sun * sun_visible(points)[:, None]
        if spot_on:
            to_spot = bindings["spotPosition"] - points
            distance2 = np.einsum("ij,ij->i", to_spot, to_spot)
            unit = to_spot / np.sqrt(distance2)[:, None]
            inside = (-unit @ axis) >= cos_cone
            phase = henyey_greenstein(params["g"], unit, directions, max_anisotropy)
            strength = np.where(inside, bindings["spotIntensity"] / distance2 * phase, 0.0)
            if inside.any():
                strength = strength * np.where(inside, spot_visible(points, to_spot, distance2), 0.0)
            light = light + np.asarray(bindings["spotColor"], float) * strength[:, None]
        return light

    return light_at


def march_depth(depth: np.ndarray, divisor: int) -> np.ndarray:
    """As lib/march_depth.glsl: per low-resolution pixel, the nearest surface among the
    full-resolution texels it covers (0, sky, loses to any surface). Image rows top-down;
    blocks are counted from the bottom row, as GL counts them."""
    if divisor == 1:
        return depth
    height, width = depth.shape
    low_w, low_h = reduced((width, height), divisor)
    gl = np.flipud(depth)  # GL rows, bottom first
    nearest = np.zeros((low_h, low_w))
    for dy in range(divisor):
        for dx in range(divisor):
            ys = np.minimum(np.arange(low_h) * divisor + dy, height - 1)
            xs = np.minimum(np.arange(low_w) * divisor + dx, width - 1)
            d = gl[np.ix_(ys, xs)]
            take = (d > 0) & ((nearest == 0) | (d < nearest))
            nearest = np.where(take, d, nearest)
    return np.flipud(nearest)


def upsample(raw: np.ndarray, depth: np.ndarray, params: dict, constants: dict) -> np.ndarray:
    """As volumetric_upsample.frag: depth-weighted bilinear from the low-resolution march."""
    full_h, full_w = depth.shape[:2]
    low_h, low_w = raw.shape[:2]
    if (low_h, low_w) == (full_h, full_w):
        return raw.astype(np.float64)
    divisor = ceil_div(full_w, low_w)
    full = np.flipud(depth[..., 0].astype(np.float64))  # GL rows
    low_depth = np.flipud(march_depth(depth[..., 0].astype(np.float64), divisor))
    sigma = constants["BILATERAL_DEPTH_SIGMA"] if params["upsample"] == "bilateral" else None
    return np.flipud(depth_weighted(np.flipud(raw.astype(np.float64)), low_depth, full, divisor, sigma))


def volumetric(
    inputs: dict, params: dict, bindings: dict, constants: dict, divisor: int, clip_to_fog: bool = True
) -> np.ndarray:
    """divisor: the manifest's output_divisor for these params (1 full, 2 half)."""
    full_depth = inputs["depth"][..., 0].astype(np.float64)
    depth = march_depth(full_depth, divisor)
    height, width = depth.shape
    directions = view_directions_from(
        bindings["projectionMatrixInverse"],
        bindings["cameraMatrixWorld"],
        width,
        height,
        scale=divisor,
        full_size=full_depth.shape[::-1],
    )
    directions = directions.reshape(-1, 3)
    surface = depth.reshape(-1)
    ray_end = np.where(surface > 0, np.minimum(surface, params["max_distance"]), params["max_distance"])
    offsets = jitter_offsets(params, inputs["blue_noise"], width, height, constants["GOLDEN_RATIO_FRACTION"])
    bias = constants["SHADOW_BIAS"]
    light_at = lights(
        bindings,
        params,
        directions,
        constants["HG_MAX_ANISOTROPY"],
        lambda p: shadow_visibility(
            inputs["sun_shadow"], bindings["sunShadowViewMatrix"], bindings["sunShadowProjectionMatrix"], p, bias
        ),
        lambda p, _to, _d2: shadow_visibility(
            inputs["spot_shadow"], bindings["spotShadowViewMatrix"], bindings["spotShadowProjectionMatrix"], p, bias
        ),
    )
    inscattered, transmittance = march(
        bindings["cameraPosition"], directions, ray_end, offsets, params, light_at, clip_to_fog=clip_to_fog
    )
    if params["march_view"] == "steps":
        fraction = (march.taken / params["steps"])[:, None]
        return np.concatenate([np.repeat(fraction, 3, axis=1), np.ones_like(fraction)], axis=1).reshape(
            height, width, 4
        )
    out = np.concatenate([inscattered, transmittance.mean(axis=1, keepdims=True)], axis=1)
    return out.reshape(height, width, 4)


def volumetric_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The fog's reference, in the one signature of every image pass (the manifest's
    `reference`): the march, or the lookup in the froxel grid that made its input."""
    if values["integration"] == "froxel":
        from .froxel import lookup  # froxel.py builds on this module

        grids = [manifest.producer_of(slot) for slot in pass_.inputs if pass_.needs(slot, values)]
        grid = next(producer.grid for producer in grids if producer is not None and producer.grid)
        return lookup(grid, inputs, values, bindings, pass_.divisor(values))
    return volumetric(inputs, values, bindings, manifest.constants, pass_.divisor(values))


def upsample_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """volumetric_upsample's reference, in the one signature of every image pass."""
    return upsample(inputs["volumetric_raw"], inputs["depth"], values, manifest.constants)
