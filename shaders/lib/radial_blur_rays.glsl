// The rays of one pixel at uv: the radial blur's values (radial_blur_values.glsl) turned
// into tap weights, the tap cutoff and where the taps lie, then the sum. Shared by
// radial_blur.frag and the composite's near-light program, which makes the same rays at
// full resolution around the light. Reads the options MODE, TAP_PLACEMENT and
// TAP_SPACING (compiled in, see shaders/README.md).
// classic:   decay and weight apply per tap, so changing `samples` changes the look.
// invariant: they are defined per 1/REFERENCE_SAMPLES of the ray, so `samples` taps use
//            decay^(R/samples) and weight * R/samples. As samples grows it converges to
//            the continuous ray integral; with tap_placement `end`, even spacing and
//            samples == R it is classic exactly. Midpoint taps get there with fewer taps,
//            graded spacing (radial_blur_graded_sum.glsl) with fewer still, and jittered
//            taps trade the rings that remain for noise that frames average away.
// Needs: radial_blur_values.glsl, radial_blur_sum.glsl, radial_blur_graded_sum.glsl,
//   interleaved_gradient_noise.glsl, constant GOLDEN_RATIO_FRACTION, constant
//   REFERENCE_SAMPLES.
// Options: MODE (radial_blur's mode), TAP_PLACEMENT (radial_blur's tap_placement),
//   TAP_SPACING (radial_blur's tap_spacing).

// Without a pass's #defines (compiled by itself), the manifest's defaults.
#ifndef MODE
#define MODE MODE_DEFAULT
#endif
#ifndef TAP_PLACEMENT
#define TAP_PLACEMENT TAP_PLACEMENT_DEFAULT
#endif
#ifndef TAP_SPACING
#define TAP_SPACING TAP_SPACING_DEFAULT
#endif

#include "radial_blur_values.glsl"
#include "radial_blur_sum.glsl"
#include "radial_blur_graded_sum.glsl"
#include "interleaved_gradient_noise.glsl"

// Where in its part of the ray the first tap lies (0.5 the middle, 1 the end): for
// jittered taps a per-pixel offset that moves on by the golden ratio each frame, so that
// a held view's frames cover every offset evenly. `pixel` is the output pixel's centre.
float radialBlurOffset(vec2 pixel) {
    if (MODE == MODE_CLASSIC || TAP_PLACEMENT == TAP_PLACEMENT_END) {
        return 1.0;
    }
    if (TAP_PLACEMENT == TAP_PLACEMENT_JITTERED) {
        // In (0, 1]: never 0, which would tap the pixel itself.
        return 1.0 - fract(interleavedGradientNoise(pixel) + float(frame) * GOLDEN_RATIO_FRACTION);
    }
    return 0.5;
}

// How far along the invariant ray (its fraction s) the tap cutoff stops: the decayed
// weight beyond s, decay^(R s) of the whole as for an endless ray, falls below
// tap_cutoff there. 1 or more: no cut.
float radialBlurCutoffS() {
    if (tap_cutoff <= 0.0 || decay >= 1.0) {
        return 1.0;
    }
    return decay > 0.0 ? log2(tap_cutoff) / (float(REFERENCE_SAMPLES) * log2(decay)) : 0.0;
}

vec3 radialBlurRays(sampler2D occlusion, vec2 uv, vec2 pixel) {
    float offset = radialBlurOffset(pixel);
    if (MODE == MODE_INVARIANT && TAP_SPACING == TAP_SPACING_GRADED) {
        // Taps gain nothing near a light outside the image (they read its clamped edge):
        // the grading widens by how far outside it lies.
        vec2 outside = max(max(-light_uv, light_uv - 1.0), 0.0);
        vec2 size = vec2(textureSize(occlusion, 0));
        float c = grading_radius + length(outside * vec2(size.x / size.y, 1.0));
        // The disc's zone reaches one texel past light_radius: bilinear taps see its edge
        // that much further out.
        float zone = light_radius > 0.0 ? light_radius + 1.0 / size.y : 0.0;
        float log2Decay = decay > 0.0 ? log2(decay) : -1e30;
        float R = float(REFERENCE_SAMPLES);
        return radialBlurGradedSum(occlusion, uv, light_uv, density, samples, radialBlurCutoffS(), weight * R,
                                   R * log2Decay, offset, c, zone, disc_tap_density) * exposure;
    }
    float tapWeight = weight;
    float tapDecay = decay;
    if (MODE == MODE_INVARIANT) {
        float referenceTapsPerTap = float(REFERENCE_SAMPLES) / float(samples);
        tapWeight = weight * referenceTapsPerTap;
        tapDecay = pow(decay, referenceTapsPerTap);
    }
    // After k taps the weight still to come is tapDecay^k of the whole (a geometric
    // tail), so once that is below tap_cutoff the remaining taps cannot show. In classic
    // mode the tail is per tap; in invariant mode it is radialBlurCutoffS of the ray.
    int taps = samples;
    if (tap_cutoff > 0.0 && tapDecay < 1.0) {
        float needed = tapDecay > 0.0 ? ceil(log(tap_cutoff) / log(tapDecay)) : 1.0;
        taps = clamp(int(needed), 1, samples);
    }
    float firstDecay = offset == 1.0 ? 0.0 : offset;  // GPU Gems weighs an end tap as at its part's start
    return radialBlurSum(occlusion, uv, light_uv, density, samples, taps, tapWeight, tapDecay, offset, firstDecay) *
           exposure;
}
