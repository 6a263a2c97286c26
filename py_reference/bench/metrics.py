"""Error of a frame against its converged reference, in linear HDR: RMSE and max error as
fractions of the effect's peak (the brightest ray or in-scattered light of the
reference), PSNR against that peak, and NVIDIA's HDR-FLIP (OpenImageIO's FLIP_diff)
over the whole frame as a viewer sees it: its mean and its 99th percentile, since rings
and blocks are structured error that a mean over the frame hides. A case "looks
converged" when both are within LOOKS_CONVERGED."""

from __future__ import annotations

import math

import numpy as np
import OpenImageIO as oiio


def _buffer(image: np.ndarray) -> oiio.ImageBuf:
    rgb = np.ascontiguousarray(image[..., :3], dtype=np.float32)
    buf = oiio.ImageBuf(oiio.ImageSpec(rgb.shape[1], rgb.shape[0], 3, "float"))
    buf.set_pixels(oiio.ROI(), rgb)
    return buf


# The look of the converged reference, to a viewer: mean HDR-FLIP and its 99th percentile.
LOOKS_CONVERGED = {"flip": 0.01, "flip_p99": 0.05}


def flip_map(reference: np.ndarray, test: np.ndarray) -> np.ndarray:
    """Per-pixel HDR-FLIP of test against reference (0: identical, 1: as different as can be)."""
    diff = oiio.ImageBufAlgo.FLIP_diff(_buffer(reference), _buffer(test))
    if diff.has_error:
        raise RuntimeError(f"FLIP_diff: {diff.geterror()}")
    return diff.get_pixels(oiio.FLOAT)[..., 0]


def flip(reference: np.ndarray, test: np.ndarray) -> float:
    """Mean HDR-FLIP of test against reference."""
    return float(flip_map(reference, test).mean())


def looks_converged(record: dict) -> bool:
    return all(record[k] is not None and record[k] <= bound for k, bound in LOOKS_CONVERGED.items())


def errors(frame: np.ndarray, reference: np.ndarray, effect_peak: float, with_flip: bool = True) -> dict:
    diff = frame[..., :3].astype(np.float64) - reference[..., :3].astype(np.float64)
    rmse = float(np.sqrt(np.mean(diff**2))) / effect_peak
    out = {
        "rmse": rmse,
        "psnr": None if rmse == 0 else -20 * math.log10(rmse),  # identical: no finite PSNR
        "max_error": float(np.abs(diff).max()) / effect_peak,
    }
    if with_flip:
        pixels = flip_map(reference, frame)
        out.update(flip=float(pixels.mean()), flip_p99=float(np.percentile(pixels, 99)))
    else:
        out.update(flip=None, flip_p99=None)
    out["looks_converged"] = looks_converged(out)
    return out
