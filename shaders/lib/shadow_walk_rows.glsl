// A ray's walk along its epipolar slice's row of the sun's shadow map and the row's
// min/max tree (shadow_rows.glsl), which says where on the ray the light is seen as the
// tile walk (shadow_walk_tiles.glsl) does, in one dimension: a node whose nearest
// occluder lies beyond the ray's deepest point over its part (at one end, the depth being
// linear in t) is all lit there, one whose farthest lies before its shallowest point all
// shadowed; the walk takes such a part whole and goes up a level, and goes down into the
// child it is in otherwise. A column (level 0) is its texels A and B, each lit on one side
// of a single point at most: the texels the texel walk visits, so the lit runs are its
// (but for a ray within SHADOW_ROW_DRIFT of a texel's corner). Columns' bounds are crossed
// at t computed from the same integer at every level, never accumulated. It serves a ray
// whose projection into the map follows the row: within SHADOW_ROW_DRIFT texels of its
// line over the ray's part in the map, and going its way (or staying within that of one
// point). A ray through a slice's own line does, to its rounding; one of the nearly
// parallel lines a sun far aside gives (held EPIPOLAR_REACH off, epipolar_lines.glsl)
// may not, and takes the tile walk.
// Bound: every piece ends at a node's bound or the walk's end, so at most samples + 2
// pieces; every step down follows a step up but SHADOW_ROW_LEVELS of them: 2 (samples + 2)
// + SHADOW_ROW_LEVELS calls.
// Needs: shadow_walk.glsl, shadow_rows.glsl, constant SHADOW_ROW_DRIFT, constant SHADOW_ROW_LEVELS.
// Options: none.

#include "shadow_walk.glsl"
#include "shadow_rows.glsl"

struct RowWalk {
    ShadowRow row;
    float t;  // where on the ray the walk is
    float tEnd;
    float x0;  // the ray's major coordinate in the map: x0 + xRate t
    float xRate;
    float depth0;  // its distance along the light's view axis: depth0 + depthRate t
    float depthRate;
    int level;
    int node;  // the node of that level the walk is in
};

// The walk along `row` of the ray of `texels` (shadowWalkBegin's: its part inside the
// map), if the ray follows the row; false if it does not (then walk it through the tiles).
bool rowWalkBegin(out RowWalk walk, ShadowWalk texels, ShadowRow row) {
    walk.row = row;
    walk.t = texels.t;
    walk.tEnd = texels.tEnd;
    walk.depth0 = texels.depth0;
    walk.depthRate = texels.depthRate;
    walk.level = SHADOW_ROW_LEVELS;
    walk.node = 0;
    // The ray in the row's coordinates (along its major axis, across it).
    vec2 at0 = row.major == 0 ? texels.texel0 : texels.texel0.yx;
    vec2 rate = row.major == 0 ? texels.texelRate : texels.texelRate.yx;
    walk.x0 = at0.x;
    walk.xRate = rate.x;
    if (walk.t >= walk.tEnd) {
        return true;  // it never meets the map: nothing to walk
    }
    // Off the line: its minor coordinate against the line's at the same major one, at both ends.
    vec2 ends = vec2(walk.t, walk.tEnd);
    vec2 off = abs(at0.y + rate.y * ends - (row.origin.y + (at0.x + rate.x * ends - row.origin.x) * row.slope));
    float back = -float(row.step) * rate.x * (walk.tEnd - walk.t);  // how far it goes against the row
    if (max(off.x, off.y) > SHADOW_ROW_DRIFT || back > SHADOW_ROW_DRIFT) {
        return false;
    }
    if (float(row.step) * rate.x < 0.0) {
        // One that goes back less than the drift stays where it starts.
        walk.x0 += rate.x * walk.t;
        walk.xRate = 0.0;
    }
    float x = walk.x0 + walk.xRate * walk.t;
    int column = clamp(row.step * (int(floor(x)) - row.first), 0, row.samples - 1);
    walk.node = column >> SHADOW_ROW_LEVELS;
    return true;
}

// One piece of a texel: lit where the ray is no further from the light than its occluder
// (plus bias): litFirst at tStart, litSecond at tNext, the change at tSplit.
void rowWalkTexel(RowWalk walk, float occluder, float bias, float tStart, float tNext, out float tSplit,
                  out bool litFirst, out bool litSecond) {
    float limit = occluder + bias;
    litFirst = walk.depth0 + walk.depthRate * tStart <= limit;
    litSecond = walk.depth0 + walk.depthRate * tNext <= limit;
    tSplit = litFirst == litSecond ? tNext : clamp((limit - walk.depth0) / walk.depthRate, tStart, tNext);
}

// One fetch of the walk, as tileWalkNext but in two pieces: false when it has passed its
// end; else with `moved` the ray's part [tStart, tNext] of a node: lit where litFirst says
// up to tSplit and where litSecond says after it, to tMiddle; then where litThird says up
// to tSplit2 and where litFourth says after it (in a column the second texel, B; a node
// above level 0 is one piece, the second empty). Without `moved`, the walk went down a level.
bool rowWalkNext(inout RowWalk walk, sampler2D rows, float bias, out bool moved, out float tStart, out float tSplit,
                 out float tMiddle, out float tSplit2, out float tNext, out bool litFirst, out bool litSecond,
                 out bool litThird, out bool litFourth) {
    ShadowRow row = walk.row;
    int level = walk.level;
    int scale = 1 << level;
    moved = false;
    tStart = tSplit = tMiddle = tSplit2 = tNext = walk.t;
    litFirst = litSecond = litThird = litFourth = true;
    if (walk.t >= walk.tEnd || walk.node * scale >= row.samples) {
        return false;
    }
    bool moving = abs(walk.xRate) >= 1e-20;
    // Where the ray leaves this node: the leaving bound of its last column.
    float bound = shadowRowColumnBounds(row, (walk.node + 1) * scale - 1).y;
    float leave = moving ? clamp((bound - walk.x0) / walk.xRate, walk.t, walk.tEnd) : walk.tEnd;
    // A column is a node of level 0, its texels A and B; above, the node's nearest and
    // farthest occluder.
    vec2 range = shadowRowNode(rows, row.y, row.samples, level, walk.node);
    float depthIn = walk.depth0 + walk.depthRate * walk.t;
    float depthOut = walk.depth0 + walk.depthRate * leave;
    bool allLit = max(depthIn, depthOut) <= min(range.x, range.y) + bias;
    bool allShadowed = min(depthIn, depthOut) > max(range.x, range.y) + bias;
    if (allLit || allShadowed || level == 0) {
        moved = true;
        tNext = leave;
        // In a column, A up to the crossing and B after it; a node above is one piece.
        // (A loop of one pass or none, not an if: a CPU rasteriser runs an if's body under
        // a mask even where no lane takes it, and leaves a loop once none goes on.)
        tMiddle = leave;
        for (int once = level == 0 ? 1 : 0; once > 0; --once) {
            float crossing = shadowRowCrossing(row, walk.node);
            float x = walk.x0 + walk.xRate * walk.t;
            tMiddle = moving ? clamp((crossing - walk.x0) / walk.xRate, walk.t, leave)
                             : (float(row.step) * (x - crossing) < 0.0 ? leave : walk.t);
        }
        rowWalkTexel(walk, range.x, bias, walk.t, tMiddle, tSplit, litFirst, litSecond);
        rowWalkTexel(walk, level == 0 ? range.y : range.x, bias, tMiddle, leave, tSplit2, litThird, litFourth);
        walk.t = leave;
        walk.node += 1;
        if (level < SHADOW_ROW_LEVELS) {
            walk.level = level + 1;
            walk.node >>= 1;
        }
        return true;
    }
    // Down into the child the walk is in: the upper one once t reaches the crossing of
    // its first column's entering bound (computed as every bound's crossing is).
    walk.level = level - 1;
    float middle = shadowRowColumnBounds(row, (2 * walk.node + 1) * (scale >> 1)).x;
    float x = walk.x0 + walk.xRate * walk.t;
    bool upper = moving ? walk.t >= (middle - walk.x0) / walk.xRate : float(row.step) * (x - middle) >= 0.0;
    walk.node = 2 * walk.node + (upper ? 1 : 0);
    return true;
}
