"""Reference of the composite pass (composite.frag, lib/upsample_rays.glsl, and the
near-light program near_light.vert + composite_near_light.frag): scene through the fog
plus rays, the rays upsampled when they were made at a lower resolution, except in a box
around the light, where they are made again at full resolution."""

from __future__ import annotations

import numpy as np

from .lib.accumulate import accumulate
from .lib.radial_denoise_rays import radial_denoise_rays
from .lib.scene_through_fog import scene_through_fog
from .lib.upsample_rays import upsample_rays
from .radial_blur import first_offset, rays_at
from .sampling import rgba


def composite(
    scene: np.ndarray,
    rays: np.ndarray,
    volumetric: np.ndarray,
    depth: np.ndarray | None,
    occlusion: np.ndarray | None,
    history: np.ndarray | None,
    params: dict,
    constants: dict,
    divisor: int,
) -> np.ndarray:
    """`divisor`: the rays' (the manifest's for the blur's rays_resolution); `history`:
    the held view's earlier mean, its frame count in alpha (lib/accumulate.glsl)."""
    method = params["method"]
    color = scene[..., :3].astype(np.float64)
    if method != "screen":
        extinction = np.asarray(params["sigma_s"], float) + np.asarray(params["sigma_a"], float)
        color = scene_through_fog(color, volumetric, extinction)
    if method != "volumetric":
        if params["rays_upsample"] == "radial" and divisor > 1:
            added = radial_denoise_rays(rays, scene.shape[:2], params["light_uv"], divisor, params["denoise_taps"])
        else:
            added = upsample_rays(
                rays,
                depth,
                scene.shape[:2],
                params["rays_upsample"] == "depth_aware",
                constants["BILATERAL_DEPTH_SIGMA"],
                divisor,
            )
        height, width = scene.shape[:2]
        near = near_light_mask(params, (width, height), divisor)
        if near.any():
            # composite_near_light.frag: the box's rays made again at full resolution.
            rows, cols = np.nonzero(near)
            x, y = cols + 0.5, height - 1 - rows + 0.5  # GL pixel centres
            added = added.copy()
            added[near] = rays_at(
                occlusion,
                x / width,
                y / height,
                params,
                constants["REFERENCE_SAMPLES"],
                first_offset(params, x, y, constants["GOLDEN_RATIO_FRACTION"]),
            )
        color = color + added
    if params["accumulate"] == "on":
        return accumulate(color, history, params["accumulate_frames"])
    return rgba(color)


def near_light_mask(params: dict, size, divisor: int) -> np.ndarray:
    """The pixels (rows top-down) of the near-light box for these values and the rays'
    divisor: where the composite's near_light program writes."""
    width, height = size
    mask = np.zeros((height, width), bool)
    box = near_light_box(params, width, height, divisor)
    if box is not None:
        (x0, y0), (x1, y1) = box
        mask[height - y1 : height - y0, x0:x1] = True  # GL rows y0..y1
    return mask


def near_light_box(params: dict, width: int, height: int, divisor: int):
    """The pixels near_light.vert covers, ((x0, y0), (x1, y1)) in GL pixels (y up, ends
    excluded), in the shader's float32 arithmetic; None where it draws nothing. `divisor`:
    the rays' (RAYS_DIVISOR)."""
    if params["method"] == "volumetric" or divisor == 1:
        return None
    f32 = np.float32
    size = np.array([width, height], f32)
    centre = np.array(params["light_uv"], f32) * size
    radius = f32(params["near_light_radius"]) * size[1]
    if radius <= 0:
        return None
    low = np.clip(np.floor(centre - radius), 0, size).astype(int)
    high = np.clip(np.ceil(centre + radius), 0, size).astype(int)
    if np.any(high <= low):
        return None
    return tuple(low), tuple(high)


def composite_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return composite(
        inputs["scene"],
        inputs["rays"],
        inputs["volumetric"],
        inputs.get("depth"),
        inputs.get("occlusion"),
        inputs.get("composite_history"),
        values,
        manifest.constants,
        pass_.input_divisor("rays", values),
    )
