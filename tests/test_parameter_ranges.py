"""Every parameter of every image pass swept over its manifest range (minimum, default,
maximum; every enum option), shader against reference at each point."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_close_to_peak
from synthetic import hdr_noise
from thresholds import DISPLAY_ABSOLUTE, RADIAL_BLUR_RELATIVE

from py_reference import image_pass
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
SIZE = (48, 27)  # small: 4096 taps of the float64 reference stay quick


def sweep_points():
    for pass_name in ("radial_blur", "display"):
        for param in MANIFEST.passes[pass_name].params.values():
            if param.type == "enum":
                values = list(param.options)
            elif param.type == "vec2":
                values = [[param.min, param.min], param.default, [param.max, param.max], [param.min, param.max]]
            else:
                values = [param.min, param.default, param.max]
            for value in values:
                yield pytest.param(pass_name, param.name, value, id=f"{param.name}={value}")


@pytest.mark.parametrize("pass_name, name, value", list(sweep_points()))
def test_shader_matches_reference_across_the_range(gl, ref, pass_name, name, value):
    params = dict(MANIFEST.defaults(pass_name), **{name: value})
    slot = MANIFEST.passes[pass_name].inputs[0]
    # A bright blob on HDR noise: rays reach every pixel whatever the light position.
    image = hdr_noise(11, size=SIZE, peak=4.0)
    image[4:11, 6:14, :3] = 50.0
    inputs = {slot: image}
    shader = image_pass.run_image_pass(gl, pass_name, inputs, params)
    expected = image_pass.run_image_pass(ref, pass_name, inputs, params)
    assert np.isfinite(shader).all()
    if np.abs(expected[..., :3]).max() == 0:  # exposure 0, weight 0: exactly nothing
        assert np.abs(shader[..., :3]).max() == 0
    elif pass_name == "display":
        assert np.abs(shader - expected)[..., :3].max() <= DISPLAY_ABSOLUTE
    else:
        assert_close_to_peak(shader, expected, RADIAL_BLUR_RELATIVE, f"ranges/{name}={value}")
