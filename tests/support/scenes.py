"""The shipped scenes (scenes/*.json), by file or by name."""

from __future__ import annotations

from pathlib import Path

from py_reference.scene import Scene
from py_reference.scene_file import load_scene, scene_files

SCENE_FILES = scene_files()


def scene_file(name: str) -> Path:
    """scenes/NAME.json; a name that is not shipped fails at once, naming those that are."""
    for file in SCENE_FILES:
        if file.stem == name:
            return file
    raise LookupError(f"no scene {name!r}; shipped: {', '.join(f.stem for f in SCENE_FILES)}")


def shipped_scene(name: str) -> Scene:
    return load_scene(scene_file(name))
