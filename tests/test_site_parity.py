"""The browser runs the same passes as the harness, read back from float render targets
in Chromium against moderngl: the radial blur and the composite on the same input
images (through ANGLE on Mesa, the harness's own driver, bit-identical; on SwiftShader
within SWIFTSHADER_RELATIVE of the peak), and every other stage from the site's whole
pipeline on a scene (the rays at reduced resolution, the froxel grid, the scene's
passes, both shadow maps, the per-pixel fog, its upsample, its temporal pass and the
display step), each within a bound measured in tests/thresholds.py."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest
from site_page import goto_pass_lab
from support.scenes import SCENE_FILES, scene_file, shipped_scene
from synthetic import ODD_SIZE, hdr_noise
from thresholds import (
    ROWS_TIE_FRACTION,
    SITE_EPIPOLAR_RELATIVE,
    SITE_FRAME_RAYS_RELATIVE,
    SITE_FROXEL_RELATIVE,
    SITE_RAYS_UPSAMPLE_RELATIVE,
    SITE_SPANS_RELATIVE,
    SITE_STAGE_RELATIVE,
)

from py_reference import frame_loop, image_pass
from py_reference.scene_file import load_scene

# The bound for SwiftShader, whose sampler and arithmetic are its own. Measured
# here: worst 4.7e-6 of peak (invariant, evenly spaced, 200 taps, light outside the
# frame, HDR noise); composite exact. The blur at half and quarter resolution: worst
# 2.6e-6 of the rays' peak (window_wall, half).
SWIFTSHADER_RELATIVE = 1e-5
# Graded taps place each tap with exp, log and their series (lib/expm1.glsl,
# lib/log1p.glsl), whose float32 results differ between SwiftShader and llvmpipe by an
# ulp or two: a tap 500 pixels along its ray moves by about 5e-4 of a texel, and on HDR
# noise, whose texels jump by their whole value, the sum moves with it. Measured: worst
# 5.3e-5 of peak (HDR noise, 200 taps, light outside the frame, density 1.2); 1.7e-5 on
# the scene's occlusion map.
SWIFTSHADER_GRADED_RELATIVE = 1e-4

CASES = [
    ("radial_blur", {"mode": "classic", "samples": 64}),
    ("radial_blur", {"mode": "invariant", "samples": 200, "light_uv": [-0.4, 1.3], "density": 1.2}),
    (
        "radial_blur",
        {"mode": "invariant", "samples": 200, "light_uv": [-0.4, 1.3], "density": 1.2, "tap_spacing": "uniform"},
    ),
    ("radial_blur", {"mode": "invariant", "samples": 16, "light_uv": [0.7, 0.2], "decay": 0.9}),
    (
        "radial_blur",
        {
            "mode": "invariant",
            "samples": 32,
            "light_uv": [0.45, 0.6],
            "light_radius": 0.03,
            "tap_placement": "jittered",
            "frame": 5,
        },
    ),
    ("composite", {"rays_resolution": "full"}),
    # Half-resolution rays, upsampled, and the near-light box made again at full resolution
    # around light_uv from the occlusion map (the composite's near_light program).
    ("composite", {"rays_resolution": "half", "light_uv": [0.43, 0.61], "near_light_radius": 0.1}),
]


def fog_apart(site: np.ndarray, harness: np.ndarray) -> float:
    """How far the site's fog is from the harness's: its light against the light's peak and
    its alpha, the density integrated along the ray (metres), against the alpha's peak."""
    parts = (slice(0, 3), slice(3, 4))
    return max(
        float(np.abs(site[..., p] - harness[..., p]).max()) / max(float(np.abs(harness[..., p]).max()), 1e-30)
        for p in parts
    )


def encode(image: np.ndarray) -> dict:
    rows_up = np.ascontiguousarray(np.flipud(image), dtype="<f4")  # GL order, bottom row first
    return {"width": image.shape[1], "height": image.shape[0], "data": base64.b64encode(rows_up.tobytes()).decode()}


def decode(result: dict) -> np.ndarray:
    data = np.frombuffer(base64.b64decode(result["data"]), dtype="<f4")
    return np.flipud(data.reshape(result["height"], result["width"], 4))


@pytest.fixture(scope="module")
def inputs(gl):
    scene = shipped_scene("window_wall")
    slots = frame_loop.render_slots(gl, scene, ODD_SIZE, "composite", {"rays_resolution": "full"})
    half = frame_loop.render_slots(gl, scene, ODD_SIZE, "rays", {"rays_resolution": "half"})["rays"]
    half_size = half.shape[1::-1]
    return {
        "occlusion": slots["occlusion"],
        "scene": slots["scene"],
        "rays": slots["rays"],
        "noise": hdr_noise(5, peak=30.0),
        "rays_half": half,
        "noise_half": hdr_noise(6, size=half_size, peak=30.0),
    }


@pytest.mark.parametrize("backend", ["mesa", "swiftshader"])
def test_browser_output_matches_the_harness(launch, site_origin, gl, inputs, backend):
    browser = launch(backend)
    page = browser.new_page()
    messages = []
    page.on("console", lambda m: messages.append(m.text) if m.type == "error" else None)
    goto_pass_lab(page, site_origin)
    info = page.evaluate("passLab.info()")
    assert info["webgl2"] and info["floatTargets"], info
    if backend == "mesa":
        assert "llvmpipe" in info["renderer"].lower(), f"ANGLE did not reach Mesa: {info['renderer']}"
    for occlusion_name in ("occlusion", "noise"):
        for pass_name, overrides in CASES:
            if pass_name == "composite":
                half = overrides["rays_resolution"] == "half"
                rays = {
                    ("occlusion", False): "rays",
                    ("noise", False): "noise",
                    ("occlusion", True): "rays_half",
                    ("noise", True): "noise_half",
                }[occlusion_name, half]
                images = {"scene": inputs["scene"], "rays": inputs[rays], "occlusion": inputs[occlusion_name]}
            else:
                images = {"occlusion": inputs[occlusion_name]}
            params = dict(gl.manifest.defaults(pass_name), **overrides)
            browser_out = decode(
                page.evaluate(
                    "([p, i, v]) => passLab.run(p, i, v)",
                    [pass_name, {k: encode(v) for k, v in images.items()}, params],
                )
            )
            harness_out = image_pass.run_image_pass(gl, pass_name, images, params)
            name = f"{backend}/{pass_name}/{occlusion_name}/{overrides}"
            peak = float(np.abs(harness_out[..., :3]).max())
            assert peak > 0 and harness_out[..., :3].max() > harness_out[..., :3].min(), f"{name}: trivial output"
            if backend == "mesa":
                assert np.array_equal(browser_out, harness_out), (
                    f"{name}: not bit-identical, max difference "
                    f"{np.abs(browser_out - harness_out).max() / peak:.3g} of peak"
                )
            else:
                error = float(np.abs(browser_out - harness_out)[..., :3].max()) / peak
                print(f"{name}: {error:.3g} of peak")
                graded = (
                    pass_name == "radial_blur" and params["mode"] == "invariant" and params["tap_spacing"] == "graded"
                )
                bound = SWIFTSHADER_GRADED_RELATIVE if graded else SWIFTSHADER_RELATIVE
                assert error <= bound, f"{name}: {error:.3g} of peak apart"
    assert messages == []
    page.close()


def test_half_float_targets_hold_the_demos_hdr_values(chromium, site_origin, gl, inputs):
    """Where a context cannot filter float32 the site's targets are half float (largest
    value 65504). At the brightest settings the sliders allow on a scene's occlusion map
    (sun radiance 20), the blur still fits and agrees with the float32 harness to half
    precision: 2^-11 relative per stored value, in and out, so 2e-3 of peak."""
    page = goto_pass_lab(chromium.new_page(), site_origin)
    image = inputs["occlusion"]
    params = dict(
        gl.manifest.defaults("radial_blur"),
        mode="classic",
        samples=64,
        decay=1.0,
        weight=4.0,
        exposure=4.0,
        density=1.0,
        light_uv=[0.5, 0.55],
    )
    browser_out = decode(
        page.evaluate(
            "([p, i, v]) => passLab.run(p, i, v, {half: true})", ["radial_blur", {"occlusion": encode(image)}, params]
        )
    )
    harness_out = image_pass.run_image_pass(gl, "radial_blur", {"occlusion": image}, params)
    assert np.isfinite(browser_out).all(), "half float overflowed"
    peak = float(np.abs(harness_out[..., :3]).max())
    assert 1000 < peak < 65504, peak
    assert float(np.abs(browser_out - harness_out)[..., :3].max()) <= 2e-3 * peak
    page.close()


# -- rays at half and quarter resolution -------------------------------------------------
REDUCED = [(resolution, upsample) for resolution in ("half", "quarter") for upsample in ("bilinear", "depth_aware")]


def run_in_browser(page, pass_name, images, params) -> np.ndarray:
    return decode(
        page.evaluate(
            "([p, i, v]) => passLab.run(p, i, v)",
            [pass_name, {k: encode(np.asarray(v)) for k, v in images.items()}, params],
        )
    )


def reduced_settings(resolution, upsample) -> dict:
    return {"rays_resolution": resolution, "rays_upsample": upsample}


@pytest.mark.parametrize("backend", ["mesa", "swiftshader"])
def test_reduced_resolution_rays_match_the_harness(launch, site_origin, gl, backend):
    """The blur at half and quarter resolution (ODD_SIZE divides by neither, so the last
    block is partial) and the composite's bilinear and depth-aware upsample of it, in the
    browser on the harness's own input images, against the harness: bit-identical through
    ANGLE on Mesa, within SWIFTSHADER_RELATIVE (blur) and SITE_RAYS_UPSAMPLE_RELATIVE
    (composite) of the rays' peak on SwiftShader."""
    page = launch(backend).new_page()
    messages = []
    page.on("console", lambda m: messages.append(m.text) if m.type == "error" else None)
    goto_pass_lab(page, site_origin)
    for file in SCENE_FILES:
        scene = load_scene(file)
        uv, _ = scene.light_uv(*ODD_SIZE)
        for resolution, upsample in REDUCED:
            settings = reduced_settings(resolution, upsample)
            slots = frame_loop.render_slots(gl, scene, ODD_SIZE, "composite", settings)
            name = f"{backend}/{file.stem}/{resolution}/{upsample}"
            rays_peak = float(slots["rays"][..., :3].max())
            assert rays_peak > 0, f"{name}: no rays"
            blur_params = dict(
                gl.manifest.defaults("radial_blur"),
                rays_resolution=resolution,
                light_uv=[float(uv[0]), float(uv[1])],
                light_radius=scene.from_scene("light_radius", *ODD_SIZE, gl.manifest.constants),
            )
            rays = run_in_browser(page, "radial_blur", {"occlusion": slots["occlusion"]}, blur_params)
            assert rays.shape == slots["rays"].shape, (
                f"{name}: rays of {rays.shape[1::-1]}, not {slots['rays'].shape[1::-1]}"
            )
            images = {k: slots[k] for k in ("scene", "rays", "depth", "occlusion") if k in slots}
            assert ("depth" in images) == (upsample == "depth_aware"), f"{name}: depth drawn for the bilinear upsample"
            composite_params = dict(
                gl.manifest.defaults("composite"),
                rays_upsample=upsample,
                rays_resolution=resolution,
                light_uv=blur_params["light_uv"],
                light_radius=blur_params["light_radius"],
            )
            composite = run_in_browser(page, "composite", images, composite_params)
            assert composite.shape == slots["composite"].shape, f"{name}: composite not at full size"
            if backend == "mesa":
                assert np.array_equal(rays, slots["rays"]), f"{name}: rays not bit-identical"
                assert np.array_equal(composite, slots["composite"]), f"{name}: composite not bit-identical"
            else:
                blur_error = float(np.abs(rays - slots["rays"])[..., :3].max()) / rays_peak
                upsample_error = float(np.abs(composite - slots["composite"])[..., :3].max()) / rays_peak
                print(f"{name}: blur {blur_error:.3g}, composite {upsample_error:.3g} of the rays' peak")
                assert blur_error <= SWIFTSHADER_RELATIVE, f"{name}: blur {blur_error:.3g} of the rays' peak apart"
                assert upsample_error <= SITE_RAYS_UPSAMPLE_RELATIVE, f"{name}: composite {upsample_error:.3g} apart"
    assert messages == []
    page.close()


def site_frame(page, raw, stage, settings):
    result = page.evaluate(
        "([s, stage, v, o]) => passLab.frame(s, stage, v, o)",
        [raw, stage, settings, {"width": ODD_SIZE[0], "height": ODD_SIZE[1]}],
    )
    return result["ran"], decode(result["image"])


def test_the_pipeline_makes_reduced_resolution_rays_as_the_harness(launch, site_origin, gl, tmp_path):
    """The site's own pipeline (passLab.frame), through ANGLE on Mesa, whose rasteriser is
    the harness's: the rays target is ceil(W/d) x ceil(H/d), the depth pass runs only for
    the depth-aware upsample (the harness's passes, in its order), and the composite it
    draws is the harness's to within SITE_FRAME_RAYS_RELATIVE of the rays' peak, which a
    rays texture read with nearest filtering would miss by 0.3 of it. (SwiftShader's rasteriser
    puts some silhouette pixels elsewhere, which differ by a whole edge step whatever the
    rays' resolution: the passes on the same inputs are compared above.)"""
    from test_skipping import Recording

    page = goto_pass_lab(launch("mesa").new_page(), site_origin)
    wall = scene_file("window_wall")
    raw = json.loads(wall.read_text())
    scene = load_scene(wall)
    for resolution, upsample in REDUCED:
        settings = reduced_settings(resolution, upsample)
        name = f"{resolution}/{upsample}"
        recording = Recording(gl)
        slots = frame_loop.render_slots(recording, scene, ODD_SIZE, "composite", settings)
        _, rays = site_frame(page, raw, "rays", settings)
        assert rays.shape == slots["rays"].shape, (
            f"{name}: rays of {rays.shape[1::-1]}, not {slots['rays'].shape[1::-1]}"
        )
        ran, composite = site_frame(page, raw, "composite", settings)
        assert ran == recording.ran, f"{name}: the site ran {ran}, the harness {recording.ran}"
        error = float(np.abs(composite - slots["composite"])[..., :3].max()) / float(slots["rays"][..., :3].max())
        print(f"{name}: the pipeline's composite {error:.3g} of the rays' peak from the harness's")
        assert error <= SITE_FRAME_RAYS_RELATIVE, f"{name}: {error:.3g} of the rays' peak apart"
    page.close()


FROXEL = {"integration": "froxel", "froxel_width": 40, "froxel_height": 24, "froxel_slices": 30, "method": "volumetric"}


def test_the_pipeline_draws_the_froxel_grid_as_the_harness(launch, site_origin, gl):
    """The site's pipeline (passLab.frame) through ANGLE on Mesa draws a froxel grid's
    fog with the harness's passes, in its order (the slice sweep, the lookup, no upsample
    and no per-pixel history), and the harness's picture; the measured difference is in
    the message."""
    from test_skipping import Recording

    page = goto_pass_lab(launch("mesa").new_page(), site_origin)
    wall = scene_file("window_wall")
    raw = json.loads(wall.read_text())
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, load_scene(wall), ODD_SIZE, "composite", FROXEL)
    ran, composite = site_frame(page, raw, "composite", FROXEL)
    assert ran == recording.ran, f"the site ran {ran}, the harness {recording.ran}"
    assert "froxel_integrate" in ran and "temporal" not in ran and "volumetric_upsample" not in ran
    _, fog = site_frame(page, raw, "volumetric", FROXEL)
    error = fog_apart(fog, slots["volumetric"])
    print(f"froxel fog: the pipeline's {error:.3g} of the peak from the harness's")
    assert error <= SITE_FROXEL_RELATIVE, f"{error:.3g} of the peak apart"
    assert np.abs(composite - slots["composite"]).max() <= SITE_FROXEL_RELATIVE * float(slots["composite"].max())
    page.close()


SUN_IN_SPANS = {
    # The walk through the sun's shadow map, the spot marched, on a grid of rays at half
    # resolution (auto chooses full at this small size, where no march_depth is drawn).
    "spans": (
        {"integration": "spans", "resolution": "half"},
        ("sun_shadow", "sun_shadow_tiles", "march_depth"),
        SITE_SPANS_RELATIVE,
    ),
    # The same at samples along the sun's epipolar lines, unwarped (no march_depth).
    "epipolar": (
        {"integration": "epipolar", "resolution": "third", "epipolar_slice_gap": 6.0},
        ("sun_shadow_tiles", "sun_shadow_rows", "volumetric_upsample"),
        SITE_EPIPOLAR_RELATIVE,
    ),
}


@pytest.mark.parametrize("integration", list(SUN_IN_SPANS))
def test_the_pipeline_draws_the_sun_in_spans_as_the_harness(launch, site_origin, gl, integration):
    """The site's pipeline draws the fog with the sun in spans, on a grid or at epipolar
    samples, with the harness's passes and the harness's picture."""
    from test_skipping import Recording

    values, drawn, bound = SUN_IN_SPANS[integration]
    page = goto_pass_lab(launch("mesa").new_page(), site_origin)
    wall = scene_file("window_wall")
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, load_scene(wall), ODD_SIZE, "volumetric", values)
    ran, fog = site_frame(page, json.loads(wall.read_text()), "volumetric", values)
    assert ran == recording.ran, f"the site ran {ran}, the harness {recording.ran}"
    assert set(drawn) <= set(ran) and "froxel_integrate" not in ran
    assert ("march_depth" in ran) == (integration == "spans")
    error = fog_apart(fog, slots["volumetric"])
    print(f"{integration} fog: the pipeline's {error:.3g} of the peak from the harness's")
    assert error <= bound, f"{error:.3g} of the peak apart"
    page.close()


def test_a_grid_larger_than_the_device_allows_is_refused_with_what_fits(chromium, site_origin):
    """Planned as for a device whose largest texture is 2048 (WebGL2's minimum), a grid
    whose atlas needs 4096 is not drawn: one message, naming the grids that fit."""
    page = goto_pass_lab(chromium.new_page(), site_origin)
    raw = json.loads(scene_file("window_wall").read_text())
    big = dict(FROXEL, froxel_width=256, froxel_height=144, froxel_slices=256)
    with pytest.raises(Exception) as error:
        page.evaluate(
            "([s, v]) => passLab.frame(s, 'volumetric', v, {width: 64, height: 36, maxTextureSize: 2048})", [raw, big]
        )
    assert "256x144x256 needs a 4096x2304 texture atlas" in str(error.value)
    assert "froxel_slices 64 at 256x144 or 128x72 columns at 256 slices" in str(error.value)
    page.close()


STAGES = [
    "scene",
    "occlusion",
    "depth",
    "sun_shadow",
    "sun_shadow_tiles",
    "sun_shadow_rows",
    "spot_shadow",
    "volumetric_raw",
    "volumetric_frame",
    "volumetric",
]


def test_the_pipeline_draws_every_stage_as_the_harness(launch, site_origin, gl):
    """Every stage the tests above do not cover, from the site's pipeline through ANGLE on
    Mesa against render_sequence: the scene's passes and both shadow maps, the per-pixel
    fog, its upsample and its temporal pass (the second of two frames of a held view, so
    that it blends a history), and the display step with each tone map; the bounds and
    their measurements are in SITE_STAGE_RELATIVE."""
    from test_skipping import Recording

    page = goto_pass_lab(launch("mesa").new_page(), site_origin)
    wall = scene_file("window_wall")  # the scene with a spot light
    raw = json.loads(wall.read_text())
    scene = load_scene(wall)
    measured = {}
    for stage in STAGES:
        # The march (the spans' parity is the test above's); the history is off by default,
        # on, the second frame blends one.
        settings = {"integration": "per_pixel"} if stage.startswith("volumetric") else {}
        if stage == "sun_shadow_rows":  # drawn for the march at epipolar samples only
            settings = {"integration": "epipolar", "resolution": "third", "epipolar_slice_gap": 6.0}
        if stage == "volumetric":
            settings["temporal"] = "on"
        recording = Recording(gl)
        frames = frame_loop.render_sequence(recording, [scene, scene], ODD_SIZE, stage, settings)
        page.evaluate("([s, o]) => passLab.open(s, o)", [raw, {"width": ODD_SIZE[0], "height": ODD_SIZE[1]}])
        page.evaluate("([stage, v]) => passLab.step(stage, v)", [stage, settings])
        second = page.evaluate("([stage, v]) => passLab.step(stage, v)", [stage, settings])
        page.evaluate("passLab.close()")
        harness, site = frames[1][stage], decode(second["image"])
        assert site.shape == harness.shape, f"{stage}: {site.shape} against {harness.shape}"
        empty = harness == gl.manifest.constants["SHADOW_TILE_EMPTY"]
        if stage == "sun_shadow_rows":
            # A row's texel is one of the map's, picked by a floor of the line, which may fall
            # the other way where a line passes within rounding of a texel's edge: the share
            # of texels off by more than the map's own bound (an empty one against a depth
            # among them) is the measure.
            scale = float(np.abs(np.where(empty, 0.0, harness)).max())
            off = (np.abs(site - harness) > SITE_STAGE_RELATIVE["sun_shadow"] * scale).any(axis=-1)
            measured[stage] = float(off.mean())
            assert measured[stage] <= ROWS_TIE_FRACTION, f"{stage}: {measured[stage]:.2e} of the texels apart"
            continue
        if stage == "sun_shadow_tiles":
            # A tile with nothing in it holds SHADOW_TILE_EMPTY (1e30), in both or neither;
            # the rest are depths, measured against the farthest of them.
            np.testing.assert_array_equal(site == gl.manifest.constants["SHADOW_TILE_EMPTY"], empty)
            harness, site = np.where(empty, 0.0, harness), np.where(empty, 0.0, site)
        peak = float(np.abs(harness).max())
        assert peak > 0, f"{stage}: the harness's image is black"
        fog = stage.startswith("volumetric")  # light and density integral, each against its own peak
        measured[stage] = fog_apart(site, harness) if fog else float(np.abs(site - harness).max()) / peak
        if stage == "volumetric":
            assert not np.array_equal(frames[0][stage], harness), "the second frame blended no history"
    # The display step (each tone map, sRGB) on the harness's HDR composite.
    image = frame_loop.render(gl, scene, ODD_SIZE, "composite", {"method": "both"})
    for tonemap in gl.manifest.params["tonemap"].options:
        params = dict(gl.manifest.defaults(gl.manifest.display_pass), tonemap=tonemap)
        harness = frame_loop.display(gl, image, {"tonemap": tonemap})
        site = run_in_browser(page, gl.manifest.display_pass, {"image": image}, params)
        measured[f"display/{tonemap}"] = float(np.abs(site - harness).max()) / float(np.abs(harness).max())
    print({k: f"{v:.3g}" for k, v in measured.items()})
    for stage, error in measured.items():
        if stage == "sun_shadow_rows":
            continue  # its share of texels apart, held above
        bound = SITE_STAGE_RELATIVE[stage.split("/")[0]]
        assert error <= bound, f"{stage}: {error:.3g} of the peak apart, more than {bound:.3g}"
    page.close()


def test_a_history_handed_on_by_an_identity_survives_the_next_frame(launch, site_origin, gl):
    """With the blend off the temporal pass draws nothing and hands on the fog's own
    target as the frame's output, which the next frame reads as its history. Turned on
    again, the next frame must blend the previous frame's fog, not its own that it has
    just drawn into that target: the site against frame_loop with that history."""
    page = goto_pass_lab(launch("mesa").new_page(), site_origin)
    wall = scene_file("window_wall")
    scene = load_scene(wall)
    values = {"resolution": "full"}
    first = frame_loop.render_frame(gl, scene, ODD_SIZE, "volumetric", dict(values, temporal="off", frame=0))
    second = frame_loop.render_frame(
        gl, scene, ODD_SIZE, "volumetric", dict(values, temporal="on", frame=1), previous=first
    ).slots
    page.evaluate(
        "([s, o]) => passLab.open(s, o)",
        [json.loads(wall.read_text()), {"width": ODD_SIZE[0], "height": ODD_SIZE[1]}],
    )
    page.evaluate("(v) => passLab.step('volumetric', v)", dict(values, temporal="off"))
    site = decode(page.evaluate("(v) => passLab.step('volumetric', v)", dict(values, temporal="on"))["image"])
    page.evaluate("passLab.close()")
    page.close()
    harness = second["volumetric"]
    assert not np.array_equal(harness, second["volumetric_frame"]), "the harness blended no history"
    error = fog_apart(site, harness)
    assert error <= SITE_STAGE_RELATIVE["volumetric"], f"{error:.3g} of the peak apart"
