// The last draw of the froxel grid's slice sweep (froxel_integrate.frag): the even rows
// of tiles are in one of the two atlases that took turns, the odd ones in the other;
// each texel of the output takes its row's from the right one. Spare tiles stay empty.
#include "lib/froxel_grid.glsl"

uniform sampler2D froxel_carry_even;
uniform sampler2D froxel_carry_odd;
uniform int froxel_width;
uniform int froxel_height;
uniform int froxel_slices;

layout(location = 0) out vec4 fragColor;

void main() {
    FroxelGrid grid = froxelGrid(froxel_width, froxel_height, froxel_slices);
    ivec2 texel = ivec2(gl_FragCoord.xy);
    int slice = froxelOfTexel(texel, grid).z;
    int row = texel.y / grid.size.y;
    if (slice >= grid.size.z) {
        fragColor = vec4(0.0);
    } else if (row % 2 == 0) {
        fragColor = texelFetch(froxel_carry_even, texel, 0);
    } else {
        fragColor = texelFetch(froxel_carry_odd, texel, 0);
    }
}
