// The composite's first part at one texel: the scene colour, seen through the fog
// (dimmed by its transmittance, plus the light it scatters in) unless METHOD is screen
// space alone. Shared by composite.frag and composite_near_light.frag.
// Needs: nothing.
// Options: METHOD (composite's method).

// Without a pass's #defines (compiled by itself), the manifest's defaults.
#ifndef METHOD
#define METHOD METHOD_DEFAULT
#endif

vec3 sceneThroughFog(sampler2D scene, sampler2D volumetric, ivec2 texel) {
    vec3 color = texelFetch(scene, texel, 0).rgb;
    if (METHOD != METHOD_SCREEN) {
        vec4 fog = texelFetch(volumetric, texel, 0);
        color = color * fog.a + fog.rgb;
    }
    return color;
}
