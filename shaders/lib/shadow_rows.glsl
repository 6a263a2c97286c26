// The sun's shadow map along the epipolar slices (Chen, Baran, Durand & Jarosz 2011;
// Yusov 2013: "1D min/max binary trees" in rectified space). Under a directional sun the
// view rays through one slice's line lie in one plane with the sun's direction, and an
// orthographic map sees that plane edge-on: as one half-line from the eye's point in the
// map. So one row of samples of the map along that half-line serves every ray of the
// slice, and a tree over the row holds only what those rays can meet. A 2D tile of the
// map is mixed wherever any shadow edge lies in it; a node of the row only where the
// half-line itself crosses one, so the walk (shadow_walk_rows.glsl) takes whole nodes
// far more often: on the benchmark's scenes about half the fetches of the tile walk.
// A row is sampled once a texel: sample k is the map's texel at the point start + k + 0.5
// texels along the half-line, start being where it enters the map (0 with the eye
// inside it), so a ray sees a shadow's edge within half a texel of where it lies on the
// map; samples past the map's edge hold no occluder. Every row has the same count of
// samples, the map's diagonal and one more.
// Layout (sun_shadow_rows.frag draws it): slice j owns texture row j. Its first
// ceil(samples / 4) texels hold the samples four to a texel (sample k in channel k % 4
// of texel k / 4; SHADOW_TILE_EMPTY where no occluder), so one fetch also gives the tree's
// nodes of 2 and of 4 samples (levels 1 and 2). Levels 3 to SHADOW_ROW_LEVELS follow side
// by side, two nodes to a texel: node m of level L covers samples m 2^L to (m + 1) 2^L - 1,
// its nearest and farthest occluder in r and g of texel m / 2 of its level for m even, in
// b and a for m odd. Four samples and two nodes to a texel, because a CPU rasteriser pays
// for every texel a pass draws: at one sample or node a texel (a row of samples and one of
// nodes a slice, 1450 x 668 at 640x360) the pass cost 14 ms on llvmpipe drawing nothing.
// (py_reference/reference/lib/shadow_rows.py holds the same rules.)
// Needs: epipolar_lines.glsl, view_ray.glsl, constant SHADOW_TILE_EMPTY.
// Options: none.

#include "epipolar_lines.glsl"
#include "view_ray.glsl"

// A slice's row: the half-line origin + u direction of the map (in texels), sampled from
// u = start on.
struct ShadowRow {
    vec2 origin;  // the eye's point in the map
    vec2 direction;  // unit
    float start;  // where the half-line enters the map (0 with the eye inside it)
    int samples;
    int y;  // its texture row: the slice's
};

// How many samples a row of a map of `mapSize` texels has: the map's diagonal, and one more.
int shadowRowSamples(ivec2 mapSize) {
    return int(ceil(length(vec2(mapSize)))) + 1;
}

// How many texels of a row hold its samples, four to a texel.
int shadowRowSampleTexels(int samples) {
    return (samples + 3) / 4;
}

// How many nodes level L of a row's tree has.
int shadowRowNodes(int samples, int level) {
    return (samples + (1 << level) - 1) >> level;
}

// Where level L (3 to SHADOW_ROW_LEVELS) of a row's tree starts in its texture row; at
// SHADOW_ROW_LEVELS + 1, the row's width.
int shadowRowOffset(int samples, int level) {
    int x = shadowRowSampleTexels(samples);
    for (int l = 3; l < level; ++l) {
        x += (shadowRowNodes(samples, l) + 1) / 2;
    }
    return x;
}

// The nearest (x) and farthest (y) occluder of node `node` of level `level` (0 to
// SHADOW_ROW_LEVELS: level 0 a sample) of the row in texture row `y`: one fetch, at the
// same place in the code whatever the level (a CPU rasteriser runs both sides of a branch
// its lanes split on, and a fetch on each side would cost it two).
vec2 shadowRowNode(sampler2D rows, int y, int samples, int level, int node) {
    bool inSamples = level <= 2;  // in the samples' own texel
    int first = node << level;  // its first sample
    int x = inSamples ? first >> 2 : shadowRowOffset(samples, level) + (node >> 1);
    vec4 texel = texelFetch(rows, ivec2(x, y), 0);
    if (!inSamples) {
        return (node & 1) == 0 ? texel.xy : texel.zw;
    }
    vec2 pair = (first & 2) == 0 ? texel.xy : texel.zw;
    vec2 all4 = vec2(min(min(texel.x, texel.y), min(texel.z, texel.w)), max(max(texel.x, texel.y), max(texel.z, texel.w)));
    return level == 0 ? vec2((first & 1) == 0 ? pair.x : pair.y)
         : level == 1 ? vec2(min(pair.x, pair.y), max(pair.x, pair.y))
                      : all4;
}

// The eye's point in an orthographic map, in texels: as shadowWalkBegin places a ray's
// origin, so that a ray from the eye starts on its rows.
vec2 shadowMapPoint(vec3 point, mat4 lightView, mat4 lightProjection, ivec2 mapSize) {
    vec2 clip = (lightProjection * (lightView * vec4(point, 1.0))).xy;
    return (clip * 0.5 + 0.5) * vec2(mapSize);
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
    row.origin = shadowMapPoint(eye, lightView, lightProjection, mapSize);
    vec3 ray = viewRayDirection(epipolarEnd(lines, float(slice)) / lines.size, projectionInverse, cameraToWorld);
    vec2 rate = (lightProjection * (lightView * vec4(ray, 0.0))).xy * 0.5 * vec2(mapSize);
    // A slice along the light itself projects to a point: any direction serves it.
    row.direction = length(rate) > 1e-12 ? normalize(rate) : vec2(1.0, 0.0);
    // Where the half-line enters the slab 0 <= p < size in each axis (never, its start
    // stays past the map, and every sample holds no occluder).
    float enter = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
        float d = row.direction[axis], o = row.origin[axis];
        if (abs(d) >= 1e-12) {
            enter = max(enter, min((0.0 - o) / d, (float(mapSize[axis]) - o) / d));
        } else if (o < 0.0 || o >= float(mapSize[axis])) {
            enter = 1e30;
        }
    }
    row.start = enter;
    return row;
}

// The occluder of sample k of a row: the depth of the map's texel at its centre,
// SHADOW_TILE_EMPTY past the map or where nothing was drawn.
float shadowRowSample(ShadowRow row, sampler2D shadowMap, int k) {
    vec2 at = row.origin + (row.start + float(k) + 0.5) * row.direction;
    ivec2 texel = ivec2(floor(at));
    ivec2 size = textureSize(shadowMap, 0);
    if (row.start >= 1e29 || any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) {
        return SHADOW_TILE_EMPTY;
    }
    float occluder = texelFetch(shadowMap, texel, 0).r;
    return occluder > 0.0 ? occluder : SHADOW_TILE_EMPTY;
}
