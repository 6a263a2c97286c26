"""How much of the machine other processes took while a group was timed: the CPU time
of every core (Linux's /proc/stat: user to steal) less this process's own (all its
threads, the rasteriser's included: /proc/self/stat), over all the CPU time the cores
had. A hypervisor's steal counts as another's. Where /proc is not there, None (no check)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

_STAT = Path("/proc/stat")
_SELF = Path("/proc/self/stat")


@dataclass(frozen=True)
class CpuSample:
    total: int  # every core's clock ticks, idle ones included
    busy: int  # of them, the ticks some process (or the hypervisor) had
    own: int  # this process's user and system ticks


def sample() -> CpuSample | None:
    try:
        fields = [int(v) for v in _STAT.read_text().splitlines()[0].split()[1:9]]
        # After the command's name (which may hold spaces), utime and stime are the 12th
        # and 13th fields (proc(5)).
        own = _SELF.read_text().rsplit(")", 1)[1].split()
    except (OSError, ValueError, IndexError):
        return None
    user, nice, system, idle, iowait, irq, softirq, steal = fields
    return CpuSample(sum(fields), sum(fields) - idle - iowait, int(own[11]) + int(own[12]))


def others_share(start: CpuSample | None, end: CpuSample | None) -> float | None:
    """The fraction of the machine's CPU time between two samples that other processes
    took (0: this process had the machine to itself, 0.5 on 2 cores: one core's worth)."""
    if start is None or end is None or end.total <= start.total:
        return None
    others = (end.busy - start.busy) - (end.own - start.own)
    return max(others, 0) / (end.total - start.total)
