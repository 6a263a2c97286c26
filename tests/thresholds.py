"""Every tolerance of the shader-vs-reference tests, declared once, each with the
measurement or the float32 argument behind it. Figures are from Mesa llvmpipe 22.3.6
(LLVM 15) on the 2-core CI machine; golden-image thresholds live in py_reference/goldens.py.
"""

from __future__ import annotations

import math

from py_reference.meshes import tessellation

F32_EPS = 2.0**-24  # unit roundoff of float32

# Occlusion: shader and analytic ray cast may disagree only near silhouettes. A pixel
# "differs" past 1e-3 of the peak (the sky/geometry step is 5e-4 of it, the sun/geometry
# step all of it). Measured at 317x191 on the three scenes: 0 differing pixels.
OCCLUSION_DIFFER = 1e-3
OCCLUSION_MAX_DIFFERING_PERCENT = 0.5  # the limit; each must be at an edge

# Composite: one float32 addition of two float32 values, read with texelFetch.
# Bound: 1 ulp of the sum. Measured: 6.0e-8 relative per pixel.
COMPOSITE_RELATIVE = 2 * F32_EPS
# The composite through fog: exp(-x) of the float32 product x = (sigma_s + sigma_a) D moves
# by |x| ulps from the product's rounding, plus the exp's own few. For |x| up to 8 (60 m of
# the coloured test fog): bound (8 + 8) ulps. Measured: 7.4e-7 relative.
COMPOSITE_FOG_RELATIVE = 16 * F32_EPS

# Display: exp2, a rational tone curve and pow(1/2.4) in float32 on values in [0, 1];
# each is accurate to a few ulps of 1, amplified at most by the slope of the sRGB curve
# where pow takes over (about 13). Measured: 3.0e-7 absolute over every tone curve.
DISPLAY_ABSOLUTE = 1e-6

# invariant at REFERENCE_SAMPLES taps is classic with decay^1 computed by pow: a few ulps
# per tap, compounded over 64 taps. Bound 64 * 4 ulp. Measured: 1.2e-6 of peak.
INVARIANT_EQUALS_CLASSIC = 64 * 4 * F32_EPS

# Convergence of invariant mode: 256 taps against 4096. The plain blur's error falls
# about as 1/N (BRIEF section 3); measured 6.5e-3 of peak on window_wall at 160x90.
# Classic mode's look changes with the tap count: measured 0.66 of peak apart.
INVARIANT_CONVERGED = 1e-2
CLASSIC_DIVERGES = 0.3

# Midpoint taps against end taps at equal tap counts (invariant mode, RMSE against 4096
# taps), on the scenes' occlusion maps at ODD_SIZE with the light at (0.45, 0.62):
# measured ratios 0.54 to 0.84 over 16, 32 and 64 taps (occluder edges are jumps, where
# both rules are first order; the midpoint wins on the smooth parts). At the scenes' own
# sun positions the benchmark measures more: 2.5x lower at 32 taps on window_wall.
MIDPOINT_GAIN = 0.9

# Graded taps (with the disc's zone at each scene's sun) against evenly spaced midpoint
# taps, RMSE against 4096 taps at ODD_SIZE, 16 to 64 taps: measured ratios 0.053 to 0.081
# over the three scenes. A spacing that lost its disc zone or its grading measured 0.3
# and more; the bound leaves room for drivers.
GRADED_GAIN = 0.2

# Graded and even spacing at 4096 taps, window_wall at its sun: one integral, reached
# from two sides. Measured 7.5e-5 of peak.
SPACINGS_AGREE = 5e-4

# Jittered taps, 16 of them, at the colonnade's sun: the mean of 16 frames (offsets moved
# on by the golden ratio) against one frame, RMSE against the converged rays. Measured
# 0.085 (the frames' offsets are stratified, so the mean behaves like 16 times the taps).
JITTER_AVERAGE_GAIN = 0.25

# Radial blur against its reference (which steps tap positions in float32 as the listing
# does), as a fraction of the output's peak. Typical: 1e-5. Worst measured over the
# scenes, both modes, 1 to 256 taps and lights at the centre, a corner and outside the
# frame at 317x191: 2.6e-4 (colonnade, invariant, 256 taps, light at the centre). The
# cause is the sampler's float32 texel coordinate u * width - 0.5 (about 2e-5 texel of
# rounding at this width) on taps that straddle the sun disc's edge, where the map
# jumps by its whole peak within one texel. A real fault (a tap too many, a weight off
# by a step) moves the result by a percent or more.
RADIAL_BLUR_RELATIVE = 5e-4


def scene_shading_tolerance(scene) -> float:
    """Absolute bound on |shader - analytic| of the lit scene colour away from edges.

    The shader lights the tessellation's interpolated normals, the reference the exact
    ones. Across a facet of a shape cut into segments of angle a, the two differ by at
    most about a / 2 radians, which moves n.l (and the hemisphere term) by as much.
    Measured: 3.2e-3 on forest, well inside the bound of 2.1e-2.
    """
    t = tessellation()
    segment_angle = max(
        math.pi / t["sphere_height_segments"],
        2 * math.pi / t["sphere_width_segments"],
        2 * math.pi / t["cylinder_radial_segments"],
    )
    albedo = max(max(p.color) for p in scene.primitives)
    light = float(scene.sun_color.max()) + 0.5 * float(scene.sky_color.max())
    return albedo * light * segment_angle / 2


# Volumetric against its same-inputs reference, as fractions of the peak. Nearly every
# pixel agrees to float32 rounding: measured 99.9th percentile 1.6e-6 over the scenes,
# with and without the spot light, noise and jitter. A few pixels differ by one step's
# share, where a step's point falls on a shadow-map texel edge and float32 and float64
# pick different texels: measured worst 1.3e-2 at 64 steps, under 1/steps.
VOLUMETRIC_RELATIVE = 1e-5
VOLUMETRIC_OUTLIER_PERCENT = 0.2
VOLUMETRIC_OUTLIER_STEPS = 1.0  # outliers within this many steps' share of the peak

# The sun in spans (integration spans) against its same-inputs reference, as fractions of
# the peak: each lit span is one closed form in float32 and the walk places every shadow
# edge where the float64 walk does to float32 rounding of t, so no pixel is an outlier.
# Measured worst 5.1e-6 (the forest's ground fog, whose peak is the lowest), 1.5e-6 with
# the sun dimmed, 9.5e-7 undimmed, over the three scenes.
SPANS_RELATIVE = 1e-5
# Epipolar lines (lib/epipolar_lines.glsl) in float32 against their float64 twin, per
# pixel of the origin's distance from the screen's corner plus its diagonal: a sample is
# the origin plus a distance along the line to a border point, all rational, so a few
# float32 epsilons (1.2e-7) of that scale. Measured 3.5e-8 to 1.4e-7 for positions and
# 5.3e-8 to 2.0e-7 for the slice found again (in pixels of border), over a sun on and off
# the screen, behind the camera and 90 degrees aside (the origin 19,000 px off). (Lines at
# float32 angles through built-in sin and cos were 0.08 px off there: 4e-6 a pixel.)
EPIPOLAR_LINES_PIXELS = 4e-7
# The march at epipolar samples against its same-inputs reference, as fractions of the
# peak (the light, and the density integral against its own): the spans' closed forms at
# positions placed to float32 rounding. Measured at 97x55 worst 4.9e-6 (the sun 90
# degrees aside) with no sample past 1e-5, but for the window wall's spot, marched in 16
# jittered steps: 0.16 % of its samples, at most 1.2e-4, where a step's point falls on a
# shadow-map texel's edge (as VOLUMETRIC_RELATIVE's outliers, within one step's share).
EPIPOLAR_RELATIVE = 1e-5
EPIPOLAR_OUTLIER_PERCENT = 0.5
# The unwarp against its reference on the same samples, as fractions of the peak: float32
# weights of distances and border coordinates. Measured 8e-7 at most, 1.5e-5 with the sun
# 90 degrees aside (the lines' origin 19,000 px off, each distance rounded at that scale).
EPIPOLAR_UNWARP_RELATIVE = 5e-5
# The sun's shadow rows (sun_shadow_rows.frag) against their float64 twin: a column's
# texels are the floors of the line's minor coordinate at the column's bounds, so the
# two pick different texels only where the line passes within float32 rounding of a
# texel's edge. Measured 3 of 245,824 texels (1.2e-5) on the forest at 640x360 (a third's
# lines 6 px apart), 0 at the tests' sizes; bound 1e-4 of the texels.
ROWS_TIE_FRACTION = 1e-4
# The walk along the rows against the tile walk of the same rays (both GL, every ray of
# the lines of a half and a third at 640x360): the same texels in the same order, each
# boundary's t from a column's bound or a crossing rather than a texel's edge, so the
# spans' closed forms move by float32 rounding of t. Measured at most 7.6e-6 of the peak
# (forest, half), p99 9.4e-7, over the three scenes; bound 3e-5.
ROWS_AGAINST_TILES_RELATIVE = 3e-5
# The same in float64 (the NumPy twins of both walks on the forest's rays at 160x90): the
# closed forms of the same spans, their ends from other expressions. Measured 3.5e-15;
# bound 1e-9.
ROWS_AGAINST_TILES_F64_RELATIVE = 1e-9
# The row walk's fetches a ray over the tile walk's, at 160x90 with a half's lines 4 px
# apart: measured 0.44 (colonnade), 0.52 (forest), 0.61 (window wall); the walk is worth
# its pass only well below 1: bound 0.75.
ROWS_FETCH_SHARE = 0.75
# A sun 0.006 degrees over the horizon with its light dimmed: the column's depth over L_y
# reaches about 1e4 (tau0) and the rate sigma_t (1 - d_y / L_y) about -1e4 per unit u, so
# the exponent at a span's end, tau0 + rate du, is a float32 difference of two numbers
# near 1e4 (an ulp there is 1e-3): its exp is good to about 1e-3. Measured 8.1e-4 of the
# peak (colonnade, 48x27); the light there is 1e-6 of the usual sun's.
SPANS_GRAZING_RELATIVE = 2e-3
# The steps view shows the texels walked over the map's width: a walk may count a texel
# that float64 passes at a corner (measured: one texel, 1/1024, on window_wall).
SPANS_WALKED_TEXELS = 2
# The same against homogeneous fog's closed form, p99 of the peak: the 1e-5 (a
# span is exact up to float32). Measured p99 1.7e-7 undimmed, 3.9e-7 dimmed (worst 5.4e-7).
SPANS_CLOSED_FORM_P99 = 1e-5

# Homogeneous fog without occluders against the closed form: the 0.1 %, for any
# step count (the analytic step integral is exact for a uniform medium). Measured: 4e-6.
CLOSED_FORM_RELATIVE = 1e-3

# The fog-layer clip (window_wall 64x36, ground fog 1 m deep under an eye at 1.6 m, 64
# steps, no jitter), against the unclipped march at 4096 steps where density is zero
# above the top. Measured RMSE (fraction of peak): clipped 3.5e-3, unclipped at 64 steps
# 5.6e-3 (most of its steps fall above the layer); so the clip must gain at least a
# factor FOG_CLIP_GAIN. Transmittance needs no shadows, only the midpoint rule on a
# density that falls with height: measured 1.7e-5 absolute; bound 1e-4.
FOG_CLIP_CONVERGED_STEPS = 4096
FOG_CLIP_GAIN = 0.8
FOG_CLIP_TRANSMITTANCE = 1e-4

# lib/step_integral.glsl against float64 expm1, x = sigma dt log-spaced over 1e-9..50:
# float32 holds the closed form to ~6e-8 / x and the series' truncation is x^5/720, so
# the switch at x = 0.1 bounds both near 6e-7 (plus the division's and exp's own ulps):
# measured 1.2e-6 at x = 0.10. With the old switch at x = 1e-3 it was 7.5e-5 (at x =
# 1.5e-3), which the ground-fog comparison found.
STEP_INTEGRAL_RELATIVE = 2e-6
# lib/step_integral_dimmed.glsl against its float64 twin, x = rate dt of either sign over
# 1e-9..20, sun depths 0, 0.5 and 3 where the step starts: the same switch at |x| = 0.1,
# but on the negative side the closed form subtracts exp(0.12) from 1 with one more exp
# in it: measured 2.5e-6 at x = -0.12.
STEP_INTEGRAL_DIMMED_RELATIVE = 4e-6

# Rays at half or quarter resolution upsampled in the composite, shader against the
# NumPy reference, as a fraction of the rays' peak (157x91, the three scenes): measured
# at most 1.1e-6, float32 rounding of the sum with a scene colour of up to 20 (its ulp is
# 2e-7 of this peak) and of the sampler's bilinear weights.
RAYS_UPSAMPLE_RELATIVE = 3e-6

# Phase function normalisation (issue: 1e-4 for |g| <= 0.999), from the shader's float32
# values integrated in float64 over log-spaced 1 - cos theta. Measured: 1.5e-6.
PHASE_NORMALISATION = 1e-4

# Shader (256 steps, shadow maps, tessellation) against the ground truth (exact shadow
# rays, 256 midpoint steps), RMSE as a fraction of peak, window_wall at 48x27: measured
# 1.47e-2 with the sun behind the camera, where the centre column's rays run along the
# thin shadow sheet of a 7 cm mullion that the 1024^2 sun map (4 cm texels over the
# scene's bounds) resolves only coarsely; the NumPy march on the same shadow map is off
# by the same 1.47e-2, so the shadow map, not the march, is the cause. Bound: 2e-2. A
# march that ignored shadows would be off by a large part of the peak.
GROUND_TRUTH_RMSE = 2e-2

# The site's shortcuts against its own frame with none (test_site_skipping.py), as a
# fraction of the unskipped image's peak over RGBA (alpha, the transmittance, is 1 where
# there is no fog, so the peak is at least 1). Each skip stands for exact arithmetic
# (rays * 0, scene + 0, scene * 1 + 0, a constant passed through texelFetch) but one:
# the bilateral upsample of a constant divides its weighted sum by the same sum, which
# GLSL ES 3.00 allows 2.5 ulp; the composite multiplies the scene by it. Bound 4 ulp.
# Measured at 64x36 over every case, on SwiftShader and on ANGLE over Mesa llvmpipe:
# 0, bit-identical.
SITE_SKIP_RELATIVE = 4 * F32_EPS

# Rays at half and quarter resolution in the browser (test_site_parity.py), as fractions
# of the rays' peak, at ODD_SIZE (317x191) on the three scenes.
# The composite's upsample on the harness's own inputs, SwiftShader against moderngl
# (through ANGLE on Mesa it is bit-identical, as is the blur). The bilinear upsample is
# one filtered texture() fetch: the sampler turns u into a texel coordinate u * w - 0.5
# in float32, off by up to w * 2^-24 = 9.5e-6 texel at w = 159 (half of 317), which
# moves the result by that fraction of the step between two neighbouring texels, at most
# the whole peak; the depth-aware upsample uses texelFetch and exact weights up to
# float32 rounding. Bound 1e-5. Measured: 3.7e-7 (forest, half, bilinear); depth-aware
# at most 5.6e-8, the rounding of scene + rays (a scene colour of up to 20).
SITE_RAYS_UPSAMPLE_RELATIVE = 1e-5
# The site's whole pipeline (passLab.frame) through ANGLE on Mesa against frame_loop.render_slots,
# window_wall. The occlusion map and the rays are bit-identical; the scene pass differs
# by 4e-9 absolute and the depth pass by up to 5.7e-7 relative (three.js and NumPy round
# the camera matrices differently). The depth-aware weights are exp(-gap / sigma) with
# gap = |there - here| / here and sigma = BILATERAL_DEPTH_SIGMA = 0.1: relative depth
# errors d in both depths move each log-weight by about 2 d / sigma = 1.2e-5, and a
# normalised weighted mean by at most that times the spread of its taps (<= the peak).
# Bound 2e-5. Measured: 3.4e-7 (quarter, depth-aware), 4.5e-8 (half, depth-aware), 1.9e-9
# bilinear. A rays texture read with nearest filtering would be 0.30 (half) and 0.44
# (quarter) of the peak off (the harness's slots upsampled by nearest texel instead).
SITE_FRAME_RAYS_RELATIVE = 2e-5

# Polar integral (shaders/polar_integral/ against reference/polar_integral.py): float32
# prefix sums along radii of up to ~400 cells, each addition rounding by F32_EPS of the
# running sum, blended between two rows. Bound: 2 x 400 x F32_EPS of peak. Measured:
# 6.8e-6 of peak on the scenes' maps at 320x180, full and half resolution. Before the
# gather fetched its prefixes rather than filtering them, llvmpipe's
# 8-bit texel fractions let a tile's first column take a share of the last tile's and
# next to the light that came out at 3500 x peak: the bound catches it.
POLAR_INTEGRAL_RELATIVE = 2 * 400 * F32_EPS
# On HDR white noise, which changes by up to its peak from one texel to the next, the
# samples' positions count as well: cos, sin and light + r dir in float32 put a sample a
# few ulps of its uv away (4 F32_EPS x 570 texels ~ 1.4e-4 texel), moving it by as much
# of peak. Measured: 1.04e-4 of peak (317x191, light at the centre, corner and off the
# image, 1 and 6 moments). Bound: 3e-4.
POLAR_INTEGRAL_NOISE_RELATIVE = 3e-4
# Against the invariant blur's converged look (1024 midpoint taps, full resolution),
# RMSE over peak with one radial cell per pixel: measured 4.4e-4 (colonnade), 7.0e-4
# (window_wall) at 320x180; two cells per pixel 0.28-0.29 of that. Bounds: 1e-3, and
# doubling the cells at least halves it.
POLAR_CONVERGED_RMSE = 1e-3
POLAR_CELLS_GAIN = 0.5

# The froxel grid against its same-inputs reference (froxel.py), each channel as a
# fraction of that channel's peak, grids of 24x14x20 on the three scenes at 96x54, with
# and without jitter, noise and a history reprojected across a 30 cm step. Measured on
# llvmpipe: scatter 7.3e-6 (the history's trilinear read, two filtered texture reads in
# float32); integrate 5.9e-7 (float32 sums of at most 20 steps); lookup 8.2e-7 (llvmpipe
# filters float textures with float weights; a GPU's 8-bit filter weights would put the
# lookup up to 1/512 of two neighbouring froxels' difference off, not measured here: no
# device lent). The scatter's shadow lookups take the nearest texel, so as in the march
# a froxel whose point sits on a texel edge may flip: the outliers' share is
# VOLUMETRIC_OUTLIER_PERCENT (measured: none).
FROXEL_SCATTER_RELATIVE = 2e-5
FROXEL_INTEGRATE_RELATIVE = 2e-6
FROXEL_LOOKUP_RELATIVE = 4e-6

# Homogeneous fog through the default grid against its closed form, 99th percentile of
# |grid - closed form| over the peak (open sky at 320x180). Fog everywhere: measured
# 4.6e-4, the bilinear interpolation of the sun's phase function between columns (it
# falls 4x from 80x45 to 160x90 columns, second order). A layer whose top is 3 m over
# the eye: measured 6.3e-3, the target 1e-2: the slice that holds the top is
# sampled at one depth, so the top is sharp only to a slice.
FROXEL_CLOSED_FORM_EVERYWHERE = 1e-3
FROXEL_CLOSED_FORM_LAYER = 1e-2

# The site's froxel fog (passLab.frame, ANGLE on Mesa: the harness's rasteriser) against
# the harness's, window_wall at 157x91 with a 40x24x30 grid, as a fraction of the fog's
# peak: measured 4.7e-7. The passes are the same files on the same driver; the camera's
# matrices come from three.js's float64 arithmetic and the harness's NumPy, a few ulps
# apart, which the grid's shadow lookups and filtered reads carry into the fog.
SITE_FROXEL_RELATIVE = 1e-5
# The same for the fog with the sun in spans (window_wall at 157x91, its spot marched in
# 64 steps): measured 1.8e-6; the same bound as the grid's, for the same few ulps of the
# camera's matrices, which may move a shadow edge of the walk by a rounding of t.
SITE_SPANS_RELATIVE = 1e-5
# The same for the fog at epipolar samples (window_wall at 157x91, a third's rays, lines
# 6 px apart), unwarped: measured 1.3e-6, the same bound for the same few ulps (here they
# may also move a sample's position, and the lines' origin, by a rounding).
SITE_EPIPOLAR_RELATIVE = 1e-5

# Every other stage of the site's pipeline (passLab.open/step, ANGLE on Mesa: the
# harness's rasteriser) against render_sequence, window_wall at 317x191, the second of
# two frames of a held view, as a fraction of the harness's peak. The programs are the
# same files on the same driver, and the scene-wide uniforms agree to 3.4e-16 in float64
# (test_site_plan_parity.py), so they reach the GPU as the same float32 numbers; what is
# left is how ANGLE rewrites each shader before Mesa compiles it (and three.js's own
# model matrices of the primitives), a few float32 ulps (F32_EPS = 1.2e-7) in a depth
# or a position. Not isolated further. Measured (stage: measured, bound):
# - scene 1.9e-10, occlusion 0, spot_shadow 0: colours and coverage of the same
#   triangles; bound one ulp, F32_EPS.
# - depth 3.5e-7 (3 ulps); bound 2e-6 (16 ulps).
# - sun_shadow 1.1e-6 (9 ulps of a distance along the sun's axis); bound 4e-6.
# - sun_shadow_tiles 1.1e-6: the nearest and farthest of sun_shadow's own values, its
#   error (the empty tiles, SHADOW_TILE_EMPTY, the same in both); bound sun_shadow's.
# - sun_shadow_rows (the lines of a third 6 px apart): sun_shadow's own values at texels
#   picked by float32 floors of the same expressions, so measured as the share of texels
#   off by more than sun_shadow's bound: 0 measured; bound ROWS_TIE_FRACTION.
# - volumetric_raw 2.8e-7, volumetric_frame 2.8e-7 (the per-pixel march at half
#   resolution and its upsample): the march's depths as above; its shadow lookups take
#   the nearest texel, so a sample on a texel's edge could flip (none measured); bound
#   1e-5, as SITE_FROXEL_RELATIVE.
# - volumetric 1.9e-5 (the temporal pass): the history is reprojected through both
#   frames' matrices, a few ulps of a uv (~1e-7 x 317 texels = 3e-5 texel) read with the
#   bilinear filter, which moves the value by that fraction of a neighbouring texel's
#   difference (up to the peak); bound 1e-4.
# - display 0 for every tone map (passLab.run on the harness's HDR composite); bound
#   F32_EPS.
SITE_STAGE_RELATIVE = {
    "scene": F32_EPS,
    "occlusion": F32_EPS,
    "spot_shadow": F32_EPS,
    "depth": 2e-6,
    "sun_shadow": 4e-6,
    "sun_shadow_tiles": 4e-6,  # the nearest and farthest of sun_shadow's own values: its bound
    "volumetric_raw": 1e-5,
    "volumetric_frame": 1e-5,
    "volumetric": 1e-4,
    "display": F32_EPS,
}
