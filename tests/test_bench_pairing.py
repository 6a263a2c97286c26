"""Paired timing (py_reference/bench/pairing.py), the drift fields of a run, `bench
--no-flip` and `bench --verify`. No test here passes or fails on a time, except that
verify must name a ratio edited by 2x: a factor that no machine's noise here reaches
(the replayed ratios moved by at most the committed tolerance between whole runs)."""

from __future__ import annotations

import json
import math

import pytest

from py_reference.bench.pairing import median_interval, summarise, time_interleaved, time_pairs
from py_reference.cli import main


def test_one_case_alternates_with_the_baseline():
    """After one warm-up of the case: B C B C ... B, each case draw between two of the baseline's."""
    order = []
    draws = {"B": lambda: order.append("B"), "C": lambda: order.append("C")}

    def time_ms(draw):
        draw()
        return 2.0 if order[-1] == "C" else 1.0

    paired = time_pairs(time_ms, draws["B"], draws["C"], pairs=4)
    assert "".join(order) == "C" + "BCBCBCBCB"
    assert paired.ratios == [2.0] * 4 and paired.ratio == 2.0 and (paired.low, paired.high) == (2.0, 2.0)


def test_a_block_shares_its_baseline_draws_and_alternates_direction():
    """Three cases in two pairs: each warmed once, then B 1 2 3 B 3 2 1 B; every ratio against the baseline."""
    order = []
    cost = {"B": 4.0, "1": 1.0, "2": 2.0, "3": 8.0}
    draws = {name: (lambda name=name: order.append(name)) for name in cost}

    def time_ms(draw):
        draw()
        return cost[order[-1]]

    paired = time_interleaved(time_ms, draws["B"], [draws["1"], draws["2"], draws["3"]], pairs=2)
    assert "".join(order) == "123" + "B123B321B"
    assert [p.ratio for p in paired] == [0.25, 0.5, 2.0]
    assert all(len(p.ratios) == 2 and p.baseline_ms == [4.0, 4.0] for p in paired)


def test_a_short_case_is_timed_in_units_whose_fixed_cost_cancels():
    """Every timing costs 3 ms besides its draws (a glFinish's wake-up, say). A 10 ms case
    beside a 40 ms baseline, one draw a unit, reads (10 + 3) / (40 + 3), 21 % off the work's
    ratio; in units of at least 40 ms (four draws, as a warm one reads 13 ms) it reads
    (40 + 3) / 4 / (40 + 3): the work's ratio, the two sides' units being alike."""
    order = []
    cost = {"B": 40.0, "C": 10.0}
    draws = {name: (lambda name=name: order.append(name)) for name in cost}

    def time_ms(draw):
        start = len(order)
        draw()
        return 3.0 + sum(cost[name] for name in order[start:])

    (alone,) = time_interleaved(time_ms, draws["B"], [draws["C"]], pairs=3)
    assert alone.ratio == pytest.approx(13 / 43) and alone.draws_per_unit == 1
    order.clear()
    (united,) = time_interleaved(time_ms, draws["B"], [draws["C"]], pairs=3, unit_ms=40.0)
    # Two warm draws: the first may compile, the second judges the unit.
    assert "".join(order) == "CC" + "B" + "CCCCB" * 3
    assert united.draws_per_unit == 4 and united.ratios == pytest.approx([0.25] * 3, rel=1e-12)


class TrendingMachine:
    """A machine that slows steadily: a draw of work w that ends at time t took w (1 + a m),
    m its middle; so the draws' times are exact for a speed linear in time."""

    def __init__(self, work: dict[str, float], slowing: float):
        self.work, self.a, self.now, self.order = work, slowing, 0.0, []

    def draw(self, name):
        return lambda: self.order.append(name)

    def time_ms(self, draw):
        start = len(self.order)
        draw()
        took = 0.0
        for name in self.order[start:]:  # every draw of the unit, one after the other
            w = self.work[name]
            d = w * (1 + self.a * self.now) / (1 - self.a * w / 2)  # d = w (1 + a (now + d / 2))
            self.now += d
            took += d
        return took


def test_a_steady_trend_cancels_in_every_pair():
    """The machine 1 % slower per baseline draw: each pair's ratio is still the work's ratio,
    as the baseline is interpolated to the middle of the case's draw."""
    machine = TrendingMachine({"B": 10.0, "x": 3.0, "y": 7.0, "z": 1.0}, slowing=1e-3)
    cases = [machine.draw(n) for n in "xyz"]
    paired = time_interleaved(machine.time_ms, machine.draw("B"), cases, pairs=5)
    for p, work in zip(paired, (3.0, 7.0, 1.0)):
        assert p.ratios == pytest.approx([work / 10.0] * 5, rel=1e-12)
        assert max(p.case_ms) / min(p.case_ms) > 1.05  # the machine did slow: the raw times moved
    single = time_pairs(machine.time_ms, machine.draw("B"), machine.draw("y"), pairs=5)
    assert single.ratios == pytest.approx([0.7] * 5, rel=1e-12)


def test_a_steady_trend_cancels_with_units_of_several_draws():
    """The same machine, short cases in units of at least 25 ms and the baseline in units of
    three draws: a unit's time per draw is the speed at its middle and the baseline's units
    are interpolated to the middle of each case's, to first order in the trend (a unit's
    draws lengthen as the machine slows). What remains is second order: at most 6.7e-5 of
    a ratio at this trend, and a quarter of that at half the trend."""

    def worst(slowing):
        machine = TrendingMachine({"B": 10.0, "x": 3.0, "z": 1.0, "w": 40.0}, slowing=slowing)
        cases = [machine.draw(n) for n in "xzw"]
        paired = time_interleaved(machine.time_ms, machine.draw("B"), cases, pairs=5, unit_ms=25.0, baseline_draws=3)
        assert [p.draws_per_unit for p in paired] == [9, 25, 1]  # ceil(25 / 3.03), ceil(25 / 1.01); one of 40
        return max(abs(r / (work / 10.0) - 1) for p, work in zip(paired, (3.0, 1.0, 40.0)) for r in p.ratios)

    full, half = worst(1e-3), worst(5e-4)
    assert full < 1e-4
    assert 3.5 < full / half < 4.5  # second order in the trend


def test_a_ratio_is_the_median_of_its_pairs_not_of_its_sides():
    """A slow stretch that slows both sides of one pair moves neither the ratio nor the interval's middle."""
    baseline = [10.0, 10.0, 30.0, 10.0, 10.0]  # the third pair ran in a slow minute
    case = [5.0, 5.0, 15.0, 5.0, 5.0]
    paired = summarise(baseline, case)
    assert paired.ratios == [0.5] * 5 and paired.ratio == 0.5
    assert paired.record()["baseline_ms_median"] == 10.0


@pytest.mark.parametrize("n, k", [(5, 1), (8, 2), (10, 2), (20, 6), (40, 15)])
def test_the_interval_is_the_binomial_order_statistic_one(n, k):
    """[x_(k), x_(n-k+1)] covers the median with 1 - 2 P(B < k), B ~ Binomial(n, 1/2): the
    largest k with coverage >= 0.9 (n=5: k=1, 93.75 %; n=20: k=6, 95.9 %)."""
    values = [float(i) for i in range(1, n + 1)]
    low, high, coverage = median_interval(values, 0.9)
    assert (low, high) == (float(k), float(n - k + 1))
    expected = 1 - 2 * sum(math.comb(n, i) for i in range(k)) / 2**n
    assert coverage == pytest.approx(expected) and coverage >= 0.9
    assert 1 - 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2**n < 0.9  # k + 1 would not do


def test_too_few_pairs_give_the_whole_range_and_say_its_coverage():
    low, high, coverage = median_interval([3.0, 1.0, 2.0], 0.9)
    assert (low, high) == (1.0, 3.0) and coverage == pytest.approx(0.75)


SLICE = ["--sizes", "160x90", "--scenes", "window_wall", "--families", "screen", "--methods", "graded taps"]


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("paired")
    assert main(["bench", *SLICE, "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_every_ratio_comes_from_pairs(small_run):
    _, results = small_run
    for r in results["records"]:
        assert r["pairs"] == results["pairs"] == 5
        assert r["time_ratio_low"] <= r["time_ratio"] <= r["time_ratio_high"]
        assert r["baseline_ms_median"] > 0 and r["interval_confidence"] == pytest.approx(0.9375)
    for t in results["targets"]:
        assert t["speedup"] is None or t["speedup_low"] <= t["speedup"] <= t["speedup_high"]
    (group,) = results["groups"]
    assert group["baseline_spread"] >= 1 and len(group["attempts"]) >= 1 and isinstance(group["drifted"], bool)
    assert group["visits"] == results["visits"] == 2  # the 5 rounds in two visits: 3 and 2
    assert len(results["machine"]["load_average_start"]) == 3 and len(results["machine"]["load_average_end"]) == 3


def test_no_flip_writes_its_tables_and_an_rmse_plot(tmp_path):
    out = tmp_path / "no_flip"
    assert (
        main(
            [
                "bench",
                "--sizes",
                "48x27",
                "--scenes",
                "window_wall",
                "--families",
                "screen",
                "--methods",
                "graded",
                "--repeats",
                "1",
                "--no-flip",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    results = json.loads((out / "results.json").read_text())
    assert all(r["flip"] is None and r["rmse"] > 0 for r in results["records"])
    assert (out / "error_vs_time.png").stat().st_size > 10_000 and (out / "results.md").exists()


def _edited(results: dict, tmp_path, factor: float = 2.0):
    """A copy with the steadiest non-baseline case's ratio and interval multiplied by factor."""
    base = results["baselines"]["screen"]
    records = [r for r in results["records"] if (r["method"], r["setting"]) != (base["method"], base["setting"])]
    steadiest = min(records, key=lambda r: r["time_ratio_high"] / r["time_ratio_low"])
    edited = json.loads(json.dumps(results))
    for r in edited["records"]:
        if (r["method"], r["setting"]) == (steadiest["method"], steadiest["setting"]):
            for key in ("time_ratio", "time_ratio_low", "time_ratio_high"):
                r[key] *= factor
    path = tmp_path / "edited.json"
    path.write_text(json.dumps(edited))
    return path, f"{steadiest['method']}, {steadiest['setting']}"


def test_verify_fails_naming_a_ratio_edited_by_2x(small_run, tmp_path, capsys):
    _, results = small_run
    path, name = _edited(results, tmp_path)
    code = main(["bench", "--verify", "--against", str(path), "--cases", str(len(results["records"]))])
    err = capsys.readouterr().err
    assert code == 1, err
    assert name in err.splitlines()[-1], err  # the closing line names it


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda r: r["machine"].update(gl_renderer="NVIDIA H100/PCIe/SSE2"),
            "ratios of another driver are not comparable",
        ),
        (lambda r: [x.pop("time_ratio_low") for x in r["records"]], "predates paired timing"),
        (lambda r: r.update(records=[]), "no benchmark records"),
        (lambda r: [x.update(scene="moon") for x in r["records"]], "no scene 'moon'"),
    ],
)
def test_verify_refuses_results_it_cannot_replay(small_run, tmp_path, capsys, edit, message):
    _, results = small_run
    copy = json.loads(json.dumps(results))
    edit(copy)
    path = tmp_path / "results.json"
    path.write_text(json.dumps(copy))
    assert main(["bench", "--verify", "--against", str(path), "--cases", "1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err, err


def test_verify_refuses_a_missing_file(tmp_path, capsys):
    assert main(["bench", "--verify", "--against", str(tmp_path / "none.json")]) == 2
    assert "No such file" in capsys.readouterr().err


def test_compare_holds_a_run_to_itself_and_names_a_target_that_moved(small_run, tmp_path, capsys):
    out, results = small_run
    assert main(["bench-compare", str(out / "results.json"), str(out / "results.json")]) == 0
    # As if timed on a quiet machine: a group timed beside other work is marked drifted,
    # which compare counts apart from a failure (the suite may run beside other work).
    results = json.loads(json.dumps(results))
    for g in results["groups"]:
        g.update(drifted=False, others_cpu=0.0)
    (tmp_path / "quiet.json").write_text(json.dumps(results))
    moved = json.loads(json.dumps(results))
    for t in results["targets"]:
        for r in moved["records"]:
            if (r["method"], r["setting"]) == (t["best_method"], t["best_setting"]):
                for key in ("time_ratio", "time_ratio_low", "time_ratio_high"):
                    r[key] *= 1.5  # the winner 1.5x slower: its speed-up 33 % lower, intervals apart
    path = tmp_path / "moved.json"
    path.write_text(json.dumps(moved))
    capsys.readouterr()
    assert main(["bench-compare", str(tmp_path / "quiet.json"), str(path)]) == 1
    assert "screen window_wall 160 90" in capsys.readouterr().err


def test_compare_says_when_two_runs_ran_on_different_hosts(small_run):
    """A tap twice as dear in the second run (another host, or a loaded one: compare.py's
    OTHER_HOST) is said; the same run twice is not."""
    from py_reference.bench.compare import compare, table

    first = json.loads(json.dumps(small_run[1]))
    first["calibration"]["ns_per_tap"] = 1.2
    other = json.loads(json.dumps(first))
    other["calibration"]["ns_per_tap"] = 2.4
    results = first
    assert "different hosts" in table(compare(results, other), "A", "B")
    assert "different hosts" not in table(compare(results, results), "A", "A")


def test_a_busy_core_runs_beside_the_run_and_ends_with_it(tmp_path):
    import multiprocessing

    out = tmp_path / "busy"
    assert (
        main(
            [
                "bench",
                "--sizes",
                "32x18",
                "--scenes",
                "window_wall",
                "--families",
                "screen",
                "--methods",
                "graded",
                "--repeats",
                "1",
                "--no-flip",
                "--busy-core",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert json.loads((out / "results.json").read_text())["machine"]["busy_core"] is True
    assert not [p for p in multiprocessing.active_children() if p.name == "busy-core"]


def _block(baseline_ms: float, ratio: float) -> list:
    return [summarise([baseline_ms] * 3, [baseline_ms * ratio] * 3)]


def test_a_block_timed_while_the_machine_was_slow_is_timed_again():
    """Blocks whose baseline ran 40, 41, 40 and 50 ms: the group's usual is 40 (the lower
    quartile), so the fourth, 25 % slow, is timed again; an attempt at 47 ms is still slow
    and is kept over 50, a second at 42 ends it. The others are never timed again."""
    from py_reference.bench.timing import retime_slow_blocks

    blocks = [_block(40, 0.1), _block(41, 0.1), _block(40, 0.1), _block(50, 0.14)]
    attempts = iter([_block(47, 0.12), _block(42, 0.1)])
    asked = []

    def time_block(i):
        asked.append(i)
        return next(attempts)

    assert retime_slow_blocks(blocks, time_block, bound=1.1, retimes=2) == [3]
    assert asked == [3, 3] and blocks[3] == _block(42, 0.1)


def test_a_block_that_stays_slow_keeps_its_fastest_attempt_and_a_steady_group_is_left_alone():
    from py_reference.bench.timing import retime_slow_blocks

    blocks = [_block(40, 0.1), _block(40, 0.1), _block(60, 0.2)]
    attempts = iter([_block(52, 0.15), _block(55, 0.17)])
    assert retime_slow_blocks(blocks, lambda i: next(attempts), bound=1.1, retimes=2) == [2]
    assert blocks[2] == _block(52, 0.15)  # both attempts slow: the faster kept
    steady = [_block(40, 0.1), _block(43, 0.1), _block(41, 0.1)]
    assert retime_slow_blocks(steady, lambda i: pytest.fail("a steady group timed again"), bound=1.1) == []


def test_other_processes_share_of_the_machine_is_measured():
    """cpu_share.py against a real second process: the busy core's spinner, while this
    process sleeps, takes at least half a core of the two (measured: one core, 0.5 of the
    machine; a test worker beside it only adds to others' share). And this process's own
    ticks are all its threads': a second of spinning on another thread counts at least half
    a second (on a loaded machine the thread may get less than a whole core)."""
    import os
    import threading
    import time

    from py_reference.bench import cpu_share
    from py_reference.bench.busy_core import busy_core

    with busy_core():
        time.sleep(0.5)  # the spinner's interpreter starting
        start = cpu_share.sample()
        time.sleep(1.5)
        share = cpu_share.others_share(start, cpu_share.sample())
    assert share is not None and share >= 0.25, f"others took {share}"
    start = cpu_share.sample()

    def spin():  # on a thread of this process, as the rasteriser's threads are
        until = time.monotonic() + 1.0
        while time.monotonic() < until:
            pass

    spinner = threading.Thread(target=spin)
    spinner.start()
    spinner.join()
    assert cpu_share.sample().own - start.own >= 0.5 * os.sysconf("SC_CLK_TCK")


@pytest.mark.parametrize("others, drifted", [(0.4, True), (0.02, False), (None, False)])
def test_a_group_timed_beside_other_processes_is_marked_drifted_and_not_timed_again(others, drifted, capsys):
    """A steady baseline (spread 1.1x), timed while others took 40 % of the machine, 2 %, or
    an unknown share (no /proc): only the first is marked, and none is timed again."""
    import sys

    from py_reference.bench.timing import SHARED_BOUND, timed_within_bound

    assert 0.02 < SHARED_BOUND < 0.4
    calls = []

    def time_group():
        calls.append(1)
        return {"baseline_ms_median": 40.0, "baseline_spread": 1.1, "others_cpu": others}

    group = timed_within_bound(("screen", "forest", (64, 36)), time_group, sys.stderr)
    assert group["drifted"] is drifted and len(calls) == 1
    assert ("other processes took 40%" in capsys.readouterr().err) is drifted


@pytest.mark.parametrize("pairs, rounds", [(5, [3, 2]), (4, [2, 2]), (1, [1])])
def test_a_groups_rounds_are_split_into_visits(pairs, rounds):
    from py_reference.bench.timing import visit_rounds

    assert visit_rounds(pairs, visits=2) == rounds


def test_every_group_is_visited_in_turn_twice_a_pass_apart():
    """Three groups, 5 pairs: a, b, c with 3 rounds each, then a, b, c with 2 (in
    reverse the last group's two visits would be back to back)."""
    from py_reference.bench.timing import time_in_visits

    order = []

    class Timer:
        def __init__(self, label):
            self.label = label

        def visit(self, rounds):
            order.append((self.label, rounds))

    time_in_visits([Timer("a"), Timer("b"), Timer("c")], 5)
    assert order == [("a", 3), ("b", 3), ("c", 3), ("a", 2), ("b", 2), ("c", 2)]


def _visit(pairs: list[tuple[list[float], list[float]]], others, again=0) -> dict:
    paired = [summarise(b, c) for b, c in pairs]
    drift = {"blocks": 1, "blocks_timed_again": again, "load_before": [1, 1, 1], "load_after": [2, 2, 2]}
    return {"paired": paired, "drift": {**drift, "others_cpu": others}}


def test_a_quoted_interval_is_the_pairs_widened_between_runs():
    """Five pairs at 0.4-0.6: the pairs' interval is their least and greatest, the quoted
    one that divided and multiplied by 1 + BETWEEN_RUNS; a run from before the quoted
    intervals is widened the same way when its tables are written again, once."""
    from py_reference.bench.pairing import BETWEEN_RUNS, widen_intervals

    record = summarise([10.0] * 5, [4.0, 5.0, 6.0, 5.0, 5.0]).record()
    assert (record["pairs_ratio_low"], record["pairs_ratio_high"]) == pytest.approx((0.4, 0.6))
    quoted = (record["time_ratio_low"], record["time_ratio_high"])
    assert quoted == pytest.approx((0.4 / (1 + BETWEEN_RUNS), 0.6 * (1 + BETWEEN_RUNS)))
    older = {"records": [{"time_ratio": 0.5, "time_ratio_low": 0.4, "time_ratio_high": 0.6}]}
    older["froxel"] = {"scaling": [{"speedup": 1.0, "speedup_low": 0.9, "speedup_high": 1.1}]}
    widened = widen_intervals(older)
    r, row = widened["records"][0], widened["froxel"]["scaling"][0]
    assert (r["time_ratio_low"], r["time_ratio_high"]) == pytest.approx(quoted)
    assert (r["pairs_ratio_low"], r["pairs_ratio_high"]) == (0.4, 0.6)
    widen = 1 + BETWEEN_RUNS
    assert (row["speedup_low"], row["speedup_high"]) == pytest.approx((0.9 / widen, 1.1 * widen))
    assert widen_intervals(widened) == widened and widened["between_runs"] == BETWEEN_RUNS
    assert older["records"][0]["time_ratio_low"] == 0.4  # the run read is left as it was


def test_a_groups_visits_are_summarised_as_one_timing():
    """Two visits of two cases: each case's ratio is the median of all five of its pairs
    (a case at 0.5 of the baseline in the first visit and 0.6 in the second: 0.5, with
    the interval 0.5-0.6 that neither visit had alone); others' share of the CPU is the
    greater visit's, the blocks timed again add up, the load is from before the first to
    after the last."""
    from py_reference.bench.timing import merge_visits

    first = _visit([([10.0] * 3, [5.0] * 3), ([10.0] * 3, [2.0] * 3)], 0.01, again=1)
    second = _visit([([20.0] * 2, [12.0] * 2), ([20.0] * 2, [4.0] * 2)], 0.3)
    second["drift"]["load_before"] = [9, 9, 9]
    merged = merge_visits([first, second])
    a, b = merged["cases"]
    assert a["pairs"] == 5 and a["time_ratio"] == 0.5 and (a["pairs_ratio_low"], a["pairs_ratio_high"]) == (0.5, 0.6)
    assert b["time_ratio"] == b["pairs_ratio_low"] == b["pairs_ratio_high"] == pytest.approx(0.2)
    assert a["time_ms_median"] == 5.0 and (a["time_ms_min"], a["time_ms_max"]) == (5.0, 12.0)
    drift = merged["drift"]
    assert drift["others_cpu"] == 0.3 and drift["blocks_timed_again"] == 1 and drift["visits"] == 2
    assert drift["load_before"] == [1, 1, 1] and drift["load_after"] == [2, 2, 2]
    assert drift["baseline_ms_median"] == 10.0 and drift["baseline_spread"] == 1.0  # both cases' medians: 10
