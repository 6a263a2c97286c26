// Composite pass: scene colour plus rays, both linear HDR. Tone mapping comes later, in
// the display pass, so that the sum stays physically additive. Inputs and output share
// one size, so each pixel reads its own texel exactly; a bilinear texture() at the texel
// centre would blend in up to 2e-5 of a neighbour (float32 rounding of u * width).
uniform sampler2D scene;
uniform sampler2D rays;

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    fragColor = vec4(texelFetch(scene, texel, 0).rgb + texelFetch(rays, texel, 0).rgb, 1.0);
}
