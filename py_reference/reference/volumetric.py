"""Reference of the volumetric pass (volumetric.frag): the same march over the same
inputs (scene depth, shadow maps, blue noise, frame), float64, vectorised over pixels.
`march` is shared with the ground truth (ground_truth.py), which swaps the shadow-map
visibility for exact shadow rays and the depth image for the analytic ray cast."""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..sizes import ceil_div, reduced
from .depth_weighted import depth_weighted
from .epipolar import sample_rays, unwarp
from .froxel import lookup
from .lib.cone_segment import cone_segment
from .lib.fog_density import fog_density
from .lib.fog_lights import fog_sun_depth, lights
from .lib.fog_optical_depth import fog_optical_depth
from .lib.fog_segment import fog_segment
from .lib.henyey_greenstein import henyey_greenstein
from .lib.march_depth import march_depth
from .lib.shadow_lookup import shadow_visibility
from .lib.shadow_rows import rows_of
from .lib.step_integral import step_integral
from .lib.step_integral_dimmed import step_integral_dimmed
from .lib.sun_spans import sun_spans
from .lib.view_ray import view_directions_from


def march(
    origin,
    directions,
    ray_end,
    offsets,
    params,
    light_at: Callable,
    to_sun,
    steps: int | None = None,
    cutoff: float | None = None,
    clip_to_fog: bool = True,
    part=None,
):
    """In-scattered radiance (n, 3) of rays origin + t directions, the steps each ray took
    (n,), for the steps view, and the density integrated along each ray (n,), from which
    every channel's transmittance is exp(-sigma_t D). t runs over [enter, exit], sampled
    at enter + (i + offset) dt; [enter, exit] is the part of [0, ray_end] inside the fog
    layer (as the shader marches), or all of it when clip_to_fog is False (the same
    integral, for checking the clip). light_at(points, active) -> (sun, spot), each (n, 3)
    (lib/fog_lights.py); to_sun, the unit direction to the sun, dims the sun's light
    over each step with sun_transmittance on. part: (start, end) per ray, the stretch of
    [enter, exit] the steps cover (the spot's cone, under spans), the fog before it
    dimming what they gather."""
    steps = params["steps"] if steps is None else steps
    cutoff = params["transmittance_cutoff"] if cutoff is None else cutoff
    sigma_s, sigma_a = np.asarray(params["sigma_s"], float), np.asarray(params["sigma_a"], float)
    ray_end = np.asarray(ray_end, float)
    if clip_to_fog:
        enter, exit_ = fog_segment(origin, directions, ray_end, params["fog_top"])
    else:
        enter, exit_ = np.zeros_like(ray_end), ray_end
    sigma_t = sigma_s + sigma_a
    density_depth = np.zeros(len(directions))
    if part is not None:
        before = [origin + t[:, None] * directions for t in (enter, part[0])]
        density_depth = fog_optical_depth(*before, params["fog_top"], params["height_falloff"])
        enter, exit_ = part
    optical_depth = sigma_t * density_depth[:, None]
    missed = enter >= exit_  # the shader returns before its loop
    dt = np.where(missed, 0.0, exit_ - enter) / steps
    transmittance = np.exp(-optical_depth)
    inscattered = np.zeros((len(directions), 3))
    taken = np.zeros(len(directions))
    # The sun's path to a point of the ray shortens by d_y / L_y per unit of the ray, so
    # the two depths change together at extinction x (1 - lean) (step_integral_dimmed).
    # (Off, the sun's light arrives undimmed: its weight is the view ray's own.)
    dimmed = params["sun_transmittance"] == "on" and to_sun[1] > 1e-6
    lean = directions[:, 1] / to_sun[1] if dimmed else np.zeros(len(directions))
    for i in range(steps):
        active = (transmittance.max(axis=1) >= cutoff) & ~missed
        if not active.any():
            break
        taken += active
        starts = origin + (enter + i * dt)[:, None] * directions
        points = origin + (enter + (i + offsets) * dt)[:, None] * directions
        density = fog_density(points, params)[:, None]
        extinction = (sigma_s + sigma_a) * density
        sun_light, spot_light = light_at(points, active)
        if params["step_integration"] == "naive":
            view_weight = np.repeat(dt[:, None], 3, axis=1)
            sun_weight = dt[:, None] * np.exp(-fog_sun_depth(params, to_sun, points))
        else:
            view_weight = step_integral(extinction, dt[:, None])
            sun_weight = step_integral_dimmed(
                extinction * (1 - lean)[:, None], dt[:, None], fog_sun_depth(params, to_sun, starts)
            )
        add = transmittance * (sigma_s * density) * (sun_light * sun_weight + spot_light * view_weight)
        inscattered += np.where(active[:, None], add, 0.0)
        density_depth = np.where(active, density_depth + density[:, 0] * dt, density_depth)
        transmittance = np.exp(-sigma_t * density_depth[:, None])
    return inscattered, taken, density_depth


def spans(inputs: dict, params: dict, bindings: dict, constants: dict, directions, enter, exit_, to_sun, rows=None):
    """The sun's light along each ray's part in the fog, [enter, exit], exact span by span
    (lib/sun_spans.py), phase and colour applied; that part's density integral, in
    closed form; and the fetches each walk made (texels and tiles, or samples and nodes).
    rows: under epipolar integration, the lines' rows and each ray's slice (Rows, slices),
    read from the sun_shadow_rows input."""
    origin = np.asarray(bindings["cameraPosition"], float)
    sigma_s = np.asarray(params["sigma_s"], float)
    light, walked = np.zeros((len(directions), 3)), np.zeros(len(directions))
    along = None
    if rows is not None:
        along = (inputs["sun_shadow_rows"], *rows, int(constants["SHADOW_ROW_LEVELS"]), constants["SHADOW_ROW_DRIFT"])
    if np.any(sigma_s > 0):
        sums, walked = sun_spans(
            inputs["sun_shadow"],
            inputs["sun_shadow_tiles"],
            int(constants["SHADOW_TILE_LEVELS"]),
            float(constants["SHADOW_TILE_EMPTY"]),
            bindings["sunShadowViewMatrix"],
            bindings["sunShadowProjectionMatrix"],
            constants["SHADOW_BIAS"],
            params,
            to_sun,
            origin,
            directions,
            enter,
            exit_,
            along,
        )
        phase = henyey_greenstein(params["g"], to_sun, directions, constants["HG_MAX_ANISOTROPY"])[:, None]
        light = sigma_s * np.asarray(bindings["sunColor"], float) * phase * sums
    ends = [origin + t[:, None] * directions for t in (enter, exit_)]
    depth = fog_optical_depth(*ends, params["fog_top"], params["height_falloff"])
    return light, depth, walked


def spot_cone_part(bindings: dict, params: dict, directions, enter, exit_):
    """Under spans the steps march the spot alone, so only over the part of each ray's
    fog segment [enter, exit] inside its cone (lib/cone_segment.py); none where the spot
    is off."""
    origin = np.asarray(bindings["cameraPosition"], float)
    scatters = np.any(np.asarray(params["sigma_s"], float) > 0)
    if not (scatters and params["spot_light"] == "on" and bindings["spotIntensity"] > 0):
        return exit_.copy(), exit_.copy()
    axis = np.asarray(bindings["spotDirection"], float) / np.linalg.norm(bindings["spotDirection"])
    cos_cone = float(np.cos(np.radians(bindings["spotConeAngle"])))
    return cone_segment(origin, directions, bindings["spotPosition"], axis, cos_cone, enter, exit_)


def jitter_offsets(params: dict, noise: np.ndarray, width: int, height: int, golden: float) -> np.ndarray:
    """Per-pixel step offset, rows top-down, flattened."""
    if params["jitter"] == "none":
        return np.full(width * height, 0.5)
    size = noise.shape[0]
    y_gl = np.arange(height)[::-1]  # GL row of each image row
    rows = noise[size - 1 - (y_gl % size)][:, np.arange(width) % size, 0].astype(np.float64)
    return np.mod(rows + params["frame"] * golden, 1.0).reshape(-1)


def upsample(raw: np.ndarray, depth: np.ndarray, params: dict, constants: dict, bindings: dict | None = None):
    """As volumetric_upsample.frag: depth-weighted bilinear from the low-resolution march,
    or under epipolar integration the unwarp of its samples (epipolar.py)."""
    if params.get("integration") == "epipolar":
        return unwarp(raw, depth, bindings, params, constants)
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
    used = None  # under epipolar integration, the texels that hold a sample
    rows = None  # and the lines' rows of the sun's shadow map, each ray's slice's
    if params["integration"] == "epipolar":
        directions, surface, used, (width, height), slices, lines = sample_rays(
            full_depth, bindings, params, constants, divisor
        )
        rows = rows_of(lines, bindings, inputs["sun_shadow"].shape[1::-1]), slices
    else:
        # The GPU reads this from the march_depth pass; the reference derives it from the depth
        # map itself, so a comparison also checks that pass and how the march reads it.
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
    to_sun = np.asarray(bindings["sunDirection"], float) / np.linalg.norm(bindings["sunDirection"])
    part = None
    sun_in_spans = params["integration"] in ("spans", "epipolar") and params["noise_amount"] <= 0
    if sun_in_spans:
        enter, exit_ = fog_segment(bindings["cameraPosition"], directions, ray_end, params["fog_top"])
        exit_ = np.maximum(exit_, enter)  # a ray that misses the layer: an empty segment
        exact = spans(inputs, params, bindings, constants, directions, enter, exit_, to_sun, rows)
        sun_march = light_at
        light_at = lambda points, active: (np.zeros((len(points), 3)), sun_march(points, active)[1])  # noqa: E731
        part = spot_cone_part(bindings, params, directions, enter, exit_)
    inscattered, taken, density_depth = march(
        bindings["cameraPosition"],
        directions,
        ray_end,
        offsets,
        params,
        light_at,
        to_sun,
        steps=params["spot_steps"] if sun_in_spans else params["steps"],  # under spans, the spot's alone
        clip_to_fog=clip_to_fog,
        part=part,
    )
    # The steps view: the share of the steps taken, or under spans the walk's fetches over
    # the map's width.
    fraction = taken / params["steps"]
    if sun_in_spans:
        sun_light, density_depth, walked = exact
        inscattered = inscattered + sun_light
        fraction = np.minimum(walked / inputs["sun_shadow"].shape[1], 1.0)
    if params["march_view"] == "steps":
        fraction = fraction[:, None]
        out = np.concatenate([np.repeat(fraction, 3, axis=1), np.ones_like(fraction)], axis=1)
    else:
        out = np.concatenate([inscattered, density_depth[:, None]], axis=1)
    if used is not None:
        out = np.where(used[:, None], out, 0.0)  # the target's texels past the last slice's samples
    return out.reshape(height, width, 4)


def volumetric_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The fog's reference, in the one signature of every image pass (the manifest's
    `reference`): the march, or the lookup in the froxel grid that made its input. No
    medium gives the manifest's skip_when output, as the shader does."""
    if not np.any(np.add(values["sigma_s"], values["sigma_a"])):
        width, height = reduced(inputs["depth"].shape[1::-1], pass_.divisor(values))
        return np.zeros((height, width, 4))
    if values["integration"] == "froxel":
        grids = [manifest.producer_of(slot) for slot in pass_.inputs if pass_.needs(slot, values)]
        grid = next(producer.grid for producer in grids if producer is not None and producer.grid)
        return lookup(grid, inputs, values, bindings, pass_.divisor(values))
    return volumetric(inputs, values, bindings, manifest.constants, pass_.divisor(values))


def upsample_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """volumetric_upsample's reference, in the one signature of every image pass."""
    return upsample(inputs["volumetric_raw"], inputs["depth"], values, manifest.constants, bindings)
