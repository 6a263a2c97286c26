// Narkowicz's 2015 rational fit of the ACES filmic curve, clamped to [0, 1].
// Needs: nothing.
// Options: none.
vec3 tonemapAces(vec3 x) {
    vec3 curve = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    return clamp(curve, 0.0, 1.0);
}
