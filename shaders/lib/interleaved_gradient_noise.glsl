// Interleaved gradient noise (Jimenez, "Next Generation Post Processing in Call of Duty:
// Advanced Warfare", SIGGRAPH 2014): a value in [0, 1) per pixel whose neighbours differ
// by well spread amounts, so that a 3x3 neighbourhood holds nearly every offset. `pixel`
// is a pixel centre (gl_FragCoord.xy). The constants keep their float32 product exact
// enough up to 8192 pixels.
// Needs: nothing.
// Options: none.
float interleavedGradientNoise(vec2 pixel) {
    return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}
