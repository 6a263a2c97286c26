"""Epipolar sampling of the fog (lib/epipolar_lines.glsl; volumetric.frag and
volumetric_upsample.frag under INTEGRATION epipolar): the lines' geometry in float32
against its float64 twin, every sample found again at its own slice and sample, every
pixel between two slices and inside a line's samples; the march at the samples and the
unwarp against their references, with the sun on the screen, off it, behind the camera
and 90 degrees aside; and the frame against the converged march, beside the grid of
rays of the same count."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from glsl_eval import evaluate_glsl
from image_checks import assert_informative
from support.scenes import shipped_scene
from thresholds import (
    EPIPOLAR_LINES_PIXELS,
    EPIPOLAR_OUTLIER_PERCENT,
    EPIPOLAR_RELATIVE,
    EPIPOLAR_UNWARP_RELATIVE,
    VOLUMETRIC_OUTLIER_STEPS,
)

from py_reference import frame_loop, image_pass
from py_reference.reference.epipolar import unwarp_taps
from py_reference.reference.lib import epipolar_lines as el
from py_reference.reference.lib.scene_through_fog import fog_transmittance

SCREEN = (640, 360)
COUNTS = (500, 115)  # a half resolution's rays at 640x360, 4 px apart at the edge: epipolarLayout's
# clip = projection * view * (toSun, 0): where the sun projects, and how.
SUNS = {
    "on the screen": (0.2, -0.1, 0.0, 1.0),
    "off the screen": (3.0, 0.6, 0.0, 1.0),
    "behind the camera": (0.3, 0.2, 0.0, -1.0),  # its opposite point, (-0.3, -0.2), on the screen
    "90 degrees aside": (1.0, 0.5, 0.0, 0.0),  # at infinity: held EPIPOLAR_REACH away
    "nearly aside, behind": (1.0, 0.5, 0.0, -1e-9),
}


def reach(gl) -> float:
    return float(gl.manifest.constants["EPIPOLAR_REACH"])


def glsl_lines(clip) -> str:
    return (
        f"epipolarLines(vec4({', '.join(f'{c:.9g}' for c in clip)}), vec2({SCREEN[0]}.0, {SCREEN[1]}.0), "
        f"ivec2({COUNTS[0]}, {COUNTS[1]}))"
    )


def sample_grid() -> np.ndarray:
    """(slice, sample) pairs over every slice's first, middle and last samples and a spread of the rest."""
    slices = np.unique(np.r_[0, 1, np.linspace(0, COUNTS[0] - 1, 41).astype(int), COUNTS[0] - 1])
    samples = np.unique(np.r_[0, np.linspace(0, COUNTS[1] - 1, 23).astype(int), COUNTS[1] - 1])
    j, i = np.meshgrid(slices, samples, indexing="ij")
    data = np.zeros(j.shape + (4,), np.float32)
    data[..., 0], data[..., 1] = j, i
    return data


@pytest.mark.parametrize("sun", list(SUNS))
def test_the_lines_in_float32_are_their_float64_twins(gl, sun):
    """Each sample's screen position, GLSL against NumPy. The tolerance is float32's: the
    position is the origin plus a distance along a direction of a float32 angle, so its
    error scales with how far the origin is (EPIPOLAR_LINES_PIXELS per pixel of it)."""
    data = sample_grid()
    lines = el.lines(SUNS[sun], SCREEN, *COUNTS, reach(gl))
    expected = el.sample_positions(lines, data[..., 0].astype(int), data[..., 1].astype(int))
    call = f"epipolarSample({glsl_lines(SUNS[sun])}, int(q.x), int(q.y))"
    shader = np.stack([evaluate_glsl(gl, "lib/epipolar_lines.glsl", f"{call}.{c}", data) for c in "xy"], axis=-1)
    scale = float(np.linalg.norm(lines.origin)) + float(np.hypot(*SCREEN))
    assert np.abs(shader - expected).max() <= EPIPOLAR_LINES_PIXELS * scale
    inside = (expected >= 0) & (expected <= np.asarray(SCREEN, float))
    assert inside.all(), "every sample lies on the screen"


@pytest.mark.parametrize("sun", list(SUNS))
def test_every_sample_is_found_at_its_own_coordinates(gl, sun):
    """The unwarp's inverse: a sample's position has its slice's coordinate and its own
    sample coordinate (integers), in float64 to 1e-6; in float32 to the positions' own
    rounding (EPIPOLAR_LINES_PIXELS per pixel of the origin's distance) as a share of the
    border between two slices."""
    data = sample_grid()
    j, i = data[..., 0].astype(int), data[..., 1].astype(int)
    lines = el.lines(SUNS[sun], SCREEN, *COUNTS, reach(gl))
    position = el.sample_positions(lines, j, i)
    np.testing.assert_allclose(el.slice_at(lines, position), j, atol=1e-6)
    enter, leave, _ = el.segment(lines, el.end(lines, j))
    np.testing.assert_allclose(el.sample_at(lines, enter, leave, position), i, atol=1e-6)
    found = f"epipolarSliceAt({glsl_lines(SUNS[sun])}, epipolarSample({glsl_lines(SUNS[sun])}, int(q.x), int(q.y)))"
    shader = evaluate_glsl(gl, "lib/epipolar_lines.glsl", found, data)
    scale = float(np.linalg.norm(lines.origin)) + float(np.hypot(*SCREEN))
    np.testing.assert_allclose(shader, j, atol=EPIPOLAR_LINES_PIXELS * scale * lines.slices / lines.span)


@pytest.mark.parametrize("sun", list(SUNS))
def test_every_pixel_is_unwarped_from_samples_about_it(gl, sun):
    """Off the screen's point the slices share the border the lines leave across: every
    pixel centre's slice coordinate lies within the slices' (half a slice past the
    outermost centres at most); all round it they wrap. And the nearest of a pixel's four
    samples lies within one sample's spacing along the longest line plus one slice's gap
    at the border: the unwarp reads samples about the pixel, never across the screen."""
    lines = el.lines(SUNS[sun], SCREEN, *COUNTS, reach(gl))
    ys, xs = np.mgrid[0 : SCREEN[1], 0 : SCREEN[0]]
    position = np.stack([xs + 0.5, ys + 0.5], axis=-1)
    slice_ = el.slice_at(lines, position)
    assert (slice_ >= -0.5 - 1e-9).all() and (slice_ <= lines.slices - 0.5 + 1e-9).all()
    enter, leave, _ = el.segment(lines, el.end(lines, np.arange(lines.slices)))
    bound = (leave - enter).max() / lines.samples + lines.span / lines.slices
    taps = unwarp_taps(lines, position)
    nearest = np.min([np.linalg.norm(el.sample_positions(lines, j, i) - position, axis=-1) for j, i, _ in taps], axis=0)
    assert nearest.max() <= bound, f"a pixel {nearest.max():.3g} px from its nearest sample (bound {bound:.3g})"


def test_the_layout_takes_the_slices_from_the_gap_and_shares_the_target():
    assert el.layout((640, 360), (320, 180), 4.0) == (500, 115)
    assert el.layout((640, 360), (160, 90), 8.0) == (250, 57)
    assert el.layout((8, 4), (4, 2), 0.5) == (8, 1)  # more slices than texels: one sample each


SIZE = (97, 55)  # odd: the target's last texels are partly unused
FOG_SLOTS = ("depth", "sun_shadow", "sun_shadow_tiles", "sun_shadow_rows", "spot_shadow")


def turned(scene, sun: str):
    """The scene with its sun moved: behind the camera, or at right angles to its view."""
    world = scene.camera_to_world()[:3, :3]
    right, forward = world[:, 0], -world[:, 2]
    direction = {"behind the camera": -forward + 0.4 * np.array([0.0, 1.0, 0.0]), "90 degrees aside": right}[sun]
    if sun == "90 degrees aside":
        direction = direction + np.array([0.0, 1e-7, 0.0])  # above the horizon, in the camera plane
    return dataclasses.replace(scene, sun_direction=direction / np.linalg.norm(direction))


CONFIGS = {
    "colonnade, half": ("colonnade", None, {"resolution": "half"}),
    "window wall, third, spot marched": ("window_wall", None, {"resolution": "third", "epipolar_slice_gap": 6.0}),
    "forest, quarter": ("forest", None, {"resolution": "quarter", "epipolar_slice_gap": 8.0}),
    "colonnade, sun behind the camera": ("colonnade", "behind the camera", {}),
    "colonnade, sun 90 degrees aside": ("colonnade", "90 degrees aside", {}),
    "colonnade, full resolution's rays, steps view": ("colonnade", None, {"resolution": "full", "march_view": "steps"}),
}


@pytest.mark.parametrize("config", list(CONFIGS))
def test_the_march_at_the_samples_and_the_unwarp_match_their_references(gl, ref, config):
    name, sun, overrides = CONFIGS[config]
    scene = shipped_scene(name) if sun is None else turned(shipped_scene(name), sun)
    overrides = dict(overrides, integration="epipolar")
    slots = frame_loop.render_slots(gl, scene, SIZE, "volumetric", overrides)
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    raw = slots["volumetric_raw"]
    assert np.isfinite(raw).all() and (raw >= 0).all()
    expected = image_pass.run_image_pass(ref, "volumetric", {k: slots[k] for k in FOG_SLOTS}, params, scene)
    assert_informative(expected, f"{config}: the samples' light")
    # Each part against its own peak: the light, and the density integral (metres).
    for part in (slice(0, 3), slice(3, 4)):
        error = np.abs(raw - expected)[..., part].max(axis=-1) / np.abs(expected[..., part]).max()
        outliers = 100 * (error > EPIPOLAR_RELATIVE).mean()
        assert outliers <= EPIPOLAR_OUTLIER_PERCENT, f"{config}: {outliers:.2f}% of samples off by more"
        assert error.max() <= VOLUMETRIC_OUTLIER_STEPS / params["steps"], f"{config}: worst {error.max():.3g}"
    unwarp_values = {**gl.manifest.defaults("volumetric_upsample"), **params}
    inputs = {"depth": slots["depth"], "volumetric_raw": raw}
    shader = slots["volumetric_frame"]
    assert shader.shape[:2] == SIZE[::-1] and np.isfinite(shader).all()
    unwarped = image_pass.run_image_pass(ref, "volumetric_upsample", inputs, unwarp_values, scene)
    for part in (slice(0, 3), slice(3, 4)):
        error = np.abs(shader - unwarped)[..., part].max(axis=-1) / np.abs(unwarped[..., part]).max()
        assert error.max() <= EPIPOLAR_UNWARP_RELATIVE, f"{config}, channels {part}: {error.max():.3g}"


def test_no_march_depth_is_drawn_under_epipolar_integration(gl):
    """The samples stop at the surface seen at each, not at a block's nearest: the
    planner draws no march_depth pass for them or for the unwarp."""
    from test_skipping import Recording

    half = {"resolution": "half"}  # at full resolution a grid of rays needs no march_depth either
    recording = Recording(gl)
    frame_loop.render_slots(
        recording, shipped_scene("colonnade"), (64, 36), "volumetric", {"integration": "epipolar", **half}
    )
    assert "march_depth" not in recording.ran and "volumetric_upsample" in recording.ran
    recording = Recording(gl)
    frame_loop.render_slots(
        recording, shipped_scene("colonnade"), (64, 36), "volumetric", {"integration": "spans", **half}
    )
    assert "march_depth" in recording.ran


def test_what_lies_behind_is_dimmed_by_the_unwarped_density(gl):
    """The density integral in alpha is unwarped with the light: what lies behind coloured
    fog is dimmed per channel, as the exact full-resolution fog dims it, as closely as the
    grid of as many rays does. Measured at 97x55 on the colonnade (half resolution's rays):
    median 5.7e-4 (epipolar) and 1.1e-3 (grid), 99th percentile 0.022 and 0.021, from
    silhouette pixels that either upsample reads across."""
    coloured = {"sigma_s": [0.03, 0.02, 0.01], "sigma_a": [0.004, 0.002, 0.0]}
    scene = shipped_scene("colonnade")
    extinction = np.add(coloured["sigma_s"], coloured["sigma_a"])

    def behind(values):
        return fog_transmittance(frame_loop.render(gl, scene, SIZE, "volumetric", dict(coloured, **values)), extinction)

    exact = behind({"integration": "spans", "resolution": "full"})
    half = {"resolution": "half"}  # the docstring's rays (auto chooses full at this size)
    # lines 4 px apart: half's rays as the benchmark lays them (a gap of two rays' widths)
    epipolar = behind({"integration": "epipolar", "epipolar_slice_gap": 4.0, **half})
    grid = behind({"integration": "spans", **half})
    assert np.ptp(epipolar, axis=-1).max() > 0.05, "the channels should be dimmed differently"
    apart, grid_apart = np.abs(epipolar - exact), np.abs(grid - exact)
    assert np.median(apart) <= np.median(grid_apart) and np.percentile(apart, 99) <= 1.2 * np.percentile(grid_apart, 99)


@pytest.mark.parametrize("size", [(1, 1), (3, 2), (7, 3)])
def test_screens_of_a_few_pixels(gl, ref, size):
    """A target of one texel or a few (one slice, one sample each): the layout, the march
    and the unwarp still agree with the reference, finite and non-negative."""
    scene = shipped_scene("colonnade")
    overrides = {"integration": "epipolar", "resolution": "quarter"}
    slots = frame_loop.render_slots(gl, scene, size, "volumetric", overrides)
    params = dict(gl.manifest.defaults("volumetric"), **overrides)
    expected = image_pass.run_image_pass(ref, "volumetric", {k: slots[k] for k in FOG_SLOTS}, params, scene)
    for image in (slots["volumetric_raw"], slots["volumetric_frame"]):
        assert np.isfinite(image).all() and (image >= 0).all()
    np.testing.assert_allclose(slots["volumetric_raw"], expected, rtol=EPIPOLAR_RELATIVE, atol=1e-7)
