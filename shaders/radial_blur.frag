// Radial blur pass: light shafts from the occlusion map.
// classic:   decay and weight apply per tap, so changing `samples` changes the look.
// invariant: they are defined per 1/REFERENCE_SAMPLES of the ray, so `samples` taps use
//            decay^(R/samples) and weight * R/samples. As samples grows it converges to
//            the continuous ray integral; with tap_placement `end` and samples == R it is
//            classic exactly, with `middle` (the default) it gets there with fewer taps.
#include "lib/radial_blur_sum.glsl"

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
    float tapWeight = weight;
    float tapDecay = decay;
    if (MODE == MODE_INVARIANT) {
        float referenceTapsPerTap = float(REFERENCE_SAMPLES) / float(samples);
        tapWeight = weight * referenceTapsPerTap;
        tapDecay = pow(decay, referenceTapsPerTap);
    }
    // After k taps the weight still to come is tapDecay^k of the whole (a geometric
    // tail), so once that is below tap_cutoff the remaining taps cannot show.
    int taps = samples;
    if (tap_cutoff > 0.0 && tapDecay < 1.0) {
        float needed = tapDecay > 0.0 ? ceil(log(tap_cutoff) / log(tapDecay)) : 1.0;
        taps = clamp(int(needed), 1, samples);
    }
    // Classic is GPU Gems' own estimator; invariant estimates the ray integral, and the
    // midpoint rule does so with an error that falls as 1/samples^2 where the occlusion
    // is smooth, against 1/samples for taps at the ends.
    float first = MODE == MODE_INVARIANT && TAP_PLACEMENT == TAP_PLACEMENT_MIDDLE ? 0.5 : 1.0;
    vec3 rays = radialBlurSum(occlusion, uv, light_uv, density, samples, taps, tapWeight, tapDecay, first);
    fragColor = vec4(rays * exposure, 1.0);
}
