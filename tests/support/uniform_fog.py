"""Coloured uniform fog in a layer whose top is 3 m over the eye, 40 m of it, and its
closed forms: the light a ray gathers with the sun's light undimmed and dimmed on its
way in, and what it lets through. Rays that climb leave the layer early, so each ray's
path length is its own (the layer clip)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from py_reference.reference.lib.henyey_greenstein import henyey_greenstein
from py_reference.reference.raycast import view_directions

SIGMA_S = np.array([0.02, 0.05, 0.1])
SIGMA_A = np.array([0.01, 0.0, 0.03])
DISTANCE = 40.0
ABOVE_EYE = 3.0  # metres from the eye up to the layer's top


def uniform_layer(scene, steps: int, sun_transmittance: str) -> dict:
    """The volumetric values of the layer over scene's eye, at full resolution."""
    return {
        "resolution": "full",
        "steps": steps,
        "sigma_s": SIGMA_S.tolist(),
        "sigma_a": SIGMA_A.tolist(),
        "height_falloff": 0.0,
        "noise_amount": 0.0,
        "jitter": "none",
        "transmittance_cutoff": 0.0,
        "max_distance": DISTANCE,
        "fog_top": scene.camera_position[1] + ABOVE_EYE,
        "sun_transmittance": sun_transmittance,
    }


@dataclass
class ClosedForm:
    inscattered: np.ndarray  # (height, width, 3)
    transmittance: np.ndarray  # (height, width, 3): each channel's, which differ (coloured fog)
    cut_short: float  # the share of rays the layer's top ends before DISTANCE


def closed_form(scene, size, g: float, max_anisotropy: float, dimmed: bool) -> ClosedForm:
    """dimmed: the sun's light reaching height y has crossed sigma_t (top - y) / L_y of fog,
    and along a ray of vertical part d_y that depth falls by sigma_t d_y / L_y per metre,
    so the ray gathers sigma_s phase E T_sun(eye) (1 - exp(-rate l)) / rate over its
    length l, rate = sigma_t (1 - d_y / L_y); undimmed, rate = sigma_t and T_sun = 1."""
    directions = view_directions(scene, *size)
    to_sun = scene.sun_direction / np.linalg.norm(scene.sun_direction)
    phase = henyey_greenstein(g, to_sun, directions, max_anisotropy)[..., None]
    climb = directions[..., 1]
    with np.errstate(divide="ignore"):
        length = np.where(climb > 0, np.minimum(DISTANCE, ABOVE_EYE / climb), DISTANCE)[..., None]
    sigma_t = SIGMA_S + SIGMA_A
    if dimmed:
        rate = sigma_t * (1 - climb / to_sun[1])[..., None]
        at_eye = np.exp(-sigma_t * ABOVE_EYE / to_sun[1])
    else:
        rate, at_eye = np.broadcast_to(sigma_t, length.shape[:-1] + (3,)), 1.0
    inscattered = scene.sun_color * phase * SIGMA_S * at_eye * -np.expm1(-rate * length) / rate
    return ClosedForm(inscattered, np.exp(-sigma_t * length), float((length < DISTANCE).mean()))
