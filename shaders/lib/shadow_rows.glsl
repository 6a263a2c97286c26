// The sun's shadow map along the epipolar slices (Chen, Baran, Durand & Jarosz 2011;
// Yusov 2013: "1D min/max binary trees" in rectified space). Under a directional sun the
// view rays through one slice's line lie in one plane with the sun's direction, and an
// orthographic map sees that plane edge-on: as one half-line from the eye's point in the
// map. So one row of the map's texels along that half-line serves every ray of the slice,
// and a tree over the row holds only what those rays can meet. A 2D tile of the map is
// mixed wherever any shadow edge lies in it; a node of the row only where the half-line
// itself crosses one, so the walk along it (shadow_walk_rows.glsl) takes whole nodes far
// more often than the tile walk does.
// A row is the texels the half-line crosses, column by column of the map along its
// major axis (the one it moves along the most): in one column it crosses at most one
// boundary of the other axis, so a column holds one texel or two, the one where the line
// enters the column (A) and the one where it leaves it (B). So the row is exact: the
// texels a ray along it crosses, in order, are those the texel walk of the map visits.
// Where A and B differ the line crosses between them at the integer of the minor axis
// between them, found from the line itself (shadowRowCrossing), by the build and by the
// walk alike. Sample k is column first + k step; a row has room for the map's larger
// side of columns; a column or texel past the map holds no occluder.
// Layout (sun_shadow_rows.frag draws it): slice j owns texture row j. Its first
// ceil(samples / 2) texels hold the columns two to a texel (A and B of column 2m in r and
// g of texel m, of column 2m + 1 in b and a; SHADOW_TILE_EMPTY where no occluder), so one
// fetch also gives the tree's node of two columns (level 1). Levels 2 to
// SHADOW_ROW_LEVELS follow side by side, two nodes to a texel: node m of level L covers
// columns m 2^L to (m + 1) 2^L - 1, its nearest and farthest occluder in r and g of texel
// m / 2 of its level for m even, in b and a for m odd. Packed so, because every texel
// works out its row's line again (shadowRowOf), the same for all of a row's texels: the
// fewer texels a row takes, the fewer times (at 640x360 with a half's lines on llvmpipe
// that work and the target's own cost were about 5.6 ms of the pass's 13).
// (py_reference/reference/lib/shadow_rows.py holds the same rules.)
// Needs: epipolar_lines.glsl, view_ray.glsl, shadow_walk.glsl, constant SHADOW_TILE_EMPTY.
// Options: none.

#include "epipolar_lines.glsl"
#include "view_ray.glsl"
#include "shadow_walk.glsl"

// A slice's row: the half-line origin + u direction of the map (in texels), from where it
// enters the map, in coordinates along its major axis and across it.
struct ShadowRow {
    vec2 origin;  // the eye's point in the map, (major, minor)
    float slope;  // the minor coordinate's change per unit of the major one (at most 1 across)
    int major;  // 0: x, 1: y
    int step;  // +1 or -1: the way the half-line goes along the major axis
    int first;  // the column where it enters the map
    bool meets;  // whether it meets the map at all
    ivec2 size;  // the map's, (major, minor)
    int samples;  // columns a row has room for
    int y;  // its texture row: the slice's
};

// How many columns a row of a map of `mapSize` texels has room for: its larger side.
int shadowRowSamples(ivec2 mapSize) {
    return max(mapSize.x, mapSize.y);
}

// How many texels hold a row's columns, two to a texel.
int shadowRowPairs(int samples) {
    return (samples + 1) / 2;
}

// How many nodes level L of a row's tree has.
int shadowRowNodes(int samples, int level) {
    return (samples + (1 << level) - 1) >> level;
}

// Where level L (2 to SHADOW_ROW_LEVELS) of a row's tree starts in its texture row; at
// SHADOW_ROW_LEVELS + 1, the row's width.
int shadowRowOffset(int samples, int level) {
    int x = shadowRowPairs(samples);
    for (int l = 2; l < level; ++l) {
        x += (shadowRowNodes(samples, l) + 1) / 2;
    }
    return x;
}

// Node `node` of level `level` of the row in texture row `y`: at level 0 (a column) its
// occluders A and B, above it its nearest (x) and farthest (y) occluder. One fetch, at
// one place in the code whatever the level (a CPU rasteriser runs both sides of a branch
// its lanes split on, and a fetch on each would cost it two).
vec2 shadowRowNode(sampler2D rows, int y, int samples, int level, int node) {
    int x = level == 0 ? node >> 1 : level == 1 ? node : shadowRowOffset(samples, level) + (node >> 1);
    vec4 texel = texelFetch(rows, ivec2(x, y), 0);
    vec2 half_ = (node & 1) == 0 ? texel.xy : texel.zw;
    vec2 both = vec2(min(min(texel.x, texel.y), min(texel.z, texel.w)), max(max(texel.x, texel.y), max(texel.z, texel.w)));
    return level == 1 ? both : half_;
}

// The map's texel (x, y) at a column and a minor index.
ivec2 shadowRowTexel(ShadowRow row, int column, int across) {
    return row.major == 0 ? ivec2(column, across) : ivec2(across, column);
}

// Column k's texel index along the major axis, and its bounds where the line enters and
// leaves it (major coordinates).
int shadowRowColumnIndex(ShadowRow row, int k) {
    return row.first + row.step * k;
}
vec2 shadowRowColumnBounds(ShadowRow row, int k) {
    float c = float(shadowRowColumnIndex(row, k));
    return row.step > 0 ? vec2(c, c + 1.0) : vec2(c + 1.0, c);
}

// The line's minor coordinate at major coordinate `at`.
float shadowRowMinorAt(ShadowRow row, float at) {
    return row.origin.y + (at - row.origin.x) * row.slope;
}

// Column k's minor indices where the line enters (x) and leaves (y) it.
ivec2 shadowRowAcross(ShadowRow row, int k) {
    vec2 bounds = shadowRowColumnBounds(row, k);
    return ivec2(floor(vec2(shadowRowMinorAt(row, bounds.x), shadowRowMinorAt(row, bounds.y))));
}

// Where in column k (a major coordinate) the line crosses from A to B: the integer of the
// minor axis between them (its leaving bound where they are one texel).
float shadowRowCrossing(ShadowRow row, int k) {
    ivec2 across = shadowRowAcross(row, k);
    if (across.x == across.y) {
        return shadowRowColumnBounds(row, k).y;
    }
    float boundary = float(max(across.x, across.y));
    return row.origin.x + (boundary - row.origin.y) / row.slope;
}

// The row of slice `slice` of these lines, for a camera at `eye` (whose inverse
// projection and world matrix give its rays). Its direction is that of the ray through
// the slice's end at the screen's border, the farthest of its points from the sun's (so
// the most oblique to the light: a ray toward the sun projects to a point).
ShadowRow shadowRowOf(EpipolarLines lines, int slice, mat4 projectionInverse, mat4 cameraToWorld, vec3 eye,
                      mat4 lightView, mat4 lightProjection, ivec2 mapSize) {
    ShadowRow row;
    row.samples = shadowRowSamples(mapSize);
    row.y = slice;
    vec2 origin = shadowMapPoint(eye, lightView, lightProjection, mapSize);
    vec3 ray = viewRayDirection(epipolarEnd(lines, float(slice)) / lines.size, projectionInverse, cameraToWorld);
    vec2 rate = (lightProjection * (lightView * vec4(ray, 0.0))).xy * 0.5 * vec2(mapSize);
    // A slice along the light itself projects to a point: any direction serves it.
    vec2 direction = length(rate) > 1e-12 ? normalize(rate) : vec2(1.0, 0.0);
    row.major = abs(direction.x) >= abs(direction.y) ? 0 : 1;
    row.origin = row.major == 0 ? origin : origin.yx;
    vec2 d = row.major == 0 ? direction : direction.yx;
    row.size = row.major == 0 ? mapSize : mapSize.yx;
    row.step = d.x >= 0.0 ? 1 : -1;
    row.slope = d.y / d.x;
    // Where the half-line enters the slab 0 <= p < size in each axis.
    float enter = 0.0, leave = 1e30;
    for (int axis = 0; axis < 2; ++axis) {
        float o = row.origin[axis], v = d[axis];
        if (abs(v) >= 1e-12) {
            float a = (0.0 - o) / v, b = (float(row.size[axis]) - o) / v;
            enter = max(enter, min(a, b));
            leave = min(leave, max(a, b));
        } else if (o < 0.0 || o >= float(row.size[axis])) {
            leave = -1.0;
        }
    }
    row.meets = enter < leave;
    // The column it goes into from there (a ten-thousandth of a texel on, so that a start
    // on a column's bound counts for the column ahead, as the texel walk's first texel does).
    row.first = clamp(int(floor(row.origin.x + (enter + 1e-4) * d.x)), 0, row.size.x - 1);
    return row;
}

// The occluders A and B of column k: the map's texels where the line enters the column
// and where it leaves it, SHADOW_TILE_EMPTY past the map or where nothing was drawn.
vec2 shadowRowColumnOccluders(ShadowRow row, sampler2D shadowMap, int k) {
    int column = shadowRowColumnIndex(row, k);
    ivec2 across = shadowRowAcross(row, k);
    vec2 occluders = vec2(SHADOW_TILE_EMPTY);
    for (int side = 0; side < 2; ++side) {
        int minor = side == 0 ? across.x : across.y;
        if (row.meets && column >= 0 && column < row.size.x && minor >= 0 && minor < row.size.y) {
            float occluder = texelFetch(shadowMap, shadowRowTexel(row, column, minor), 0).r;
            occluders[side] = occluder > 0.0 ? occluder : SHADOW_TILE_EMPTY;
        }
    }
    return occluders;
}
