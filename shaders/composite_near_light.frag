// The composite around the light: what composite.frag writes, with the rays made again
// here at full resolution from the occlusion map instead of upsampled. Drawn after it,
// over the box near_light.vert puts around the light, when the rays were made at half or
// quarter resolution: nearly all of the upsample's error lies there, on the sun's disc
// and what crosses it (py_reference/bench/upsample_floor.py measures it), while the box
// is a small part of the image. The values are the radial blur's (reads_params_of).
#include "lib/scene_through_fog.glsl"
#include "lib/radial_blur_rays.glsl"
#include "lib/accumulate.glsl"

uniform sampler2D scene;
uniform sampler2D volumetric;
uniform sampler2D occlusion;
uniform sampler2D composite_history;
uniform int accumulate_frames;
uniform vec3 sigma_s;  // the fog's (reads_params_of): what lies behind it, dimmed per channel
uniform vec3 sigma_a;
// Options, compiled in (see shaders/README.md): METHOD, MODE, TAP_PLACEMENT, TAP_SPACING,
// ACCUMULATE.

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 color = sceneThroughFog(scene, volumetric, ivec2(gl_FragCoord.xy), sigma_s + sigma_a);
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(occlusion, 0));  // radial_blur.frag at full resolution
    color += radialBlurRays(occlusion, uv, gl_FragCoord.xy);
    fragColor = ACCUMULATE == ACCUMULATE_ON ? accumulate(color, composite_history, ivec2(gl_FragCoord.xy), accumulate_frames)
                                             : vec4(color, 1.0);
}
