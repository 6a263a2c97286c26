// The sun's shadow map along each epipolar slice (lib/shadow_rows.glsl): for every slice
// of the march's lines, its row of samples of the map and the row's min/max tree, for
// the span walk of the rays at the slice's samples (lib/shadow_walk_rows.glsl). Drawn
// every frame the camera moves, since the slices turn with it; the lines are the
// march's (its resolution's target and epipolar_slice_gap: LINES_DIVISOR is its
// divisor). A node of level L reads its 2^L samples from the map itself rather than
// from the samples' texels (one pass, no reads of its own target): the samples and each
// level from 3 on cost a row's samples in fetches, SHADOW_ROW_LEVELS - 1 of them in all.
#include "lib/view_ray.glsl"
#include "lib/epipolar_lines.glsl"
#include "lib/shadow_rows.glsl"

uniform sampler2D depth;  // for the screen's size
uniform sampler2D sun_shadow;
uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 cameraPosition;
uniform mat4 viewProjectionMatrix;
uniform vec3 sunDirection;
uniform mat4 sunShadowViewMatrix;
uniform mat4 sunShadowProjectionMatrix;
uniform float epipolar_slice_gap;
// Options, compiled in (see shaders/README.md): LINES_DIVISOR, the march's divisor.

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 at = ivec2(gl_FragCoord.xy);
    ivec2 screen = textureSize(depth, 0);
    ivec2 target = (screen + LINES_DIVISOR - 1) / LINES_DIVISOR;
    EpipolarLines lines = epipolarLinesOfSun(viewProjectionMatrix, sunDirection, screen, target, epipolar_slice_gap);
    ivec2 mapSize = textureSize(sun_shadow, 0);
    ShadowRow row = shadowRowOf(lines, at.y, projectionMatrixInverse, cameraMatrixWorld, cameraPosition,
                                sunShadowViewMatrix, sunShadowProjectionMatrix, mapSize);
    int sampleTexels = shadowRowSampleTexels(row.samples);
    if (at.x < sampleTexels) {
        vec4 four;
        for (int c = 0; c < 4; ++c) {
            four[c] = shadowRowSample(row, sun_shadow, 4 * at.x + c);
        }
        fragColor = four;
        return;
    }
    // Levels 3 and up: which level's pair of nodes this texel is.
    int level = 3;
    for (int l = 4; l <= SHADOW_ROW_LEVELS; ++l) {
        if (at.x >= shadowRowOffset(row.samples, l)) {
            level = l;
        }
    }
    vec4 pair = vec4(SHADOW_TILE_EMPTY, SHADOW_TILE_EMPTY, SHADOW_TILE_EMPTY, SHADOW_TILE_EMPTY);
    for (int side = 0; side < 2; ++side) {
        int first = (2 * (at.x - shadowRowOffset(row.samples, level)) + side) << level;
        int last = min(first + (1 << level), row.samples);
        float nearest = SHADOW_TILE_EMPTY, farthest = first < row.samples ? 0.0 : SHADOW_TILE_EMPTY;
        for (int k = first; k < last; ++k) {
            float occluder = shadowRowSample(row, sun_shadow, k);
            nearest = min(nearest, occluder);
            farthest = max(farthest, occluder);
        }
        pair[2 * side] = nearest;
        pair[2 * side + 1] = farthest;
    }
    fragColor = pair;
}
