// The radial blur loop of GPU Gems 3, ch. 13: walk from uv toward lightUv in `samples`
// equal steps covering `density` of the way, and add each tap, weighted and decayed.
// Step first, then tap: the pixel's own texel is not part of the sum (the composite adds
// the scene itself).
// `taps` <= samples is how many to take: the walk's step is still 1/samples of the way.
// `first` is where the first tap lies, in steps: 1 (GPU Gems: each tap at the end of its
// 1/samples of the ray, weighted as if at its start) or 0.5 (the midpoint rule: each tap
// in the middle of its part, weighted for where it is, tapDecay^(k - 1/2) for tap k).
vec3 radialBlurSum(sampler2D image, vec2 uv, vec2 lightUv, float density, int samples, int taps,
                   float tapWeight, float tapDecay, float first) {
    vec2 delta = (uv - lightUv) * density / float(samples);
    float illumination = first == 1.0 ? 1.0 : pow(tapDecay, 1.0 - first);
    uv -= delta * (first - 1.0);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        uv -= delta;
        sum += texture(image, uv).rgb * illumination * tapWeight;
        illumination *= tapDecay;
    }
    return sum;
}
