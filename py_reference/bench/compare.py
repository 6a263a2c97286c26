"""`bench-compare A B`: two runs' results side by side, the check of a ratio by a second
run. For each target (a group's fastest case that looks converged): the speed-up and
interval in each run, whether the intervals overlap and how far apart the speed-ups lie;
for every case the two runs share, how far its paired ratio moved. A target that moved
more than the bound, or whose intervals do not overlap, is named, unless a run marked
its group drifted (then it was no finding in that run)."""

from __future__ import annotations

import statistics

from .targets import speedup_of, targets

TARGET_BOUND = 0.20  # issue 20: no target speed-up more than 20 % apart between two quiet runs


def _key(r: dict) -> tuple:
    return (r["family"], r["scene"], r["width"], r["height"])


def compare(first: dict, second: dict, bound: float = TARGET_BOUND) -> dict:
    a_targets = {_key(t): t for t in targets(first)}
    b_targets = {_key(t): t for t in targets(second)}
    b_records = {(*_key(r), r["method"], r["setting"]): r for r in second["records"]}
    rows = []
    for key, a in a_targets.items():
        b = b_targets.get(key)
        if b is None or not a["speedup"]:
            continue
        # The second run's speed-up of the first run's winner (the same case, paired again),
        # and its own winner's: a winner that changed is not a contradiction by itself.
        same = b_records.get((*key, a["best_method"], a["best_setting"]))
        again = speedup_of(same) if same else (None, None, None)
        overlap = again[0] is not None and again[1] <= a["speedup_high"] and a["speedup_low"] <= again[2]
        moved = again[0] / a["speedup"] - 1 if again[0] else None
        drifted = a["drifted"] or b["drifted"]
        rows.append(
            {
                "group": key,
                "case": a["best"],
                "first": (a["speedup"], a["speedup_low"], a["speedup_high"]),
                "second": again,
                "second_best": b["best"],
                "second_best_speedup": (b["speedup"], b["speedup_low"], b["speedup_high"]),
                "overlap": overlap,
                "moved": moved,
                "drifted": drifted,
                "holds": drifted or (overlap and moved is not None and abs(moved) <= bound),
            }
        )
    moves = []
    for r in first["records"]:
        other = b_records.get((*_key(r), r["method"], r["setting"]))
        if other:
            moves.append(other["time_ratio"] / r["time_ratio"] - 1)
    spread = {
        "cases": len(moves),
        "median_abs": statistics.median(abs(m) for m in moves) if moves else None,
        "p90_abs": sorted(abs(m) for m in moves)[int(0.9 * (len(moves) - 1))] if moves else None,
        "max_abs": max((abs(m) for m in moves), default=None),
    }
    return {"targets": rows, "cases": spread, "bound": bound}


def table(result: dict, first_label: str, second_label: str) -> str:
    def text(s):
        return "-" if not s or s[0] is None else f"{s[0]:.3g}x ({s[1]:.3g}-{s[2]:.3g})"

    lines = [
        f"| group | fastest that looks converged ({first_label}) | speed-up, {first_label} | "
        f"same case, {second_label} | overlap | moved | {second_label}'s own fastest | holds |",
        "|---|---|---:|---:|---|---:|---|---|",
    ]
    for r in result["targets"]:
        family, scene, width, height = r["group"]
        moved = "-" if r["moved"] is None else f"{r['moved']:+.1%}"
        lines.append(
            f"| {family} {scene} {width}x{height} | {r['case']} | {text(r['first'])} | {text(r['second'])} | "
            f"{'yes' if r['overlap'] else 'no'} | {moved} | {r['second_best']}: "
            f"{text(r['second_best_speedup'])} | "
            f"{'drifted' if r['drifted'] else 'yes' if r['holds'] else 'NO'} |"
        )
    c = result["cases"]
    if c["cases"]:
        lines.append(
            f"\nEvery case both runs timed ({c['cases']}): its paired ratio moved by a median of "
            f"{c['median_abs']:.1%}, 90th percentile {c['p90_abs']:.1%}, at most {c['max_abs']:.1%}."
        )
    return "\n".join(lines)
