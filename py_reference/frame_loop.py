"""The harness's frame loop: a stage rendered for a scene, one frame or a sequence, by
drawing what frames.frame_record decides (the twin of site/src/gl/pipeline.js, which
draws the same records in the browser). Its render targets are images by name, kept
from frame to frame with the record, so that a history, a kept shadow map or a kept
froxel grid is read exactly where the record says it lies.

Both executors, GL (gl_passes.GLPasses) and NumPy (reference.ReferencePasses), have the
same methods, run_geometry, run_image and load_data, so the loop is shared.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import frames
from .errors import HarnessError
from .executor import Executor
from .image_pass import black, constant, run_image_pass
from .pass_graph import passes_for, plan, resolve_params, stages
from .scene import Scene
from .sizes import reduced


def light_key(scene: Scene, which: str):
    """What a light's shadow map depends on: the light and the geometry (None: no such light)."""
    if which == "spot" and scene.spot is None:
        return None
    light = (
        (tuple(scene.sun_direction),)
        if which == "sun"
        else (tuple(scene.spot.position), tuple(scene.spot.direction), scene.spot.cone_angle_deg, scene.spot.range)
    )
    return light + tuple((p.type, p.model.tobytes()) for p in scene.primitives)


def view_keys(scene: Scene, size: tuple[int, int]) -> dict:
    """The keys frames.frame_record compares from frame to frame."""
    return {
        "camera": (scene.view().tobytes(), scene.projection(*size).tobytes(), tuple(size)),
        "sun": light_key(scene, "sun"),
        "spot": light_key(scene, "spot"),
    }


@dataclass
class FrameState:
    """A frame as the next one needs it: its record, its scene (for the previous camera's
    matrices), its targets by name, and every slot it computed."""

    record: dict
    scene: Scene
    size: tuple[int, int]
    targets: dict[str, np.ndarray] = field(default_factory=dict)
    slots: dict[str, np.ndarray] = field(default_factory=dict)


def with_scene_values(params: dict, names: list[str], scene: Scene, size: tuple[int, int], constants: dict) -> dict:
    """A pass's values with those marked from_scene (light_uv, light_radius) set to the
    scene's sun as this camera sees it."""
    return dict(params, **{name: scene.from_scene(name, *size, constants) for name in names}) if names else params


def render_frame(
    executor: Executor,
    scene: Scene,
    size: tuple[int, int],
    stage: str,
    overrides: dict[str, Any],
    previous: FrameState | None = None,
    same_shot: bool = True,
) -> FrameState:
    """One frame of `stage`: only the passes it needs are run. `previous` (the frame
    before) feeds the histories when `same_shot`, and lends its kept maps and grids."""
    manifest = executor.manifest
    if stage not in stages(manifest):
        raise HarnessError(f"unknown stage {stage!r}; stages are {', '.join(stages(manifest))}")
    if previous is not None and tuple(previous.size) != tuple(size):
        previous = None  # a new size: nothing of the old one fits
    params = resolve_params(manifest, passes_for(manifest, stage), overrides, from_scene_allowed=False, screen=size)
    order, constants = plan(manifest, scene, size, stage, params)
    record = frames.frame_record(
        manifest,
        stage,
        params,
        [p.name for p in order],
        constants,
        view_keys(scene, size),
        previous.record if previous is not None else None,
        next(iter(params.values()))["frame"],
        same_shot,
    )
    targets = dict(previous.targets) if previous is not None else {}
    extra: dict = {}
    if record["history_valid"]:
        extra = {
            "previousViewMatrix": previous.scene.view(),
            "previousProjectionMatrix": previous.scene.projection(*size),
            "historyValid": 1,
        }
    slots: dict[str, np.ndarray] = {}

    def image(location: dict, of_size: tuple[int, int]) -> np.ndarray:
        if "constant" in location:
            producer = manifest.producer_of(location["of"])
            return constant(*reduced(size, producer.divisor(params[producer.name])), location["constant"])
        if "black" in location:
            return black(*of_size)
        return targets[location.get("target") or location["history"]]

    for step in record["steps"]:
        pass_ = manifest.passes[step["pass"]]
        (out,) = pass_.outputs
        p = params[pass_.name]
        if step["do"] == "absent":
            slots[out] = black(1, 1)  # e.g. no spot light: nothing reads this map
            continue
        if step["do"] == "identity":
            slots[out] = slots[step["input"]] if step["input"] in slots else image(record["slots"][out], size)
            continue
        if step["do"] == "keep":
            slots[out] = targets[step["target"]]
            continue
        if pass_.kind == "geometry":
            slots[out] = targets[step["target"]] = executor.run_geometry(
                pass_.name, scene, manifest.fixed_size(pass_) or size, p
            )
            continue
        inputs = {}
        for slot, location in step["inputs"].items():
            if "data" in location or "empty" in location:
                continue  # run_image_pass loads the data and makes an empty history
            inputs[slot] = slots[slot] = image(location, size)
        # Slots made this frame that the pass does not read are given too: unread, they
        # still tell run_image_pass the frame's size.
        inputs.update({s: slots[s] for s in pass_.inputs if s in slots and s not in inputs})
        dark = step.get("black_when_black")
        if dark and dark in inputs and not np.any(inputs[dark][..., :3]):
            # e.g. nothing bright to blur (the sun hidden or off screen, no sky): no rays.
            # The harness sees the map on the CPU; the site learns it from an occlusion
            # query a frame or more later (site/src/gl/occlusion_queries.js) and plans it.
            slots[out] = targets[step["target"]] = black(*reduced(size, pass_.divisor(p)))
            continue
        p = with_scene_values(p, step["from_scene"], scene, size, manifest.constants)
        screen = size if pass_.grid is not None else None
        # The frame's previous matrices, and whether this pass reads its history (frames.py).
        bindings = dict(extra, historyValid=int(step["history_valid"])) if extra else extra
        slots[out] = targets[step["target"]] = run_image_pass(executor, pass_.name, inputs, p, scene, bindings, screen)
    for slot, location in record["slots"].items():
        slots.setdefault(slot, image(location, size))
    return FrameState(record, scene, tuple(size), targets, slots)


def render_slots(
    executor: Executor, scene: Scene, size: tuple[int, int], stage: str, overrides: dict[str, Any]
) -> dict[str, np.ndarray]:
    """Every slot one frame computes on the way to `stage`."""
    return render_frame(executor, scene, size, stage, overrides).slots


def render(
    executor: Executor, scene: Scene, size: tuple[int, int], stage: str, overrides: dict[str, Any]
) -> np.ndarray:
    """A scene through the graph up to `stage` (a slot name), in linear HDR."""
    return render_slots(executor, scene, size, stage, overrides)[stage]


def render_sequence(
    executor: Executor,
    shots: list[Scene],
    size: tuple[int, int],
    stage: str,
    overrides: dict[str, Any],
    cuts: set[int] = frozenset(),
) -> list[dict[str, np.ndarray]]:
    """Frames of a camera path (one scene per frame, differing in camera): frame i jitters
    with frame number i and, unless i is a cut, inherits the history of frame i - 1."""
    out: list[dict[str, np.ndarray]] = []
    state = None
    for i, scene in enumerate(shots):
        state = render_frame(executor, scene, size, stage, dict(overrides, frame=i), state, same_shot=i not in cuts)
        out.append(state.slots)
    return out


def display(executor: Executor, image: np.ndarray, overrides: dict[str, Any]) -> np.ndarray:
    """The display step (tone map, sRGB) of a linear HDR image."""
    manifest = executor.manifest
    pass_ = manifest.get_pass(manifest.display_pass)
    size = image.shape[1::-1]
    params = resolve_params(manifest, [pass_], overrides, from_scene_allowed=True, screen=size)[pass_.name]
    return executor.run_image(pass_.name, {pass_.inputs[0]: image}, params, None, size)
