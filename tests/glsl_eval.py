"""Evaluate one shaders/lib function on the GL driver, texel by texel: the way to test a
GLSL function's float32 numerics directly against a float64 NumPy form."""

from __future__ import annotations

import moderngl
import numpy as np

from py_reference.glsl_include import flatten, prelude_lines
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR


def evaluate_glsl(gl, lib_file: str, expression: str, data: np.ndarray) -> np.ndarray:
    """For each texel q (a vec4 from data, shape (h, w, 4)) the float value of the GLSL
    expression (in q) with lib_file included; returns (h, w) float32."""
    defines = load_manifest(SHADERS_DIR / "manifest.json").glsl_defines()
    body = flatten(SHADERS_DIR, lib_file).text
    source = (
        "\n".join(prelude_lines("gl330", defines))
        + "\n"
        + body
        + f"""
uniform sampler2D grid;
layout(location = 0) out vec4 fragColor;
void main() {{
    vec4 q = texelFetch(grid, ivec2(gl_FragCoord.xy), 0);
    fragColor = vec4(float({expression}), 0.0, 0.0, 1.0);
}}"""
    )
    gl.make_current()
    ctx = gl.ctx
    vertex = "#version 330 core\nin vec2 p;\nvoid main() { gl_Position = vec4(p, 0.0, 1.0); }"
    program = ctx.program(vertex_shader=vertex, fragment_shader=source)
    height, width = data.shape[:2]
    texture = ctx.texture((width, height), 4, np.ascontiguousarray(data, np.float32).tobytes(), dtype="f4")
    target = ctx.texture((width, height), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[target])
    quad = ctx.buffer(np.array([-1, -1, 3, -1, -1, 3], np.float32).tobytes())
    vao = ctx.vertex_array(program, [(quad, "2f", "p")])
    fbo.use()
    texture.use(0)
    if "grid" in program:  # an expression that does not depend on q (a constant) reads no texel
        program["grid"].value = 0
    vao.render(moderngl.TRIANGLES)
    out = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(height, width, 4)[..., 0].copy()
    gl.release(fbo, [vao, quad, target, texture, program])
    return out
