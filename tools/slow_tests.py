"""Writes tests/slow_tests.json, the tests `make test-fast` leaves out, from what a run
measured: `python tools/slow_tests.py LOG`, where LOG is the output of a whole run with
pytest's `--durations=0 --durations-min=0` (e.g. `PYTEST_ADDOPTS="--durations=0
--durations-min=0" make test > LOG`).

A test is slow when its call took SLOW_CALL_S or more, or its setup took SLOW_SETUP_S or
more (a fixture of its module doing the work: tests/conftest.py then leaves out every
test of that module that uses the fixture, so the cost does not move to the next one).
The file is written whole or not at all; a log without a durations table is refused."""

from __future__ import annotations

import json
import os
import re
import sys
import tempfile
from datetime import date
from pathlib import Path

SLOW_CALL_S = 0.3
SLOW_SETUP_S = 3.0
OUT = Path(__file__).resolve().parent.parent / "tests" / "slow_tests.json"
ROW = re.compile(r"^\s*(\d+(?:\.\d+)?)s (setup|call|teardown)\s+(tests/\S+::\S+)\s*$")


def measured(log: str) -> tuple[dict[str, float], dict[str, float]]:
    """{nodeid: seconds} of the calls and of the setups in a pytest durations table."""
    calls: dict[str, float] = {}
    setups: dict[str, float] = {}
    for line in log.splitlines():
        row = ROW.match(line)
        if row is None:
            continue
        seconds, when, nodeid = float(row.group(1)), row.group(2), row.group(3)
        if when == "call":
            calls[nodeid] = seconds
        elif when == "setup":
            setups[nodeid] = seconds
    return calls, setups


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: python tools/slow_tests.py LOG  (a run's output with --durations=0 --durations-min=0)")
        return 2
    path = Path(argv[0])
    try:
        log = path.read_text(errors="replace")
    except OSError as error:
        print(f"slow_tests: cannot read {path}: {error.strerror}")
        return 2
    calls, setups = measured(log)
    if not calls:
        print(f"slow_tests: {path} has no durations table (run pytest with --durations=0 --durations-min=0)")
        return 2
    document = {
        "about": (
            "tests `make test-fast` leaves out (tests/conftest.py marks them slow), measured by a whole run on "
            f"{date.today().isoformat()} and written by tools/slow_tests.py: a call of {SLOW_CALL_S} s or more, "
            f"or a setup of {SLOW_SETUP_S} s or more (its module's fixture: every test of the module using it)"
        ),
        "calls": {n: s for n, s in sorted(calls.items()) if s >= SLOW_CALL_S},
        "setups": {n: s for n, s in sorted(setups.items()) if s >= SLOW_SETUP_S},
    }
    handle, temporary = tempfile.mkstemp(dir=OUT.parent, prefix=".slow_tests.", suffix=".json")
    with os.fdopen(handle, "w") as out:
        json.dump(document, out, indent=1)
        out.write("\n")
    os.replace(temporary, OUT)
    print(f"{OUT.name}: {len(document['calls'])} slow calls, {len(document['setups'])} slow setups")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
