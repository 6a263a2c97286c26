"""The frame loop's decisions are written once per runtime (py_reference/frames.py and
site/src/core/frames.js) and held equal here, under Node, on shared sequences: held
views, a moving camera, options changed mid-sequence, a kept froxel grid, the grid's
blend turned off and on, a cut, a moving sun, a change of resolution, a scene with no
spot light. Each frame's record (what every pass does, the target it draws into, where
each of its inputs lies, what the next frame reads) must be the same in both. Then the
rules themselves, on the Python records: no pass draws into a target a history is read
from, a history is the previous frame's output of its source, kept maps are kept only
while what they depend on holds."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from support.node import run_node
from support.scenes import shipped_scene

from py_reference import frames
from py_reference.manifest import load_manifest
from py_reference.pass_graph import passes_for, plan, resolve_params
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
SIZE = (160, 90)
FOG = {"method": "both", "temporal": "on", "accumulate": "on"}
GRID = {"integration": "froxel", "froxel_history": "off", "jitter": "none"}  # no jitter: nothing moves it
BLENDED = {"integration": "froxel", "froxel_history": "on"}
HISTORIES = MANIFEST.history_slots


def moved(scene, dx):
    return dataclasses.replace(scene, camera_position=scene.camera_position + np.array([dx, 0.0, 0.0]))


def sun_moved(scene, dx):
    return dataclasses.replace(scene, sun_direction=scene.sun_direction + np.array([dx, 0.0, 0.0]))


# name: (scene, stage, [(camera offset, sun offset, values, same shot)])
SEQUENCES = {
    "held view, fog and rays with histories": ("colonnade", "composite", [(0, 0, FOG, True)] * 4),
    "camera moving every frame": ("colonnade", "composite", [(0.1 * i, 0, FOG, True) for i in range(4)]),
    "temporal off then on again": (
        "colonnade",
        "volumetric",
        [(0, 0, {"temporal": t}, True) for t in ("on", "on", "off", "off", "on", "on")],
    ),
    "kept grid, then the camera moves": (
        "window_wall",
        "volumetric",
        [(0, 0, GRID, True)] * 3 + [(0.1, 0, GRID, True)] * 2,
    ),
    "grid blend off and on": (
        "window_wall",
        "volumetric",
        [(0, 0, v, True) for v in (BLENDED, BLENDED, GRID, GRID, BLENDED, GRID)],
    ),
    "a cut at frame 2": ("colonnade", "composite", [(0, 0, FOG, i != 2) for i in range(4)]),
    "the sun moves at frame 2": (
        "window_wall",
        "composite",
        [(0, 0.05 * (i >= 2), dict(FOG, **BLENDED), True) for i in range(4)],
    ),
    "spans, the sun moves at frame 2": (
        "colonnade",
        "volumetric",
        [(0, 0.05 * (i >= 2), {"integration": "spans"}, True) for i in range(4)],
    ),
    "the sun moves under the per-pixel history": (
        "colonnade",
        "volumetric",
        [(0, 0.05 * (i >= 2), {"temporal": "on"}, True) for i in range(4)],
    ),
    "half resolution then full": (
        "forest",
        "volumetric",
        [(0, 0, {"temporal": "on", "resolution": r}, True) for r in ("half", "half", "full", "full")],
    ),
    "rays alone at quarter, accumulated": (
        "forest",
        "composite",
        [(0, 0, {"method": "screen", "rays_resolution": "quarter", "accumulate": "on"}, True)] * 3,
    ),
    "fog off: a constant fog as history": (
        "colonnade",
        "composite",
        [(0, 0, {"method": "both", "temporal": "on", "sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3}, True)] * 3,
    ),
}


def _frames(name):
    """Each frame's scene, values and keys (strings, as both runtimes get them)."""
    scene_name, stage, frames_ = SEQUENCES[name]
    base = shipped_scene(scene_name)
    out = []
    for i, (dx, sun_dx, values, same_shot) in enumerate(frames_):
        scene = sun_moved(moved(base, dx), sun_dx)
        uv, w = scene.light_uv(*SIZE)
        view = {
            "camera": f"camera {dx}",
            "sun": f"sun {sun_dx}",
            "spot": None if scene.spot is None else f"spot of sun {sun_dx}",  # the geometry is in the sun's key
        }
        out.append((scene, dict(values), view, same_shot, {"uv": [float(c) for c in uv], "w": float(w)}, i))
    return stage, out


def python_records(name):
    stage, frames_ = _frames(name)
    records, previous = [], None
    for scene, values, view, same_shot, _, i in frames_:
        params = resolve_params(
            MANIFEST, passes_for(MANIFEST, stage), dict(values, frame=i), from_scene_allowed=False, screen=SIZE
        )
        order, constants = plan(MANIFEST, scene, SIZE, stage, params)
        previous = frames.frame_record(
            MANIFEST, stage, params, [p.name for p in order], constants, view, previous, i, same_shot
        )
        records.append(previous)
    return records


def comparable(record):
    """A record as JSON, without what each runtime writes its own way: the kept grid's
    key and input signature (strings each compares only with its own)."""
    record = json.loads(json.dumps(record))
    record["kept"] = {slot: kept["target"] for slot, kept in record["kept"].items()}
    return record


@pytest.fixture(scope="module")
def js_records():
    cases = []
    for name in SEQUENCES:
        stage, frames_ = _frames(name)
        cases.append(
            {
                "call": "frames",
                "stage": stage,
                "screen": list(SIZE),
                "frames": [
                    {"values": values, "light": light, "view": view, "sameShot": same_shot}
                    for _, values, view, same_shot, light, _ in frames_
                ],
            }
        )
    answers = run_node("site/tools/core_cases.mjs", cases)
    return dict(zip(SEQUENCES, answers))


@pytest.mark.parametrize("name", list(SEQUENCES))
def test_site_and_harness_decide_each_frame_alike(js_records, name):
    answer = js_records[name]
    assert "error" not in answer, answer.get("error")
    python = [comparable(r) for r in python_records(name)]
    js = [comparable(r) for r in answer["value"]]
    for i, (p, j) in enumerate(zip(python, js, strict=True)):
        assert p == j, f"{name}, frame {i}"


def _targets_read(record):
    return {loc["history"] for step in record["steps"] for loc in step["inputs"].values() if "history" in loc}


@pytest.mark.parametrize("name", list(SEQUENCES))
def test_no_pass_draws_over_a_history_it_reads(name):
    """The bug the site once had (a frame's fog drawn into the target the previous frame's
    history was read from): no target a frame reads a history from is drawn that frame."""
    for record in python_records(name):
        drawn = {step["target"] for step in record["steps"] if step["do"] == "draw"}
        assert not drawn & _targets_read(record), f"{name}, frame {record['frame']}"


@pytest.mark.parametrize("name", list(SEQUENCES))
def test_a_history_is_the_previous_frames_output(name):
    """Where a frame reads a history, it is where the frame before left that source."""
    records = python_records(name)
    _, frames_ = _frames(name)
    history = MANIFEST.history_slots
    for before, record, (_, _, _, same_shot, _, _) in zip(records, records[1:], frames_[1:]):
        for step in record["steps"]:
            for slot, loc in step["inputs"].items():
                if slot not in history:
                    continue
                if not same_shot:
                    assert "empty" in loc, f"{name}: a cut reads no history"
                elif "history" in loc:
                    assert before["history"][history[slot]] == {"target": loc["history"]}


def test_kept_maps_and_grids_only_while_what_they_depend_on_holds():
    """The shadow map (and its tiles) is drawn once over a held view and again when the sun moves; the
    grid without a blend is kept over a held view, drawn again when the camera moves,
    and never kept while it blends a history."""

    def doing(name, pass_name):
        return [next(s["do"] for s in r["steps"] if s["pass"] == pass_name) for r in python_records(name)]

    assert doing("kept grid, then the camera moves", "sun_shadow") == ["draw"] + ["keep"] * 4
    assert doing("kept grid, then the camera moves", "froxel_scatter") == ["draw", "keep", "keep", "draw", "keep"]
    assert doing("grid blend off and on", "froxel_scatter") == ["draw", "draw", "draw", "keep", "draw", "draw"]
    assert doing("the sun moves at frame 2", "sun_shadow") == ["draw", "keep", "draw", "keep"]
    assert doing("the sun moves at frame 2", "spot_shadow") == ["draw", "keep", "draw", "keep"]
    # The sun's tiles, a function of its map alone, follow the map.
    assert doing("spans, the sun moves at frame 2", "sun_shadow_tiles") == ["draw", "keep", "draw", "keep"]
    assert doing("half resolution then full", "spot_shadow") == ["absent"] * 4  # the forest has no spot light


def test_a_history_of_the_lights_starts_again_when_a_light_moves():
    """The fog's histories (the manifest's light_history: the temporal pass's, the froxel
    grid's) hold the light of one sun: the frame after the sun moved reads neither, the
    frames around it do, and the held views' histories (held_view_history: the composite's
    mean, the temporal pass's) start again with them, and with any move of the camera.
    Decided in frames.* alone: the ray-marching demo no longer cuts on a sun move."""

    def history_inputs(name, pass_name):
        out = []
        for record in python_records(name):
            step = next(s for s in record["steps"] if s["pass"] == pass_name)
            out.append(next(("empty" not in loc) for slot, loc in step["inputs"].items() if slot in HISTORIES))
        return out

    assert history_inputs("the sun moves under the per-pixel history", "temporal") == [False, True, False, True]
    assert history_inputs("the sun moves at frame 2", "froxel_scatter") == [False, True, False, True]
    # The per-pixel history is of a held view too (held_view_history), as the composite's.
    assert history_inputs("camera moving every frame", "temporal") == [False, False, False, False]
    assert history_inputs("held view, fog and rays with histories", "composite") == [False, True, True, True]
    assert history_inputs("camera moving every frame", "composite") == [False, False, False, False]
