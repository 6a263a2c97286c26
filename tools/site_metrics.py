"""Prints the article's bundle size (gzipped; every chunk it may load, the lazily loaded
demos included) and its time to first frame in headless
Chromium, on both GL back ends, as a table: `make site-metrics`.

Time to first frame is performance.now() when the sandbox finished drawing its first
frame, median of five page loads in one browser; the machines are shared, so compare
rows measured in the same run."""

from __future__ import annotations

import gzip
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from browser import BACKENDS, CHROMIUM, QUIET, StaticServer, build_site  # noqa: E402

LOADS = 5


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


def first_frames(origin: str) -> dict[str, list[float]]:
    from playwright.sync_api import sync_playwright

    times = {}
    with sync_playwright() as p:
        for backend, args in BACKENDS.items():
            browser = p.chromium.launch(executable_path=str(CHROMIUM), args=QUIET + args)
            times[backend] = []
            for _ in range(LOADS):
                page = browser.new_page(viewport={"width": 1280, "height": 900}, reduced_motion="reduce")
                page.goto(f"{origin}/index.html#sandbox")  # the sandbox draws once in view
                page.wait_for_function("document.querySelector('#sandbox .demo-view').dataset.firstFrameMs")
                times[backend].append(
                    float(page.eval_on_selector("#sandbox .demo-view", "e => e.dataset.firstFrameMs"))
                )
                page.close()
            browser.close()
    return times


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        dist = build_site(Path(tmp) / "dist")
        sizes = bundle_sizes(dist)
        print("| part | bytes | gzipped |\n|---|---:|---:|")
        for kind, (raw, packed) in sizes.items():
            print(f"| {kind} | {raw:,} | {packed:,} |")
        total = sum(s[1] for k, s in sizes.items() if k != "fonts")
        print(f"| html + js + css | | {total:,} |\n")
        server = StaticServer(dist)
        try:
            times = first_frames(server.origin)
        finally:
            server.close()
        print("| back end | first frame, median ms | spread (min-max) |\n|---|---:|---:|")
        for backend, values in times.items():
            print(f"| {backend} | {statistics.median(values):.0f} | {min(values):.0f}-{max(values):.0f} |")


if __name__ == "__main__":
    main()
