"""GPU-resident passes for timing: input images are uploaded once, each step draws into
a float target that stays on the GPU, and nothing is read back until the timing is done.

The product's passes reach the chain through graph_steps, an executor of
pass_graph.plan(): the same plan, parameter values, identities, constants and histories
as frame_loop.render_slots, each pass drawn by GLPasses.draw_image (the same programs,
uniforms and slice sweep as the harness's run_image). The peer methods of shaders/peers/
and shaders/polar_integral/ are not passes of the manifest; they are Steps of a program
of their own (GLPasses.fullscreen_program, the same include resolver and prelude)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import moderngl
import numpy as np

from .. import frame_loop, frames, image_pass
from ..errors import HarnessError
from ..gl_passes import GLPasses
from ..gl_programs import write_uniform
from ..pass_graph import passes_for, plan, resolve_params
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

    def discard(self, names) -> None:
        """Let go of these resident textures (and their targets), e.g. a timed block's own."""
        for name in names:
            self._forget(name)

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
                write_uniform(step.program, name, value)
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
    """The steps of frame `frame` of a held view of `stage`, as frame_loop draws it: the
    records of frames.frame_record (frames 0 to `frame`, the same view and values), each
    drawn pass a PassStep with the values resolve_params gives (the sun's from the
    scene), its inputs the resident textures the record's locations name. `given` names
    the resident textures of slots drawn before the timed frame (the scene's maps, the
    data textures, or a peer method's rays): their passes, and what only they read, are
    not drawn. A history source alternates between two targets by the frame's parity
    (the record's names), so frame i reads what frame i - 1 drew. `out`: the name the
    stage's texture gets, unless a history carries it."""
    manifest = gl.manifest
    params = resolve_params(
        manifest, passes_for(manifest, stage), dict(overrides, frame=frame), from_scene_allowed=False, screen=size
    )
    order, constants = plan(manifest, scene, size, stage, params)
    keys = frame_loop.view_keys(scene, size)
    record = None
    for i in range(frame + 1):  # a held view: each frame's record from the one before
        values = {name: dict(v, frame=i) for name, v in params.items()}
        record = frames.frame_record(manifest, stage, values, [p.name for p in order], constants, keys, record, i)
    sources = frames.history_sources(manifest)
    bindings = scene.bindings(*size)
    if record["history_valid"]:  # a held view: the history is of the same camera
        bindings.update(
            previousViewMatrix=bindings["viewMatrix"],
            previousProjectionMatrix=bindings["projectionMatrix"],
            historyValid=1,
        )
    names: dict[str, str] = {}  # the record's target -> the resident texture's name

    def texture(location: dict) -> str:
        if "constant" in location:
            producer = manifest.producer_of(location["of"])
            return chain.constant(location["constant"], reduced(size, producer.divisor(params[producer.name])))
        if "black" in location:
            return chain.constant((0.0, 0.0, 0.0, 1.0), size)
        if "empty" in location:
            return chain.constant(image_pass.EMPTY, size)
        if "data" in location:
            return given[location["data"]]
        name = location.get("target") or location["history"]
        return names.get(name, name)

    steps: list[PassStep] = []
    for step in record["steps"]:
        pass_ = manifest.passes[step["pass"]]
        (slot,) = pass_.outputs
        if slot in given:
            if step.get("target"):
                names[step["target"]] = given[slot]
            continue
        if pass_.kind == "geometry":
            raise HarnessError(f"graph_steps draws image passes only: give the {slot} texture")
        if step["do"] != "draw":
            continue  # an identity: the record's locations name its input already
        # Unlike frame_loop, a blur of an occlusion map that is black is drawn: the
        # harness sees that on the CPU, and no benchmark scene has one.
        p = frame_loop.with_scene_values(params[pass_.name], step["from_scene"], scene, size, manifest.constants)
        inputs = {s: texture(location) for s, location in step["inputs"].items()}
        for s in pass_.inputs:  # not read with these values: bound to black (or to no frames)
            inputs.setdefault(
                s, chain.constant(image_pass.EMPTY if s in manifest.history_slots else (0.0, 0.0, 0.0, 1.0), size)
            )
        name = out if slot == stage and out and slot not in sources else step["target"]
        names[step["target"]] = name
        steps.append(
            PassStep(
                pass_.name,
                p,
                inputs,
                name,
                pass_.output_size(p, size),
                # whether this pass reads its history (frames.py) over the frame's bindings
                dict(bindings, historyValid=int(step["history_valid"])) if step["bindings"] else None,
            )
        )
    final = texture(record["stage"]) if record["stage"] is not None else None
    if not steps or steps[-1].output != final:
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
