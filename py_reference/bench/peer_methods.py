"""The peers' screen-space methods as GPU steps of their own programs (shaders/peers/):
three.js's legacy god rays, Unreal Engine's light shafts and pmndrs/postprocessing's
GodRaysEffect, each with its look (the same passes with many taps)."""

from __future__ import annotations

from ..sizes import reduced
from .cases import Case
from .gpu_chain import PassStep, Step
from .screen_steps import peer_composite

THREEJS_STEPS = (1 / 6, 1 / 36, 1 / 216)
THREEJS_TAPS = 6
KAWASE_OFFSETS = (0, 1, 2, 2, 3)
PMNDRS = {"samples": 60, "density": 0.96, "decay": 0.9, "weight": 0.4, "exposure": 0.6}
UNREAL_REACH = tuple(0.1 * (0.4 * 12) ** k for k in range(3))  # r.LightShaftFirstPassDistance x 4.8^pass
UNREAL_TAPS = 12
PEER_CONVERGED_TAPS = 96  # per pass, for the multi-pass peers: the same segments sampled 8-16 times as densely


def threejs_case(gl, scene, size, light_uv, taps, divisors, method, setting, look) -> Case:
    def build(chain, frame=0):
        steps, source = [], "occlusion"
        for k, (step_size, divisor) in enumerate(zip(THREEJS_STEPS, divisors)):
            out = reduced(size, divisor)
            program = chain.peer_program("peers/threejs_godrays_generate.frag")
            steps.append(
                Step(
                    program,
                    {"source": source},
                    f"threejs_{k}",
                    out,
                    {
                        "light_uv": tuple(light_uv),
                        "output_size": (float(out[0]), float(out[1])),
                        "step_size": step_size * THREEJS_TAPS / taps,
                        "taps": taps,
                    },
                )
            )
            source = f"threejs_{k}"
        return steps + peer_composite(gl, chain, scene, size, source, divisors[-1])

    per_pixel = sum(taps / d**2 for d in divisors) + 1
    return _peer_case(method, setting, per_pixel, build, look, taps, len(divisors) + 1)


def unreal_case(gl, scene, size, light_uv, taps, divisor, method, setting, look) -> Case:
    def build(chain, frame=0):
        steps, source = [], "occlusion"
        out = reduced(size, divisor)
        for k, reach in enumerate(UNREAL_REACH):
            program = chain.peer_program("peers/unreal_light_shaft_blur.frag")
            steps.append(
                Step(
                    program,
                    {"source": source},
                    f"unreal_{k % 2}",
                    out,
                    {
                        "light_uv": tuple(light_uv),
                        "output_size": (float(out[0]), float(out[1])),
                        "reach": reach,
                        "taps": taps,
                    },
                )
            )
            source = f"unreal_{k % 2}"
        return steps + peer_composite(gl, chain, scene, size, source, divisor)

    per_pixel = len(UNREAL_REACH) * taps / divisor**2 + 1
    return _peer_case(method, setting, per_pixel, build, look, taps, len(UNREAL_REACH) + 1)


def pmndrs_case(gl, scene, size, defaults, sun) -> Case:
    half = reduced(size, 2)

    def build(chain, frame=0):
        steps, source = [], "occlusion"
        for k, offset in enumerate(KAWASE_OFFSETS):
            steps.append(
                Step(
                    chain.peer_program("peers/kawase_blur.frag"),
                    {"source": source},
                    f"kawase_{k % 2}",
                    half,
                    {"output_size": (float(half[0]), float(half[1])), "offset": float(offset)},
                )
            )
            source = f"kawase_{k % 2}"
        # The project's blur, but on the pre-blurred half-size map with every output
        # texel its own (rays_resolution full over a half-size input): the peer's wiring,
        # not the graph's, which blurs the full-size map.
        params = dict(defaults, **sun, mode="classic", tap_cutoff=0.0, rays_resolution="full", **PMNDRS)
        steps.append(PassStep("radial_blur", params, {"occlusion": source}, "pmndrs_rays", half))
        return steps + peer_composite(gl, chain, scene, size, "pmndrs_rays", 2)

    per_pixel = (len(KAWASE_OFFSETS) * 4 + PMNDRS["samples"]) / 4 + 1
    setting = "Kawase x 5 + 60 taps, half"
    return _peer_case(
        "pmndrs/postprocessing", setting, per_pixel, build, "pmndrs look", PMNDRS["samples"], len(KAWASE_OFFSETS) + 2
    )


def _peer_case(method, setting, per_pixel, build, look, taps, passes) -> Case:
    """A peer's case, recorded with its look, its taps per ray and its passes."""
    return Case(
        "screen", method, setting, per_pixel, build, look, extra={"taps_per_ray": taps, "look": look, "passes": passes}
    )
