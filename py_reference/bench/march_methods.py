"""The ray-marching variants, each a list of GPU steps over the resident depth and shadow
maps: the march, the upsample when it runs at half resolution, and the temporal blend
when frames accumulate. Times count those passes; the depth and shadow maps are the
same for every variant (and are drawn again only when a light moves) and are not
counted. Every variant converges to the same look: the march of the same shadow maps
with CONVERGED_STEPS midpoint steps at full resolution, analytic step integrals and no
early exit.
"""
from __future__ import annotations

from ..gl_passes import GLPasses
from ..sizes import reduced
from ..scene import Scene
from .cases import Case
from .gpu_chain import GpuChain, Step, pass_uniforms, sweep_steps

UNIFORM_STEPS = (8, 16, 32, 64, 128, 256)
JITTER_STEPS = (8, 16, 32, 64)
HALF_STEPS = (16, 32, 64, 128)
TEMPORAL = ((4, 32), (8, 32), (8, 8), (16, 16))  # (steps, frames accumulated)
# Froxel grids (columns across, up, slices): Unreal's 16-pixel cells at 1280x720, the
# defaults (Assassin's Creed IV's 160x90x64), and finer and coarser slicing.
FROXEL_GRIDS = ((80, 45, 32), (80, 45, 64), (160, 90, 32), (160, 90, 64), (160, 90, 128), (240, 135, 64))
# A held view: the grid's history blends jittered frames ((columns, up, slices), frames).
FROXEL_HISTORY = (((80, 45, 64), 32), ((120, 68, 64), 32), ((160, 90, 64), 8), ((160, 90, 64), 32))
CONVERGED_STEPS = 1024
BASELINE_STEPS = 64


def march_cases(gl: GLPasses, scene: Scene, size) -> tuple[list[Case], dict]:
    bindings = scene.bindings(*size)
    base = dict(gl.manifest.defaults("volumetric"), jitter="none", resolution="full")
    cases: list[Case] = []

    def case(method, setting, values, frames=1, upsample="bilateral"):
        params = dict(base, **values)
        steps_per_pixel = params["steps"] / gl.manifest.get_pass("volumetric").divisor(params) ** 2

        def build(chain, frame=0, params=params):
            return _steps(gl, chain, size, bindings, dict(params, frame=frame), upsample, temporal=frames > 1,
                          first=frame == 0)

        return Case("march", method, setting, steps_per_pixel, build, "march look", frames=frames,
                    extra={"steps_per_ray": params["steps"], "resolution": params["resolution"], "look": "march look"})

    for steps in UNIFORM_STEPS:
        cases.append(case("uniform steps", f"{steps} steps, full", {"steps": steps}))
    for steps in JITTER_STEPS:
        cases.append(case("blue-noise jitter", f"{steps} steps, full", {"steps": steps, "jitter": "blue_noise"}))
    for steps in (16, 64):
        cases.append(case("naive step integral", f"{steps} steps, full", {"steps": steps, "step_integration": "naive"}))
    cases.append(case("no early termination", f"{BASELINE_STEPS} steps, full",
                      {"steps": BASELINE_STEPS, "transmittance_cutoff": 0.0}))
    for steps in HALF_STEPS:
        cases.append(case("half resolution + bilateral upsample", f"{steps} steps, half",
                          {"steps": steps, "resolution": "half"}))
    for steps, frames in TEMPORAL:
        for resolution in ("full", "half"):
            cases.append(case("jitter + temporal accumulation", f"{steps} steps x {frames} frames, {resolution}",
                              {"steps": steps, "jitter": "blue_noise", "resolution": resolution}, frames=frames))
    for grid in FROXEL_GRIDS:
        cases.append(froxel_case(gl, size, bindings, base, grid, frames=1))
    for grid, frames in FROXEL_HISTORY:
        cases.append(froxel_case(gl, size, bindings, base, grid, frames=frames))
    converged = case("reference", "march look", {"steps": CONVERGED_STEPS, "transmittance_cutoff": 0.0})
    return cases, {"march look": converged}


def froxel_case(gl, size, bindings, base, grid, frames: int) -> Case:
    """The froxel grid at one size: a single frame without jitter, or `frames` jittered
    frames of a held view blended by the grid's history."""
    width, height, slices = grid
    values = dict(base, integration="froxel", froxel_width=width, froxel_height=height, froxel_slices=slices,
                  jitter="blue_noise" if frames > 1 else "none", froxel_history="on" if frames > 1 else "off")
    method = "froxel grid + history" if frames > 1 else "froxel grid"
    setting = f"{width}x{height}x{slices}" + (f" x {frames} frames" if frames > 1 else "")
    # Per pixel one lookup; per froxel one light sample and (tiles + 1) / 2 integration steps.
    per_pixel = 1 + width * height * slices / (size[0] * size[1])

    def build(chain, frame=0):
        return froxel_steps(gl, chain, size, bindings, dict(values, frame=frame), first=frame == 0)

    return Case("march", method, setting, per_pixel, build, "march look", frames=frames,
                extra={"grid": f"{width}x{height}x{slices}", "passes": 3, "look": "march look"})


def froxel_steps(gl, chain: GpuChain, size, bindings, params, first: bool, previous: dict | None = None) -> list[Step]:
    """Scatter (with the history of the frame before where it has one), the row sweep of
    the integration, and the lookup at full resolution. A held camera unless `previous`
    gives the bindings of the frame before. The grid's output alternates between two
    textures so that the history stays readable."""
    frame = params["frame"]
    history, out = ("froxel_b", "froxel_a") if frame % 2 else ("froxel_a", "froxel_b")
    valid = not first and params["froxel_history"] == "on"
    extra = previous or {"previousViewMatrix": bindings["viewMatrix"],
                         "previousProjectionMatrix": bindings["projectionMatrix"]}
    scatter_bindings = dict(bindings, **extra, historyValid=1 if valid else 0)
    size_of = gl.manifest.get_pass("froxel_scatter").output_size(params, size)
    return [
        Step(chain.pass_program("froxel_scatter", params),
             {"sun_shadow": "sun_shadow", "spot_shadow": "spot_shadow", "blue_noise": "blue_noise",
              "froxel_scattering_history": history if valid else "blue_noise"},
             out, size_of, pass_uniforms(gl, "froxel_scatter", params, scatter_bindings)),
        *sweep_steps(gl, "froxel_integrate", params, {"froxel_scattering": out}, "froxel_integrated", bindings),
        Step(chain.pass_program("volumetric", params), {"depth": "depth", "froxel_integrated": "froxel_integrated"},
             "march", size, pass_uniforms(gl, "volumetric", params, bindings)),
    ]


def _steps(gl, chain: GpuChain, size, bindings, params, upsample, temporal: bool, first: bool) -> list[Step]:
    divisor = gl.manifest.get_pass("volumetric").divisor(params)
    half = divisor > 1
    low = reduced(size, divisor)
    steps = [Step(chain.pass_program("volumetric", params),
                  {"depth": "depth", "sun_shadow": "sun_shadow", "spot_shadow": "spot_shadow", "blue_noise": "blue_noise"},
                  "march", low, pass_uniforms(gl, "volumetric", params, bindings))]
    current = "march"
    if half:
        upsample_params = dict(gl.manifest.defaults("volumetric_upsample"), upsample=upsample)
        steps.append(Step(chain.pass_program("volumetric_upsample", upsample_params), {"depth": "depth", "volumetric_raw": "march"},
                          "upsampled", size, pass_uniforms(gl, "volumetric_upsample", upsample_params)))
        current = "upsampled"
    if temporal:
        # Static camera: the history reprojects onto itself; ping-pong between two targets.
        frame = params["frame"]
        history, out = ("history_a", "history_b") if frame % 2 else ("history_b", "history_a")
        extra = {"previousViewMatrix": bindings["viewMatrix"], "previousProjectionMatrix": bindings["projectionMatrix"],
                 "historyValid": 0 if first else 1}
        temporal_params = dict(gl.manifest.defaults("temporal"), temporal="on")
        steps.append(Step(chain.pass_program("temporal", temporal_params),
                          {"volumetric_frame": current, "history": history if not first else current, "depth": "depth"},
                          out, size, pass_uniforms(gl, "temporal", temporal_params, dict(bindings, **extra))))
        current = out
    return steps
