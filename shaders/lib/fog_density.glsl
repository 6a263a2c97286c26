// Relative fog density at a world point: an exponential height falloff above y = 0,
// times optional noise with mean about 1 (noiseAmount 0: uniform, 1: fully noisy).
#include "value_noise3.glsl"

float fogDensity(vec3 p, float heightFalloff, float noiseAmount, float noiseScale) {
    float height = exp(-heightFalloff * max(p.y, 0.0));
    if (noiseAmount <= 0.0) {
        return height;
    }
    return height * mix(1.0, 2.0 * valueNoise3(p * noiseScale), noiseAmount);
}
