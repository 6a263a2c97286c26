"""Reference of the temporal pass (temporal.frag): on a held view, the history at the
pixel itself, clamped to this frame's 3x3 neighbourhood, blended."""

from __future__ import annotations

import numpy as np


def temporal(frame: np.ndarray, history: np.ndarray, params: dict, bindings: dict) -> np.ndarray:
    current = frame.astype(np.float64)
    if params["temporal"] == "off" or not bindings["historyValid"]:
        return current
    height, width = current.shape[:2]
    padded = np.pad(current, ((1, 1), (1, 1), (0, 0)), mode="edge")
    windows = [padded[1 + dy : 1 + dy + height, 1 + dx : 1 + dx + width] for dy in (-1, 0, 1) for dx in (-1, 0, 1)]
    low, high = np.minimum.reduce(windows), np.maximum.reduce(windows)
    previous = np.clip(history.astype(np.float64), low, high)
    return previous + (current - previous) * params["temporal_blend"]


def temporal_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    return temporal(inputs["volumetric_frame"], inputs["history"], values, bindings)
