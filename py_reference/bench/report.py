"""The benchmark's outputs: CSV (one row per case), JSON (everything, the committed
form), a markdown table with the targets, and an error-against-time plot with the
Pareto front marked. A target names, per family, scene and size, the fastest case that
looks converged (metrics.LOOKS_CONVERGED: HDR-FLIP mean and 99th percentile) in one
frame, and its speed-up over the family's baseline in the same run. Files are written
whole to a temporary name and renamed."""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from pathlib import Path

from .figures import article_figures
from .metrics import LOOKS_CONVERGED
from .report_markdown import markdown
from .report_plot import error_vs_time_png
from .targets import froxel_targets, targets

COLUMNS = (
    "family",
    "scene",
    "width",
    "height",
    "method",
    "setting",
    "time_ms_median",
    "time_ms_min",
    "time_ms_max",
    "time_ratio",
    "time_ratio_low",
    "time_ratio_high",
    "baseline_ms_median",
    "pairs",
    "taps_per_pixel",
    "passes",
    "frames",
    "rmse",
    "psnr",
    "max_error",
    "flip",
    "flip_p99",
    "looks_converged",
    "tap_rate_fraction",
)


def atomic_write(path: Path, data: bytes) -> None:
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


def write_csv(results: dict, path: Path) -> None:
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for r in results["records"]:
        writer.writerow(r)
    atomic_write(path, text.getvalue().encode())


def write_json(results: dict, path: Path) -> None:
    data = dict(results, targets=targets(results), looks_converged=LOOKS_CONVERGED)
    if results.get("froxel"):
        data["froxel_targets"] = froxel_targets(results)
    data["figures"] = article_figures(data)  # what the article's text quotes (site/vite.config.mjs)
    atomic_write(path, (json.dumps(data, indent=1, allow_nan=False, default=_finite) + "\n").encode())


def _finite(value):
    raise TypeError(f"not JSON: {value!r}")


def write_plot(results: dict, path: Path) -> None:
    atomic_write(path, error_vs_time_png(results))


def write_markdown(results: dict, path: Path) -> None:
    atomic_write(path, markdown(results).encode())


def write_all(results: dict, out_dir: Path) -> list[Path]:
    """Every output rendered first, then each renamed into place: a failure while
    rendering leaves the old set whole. Every interval is written quoted (pairing.py's
    widen_intervals: a run from before the quoted intervals is widened here)."""
    from ..errors import HarnessError
    from .pairing import widen_intervals

    results = widen_intervals(results)
    if not results["records"]:
        raise HarnessError("the benchmark measured nothing (every scene's sun behind the camera?); nothing written")
    staged = tempfile.mkdtemp(dir=out_dir if out_dir.is_dir() else None, prefix=".bench.")
    try:
        staging = Path(staged)
        for name, write in (
            ("results.json", write_json),
            ("results.csv", write_csv),
            ("results.md", write_markdown),
            ("error_vs_time.png", write_plot),
        ):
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
