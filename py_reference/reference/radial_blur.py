"""Reference of the radial blur pass (radial_blur.frag, lib/radial_blur_sum.glsl),
vectorised over pixels, one loop step per tap.

Tap positions are stepped in float32 exactly as the listing does (`uv -= delta`): that
drift is part of what the classic algorithm computes. In float64 positions the result
moves by up to 1.8e-4 of the peak at 256 taps on a scene's occlusion map (4e-4 on HDR
noise); with float32 positions the shader agrees to about 1e-5. Sampling, weights and
sums are float64."""
from __future__ import annotations

import numpy as np

from .sampling import bilinear, rgba


def tap_weight_and_decay(params: dict, reference_samples: int) -> tuple[float, float]:
    """Per-tap weight and decay: as given in classic mode; in invariant mode scaled so
    that `samples` taps span what reference_samples classic taps do."""
    if params["mode"] == "classic":
        return params["weight"], params["decay"]
    ratio = reference_samples / params["samples"]
    return params["weight"] * ratio, params["decay"] ** ratio


def taps_to_take(params: dict, tap_decay: float) -> int:
    """Taps before the decayed tail falls under tap_cutoff of the whole weight."""
    samples, cutoff = params["samples"], params["tap_cutoff"]
    if cutoff <= 0 or tap_decay >= 1:
        return samples
    if tap_decay <= 0:
        return 1
    return int(np.clip(np.ceil(np.log(np.float32(cutoff)) / np.log(np.float32(tap_decay))), 1, samples))


def radial_blur(occlusion: np.ndarray, params: dict, reference_samples: int, divisor: int) -> np.ndarray:
    """At 1/divisor resolution (the manifest's output_divisor for these params) each
    output pixel's ray starts at the centre of the block of occlusion texels it covers:
    u = (i + 0.5) divisor / width."""
    full_h, full_w = occlusion.shape[:2]
    width, height = -(-full_w // divisor), -(-full_h // divisor)
    u = (np.arange(width) + 0.5) * divisor / full_w
    v = (np.arange(height)[::-1] + 0.5) * divisor / full_h
    u, v = np.broadcast_arrays(u[None, :], v[:, None])
    return rgba(rays_at(occlusion, u, v, params, reference_samples))


def rays_at(occlusion: np.ndarray, u: np.ndarray, v: np.ndarray, params: dict, reference_samples: int) -> np.ndarray:
    """The rays (RGB, float64) of rays starting at occlusion-map positions (u, v), any
    shape; lib/radial_blur_rays.glsl."""
    image = occlusion[..., :3].astype(np.float64)
    f32 = np.float32
    u, v = np.asarray(u).astype(f32), np.asarray(v).astype(f32)
    samples = params["samples"]
    light_u, light_v = (f32(c) for c in params["light_uv"])
    du = (u - light_u) * f32(params["density"]) / f32(samples)
    dv = (v - light_v) * f32(params["density"]) / f32(samples)
    tap_weight, tap_decay = tap_weight_and_decay(params, reference_samples)
    total = np.zeros(u.shape + (3,))
    first = 0.5 if params["mode"] == "invariant" and params["tap_placement"] == "middle" else 1.0
    illumination = 1.0 if first == 1.0 else float(np.float32(tap_decay)) ** (1.0 - first)
    u, v = u - du * f32(first - 1.0), v - dv * f32(first - 1.0)
    for _ in range(taps_to_take(params, tap_decay)):
        u, v = u - du, v - dv
        total += bilinear(image, u.astype(np.float64), v.astype(np.float64)) * (illumination * tap_weight)
        illumination *= tap_decay
    return total * params["exposure"]
