"""Reference of the march_depth pass (march_depth.frag): the nearest surface in each
low-resolution pixel's block of the depth map."""

from __future__ import annotations

import numpy as np

from .lib.march_depth import march_depth


def march_depth_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    nearest = march_depth(inputs["depth"][..., 0].astype(np.float64), pass_.divisor(values))
    out = np.zeros((*nearest.shape, 4))
    out[..., 0], out[..., 3] = nearest, 1.0
    return out
