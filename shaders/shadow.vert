// Shadow map: the primitives seen from a light; projectionMatrix and viewMatrix are the
// light's (orthographic for the sun, perspective for a spot light).
in vec3 position;

uniform mat4 projectionMatrix;
uniform mat4 viewMatrix;
uniform mat4 modelMatrix;

out float vLightDepth;

void main() {
    vec4 view = viewMatrix * modelMatrix * vec4(position, 1.0);
    vLightDepth = -view.z;  // linear in the triangle, so interpolation is exact
    gl_Position = projectionMatrix * view;
}
