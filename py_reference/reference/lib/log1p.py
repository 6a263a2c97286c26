"""NumPy twin of shaders/lib/log1p.glsl: log(1 + x) without the rounding of 1 + x near 0. GLSL has no such
function, so the chunk builds one for float32; NumPy's own is correctly rounded in
float64, which is what the chunk approximates, so the twin is NumPy's."""

from __future__ import annotations

import numpy as np

log1p = np.log1p
