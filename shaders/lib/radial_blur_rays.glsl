// The rays of one pixel at uv: the radial blur's values turned into per-tap weight and
// decay, the tap cutoff and the first tap's place, then the sum (radial_blur_sum.glsl).
// Shared by radial_blur.frag and the composite's near-light program, which makes the
// same rays at full resolution around the light. Reads the options MODE and
// TAP_PLACEMENT (compiled in, see shaders/README.md).
// classic:   decay and weight apply per tap, so changing `samples` changes the look.
// invariant: they are defined per 1/REFERENCE_SAMPLES of the ray, so `samples` taps use
//            decay^(R/samples) and weight * R/samples. As samples grows it converges to
//            the continuous ray integral; with tap_placement `end` and samples == R it is
//            classic exactly, with `middle` (the default) it gets there with fewer taps.
#include "radial_blur_sum.glsl"

vec3 radialBlurRays(sampler2D occlusion, vec2 uv, vec2 lightUv, float density, int samples, float weight,
                    float decay, float exposure, float tapCutoff) {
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
    if (tapCutoff > 0.0 && tapDecay < 1.0) {
        float needed = tapDecay > 0.0 ? ceil(log(tapCutoff) / log(tapDecay)) : 1.0;
        taps = clamp(int(needed), 1, samples);
    }
    // Classic is GPU Gems' own estimator; invariant estimates the ray integral, and the
    // midpoint rule does so with an error that falls as 1/samples^2 where the occlusion
    // is smooth, against 1/samples for taps at the ends.
    float first = MODE == MODE_INVARIANT && TAP_PLACEMENT == TAP_PLACEMENT_MIDDLE ? 0.5 : 1.0;
    return radialBlurSum(occlusion, uv, lightUv, density, samples, taps, tapWeight, tapDecay, first) * exposure;
}
