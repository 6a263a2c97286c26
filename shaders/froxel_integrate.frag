// Froxel pass 2 of 2: front-to-back integration of each column of the grid (lib/
// froxel_grid.glsl), with the per-pixel march's energy-conserving step
// (lib/step_integral.glsl): froxel k of a column comes to hold, at its slice's far
// boundary, the light scattered toward the eye from the eye to there (rgb) and the
// relative density integrated along the column's centre ray (a). Each froxel's
// scattering is sigma_s times what the lights deliver there (froxel_scatter.frag) times
// their phase toward this column's ray: the sun's, one value per column; the spot's, at
// the froxel's centre (lib/fog_lights.glsl). The extinction is
// (sigma_s + sigma_a) x density, so the transmittance to any depth is
// exp(-(sigma_s + sigma_a) a), per channel, from one value; it is worked out from that
// sum, never a running product (see volumetric.frag).
// WebGL2 has no compute shaders, so the runtime sweeps the slices (the manifest's
// slice_sweep): one draw per row of the atlas's tiles, front to back, over that row
// alone (froxel_slice: its first slice). Each texel steps from the row's first slice to
// its own, starting from the slice before the row, which it reads from `froxel_carry`,
// the atlas the previous draw wrote (two atlases take turns, so none is read while it
// is drawn into); froxel_merge.frag then gathers both into the output. A froxel costs
// (tiles + 1) / 2 steps on average (4.5 for 64 slices) and the sweep sqrt(slices)
// draws: on llvmpipe one draw per slice cost more, its fixed cost per draw and per
// texel paid 64 times (41 against 33 ms at 160x90x64).
#include "lib/froxel_grid.glsl"
#include "lib/view_ray.glsl"
#include "lib/step_integral.glsl"
#include "lib/fog_lights.glsl"

uniform sampler2D froxel_scattering;
uniform sampler2D froxel_carry;
uniform int froxel_slice;

uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 cameraPosition;

uniform vec3 sigma_s;
uniform vec3 sigma_a;
uniform float g;
uniform float fog_top;
uniform float height_falloff;
uniform float max_distance;
uniform int froxel_width;
uniform int froxel_height;
uniform int froxel_slices;
uniform float froxel_near;
// Options, compiled in (see shaders/README.md): STEP_INTEGRATION, SPOT_LIGHT, SUN_TRANSMITTANCE.

layout(location = 0) out vec4 fragColor;

void main() {
    FroxelGrid grid = froxelGrid(froxel_width, froxel_height, froxel_slices);
    ivec3 froxel = froxelOfTexel(ivec2(gl_FragCoord.xy), grid);
    vec2 uv = (vec2(froxel.xy) + 0.5) / vec2(grid.size.xy);
    vec3 direction = viewRayDirection(uv, projectionMatrixInverse, cameraMatrixWorld);
    float perDepth = 1.0 / dot(direction, cameraForward(cameraMatrixWorld));
    FogLights lights = fogLightsAlong(direction, g);
    vec3 sunScattered = sigma_s * sunColor * lights.sunPhase;
    // This draw's first slice starts from the carry: the slice before it, integrated.
    // Within the row the transmittance is carried as a product of each slice's (at most
    // 16 factors for 256 slices: 16 ulps), whose exp also serves the step integral; each
    // row starts it again from the summed density, as the march does for every step.
    int first = froxel_slice;
    vec4 sum = first == 0 ? vec4(0.0) : texelFetch(froxel_carry, froxelTexel(froxel.xy, first - 1, grid), 0);
    vec3 sigmaT = sigma_s + sigma_a;
    vec3 transmittance = exp(-sigmaT * sum.a);
    float near = froxelBoundaryDepth(float(first), froxel_slices, froxel_near, max_distance);
    for (int i = first; i <= froxel.z; ++i) {
        float far = froxelBoundaryDepth(float(i + 1), froxel_slices, froxel_near, max_distance);
        float dt = (far - near) * perDepth;
        vec4 medium = texelFetch(froxel_scattering, froxelTexel(froxel.xy, i, grid), 0);
        vec3 centre = cameraPosition + 0.5 * (near + far) * perDepth * direction;
        // With SUN_TRANSMITTANCE on, each light's light dimmed on its way in, at the
        // froxel's centre: both transmittances are smooth in space (no shadow edge in
        // them), so the centre serves the froxel, and what the grid stores and blends over
        // frames stays what arrives undimmed, as the march would see it at the same point.
        vec3 scattered = sunScattered * medium.r * exp(-fogSunDepth(lights, centre, sigmaT, fog_top, height_falloff));
        if (medium.g > 0.0) {
            scattered += sigma_s * spotColor * (medium.g * henyeyGreenstein(g, normalize(spotPosition - centre), direction))
                * fogSpotTransmittance(centre, sigmaT, fog_top, height_falloff);
        }
        near = far;
        vec3 extinction = sigmaT * medium.a;
        vec3 through = exp(-extinction * dt);
        vec3 weight = STEP_INTEGRATION == STEP_INTEGRATION_NAIVE ? vec3(dt) : stepIntegral(extinction, dt, through);
        sum = vec4(sum.rgb + transmittance * scattered * weight, sum.a + medium.a * dt);
        transmittance *= through;
    }
    fragColor = sum;
}
