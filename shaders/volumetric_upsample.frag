// Upsample of the ray-marched light to full resolution. Bilinear weights of the four
// nearest low-resolution texels, each times a depth weight: a texel whose march stopped
// at a depth far from this pixel's (across a silhouette) counts for little, so the fog
// of the background does not bleed over a foreground edge as a halo. At full resolution
// (same sizes) it reads its own texel. Under INTEGRATION epipolar the texels are samples
// along lines from the sun's point (lib/epipolar_lines.glsl), and the four are the two
// samples about this pixel's distance from that point on each of the two slices about its
// position among the lines, weighted the same way: the unwarp.
#include "lib/depth_gap.glsl"
#include "lib/epipolar_lines.glsl"

uniform sampler2D volumetric_raw;
uniform sampler2D depth;
uniform sampler2D march_depth;  // where each low-resolution texel's march stopped (march_depth.frag)
uniform mat4 viewProjectionMatrix;  // with sunDirection: where the epipolar lines meet
uniform vec3 sunDirection;
uniform float epipolar_slice_gap;
// Options, compiled in (see shaders/README.md): UPSAMPLE, INTEGRATION.

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 lowSize = textureSize(volumetric_raw, 0);
    ivec2 fullSize = textureSize(depth, 0);
    float here = texelFetch(depth, pixel, 0).r;
    ivec2 taps[4];
    float gaps[4];
    float weights[4];  // bilinear
    if (INTEGRATION == INTEGRATION_EPIPOLAR) {
        EpipolarLines lines = epipolarLinesOfSun(viewProjectionMatrix, sunDirection, fullSize, lowSize,
                                                 epipolar_slice_gap);
        float slice = epipolarSliceAt(lines, gl_FragCoord.xy);
        int first = int(floor(slice));
        float across = slice - float(first);
        for (int side = 0; side < 2; ++side) {
            // All round the point the slices wrap; off the screen the outermost ones clamp.
            int j = lines.around ? (first + side + lines.slices) % lines.slices
                                 : clamp(first + side, 0, lines.slices - 1);
            vec2 direction;
            vec2 segment = epipolarSegment(lines, epipolarEnd(lines, float(j)), direction);
            float along = epipolarSampleAt(lines, segment, gl_FragCoord.xy);
            int before = int(floor(along));
            float f = along - float(before);
            for (int next = 0; next < 2; ++next) {
                int k = 2 * side + next;
                int i = clamp(before + next, 0, lines.samples - 1);
                taps[k] = epipolarTexel(j, i, lines.samples, lowSize.x);
                vec2 at = epipolarPoint(lines, segment, direction, i);
                gaps[k] = depthGap(texelFetch(depth, clamp(ivec2(at), ivec2(0), fullSize - 1), 0).r, here);
                // Held above 0: a pixel on a slice's line or a sample's centre gives two of
                // the four no bilinear weight, and the best match by depth may be one of them.
                weights[k] = max((side == 0 ? 1.0 - across : across) * (next == 0 ? 1.0 - f : f), 1e-6);
            }
        }
    } else {
        if (lowSize == fullSize) {
            fragColor = texelFetch(volumetric_raw, pixel, 0);
            return;
        }
        int divisor = (fullSize.x + lowSize.x - 1) / lowSize.x;
        vec2 lowPosition = (gl_FragCoord.xy) / float(divisor) - 0.5;
        ivec2 base = ivec2(floor(lowPosition));
        vec2 f = lowPosition - vec2(base);
        for (int k = 0; k < 4; ++k) {
            taps[k] = clamp(base + ivec2(k % 2, k / 2), ivec2(0), lowSize - 1);
            gaps[k] = depthGap(texelFetch(march_depth, taps[k], 0).r, here);
            // Held above 0 as the unwarp's are: at third resolution a pixel can sit on a
            // texel's centre (f 0), where two of the four have no bilinear weight.
            weights[k] = max((k % 2 == 0 ? 1.0 - f.x : f.x) * (k / 2 == 0 ? 1.0 - f.y : f.y), 1e-6);
        }
    }
    // Depth weights relative to the best match: where every neighbour lies across an
    // edge, the least different one still counts fully, so nothing underflows to 0/0.
    float bestGap = min(min(gaps[0], gaps[1]), min(gaps[2], gaps[3]));
    vec4 sum = vec4(0.0);
    float total = 0.0;
    for (int k = 0; k < 4; ++k) {
        float weight = weights[k];
        if (UPSAMPLE == UPSAMPLE_BILATERAL) {
            weight *= exp(-(gaps[k] - bestGap) / BILATERAL_DEPTH_SIGMA);
        }
        sum += weight * texelFetch(volumetric_raw, taps[k], 0);
        total += weight;
    }
    fragColor = sum / total;
}
