// Scene depth for the ray march: distance from the camera to the visible surface
// (0 where the ray escapes to the sky).
uniform vec3 cameraPosition;

in vec3 vWorldPosition;
layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(length(vWorldPosition - cameraPosition), 0.0, 0.0, 1.0);
}
