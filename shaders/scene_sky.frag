// Scene colour, background: a uniform sky with the sun disc in it.
#include "lib/view_ray.glsl"
#include "lib/sun_disc.glsl"

uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 sunDirection;
uniform float sunAngularDiameter;
uniform vec3 sunColor;
uniform float sunIntensity;
uniform vec3 skyColor;

in vec2 vUv;
layout(location = 0) out vec4 fragColor;

void main() {
    vec3 direction = viewRayDirection(vUv, projectionMatrixInverse, cameraMatrixWorld);
    float disc = sunDisc(direction, normalize(sunDirection), sunAngularDiameter);
    fragColor = vec4(skyColor + sunColor * (sunIntensity * disc), 1.0);
}
