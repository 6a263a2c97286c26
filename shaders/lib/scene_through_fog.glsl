// The composite's first part at one texel: the scene colour, seen through the fog
// (dimmed by its transmittance, plus the light it scatters in) unless METHOD is screen
// space alone. The fog's alpha is the density integrated along the ray, D: each channel
// is dimmed by exp(-extinction D), the caller passing the fog's sigma_s + sigma_a, so
// coloured fog tints what lies behind it. Shared by composite.frag and
// composite_near_light.frag.
// Needs: nothing.
// Options: METHOD (composite's method).

// Without a pass's #defines (compiled by itself), the manifest's defaults.
#ifndef METHOD
#define METHOD METHOD_DEFAULT
#endif

// What each channel keeps behind the fog: fog.a is the density integrated along the ray.
vec3 fogTransmittance(vec4 fog, vec3 extinction) {
    return exp(-extinction * fog.a);
}

vec3 sceneThroughFog(sampler2D scene, sampler2D volumetric, ivec2 texel, vec3 extinction) {
    vec3 color = texelFetch(scene, texel, 0).rgb;
    if (METHOD != METHOD_SCREEN) {
        vec4 fog = texelFetch(volumetric, texel, 0);
        color = color * fogTransmittance(fog, extinction) + fog.rgb;
    }
    return color;
}
