"""NumPy twin of shaders/lib/expm1.glsl: exp(x) - 1 without the cancellation near 0. GLSL has no such
function, so the chunk builds one for float32; NumPy's own is correctly rounded in
float64, which is what the chunk approximates, so the twin is NumPy's."""

from __future__ import annotations

import numpy as np

expm1 = np.expm1
