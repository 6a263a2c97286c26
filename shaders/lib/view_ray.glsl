// World-space direction of the camera ray through a point of the screen (uv in [0,1]^2).
// The point on the far plane is unprojected, then rotated from camera to world space.
// Needs: nothing.
// Options: none.
vec3 viewRayDirection(vec2 uv, mat4 projectionInverse, mat4 cameraToWorld) {
    vec4 onFarPlane = projectionInverse * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    return normalize(mat3(cameraToWorld) * (onFarPlane.xyz / onFarPlane.w));
}
