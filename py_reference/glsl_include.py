"""Turns a shader file of shaders/ into the source one runtime compiles.

The algorithm (the site's JavaScript resolver implements the same one, and a test holds
the two to the same output):

1. Line endings become "\\n". A line `#include "relative/path.glsl"` (optionally with a
   trailing // comment) is replaced by the lines of that file, resolved against the
   directory of the file that includes it. Any other #include form is an error.
2. Include guard: a file is emitted at most once per program; a second include of the
   same resolved path emits nothing.
3. A file that is still being expanded and is included again is a cycle: an error that
   names the chain.
4. A path that leaves the shaders folder, a missing file, or a `#version` line in a
   shared file is an error: each runtime writes its own version line.
5. The prelude for the dialect comes first: the version line (and precision for ES),
   then a #define for each manifest constant and enum option.

Every output line is mapped back to (file, line), so a compiler message that names line
N of the flattened source can name the original file instead.
"""

from __future__ import annotations

import posixpath
import re
from dataclasses import dataclass
from pathlib import Path

from .errors import HarnessError

INCLUDE_LINE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*(//.*)?$')
ANY_INCLUDE = re.compile(r"^\s*#\s*include\b")
VERSION_LINE = re.compile(r"^\s*#\s*version\b")
PRELUDE_FILE = "<prelude>"

DIALECT_HEADERS = {
    # WebGL2 (three.js RawShaderMaterial with glslVersion GLSL3 writes this same line).
    "webgl2": [
        "#version 300 es",
        "precision highp float;",
        "precision highp int;",
        "precision highp sampler2D;",
    ],
    # Desktop GL through moderngl.
    "gl330": ["#version 330 core"],
}


@dataclass(frozen=True)
class FlatSource:
    text: str
    line_map: tuple[tuple[str, int], ...]  # output line i (0-based) -> (file, 1-based line)

    def origin(self, line_number: int) -> tuple[str, int] | None:
        """Original (file, line) of 1-based line `line_number` of `text`."""
        if 1 <= line_number <= len(self.line_map):
            return self.line_map[line_number - 1]
        return None

    def remap_log(self, log: str) -> str:
        """A compiler log with each `0:LINE` (Mesa, glslang, ANGLE) as `file:line`."""

        def replace(match: re.Match) -> str:
            origin = self.origin(int(match.group(1)))
            return f"{origin[0]}:{origin[1]}" if origin else match.group(0)

        return re.sub(r"(?<![\w.:])0:(\d+)", replace, log)


def flatten(root: Path, file: str) -> FlatSource:
    """The file with its includes expanded (steps 1-4 above), no prelude."""
    root = Path(root)
    lines: list[str] = []
    line_map: list[tuple[str, int]] = []
    emitted: set[str] = set()

    def expand(rel: str, stack: tuple[str, ...]) -> None:
        if rel in stack:
            chain = " -> ".join(stack[stack.index(rel) :] + (rel,))
            raise HarnessError(f"shader include cycle: {chain}")
        if rel in emitted:
            return
        emitted.add(rel)
        try:
            text = (root / rel).read_text(encoding="utf-8")
        except OSError as error:
            where = f" (included from {stack[-1]})" if stack else ""
            raise HarnessError(f"cannot read shader {rel}{where}: {error.strerror}") from None
        text = text.replace("\r\n", "\n").replace("\r", "\n")
        for number, line in enumerate(text.split("\n"), start=1):
            if VERSION_LINE.match(line):
                raise HarnessError(
                    f"{rel}:{number}: shared shader files carry no #version line; each runtime prepends its own"
                )
            match = INCLUDE_LINE.match(line)
            if match:
                target = posixpath.normpath(posixpath.join(posixpath.dirname(rel), match.group(1)))
                if target.startswith("../") or posixpath.isabs(target):
                    raise HarnessError(f"{rel}:{number}: include {match.group(1)!r} leaves {root}")
                expand(target, stack + (rel,))
            elif ANY_INCLUDE.match(line):
                raise HarnessError(f'{rel}:{number}: only #include "relative/path" is supported')
            else:
                lines.append(line)
                line_map.append((rel, number))

    expand(posixpath.normpath(file), ())
    # A file's final newline leaves one empty last line; keep the text as written.
    return FlatSource("\n".join(lines), tuple(line_map))


def prelude_lines(dialect: str, defines: dict[str, int | float]) -> list[str]:
    if dialect not in DIALECT_HEADERS:
        raise HarnessError(f"unknown GLSL dialect {dialect!r}; use {', '.join(DIALECT_HEADERS)}")
    return DIALECT_HEADERS[dialect] + [f"#define {name} {value}" for name, value in defines.items()]


def build_source(root: Path, file: str, dialect: str, defines: dict[str, int | float]) -> FlatSource:
    """Prelude (step 5) plus the flattened file: exactly what the compiler sees."""
    body = flatten(root, file)
    head = prelude_lines(dialect, defines)
    head_map = tuple((PRELUDE_FILE, i) for i in range(1, len(head) + 1))
    return FlatSource("\n".join(head) + "\n" + body.text, head_map + body.line_map)
