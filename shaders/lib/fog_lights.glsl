// The light the sun and the spot scatter toward the eye at a point of the fog: each
// light's radiance where it arrives (its shadow map says whether it does) times the
// Henyey-Greenstein phase of the angle between it and the view ray. Shared by the
// per-pixel march (volumetric.frag) and the froxel grid (froxel_scatter.frag), which
// both read these scene bindings; the option SPOT_LIGHT is the fog's.
#include "henyey_greenstein.glsl"
#include "shadow_lookup.glsl"

uniform sampler2D sun_shadow;
uniform sampler2D spot_shadow;
uniform vec3 sunDirection;
uniform vec3 sunColor;
uniform mat4 sunShadowViewMatrix;
uniform mat4 sunShadowProjectionMatrix;
uniform vec3 spotPosition;
uniform vec3 spotDirection;
uniform vec3 spotColor;
uniform float spotIntensity;
uniform float spotConeAngle;
uniform mat4 spotShadowViewMatrix;
uniform mat4 spotShadowProjectionMatrix;

// What stays the same along one view ray, worked out once for it.
struct FogLights {
    vec3 direction;  // of the view ray, unit
    float g;
    float sunPhase;
    vec3 spotAxis;
    float spotCosCone;
    bool spotOn;
};

FogLights fogLightsAlong(vec3 direction, float g) {
    bool spotOn = SPOT_LIGHT == SPOT_LIGHT_ON && spotIntensity > 0.0;
    return FogLights(direction, g, henyeyGreenstein(g, normalize(sunDirection), direction),
                     normalize(spotDirection), cos(radians(spotConeAngle)), spotOn);
}

vec3 fogLightAt(FogLights lights, vec3 p) {
    vec3 light = sunColor * (lights.sunPhase
        * shadowVisibility(sun_shadow, sunShadowViewMatrix, sunShadowProjectionMatrix, p, SHADOW_BIAS));
    if (lights.spotOn) {
        vec3 toSpot = spotPosition - p;
        float distance2 = dot(toSpot, toSpot);
        vec3 toSpotUnit = toSpot * inversesqrt(distance2);
        if (dot(-toSpotUnit, lights.spotAxis) >= lights.spotCosCone) {
            float visible = shadowVisibility(spot_shadow, spotShadowViewMatrix, spotShadowProjectionMatrix, p, SHADOW_BIAS);
            light += spotColor * (spotIntensity / distance2 * visible
                * henyeyGreenstein(lights.g, toSpotUnit, lights.direction));
        }
    }
    return light;
}
