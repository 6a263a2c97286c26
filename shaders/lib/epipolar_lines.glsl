// Epipolar lines: lines on the screen from the sun's projection, along which its shafts
// run (a shaft's edge is a plane through the eye and the sun's direction, which projects
// to a line through the sun's point). Along such a line the fog's light changes smoothly
// but at depth breaks, so a few samples of it, interpolated, hold shafts that a grid of as
// many rays blurs (Engelhardt & Dachsbacher 2010). Each of `slices` lines runs from that
// point to a point of the screen's border, the border points spread evenly along the part
// of the border where lines from the point leave the screen (all of it when the point is
// on the screen), as Yusov (2013) spreads them; each line is sampled at `samples` points
// spread evenly over its part on the screen. No trigonometry: a line is the segment to its
// border point, and a pixel's line is found from where the ray from the point through it
// leaves the screen, so float32 places every sample to its rounding (built-in sin, cos and
// atan may be far less exact). Positions are in pixels of the full-resolution screen, GL's
// way up (gl_FragCoord). The border is measured counter-clockwise from the bottom-left
// corner: along the bottom, up the right side, along the top and down the left side.
// Behind the camera the sun projects to its opposite point, where the shafts meet as well;
// at 90 degrees aside it is at infinity and the lines are parallel: the point is then held
// EPIPOLAR_REACH (NDC units) off in the same direction, and the lines nearly parallel.
// The samples are laid out in a target of their own size (the march's, at its
// resolution): sample i of slice j is texel j * samples + i, row by row.
// Needs: constant EPIPOLAR_REACH.
// Options: none.

struct EpipolarLines {
    vec2 size;  // the screen, in pixels
    vec2 origin;  // where the lines meet, in pixels
    float first;  // the border coordinate where the slices' share of the border begins
    float span;  // its length (the whole perimeter when the point is on the screen)
    bool around;  // the point is on the screen: the slices go all round it (and wrap)
    int slices;
    int samples;  // per slice
};

// How many slices and samples per slice a target of `target` texels holds for a screen
// of `screen` pixels: slices about `sliceGap` pixels apart along the screen's border (its
// perimeter over the gap), at least one sample each; the rest of the target is unused.
ivec2 epipolarLayout(ivec2 screen, ivec2 target, float sliceGap) {
    int texels = target.x * target.y;
    int slices = clamp(int(ceil(2.0 * float(screen.x + screen.y) / max(sliceGap, 1e-3))), 1, texels);
    return ivec2(slices, texels / slices);
}

// The lines of a screen of `size` pixels for a sun whose direction projects to `sunClip`
// (projection * view * vec4(toSun, 0)), counts its (slices, samples) (epipolarLayout).
EpipolarLines epipolarLines(vec4 sunClip, vec2 size, ivec2 counts) {
    // Toward the sun or away from it, w carries the sign; held off 0 so the point stays finite.
    float reach = max(abs(sunClip.w), length(sunClip.xy) / EPIPOLAR_REACH);
    vec2 ndc = sunClip.xy / (sunClip.w < 0.0 ? -reach : reach);
    EpipolarLines lines;
    lines.size = size;
    lines.origin = (ndc * 0.5 + 0.5) * size;
    lines.slices = counts.x;
    lines.samples = counts.y;
    // A line leaves the screen across a side whose inner half-plane holds the point: the
    // sides in border order (bottom, right, top, left), their starts and lengths.
    bvec4 leaves = bvec4(lines.origin.y > 0.0, lines.origin.x < size.x, lines.origin.y < size.y, lines.origin.x > 0.0);
    vec4 starts = vec4(0.0, size.x, size.x + size.y, 2.0 * size.x + size.y);
    vec4 lengths = vec4(size.x, size.y, size.x, size.y);
    lines.around = all(leaves);
    lines.first = 0.0;
    lines.span = dot(vec4(leaves), lengths);
    // Off the screen the sides it leaves across are consecutive (two or three of them): the
    // share begins at the first one after one it does not. Side by side rather than in a
    // loop over the sides: a CPU rasteriser indexes a vector by a loop's counter through
    // memory, and the sun's shadow rows, which place their lines at every texel, took
    // 14 ms for the loop alone at 640x360 on llvmpipe.
    bvec4 before = leaves.wxyz;  // each side's predecessor in border order
    bvec4 firstOne = bvec4(!lines.around && leaves.x && !before.x, !lines.around && leaves.y && !before.y,
                           !lines.around && leaves.z && !before.z, !lines.around && leaves.w && !before.w);
    lines.first = dot(vec4(firstOne), starts);  // at most one side begins the share
    return lines;
}

// The lines of a camera's screen of `screen` pixels for the sun toward `toSun`, their
// samples laid out in a target of `target` texels, slices `sliceGap` apart
// (epipolarLayout): what the march at the samples, the sun's shadow rows and the unwarp
// all draw with.
EpipolarLines epipolarLinesOfSun(mat4 viewProjection, vec3 toSun, ivec2 screen, ivec2 target, float sliceGap) {
    return epipolarLines(viewProjection * vec4(normalize(toSun), 0.0), vec2(screen),
                         epipolarLayout(screen, target, sliceGap));
}

// The point of the border at border coordinate `at` (taken modulo the perimeter).
vec2 epipolarBorderPoint(vec2 size, float at) {
    float p = mod(at, 2.0 * (size.x + size.y));
    if (p < size.x) {
        return vec2(p, 0.0);
    }
    if (p < size.x + size.y) {
        return vec2(size.x, p - size.x);
    }
    if (p < 2.0 * size.x + size.y) {
        return vec2(size.x - (p - size.x - size.y), size.y);
    }
    return vec2(0.0, size.y - (p - 2.0 * size.x - size.y));
}

// Slice j's border point (a real number: its centre at an integer).
vec2 epipolarEnd(EpipolarLines lines, float slice) {
    return epipolarBorderPoint(lines.size, lines.first + (slice + 0.5) * lines.span / float(lines.slices));
}

// Where a line from the origin to `end` is on the screen: distances from the origin along
// it (enter, leave), and its unit direction.
vec2 epipolarSegment(EpipolarLines lines, vec2 end, out vec2 direction) {
    vec2 offset = end - lines.origin;
    float leave = length(offset);
    direction = offset / max(leave, 1e-30);
    // Held off 0 so that a line along a side stays finite (1e-8 of a pixel a pixel).
    vec2 safe = mix(direction, sign(direction + 1e-30) * 1e-8, lessThan(abs(direction), vec2(1e-8)));
    vec2 a = -lines.origin / safe;
    vec2 b = (lines.size - lines.origin) / safe;
    vec2 near = min(a, b);
    float enter = clamp(max(near.x, near.y), 0.0, leave);
    return vec2(enter, leave);
}

// The screen position of sample i of the line with this segment and direction.
vec2 epipolarPoint(EpipolarLines lines, vec2 segment, vec2 direction, int sampleIndex) {
    float along = segment.x + (float(sampleIndex) + 0.5) / float(lines.samples) * (segment.y - segment.x);
    return lines.origin + along * direction;
}

// The screen position of sample i of slice j.
vec2 epipolarSample(EpipolarLines lines, int slice, int sampleIndex) {
    vec2 direction;
    vec2 segment = epipolarSegment(lines, epipolarEnd(lines, float(slice)), direction);
    return epipolarPoint(lines, segment, direction, sampleIndex);
}

// The texel of the samples' target that holds sample i of slice j.
ivec2 epipolarTexel(int slice, int sampleIndex, int samples, int targetWidth) {
    int index = slice * samples + sampleIndex;
    return ivec2(index % targetWidth, index / targetWidth);
}

// The border coordinate where the ray from the origin through `position` leaves the screen.
float epipolarExit(EpipolarLines lines, vec2 position) {
    vec2 d = position - lines.origin;
    vec2 bound = mix(vec2(0.0), lines.size, greaterThan(d, vec2(0.0)));
    vec2 t = mix(vec2(1e30), (bound - lines.origin) / d, notEqual(d, vec2(0.0)));
    if (t.x < t.y) {  // across the right side (going up) or the left (going down)
        float y = clamp(lines.origin.y + t.x * d.y, 0.0, lines.size.y);
        return d.x > 0.0 ? lines.size.x + y : 2.0 * lines.size.x + lines.size.y + (lines.size.y - y);
    }
    float x = clamp(lines.origin.x + t.y * d.x, 0.0, lines.size.x);  // across the top (going left) or the bottom
    return d.y > 0.0 ? lines.size.x + lines.size.y + (lines.size.x - x) : x;
}

// A screen position's slice coordinate: slices' centres at integers, between them the
// fraction (all round, it wraps at `slices`).
float epipolarSliceAt(EpipolarLines lines, vec2 position) {
    float along = mod(epipolarExit(lines, position) - lines.first, 2.0 * (lines.size.x + lines.size.y));
    return along / lines.span * float(lines.slices) - 0.5;
}

// A screen position's sample coordinate along the line of this segment (samples' centres
// at integers), by its distance from the origin.
float epipolarSampleAt(EpipolarLines lines, vec2 segment, vec2 position) {
    float along = length(position - lines.origin);
    return (along - segment.x) / max(segment.y - segment.x, 1e-6) * float(lines.samples) - 0.5;
}
