// Composite pass: the scene colour seen through the fog (dimmed by its transmittance,
// plus the light it scatters in) and the screen-space rays, all linear HDR. `method`
// picks what is added; tone mapping comes later, in the display pass. Inputs and output
// share one size, so each pixel reads its own texel exactly; a bilinear texture() at the
// texel centre would blend in up to 2e-5 of a neighbour (float32 rounding of u * width).
uniform sampler2D scene;
uniform sampler2D rays;
uniform sampler2D volumetric;
uniform int method;

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 texel = ivec2(gl_FragCoord.xy);
    vec3 color = texelFetch(scene, texel, 0).rgb;
    if (method != METHOD_SCREEN) {
        vec4 fog = texelFetch(volumetric, texel, 0);
        color = color * fog.a + fog.rgb;
    }
    if (method != METHOD_VOLUMETRIC) {
        color += texelFetch(rays, texel, 0).rgb;
    }
    fragColor = vec4(color, 1.0);
}
