"""How many epipolar slices and samples a target holds (epipolarLayout in
shaders/lib/epipolar_lines.glsl): read by the NumPy twin of the lines and by the sizes of
the sun's shadow rows (shadow_rows.py), which are a texture row a slice."""

from __future__ import annotations

import math


def layout(screen: tuple[int, int], target: tuple[int, int], slice_gap: float) -> tuple[int, int]:
    """(slices, samples per slice) of a target of `target` texels for a screen of
    `screen` pixels: slices about slice_gap pixels apart along the screen's border."""
    texels = target[0] * target[1]
    slices = min(max(math.ceil(2.0 * (screen[0] + screen[1]) / max(slice_gap, 1e-3)), 1), texels)
    return slices, texels // slices
