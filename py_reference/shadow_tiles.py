"""The layout of a shadow map's tiles (lib/shadow_tiles.glsl): level L of 2^L x 2^L
texels per tile, the levels side by side in one atlas. The GLSL, site/src/core/
shadow_tiles.js and this file hold the same rules; the tests hold them together."""

from __future__ import annotations

from .errors import HarnessError
from .sizes import ceil_div


def level_size(map_size: tuple[int, int], level: int) -> tuple[int, int]:
    """A level's (width, height) in tiles for a map of (width, height) texels."""
    return ceil_div(map_size[0], 1 << level), ceil_div(map_size[1], 1 << level)


def level_offsets(map_size: tuple[int, int], levels: int) -> list[int]:
    """Where levels 1..levels start across the atlas (index L - 1)."""
    offsets, x = [], 0
    for level in range(1, levels + 1):
        offsets.append(x)
        x += level_size(map_size, level)[0]
    return offsets


def atlas_size(map_size: tuple[int, int], levels: int) -> tuple[int, int]:
    """The atlas's (width, height): the levels' widths summed, level 1's height."""
    if levels < 1 or (1 << (levels - 1)) >= max(map_size):
        raise HarnessError(
            f"SHADOW_TILE_LEVELS is {levels}: a map of {map_size[0]}x{map_size[1]} texels has levels 1 to "
            f"{(max(map_size) - 1).bit_length()} (the last one tile across)"
        )
    return sum(level_size(map_size, level)[0] for level in range(1, levels + 1)), level_size(map_size, 1)[1]
