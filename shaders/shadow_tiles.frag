// The sun's shadow map in tiles (lib/shadow_tiles.glsl): each atlas texel is one tile
// of one level, and holds the nearest (r) and the farthest (g) occluder depth among the
// map's texels in it. A texel with no occluder (depth 0: nothing drawn there) counts as
// one infinitely far, since it shadows nothing; a tile of such texels only is
// SHADOW_TILE_EMPTY in both. The span walk (lib/shadow_walk_tiles.glsl) reads a tile as
// all lit for a ray nearer than its nearest occluder and all shadowed for one beyond its
// farthest. Each level is reduced from the map itself, not from the level below (one
// pass, no reads of its own target): level L reads 4^L texels per tile, so the pass reads
// the map SHADOW_TILE_LEVELS times over in all.
#include "lib/shadow_tiles.glsl"

uniform sampler2D sun_shadow;

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 at = ivec2(gl_FragCoord.xy);
    ivec2 mapSize = textureSize(sun_shadow, 0);
    int offsets[SHADOW_TILE_LEVELS + 1];
    shadowTileOffsets(mapSize, offsets);
    int level = SHADOW_TILE_LEVELS;
    for (int l = SHADOW_TILE_LEVELS; l >= 1; --l) {
        if (at.x >= offsets[l]) {
            level = l;
            break;
        }
    }
    ivec2 tile = ivec2(at.x - offsets[level], at.y);
    if (tile.y >= shadowTileLevelSize(mapSize, level).y) {
        fragColor = vec4(SHADOW_TILE_EMPTY, SHADOW_TILE_EMPTY, 0.0, 1.0);  // below a level's last row: unused
        return;
    }
    ivec2 low = tile << level;
    ivec2 high = min(low + (1 << level), mapSize);
    float nearest = SHADOW_TILE_EMPTY, farthest = 0.0;
    for (int y = low.y; y < high.y; ++y) {
        for (int x = low.x; x < high.x; ++x) {
            float occluder = texelFetch(sun_shadow, ivec2(x, y), 0).r;
            float depth = occluder > 0.0 ? occluder : SHADOW_TILE_EMPTY;
            nearest = min(nearest, depth);
            farthest = max(farthest, depth);
        }
    }
    fragColor = vec4(nearest, farthest, 0.0, 1.0);
}
