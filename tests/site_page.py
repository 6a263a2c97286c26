"""Helpers to open the article in Chromium and read what its canvases show."""

from __future__ import annotations

import base64
import tempfile
from pathlib import Path

import numpy as np

from py_reference.image_io import read_image
from py_reference.paths import REPO_ROOT

SCREENSHOTS = REPO_ROOT / "tests" / "output" / "site"
# Chromium's own GL driver chatter (ANGLE reporting a ReadPixels stall when a canvas is
# read), not a message of the page's.
BROWSER_CHATTER = ("GL Driver Message",)


class OpenedPage:
    # 1000 px tall: the sandbox and its controls fill it and the ray-marching demo below
    # is out of view, so it draws nothing. At 1700 px both drew, the fog's frames took
    # 2-3 s each on SwiftShader, and the sandbox's refinement took 40 s instead of 7 s.
    def __init__(self, browser, url: str, reduced_motion: str = "reduce", viewport=(1000, 1000), init_script=None):
        self.context = browser.new_context(
            viewport={"width": viewport[0], "height": viewport[1]}, reduced_motion=reduced_motion
        )
        if init_script:
            self.context.add_init_script(init_script)  # runs in the page before its own scripts
        self.page = self.context.new_page()
        self.messages: list[str] = []
        self.requests: list[str] = []
        self.page.on("console", lambda m: self.messages.append(f"{m.type}: {m.text}"))
        self.page.on("pageerror", lambda e: self.messages.append(f"pageerror: {e}"))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.goto(url)

    def own_messages(self, kinds=("error", "warning", "pageerror")) -> list[str]:
        return [m for m in self.messages if m.split(":")[0] in kinds and not any(c in m for c in BROWSER_CHATTER)]

    def frames(self, selector: str) -> int:
        return int(self.page.eval_on_selector(selector, "e => e.dataset.frames || 0"))

    def wait_frames(self, selector: str, at_least: int = 1, timeout: float = 60000) -> None:
        # 60 s: on a software renderer a frame can take seconds while a demo refines a
        # held view, and 20 s timed out on a busy machine (2026-12-18).
        self.page.wait_for_function(
            "([s, n]) => Number(document.querySelector(s)?.dataset.frames || 0) >= n",
            arg=[selector, at_least],
            timeout=timeout,
        )

    def wait_settled(self, demo: str = "#sandbox", timeout: float = 60000) -> None:
        """Until the demo has drawn all it will for the view it holds (its refinement of a
        held view finished): a picture to compare with."""
        self.page.wait_for_function(
            "(s) => document.querySelector(s)?.dataset.settled === 'true'", arg=demo, timeout=timeout
        )

    def unfold(self, demo: str) -> None:
        """Open a demo's folded controls ("More settings")."""
        self.page.wait_for_selector(f"{demo} details")
        self.page.eval_on_selector_all(f"{demo} details", "ds => ds.forEach(d => (d.open = true))")

    def canvas(self, selector: str) -> np.ndarray:
        """What a canvas shows, as float RGB in [0, 1] (rows top-down)."""
        url = self.page.eval_on_selector(selector, "c => c.toDataURL('image/png')")
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "canvas.png"
            path.write_bytes(base64.b64decode(url.split(",", 1)[1]))
            return read_image(path)[..., :3]

    def screenshot(self, selector: str, name: str) -> Path:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        path = SCREENSHOTS / f"{name}.png"
        # A clip of the page, not the element's own screenshot: that waits for the element
        # to hold still over two animation frames, and while another demo in view refines,
        # each frame blocks the page for its GPU time (software compositing reads every
        # WebGL frame back: 350 ms a frame on SwiftShader), so it timed out (2026-12-18).
        element = self.page.locator(selector)
        element.scroll_into_view_if_needed()
        self.page.screenshot(path=str(path), clip=element.bounding_box())
        return path

    def close(self) -> None:
        self.context.close()


def goto_pass_lab(page, site_origin: str):
    """The pass lab (passes.html, its passLab hooks) on an open page, once it is ready."""
    page.goto(f"{site_origin}/passes.html")
    page.wait_for_selector("body[data-ready=true]")
    return page
