// One pass of a Kawase blur, the pre-blur of pmndrs/postprocessing's GodRaysEffect: the
// mean of four bilinear taps at (+-(offset + 0.5), +-(offset + 0.5)) texels of the source,
// each tap itself the mean of four texels. Its passes run with offsets 0, 1, 2, 2, 3 (the
// smallest kernel); the first one also halves the resolution. Benchmark only.
uniform sampler2D source;
uniform vec2 output_size;
uniform float offset;

layout(location = 0) out vec4 fragColor;

void main() {
    vec2 uv = gl_FragCoord.xy / output_size;
    vec2 texel = (offset + 0.5) / vec2(textureSize(source, 0));
    vec3 sum = texture(source, uv + vec2(-texel.x, -texel.y)).rgb
             + texture(source, uv + vec2(texel.x, -texel.y)).rgb
             + texture(source, uv + vec2(-texel.x, texel.y)).rgb
             + texture(source, uv + vec2(texel.x, texel.y)).rgb;
    fragColor = vec4(0.25 * sum, 1.0);
}
