"""The benchmark's outputs: CSV (one row per case), JSON (everything, the committed
form), a markdown table with the targets of issue 5, and an error-against-time plot with
the Pareto front marked. Files are written whole to a temporary name and renamed."""
from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from pathlib import Path

from .pareto import pareto_front

COLUMNS = ("family", "scene", "width", "height", "method", "setting", "time_ms_median", "time_ms_min", "time_ms_max",
           "time_ratio", "taps_per_pixel", "frames", "rmse", "psnr", "max_error", "flip", "tap_rate_fraction")
TARGETS = {"screen": 10.0, "march": 4.0}  # speed-up over the baseline at equal or lower RMSE


def _atomic_write(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(data)
        os.chmod(tmp, 0o644)  # mkstemp makes it private; results are for everyone
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def groups(records: list[dict]) -> dict[tuple, list[dict]]:
    """Records by (family, scene, width, height), in the order they ran."""
    out: dict[tuple, list[dict]] = {}
    for r in records:
        out.setdefault((r["family"], r["scene"], r["width"], r["height"]), []).append(r)
    return out


def front_of(records: list[dict]) -> list[dict]:
    return [records[i] for i in pareto_front([(r["time_ms_median"], r["rmse"]) for r in records])]


def targets(results: dict) -> list[dict]:
    """Per group: the fastest case at or under the baseline's RMSE, and its speed-up.
    Only cases that converge to the baseline's own look compete: an error against
    another look (classic at other tap counts, the peers) is not the same error."""
    out = []
    for (family, scene, width, height), records in groups(results["records"]).items():
        base = results["baselines"][family]
        baseline = next((r for r in records if (r["method"], r["setting"]) == (base["method"], base["setting"])), None)
        if baseline is None:
            continue
        good = [r for r in records if r["rmse"] <= baseline["rmse"] and r is not baseline
                and r["look"] == baseline["look"]]
        best = min(good, key=lambda r: r["time_ms_median"], default=None)
        speedup = baseline["time_ms_median"] / best["time_ms_median"] if best else None
        out.append({"family": family, "scene": scene, "width": width, "height": height,
                    "baseline": f"{base['method']}, {base['setting']}", "baseline_rmse": baseline["rmse"],
                    "baseline_ms": baseline["time_ms_median"],
                    "best": f"{best['method']}, {best['setting']}" if best else None,
                    "best_rmse": best["rmse"] if best else None, "speedup": speedup,
                    "target": TARGETS[family], "met": bool(speedup and speedup >= TARGETS[family])})
    return out


def write_csv(results: dict, path: Path) -> None:
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for r in results["records"]:
        writer.writerow(r)
    _atomic_write(path, text.getvalue().encode())


def write_json(results: dict, path: Path) -> None:
    data = dict(results, targets=targets(results))
    _atomic_write(path, (json.dumps(data, indent=1, allow_nan=False, default=_finite) + "\n").encode())


def _finite(value):
    raise TypeError(f"not JSON: {value!r}")


def _number(value, digits=3) -> str:
    if value is None:
        return "-"
    if value == float("inf"):
        return "inf"
    return f"{value:.{digits}g}"


def markdown(results: dict) -> str:
    m = results["machine"]
    lines = [f"# Run time against error\n",
             f"Measured {results['generated']} on {m['cpu']} ({m['cpus']} cores), {m['gl_renderer']}; "
             f"clock: {m['clock']}; median of {results['repeats']} runs after a warm-up (min-max in brackets). "
             f"Errors against a converged reference of the same look: RMSE and max as fractions of the effect's "
             f"peak, PSNR in dB, mean HDR-FLIP. Ratio: time over the family's baseline in the same run. "
             f"One bilinear tap costs {results['calibration']['ns_per_tap']:.3g} ns on this driver.\n"]
    lines.append("## Targets\n\n| family | scene | size | baseline (RMSE, ms) | fastest at equal or lower RMSE | "
                 "RMSE | speed-up | target | met |\n|---|---|---|---|---|---:|---:|---:|---|")
    for t in targets(results):
        lines.append(f"| {t['family']} | {t['scene']} | {t['width']}x{t['height']} | {t['baseline']} "
                     f"({_number(t['baseline_rmse'])}, {t['baseline_ms']:.1f}) | {t['best'] or '-'} | "
                     f"{_number(t['best_rmse'])} | {_number(t['speedup'])}x | {t['target']:g}x | "
                     f"{'yes' if t['met'] else 'no'} |")
    if results.get("upsample_floors"):
        lines.append("\n## Upsample floors\n\nThe error reduced-resolution rays keep however many taps they take: the "
                     "converged blur (4096 taps) at half or quarter resolution, upsampled, against the converged blur "
                     "at full resolution; and the share of its square in the composite's near-light box (its default "
                     "radius, a fraction of the image height, around the light).\n\n| scene | size | rays | floor RMSE | near-light share | "
                     "RMSE without it | radius | pixels in the box |\n|---|---|---|---:|---:|---:|---:|---:|")
        for f in results["upsample_floors"]:
            lines.append(f"| {f['scene']} | {f['width']}x{f['height']} | {f['resolution']} | {_number(f['rmse'])} | "
                         f"{f['near_light_share']:.1%} | {_number(f['rmse_without_near_light'])} | "
                         f"{f['near_light_radius']:g} | {f['near_light_pixels']:.2%} |")
    for (family, scene, width, height), records in groups(results["records"]).items():
        front = {id(r) for r in front_of(records)}
        lines.append(f"\n## {family}: {scene}, {width}x{height}\n")
        if records[0].get("composite_ms"):
            floor = records[0]["composite_ms"]
            lines.append(f"Every case ends in the composite that adds its rays to the scene; with full-resolution "
                         f"rays it took {floor:.2f} ms alone (one median, as noisy as the rest).\n")
        lines.append("| method | setting | ms | ratio | taps/px | RMSE | PSNR | max | FLIP | tap rate | front |\n"
                     "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
        for r in records:
            lines.append(
                f"| {r['method']} | {r['setting']} | {r['time_ms_median']:.2f} ({r['time_ms_min']:.2f}-"
                f"{r['time_ms_max']:.2f}) | {_number(r['time_ratio'])} | {_number(r['taps_per_pixel'])} | "
                f"{_number(r['rmse'])} | {_number(r['psnr'])} | {_number(r['max_error'])} | {_number(r['flip'])} | "
                f"{_number(r['tap_rate_fraction'], 2)} | {'*' if id(r) in front else ''} |")
    return "\n".join(lines) + "\n"


def write_markdown(results: dict, path: Path) -> None:
    _atomic_write(path, markdown(results).encode())


def write_plot(results: dict, path: Path) -> None:
    """RMSE against time ratio, one panel per group, log-log; the front joined by a line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grouped = groups(results["records"])
    columns = len({(w, h) for (_, _, w, h) in grouped})
    rows = -(-len(grouped) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(6.4 * columns, 5.0 * rows), squeeze=False)
    for ax in axes.flat[len(grouped):]:
        ax.set_visible(False)
    for ax, ((family, scene, width, height), records) in zip(axes.flat, grouped.items()):
        methods = sorted({r["method"] for r in records})
        for k, method in enumerate(methods):
            mine = [r for r in records if r["method"] == method]
            ax.scatter([r["time_ms_median"] for r in mine], [r["rmse"] for r in mine], s=22, label=method,
                       marker="os^vD<>p"[k % 8])
        front = front_of(records)
        ax.plot([r["time_ms_median"] for r in front], [r["rmse"] for r in front], color="black", lw=1,
                label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("time per frame, ms (median)")
        ax.set_ylabel("RMSE, fraction of the effect's peak")
        ax.set_title(f"{family}: {scene}, {width}x{height}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{results['machine']['gl_renderer']}, {results['generated']}", fontsize=9)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    _atomic_write(path, buffer.getvalue())


def write_all(results: dict, out_dir: Path) -> list[Path]:
    """Every output rendered first, then each renamed into place: a failure while
    rendering leaves the old set whole."""
    from ..errors import HarnessError

    if not results["records"]:
        raise HarnessError("the benchmark measured nothing (every scene's sun behind the camera?); nothing written")
    staged = tempfile.mkdtemp(dir=out_dir if out_dir.is_dir() else None, prefix=".bench.")
    try:
        staging = Path(staged)
        for name, write in (("results.json", write_json), ("results.csv", write_csv),
                            ("results.md", write_markdown), ("error_vs_time.png", write_plot)):
            write(results, staging / name)
        out_dir.mkdir(parents=True, exist_ok=True)
        written = []
        for file in sorted(staging.iterdir()):
            os.replace(file, out_dir / file.name)
            written.append(out_dir / file.name)
        return written
    finally:
        for leftover in Path(staged).glob("*"):
            leftover.unlink()
        Path(staged).rmdir()
