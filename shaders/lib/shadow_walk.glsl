// Where a ray's walk through an orthographic (directional light's) depth shadow map
// begins: the ray's position and depth in the map as affine functions of t, and the part
// of the ray whose projection lies inside the map (outside it the ray is lit: no occluder
// known, as shadow_lookup.glsl has it). shadow_walk_tiles.glsl walks from here.
// Needs: nothing.
// Options: none.

struct ShadowWalk {
    vec2 texel0;  // the ray's position in the map at t = 0, in texels
    vec2 texelRate;  // and its change per unit of t
    float depth0;  // the ray's distance along the light's view axis at t = 0
    float depthRate;
    ivec2 texel;  // the texel the walk is in (a tile's index, in shadow_walk_tiles.glsl)
    ivec2 direction;  // the way it steps in x and y (+1 or -1)
    float t;  // where on the ray the walk is
    float tEnd;  // where it stops
    ivec2 size;
};

// A world point's place in an orthographic map of `mapSize` texels, in texels: where a
// ray from it starts its walk, and the eye's point that the sun's rows start from
// (shadow_rows.glsl).
vec2 shadowMapPoint(vec3 point, mat4 lightView, mat4 lightProjection, ivec2 mapSize) {
    vec2 clip = (lightProjection * (lightView * vec4(point, 1.0))).xy;
    return (clip * 0.5 + 0.5) * vec2(mapSize);
}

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
    vec2 clipRate = (lightProjection * viewRate).xy;
    walk.texel0 = shadowMapPoint(origin, lightView, lightProjection, walk.size);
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
