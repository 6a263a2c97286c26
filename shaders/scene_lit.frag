// Scene colour, geometry: Lambert under the sun plus a hemisphere light of sky colour
// (full from above, none from below). No shadows: the rays pass shows where light goes.
uniform vec3 albedo;
uniform vec3 sunDirection;
uniform vec3 sunColor;
uniform vec3 skyColor;

in vec3 vWorldNormal;
layout(location = 0) out vec4 fragColor;

void main() {
    // Primitives are two-sided (a plane is seen from both sides): light the side in view.
    vec3 n = normalize(gl_FrontFacing ? vWorldNormal : -vWorldNormal);
    float sunCosine = max(dot(n, normalize(sunDirection)), 0.0);
    float skyFraction = 0.5 + 0.5 * n.y;
    fragColor = vec4(albedo * (sunColor * sunCosine + skyColor * skyFraction), 1.0);
}
