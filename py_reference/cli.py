"""Command line of the harness: `python -m py_reference --help`."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from . import frame_loop, image_pass, pass_graph
from .errors import HarnessError
from .image_io import read_image, write_image
from .manifest import load_manifest
from .paths import BENCHMARK_DIR, SHADERS_DIR
from .scene import load_scene

DEFAULT_SIZE = "960x540"
_opened: list = []  # GL executors this command made


def _size(text: str, flag: str = "--size") -> tuple[int, int]:
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise HarnessError(f"{flag} {text!r}: expected WIDTHxHEIGHT, e.g. 960x540") from None
    if width < 1 or height < 1:
        raise HarnessError(f"{flag} {text!r}: width and height must be at least 1")
    return width, height


def _pairs(items: list[str], flag: str) -> dict[str, str]:
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name or not value:
            raise HarnessError(f"{flag} {item!r}: expected NAME=VALUE")
        if name in out:
            raise HarnessError(f"{flag}: {name} given twice")
        out[name] = value
    return out


def _split_display(manifest, overrides: dict[str, str]) -> tuple[dict, dict]:
    display = {k: v for k, v in overrides.items() if k in manifest.passes[manifest.display_pass].params}
    return {k: v for k, v in overrides.items() if k not in display}, display


def _executor(args):
    if args.reference:
        from .reference import ReferencePasses

        return ReferencePasses(args.shaders)
    from .gl_context import create_context
    from .gl_passes import GLPasses

    _opened.append(GLPasses(create_context(), args.shaders))
    return _opened[-1]


def _finish(executor, image, out: Path, display_overrides: dict[str, str]) -> None:
    if out.suffix.lower() == ".png":
        image = frame_loop.display(executor, image, display_overrides)
    elif display_overrides:
        raise HarnessError(f"{', '.join(display_overrides)} only apply to .png output")
    write_image(out, image)


def cmd_render(args) -> None:
    out = Path(args.out)
    write_check(out)
    scene = load_scene(args.scene)
    executor = _executor(args)
    overrides, display = _split_display(executor.manifest, _pairs(args.set, "--set"))
    if args.frames < 1:
        raise HarnessError(f"--frames {args.frames}: at least 1")
    if args.frames == 1:
        image = frame_loop.render(executor, scene, _size(args.size), args.stage, overrides)
    else:
        if "frame" in overrides:
            raise HarnessError("--frames numbers the frames itself; leave out --set frame")
        frames = frame_loop.render_sequence(executor, [scene] * args.frames, _size(args.size), args.stage, overrides)
        image = frames[-1][args.stage]
    _finish(executor, image, out, display)


def cmd_pass(args) -> None:
    out = Path(args.out)
    write_check(out)
    manifest = load_manifest(Path(args.shaders) / "manifest.json")
    pass_ = manifest.get_pass(args.pass_name)
    if pass_.kind != "image":
        raise HarnessError(
            f"pass {pass_.name} draws scene geometry and takes no images; use `render SCENE --stage {pass_.outputs[0]}`"
        )
    overrides = _pairs(args.set, "--set")
    if pass_.name != manifest.display_pass:
        overrides, display = _split_display(manifest, overrides)
    else:
        display = {}
    params = pass_graph.resolve_params(manifest, [pass_], overrides, from_scene_allowed=True)[pass_.name]
    inputs = {slot: read_image(path) for slot, path in _pairs(args.inputs, "--in").items()}
    executor = _executor(args)
    image = image_pass.run_image_pass(executor, pass_.name, inputs, params)
    _finish(executor, image, out, display)


def cmd_params(args) -> None:
    manifest = load_manifest(Path(args.shaders) / "manifest.json")
    print(f"{'parameter':18} {'pass':12} {'type':6} {'default':>12}  {'range':>16}  unit / meaning")
    for p in manifest.params.values():
        rng = "|".join(p.options) if p.type == "enum" else f"[{p.min:g}, {p.max:g}]"
        default = ",".join(f"{v:g}" for v in p.default) if isinstance(p.default, list) else str(p.default)
        print(f"{p.name:18} {p.pass_name:12} {p.type:6} {default:>12}  {rng:>16}  {p.unit}: {p.meaning}")


def cmd_goldens(args) -> None:
    from . import goldens

    if args.action == "update":
        if Path(args.shaders).resolve() != SHADERS_DIR.resolve():
            raise HarnessError(
                f"goldens update renders the project's own shaders ({SHADERS_DIR}); a folder of "
                f"edited shaders ({args.shaders}) is checked against the goldens, never made them: "
                "use `goldens check --shaders DIR`"
            )
        goldens.update(args.shaders, args.scene)
    else:
        failures = goldens.check(args.shaders, args.scene)
        if failures:
            raise HarnessError(
                f"{len(failures)} golden image(s) differ: {', '.join(failures)} (actual, expected and "
                f"diff images in {goldens.FAILURE_DIR})"
            )


def cmd_bench_skips(args) -> None:
    from .bench import skips as bench_skips

    if args.repeats < 1:
        raise HarnessError("--repeats: at least 1")
    bench_skips.main(_size(args.size), args.repeats)


def cmd_bench(args) -> int:
    from .bench.report import write_all
    from .bench.run import FAMILIES, run
    from .scene import scene_files

    if args.verify:
        return _verify(args)
    if args.rewrite:
        return _rewrite(Path(args.out))
    sizes = list(dict.fromkeys(_size(text, "--sizes") for text in args.sizes.split(",")))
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
    from .bench.busy_core import busy_core

    with busy_core(args.busy_core):
        results = run(files, sizes, args.repeats, families, with_flip=not args.no_flip, methods=methods)
    results["machine"]["busy_core"] = args.busy_core
    for path in write_all(results, out):
        print(f"wrote {path}")
    return 0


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


def cmd_blue_noise(args) -> None:
    from .blue_noise import NOISE_FILE, write_noise_file

    write_noise_file()
    print(f"wrote {NOISE_FILE}")


def write_check(out: Path) -> None:
    """Refuse a bad output path before any work is done."""
    if out.suffix.lower() not in (".exr", ".png"):
        raise HarnessError(f"output {out}: use .exr for data or .png for viewing")
    if not out.parent.is_dir():
        raise HarnessError(f"output folder {out.parent} does not exist")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(prog="python -m py_reference", description=__doc__)
    top.add_argument("--shaders", type=Path, default=SHADERS_DIR, help="shader folder with manifest.json")
    sub = top.add_subparsers(dest="command", required=True)

    def shaders_option(p):
        # Also after the command (`goldens check --shaders DIR`); absent, the top level's holds.
        p.add_argument(
            "--shaders",
            type=Path,
            default=argparse.SUPPRESS,
            help="shader folder with manifest.json (for example one downloaded from the Shader Sandbox)",
        )

    def common(p):
        shaders_option(p)
        p.add_argument(
            "--set",
            action="append",
            default=[],
            metavar="NAME=VALUE",
            help="a parameter from the manifest (vectors as 0.4,0.6); repeatable",
        )
        p.add_argument("--out", required=True, help=".exr (float data) or .png (display step applied)")
        p.add_argument("--reference", action="store_true", help="run the NumPy reference instead of GL")

    render = sub.add_parser("render", help="a scene through the pass graph")
    render.add_argument("scene", help="scene JSON file (see scenes/)")
    render.add_argument("--size", default=DEFAULT_SIZE, help=f"WIDTHxHEIGHT (default {DEFAULT_SIZE})")
    render.add_argument(
        "--frames",
        type=int,
        default=1,
        help="render this many frames of a held camera (jitter moving on, temporal history "
        "accumulating) and write the last",
    )
    render.add_argument(
        "--stage",
        default="composite",
        help="slot to write: scene, occlusion, rays, depth, sun_shadow, spot_shadow, volumetric, composite, "
        "or an intermediate one (volumetric_raw, froxel_scattering, froxel_integrated, ...)",
    )
    common(render)
    render.set_defaults(run=cmd_render)

    one = sub.add_parser("pass", help="one image pass on given images")
    one.add_argument("pass_name", metavar="PASS")
    one.add_argument("--in", dest="inputs", action="append", default=[], metavar="SLOT=IMAGE")
    common(one)
    one.set_defaults(run=cmd_pass)

    params = sub.add_parser("params", help="list every parameter of the manifest")
    params.set_defaults(run=cmd_params)

    skips = sub.add_parser("bench-skips", help="time each skipped case against the scene-only frame")
    skips.add_argument("--size", default="640x360", help="WIDTHxHEIGHT")
    skips.add_argument("--repeats", type=int, default=5)
    skips.set_defaults(run=cmd_bench_skips)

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

    noise = sub.add_parser("blue-noise", help="rewrite shaders/data/blue_noise.json (void and cluster)")
    noise.set_defaults(run=cmd_blue_noise)

    gold = sub.add_parser("goldens", help="check or update the golden images under tests/golden")
    gold.add_argument("action", choices=["check", "update"])
    gold.add_argument("--scene", action="append", help="only this scene (file stem); repeatable")
    shaders_option(gold)
    gold.set_defaults(run=cmd_goldens)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        code = args.run(args)
    except HarnessError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    finally:
        for executor in _opened:
            executor.ctx.release()  # a command's GL context ends with it
        _opened.clear()
    return code or 0
