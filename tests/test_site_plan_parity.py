"""The site's planner (site/src/core/pass_graph.js plan(), through passLab.plan) and the
harness's (py_reference/pass_graph.py plan()) agree: for every stage of the graph, on
every scene and one whose sun is behind the camera, at the defaults, with each enum
option alone and with the skip rules' values, the same passes in the same order and the
same slots known to be constant, with the same values."""

from __future__ import annotations

import json

import numpy as np
import pytest
from site_page import goto_pass_lab
from support.scenes import SCENE_FILES, scene_file

from py_reference import pass_graph
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR
from py_reference.scene_file import load_scene

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
SIZE = (160, 90)


def variants() -> list[dict]:
    out = [{}]
    for pass_ in MANIFEST.passes.values():
        for name, param in pass_.params.items():
            if param.type == "enum":
                out += [{name: option} for option in param.options if option != param.default]
        for condition in pass_.skip_when:  # each skip rule's own values
            out.append(dict(condition))
    out.append({"integration": "froxel", "sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3})  # a grid with no medium
    return out


def scenes() -> list[tuple[str, dict]]:
    out = [(f.stem, json.loads(f.read_text())) for f in SCENE_FILES]
    behind = json.loads(scene_file("window_wall").read_text())
    behind["camera"]["position"], behind["camera"]["target"] = [0.0, 2.0, -2.0], [0.0, 2.0, 6.0]  # back to the sun
    out.append(("window_wall, sun behind the camera", behind))
    return out


@pytest.mark.parametrize("name, raw", scenes(), ids=[n for n, _ in scenes()])
def test_site_and_harness_plan_alike(chromium, site_origin, tmp_path, name, raw):
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(raw))
    scene = load_scene(path)
    cases = []
    for stage in pass_graph.stages(MANIFEST):
        passes = pass_graph.passes_for(MANIFEST, stage)
        read = {n for p in passes for n in p.all_params}
        cases += [(stage, v) for v in variants() if set(v) <= read]  # values of passes the stage runs
    page = goto_pass_lab(chromium.new_page(), site_origin)
    site = page.evaluate(
        "([s, cases, o]) => cases.map(([stage, v]) => passLab.plan(s, stage, v, o))",
        [raw, cases, {"width": SIZE[0], "height": SIZE[1]}],
    )
    page.close()
    assert len(site) == len(cases) > 80  # every stage, each with the variants of the passes it runs
    for (stage, values), js in zip(cases, site):
        params = pass_graph.resolve_params(
            MANIFEST, pass_graph.passes_for(MANIFEST, stage), values, from_scene_allowed=False, screen=SIZE
        )
        order, constants = pass_graph.plan(MANIFEST, scene, SIZE, stage, params)
        where = f"{name}, {stage}, {values}"
        assert js["order"] == [p.name for p in order], where
        assert {slot: list(value) for slot, (value, _) in constants.items()} == js["constants"], where


def test_site_and_harness_bind_the_same_scene_uniforms(chromium, site_origin):
    """Every scene-wide uniform (camera, sun, spot and their shadow cameras) that the
    site binds for each scene is the harness's: the same names and values. Both build
    them in float64 (three.js's matrices are plain arrays of doubles), so they agree to
    float64 rounding: 1e-12 of each value's largest entry (measured: at most 3.4e-16,
    the sun shadow camera's view matrix)."""
    page = goto_pass_lab(chromium.new_page(), site_origin)
    for file in SCENE_FILES:
        scene = load_scene(file)
        site = page.evaluate(
            "([s, o]) => passLab.bindings(s, o)", [json.loads(file.read_text()), {"width": SIZE[0], "height": SIZE[1]}]
        )
        harness = scene.bindings(*SIZE)
        assert sorted(site) == sorted(harness), file.stem
        for name, value in harness.items():
            expected = np.asarray(value, dtype=np.float64)
            got = np.asarray(site[name], dtype=np.float64)
            scale = max(float(np.abs(expected).max()), 1e-300)
            assert got.shape == expected.shape and np.abs(got - expected).max() <= 1e-12 * scale, (
                f"{file.stem}: {name} is {got.tolist()} in the site, {expected.tolist()} in the harness"
            )
    page.close()
