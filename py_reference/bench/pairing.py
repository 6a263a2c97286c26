"""Paired timing. A shared machine has slow minutes: a case timed minutes after its
baseline divides two moments of the machine, and one slow stretch moved a committed
ratio by 2.2x. So a case is timed in alternation with its baseline, and its ratio is the
median of its pairs' ratios.

A pair is one draw of the case and the baseline at that moment: the two baseline draws
that bracket the case's draw, interpolated linearly to the middle of it (so a steady
trend over the bracket cancels, as ABBA order cancels it for one case). The baseline is
drawn between rounds of a block of cases (B C1 C2 ... Ck B Ck ... C1 B ...), forward in
even rounds and backward in odd ones, so that no case always follows the baseline: one
baseline draw serves every case of the block, where pairing each case alone drew the
baseline once per pair of each case (on llvmpipe the fog's baseline is most of a whole
run's time). The interval is distribution-free: order statistics of the pair ratios
that hold the median with at least INTERVAL_CONFIDENCE (for 5 pairs, their least and
greatest: 1 - 2/2^5 = 93.75 %). That coverage assumes independent pairs; a case's
consecutive pairs share the baseline draw between their rounds, so it is nominal, and
what says whether a ratio holds is a second run (bench-compare) and --verify."""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass
from typing import Callable

INTERVAL_CONFIDENCE = 0.90


@dataclass
class Paired:
    baseline_ms: list[float]  # per pair: the baseline at the case's draw (interpolated), in the order drawn
    case_ms: list[float]
    ratios: list[float]  # case over baseline, per pair
    ratio: float  # the median of the pairs' ratios
    low: float  # the interval of that median
    high: float
    confidence: float  # the interval's coverage of the median (distribution-free)

    def record(self) -> dict:
        """The fields a benchmark record keeps."""
        return {
            "time_ratio": self.ratio,
            "time_ratio_low": self.low,
            "time_ratio_high": self.high,
            "baseline_ms_median": statistics.median(self.baseline_ms),
            "pairs": len(self.ratios),
            "interval_confidence": self.confidence,
        }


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


def summarise(baseline_ms: list[float], case_ms: list[float]) -> Paired:
    ratios = [c / b for b, c in zip(baseline_ms, case_ms)]
    low, high, cover = median_interval(ratios)
    return Paired(list(baseline_ms), list(case_ms), ratios, statistics.median(ratios), low, high, cover)


def time_interleaved(
    time_ms: Callable[[Callable[[], None]], float],
    baseline: Callable[[], None],
    cases: list[Callable[[], None]],
    pairs: int,
    warm_cases: bool = True,
) -> list[Paired]:
    """Each of `cases` timed in `pairs` pairs with the baseline: `pairs` rounds of the
    block, a baseline draw before each round and after the last (the block forward in
    even rounds, backward in odd ones), after one warm-up draw of each case (its first
    draw compiles; the baseline is kept warm by the group). A case's pair in a round is
    its draw and the two bracketing baseline draws interpolated to its middle, by the
    draws' own times. time_ms is a Clock's time_ms: the draw's milliseconds of GPU work."""
    if pairs < 1:
        raise ValueError("at least one pair")
    if not cases:
        return []
    if warm_cases:
        for case in cases:
            time_ms(case)
    base = [time_ms(baseline)]
    case_ms = [[0.0] * pairs for _ in cases]
    estimates = [[0.0] * pairs for _ in cases]
    for r in range(pairs):
        order = list(range(len(cases))) if r % 2 == 0 else list(reversed(range(len(cases))))
        drawn = []
        for i in order:
            case_ms[i][r] = time_ms(cases[i])
            drawn.append(i)
        base.append(time_ms(baseline))
        # From the middle of the baseline draw before the round to the middle of the one after.
        bracket = base[r] / 2 + sum(case_ms[i][r] for i in drawn) + base[r + 1] / 2
        at = base[r] / 2
        for i in drawn:
            w = (at + case_ms[i][r] / 2) / bracket
            estimates[i][r] = (1 - w) * base[r] + w * base[r + 1]
            at += case_ms[i][r]
    return [summarise(estimates[i], case_ms[i]) for i in range(len(cases))]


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
