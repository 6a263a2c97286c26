// The depth each ray of a reduced-resolution march stops at (lib/march_depth.glsl: the
// nearest surface in its block of the depth map, 0 where the block is all sky), drawn
// once per low-resolution pixel for the march and the upsample to read. The upsample
// needs it at the four low-resolution pixels around every full-resolution one, and
// recomputing it there cost 4 x divisor^2 fetches per pixel: at quarter resolution the
// upsample took longer than the march it upsampled (272 against 239 ms at 1280x720 on
// llvmpipe).
#include "lib/march_depth.glsl"

uniform sampler2D depth;

layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(marchDepth(depth, ivec2(gl_FragCoord.xy), OUTPUT_DIVISOR), 0.0, 0.0, 1.0);
}
