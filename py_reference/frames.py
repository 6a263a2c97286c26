"""What one frame does around its plan, decided in one place: the twin of
site/src/core/frames.js, held to it under Node (tests/test_frames_parity.py).

plan() says which passes a stage needs; `frame_record` says, for each of them, what the
executor does this frame and with what:

- `do`: "draw"; "keep" (a shadow map, its tiles or a froxel grid of an earlier frame is still what
  this frame would draw: nothing it depends on changed); "identity" (the output is one
  of its inputs, handed on); "absent" (a light the scene does not have: its map is black
  and nothing reads it).
- `target`: the name of the render target it draws into (or holds its output). A slot
  that a history carries alternates between two targets by the frame's parity, and no
  pass ever draws into a target that this frame reads a history from: an identity can
  hand a history another slot's target, and a kept grid sits in the parity it was drawn
  in, so the name moves to the other parity (or to a spare) when it is taken.
- `inputs`: where each input it reads lies, a *location*: {"target": name} (drawn this
  frame or kept), {"history": name} (the previous frame's target), {"constant": rgba,
  "of": slot} (a slot plan() knows is constant: no pass made it), {"data": slot},
  {"black": True} (not made: its pass waits on a constant, input_with) or {"empty": True}
  (a history with no frames yet).
- `from_scene`: the values the executor takes from the scene's sun (light_uv...), and
  `bindings`: whether the pass reads the scene's camera and lights.

The record also holds what the next frame needs: `history` (each history source's
location), `kept` (what each kept map or grid was drawn for) and `drawn` (the frame each
target was last drawn in, so that a grid knows whether its inputs are the same images).
Keys are opaque values each runtime makes from its scene (camera, sun, spot and the
geometry): only their equality matters. Executors draw what the record says and decide
nothing of their own, except what only a drawn image shows (black_when_black: the harness
looks at the map on the CPU; the site's occlusion queries tell plan() instead).
"""

from __future__ import annotations

from typing import Any

from .manifest import Manifest, Pass

# The cameras whose maps depend on a light and the geometry alone: kept while both hold.
LIGHT_CAMERAS = ("sun", "spot")


def history_sources(manifest: Manifest) -> set[str]:
    """Slots whose previous frame a history slot carries (e.g. volumetric)."""
    return set(manifest.history_slots.values())


def target_name(slot: str, parity: int, sources: set[str], taken: set[str]) -> str:
    """The target a pass writing `slot` draws into this frame: by parity for a history
    source, else the slot's own; the other parity (or the spare) when that one holds a
    history this frame reads."""
    name = f"{slot}:{parity}" if slot in sources else slot
    if name in taken:
        name = f"{slot}:{1 - parity}" if slot in sources else f"{slot}:spare"
    return name


def identity_input(pass_: Pass, params: dict, every_value: dict, constants: dict) -> str | None:
    """The input slot a pass's output equals with these values (its identity_when): by
    values of any pass (`every_value`), or when every input it would add is a known
    constant that adds nothing (`constants` from plan()); None when it must be drawn."""
    identity = pass_.identity_when
    if not identity:
        return None
    if (
        pass_.identity_by_values(every_value)
        or "constants" in identity
        and all(
            not pass_.needs(slot, params) or constants.get(slot, (None,))[0] == tuple(value)
            for slot, value in identity["constants"].items()
        )
    ):
        return identity["input"]
    return None


def _grid_key(pass_: Pass, params: dict, view: dict) -> list:
    """What a froxel grid depends on besides its inputs: the camera, the lights and the
    geometry, and its values (the frame number only where it moves the jitter)."""
    own = [
        [name, repr(params[name])] for name in sorted(pass_.all_params) if name != "frame" or pass_.reads_frame(params)
    ]
    return [view["camera"], view["sun"], view["spot"], own]


def _signature(inputs: dict, drawn: dict) -> dict:
    """The inputs a grid reads as the images they are: a target and the frame it was drawn in."""
    return {slot: [loc, drawn.get(loc.get("target") or loc.get("history"))] for slot, loc in inputs.items()}


def frame_record(
    manifest: Manifest,
    stage: str,
    params: dict[str, dict],
    order: list[str],
    constants: dict[str, tuple],
    view: dict,
    previous: dict | None,
    frame: int,
    same_shot: bool = True,
    shortcuts: bool = True,
) -> dict[str, Any]:
    """The record of one frame (see the module's docstring). `params`: each pass's values
    (resolve_params); `order`, `constants`: plan()'s, by pass name and {slot: (rgba, ...)};
    `view`: {"camera", "sun", "spot"} keys (spot None: the scene has none); `previous`: the
    record of the frame before in this runtime (None: none, e.g. a new size), whose
    histories are read only when `same_shot` (a cut starts a new shot; what it kept stays).
    `shortcuts` False: no identity is taken (every pass the plan keeps is drawn), for
    holding each shortcut to the unskipped frame."""
    histories = manifest.history_slots
    sources = set(histories.values())
    continues = previous is not None and same_shot  # the history of the frame before is read
    carried = previous["history"] if continues else {}
    lights_held = continues and all(previous["view"][light] == view[light] for light in LIGHT_CAMERAS)
    held = lights_held and previous["view"]["camera"] == view["camera"]
    taken = {loc["target"] for loc in carried.values() if "target" in loc}
    kept = dict(previous["kept"]) if previous is not None else {}
    drawn = dict(previous["drawn"]) if previous is not None else {}
    every_value = {name: value for values in params.values() for name, value in values.items()}
    parity = frame % 2
    at: dict[str, dict] = {}  # slot -> its location this frame
    steps = []

    def constant(slot: str) -> dict:
        # The target a runtime that binds textures fills with the colour (as its pass would draw).
        return {"constant": list(constants[slot][0]), "of": slot, "target": target_name(slot, parity, sources, taken)}

    for name in order:
        pass_ = manifest.passes[name]
        (out,) = pass_.outputs
        p = params[name]
        target = target_name(out, parity, sources, taken)
        step: dict[str, Any] = {"pass": name, "do": "draw", "target": target, "inputs": {}}
        steps.append(step)
        if pass_.kind == "geometry":
            light = pass_.camera if pass_.camera in LIGHT_CAMERAS else None
            if light and view[light] is None:
                step.update(do="absent", target=None)
                at[out] = {"black": True}
                continue
            at[out] = {"target": target}
            if light and kept.get(out, {}).get("key") == view[light] and kept[out]["target"] == target:
                step["do"] = "keep"
                continue
            drawn[target] = frame
            if light:
                kept[out] = {"key": view[light], "target": target}
            continue
        identity = identity_input(pass_, p, every_value, constants) if shortcuts else None
        if identity is not None:
            # e.g. no rays and no fog: the scene itself; a froxel grid: no per-pixel history
            step.update(do="identity", target=None, input=identity)
            at[out] = at[identity] if identity in at else constant(identity)
            continue
        for slot in pass_.inputs:
            if not pass_.needs(slot, p):
                continue
            if (pass_.input_with or {}).get(slot) in constants:
                step["inputs"][slot] = {"black": True}  # not made (see plan); what it serves is the constant
            elif slot in manifest.data:
                step["inputs"][slot] = {"data": slot}
            elif slot in histories:
                restarted = (pass_.held_view_history and not held) or (pass_.light_history and not lights_held)
                location = None if restarted else carried.get(histories[slot])
                if location is not None and "constant" not in location:
                    location = {"history": location["target"]}
                step["inputs"][slot] = location or {"empty": True}
            elif slot in constants:
                step["inputs"][slot] = constant(slot)
            else:
                step["inputs"][slot] = at[slot]
        # Whether this pass reads a history this frame (its shader's historyValid): not on a
        # new shot, nor where a rule above started its history again.
        step["history_valid"] = continues and not any(
            "empty" in loc for slot, loc in step["inputs"].items() if slot in histories
        )
        step["from_scene"] = sorted(n for n, param in pass_.all_params.items() if param.from_scene)
        step["bindings"] = bool(pass_.needs_scene or pass_.grid)
        if pass_.black_when_black:
            step["black_when_black"] = pass_.black_when_black
        if pass_.grid is not None or pass_.tiles_of is not None:
            # A grid, or a shadow map's tiles (a function of the map alone): kept while what
            # it was drawn from holds.
            key = _grid_key(pass_, p, view) if pass_.grid is not None else []
            signature = _signature(step["inputs"], drawn)
            blends = continues and any(slot in histories and "empty" not in loc for slot, loc in step["inputs"].items())
            held_grid = kept.get(out)
            if held_grid and not blends and held_grid["key"] == key and held_grid["inputs"] == signature:
                step.update(do="keep", target=held_grid["target"])
                at[out] = {"target": held_grid["target"]}
                continue
            kept[out] = {"key": key, "inputs": signature, "target": target}
        drawn[target] = frame
        at[out] = {"target": target}
    for slot in constants:
        at.setdefault(slot, constant(slot))
    history = {source: at[source] for source in sorted(sources) if source in at}
    return {
        "frame": frame,
        "view": dict(view),
        "held": held,
        "history_valid": continues,
        "steps": steps,
        "slots": at,
        "stage": at.get(stage),
        "history": history,
        "kept": kept,
        "drawn": drawn,
    }
