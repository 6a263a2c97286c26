"""What a run's errors depend on, as one hash: every shader, scene and harness source
file, the driver, and the libraries that compute the errors. The errors of a run are
deterministic (a replay gives the same FLIP to every digit), so a second run of the same
fingerprint may take them from the first (`bench --errors-from`) and only time; any
other fingerprint refuses them."""

from __future__ import annotations

import hashlib

import numpy as np
import OpenImageIO as oiio

from ..paths import REPO_ROOT, SCENES_DIR, SHADERS_DIR

HARNESS_DIR = REPO_ROOT / "py_reference"


def _files():
    yield from sorted(p for p in SHADERS_DIR.rglob("*") if p.is_file())
    yield from sorted(SCENES_DIR.glob("*.json"))
    yield from sorted(p for p in HARNESS_DIR.rglob("*.py") if "__pycache__" not in p.parts)


def fingerprint(gl_renderer: str) -> str:
    """sha256 of the sources (path and bytes), the GL renderer and version string, and
    OpenImageIO's and NumPy's versions."""
    digest = hashlib.sha256()
    for path in _files():
        digest.update(str(path.relative_to(REPO_ROOT)).encode() + b"\0" + path.read_bytes() + b"\0")
    for part in (gl_renderer, oiio.__version__, np.__version__):
        digest.update(part.encode() + b"\0")
    return digest.hexdigest()
