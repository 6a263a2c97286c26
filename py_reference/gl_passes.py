"""Runs the manifest's passes in GL: programs built from shaders/ with the gl330
prelude, float32 RGBA targets, bilinear clamp-to-edge inputs.

Every active uniform of a program must be a manifest parameter of its pass, one of its
input slots or a manifest binding; anything else is a manifest and shader that drifted.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import moderngl
import numpy as np

from .errors import HarnessError
from .executor import Executor
from .froxel_grid import atlas_tiles, grid_of
from .gl_context import as_input
from .gl_programs import ShaderPrograms, write_uniform, write_values
from .glsl_include import FlatSource
from .manifest import Manifest, Pass, load_manifest
from .meshes import unit_mesh
from .paths import SHADERS_DIR
from .scene import Scene
from .sizes import ceil_div

# Two triangles covering clip space; z is set by the vertex shader.
QUAD = np.array([-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0], dtype=np.float32)


class GLPasses(Executor):
    """The GL executor of the pass graph (executor.py); see reference/ for the NumPy one."""

    def __init__(self, ctx: moderngl.Context, shaders_dir: Path = SHADERS_DIR):
        self.ctx = ctx
        self.make_current()
        self.shaders_dir = Path(shaders_dir)
        self.manifest: Manifest = load_manifest(self.shaders_dir / "manifest.json")
        self.programs = ShaderPrograms(ctx, self.shaders_dir, self.manifest)
        self._quad = ctx.buffer(QUAD.tobytes())
        self._meshes: dict[str, tuple[moderngl.Buffer, moderngl.Buffer, moderngl.Buffer]] = {}
        self.max_size = ctx.info["GL_MAX_TEXTURE_SIZE"]
        self._idle_fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((1, 1))])
        self._vaos: dict[int, moderngl.VertexArray] = {}  # program id -> its full-screen quad
        self._carries: dict[tuple[int, int], list] = {}  # atlas size -> a slice sweep's two carry targets

    def make_current(self) -> None:
        """Make this executor's context the current one. A process may hold several (the
        CLI's own beside a test session's); GL calls go to whichever is current, so every
        entry point here claims its own first."""
        self.ctx.__enter__()

    # -- programs (gl_programs.py) ---------------------------------------------------------
    def source(self, file: str, options: dict[str, int] | None = None) -> FlatSource:
        return self.programs.source(file, options)

    def program(self, pass_name: str, role: str, params: dict | None = None) -> moderngl.Program:
        self.make_current()
        return self.programs.program(pass_name, role, params or {})

    def fullscreen_program(self, fragment: str) -> moderngl.Program:
        self.make_current()
        return self.programs.fullscreen(fragment)

    def draw_quad(self, program: moderngl.Program) -> None:
        """The full-screen quad (or wherever the program's vertex shader puts it) into
        the bound framebuffer, for a program made here."""
        self.make_current()
        self._draw_quad(program)

    # -- targets ------------------------------------------------------------------------
    def _target(self, width: int, height: int, depth: bool):
        for n, what in ((width, "width"), (height, "height")):
            if not 1 <= n <= self.max_size:
                raise HarnessError(f"image {what} {n} is outside 1..{self.max_size} on this GL driver")
        color = self.ctx.texture((width, height), 4, dtype="f4")
        depth_rb = self.ctx.depth_renderbuffer((width, height)) if depth else None
        return self.ctx.framebuffer(color_attachments=[color], depth_attachment=depth_rb), [color, depth_rb]

    def release(self, fbo: moderngl.Framebuffer, resources: list) -> None:
        self.make_current()
        self._release(fbo, resources)

    def _release(self, fbo: moderngl.Framebuffer, resources: list) -> None:
        # Bind a framebuffer that lives as long as this object first: moderngl re-binds
        # the framebuffer that was current when it creates the next one, and both a
        # deleted one and the surfaceless context's default one are GL errors.
        self._idle_fbo.use()
        fbo.release()
        for resource in resources:
            if resource is not None:
                resource.release()

    @staticmethod
    def _read(fbo: moderngl.Framebuffer, width: int, height: int) -> np.ndarray:
        data = np.frombuffer(fbo.read(components=4, dtype="f4"), dtype=np.float32)
        return np.flipud(data.reshape(height, width, 4)).copy()  # GL rows are bottom-up

    def read_texture(self, texture: moderngl.Texture) -> np.ndarray:
        """A float RGBA texture made here as an image (rows top-down)."""
        self.make_current()
        data = np.frombuffer(texture.read(), dtype=np.float32)
        return np.flipud(data.reshape(texture.height, texture.width, 4)).copy()

    def upload(self, image: np.ndarray) -> moderngl.Texture:
        """An image (rows top-down) as a float32 RGBA texture, filtered bilinearly and
        clamped to its edges, as every input of a pass is read."""
        self.make_current()
        return self._texture(image)

    def _texture(self, image: np.ndarray) -> moderngl.Texture:
        height, width = image.shape[:2]
        texture = self.ctx.texture(
            (width, height), 4, np.ascontiguousarray(np.flipud(image), dtype=np.float32).tobytes(), dtype="f4"
        )
        return as_input(texture)

    def float_target(self, size: tuple[int, int]) -> tuple[moderngl.Framebuffer, moderngl.Texture]:
        """A float32 RGBA target whose texture later passes read as an input (filtered
        and clamped as upload's): for executors that keep their slots on the GPU."""
        self.make_current()
        fbo, (color, _) = self._target(*size, depth=False)
        return fbo, as_input(color)

    def release_all(self, *resources) -> None:
        """Release framebuffers and textures made here (float_target, upload)."""
        self.make_current()
        self._idle_fbo.use()  # see _release
        for resource in resources:
            resource.release()

    # -- passes -------------------------------------------------------------------------
    def run_image(self, pass_name: str, inputs: dict, params: dict, bindings=None, size=None) -> np.ndarray:
        self.make_current()
        return self._run_image(pass_name, inputs, params, bindings, size)

    def _run_image(self, pass_name, inputs, params, bindings, size) -> np.ndarray:
        pass_ = self.manifest.get_pass(pass_name)
        width, height = size or inputs[pass_.inputs[0]].shape[1::-1]
        fbo, owned = self._target(width, height, depth=False)
        textures = {slot: self._texture(inputs[slot]) for slot in pass_.inputs}
        try:
            self._draw_image(pass_, textures, params, bindings or {}, fbo, (width, height))
            return self._read(fbo, width, height)
        finally:
            self._release(fbo, list(textures.values()) + owned)

    def draw_image(
        self,
        pass_name: str,
        textures: dict[str, moderngl.Texture],
        params: dict[str, Any],
        bindings: dict | None,
        fbo: moderngl.Framebuffer,
        size: tuple[int, int],
    ) -> None:
        """One image pass from textures already on the GPU (one per input slot) into `fbo`,
        whose `size` is the pass's output's; nothing is read back. run_image is this with
        an upload before and a read after; an executor that keeps its slots on the GPU
        (the benchmark's GpuChain) calls it directly."""
        self.make_current()
        missing = [slot for slot in self.manifest.get_pass(pass_name).inputs if slot not in textures]
        if missing:
            raise HarnessError(f"pass {pass_name}: no texture for input slot {missing[0]!r}")
        self._draw_image(self.manifest.get_pass(pass_name), textures, params, bindings or {}, fbo, size)

    def _draw_image(self, pass_: Pass, textures: dict, params: dict, bindings: dict, fbo, size) -> None:
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)
        if pass_.slice_sweep is not None:
            self._draw_sweep(pass_, textures, params, bindings, fbo, size)
            return
        fbo.use()
        fbo.viewport = (0, 0, *size)
        for role in pass_.programs:
            # main first; any other program is drawn over its output, where its vertex
            # shader puts its quad (the composite's near_light: a box around the light, or
            # nothing).
            program = self.program(pass_.name, role, params)
            self._bind_inputs(program, pass_, textures)
            write_values(program, pass_, bindings, params)
            self._draw_quad(program)

    def _bind_inputs(self, program: moderngl.Program, pass_: Pass, textures: dict) -> None:
        for unit, slot in enumerate(pass_.inputs):
            textures[slot].use(location=unit)
            if slot in program:
                program[slot].value = unit

    def _draw_sweep(self, pass_: Pass, textures: dict, params: dict, bindings: dict, fbo, size) -> None:
        """A pass with a slice_sweep (froxel_integrate): main once per row of the atlas's
        tiles, front to back, into that row of one of two atlases that take turns, each
        draw reading the other (which holds the slice before the row); then the merge
        program over the whole output, reading both."""
        sweep = pass_.slice_sweep
        width, height, slices = grid_of(pass_.grid, params)
        tiles = atlas_tiles(slices)
        if size not in self._carries:  # kept for the next sweep of this size
            self._carries[size] = [self._target(*size, depth=False) for _ in range(2)]
        carries = self._carries[size]
        main = self.program(pass_.name, "main", params)
        write_values(main, pass_, bindings, params)
        self._bind_inputs(main, pass_, textures)
        carry_unit = len(pass_.inputs)
        for row in range(ceil_div(slices, tiles)):
            carry = carries[row % 2][0]
            carry.use()
            carry.viewport = carry.scissor = (0, row * height, tiles * width, height)
            carries[(row + 1) % 2][1][0].use(location=carry_unit)
            write_uniform(main, sweep["carry"], carry_unit)
            write_uniform(main, sweep["slice"], row * tiles)
            self._draw_quad(main)
        for carry, _ in carries:
            carry.viewport = carry.scissor = (0, 0, *size)
        merge = self.program(pass_.name, sweep["merge"], params)
        write_values(merge, pass_, bindings, params)
        for unit, key in enumerate(("even", "odd")):
            carries[unit][1][0].use(location=unit)
            write_uniform(merge, sweep[key], unit)
        fbo.use()
        fbo.viewport = (0, 0, *size)
        self._draw_quad(merge)

    def _draw_quad(self, program: moderngl.Program) -> None:
        if "position" not in program:
            return  # a vertex shader that, with these options, puts no quad anywhere (near_light.vert)
        key = id(program)  # programs are built once and kept (self._programs), and so are their quads
        if key not in self._vaos:
            self._vaos[key] = self.ctx.vertex_array(program, [(self._quad, "3f", "position")])
        self._vaos[key].render(moderngl.TRIANGLES)

    def _mesh_buffers(self, kind: str):
        """A unit shape's (positions, normals, indices) buffers, made once."""
        if kind not in self._meshes:
            mesh = unit_mesh(kind)
            self._meshes[kind] = tuple(
                self.ctx.buffer(a.tobytes()) for a in (mesh.positions, mesh.normals, mesh.indices)
            )
        return self._meshes[kind]

    def run_geometry(self, pass_name: str, scene: Scene, size: tuple[int, int], params: dict[str, Any]) -> np.ndarray:
        self.make_current()
        return self._run_geometry(pass_name, scene, size, params)

    def _run_geometry(self, pass_name: str, scene: Scene, size: tuple[int, int], params: dict[str, Any]) -> np.ndarray:
        pass_ = self.manifest.get_pass(pass_name)
        width, height = size
        fbo, owned = self._target(width, height, depth=True)
        try:
            fbo.use()
            # A pass with a background covers every pixel, with geometry or background; a
            # background pixel it discards (occlusion_sky.frag's black) keeps this opaque
            # black, as if drawn.
            fbo.clear(0.0, 0.0, 0.0, 1.0 if "background" in pass_.programs else 0.0, depth=1.0)
            self.ctx.enable(moderngl.DEPTH_TEST)
            self.ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)  # primitives are two-sided
            bindings = scene.bindings(width, height)
            view, projection = scene.camera(pass_.camera, width, height)
            bindings.update(viewMatrix=view, projectionMatrix=projection)

            geometry = self.program(pass_name, "geometry", params)
            write_values(geometry, pass_, bindings, params)
            self.ctx.depth_func = "<"
            for primitive in scene.primitives:
                write_uniform(geometry, "modelMatrix", primitive.model)
                write_uniform(geometry, "worldNormalMatrix", primitive.normal_matrix)
                write_uniform(geometry, "albedo", primitive.color)
                positions, normals, indices = self._mesh_buffers(primitive.type)
                content = [(positions, "3f", "position")]
                if "normal" in geometry:
                    content.append((normals, "3f", "normal"))
                vao = self.ctx.vertex_array(geometry, content, index_buffer=indices, index_element_size=4)
                vao.render(moderngl.TRIANGLES)
                vao.release()

            if "background" in pass_.programs:
                # The background sits at depth 1 and passes LEQUAL only where nothing was drawn.
                background = self.program(pass_name, "background", params)
                write_values(background, pass_, bindings, params)
                self.ctx.depth_func = "<="
                self._draw_quad(background)
                self.ctx.depth_func = "<"
            self.ctx.disable(moderngl.DEPTH_TEST)
            return self._read(fbo, width, height)
        finally:
            self._release(fbo, owned)
