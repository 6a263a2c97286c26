// A full-screen quad at the far plane (NDC z = 1, window depth exactly 1). Drawn after
// the geometry with depth test LEQUAL against a depth buffer cleared to 1, it fills only
// the pixels no primitive covers, so sky and sun are depth-tested like everything else.
in vec3 position;

out vec2 vUv;

void main() {
    vUv = position.xy * 0.5 + 0.5;
    gl_Position = vec4(position.xy, 1.0, 1.0);
}
