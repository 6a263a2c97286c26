"""Reference of the temporal pass (temporal.frag): reproject, clamp, blend."""

from __future__ import annotations

import numpy as np

from .lib.view_ray import view_directions_from
from .sampling import bilinear


def temporal(frame: np.ndarray, history: np.ndarray, depth: np.ndarray, params: dict, bindings: dict) -> np.ndarray:
    current = frame.astype(np.float64)
    if params["temporal"] == "off" or not bindings["historyValid"]:
        return current
    height, width = current.shape[:2]
    directions = view_directions_from(bindings["projectionMatrixInverse"], bindings["cameraMatrixWorld"], width, height)
    d = depth[..., 0].astype(np.float64)[..., None]
    surface = d > 0
    world = np.where(surface, bindings["cameraPosition"] + d * directions, directions)
    w_in = surface[..., 0].astype(np.float64)
    view = bindings["previousViewMatrix"]
    projection = bindings["previousProjectionMatrix"]
    homogeneous = np.concatenate([world, w_in[..., None]], axis=-1)
    clip = homogeneous @ (projection @ view).T
    with np.errstate(divide="ignore", invalid="ignore"):
        uv = clip[..., :2] / clip[..., 3:4] * 0.5 + 0.5
    valid = (clip[..., 3] > 0) & np.all((uv >= 0) & (uv <= 1), axis=-1)
    padded = np.pad(current, ((1, 1), (1, 1), (0, 0)), mode="edge")
    windows = [padded[1 + dy : 1 + dy + height, 1 + dx : 1 + dx + width] for dy in (-1, 0, 1) for dx in (-1, 0, 1)]
    low, high = np.minimum.reduce(windows), np.maximum.reduce(windows)
    previous = bilinear(history.astype(np.float64), np.nan_to_num(uv[..., 0]), np.nan_to_num(uv[..., 1]))
    previous = np.clip(previous, low, high)
    blended = previous + (current - previous) * params["temporal_blend"]
    return np.where(valid[..., None], blended, current)


def temporal_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return temporal(inputs["volumetric_frame"], inputs["history"], inputs["depth"], values, bindings)
