// The sun's single scattering along a view ray, exactly: no steps. Along the ray the
// sun's phase is one value, and scattering and extinction share one height profile, so
// over a span [a, b] on which the sun is seen (or not) throughout, the light scattered
// toward the eye is sigma_s * phase * E_sun times the integral of rho(t) T_view(t) T_sun(t)
// dt. In u, the view ray's optical depth per unit of extinction (du = rho dt), the view
// depth grows as sigma_t u and the sun's path depth falls as sigma_t u (d_y / L_y) (the
// column above the point, over L_y), whatever the profile: the integrand is
// exp(-(tau0 + sigma_t (1 - d_y / L_y) (u - u_a))), integrated over u from u_a to u_b in
// closed form by stepIntegralDimmed (with its series where the span is thin), tau0 the
// two depths at a. Off (SUN_TRANSMITTANCE), the sun's depth is 0 and the rate sigma_t.
// The spans come from a walk through the sun's shadow map and its tiles
// (shadow_walk_tiles.glsl), or along the ray's epipolar slice's row of the map and its
// tree (shadow_walk_rows.glsl), which gives where on the ray the visibility changes; runs
// of lit texels (or samples) are one span. Exact for
// the density without noise (fog_density.glsl with noise_amount 0): the pass marches the
// sun instead when it has noise.
// Needs: shadow_walk_tiles.glsl, shadow_walk_rows.glsl, fog_lights.glsl, fog_optical_depth.glsl, step_integral_dimmed.glsl, constant SHADOW_BIAS, constant SHADOW_ROW_LEVELS, constant SHADOW_TILE_LEVELS, constant SUN_SPANS_BATCH.
// Options: SUN_TRANSMITTANCE (volumetric's sun_transmittance).

// Without a pass's #defines (compiled by itself), the manifest's default.
#ifndef SUN_TRANSMITTANCE
#define SUN_TRANSMITTANCE SUN_TRANSMITTANCE_DEFAULT
#endif

#include "shadow_walk_tiles.glsl"
#include "shadow_walk_rows.glsl"
#include "fog_lights.glsl"
#include "fog_optical_depth.glsl"
#include "step_integral_dimmed.glsl"

uniform sampler2D sun_shadow_tiles;
uniform sampler2D sun_shadow_rows;  // read only by sunSpansLightAlongRow

// What stays the same over a ray's spans.
struct SpanMedium {
    vec3 origin;
    vec3 direction;
    vec3 sigmaT;
    vec3 rate;  // sigma_t (1 - d_y / L_y): the summed depths' growth per unit of u
    float fogTop;
    float heightFalloff;
    // Where the segment in the fog lies above the ground throughout (the usual case: rays
    // end on the ground), the density along it is rho0 exp(-k s), s from its start:
    bool aboveGround;
    float enter;  // the segment's start (before it, above the layer, there is no fog)
    float rho0;  // the density there
    float k;  // heightFalloff d_y
};

// The integral of rho T_view T_sun over the lit span [a, b] of the ray.
vec3 sunSpan(FogLights lights, SpanMedium m, float a, float b) {
    if (b <= a) {
        return vec3(0.0);
    }
    vec3 pa = m.origin + a * m.direction;
    float viewDepth, spanDepth;
    if (m.aboveGround) {
        // One exponential for the density at a; the depths as integrals of rho0 exp(-k s).
        float s = a - m.enter;
        float rhoA = m.rho0 * exp(-m.k * s);
        viewDepth = m.rho0 * s * fogPhi(m.k * s);
        spanDepth = rhoA * (b - a) * fogPhi(m.k * (b - a));
    } else {
        viewDepth = fogSegmentDepth(m.origin, pa, m.fogTop, m.heightFalloff);
        spanDepth = fogSegmentDepth(pa, m.origin + b * m.direction, m.fogTop, m.heightFalloff);
    }
    vec3 tau0 = m.sigmaT * viewDepth + fogSunDepth(lights, pa, m.sigmaT, m.fogTop, m.heightFalloff);
    return stepIntegralDimmed(m.rate, spanDepth, tau0);
}

// The lit runs the walk has noted and not integrated yet, and the light of those it
// has. The walk only notes where each lit run begins and ends, and stops to integrate
// them when SUN_SPANS_BATCH are held (then walks on), and after its end: the closed form
// of a run is out of the walk's loop. A CPU rasteriser runs its lanes in lockstep, and
// in the loop the closed form cost every fetch: integrating a run where it ended cost
// four times the walk itself (llvmpipe: 2.4 s against 0.5 s at 640x360 on the
// colonnade), and a batch integrated inside the loop, under an if, 22 ms against 14 for
// the row walk on the forest. Globals, not a struct handed to spanRunsNote: a CPU
// rasteriser copied its arrays in and out at every call (the tile walk at half
// resolution took 127 ms against 64).
float spanLitFrom;  // where the lit run began, or -1 in shadow
// The walk stops to integrate once it holds a batch, and a call of spanRunsNote ends two
// runs at most, so it holds SUN_SPANS_BATCH + 1 at most.
float spanRunStart[SUN_SPANS_BATCH + 1];
float spanRunEnd[SUN_SPANS_BATCH + 1];
int spanRuns;
vec3 spanSum;

// The walk's next stretch: the light is lit[i] from at[i] on, for the first `points` of
// four (two for a tile walk's piece, four for a column's two texels: a constant at each
// call, so that the loop unrolls to just those).
void spanRunsNote(vec4 at, bvec4 lit, int points) {
    for (int piece = 0; piece < points; ++piece) {
        if (lit[piece] && spanLitFrom < 0.0) {
            spanLitFrom = at[piece];
        } else if (!lit[piece] && spanLitFrom >= 0.0) {
            spanRunStart[spanRuns] = spanLitFrom;
            spanRunEnd[spanRuns] = at[piece];
            ++spanRuns;
            spanLitFrom = -1.0;
        }
    }
}

// Integrate the runs held, and hold none.
void spanRunsIntegrate(FogLights lights, SpanMedium m) {
    for (int k = 0; k < spanRuns; ++k) {
        spanSum += sunSpan(lights, m, spanRunStart[k], spanRunEnd[k]);
    }
    spanRuns = 0;
}

// The sun's light scattered toward the eye along origin + t direction over t in
// segment (the part inside the fog layer), per unit of sigma_s: phase and colour
// applied. walked: the fetches the walk made (texels and tiles, or samples and nodes).
// With alongRow, the walk follows `row` (the ray's epipolar slice's) where the ray does
// (rowWalkBegin), and the tiles where it does not.
vec3 sunSpansWalk(FogLights lights, vec3 origin, vec3 direction, vec2 segment, vec3 sigmaT, float fogTop,
                  float heightFalloff, bool alongRow, ShadowRow row, out int walked) {
    // A sun at or below the horizon reaches no point of the layer (with its light dimmed;
    // fogSunDepth is 1e30 there); the depths' rate is then the view ray's alone.
    float lean = SUN_TRANSMITTANCE == SUN_TRANSMITTANCE_ON && lights.toSun.y > 1e-6 ? direction.y / lights.toSun.y
                                                                                      : 0.0;
    float yEnter = origin.y + segment.x * direction.y;
    bool aboveGround = min(yEnter, origin.y + segment.y * direction.y) >= 0.0;
    SpanMedium m = SpanMedium(origin, direction, sigmaT, sigmaT * (1.0 - lean), fogTop, heightFalloff, aboveGround,
                              segment.x, exp(-heightFalloff * max(yEnter, 0.0)), heightFalloff * direction.y);
    ShadowWalk texels;
    vec2 inMap = shadowWalkBegin(texels, sun_shadow, sunShadowViewMatrix, sunShadowProjectionMatrix, origin, direction,
                                 segment.x, segment.y);
    spanLitFrom = segment.x;  // lit up to the map
    spanRuns = 0;
    spanSum = vec3(0.0);
    walked = 0;
    bool moved, litFirst, litSecond, litThird, litFourth;
    float tStart, tSplit, tMiddle, tSplit2, tNext;
    // Along the row where the ray follows it, through the tiles where not: two loops, each
    // of no calls for the lanes that take the other, rather than one loop with a branch
    // whose both sides a CPU rasteriser would run at every fetch. Each stops when it holds
    // a batch of runs, to integrate them out of its loop, and goes on. The walks' own
    // bounds (shadow_walk_rows.glsl, shadow_walk_tiles.glsl) never end them.
    RowWalk along;
    bool rowed = alongRow && rowWalkBegin(along, texels, row);
    int rowCalls = rowed ? 2 * (row.samples + 2) + SHADOW_ROW_LEVELS : 0;
    TileWalk walk = tileWalkBegin(texels);
    int tileCalls = rowed ? 0 : 2 * (texels.size.x + texels.size.y + 2) + SHADOW_TILE_LEVELS;
    while (rowCalls > 0 || tileCalls > 0) {
        while (rowCalls > 0 && spanRuns < SUN_SPANS_BATCH) {
            --rowCalls;
            if (!rowWalkNext(along, sun_shadow_rows, SHADOW_BIAS, moved, tStart, tSplit, tMiddle, tSplit2, tNext,
                             litFirst, litSecond, litThird, litFourth)) {
                rowCalls = 0;
                break;
            }
            ++walked;
            if (moved) {
                spanRunsNote(vec4(tStart, tSplit, tMiddle, tSplit2), bvec4(litFirst, litSecond, litThird, litFourth), 4);
            }
        }
        while (tileCalls > 0 && spanRuns < SUN_SPANS_BATCH) {
            --tileCalls;
            if (!tileWalkNext(walk, sun_shadow, sun_shadow_tiles, SHADOW_BIAS, moved, tStart, tSplit, tNext,
                              litFirst, litSecond)) {
                tileCalls = 0;
                break;
            }
            ++walked;
            if (moved) {
                spanRunsNote(vec4(tStart, tSplit, 0.0, 0.0), bvec4(litFirst, litSecond, false, false), 2);
            }
        }
        spanRunsIntegrate(lights, m);
    }
    // Past the map the ray is lit; the segment's end closes the last run.
    if (spanLitFrom < 0.0) {
        spanLitFrom = inMap.y;
    }
    spanRunStart[0] = spanLitFrom;
    spanRunEnd[0] = segment.y;
    spanRuns = 1;
    spanRunsIntegrate(lights, m);
    return sunColor * lights.sunPhase * spanSum;
}

// The sun's light along the ray, its spans from the walk through the map's tiles.
vec3 sunSpansLight(FogLights lights, vec3 origin, vec3 direction, vec2 segment, vec3 sigmaT, float fogTop,
                   float heightFalloff, out int walked) {
    ShadowRow none;
    return sunSpansWalk(lights, origin, direction, segment, sigmaT, fogTop, heightFalloff, false, none, walked);
}

// The same for a ray of an epipolar slice, its spans from the walk along the slice's row.
vec3 sunSpansLightAlongRow(FogLights lights, vec3 origin, vec3 direction, vec2 segment, vec3 sigmaT, float fogTop,
                           float heightFalloff, ShadowRow row, out int walked) {
    return sunSpansWalk(lights, origin, direction, segment, sigmaT, fogTop, heightFalloff, true, row, walked);
}
