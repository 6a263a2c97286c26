// Upsample of the ray-marched light to full resolution. Bilinear weights of the four
// nearest low-resolution texels, each times a depth weight: a texel whose march stopped
// at a depth far from this pixel's (across a silhouette) counts for little, so the fog
// of the background does not bleed over a foreground edge as a halo. At full resolution
// (same sizes) it reads its own texel.
#include "lib/depth_gap.glsl"

uniform sampler2D volumetric_raw;
uniform sampler2D depth;
uniform sampler2D march_depth;  // where each low-resolution texel's march stopped (march_depth.frag)
// Option, compiled in (see shaders/README.md): UPSAMPLE.

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 lowSize = textureSize(volumetric_raw, 0);
    ivec2 fullSize = textureSize(depth, 0);
    if (lowSize == fullSize) {
        fragColor = texelFetch(volumetric_raw, pixel, 0);
        return;
    }
    int divisor = (fullSize.x + lowSize.x - 1) / lowSize.x;
    float here = texelFetch(depth, pixel, 0).r;
    vec2 lowPosition = (gl_FragCoord.xy) / float(divisor) - 0.5;
    ivec2 base = ivec2(floor(lowPosition));
    vec2 f = lowPosition - vec2(base);
    ivec2 taps[4];
    float gaps[4];
    float bestGap = 1e30;
    for (int k = 0; k < 4; ++k) {
        taps[k] = clamp(base + ivec2(k % 2, k / 2), ivec2(0), lowSize - 1);
        gaps[k] = depthGap(texelFetch(march_depth, taps[k], 0).r, here);
        bestGap = min(bestGap, gaps[k]);
    }
    // Depth weights relative to the best match: where every neighbour lies across an
    // edge, the least different one still counts fully, so nothing underflows to 0/0.
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int k = 0; k < 4; ++k) {
        float weight = (k % 2 == 0 ? 1.0 - f.x : f.x) * (k / 2 == 0 ? 1.0 - f.y : f.y);
        if (UPSAMPLE == UPSAMPLE_BILATERAL) {
            weight *= exp(-(gaps[k] - bestGap) / BILATERAL_DEPTH_SIGMA);
        }
        sum += weight * texelFetch(volumetric_raw, taps[k], 0);
        total += weight;
    }
    fragColor = sum / total;
}
