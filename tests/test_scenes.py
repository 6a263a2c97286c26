"""The shipped scenes are valid and show the effect; bad scene files are refused."""

from __future__ import annotations

import json

import pytest
from support.scenes import SCENE_FILES

from py_reference.errors import HarnessError
from py_reference.scene_file import load_scene


def test_at_least_three_scenes_ship():
    assert len(SCENE_FILES) >= 3


def test_sun_is_in_front_of_the_camera_and_on_screen(scene):
    uv, w = scene.light_uv(16, 9)
    assert w > 0 and (0 <= uv).all() and (uv <= 1).all(), uv


def test_every_primitive_type_is_used_somewhere():
    used = {p.type for f in SCENE_FILES for p in load_scene(f).primitives}
    assert used == {"box", "sphere", "cylinder", "plane"}


def broken(tmp_path, edit):
    raw = json.loads(SCENE_FILES[0].read_text())
    edit(raw)
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(raw))
    return path


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda r: r.pop("camera"), "missing section"),
        (lambda r: r["sun"].update(direction=[0, 0, 0]), "must not be zero"),
        (lambda r: r["sun"].update(intensity=-1), "must not be negative"),
        (lambda r: r["camera"].update(near=10, far=1), "near < far"),
        (lambda r: r["camera"].update(target=r["camera"]["position"]), "target equals its position"),
        (
            lambda r: r["primitives"].append({"type": "torus", "position": [0, 0, 0], "color": [1, 1, 1]}),
            "type must be one of",
        ),
        (
            lambda r: r["primitives"].append(
                {"type": "sphere", "radius": -1, "position": [0, 0, 0], "color": [1, 1, 1]}
            ),
            "must be positive",
        ),
        (
            lambda r: r["primitives"].append(
                {"type": "box", "size": [1, 1], "position": [0, 0, 0], "color": [1, 1, 1]}
            ),
            "list of 3",
        ),
    ],
)
def test_bad_scenes_are_refused(tmp_path, edit, message):
    with pytest.raises(HarnessError, match=message):
        load_scene(broken(tmp_path, edit))
