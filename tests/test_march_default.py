"""The benchmark's judge of the ray-marching demo's default (bench/march_default.py): at
each size the case the manifest's defaults choose there, against the winner, the setting
that looks converged on every scene whose slowest scene is the fastest. Records made up
here, so that each verdict is reached; the committed run's own verdicts are quoted by the
article (test_site_benchmark.py holds the quotes to the results)."""

from __future__ import annotations

from py_reference.bench.figures import MISSING, article_figures
from py_reference.bench.march_default import march_default
from py_reference.bench.report_markdown import march_default_table

SIZE = (640, 360)  # the defaults choose spans at half here (test_march_auto.py)


def record(scene, method, setting, speedup, converged=True, spread=0.05, frames=1):
    ratio = 1 / speedup
    return {
        "family": "march",
        "scene": scene,
        "width": SIZE[0],
        "height": SIZE[1],
        "method": method,
        "setting": setting,
        "frames": frames,
        "looks_converged": converged,
        "time_ratio": ratio,
        "time_ratio_low": ratio * (1 - spread),
        "time_ratio_high": ratio * (1 + spread),
    }


def default(speedups=(6.0, 6.0)):
    """The default at 640x360 on a scene without a spot and on one with it."""
    return [
        record("colonnade", "sun in spans", "half, no spot", speedups[0]),
        record("window_wall", "sun in spans", "half, spot 16 steps", speedups[1]),
    ]


def test_the_default_alone_is_the_winner():
    found = march_default({"records": default()}, *SIZE)
    assert found["setting"] == "sun in spans, half, spot 16 steps" == found["winner"]
    assert found["converged"] == found["scene_count"] == 2 and found["holds"]


def test_a_setting_faster_on_one_scene_only_does_not_win():
    """A default serves every scene: a setting converged on one scene alone, or faster on
    one and slower on the other, is not the bar."""
    records = default() + [
        record("colonnade", "sun in spans", "quarter, no spot", 18.0),
        record("window_wall", "sun in spans", "quarter, spot 16 steps", 18.0, converged=False),
        record("colonnade", "sun in spans, epipolar", "third, lines 6 px apart, no spot", 9.0),
        record("window_wall", "sun in spans, epipolar", "third, lines 6 px apart, spot 16 steps", 5.0),
        # Held views are not single frames, however fast.
        record("colonnade", "jitter + temporal accumulation", "16 steps x 16 frames, half", 30.0, frames=16),
        record("window_wall", "jitter + temporal accumulation", "16 steps x 16 frames, half", 30.0, frames=16),
    ]
    found = march_default({"records": records}, *SIZE)
    assert found["winner"] == found["setting"] and found["holds"]


def test_a_faster_setting_on_every_scene_wins_and_the_default_does_not_hold():
    faster = [
        record("colonnade", "sun in spans, epipolar", "half, lines 4 px apart, no spot", 9.0),
        record("window_wall", "sun in spans, epipolar", "half, lines 4 px apart, spot 16 steps", 8.0),
    ]
    found = march_default({"records": default() + faster}, *SIZE)
    assert found["winner"] == "sun in spans, epipolar, half, lines 4 px apart, spot 16 steps"
    assert found["holds"] is False
    figures = article_figures({**_results(default() + faster)})
    assert figures["march_default_verdict_640"].startswith("is slower than sun in spans, epipolar, half")
    assert figures["march_default_640"] == "spans at half resolution, the spot in 16 steps"
    assert any(
        line.startswith("| 640x360 | spans at half resolution")
        for line in march_default_table(_results(default() + faster))
    )


def test_a_winner_within_the_intervals_is_even_with_the_default():
    near = [
        record("colonnade", "sun in spans, epipolar", "half, lines 4 px apart, no spot", 6.3),
        record("window_wall", "sun in spans, epipolar", "half, lines 4 px apart, spot 16 steps", 6.3),
    ]
    found = march_default({"records": default() + near}, *SIZE)
    assert found["winner"] != found["setting"] and found["holds"]  # 6.0 x 1.05 reaches 6.3 / 1.05


def test_a_spot_with_other_steps_is_another_setting():
    """The default's spot takes 16 steps: the window wall's 64-step case is not it."""
    records = [default()[0], record("window_wall", "sun in spans", "half, spot 64 steps", 4.0)]
    found = march_default({"records": records}, *SIZE)
    assert found["scenes"]["window_wall"] is None and not found["measured"]
    assert found["winner"] == "sun in spans, half, spot 64 steps"  # the colonnade's "no spot" case serves it
    assert article_figures(_results(records))["march_default_verdict_640"] == MISSING


def _results(records):
    """A run's results around these records, as article_figures and markdown read them."""
    return {
        "generated": "2026-12-24T00:00:00",
        "machine": {"cpus": 2, "cpu": "test", "gl_renderer": "llvmpipe", "clock": "wall"},
        "repeats": 5,
        "unit_ms": 30,
        "baselines": {},
        "records": records,
        "targets": [],
        "calibration": {"ns_per_tap": 1.0},
    }
