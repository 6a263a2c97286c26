// Relative fog density at a world point: an exponential height falloff above y = 0 up to
// the layer's top (none above it), times optional noise with mean about 1 (noiseAmount
// 0: uniform, 1: fully noisy).
// Needs: value_noise3.glsl.
// Options: none.
#include "value_noise3.glsl"

float fogDensity(vec3 p, float fogTop, float heightFalloff, float noiseAmount, float noiseScale) {
    if (p.y > fogTop) {
        return 0.0;
    }
    float height = exp(-heightFalloff * max(p.y, 0.0));
    if (noiseAmount <= 0.0) {
        return height;
    }
    return height * mix(1.0, 2.0 * valueNoise3(p * noiseScale), noiseAmount);
}
