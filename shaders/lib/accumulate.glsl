// Progressive accumulation of a held view (the composite's option ACCUMULATE): this
// frame's colour blended into the mean of the frames before it, whose count the history
// carries in its alpha (0: no history, the first frame of a held view). Each frame draws
// its jittered taps anew, so the mean converges to the integral the taps estimate. Past
// maxFrames frames the mean becomes a moving average of that many.
// Needs: nothing.
// Options: none.
vec4 accumulate(vec3 color, sampler2D history, ivec2 texel, int maxFrames) {
    vec4 previous = texelFetch(history, texel, 0);
    float n = min(previous.a, float(maxFrames) - 1.0);
    return vec4(mix(previous.rgb, color, 1.0 / (n + 1.0)), n + 1.0);
}
