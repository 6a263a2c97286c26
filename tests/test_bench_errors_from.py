"""`bench --errors-from`: a second run of the same tree times every case and takes its
errors from the first (py_reference/bench/fingerprint.py says what "the same tree" is:
the same sources);
any other tree, a case the first run lacks, or FLIP asked of a run without it is refused
with one message before a result is written."""

from __future__ import annotations

import json

import pytest

from py_reference.bench.run import ERROR_FIELDS
from py_reference.cli import main

# A screen-space slice and a march slice whose cases hold a view for several frames (their
# timed frame reads a history that the timing draws, since the reusing run renders nothing).
SLICES = {
    "screen": ["--sizes", "96x54", "--scenes", "window_wall", "--families", "screen", "--methods", "graded taps"],
    "march": ["--sizes", "64x36", "--scenes", "colonnade", "--families", "march", "--methods", "temporal"],
}


def _key(r):
    return (r["family"], r["scene"], r["width"], r["height"], r["method"], r["setting"])


@pytest.fixture(scope="module", params=sorted(SLICES))
def first_run(request, tmp_path_factory):
    out = tmp_path_factory.mktemp(f"first_{request.param}")
    assert main(["bench", *SLICES[request.param], "--repeats", "2", "--out", str(out)]) == 0
    return request.param, out / "results.json", json.loads((out / "results.json").read_text())


def test_a_second_run_times_everything_and_keeps_the_first_runs_errors(first_run, tmp_path):
    """The errors are deterministic, so a second run that measured them again would match
    them too: the first run's are marked (each record's RMSE a value no render gives) to
    see that the second run carries them rather than its own."""
    family, _, first = first_run
    marked = json.loads(json.dumps(first))
    for n, r in enumerate(marked["records"]):
        r["rmse"] = 0.5 + n * 1e-3
    path = tmp_path / "marked.json"
    path.write_text(json.dumps(marked))
    out = tmp_path / "second"
    assert main(["bench", *SLICES[family], "--repeats", "2", "--errors-from", str(path), "--out", str(out)]) == 0
    second = json.loads((out / "results.json").read_text())
    assert second["sources"] == first["sources"] and second["errors_from"]["path"] == str(path)
    assert "shaders/volumetric.frag" in first["sources"] and "py_reference/bench/figures.py" not in first["sources"]
    earlier = {_key(r): r for r in marked["records"]}
    assert len(second["records"]) == len(first["records"]) and any(r["frames"] > 1 for r in second["records"]) == (
        family == "march"
    )
    for r in second["records"]:
        assert {k: r[k] for k in ERROR_FIELDS} == {k: earlier[_key(r)][k] for k in ERROR_FIELDS}
        assert r["pairs"] == 2 and r["time_ms_median"] > 0 and r["time_ratio_low"] <= r["time_ratio_high"]
    assert "errors are those of the run of" in (out / "results.md").read_text()


def test_a_change_to_the_timing_or_the_reports_keeps_the_errors_usable(first_run):
    """Only sources that can change an error are held: a run that recorded the timing's or a
    report's module (an older definition) is not refused for them."""
    from py_reference.bench.fingerprint import differing

    _, _, first = first_run
    older = dict(first["sources"], **{"py_reference/bench/timing.py": "old", "py_reference/bench/figures.py": "old"})
    assert differing(older, first["sources"]) == []
    assert differing(dict(older, **{"shaders/volumetric.frag": "old"}), first["sources"]) == ["shaders/volumetric.frag"]


@pytest.mark.parametrize("first_run", ["march"], indirect=True)  # the held views are the march slice's
def test_verify_replays_a_held_view_case(first_run, capsys):
    """A case of a held view is timed on its own history (drawn by the timing into targets of
    its own), whatever ran before it: --verify of every march case ends in a verdict. The
    verdict itself is a timing and is not tested here."""
    _, path, first = first_run
    assert main(["bench", "--verify", "--against", str(path), "--cases", str(len(first["records"]))]) in (0, 1)
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| march colonnade 64x36 ")]
    held = [r for r in first["records"] if r["frames"] > 1]
    assert held and len(rows) == len(first["records"]) - 1  # every case but the baseline, held views among them


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda r: r["sources"].update({"shaders/volumetric.frag": "0" * 64}),
            "measured with other sources than this tree's (shaders/volumetric.frag)",
        ),
        (lambda r: r.pop("sources"), "it records no sources"),
        (lambda r: [x.update(scene="moon") for x in r["records"]], "it measured no scene "),
        (lambda r: r["records"].pop(), "it has no "),
        (lambda r: [x.update(flip=None, flip_p99=None) for x in r["records"]], "it was run with --no-flip"),
    ],
)
def test_errors_of_another_tree_or_run_are_refused(first_run, tmp_path, capsys, edit, message):
    family, _, first = first_run
    copy = json.loads(json.dumps(first))
    edit(copy)
    path = tmp_path / "results.json"
    path.write_text(json.dumps(copy))
    out = tmp_path / "refused"
    assert main(["bench", *SLICES[family], "--repeats", "1", "--errors-from", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err.splitlines()
    # One message, the last line (a case the earlier run lacks is found as the sweep reaches it).
    assert err[-1].startswith("error: --errors-from ") and message in err[-1], err
    assert not any(line.startswith("error: ") for line in err[:-1])
    assert not out.exists()  # nothing half written


def test_errors_from_is_for_a_run_that_times(first_run, tmp_path, capsys):
    _, path, _ = first_run
    assert main(["bench", "--verify", "--errors-from", str(path)]) == 2
    assert "--errors-from is for a run that times" in capsys.readouterr().err


def test_a_missing_results_file_is_refused(tmp_path, capsys):
    missing = tmp_path / "none.json"
    assert main(["bench", *SLICES["screen"], "--errors-from", str(missing), "--out", str(tmp_path / "o")]) == 2
    assert "No such file" in capsys.readouterr().err
