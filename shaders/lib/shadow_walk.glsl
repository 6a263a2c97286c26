// A walk along a ray's projection through an orthographic (directional light's) depth
// shadow map, texel by texel, that says exactly where on the ray the light is seen: in
// each texel the occluder's depth is one value (nearest texel, as shadow_lookup.glsl
// reads it) and the ray's depth along the light's axis is linear in t, so a texel's part
// of the ray is lit, shadowed, or lit on one side of a single point and shadowed on the
// other. Outside the map the ray is lit (no occluder known), as shadow_lookup.glsl has it.
// The texel indices step by one and every crossing is computed from them afresh, not
// accumulated, so rounding never drifts; a line crosses at most width + height texels, so
// the walk ends within that many calls whatever the ray (the loop bound a caller uses).
// Needs: nothing.
// Options: none.

struct ShadowWalk {
    vec2 texel0;  // the ray's position in the map at t = 0, in texels
    vec2 texelRate;  // and its change per unit of t
    float depth0;  // the ray's distance along the light's view axis at t = 0
    float depthRate;
    ivec2 texel;  // the texel the walk is in
    ivec2 direction;  // the way it steps in x and y (+1 or -1)
    float t;  // where on the ray the walk is
    float tEnd;  // where it stops
    ivec2 size;
};

// The walk over t in [tStart, tEnd] of origin + t direction, clipped to where the ray's
// projection lies inside the map: the returned vec2 is that part ([tEnd, tEnd] if none);
// outside it, the ray is lit.
vec2 shadowWalkBegin(out ShadowWalk walk, sampler2D shadowMap, mat4 lightView, mat4 lightProjection, vec3 origin,
                     vec3 direction, float tStart, float tEnd) {
    walk.size = textureSize(shadowMap, 0);
    walk.t = walk.tEnd = tEnd;  // a walk that never starts, unless the ray meets the map
    walk.texel = ivec2(-1);
    walk.direction = ivec2(1);
    vec2 size = vec2(walk.size);
    // Orthographic: map position and depth are affine in the world point, so in t.
    vec4 view0 = lightView * vec4(origin, 1.0);
    vec4 viewRate = lightView * vec4(direction, 0.0);
    vec2 clip0 = (lightProjection * view0).xy;
    vec2 clipRate = (lightProjection * viewRate).xy;
    walk.texel0 = (clip0 * 0.5 + 0.5) * size;
    walk.texelRate = clipRate * 0.5 * size;
    walk.depth0 = -view0.z;
    walk.depthRate = -viewRate.z;
    // The slab 0 <= texel < size in each axis.
    float enter = tStart, leave = tEnd;
    for (int axis = 0; axis < 2; ++axis) {
        float at = walk.texel0[axis], rate = walk.texelRate[axis];
        if (abs(rate) < 1e-20) {
            if (at < 0.0 || at >= size[axis]) {
                return vec2(tEnd, tEnd);
            }
        } else {
            float a = (0.0 - at) / rate, b = (size[axis] - at) / rate;
            enter = max(enter, min(a, b));
            leave = min(leave, max(a, b));
        }
    }
    if (enter >= leave) {
        return vec2(tEnd, tEnd);
    }
    walk.t = enter;
    walk.tEnd = leave;
    walk.direction = ivec2(walk.texelRate.x >= 0.0 ? 1 : -1, walk.texelRate.y >= 0.0 ? 1 : -1);
    // The texel where the walk starts: at the middle of its first stretch inside the map,
    // or at a corner of the map where rounding left it a hair outside.
    vec2 first = walk.texel0 + walk.texelRate * mix(enter, leave, 1e-6);
    walk.texel = clamp(ivec2(floor(first)), ivec2(0), walk.size - 1);
    return vec2(enter, leave);
}

// One texel of the walk: its part of the ray, [t, tNext], lit where litFirst says up to
// tSplit and where litSecond says after it (tSplit = tNext when the texel does not split
// it). False when the walk has passed its end.
bool shadowWalkNext(inout ShadowWalk walk, sampler2D shadowMap, float bias, out float tStart, out float tSplit,
                    out float tNext, out bool litFirst, out bool litSecond) {
    if (walk.t >= walk.tEnd || any(lessThan(walk.texel, ivec2(0))) || any(greaterThanEqual(walk.texel, walk.size))) {
        return false;
    }
    // Where the ray leaves this texel across x and across y.
    vec2 boundary = vec2(walk.texel + max(walk.direction, ivec2(0)));
    vec2 leaveAt = vec2(1e30);
    for (int axis = 0; axis < 2; ++axis) {
        if (abs(walk.texelRate[axis]) >= 1e-20) {
            leaveAt[axis] = (boundary[axis] - walk.texel0[axis]) / walk.texelRate[axis];
        }
    }
    tStart = walk.t;
    tNext = clamp(min(leaveAt.x, leaveAt.y), walk.t, walk.tEnd);
    float occluder = texelFetch(shadowMap, walk.texel, 0).r;
    if (occluder <= 0.0) {
        litFirst = litSecond = true;  // nothing in this texel casts a shadow
        tSplit = tNext;
    } else {
        // Lit where the ray is no further from the light than the occluder (plus bias).
        float limit = occluder + bias;
        litFirst = walk.depth0 + walk.depthRate * tStart <= limit;
        litSecond = walk.depth0 + walk.depthRate * tNext <= limit;
        tSplit = litFirst == litSecond ? tNext
            : clamp((limit - walk.depth0) / walk.depthRate, tStart, tNext);
    }
    if (leaveAt.x <= leaveAt.y) {
        walk.texel.x += walk.direction.x;
    } else {
        walk.texel.y += walk.direction.y;
    }
    walk.t = tNext;
    return true;
}
