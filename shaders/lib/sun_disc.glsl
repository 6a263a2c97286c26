// 1 inside the sun's disc, 0 outside; both directions unit length.
// Compares squared chord lengths, not cosines: at a small disc's edge cos(angle) lies a
// few float32 ulps below 1 and the test would flip pixels at random, while
// |a - b|^2 = 4 sin^2(angle / 2) keeps its full relative precision.
// Needs: nothing.
// Options: none.
float sunDisc(vec3 rayDirection, vec3 sunDirection, float angularDiameterDegrees) {
    float chord = 2.0 * sin(radians(0.25 * angularDiameterDegrees));
    vec3 d = rayDirection - sunDirection;
    return dot(d, d) <= chord * chord ? 1.0 : 0.0;
}
