"""The benchmark's verdicts, from its records: the groups of cases timed together, the
Pareto front of time against error, and the targets (the fastest case that looks
converged, per scene and size, and its speed-up with its interval), for the screen-space
rays, the march and the froxel grid. Read by the report, the figures, --verify and
bench-compare."""

from __future__ import annotations

from .pareto import pareto_front

TARGETS = {"screen": ((1280, 10.0), (0, 5.0)), "march": ((0, 4.0),)}


def target_for(family: str, width: int) -> float:
    return next(speedup for least, speedup in TARGETS[family] if width >= least)


def groups(records: list[dict]) -> dict[tuple, list[dict]]:
    """Records by (family, scene, width, height), in the order they ran."""
    out: dict[tuple, list[dict]] = {}
    for r in records:
        out.setdefault((r["family"], r["scene"], r["width"], r["height"]), []).append(r)
    return out


def front_of(records: list[dict], metric: str = "rmse", time: str = "time_ms_median") -> list[dict]:
    """The records on the Pareto front of (time, metric); those without the metric (no
    FLIP measured) take no part. time: the case's median ms (the plot's axis) or its
    paired ratio to the baseline (the site's figure's axis)."""
    measured = [r for r in records if r[metric] is not None]
    return [measured[i] for i in pareto_front([(r[time], r[metric]) for r in measured])]


def drifted_groups(results: dict) -> set[tuple]:
    """The groups whose baseline drifted past the run's bound (run.py's drift checks)."""
    return {(g["family"], g["scene"], g["width"], g["height"]) for g in results.get("groups", []) if g["drifted"]}


def speedup_of(record: dict) -> tuple[float, float, float]:
    """A case's speed-up over its group's baseline and its interval, from the pairs."""
    return 1 / record["time_ratio"], 1 / record["time_ratio_high"], 1 / record["time_ratio_low"]


def targets(results: dict) -> list[dict]:
    """Per group: the fastest single-frame case that looks converged (by its paired ratio
    to the baseline), and its speed-up over the baseline with the pairs' interval. Only
    cases that converge to the baseline's own look compete: a look of its own (classic
    at other tap counts, the peers) is another picture. A drifted group's speed-up is
    kept but marked, and never counts as a target met."""
    out = []
    drifted = drifted_groups(results)
    for key, records in groups(results["records"]).items():
        family, scene, width, height = key
        base = results["baselines"][family]
        baseline = next((r for r in records if (r["method"], r["setting"]) == (base["method"], base["setting"])), None)
        if baseline is None:
            continue
        good = [r for r in records if r["looks_converged"] and r["frames"] == 1 and r["look"] == baseline["look"]]
        best = min(good, key=lambda r: r["time_ratio"], default=None)
        speedup, low, high = speedup_of(best) if best else (None, None, None)
        held = [r for r in records if r["frames"] > 1 and r["look"] == baseline["look"] and r["flip"] is not None]
        settled = min(held, key=lambda r: r["flip"], default=None)
        target = target_for(family, width)
        out.append(
            {
                "family": family,
                "scene": scene,
                "width": width,
                "height": height,
                "baseline": f"{base['method']}, {base['setting']}",
                "baseline_ms": baseline["baseline_ms_median"],
                "baseline_flip": baseline["flip"],
                "baseline_flip_p99": baseline["flip_p99"],
                "best": f"{best['method']}, {best['setting']}" if best else None,
                "best_method": best["method"] if best else None,
                "best_setting": best["setting"] if best else None,
                "best_flip": best["flip"] if best else None,
                "best_flip_p99": best["flip_p99"] if best else None,
                "speedup": speedup,
                "speedup_low": low,
                "speedup_high": high,
                "drifted": key in drifted,
                "target": target,
                "met": bool(speedup and speedup >= target and key not in drifted),
                "held_view": f"{settled['method']}, {settled['setting']}" if settled else None,
                "held_view_flip": settled["flip"] if settled else None,
            }
        )
    return out


# Issue 12's figures for the froxel grid: the closed form within 1e-2 of peak (99th
# percentile); at 1280x720, looking converged at 4x less time than the per-pixel march of
# 64 steps at half resolution; its history closer to each frame's truth than none.
FROXEL_CLOSED_FORM_P99 = 1e-2
FROXEL_SPEEDUP = 4.0
# A history within this share of no history (by FLIP mean and p99 both under bench-orbit,
# by RMSE in the moving-camera table) is even with it: the article quotes three digits,
# which cannot tell them apart. (The per-pixel history
# starts again whenever the view moves, so under the orbit it is none; the grid's drops
# what moved FROXEL_HISTORY_MOTION froxels or more, and kept only froxels that hardly
# moved: within 0.03 % of none on the shipped scenes.)
EVEN = 1e-3
PER_PIXEL_HALF = ("half resolution + bilateral upsample", "64 steps, half")


def froxel_targets(results: dict) -> dict | None:
    """The froxel grid against its targets, from the sweep's records and froxel_study's tables."""
    study = results.get("froxel")
    if not study:
        return None
    speedups = []
    for (family, scene, width, height), records in groups(results["records"]).items():
        if family != "march" or (width, height) != (1280, 720):
            continue
        base = next((r for r in records if (r["method"], r["setting"]) == PER_PIXEL_HALF), None)
        good = [r for r in records if r["method"].startswith("froxel") and r["looks_converged"]]
        best = min(good, key=lambda r: r["time_ratio"], default=None)
        # Both are paired with the group's baseline: the speed-up is the ratio of their
        # ratios, its interval the widest the two intervals allow.
        both = best is not None and base is not None
        speedups.append(
            {
                "scene": scene,
                "per_pixel_ms": base["time_ms_median"] if base else None,
                "per_pixel_flip": base["flip"] if base else None,
                "per_pixel_flip_p99": base["flip_p99"] if base else None,
                "best": f"{best['method']}, {best['setting']}" if best else None,
                "best_ms": best["time_ms_median"] if best else None,
                "speedup": base["time_ratio"] / best["time_ratio"] if both else None,
                "speedup_low": base["time_ratio_low"] / best["time_ratio_high"] if both else None,
                "speedup_high": base["time_ratio_high"] / best["time_ratio_low"] if both else None,
            }
        )
    scaling = {(r["width"], r["height"]): r["froxel_ms"] for r in study["scaling"]}
    moving = {}
    for r in study["moving_camera"]:
        moving.setdefault(r["step_m"], {})[r["method"]] = r
    # Against the better of the grid's two frames without history (at the froxels' centres or
    # jittered), by more than EVEN: a history that dropped nearly all it held (the
    # froxels moved FROXEL_HISTORY_MOTION or more) is even with none, not a win.
    history_wins = {
        step: rows["froxel grid + its history"]["rmse"]
        < (1 - EVEN)
        * min(
            rows[name]["rmse"]
            for name in ("froxel grid, no history", "froxel grid, jittered, no history")
            if name in rows
        )
        for step, rows in moving.items()
    }
    return {
        "closed_form_p99": max(r["p99"] for r in study["closed_form"]),
        "closed_form_met": all(r["p99"] <= FROXEL_CLOSED_FORM_P99 for r in study["closed_form"]),
        "speedups": speedups,
        "speedup_met": [s["scene"] for s in speedups if s["speedup"] and s["speedup"] >= FROXEL_SPEEDUP],
        "flatness": scaling[(1920, 1080)] / scaling[(640, 360)]
        if (1920, 1080) in scaling and (640, 360) in scaling
        else None,
        "history_wins": {str(k): v for k, v in history_wins.items()},
    }
