"""Reference of the shadow map's tiles (shadow_tiles.frag): each level's nearest and
farthest occluder per tile, an empty texel counting as SHADOW_TILE_EMPTY, laid out as
py_reference/shadow_tiles.py says."""

from __future__ import annotations

import numpy as np

from .. import shadow_tiles


def tiles(shadow_map: np.ndarray, levels: int, empty: float) -> np.ndarray:
    """The atlas (rows top to bottom, as every image here) of a map (the same)."""
    height, width = shadow_map.shape[:2]
    depth = shadow_map[::-1, :, 0].astype(np.float64)  # rows as GL counts them, from the bottom
    depth = np.where(depth > 0.0, depth, empty)
    atlas_width, atlas_height = shadow_tiles.atlas_size((width, height), levels)
    atlas = np.zeros((atlas_height, atlas_width, 4))
    atlas[..., :2] = empty  # below a level's last row
    atlas[..., 3] = 1.0
    for level, offset in enumerate(shadow_tiles.level_offsets((width, height), levels), start=1):
        across, up = shadow_tiles.level_size((width, height), level)
        side = 1 << level
        padded = np.full((up * side, across * side), np.nan)
        padded[:height, :width] = depth
        blocks = padded.reshape(up, side, across, side)
        atlas[:up, offset : offset + across, 0] = np.nanmin(blocks, axis=(1, 3))
        atlas[:up, offset : offset + across, 1] = np.nanmax(blocks, axis=(1, 3))
    return atlas[::-1].astype(np.float32)


def tiles_pass(manifest, pass_, inputs: dict, values: dict, bindings: dict | None) -> np.ndarray:
    """The pass's reference, in the one signature of every image pass (the manifest's `reference`)."""
    constants = manifest.constants
    return tiles(inputs["sun_shadow"], int(constants["SHADOW_TILE_LEVELS"]), float(constants["SHADOW_TILE_EMPTY"]))
