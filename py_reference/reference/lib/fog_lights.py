"""NumPy twin of shaders/lib/fog_lights.glsl: what the sun and the spot deliver to
points of the fog, phase applied; visibility comes from the caller (the shadow maps,
or exact shadow rays for the ground truth)."""

from __future__ import annotations

from typing import Callable

import numpy as np

from .henyey_greenstein import henyey_greenstein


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
