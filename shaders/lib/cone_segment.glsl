// The part of a ray origin + t direction (direction unit), t in range, that lies inside a
// light's cone: the points p with dot(p - apex, axis) >= cosCone |p - apex| (the spot's
// own test in fog_lights.glsl), for a cone narrower than a half-space (cosCone > 0;
// otherwise the whole range is returned, which is never too little). Outside the cone a
// spot sends no light, so a march of its light needs only this part. Returns (t0, t1);
// t0 >= t1 when the ray misses the cone.
// With v = origin - apex, the cone's double nappe is q(t) = (v.a + t d.a)^2 - c^2 |v + t d|^2
// >= 0, a quadratic A t^2 + 2 B t + C; the light's nappe is where h(t) = v.a + t d.a >= 0.
// Needs: nothing.
// Options: none.
vec2 coneSegment(vec3 origin, vec3 direction, vec3 apex, vec3 axis, float cosCone, vec2 range) {
    if (cosCone <= 0.0) {
        return range;
    }
    vec3 v = origin - apex;
    float dA = dot(direction, axis), vA = dot(v, axis);
    float c2 = cosCone * cosCone;
    float A = dA * dA - c2;
    float B = vA * dA - c2 * dot(v, direction);
    float C = vA * vA - c2 * dot(v, v);
    // The light's facing-space h(t) >= 0, as an interval of t.
    vec2 facing = vec2(-1e30, 1e30);
    if (abs(dA) > 1e-12) {
        float t = -vA / dA;
        facing = dA > 0.0 ? vec2(t, 1e30) : vec2(-1e30, t);
    } else if (vA < 0.0) {
        return vec2(range.y, range.y);  // parallel to the cone's base plane, behind the apex
    }
    // Where q >= 0, as the one interval of it in the light's facing-space.
    vec2 inside;
    float disc = B * B - A * C;
    if (abs(A) < 1e-9) {
        // Parallel to the cone's surface: q is linear, 2 B t + C.
        inside = abs(B) < 1e-20 ? (C >= 0.0 ? facing : vec2(1e30, -1e30))
            : (B > 0.0 ? vec2(-C / (2.0 * B), 1e30) : vec2(-1e30, -C / (2.0 * B)));
    } else if (disc < 0.0) {
        // A < 0: never inside. A > 0: q > 0 throughout, which only rounding allows (the
        // nappes meet at the apex alone): the facing-space.
        inside = A < 0.0 ? vec2(1e30, -1e30) : facing;
    } else {
        float root = sqrt(disc);
        // The two roots without cancellation (one from the quadratic formula, one from
        // their product C / A).
        float q = -(B + (B >= 0.0 ? root : -root));
        float r0 = q / A, r1 = q != 0.0 ? C / q : r0;
        vec2 roots = vec2(min(r0, r1), max(r0, r1));
        if (A < 0.0) {
            inside = roots;  // between the roots: one nappe
        } else {
            // Outside the roots: one ray in each nappe; the light's is the one the ray
            // goes on into (d.a > 0) or comes from (d.a < 0).
            inside = dA > 0.0 ? vec2(roots.y, 1e30) : vec2(-1e30, roots.x);
        }
    }
    vec2 segment = vec2(max(max(inside.x, facing.x), range.x), min(min(inside.y, facing.y), range.y));
    return segment.x < segment.y ? segment : vec2(range.y, range.y);
}
