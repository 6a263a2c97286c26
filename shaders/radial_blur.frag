// Radial blur pass: light shafts from the occlusion map, at full, half or quarter
// resolution; the modes and tap placements are explained in lib/radial_blur_rays.glsl.
#include "lib/radial_blur_rays.glsl"

uniform sampler2D occlusion;
uniform int samples;
uniform float density;
uniform float weight;
uniform float decay;
uniform float exposure;
uniform float tap_cutoff;
uniform vec2 light_uv;
// Options, compiled in (see shaders/README.md): MODE, TAP_PLACEMENT, RAYS_RESOLUTION,
// and OUTPUT_DIVISOR, the manifest's divisor for RAYS_RESOLUTION.

layout(location = 0) out vec4 fragColor;

void main() {
    // The pixel centre from the fragment position rather than an interpolated varying:
    // exact, and the same whichever way a runtime splits its full-screen quad into
    // triangles. At a reduced resolution this pixel covers divisor^2 of the occlusion
    // map's texels and its ray starts at the centre of that block.
    int divisor = OUTPUT_DIVISOR;
    vec2 uv = gl_FragCoord.xy * float(divisor) / vec2(textureSize(occlusion, 0));
    vec3 rays = radialBlurRays(occlusion, uv, light_uv, density, samples, weight, decay, exposure, tap_cutoff);
    fragColor = vec4(rays, 1.0);
}
