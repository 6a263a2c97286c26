// A walk along a ray's projection through an orthographic (directional light's) depth
// shadow map that says exactly where on the ray the light is seen, taking whole tiles of
// the map's tiles (lib/shadow_tiles.glsl) where it can. In a texel the occluder's depth is
// one value (nearest texel, as shadow_lookup.glsl reads it) and the ray's depth along the
// light's axis is linear in t, so a texel's part of the ray is lit, shadowed, or lit on
// one side of a single point and shadowed on the other. A tile of 2^L x 2^L texels whose
// nearest occluder lies beyond the ray's deepest point in it (at one end of its part, the
// depth being linear) is all lit there, and one whose farthest occluder lies before the
// ray's shallowest point all shadowed: the walk takes such a part whole and goes up a
// level; a tile that is neither sends it down a level, into the child where the walk is.
// Hi-Z ray tracing walks a depth pyramid the same way. The pieces are those of a
// texel-by-texel walk merged where their light is the same, so the lit runs are the same:
// every boundary is at a texel's edge, where t is computed from the same integer at every
// level (never accumulated, so rounding never drifts), or at a texel's split. Cost grows
// with the shadow edges a ray crosses (a few fetches per level each) rather than with the
// texels it covers. Bound: every piece passes at least one texel edge of the line (at most
// width + height + 2 of them), and every step down follows a step up but
// SHADOW_TILE_LEVELS of them, so a walk takes at most 2 (width + height + 2) +
// SHADOW_TILE_LEVELS calls.
// Needs: shadow_walk.glsl, shadow_tiles.glsl, constant SHADOW_TILE_EMPTY, constant SHADOW_TILE_LEVELS.
// Options: none.

#include "shadow_walk.glsl"
#include "shadow_tiles.glsl"

// A walk through the tiles: walk.texel is the index of a tile of the current level.
struct TileWalk {
    ShadowWalk walk;
    int level;
    int offsets[SHADOW_TILE_LEVELS + 1];  // where each level starts in the atlas
};

// The walk starting from shadowWalkBegin's, at the top level.
TileWalk tileWalkBegin(ShadowWalk walk) {
    TileWalk tiles;
    tiles.walk = walk;
    tiles.level = SHADOW_TILE_LEVELS;
    tiles.walk.texel = walk.texel >> SHADOW_TILE_LEVELS;
    shadowTileOffsets(walk.size, tiles.offsets);
    return tiles;
}

// One fetch of the walk. False when it has passed its end. Else, with `moved`, the
// ray's part [tStart, tNext] of a texel or a tile, lit where litFirst says up to tSplit
// and where litSecond says after it (tSplit = tNext but in a texel that a shadow's edge
// crosses); without, the walk went down a level (no part of the ray this call). A texel
// is a tile of level 0 whose nearest and farthest occluder are its own, so one path
// serves every level: a CPU rasteriser runs both sides of a branch its lanes split on,
// and a walk with a branch for texels and one for tiles cost it both on every call.
bool tileWalkNext(inout TileWalk tiles, sampler2D shadowMap, sampler2D shadowTiles, float bias, out bool moved,
                  out float tStart, out float tSplit, out float tNext, out bool litFirst, out bool litSecond) {
    ShadowWalk walk = tiles.walk;
    int level = tiles.level;
    int scale = 1 << level;
    moved = false;
    tStart = tSplit = tNext = walk.t;
    litFirst = litSecond = true;
    if (walk.t >= walk.tEnd || any(lessThan(walk.texel, ivec2(0))) ||
        any(greaterThanEqual(walk.texel * scale, walk.size))) {
        return false;
    }
    // Where the ray leaves this tile across x and across y.
    vec2 boundary = vec2((walk.texel + max(walk.direction, ivec2(0))) * scale);
    vec2 leaveAt = vec2(1e30);
    for (int axis = 0; axis < 2; ++axis) {
        if (abs(walk.texelRate[axis]) >= 1e-20) {
            leaveAt[axis] = (boundary[axis] - walk.texel0[axis]) / walk.texelRate[axis];
        }
    }
    float leave = clamp(min(leaveAt.x, leaveAt.y), walk.t, walk.tEnd);
    vec2 range;  // the nearest and the farthest occluder in the tile
    if (level == 0) {
        float occluder = texelFetch(shadowMap, walk.texel, 0).r;
        range = vec2(occluder > 0.0 ? occluder : SHADOW_TILE_EMPTY);  // nothing drawn there: no shadow
    } else {
        range = texelFetch(shadowTiles, ivec2(tiles.offsets[level] + walk.texel.x, walk.texel.y), 0).rg;
    }
    // Lit where the ray is no further from the light than the occluder (plus bias).
    float depthIn = walk.depth0 + walk.depthRate * walk.t;
    float depthOut = walk.depth0 + walk.depthRate * leave;
    bool allLit = max(depthIn, depthOut) <= range.x + bias;
    bool allShadowed = min(depthIn, depthOut) > range.y + bias;
    if (allLit || allShadowed || level == 0) {
        // The whole part, split where a texel's occluder crosses it: all lit or all
        // shadowed above level 0, by the bounds just tested.
        moved = true;
        tNext = leave;
        float limit = range.x + bias;
        litFirst = depthIn <= limit;
        litSecond = depthOut <= limit;
        tSplit = litFirst == litSecond ? leave : clamp((limit - walk.depth0) / walk.depthRate, walk.t, leave);
        if (leaveAt.x <= leaveAt.y) {
            tiles.walk.texel.x += walk.direction.x;
        } else {
            tiles.walk.texel.y += walk.direction.y;
        }
        tiles.walk.t = leave;
        if (level < SHADOW_TILE_LEVELS) {
            tiles.level = level + 1;
            tiles.walk.texel >>= 1;
        }
        return true;
    }
    // Down into the child the walk is in: past a middle line once t reaches the crossing
    // of it (computed as every edge's crossing is, so the child agrees with the edges).
    tiles.level = level - 1;
    int childSide = scale >> 1;
    for (int axis = 0; axis < 2; ++axis) {
        float middle = float((2 * walk.texel[axis] + 1) * childSide);
        bool upper;
        if (abs(walk.texelRate[axis]) >= 1e-20) {
            bool past = walk.t >= (middle - walk.texel0[axis]) / walk.texelRate[axis];
            upper = walk.direction[axis] > 0 ? past : !past;
        } else {
            upper = walk.texel0[axis] >= middle;
        }
        tiles.walk.texel[axis] = 2 * walk.texel[axis] + (upper ? 1 : 0);
    }
    return true;
}
