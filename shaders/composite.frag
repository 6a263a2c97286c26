// Composite pass: the scene colour seen through the fog (dimmed by its transmittance,
// plus the light it scatters in) and the screen-space rays, all linear HDR. METHOD
// picks what is added; tone mapping comes later, in the display pass. Full-resolution
// inputs are read texel for texel (a bilinear texture() at the texel centre would blend
// in up to 2e-5 of a neighbour, from float32 rounding of u * width); rays made at a
// lower resolution are upsampled here, which costs no pass of its own; around the light
// the near-light program (composite_near_light.frag) then writes over them. With
// ACCUMULATE on, the frame joins the mean of a held view's earlier frames (accumulate.glsl).
#include "lib/scene_through_fog.glsl"
#include "lib/upsample_rays.glsl"
#include "lib/radial_denoise_rays.glsl"
#include "lib/accumulate.glsl"

uniform sampler2D scene;
uniform sampler2D rays;
uniform sampler2D volumetric;
uniform sampler2D depth;
uniform sampler2D composite_history;
uniform int accumulate_frames;
uniform int denoise_taps;
uniform vec2 light_uv;  // the blur's (reads_params_of), for the radial upsample
uniform vec3 sigma_s;  // the fog's (reads_params_of): what lies behind it, dimmed per channel
uniform vec3 sigma_a;
// Options, compiled in (see shaders/README.md): METHOD, RAYS_UPSAMPLE, ACCUMULATE, and
// RAYS_DIVISOR, the divisor of the rays (the manifest's for the blur's rays_resolution).

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 color = sceneThroughFog(scene, volumetric, ivec2(gl_FragCoord.xy), sigma_s + sigma_a);
    if (METHOD != METHOD_VOLUMETRIC) {
        if (RAYS_UPSAMPLE == RAYS_UPSAMPLE_RADIAL && RAYS_DIVISOR > 1) {
            color += radialDenoiseRays(rays, gl_FragCoord.xy, vec2(textureSize(scene, 0)), light_uv, RAYS_DIVISOR, denoise_taps);
        } else {
            color += upsampleRays(rays, depth, textureSize(scene, 0), gl_FragCoord.xy,
                                  RAYS_UPSAMPLE == RAYS_UPSAMPLE_DEPTH_AWARE, RAYS_DIVISOR);
        }
    }
    fragColor = ACCUMULATE == ACCUMULATE_ON ? accumulate(color, composite_history, ivec2(gl_FragCoord.xy), accumulate_frames)
                                             : vec4(color, 1.0);
}
