"""Headless Chromium for the site tests: Debian's /usr/bin/chromium driven by playwright
(no browser download), against a fresh Vite build of site/ served from localhost.

Two GL back ends: Chromium's default for headless, SwiftShader, and ANGLE on desktop GL
through EGL, which on this machine is the same Mesa llvmpipe the harness uses."""

from __future__ import annotations

import functools
import http.server
import shutil
import subprocess
import threading
from pathlib import Path

from py_reference.errors import HarnessError
from py_reference.paths import REPO_ROOT

CHROMIUM = Path("/usr/bin/chromium")
# Closed network here: without these Chromium keeps trying to reach Google's hosts.
QUIET = [
    "--no-sandbox",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
    "--disable-default-apps",
]
BACKENDS = {
    "swiftshader": ["--enable-unsafe-swiftshader"],
    "mesa": ["--use-gl=angle", "--use-angle=gl-egl", "--ignore-gpu-blocklist"],
}


def build_site(out_dir: Path, root: Path = REPO_ROOT) -> Path:
    """The site built from the checkout at `root` (another revision's worktree, for a
    paired timing) into out_dir."""
    npx = shutil.which("npx")
    if npx is None:
        raise HarnessError("npx not found: the site tests need Node.js (make test installs the npm packages)")
    result = subprocess.run(
        [
            npx,
            "vite",
            "build",
            "--config",
            "site/vite.config.mjs",
            "--outDir",
            str(out_dir),
            "--emptyOutDir",
            "--logLevel",
            "error",
        ],
        cwd=root,
        capture_output=True,
        text=True,
    )
    if result.returncode != 0:
        raise HarnessError(f"vite build failed:\n{result.stdout}{result.stderr}")
    return out_dir


class StaticServer:
    """The built site on 127.0.0.1 at a free port, in a thread of the test process."""

    def __init__(self, root: Path):
        class Handler(http.server.SimpleHTTPRequestHandler):
            def log_message(self, *args):
                pass

        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Handler, directory=str(root)))
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)
        self.thread.start()
        self.origin = f"http://127.0.0.1:{self.httpd.server_port}"

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
