// The light the sun and the spot scatter toward the eye at a point of the fog: each
// light's radiance where it arrives (its shadow map says whether it does) times the
// Henyey-Greenstein phase of the angle between it and the view ray. Shared by the
// per-pixel march (volumetric.frag) and the froxel grid (froxel_scatter.frag stores what
// arrives, froxel_integrate.frag applies the phase), which read these scene bindings;
// the options SPOT_LIGHT and SUN_TRANSMITTANCE are the fog's. With SUN_TRANSMITTANCE on,
// each light's light is dimmed on its way in, as the article's lighting equation has it:
// the sun's through the column of fog above the point (lib/fog_optical_depth.glsl, in
// closed form for the height profile), the spot's along the segment from it; off, it
// arrives undimmed (the article's first model, kept to compare with).
// Needs: henyey_greenstein.glsl, shadow_lookup.glsl, fog_optical_depth.glsl, constant SHADOW_BIAS.
// Options: SPOT_LIGHT (volumetric's spot_light), SUN_TRANSMITTANCE (volumetric's sun_transmittance).

// Without a pass's #defines (compiled by itself), the manifest's defaults.
#ifndef SPOT_LIGHT
#define SPOT_LIGHT SPOT_LIGHT_DEFAULT
#endif
#ifndef SUN_TRANSMITTANCE
#define SUN_TRANSMITTANCE SUN_TRANSMITTANCE_DEFAULT
#endif

#include "henyey_greenstein.glsl"
#include "shadow_lookup.glsl"
#include "fog_optical_depth.glsl"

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
    vec3 toSun;  // unit
    float g;
    float sunPhase;
    vec3 spotAxis;
    float spotCosCone;
    bool spotOn;
};

FogLights fogLightsAlong(vec3 direction, float g) {
    bool spotOn = SPOT_LIGHT == SPOT_LIGHT_ON && spotIntensity > 0.0;
    vec3 toSun = normalize(sunDirection);
    return FogLights(direction, toSun, g, henyeyGreenstein(g, toSun, direction), normalize(spotDirection),
                     cos(radians(spotConeAngle)), spotOn);
}

// The spot's radiant intensity over distance squared where its light reaches p (0
// outside its cone and in its shadow); toSpot: the unit vector from p to the spot.
float fogSpotArriving(FogLights lights, vec3 p, out vec3 toSpot) {
    toSpot = vec3(0.0, 1.0, 0.0);
    if (!lights.spotOn) {
        return 0.0;
    }
    vec3 offset = spotPosition - p;
    float distance2 = dot(offset, offset);
    toSpot = offset * inversesqrt(distance2);
    if (dot(-toSpot, lights.spotAxis) < lights.spotCosCone) {
        return 0.0;
    }
    return spotIntensity / distance2
        * shadowVisibility(spot_shadow, spotShadowViewMatrix, spotShadowProjectionMatrix, p, SHADOW_BIAS);
}

// What the lights deliver to a point, before the phase function (the part that depends
// on where the eye is): x, the sun's visibility (its colour is the same everywhere); y,
// the spot's radiant intensity over distance squared where its light reaches (0 outside
// its cone and in its shadow). toSpot: the unit vector from the point to the spot.
vec2 fogLightsArriving(FogLights lights, vec3 p, out vec3 toSpot) {
    float sun = shadowVisibility(sun_shadow, sunShadowViewMatrix, sunShadowProjectionMatrix, p, SHADOW_BIAS);
    return vec2(sun, fogSpotArriving(lights, p, toSpot));
}

// The optical depth, per channel, of the fog the sun's light crosses down to p (0 with
// SUN_TRANSMITTANCE off).
vec3 fogSunDepth(FogLights lights, vec3 p, vec3 sigmaT, float fogTop, float heightFalloff) {
    if (SUN_TRANSMITTANCE == SUN_TRANSMITTANCE_OFF) {
        return vec3(0.0);
    }
    return sigmaT * sunPathDepth(p, lights.toSun, fogTop, heightFalloff);
}

// The transmittance, per channel, of the segment from the spot to p (1 with
// SUN_TRANSMITTANCE off).
vec3 fogSpotTransmittance(vec3 p, vec3 sigmaT, float fogTop, float heightFalloff) {
    if (SUN_TRANSMITTANCE == SUN_TRANSMITTANCE_OFF) {
        return vec3(1.0);
    }
    return exp(-sigmaT * fogSegmentDepth(p, spotPosition, fogTop, heightFalloff));
}

// The spot's light scattered toward the eye at p, per unit of sigma_s: what arrives
// times its phase and its segment's transmittance (sigmaT and the profile, fogTop and
// heightFalloff, dim it).
vec3 fogSpotLightAt(FogLights lights, vec3 p, vec3 sigmaT, float fogTop, float heightFalloff) {
    vec3 toSpot;
    float arriving = fogSpotArriving(lights, p, toSpot);
    if (arriving <= 0.0) {
        return vec3(0.0);
    }
    return spotColor * (arriving * henyeyGreenstein(lights.g, toSpot, lights.direction))
        * fogSpotTransmittance(p, sigmaT, fogTop, heightFalloff);
}

// The light scattered toward the eye at p, per unit of sigma_s, each light apart (the
// march dims the sun's over its step at a rate of its own): sun, what arrives times its
// phase, before its transmittance; spot, as fogSpotLightAt.
void fogLightAt(FogLights lights, vec3 p, vec3 sigmaT, float fogTop, float heightFalloff, out vec3 sun,
                out vec3 spot) {
    float visible = shadowVisibility(sun_shadow, sunShadowViewMatrix, sunShadowProjectionMatrix, p, SHADOW_BIAS);
    sun = sunColor * (lights.sunPhase * visible);
    spot = fogSpotLightAt(lights, p, sigmaT, fogTop, heightFalloff);
}
