"""The benchmark's commands: bench (run, --verify, --rewrite), bench-compare, bench-skips
and bench-orbit; their options and what each checks before any work is done."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from .errors import HarnessError
from .paths import BENCHMARK_DIR
from .sizes import parse_size


def cmd_bench_skips(args) -> None:
    from .bench import skips as bench_skips

    if args.repeats < 1:
        raise HarnessError("--repeats: at least 1")
    bench_skips.main(parse_size(args.size), args.repeats)


def cmd_bench_orbit(args) -> int:
    """bench-orbit: each fog method under a dragged camera, against each frame converged."""
    import datetime
    import json

    from .bench.orbit_study import METHODS, orbit, results, table
    from .bench.report import atomic_write
    from .gl_context import create_context
    from .gl_passes import GLPasses
    from .scene_file import load_scene, scene_files

    size = parse_size(args.size, "--size")
    wanted = [w for w in args.methods.split(",") if w]
    methods = {name: v for name, v in METHODS.items() if not wanted or any(w in name for w in wanted)}
    if not methods:
        raise HarnessError(f"--methods {args.methods!r} names none of: {'; '.join(METHODS)}")
    files = scene_files(list(dict.fromkeys(args.scenes.split(","))) if args.scenes else None)
    out = Path(args.out) if args.out else None
    if out is not None and (out.is_dir() or not os.access(out.parent if out.parent.exists() else Path("."), os.W_OK)):
        raise HarnessError(f"--out {out}: not a writable file path")  # found now, not after the run
    gl = GLPasses(create_context())
    try:
        rows = [row for path in files for row in orbit(gl, load_scene(path), methods, size, progress=sys.stderr)]
    finally:
        gl.ctx.release()  # a command's GL context ends with it
    print(table(rows))
    if out is not None:
        generated = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
        atomic_write(out, (json.dumps(results(rows, generated), indent=1) + "\n").encode())
        print(f"wrote {out}")
    return 0


def cmd_bench(args) -> int:
    from .bench.report import write_all
    from .bench.run import FAMILIES, run
    from .scene_file import scene_files

    if args.errors_from and (args.verify or args.rewrite):
        raise HarnessError("--errors-from is for a run that times; --verify and --rewrite take no errors from a run")
    if args.verify:
        return _verify(args)
    if args.rewrite:
        return _rewrite(Path(args.out))
    sizes = list(dict.fromkeys(parse_size(text, "--sizes") for text in args.sizes.split(",")))
    if args.repeats < 1:
        raise HarnessError("--repeats: at least 1")
    families = tuple(dict.fromkeys(args.families.split(",")))
    unknown = set(families) - set(FAMILIES)
    if unknown:
        raise HarnessError(f"--families: unknown {sorted(unknown)[0]!r}; families are {', '.join(FAMILIES)}")
    files = scene_files(list(dict.fromkeys(args.scenes.split(","))) if args.scenes else None)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise HarnessError(f"--out {out}: not a directory")
    writable = out if out.is_dir() else next((p for p in out.parents if p.exists()), Path("."))
    if not os.access(writable, os.W_OK):
        raise HarnessError(f"--out {out}: {writable} is not writable")  # found now, not after the run
    methods = tuple(m for m in args.methods.split(",") if m)
    errors_from = None
    if args.errors_from:
        from .bench.verify import load_results

        earlier = load_results(Path(args.errors_from), "--errors-from")
        _covers(args.errors_from, earlier, families, [f.stem for f in files], sizes)
        errors_from = (Path(args.errors_from), earlier)
    from .bench.busy_core import busy_core

    with busy_core(args.busy_core):
        results = run(
            files,
            sizes,
            args.repeats,
            families,
            with_flip=not args.no_flip,
            methods=methods,
            errors_from=errors_from,
        )
    results["machine"]["busy_core"] = args.busy_core
    for path in write_all(results, out):
        print(f"wrote {path}")
    return 0


def _covers(path: str, earlier: dict, families, scenes, sizes) -> None:
    """Refuse, before any timing, errors from a run that lacks a family, scene or size this
    one times (a case it lacks within them is refused when its group comes up)."""
    seen = {
        "family": {r["family"] for r in earlier["records"]},
        "scene": {r["scene"] for r in earlier["records"]},
        "size": {(r["width"], r["height"]) for r in earlier["records"]},
    }
    wanted = {"family": families, "scene": scenes, "size": sizes}
    for kind, values in wanted.items():
        missing = [v for v in values if v not in seen[kind]]
        if missing:
            shown = f"{missing[0][0]}x{missing[0][1]}" if kind == "size" else missing[0]
            raise HarnessError(f"--errors-from {path}: it measured no {kind} {shown}; take errors from a run that did")


def cmd_bench_compare(args) -> int:
    """bench-compare A B: 0 when every target of A holds in B (bench/compare.py), 1 naming those that do not."""
    from .bench.compare import compare, table
    from .bench.verify import load_results

    first, second = load_results(Path(args.first), "first"), load_results(Path(args.second), "second")
    result = compare(first, second, args.bound)
    print(table(result, "A", "B"))
    failing = [f"{' '.join(map(str, r['group']))}" for r in result["targets"] if not r["holds"]]
    if failing:
        print(
            f"error: {len(failing)} target speed-ups of A do not hold in B (intervals apart, or more than "
            f"{args.bound:.0%} moved): {'; '.join(failing)}",
            file=sys.stderr,
        )
        return 1
    return 0


def _rewrite(out: Path) -> int:
    """bench --rewrite: the tables, plot and figures of a run again from its results.json."""
    from .bench.report import write_all
    from .bench.verify import load_results

    results = load_results(out / "results.json", "--out")
    for path in write_all(results, out):
        print(f"wrote {path}")
    return 0


def _verify(args) -> int:
    """bench --verify: 0 when every replayed ratio holds, 1 naming those that do not."""
    from .bench.verify import DEFAULT_CASES, TOLERANCE, table, verify

    cases = DEFAULT_CASES if args.cases is None else args.cases
    tolerance = TOLERANCE if args.tolerance is None else args.tolerance
    from .bench.busy_core import busy_core

    with busy_core(args.busy_core):
        rows = verify(Path(args.against), cases, tolerance, args.seed)
    print(table(rows, tolerance))
    outside = [r["case"] for r in rows if not r["holds"]]
    if outside:
        print(
            f"error: {len(outside)} of {len(rows)} replayed ratios fall outside the committed interval widened by "
            f"{tolerance:.0%}: {'; '.join(outside)}",
            file=sys.stderr,
        )
        return 1
    print(f"all {len(rows)} replayed ratios hold")
    return 0


def add_bench_commands(sub) -> None:
    """The benchmark's subcommands on the harness's parser."""
    skips = sub.add_parser("bench-skips", help="time each skipped case against the scene-only frame")
    skips.add_argument("--size", default="640x360", help="WIDTHxHEIGHT")
    skips.add_argument("--repeats", type=int, default=5)
    skips.set_defaults(run=cmd_bench_skips)

    orbit = sub.add_parser(
        "bench-orbit", help="each fog method while the camera orbits 1 degree a frame, against each frame converged"
    )
    orbit.add_argument("--size", default="320x180", help="WIDTHxHEIGHT")
    orbit.add_argument("--scenes", default="", help="comma-separated scene names (default: every shipped scene)")
    orbit.add_argument("--methods", default="", help="comma-separated parts of method names (default: all)")
    orbit.add_argument("--out", default="", help="also write the rows and their figures to this JSON file")
    orbit.set_defaults(run=cmd_bench_orbit)

    bench = sub.add_parser("bench", help="time every method against its error; tables, plot and results JSON")
    bench.add_argument("--sizes", default="1280x720,640x360", help="comma-separated WIDTHxHEIGHT list")
    bench.add_argument("--scenes", default="", help="comma-separated scene names (default: every shipped scene)")
    bench.add_argument("--families", default="screen,march", help="comma-separated: screen, march")
    bench.add_argument("--repeats", type=int, default=5, help="timed runs per case after one warm-up")
    bench.add_argument(
        "--methods",
        default="",
        help="comma-separated parts of method names: time only those (and the baseline); "
        "a partial run, not for benchmark/",
    )
    bench.add_argument("--no-flip", action="store_true", help="skip the FLIP metric (the slowest part at 1280x720)")
    bench.add_argument(
        "--out",
        default="bench-out",
        help=f"directory for results.json/.csv/.md and the plot; {BENCHMARK_DIR.name}/ holds the "
        "committed results the article draws",
    )
    bench.add_argument(
        "--verify",
        action="store_true",
        help="replay cases of committed results (--against), each paired with its baseline, and fail "
        "naming those whose ratio falls outside the committed interval widened by --tolerance",
    )
    bench.add_argument(
        "--busy-core",
        action="store_true",
        help="keep one core busy with a spinning process for the whole run or --verify (the check "
        "that paired ratios hold on a loaded machine; not for benchmark/)",
    )
    bench.add_argument(
        "--errors-from",
        default="",
        metavar="RESULTS",
        help="take every case's errors from an earlier run's results.json of the same sources (shaders, scenes, "
        "the harness code that renders and measures, driver) and only time: a reproducibility check's second run",
    )
    bench.add_argument(
        "--rewrite",
        action="store_true",
        help="write the tables, plot and article figures of --out again from its results.json, "
        "timing nothing (after a change to the report)",
    )
    bench.add_argument("--against", default=str(BENCHMARK_DIR / "results.json"), help="results.json to verify")
    bench.add_argument("--cases", type=int, default=None, help="how many cases --verify replays (the targets' first)")
    bench.add_argument("--tolerance", type=float, default=None, help="--verify's widening of each interval, a fraction")
    bench.add_argument("--seed", type=int, default=0, help="--verify's draw of the cases beyond the targets'")
    bench.set_defaults(run=cmd_bench)

    compare = sub.add_parser("bench-compare", help="two benchmark runs' targets and ratios side by side")
    compare.add_argument("first", help="results.json of the first run (A)")
    compare.add_argument("second", help="results.json of the second run (B)")
    compare.add_argument("--bound", type=float, default=0.2, help="how far (a fraction) a target speed-up may move")
    compare.set_defaults(run=cmd_bench_compare)
