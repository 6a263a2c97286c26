"""Reference of the display pass (display.frag): exposure, tone curve, sRGB encoding."""

from __future__ import annotations

import numpy as np

from .lib.srgb_encode import srgb_encode
from .lib.tonemap_aces import tonemap_aces
from .lib.tonemap_reinhard import tonemap_reinhard
from .sampling import rgba


def tonemap(x: np.ndarray, curve: str) -> np.ndarray:
    """The tone curve the display pass's option picks (none passes x on)."""
    return {"reinhard": tonemap_reinhard, "aces": tonemap_aces}.get(curve, lambda v: v)(x)


def display(image: np.ndarray, params: dict) -> np.ndarray:
    x = image[..., :3].astype(np.float64) * 2.0 ** params["display_exposure"]
    return rgba(srgb_encode(np.clip(tonemap(x, params["tonemap"]), 0, 1)))


def display_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return display(inputs["image"], values)
