// Calibration of the benchmark: `taps` bilinear taps per pixel at scattered positions of
// a float texture and nothing else, to measure what one tap costs on this driver.
uniform sampler2D source;
uniform vec2 output_size;
uniform int taps;

layout(location = 0) out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / output_size;
    vec2 delta = (vec2(0.5) - uv) / float(max(taps, 1));  // a ray toward the centre, like a blur
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        uv += delta;
        sum += texture(source, uv).rgb;
    }
    fragColor = vec4(sum, 1.0);
}
