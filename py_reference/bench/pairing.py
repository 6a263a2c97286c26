"""Paired timing. A shared machine has slow minutes: a case timed minutes after its
baseline divides two moments of the machine, and one slow stretch moved a committed
ratio by 2.2x. So a case is timed in alternation with its baseline, the two draws of a
pair one right after the other, in ABBA order (baseline first in even pairs, the case
first in odd ones, so that a steady trend slows each side alike), and its ratio is the
median of the pairs' ratios. The interval is distribution-free: order statistics of the
pair ratios that hold the median with at least INTERVAL_CONFIDENCE (for 5 pairs, their
least and greatest: 1 - 2/2^5 = 93.75 %)."""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass
from typing import Callable

INTERVAL_CONFIDENCE = 0.90


@dataclass
class Paired:
    baseline_ms: list[float]  # per pair, in the order drawn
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


def time_pairs(
    time_ms: Callable[[Callable[[], None]], float],
    baseline: Callable[[], None],
    case: Callable[[], None],
    pairs: int,
    warm_case: bool = True,
) -> Paired:
    """`pairs` pairs of the baseline's and the case's draws in ABBA order, after one
    warm-up draw of the case (its first draw compiles; the baseline is kept warm by the
    group). time_ms is a Clock's time_ms: the draw's milliseconds of GPU work."""
    if pairs < 1:
        raise ValueError("at least one pair")
    if warm_case:
        time_ms(case)
    base, mine = [], []
    for i in range(pairs):
        if i % 2 == 0:
            base.append(time_ms(baseline))
            mine.append(time_ms(case))
        else:
            mine.append(time_ms(case))
            base.append(time_ms(baseline))
    return summarise(base, mine)


def spread(values: list[float]) -> float:
    """Greatest over least: how far apart timings of the same work came out."""
    return max(values) / min(values)
