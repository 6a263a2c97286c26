"""The layout of the sun's shadow map along the epipolar slices (lib/shadow_rows.glsl):
one texture row per slice, the map's texels its half-line crosses column by column along
its major axis (two to a column at most), two columns to a texel, then levels 2 to
SHADOW_ROW_LEVELS of the row's min/max tree side by side, two nodes to a texel (level 1
is a texel of columns). The GLSL, site/src/core/shadow_rows.js and this file hold the
same rules; the tests hold them together."""

from __future__ import annotations

import math

from .epipolar_layout import layout
from .errors import HarnessError
from .sizes import ceil_div, reduced


def row_samples(map_size: tuple[int, int]) -> int:
    """How many columns a row of a map of (width, height) texels has room for: its
    larger side (shadowRowSamples)."""
    return max(map_size)


def pair_texels(samples: int) -> int:
    """How many texels hold a row's columns, two to a texel (shadowRowPairs)."""
    return ceil_div(samples, 2)


def level_nodes(samples: int, level: int) -> int:
    """How many nodes level L of a row's tree has (shadowRowNodes)."""
    return ceil_div(samples, 1 << level)


def level_offset(samples: int, level: int) -> int:
    """Where level L (2 to SHADOW_ROW_LEVELS) starts in a row's texture row; at
    SHADOW_ROW_LEVELS + 1, the row's width (shadowRowOffset)."""
    return pair_texels(samples) + sum(ceil_div(level_nodes(samples, m), 2) for m in range(2, level))


def rows_size(
    screen: tuple[int, int], divisor: int, slice_gap: float, map_size: tuple[int, int], levels: int
) -> tuple[int, int]:
    """The rows' texture (width, height) for the lines of a screen of `screen` pixels
    whose samples fill the target of `divisor` (the march's), slices `slice_gap` apart,
    of a map of `map_size` with a tree of `levels` levels: a row's texels wide, a slice's
    texture row each."""
    slices, _ = layout(screen, reduced(screen, divisor), slice_gap)
    return level_offset(row_samples(map_size), levels + 1), slices


def rows_problem(size: tuple[int, int], screen: tuple[int, int], max_size: int | None) -> str | None:
    """Why a rows texture of `size` for a screen of `screen` pixels cannot be drawn where
    textures are at most `max_size` across (None when it can, or when the limit is unknown)."""
    if max_size is None or max(size) <= max_size:
        return None
    if size[0] > max_size:
        return (
            f"the sun's shadow rows are {size[0]} texels long (the shadow map's side in columns, two to a "
            f"texel, and their tree), more than this GPU's largest texture ({max_size})"
        )
    # The least gap whose slices (a perimeter over it) fit, in the parameter's steps of half a pixel.
    least = math.ceil(2.0 * (screen[0] + screen[1]) / max_size * 2.0) / 2.0
    return (
        f"the sun's shadow rows would be {size[0]}x{size[1]} texels (a row for each of "
        f"{size[1]} epipolar slices), more than this GPU's largest texture ({max_size}): set "
        f"epipolar_slice_gap to {least:g} or more at {screen[0]}x{screen[1]}"
    )


def check_levels(levels: int, samples: int) -> None:
    """A HarnessError where SHADOW_ROW_LEVELS is below the level the columns' texels hold,
    or above the level of a single node (more levels would add only copies of it)."""
    top = (samples - 1).bit_length()
    if levels < 1 or levels > top:
        raise HarnessError(f"SHADOW_ROW_LEVELS is {levels}: a row of {samples} columns takes 1 to {top} levels")
