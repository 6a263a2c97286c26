"""Paired timing. A shared machine has slow minutes: a case timed minutes after its
baseline divides two moments of the machine, and one slow stretch moved a committed
ratio by 2.2x. So a case is timed in alternation with its baseline, and its ratio is the
median of its pairs' ratios.

A pair is one timed unit of the case (one draw, or several of a short one: below) and
the baseline at that moment: the two baseline units that bracket the case's, each time
per draw, interpolated linearly to the middle of the case's unit (so a steady
trend over the bracket cancels, as ABBA order cancels it for one case). The baseline is
drawn between rounds of a block of cases (B C1 C2 ... Ck B Ck ... C1 B ...), forward in
even rounds and backward in odd ones, so that no case always follows the baseline: one
baseline draw serves every case of the block, where pairing each case alone drew the
baseline once per pair of each case (on llvmpipe the fog's baseline is most of a whole
run's time). The interval is distribution-free: order statistics of the pair ratios
that hold the median with at least INTERVAL_CONFIDENCE (for 5 pairs, their least and
greatest: 1 - 2/2^5 = 93.75 %). That coverage assumes independent pairs; a case's
consecutive pairs share the baseline draw between their rounds, so it is nominal; and a
run's pairs sample its own minutes, not what differs from one run to the next, so the
interval a table quotes is theirs widened by BETWEEN_RUNS, measured between runs. What
says whether a ratio holds is a second run (bench-compare) and --verify.

A short draw is timed in units of several draws (draws_per_unit): each glFinish-bracketed
timing carries a fixed cost of its own (on llvmpipe, waking the rasteriser's threads and
waiting for them), which a case of a few milliseconds divided by a baseline of tens
would carry in its ratio at a weight the baseline does not. In a unit of at least
UNIT_MS (timing.py) the cost is spread over its draws: where the baseline's draw is
about that long, the two sides carry it alike and it cancels; beside a longer baseline
it is reduced to a small fraction of the case."""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass
from typing import Callable

INTERVAL_CONFIDENCE = 0.90
MAX_UNIT_DRAWS = 1024  # on a real GPU a draw can take microseconds: the timer query then counts many
# A quoted interval is the pairs' interval widened by this share each way (below it
# divided by 1 + BETWEEN_RUNS, above it times that): a run's pairs see its own minutes,
# not what differs from one run to the next. Measured on this machine (2026-12-24,
# llvmpipe, 2 cores): in two pairs of whole runs one after the other (594 and 620 cases
# timed by both) the pairs' intervals were apart in 12.1 % and 6.8 % of the cases, the
# gap between them up to 7.2 % and 8.1 % at the 99th percentile; widened by 4 % each
# way, 0.7 % and 1.3 % of the cases were apart. A third pair, after this was set, had
# 11.8 % of its cases apart (one target) with the pairs' intervals alone and 0.5 % (no
# target) with the quoted ones. The pairs' own stay in the records beside them.
BETWEEN_RUNS = 0.04


@dataclass
class Paired:
    baseline_ms: list[float]  # per pair: the baseline at the case's draw (interpolated), in the order drawn
    case_ms: list[float]
    ratios: list[float]  # case over baseline, per pair
    ratio: float  # the median of the pairs' ratios
    low: float  # the interval of that median
    high: float
    confidence: float  # the interval's coverage of the median (distribution-free)
    draws_per_unit: int = 1  # the case's draws in one timed unit (the times above are per draw)

    @property
    def quoted(self) -> tuple[float, float]:
        """The interval a table quotes: the pairs' widened by BETWEEN_RUNS each way."""
        return quoted_interval(self.low, self.high)

    def record(self) -> dict:
        """The fields a benchmark record keeps."""
        low, high = self.quoted
        return {
            "time_ratio": self.ratio,
            "time_ratio_low": low,
            "time_ratio_high": high,
            "pairs_ratio_low": self.low,
            "pairs_ratio_high": self.high,
            "baseline_ms_median": statistics.median(self.baseline_ms),
            "pairs": len(self.ratios),
            "interval_confidence": self.confidence,
            "draws_per_unit": self.draws_per_unit,
        }


def quoted_interval(low: float, high: float) -> tuple[float, float]:
    """A pairs' interval of a ratio widened by BETWEEN_RUNS each way."""
    return low / (1 + BETWEEN_RUNS), high * (1 + BETWEEN_RUNS)


def widen_intervals(results: dict) -> dict:
    """A run's results with every interval quoted (report.write_all, so a fresh run and
    bench --rewrite alike): a record that holds only its pairs' interval (one from a run
    before the quoted intervals) is widened by BETWEEN_RUNS, keeping the pairs' own beside
    it as a record now does, and so is each row of the froxel scaling, which keeps its
    pairs' own as pairs_speedup_low/high. Widened ones are left as they are."""
    records = []
    for r in results.get("records", []):
        if "time_ratio_low" in r and "pairs_ratio_low" not in r:
            low, high = quoted_interval(r["time_ratio_low"], r["time_ratio_high"])
            r = dict(
                r,
                time_ratio_low=low,
                time_ratio_high=high,
                pairs_ratio_low=r["time_ratio_low"],
                pairs_ratio_high=r["time_ratio_high"],
            )
        records.append(r)
    out = dict(results, records=records)
    out.setdefault("between_runs", BETWEEN_RUNS)
    froxel = results.get("froxel")
    if froxel and froxel.get("scaling"):
        scaling = []
        for row in froxel["scaling"]:
            low, high = row.get("speedup_low"), row.get("speedup_high")
            if low is not None and high is not None and "pairs_speedup_low" not in row:
                # A speed-up is a ratio's reciprocal: its interval widens the same way.
                quoted_low, quoted_high = quoted_interval(low, high)
                row = dict(row, speedup_low=quoted_low, speedup_high=quoted_high)
                row.update(pairs_speedup_low=low, pairs_speedup_high=high)
            scaling.append(row)
        out["froxel"] = dict(froxel, scaling=scaling)
    return out


def median_interval(values: list[float], confidence: float = INTERVAL_CONFIDENCE) -> tuple[float, float, float]:
    """(low, high, coverage): the k-th least and k-th greatest of the values, with the
    largest k whose coverage of the median, 1 - 2 P(Binomial(n, 1/2) < k), is at least
    `confidence`; with too few values for that, the least and greatest and their coverage."""
    ordered = sorted(values)
    n = len(ordered)
    if n == 0:
        raise ValueError("no values")

    def coverage(k: int) -> float:  # k is 1-based: [x_(k), x_(n-k+1)]
        return 1.0 - 2.0 * sum(math.comb(n, i) for i in range(k)) / 2**n

    k = 1
    while k + 1 <= (n + 1) // 2 and coverage(k + 1) >= confidence:
        k += 1
    return ordered[k - 1], ordered[n - k], max(coverage(k), 0.0)


def summarise(baseline_ms: list[float], case_ms: list[float], draws_per_unit: int = 1) -> Paired:
    ratios = [c / b for b, c in zip(baseline_ms, case_ms)]
    low, high, cover = median_interval(ratios)
    return Paired(list(baseline_ms), list(case_ms), ratios, statistics.median(ratios), low, high, cover, draws_per_unit)


def draws_per_unit(time_ms: Callable[[Callable[[], None]], float], draw: Callable[[], None], unit_ms: float) -> int:
    """Draw it warm and return how many of its draws one timed unit holds so that the unit
    lasts at least unit_ms, judged by a second draw (the first may compile its programs:
    a run that takes its errors from another, and --verify, draw a case first here). With
    unit_ms 0: the warm draw alone, and one draw a unit."""
    time_ms(draw)
    if unit_ms <= 0:
        return 1
    ms = time_ms(draw)
    return max(1, min(MAX_UNIT_DRAWS, math.ceil(unit_ms / max(ms, 1e-6))))


def _per_draw(time_ms: Callable[[Callable[[], None]], float], draw: Callable[[], None], count: int) -> float:
    """One timed unit of `count` draws, in milliseconds per draw."""
    if count == 1:
        return time_ms(draw)

    def unit() -> None:
        for _ in range(count):
            draw()

    return time_ms(unit) / count


def time_interleaved(
    time_ms: Callable[[Callable[[], None]], float],
    baseline: Callable[[], None],
    cases: list[Callable[[], None]],
    pairs: int,
    warm_cases: bool = True,
    unit_ms: float = 0.0,
    baseline_draws: int = 1,
) -> list[Paired]:
    """Each of `cases` timed in `pairs` pairs with the baseline: `pairs` rounds of the
    block, a baseline unit before each round and after the last (the block forward in
    even rounds, backward in odd ones), after the cases are drawn warm (their first draws
    compile; the baseline is kept warm by the caller, who also says how many of its draws
    a unit holds). A case's unit holds as many of its draws as last at least unit_ms
    (draws_per_unit; one draw when unit_ms is 0 or warm_cases is off). A case's pair in a
    round is its time per draw and the two bracketing baseline units' interpolated to the
    middle of its unit, by the units' own lengths. time_ms is a Clock's time_ms: the
    milliseconds of GPU work of what it is given."""
    if pairs < 1:
        raise ValueError("at least one pair")
    if not cases:
        return []
    counts = [draws_per_unit(time_ms, case, unit_ms) if warm_cases else 1 for case in cases]
    base = [_per_draw(time_ms, baseline, baseline_draws)]
    case_ms = [[0.0] * pairs for _ in cases]
    estimates = [[0.0] * pairs for _ in cases]
    for r in range(pairs):
        order = list(range(len(cases))) if r % 2 == 0 else list(reversed(range(len(cases))))
        for i in order:
            case_ms[i][r] = _per_draw(time_ms, cases[i], counts[i])
        base.append(_per_draw(time_ms, baseline, baseline_draws))
        # From the middle of the baseline unit before the round to the middle of the one after.
        length = [case_ms[i][r] * counts[i] for i in range(len(cases))]
        bracket = (base[r] + base[r + 1]) * baseline_draws / 2 + sum(length)
        at = base[r] * baseline_draws / 2
        for i in order:
            w = (at + length[i] / 2) / bracket
            estimates[i][r] = (1 - w) * base[r] + w * base[r + 1]
            at += length[i]
    return [summarise(estimates[i], case_ms[i], counts[i]) for i in range(len(cases))]


def time_pairs(
    time_ms: Callable[[Callable[[], None]], float],
    baseline: Callable[[], None],
    case: Callable[[], None],
    pairs: int,
    warm_case: bool = True,
) -> Paired:
    """One case in `pairs` pairs with the baseline (time_interleaved with a block of one:
    B C B C ... B)."""
    return time_interleaved(time_ms, baseline, [case], pairs, warm_case)[0]


def spread(values: list[float]) -> float:
    """Greatest over least: how far apart timings of the same work came out."""
    return max(values) / min(values)
