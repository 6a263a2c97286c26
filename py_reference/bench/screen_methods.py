"""The screen-space methods, each a list of GPU steps over the full-resolution occlusion
map, ending in the composite (with a black scene, so its output is the upsampled rays
alone). Times count the blur passes and the composite that upsamples; the scene and
occlusion renders are the same for every method and are not counted.

- classic (GPU Gems 3 ch. 13): decay and weight per tap, no early exit, 16 to 256 taps at
  full, half and quarter resolution, bilinear or depth-aware upsample. Its look at N
  taps is the invariant blur with weight w N/64 and decay d^(N/64) (equal at N taps).
- project, even midpoint taps: the invariant blur (decay per unit of ray length, so taps
  only change the accuracy) with evenly spaced taps at the middle of their parts.
- project, graded taps: the same integral with graded taps (closer together toward the
  light, disc_tap_density times denser on the sun's disc, light_radius from the scene),
  midpoint or jittered; jittered also denoised along the rays by the composite's radial
  upsample, and accumulated over the frames of a held view (the composite's accumulate).
  At reduced resolution with the composite's near-light box
  (near_light_radius, the default), which makes the rays around the light again at full
  resolution. (The tap cutoff is on but takes every tap at the default decay.)
- three.js legacy: three generate passes of 6 taps at quarter resolution (steps 1/6,
  1/36, 1/216); its look is the limit of the same three passes with many taps.
- pmndrs/postprocessing: a 5-pass Kawase pre-blur at half resolution, then the GPU Gems
  blur with 60 taps (density 0.96, decay 0.9, weight 0.4, exposure 0.6); its look is the
  invariant limit of those values on the unblurred map.
- project, polar integral (shaders/polar_integral/): no taps along the ray; the occlusion
  map resampled on a polar grid around the light (a cell per output pixel along each
  radius, or two, a row per output pixel at the farthest one), prefix sums of 4 or 6 moments,
  each ray a difference of two prefix values (reference/polar_integral.py). Five passes
  with the composite; at reduced resolution with the near-light box as the others.
- Unreal Engine light shafts: three passes of 12 averaged taps at half resolution, each
  reaching 4.8 times further than the last (from 0.1 of the way to the light); its look
  is the limit of the same three passes with many taps.
"""

from __future__ import annotations

from ..gl_passes import GLPasses
from ..reference.composite import near_light_box
from ..reference.polar_integral import plan as polar_plan
from ..scene import Scene
from .cases import Case
from .peer_methods import PEER_CONVERGED_TAPS, PMNDRS, THREEJS_TAPS, UNREAL_TAPS, pmndrs_case, threejs_case, unreal_case
from .polar_steps import PASSES as POLAR_PASSES
from .polar_steps import polar_steps
from .screen_steps import CONVERGED_TAPS, NO_NEAR_LIGHT, PLAIN_COMPOSITE, invariant_look, own_defaults, screen_steps

CLASSIC_TAPS = (16, 32, 64, 128, 256)
EVEN_TAPS = {"full": (32, 64), "half": (32, 64), "quarter": (48, 96)}
GRADED_TAPS = {"full": (16, 24, 32), "half": (16, 24, 32, 48), "quarter": (24, 32, 48, 64)}
JITTERED_TAPS = {"half": (24, 32), "quarter": (32, 48)}
ACCUMULATED = {"full": ((8, 16),), "half": ((8, 16), (16, 16))}  # (taps, frames) of a held view
POLAR = {"full": ((4, 1), (6, 1)), "half": ((4, 1), (4, 2))}  # (moments, radial cells per output pixel)


def screen_cases(gl: GLPasses, scene: Scene, size) -> tuple[list[Case], dict]:
    """The cases and the looks they converge to ({key: a Case that renders the look})."""
    light_uv = [float(c) for c in scene.light_uv(*size)[0]]
    defaults = own_defaults(gl, "radial_blur")
    divisors = gl.manifest.get_pass("radial_blur").output_divisor[1]  # {"full": 1, "half": 2, "quarter": 4}
    reference_samples = int(gl.manifest.constants["REFERENCE_SAMPLES"])
    sun = {"light_uv": light_uv, "light_radius": scene.from_scene("light_radius", *size, gl.manifest.constants)}
    cases: list[Case] = []
    looks: dict[str, Case] = {}

    def blur_case(method, setting, params, resolution, upsample, look, near_light=False, frames=1):
        divisor = divisors[resolution]
        params = dict(params, rays_resolution=resolution)
        # The composite reads the rays once at full resolution or with one bilinear fetch;
        # depth-aware, four texels and five depths; accumulating, its history once more.
        reads = {"depth_aware": 9, "radial": gl.manifest.defaults("composite")["denoise_taps"]}.get(upsample, 1)
        upsample_taps = (reads if divisor > 1 else 1) + (1 if frames > 1 else 0)
        taps = params["samples"] if params["tap_cutoff"] <= 0 else _taps_taken(dict(params, **sun), reference_samples)
        near_taps = 0.0
        box = near_light_box(dict(gl.manifest.defaults("composite"), **params, **sun, method="screen"), *size, divisor)
        if near_light and box is not None:  # None: the light is off the image, no box is drawn
            (x0, y0), (x1, y1) = box
            near_taps = taps * (x1 - x0) * (y1 - y0) / (size[0] * size[1])
        values = dict(
            params,
            rays_upsample=upsample,
            accumulate="on" if frames > 1 else "off",
            **({} if near_light else NO_NEAR_LIGHT),
        )

        def build(chain, frame=0):
            return screen_steps(gl, chain, scene, size, values, frame)

        return Case(
            "screen",
            method,
            setting,
            taps / divisor**2 + upsample_taps + near_taps,
            build,
            look,
            frames=frames,
            extra={
                "taps_per_ray": taps,
                "resolution": resolution,
                "upsample": upsample,
                "look": look,
                "near_light": near_light,
                "passes": 2,
                "tap_spacing": params["tap_spacing"],
                "tap_placement": params["tap_placement"],
            },
            values=dict(values, method="screen"),
        )

    def look_case(key, params):
        looks[key] = Case(
            "screen",
            "reference",
            key,
            CONVERGED_TAPS,
            lambda chain, frame=0, p=params: screen_steps(gl, chain, scene, size, dict(p, **PLAIN_COMPOSITE)),
            key,
        )

    # GPU Gems classic: its look at N taps is an invariant blur with rescaled values.
    look_case("project look", invariant_look(gl))
    for taps in CLASSIC_TAPS:
        ratio = taps / reference_samples
        # At REFERENCE_SAMPLES taps classic has the project's own look: one reference.
        key = "project look" if taps == reference_samples else f"classic look, {taps} taps"
        if key not in looks:
            look_case(key, invariant_look(gl, weight=defaults["weight"] * ratio, decay=defaults["decay"] ** ratio))
        classic = dict(defaults, mode="classic", samples=taps, tap_cutoff=0.0)
        for resolution in divisors:
            for upsample in ("bilinear",) if resolution == "full" else ("bilinear", "depth_aware"):
                setting = f"{taps} taps, {resolution}" + ("" if resolution == "full" else f", {upsample}")
                cases.append(blur_case("classic (GPU Gems)", setting, classic, resolution, upsample, key))

    # The project's: the invariant blur (the defaults' look); at reduced resolution with
    # the composite's near-light box, as the site draws it.
    def project(method, tap_counts, upsample="bilinear", **values):
        for resolution, counts in tap_counts.items():
            for item in counts:
                taps, frames = item if isinstance(item, tuple) else (item, 1)
                params = dict(defaults, mode="invariant", samples=taps, **values)
                setting = f"{taps} taps" + (f" x {frames} frames" if frames > 1 else "") + f", {resolution}"
                cases.append(
                    blur_case(
                        method,
                        setting,
                        params,
                        resolution,
                        upsample,
                        "project look",
                        near_light=divisors[resolution] > 1,
                        frames=frames,
                    )
                )

    project("project: even midpoint taps", EVEN_TAPS, tap_spacing="uniform", tap_placement="middle")
    project("project: graded taps", GRADED_TAPS, tap_spacing="graded", tap_placement="middle")
    project("project: graded jittered taps", JITTERED_TAPS, tap_spacing="graded", tap_placement="jittered")
    project(
        "project: graded jittered taps, radial denoise",
        JITTERED_TAPS,
        upsample="radial",
        tap_spacing="graded",
        tap_placement="jittered",
    )
    project("project: graded jittered taps, accumulated", ACCUMULATED, tap_spacing="graded", tap_placement="jittered")

    for resolution, settings in POLAR.items():
        for moments, cells in settings:
            cases.append(
                _polar_case(
                    gl,
                    scene,
                    size,
                    dict(defaults, mode="invariant"),
                    sun,
                    resolution,
                    divisors[resolution],
                    moments,
                    cells,
                    reference_samples,
                )
            )

    cases.append(
        threejs_case(
            gl,
            scene,
            size,
            light_uv,
            THREEJS_TAPS,
            (4, 4, 4),
            "three.js legacy (3 x 6 taps)",
            "3 x 6 taps, quarter",
            "three.js look",
        )
    )
    looks["three.js look"] = threejs_case(
        gl, scene, size, light_uv, PEER_CONVERGED_TAPS, (1, 1, 1), "reference", "three.js look", "three.js look"
    )
    cases.append(
        unreal_case(
            gl,
            scene,
            size,
            light_uv,
            UNREAL_TAPS,
            2,
            "Unreal light shafts (3 x 12 taps)",
            "3 x 12 taps, half",
            "Unreal look",
        )
    )
    looks["Unreal look"] = unreal_case(
        gl, scene, size, light_uv, PEER_CONVERGED_TAPS, 1, "reference", "Unreal look", "Unreal look"
    )

    ratio = PMNDRS["samples"] / reference_samples
    look_case(
        "pmndrs look",
        invariant_look(
            gl,
            density=PMNDRS["density"],
            exposure=PMNDRS["exposure"],
            weight=PMNDRS["weight"] * ratio,
            decay=PMNDRS["decay"] ** ratio,
        ),
    )
    cases.append(pmndrs_case(gl, scene, size, defaults, sun))
    return cases, looks


def _taps_taken(params: dict, reference_samples: int) -> int:
    from ..reference.radial_blur import tap_weight_and_decay, taps_to_take

    return taps_to_take(params, tap_weight_and_decay(params, reference_samples)[1])


def _polar_case(
    gl: GLPasses,
    scene: Scene,
    size,
    blur: dict,
    sun: dict,
    resolution: str,
    divisor: int,
    moments: int,
    cells_per_pixel: float,
    reference_samples: int,
) -> Case:
    plan = polar_plan(size, divisor, dict(blur, **sun), reference_samples, moments, cells_per_pixel)
    near_light = divisor > 1
    box = (
        near_light_box(dict(gl.manifest.defaults("composite"), **blur, **sun, method="screen"), *size, divisor)
        if near_light
        else None
    )
    near_taps = 0.0
    if box is not None:
        (x0, y0), (x1, y1) = box
        near_taps = blur["samples"] * (x1 - x0) * (y1 - y0) / (size[0] * size[1])
    # The composite of the polar rays, with the near-light box made by the blur's values
    # at reduced resolution, as the project's other methods there.
    values = dict(
        blur,
        rays_resolution=resolution,
        rays_upsample="bilinear",
        accumulate="off",
        **({} if near_light else NO_NEAR_LIGHT),
    )

    def build(chain, frame=0):
        return polar_steps(chain, plan, out="polar_rays") + screen_steps(
            gl, chain, scene, size, values, frame, rays="polar_rays"
        )

    per_pixel = plan.fetches() / (size[0] * size[1]) + 1 + near_taps
    cells = "" if cells_per_pixel == 1 else f", {cells_per_pixel:g} cells per pixel"
    return Case(
        "screen",
        "project: polar integral",
        f"{moments} moments{cells}, {resolution}",
        per_pixel,
        build,
        "project look",
        extra={
            "resolution": resolution,
            "upsample": "bilinear",
            "look": "project look",
            "near_light": near_light,
            "passes": len(POLAR_PASSES) + 1,
            "moments": moments,
            "polar_grid": f"{plan.cells} x {plan.rows}",
        },
    )
