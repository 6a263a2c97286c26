"""Command line of the harness: `python -m py_reference --help`."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from . import frame_loop, image_pass, pass_graph
from .cli_bench import add_bench_commands
from .errors import HarnessError
from .image_io import read_image, write_image
from .manifest import load_manifest
from .paths import SHADERS_DIR
from .scene_file import load_scene
from .sizes import parse_size

DEFAULT_SIZE = "960x540"
_opened: list = []  # GL executors this command made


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
    if getattr(args, "reference", False):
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
        image = frame_loop.render(executor, scene, parse_size(args.size), args.stage, overrides)
    else:
        if "frame" in overrides:
            raise HarnessError("--frames numbers the frames itself; leave out --set frame")
        frames = frame_loop.render_sequence(
            executor, [scene] * args.frames, parse_size(args.size), args.stage, overrides
        )
        image = frames[-1][args.stage]
    _finish(executor, image, out, display)


def cmd_figure_spans(args) -> None:
    from .pass_graph import passes_for, resolve_params
    from .spans_figure import FIND_SIZE, write_spans_figure

    executor = _executor(args)
    manifest = executor.manifest
    overrides = _pairs(args.set, "--set")
    params = resolve_params(
        manifest, passes_for(manifest, "volumetric"), overrides, from_scene_allowed=False, screen=FIND_SIZE
    )
    walk = write_spans_figure(executor, load_scene(args.scene), params["volumetric"], Path(args.out))
    print(f"wrote {args.out}: {len(walk.fetches)} fetches, {len(walk.runs)} lit spans")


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
    inputs = {slot: read_image(path) for slot, path in _pairs(args.inputs, "--in").items()}
    screen = image_pass.screen_of(manifest, pass_, inputs)  # for an option it chooses (resolution auto)
    params = pass_graph.resolve_params(manifest, [pass_], overrides, from_scene_allowed=True, screen=screen)[pass_.name]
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

    add_bench_commands(sub)

    figure = sub.add_parser(
        "figure-spans", help="the article's figure of one ray's spans over the sun's shadow map (an .svg)"
    )
    figure.add_argument("scene", help="scene JSON file (see scenes/)")
    figure.add_argument("--out", required=True, help="the .svg to write")
    figure.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a fog parameter; repeatable")
    shaders_option(figure)
    figure.set_defaults(run=cmd_figure_spans)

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
