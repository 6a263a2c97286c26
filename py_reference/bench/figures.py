"""The figures the article's performance section quotes, each derived from the results
(and the manifest's defaults) in one place: results.json carries them as `figures`, and
the site's build puts each into the text where it writes {{bench.NAME}}, so that a new
run cannot leave a sentence behind. A figure that a run cannot give (no case of that
kind in it) is the word "not measured", never a stale number."""

from __future__ import annotations

import math
import statistics

from ..manifest import load_manifest
from ..paths import SHADERS_DIR
from .march_default import describe, march_default, verdict
from .metrics import LOOKS_CONVERGED
from .targets import froxel_targets

MISSING = "not measured"
# The sizes the article's sentences name: the benchmark's default sizes (cli.py's --sizes).
ARTICLE_SIZES = ((1280, 720), (640, 360))


def _n(value: float, digits: int = 3) -> str:
    """A number as the article writes it: `digits` significant figures, no exponent above 1e-3."""
    if abs(value) >= 1e-3 or value == 0:
        text = f"{value:.{digits}g}"
        return text if "e" not in text else f"{value:.0f}"
    mantissa, exponent = f"{value:.{max(digits - 1, 0)}e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def _range(values: list, digits: int = 3, unit: str = "") -> str:
    values = [v for v in values if v is not None]  # a run without FLIP has no FLIP figures
    if not values:
        return MISSING
    low, high = _n(min(values), digits), _n(max(values), digits)
    return f"{low}{unit}" if low == high else f"{low}{unit} to {high}{unit}"


def _percent(value: float) -> str:
    return f"{value * 100:.{1 if value < 0.1 else 0}f} %"


def _speedup(row: dict) -> str:
    return f"{_n(row['speedup'])} times ({_n(row['speedup_low'])} to {_n(row['speedup_high'])})"


def article_figures(results: dict) -> dict[str, str]:
    records, targets = results["records"], results.get("targets") or []
    machine = results["machine"]
    out = {
        "run_date": results["generated"][:10],
        "cpus": str(machine["cpus"]),
        "cpu": machine["cpu"],
        "renderer": machine["gl_renderer"].split(" (")[0],
        "pairs": str(results.get("pairs", results["repeats"])),
        # A run before units (2026-12-22's first) timed every draw alone.
        "unit_ms": _n(results["unit_ms"]) if results.get("unit_ms") else MISSING,
        "bound_flip": _n(LOOKS_CONVERGED["flip"]),
        "bound_flip_p99": _n(LOOKS_CONVERGED["flip_p99"]),
    }
    confidence = {r["interval_confidence"] for r in records if r.get("interval_confidence") is not None}
    out["interval_confidence"] = _percent(min(confidence)) if confidence else MISSING
    # A run before the quoted intervals (2026-12-24's third session) quoted the pairs' own.
    out["between_runs"] = _percent(results["between_runs"]) if results.get("between_runs") else MISSING
    for family, base in results["baselines"].items():
        out[f"{family}_baseline_count"] = base["setting"].split()[0]  # "64 taps, full": 64
    screen = [t for t in targets if t["family"] == "screen"]
    out["screen_baseline_p99"] = _range([t["baseline_flip_p99"] for t in screen], 2)
    even = [r for r in records if r["method"] == "project: even midpoint taps"]
    most = {}
    for r in even:  # the most taps tried at each resolution
        most[r["resolution"]] = max(most.get(r["resolution"], 0), int(r["setting"].split()[0]))
    out["even_most_taps"] = " or ".join(str(t) for t in sorted(set(most.values()))) if most else MISSING
    out["even_most_taps_p99"] = _range(
        [
            r["flip_p99"]
            for r in even
            if int(r["setting"].split()[0]) == most[r["resolution"]] and r["flip_p99"] is not None
        ],
        2,
    )
    for width, height in ARTICLE_SIZES:  # always both, "not measured" in a run without one
        mine = [t for t in screen if (t["width"], t["height"]) == (width, height) and t["speedup"]]
        out[f"screen_speedups_{width}"] = (_range([t["speedup"] for t in mine], 3) + " times") if mine else MISSING
        out[f"screen_size_{width}"] = f"{width}x{height}"
        out[f"screen_drifted_{width}"] = str(sum(t["drifted"] for t in mine))
    out.update(_default_case(results))
    held = [t["held_view_flip"] for t in screen if t["held_view_flip"] is not None]
    out["held_view_flip"] = _range(held, 2)
    out["held_view_cases"] = "; ".join(sorted({t["held_view"] for t in screen if t["held_view"]})) or MISSING
    out.update(_denoise(records))
    out.update(_floors(results.get("upsample_floors") or []))
    out.update(_polar(records))
    march = [t for t in targets if t["family"] == "march"]
    out["march_best_speedup"] = _range([t["speedup"] for t in march if t["speedup"]], 2)
    out["march_best_cases"] = (
        "; ".join(sorted({f"{t['best_method']}, {t['best_setting']}" for t in march if t["speedup"]})) or MISSING
    )
    out["march_drifted"] = str(sum(t["drifted"] for t in march))
    for width, height in ARTICLE_SIZES:
        out.update(_march_default(results, width, height))
    out.update(_froxel(results))
    for key, method in (("threejs", "three.js legacy"), ("unreal", "Unreal light shafts"), ("pmndrs", "pmndrs/")):
        setting = next((r["setting"] for r in records if r["method"].startswith(method)), None)
        out[f"{key}_setting"] = setting.replace(", ", " at ") + " resolution" if setting else MISSING
    return out


def _default_case(results: dict) -> dict:
    """The sandbox's default screen-space setting (the manifest's defaults) among the cases:
    the project's blur with the default spacing, placement, resolution, upsample and taps."""
    manifest = load_manifest(SHADERS_DIR / "manifest.json")
    blur, composite = manifest.defaults("radial_blur"), manifest.defaults("composite")
    wanted = {
        "tap_spacing": blur["tap_spacing"],
        "tap_placement": blur["tap_placement"],
        "resolution": blur["rays_resolution"],
        "upsample": composite["rays_upsample"],
        "frames": 1,
    }
    mine = [
        r
        for r in results["records"]
        if r["family"] == "screen"
        and r["method"].startswith("project:")
        and all(r.get(k) == v for k, v in wanted.items())
        and r["setting"].startswith(f"{blur['samples']} taps,")
    ]
    groups = {(r["scene"], r["width"]) for r in results["records"] if r["family"] == "screen"}
    converged = sum(r["looks_converged"] for r in mine)
    return {
        "default_setting": f"{blur['samples']} {blur['tap_spacing']} taps at {blur['rays_resolution']} resolution",
        "default_converged": (
            MISSING
            if not mine
            else "on every scene at every size"
            if converged == len(groups)
            else f"in {converged} of the {len(groups)} scenes and sizes"
        ),
        "default_ratio": _range([r["time_ratio"] for r in mine], 2) if mine else MISSING,
    }


def _march_default(results: dict, width: int, height: int) -> dict:
    """The ray-marching demo's default at this size: its setting, its speed-ups, where it
    looks converged, and whether it is the winner (march_default.py)."""
    found = march_default(results, width, height)
    keys = ("march_default", "march_default_speedup", "march_default_converged", "march_default_verdict")
    if found is None or not found["measured"]:
        return {f"{k}_{width}": MISSING for k in keys}
    mine = list(found["scenes"].values())
    converged, count = found["converged"], found["scene_count"]
    return {
        f"march_default_{width}": describe(found["values"]),
        f"march_default_speedup_{width}": _range([1 / r["time_ratio"] for r in mine if r["time_ratio"]], 3) + " times",
        f"march_default_converged_{width}": "on every scene" if converged == count else f"on {converged} of {count}",
        f"march_default_verdict_{width}": verdict(found),
    }


def _denoise(records: list[dict]) -> dict:
    """How much the radial denoise changes a jittered frame's mean FLIP, setting for setting."""
    plain = {
        (r["scene"], r["width"], r["setting"]): r["flip"]
        for r in records
        if r["method"] == "project: graded jittered taps" and r["flip"]
    }
    changes = [
        r["flip"] / plain[(r["scene"], r["width"], r["setting"])] - 1
        for r in records
        if r["method"] == "project: graded jittered taps, radial denoise"
        and r["flip"]
        and (r["scene"], r["width"], r["setting"]) in plain
    ]
    if not changes:
        return {"denoise_flip_change": MISSING}
    change = statistics.median(changes)
    return {
        "denoise_flip_change": f"{'lowers' if change < 0 else 'raises'} a jittered frame's mean FLIP by "
        f"{_percent(abs(change))} (the median over its settings)"
    }


def _floors(floors: list[dict]) -> dict:
    if not floors:
        return {"floor_near_share": MISSING, "near_light_radius": MISSING, "near_light_pixels": MISSING}
    return {
        "floor_near_share": _percent(min(f["near_light_share"] for f in floors)),
        "near_light_radius": _percent(floors[0]["near_light_radius"]),
        "near_light_pixels": _range([f["near_light_pixels"] * 100 for f in floors], 2, " %"),
    }


def _polar(records: list[dict]) -> dict:
    polar = [r for r in records if r["method"] == "project: polar integral"]
    full = [r for r in polar if r["resolution"] == "full"]
    if not full:
        return {k: MISSING for k in ("polar_rmse", "polar_ratio", "polar_p99", "polar_grid_per_pixel")}
    per_pixel = [math.prod(int(n) for n in r["polar_grid"].split(" x ")) / (r["width"] * r["height"]) for r in full]
    return {
        "polar_rmse": _range([r["rmse"] for r in full], 2),
        "polar_ratio": _range([r["time_ratio"] for r in full], 2),
        "polar_p99": _range([r["flip_p99"] for r in full if r["flip_p99"] is not None], 2),
        "polar_grid_per_pixel": _range(per_pixel, 2),
    }


def _froxel(results: dict) -> dict:
    study, met = results.get("froxel"), froxel_targets(results)
    keys = (
        "froxel_small_size",
        "froxel_large_size",
        "froxel_mid_size",
        "moving_scene",
        "moving_steps",
        "froxel_history_wins",
        "froxel_flatness",
        "per_pixel_growth",
        "froxel_default_speedup",
        "froxel_converged",
        "froxel_not_converged",
        "per_pixel_history_worse",
    )
    if not study:
        return {k: MISSING for k in keys}
    scaling = {(r["width"], r["height"]): r for r in study["scaling"]}
    small, large = scaling.get((640, 360)), scaling.get((1920, 1080))
    at_720 = scaling.get((1280, 720))
    won = [s for s in met["speedups"] if s["speedup"]]
    lost = [s["scene"].replace("_", " ") for s in met["speedups"] if not s["speedup"]]
    moving: dict[float, dict] = {}
    for r in study["moving_camera"]:
        moving.setdefault(r["step_m"], {})[r["method"]] = r["rmse"]
    worse = [
        rows["per-pixel march + its history"] / rows["per-pixel march, jittered, no history"]
        for rows in moving.values()
    ]
    steps = sorted(moving)
    wins = sum(met["history_wins"].values())
    return {
        "froxel_small_size": f"{small['width']}x{small['height']}" if small else MISSING,
        "froxel_large_size": f"{large['width']}x{large['height']}" if large else MISSING,
        "froxel_mid_size": f"{at_720['width']}x{at_720['height']}" if at_720 else MISSING,
        "moving_scene": study["scene"].replace("_", " "),
        "moving_steps": ", ".join(_distance(m) for m in steps[:-1]) + f" or {_distance(steps[-1])}"
        if steps
        else MISSING,
        "froxel_history_wins": (
            "at every speed tried"
            if wins == len(met["history_wins"])
            else f"at {wins} of the {len(met['history_wins'])} speeds tried"
        ),
        "froxel_flatness": _n(large["froxel_ms"] / small["froxel_ms"], 2) if small and large else MISSING,
        "per_pixel_growth": _n(large["per_pixel_ms"] / small["per_pixel_ms"], 2) if small and large else MISSING,
        "froxel_default_speedup": _speedup(at_720) if at_720 else MISSING,
        "froxel_converged": "; ".join(
            f"on the {s['scene'].replace('_', ' ')}, {s['best']}, {_speedup(s)} faster" for s in won
        )
        or "on no scene",
        "froxel_not_converged": ", ".join(lost) or "none",
        "per_pixel_history_worse": _range(worse, 2),
    }


def _distance(metres: float) -> str:
    return f"{metres * 1000:g} mm" if metres < 0.01 else f"{metres * 100:g} cm"
