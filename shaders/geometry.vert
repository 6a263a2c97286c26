// Scene primitives for the geometry passes. Attribute and matrix names are three.js's
// own (position, normal, projectionMatrix, viewMatrix, modelMatrix), so a
// RawShaderMaterial gets them filled in; worldNormalMatrix is ours, because three.js's
// normalMatrix is the view-space one.
in vec3 position;
in vec3 normal;

uniform mat4 projectionMatrix;
uniform mat4 viewMatrix;
uniform mat4 modelMatrix;
uniform mat3 worldNormalMatrix;

out vec3 vWorldNormal;
out vec3 vWorldPosition;

void main() {
    vec4 world = modelMatrix * vec4(position, 1.0);
    vWorldNormal = worldNormalMatrix * normal;
    vWorldPosition = world.xyz;
    gl_Position = projectionMatrix * viewMatrix * world;
}
