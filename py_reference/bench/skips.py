"""What a skipped case costs: `python -m py_reference bench-skips` renders one scene's
composite in each case where a pass is skipped, and prints the median wall time of a
frame (the whole graph in the harness, read-backs included) as a ratio to the frame that
draws the scene alone, each ratio the median of pairs with that frame (pairing.py),
with its interval: the machines are shared and noisy."""

from __future__ import annotations

import dataclasses
import statistics
import time

import numpy as np

from .. import frame_loop
from ..gl_context import create_context, renderer
from ..gl_passes import GLPasses
from ..scene_file import load_scene, scene_files
from .pairing import time_pairs

MARCH = {"integration": "per_pixel"}  # the table's fog is the march (the default is the sun in spans)


def cases(scene):
    behind = dataclasses.replace(scene, camera_target=2 * scene.camera_position - scene.camera_target)
    pillar = np.array([0.6, 0.3, -1.0])
    hidden = dataclasses.replace(scene, sun_direction=pillar / np.linalg.norm(pillar))
    return [
        ("scene only (baseline)", scene, "scene", {}),
        ("screen space, nothing skipped", scene, "composite", {"method": "screen"}),
        ("screen space, sun behind the camera", behind, "composite", {"method": "screen"}),
        ("screen space, exposure 0", scene, "composite", {"method": "screen", "exposure": 0.0}),
        ("screen space, sun hidden, no sky", hidden, "composite", {"method": "screen", "sky": 0.0}),
        ("ray marching, nothing skipped", scene, "composite", {"method": "volumetric", **MARCH}),
        (
            "ray marching at full resolution, no blend (no upsample, no temporal copy)",
            scene,
            "composite",
            {"method": "volumetric", **MARCH, "resolution": "full", "temporal": "off"},
        ),
        (
            "ray marching, ground fog below the eye (rays that climb skip)",
            scene,
            "composite",
            {"method": "volumetric", **MARCH, "fog_top": 1.0},
        ),
        (
            "ray marching, no medium",
            scene,
            "composite",
            {"method": "volumetric", **MARCH, "sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3},
        ),
    ]


def main(size=(640, 360), repeats=5) -> None:
    gl = GLPasses(create_context())
    try:
        _table(gl, size, repeats)
    finally:
        gl.ctx.release()  # as the benchmark does: a context left to the garbage collector may go at any GL call


def _table(gl, size, repeats) -> None:
    scene = load_scene(next(f for f in scene_files() if f.stem == "window_wall"))
    print(
        f"window_wall at {size[0]}x{size[1]}, {repeats} pairs with the scene-only frame after a warm-up, "
        f"on {renderer(gl.ctx)}\n"
    )
    print("| case | passes run | median ms | ratio to scene only | interval |\n|---|---|---:|---:|---|")
    baseline = cases(scene)[0]
    draw_baseline = _timed_render(gl, baseline, size)
    draw_baseline()  # warm
    for name, shot, stage, overrides in cases(scene):
        ran = []

        class Counting:
            manifest = gl.manifest

            def run_geometry(self, pass_name, *args):
                ran.append(pass_name)
                return gl.run_geometry(pass_name, *args)

            def run_image(self, pass_name, *args):
                ran.append(pass_name)
                return gl.run_image(pass_name, *args)

            def load_data(self, slot):
                return gl.load_data(slot)

        frame_loop.render(Counting(), shot, size, stage, overrides)  # warm-up, and the passes it runs
        draw = _timed_render(gl, (name, shot, stage, overrides), size)
        # In pairs with the scene-only frame (pairing.py), so that a slow stretch of the
        # machine slows both sides of a ratio.
        paired = time_pairs(lambda f: f(), draw_baseline, draw, repeats, warm_case=False)
        low, high = paired.quoted  # the pairs' interval widened by BETWEEN_RUNS, as the benchmark quotes it
        if name == baseline[0]:  # 1 by definition; its pairs with itself show the noise of a ratio here
            ratio, interval = "1.00", f"against itself: {paired.ratio:.2f} ({low:.2f}-{high:.2f})"
        else:
            ratio, interval = f"{paired.ratio:.2f}", f"{low:.2f}-{high:.2f}"
        print(f"| {name} | {', '.join(ran)} | {statistics.median(paired.case_ms):.1f} | {ratio} | {interval} |")


def _timed_render(gl, case, size):
    """A function that renders the case's stage through the harness and returns its wall time in ms."""
    _, shot, stage, overrides = case

    def timed() -> float:
        start = time.perf_counter()
        frame_loop.render(gl, shot, size, stage, overrides)
        return 1000 * (time.perf_counter() - start)

    return timed
