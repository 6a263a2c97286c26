// Froxel pass 1 of 2: the medium of every froxel of the grid (lib/froxel_grid.glsl), one
// atlas texel each. A froxel is sampled once, on its column's centre ray at a depth
// inside its slice (the middle, or a blue-noise offset that moves on by the golden ratio
// each frame): r, the relative density times the sun's visibility; g, the density times
// what the spot delivers (its intensity over distance squared, in its cone and out of
// its shadow); a, the density (froxel_integrate.frag takes the extinction from it). What
// reaches a froxel does not depend on where the eye is, so neither does its history:
// the phase function, which does, is applied in the integration. (Stored with the phase,
// a moving camera's history held the sun's glow where it had been: at 30 cm a frame the
// history was 15 times further from the truth than no history.)
// With froxel_history on, the froxel's history is read where its centre fell in the
// previous frame's grid and blended in, so that the jittered samples of many frames
// average within the froxel; a centre that was outside that grid starts again, and one
// that moved FROXEL_HISTORY_MOTION froxels or more keeps none of it.
#include "lib/froxel_sample.glsl"
#include "lib/view_ray.glsl"
#include "lib/fog_density.glsl"
#include "lib/fog_lights.glsl"

uniform sampler2D blue_noise;
uniform sampler2D froxel_scattering_history;

uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 cameraPosition;
uniform mat4 previousViewMatrix;
uniform mat4 previousProjectionMatrix;
uniform int historyValid;

uniform vec3 sigma_s;
uniform float g;
uniform float fog_top;
uniform float height_falloff;
uniform float noise_amount;
uniform float noise_scale;
uniform float max_distance;
uniform int froxel_width;
uniform int froxel_height;
uniform int froxel_slices;
uniform float froxel_near;
uniform float froxel_blend;
uniform int frame;
// Options, compiled in (see shaders/README.md): JITTER, SPOT_LIGHT, FROXEL_HISTORY.

layout(location = 0) out vec4 fragColor;

void main() {
    FroxelGrid grid = froxelGrid(froxel_width, froxel_height, froxel_slices);
    ivec3 froxel = froxelOfTexel(ivec2(gl_FragCoord.xy), grid);
    if (froxel.z >= grid.size.z) {
        fragColor = vec4(0.0);  // a spare tile of the atlas
        return;
    }
    vec2 uv = (vec2(froxel.xy) + 0.5) / vec2(grid.size.xy);
    vec3 direction = viewRayDirection(uv, projectionMatrixInverse, cameraMatrixWorld);
    float perDepth = 1.0 / dot(direction, cameraForward(cameraMatrixWorld));  // ray length per metre of view depth

    float offset = 0.5;
    if (JITTER == JITTER_BLUE_NOISE) {
        // Neighbouring slices of one column take different cells of the tile.
        ivec2 cell = (froxel.xy + froxel.z * ivec2(17, 29)) % textureSize(blue_noise, 0);
        offset = fract(texelFetch(blue_noise, cell, 0).r + float(frame) * GOLDEN_RATIO_FRACTION);
    }
    float depth = froxelBoundaryDepth(float(froxel.z) + offset, froxel_slices, froxel_near, max_distance);
    vec3 p = cameraPosition + depth * perDepth * direction;
    float density = fogDensity(p, fog_top, height_falloff, noise_amount, noise_scale);
    // No medium here, or one that only absorbs: no light or shadow lookup.
    bool scatters = density > 0.0 && any(greaterThan(sigma_s, vec3(0.0)));
    vec3 toSpot;
    vec2 arriving = scatters ? fogLightsArriving(fogLightsAlong(direction, g), p, toSpot) : vec2(0.0);
    vec4 current = vec4(density * arriving, 0.0, density);

    // A history of another grid's sizes (the reader just changed them) is not read.
    bool sameGrid = textureSize(froxel_scattering_history, 0) == froxelAtlasSize(grid);
    if (FROXEL_HISTORY == FROXEL_HISTORY_ON && historyValid == 1 && sameGrid) {
        float centreDepth = froxelBoundaryDepth(float(froxel.z) + 0.5, froxel_slices, froxel_near, max_distance);
        vec4 view = previousViewMatrix * vec4(cameraPosition + centreDepth * perDepth * direction, 1.0);
        vec4 clip = previousProjectionMatrix * view;
        if (clip.w > 0.0) {
            vec2 previousUv = clip.xy / clip.w * 0.5 + 0.5;
            float b = froxelBoundaryCoordinate(-view.z, froxel_slices, froxel_near, max_distance);
            bool inside = all(greaterThanEqual(previousUv, vec2(0.0))) && all(lessThanEqual(previousUv, vec2(1.0)))
                && b <= float(froxel_slices);
            if (inside) {
                vec4 previous = froxelTrilinear(froxel_scattering_history, previousUv, b - 0.5, grid);
                // The further it moved, in froxels, the less history it keeps (FROXEL_HISTORY_MOTION):
                // each reprojection resamples the history trilinearly, and blurs it.
                vec3 moved = vec3((previousUv - uv) * vec2(grid.size.xy), b - 0.5 - float(froxel.z));
                float weight = max(froxel_blend, min(1.0, length(moved) / FROXEL_HISTORY_MOTION));
                current = mix(previous, current, weight);
            }
        }
    }
    fragColor = current;
}
