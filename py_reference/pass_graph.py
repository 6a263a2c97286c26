"""The pass graph, read from the manifest: a pass's input slots name the outputs of the
passes it needs (or a data file), and `input_when` says which inputs its parameters make
it read. For a stage and its values, plan() says which passes run, in order, and which
slots are known constant without running anything; frames.py then says what each of them
does this frame, and frame_loop.py draws it. The twin of site/src/core/pass_graph.js.

    scene -----------------------------------------------------------------+
    occlusion --> radial_blur (rays) --------------------------------------+
    sun_shadow, spot_shadow, blue_noise (+ history) --> froxel_scatter     +--> composite
        --> froxel_integrate --+                                           |   (+ history)
    sun_shadow --> sun_shadow_tiles --+ (integration spans)
    depth, sun_shadow, spot_shadow, blue_noise --> volumetric --> volumetric_upsample
        --> temporal (+ history) ------------------------------------------+
    composite --> (display)
"""

from __future__ import annotations

from typing import Any

from .errors import HarnessError
from .manifest import SEQUENCE, Manifest, Pass
from .scene import Scene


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
    manifest: Manifest,
    passes: list[Pass],
    overrides: dict[str, Any],
    from_scene_allowed: bool,
    screen: tuple[int, int] | None,
) -> dict[str, dict[str, Any]]:
    """Manifest defaults of each pass with the user's checked overrides on top. A pass
    that reads another's parameters (reads_params_of) gets that pass's values too, and
    every pass gets the sequence's (frame). An option chosen by the screen (by_rays: the
    march's resolution auto) becomes its choice for `screen`, the full-resolution size
    (None: not known here, and such an option is refused)."""
    shared = {other for p in passes for other, _ in p.reads_params_of}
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
    resolved = {name: choose_by_rays(manifest, values, screen) for name, values in resolved.items()}
    return {
        p.name: {
            **sequence,
            **{n: v for other, _ in p.reads_params_of for n, v in resolved[other].items() if n in p.shared_params},
            **resolved[p.name],
        }
        for p in passes
    }


def choose_by_rays(manifest: Manifest, values: dict[str, Any], screen: tuple[int, int] | None) -> dict[str, Any]:
    """The values with every option that the screen chooses replaced by its choice for a
    full-resolution screen of this size: first a pass's option_by_rays (the march's
    integration auto, OptionByRays), which may set its divisor's by_rays option too, then
    an output divisor's by_rays (resolution auto, ByRays.choice); None, where the size is
    not known, refuses such an option. The twin of chooseByRays in site/src/core/pass_graph.js."""
    chosen = dict(values)
    for pass_ in manifest.passes.values():
        rule = pass_.option_by_rays
        if rule is None or chosen.get(rule.param) != rule.option:
            continue
        _refuse_unknown_screen(screen, rule.param, rule.option, rule.choices)
        if not rule.first_fits(screen, pass_.output_divisor[1]):
            chosen[rule.param] = rule.choices[1]
            continue
        chosen[rule.param] = rule.choices[0]
        if chosen.get(pass_.by_rays.param) == pass_.by_rays.option:
            chosen[pass_.by_rays.param] = rule.at
    for pass_ in manifest.passes.values():
        rule = pass_.by_rays
        if rule is None or chosen.get(rule.param) != rule.option:
            continue
        _refuse_unknown_screen(screen, rule.param, rule.option, rule.choices)
        chosen[rule.param] = pass_.by_rays_choice(screen)
    return chosen


def _refuse_unknown_screen(screen, param: str, option: str, choices) -> None:
    if screen is None:
        raise HarnessError(
            f"parameter {param}: {option} is chosen by the screen's size, which is not known here; "
            f"give one of {', '.join(choices)}"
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
