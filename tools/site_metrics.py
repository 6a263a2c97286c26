"""Prints the article's bundle size (gzipped; every chunk it may load, the lazily loaded
demos included), its time to first frame and how each demo follows a drag, in headless
Chromium on both GL back ends, as tables: `make site-metrics`.

Time to first frame is performance.now() when the sandbox finished drawing its first
frame, median of five page loads in one browser. A drag is a reader orbiting a demo's
picture for DRAG_SECONDS at 1440x900: DRAG_MOVES pointer moves sent at an even pace, the
frames the demo presented meanwhile over the drag's wall time (it lasts longer when the
page is too busy to take the moves), and how many of the moves the page handled while
the button was down. The machines are shared, so compare rows measured in the same run.

`--against REV` times the first frame paired: this checkout's site and REV's (built from
a temporary git worktree with this checkout's node_modules) loaded in alternation, ABBA,
PAIRED_LOADS pairs per back end in one browser, and reports the median of the per-pair
ratios with their range, as the benchmark reports its ratios."""

from __future__ import annotations

import argparse
import gzip
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))

from browser import BACKENDS, CHROMIUM, QUIET, StaticServer, build_site  # noqa: E402

LOADS = 5
PAIRED_LOADS = 8
DRAG_SECONDS = 3.0
DRAG_MOVES = 60
DRAG_VIEWPORT = (1440, 900)


# Chunks of other pages: the pass lab (a test page) and the Shader Sandbox's editor.
OTHER_PAGES = ("passes", "shader_sandbox")


def bundle_sizes(dist: Path) -> dict[str, tuple[int, int]]:
    """The article's html, js and css, every chunk it may load (the demos load theirs as the
    reader comes near them), and its fonts."""
    sizes = {}
    for kind, pattern in (
        ("html", "index.html"),
        ("js", "assets/*.js"),
        ("css", "assets/*.css"),
        ("fonts", "assets/*.woff2"),
    ):
        files = [f for f in dist.glob(pattern) if not f.name.startswith(OTHER_PAGES)]
        raw = sum(f.stat().st_size for f in files)
        packed = sum(len(gzip.compress(f.read_bytes(), 9)) for f in files)
        sizes[kind] = (raw, packed)
    return sizes


def first_frame_of(browser, origin: str) -> float:
    page = browser.new_page(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
    page.goto(f"{origin}/index.html#sandbox")  # the sandbox draws once in view
    page.wait_for_function("document.querySelector('#sandbox .demo-view').dataset.firstFrameMs")
    ms = float(page.eval_on_selector("#sandbox .demo-view", "e => e.dataset.firstFrameMs"))
    page.close()
    return ms


def paired_first_frames(origin: str, other: str) -> dict[str, tuple[list[float], list[float]]]:
    """Per back end: this site's and the other's first frames, loaded ABBA in one browser."""
    from playwright.sync_api import sync_playwright

    out = {}
    with sync_playwright() as p:
        for backend, args in BACKENDS.items():
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=QUIET + args)
            mine, theirs = [], []
            for i in range(PAIRED_LOADS):
                order = ((mine, origin), (theirs, other)) if i % 2 == 0 else ((theirs, other), (mine, origin))
                for times, at in order:
                    times.append(first_frame_of(browser, at))
            browser.close()
            out[backend] = (mine, theirs)
    return out


def check_revision(revision: str) -> None:
    """Before any work: a revision git knows, or one message and exit status 2."""
    known = subprocess.run(["git", "rev-parse", "--verify", f"{revision}^{{commit}}"], cwd=REPO, capture_output=True)
    if known.returncode != 0:
        print(f"error: --against {revision}: no such revision in this repository", file=sys.stderr)
        sys.exit(2)


def build_revision(revision: str, out_dir: Path) -> Path:
    """REV's site, built in a temporary worktree that borrows this checkout's node_modules."""
    tree = out_dir.parent / "worktree"
    add = ["git", "worktree", "add", "--detach", str(tree), revision]
    subprocess.run(add, cwd=REPO, check=True, capture_output=True)
    try:
        os.symlink(REPO / "node_modules", tree / "node_modules")
        return build_site(out_dir, root=tree)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO, check=False, capture_output=True)


def first_frames(origin: str) -> dict[str, list[float]]:
    from playwright.sync_api import sync_playwright

    times = {}
    with sync_playwright() as p:
        for backend, args in BACKENDS.items():
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=QUIET + args)
            times[backend] = [first_frame_of(browser, origin) for _ in range(LOADS)]
            browser.close()
    return times


def drag(page, demo: str) -> dict:
    """Orbit `demo`'s picture for DRAG_SECONDS: frames presented per second of the drag,
    and the share of the pointer moves the page handled while the button was down."""
    import time

    view = page.locator(f"{demo} .demo-view")
    view.scroll_into_view_if_needed()
    page.wait_for_function(
        "(s) => Number(document.querySelector(s).dataset.frames || 0) >= 1", arg=f"{demo} .demo-view"
    )
    page.wait_for_timeout(1500)  # let a held view finish refining
    page.eval_on_selector(
        f"{demo} canvas",
        "c => { c.dataset.moves = '0'; c.addEventListener('pointermove', e => { if (e.buttons) c.dataset.moves = "
        "String(Number(c.dataset.moves) + 1); }); }",
    )
    box = view.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    frames = int(view.get_attribute("data-frames"))
    page.mouse.move(x, y)
    page.mouse.down()
    start = time.perf_counter()
    for i in range(1, DRAG_MOVES + 1):
        page.mouse.move(x + 200 * i / DRAG_MOVES, y + 40 * i / DRAG_MOVES)
        pause = start + DRAG_SECONDS * i / DRAG_MOVES - time.perf_counter()
        if pause > 0:
            time.sleep(pause)
    elapsed = time.perf_counter() - start
    drawn = int(view.get_attribute("data-frames")) - frames
    moves = int(page.eval_on_selector(f"{demo} canvas", "c => c.dataset.moves"))
    page.mouse.up()
    return {"fps": drawn / elapsed, "seconds": elapsed, "moves": moves}


def drags(origin: str) -> dict[tuple[str, str], dict]:
    from playwright.sync_api import sync_playwright

    out = {}
    with sync_playwright() as p:
        for backend, args in BACKENDS.items():
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=QUIET + args)
            for demo in ("#sandbox", "#raymarch"):
                page = browser.new_page(
                    viewport={"width": DRAG_VIEWPORT[0], "height": DRAG_VIEWPORT[1]}, reduced_motion="reduce"
                )
                page.goto(f"{origin}/index.html{demo}")
                out[(backend, demo)] = drag(page, demo)
                page.close()
            browser.close()
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", metavar="REV", help="also time the first frame paired with REV's site")
    args = parser.parse_args()
    if args.against:
        check_revision(args.against)
    with tempfile.TemporaryDirectory() as tmp:
        dist = build_site(Path(tmp) / "dist")
        sizes = bundle_sizes(dist)
        print("| part | bytes | gzipped |\n|---|---:|---:|")
        for kind, (raw, packed) in sizes.items():
            print(f"| {kind} | {raw:,} | {packed:,} |")
        total = sum(s[1] for k, s in sizes.items() if k != "fonts")
        print(f"| html + js + css | | {total:,} |\n")
        other = build_revision(args.against, Path(tmp) / "other" / "dist") if args.against else None
        server = StaticServer(dist)
        other_server = StaticServer(other) if other else None
        try:
            times = first_frames(server.origin)
            paired = paired_first_frames(server.origin, other_server.origin) if other_server else {}
            dragged = drags(server.origin)
        finally:
            server.close()
            if other_server:
                other_server.close()
        print("| back end | first frame, median ms | spread (min-max) |\n|---|---:|---:|")
        for backend, values in times.items():
            print(f"| {backend} | {statistics.median(values):.0f} | {min(values):.0f}-{max(values):.0f} |")
        if paired:
            print(f"\nFirst frame paired with {args.against}, {PAIRED_LOADS} pairs loaded ABBA:\n")
            print(f"| back end | this, median ms | {args.against}, median ms | ratio, median (min-max) |")
            print("|---|---:|---:|---:|")
            for backend, (mine, theirs) in paired.items():
                ratios = sorted(a / b for a, b in zip(mine, theirs))
                print(
                    f"| {backend} | {statistics.median(mine):.0f} | {statistics.median(theirs):.0f} | "
                    f"{statistics.median(ratios):.3f} ({ratios[0]:.3f}-{ratios[-1]:.3f}) |"
                )
        print(f"\nA {DRAG_SECONDS:g} s drag of {DRAG_MOVES} pointer moves at {DRAG_VIEWPORT[0]}x{DRAG_VIEWPORT[1]}:\n")
        print("| back end | demo | frames a second | drag lasted, s | moves handled |\n|---|---|---:|---:|---:|")
        for (backend, demo), r in dragged.items():
            print(f"| {backend} | {demo} | {r['fps']:.1f} | {r['seconds']:.1f} | {r['moves']} of {DRAG_MOVES} |")


if __name__ == "__main__":
    main()
