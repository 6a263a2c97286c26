// The froxel grid: the camera's view frustum cut into width x height columns (evenly in
// screen uv) and `slices` slices of view depth. Slice 0 runs from the eye to `near`; the
// others are spaced exponentially from near to far, each (far / near)^(1 / (slices - 1))
// times deeper than the one before, so that a froxel grows in depth as it grows across.
// A slice boundary b in [0, slices] has the view depth froxelBoundaryDepth(b); the
// mapping is continuous (linear inside slice 0) and froxelBoundaryCoordinate inverts it.
// Both runtimes store the grid as a 2D atlas (WebGL2 has no compute shaders, and moderngl
// cannot draw into one layer of a 3D texture): slice k is the tile at column k % tiles,
// row k / tiles (rows counted from the bottom, as GL counts texels), tiles the smallest
// integer whose square holds every slice.
// Needs: nothing.
// Options: none.

// A grid's sizes (columns across, columns up, slices) and its atlas's tiles per side,
// worked out once per shader invocation.
struct FroxelGrid {
    ivec3 size;
    int tiles;
};

// The tiles: ceil(sqrt(slices)), exact in float32: sqrt is within a few ulps of its
// value, and a slice count that is not a square has a root at least 1 / (2 sqrt(n))
// from the next integer (1/32 for 256 slices), so subtracting 1e-4 first never crosses
// one. (py_reference/froxel_grid.py: isqrt.)
FroxelGrid froxelGrid(int width, int height, int slices) {
    return FroxelGrid(ivec3(width, height, slices), int(ceil(sqrt(float(slices)) - 1e-4)));
}

// The froxel (column x, column y, slice) an atlas texel holds; slice >= slices for the
// spare tiles of a grid whose slice count is not a square. The tile index is taken in
// float (floor of a quotient that lies at least 1/1024 from any integer, far beyond its
// rounding): CPU rasterisers have no vector integer division and ran these per lane.
ivec3 froxelOfTexel(ivec2 texel, FroxelGrid grid) {
    ivec2 tile = ivec2(floor((vec2(texel) + 0.5) / vec2(grid.size.xy)));
    return ivec3(texel - tile * grid.size.xy, tile.y * grid.tiles + tile.x);
}

// The atlas's size in texels (py_reference/froxel_grid.py: atlas_size).
ivec2 froxelAtlasSize(FroxelGrid grid) {
    return ivec2(grid.tiles, (grid.size.z + grid.tiles - 1) / grid.tiles) * grid.size.xy;
}

ivec2 froxelTexel(ivec2 column, int slice, FroxelGrid grid) {
    int row = int(floor((float(slice) + 0.5) / float(grid.tiles)));
    return ivec2(slice - row * grid.tiles, row) * grid.size.xy + column;
}

float froxelBoundaryDepth(float b, int slices, float near, float far) {
    if (b <= 1.0) {
        return b * near;
    }
    return near * pow(far / near, (b - 1.0) / float(slices - 1));
}

float froxelBoundaryCoordinate(float depth, int slices, float near, float far) {
    if (depth <= near) {
        return depth / near;
    }
    return 1.0 + float(slices - 1) * log(depth / near) / log(far / near);
}

// World direction the camera looks along (its -z axis): view depth = distance x the
// cosine between a ray and it.
vec3 cameraForward(mat4 cameraToWorld) {
    return -normalize(cameraToWorld[2].xyz);
}
