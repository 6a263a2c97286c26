"""Radial blur pass: shader against the NumPy reference on scene occlusion maps and on
HDR noise, in both modes, and the properties the two modes promise."""
from __future__ import annotations

import numpy as np
import pytest

from py_reference import pass_graph
from synthetic import ODD_SIZE, hdr_noise
from image_checks import assert_close_to_peak, assert_informative, peak
from thresholds import (
    CLASSIC_DIVERGES,
    INVARIANT_CONVERGED,
    INVARIANT_EQUALS_CLASSIC,
    MIDPOINT_GAIN,
    RADIAL_BLUR_RELATIVE,
)

LIGHTS = {"centre": [0.5, 0.5], "corner": [1.0, 0.0], "outside": [-0.7, 1.6]}


def blur_params(gl, **overrides):
    """The blur's arithmetic at its input's own resolution (reduced resolutions have
    their own test below)."""
    return {**gl.manifest.defaults("radial_blur"), "rays_resolution": "full", **overrides}


def check_against_reference(gl, ref, occlusion, params, name):
    shader = pass_graph.run_image_pass(gl, "radial_blur", {"occlusion": occlusion}, params)
    expected = pass_graph.run_image_pass(ref, "radial_blur", {"occlusion": occlusion}, params)
    assert_close_to_peak(shader, expected, RADIAL_BLUR_RELATIVE, name)


@pytest.fixture(scope="module")
def occlusion_maps(gl):
    from conftest import SCENE_FILES
    from py_reference.scene import load_scene

    return {f.stem: pass_graph.render(gl, load_scene(f), ODD_SIZE, "occlusion", {}) for f in SCENE_FILES}


# One tap toward a corner or outside lands on black geometry in some scenes: nothing to test.
SWEEP = [(s, light) for light in LIGHTS for s in (1, 16, 64, 200) if s > 1 or light == "centre"]


@pytest.mark.parametrize("mode", ["classic", "invariant"])
@pytest.mark.parametrize("samples, light", SWEEP)
def test_matches_reference_on_scene_occlusion(gl, ref, occlusion_maps, mode, samples, light):
    for name, occlusion in occlusion_maps.items():
        params = blur_params(gl, mode=mode, samples=samples, light_uv=LIGHTS[light])
        check_against_reference(gl, ref, occlusion, params, f"radial_blur/{name}-{mode}-{samples}-{light}")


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
    invariant = gl.run_image("radial_blur", {"occlusion": occlusion},
                             blur_params(gl, mode="invariant", samples=reference, tap_placement="end"))
    assert_informative(classic, "classic rays")
    assert np.abs(invariant - classic).max() <= INVARIANT_EQUALS_CLASSIC * peak(classic)


def test_invariant_converges_and_classic_does_not(gl):
    from conftest import SCENE_FILES
    from py_reference.scene import load_scene

    scene = load_scene(next(f for f in SCENE_FILES if f.stem == "window_wall"))
    occlusion = pass_graph.render(gl, scene, (160, 90), "occlusion", {})
    light = scene.light_uv(160, 90)[0].tolist()

    def rays(mode, samples):
        return gl.run_image("radial_blur", {"occlusion": occlusion}, blur_params(gl, mode=mode, samples=samples, light_uv=light))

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
    end rule's at every tap count (MIDPOINT_GAIN says by how much)."""
    for name, occlusion in occlusion_maps.items():
        light = [0.45, 0.62]

        def rays(placement, taps):
            return gl.run_image("radial_blur", {"occlusion": occlusion},
                                blur_params(gl, samples=taps, tap_placement=placement, tap_cutoff=0.0, light_uv=light))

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
        shader = pass_graph.run_image_pass(gl, "radial_blur", {"occlusion": occlusion}, params)
        divisor = {"half": 2, "quarter": 4}[resolution]
        assert shader.shape[:2] == tuple(-(-n // divisor) for n in occlusion.shape[:2])
        check_against_reference(gl, ref, occlusion, params, f"radial_blur/{name}-{resolution}-{light}")
