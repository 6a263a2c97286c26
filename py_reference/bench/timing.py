"""Timing a group of cases: blocks of cases in pairs with the group's baseline
(pairing.py), in visits spread over the run (each visit some of the rounds; the pairs of
all visits summarised together), then the drift checks: the baseline's spread over the
group's cases and against the other scenes' at the same size, a group past the bound
timed again and, if it stays past, marked drifted; and a group timed while other
processes took a share of the machine (cpu_share.py) marked drifted."""

from __future__ import annotations

import os
import statistics
from typing import Callable

from . import cpu_share
from .cases import Case
from .gpu_chain import GpuChain, renamed
from .pairing import Paired, draws_per_unit, spread, summarise, time_interleaved

# A group's baseline times the same draw for every case: its medians over the cases may
# spread this far (greatest over least) before the group is timed again (RETIMES at most)
# and then marked drifted. The same bound holds a group's baseline against the other
# scenes' at that size. Measured on this machine (2026-12-18, llvmpipe, 2 cores): over
# the four minutes of one group the baseline's medians spread 1.73x, while the group's
# paired ratios matched another scene's of another day's run to within about 10 % (the
# committed run's colonnade, timed unpaired, was 2.2x off). So the bound is where the
# machine's state changes within a group by more than pairing is shown to absorb.
DRIFT_BOUND = 2.0
RETIMES = 2
# Cases drawn between two baseline draws (pairing.py). One baseline draw then serves four
# cases: with 5 pairs a case costs 6/20 of a baseline draw per pair, where pairing each
# case alone cost one (the fog's baseline, 64 steps at full resolution, 2.9 s a draw at
# 1280x720 on llvmpipe, was most of the 2026-12-18 run's timing). Most rounds of four last
# two to five baseline draws; the dearest (the march's 128 and 256 steps beside two cheap
# cases) about eight, some 25 s at 1280x720, still well inside the minutes over which
# this machine's state was seen to change.
BLOCK_CASES = 4
# A timed unit lasts at least this long (pairing.py): a case of a few milliseconds is
# timed in units of several draws, so that the fixed cost of each glFinish-bracketed
# timing is spread over them. Measured on this machine (2026-12-22, llvmpipe, 2 cores):
# window_wall's 16 graded taps at half resolution, 640x360, took 8.6 ms a draw timed
# alone and 5.8 ms a draw timed eight at a time; between two whole runs timed one draw a
# unit, every draw of that group gained 1.1-1.4 ms (its 6 ms cases 18 %, its 38 ms
# baseline 5 %), and its target's ratio moved 10.9 %, intervals apart. 30 ms is a little
# under that group's baseline draw (38 ms), the shortest baseline of a run here, which
# stays one draw a unit: there the two sides' units are alike and the cost cancels; beside
# the others (150 ms to 3 s) it falls to a few per cent of a short case.
UNIT_MS = 30.0
# A block of cases whose baseline ran more than 10 % slower than the group's usual is
# timed again after the group (twice at most, the fastest attempt kept). Measured on
# this machine (2026-12-22, llvmpipe, 2 cores, timing units on): in one run the screen
# colonnade group at 640x360 had two blocks whose baseline ran 12-18 % slower than the
# rest (48.5-51.5 ms against 38.9-44.9); their 5 ms cases ran 50-80 % slower than in
# the next run, so their ratios were 20-43 % off it, the winner's intervals apart. In
# the same two runs the other groups' blocks stayed within about 10 % of their usual.
SLOW_BLOCK_BOUND = 1.10
BLOCK_RETIMES = 2
# A group during whose timing other processes took more than this share of the
# machine's CPU time (cpu_share.py) is marked drifted: its ratios are not findings. It is
# not timed again: what shares the machine for a group's minutes (another job, a
# neighbour) is seldom gone a minute later, and the slow-block rule takes the short
# stretches. Measured on this machine (2026-12-24, llvmpipe, 2 cores): the groups of two
# quiet runs 0.0-1.1 %; beside `--busy-core` its spinner took 36-41 % (of the two cores:
# llvmpipe's threads keep some of its core), and a run there before this rule had one
# target speed-up 32 % below the quiet run's (screen space, colonnade, 1280x720: 12.7x
# against 8.6x) and three more with intervals apart, no group marked.
SHARED_BOUND = 0.10
# A whole run times every group in this many visits, each some of its rounds (5 pairs:
# 3 in a first pass over the run's groups, 2 in a second pass over them in the same
# order), and a case's ratio and interval are over the pairs of all its visits. Why: this machine's
# state changes over minutes, and a group's rounds timed back to back sample one
# stretch of it. Measured on this machine (2026-12-24, llvmpipe, 2 cores): in two runs
# one after the other, the screen-space colonnade at 1280x720 (the first group timed)
# read 11.1x (11.0-12.4) and 12.7x (12.5-12.8), and the march colonnade at 640x360 2.74x
# (2.68-2.79) and 2.63x (2.60-2.66): each run's interval held its own minutes and not the
# other's. With pairs tens of minutes apart an interval says what the run's span of
# states did to the ratio, which is what a second run meets. The second pass keeps the
# first's order, so that every group's visits are a whole pass apart: a pass back in
# reverse left the groups at its turn two visits a minute or two apart, one stretch of
# the machine again. Measured (2026-12-24, the reverse order): the last group of the
# pass, screen space on the window wall at 640x360, had its visits 1.5 minutes apart,
# and its target read 5.50x (4.94-5.95) in that run against 7.40x (6.48-7.54) in the
# next, its 3 ms case 44 % slower throughout both visits while its baseline moved 7 %.
VISITS = 2


def time_cases(
    chain: GpuChain,
    clock,
    cases: list[Case],
    baseline: Case,
    pairs: int,
    label: str,
    progress=None,
    unit_ms: float = UNIT_MS,
) -> dict:
    """Every case timed in `pairs` pairs with the baseline, in blocks of BLOCK_CASES, in
    units of at least unit_ms (pairing.py); the baseline's steps, and each case's of a
    block, drawn into textures of their own (so that no draw resizes another's targets),
    let go after the block; a block timed while the machine was slow timed again
    (retime_slow_blocks). Returns each case's timing fields, its pairs ("paired") and the
    group's drift: the spread of the baseline's medians over the group's cases, the
    blocks timed again, the load average before and after and others' share of the CPU."""
    base_steps = timed_frame(chain, baseline, "baseline ")
    draw_baseline = lambda: chain.draw(base_steps)  # noqa: E731
    base_draws = draws_per_unit(clock.time_ms, draw_baseline, unit_ms)  # compiled and warm for the group
    load_before = os.getloadavg()
    cpu_before = cpu_share.sample()
    blocks = [cases[first : first + BLOCK_CASES] for first in range(0, len(cases), BLOCK_CASES)]

    def time_block(index: int) -> list[Paired]:
        block = blocks[index]
        steps = [timed_frame(chain, c, f"block {k} ") for k, c in enumerate(block)]
        draws = [lambda s=s: chain.draw(s) for s in steps]
        paired = time_interleaved(
            clock.time_ms, draw_baseline, draws, pairs, unit_ms=unit_ms, baseline_draws=base_draws
        )
        chain.discard([name for name in chain.textures if name.startswith("block ")])
        return paired

    timed_blocks = [time_block(i) for i in range(len(blocks))]
    again = retime_slow_blocks(timed_blocks, time_block)
    others = cpu_share.others_share(cpu_before, cpu_share.sample())
    paired = [p for block in timed_blocks for p in block]
    timed = [case_record(p) for p in paired]
    medians = [t["baseline_ms_median"] for t in timed]
    drift = {
        "baseline_ms_median": statistics.median(medians),
        "baseline_spread": spread(medians),
        "baseline_draws_per_unit": base_draws,
        "blocks": len(blocks),
        "blocks_timed_again": len(again),
        "load_before": list(load_before),
        "load_after": list(os.getloadavg()),
        "others_cpu": others,
    }
    if progress:
        report(label, cases, timed, [f"{i + 1}" for i in again], len(blocks), progress)
    return {"cases": timed, "paired": paired, "drift": drift}


def case_record(p: Paired) -> dict:
    """The timing fields of a case's record, from its pairs."""
    return {
        "time_ms_median": statistics.median(p.case_ms),
        "time_ms_min": min(p.case_ms),
        "time_ms_max": max(p.case_ms),
        **p.record(),
    }


def visit_rounds(pairs: int, visits: int = VISITS) -> list[int]:
    """The rounds of each visit: `pairs` split as evenly as it goes, the first visits
    taking the odd ones (5 in 2: 3 and 2), none empty."""
    visits = max(1, min(visits, pairs))
    return [pairs // visits + (1 if v < pairs % visits else 0) for v in range(visits)]


def time_in_visits(timers: list, pairs: int, progress=None) -> None:
    """Each timer (with .visit(rounds) and .label) visited VISITS times with its share of
    the `pairs` rounds (visit_rounds): every group in turn, and again in the same order,
    so that each group's visits are a pass apart (VISITS)."""
    rounds = visit_rounds(pairs)
    for v, count in enumerate(rounds):
        for timer in timers:
            if progress:
                print(f"[timing] visit {v + 1} of {len(rounds)}: {timer.label}", file=progress, flush=True)
            timer.visit(count)


def merge_visits(visits: list[dict]) -> dict:
    """A group's visits (time_cases' results, each some of its rounds) as one timing:
    each case's pairs from every visit summarised together (its draws a unit the first
    visit's: the times are per draw), the baseline's spread over the merged medians, the
    blocks timed again over all visits, the load before the first and after the last, and
    others' share of the CPU the greatest of any visit's (a visit beside a neighbour
    shares the group's interval)."""
    first, last = visits[0], visits[-1]
    paired = [
        summarise(
            [b for v in visits for b in v["paired"][i].baseline_ms],
            [c for v in visits for c in v["paired"][i].case_ms],
            first["paired"][i].draws_per_unit,
        )
        for i in range(len(first["paired"]))
    ]
    timed = [case_record(p) for p in paired]
    medians = [t["baseline_ms_median"] for t in timed]
    shares = [v["drift"]["others_cpu"] for v in visits if v["drift"]["others_cpu"] is not None]
    drift = {
        **first["drift"],
        "baseline_ms_median": statistics.median(medians),
        "baseline_spread": spread(medians),
        "blocks_timed_again": sum(v["drift"]["blocks_timed_again"] for v in visits),
        "load_after": last["drift"]["load_after"],
        "others_cpu": max(shares) if shares else None,
        "visits": len(visits),
    }
    return {"cases": timed, "paired": paired, "drift": drift}


def report(label: str, cases: list[Case], timed: list[dict], again: list[str], blocks: int, progress) -> None:
    """Each case's time and ratio on the progress stream, and the blocks timed again."""
    for case, t in zip(cases, timed):
        print(
            f"[{label}] {case.method}, {case.setting}: {t['time_ms_median']:.2f} ms"
            + (f" ({t['draws_per_unit']} draws a unit)" if t["draws_per_unit"] > 1 else "")
            + f", ratio {t['time_ratio']:.3g} ({t['time_ratio_low']:.3g}-{t['time_ratio_high']:.3g})",
            file=progress,
            flush=True,
        )
    if again:
        print(
            f"[{label}] timed again, its baseline slow: block {', '.join(again)} of {blocks}",
            file=progress,
            flush=True,
        )


def _block_baseline(block: list[Paired]) -> float:
    return statistics.median(statistics.median(p.baseline_ms) for p in block)


def retime_slow_blocks(
    blocks: list[list[Paired]],
    time_block: Callable[[int], list[Paired]],
    bound: float = SLOW_BLOCK_BOUND,
    retimes: int = BLOCK_RETIMES,
) -> list[int]:
    """blocks[i] holds block i's timed cases (their pairs). A block
    whose baseline ran slower than `bound` times the group's usual (the lower quartile of
    the blocks' baseline medians) is timed again, time_block(i), up to `retimes` times,
    keeping the attempt whose baseline ran fastest (in place). Returns the blocks timed
    again. The baseline does the same work in every block, so its time says how fast the
    machine was; a slow stretch slows a short draw more than its baseline (a fixed cost of
    each pass grows with it), which pairing does not cancel."""
    bases = sorted(_block_baseline(b) for b in blocks)
    usual = bases[len(bases) // 4]
    again = []
    for i in range(len(blocks)):
        for _ in range(retimes):
            if _block_baseline(blocks[i]) <= bound * usual:
                break
            attempt = time_block(i)
            if i not in again:
                again.append(i)
            if _block_baseline(attempt) < _block_baseline(blocks[i]):
                blocks[i] = attempt
    return again


def timed_frame(chain: GpuChain, case: Case, prefix: str) -> list:
    """The steps of the case's steady-state frame (its last), every target its own
    (`prefix` + name, so that no other draw resizes or overwrites it); for a held view the
    frames before it are drawn now into the same prefixed targets, so that the timed frame
    reads its own history, whatever was drawn before."""
    frames = [case.build(chain, frame) for frame in range(case.frames)]
    flat = renamed([step for steps in frames for step in steps], prefix)
    at = len(flat) - len(frames[-1])
    chain.draw(flat[:at])
    return flat[at:]


def timed_within_bound(key, time_group, progress, first: dict | None = None) -> dict:
    """Time a group (or take `first`, its drift as timed already, for its first attempt);
    while its baseline's medians spread past DRIFT_BOUND over its cases, time it again
    (RETIMES at most); still past the bound, it is marked drifted and its ratios are not
    quoted as findings. So is a group timed while other processes took more than
    SHARED_BOUND of the machine."""
    family, scene, size = key
    attempts = []
    for attempt in range(1 + RETIMES):
        drift = first if attempt == 0 and first is not None else time_group()
        attempts.append(drift["baseline_spread"])
        if drift["baseline_spread"] <= DRIFT_BOUND:
            break
        print(
            f"[drift] {family} {scene} {size[0]}x{size[1]}: the baseline's medians spread "
            f"{drift['baseline_spread']:.2f}x over the group (bound {DRIFT_BOUND:g}x)"
            + ("; timing it again" if attempt < RETIMES else "; marked drifted"),
            file=progress,
            flush=True,
        )
    shared = shared_machine(drift)
    if shared:
        print(
            f"[drift] {family} {scene} {size[0]}x{size[1]}: other processes took {drift['others_cpu']:.0%} of the "
            f"machine's CPU while it was timed (bound {SHARED_BOUND:.0%}); marked drifted",
            file=progress,
            flush=True,
        )
    return {
        "family": family,
        "scene": scene,
        "width": size[0],
        "height": size[1],
        **drift,
        "attempts": attempts,
        "drifted": drift["baseline_spread"] > DRIFT_BOUND or shared,
    }


def shared_machine(drift: dict) -> bool:
    """Whether other processes took more than SHARED_BOUND of the machine while the group
    was timed (unknown, as in results from before the check: no)."""
    others = drift.get("others_cpu")
    return others is not None and others > SHARED_BOUND


def check_across_scenes(groups: list[dict], timers: dict, progress) -> None:
    """The baseline does the same work on every scene of one size (the screen-space blur
    exactly; the march nearly: its early exit depends on the fog). A group whose baseline
    median lies further than DRIFT_BOUND from the others' median is timed again
    (timers[(family, scene, size)](), which uploads its scene's inputs); if it still does,
    it is marked drifted."""
    by_size: dict[tuple, list[dict]] = {}
    for g in groups:
        by_size.setdefault((g["family"], g["width"], g["height"]), []).append(g)
    for (family, width, height), same in by_size.items():
        if len(same) < 2:
            continue
        for g in same:
            others = statistics.median(o["baseline_ms_median"] for o in same if o is not g)
            g["across_scenes"] = g["baseline_ms_median"] / others
            if spread([g["baseline_ms_median"], others]) <= DRIFT_BOUND:
                continue
            print(
                f"[drift] {family} {g['scene']} {width}x{height}: its baseline took {g['across_scenes']:.2f}x the "
                f"other scenes'; timing it again",
                file=progress,
                flush=True,
            )
            key = (family, g["scene"], (width, height))
            again = timed_within_bound(key, timers[key], progress)
            g.update({k: v for k, v in again.items() if k != "attempts"}, attempts=g["attempts"] + again["attempts"])
            g["across_scenes"] = g["baseline_ms_median"] / others
            g["drifted"] = g["drifted"] or spread([g["baseline_ms_median"], others]) > DRIFT_BOUND
