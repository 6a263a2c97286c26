"""Assertions on images shared by the tests. Each comparison that fails leaves actual,
expected and difference images under tests/output/ (EXR for data, PNG to look at)."""

from __future__ import annotations

import numpy as np

from py_reference.goldens import write_failure


def assert_informative(image: np.ndarray, what: str) -> None:
    """Not black and not constant: a test on such an image proves nothing."""
    rgb = image[..., :3]
    assert np.isfinite(rgb).all(), f"{what}: holds NaN or Inf"
    assert np.abs(rgb).max() > 0, f"{what}: is black"
    assert rgb.max() > rgb.min(), f"{what}: is constant"


def peak(image: np.ndarray) -> float:
    return float(np.abs(image[..., :3]).max())


def assert_close_to_peak(actual, expected, tolerance: float, name: str, mask=None) -> float:
    """max |actual - expected| <= tolerance * peak(expected), over `mask` if given.
    Returns the measured error as a fraction of peak, for the record."""
    assert_informative(expected, f"{name}: expected")
    error = np.abs(actual[..., :3].astype(np.float64) - expected[..., :3]).max(axis=-1)
    if mask is not None:
        error = np.where(mask, error, 0.0)
    relative = float(error.max()) / peak(expected)
    if relative > tolerance:
        folder = write_failure(name, np.asarray(actual, np.float32), np.asarray(expected, np.float32))
        raise AssertionError(f"{name}: max error {relative:.3g} of peak exceeds {tolerance:g}; images in {folder}")
    return relative
