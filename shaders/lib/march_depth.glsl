// The scene depth a march at 1/divisor resolution stops at: the nearest surface among
// the full-resolution texels its pixel covers (0 marks sky, which loses to any surface),
// so fog never runs on through a foreground edge. Drawn once per low-resolution pixel by
// march_depth.frag, whose output the march and the upsample read.
// Needs: nothing.
// Options: none.
float marchDepth(sampler2D depthMap, ivec2 lowPixel, int divisor) {
    ivec2 size = textureSize(depthMap, 0);
    float nearest = 0.0;
    for (int dy = 0; dy < divisor; ++dy) {
        for (int dx = 0; dx < divisor; ++dx) {
            ivec2 texel = min(lowPixel * divisor + ivec2(dx, dy), size - 1);
            float d = texelFetch(depthMap, texel, 0).r;
            if (d > 0.0 && (nearest == 0.0 || d < nearest)) {
                nearest = d;
            }
        }
    }
    return nearest;
}
