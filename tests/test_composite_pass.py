"""Composite pass: scene + rays, per pixel, in linear HDR."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from image_checks import assert_informative
from synthetic import ODD_SIZE, hdr_noise
from thresholds import COMPOSITE_FOG_RELATIVE, COMPOSITE_RELATIVE, RADIAL_BLUR_RELATIVE, RAYS_UPSAMPLE_RELATIVE

from py_reference import frame_loop, image_pass
from py_reference.reference.composite import near_light_mask
from py_reference.sizes import reduced


def params_of(gl, **overrides):
    """The composite's values; rays made at full resolution unless told otherwise (the
    synthetic inputs here are full-size rays)."""
    return dict(gl.manifest.defaults("composite"), **dict({"rays_resolution": "full"}, **overrides))


COLOURED_FOG = {"sigma_s": [0.02, 0.05, 0.1], "sigma_a": [0.01, 0.0, 0.03]}  # 1/m, bluer with depth


def fog_of_depths(seed: int, size=ODD_SIZE, most: float = 60.0) -> np.ndarray:
    """A fog image: HDR noise in-scattered, and in alpha the density integrated along each
    ray, D, spread over [0, most] metres at ground density."""
    fog = hdr_noise(seed, size, peak=1.0)
    fog[..., 3] = np.random.default_rng(seed + 100).random(fog.shape[:2]) * most
    return fog


def test_shader_adds_exactly_on_hdr_noise(gl, ref):
    fog = fog_of_depths(4)
    for method in ("screen", "volumetric", "both"):
        inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2), "volumetric": fog}
        params = params_of(gl, method=method, **COLOURED_FOG)
        shader = image_pass.run_image_pass(gl, "composite", inputs, params)
        expected = image_pass.run_image_pass(ref, "composite", inputs, params)
        assert_informative(expected, "composite")
        # One exp (of up to |x| = 8), one multiply-add and one add.
        relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
        assert relative.max() <= COMPOSITE_FOG_RELATIVE, (method, relative.max())


def test_coloured_fog_tints_what_lies_behind_it(gl, ref):
    """Issue 22, Done-when "coloured fog": a white scene behind fog whose extinction differs
    per channel, nothing scattered in. Each channel keeps exp(-(sigma_s + sigma_a) D) of the
    white (index.html#eq-behind: the fog pass's alpha is D, the density integrated along the
    ray, the article's M), so the scene
    behind turns the colour of the least extinguished channel, here red, as the reference
    and the closed form say; the channel mean the composite used before dimmed it grey."""
    width, height = 64, 32
    fog = np.zeros((height, width, 4), np.float32)
    fog[..., 3] = np.linspace(0.0, 60.0, width)[None, :]  # D from 0 to 60 m across the image
    white = np.ones((height, width, 4), np.float32)
    params = params_of(gl, method="volumetric", **COLOURED_FOG)
    inputs = {"scene": white, "rays": np.zeros_like(white), "volumetric": fog}
    shader = image_pass.run_image_pass(gl, "composite", inputs, params)[..., :3].astype(np.float64)
    expected = image_pass.run_image_pass(ref, "composite", inputs, params)[..., :3]
    closed = np.exp(-np.add(COLOURED_FOG["sigma_s"], COLOURED_FOG["sigma_a"]) * fog[..., 3:4].astype(np.float64))
    np.testing.assert_allclose(shader, expected, rtol=COMPOSITE_FOG_RELATIVE, atol=1e-30)
    np.testing.assert_allclose(shader, closed, rtol=COMPOSITE_FOG_RELATIVE, atol=1e-30)
    far = shader[:, -1]  # 60 m of it: red 0.17, green 0.05, blue 0.0007
    assert (far[:, 0] > 3 * far[:, 1]).all() and (far[:, 1] > 3 * far[:, 2]).all(), far[0]
    assert np.allclose(shader[:, 0], 1.0), "no fog, nothing dimmed"


def test_screen_method_adds_exactly(gl, ref):
    inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2)}
    shader = image_pass.run_image_pass(gl, "composite", inputs, params_of(gl, method="screen"))
    expected = image_pass.run_image_pass(ref, "composite", inputs, params_of(gl, method="screen"))
    assert_informative(expected, "composite")
    relative = np.abs(shader[..., :3] - expected[..., :3]) / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE, relative.max()


def test_shader_matches_reference_on_scenes(gl, ref, scene):
    # Full-resolution rays: each pixel adds its own texel (reduced ones are tested below).
    slots = frame_loop.render_slots(gl, scene, (160, 90), "composite", {"rays_resolution": "full"})
    inputs = {"scene": slots["scene"], "rays": slots["rays"]}
    expected = image_pass.run_image_pass(ref, "composite", inputs, params_of(gl, method="screen"))
    relative = np.abs(slots["composite"] - expected)[..., :3] / np.maximum(np.abs(expected[..., :3]), 1e-30)
    assert relative.max() <= COMPOSITE_RELATIVE
    assert (slots["rays"][..., :3] > 0.01).mean() > 0.05, "the rays add next to nothing"


@pytest.mark.parametrize("resolution", ["half", "quarter"])
@pytest.mark.parametrize("upsample", ["bilinear", "depth_aware", "radial"])
def test_reduced_resolution_rays_are_upsampled_as_the_reference_does(gl, ref, scene, resolution, upsample):
    """Rays blurred at half or quarter resolution (sizes that do not divide evenly, so
    the last block is partial) and upsampled in the composite."""
    size = (157, 91)
    settings = {"rays_resolution": resolution, "rays_upsample": upsample}
    slots = frame_loop.render_slots(gl, scene, size, "composite", settings)
    divisor = {"half": 2, "quarter": 4}[resolution]
    assert slots["rays"].shape[1::-1] == reduced(size, divisor)
    inputs = {k: slots[k] for k in ("scene", "rays", "depth", "occlusion") if k in slots}
    assert ("depth" in inputs) == (upsample == "depth_aware"), "depth is drawn only for the depth-aware upsample"
    params = params_of(gl, rays_upsample=upsample, rays_resolution=resolution, near_light_radius=0.0)
    shader = image_pass.run_image_pass(gl, "composite", inputs, params)  # the upsample alone
    expected = image_pass.run_image_pass(ref, "composite", inputs, params)
    rays_peak = float(slots["rays"][..., :3].max())
    error = np.abs(shader - expected)[..., :3].max() / rays_peak
    assert error <= RAYS_UPSAMPLE_RELATIVE, f"{error:.3g} of the rays' peak"


@pytest.mark.parametrize("upsample", ["bilinear", "depth_aware"])
def test_reduced_resolution_rays_approach_the_full_resolution_ones(gl, scene, upsample):
    """Against rays blurred at full resolution: quarter resolution is further off than half.
    (Depth weights do not help these rays: they run on across silhouettes, so the
    benchmark shows the depth-aware upsample losing to the bilinear one.)"""
    size = (160, 90)
    full = frame_loop.render(gl, scene, size, "composite", {"rays_resolution": "full"})
    errors = []
    for resolution in ("half", "quarter"):
        low = frame_loop.render(
            gl, scene, size, "composite", {"rays_resolution": resolution, "rays_upsample": upsample}
        )
        errors.append(float(np.sqrt(np.mean((low - full)[..., :3] ** 2))))
    assert 0 < errors[0] < errors[1], errors


@pytest.mark.parametrize("resolution", ["half", "quarter"])
def test_near_the_light_the_rays_are_the_full_resolution_ones(gl, ref, scene, resolution):
    """With rays at half or quarter resolution, the box around the light holds exactly
    what full-resolution rays give (the same sum and the same addition: bit for bit),
    the rest exactly the plain upsample; and the NumPy reference agrees in the box within
    the blur's own tolerance."""
    size = (157, 91)
    light = {"light_uv": [0.43, 0.61]}
    slots = frame_loop.render_slots(gl, scene, size, "composite", {"rays_resolution": resolution})
    inputs = {k: slots[k] for k in ("scene", "rays", "occlusion")}
    params = params_of(gl, rays_resolution=resolution, **light)
    patched = image_pass.run_image_pass(gl, "composite", inputs, params)
    plain = image_pass.run_image_pass(gl, "composite", inputs, dict(params, near_light_radius=0.0))
    blur = dict(gl.manifest.defaults("radial_blur"), rays_resolution="full", **light)
    full_rays = image_pass.run_image_pass(gl, "radial_blur", {"occlusion": slots["occlusion"]}, blur)
    with_full = image_pass.run_image_pass(
        gl, "composite", {"scene": slots["scene"], "rays": full_rays}, params_of(gl, **light)
    )
    box = near_light_mask(params, size, gl.manifest.get_pass("radial_blur").output_divisor[1][resolution])
    radius = params["near_light_radius"] * size[1]
    assert box.sum() >= (2 * radius) ** 2 * 0.9, "the box is the light's neighbourhood"
    np.testing.assert_array_equal(patched[box], with_full[box])
    np.testing.assert_array_equal(patched[~box], plain[~box])
    assert np.abs(patched[box] - plain[box]).max() > 0, "the box changed nothing: the test would pass without it"
    expected = image_pass.run_image_pass(ref, "composite", inputs, params)
    peak = float(full_rays[..., :3].max())
    error = np.abs(patched - expected)[..., :3].max() / peak
    assert error <= RADIAL_BLUR_RELATIVE, f"{error:.3g} of the rays' peak"


def test_near_light_box_follows_the_light_and_the_radius(gl):
    from py_reference.reference.composite import near_light_box

    params = params_of(gl, rays_resolution="half", light_uv=[0.5, 0.5], near_light_radius=0.1)
    assert near_light_box(params, 200, 100, 2) == ((90, 40), (110, 60))  # 10 px either side of (100, 50)
    assert near_light_box(dict(params, light_uv=[0.0, 1.0]), 200, 100, 2) == ((0, 90), (10, 100))  # clipped
    assert near_light_box(dict(params, light_uv=[-0.5, 0.5]), 200, 100, 2) is None  # off the image
    assert near_light_box(dict(params, near_light_radius=0.0), 200, 100, 2) is None
    assert near_light_box(params, 200, 100, 1) is None  # full-resolution rays: nothing to make again
    assert near_light_box(dict(params, method="volumetric"), 200, 100, 2) is None


def test_near_light_reduces_the_error_of_reduced_rays(gl, scene):
    """Against the converged full-resolution rays (4096 midpoint taps), the box around the
    light takes away most of quarter resolution's error (the upsample's floor lies on
    the sun's disc; the benchmark's upsample_floors table measures it)."""
    size = (320, 180)
    converged = {"samples": 4096, "tap_cutoff": 0.0}
    reference = frame_loop.render(gl, scene, size, "composite", dict(converged, rays_resolution="full"))
    errors = {}
    for radius in (0.0, 0.05):
        image = frame_loop.render(
            gl, scene, size, "composite", dict(converged, rays_resolution="quarter", near_light_radius=radius)
        )
        errors[radius] = float(np.sqrt(np.mean((image - reference)[..., :3] ** 2)))
    # RMSE with the box over RMSE without, measured at 320x180, quarter resolution: 0.17
    # (colonnade), 0.12 (forest), 0.08 (window_wall); at half 0.07-0.17. A box in the wrong
    # place or of the wrong rays would leave the ratio near 1.
    assert errors[0.05] < 0.3 * errors[0.0], errors


def test_accumulation_matches_reference(gl, ref):
    """With accumulate on, the frame joins the mean of the history's frames, whose count
    is its alpha: a running mean up to accumulate_frames, a moving average past it."""
    for count, frames in ((0.0, 64), (3.0, 64), (70.0, 16)):
        history = hdr_noise(7)
        history[..., 3] = count
        inputs = {"scene": hdr_noise(1), "rays": hdr_noise(2), "composite_history": history}
        params = params_of(gl, accumulate="on", accumulate_frames=frames)
        shader = image_pass.run_image_pass(gl, "composite", inputs, params)
        expected = image_pass.run_image_pass(ref, "composite", inputs, params)
        assert_informative(expected, "accumulated")
        assert (shader[..., 3] == min(count + 1, frames)).all(), "the count in alpha"
        # A mix of two values and the add before it: a few ulps of the larger.
        scale = np.maximum(np.abs(expected[..., :3]), np.abs(history[..., :3]))
        assert (np.abs(shader[..., :3] - expected[..., :3]) <= 4 * COMPOSITE_RELATIVE * scale + 1e-30).all(), count


def test_a_held_view_accumulates_and_a_moved_one_starts_again(gl, scene):
    """Frames of a held view average (jittered taps: the mean of 8 is closer to the
    converged rays than one frame); a frame whose camera moved starts a new mean."""
    size = (96, 54)
    jittered = {"tap_placement": "jittered", "samples": 8, "accumulate": "on"}
    frames = frame_loop.render_sequence(gl, [scene] * 8, size, "composite", jittered)
    assert [float(f["composite"][0, 0, 3]) for f in frames] == [float(n) for n in range(1, 9)]
    converged = frame_loop.render(
        gl,
        scene,
        size,
        "composite",
        {"samples": 4096, "rays_resolution": "full", "tap_spacing": "uniform", "tap_cutoff": 0.0},
    )
    one = float(np.abs(frames[0]["composite"] - converged)[..., :3].mean())
    eight = float(np.abs(frames[-1]["composite"] - converged)[..., :3].mean())
    assert eight < 0.7 * one, f"8 frames {eight:.3g}, one {one:.3g}"
    shots = [scene, dataclasses.replace(scene, camera_position=scene.camera_position + np.array([0.05, 0.0, 0.0]))]
    again = frame_loop.render_sequence(gl, shots, size, "composite", jittered)
    assert float(again[1]["composite"][0, 0, 3]) == 1.0, "a moved camera kept the mean of another view"


def test_radial_upsample_averages_along_the_rays_not_across(gl):
    """Rays constant along each line through the light (a pattern of angle alone, like
    shafts) pass the radial upsample as the bilinear one passes them: it reads along those
    lines. Noise across them is what it averages."""
    size, divisor = (160, 90), 2
    light = [0.4, 0.55]
    low = reduced(size, divisor)
    x, y = np.meshgrid((np.arange(low[0]) + 0.5) * divisor, (np.arange(low[1])[::-1] + 0.5) * divisor)
    angle = np.arctan2(y - light[1] * size[1], x - light[0] * size[0])
    rays = np.ones(low[::-1] + (4,), np.float32)
    rays[..., :3] = (1.0 + np.cos(6 * angle))[..., None]  # six smooth shafts
    black = np.zeros((size[1], size[0], 4), np.float32)
    inputs = {"scene": black, "rays": rays, "occlusion": black}  # no near-light box: radius 0
    common = dict(rays_resolution="half", near_light_radius=0.0, light_uv=light)
    radial = image_pass.run_image_pass(
        gl, "composite", inputs, params_of(gl, rays_upsample="radial", denoise_taps=8, **common)
    )
    bilinear = image_pass.run_image_pass(gl, "composite", inputs, params_of(gl, rays_upsample="bilinear", **common))
    away = (
        np.hypot(
            *np.meshgrid(
                np.arange(size[0]) + 0.5 - light[0] * size[0], np.arange(size[1])[::-1] + 0.5 - light[1] * size[1]
            )
        )
        > 40
    )
    away[:8] = away[-8:] = False  # reads past the border are clamped to it: another pattern there
    away[:, :8] = away[:, -8:] = False
    assert_informative(bilinear, "shafts")
    # Away from the light the pattern is smooth at the texel scale: the two upsamples
    # agree to the bilinear interpolation's own error of a curved pattern (measured 2.2e-3
    # of the pattern's range 2; a mean of 8 reads across the lines, 16 pixels of arc at 40
    # pixels from the light, would lose a fifth of each shaft's contrast: 0.2).
    assert np.abs(radial - bilinear)[..., :3][away].max() < 0.01
