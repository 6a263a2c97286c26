"""Radial blur pass: shader against the NumPy reference on scene occlusion maps and on
HDR noise, in both modes and every tap layout (spacing, placement), and the properties
they promise: invariance, convergence, graded taps converging faster than even ones,
jittered taps moving each frame and averaging to the integral.

The article's equations these tests hold the shaders to: index.html#eq-radial-blur (the
classic sum) and #eq-graded-taps (where graded taps lie)."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_close_to_peak, assert_informative, peak
from support.scenes import shipped_scene
from synthetic import ODD_SIZE, hdr_noise
from thresholds import (
    CLASSIC_DIVERGES,
    GRADED_GAIN,
    INVARIANT_CONVERGED,
    INVARIANT_EQUALS_CLASSIC,
    JITTER_AVERAGE_GAIN,
    MIDPOINT_GAIN,
    RADIAL_BLUR_RELATIVE,
    SPACINGS_AGREE,
)

from py_reference import frame_loop, image_pass
from py_reference.reference.radial_blur import ambiguous_pixels
from py_reference.sizes import reduced

LIGHTS = {"centre": [0.5, 0.5], "corner": [1.0, 0.0], "outside": [-0.7, 1.6]}


def blur_params(gl, **overrides):
    """The blur's arithmetic at its input's own resolution (reduced resolutions have
    their own test below)."""
    return {**gl.manifest.defaults("radial_blur"), "rays_resolution": "full", **overrides}


def check_against_reference(gl, ref, occlusion, params, name):
    """Every pixel but those where a tap lies within float32 rounding of a boundary of the
    disc's zone (ambiguous_pixels: measured 1 pixel in 60000, at 200 taps), where either
    side is right and the tap's weight differs by disc_tap_density."""
    shader = image_pass.run_image_pass(gl, "radial_blur", {"occlusion": occlusion}, params)
    expected = image_pass.run_image_pass(ref, "radial_blur", {"occlusion": occlusion}, params)
    ambiguous = ambiguous_pixels(
        occlusion.shape,
        params,
        gl.manifest.get_pass("radial_blur").divisor(params),
        gl.manifest.constants["GOLDEN_RATIO_FRACTION"],
    )
    assert ambiguous.mean() < 1e-3, f"{name}: {ambiguous.sum()} ambiguous pixels"
    assert_close_to_peak(shader, expected, RADIAL_BLUR_RELATIVE, name, mask=~ambiguous)


@pytest.fixture(scope="module")
def occlusion_maps(gl):
    from support.scenes import SCENE_FILES

    from py_reference.scene_file import load_scene

    return {f.stem: frame_loop.render(gl, load_scene(f), ODD_SIZE, "occlusion", {}) for f in SCENE_FILES}


# One tap toward a corner or outside lands on black geometry in some scenes: nothing to test.
SWEEP = [(s, light) for light in LIGHTS for s in (1, 16, 64, 200) if s > 1 or light == "centre"]


@pytest.mark.parametrize("mode", ["classic", "invariant"])
@pytest.mark.parametrize("samples, light", SWEEP)
def test_matches_reference_on_scene_occlusion(gl, ref, occlusion_maps, mode, samples, light):
    for name, occlusion in occlusion_maps.items():
        params = blur_params(gl, mode=mode, samples=samples, light_uv=LIGHTS[light])
        check_against_reference(gl, ref, occlusion, params, f"radial_blur/{name}-{mode}-{samples}-{light}")


# Every tap layout of the invariant mode: spacing x placement, with and without the disc's
# zone (light_radius), densities short of the light and past it, several frames.
LAYOUTS = [
    (spacing, placement, radius)
    for spacing in ("graded", "uniform")
    for placement in ("middle", "end", "jittered")
    for radius in ((0.0, 0.03, 0.2) if spacing == "graded" else (0.0,))
]


@pytest.mark.parametrize("spacing, placement, light_radius", LAYOUTS)
@pytest.mark.parametrize("density, samples, frame", [(0.95, 48, 0), (1.5, 7, 3), (0.3, 64, 11)])
def test_every_tap_layout_matches_reference(
    gl, ref, occlusion_maps, spacing, placement, light_radius, density, samples, frame
):
    # Toward a light outside the frame the scenes' taps can all land on black geometry:
    # HDR noise there.
    cases = [("colonnade", "centre"), ("window_wall", "centre"), ("noise", "outside")]
    for name, light in cases:
        occlusion = occlusion_maps[name] if name in occlusion_maps else hdr_noise(samples, peak=100.0)
        params = blur_params(
            gl,
            tap_spacing=spacing,
            tap_placement=placement,
            light_radius=light_radius,
            density=density,
            samples=samples,
            frame=frame,
            light_uv=LIGHTS[light],
        )
        check_against_reference(
            gl, ref, occlusion, params, f"radial_blur/{name}-{spacing}-{placement}-{light_radius}-{density}-{light}"
        )


@pytest.mark.parametrize("mode", ["classic", "invariant"])
@pytest.mark.parametrize("density, samples", [(0.95, 7), (1.5, 64), (0.3, 128)])
def test_matches_reference_on_hdr_noise(gl, ref, mode, density, samples):
    params = blur_params(gl, mode=mode, samples=samples, density=density, light_uv=[0.2, 1.3])
    noise = hdr_noise(samples, peak=100.0)
    check_against_reference(gl, ref, noise, params, f"radial_blur/noise-{mode}-{samples}")


def test_invariant_equals_classic_at_reference_samples(gl, occlusion_maps):
    occlusion = occlusion_maps["window_wall"]
    reference = gl.manifest.constants["REFERENCE_SAMPLES"]
    classic = gl.run_image("radial_blur", {"occlusion": occlusion}, blur_params(gl, mode="classic", samples=reference))
    invariant = gl.run_image(
        "radial_blur",
        {"occlusion": occlusion},
        blur_params(gl, mode="invariant", samples=reference, tap_placement="end", tap_spacing="uniform"),
    )
    assert_informative(classic, "classic rays")
    assert np.abs(invariant - classic).max() <= INVARIANT_EQUALS_CLASSIC * peak(classic)


def test_invariant_converges_and_classic_does_not(gl):

    scene = shipped_scene("window_wall")
    occlusion = frame_loop.render(gl, scene, (160, 90), "occlusion", {})
    light = scene.light_uv(160, 90)[0].tolist()

    def rays(mode, samples):
        return gl.run_image(
            "radial_blur", {"occlusion": occlusion}, blur_params(gl, mode=mode, samples=samples, light_uv=light)
        )

    for mode in ("invariant", "classic"):
        coarse, fine = rays(mode, 256), rays(mode, 4096)
        difference = np.abs(coarse - fine)[..., :3].max() / peak(fine)
        if mode == "invariant":
            assert difference <= INVARIANT_CONVERGED, f"invariant moved by {difference:.3g} of peak"
        else:
            assert difference >= CLASSIC_DIVERGES, f"classic moved by only {difference:.3g} of peak"


@pytest.mark.parametrize("samples", [16, 32, 64])
def test_midpoint_taps_converge_faster_than_end_taps(gl, occlusion_maps, samples):
    """Against the converged integral (4096 taps), the midpoint rule's RMSE is below the
    end rule's at every tap count (MIDPOINT_GAIN says by how much), evenly spaced."""
    for name, occlusion in occlusion_maps.items():
        light = [0.45, 0.62]

        def rays(placement, taps):
            return gl.run_image(
                "radial_blur",
                {"occlusion": occlusion},
                blur_params(
                    gl, samples=taps, tap_placement=placement, tap_cutoff=0.0, light_uv=light, tap_spacing="uniform"
                ),
            )

        converged = rays("middle", 4096)
        assert_informative(converged, f"{name} rays")
        error = {p: float(np.sqrt(np.mean((rays(p, samples) - converged)[..., :3] ** 2))) for p in ("middle", "end")}
        assert error["middle"] < MIDPOINT_GAIN * error["end"], f"{name}: {error}"


def test_black_input_gives_black_rays(gl):
    black = np.zeros((40, 60, 4), np.float32)
    out = gl.run_image("radial_blur", {"occlusion": black}, blur_params(gl, samples=256))
    assert (out[..., :3] == 0).all()


def test_rays_are_linear_in_exposure_and_weight(gl, occlusion_maps):
    occlusion = occlusion_maps["colonnade"]
    base = gl.run_image("radial_blur", {"occlusion": occlusion}, blur_params(gl))
    doubled = gl.run_image("radial_blur", {"occlusion": occlusion}, blur_params(gl, exposure=0.12, weight=0.5))
    assert_informative(base, "rays")
    # Scaling by exactly 4 is exact in binary floating point, up to the order of products.
    np.testing.assert_allclose(doubled[..., :3], 4 * base[..., :3], rtol=1e-6, atol=0)


def test_rays_point_toward_the_light(gl):
    """Orientation: a bright top half of the image (as a person views it) lights pixels
    below it only when the light is at the top (uv v = 1), whatever the row order."""
    image = np.zeros((64, 64, 4), np.float32)
    image[:32, :, :3] = 1.0  # image rows are top-down
    toward_top = gl.run_image("radial_blur", {"occlusion": image}, blur_params(gl, light_uv=[0.5, 1.0]))
    toward_bottom = gl.run_image("radial_blur", {"occlusion": image}, blur_params(gl, light_uv=[0.5, 0.0]))
    bottom_half = slice(40, 64)
    assert toward_top[bottom_half, :, 0].min() > 0.01
    assert toward_bottom[bottom_half, :, 0].max() == 0


@pytest.mark.parametrize("resolution", ["half", "quarter"])
@pytest.mark.parametrize("light", ["centre", "outside"])
def test_reduced_resolution_matches_reference(gl, ref, occlusion_maps, resolution, light):
    """Each pixel of a half or quarter resolution blur starts its ray at the centre of
    the block of occlusion texels it covers (ODD_SIZE leaves a partial last block)."""
    for name, occlusion in occlusion_maps.items():
        params = blur_params(gl, samples=64, light_uv=LIGHTS[light], rays_resolution=resolution)
        shader = image_pass.run_image_pass(gl, "radial_blur", {"occlusion": occlusion}, params)
        divisor = {"half": 2, "quarter": 4}[resolution]
        assert shader.shape[:2] == reduced(occlusion.shape[:2], divisor)
        check_against_reference(gl, ref, occlusion, params, f"radial_blur/{name}-{resolution}-{light}")


@pytest.fixture(scope="module")
def scene_lights(gl):
    """Each scene's occlusion map at ODD_SIZE with its own sun's light_uv and light_radius."""
    from support.scenes import SCENE_FILES

    from py_reference.scene_file import load_scene

    out = {}
    for f in SCENE_FILES:
        scene = load_scene(f)
        sun = {name: scene.from_scene(name, *ODD_SIZE, gl.manifest.constants) for name in ("light_uv", "light_radius")}
        out[f.stem] = (frame_loop.render(gl, scene, ODD_SIZE, "occlusion", {}), sun)
    return out


def rmse_against_converged(gl, occlusion, params, samples, converged):
    rays = gl.run_image("radial_blur", {"occlusion": occlusion}, dict(params, samples=samples))
    return float(np.sqrt(np.mean((rays - converged)[..., :3] ** 2)))


@pytest.mark.parametrize("samples", [16, 32, 64])
def test_graded_taps_converge_faster_than_even_taps(gl, scene_lights, samples):
    """At each scene's own sun, graded midpoint taps (with the disc's zone) are closer to
    the converged integral than evenly spaced ones at equal tap counts; GRADED_GAIN says
    by how much."""
    for name, (occlusion, sun) in scene_lights.items():
        base = blur_params(gl, tap_cutoff=0.0, **sun)
        converged = gl.run_image(
            "radial_blur", {"occlusion": occlusion}, dict(base, samples=4096, tap_spacing="uniform")
        )
        assert_informative(converged, f"{name} rays")
        graded = rmse_against_converged(gl, occlusion, dict(base, tap_spacing="graded"), samples, converged)
        even = rmse_against_converged(gl, occlusion, dict(base, tap_spacing="uniform"), samples, converged)
        assert graded < GRADED_GAIN * even, f"{name}, {samples} taps: graded {graded:.3g}, even {even:.3g}"


def test_graded_and_even_taps_converge_to_one_integral(gl, scene_lights):
    """Spacing changes how fast the taps converge, not what to: at 4096 taps graded and
    even spacing give the same rays."""
    occlusion, sun = scene_lights["window_wall"]
    base = blur_params(gl, tap_cutoff=0.0, samples=4096, **sun)
    graded = gl.run_image("radial_blur", {"occlusion": occlusion}, dict(base, tap_spacing="graded"))
    even = gl.run_image("radial_blur", {"occlusion": occlusion}, dict(base, tap_spacing="uniform"))
    assert_informative(even, "rays")
    assert np.abs(graded - even)[..., :3].max() <= SPACINGS_AGREE * peak(even)


def test_jittered_taps_move_each_frame_and_average_toward_the_integral(gl, scene_lights):
    """Jittered offsets differ from pixel to pixel and from frame to frame, and the mean of
    16 frames is closer to the converged integral than one frame (JITTER_AVERAGE_GAIN)."""
    occlusion, sun = scene_lights["colonnade"]
    base = blur_params(gl, tap_cutoff=0.0, tap_placement="jittered", samples=16, **sun)
    converged = gl.run_image(
        "radial_blur", {"occlusion": occlusion}, dict(base, samples=4096, tap_placement="middle", tap_spacing="uniform")
    )
    frames = [gl.run_image("radial_blur", {"occlusion": occlusion}, dict(base, frame=f)) for f in range(16)]
    assert np.abs(frames[1] - frames[0]).max() > 0, "the jitter did not move on"
    single = float(np.sqrt(np.mean((frames[0] - converged)[..., :3] ** 2)))
    mean = float(np.sqrt(np.mean((np.mean(frames, axis=0) - converged)[..., :3] ** 2)))
    assert mean < JITTER_AVERAGE_GAIN * single, f"16 frames {mean:.3g}, one frame {single:.3g}"


def test_converged_taps_do_not_drift(gl, ref):
    """Tap positions come from each tap's index: 4096 taps, where stepping `uv -= delta`
    drifted by 0.25 % of the rays' peak beside the sun's edge, agree with the reference
    (whose positions are exact) as closely as a few taps do."""
    occlusion = hdr_noise(3, size=(64, 36), peak=100.0)
    params = blur_params(gl, samples=4096, tap_cutoff=0.0, tap_spacing="uniform", light_uv=[0.3, 0.6])
    check_against_reference(gl, ref, occlusion, params, "radial_blur/no-drift")
