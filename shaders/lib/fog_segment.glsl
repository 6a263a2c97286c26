// The part of a ray origin + t direction, t in [0, rayEnd], that lies inside the fog
// layer y <= fogTop (the density is zero above it). Returns (tEnter, tExit); a ray that
// misses the layer gets tEnter >= tExit and needs no march at all.
// Needs: nothing.
// Options: none.
vec2 fogSegment(vec3 origin, vec3 direction, float rayEnd, float fogTop) {
    float above = origin.y - fogTop;  // > 0: the eye is over the layer
    if (abs(direction.y) < 1e-12) {
        // Level ray: wholly inside or wholly outside.
        return above > 0.0 ? vec2(rayEnd, rayEnd) : vec2(0.0, rayEnd);
    }
    float crossing = -above / direction.y;  // where the ray meets y = fogTop
    if (above > 0.0) {
        // From above: inside only after descending through the top.
        return direction.y < 0.0 ? vec2(min(crossing, rayEnd), rayEnd) : vec2(rayEnd, rayEnd);
    }
    // From inside: until it climbs out through the top.
    return vec2(0.0, direction.y > 0.0 ? min(crossing, rayEnd) : rayEnd);
}
