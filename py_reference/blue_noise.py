"""Blue noise by Ulichney's void-and-cluster method (1993), in NumPy, and its data file.

A pattern of ranks is built on a torus: every texel gets a distinct rank, and texels of
neighbouring ranks lie far apart, so any threshold of it is evenly spread with no
low-frequency clumps. `python -m py_reference blue-noise` rewrites shaders/data/blue_noise.json;
the site and the harness both read that file.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .errors import HarnessError
from .paths import SHADERS_DIR

NOISE_FILE = SHADERS_DIR / "data" / "blue_noise.json"
SIGMA = 1.5  # Ulichney's recommended Gaussian width, in texels
INITIAL_FRACTION = 0.1


def _kernel(size: int) -> np.ndarray:
    """Toroidal Gaussian centred on texel (0, 0)."""
    d = np.minimum(np.arange(size), size - np.arange(size)).astype(np.float64)
    g = np.exp(-(d**2) / (2 * SIGMA**2))
    return np.outer(g, g)


def void_and_cluster(size: int = 64, seed: int = 1) -> np.ndarray:
    """Ranks 0..size^2-1 as a (size, size) array."""
    kernel = _kernel(size)
    spectrum = np.fft.rfft2(kernel)
    energy_of = lambda pattern: np.fft.irfft2(np.fft.rfft2(pattern) * spectrum, s=(size, size))  # noqa: E731
    shifted = lambda y, x: np.roll(np.roll(kernel, y, axis=0), x, axis=1)  # noqa: E731
    rng = np.random.default_rng(seed)
    count = size * size
    pattern = np.zeros((size, size), bool)
    pattern.flat[rng.choice(count, int(count * INITIAL_FRACTION), replace=False)] = True

    # Relax the initial pattern: move the tightest cluster's point into the largest void.
    energy = energy_of(pattern.astype(float))
    while True:
        cluster = np.unravel_index(np.where(pattern, energy, -np.inf).argmax(), pattern.shape)
        pattern[cluster] = False
        energy -= shifted(*cluster)
        void = np.unravel_index(np.where(pattern, np.inf, energy).argmin(), pattern.shape)
        if void == cluster:
            pattern[cluster] = True
            energy += shifted(*cluster)
            break
        pattern[void] = True
        energy += shifted(*void)

    ranks = np.zeros((size, size), int)
    ones = int(pattern.sum())
    # Phase 1: rank the initial points, tightest cluster last removed gets the lowest rank.
    work, work_energy = pattern.copy(), energy.copy()
    for rank in range(ones - 1, -1, -1):
        cluster = np.unravel_index(np.where(work, work_energy, -np.inf).argmax(), work.shape)
        work[cluster] = False
        work_energy -= shifted(*cluster)
        ranks[cluster] = rank
    # Phases 2 and 3: fill the largest void, one rank at a time, until every texel has one.
    for rank in range(ones, count):
        void = np.unravel_index(np.where(pattern, np.inf, energy).argmin(), pattern.shape)
        pattern[void] = True
        energy += shifted(*void)
        ranks[void] = rank
    return ranks


def write_noise_file(path: Path = NOISE_FILE, size: int = 64) -> None:
    values = (void_and_cluster(size) + 0.5) / (size * size)
    data = {
        "about": "void-and-cluster blue noise, values (rank + 0.5) / size^2; rows from the bottom (GL order); "
        "made by python -m py_reference blue-noise",
        "size": size,
        "values": [[round(float(v), 8) for v in row] for row in values],
    }
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, separators=(",", ":")) + "\n")
    tmp.replace(path)


def load_noise(path: Path = NOISE_FILE) -> np.ndarray:
    """The noise as an RGBA image (value in every channel), rows top-down like any image."""
    try:
        data = json.loads(Path(path).read_text())
        gl_rows = np.array(data["values"], dtype=np.float32)
    except (OSError, KeyError, ValueError) as error:
        raise HarnessError(f"cannot read blue noise {path}: {error}") from None
    image = np.repeat(np.flipud(gl_rows)[..., None], 4, axis=2)
    image[..., 3] = 1.0
    return image
