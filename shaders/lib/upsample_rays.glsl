// Screen-space rays computed at 1/divisor resolution, read at a full-resolution pixel.
// Low texel i holds the ray of full-resolution position (i + 0.5) * divisor (where the
// blur put it), so the pixel's position in low texels is fragCoord / divisor - 0.5.
// bilinear:    one filtered fetch at exactly that position.
// depth_aware: the same four texels, each bilinear weight times a depth weight, so the
//              rays of the sky do not bleed over a foreground edge (nor the reverse);
//              each low texel's depth is the full-resolution depth where its ray was.
// Needs: depth_gap.glsl, constant BILATERAL_DEPTH_SIGMA.
// Options: none.
#include "depth_gap.glsl"

// fullSize is the output's size (depth is read only when depthAware); divisor is the
// rays' (a compile-time constant in the composite: RAYS_DIVISOR, so that on a CPU
// rasteriser neither an integer division nor the branch not taken costs anything).
vec3 upsampleRays(sampler2D rays, sampler2D depth, ivec2 fullSize, vec2 fragCoord, bool depthAware, int divisor) {
    ivec2 pixel = ivec2(fragCoord);
    if (divisor == 1) {
        return texelFetch(rays, pixel, 0).rgb;
    }
    ivec2 lowSize = textureSize(rays, 0);
    vec2 lowPosition = fragCoord / float(divisor);
    if (!depthAware) {
        return texture(rays, lowPosition / vec2(lowSize)).rgb;
    }
    lowPosition -= 0.5;
    ivec2 base = ivec2(floor(lowPosition));
    vec2 f = lowPosition - vec2(base);
    float here = texelFetch(depth, pixel, 0).r;
    vec3 taps[4];
    float gaps[4];
    float bestGap = 1e30;
    for (int k = 0; k < 4; ++k) {
        ivec2 texel = clamp(base + ivec2(k % 2, k / 2), ivec2(0), lowSize - 1);
        ivec2 source = min(texel * divisor + divisor / 2, fullSize - 1);
        gaps[k] = depthGap(texelFetch(depth, source, 0).r, here);
        bestGap = min(bestGap, gaps[k]);
        taps[k] = texelFetch(rays, texel, 0).rgb;
    }
    vec3 sum = vec3(0.0);
    float total = 0.0;
    for (int k = 0; k < 4; ++k) {
        float weight = (k % 2 == 0 ? 1.0 - f.x : f.x) * (k / 2 == 0 ? 1.0 - f.y : f.y);
        weight *= exp(-(gaps[k] - bestGap) / BILATERAL_DEPTH_SIGMA);
        sum += weight * taps[k];
        total += weight;
    }
    return sum / total;
}
