// Froxel pass 1 of 2: the medium of every froxel of the grid (lib/froxel_grid.glsl), one
// atlas texel each. A froxel is sampled once, on its column's centre ray at a depth
// inside its slice (the middle, or a blue-noise offset that moves on by the golden ratio
// each frame): the density there (rgb: what sigma_s scatters of the sun's and the spot's
// light toward the eye, per metre; a: the relative density, from which
// froxel_integrate.frag takes the extinction). With froxel_history on, the froxel's
// history is read where its centre fell in the previous frame's grid and blended in,
// so that the jittered samples of many frames average within the froxel while the
// camera moves; a centre that was outside that grid starts again.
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
    vec3 light = scatters ? fogLightAt(fogLightsAlong(direction, g), p) : vec3(0.0);
    vec4 current = vec4(sigma_s * density * light, density);

    bool sameGrid = textureSize(froxel_scattering_history, 0) == ivec2(grid.tiles, (grid.size.z + grid.tiles - 1) / grid.tiles) * grid.size.xy;  // not a grid of other sizes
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
                current = mix(previous, current, froxel_blend);
            }
        }
    }
    fragColor = current;
}
