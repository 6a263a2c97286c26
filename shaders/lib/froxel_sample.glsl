// A froxel atlas (lib/froxel_grid.glsl) read between its froxels: bilinear across the
// columns of one slice at screen uv (the texture unit's filter, its coordinates clamped
// half a texel inside the slice's tile so that no neighbouring tile takes a share), and
// linear between two slices. The atlas must be sampled with LINEAR filtering.
// Needs: froxel_grid.glsl.
// Options: none.
#include "froxel_grid.glsl"

vec4 froxelBilinear(sampler2D atlas, vec2 uv, int slice, FroxelGrid grid) {
    vec2 inTile = clamp(uv * vec2(grid.size.xy), vec2(0.5), vec2(grid.size.xy) - 0.5);
    vec2 origin = vec2(froxelTexel(ivec2(0), slice, grid));
    return texture(atlas, (origin + inTile) / vec2(textureSize(atlas, 0)));
}

// At a continuous slice position s (slice k's texels at s = k), clamped to the grid.
vec4 froxelTrilinear(sampler2D atlas, vec2 uv, float s, FroxelGrid grid) {
    float position = clamp(s, 0.0, float(grid.size.z - 1));
    int low = int(floor(position));
    int high = min(low + 1, grid.size.z - 1);
    return mix(froxelBilinear(atlas, uv, low, grid), froxelBilinear(atlas, uv, high, grid), position - float(low));
}
