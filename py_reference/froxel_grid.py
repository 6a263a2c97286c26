"""The froxel grid's layout (lib/froxel_grid.glsl): how its slices tile a 2D atlas, and
whether an atlas fits the GL driver's largest texture. The GLSL, site/src/gl/
froxel_grid.js and this file hold the same rules; the tests hold them together."""

from __future__ import annotations

import math

from .errors import HarnessError
from .sizes import ceil_div


def atlas_tiles(slices: int) -> int:
    """Tiles along each side of the atlas: the smallest integer whose square holds every slice."""
    return math.isqrt(slices - 1) + 1


def atlas_size(width: int, height: int, slices: int) -> tuple[int, int]:
    tiles = atlas_tiles(slices)
    return width * tiles, height * ceil_div(slices, tiles)


GRID_ROLES = ("width", "height", "slices", "near", "far")
SIZE_ROLES = GRID_ROLES[:3]


def grid_of(grid: dict[str, str], params: dict) -> tuple[int, int, int]:
    """(columns across, columns up, slices) from the parameters a pass's `grid` names."""
    return tuple(int(params[grid[role]]) for role in SIZE_ROLES)


def check_grid(grid: dict[str, str], params: dict, max_size: int | None) -> None:
    """A HarnessError when the grid's first slice does not end in front of its far end,
    or when its atlas is larger than the driver's largest texture (naming the largest
    grids that fit)."""
    if not params[grid["near"]] < params[grid["far"]]:
        raise HarnessError(
            f"parameter {grid['near']} ({params[grid['near']]:g}) must be less than "
            f"{grid['far']} ({params[grid['far']]:g}): the grid's first slice ends there"
        )
    width, height, slices = grid_of(grid, params)
    atlas = atlas_size(width, height, slices)
    if max_size is not None and max(atlas) > max_size:
        raise HarnessError(fit_message(tuple(grid[r] for r in SIZE_ROLES), (width, height, slices), atlas, max_size))


def fit_message(names: tuple[str, str, str], grid: tuple[int, int, int], atlas: tuple[int, int], max_size: int) -> str:
    width, height, slices = grid
    fewer = max((s for s in range(2, slices) if max(atlas_size(width, height, s)) <= max_size), default=None)
    scale = max_size / max(atlas)
    smaller = (max(2, int(width * scale)), max(2, int(height * scale)))
    while max(atlas_size(*smaller, slices)) > max_size and min(smaller) > 2:
        smaller = (max(2, smaller[0] - 1), max(2, smaller[1] - 1))
    options = [f"{names[2]} {fewer} at {width}x{height}"] if fewer else []
    if max(atlas_size(*smaller, slices)) <= max_size:
        options.append(f"{smaller[0]}x{smaller[1]} columns at {slices} slices")
    return (
        f"froxel grid {width}x{height}x{slices} needs a {atlas[0]}x{atlas[1]} texture atlas, larger than this GL "
        f"driver's largest texture ({max_size}); the largest that fit: {' or '.join(options) or 'none'}"
    )
