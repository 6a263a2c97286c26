"""The site's core (site/src/core/, run by Node) against the harness on shared vectors:
parameter checks and parsing with their messages (py_reference/manifest.py), the option
#defines that pick a pass's program, and the planner (py_reference/pass_graph.py) for
random parameter sets on every stage with the sun in front of the camera, behind it and
far aside. The browser runs the same modules (test_site_plan_parity.py holds its light
projection and a plan per scene)."""

from __future__ import annotations

import json
import random
import re

import pytest
from support.node import run_node
from support.scenes import SCENE_FILES, scene_file

from py_reference import pass_graph
from py_reference.errors import HarnessError
from py_reference.manifest import VECTOR_SIZES, load_manifest
from py_reference.paths import REPO_ROOT, SHADERS_DIR
from py_reference.scene_file import load_scene

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
SIZE = (160, 90)


def run_js(cases: list[dict]) -> list[dict]:
    out = run_node("site/tools/core_cases.mjs", cases)
    assert len(out) == len(cases)
    return out


def run_python(call, *args) -> dict:
    try:
        return {"value": call(*args)}
    except HarnessError as error:
        return {"error": str(error)}


def check_values(param) -> list:
    """Values in range, at its ends, past them, of the wrong kind and the wrong size."""
    wrong = [None, True, "0.5", {"x": 1}]
    if param.type == "enum":
        return [*param.options, "nope", param.options[0].upper(), 3, [param.default], *wrong]
    lo, hi, step = param.min, param.max, param.step
    scalars = [param.default, lo, hi, lo - step, hi + step, (lo + hi) / 2, 1e300, -1e-7, 1.5, 2.0]
    if param.type in VECTOR_SIZES:
        n = VECTOR_SIZES[param.type]
        return [
            param.default,
            [lo] * n,
            [hi] * n,
            [hi + step] * n,
            [lo - step] + [lo] * (n - 1),
            [lo] * (n + 1),
            [lo] * (n - 1),
            ["a"] * n,
            [True] * n,
            lo,
            *wrong,
        ]
    return scalars + [[lo], *wrong]


def parse_texts(param) -> list[str]:
    if param.type == "enum":
        return [*param.options, "", " " + param.options[0], "nope"]
    common = [
        "",
        " ",
        "abc",
        "nan",
        "inf",
        "Infinity",
        "1e400",
        "-1e400",
        "0x10",
        "1_0",
        " 2 ",
        "2.0",
        "1.5",
        "1e-7",
        ".5",
        "5.",
        "+3",
        "-0",
        "1,2",
        "1,,2",
        "1,2,3",
        "a,b",
        "0.5, 0.5",
        str(param.min),
        str(param.max),
        repr(param.max + param.step),
    ]
    return common


def test_parameter_checks_and_messages_match():
    cases, python = [], []
    for name, param in MANIFEST.params.items():
        for value in check_values(param):
            cases.append({"call": "check", "name": name, "value": value})
            python.append(run_python(param.check, value))
        for text in parse_texts(param):
            cases.append({"call": "parse", "name": name, "text": text})
            python.append(run_python(param.parse, text))
    cases.append({"call": "check", "name": "dekay", "value": 0.9})
    python.append(run_python(MANIFEST.param, "dekay"))
    python[-1] = python[-1] if "error" in python[-1] else {"error": "unknown parameter accepted"}
    js = run_js(cases)
    refused = sum("error" in p for p in python)
    assert 0.3 * len(cases) < refused < 0.9 * len(cases)  # both kinds of answer, many times
    for case, p, j in zip(cases, python, js):
        assert j == p, case


def random_values(rng: random.Random, names: set[str]) -> dict:
    """Each enum among `names` at a random option, and some skip rules' values."""
    values = {}
    for name in sorted(names):
        param = MANIFEST.params[name]
        if param.type == "enum" and rng.random() < 0.7:
            values[name] = rng.choice(param.options)
    for pass_ in MANIFEST.passes.values():
        for condition in pass_.skip_when:
            if set(condition) <= names and rng.random() < 0.25:
                values.update(condition)
    return values


def test_option_defines_match():
    rng = random.Random(13)
    cases, python = [], []
    for name, pass_ in MANIFEST.passes.items():
        options = {n for n, p in pass_.all_params.items() if p.type == "enum"}
        sets = [dict(MANIFEST.defaults(name), **random_values(rng, options)) for _ in range(20)]
        if options:
            missing = MANIFEST.defaults(name)
            del missing[sorted(options)[0]]
            sets += [missing, dict(MANIFEST.defaults(name), **{sorted(options)[-1]: "nope"})]
        for values in sets:
            cases.append({"call": "optionDefines", "pass": name, "values": values})
            python.append(run_python(pass_.option_defines, values))
    js = run_js(cases)
    assert sum("error" in p for p in python) >= 2 * sum(
        1 for p in MANIFEST.passes.values() if any(q.type == "enum" for q in p.all_params.values())
    )
    for case, p, j in zip(cases, python, js):
        if "value" in p:
            p = {"value": dict(p["value"])}
            assert list(j["value"].items()) == list(p["value"].items()), case  # the order is the prelude's
        assert j == p, case


def scenes() -> list[tuple[str, object]]:
    """The shipped scenes, and one with the sun behind the camera and one with it far aside."""
    out = [(f.stem, load_scene(f)) for f in SCENE_FILES]
    raw = json.loads(scene_file("window_wall").read_text())
    for label, target in (("behind", [0.0, 2.0, 6.0]), ("aside", [-8.0, 2.0, -2.5])):  # aside: uv (12.0, 6.6)
        moved = json.loads(json.dumps(raw))
        moved["camera"]["position"], moved["camera"]["target"] = [0.0, 2.0, -2.0], target
        out.append((f"window_wall, sun {label}", moved))
    return out


@pytest.mark.parametrize("label, scene", scenes(), ids=[n for n, _ in scenes()])
def test_plans_match(tmp_path, label, scene):
    if isinstance(scene, dict):
        path = tmp_path / "scene.json"
        path.write_text(json.dumps(scene))
        scene = load_scene(path)
    uv, w = scene.light_uv(*SIZE)
    light = {"uv": [float(c) for c in uv], "w": float(w)}
    rng = random.Random(label)
    cases, python = [], []
    for stage in pass_graph.stages(MANIFEST):
        passes = pass_graph.passes_for(MANIFEST, stage)
        read = {n for p in passes for n in p.all_params}
        for values in [{}] + [random_values(rng, read) for _ in range(40)]:
            params = pass_graph.resolve_params(MANIFEST, passes, values, from_scene_allowed=False, screen=SIZE)
            order, constants = pass_graph.plan(MANIFEST, scene, SIZE, stage, params)
            cases.append({"call": "plan", "stage": stage, "values": values, "light": light, "screen": list(SIZE)})
            python.append(
                {"order": [p.name for p in order], "constants": {s: list(v) for s, (v, _) in constants.items()}}
            )
    js = run_js(cases)
    constant_plans = sum(bool(p["constants"]) for p in python)
    assert (
        0.05 * len(cases) < constant_plans < len(cases)
    )  # shortcuts taken and not taken (the window wall's draw: 9.8 %)
    for case, p, j in zip(cases, python, js):
        assert j == {"value": p}, case


# Packages the core may import: Node runs them as the browser does (no three.js, no Vite).
CORE_PACKAGES = {"ajv/dist/2020.js"}  # the manifest's schema check (core/manifest_shape.js)


def test_the_core_imports_only_itself():
    """site/src/core/ stays runnable by Node: no three.js, no Vite (import.meta.glob, ?raw
    imports), no module outside the folder but the packages declared above."""
    core = REPO_ROOT / "site" / "src" / "core"
    files = sorted(core.glob("*.js"))
    assert {f.name for f in files} >= {"manifest.js", "pass_graph.js", "glsl_include.js", "froxel_grid.js"}
    for file in files:
        text = file.read_text()
        for target in re.findall(r'^\s*import\b[^"\']*["\']([^"\']+)["\']', text, re.M):
            inside = target.startswith("./") and "/" not in target[2:]
            assert inside or target in CORE_PACKAGES, f"{file.name} imports {target}"
        assert "import.meta" not in text, file.name


def test_the_build_refuses_a_manifest_of_the_wrong_shape():
    """The pages load the bundled manifest unchecked (no schema compiler ships): the
    build's plugin checks it instead, naming the place as the Python loader does, and
    passes a good one through untouched."""
    script = """
    import config from "./site/vite.config.mjs";
    import { readFileSync } from "node:fs";
    const plugin = config.plugins.find((p) => p.name === "manifest-shape-at-build-time");
    const good = readFileSync("shaders/manifest.json", "utf8");
    const bad = JSON.parse(good);
    delete bad.passes.display.reference;
    const context = { error(message) { throw new Error(message); } };
    const run = (code) => { try { return { value: plugin.transform.call(context, code, "/x/shaders/manifest.json") }; }
                            catch (e) { return { error: e.message }; } };
    console.log(JSON.stringify([run(good), run(JSON.stringify(bad))]));
    """
    good, bad = run_node(script, inline=True)
    assert good == {"value": None}
    assert bad == {"error": "shaders/manifest.json: manifest: passes/display: must have required property 'reference'"}
