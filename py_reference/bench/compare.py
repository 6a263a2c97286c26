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
# Two runs whose bilinear tap cost (calibration.py) differs by more than this factor ran on
# different hosts, or one of them beside other work. Measured: the quiet runs of one host
# 2.05-2.51 ns (four runs, 2026-12-22: 1.22x); the host of 2026-12-24, the same kind of
# machine, 1.17 ns, where the march's target speed-ups came out 9-13 % lower than the
# other host's and the screen's up to 26 % higher; a busy core 1.53x and 1.68x its host's
# quiet cost. A ratio belongs to its host, so such a pair is said to be no check.
OTHER_HOST = 1.5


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
    taps = tuple(r.get("calibration", {}).get("ns_per_tap") for r in (first, second))
    other_host = None not in taps and max(taps) / min(taps) > OTHER_HOST
    return {"targets": rows, "cases": spread, "bound": bound, "tap_ns": taps, "other_host": other_host}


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
    first_ns, second_ns = result.get("tap_ns", (None, None))
    if first_ns and second_ns:
        lines.append(
            f"\nOne bilinear tap cost {first_ns:.2f} ns in {first_label} and {second_ns:.2f} ns in {second_label}"
            + (
                f": more than {OTHER_HOST:g}x apart, so they ran on different hosts or one beside other work, "
                "and a ratio moves with the host: compare quiet runs of one host."
                if result.get("other_host")
                else "."
            )
        )
    return "\n".join(lines)
