"""The site's planner (site/src/core/pass_graph.js plan(), through passLab.plan) and the
harness's (py_reference/pass_graph.py plan()) agree: for every stage of the graph, on
every scene and one whose sun is behind the camera, at the defaults, with each enum
option alone and with the skip rules' values, the same passes in the same order and the
same slots known to be constant, with the same values."""
from __future__ import annotations

import json

import pytest

from conftest import SCENE_FILES
from py_reference import pass_graph
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR
from py_reference.scene import load_scene
from site_page import goto_pass_lab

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
    behind = json.loads(next(f for f in SCENE_FILES if f.stem == "window_wall").read_text())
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
    site = page.evaluate("([s, cases, o]) => cases.map(([stage, v]) => passLab.plan(s, stage, v, o))",
                         [raw, cases, {"width": SIZE[0], "height": SIZE[1]}])
    page.close()
    assert len(site) == len(cases) > 80  # every stage, each with the variants of the passes it runs
    for (stage, values), js in zip(cases, site):
        params = pass_graph.resolve_params(MANIFEST, pass_graph.passes_for(MANIFEST, stage), values,
                                           from_scene_allowed=False)
        order, constants = pass_graph.plan(MANIFEST, scene, SIZE, stage, params)
        where = f"{name}, {stage}, {values}"
        assert js["order"] == [p.name for p in order], where
        assert {slot: list(value) for slot, (value, _) in constants.items()} == js["constants"], where
