"""The froxel grid's own measurements (issue 12), beside the sweep's cases: homogeneous
fog against its closed form at the default grid; the cost of the default grid's frame
(history blended in) from 640x360 to 1920x1080, against the per-pixel march of 64 steps
at half resolution in the same run; and a camera moving at 5 mm, 5 cm and 30 cm per
frame on the colonnade, each frame against the ground truth of that frame, for the grid
with and without its history and the per-pixel march with and without its own."""

from __future__ import annotations

import dataclasses
import json
import statistics
import tempfile
from pathlib import Path

import numpy as np

from .. import frame_loop
from ..gl_passes import GLPasses
from ..reference.lib.henyey_greenstein import henyey_greenstein
from ..reference.lib.scene_through_fog import fog_transmittance
from ..reference.raycast import view_directions
from ..scene import Scene
from ..scene_file import load_scene
from .gpu_chain import GpuChain, renamed
from .march_methods import BASELINE_STEPS, march_steps
from .metrics import flip
from .pairing import time_pairs

SCALING_SIZES = ((640, 360), (1280, 720), (1920, 1080))
CLOSED_FORM_SIZE = (320, 180)
MOVING_SIZE = (640, 360)
MOVING_STEPS_M = (0.005, 0.05, 0.3)  # camera travel per frame, metres, sideways
MOVING_FRAMES = 16
MOVING_SCORED = range(8, 16)  # frames whose error is averaged: the histories have had 8 frames
TRUTH_STEPS = 512  # per frame: the march of the same shadow maps, full resolution, midpoints
# The per-pixel march the targets are set against.
PER_PIXEL = {"integration": "per_pixel", "steps": BASELINE_STEPS, "resolution": "half"}


def closed_form(gl: GLPasses, scene_file: Path) -> list[dict]:
    """The default grid on uniform fog under an open sky (the scene's sun, no geometry),
    against sun x phase x sigma_s / sigma_t x (1 - exp(-sigma_t L)) per pixel: fog
    everywhere (L = max_distance), and a layer whose top is 3 m over the eye (rays that
    climb leave it early)."""
    raw = json.loads(scene_file.read_text())
    raw["primitives"] = []
    raw.pop("spot_lights", None)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "open_sky.json"
        path.write_text(json.dumps(raw))
        sky = load_scene(path)
    sigma_s, sigma_a, distance = np.array([0.02, 0.05, 0.1]), np.array([0.01, 0.0, 0.03]), 40.0
    width, height = CLOSED_FORM_SIZE
    directions = view_directions(sky, width, height)
    out = []
    for label, top in (("fog everywhere", 500.0), ("layer top 3 m over the eye", sky.camera_position[1] + 3.0)):
        values = {
            "integration": "froxel",
            "sigma_s": sigma_s.tolist(),
            "sigma_a": sigma_a.tolist(),
            "height_falloff": 0.0,
            "noise_amount": 0.0,
            "jitter": "none",
            "max_distance": distance,
            "fog_top": top,
        }
        shader = frame_loop.render(gl, sky, CLOSED_FORM_SIZE, "volumetric", values).astype(np.float64)
        params = dict(gl.manifest.defaults("volumetric"), **values)
        phase = henyey_greenstein(
            params["g"], sky.sun_direction, directions, gl.manifest.constants["HG_MAX_ANISOTROPY"]
        )[..., None]
        climb = directions[..., 1]
        with np.errstate(divide="ignore"):
            length = np.where(climb > 0, np.minimum(distance, (top - sky.camera_position[1]) / climb), distance)[
                ..., None
            ]
        sigma_t = sigma_s + sigma_a
        light = sky.sun_color * phase * sigma_s / sigma_t * -np.expm1(-sigma_t * length)
        error = np.abs(shader[..., :3] - light) / light.max()
        transmitted = np.abs(fog_transmittance(shader, sigma_t) - np.exp(-sigma_t * length))  # per channel
        out.append(
            {
                "case": label,
                "grid": _grid_text(params),
                "width": width,
                "height": height,
                "p99": float(np.percentile(error, 99)),
                "max": float(error.max()),
                "transmittance_p99": float(np.percentile(transmitted, 99)),
            }
        )
    return out


def scaling(
    gl: GLPasses, chain: GpuChain, clock, scene: Scene, repeats: int, upload, sizes=SCALING_SIZES
) -> list[dict]:
    """Steady-state frame time of the default grid with its history (the frame after one
    with a valid history), at each size, timed in `repeats` pairs (pairing.py) with
    the per-pixel march (64 steps, half, the bilateral upsample) at the same size: the
    speed-up is the median of the pairs' ratios, with its interval."""
    out = []
    for size in sizes:
        upload(size)
        defaults = gl.manifest.defaults("volumetric")
        grid = dict(defaults, integration="froxel")
        chain.draw(march_steps(gl, chain, scene, size, grid, frame=0))  # a history for the timed frame
        froxel = march_steps(gl, chain, scene, size, grid, frame=1)
        march = renamed(
            march_steps(gl, chain, scene, size, dict(defaults, **PER_PIXEL, jitter="none", temporal="off"), frame=1),
            "per-pixel ",
        )
        clock.time_ms(lambda: chain.draw(march))  # warm, as the sweep's baselines
        paired = time_pairs(clock.time_ms, lambda: chain.draw(march), lambda: chain.draw(froxel), repeats)
        row = {
            "width": size[0],
            "height": size[1],
            "grid": _grid_text(grid),
            "froxel_ms": statistics.median(paired.case_ms),
            "per_pixel_ms": statistics.median(paired.baseline_ms),
            "speedup": 1 / paired.ratio,
            "speedup_low": 1 / paired.high,
            "speedup_high": 1 / paired.low,
            "pairs": len(paired.ratios),
        }
        out.append(row)
    return out


def moving_camera(
    gl: GLPasses,
    scene: Scene,
    progress=None,
    size=MOVING_SIZE,
    frames: int = MOVING_FRAMES,
    scored: range = MOVING_SCORED,
) -> list[dict]:
    """Per camera speed: mean over the scored frames of each method's RMSE (of the peak)
    and mean HDR-FLIP (the frame a viewer sees: scene x transmittance + light) against
    that frame's ground truth."""
    methods = {
        "froxel grid, no history": {"integration": "froxel", "froxel_history": "off", "jitter": "none"},
        "froxel grid, jittered, no history": {"integration": "froxel", "froxel_history": "off"},
        "froxel grid + its history": {"integration": "froxel", "froxel_history": "on"},
        "per-pixel march, no history": {**PER_PIXEL, "temporal": "off", "jitter": "none"},
        "per-pixel march, jittered, no history": {**PER_PIXEL, "temporal": "off"},
        "per-pixel march + its history": {**PER_PIXEL, "temporal": "on"},
    }
    truth_values = {
        "integration": "per_pixel",
        "steps": TRUTH_STEPS,
        "resolution": "full",
        "jitter": "none",
        "transmittance_cutoff": 0.0,
        "temporal": "off",
        "method": "volumetric",
    }
    out = []
    for step in MOVING_STEPS_M:
        shots = [
            dataclasses.replace(scene, camera_position=scene.camera_position + np.array([step * i, 0.0, 0.0]))
            for i in range(frames)
        ]
        truths = {i: frame_loop.render_slots(gl, shots[i], size, "composite", truth_values) for i in scored}
        for name, values in methods.items():
            drawn = frame_loop.render_sequence(gl, shots, size, "composite", dict(values, method="volumetric"))
            rmse, flips = [], []
            for i in scored:
                truth = truths[i]["volumetric"]
                peak = float(truth[..., :3].max())
                rmse.append(float(np.sqrt(np.mean((drawn[i]["volumetric"][..., :3] - truth[..., :3]) ** 2))) / peak)
                flips.append(flip(truths[i]["composite"], drawn[i]["composite"]))
            out.append(
                {
                    "step_m": step,
                    "method": name,
                    "rmse": statistics.mean(rmse),
                    "flip": statistics.mean(flips),
                    "frames": frames,
                    "scored": f"{scored.start}-{scored.stop - 1}",
                    "width": size[0],
                    "height": size[1],
                }
            )
            if progress:
                print(
                    f"[froxel moving camera] {step * 100:g} cm/frame, {name}: rmse {out[-1]['rmse']:.3g}, "
                    f"flip {out[-1]['flip']:.3g}",
                    file=progress,
                    flush=True,
                )
    return out


def _grid_text(values: dict) -> str:
    return f"{values['froxel_width']}x{values['froxel_height']}x{values['froxel_slices']}"
