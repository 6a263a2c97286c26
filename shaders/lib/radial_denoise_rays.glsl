// Rays computed at 1/divisor resolution, read at a full-resolution pixel as the mean of
// `taps` bilinear reads along the line toward the light, one rays texel apart and
// centred on the pixel (the composite's rays_upsample radial). The rays change slowly
// along that line and sharply across it (a shaft's edges run toward the light), so the
// noise of jittered taps averages away here without blurring a shaft into its
// neighbour: no weights from depth or occlusion are needed, since nothing is mixed
// across an edge. Positions follow upsample_rays.glsl: low texel i holds the ray of
// full-resolution position (i + 0.5) * divisor.
// Needs: nothing.
// Options: none.
vec3 radialDenoiseRays(sampler2D rays, vec2 fragCoord, vec2 fullSize, vec2 lightUv, int divisor, int taps) {
    vec2 lowSize = vec2(textureSize(rays, 0));
    vec2 toLight = lightUv * fullSize - fragCoord;  // in full-resolution pixels
    float distance = length(toLight);
    vec2 along = distance > 0.0 ? toLight / distance : vec2(0.0);  // one low texel, in low texels
    vec2 low = fragCoord / float(divisor);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < taps; ++i) {
        sum += texture(rays, (low + (float(i) - 0.5 * float(taps - 1)) * along) / lowSize).rgb;
    }
    return sum / float(taps);
}
