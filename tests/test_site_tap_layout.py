"""The taps figure's JavaScript tap layout (site/src/gl/tap_layout.js) gives the taps of
the Python reference (reference/radial_blur.py tap_layout): every spacing, placement and
mode, lights near and far, densities short of the light and past it, with the cutoff."""

from __future__ import annotations

import numpy as np
from support.node import run_node

from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR
from py_reference.reference.lib.interleaved_gradient_noise import interleaved_gradient_noise
from py_reference.reference.radial_blur import tap_layout

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
# Float64 in both, the same formulas in the same order but for library exp and log: a
# few ulps of each tap's s and weight. Measured: 5.0e-16 relative.
LAYOUT_RELATIVE = 1e-12


def run_js(cases: list[dict]) -> list:
    return run_node("site/tools/tap_layouts.mjs", cases)


CASES = [
    dict(
        mode=mode,
        tap_spacing=spacing,
        tap_placement=placement,
        samples=samples,
        density=density,
        decay=decay,
        light_radius=radius,
    )
    for mode, spacing in (("invariant", "graded"), ("invariant", "uniform"), ("classic", "uniform"))
    for placement in ("middle", "end", "jittered")
    for samples, density, decay, radius in (
        (32, 0.95, 0.975, 0.03),
        (7, 1.5, 0.9, 0.2),
        (64, 0.3, 0.5, 0.0),
        (200, 1.0, 0.999, 0.01),
    )
]


def test_js_tap_layout_equals_the_reference():
    defaults = MANIFEST.defaults("radial_blur")
    cases, expected = [], []
    for case in CASES:
        values = dict(defaults, **case, frame=3)
        for rho, offset in ((0.4, 0.5), (0.01, 0.25), (1e-9, 0.8), (0.02, 1.0)):
            c, zone = 0.01, (values["light_radius"] + 1 / 180 if values["light_radius"] > 0 else 0.0)
            cases.append({"values": values, "rho": rho, "offset": offset, "c": c, "zone": zone})
            s, w = tap_layout(
                values, np.array(rho), np.array(offset), int(MANIFEST.constants["REFERENCE_SAMPLES"]), c, zone
            )
            expected.append((s.ravel(), w.ravel()))
    worst = 0.0
    for case, got, (s, w) in zip(cases, run_js(cases), expected):
        js_s = np.array([t["s"] for t in got])
        js_w = np.array([t["weight"] for t in got])
        assert js_s.shape == s.shape, case
        worst = max(
            worst,
            float(np.max(np.abs(js_s - s) / np.maximum(np.abs(s), 1e-12))),
            float(np.max(np.abs(js_w - w)) / max(np.abs(w).max(), 1e-300)),
        )
    print(f"worst relative difference {worst:.3g}")
    assert worst <= LAYOUT_RELATIVE


def test_js_noise_equals_the_reference():
    pixels = [(0.5, 0.5), (123.5, 77.5), (1919.5, 1079.5), (4000.5, 3.5)]
    got = run_js([{"noise": list(p)} for p in pixels])
    assert got == [float(interleaved_gradient_noise(x, y)) for x, y in pixels]
