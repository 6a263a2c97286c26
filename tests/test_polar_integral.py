"""The polar integral (shaders/polar_integral/, a benchmark method): its four GL passes
against the NumPy reference, on scene occlusion maps and on HDR noise with the light on,
at the corner of and off the image; its convergence to the invariant blur's look; the
kernel fit; and the values it refuses."""

from __future__ import annotations

import math

import numpy as np
import pytest
from image_checks import assert_close_to_peak, assert_informative
from synthetic import ODD_SIZE, hdr_noise
from thresholds import POLAR_CELLS_GAIN, POLAR_CONVERGED_RMSE, POLAR_INTEGRAL_NOISE_RELATIVE, POLAR_INTEGRAL_RELATIVE

from py_reference import frame_loop
from py_reference.bench.gpu_chain import GpuChain
from py_reference.bench.polar_steps import polar_steps
from py_reference.errors import HarnessError
from py_reference.reference.polar_integral import fit_kernel, plan, polar_rays
from py_reference.reference.radial_blur import radial_blur
from py_reference.scene_file import load_scene

SIZE = (320, 180)


@pytest.fixture(scope="module")
def chain(gl):
    chain = GpuChain(gl)
    yield chain
    chain.release()


def invariant(gl, light_uv, **values):
    return {**gl.manifest.defaults("radial_blur"), "mode": "invariant", "light_uv": light_uv, **values}


def gl_rays(chain, occlusion, p):
    chain.upload("occlusion", np.ascontiguousarray(occlusion, np.float32))
    chain.draw(polar_steps(chain, p))
    return chain.read("rays")


def samples(gl):
    return int(gl.manifest.constants["REFERENCE_SAMPLES"])


@pytest.mark.parametrize("name", ["colonnade", "window_wall", "forest"])
@pytest.mark.parametrize("divisor", [1, 2])
def test_scene_maps_match_reference(gl, chain, name, divisor):
    scene = load_scene(f"scenes/{name}.json")
    occlusion = frame_loop.render(gl, scene, SIZE, "occlusion", {})
    light_uv, _ = scene.light_uv(*SIZE)
    p = plan(SIZE, divisor, invariant(gl, [float(c) for c in light_uv]), samples(gl), 4)
    expected = polar_rays(occlusion, p)
    assert_close_to_peak(gl_rays(chain, occlusion, p), expected, POLAR_INTEGRAL_RELATIVE, f"polar_{name}_{divisor}")


@pytest.mark.parametrize("light_uv", [[0.5, 0.5], [1.0, 0.0], [-0.7, 1.6]], ids=["centre", "corner", "outside"])
@pytest.mark.parametrize("moments", [1, 6])
def test_noise_matches_reference(gl, chain, light_uv, moments):
    occlusion = hdr_noise(7, ODD_SIZE)
    p = plan(ODD_SIZE, 1, invariant(gl, light_uv, decay=0.95, density=0.8), samples(gl), moments)
    expected = polar_rays(occlusion, p)
    assert_close_to_peak(
        gl_rays(chain, occlusion, p), expected, POLAR_INTEGRAL_NOISE_RELATIVE, f"polar_noise_{moments}_{light_uv}"
    )


@pytest.mark.parametrize("name", ["colonnade", "window_wall"])
def test_converges_to_the_invariant_look(gl, name):
    """The integral each ray stands for, up to resampling: against 1024 midpoint taps at
    full resolution, and closer with more cells along each radius."""
    scene = load_scene(f"scenes/{name}.json")
    occlusion = frame_loop.render(gl, scene, SIZE, "occlusion", {})
    light_uv, _ = scene.light_uv(*SIZE)
    look = invariant(
        gl,
        [float(c) for c in light_uv],
        rays_resolution="full",
        tap_spacing="uniform",
        tap_placement="middle",
        tap_cutoff=0.0,
    )
    converged = radial_blur(
        occlusion, dict(look, samples=1024), samples(gl), 1, gl.manifest.constants["GOLDEN_RATIO_FRACTION"]
    )
    assert_informative(converged, f"{name}: converged rays")
    top = np.abs(converged[..., :3]).max()

    def rmse(cells):
        rays = polar_rays(occlusion, plan(SIZE, 1, look, samples(gl), 6, cells_per_pixel=cells))
        return float(np.sqrt(np.mean((rays - converged)[..., :3] ** 2))) / top

    coarse, fine = rmse(1.0), rmse(2.0)
    assert coarse <= POLAR_CONVERGED_RMSE, f"{name}: RMSE {coarse:.3g} of peak at one cell per pixel"
    assert fine <= POLAR_CELLS_GAIN * coarse, f"{name}: two cells per pixel {fine:.3g}, one {coarse:.3g}"


@pytest.mark.parametrize("decay", [0.999, 0.975, 0.9])
@pytest.mark.parametrize("moments", [4, 6, 8])
def test_kernel_fit_within_chebyshev_bound(decay, moments):
    """Interpolation at Chebyshev points of exp(-a (1 - x)) on an interval of half-width
    h errs by at most 2 (a h / 2)^K / K!; the monomial form loses a little in float64."""
    density, reference = 0.95, 64
    a = -reference * math.log(decay) / density
    x = np.linspace(1 - density, 1, 2001)
    fitted = np.polyval(fit_kernel(decay, density, reference, moments)[::-1], x)
    bound = 2 * (a * density / 4) ** moments / math.factorial(moments)
    assert np.abs(fitted - np.exp(-a * (1 - x))).max() <= bound + 1e-12


@pytest.mark.parametrize(
    "values, message",
    [
        ({"density": 1.5}, "density <= 1"),
        ({"decay": 0.0}, "0 < decay"),
        ({"mode": "classic"}, "mode invariant"),
    ],
)
def test_refuses_what_it_cannot_integrate(gl, values, message):
    with pytest.raises(HarnessError, match=message):
        plan(SIZE, 1, invariant(gl, [0.5, 0.5], **values), samples(gl), 4)


def test_refuses_too_many_moments(gl):
    with pytest.raises(HarnessError, match="1 to 8 moments"):
        plan(SIZE, 1, invariant(gl, [0.5, 0.5]), samples(gl), 9)
