"""NumPy twin of shaders/lib/fog_lights.glsl: what the sun and the spot deliver to
points of the fog, phase applied, and (sun_transmittance on) how much of it the fog on
its way in lets through; visibility comes from the caller (the shadow maps, or exact
shadow rays for the ground truth)."""

from __future__ import annotations

from typing import Callable

import numpy as np

from .fog_optical_depth import fog_optical_depth, sun_path_depth
from .henyey_greenstein import henyey_greenstein


def _sigma_t(params) -> np.ndarray:
    return np.asarray(params["sigma_s"], float) + np.asarray(params["sigma_a"], float)


def fog_sun_depth(params: dict, to_sun, points) -> np.ndarray:
    """Optical depth (n, 3) of the fog the sun's light crosses down to points; 0 with
    sun_transmittance off (fogSunDepth)."""
    if params["sun_transmittance"] == "off":
        return np.zeros(np.shape(points)[:-1] + (3,))
    path = sun_path_depth(points, to_sun, params["fog_top"], params["height_falloff"])[..., None]
    sigma_t = _sigma_t(params)
    with np.errstate(invalid="ignore"):
        return np.where(sigma_t > 0, sigma_t * path, 0.0)


def fog_spot_transmittance(params: dict, spot_position, points) -> np.ndarray:
    """Transmittance (n, 3) of the segment from the spot to points; 1 with
    sun_transmittance off (fogSpotTransmittance)."""
    if params["sun_transmittance"] == "off":
        return np.ones(np.shape(points)[:-1] + (3,))
    spot = np.broadcast_to(np.asarray(spot_position, float), np.shape(points))
    depth = fog_optical_depth(points, spot, params["fog_top"], params["height_falloff"])[..., None]
    return np.exp(-_sigma_t(params) * depth)


def lights(
    bindings: dict,
    params: dict,
    directions: np.ndarray,
    max_anisotropy: float,
    sun_visible: Callable,
    spot_visible: Callable,
) -> Callable:
    """light_at(points, active) -> (sun, spot), each (n, 3): the radiance each light
    scatters toward the eye per unit of sigma_s, phase applied; the spot's dimmed along
    its segment, the sun's not (the march dims it over each step; fog_sun_depth)."""
    to_sun = bindings["sunDirection"] / np.linalg.norm(bindings["sunDirection"])
    sun_phase = henyey_greenstein(params["g"], to_sun, directions, max_anisotropy)[:, None]
    sun = np.asarray(bindings["sunColor"], float) * sun_phase
    spot_on = params["spot_light"] == "on" and bindings["spotIntensity"] > 0
    axis = bindings["spotDirection"] / np.linalg.norm(bindings["spotDirection"])
    cos_cone = np.cos(np.radians(bindings["spotConeAngle"]))

    def light_at(points, active):
        sun_light = sun * sun_visible(points)[:, None]
        spot_light = np.zeros_like(sun_light)
        if spot_on:
            to_spot = bindings["spotPosition"] - points
            distance2 = np.einsum("ij,ij->i", to_spot, to_spot)
            unit = to_spot / np.sqrt(distance2)[:, None]
            inside = (-unit @ axis) >= cos_cone
            phase = henyey_greenstein(params["g"], unit, directions, max_anisotropy)
            strength = np.where(inside, bindings["spotIntensity"] / distance2 * phase, 0.0)
            if inside.any():
                strength = strength * np.where(inside, spot_visible(points, to_spot, distance2), 0.0)
            spot_light = np.asarray(bindings["spotColor"], float) * strength[:, None]
            spot_light = spot_light * fog_spot_transmittance(params, bindings["spotPosition"], points)
        return sun_light, spot_light

    return light_at
