"""The sweep: every case of every family on each scene and size, timed with the driver's
trustworthy clock, compared with its converged reference; progress on stderr."""

from __future__ import annotations

import datetime
import os
import platform
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import frame_loop, image_pass
from ..errors import HarnessError
from ..gl_passes import GLPasses
from ..reference.lib.scene_through_fog import scene_through_fog
from ..scene import Scene
from ..scene_file import load_scene
from .calibration import calibration_draw, tap_cost, tap_cost_text
from .cases import Case
from .clock import Clock, choose_clock, cpu_name
from .fingerprint import differing, sources
from .gpu_chain import GpuChain
from .march_methods import BASELINE_STEPS, march_cases
from .metrics import errors
from .screen_methods import screen_cases
from .timing import (
    BLOCK_CASES,
    DRIFT_BOUND,
    SHARED_BOUND,
    UNIT_MS,
    check_across_scenes,
    merge_visits,
    report,
    time_cases,
    time_in_visits,
    timed_within_bound,
    visit_rounds,
)
from .upsample_floor import upsample_floors

BASELINES = {
    "screen": ("classic (GPU Gems)", "64 taps, full"),
    "march": ("uniform steps", f"{BASELINE_STEPS} steps, full"),
}
FAMILIES = ("screen", "march")
CLOCK_CHECK_SIZE = (512, 512)
# What a record's errors are (metrics.errors): what `--errors-from` takes from an earlier run.
ERROR_FIELDS = ("rmse", "psnr", "max_error", "flip", "flip_p99", "looks_converged")


def upload_scene(gl: GLPasses, chain: GpuChain, scene: Scene, size) -> dict[str, np.ndarray]:
    """Render the inputs every case shares and keep them on the GPU."""
    slots = frame_loop.render_slots(gl, scene, size, "composite", {"method": "both"})
    inputs = {
        "occlusion": frame_loop.render(gl, scene, size, "occlusion", {}),
        "depth": slots["depth"],
        "sun_shadow": slots["sun_shadow"],
        "sun_shadow_tiles": slots["sun_shadow_tiles"],
        "spot_shadow": slots["spot_shadow"],
        "blue_noise": gl.load_data("blue_noise"),
        "scene": slots["scene"],
    }
    for name in ("occlusion", "depth", "sun_shadow", "sun_shadow_tiles", "spot_shadow", "blue_noise"):
        chain.upload(name, np.ascontiguousarray(inputs[name]))
    chain.upload("black_full", np.broadcast_to(np.float32([0, 0, 0, 1]), (size[1], size[0], 4)).copy())
    chain.upload(
        "empty_full", np.broadcast_to(np.float32(image_pass.EMPTY), (size[1], size[0], 4)).copy()
    )  # no history
    return inputs


def _frame(gl: GLPasses, family: str, scene_colour: np.ndarray, case: Case, result: np.ndarray):
    """The frame a viewer sees and the effect alone: scene + rays, or scene through fog
    (each channel dimmed by the case's own extinction times the fog's alpha, the density
    integrated along the ray, as the composite does)."""
    if family == "screen":
        return scene_colour[..., :3] + result[..., :3], result[..., :3]
    values = {**gl.manifest.defaults("volumetric"), **(case.values or {})}
    extinction = np.add(values["sigma_s"], values["sigma_a"])
    return scene_through_fog(scene_colour[..., :3], result, extinction), result[..., :3]


def render_case(chain: GpuChain, case: Case) -> np.ndarray:
    for frame in range(case.frames):
        steps = case.build(chain, frame)
        chain.draw(steps)
    return chain.read(steps[-1].output)


def run(
    scene_files: list[Path],
    sizes: list[tuple[int, int]],
    repeats: int,
    families=FAMILIES,
    with_flip: bool = True,
    progress=None,
    methods: tuple[str, ...] = (),
    errors_from: tuple[Path, dict] | None = None,
) -> dict:
    """The sweep. With errors_from (an earlier run's results file and its contents, of
    the same sources) every case is timed and its errors are that run's, rendered and
    measured by identical code (a second run of the reproducibility check then costs its
    timing only)."""
    progress = progress or sys.stderr  # the stream of the call, not of the import
    from ..gl_context import create_context, renderer

    gl = GLPasses(create_context())
    chain = GpuChain(gl)
    records: list[dict] = []
    floors: list[dict] = []
    groups: list[dict] = []
    load_start = os.getloadavg()
    try:
        code = sources(renderer(gl.ctx))
        reuse = _reusable(*errors_from, code, with_flip) if errors_from is not None else None
        # The clock check needs a draw long enough to tell the clocks apart, whatever the sizes.
        clock, evidence = choose_clock(gl.ctx, calibration_draw(chain, CLOCK_CHECK_SIZE))
        calibration = tap_cost(chain, clock, sizes[0], repeats)
        print(f"clock: {clock.kind} ({evidence}); {tap_cost_text(calibration['ns_per_tap'])}", file=progress)
        sweep = Sweep(gl, chain, clock, repeats, with_flip, calibration, progress, floors, methods, reuse)
        # Every group's errors first, then the timing in visits over all the groups (timing.py's
        # VISITS): a group's pairs then span the run's timing, not the minutes after its errors.
        timers: list[GroupTimer] = []
        for file in scene_files:
            scene = load_scene(file)
            for size in sizes:
                inputs = upload_scene(gl, chain, scene, size)
                for family in families:
                    found, timer = _sweep(sweep, scene, file.stem, size, family, inputs)
                    if found:
                        records += found
                        timers.append(timer)
        time_in_visits(timers, repeats, progress)
        for timer in timers:
            first = timer.settle()
            groups.append(timed_within_bound(timer.key, timer, progress, first=first))
        check_across_scenes(groups, {t.key: t for t in timers}, progress)
        froxel = None
        # The froxel grid's own tables are measured at the sizes: only in a whole
        # run that includes 1280x720 (a small exploratory run skips them).
        if "march" in families and not methods and (1280, 720) in sizes:
            froxel = _froxel_study(gl, chain, clock, scene_files, repeats, progress, reuse)
        machine = {
            "machine": platform.node(),
            "cpu": cpu_name(),
            "cpus": os.cpu_count(),
            "system": f"{platform.system()} {platform.release()}",
            "gl_renderer": renderer(gl.ctx),
            "clock": clock.kind,
            "clock_check": evidence,
            "load_average_start": list(load_start),
            "load_average_end": list(os.getloadavg()),
        }
        return {
            "generated": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "machine": machine,
            "sources": code,
            **({"errors_from": reuse.source} if reuse is not None else {}),
            "repeats": repeats,
            "pairs": repeats,
            "block_cases": BLOCK_CASES,
            "visits": len(visit_rounds(repeats)),
            "visit_order": "same",  # time_in_visits: each pass over the groups in the first's order
            "unit_ms": UNIT_MS,
            "calibration": calibration,
            "baselines": {k: {"method": m, "setting": s} for k, (m, s) in BASELINES.items()},
            "drift_bound": DRIFT_BOUND,
            "shared_bound": SHARED_BOUND,
            "groups": groups,
            "records": records,
            "upsample_floors": floors,
            **({"froxel": froxel} if froxel else {}),
        }
    finally:
        chain.release()
        gl.ctx.release()


def _froxel_study(gl, chain, clock, scene_files, repeats, progress, reuse=None) -> dict:
    """The froxel grid's own tables (froxel_study.py), on the colonnade (the issue's scene);
    with reuse, the tables of errors are the earlier run's and only the cost is timed."""
    from . import froxel_study

    colonnade = (
        next(f for f in scene_files if f.stem == "colonnade")
        if any(f.stem == "colonnade" for f in scene_files)
        else scene_files[0]
    )
    scene = load_scene(colonnade)
    if reuse is not None:
        if reuse.froxel is None:
            raise HarnessError(f"--errors-from: {reuse.source['path']} has no froxel tables to take (a partial run)")
        closed, moving = reuse.froxel["closed_form"], reuse.froxel["moving_camera"]
    else:
        print("[froxel] closed form", file=progress, flush=True)
        closed = froxel_study.closed_form(gl, scene_files[0])
    print("[froxel] cost from 640x360 to 1920x1080", file=progress, flush=True)
    scaling = froxel_study.scaling(gl, chain, clock, scene, repeats, lambda size: upload_scene(gl, chain, scene, size))
    if reuse is None:
        moving = froxel_study.moving_camera(gl, scene, progress)
    return {"scene": colonnade.stem, "closed_form": closed, "scaling": scaling, "moving_camera": moving}


@dataclass
class Sweep:
    """What every group of a run shares: the executor and its resident textures, the
    clock, the options, the tap calibration, where progress goes and the floors found."""

    gl: GLPasses
    chain: GpuChain
    clock: Clock
    repeats: int
    with_flip: bool
    calibration: dict
    progress: Any
    floors: list
    methods: tuple[str, ...] = ()
    reuse: Reuse | None = None  # an earlier run's errors, when this run only times
    resident: tuple | None = None  # the (scene name, size) whose inputs the timing last uploaded


@dataclass
class Reuse:
    """An earlier run's errors, by case, for a run of the same sources (--errors-from)."""

    records: dict[tuple, dict]
    floors: list[dict]
    froxel: dict | None
    source: dict  # where they came from: path and generated, for the results

    def record(self, key: tuple) -> dict:
        found = self.records.get(key)
        if found is None:
            family, scene, width, height, method, setting = key
            raise HarnessError(
                f"--errors-from {self.source['path']}: it has no {family} case {method}, {setting} on {scene} at "
                f"{width}x{height}; take errors from a run of every case this one times"
            )
        return found


def _key(record: dict) -> tuple:
    return tuple(record[k] for k in ("family", "scene", "width", "height", "method", "setting"))


def _reusable(path: Path, results: dict, code: dict[str, str], with_flip: bool) -> Reuse:
    """The earlier run's errors, if they are this tree's: the same sources (every shader,
    scene and rendering or measuring harness file, the driver, OpenImageIO and NumPy;
    fingerprint.py), FLIP measured where asked."""
    earlier = results.get("sources")
    if not isinstance(earlier, dict):
        raise HarnessError(f"--errors-from {path}: it records no sources to hold this tree's to; run without it")
    changed = differing(earlier, code)
    if changed:
        raise HarnessError(
            f"--errors-from {path}: its errors were measured with other sources than this tree's "
            f"({', '.join(changed[:3])}{f' and {len(changed) - 3} more' if len(changed) > 3 else ''}); "
            "run without --errors-from"
        )
    records = {_key(r): r for r in results["records"]}
    if with_flip and any(r.get("flip") is None for r in records.values()):
        raise HarnessError(f"--errors-from {path}: it was run with --no-flip; take errors from a run with FLIP")
    return Reuse(
        records,
        results.get("upsample_floors", []),
        results.get("froxel"),
        {"path": str(path), "generated": results.get("generated")},
    )


def _sweep(sweep: Sweep, scene, scene_name, size, family, inputs) -> tuple[list[dict], GroupTimer | None]:
    """The group's records, errors measured (or taken from an earlier run), and what times
    its cases in pairs with the baseline (GroupTimer)."""
    gl, chain, clock, repeats, progress, methods = (
        sweep.gl,
        sweep.chain,
        sweep.clock,
        sweep.repeats,
        sweep.progress,
        sweep.methods,
    )
    if family == "screen":
        uv, w = scene.light_uv(*size)
        limit = gl.manifest.params["light_uv"]
        if w <= 0 or not all(limit.min <= c <= limit.max for c in uv):
            # As pass_graph.plan: screen space draws no rays here, so there is nothing to time.
            print(
                f"{scene_name}: the sun is behind the camera or off the light_uv range; no screen-space cases",
                file=progress,
            )
            return [], None
        cases, looks = screen_cases(gl, scene, size)
    else:
        cases, looks = march_cases(gl, scene, size)
    if methods:  # a partial run: the named methods and the baseline the ratios need
        cases = [c for c in cases if (c.method, c.setting) == BASELINES[family] or any(m in c.method for m in methods)]
    floor_ms = None
    if family == "screen":
        # The composite with full-resolution rays: the part of every screen-space frame that
        # no method can remove (it adds the rays to the scene), timed for the floor of the ratios.
        from .screen_steps import PLAIN_COMPOSITE, screen_steps

        plain = screen_steps(gl, chain, scene, size, dict(PLAIN_COMPOSITE, rays_resolution="full"), rays="occlusion")
        floor_ms = statistics.median(clock.repeat(lambda: chain.draw(plain), repeats))
    if sweep.reuse is not None:
        measure = _reused_errors(sweep, scene_name, size, family, cases)
    else:
        measure = _measured_errors(sweep, scene, scene_name, size, family, inputs, cases, looks)
    out = []
    for n, case in enumerate(cases, 1):
        measured = measure(case)
        out.append(
            {
                "family": family,
                "scene": scene_name,
                "method": case.method,
                "setting": case.setting,
                "width": size[0],
                "height": size[1],
                "taps_per_pixel": case.taps_per_pixel,
                "frames": case.frames,
                "composite_ms": floor_ms,
                **measured,
                **case.extra,
            }
        )
        print(
            f"[{family} {n}/{len(cases)}] {scene_name} {size[0]}x{size[1]} {case.method}, {case.setting}: "
            f"rmse {measured['rmse']:.3g}" + (" (the earlier run's)" if sweep.reuse is not None else ""),
            file=progress,
            flush=True,
        )
    baseline = next((c for c in cases if (c.method, c.setting) == BASELINES[family]), None)
    if baseline is None:
        raise HarnessError(f"{family}: no baseline case ({', '.join(BASELINES[family])}) to pair the cases with")

    return out, GroupTimer(sweep, (family, scene_name, size), scene, cases, baseline, out)


@dataclass
class GroupTimer:
    """Times a group's cases in pairs with its baseline and writes the timing into its
    records: visit(pairs) times some of the rounds (the scene's inputs uploaded first if
    another scene's are resident), settle() summarises the visits' pairs together; called,
    it times every round at once (a group timed again by the drift checks)."""

    sweep: Sweep
    key: tuple  # (family, scene name, size)
    scene: Scene
    cases: list[Case]
    baseline: Case
    records: list[dict]
    visits: list[dict] | None = None

    @property
    def label(self) -> str:
        family, scene_name, (width, height) = self.key
        return f"{family} {scene_name} {width}x{height}"

    def visit(self, pairs: int) -> None:
        sweep = self.sweep
        size = self.key[2]
        if sweep.resident != (self.key[1], size):
            upload_scene(sweep.gl, sweep.chain, self.scene, size)
            sweep.resident = (self.key[1], size)
        group = time_cases(sweep.chain, sweep.clock, self.cases, self.baseline, pairs, self.label)
        self.visits = (self.visits or []) + [group]

    def settle(self) -> dict:
        """The visits' pairs summarised together into the records; the group's drift."""
        group = merge_visits(self.visits)
        self.visits = None
        report(self.label, self.cases, group["cases"], [], group["drift"]["blocks"], self.sweep.progress)
        if group["drift"]["blocks_timed_again"]:
            print(
                f"[{self.label}] blocks timed again, their baseline slow: {group['drift']['blocks_timed_again']}",
                file=self.sweep.progress,
                flush=True,
            )
        family, size, calibration = self.key[0], self.key[2], self.sweep.calibration
        for record, timed in zip(self.records, group["cases"]):
            record.update(timed)
            tap_rate = record["taps_per_pixel"] * size[0] * size[1] / (record["time_ms_median"] * 1e6)
            known = family == "screen" and calibration["ns_per_tap"] is not None
            record["tap_rate_fraction"] = tap_rate * calibration["ns_per_tap"] if known else None
        return group["drift"]

    def __call__(self) -> dict:
        self.visit(self.sweep.repeats)
        return self.settle()


def _measured_errors(sweep: Sweep, scene, scene_name, size, family, inputs, cases, looks) -> Callable[[Case], dict]:
    """Render each look's converged reference (and, for the screen-space project look, the
    upsample floors); then a function that renders a case and measures it against its look."""
    gl, chain = sweep.gl, sweep.chain
    references = {}
    for key in sorted({c.look for c in cases}):
        frame, effect = _frame(gl, family, inputs["scene"], looks[key], render_case(chain, looks[key]))
        if not effect.max() > 0:
            raise HarnessError(
                f"{scene_name} {size[0]}x{size[1]}: the {key} reference is black; no error can be measured against it"
            )
        references[key] = (frame, float(effect.max()))
        if family == "screen" and key == "project look":
            sweep.floors += [
                dict(scene=scene_name, width=size[0], height=size[1], **f)
                for f in _floors(gl, chain, scene, size, effect, float(effect.max()))
            ]

    def measure(case: Case) -> dict:
        frame, _ = _frame(gl, family, inputs["scene"], case, render_case(chain, case))
        reference, peak = references[case.look]
        return errors(frame, reference, peak, sweep.with_flip)

    return measure


def _reused_errors(sweep: Sweep, scene_name, size, family, cases) -> Callable[[Case], dict]:
    """The earlier run's errors of each case, and of the group's upsample floors (nothing
    is drawn: the timing draws a held view's frames before the timed one itself,
    timing.timed_frame)."""
    reuse = sweep.reuse
    if family == "screen":
        sweep.floors += [
            f for f in reuse.floors if (f["scene"], f["width"], f["height"]) == (scene_name, size[0], size[1])
        ]

    def measure(case: Case) -> dict:
        earlier = reuse.record((family, scene_name, size[0], size[1], case.method, case.setting))
        return {k: earlier[k] for k in ERROR_FIELDS}

    return measure


def _floors(gl, chain, scene, size, effect, peak) -> list[dict]:
    """The upsample's error floor at each reduced resolution (upsample_floor.py)."""
    from .screen_steps import PLAIN_COMPOSITE, screen_steps

    def render(params):  # the upsampled rays alone: no near-light box
        steps = screen_steps(gl, chain, scene, size, dict(params, **PLAIN_COMPOSITE))
        chain.draw(steps)
        return chain.read(steps[-1].output)

    return upsample_floors(gl, size, [float(c) for c in scene.light_uv(*size)[0]], effect, peak, render)
