"""How much of the machine other processes took while a group was timed: the CPU time
of the cores this process may run on (Linux's /proc/stat, their cpuN lines: user to
steal) less this process's own (all its threads, the rasteriser's included:
/proc/self/stat), over all the CPU time those cores had. A hypervisor's steal counts as
another's; a neighbour on cores the run cannot use does not. Where /proc is not there,
None (no check)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

_STAT = Path("/proc/stat")
_SELF = Path("/proc/self/stat")


@dataclass(frozen=True)
class CpuSample:
    total: int  # the run's cores' clock ticks, idle ones included
    busy: int  # of them, the ticks some process (or the hypervisor) had
    own: int  # this process's user and system ticks


def sample() -> CpuSample | None:
    try:
        mine = os.sched_getaffinity(0)
        total = busy = 0
        for line in _STAT.read_text().splitlines():
            name, *values = line.split() or [""]
            if not (name.startswith("cpu") and name[3:].isdigit() and int(name[3:]) in mine):
                continue
            user, nice, system, idle, iowait, irq, softirq, steal = (int(v) for v in values[:8])
            ticks = user + nice + system + idle + iowait + irq + softirq + steal
            total += ticks
            busy += ticks - idle - iowait
        # After the command's name (which may hold spaces), utime and stime are the 12th
        # and 13th fields (proc(5)).
        own = _SELF.read_text().rsplit(")", 1)[1].split()
        return CpuSample(total, busy, int(own[11]) + int(own[12])) if total else None
    except (OSError, ValueError, IndexError, AttributeError):  # no /proc, or no sched_getaffinity
        return None


def others_share(start: CpuSample | None, end: CpuSample | None) -> float | None:
    """The fraction of the machine's CPU time between two samples that other processes
    took (0: this process had the machine to itself, 0.5 on 2 cores: one core's worth)."""
    if start is None or end is None or end.total <= start.total:
        return None
    others = (end.busy - start.busy) - (end.own - start.own)
    return max(others, 0) / (end.total - start.total)
