"""Display pass: exposure, tone curve and sRGB encoding, shader against reference."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_informative
from synthetic import hdr_noise
from thresholds import DISPLAY_ABSOLUTE

from py_reference import image_pass
from py_reference.image_io import quantize_8bit


@pytest.mark.parametrize("tonemap", ["clamp", "reinhard", "aces"])
@pytest.mark.parametrize("exposure", [-3.0, 0.0, 2.0])
def test_shader_matches_reference(gl, ref, tonemap, exposure):
    image = hdr_noise(3, peak=20.0)
    params = {"display_exposure": exposure, "tonemap": tonemap}
    shader = image_pass.run_image_pass(gl, "display", {"image": image}, params)
    expected = image_pass.run_image_pass(ref, "display", {"image": image}, params)
    assert_informative(expected, "display")
    assert np.abs(shader - expected)[..., :3].max() <= DISPLAY_ABSOLUTE
    assert ((0 <= shader) & (shader <= 1)).all()


def test_srgb_encoding_of_known_values(ref):
    """Mid grey 0.2159 (three.js's #808080 converted to linear) encodes back to 128."""
    image = np.zeros((1, 3, 4), np.float32)
    image[0, :, :3] = np.array([0.0, 0.21586, 1.0])[:, None]
    out = image_pass.run_image_pass(ref, "display", {"image": image}, {"display_exposure": 0.0, "tonemap": "clamp"})
    assert quantize_8bit(out[0, :, 0]).tolist() == [0, 128, 255]
