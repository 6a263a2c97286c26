"""The ray-marching variants, each a list of GPU steps over the resident depth and shadow
maps: the march, the upsample when it runs at half resolution, and the temporal blend
when frames accumulate. Times count those passes; the depth and shadow maps and the
sun's map's tiles are the same for every variant (and are drawn again only when a light
moves: the site keeps the tiles while the map holds) and are not counted. The sun's
rows along the epipolar lines turn with the camera, and are. Every variant converges to
the same look: the march of the same shadow maps with CONVERGED_STEPS midpoint steps at
full resolution, analytic step integrals and no early exit.
"""

from __future__ import annotations

from ..gl_passes import GLPasses
from ..scene import Scene
from .cases import Case
from .gpu_chain import GpuChain, PassStep, graph_steps

UNIFORM_STEPS = (8, 16, 32, 64, 128, 256)
JITTER_STEPS = (8, 16, 32, 64)
HALF_STEPS = (16, 32, 64, 128)
TEMPORAL = ((4, 32), (8, 32), (8, 8), (16, 16))  # (steps, frames accumulated)
# Froxel grids (columns across, up, slices): Unreal's 16-pixel cells at 1280x720, the
# defaults (Assassin's Creed IV's 160x90x64), and finer and coarser slicing.
FROXEL_GRIDS = ((80, 45, 32), (80, 45, 64), (160, 90, 32), (160, 90, 64), (160, 90, 128), (240, 135, 64))
# A held view: the grid's history blends jittered frames ((columns, up, slices), frames).
FROXEL_HISTORY = (((80, 45, 64), 32), ((120, 68, 64), 32), ((160, 90, 64), 8), ((160, 90, 64), 32))
SPANS_SPOT_STEPS = (16, 64)  # the spot light's steps with the sun in spans
SPANS_RESOLUTIONS = ("full", "half", "third", "quarter")
# Epipolar samples: as many rays as the resolution's grid (at full resolution a grid is
# already exact), and the slices' gap at the screen's edge for each. Measured on the
# scenes at 640x360 (HDR-FLIP p99 against the converged march, 2026-12-24): with a half
# resolution's rays the forest read 0.030 at 4 px, 0.042 at 6 and 0.050 at 8; with a
# quarter's, 0.197 at 4, 0.072 at 8 and 0.122 at 16 (fewer samples along each line hold
# its depth breaks less well than fewer lines hold the shafts' edges across them).
EPIPOLAR_CASES = (("half", 4.0), ("third", 6.0), ("quarter", 8.0))
CONVERGED_STEPS = 1024
BASELINE_STEPS = 64
# The timed frame starts from the scene's maps, drawn before it (and again only when a
# light moves).
MARCH_GIVEN = {
    "depth": "depth",
    "sun_shadow": "sun_shadow",
    "sun_shadow_tiles": "sun_shadow_tiles",
    "spot_shadow": "spot_shadow",
    "blue_noise": "blue_noise",
}


def march_steps(gl: GLPasses, chain: GpuChain, scene: Scene, size, values: dict, frame: int = 0) -> list[PassStep]:
    """One frame of the fog through the pass graph (graph_steps): the march or the
    froxel grid, the upsample and the temporal pass where these values draw them, frame
    `frame` of a held view."""
    return graph_steps(gl, chain, scene, size, "volumetric", values, MARCH_GIVEN, frame, out="march")


def march_cases(gl: GLPasses, scene: Scene, size) -> tuple[list[Case], dict]:
    # The march: the fog's default integration is the sun in spans, a case of its own below.
    base = dict(gl.manifest.defaults("volumetric"), integration="per_pixel", jitter="none", resolution="full")
    cases: list[Case] = []

    def case(method, setting, values, frames=1, upsample="bilateral"):
        # One frame: no blend (the temporal pass is then an identity, and draws nothing).
        params = dict(base, **values, upsample=upsample, temporal="on" if frames > 1 else "off")
        steps_per_pixel = params["steps"] / gl.manifest.get_pass("volumetric").divisor(params) ** 2

        extra = {"steps_per_ray": params["steps"], "resolution": params["resolution"]}
        return _march_case(gl, scene, size, method, setting, steps_per_pixel, params, frames, extra)

    for steps in UNIFORM_STEPS:
        cases.append(case("uniform steps", f"{steps} steps, full", {"steps": steps}))
    for steps in JITTER_STEPS:
        cases.append(case("blue-noise jitter", f"{steps} steps, full", {"steps": steps, "jitter": "blue_noise"}))
    for steps in (16, 64):
        cases.append(case("naive step integral", f"{steps} steps, full", {"steps": steps, "step_integration": "naive"}))
    cases.append(
        case(
            "no early termination",
            f"{BASELINE_STEPS} steps, full",
            {"steps": BASELINE_STEPS, "transmittance_cutoff": 0.0},
        )
    )
    for steps in HALF_STEPS:
        cases.append(
            case("half resolution + bilateral upsample", f"{steps} steps, half", {"steps": steps, "resolution": "half"})
        )
    for steps, frames in TEMPORAL:
        for resolution in ("full", "half"):
            cases.append(
                case(
                    "jitter + temporal accumulation",
                    f"{steps} steps x {frames} frames, {resolution}",
                    {"steps": steps, "jitter": "blue_noise", "resolution": resolution},
                    frames=frames,
                )
            )
    # The sun in spans: its light exact, no steps; a spot is marched in `steps` (jittered:
    # without a history, grain in place of bands).
    for resolution in SPANS_RESOLUTIONS:
        for steps in SPANS_SPOT_STEPS if scene.spot is not None else SPANS_SPOT_STEPS[:1]:
            cases.append(spans_case(gl, scene, size, base, resolution, steps))
    # The same at samples along the sun's epipolar lines, as many rays as the resolution's grid.
    for resolution, gap in EPIPOLAR_CASES:
        cases.append(spans_case(gl, scene, size, base, resolution, SPANS_SPOT_STEPS[0], epipolar_gap=gap))
    for grid in FROXEL_GRIDS:
        cases.append(froxel_case(gl, scene, size, base, grid, frames=1))
    for grid, frames in FROXEL_HISTORY:
        cases.append(froxel_case(gl, scene, size, base, grid, frames=frames))
    converged = case("reference", "march look", {"steps": CONVERGED_STEPS, "transmittance_cutoff": 0.0})
    return cases, {"march look": converged}


def spans_case(gl, scene, size, base, resolution: str, spot_steps: int, epipolar_gap: float | None = None) -> Case:
    """The sun in spans at one resolution, the spot (where the scene has one) marched in
    spot_steps jittered steps; a single frame. A scene without a spot takes no steps (one
    case per resolution). With epipolar_gap: the rays at samples along the sun's epipolar
    lines, that far apart at the screen's edge (as many rays as the resolution's grid
    has), unwarped."""
    values = dict(base, resolution=resolution, spot_steps=spot_steps, jitter="blue_noise")
    if epipolar_gap is None:
        values["integration"] = "spans"
    else:
        values.update(integration="epipolar", epipolar_slice_gap=epipolar_gap)
    divisor = gl.manifest.get_pass("volumetric").divisor(values)
    # Per pixel: the walk's texels (about 200-700 per ray, by the scene) are not known
    # before it runs; the spot's steps are.
    per_pixel = (spot_steps if scene.spot is not None else 0) / divisor**2
    extra = {"spot_steps": spot_steps, "resolution": resolution}
    if epipolar_gap is not None:
        extra["epipolar_slice_gap"] = epipolar_gap
    method, setting = spans_label(resolution, spot_steps if scene.spot is not None else None, epipolar_gap)
    return _march_case(gl, scene, size, method, setting, per_pixel, values, 1, extra)


def spans_label(resolution: str, spot_steps: int | None, epipolar_gap: float | None = None) -> tuple[str, str]:
    """A spans case's (method, setting) as the benchmark names it; spot_steps None: a scene
    without a spot ("no spot"). The demo's default is found by it (march_default.py)."""
    spot = f"spot {spot_steps} steps" if spot_steps is not None else "no spot"
    if epipolar_gap is None:
        return "sun in spans", f"{resolution}, {spot}"
    return "sun in spans, epipolar", f"{resolution}, lines {epipolar_gap:g} px apart, {spot}"


def froxel_values(base: dict, grid, history: bool) -> dict:
    """The fog's values for a froxel grid (columns across, up, slices): a single frame
    without jitter, or jittered frames blended by the grid's history."""
    width, height, slices = grid
    return dict(
        base,
        integration="froxel",
        froxel_width=width,
        froxel_height=height,
        froxel_slices=slices,
        jitter="blue_noise" if history else "none",
        froxel_history="on" if history else "off",
    )


def froxel_case(gl, scene, size, base, grid, frames: int) -> Case:
    """The froxel grid at one size: a single frame without jitter, or `frames` jittered
    frames of a held view blended by the grid's history."""
    width, height, slices = grid
    values = froxel_values(base, grid, frames > 1)
    method = "froxel grid + history" if frames > 1 else "froxel grid"
    setting = f"{width}x{height}x{slices}" + (f" x {frames} frames" if frames > 1 else "")
    # Per pixel one lookup; per froxel one light sample and (tiles + 1) / 2 integration steps.
    per_pixel = 1 + width * height * slices / (size[0] * size[1])

    extra = {"grid": f"{width}x{height}x{slices}", "passes": 3}
    return _march_case(gl, scene, size, method, setting, per_pixel, values, frames, extra)


def _march_case(gl, scene, size, method, setting, per_pixel, values, frames, extra) -> Case:
    """A fog case: frame i of a held view of `values` through the pass graph, measured
    against the converged march."""

    def build(chain, frame=0):
        return march_steps(gl, chain, scene, size, values, frame)

    look = "march look"
    return Case(
        "march", method, setting, per_pixel, build, look, frames=frames, extra=dict(extra, look=look), values=values
    )
