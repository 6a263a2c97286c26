"""tools/slow_tests.py: reads a run's durations table, and refuses a log without one
without touching tests/slow_tests.json."""

from __future__ import annotations

import importlib.util
import sys

from py_reference.paths import REPO_ROOT

TOOL = REPO_ROOT / "tools" / "slow_tests.py"


def tool():
    spec = importlib.util.spec_from_file_location("slow_tests_tool", TOOL)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def test_a_durations_table_is_read_by_phase():
    log = "\n".join(
        [
            "============ slowest durations ============",
            "46.04s setup    tests/test_bench.py::test_every_output_is_written",
            "5.51s call     tests/test_radial_blur_pass.py::test_converged_taps_do_not_drift",
            "0.00s teardown tests/test_manifest.py::test_every_parameter_is_complete[g]",
            "0.12s call     tests/test_manifest.py::test_every_parameter_is_complete[temporal]",
        ]
    )
    calls, setups = tool().measured(log)
    assert calls == {
        "tests/test_radial_blur_pass.py::test_converged_taps_do_not_drift": 5.51,
        "tests/test_manifest.py::test_every_parameter_is_complete[temporal]": 0.12,
    }
    assert setups == {"tests/test_bench.py::test_every_output_is_written": 46.04}


def test_a_log_without_durations_is_refused_and_writes_nothing(tmp_path, capsys):
    module = tool()
    before = module.OUT.read_bytes()
    log = tmp_path / "run.log"
    log.write_text("1262 passed in 1562.58s\n")
    assert module.main([str(log)]) == 2
    assert "no durations table" in capsys.readouterr().out
    assert module.main([str(tmp_path / "missing.log")]) == 2
    assert module.OUT.read_bytes() == before
