// A full-screen quad for the image passes; vUv follows GL, (0,0) at the bottom left.
// Works with the harness's quad and with three.js's PlaneGeometry(2, 2).
in vec3 position;

out vec2 vUv;

void main() {
    vUv = position.xy * 0.5 + 0.5;
    gl_Position = vec4(position.xy, 0.0, 1.0);
}
