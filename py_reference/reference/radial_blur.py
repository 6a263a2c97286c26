"""Reference of the radial blur pass (radial_blur.frag, lib/radial_blur_rays.glsl,
lib/radial_blur_sum.glsl, lib/radial_blur_graded_sum.glsl), vectorised over pixels,
one loop step per tap.

Each tap is described by s, its fraction of the ray (0 at the pixel, 1 where the ray
ends, `density` of the way to the light), and the weight it adds; `tap_layout` gives
both for every pixel, `rays_at` sums the taps. Tap positions are formed in float32 as
the shader forms them (uv - s density (uv - light), from the tap's index: no stepping,
so no drift); weights, sampling and sums are float64. With float32 positions the shader
agrees to about 1e-5 of peak; what is left is the sampler's own float32 texel
coordinate on taps that straddle the sun disc's edge (tests/thresholds.py)."""

from __future__ import annotations

import numpy as np

from ..sizes import reduced
from .lib.interleaved_gradient_noise import interleaved_gradient_noise
from .sampling import bilinear, rgba


def tap_weight_and_decay(params: dict, reference_samples: int) -> tuple[float, float]:
    """Per-tap weight and decay of evenly spaced taps: as given in classic mode; in
    invariant mode scaled so that `samples` taps span what reference_samples classic taps do."""
    if params["mode"] == "classic":
        return params["weight"], params["decay"]
    ratio = reference_samples / params["samples"]
    return params["weight"] * ratio, params["decay"] ** ratio


def taps_to_take(params: dict, tap_decay: float) -> int:
    """Evenly spaced taps before the decayed tail falls under tap_cutoff of the whole weight."""
    samples, cutoff = params["samples"], params["tap_cutoff"]
    if cutoff <= 0 or tap_decay >= 1:
        return samples
    if tap_decay <= 0:
        return 1
    return int(np.clip(np.ceil(np.log(np.float32(cutoff)) / np.log(np.float32(tap_decay))), 1, samples))


def graded(params: dict) -> bool:
    return params["mode"] == "invariant" and params["tap_spacing"] == "graded"


def first_offset(params: dict, pixel_x: np.ndarray, pixel_y: np.ndarray, golden: float) -> np.ndarray:
    """Where in its part of the ray the first tap lies, per output pixel (GL pixel
    centres): radialBlurOffset in lib/radial_blur_rays.glsl."""
    shape = np.broadcast(pixel_x, pixel_y).shape
    if params["mode"] == "classic" or params["tap_placement"] == "end":
        return np.ones(shape)
    if params["tap_placement"] == "jittered":
        return 1.0 - np.mod(interleaved_gradient_noise(pixel_x, pixel_y) + params["frame"] * golden, 1.0)
    return np.full(shape, 0.5)


def cutoff_s(params: dict, reference_samples: int) -> float:
    """The fraction of the invariant ray past which tap_cutoff drops the taps (1: none)."""
    cutoff, decay = params["tap_cutoff"], params["decay"]
    if cutoff <= 0 or decay >= 1:
        return 1.0
    return float(np.log2(cutoff) / (reference_samples * np.log2(decay))) if decay > 0 else 0.0


def grading_radius(params: dict, aspect: float) -> float:
    """c of the graded spacing: grading_radius, widened by how far outside the image the light lies."""
    light = np.asarray(params["light_uv"], np.float64)
    outside = np.maximum(np.maximum(-light, light - 1.0), 0.0) * (aspect, 1.0)
    return params["grading_radius"] + float(np.hypot(*outside))


def zone_radius(params: dict, height: int) -> float:
    """The disc zone's radius: light_radius and one texel, where the bilinear taps still
    see the disc's edge (0: no zone)."""
    return params["light_radius"] + 1.0 / height if params["light_radius"] > 0 else 0.0


def _zones(rho, reach, c, zone, density_in_zone):
    """gradedRay: per zone (start |r|, s at its start, length in log(|r| + c), tap density,
    side), the lengths formed without differences of near-equal numbers."""
    before = np.minimum(reach, rho)
    outside = np.minimum(np.maximum(rho - zone, 0.0), before)
    inside = before - outside
    beyond = reach - before
    disc_beyond = np.minimum(beyond, zone)
    low = rho - before
    return [
        (rho, 0.0, np.log1p(outside / (rho - outside + c)), 1.0, 1.0),
        (rho - outside, outside / reach, np.log1p(inside / (low + c)), density_in_zone, 1.0),
        (np.zeros_like(rho), before / reach, np.log1p(disc_beyond / c), density_in_zone, -1.0),
        (disc_beyond, (before + disc_beyond) / reach, np.log1p((beyond - disc_beyond) / (disc_beyond + c)), 1.0, -1.0),
    ]


def _graded_taps(k, offset, step, rho, reach, c, zones):
    """s and the weight factor ds/dt / T of taps k (indices) in the stretched variable:
    tap k is in the zone whose index range holds it, as radialBlurGradedSum assigns them."""
    tau = (k + offset) * step
    s_all, ds_all = np.zeros_like(tau), np.zeros_like(tau)
    begin = 0.0
    first = np.zeros_like(tau)
    for z, (start, s0, length, w, side) in enumerate(zones):
        end = begin + length * w
        last = np.maximum(np.ceil(end / step - offset - 1e-3), first) if z < len(zones) - 1 else np.inf
        here = (k >= first) & (k < last)
        first = last
        a = start + c
        p = -side * np.expm1(-side * (tau - begin) / w)  # side (1 - q), q = e^(-side l)
        s_all = np.where(here, s0 + a * p / reach, s_all)
        ds_all = np.where(here, a * (1 - side * p) / (w * reach), ds_all)
        begin = end
    return s_all, ds_all


def _graded_tau(r, rho, c, zones):
    """gradedTau: the stretched variable where the ray reaches r (signed)."""
    (_, _, l0, _, _), (outside_end, _, l1, w1, _) = zones[:2]
    (_, _, l2, w2, _), (disc_beyond, _, _, _, _) = zones[2:] if len(zones) == 4 else ((0, 0, 0, 1, -1),) * 2
    t1, t2 = l0, l0 + l1 * w1
    t3 = t2 + l2 * w2
    safe = np.abs(r)
    return np.select(
        [r >= outside_end, r >= 0, safe <= disc_beyond],
        [
            np.log1p((rho - r) / (np.maximum(r, 0) + c)),
            t1 + w1 * np.log1p((outside_end - r) / (np.maximum(r, 0) + c)),
            t2 + w2 * np.log1p(safe / c),
        ],
        t3 + np.log1p((safe - disc_beyond) / (disc_beyond + c)),
    )


def tap_layout(params: dict, rho: np.ndarray, offset: np.ndarray, reference_samples: int, c: float, zone: float):
    """(s, weight): each of shape (taps,) + rho.shape; weight includes exposure, and is 0
    for taps past the cutoff. rho: the pixel's distance from the light in image heights;
    offset: first_offset's; c and zone: grading_radius and zone_radius (graded spacing)."""
    samples, density = params["samples"], params["density"]
    k = np.arange(samples).reshape((-1,) + (1,) * np.ndim(rho))
    if graded(params):
        rho = np.maximum(rho, 1e-4 * c)  # radialBlurGradedSum's floor
        reach = np.maximum(density * rho, 1e-4 * c)
        zones = _zones(rho, reach, c, zone, params["disc_tap_density"])[
            : 4 if density > 1 else 2
        ]  # 2, 3: past the light
        total = sum(length * w for _, _, length, w, _ in zones)
        step = total / samples
        s, ds = _graded_taps(k, offset, step, rho, reach, c, zones)
        decay = params["decay"]
        decayed = decay ** (reference_samples * s) if decay > 0 else (s == 0).astype(float)
        weight = params["weight"] * reference_samples * decayed * ds * total / samples
        cut = cutoff_s(params, reference_samples)
        if cut < 1:
            taken = np.clip(np.ceil(_graded_tau(rho - cut * reach, rho, c, zones) / step), 1, samples)
            weight = np.where(k < taken, weight, 0.0)
        return s, weight * params["exposure"]
    tap_weight, tap_decay = tap_weight_and_decay(params, reference_samples)
    s = (k + offset) / samples
    first_decay = np.where(offset == 1.0, 0.0, offset)
    weight = tap_weight * tap_decay ** (k + first_decay)
    weight = np.where(k < taps_to_take(params, tap_decay), weight, 0.0) * np.ones_like(s)
    return s, weight * params["exposure"]


# How close (relative) a tap may come to a zone boundary before float32 rounding in the
# shader may put it on the other side: a few ulps of tau / step, which is up to samples.
BOUNDARY_ROUNDING = 1e-6


def ambiguous_taps(params: dict, rho: np.ndarray, offset: np.ndarray, c: float, zone: float) -> np.ndarray:
    """Where a tap lies within float32 rounding of a boundary between zones of different
    tap density (the disc's zone): shader and reference may then put it in different
    zones, and its weight differs by disc_tap_density. Per pixel, rho's shape."""
    if not graded(params) or zone <= 0 or params["disc_tap_density"] == 1:
        return np.zeros(np.shape(rho), bool)
    density, samples = params["density"], params["samples"]
    rho = np.maximum(rho, 1e-4 * c)
    reach = np.maximum(density * rho, 1e-4 * c)
    zones = _zones(rho, reach, c, zone, params["disc_tap_density"])[: 4 if density > 1 else 2]
    total = sum(length * w for _, _, length, w, _ in zones)
    step = total / samples
    ambiguous = np.zeros(np.shape(rho), bool)
    begin = 0.0
    for (_, _, length, w, _), (_, _, _, w_next, _) in zip(zones, zones[1:]):
        begin = begin + length * w
        if w != w_next:
            boundary = begin / step - offset - 1e-3  # as radialBlurGradedSum's index bound
            ambiguous |= np.abs(boundary - np.round(boundary)) <= BOUNDARY_ROUNDING * np.maximum(np.abs(boundary), 1)
    return ambiguous


def output_rho(occlusion_shape, params: dict, divisor: int):
    """Each output pixel's GL centre (x, y) and its distance from the light in image heights."""
    full_h, full_w = occlusion_shape[:2]
    width, height = reduced((full_w, full_h), divisor)
    x, y = np.broadcast_arrays((np.arange(width) + 0.5)[None, :], (np.arange(height)[::-1] + 0.5)[:, None])
    f32 = np.float32
    du = (x * divisor / full_w).astype(f32) - f32(params["light_uv"][0])
    dv = (y * divisor / full_h).astype(f32) - f32(params["light_uv"][1])
    return x, y, np.hypot(du.astype(np.float64) * (full_w / full_h), dv.astype(np.float64))


def ambiguous_pixels(occlusion_shape, params: dict, divisor: int, golden: float) -> np.ndarray:
    """ambiguous_taps for every pixel of the blur's output (rows top-down)."""
    x, y, rho = output_rho(occlusion_shape, params, divisor)
    full_h, full_w = occlusion_shape[:2]
    return ambiguous_taps(
        params,
        rho,
        first_offset(params, x, y, golden),
        grading_radius(params, full_w / full_h),
        zone_radius(params, full_h),
    )


def radial_blur(occlusion: np.ndarray, params: dict, reference_samples: int, divisor: int, golden: float) -> np.ndarray:
    """At 1/divisor resolution (the manifest's output_divisor for these params) each
    output pixel's ray starts at the centre of the block of occlusion texels it covers:
    u = (i + 0.5) divisor / width."""
    full_h, full_w = occlusion.shape[:2]
    width, height = reduced((full_w, full_h), divisor)
    x = np.arange(width) + 0.5
    y = np.arange(height)[::-1] + 0.5  # GL pixel centres, rows top-down
    x, y = np.broadcast_arrays(x[None, :], y[:, None])
    return rgba(
        rays_at(
            occlusion,
            x * divisor / full_w,
            y * divisor / full_h,
            params,
            reference_samples,
            first_offset(params, x, y, golden),
        )
    )


def rays_at(
    occlusion: np.ndarray, u: np.ndarray, v: np.ndarray, params: dict, reference_samples: int, offset: np.ndarray
) -> np.ndarray:
    """The rays (RGB, float64) of rays starting at occlusion-map positions (u, v), any
    shape; `offset`: first_offset of their output pixels. lib/radial_blur_rays.glsl."""
    image = occlusion[..., :3].astype(np.float64)
    height, width = image.shape[:2]
    f32 = np.float32
    light_u, light_v = (f32(c) for c in params["light_uv"])
    u, v = np.asarray(u).astype(f32), np.asarray(v).astype(f32)
    du, dv = u - light_u, v - light_v
    rho = np.hypot(du.astype(np.float64) * (width / height), dv.astype(np.float64))
    s, weights = tap_layout(
        params,
        rho,
        np.asarray(offset, np.float64),
        reference_samples,
        grading_radius(params, width / height),
        zone_radius(params, height),
    )
    total = np.zeros(u.shape + (3,))
    for s_k, w_k in zip(s, weights):
        if not np.any(w_k):
            continue  # past the cutoff everywhere
        f = (s_k * params["density"]).astype(f32)
        total += bilinear(image, (u - f * du).astype(np.float64), (v - f * dv).astype(np.float64)) * w_k[..., None]
    return total


def radial_blur_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return radial_blur(
        inputs["occlusion"],
        values,
        manifest.constants["REFERENCE_SAMPLES"],
        pass_.divisor(values),
        manifest.constants["GOLDEN_RATIO_FRACTION"],
    )
