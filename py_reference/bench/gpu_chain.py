"""GPU-resident image passes for timing: input images are uploaded once, each step draws a
full-screen program into a float target that stays on the GPU, and nothing is read
back until the timing is done. Programs are the same shader files the harness and the
site run: manifest passes through GLPasses (same prelude, same uniform checks), the
peer methods of shaders/peers/ through the same include resolver."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import moderngl
import numpy as np

from ..errors import HarnessError
from ..froxel_grid import atlas_tiles, grid_of
from ..gl_passes import QUAD, GLPasses, _write_uniform
from ..sizes import ceil_div


@dataclass
class Step:
    program: moderngl.Program
    inputs: dict[str, str]  # sampler uniform -> name of a resident texture
    output: str  # name of the texture this step writes
    size: tuple[int, int]
    uniforms: dict[str, Any] = field(default_factory=dict)  # values already in GLSL form
    viewport: tuple[int, int, int, int] | None = None  # the part of the output drawn (a slice's tile); None: all


class GpuChain:
    def __init__(self, gl: GLPasses):
        self.gl, self.ctx = gl, gl.ctx
        self.textures: dict[str, moderngl.Texture] = {}
        self._targets: dict[str, tuple[moderngl.Framebuffer, moderngl.Texture]] = {}
        self._quad = self.ctx.buffer(QUAD.tobytes())
        self._vaos: dict[int, moderngl.VertexArray] = {}
        self._peer_programs: dict[str, moderngl.Program] = {}

    def upload(self, name: str, image: np.ndarray) -> None:
        self.gl.make_current()
        if name in self.textures:
            self.textures[name].release()
        self.textures[name] = self.gl._texture(image)

    def pass_program(self, pass_name: str, params: dict, role: str = "main") -> moderngl.Program:
        """A manifest pass's program for these values (its enums are compiled in)."""
        return self.gl.program(pass_name, role, params)

    def peer_program(self, fragment: str) -> moderngl.Program:
        """A program of shaders/peers/: fullscreen.vert with that fragment shader."""
        if fragment not in self._peer_programs:
            self.gl.make_current()
            vertex, flat = self.gl.source("fullscreen.vert"), self.gl.source(fragment)
            try:
                self._peer_programs[fragment] = self.ctx.program(vertex_shader=vertex.text, fragment_shader=flat.text)
            except moderngl.Error as error:
                raise HarnessError(f"shader {fragment} does not build:\n{flat.remap_log(str(error))}") from None
        return self._peer_programs[fragment]

    def _target(self, name: str, size: tuple[int, int]) -> moderngl.Framebuffer:
        held = self._targets.get(name)
        if held is None or held[1].size != size:
            if held is not None:
                self.gl._idle_fbo.use()
                held[0].release()
                held[1].release()
            texture = self.ctx.texture(size, 4, dtype="f4")
            texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
            texture.repeat_x = texture.repeat_y = False
            self._targets[name] = (self.ctx.framebuffer(color_attachments=[texture]), texture)
            self.textures[name] = texture
        return self._targets[name][0]

    def draw(self, steps: list[Step]) -> None:
        """Issue every step's draw; returns before the GPU finishes."""
        self.gl.make_current()
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
        for step in steps:
            fbo = self._target(step.output, step.size)
            fbo.use()
            fbo.viewport = step.viewport or (0, 0, *step.size)
            for unit, (uniform, texture) in enumerate(step.inputs.items()):
                self.textures[texture].use(location=unit)
                if uniform in step.program:
                    step.program[uniform].value = unit
            for name, value in step.uniforms.items():
                _write_uniform(step.program, name, value)
            key = id(step.program)
            if key not in self._vaos:
                self._vaos[key] = self.ctx.vertex_array(step.program, [(self._quad, "3f", "position")])
            self._vaos[key].render(moderngl.TRIANGLES)
        self.gl._idle_fbo.use()

    def read(self, name: str) -> np.ndarray:
        """A resident texture as an image (rows top-down)."""
        self.gl.make_current()
        texture = self.textures[name]
        data = np.frombuffer(texture.read(), dtype=np.float32).reshape(texture.height, texture.width, 4)
        return np.flipud(data).copy()

    def release(self) -> None:
        self.gl.make_current()
        self.gl._idle_fbo.use()
        for vao in self._vaos.values():
            vao.release()
        for fbo, _ in self._targets.values():
            fbo.release()
        for texture in self.textures.values():
            texture.release()
        for program in self._peer_programs.values():
            program.release()
        self._quad.release()
        self._vaos, self._targets, self.textures, self._peer_programs = {}, {}, {}, {}


def sweep_steps(gl: GLPasses, pass_name: str, params: dict, inputs: dict[str, str], output: str,
                bindings: dict) -> list[Step]:
    """A slice_sweep pass (froxel_integrate) as steps, as GLPasses draws it: main once per
    row of the atlas's tiles into that row of two atlases taking turns, then the merge
    into `output`."""
    pass_ = gl.manifest.get_pass(pass_name)
    sweep = pass_.slice_sweep
    width, height, slices = grid_of(pass_.grid, params)
    tiles = atlas_tiles(slices)
    size = pass_.output_size(params, (0, 0))
    main = gl.program(pass_name, "main", params)
    uniforms = pass_uniforms(gl, pass_name, params, bindings)
    carries = (f"{output}:even", f"{output}:odd")
    # Row 0 reads no carry (any texture will do but the one it draws into). The draws
    # after it share its program and set only the first slice: the uniforms stay set.
    rows = ceil_div(slices, tiles)
    steps = [Step(main, dict(inputs, **{sweep["carry"]: carries[(k + 1) % 2] if k else next(iter(inputs.values()))}),
                  carries[k % 2], size, dict(uniforms if k == 0 else {}, **{sweep["slice"]: k * tiles}),
                  (0, k * height, tiles * width, height)) for k in range(rows)]
    merge = gl.program(pass_name, sweep["merge"], params)
    steps.append(Step(merge, {sweep["even"]: carries[0], sweep["odd"]: carries[1]}, output, size, uniforms))
    return steps


def pass_uniforms(gl: GLPasses, pass_name: str, params: dict, bindings: dict | None = None) -> dict[str, Any]:
    """A manifest pass's parameter values and bindings in the form its uniforms take."""
    pass_ = gl.manifest.get_pass(pass_name)
    values = dict(bindings or {})
    known = pass_.all_params
    values.update({name: known[name].uniform_value(v) for name, v in params.items()
                   if known[name].type != "enum"})  # enums are compiled in: pass_program
    return values
