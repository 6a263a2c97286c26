// One "generate" pass of the god rays that three.js shipped in its examples until 2026
// (GodRaysShader, after Crytek's three-pass scheme): each pixel averages `taps` samples
// spaced step_size apart (in UV) on the line toward the sun, from the pixel itself on,
// and stops adding once the sun is passed or the top edge is reached; the sum is divided
// by `taps` either way. Three passes run, each reading the last, with step sizes 1/6,
// 1/36 and 1/216 of the screen for taps = 6. Benchmark only: the site does not use it.
uniform sampler2D source;
uniform vec2 light_uv;
uniform vec2 output_size;
uniform float step_size;
uniform int taps;

layout(location = 0) out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / output_size;
    vec2 delta = light_uv - uv;
    float dist = length(delta);
    vec2 stepUv = dist > 0.0 ? step_size * delta / dist : vec2(0.0);
    float reach = dist / step_size;  // taps that fit before the sun
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        if (float(i) <= reach && uv.y < 1.0) {
            sum += texture(source, uv).rgb;
        }
        uv += stepUv;
    }
    fragColor = vec4(sum / float(taps), 1.0);
}
