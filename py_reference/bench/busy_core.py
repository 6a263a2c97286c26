"""A second process that keeps one core busy for as long as a run lasts: `bench
--busy-core` times everything beside it, to check that paired ratios hold on a loaded
machine (issue 20) where unpaired times would not. It spins in pure Python (no GL, no
NumPy threads) and ends with the run, whatever way the run ends."""

from __future__ import annotations

import contextlib
import multiprocessing


def _spin() -> None:
    x = 0
    while True:
        x = (x * 1103515245 + 12345) & 0x7FFFFFFF


@contextlib.contextmanager
def busy_core(enabled: bool = True):
    if not enabled:
        yield
        return
    spinner = multiprocessing.get_context("spawn").Process(target=_spin, daemon=True, name="busy-core")
    spinner.start()
    try:
        yield
    finally:
        spinner.terminate()
        spinner.join(timeout=5)
