"""What a run's errors depend on: every shader and scene file and every harness module
that renders or measures (by path, a sha256 of each), the driver, and the libraries that
compute the errors. The errors of a run are deterministic (a replay gives the same FLIP
to every digit), so a later run whose sources are all the same may take them from it
(`bench --errors-from`) and only time; a run with any source changed refuses them. The
modules that cannot change an error are left out: those that only read finished records
(the tables, plot, figures, targets, verify and compare), those that only time (the
clock, the pairing, the timing of a group, the CPU share, the tap calibration, the busy core), the
moving-camera study (bench-orbit's, which no case of bench runs) and this bookkeeping (this file, the
command line), so that mending a report or the timing keeps
a run's errors usable, and a run's own timing is what a second run checks."""

from __future__ import annotations

import hashlib

import numpy as np
import OpenImageIO as oiio

from ..paths import REPO_ROOT, SCENES_DIR, SHADERS_DIR

HARNESS_DIR = REPO_ROOT / "py_reference"
CANNOT_CHANGE_AN_ERROR = frozenset(
    [
        f"py_reference/bench/{name}.py"
        for name in (
            *("report", "report_markdown", "report_plot", "figures", "targets", "pareto", "compare", "verify"),
            "march_default",  # reads finished records, as the figures do
            *("clock", "pairing", "timing", "cpu_share", "calibration", "busy_core", "skips"),
            "orbit_study",  # bench-orbit's own study, a command of its own: no case of bench runs it
            "fingerprint",
        )
    ]
    + ["py_reference/cli_bench.py"]
)


def _files():
    yield from sorted(p for p in SHADERS_DIR.rglob("*") if p.is_file())
    yield from sorted(SCENES_DIR.glob("*.json"))
    yield from sorted(p for p in HARNESS_DIR.rglob("*.py") if "__pycache__" not in p.parts)


def sources(gl_renderer: str) -> dict[str, str]:
    """Each source's sha256 by its path in the repository, and the driver's and the
    libraries' versions."""
    out = {}
    for path in _files():
        name = path.relative_to(REPO_ROOT).as_posix()
        if name not in CANNOT_CHANGE_AN_ERROR:
            out[name] = hashlib.sha256(path.read_bytes()).hexdigest()
    out.update({"(GL renderer)": gl_renderer, "(OpenImageIO)": oiio.__version__, "(NumPy)": np.__version__})
    return out


def differing(earlier: dict[str, str], now: dict[str, str]) -> list[str]:
    """The sources that differ between two runs (changed, added or removed), sorted; a run
    that recorded a file since found unable to change an error is not held to it."""
    names = (set(earlier) | set(now)) - CANNOT_CHANGE_AN_ERROR
    return sorted(k for k in names if earlier.get(k) != now.get(k))
