"""GPU-resident passes for timing: input images are uploaded once, each step draws into
a float target that stays on the GPU, and nothing is read back until the timing is done.

The product's passes reach the chain through graph_steps, an executor of
pass_graph.plan(): the same plan, parameter values, identities, constants and histories
as pass_graph.render_slots, each pass drawn by GLPasses.draw_image (the same programs,
uniforms and slice sweep as the harness's run_image). The peer methods of shaders/peers/
and shaders/polar_integral/ are not passes of the manifest; they are Steps of a program
of their own (GLPasses.fullscreen_program, the same include resolver and prelude)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import moderngl
import numpy as np

from .. import pass_graph
from ..errors import HarnessError
from ..gl_passes import GLPasses, _write_uniform
from ..scene import Scene
from ..sizes import reduced


@dataclass
class Step:
    """A draw of a peer program (not a manifest pass) over the whole of its output."""

    program: moderngl.Program
    inputs: dict[str, str]  # sampler uniform -> name of a resident texture
    output: str  # name of the texture this step writes
    size: tuple[int, int]
    uniforms: dict[str, Any] = field(default_factory=dict)  # values already in GLSL form


@dataclass
class PassStep:
    """A manifest pass drawn by GLPasses.draw_image."""

    pass_name: str
    params: dict[str, Any]
    inputs: dict[str, str]  # input slot -> name of a resident texture
    output: str
    size: tuple[int, int]
    bindings: dict[str, Any] | None = None


class GpuChain:
    def __init__(self, gl: GLPasses):
        self.gl, self.ctx = gl, gl.ctx
        self.textures: dict[str, moderngl.Texture] = {}
        self._targets: dict[str, moderngl.Framebuffer] = {}

    def upload(self, name: str, image: np.ndarray) -> None:
        self._forget(name)
        self.textures[name] = self.gl.upload(image)

    def constant(self, value, size: tuple[int, int]) -> str:
        """The name of a resident texture of one colour, uploaded once."""
        name = f"constant {tuple(float(v) for v in value)} {size[0]}x{size[1]}"
        if name not in self.textures:
            self.upload(name, np.broadcast_to(np.float32(value), (size[1], size[0], 4)).copy())
        return name

    def peer_program(self, fragment: str) -> moderngl.Program:
        """A program of shaders/peers/ or shaders/polar_integral/ (GLPasses.fullscreen_program)."""
        return self.gl.fullscreen_program(fragment)

    def _forget(self, name: str) -> None:
        fbo, texture = self._targets.pop(name, None), self.textures.pop(name, None)
        self.gl.release_all(*(r for r in (fbo, texture) if r is not None))

    def _target(self, name: str, size: tuple[int, int]) -> moderngl.Framebuffer:
        if name not in self._targets or self.textures[name].size != tuple(size):
            self._forget(name)
            self._targets[name], self.textures[name] = self.gl.float_target(size)
        return self._targets[name]

    def draw(self, steps: list[Step | PassStep]) -> None:
        """Issue every step's draw; returns before the GPU finishes."""
        self.gl.make_current()
        for step in steps:
            fbo = self._target(step.output, step.size)
            if isinstance(step, PassStep):
                textures = {slot: self.textures[name] for slot, name in step.inputs.items()}
                self.gl.draw_image(step.pass_name, textures, step.params, step.bindings, fbo, step.size)
                continue
            self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
            fbo.use()
            fbo.viewport = (0, 0, *step.size)
            for unit, (uniform, texture) in enumerate(step.inputs.items()):
                self.textures[texture].use(location=unit)
                if uniform in step.program:
                    step.program[uniform].value = unit
            for name, value in step.uniforms.items():
                _write_uniform(step.program, name, value)
            self.gl.draw_quad(step.program)

    def read(self, name: str) -> np.ndarray:
        """A resident texture as an image (rows top-down)."""
        return self.gl.read_texture(self.textures[name])

    def release(self) -> None:
        """Its textures and targets; the programs and their quads are the executor's."""
        self.gl.release_all(*self._targets.values(), *self.textures.values())
        self._targets, self.textures = {}, {}


def graph_steps(
    gl: GLPasses,
    chain: GpuChain,
    scene: Scene,
    size: tuple[int, int],
    stage: str,
    overrides: dict,
    given: dict[str, str],
    frame: int = 0,
    out: str | None = None,
) -> list[PassStep]:
    """The steps of one frame of `stage`, as pass_graph.render_slots runs it: the plan's
    passes in order with the values resolve_params gives (the sun's from the scene), an
    identity pass handing on its input, a constant input filled with its colour. `given`
    names the resident textures of slots drawn before the timed frame (the scene's maps,
    the data textures, or a peer method's rays): their passes, and what only they read,
    are not drawn. Frame `frame` of a held view: a slot that a history carries is drawn
    into one of two textures by the frame's parity and read from the other by the next
    frame; frame 0 has no history. `out`: the name the stage's texture gets, unless a
    history carries it (then it is drawn by parity as above)."""
    manifest = gl.manifest
    params = pass_graph.resolve_params(
        manifest, pass_graph.passes_for(manifest, stage), dict(overrides, frame=frame), from_scene_allowed=False
    )
    order, constants = pass_graph.plan(manifest, scene, size, stage, params)
    every_value = {name: value for values in params.values() for name, value in values.items()}
    histories = manifest.history_slots
    this_frame = {source: f"{source}@{frame % 2}" for source in histories.values()}
    previous = {slot: f"{source}@{(frame - 1) % 2}" for slot, source in histories.items()} if frame else {}
    bindings = scene.bindings(*size)
    if frame:  # a held view: the history is of the same camera
        bindings.update(
            previousViewMatrix=bindings["viewMatrix"],
            previousProjectionMatrix=bindings["projectionMatrix"],
            historyValid=1,
        )
    made = dict(given)
    steps: list[PassStep] = []
    for pass_ in order:
        (slot,) = pass_.outputs
        if slot in made:
            continue
        if pass_.kind == "geometry":
            raise HarnessError(f"graph_steps draws image passes only: give the {slot} texture")
        p = params[pass_.name]
        identity = pass_graph.identity_input(pass_, p, every_value, constants)
        if identity is not None:
            made[slot] = made[identity]
            continue
        # Unlike render_slots, a blur of an occlusion map that is black is drawn: the
        # harness sees that on the CPU, and no benchmark scene has one.
        p = pass_graph.with_scene_values(manifest, pass_, p, scene, size)
        inputs = {}
        for input_slot in pass_.inputs:  # as render_slots and run_image_pass fill them
            if input_slot in made:
                inputs[input_slot] = made[input_slot]
            elif input_slot in constants:
                value, divisor = constants[input_slot]
                inputs[input_slot] = chain.constant(value, reduced(size, divisor))
            elif input_slot in previous:
                inputs[input_slot] = previous[input_slot]
            else:  # not read with these values, or a history with no frames yet
                inputs[input_slot] = chain.constant(
                    pass_graph.EMPTY if input_slot in histories else (0.0, 0.0, 0.0, 1.0), size
                )
        name = this_frame.get(slot) or (out if slot == stage and out else slot)
        steps.append(
            PassStep(
                pass_.name,
                p,
                inputs,
                name,
                pass_.output_size(p, size),
                bindings if pass_.needs_scene or pass_.grid else None,
            )
        )
        made[slot] = name
    if not steps or steps[-1].output != made.get(stage):
        raise HarnessError(
            f"graph_steps: the plan of {stage} draws nothing here; it is "
            f"{'a constant' if stage in constants else 'given'}"
        )
    return steps


def renamed(steps: list[Step | PassStep], prefix: str) -> list[Step | PassStep]:
    """The same draws writing textures of their own (`prefix` + name), read by the later
    steps of the list: a baseline drawn in alternation with a case then never resizes or
    overwrites the case's targets (nor its histories)."""
    import dataclasses

    written = {step.output for step in steps}
    name = lambda n: prefix + n if n in written else n  # noqa: E731
    return [
        dataclasses.replace(step, output=name(step.output), inputs={k: name(v) for k, v in step.inputs.items()})
        for step in steps
    ]
