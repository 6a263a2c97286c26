// The sun's shadow map along each epipolar slice (lib/shadow_rows.glsl): for every slice
// of the march's lines, its row of the map's texels column by column and the row's
// min/max tree, for the span walk of the rays at the slice's samples
// (lib/shadow_walk_rows.glsl). Drawn every frame, since the slices turn with the camera
// (nothing keeps them); the lines are the march's (its resolution's target and epipolar_slice_gap:
// LINES_DIVISOR is its divisor). A node of level L reads its 2^L columns from the map
// itself rather than from the columns' texels (one pass, no reads of its own target): the
// columns and each level from 2 on cost two fetches of the map a column.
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
    ShadowRow row = shadowRowOf(lines, at.y, projectionMatrixInverse, cameraMatrixWorld, cameraPosition,
                                sunShadowViewMatrix, sunShadowProjectionMatrix, textureSize(sun_shadow, 0));
    if (at.x < shadowRowPairs(row.samples)) {
        fragColor = vec4(shadowRowColumnOccluders(row, sun_shadow, 2 * at.x),
                         shadowRowColumnOccluders(row, sun_shadow, 2 * at.x + 1));
        return;
    }
    // Levels 2 and up: which level's pair of nodes this texel is.
    int level = 2;
    for (int l = 3; l <= SHADOW_ROW_LEVELS; ++l) {
        if (at.x >= shadowRowOffset(row.samples, l)) {
            level = l;
        }
    }
    vec4 pair;
    for (int side = 0; side < 2; ++side) {
        int first = (2 * (at.x - shadowRowOffset(row.samples, level)) + side) << level;
        int last = min(first + (1 << level), row.samples);
        float nearest = SHADOW_TILE_EMPTY, farthest = first < row.samples ? 0.0 : SHADOW_TILE_EMPTY;
        for (int k = first; k < last; ++k) {
            vec2 occluders = shadowRowColumnOccluders(row, sun_shadow, k);
            nearest = min(nearest, min(occluders.x, occluders.y));
            farthest = max(farthest, max(occluders.x, occluders.y));
        }
        pair[2 * side] = nearest;
        pair[2 * side + 1] = farthest;
    }
    fragColor = pair;
}
