// A froxel atlas (lib/froxel_grid.glsl) read between its froxels: bilinear across the
// columns of one slice at screen uv, and linear between two slices. Texels are fetched,
// not filtered: a filtered read would take a share of the neighbouring tile at a tile's
// edge and round its weights to the filtering hardware's 8 bits, while the NumPy
// reference of every pass that reads the grid weighs the same four texels exactly.
#include "froxel_grid.glsl"

vec4 froxelBilinear(sampler2D atlas, vec2 uv, int slice, FroxelGrid grid) {
    vec2 position = clamp(uv * vec2(grid.size.xy) - 0.5, vec2(0.0), vec2(grid.size.xy - 1));
    ivec2 low = ivec2(floor(position));
    ivec2 high = min(low + 1, grid.size.xy - 1);
    vec2 f = position - vec2(low);
    vec4 bottom = mix(texelFetch(atlas, froxelTexel(low, slice, grid), 0),
                      texelFetch(atlas, froxelTexel(ivec2(high.x, low.y), slice, grid), 0), f.x);
    vec4 top = mix(texelFetch(atlas, froxelTexel(ivec2(low.x, high.y), slice, grid), 0),
                   texelFetch(atlas, froxelTexel(high, slice, grid), 0), f.x);
    return mix(bottom, top, f.y);
}

// At a continuous slice position s (slice k's texels at s = k), clamped to the grid.
vec4 froxelTrilinear(sampler2D atlas, vec2 uv, float s, FroxelGrid grid) {
    float position = clamp(s, 0.0, float(grid.size.z - 1));
    int low = int(floor(position));
    int high = min(low + 1, grid.size.z - 1);
    return mix(froxelBilinear(atlas, uv, low, grid), froxelBilinear(atlas, uv, high, grid), position - float(low));
}
