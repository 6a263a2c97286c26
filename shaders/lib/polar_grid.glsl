// The grid of the polar integral (shaders/polar_integral/): rows are angles around the
// light, columns radii, in image heights. Each moment n of the scan has a tile of its
// own, the tiles side by side along x, so that one texture holds them all and a reader
// needs no array of samplers (which GLSL ES 3.00 indexes by constants only).
// Needs: nothing.
// Options: none.
uniform vec2 light_uv;
uniform float aspect;        // image width / height
uniform vec2 radius_grid;    // (where column 0 starts, the columns' width)
uniform vec2 angle_grid;     // (row 0's angle, the rows' spacing), radians
uniform float radius_scale;  // the moments are of (r / radius_scale)^n, at most 1

// The occlusion map's uv at radius r and angle a around the light.
vec2 polarGridUv(float r, float a) {
    return light_uv + vec2(cos(a) / aspect, sin(a)) * r;
}

// (r / radius_scale)^n by multiplication: exact powers of 0 and 1, unlike pow().
float polarGridPower(float r, int n) {
    float x = r / radius_scale;
    float power = 1.0;
    for (int i = 0; i < n; ++i) {
        power *= x;
    }
    return power;
}

// The integral of (r / radius_scale)^n dr from radius_grid.x + column * radius_grid.y
// to r: the weight of moment n over that part of a cell of constant occlusion. Cells and
// the reads inside one use it alike, so the prefix of moment n within a cell is exact
// for such occlusion (a linear blend of the two boundaries' prefixes is not: next to the
// light it is wrong by a factor (cell / r)^n).
float polarGridWeight(float column, float r, int n) {
    float from = radius_grid.x + column * radius_grid.y;
    return radius_scale * (polarGridPower(r, n + 1) - polarGridPower(from, n + 1)) / float(n + 1);
}
