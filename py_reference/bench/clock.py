"""Timing GPU work. GL timer queries are the right clock where the driver implements them
faithfully. Mesa's llvmpipe does not: it rasterises on worker threads after the query
has ended, so a draw that takes 650 ms by the wall clock reads as 17-30 ms, and the very
first query returns 2^32 - 1 ns. So the clock is chosen per driver by a calibration draw:
timer queries when they agree with glFinish-bracketed wall time, else the latter (which
is exact on a CPU rasteriser, where the GPU is the CPU)."""

from __future__ import annotations

import platform
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import moderngl

AGREEMENT = 0.25  # timer query and finished wall time within 25 %: trust the query


@dataclass
class Clock:
    ctx: moderngl.Context
    kind: str  # "gl_timer_query" or "wall_after_finish"

    def time_ms(self, draw: Callable[[], None]) -> float:
        """Milliseconds of GPU work that draw() issues."""
        self.ctx.finish()  # nothing earlier may be counted
        if self.kind == "gl_timer_query":
            query = self.ctx.query(time=True)
            with query:
                draw()
            self.ctx.finish()
            return query.elapsed / 1e6
        start = time.perf_counter()
        draw()
        self.ctx.finish()
        return 1000 * (time.perf_counter() - start)

    def repeat(self, draw: Callable[[], None], repeats: int, warmup: int = 1) -> list[float]:
        for _ in range(warmup):
            self.time_ms(draw)
        return [self.time_ms(draw) for _ in range(repeats)]


CHECK_MS = 50.0  # the check draw must take this long, so that call overheads do not matter


def choose_clock(ctx: moderngl.Context, one_draw: Callable[[], None]) -> tuple[Clock, dict]:
    """The clock to use, from a few timings of a long draw with both clocks. On a real
    GPU one calibration draw takes microseconds, where the wall clock measures mostly
    Python and glFinish; so the draw is repeated until it takes CHECK_MS by the wall."""
    query_clock, wall_clock = Clock(ctx, "gl_timer_query"), Clock(ctx, "wall_after_finish")
    count = 1
    while wall_clock.time_ms(lambda: [one_draw() for _ in range(count)]) < CHECK_MS and count < 1 << 16:
        count *= 2

    def draw():
        for _ in range(count):
            one_draw()

    query_clock.time_ms(draw)  # the first query of a context may be invalid
    query = statistics.median(query_clock.time_ms(draw) for _ in range(3))
    wall = statistics.median(wall_clock.time_ms(draw) for _ in range(3))
    agree = abs(query - wall) <= AGREEMENT * wall
    evidence = {
        "timer_query_ms": round(query, 3),
        "wall_after_finish_ms": round(wall, 3),
        "agree": agree,
        "draws": count,
    }
    return (query_clock if agree else wall_clock), evidence


def cpu_name() -> str:
    """The CPU's model name, for the results' machine record."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"
