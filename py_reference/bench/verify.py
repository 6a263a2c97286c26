"""`bench --verify`: replay a few cases of committed results, each paired with its
baseline as the run paired them (in its timed units), and fail, naming them, where a replayed ratio falls
outside the committed interval widened by TOLERANCE. The cases replayed are the targets'
(the ratios the article quotes) and then others drawn at random (seeded), so that a
committed run whose ratios this machine cannot reproduce is found before it is quoted."""

from __future__ import annotations

import random
import sys
from pathlib import Path

from ..errors import HarnessError
from ..json_file import read_json
from ..scene_file import load_scene, scene_files
from .calibration import calibration_draw
from .run import BASELINES, CLOCK_CHECK_SIZE, upload_scene
from .targets import targets
from .timing import shared_machine, time_cases

# A replayed ratio may lie this far (as a factor) outside the committed interval. The
# interval holds a run's own pair-to-pair scatter; between two whole runs on this machine,
# one right after the other (2026-12-22), the ratios moved further than that: by a median
# of 2.8 %, 11.8 % at the 90th percentile, the targets' by at most 16 %.
TOLERANCE = 0.25
DEFAULT_CASES = 6
NEEDED = ("family", "scene", "width", "height", "method", "setting", "time_ratio", "time_ratio_low", "time_ratio_high")


def load_results(path: Path, option: str = "--against") -> dict:
    """A results.json of `bench`, checked for what replaying and reporting it need."""
    results = read_json(path, f"the benchmark's results ({option})")
    records = results.get("records") if isinstance(results, dict) else None
    if not records or not all(isinstance(r, dict) for r in records):
        raise HarnessError(f"{option} {path}: no benchmark records in it")
    if any("time_ratio_low" not in r for r in records):
        raise HarnessError(
            f"{option} {path}: its ratios have no intervals: it predates paired timing; run `bench` again"
        )
    incomplete = next((r for r in records if any(r.get(k) is None for k in NEEDED)), None)
    if incomplete is not None:
        missing = next(k for k in NEEDED if incomplete.get(k) is None)
        raise HarnessError(f"{option} {path}: a record has no {missing}")
    if not isinstance(results.get("baselines"), dict) or set(results["baselines"]) != {
        r["family"] for r in records
    } | set(results["baselines"]):
        raise HarnessError(f"{option} {path}: it names no baseline for some of its families")
    return results


def chosen(results: dict, count: int, seed: int) -> list[dict]:
    """The targets' cases first (in the order of the run), then others at random; never a baseline."""
    records = results["records"]
    baseline = {f: (b["method"], b["setting"]) for f, b in results["baselines"].items()}
    is_baseline = lambda r: (r["method"], r["setting"]) == baseline[r["family"]]  # noqa: E731
    best = {
        (t["family"], t["scene"], t["width"], t["height"], t["best_method"], t["best_setting"])
        for t in targets(results)
    }
    quoted = [
        r
        for r in records
        if (r["family"], r["scene"], r["width"], r["height"], r["method"], r["setting"]) in best and not is_baseline(r)
    ]
    rest = [r for r in records if r not in quoted and not is_baseline(r)]
    random.Random(seed).shuffle(rest)
    return (quoted + rest)[:count]


def verify(
    path: Path, count: int = DEFAULT_CASES, tolerance: float = TOLERANCE, seed: int = 0, progress=None
) -> list[dict]:
    """Each replayed case: committed ratio and interval, replayed ratio and interval, and
    whether it holds. Raises HarnessError for results this machine cannot replay."""
    progress = progress or sys.stderr  # the stream of the call, not of the import
    from ..gl_context import create_context, renderer
    from ..gl_passes import GLPasses
    from .clock import choose_clock
    from .gpu_chain import GpuChain
    from .march_methods import march_cases
    from .screen_methods import screen_cases

    results = load_results(path)
    if count < 1:
        raise HarnessError("--cases: at least 1")
    if tolerance < 0:
        raise HarnessError("--tolerance: at least 0")
    picked = chosen(results, count, seed)
    if not picked:
        raise HarnessError(f"--against {path}: it has no case but the baselines")
    files = {f.stem: f for f in scene_files()}
    unknown = sorted({r["scene"] for r in picked} - set(files))
    if unknown:
        raise HarnessError(f"--against {path}: no scene {unknown[0]!r} in scenes/ to replay it on")
    gl = GLPasses(create_context())
    chain = GpuChain(gl)
    rows = []
    try:
        committed_on = results.get("machine", {}).get("gl_renderer")
        if committed_on and committed_on != renderer(gl.ctx):
            raise HarnessError(
                f"--against {path}: measured on {committed_on}, and this is {renderer(gl.ctx)}: "
                "ratios of another driver are not comparable"
            )
        clock, _ = choose_clock(gl.ctx, calibration_draw(chain, CLOCK_CHECK_SIZE))
        if clock.kind != results.get("machine", {}).get("clock", clock.kind):
            raise HarnessError(
                f"--against {path}: timed with {results['machine']['clock']}, this driver's is {clock.kind}"
            )
        pairs = int(results.get("pairs", results.get("repeats", 5)))
        by_group: dict[tuple, list[dict]] = {}
        for r in picked:
            by_group.setdefault((r["scene"], r["width"], r["height"], r["family"]), []).append(r)
        for (scene_name, width, height, family), wanted in by_group.items():
            scene, size = load_scene(files[scene_name]), (width, height)
            upload_scene(gl, chain, scene, size)
            cases, _ = (screen_cases if family == "screen" else march_cases)(gl, scene, size)
            by_name = {(c.method, c.setting): c for c in cases}
            baseline = by_name[BASELINES[family]]
            for r in wanted:
                case = by_name.get((r["method"], r["setting"]))
                if case is None:
                    raise HarnessError(
                        f"--against {path}: {family} case {r['method']}, {r['setting']} is not in "
                        "this benchmark any more"
                    )
                label = f"{family} {scene_name} {width}x{height} {r['method']}, {r['setting']}"
                # Timed as the run timed it: in units of its unit_ms (none before units).
                group = time_cases(
                    chain, clock, [case], baseline, pairs, label, unit_ms=float(results.get("unit_ms", 0.0))
                )
                (timed,) = group["cases"]
                low, high = r["time_ratio_low"] / (1 + tolerance), r["time_ratio_high"] * (1 + tolerance)
                rows.append(
                    {
                        "case": label,
                        "committed": r["time_ratio"],
                        "committed_low": r["time_ratio_low"],
                        "committed_high": r["time_ratio_high"],
                        "replayed": timed["time_ratio"],
                        "replayed_low": timed["time_ratio_low"],
                        "replayed_high": timed["time_ratio_high"],
                        "holds": low <= timed["time_ratio"] <= high,
                        "others_cpu": group["drift"]["others_cpu"],
                    }
                )
                # A replay beside other processes (timing.py's SHARED_BOUND) is said: the likely
                # reason a ratio falls outside.
                shared = shared_machine(group["drift"])
                print(
                    f"[verify] {label}: committed {r['time_ratio']:.3g} ({r['time_ratio_low']:.3g}-"
                    f"{r['time_ratio_high']:.3g}), replayed {timed['time_ratio']:.3g}"
                    f"{'' if rows[-1]['holds'] else '  OUTSIDE'}"
                    + (f"  (other processes took {rows[-1]['others_cpu']:.0%} of the CPU)" if shared else ""),
                    file=progress,
                    flush=True,
                )
    finally:
        chain.release()
        gl.ctx.release()
    return rows


def table(rows: list[dict], tolerance: float) -> str:
    lines = [
        f"| case | committed ratio (interval) | replayed ratio (interval) | within the interval "
        f"widened by {tolerance:.0%} |",
        "|---|---:|---:|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {r['committed']:.3g} ({r['committed_low']:.3g}-{r['committed_high']:.3g}) | "
            f"{r['replayed']:.3g} ({r['replayed_low']:.3g}-{r['replayed_high']:.3g}) | "
            f"{'yes' if r['holds'] else 'NO'} |"
        )
    return "\n".join(lines)
