// The radial blur loop of GPU Gems 3, ch. 13: walk from uv toward lightUv in `samples`
// equal steps covering `density` of the way, and add each tap, weighted and decayed.
// Step first, then tap: the pixel's own texel is not part of the sum (the composite adds
// the scene itself).
// `taps` <= samples is how many to take: the walk's step is still 1/samples of the way.
// `first` is where the first tap lies, in steps: 1 (GPU Gems: each tap at the end of its
// 1/samples of the ray), 0.5 (the midpoint rule: each tap in the middle of its part) or a
// per-pixel offset in (0, 1) (jittered). `firstDecay` is how many steps of decay the
// first tap gets: 0 for GPU Gems, which weighs each tap as if at the start of its part,
// otherwise `first` itself, the weight where the tap is.
// Tap i lies at uv - (i + first) delta, computed from i rather than by stepping: GPU
// Gems's `uv -= delta` drifts in float32 by about i ulps, which at 4096 taps moved the
// rays by 0.25 % of their peak next to the sun's edge.
// Needs: nothing.
// Options: none.
vec3 radialBlurSum(sampler2D image, vec2 uv, vec2 lightUv, float density, int samples, int taps,
                   float tapWeight, float tapDecay, float first, float firstDecay) {
    vec2 delta = (uv - lightUv) * density / float(samples);
    float illumination = firstDecay == 0.0 ? 1.0 : pow(tapDecay, firstDecay);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        sum += texture(image, uv - (float(i) + first) * delta).rgb * illumination * tapWeight;
        illumination *= tapDecay;
    }
    return sum;
}
