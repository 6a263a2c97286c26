// Composite pass: the scene colour seen through the fog (dimmed by its transmittance,
// plus the light it scatters in) and the screen-space rays, all linear HDR. `method`
// picks what is added; tone mapping comes later, in the display pass. Full-resolution
// inputs are read texel for texel (a bilinear texture() at the texel centre would blend
// in up to 2e-5 of a neighbour, from float32 rounding of u * width); rays made at a
// lower resolution are upsampled here, which costs no pass of its own.
#include "lib/upsample_rays.glsl"

uniform sampler2D scene;
uniform sampler2D rays;
uniform sampler2D volumetric;
uniform sampler2D depth;
// Options, compiled in (see shaders/README.md): METHOD, RAYS_UPSAMPLE.

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec3 color = texelFetch(scene, texel, 0).rgb;
    if (METHOD != METHOD_SCREEN) {
        vec4 fog = texelFetch(volumetric, texel, 0);
        color = color * fog.a + fog.rgb;
    }
    if (METHOD != METHOD_VOLUMETRIC) {
        color += upsampleRays(rays, depth, textureSize(scene, 0), gl_FragCoord.xy, RAYS_UPSAMPLE == RAYS_UPSAMPLE_DEPTH_AWARE);
    }
    fragColor = vec4(color, 1.0);
}
