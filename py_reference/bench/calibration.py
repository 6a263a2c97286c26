"""What one bilinear tap costs on this driver: shaders/peers/tap_rate.frag with 8 and 136
taps per pixel; the difference over 128 taps removes the fixed cost of a pass. Each
blur's achieved fraction of that rate is its taps per pixel divided by its time. On a busy
machine or a tiny image the two passes' times can come out in the wrong order; then the
cost is not known (None), never negative."""

from __future__ import annotations

import statistics

import numpy as np

from .clock import Clock
from .gpu_chain import GpuChain, Step

FEW, MANY = 8, 136


def tap_cost(chain: GpuChain, clock: Clock, size, repeats: int) -> dict:
    rng = np.random.default_rng(7)
    chain.upload("calibration_source", rng.random((size[1], size[0], 4), dtype=np.float32))
    program = chain.peer_program("peers/tap_rate.frag")
    medians = {}
    for taps in (FEW, MANY):
        step = Step(
            program,
            {"source": "calibration_source"},
            "calibration",
            size,
            {"output_size": (float(size[0]), float(size[1])), "taps": taps},
        )
        medians[taps] = statistics.median(clock.repeat(lambda: chain.draw([step]), repeats))
    per_tap_ns = 1e6 * (medians[MANY] - medians[FEW]) / ((MANY - FEW) * size[0] * size[1])
    known = per_tap_ns > 0
    return {
        "ns_per_tap": per_tap_ns if known else None,
        "taps_per_second": 1e9 / per_tap_ns if known else None,
        "pass_ms": {str(k): v for k, v in medians.items()},
    }


def tap_cost_text(ns_per_tap: float | None) -> str:
    if ns_per_tap is None:
        return (
            "The cost of one bilinear tap could not be measured in this run (the calibration's times were out of "
            "order)."
        )
    return f"One bilinear tap costs {ns_per_tap:.3g} ns on this driver."


def calibration_draw(chain: GpuChain, size):
    """One draw of the tap-rate program, for choosing the clock (clock.choose_clock)."""
    chain.upload("clock_source", np.zeros((size[1], size[0], 4), np.float32))
    step = Step(
        chain.peer_program("peers/tap_rate.frag"),
        {"source": "clock_source"},
        "clock",
        size,
        {"output_size": (float(size[0]), float(size[1])), "taps": MANY},
    )
    return lambda: chain.draw([step])
