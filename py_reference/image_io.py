"""Image files through OpenImageIO. In memory an image is float32 (height, width, 4),
rows top-down as a person views it; the GL layer flips to GL's bottom-up order.

Writes go to a temporary file beside the target and are renamed into place, so a failed
run never leaves a half-written file.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

from .errors import HarnessError

DATA_FORMATS = {".exr"}
DISPLAY_FORMATS = {".png"}


def read_image(path: Path | str) -> np.ndarray:
    path = Path(path)
    if not path.is_file():
        raise HarnessError(f"image {path} does not exist")
    buf = oiio.ImageBuf(str(path))
    pixels = buf.get_pixels(oiio.FLOAT) if not buf.has_error else None
    if pixels is None or buf.has_error:
        raise HarnessError(f"cannot read image {path}: {buf.geterror() or oiio.geterror()}")
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    channels = pixels.shape[2]
    if channels not in (3, 4):
        raise HarnessError(f"image {path} has {channels} channel(s); passes take RGB or RGBA")
    image = np.ones(pixels.shape[:2] + (4,), dtype=np.float32)
    image[:, :, :channels] = pixels
    bad = ~np.isfinite(image)
    if bad.any():
        y, x, _ = np.argwhere(bad)[0]
        raise HarnessError(
            f"image {path} holds {int(bad.any(axis=2).sum())} pixel(s) with NaN or Inf, "
            f"the first at x={x}, y={y} (from the top); passes take finite values only"
        )
    return image


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def quantize_8bit(display: np.ndarray) -> np.ndarray:
    """Display-encoded [0, 1] values to uint8, round to nearest."""
    return np.round(np.clip(display, 0.0, 1.0) * 255.0).astype(np.uint8)


def write_image(path: Path | str, image: np.ndarray) -> None:
    """EXR: float32 RGBA as given. PNG: an already display-encoded image, as 8-bit RGB."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in DATA_FORMATS | DISPLAY_FORMATS:
        raise HarnessError(f"output {path}: use .exr for data or .png for viewing")
    if not path.parent.is_dir():
        raise HarnessError(f"output folder {path.parent} does not exist")
    if suffix in DISPLAY_FORMATS:
        pixels, fmt = quantize_8bit(image[:, :, :3]), oiio.UINT8
    else:
        pixels, fmt = np.ascontiguousarray(image, dtype=np.float32), oiio.FLOAT
    height, width, channels = pixels.shape
    spec = oiio.ImageSpec(width, height, channels, fmt)
    if suffix == ".exr":
        spec.attribute("compression", "zip")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    try:
        out = oiio.ImageOutput.create(tmp)
        if out is None or not out.open(tmp, spec):
            raise HarnessError(f"cannot write {path}: {oiio.geterror()}")
        ok = out.write_image(pixels)
        out.close()
        if not ok:
            raise HarnessError(f"cannot write {path}: {out.geterror()}")
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file usual rights
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
