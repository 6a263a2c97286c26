// Display pass: exposure in stops, a tone curve, then sRGB encoding for an 8-bit screen.
// The output has the input's size; each pixel reads its own texel exactly.
#include "lib/tonemap_reinhard.glsl"
#include "lib/tonemap_aces.glsl"
#include "lib/srgb_encode.glsl"

uniform sampler2D image;
uniform float display_exposure;
// Option, compiled in (see shaders/README.md): TONEMAP.

layout(location = 0) out vec4 fragColor;

void main() {
    vec3 color = texelFetch(image, ivec2(gl_FragCoord.xy), 0).rgb * exp2(display_exposure);
    if (TONEMAP == TONEMAP_REINHARD) {
        color = tonemapReinhard(color);
    } else if (TONEMAP == TONEMAP_ACES) {
        color = tonemapAces(color);
    }
    fragColor = vec4(srgbEncode(clamp(color, 0.0, 1.0)), 1.0);
}
