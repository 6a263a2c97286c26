"""The benchmark command at a tiny size, so that it runs in seconds: every output is
written and well formed, the Pareto front is right, and errors fall as quality rises.
No test here asserts a time: timings belong to the benchmark's own tables."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from support.scenes import shipped_scene

from py_reference.bench.pareto import pareto_front
from py_reference.bench.targets import front_of, groups
from py_reference.cli import main
from py_reference.image_io import read_image

RECORD_FIELDS = (
    "method",
    "setting",
    "width",
    "height",
    "time_ms_median",
    "time_ratio",
    "taps_per_pixel",
    "rmse",
    "psnr",
    "flip",
    "flip_p99",
    "looks_converged",
    "max_error",
)


@pytest.mark.parametrize(
    "points, front",
    [
        ([(1, 5), (2, 4), (3, 6), (4, 1)], [0, 1, 3]),  # (3, 6) is slower and worse than (2, 4)
        ([(1, 1), (2, 2)], [0]),  # one point better in both
        ([(2, 3), (2, 1), (1, 4)], [2, 1]),  # equal times: only the more accurate one
        ([(1, 2), (1, 2)], [0]),  # duplicates: one of them
        ([], []),
    ],
)
def test_pareto_front(points, front):
    assert pareto_front(points) == front


@pytest.fixture(scope="module")
def bench_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    assert main(["bench", "--sizes", "48x27", "--scenes", "window_wall", "--repeats", "1", "--out", str(out)]) == 0
    return out, json.loads((out / "results.json").read_text())


def test_every_output_is_written(bench_run):
    out, results = bench_run
    for name in ("results.json", "results.csv", "results.md", "error_vs_time.png"):
        assert (out / name).stat().st_size > 0, name
    plot = read_image(out / "error_vs_time.png")
    assert plot.shape[0] > 200 and plot.shape[1] > 200 and plot[..., :3].std() > 0.05, "an empty plot"
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert len(rows) == len(results["records"])
    assert {"gl_renderer", "clock", "cpu"} <= set(results["machine"]) and results["machine"]["gl_renderer"]


def test_records_hold_what_the_issue_asks(bench_run):
    _, results = bench_run
    families = {r["family"] for r in results["records"]}
    assert families == {"screen", "march"}
    for r in results["records"]:
        missing = [f for f in RECORD_FIELDS if f not in r]
        assert not missing, f"{r['method']}, {r['setting']}: missing {missing}"
        assert r["time_ms_min"] <= r["time_ms_median"] <= r["time_ms_max"]
        assert r["taps_per_pixel"] > 0 and np.isfinite(r["rmse"]) and 0 <= r["flip"] <= r["flip_p99"] <= 1
        assert r["looks_converged"] == (r["flip"] <= 0.01 and r["flip_p99"] <= 0.05)
    for family, base in results["baselines"].items():
        baseline = [r for r in results["records"] if (r["method"], r["setting"]) == (base["method"], base["setting"])]
        assert len(baseline) == 1
    for target in results["targets"]:  # winners converge to the baseline's look, nothing else
        base = results["baselines"][target["family"]]
        group = [
            r
            for r in results["records"]
            if (r["family"], r["scene"], r["width"]) == (target["family"], target["scene"], target["width"])
        ]
        look = next(r["look"] for r in group if (r["method"], r["setting"]) == (base["method"], base["setting"]))
        if target["best"]:
            best = next(r for r in group if f"{r['method']}, {r['setting']}" == target["best"])
            assert best["look"] == look and best["looks_converged"] and best["frames"] == 1
            # Faster by the rule the targets use, the paired ratio to the baseline (medians
            # of unpaired times disagree with it on a noisy machine).
            faster = [
                r for r in group if r["time_ratio"] < best["time_ratio"] and r["look"] == look and r["frames"] == 1
            ]
            assert not any(r["looks_converged"] for r in faster), "a faster case looks converged too"
    methods = {r["method"] for r in results["records"]}
    assert {
        "classic (GPU Gems)",
        "three.js legacy (3 x 6 taps)",
        "pmndrs/postprocessing",
        "Unreal light shafts (3 x 12 taps)",
        "project: graded taps",
        "project: graded jittered taps, radial denoise",
        "project: graded jittered taps, accumulated",
        "uniform steps",
        "jitter + temporal accumulation",
    } <= methods
    # Other processes' share of the CPU while each group was timed: read on Linux, and a
    # share (its bound, not its value, decides: timing.py's SHARED_BOUND).
    for g in results["groups"]:
        assert g["others_cpu"] is not None and 0 <= g["others_cpu"] <= 1
    assert "others' CPU" in (bench_run[0] / "results.md").read_text()
    # A time, so not held to a value here: only never negative (None when out of order).
    assert results["calibration"]["ns_per_tap"] is None or results["calibration"]["ns_per_tap"] > 0


def test_the_front_in_the_table_is_the_pareto_front(bench_run):
    out, results = bench_run
    table = (out / "results.md").read_text()
    for (family, scene, width, height), records in groups(results["records"]).items():
        front = front_of(records)
        times = [r["time_ms_median"] for r in front]
        errors = [r["rmse"] for r in front]
        assert times == sorted(times) and errors == sorted(errors, reverse=True)
        for r in records:  # nothing off the front beats a front point in both
            assert r in front or any(
                f["time_ms_median"] <= r["time_ms_median"] and f["rmse"] <= r["rmse"] for f in front
            )
        section = table.split(f"## {family}: {scene}, {width}x{height}")[1].split("\n## ")[0]
        assert section.count("| * |") == len(front)


@pytest.mark.parametrize(
    "method, settings",
    [
        ("classic (GPU Gems)", ["16 taps, full", "64 taps, full", "256 taps, full"]),
        ("project: even midpoint taps", ["32 taps, full", "64 taps, full"]),
        ("project: graded taps", ["16 taps, full", "32 taps, full"]),
        ("uniform steps", ["8 steps, full", "32 steps, full", "128 steps, full"]),
        ("jitter + temporal accumulation", ["8 steps x 8 frames, full", "8 steps x 32 frames, full"]),
    ],
)
def test_errors_fall_as_quality_rises(bench_run, method, settings):
    _, results = bench_run
    by_setting = {r["setting"]: r for r in results["records"] if r["method"] == method}
    errors = [by_setting[s]["rmse"] for s in settings]
    assert errors == sorted(errors, reverse=True) and errors[-1] < errors[0], dict(zip(settings, errors))


def test_upsample_floors_are_measured(bench_run):
    """One floor per reduced resolution, each a share of the whole and no more than it."""
    _, results = bench_run
    floors = results["upsample_floors"]
    assert [f["resolution"] for f in floors] == ["half", "quarter"]
    for f in floors:
        assert f["rmse"] > 0 and 0.0 <= f["near_light_share"] <= 1.0
        # The two parts of the squared error add up to the whole (float64 sums of one array).
        assert f["rmse_without_near_light"] ** 2 == pytest.approx(
            f["rmse"] ** 2 * (1 - f["near_light_share"]), rel=1e-9
        )


def test_near_light_mask_is_the_composites_box(gl):
    from py_reference.reference.composite import near_light_mask

    params = dict(
        gl.manifest.defaults("composite"),
        method="screen",
        rays_resolution="quarter",
        light_uv=[0.25, 0.75],
        near_light_radius=0.05,
    )
    mask = near_light_mask(params, (200, 100), 4)  # uv has y up: the light is in the top half
    ys, xs = np.nonzero(mask)
    assert (xs.min(), xs.max() + 1, ys.min(), ys.max() + 1) == (45, 55, 20, 30)  # 5 px either side of (50, 25)
    assert mask.sum() == 100
    assert not near_light_mask(params, (200, 100), 1).any()


def test_committed_results_are_complete():
    """The committed JSON the site's performance section reads: one run on one machine,
    both sizes, every shipped scene, both families."""
    from py_reference.paths import BENCHMARK_DIR, SCENES_DIR

    results = json.loads((BENCHMARK_DIR / "results.json").read_text())
    records = results["records"]
    assert {(r["width"], r["height"]) for r in records} == {(1280, 720), (640, 360)}
    assert {r["scene"] for r in records} == {f.stem for f in SCENES_DIR.glob("*.json")}
    assert {r["family"] for r in records} == {"screen", "march"}
    assert results["machine"]["gl_renderer"] and results["targets"]
    assert {(f["scene"], f["width"]) for f in results["upsample_floors"]} == {(r["scene"], r["width"]) for r in records}
    froxel = results["froxel"]  # issue 12's own tables, and its targets worked out from them
    assert len(froxel["closed_form"]) == 2 and {(r["width"], r["height"]) for r in froxel["scaling"]} == {
        (640, 360),
        (1280, 720),
        (1920, 1080),
    }
    assert {r["step_m"] for r in froxel["moving_camera"]} == {0.005, 0.05, 0.3}
    assert set(results["froxel_targets"]["history_wins"]) == {str(s) for s in (0.005, 0.05, 0.3)}
    assert any(r["method"].startswith("froxel") for r in records)


def test_the_froxel_study_at_a_small_scale(gl, tmp_path):
    """froxel_study's three tables on tiny sizes, and the report's section from them."""
    from py_reference.bench import froxel_study
    from py_reference.bench.calibration import calibration_draw
    from py_reference.bench.clock import choose_clock
    from py_reference.bench.gpu_chain import GpuChain
    from py_reference.bench.report import markdown
    from py_reference.bench.run import upload_scene
    from py_reference.bench.targets import froxel_targets
    from py_reference.paths import SCENES_DIR
    from py_reference.scene_file import load_scene

    chain = GpuChain(gl)
    try:
        clock, _ = choose_clock(gl.ctx, calibration_draw(chain, (32, 32)))
        file = SCENES_DIR / "colonnade.json"
        scene = load_scene(file)
        closed = froxel_study.closed_form(gl, file)
        assert [r["case"] for r in closed] == ["fog everywhere", "layer top 3 m over the eye"]
        assert all(0 < r["p99"] < 1e-2 for r in closed)  # the issue's bound (tests/test_froxel_pass.py measures it)
        scaling = froxel_study.scaling(
            gl, chain, clock, scene, 1, lambda size: upload_scene(gl, chain, scene, size), sizes=((32, 18), (48, 27))
        )
        assert [(r["width"], r["height"]) for r in scaling] == [(32, 18), (48, 27)]
        assert all(r["froxel_ms"] > 0 and r["per_pixel_ms"] > 0 for r in scaling)
    finally:
        chain.release()
    moving = froxel_study.moving_camera(gl, scene, size=(32, 18), frames=3, scored=range(1, 3))
    assert len(moving) == 3 * 6 and all(np.isfinite(r["rmse"]) and r["rmse"] > 0 for r in moving)
    results = {
        "froxel": {"scene": "colonnade", "closed_form": closed, "scaling": scaling, "moving_camera": moving},
        "records": [],
        "machine": {"cpu": "-", "cpus": 2, "gl_renderer": "-", "clock": "-"},
        "repeats": 1,
        "generated": "-",
        "calibration": {"ns_per_tap": None},
    }
    targets = froxel_targets(results)
    assert targets["closed_form_met"] and set(targets["history_wins"]) == {"0.005", "0.05", "0.3"}
    assert "## Froxel grid" in markdown(results)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--sizes", "12x"], "expected WIDTHxHEIGHT"),
        (["--families", "screen,fourier"], "unknown 'fourier'"),
        (["--scenes", "moon"], "no scene 'moon'"),
        (["--repeats", "0"], "at least 1"),
    ],
)
def test_bad_input_is_refused(tmp_path, capsys, args, message):
    out = tmp_path / "out"
    code = main(
        ["bench", "--sizes", "16x9", "--out", str(out), *args]
        if "--sizes" not in args
        else ["bench", "--out", str(out), *args]
    )
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("error: ") and message in err, err
    assert not out.exists(), "a refused run wrote output"


def test_out_must_be_a_directory(tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("x")
    assert main(["bench", "--sizes", "16x9", "--out", str(target)]) == 2
    assert "not a directory" in capsys.readouterr().err


def test_the_skips_table_names_what_each_case_runs(capsys):
    """`bench-skips` at a tiny size: one row per case with the passes it ran, the
    scene-only baseline first (ratio 1.00, its pairs with itself beside it), and the fog at
    full resolution with no blend drawing neither the upsample nor the temporal copy."""
    from py_reference.bench.skips import cases
    from py_reference.paths import SCENES_DIR
    from py_reference.scene_file import load_scene

    assert main(["bench-skips", "--size", "32x18", "--repeats", "1"]) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| ") and "---" not in line][1:]
    names = [name for name, *_ in cases(load_scene(SCENES_DIR / "window_wall.json"))]
    assert [row.split(" | ")[0][2:] for row in rows] == names
    assert rows[0].split(" | ")[3] == "1.00" and "against itself" in rows[0]
    full = next(row for row in rows if "no blend" in row).split(" | ")[1]
    assert "volumetric" in full and "volumetric_upsample" not in full and "temporal" not in full


def test_a_chain_made_after_another_context_ended_draws_in_its_own(gl):
    """A command run in this process (bench-skips, render) makes a GL context of its own and
    releases it, which leaves no context current. A GpuChain made then must draw in its
    executor's context, the same image as a chain made before: its quad was once made in
    none, and llvmpipe crashed in a later draw of the session's context."""
    from py_reference.bench.gpu_chain import GpuChain, Step
    from py_reference.gl_context import create_context

    image = np.random.default_rng(1).random((9, 16, 4), dtype=np.float32)

    def blurred() -> np.ndarray:
        chain = GpuChain(gl)
        try:
            chain.upload("source", image)
            program = chain.peer_program("peers/kawase_blur.frag")
            chain.draw(
                [Step(program, {"source": "source"}, "out", (16, 9), {"output_size": (16.0, 9.0), "offset": 1.0})]
            )
            return chain.read("out")
        finally:
            chain.release()

    before = blurred()
    create_context().release()
    after = blurred()
    assert 0 < np.abs(before - image).max() and np.isfinite(after).all()  # the blur changed the image
    np.testing.assert_array_equal(after, before)


@pytest.mark.parametrize(
    "family, method, setting",
    [
        ("screen", "classic (GPU Gems)", "64 taps, full"),
        ("screen", "classic (GPU Gems)", "32 taps, quarter, bilinear"),
        ("screen", "project: graded taps", "32 taps, half"),
        ("screen", "project: graded jittered taps, radial denoise", "32 taps, quarter"),
        ("screen", "project: even midpoint taps", "48 taps, quarter"),
        ("march", "uniform steps", "64 steps, full"),
        ("march", "half resolution + bilateral upsample", "32 steps, half"),
        ("march", "jitter + temporal accumulation", "8 steps x 8 frames, half"),
        ("march", "froxel grid", "80x45x32"),
        ("march", "froxel grid + history", "80x45x64 x 32 frames"),
    ],
)
def test_the_benchmark_renders_what_the_pass_graph_does(gl, family, method, setting):
    """A case's GPU chain (graph_steps: the plan, its values, identities and histories,
    each pass drawn on resident textures) gives exactly the pass graph's image: the
    screen-space rays of the blur and composite over a black scene (the benchmark's), the
    fog after the case's frames of a held view (render_sequence). The errors the benchmark
    reports are those of the product's own passes, not of a set-up of its own."""
    from py_reference import frame_loop, image_pass
    from py_reference.bench import run as bench_module
    from py_reference.bench.gpu_chain import GpuChain
    from py_reference.bench.march_methods import march_cases
    from py_reference.bench.screen_methods import screen_cases
    from py_reference.paths import SCENES_DIR
    from py_reference.scene_file import load_scene

    scene = load_scene(SCENES_DIR / "window_wall.json")
    size = (96, 54)
    chain = GpuChain(gl)
    try:
        inputs = bench_module.upload_scene(gl, chain, scene, size)
        cases, _ = (screen_cases if family == "screen" else march_cases)(gl, scene, size)
        case = next(c for c in cases if (c.method, c.setting) == (method, setting))
        from_chain = bench_module.render_case(chain, case)
    finally:
        chain.release()
    if family == "march":
        expected = frame_loop.render_sequence(gl, [scene] * case.frames, size, "volumetric", case.values)[-1][
            "volumetric"
        ]
    else:
        sun = {name: scene.from_scene(name, *size, gl.manifest.constants) for name in ("light_uv", "light_radius")}
        params = dict(gl.manifest.defaults("composite"), **case.values, **sun)
        blur = {name: params[name] for name in gl.manifest.defaults("radial_blur")}
        rays = image_pass.run_image_pass(gl, "radial_blur", {"occlusion": inputs["occlusion"]}, blur)
        images = {
            "scene": image_pass.black(*size),
            "rays": rays,
            "occlusion": inputs["occlusion"],
            "depth": inputs["depth"],
        }
        expected = image_pass.run_image_pass(gl, "composite", images, params)
    assert from_chain[..., :3].max() > 0
    np.testing.assert_array_equal(from_chain, expected)


def test_each_fog_case_draws_the_integration_its_method_names(gl):
    """The march's cases and its converged look are marches whatever the fog's default
    (the sun in spans since it won): when the default moved, the baseline and the
    reference silently became spans, and every ratio was to a spans frame."""
    from py_reference.bench.march_methods import march_cases
    from py_reference.paths import SCENES_DIR
    from py_reference.scene_file import load_scene

    cases, looks = march_cases(gl, load_scene(SCENES_DIR / "window_wall.json"), (96, 54))
    expected = {
        "sun in spans": "spans",
        "sun in spans, epipolar": "epipolar",
        "froxel grid": "froxel",
        "froxel grid + history": "froxel",
    }
    for case in cases:
        assert case.values["integration"] == expected.get(case.method, "per_pixel"), (case.method, case.setting)
    assert looks["march look"].values["integration"] == "per_pixel"
    assert {c.method for c in cases} >= set(expected)


@pytest.fixture
def window_wall():
    return shipped_scene("window_wall")


def test_the_orbit_turns_the_camera_a_degree_a_frame_about_its_target(window_wall):
    """bench-orbit's camera path: the scene's own view first, then turned about the
    vertical through the target by ORBIT_DEGREES a frame, its distance and height kept."""
    from py_reference.bench.orbit_study import ORBIT_DEGREES, orbit_shots

    shots = orbit_shots(window_wall, 4)
    np.testing.assert_array_equal(shots[0].camera_position, window_wall.camera_position)
    offsets = [s.camera_position - s.camera_target for s in shots]
    for before, after in zip(offsets, offsets[1:]):
        assert np.linalg.norm(after) == pytest.approx(np.linalg.norm(before))
        assert after[1] == pytest.approx(before[1])
        turn = np.degrees(np.arccos(np.dot(before[[0, 2]], after[[0, 2]]) / np.linalg.norm(before[[0, 2]]) ** 2))
        assert turn == pytest.approx(ORBIT_DEGREES)


def test_the_orbit_scores_each_frame_against_that_frame_converged(gl, window_wall):
    """A method drawn with the converged look's own values scores 0 on every frame (the
    orbit compares frame i with frame i's truth); the march of few steps, not."""
    from py_reference.bench.orbit_study import orbit

    converged = {"integration": "per_pixel", "steps": 8, "resolution": "full", "jitter": "none", "temporal": "off"}
    methods = {"as converged": converged, "two steps": dict(converged, steps=2)}
    rows = orbit(gl, window_wall, methods, size=(48, 27), frames=3, scored_from=1, converged=converged)
    assert [r["method"] for r in rows] == list(methods)
    assert rows[0]["flip"] == 0 and rows[0]["flip_p99"] == 0 and rows[0]["looks_converged"]
    assert rows[1]["flip"] > 0 and rows[1]["scored"] == "1-2"


def test_bench_orbit_refuses_a_bad_size_before_any_work(capsys):
    assert main(["bench-orbit", "--size", "wide"]) == 2
    assert "--size" in capsys.readouterr().err


def test_bench_orbit_refuses_methods_it_does_not_have(capsys):
    assert main(["bench-orbit", "--methods", "epipolar"]) == 2
    assert "names none of" in capsys.readouterr().err


def _orbit_row(scene, method, flip, p99):
    return {"scene": scene, "method": method, "flip": flip, "flip_p99": p99, "frames": 12, "width": 320, "height": 180}


def test_the_orbit_figures_say_where_a_history_is_better_and_by_how_much():
    """A history is better on a scene only by mean and p99 both (a lower mean bought with
    worse blocks is not); the figures list the others with their numbers."""
    from py_reference.bench.orbit_study import FROXEL_PAIR, PER_PIXEL_PAIR, orbit_figures

    with_it, without = FROXEL_PAIR
    rows = [
        _orbit_row("Colonnade", with_it, 0.018, 0.079),
        _orbit_row("Colonnade", without, 0.019, 0.084),
        _orbit_row("Forest", with_it, 0.028, 0.140),  # lower mean, worse p99: not better
        _orbit_row("Forest", without, 0.029, 0.130),
        _orbit_row("Window wall", with_it, 0.0303, 0.119),
        _orbit_row("Window wall", without, 0.0282, 0.114),
        _orbit_row("Window wall", PER_PIXEL_PAIR[0], 0.06, 0.3),
        _orbit_row("Window wall", PER_PIXEL_PAIR[1], 0.02, 0.1),
    ]
    figures = orbit_figures(rows)
    assert figures["froxel_history_better_on"] == "the colonnade"
    assert figures["froxel_history_scenes"] == "3"
    assert figures["froxel_history_worse_on"] == (
        "the forest (0.028 / 0.14 against 0.029 / 0.13) and the window wall (0.0303 / 0.119 against 0.0282 / 0.114)"
    )
    assert figures["per_pixel_history_ratio"] == "3"
    assert figures["per_pixel_history_worse_on"] == "the window wall (0.06 / 0.3 against 0.02 / 0.1)"
    assert figures["histories_no_worse_on"] == "no scene"  # the per-pixel one has the window wall only, the grid's not
    assert (figures["frames"], figures["size"], figures["degrees"]) == ("12", "320x180", "1")
    assert orbit_figures([])["froxel_history_better_on"] == "not measured"


def test_a_history_within_even_of_none_is_neither_better_nor_worse():
    """targets.EVEN: a history a hair from none (the grid's under the orbit, which keeps
    only froxels that hardly moved) is even with it, whichever side it lies on."""
    from py_reference.bench.orbit_study import EVEN, FROXEL_PAIR, PER_PIXEL_PAIR, orbit_figures

    rows = []
    for scene, share in (("Colonnade", 1 + EVEN / 3), ("Forest", 1 - EVEN / 3)):
        rows += [
            _orbit_row(scene, FROXEL_PAIR[0], 0.02 * share, 0.1 * share),
            _orbit_row(scene, FROXEL_PAIR[1], 0.02, 0.1),
        ]
        rows += [_orbit_row(scene, PER_PIXEL_PAIR[0], 0.03, 0.2), _orbit_row(scene, PER_PIXEL_PAIR[1], 0.03, 0.2)]
    rows.append(_orbit_row("Window wall", FROXEL_PAIR[0], 0.02 * (1 + 2 * EVEN), 0.1))
    rows.append(_orbit_row("Window wall", FROXEL_PAIR[1], 0.02, 0.1))
    figures = orbit_figures(rows)
    assert figures["froxel_history_better_on"] == "no scene"
    assert figures["froxel_history_worse_on"].startswith("the window wall (")
    assert figures["histories_no_worse_on"] == "the colonnade and the forest"
    assert figures["per_pixel_history_ratio"] == "1"
