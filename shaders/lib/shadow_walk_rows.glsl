// A ray's walk along its slice's row of the sun's shadow map and the row's min/max tree
// (shadow_rows.glsl), which says where on the ray the light is seen as the tile walk
// (shadow_walk_tiles.glsl) does, in one dimension: a node whose nearest occluder lies
// beyond the ray's deepest point over its part (at one end, the depth being linear in t)
// is all lit there, one whose farthest lies before its shallowest point all shadowed;
// the walk takes such a part whole and goes up a level, and goes down into the child it
// is in otherwise; a sample (level 0) is lit on one side of a single point at most. Node
// boundaries are crossed at t computed from the same integer at every level, never
// accumulated. It serves a ray whose projection into the map follows the row: within
// SHADOW_ROW_DRIFT texels of its line over the ray's part in the map, and going along it
// (or staying within that of one point). A ray through a slice's own line does, to its
// rounding; one of the nearly parallel lines the sun far aside gives (held
// EPIPOLAR_REACH off, epipolar_lines.glsl) may not, and takes the tile walk.
// Bound: every piece ends at a node's boundary or the walk's end, so at most samples + 2
// pieces; every step down follows a step up but SHADOW_ROW_LEVELS of them: 2 (samples + 2)
// + SHADOW_ROW_LEVELS calls.
// Needs: shadow_walk.glsl, shadow_rows.glsl, constant SHADOW_ROW_LEVELS, constant SHADOW_ROW_DRIFT.
// Options: none.

#include "shadow_walk.glsl"
#include "shadow_rows.glsl"

struct RowWalk {
    float t;  // where on the ray the walk is
    float tEnd;
    float v0;  // the ray's place along the row, in samples from its start: v0 + vRate t
    float vRate;
    float depth0;  // its distance along the light's view axis: depth0 + depthRate t
    float depthRate;
    int level;
    int node;  // the node of that level the walk is in
    int samples;
    int y;  // the row's texture row
};

float shadowRowCross(vec2 a, vec2 b) {
    return a.x * b.y - a.y * b.x;
}

// The walk along `row` of the ray of `texels` (shadowWalkBegin's: its part inside the
// map), if the ray follows the row; false if it does not (then walk it through the tiles).
bool rowWalkBegin(out RowWalk walk, ShadowWalk texels, ShadowRow row) {
    walk.t = texels.t;
    walk.tEnd = texels.tEnd;
    walk.depth0 = texels.depth0;
    walk.depthRate = texels.depthRate;
    walk.samples = row.samples;
    walk.y = row.y;
    vec2 offset = texels.texel0 - row.origin;
    float across0 = shadowRowCross(offset, row.direction);
    float acrossRate = shadowRowCross(texels.texelRate, row.direction);
    float drift = max(abs(across0 + acrossRate * walk.t), abs(across0 + acrossRate * walk.tEnd));
    walk.vRate = dot(texels.texelRate, row.direction);
    walk.v0 = dot(offset, row.direction) - row.start;
    float back = -walk.vRate * (walk.tEnd - walk.t);  // how far the ray goes back along the row
    walk.level = SHADOW_ROW_LEVELS;
    walk.node = 0;
    if (walk.t >= walk.tEnd) {
        return true;  // it never meets the map: nothing to walk
    }
    if (drift > SHADOW_ROW_DRIFT || back > SHADOW_ROW_DRIFT) {
        return false;
    }
    if (walk.vRate < 0.0) {
        // One that goes back less than the drift stays where it starts.
        walk.v0 += walk.vRate * walk.t;
        walk.vRate = 0.0;
    }
    int first = clamp(int(floor(walk.v0 + walk.vRate * walk.t)), 0, row.samples - 1);
    walk.node = first >> SHADOW_ROW_LEVELS;
    return true;
}

// One fetch of the walk, as tileWalkNext: false when it has passed its end; else with
// `moved` the ray's part [tStart, tNext] of a node, lit where litFirst says up to tSplit
// and where litSecond says after it; without, the walk went down a level.
bool rowWalkNext(inout RowWalk walk, sampler2D rows, float bias, out bool moved, out float tStart, out float tSplit,
                 out float tNext, out bool litFirst, out bool litSecond) {
    int level = walk.level;
    int scale = 1 << level;
    moved = false;
    tStart = tSplit = tNext = walk.t;
    litFirst = litSecond = true;
    if (walk.t >= walk.tEnd || walk.node * scale >= walk.samples) {
        return false;
    }
    float boundary = float((walk.node + 1) * scale);
    float leave = walk.vRate >= 1e-20 ? clamp((boundary - walk.v0) / walk.vRate, walk.t, walk.tEnd) : walk.tEnd;
    // A sample is a node of level 0 whose nearest and farthest occluder are its own.
    vec2 range = shadowRowNode(rows, walk.y, walk.samples, level, walk.node);
    float depthIn = walk.depth0 + walk.depthRate * walk.t;
    float depthOut = walk.depth0 + walk.depthRate * leave;
    bool allLit = max(depthIn, depthOut) <= range.x + bias;
    bool allShadowed = min(depthIn, depthOut) > range.y + bias;
    if (allLit || allShadowed || level == 0) {
        moved = true;
        tNext = leave;
        float limit = range.x + bias;
        litFirst = depthIn <= limit;
        litSecond = depthOut <= limit;
        tSplit = litFirst == litSecond ? leave : clamp((limit - walk.depth0) / walk.depthRate, walk.t, leave);
        walk.t = leave;
        walk.node += 1;
        if (level < SHADOW_ROW_LEVELS) {
            walk.level = level + 1;
            walk.node >>= 1;
        }
        return true;
    }
    // Down into the child the walk is in: the upper one once t reaches the crossing of
    // the middle (computed as every boundary's crossing is).
    walk.level = level - 1;
    float middle = float((2 * walk.node + 1) * (scale >> 1));
    bool upper = walk.vRate >= 1e-20 ? walk.t >= (middle - walk.v0) / walk.vRate : walk.v0 >= middle;
    walk.node = 2 * walk.node + (upper ? 1 : 0);
    return true;
}
