"""Scene files (scenes/*.json): read and checked, each problem one message naming the
file and the field. The format is described in scenes/README.md; the site reads the
same files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import camera as cam
from .errors import HarnessError
from .json_file import read_json
from .paths import SCENES_DIR
from .scene import Primitive, Scene, SpotLight

PRIMITIVE_SIZES = {
    # type -> how the unit shape (see meshes.py) is scaled from the file's fields
    "box": lambda p: _vector(p, "size", 3, positive=True),
    "sphere": lambda p: [_number(p, "radius", positive=True)] * 3,
    "cylinder": lambda p: [
        _number(p, "radius", positive=True),
        _number(p, "height", positive=True),
        _number(p, "radius", positive=True),
    ],
    "plane": lambda p: _vector(p, "size", 2, positive=True) + [1.0],
}


def _number(obj: dict, key: str, positive: bool = False, nonnegative: bool = False) -> float:
    value = obj.get(key)
    where = obj.get("_where", "scene")
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise HarnessError(f"{where}: {key!r} must be a finite number")
    if positive and value <= 0:
        raise HarnessError(f"{where}: {key!r} must be positive")
    if nonnegative and value < 0:
        raise HarnessError(f"{where}: {key!r} must not be negative")
    return float(value)


def _vector(
    obj: dict, key: str, size: int, positive: bool = False, nonnegative: bool = False, default=None
) -> list[float]:
    value = obj.get(key, default)
    where = obj.get("_where", "scene")
    if not isinstance(value, list) or len(value) != size:
        raise HarnessError(f"{where}: {key!r} must be a list of {size} numbers")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise HarnessError(f"{where}: {key!r} must hold finite numbers")
        if positive and v <= 0:
            raise HarnessError(f"{where}: {key!r} must be positive")
        if nonnegative and v < 0:
            raise HarnessError(f"{where}: {key!r} must not be negative")
        out.append(float(v))
    return out


def load_scene(path: Path | str) -> Scene:
    path = Path(path)
    raw = read_json(path, "scene")
    if not isinstance(raw, dict):
        raise HarnessError(f"scene {path}: the top level must be an object")
    try:
        camera = dict(raw["camera"], _where=f"{path.name}: camera")
        sun = dict(raw["sun"], _where=f"{path.name}: sun")
        prims_raw = raw["primitives"]
    except (KeyError, TypeError) as error:
        raise HarnessError(f"scene {path}: missing section {error}") from None
    near, far = _number(camera, "near", True), _number(camera, "far", True)
    fov = _number(camera, "fov_y_deg", True)
    if not near < far or not fov < 180:
        raise HarnessError(f"{path.name}: camera needs near < far and fov_y_deg < 180")
    position = np.array(_vector(camera, "position", 3))
    target = np.array(_vector(camera, "target", 3))
    up = np.array(_vector(camera, "up", 3, default=[0.0, 1.0, 0.0]))
    back = position - target
    if np.linalg.norm(back) == 0 or np.linalg.norm(np.cross(up, back)) < 1e-9 * np.linalg.norm(back):
        raise HarnessError(f"{path.name}: camera target equals its position or lies along 'up'")
    direction = np.array(_vector(sun, "direction", 3))
    if np.linalg.norm(direction) == 0:
        raise HarnessError(f"{path.name}: sun direction must not be zero")
    diameter = _number(sun, "angular_diameter_deg", True)
    if diameter >= 180:
        raise HarnessError(f"{path.name}: sun angular_diameter_deg must be below 180")
    if not isinstance(prims_raw, list):
        raise HarnessError(f"{path.name}: 'primitives' must be a list")
    primitives = []
    for i, p in enumerate(prims_raw):
        if not isinstance(p, dict):
            raise HarnessError(f"{path.name}: primitive {i} must be an object")
        p = dict(p, _where=f"{path.name}: primitive {i} ({p.get('type')})")
        if p.get("type") not in PRIMITIVE_SIZES:
            raise HarnessError(f"{p['_where']}: type must be one of {', '.join(PRIMITIVE_SIZES)}")
        scale = PRIMITIVE_SIZES[p["type"]](p)
        model = cam.compose(_vector(p, "position", 3), _vector(p, "rotation_deg", 3, default=[0.0, 0.0, 0.0]), scale)
        color = tuple(_vector(p, "color", 3, nonnegative=True))
        primitives.append(Primitive(p["type"], model, color))
    spot = None
    spots = raw.get("spot_lights", [])
    if not isinstance(spots, list) or len(spots) > 1:
        raise HarnessError(f"{path.name}: 'spot_lights' must be a list of at most one light")
    for spec in spots:
        spec = dict(spec, _where=f"{path.name}: spot light")
        spot_position, spot_target = np.array(_vector(spec, "position", 3)), np.array(_vector(spec, "target", 3))
        if np.linalg.norm(spot_target - spot_position) == 0:
            raise HarnessError(f"{path.name}: spot light target equals its position")
        cone = _number(spec, "cone_angle_deg", positive=True)
        if cone >= 80:
            raise HarnessError(f"{path.name}: spot light cone_angle_deg must be below 80")
        spot = SpotLight(
            spot_position,
            cam.normalized(spot_target - spot_position),
            cone,
            np.array(_vector(spec, "color", 3, nonnegative=True)),
            _number(spec, "intensity", nonnegative=True),
            _number(spec, "range", positive=True),
        )
    return Scene(
        spot=spot,
        name=str(raw.get("name", path.stem)),
        path=path,
        camera_position=position,
        camera_target=target,
        camera_up=up,
        fov_y_deg=fov,
        near=near,
        far=far,
        sun_direction=cam.normalized(direction),
        sun_angular_diameter_deg=diameter,
        sun_color=np.array(_vector(sun, "color", 3, nonnegative=True)),
        sun_intensity=_number(sun, "intensity", nonnegative=True),
        sky_color=np.array(_vector(dict(raw, _where=path.name), "sky_color", 3, nonnegative=True)),
        primitives=tuple(primitives),
    )


def scene_files(only: list[str] | None = None) -> list[Path]:
    """The shipped scenes (scenes/*.json), sorted; `only` picks some by name."""
    files = sorted(SCENES_DIR.glob("*.json"))
    if only:
        known = {f.stem: f for f in files}
        unknown = [name for name in only if name not in known]
        if unknown:
            raise HarnessError(f"no scene {unknown[0]!r}; scenes are {', '.join(known)}")
        files = [known[name] for name in only]
    return files
