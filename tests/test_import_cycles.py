"""No module of py_reference/ or site/src/ imports itself through others. Every import
counts, a function's own included: an import moved into a function to dodge a cycle is
still the cycle. A cycle is reported as the modules on it."""

from __future__ import annotations

import ast
import re
from pathlib import Path

from py_reference.paths import REPO_ROOT

PY_ROOT = REPO_ROOT / "py_reference"
JS_ROOT = REPO_ROOT / "site" / "src"
JS_IMPORT = re.compile(
    r"""(?:^|\n)\s*(?:import|export)\b[^;'"]*?\bfrom\s*["'](\.{1,2}/[^"']+)["']|import\(\s*["'](\.{1,2}/[^"']+)["']\s*\)"""
)


def _py_module(path: Path) -> str:
    parts = path.with_suffix("").relative_to(REPO_ROOT).parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def python_imports() -> dict[str, set[str]]:
    modules = {_py_module(f): f for f in PY_ROOT.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        found = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if not isinstance(node, ast.ImportFrom):
                continue
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            elif node.module and node.module.split(".")[0] == "py_reference":
                target = node.module
            else:
                continue
            for alias in node.names:  # `from . import x` names a module; `from .x import f` a member
                found.add(f"{target}.{alias.name}" if f"{target}.{alias.name}" in modules else target)
        graph[name] = {m for m in found if m in modules and m != name}
    return graph


def js_imports() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {}
    for path in JS_ROOT.rglob("*.js"):
        found = set()
        for match in JS_IMPORT.finditer(path.read_text()):
            spec = match.group(1) or match.group(2)
            found.add(str((path.parent / spec).resolve().relative_to(REPO_ROOT)))
        graph[str(path.relative_to(REPO_ROOT))] = found
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_walk_sees_the_imports():
    """Both walks find what is there (a walk that found nothing would find no cycle)."""
    py, js = python_imports(), js_imports()
    assert "py_reference.pass_graph" in py["py_reference.frame_loop"]
    assert "py_reference.reference.lib.step_integral" in py["py_reference.reference.volumetric"]
    assert "site/src/core/frames.js" in js["site/src/gl/pipeline.js"]
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_python_has_no_import_cycle():
    assert cycles(python_imports()) == []


def test_site_has_no_import_cycle():
    assert cycles(js_imports()) == []
