// The layout of a shadow map's tiles: level L (1 to SHADOW_TILE_LEVELS) cuts the map
// into tiles of 2^L x 2^L texels (fewer at its far edges where the map's size is not a
// multiple), and keeps for each tile the nearest and the farthest occluder depth in it
// (shadow_tiles.frag). The levels lie side by side in one 2D atlas, level 1 at the left:
// level L is ceil(width / 2^L) x ceil(height / 2^L) texels from x = offset(L), the sum of
// the widths of the levels before it, so the atlas is that sum wide and level 1 high.
// One texture, not a mip chain, because each runtime draws it as an ordinary image pass
// (a render target's mip level cannot be read and drawn in one pass in WebGL2).
// (py_reference/shadow_tiles.py holds the same rules.)
// Needs: constant SHADOW_TILE_LEVELS.
// Options: none.

// A level's size in tiles for a map of mapSize texels.
ivec2 shadowTileLevelSize(ivec2 mapSize, int level) {
    return (mapSize + (1 << level) - 1) >> level;
}

// Where each level starts in the atlas: offsets[L] for L in 1..SHADOW_TILE_LEVELS, and
// offsets[0] the atlas's width.
void shadowTileOffsets(ivec2 mapSize, out int offsets[SHADOW_TILE_LEVELS + 1]) {
    int x = 0;
    for (int level = 1; level <= SHADOW_TILE_LEVELS; ++level) {
        offsets[level] = x;
        x += shadowTileLevelSize(mapSize, level).x;
    }
    offsets[0] = x;
}
