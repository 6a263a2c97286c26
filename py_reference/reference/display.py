"""Reference of the display pass (display.frag): exposure, tone curve, sRGB encoding."""

from __future__ import annotations

import numpy as np

from .sampling import rgba


def tonemap(x: np.ndarray, curve: str) -> np.ndarray:
    if curve == "reinhard":
        return x / (1 + x)
    if curve == "aces":
        return np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0, 1)
    return x


def srgb_encode(linear: np.ndarray) -> np.ndarray:
    return np.where(linear <= 0.0031308, linear * 12.92, 1.055 * np.power(linear, 1 / 2.4) - 0.055)


def display(image: np.ndarray, params: dict) -> np.ndarray:
    x = image[..., :3].astype(np.float64) * 2.0 ** params["display_exposure"]
    return rgba(srgb_encode(np.clip(tonemap(x, params["tonemap"]), 0, 1)))


def display_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return display(inputs["image"], values)
