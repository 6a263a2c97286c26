// Volumetric pass: single scattering (the volume rendering equation with shadow-map
// visibility) along each camera ray, from the eye to the scene depth (never past it) or
// max_distance. INTEGRATION per_pixel marches the ray in `steps` equal steps; each step
// adds the light that the sun and the spot light scatter into the ray, integrated over
// the step against Beer-Lambert, and dims the running transmittance. INTEGRATION froxel
// reads the froxel grid, integrated already (froxel_integrate.frag), at the ray's end:
// one lookup per pixel. INTEGRATION spans takes the sun's light exactly, span by span of
// constant visibility found by walking the sun's shadow map (lib/sun_spans.glsl), and
// marches only the spot, in `spot_steps` steps over the ray's part inside its cone (all the
// light, as per_pixel, where the density has noise: the spans' closed form holds for the
// height profile alone). INTEGRATION epipolar integrates as spans, each texel the ray
// through a sample of a line from the sun's point on the screen (lib/epipolar_lines.glsl)
// rather than through its block's centre, its spans from a walk along its line's row of
// the sun's shadow map (sun_shadow_rows.frag); volumetric_upsample unwarps them. Output: in-scattered radiance (rgb) and the density integrated
// along the ray, D (a, in metres at ground density), which the composite turns into each
// channel's transmittance, exp(-(sigma_s + sigma_a) D): one float carries all three,
// since every channel's extinction has the one height profile.
#include "lib/view_ray.glsl"
#include "lib/epipolar_lines.glsl"
#include "lib/step_integral.glsl"
#include "lib/step_integral_dimmed.glsl"
#include "lib/fog_density.glsl"
#include "lib/fog_segment.glsl"
#include "lib/fog_lights.glsl"
#include "lib/shadow_rows.glsl"
#include "lib/sun_spans.glsl"
#include "lib/cone_segment.glsl"
#include "lib/froxel_sample.glsl"

uniform sampler2D depth;
uniform sampler2D march_depth;  // where this pixel's ray stops: the nearest surface in its block (march_depth.frag)
uniform sampler2D blue_noise;
uniform sampler2D froxel_integrated;

uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 cameraPosition;
uniform mat4 viewProjectionMatrix;  // where the sun's epipolar lines meet on the screen

uniform vec3 sigma_s;
uniform vec3 sigma_a;
uniform float g;
uniform int steps;
uniform int spot_steps;
uniform float fog_top;
uniform float height_falloff;
uniform float noise_amount;
uniform float noise_scale;
uniform float max_distance;
uniform float transmittance_cutoff;
uniform int frame;
uniform int froxel_width;
uniform int froxel_height;
uniform int froxel_slices;
uniform float froxel_near;
uniform float epipolar_slice_gap;
// Options, compiled in (see shaders/README.md): INTEGRATION, STEP_INTEGRATION, JITTER,
// SPOT_LIGHT, SUN_TRANSMITTANCE, RESOLUTION, MARCH_VIEW, and OUTPUT_DIVISOR, the manifest's divisor for
// RESOLUTION.

layout(location = 0) out vec4 fragColor;

void main() {
    // At half resolution this pixel covers 2x2 of the depth map; its ray goes through
    // the centre of that block.
    int divisor = OUTPUT_DIVISOR;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 screen = textureSize(depth, 0);
    vec2 uv = gl_FragCoord.xy * float(divisor) / vec2(screen);
    float surface;
    int slice = 0;
    ShadowRow row;  // under INTEGRATION epipolar, the row of this sample's slice (sun_shadow_rows)
    if (INTEGRATION == INTEGRATION_EPIPOLAR) {
        // This texel is a sample of an epipolar line: its ray goes through that point of the
        // screen and stops at the surface seen there. The target's texels past the last
        // slice's samples are unused.
        ivec2 target = (screen + divisor - 1) / divisor;
        EpipolarLines lines = epipolarLinesOfSun(viewProjectionMatrix, sunDirection, screen, target, epipolar_slice_gap);
        int index = pixel.y * target.x + pixel.x;
        if (index >= lines.slices * lines.samples) {
            fragColor = vec4(0.0);
            return;
        }
        slice = index / lines.samples;
        row = shadowRowOf(lines, slice, projectionMatrixInverse, cameraMatrixWorld, cameraPosition, sunShadowViewMatrix,
                          sunShadowProjectionMatrix, textureSize(sun_shadow, 0));
        vec2 position = epipolarSample(lines, slice, index % lines.samples);
        uv = position / vec2(screen);
        surface = texelFetch(depth, clamp(ivec2(position), ivec2(0), screen - 1), 0).r;
    } else {
        surface = texelFetch(march_depth, pixel, 0).r;  // march_depth.frag's, for this block
    }
    vec3 direction = viewRayDirection(uv, projectionMatrixInverse, cameraMatrixWorld);
    float rayEnd = surface > 0.0 ? min(surface, max_distance) : max_distance;
    if (all(equal(sigma_s + sigma_a, vec3(0.0)))) {
        // No medium: nothing scattered and nothing in the way, the manifest's skip_when
        // output, so that a runtime which draws the pass anyway draws what skipping gives
        // (the density integral would otherwise be the layer's geometry, times nothing).
        fragColor = vec4(0.0);
        return;
    }
    if (INTEGRATION == INTEGRATION_FROXEL) {
        // The grid holds, at each slice's far boundary, the light scattered in and the
        // density integrated from the eye (froxel_integrate.frag); boundary 0, the eye,
        // holds nothing. Between boundaries the values are interpolated linearly.
        FroxelGrid grid = froxelGrid(froxel_width, froxel_height, froxel_slices);
        float b = froxelBoundaryCoordinate(rayEnd * dot(direction, cameraForward(cameraMatrixWorld)),
                                           froxel_slices, froxel_near, max_distance);
        vec4 integrated = b <= 1.0 ? b * froxelBilinear(froxel_integrated, uv, 0, grid)
                                   : froxelTrilinear(froxel_integrated, uv, b - 1.0, grid);
        // The steps view: the fraction of the grid's slices in front of the pixel.
        fragColor = MARCH_VIEW == MARCH_VIEW_STEPS ? vec4(vec3(min(b / float(froxel_slices), 1.0)), 1.0)
            : integrated;
        return;
    }
    // March only the part of the ray inside the fog layer: the steps are shorter where
    // the ray leaves it early, and a ray that never enters it takes none.
    vec2 segment = fogSegment(cameraPosition, direction, rayEnd, fog_top);
    if (segment.x >= segment.y) {
        // Nothing scattered, no fog in the way; in the steps view, no steps taken.
        fragColor = MARCH_VIEW == MARCH_VIEW_STEPS ? vec4(vec3(0.0), 1.0) : vec4(0.0);
        return;
    }
    vec3 sigmaT = sigma_s + sigma_a;
    // A medium that only absorbs scatters no light in: skip every light and shadow lookup.
    bool scatters = any(greaterThan(sigma_s, vec3(0.0)));
    FogLights lights = fogLightsAlong(direction, g);

    // The sun in spans: its light exact, and what lies behind the fog dimmed by the
    // segment's optical depth in closed form. The march below is then the spot's alone,
    // and none at all without a spot.
    bool sunInSpans =
        (INTEGRATION == INTEGRATION_SPANS || INTEGRATION == INTEGRATION_EPIPOLAR) && noise_amount <= 0.0;
    vec2 marched = segment;  // the part of the ray the steps below cover
    vec3 sunSpans = vec3(0.0);
    float spansWalked = 0.0;  // the steps view under spans: the walk's fetches (texels and tiles), over the map's width
    float spansBehind = 0.0;  // and the segment's density integral, in closed form
    if (sunInSpans) {
        int walked = 0;
        if (scatters) {
            sunSpans = sigma_s * (INTEGRATION == INTEGRATION_EPIPOLAR
                                      ? sunSpansLightAlongRow(lights, cameraPosition, direction, segment, sigmaT,
                                                              fog_top, height_falloff, row, walked)
                                      : sunSpansLight(lights, cameraPosition, direction, segment, sigmaT, fog_top,
                                                      height_falloff, walked));
        }
        spansBehind = fogSegmentDepth(cameraPosition + segment.x * direction, cameraPosition + segment.y * direction,
                                      fog_top, height_falloff);
        spansWalked = min(float(walked) / float(textureSize(sun_shadow, 0).x), 1.0);
        // The spot's light is marched only where the ray is inside its cone (none outside).
        if (scatters && lights.spotOn) {
            marched = coneSegment(cameraPosition, direction, spotPosition, lights.spotAxis, lights.spotCosCone,
                                  segment);
        }
        if (!scatters || !lights.spotOn || marched.x >= marched.y) {
            fragColor = MARCH_VIEW == MARCH_VIEW_STEPS ? vec4(vec3(spansWalked), 1.0) : vec4(sunSpans, spansBehind);
            return;
        }
    }
    // Under spans the steps are the spot's alone, over its cone's short stretch of the ray.
    int marchSteps = sunInSpans ? spot_steps : steps;
    float dt = (marched.y - marched.x) / float(marchSteps);

    // Where in each step the medium is sampled: its middle, or a blue-noise offset that
    // moves on by the golden ratio each frame (banding becomes fine, shifting noise).
    float offset = 0.5;
    if (JITTER == JITTER_BLUE_NOISE) {
        ivec2 cell = pixel % textureSize(blue_noise, 0);
        offset = fract(texelFetch(blue_noise, cell, 0).r + float(frame) * GOLDEN_RATIO_FRACTION);
    }

    // With the sun's light dimmed on its way in, its path to a point of the ray shortens
    // by direction.y / L_y per unit of the ray (L_y: the sun direction's vertical part),
    // so both depths change at extinction x (1 - lean) (lib/step_integral_dimmed.glsl).
    // A sun at or below the horizon reaches no point of the layer: its depth is 1e30.
    float lean = lights.toSun.y > 1e-6 ? direction.y / lights.toSun.y : 0.0;

    // Transmittance from the summed optical depth, not a running product: a product of
    // `steps` factors near 1 gathers steps ulps of error (6e-5 at 1024 steps), while
    // exp(-depth) of the sum stays within a few ulps however many steps there are.
    // It is kept as the density integral D, every channel's depth being sigmaT D (from the
    // fog's start to where the steps start, when that is the spot's cone).
    float densityDepth = marched.x > segment.x
        ? fogSegmentDepth(cameraPosition + segment.x * direction, cameraPosition + marched.x * direction, fog_top,
                          height_falloff)
        : 0.0;
    vec3 transmittance = exp(-sigmaT * densityDepth);
    vec3 inscattered = vec3(0.0);
    int taken = 0;
    for (int i = 0; i < marchSteps; ++i) {
        if (max(transmittance.r, max(transmittance.g, transmittance.b)) < transmittance_cutoff) {
            break;  // nothing further along can be seen
        }
        float start = marched.x + float(i) * dt;
        vec3 p = cameraPosition + (start + offset * dt) * direction;
        float density = fogDensity(p, fog_top, height_falloff, noise_amount, noise_scale);
        vec3 scattering = sigma_s * density;
        vec3 extinction = sigmaT * density;

        if (scatters) {
            vec3 sunLight = vec3(0.0), spotLight;
            if (sunInSpans) {
                spotLight = fogSpotLightAt(lights, p, sigmaT, fog_top, height_falloff);
            } else {
                fogLightAt(lights, p, sigmaT, fog_top, height_falloff, sunLight, spotLight);
            }
            // naive: the light at the sample times the whole step, as if nothing dimmed it
            // within the step (too bright by about tau / 2n); analytic: Hillaire's integral,
            // the sun's with its own path's depth changing along the step.
            // (With the sun in spans the march is the spot's: the sun's weight is not needed.)
            vec3 viewWeight, sunWeight = vec3(0.0);
            if (STEP_INTEGRATION == STEP_INTEGRATION_NAIVE) {
                viewWeight = vec3(dt);
                if (!sunInSpans) {
                    sunWeight = dt * exp(-fogSunDepth(lights, p, sigmaT, fog_top, height_falloff));
                }
            } else {
                viewWeight = stepIntegral(extinction, dt);
                sunWeight = sunInSpans ? vec3(0.0)
                    : SUN_TRANSMITTANCE == SUN_TRANSMITTANCE_OFF ? viewWeight
                    : stepIntegralDimmed(extinction * (1.0 - lean), dt,
                                         fogSunDepth(lights, cameraPosition + start * direction, sigmaT, fog_top,
                                                     height_falloff));
            }
            inscattered += transmittance * scattering * (sunLight * sunWeight + spotLight * viewWeight);
        }
        densityDepth += density * dt;
        transmittance = exp(-sigmaT * densityDepth);
        taken = i + 1;
    }
    if (MARCH_VIEW == MARCH_VIEW_STEPS) {
        fragColor = vec4(vec3(sunInSpans ? spansWalked : float(taken) / float(steps)), 1.0);
        return;
    }
    // With the sun in spans, the spot's march adds to it, and the closed form dims what
    // lies behind (the march's steps stop at transmittance_cutoff; the span does not).
    fragColor = vec4(sunSpans + inscattered, sunInSpans ? spansBehind : densityDepth);
}
