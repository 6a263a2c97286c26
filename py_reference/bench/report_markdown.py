"""The benchmark's results as markdown (results.md): every group's cases with their
times, paired ratios and errors, the targets, the drift checks and the froxel study."""

from __future__ import annotations

from .calibration import tap_cost_text
from .march_default import describe, march_default, verdict
from .metrics import LOOKS_CONVERGED
from .targets import FROXEL_CLOSED_FORM_P99, FROXEL_SPEEDUP, PER_PIXEL_HALF, front_of, froxel_targets, groups, targets


def _froxel_markdown(results: dict) -> list[str]:
    study, met = results.get("froxel"), froxel_targets(results)
    if not study:
        return []
    lines = [
        "\n## Froxel grid\n",
        f"Homogeneous fog against its closed form (open sky, {study['closed_form'][0]['width']}x"
        f"{study['closed_form'][0]['height']}), error as a fraction of the peak in-scattered light; target: 99th "
        f"percentile <= {FROXEL_CLOSED_FORM_P99:g}.\n",
        "| case | grid | p99 | max | transmittance p99 |\n|---|---|---:|---:|---:|",
    ]
    for r in study["closed_form"]:
        lines.append(
            f"| {r['case']} | {r['grid']} | {_number(r['p99'])} | {_number(r['max'])} | "
            f"{_number(r['transmittance_p99'])} |"
        )
    lines += [
        f"\nAt 1280x720: the fastest froxel case that looks converged against the per-pixel march of "
        f"{PER_PIXEL_HALF[1]} (its FLIP mean / p99 beside it); target {FROXEL_SPEEDUP:g}x.\n",
        "| scene | per-pixel 64 half (ms, FLIP) | fastest froxel that looks converged | ms | speed-up |\n"
        "|---|---|---|---:|---:|",
    ]
    for r in met["speedups"]:
        lines.append(
            f"| {r['scene']} | {_number(r['per_pixel_ms'], 4)} ({_number(r['per_pixel_flip'])} / "
            f"{_number(r['per_pixel_flip_p99'])}) | {r['best'] or 'none'} | {_number(r['best_ms'], 4)} | "
            f"{_speedup_text(r)} |"
        )
    lines += [
        f"\nCost of a frame of the default grid with its history, by screen size ({study['scene']}), beside the "
        f"per-pixel march of {PER_PIXEL_HALF[1]}; 1920x1080 over 640x360: "
        f"{_number(met['flatness'])}x for the grid.\n",
        "| size | grid | grid ms | per-pixel ms | speed-up (pairs, interval) |\n|---|---|---:|---:|---:|",
    ]
    for r in study["scaling"]:
        lines.append(
            f"| {r['width']}x{r['height']} | {r['grid']} | {r['froxel_ms']:.1f} | {r['per_pixel_ms']:.1f} | "
            f"{_speedup_text(r)} |"
        )
    first = study["moving_camera"][0]
    lines += [
        f"\nA moving camera ({study['scene']}, sideways, {first['frames']} frames, scored on frames "
        f"{first['scored']}): each frame against the ground truth of that frame (the march of the same shadow "
        f"maps, full resolution, many steps). RMSE of the in-scattered light (of its peak), mean HDR-FLIP of "
        f"the frame.\n",
        "| step per frame | method | RMSE | FLIP |\n|---|---|---:|---:|",
    ]
    for r in study["moving_camera"]:
        lines.append(f"| {r['step_m'] * 100:g} cm | {r['method']} | {_number(r['rmse'])} | {_number(r['flip'])} |")
    wins = ", ".join(f"{float(k) * 100:g} cm: {'yes' if v else 'no'}" for k, v in met["history_wins"].items())
    lines.append(
        f"\nThe grid's history closer to the truth (RMSE) than the better of its frames without history: {wins}."
    )
    return lines


def _number(value, digits=3) -> str:
    if value is None:
        return "-"
    if value == float("inf"):
        return "inf"
    return f"{value:.{digits}g}"


def _speedup_text(row: dict) -> str:
    if row.get("speedup") is None:
        return "-"
    text = f"{row['speedup']:.3g}x ({row['speedup_low']:.3g}-{row['speedup_high']:.3g})"
    return text + (", drifted" if row.get("drifted") else "")


def _load(values) -> str:
    return "unknown" if not values else " / ".join(f"{v:.2f}" for v in values)


def _confidence(results: dict) -> str:
    levels = {r["interval_confidence"] for r in results["records"] if r.get("interval_confidence") is not None}
    return "a " + "/".join(f"{c:.1%}" for c in sorted(levels)) if levels else "a"


def _drift_markdown(results: dict) -> list[str]:
    """The drift checks: each group's baseline spread over its cases and against the other scenes."""
    if not results.get("groups"):
        return []
    lines = [
        f"## Drift\n\nThe baseline is timed beside every case of its group. Its medians over the group's cases "
        f"may spread (greatest over least) at most {results['drift_bound']:g}x, and a group's baseline median may "
        "lie at most as far from the other scenes' at the same size; a group past either is timed again, and "
        "marked drifted if it stays past (its speed-ups are then not findings)"
        + (
            f"; so is a group timed while other processes took more than {results['shared_bound']:.0%} of the "
            "machine's CPU time (others' CPU)"
            if results.get("shared_bound") is not None
            else ""
        )
        + ".\n",
        "| family | scene | size | baseline ms | spread over the cases | against the other scenes | timed | "
        "load before / after | others' CPU | drifted |\n|---|---|---|---:|---:|---:|---:|---|---:|---|",
    ]
    for g in results["groups"]:
        lines.append(
            f"| {g['family']} | {g['scene']} | {g['width']}x{g['height']} | {g['baseline_ms_median']:.1f} | "
            f"{g['baseline_spread']:.3f}x | {_number(g.get('across_scenes'))}x | {len(g['attempts'])} | "
            f"{_load(g['load_before'][:1])} / {_load(g['load_after'][:1])} | {_share(g.get('others_cpu'))} | "
            f"{'yes' if g['drifted'] else 'no'} |"
        )
    return lines + [""]


def _share(others: float | None) -> str:
    return "-" if others is None else f"{others:.1%}"  # "-": not measured (before 2026-12-24, or no /proc)


def _pairing(results: dict) -> str:
    """How the run paired its draws (pairing.py): blocks, or (before 2026-12-22) each case alone in ABBA order."""
    block = results.get("block_cases")
    if block is None:
        return "ABBA order, each case alone"
    text = f"blocks of {block} cases between shared baseline draws, the baseline interpolated to each case's draw"
    unit = results.get("unit_ms")
    if unit:  # since 2026-12-22's second session: short draws timed several to a unit
        text += f"; a draw timed in units of at least {unit:g} ms (several draws of a short one)"
    visits = results.get("visits", 1)
    if visits > 1:  # since 2026-12-24's second session: a group's rounds spread over the run
        # Until 2026-12-24's third session the second pass went back over the groups in reverse.
        if results.get("visit_order") == "same":
            text += f"; the rounds in {visits} visits over the run, every group in turn in each, a pass apart"
        else:
            text += f"; the rounds in {visits} visits over the run, every group in turn, the second in reverse"
    return text


def _widened(results: dict) -> str:
    """How the quoted intervals were widened past the pairs' own (since 2026-12-24's third session)."""
    share = results.get("between_runs")
    return f", widened by {share * 100:g} % each way for what differs between runs" if share else ""


def march_default_table(results: dict) -> list[str]:
    """The ray-marching demo's default at each size against the winner (march_default.py)."""
    lines = [
        "\n## The ray-marching demo's default\n\nThe fog at the manifest's defaults, as the screen's size "
        "chooses them (integration and resolution auto), against the winner: of the single-frame settings "
        "that look converged on every scene of the size, the one whose slowest scene is the fastest. "
        "Speed-ups over the baseline, with their intervals.\n\n"
        "| size | default | its speed-up by scene | converged | winner | its speed-up by scene | verdict |\n"
        "|---|---|---|---|---|---|---|"
    ]
    sizes = sorted({(r["width"], r["height"]) for r in results["records"] if r["family"] == "march"}, reverse=True)
    for width, height in sizes:
        found = march_default(results, width, height)
        if found is None:
            continue

        def by_scene(records: dict) -> str:
            return "; ".join(f"{s} {_speedup_text(_as_speedup(r)) if r else '-'}" for s, r in records.items())

        lines.append(
            f"| {width}x{height} | {describe(found['values'])} | {by_scene(found['scenes'])} | "
            f"{found['converged']} of {found['scene_count']} | {found['winner'] or '-'} | "
            f"{by_scene(found['winner_scenes']) or '-'} | {verdict(found)} |"
        )
    return lines


def _as_speedup(record: dict) -> dict:
    if not record.get("time_ratio"):
        return {"speedup": None}
    return {
        "speedup": 1 / record["time_ratio"],
        "speedup_low": 1 / record["time_ratio_high"],
        "speedup_high": 1 / record["time_ratio_low"],
    }


def markdown(results: dict) -> str:
    m = results["machine"]
    lines = [
        "# Run time against error\n",
        f"Measured {results['generated']} on {m['cpu']} ({m['cpus']} cores), {m['gl_renderer']}; "
        f"clock: {m['clock']}; each case timed in {results.get('pairs', results['repeats'])} pairs with its "
        f"group's baseline after a warm-up ({_pairing(results)}): ms is the case's median (min-max in "
        f"brackets), the ratio the median of the pairs' ratios "
        f"with its interval ({_confidence(results)} distribution-free interval of that median{_widened(results)}). "
        f"Load average "
        f"{_load(m.get('load_average_start'))} at the start, {_load(m.get('load_average_end'))} at the end. "
        f"Errors against a converged reference of the same look: RMSE and max as fractions of the effect's "
        f"peak, PSNR in dB, mean HDR-FLIP. {tap_cost_text(results['calibration']['ns_per_tap'])}\n",
    ]
    if results.get("errors_from"):
        source = results["errors_from"]
        lines.append(
            f"This run timed every case; its errors are those of the run of {source['generated']} "
            f"(`{source['path']}`), measured by the same shaders, scenes, harness code and driver "
            f"(`bench --errors-from`: the same sources).\n"
        )
    lines += _drift_markdown(results)
    bounds = ", ".join(f"{k.replace('_', ' ')} <= {v:g}" for k, v in LOOKS_CONVERGED.items())
    lines.append(
        f"## Targets\n\nA case looks converged when its HDR-FLIP against the converged look has {bounds}. "
        "The fastest single-frame case that does, per group, and its speed-up over the baseline; the held "
        "view is the accumulated case with the lowest mean FLIP.\n\n"
        "| family | scene | size | baseline (ms, FLIP mean / p99) | fastest that looks converged | FLIP mean / p99 | "
        "speed-up (interval) | target | met | held view: mean FLIP |\n|---|---|---|---|---|---|---:|---:|---|---|"
    )
    for t in targets(results):
        held = f"{t['held_view']}: {_number(t['held_view_flip'])}" if t["held_view"] else "-"
        lines.append(
            f"| {t['family']} | {t['scene']} | {t['width']}x{t['height']} | {t['baseline']} "
            f"({t['baseline_ms']:.1f}, {_number(t['baseline_flip'])} / {_number(t['baseline_flip_p99'])}) | "
            f"{t['best'] or '-'} | {_number(t['best_flip'])} / {_number(t['best_flip_p99'])} | "
            f"{_speedup_text(t)} | {t['target']:g}x | {'yes' if t['met'] else 'no'} | {held} |"
        )
    lines += march_default_table(results)
    if results.get("upsample_floors"):
        lines.append(
            "\n## Upsample floors\n\nThe error reduced-resolution rays keep however many taps they take: the "
            "converged blur (4096 taps) at half or quarter resolution, upsampled, against the converged blur "
            "at full resolution; and the share of its square in the composite's near-light box (its default "
            "radius, a fraction of the image height, around the light).\n\n| scene | size | rays | floor RMSE | "
            "near-light share | RMSE without it | radius | pixels in the box |\n|---|---|---|---:|---:|---:|---:|---:|"
        )
        for f in results["upsample_floors"]:
            lines.append(
                f"| {f['scene']} | {f['width']}x{f['height']} | {f['resolution']} | {_number(f['rmse'])} | "
                f"{f['near_light_share']:.1%} | {_number(f['rmse_without_near_light'])} | "
                f"{f['near_light_radius']:g} | {f['near_light_pixels']:.2%} |"
            )
    lines += _froxel_markdown(results)
    for (family, scene, width, height), records in groups(results["records"]).items():
        front = {id(r) for r in front_of(records)}
        lines.append(f"\n## {family}: {scene}, {width}x{height}\n")
        if records[0].get("composite_ms"):
            floor = records[0]["composite_ms"]
            lines.append(
                f"Every case ends in the composite that adds its rays to the scene; with full-resolution "
                f"rays it took {floor:.2f} ms alone (one median, as noisy as the rest).\n"
            )
        lines.append(
            "| method | setting | ms | ratio (interval) | taps/px | passes | RMSE | PSNR | max | FLIP | FLIP p99 | "
            "converged | tap rate | front |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---|"
        )
        for r in records:
            lines.append(
                f"| {r['method']} | {r['setting']} | {r['time_ms_median']:.2f} ({r['time_ms_min']:.2f}-"
                f"{r['time_ms_max']:.2f}) | {_number(r['time_ratio'])} ({_number(r['time_ratio_low'])}-"
                f"{_number(r['time_ratio_high'])}) | {_number(r['taps_per_pixel'])} | "
                f"{r.get('passes') or '-'} | {_number(r['rmse'])} | {_number(r['psnr'])} | {_number(r['max_error'])} | "
                f"{_number(r['flip'])} | {_number(r['flip_p99'])} | {'yes' if r['looks_converged'] else ''} | "
                f"{_number(r['tap_rate_fraction'], 2)} | {'*' if id(r) in front else ''} |"
            )
    return "\n".join(lines) + "\n"
