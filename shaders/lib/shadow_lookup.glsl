// 1 where a world point is lit by a light with a depth shadow map, 0 in its shadow.
// The map stores each texel's nearest occluder as a distance along the light's view
// axis (0: nothing there). Nearest texel, so the reference can read the same one.
// Needs: nothing.
// Options: none.
float shadowVisibility(sampler2D shadowMap, mat4 lightView, mat4 lightProjection, vec3 p, float bias) {
    vec4 view = lightView * vec4(p, 1.0);
    vec4 clip = lightProjection * view;
    if (clip.w <= 0.0) {
        return 1.0;
    }
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) {
        return 1.0;  // outside the map: no occluder known
    }
    ivec2 size = textureSize(shadowMap, 0);
    float occluder = texelFetch(shadowMap, ivec2(uv * vec2(size)), 0).r;
    return (occluder <= 0.0 || -view.z <= occluder + bias) ? 1.0 : 0.0;
}
