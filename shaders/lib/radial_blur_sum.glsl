// The radial blur loop of GPU Gems 3, ch. 13: walk from uv toward lightUv in `samples`
// equal steps covering `density` of the way, and add each tap, weighted and decayed.
// Step first, then tap: the pixel's own texel is not part of the sum (the composite adds
// the scene itself).
// `taps` <= samples is how many to take: the walk's step is still 1/samples of the way.
vec3 radialBlurSum(sampler2D image, vec2 uv, vec2 lightUv, float density, int samples, int taps,
                   float tapWeight, float tapDecay) {
    vec2 delta = (uv - lightUv) * density / float(samples);
    float illumination = 1.0;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        uv -= delta;
        sum += texture(image, uv).rgb * illumination * tapWeight;
        illumination *= tapDecay;
    }
    return sum;
}
