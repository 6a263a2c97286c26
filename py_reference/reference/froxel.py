"""Reference of the froxel grid (froxel_scatter.frag, froxel_integrate.frag, and the
lookup of volumetric.frag under integration froxel): the same grid, the same samples,
the same front-to-back sum, float64. Atlases are handled with their rows in GL order
(bottom first), as the shaders count texels, and returned top-down like any image."""

from __future__ import annotations

import numpy as np

from ..froxel_grid import atlas_size, grid_of
from .lib.fog_density import fog_density
from .lib.fog_lights import fog_spot_transmittance, fog_sun_depth
from .lib.froxel_grid import boundary_coordinate, boundary_depth, from_atlas, to_atlas
from .lib.froxel_sample import froxel_bilinear, froxel_trilinear
from .lib.henyey_greenstein import henyey_greenstein
from .lib.march_depth import march_depth
from .lib.shadow_lookup import shadow_visibility
from .lib.step_integral import step_integral


def _grid(pass_grid, params):
    width, height, slices = grid_of(pass_grid, params)
    return width, height, slices, params[pass_grid["near"]], params[pass_grid["far"]]


def _rays(bindings, uv):
    """World directions through screen points uv (..., 2), and ray length per metre of view depth."""
    ndc = np.concatenate([uv * 2 - 1, np.ones(uv.shape[:-1] + (2,))], axis=-1)
    far_point = ndc @ np.asarray(bindings["projectionMatrixInverse"], float).T
    view = far_point[..., :3] / far_point[..., 3:]
    world = view @ np.asarray(bindings["cameraMatrixWorld"], float)[:3, :3].T
    directions = world / np.linalg.norm(world, axis=-1, keepdims=True)
    forward = -np.asarray(bindings["cameraMatrixWorld"], float)[:3, 2]
    return directions, 1 / (directions @ (forward / np.linalg.norm(forward)))


def _columns(width: int, height: int):
    """uv of every column's centre, (height, width, 2), rows bottom first."""
    x, y = np.meshgrid((np.arange(width) + 0.5) / width, (np.arange(height) + 0.5) / height)
    return np.stack([x, y], axis=-1)


def arriving(inputs: dict, params: dict, bindings: dict, constants: dict, points: np.ndarray):
    """As fogLightsArriving (lib/fog_lights.glsl): the sun's visibility, the spot's
    intensity over distance squared where it reaches (0 outside its cone, in its shadow,
    or with no spot), and the unit vectors to the spot."""
    bias = constants["SHADOW_BIAS"]
    sun = shadow_visibility(
        inputs["sun_shadow"], bindings["sunShadowViewMatrix"], bindings["sunShadowProjectionMatrix"], points, bias
    )
    offset = np.asarray(bindings["spotPosition"], float) - points
    distance2 = np.einsum("ij,ij->i", offset, offset)
    to_spot = offset / np.sqrt(distance2)[:, None]
    spot = np.zeros(len(points))
    if params["spot_light"] == "on" and bindings["spotIntensity"] > 0:
        axis = np.asarray(bindings["spotDirection"], float) / np.linalg.norm(bindings["spotDirection"])
        inside = (-to_spot @ axis) >= np.cos(np.radians(bindings["spotConeAngle"]))
        if inside.any():
            visible = shadow_visibility(
                inputs["spot_shadow"],
                bindings["spotShadowViewMatrix"],
                bindings["spotShadowProjectionMatrix"],
                points[inside],
                bias,
            )
            spot[inside] = bindings["spotIntensity"] / distance2[inside] * visible
    return sun, spot, to_spot


def scatter(pass_grid: dict, inputs: dict, params: dict, bindings: dict, constants: dict) -> np.ndarray:
    width, height, slices, near, far = _grid(pass_grid, params)
    uv = np.broadcast_to(_columns(width, height), (slices, height, width, 2)).reshape(-1, 2)
    k = np.repeat(np.arange(slices), width * height)
    x = np.tile(np.arange(width), height * slices)
    y = np.tile(np.repeat(np.arange(height), width), slices)
    directions, per_depth = _rays(bindings, uv)
    if params["jitter"] == "blue_noise":
        noise = np.flipud(inputs["blue_noise"][..., 0]).astype(np.float64)  # GL rows
        size_y, size_x = noise.shape
        cell = noise[(y + 29 * k) % size_y, (x + 17 * k) % size_x]
        offset = np.mod(cell + params["frame"] * constants["GOLDEN_RATIO_FRACTION"], 1.0)
    else:
        offset = np.full(len(k), 0.5)
    camera = np.asarray(bindings["cameraPosition"], float)
    points = camera + (boundary_depth(k + offset, slices, near, far) * per_depth)[:, None] * directions
    density = fog_density(points, params)
    sun, spot, _ = arriving(inputs, params, bindings, constants, points)
    current = np.stack([density * sun, density * spot, np.zeros_like(density), density], axis=1)
    history = inputs.get("froxel_scattering_history")
    if (
        params["froxel_history"] == "on"
        and bindings.get("historyValid") == 1
        and history is not None
        and history.shape[1::-1] == atlas_size(width, height, slices)
    ):
        centres = camera + (boundary_depth(k + 0.5, slices, near, far) * per_depth)[:, None] * directions
        view = (
            centres @ np.asarray(bindings["previousViewMatrix"], float)[:3, :3].T
            + np.asarray(bindings["previousViewMatrix"], float)[:3, 3]
        )
        projection = np.asarray(bindings["previousProjectionMatrix"], float)
        clip = np.concatenate([view, np.ones((len(view), 1))], axis=1) @ projection.T
        with np.errstate(divide="ignore", invalid="ignore"):
            previous_uv = clip[:, :2] / clip[:, 3:] * 0.5 + 0.5
        b = boundary_coordinate(np.maximum(-view[:, 2], 0), slices, near, far)
        inside = (clip[:, 3] > 0) & np.all((previous_uv >= 0) & (previous_uv <= 1), axis=1) & (b <= slices)
        if inside.any():
            old = froxel_trilinear(
                from_atlas(history, width, height, slices), np.nan_to_num(previous_uv[inside]), b[inside] - 0.5
            )
            column = (k + 0.5)[inside]
            moved = np.concatenate(
                [(previous_uv[inside] - uv[inside]) * [width, height], (b[inside] - column)[:, None]], axis=1
            )
            weight = np.maximum(
                params["froxel_blend"],
                np.minimum(1.0, np.linalg.norm(moved, axis=1) / constants["FROXEL_HISTORY_MOTION"]),
            )
            current[inside] = old + (current[inside] - old) * weight[:, None]
    return to_atlas(current.reshape(slices, height, width, 4), width, height, slices)


def integrate(pass_grid: dict, inputs: dict, params: dict, bindings: dict, constants: dict) -> np.ndarray:
    width, height, slices, near, far = _grid(pass_grid, params)
    medium = from_atlas(inputs["froxel_scattering"], width, height, slices)
    directions, per_depth = _rays(bindings, _columns(width, height))
    sigma_s = np.asarray(params["sigma_s"], float)
    sigma_t = sigma_s + np.asarray(params["sigma_a"], float)
    anisotropy = constants["HG_MAX_ANISOTROPY"]
    to_sun = np.asarray(bindings["sunDirection"], float) / np.linalg.norm(bindings["sunDirection"])
    sun = (
        sigma_s
        * np.asarray(bindings["sunColor"], float)
        * henyey_greenstein(params["g"], to_sun, directions, anisotropy)[..., None]
    )
    spot = sigma_s * np.asarray(bindings["spotColor"], float)
    camera = np.asarray(bindings["cameraPosition"], float)
    depths = boundary_depth(np.arange(slices + 1), slices, near, far)
    out = np.zeros((slices, height, width, 4))
    total = np.zeros((height, width, 4))
    for k in range(slices):
        dt = ((depths[k + 1] - depths[k]) * per_depth)[..., None]
        extinction = sigma_t * medium[k, ..., 3:4]
        weight = dt if params["step_integration"] == "naive" else step_integral(extinction, dt)
        # The phases toward this column's ray: the sun's per column, the spot's at the froxel's centre.
        centres = camera + (0.5 * (depths[k] + depths[k + 1]) * per_depth)[..., None] * directions
        to_spot = np.asarray(bindings["spotPosition"], float) - centres
        to_spot /= np.linalg.norm(to_spot, axis=-1, keepdims=True)
        spot_phase = henyey_greenstein(params["g"], to_spot, directions, anisotropy)[..., None]
        # With sun_transmittance on, each light's light dimmed on its way in at the centre.
        centres_flat = centres.reshape(-1, 3)
        sun_through = np.exp(-fog_sun_depth(params, to_sun, centres_flat)).reshape(centres.shape)
        spot_through = fog_spot_transmittance(params, bindings["spotPosition"], centres_flat).reshape(centres.shape)
        scattered = sun * medium[k, ..., 0:1] * sun_through + np.where(
            medium[k, ..., 1:2] > 0, spot * medium[k, ..., 1:2] * spot_phase * spot_through, 0
        )
        inscattered = total[..., :3] + np.exp(-sigma_t * total[..., 3:4]) * scattered * weight
        total = np.concatenate([inscattered, total[..., 3:4] + medium[k, ..., 3:4] * dt], axis=-1)
        out[k] = total
    return to_atlas(out, width, height, slices)


def lookup(pass_grid: dict, inputs: dict, params: dict, bindings: dict, divisor: int) -> np.ndarray:
    """The froxel branch of volumetric.frag, per pixel (at 1/divisor resolution)."""
    width, height, slices, near, far = _grid(pass_grid, params)
    grid = from_atlas(inputs["froxel_integrated"], width, height, slices)
    full_depth = inputs["depth"][..., 0].astype(np.float64)
    depth = np.flipud(march_depth(full_depth, divisor))  # GL rows
    low_h, low_w = depth.shape
    full_h, full_w = full_depth.shape
    x, y = np.meshgrid((np.arange(low_w) + 0.5) * divisor / full_w, (np.arange(low_h) + 0.5) * divisor / full_h)
    uv = np.stack([x, y], axis=-1).reshape(-1, 2)
    directions, per_depth = _rays(bindings, uv)
    surface = depth.reshape(-1)
    ray_end = np.where(surface > 0, np.minimum(surface, params["max_distance"]), params["max_distance"])
    b = boundary_coordinate(ray_end / per_depth, slices, near, far)
    first = b <= 1
    integrated = np.where(
        first[:, None], b[:, None] * froxel_bilinear(grid, uv, np.zeros(len(b), int)), froxel_trilinear(grid, uv, b - 1)
    )
    if params["march_view"] == "steps":
        shade = np.minimum(b / slices, 1)[:, None]
        out = np.concatenate([np.repeat(shade, 3, axis=1), np.ones_like(shade)], axis=1)
    else:
        out = integrated  # the light, and the density integral the composite dims by
    return np.flipud(out.reshape(low_h, low_w, 4))


def scatter_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """froxel_scatter's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return scatter(pass_.grid, inputs, values, bindings, manifest.constants)


def integrate_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """froxel_integrate's reference, in the one signature of every image pass."""
    return integrate(pass_.grid, inputs, values, bindings, manifest.constants)
