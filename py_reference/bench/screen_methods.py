"""The screen-space methods, each a list of GPU steps over the full-resolution occlusion
map, ending in the composite (with a black scene, so its output is the upsampled rays
alone). Times count the blur passes and the composite that upsamples; the scene and
occlusion renders are the same for every method and are not counted.

- classic (GPU Gems 3 ch. 13): decay and weight per tap, no early exit, 16 to 256 taps at
  full, half and quarter resolution, bilinear or depth-aware upsample. Its look at N
  taps is the invariant blur with weight w N/64 and decay d^(N/64) (equal at N taps).
- project: the invariant blur (decay per unit of ray length, so taps only change the
  accuracy) with taps at the middle of their parts of the ray (the midpoint rule), at full
  and reduced resolution; at reduced resolution also with the composite's near-light box
  (near_light_radius, the default), which makes the rays around the light again at full
  resolution, where nearly all of the upsample's error lies. (The tap cutoff is on but
  takes every tap at the default decay: 0.975^64 of the weight is still to come after
  the last tap.)
- three.js legacy: three generate passes of 6 taps at quarter resolution (steps 1/6,
  1/36, 1/216); its look is the limit of the same three passes with many taps.
- pmndrs/postprocessing: a 5-pass Kawase pre-blur at half resolution, then the GPU Gems
  blur with 60 taps (density 0.96, decay 0.9, weight 0.4, exposure 0.6); its look is the
  invariant limit of those values on the unblurred map.
"""
from __future__ import annotations

from ..gl_passes import GLPasses
from ..reference.composite import near_light_box
from .cases import Case
from .gpu_chain import GpuChain, Step, pass_uniforms

CLASSIC_TAPS = (16, 32, 64, 128, 256)
PROJECT_TAPS = {"full": (12, 16, 24, 32, 48), "half": (16, 24, 32, 48, 64), "quarter": (24, 32, 48, 64)}
THREEJS_STEPS = (1 / 6, 1 / 36, 1 / 216)
THREEJS_TAPS = 6
KAWASE_OFFSETS = (0, 1, 2, 2, 3)
PMNDRS = {"samples": 60, "density": 0.96, "decay": 0.9, "weight": 0.4, "exposure": 0.6}
CONVERGED_TAPS = 4096  # the end rule's error falls as 1/N (BRIEF section 3), the midpoint's faster
THREEJS_CONVERGED_TAPS = 96  # per pass; the same three segments sampled 16x as densely


def reduced(size, divisor):
    return (-(-size[0] // divisor), -(-size[1] // divisor))


def composite_step(gl: GLPasses, chain: GpuChain, rays: str, size, upsample: str, resolution: str) -> Step:
    """The composite of rays made at `resolution` (its program knows their divisor)."""
    params = dict(gl.manifest.defaults("composite"), method="screen", rays_upsample=upsample,
                  rays_resolution=resolution)
    return Step(chain.pass_program("composite", params),
                {"scene": "black_full", "rays": rays, "volumetric": "black_full", "depth": "depth"},
                "result", size, pass_uniforms(gl, "composite", params))


def near_light_step(gl: GLPasses, chain: GpuChain, size, blur: dict) -> Step:
    """The composite's near-light program over its output: the rays around the light made
    again at full resolution with the blur's values (composite_near_light.frag)."""
    params = dict(gl.manifest.defaults("composite"), **blur, method="screen")
    return Step(chain.pass_program("composite", params, "near_light"),
                {"scene": "black_full", "volumetric": "black_full", "occlusion": "occlusion"},
                "result", size, pass_uniforms(gl, "composite", params))


def blur_step(gl: GLPasses, chain: GpuChain, source: str, out: str, out_size, params: dict) -> Step:
    return Step(chain.pass_program("radial_blur", params), {"occlusion": source}, out, out_size,
                pass_uniforms(gl, "radial_blur", params))


def invariant_look(gl: GLPasses, light_uv, **values) -> dict:
    """Blur parameters of a converged look: invariant, full resolution, every tap."""
    return dict(gl.manifest.defaults("radial_blur"), mode="invariant", samples=CONVERGED_TAPS, tap_cutoff=0.0,
                rays_resolution="full", light_uv=light_uv, **values)


def screen_cases(gl: GLPasses, size, light_uv) -> tuple[list[Case], dict]:
    """The cases and the looks they converge to ({key: a Case that renders the look})."""
    defaults = dict(gl.manifest.defaults("radial_blur"), light_uv=light_uv)
    divisors = gl.manifest.get_pass("radial_blur").output_divisor[1]  # {"full": 1, "half": 2, "quarter": 4}
    reference_samples = int(gl.manifest.constants["REFERENCE_SAMPLES"])
    cases: list[Case] = []
    looks: dict[str, Case] = {}

    def blur_case(method, setting, params, resolution, upsample, look, near_light=False):
        divisor = divisors[resolution]
        params = dict(params, rays_resolution=resolution)
        # The composite reads the rays once at full resolution or with one bilinear fetch;
        # depth-aware, four texels and five depths.
        upsample_taps = 9 if (divisor > 1 and upsample == "depth_aware") else 1
        taps = params["samples"] if params["tap_cutoff"] <= 0 else _taps_taken(params, reference_samples)
        near_taps = 0.0
        box = near_light_box(dict(gl.manifest.defaults("composite"), **params, method="screen"), *size, divisor)
        if near_light and box is not None:  # None: the light is off the image, no box is drawn
            (x0, y0), (x1, y1) = box
            near_taps = taps * (x1 - x0) * (y1 - y0) / (size[0] * size[1])

        def build(chain, frame=0, params=params, resolution=resolution, upsample=upsample):
            out = reduced(size, divisors[resolution])
            steps = [blur_step(gl, chain, "occlusion", "rays", out, params),
                     composite_step(gl, chain, "rays", size, upsample, resolution)]
            return steps + ([near_light_step(gl, chain, size, params)] if near_light else [])

        return Case("screen", method, setting, taps / divisor ** 2 + upsample_taps + near_taps, build, look,
                    extra={"taps_per_ray": taps, "resolution": resolution, "upsample": upsample, "look": look,
                           "near_light": near_light})

    def look_case(key, params):
        looks[key] = Case("screen", "reference", key, CONVERGED_TAPS, lambda chain, frame=0, p=params: [
            blur_step(gl, chain, "occlusion", "rays", size, p),
            composite_step(gl, chain, "rays", size, "bilinear", "full")],
            key)

    # GPU Gems classic: its look at N taps is an invariant blur with rescaled values.
    look_case("project look", invariant_look(gl, light_uv))
    for taps in CLASSIC_TAPS:
        ratio = taps / reference_samples
        # At REFERENCE_SAMPLES taps classic has the project's own look: one reference.
        key = "project look" if taps == reference_samples else f"classic look, {taps} taps"
        if key not in looks:
            look_case(key, invariant_look(gl, light_uv, weight=defaults["weight"] * ratio,
                                          decay=defaults["decay"] ** ratio))
        classic = dict(defaults, mode="classic", samples=taps, tap_cutoff=0.0)
        for resolution in divisors:
            for upsample in (("bilinear",) if resolution == "full" else ("bilinear", "depth_aware")):
                setting = f"{taps} taps, {resolution}" + ("" if resolution == "full" else f", {upsample}")
                cases.append(blur_case("classic (GPU Gems)", setting, classic, resolution, upsample, key))

    # The project's: invariant (the defaults' look), midpoint taps, reduced resolution.
    for resolution, tap_counts in PROJECT_TAPS.items():
        for taps in tap_counts:
            params = dict(defaults, mode="invariant", tap_placement="middle", samples=taps)
            cases.append(blur_case("project: midpoint taps", f"{taps} taps, {resolution}", params, resolution,
                                   "bilinear", "project look"))
            if divisors[resolution] > 1:
                # The site's default: the rays made again at full resolution around the light.
                cases.append(blur_case("project: midpoint taps + near-light box", f"{taps} taps, {resolution}",
                                       params, resolution, "bilinear", "project look", near_light=True))

    cases.append(_threejs_case(gl, size, light_uv, THREEJS_TAPS, (4, 4, 4), "three.js legacy (3 x 6 taps)",
                               "3 x 6 taps, quarter", "three.js look"))
    looks["three.js look"] = _threejs_case(gl, size, light_uv, THREEJS_CONVERGED_TAPS, (1, 1, 1), "reference",
                                           "three.js look", "three.js look")

    ratio = PMNDRS["samples"] / reference_samples
    look_case("pmndrs look", invariant_look(gl, light_uv, density=PMNDRS["density"], exposure=PMNDRS["exposure"],
                                            weight=PMNDRS["weight"] * ratio, decay=PMNDRS["decay"] ** ratio))
    cases.append(_pmndrs_case(gl, size, light_uv, defaults))
    return cases, looks


def _resolution(gl: GLPasses, divisor: int) -> str:
    """The rays_resolution whose divisor a peer's last pass has."""
    values = gl.manifest.get_pass("radial_blur").output_divisor[1]
    return next(name for name, d in values.items() if d == divisor)


def _taps_taken(params: dict, reference_samples: int) -> int:
    from ..reference.radial_blur import tap_weight_and_decay, taps_to_take

    return taps_to_take(params, tap_weight_and_decay(params, reference_samples)[1])


def _threejs_case(gl, size, light_uv, taps, divisors, method, setting, look) -> Case:
    def build(chain, frame=0):
        steps, source = [], "occlusion"
        for k, (step_size, divisor) in enumerate(zip(THREEJS_STEPS, divisors)):
            out = reduced(size, divisor)
            program = chain.peer_program("peers/threejs_godrays_generate.frag")
            steps.append(Step(program, {"source": source}, f"threejs_{k}", out, {
                "light_uv": tuple(light_uv), "output_size": (float(out[0]), float(out[1])),
                "step_size": step_size * THREEJS_TAPS / taps, "taps": taps}))
            source = f"threejs_{k}"
        steps.append(composite_step(gl, chain, source, size, "bilinear", _resolution(gl, divisors[-1])))
        return steps

    per_pixel = sum(taps / d ** 2 for d in divisors) + 1
    return Case("screen", method, setting, per_pixel, build, look, extra={"taps_per_ray": taps, "look": look})


def _pmndrs_case(gl, size, light_uv, defaults) -> Case:
    half = reduced(size, 2)

    def build(chain, frame=0):
        steps, source = [], "occlusion"
        for k, offset in enumerate(KAWASE_OFFSETS):
            steps.append(Step(chain.peer_program("peers/kawase_blur.frag"), {"source": source}, f"kawase_{k % 2}", half,
                              {"output_size": (float(half[0]), float(half[1])), "offset": float(offset)}))
            source = f"kawase_{k % 2}"
        params = dict(defaults, mode="classic", tap_cutoff=0.0, rays_resolution="full", **PMNDRS)
        steps.append(blur_step(gl, chain, source, "rays", half, params))
        steps.append(composite_step(gl, chain, "rays", size, "bilinear", _resolution(gl, 2)))
        return steps

    per_pixel = (len(KAWASE_OFFSETS) * 4 + PMNDRS["samples"]) / 4 + 1
    return Case("screen", "pmndrs/postprocessing", "Kawase x 5 + 60 taps, half", per_pixel, build, "pmndrs look",
                extra={"taps_per_ray": PMNDRS["samples"], "look": "pmndrs look"})
