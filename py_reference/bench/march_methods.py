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
from ..scene import Scene
from .cases import Case
from .gpu_chain import GpuChain, Step, pass_uniforms

UNIFORM_STEPS = (8, 16, 32, 64, 128, 256)
JITTER_STEPS = (8, 16, 32, 64)
HALF_STEPS = (16, 32, 64, 128)
TEMPORAL = ((4, 32), (8, 32), (8, 8), (16, 16))  # (steps, frames accumulated)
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
    converged = case("reference", "march look", {"steps": CONVERGED_STEPS, "transmittance_cutoff": 0.0})
    return cases, {"march look": converged}


def _steps(gl, chain: GpuChain, size, bindings, params, upsample, temporal: bool, first: bool) -> list[Step]:
    divisor = gl.manifest.get_pass("volumetric").divisor(params)
    half = divisor > 1
    low = (-(-size[0] // divisor), -(-size[1] // divisor))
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
