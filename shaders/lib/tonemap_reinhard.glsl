// Reinhard's simple operator x / (1 + x): maps [0, inf) onto [0, 1).
// Needs: nothing.
// Options: none.
vec3 tonemapReinhard(vec3 x) {
    return x / (1.0 + x);
}
