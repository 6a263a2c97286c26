// Length of the camera ray through a point of the screen (uv in [0,1]^2) per metre of
// view depth: 1 / cos of its angle to the view axis. From the inverse projection alone,
// in camera space, where the axis is -z.
float viewRayPerDepth(vec2 uv, mat4 projectionInverse) {
    vec4 onFarPlane = projectionInverse * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
    vec3 ray = onFarPlane.xyz / onFarPlane.w;
    return length(ray) / -ray.z;
}
