// The invariant blur's ray integral with graded taps: closer together toward the light,
// and closer still on the light's disc. Nearly all of the rays' light comes from the
// sun's disc, 1800 times brighter than the sky in the shipped scenes, and every occluder
// edge across that disc is a jump of the integrand; evenly spaced taps sample those
// jumps at fixed fractions of the way and ring. Here the taps are spaced evenly in
// log(|r| + c), r being the signed distance from the light along the ray (negative past
// it, when density > 1) and c = gradingRadius, both in image heights so that the grading
// is round: the spacing is proportional to |r| + c. Within zoneRadius of the light (the
// sun's disc, when the runtime knows it) the taps are discTapDensity times denser still.
// As c grows the spacing tends to even.
//
// The ray is cut into four zones, from the pixel on: toward the light outside the disc,
// toward it inside, past it inside, past it outside (the last two only for density > 1);
// any may be empty. Zone j starts at |r| = start[j] and spans len[j] of log(|r| + c),
// stretched by its density w[j]; the taps are spread evenly over the stretched total T.
// Tap i lies at (i + offset) T / samples; it adds
//   rayWeight * 2^(s rayLog2Decay) * ds/dt / samples * image(tap),
// s being its fraction of the ray (the invariant blur's variable: 0 at the pixel, 1 at
// its end), so that the sum is the midpoint (offset 0.5), end (1) or jittered estimate of
// rayWeight * integral over s of decay^(R s) image ds, the integral every spacing and
// tap count converges to.
// Needs: expm1.glsl, log1p.glsl.
// Options: none.
#include "expm1.glsl"
#include "log1p.glsl"

struct GradedRay {
    float rho;    // the pixel's distance from the light
    float reach;  // the ray's length: density * rho
    float c;      // gradingRadius
    vec4 start;   // |r| where each zone starts
    vec4 s0;      // s where each zone starts
    vec4 len;     // each zone's length in log(|r| + c)
    vec4 w;       // each zone's tap density
    vec4 tau;     // where each zone starts in the stretched variable
    float total;  // T
};

GradedRay gradedRay(float rho, float reach, float c, float zoneRadius, float discTapDensity) {
    GradedRay ray;
    ray.rho = rho;
    ray.reach = reach;
    ray.c = c;
    // Lengths along the ray (in |r|), each formed without a difference of near-equal
    // numbers: a ray of density near 0 is far shorter than rho.
    float before = min(reach, rho);                       // on the pixel's side of the light
    float outside = min(max(rho - zoneRadius, 0.0), before);  // of that, outside the disc's zone
    float inside = before - outside;
    float beyond = reach - before;                        // past the light
    float discBeyond = min(beyond, zoneRadius);
    float low = rho - before;                             // |r| where the pixel's side ends
    ray.start = vec4(rho, rho - outside, 0.0, discBeyond);
    ray.s0 = vec4(0.0, outside, before, before + discBeyond) / reach;
    ray.len = vec4(log1p(outside / (rho - outside + c)), log1p(inside / (low + c)), log1p(discBeyond / c),
                   log1p((beyond - discBeyond) / (discBeyond + c)));
    ray.w = vec4(1.0, discTapDensity, discTapDensity, 1.0);
    vec4 stretched = ray.len * ray.w;
    ray.tau = vec4(0.0, stretched.x, stretched.x + stretched.y, stretched.x + stretched.y + stretched.z);
    ray.total = ray.tau.w + stretched.w;
    return ray;
}

// The stretched variable where the ray reaches r (signed): the inverse of the taps'
// placement, for the tap cutoff.
float gradedTau(GradedRay ray, float r) {
    float c = ray.c;
    if (r >= ray.start.y) return log1p((ray.rho - r) / (r + c));
    if (r >= 0.0) return ray.tau.y + ray.w.y * log1p((ray.start.y - r) / (r + c));
    if (-r <= ray.start.w) return ray.tau.z + ray.w.z * log1p(-r / c);
    return ray.tau.w + log1p((-r - ray.start.w) / (ray.start.w + c));
}

// The taps first..last-1 of one zone, each tap's weight without rayWeight * T / (reach
// samples). side: 1 toward the light (|r| + c = a e^-l shrinks), -1 past it (grows).
// s = s0 + a p / reach with p = side (1 - e^(-side l)), which grows from
// tap to tap as p f + g (f = e^(-side step / w), g = side (1 - f)): one multiply-add per tap
// instead of an exp, and s keeps its full relative precision however short the ray
// (a pixel on the light, density near 0), where 1 - e^-l would round to nothing.
vec3 gradedZoneSum(sampler2D image, vec2 uv, vec2 toEnd, GradedRay ray, int zone, int first, int last, float offset,
                   float stepTau, float rayLog2Decay) {
    float side = zone < 2 ? 1.0 : -1.0;
    float w = ray.w[zone];
    float a = ray.start[zone] + ray.c;
    float p = -side * expm1(-side * ((float(first) + offset) * stepTau - ray.tau[zone]) / w);
    float g = -side * expm1(-side * stepTau / w);
    float f = 1.0 - side * g;
    float s0 = ray.s0[zone];
    float ds = a / ray.reach;
    vec3 sum = vec3(0.0);
    for (int i = first; i < last; ++i) {
        float s = s0 + ds * p;
        sum += texture(image, uv + s * toEnd).rgb * (exp2(s * rayLog2Decay) * (1.0 - side * p));
        p = p * f + g;
    }
    return sum * (a / w);
}

vec3 radialBlurGradedSum(sampler2D image, vec2 uv, vec2 lightUv, float density, int samples, float tapCutoffS,
                         float rayWeight, float rayLog2Decay, float offset, float gradingRadius, float zoneRadius,
                         float discTapDensity) {
    vec2 size = vec2(textureSize(image, 0));
    vec2 aspect = vec2(size.x / size.y, 1.0);
    // A pixel on the light, or a ray of no length, has every tap in one place (toEnd is
    // 0): any spacing of s then serves, and a floor far below c (where the spacing is
    // even) keeps the zones' arithmetic well away from float32's smallest numbers.
    float tiny = 1e-4 * gradingRadius;
    float rho = max(length((uv - lightUv) * aspect), tiny);
    float reach = max(density * rho, tiny);
    GradedRay ray = gradedRay(rho, reach, gradingRadius, zoneRadius, discTapDensity);
    float stepTau = ray.total / float(samples);
    int taps = samples;
    if (tapCutoffS < 1.0) {
        taps = clamp(int(ceil(gradedTau(ray, rho - tapCutoffS * reach) / stepTau)), 1, samples);
    }
    // Each zone is a loop of its own rather than a branch in one loop: a CPU rasteriser
    // runs both sides of a branch. Tap i is in zone j when tau[j] <= (i + offset) stepTau
    // < tau[j + 1], less a thousandth of a step: a tap on a boundary (the end rule puts
    // them there) then lies in the later zone whatever the rounding, as in the reference.
    // (The density jumps at a boundary, and so does a tap's weight as it crosses; the
    // disc's zone ends a texel outside the disc, where the map is dim, so that the jump
    // does not show.)
    vec2 toEnd = density * (lightUv - uv);
    vec3 sum = vec3(0.0);
    int first = 0;
    int zones = density > 1.0 ? 4 : 2;  // the last two lie past the light
    for (int zone = 0; zone < zones; ++zone) {
        // (min: an index past the vector is undefined in GLSL, even on the side not taken.)
        float end = ray.tau[min(zone + 1, 3)];
        int last = zone == zones - 1 ? taps : clamp(int(ceil(end / stepTau - offset - 1e-3)), first, taps);
        sum += gradedZoneSum(image, uv, toEnd, ray, zone, first, last, offset, stepTau, rayLog2Decay);
        first = last;
    }
    return sum * (rayWeight * ray.total / (reach * float(samples)));
}
