"""The one place a GL context is made: moderngl, standalone, EGL (no display needed).

On a machine without a GPU this is Mesa's llvmpipe; with an EGL GPU driver, that GPU.
"""

from __future__ import annotations

import moderngl

from .errors import HarnessError

GL_VERSION = 330


def create_context() -> moderngl.Context:
    try:
        return moderngl.create_standalone_context(backend="egl", require=GL_VERSION)
    except Exception as error:  # moderngl/glcontext raise plain Exceptions for EGL failures
        raise HarnessError(
            f"cannot create an OpenGL {GL_VERSION // 100}.{GL_VERSION % 100 // 10} context "
            f"through EGL ({error}); install Mesa's EGL (libegl1, libegl-mesa0, "
            "libgl1-mesa-dri) or a GPU driver with EGL"
        ) from None


def renderer(ctx: moderngl.Context) -> str:
    return f"{ctx.info['GL_RENDERER']} / {ctx.info['GL_VERSION']}"


def as_input(texture: moderngl.Texture) -> moderngl.Texture:
    """Sampled as every input of a pass is: bilinear, clamped to its edges."""
    texture.filter = (moderngl.LINEAR, moderngl.LINEAR)
    texture.repeat_x = texture.repeat_y = False
    return texture
