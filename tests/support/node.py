"""Running the site's JavaScript under Node, the one way every parity test does: a script
of site/tools/ (or a module given inline) that reads its cases as JSON on standard input
and writes its answers as JSON on standard output. A script that fails fails the test
with Node's own message."""

from __future__ import annotations

import json
import shutil
import subprocess

from py_reference.paths import REPO_ROOT

NODE = shutil.which("node")


def run_node(script: str, cases=None, *, inline: bool = False):
    """The JSON that `script` (a path under the repository, or with inline=True an ES
    module's text) prints for `cases` (sent as JSON on standard input; none sends null)."""
    assert NODE, "node is needed for the site's tests (the site is built with it)"
    command = [NODE, "--input-type=module", "-e", script] if inline else [NODE, script]
    result = subprocess.run(
        command, cwd=REPO_ROOT, input=json.dumps(cases), capture_output=True, text=True, check=False
    )
    assert result.returncode == 0, f"{script if not inline else 'inline module'}: {result.stderr}"
    return json.loads(result.stdout)
