"""The pass graph, read from the manifest: a pass's input slots name the outputs of the
passes it needs (or a data file), and `input_when` says which inputs its parameters make
it read. Rendering a stage runs exactly the passes that stage needs with those values.

    scene ------------------------------------------------+
    occlusion --> radial_blur (rays) ---------------------+--> composite --> (display)
    depth, sun_shadow, spot_shadow, blue_noise --> volumetric

Both executors, GL (gl_passes.GLPasses) and NumPy (reference.ReferencePasses), have
the same methods, run_geometry, run_image and load_data, so the graph logic is shared.
"""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from .errors import HarnessError
from .froxel_grid import check_grid
from .manifest import SEQUENCE, Manifest, Pass
from .scene import Scene
from .sizes import ceil_div, reduced


class Executor(Protocol):
    manifest: Manifest

    def run_geometry(self, pass_name: str, scene: Scene, size: tuple[int, int], params: dict) -> np.ndarray: ...

    def run_image(
        self,
        pass_name: str,
        inputs: dict[str, np.ndarray],
        params: dict,
        bindings: dict | None = None,
        size: tuple[int, int] | None = None,
    ) -> np.ndarray: ...

    def load_data(self, slot: str) -> np.ndarray: ...


def stages(manifest: Manifest) -> list[str]:
    """Slots that `render --stage` can write: every pass output but the display step's."""
    return [slot for p in manifest.passes.values() if p.name != manifest.display_pass for slot in p.outputs]


def passes_for(manifest: Manifest, slot: str, params: dict[str, dict] | None = None) -> list[Pass]:
    """The passes needed for `slot`, each after the passes it reads from. With `params`
    (per pass), inputs that those values do not read are left out."""
    order: list[Pass] = []

    def visit(s: str) -> None:
        producer = manifest.producer_of(s)
        if producer is None:
            return  # a data slot
        for needed in producer.inputs:
            if params is None or producer.needs(needed, params[producer.name]):
                visit(needed)
        if producer not in order:
            order.append(producer)

    visit(slot)
    return order


def resolve_params(
    manifest: Manifest, passes: list[Pass], overrides: dict[str, Any], from_scene_allowed: bool
) -> dict[str, dict[str, Any]]:
    """Manifest defaults of each pass with the user's checked overrides on top. A pass
    that reads another's parameters (reads_params_of) gets that pass's values too, and
    every pass gets the sequence's (frame)."""
    shared = {p.reads_params_of for p in passes if p.reads_params_of}
    own = [p.name for p in passes] + sorted(shared)
    resolved = {name: {n: p.default for n, p in manifest.passes[name].params.items()} for name in own}
    sequence = {n: p.default for n, p in manifest.sequence_params.items()}
    for name, value in overrides.items():
        param = manifest.param(name)
        if param.pass_name != SEQUENCE and param.pass_name not in resolved:
            ran = ", ".join(p.name for p in passes)
            raise HarnessError(f"parameter {name!r} belongs to pass {param.pass_name}, which is not run here ({ran})")
        if param.from_scene and not from_scene_allowed:
            raise HarnessError(
                f"parameter {name!r} comes from the scene when rendering; "
                "use `pass` to run the pass with a value of your own"
            )
        checked = param.parse(value) if isinstance(value, str) else param.check(value)
        (sequence if param.pass_name == SEQUENCE else resolved[param.pass_name])[name] = checked
    return {
        p.name: {**sequence, **(resolved[p.reads_params_of] if p.reads_params_of else {}), **resolved[p.name]}
        for p in passes
    }


def _divided(manifest: Manifest, slot: str, width: int, height: int) -> list[tuple[int, tuple[int, int]]]:
    """(divisor, size) pairs a reduced-resolution slot may have next to full-size inputs
    (none for other slots)."""
    for producer in manifest.passes.values():
        if slot in producer.outputs and producer.output_divisor:
            return [(d, reduced((width, height), d)) for d in producer.output_divisor[1].values()]
    return []


def _free_size(manifest: Manifest, slot: str) -> bool:
    """Inputs of their own size: shadow maps, data textures, reduced-resolution results,
    froxel grids (and their histories)."""
    if slot in manifest.data:
        return True
    slot = manifest.history_slots.get(slot, slot)
    return any(
        slot in p.outputs and (p.size is not None or p.output_divisor or p.grid) for p in manifest.passes.values()
    )


def run_image_pass(
    executor: Executor,
    pass_name: str,
    inputs: dict[str, np.ndarray],
    params: dict,
    scene: Scene | None = None,
    extra_bindings: dict | None = None,
    screen: tuple[int, int] | None = None,
) -> np.ndarray:
    """One image pass on given images, after checking the slots and sizes agree. Inputs
    the parameters do not read may be left out; they are filled with black. A froxel
    grid pass (its output sized by its grid) needs `screen`, the size of the image whose
    camera frustum the grid divides."""
    manifest = executor.manifest
    pass_ = manifest.get_pass(pass_name)
    if pass_.kind != "image":
        raise HarnessError(
            f"pass {pass_name} draws scene geometry and takes no images; use `render SCENE --stage {pass_.outputs[0]}`"
        )
    if pass_.needs_scene and scene is None:
        raise HarnessError(
            f"pass {pass_name} needs a scene's camera and lights; use `render SCENE --stage {pass_.outputs[0]}`"
        )
    unknown = set(inputs) - set(pass_.inputs)
    if unknown:
        raise HarnessError(
            f"pass {pass_name} has no input slot {sorted(unknown)[0]!r}; its slots: {', '.join(pass_.inputs)}"
        )
    inputs = dict(inputs)
    for slot in pass_.inputs:
        if slot not in inputs and slot in manifest.data:
            inputs[slot] = executor.load_data(slot)
    # A missing history is the first frame of a shot: black, with historyValid 0.
    missing = [
        s for s in pass_.inputs if s not in inputs and pass_.needs(s, params) and s not in manifest.history_slots
    ]
    if missing:
        raise HarnessError(f"pass {pass_name} needs input slot {missing[0]!r} (--in {missing[0]}=IMAGE)")
    if pass_.grid is not None:
        if screen is None:
            raise HarnessError(
                f"pass {pass_name} divides a screen camera's frustum; use `render SCENE --stage {pass_.outputs[0]}`"
            )
        check_grid(pass_.grid, params, getattr(executor, "max_size", None))
        for slot in pass_.inputs:
            if slot not in inputs:
                inputs[slot] = constant(1, 1, EMPTY) if slot in manifest.history_slots else black(1, 1)
        bindings = dict(scene.bindings(*screen), **(extra_bindings or {}))
        return executor.run_image(
            pass_name, {s: inputs[s] for s in pass_.inputs}, params, bindings, pass_.output_size(params, screen)
        )
    sized = [s for s in pass_.inputs if s in inputs and not _free_size(manifest, s)]
    sizes = {slot: inputs[slot].shape[1::-1] for slot in sized}
    if len(set(sizes.values())) > 1:
        shown = ", ".join(f"{s} {w}x{h}" for s, (w, h) in sizes.items())
        raise HarnessError(f"pass {pass_name}: input sizes differ ({shown})")
    if not sizes:
        raise HarnessError(f"pass {pass_name} needs at least one of {', '.join(pass_.inputs)}")
    width, height = next(iter(sizes.values()))
    for slot in pass_.inputs:
        known = pass_.input_divisor(slot, params)
        if slot in inputs and known is not None:
            # This pass knows the divisor from the producer's values (e.g. the composite the blur's).
            expected = reduced((width, height), known)
            if inputs[slot].shape[1::-1] != expected:
                w, h = inputs[slot].shape[1::-1]
                name = pass_.input_divisors[slot][0]
                raise HarnessError(
                    f"pass {pass_name}: input sizes differ ({slot} {w}x{h}, where {width}x{height} "
                    f"inputs and {name}={params[name]} take {expected[0]}x{expected[1]})"
                )
            continue
        made_at = [size for _, size in _divided(manifest, slot, width, height)]  # the sizes a reduced slot may have
        if slot in inputs and made_at and inputs[slot].shape[1::-1] not in made_at:
            w, h = inputs[slot].shape[1::-1]
            allowed = " or ".join(f"{a}x{b}" for a, b in sorted(set(made_at)))
            raise HarnessError(
                f"pass {pass_name}: input sizes differ ({slot} {w}x{h}, where {width}x{height} inputs take {allowed})"
            )
        if slot in inputs and made_at:
            # A reader infers the divisor as ceil(full / reduced) (volumetric_upsample.frag): at
            # widths of a few pixels two divisors give one size and it would guess wrong.
            w = inputs[slot].shape[1]
            implied = ceil_div(width, w)
            if reduced((width, height), implied) != inputs[slot].shape[1::-1] or (
                implied,
                inputs[slot].shape[1::-1],
            ) not in _divided(manifest, slot, width, height):
                raise HarnessError(
                    f"pass {pass_name}: {width}x{height} is too small to tell which resolution "
                    f"{slot} ({w}x{inputs[slot].shape[0]}) was made at; use a larger size"
                )
    for slot in pass_.inputs:
        if slot not in inputs:
            # An absent history is empty: alpha 0 says no frames (accumulate.glsl), and the
            # temporal pass reads historyValid 0 anyway.
            inputs[slot] = constant(width, height, EMPTY) if slot in manifest.history_slots else black(width, height)
    bindings = dict(scene.bindings(width, height), **(extra_bindings or {})) if pass_.needs_scene else None
    divisor = pass_.divisor(params)
    size = reduced((width, height), divisor)
    return executor.run_image(pass_name, {s: inputs[s] for s in pass_.inputs}, params, bindings, size)


EMPTY = (0.0, 0.0, 0.0, 0.0)  # a history with no frames in it


def black(width: int, height: int) -> np.ndarray:
    return constant(width, height, (0.0, 0.0, 0.0, 1.0))


def constant(width: int, height: int, value) -> np.ndarray:
    """A constant image as a read-only broadcast view: it costs nothing until a pass
    that reads it uploads it."""
    return np.broadcast_to(np.asarray(value, np.float32), (height, width, 4))


# Shadow maps depend on the lights and the geometry alone: a sequence redraws them only
# when either changed.
LIGHT_CAMERAS = ("sun", "spot")


def _light_key(scene: Scene, which: str):
    light = (
        (tuple(scene.sun_direction),)
        if which == "sun"
        else (
            (tuple(scene.spot.position), tuple(scene.spot.direction), scene.spot.cone_angle_deg, scene.spot.range)
            if scene.spot
            else None,
        )
    )
    return light + tuple((p.type, p.model.tobytes()) for p in scene.primitives)


def render(
    executor: Executor, scene: Scene, size: tuple[int, int], stage: str, overrides: dict[str, Any]
) -> np.ndarray:
    """A scene through the graph up to `stage` (a slot name), in linear HDR."""
    return render_slots(executor, scene, size, stage, overrides)[stage]


def render_slots(
    executor: Executor,
    scene: Scene,
    size: tuple[int, int],
    stage: str,
    overrides: dict[str, Any],
    previous: tuple[Scene, dict[str, np.ndarray]] | None = None,
    shadow_cache: dict | None = None,
    grid_cache: dict | None = None,
) -> dict[str, np.ndarray]:
    """Every slot computed on the way to `stage`: only the passes it needs are run.
    `previous` (the scene and slots of the frame before, same shot) feeds history slots.
    The caches (kept by a sequence) hold shadow maps and froxel grids that a later frame
    may reuse: drawn again only when what they depend on changed."""
    manifest = executor.manifest
    if stage not in stages(manifest):
        raise HarnessError(f"unknown stage {stage!r}; stages are {', '.join(stages(manifest))}")
    params = resolve_params(manifest, passes_for(manifest, stage), overrides, from_scene_allowed=False)
    slots: dict[str, np.ndarray] = {}
    extra: dict = {}
    if previous is not None:
        previous_scene, previous_slots = previous
        held = same_view(previous_scene, scene, size)
        for slot, source in manifest.history_slots.items():
            reader = next(p for p in manifest.passes.values() if slot in p.inputs)
            if source in previous_slots and (held or not reader.held_view_history):
                slots[slot] = previous_slots[source]
        extra = {
            "previousViewMatrix": previous_scene.view(),
            "previousProjectionMatrix": previous_scene.projection(*size),
            "historyValid": 1,
        }
    order, constants = plan(manifest, scene, size, stage, params)
    every_value = {name: value for values in params.values() for name, value in values.items()}
    for pass_ in order:
        p = params[pass_.name]
        (out,) = pass_.outputs
        if pass_.kind == "geometry":
            if not scene.has_camera(pass_.camera):
                slots[out] = black(1, 1)  # e.g. no spot light: nothing reads this map
                continue
            key = _light_key(scene, pass_.camera) if pass_.camera in LIGHT_CAMERAS else None
            if shadow_cache is not None and key is not None and shadow_cache.get(out, (None,))[0] == key:
                slots[out] = shadow_cache[out][1]
                continue
            slots[out] = executor.run_geometry(pass_.name, scene, manifest.fixed_size(pass_) or size, p)
            if shadow_cache is not None and key is not None:
                shadow_cache[out] = (key, slots[out])
            continue
        identity = identity_input(pass_, p, every_value, constants)
        if identity is not None:
            # e.g. no rays and no fog: the scene itself; a froxel grid: no per-pixel history
            slots[out] = slots[identity]
            continue
        for slot, (value, divisor) in constants.items():
            if slot in pass_.inputs and slot not in slots:
                slots[slot] = constant(*reduced(size, divisor), value)
        inputs = {s: slots[s] for s in pass_.inputs if s in slots}
        for slot, needed in (pass_.input_with or {}).items():
            if needed in constants and slot not in inputs:
                inputs[slot] = black(*size)  # not made (see plan); what it would serve is the constant
        dark = pass_.black_when_black
        if dark and dark in inputs and not np.any(inputs[dark][..., :3]):
            # e.g. nothing bright to blur (the sun hidden or off screen, no sky): no rays.
            # The harness sees the map on the CPU anyway; the site learns it from an
            # occlusion query a frame or more later (site/src/gl/occlusion_queries.js).
            divisor = pass_.divisor(p)
            slots[out] = black(*reduced(size, divisor))  # the size the blur would write
            continue
        p = with_scene_values(manifest, pass_, p, scene, size)
        if pass_.grid is not None:
            slots[out] = _grid(executor, pass_, inputs, p, scene, extra, size, grid_cache)
            continue
        slots[out] = run_image_pass(executor, pass_.name, inputs, p, scene, extra)
    for slot, (value, divisor) in constants.items():
        slots.setdefault(slot, constant(*reduced(size, divisor), value))
    return slots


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


def with_scene_values(manifest: Manifest, pass_: Pass, params: dict, scene: Scene, size: tuple[int, int]) -> dict:
    """A pass's values with those marked from_scene (light_uv, light_radius) set to the
    scene's sun as this camera sees it."""
    derived = {
        name: scene.from_scene(name, *size, manifest.constants)
        for name, param in pass_.all_params.items()
        if param.from_scene
    }
    return dict(params, **derived) if derived else params


def _grid(
    executor: Executor,
    pass_: Pass,
    inputs: dict,
    params: dict,
    scene: Scene,
    extra: dict,
    screen: tuple[int, int],
    cache: dict | None,
) -> np.ndarray:
    """A froxel grid pass, or its output of an earlier frame where nothing it depends on
    changed: the camera, the lights, the geometry, its values (the frame number only
    where it moves the jitter: reads_frame_when) and its inputs (the same arrays). A grid
    that blended in a history is always drawn again: the blend moves it on."""
    values = tuple(sorted((k, str(v)) for k, v in params.items() if k != "frame" or pass_.reads_frame(params)))
    view = (scene.view().tobytes(), scene.projection(*screen).tobytes(), screen)
    key = (view, _light_key(scene, "sun"), _light_key(scene, "spot"), values)
    read = {slot: image for slot, image in inputs.items() if pass_.needs(slot, params)}
    blends = any(slot in executor.manifest.history_slots for slot in read) and extra.get("historyValid") == 1
    held = cache.get(pass_.name) if cache is not None else None
    if (
        held is not None
        and not blends
        and held[0] == key
        and held[1].keys() == read.keys()
        and all(image is held[1][slot] for slot, image in read.items())
    ):
        return held[2]
    out = run_image_pass(executor, pass_.name, inputs, params, scene, extra, screen)
    if cache is not None:
        cache[pass_.name] = (key, read, out)
    return out


def same_view(a: Scene, b: Scene, size: tuple[int, int]) -> bool:
    """Whether two frames see the same thing: camera and sun unchanged (a held view, whose
    history needs no reprojection)."""
    return (
        np.array_equal(a.view(), b.view())
        and np.array_equal(a.projection(*size), b.projection(*size))
        and np.array_equal(a.sun_direction, b.sun_direction)
    )


def plan(manifest: Manifest, scene: Scene, size: tuple[int, int], stage: str, params: dict):
    """The passes to run for `stage`, in order, and the slots known to be constant
    without running anything: (order, {slot: (rgba, divisor)}). A pass is constant when
    its skip_when matches, when it blurs toward a sun behind the camera, or when it passes
    on a constant input (passes_constant); the inputs of a constant pass are not needed."""
    order: list[Pass] = []
    constants: dict[str, tuple[tuple[float, ...], int]] = {}
    decided: dict[str, tuple | None] = {}

    def own_constant(pass_: Pass):
        p = params[pass_.name]
        if pass_.kind == "image" and pass_.skipped(p):
            return pass_.skip_output  # e.g. exposure 0: no rays at all
        if pass_.needs_light_on_screen:  # the blur's own rule; a pass that only reads its values follows it
            uv, w = scene.light_uv(*size)
            limit = pass_.params[pass_.needs_light_on_screen]
            if w <= 0 or not all(limit.min <= c <= limit.max for c in uv):
                # The sun is behind the camera (its projected position would throw rays
                # on the opposite side) or so far to the side that its screen position
                # leaves the manifest's light_uv range (at 90 degrees it is at infinity).
                # Screen space has no answer here, so it adds nothing; ray marching does.
                return (0.0, 0.0, 0.0, 1.0)
        return None

    def visit(slot: str):
        producer = manifest.producer_of(slot)
        if producer is None:
            return None  # a data or history slot
        if producer.name in decided:
            return decided[producer.name]
        value = own_constant(producer)
        if value is None and producer.passes_constant:
            value = visit(producer.passes_constant)
        if value is not None:
            decided[producer.name] = value
            constants[producer.outputs[0]] = (tuple(value), producer.divisor(params[producer.name]))
            return value
        for needed in producer.inputs:
            # input_with: read only while another input is computed, which is visited first
            waits_on = (producer.input_with or {}).get(needed)
            if producer.needs(needed, params[producer.name]) and waits_on not in constants:
                visit(needed)
        decided[producer.name] = None
        order.append(producer)
        return None

    visit(stage)
    return order, constants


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
    frames: list[dict[str, np.ndarray]] = []
    shadow_cache: dict = {}
    grid_cache: dict = {}
    for i, scene in enumerate(shots):
        previous = None if i == 0 or i in cuts else (shots[i - 1], frames[-1])
        frames.append(
            render_slots(executor, scene, size, stage, dict(overrides, frame=i), previous, shadow_cache, grid_cache)
        )
    return frames


def display(executor: Executor, image: np.ndarray, overrides: dict[str, Any]) -> np.ndarray:
    """The display step (tone map, sRGB) of a linear HDR image."""
    manifest = executor.manifest
    pass_ = manifest.get_pass(manifest.display_pass)
    params = resolve_params(manifest, [pass_], overrides, from_scene_allowed=True)[pass_.name]
    return executor.run_image(pass_.name, {pass_.inputs[0]: image}, params, None, image.shape[1::-1])
