// Occlusion map, background: the sun disc at its full radiance, the open sky at `sky`
// times the sun colour. Only pixels that no geometry covers get here.
#include "lib/view_ray.glsl"
#include "lib/sun_disc.glsl"

uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 sunDirection;
uniform float sunAngularDiameter;
uniform vec3 sunColor;
uniform float sunIntensity;
uniform float sky;

in vec2 vUv;
layout(location = 0) out vec4 fragColor;

void main() {
    vec3 direction = viewRayDirection(vUv, projectionMatrixInverse, cameraMatrixWorld);
    float disc = sunDisc(direction, normalize(sunDirection), sunAngularDiameter);
    vec3 radiance = sunColor * mix(sky, sunIntensity, disc);
    // Black is left to the clear (opaque black too), so that an occlusion query around
    // this draw counts only pixels that can be bright: none, and the site knows the map
    // is black and skips the blur without reading it back.
    if (radiance == vec3(0.0)) discard;
    fragColor = vec4(radiance, 1.0);
}
