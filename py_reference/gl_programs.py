"""The harness's GL programs: each pass's shaders built from shaders/ with the gl330
prelude and the pass's option #defines, once per combination of options, their uniforms
checked against the manifest; and uniform values written as GL reads them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import moderngl
import numpy as np

from .errors import HarnessError
from .glsl_include import FlatSource, build_source
from .manifest import Manifest, Pass

DIALECT = "gl330"


def write_uniform(program: moderngl.Program, name: str, value: Any) -> None:
    if name not in program:
        return  # declared but optimised out by this driver
    array = np.asarray(value)
    if array.ndim == 2:  # matrices: GL reads column-major, the transpose of NumPy's rows
        program[name].write(np.ascontiguousarray(array.T, dtype=np.float32).tobytes())
    elif array.ndim == 1:
        program[name].value = tuple(float(v) for v in array)
    else:
        program[name].value = value


def write_values(program: moderngl.Program, pass_: Pass, bindings: dict, params: dict) -> None:
    """A pass's bindings and parameter values into its program (enums are compiled in)."""
    for name, value in bindings.items():
        write_uniform(program, name, value)
    known = pass_.all_params
    for name, value in params.items():
        if known[name].type != "enum":  # enums picked the program itself
            write_uniform(program, name, known[name].uniform_value(value))


class ShaderPrograms:
    """Programs by (pass, role, option #defines), built on first use in `ctx` (which the
    caller makes current)."""

    def __init__(self, ctx: moderngl.Context, shaders_dir: Path, manifest: Manifest):
        self.ctx, self.shaders_dir, self.manifest = ctx, Path(shaders_dir), manifest
        self.defines = manifest.glsl_defines()
        self._programs: dict[tuple, moderngl.Program] = {}

    def source(self, file: str, options: dict[str, int] | None = None) -> FlatSource:
        """A file as the compiler sees it; options: a pass's option #defines (MODE 1)."""
        return build_source(self.shaders_dir, file, DIALECT, {**self.defines, **(options or {})})

    def program(self, pass_name: str, role: str, params: dict) -> moderngl.Program:
        """The program of a pass for these parameter values: one per combination of its
        enum values (they are compiled in, see Pass.option_defines), built once."""
        pass_ = self.manifest.get_pass(pass_name)
        options = pass_.option_defines(params)
        key = (pass_name, role, tuple(sorted(options.items())))
        if key not in self._programs:
            spec = pass_.programs[role]
            vertex, fragment = self.source(spec.vertex, options), self.source(spec.fragment, options)
            try:
                program = self.ctx.program(vertex_shader=vertex.text, fragment_shader=fragment.text)
            except moderngl.Error as error:
                message = str(error)
                stage, flat = (spec.fragment, fragment) if "fragment_shader" in message else (spec.vertex, vertex)
                raise HarnessError(
                    f"shader {stage} (pass {pass_name}) does not build:\n{flat.remap_log(message)}"
                ) from None
            self._check_uniforms(pass_, program, spec.fragment)
            self._programs[key] = program
        return self._programs[key]

    def fullscreen(self, fragment: str) -> moderngl.Program:
        """fullscreen.vert with a fragment shader that no manifest pass names (the
        benchmark's peers and polar integral, whose uniforms their callers set), built
        once and kept, as the passes' programs are."""
        key = ("fullscreen", fragment)
        if key not in self._programs:
            vertex, flat = self.source("fullscreen.vert"), self.source(fragment)
            try:
                self._programs[key] = self.ctx.program(vertex_shader=vertex.text, fragment_shader=flat.text)
            except moderngl.Error as error:
                raise HarnessError(f"shader {fragment} does not build:\n{flat.remap_log(str(error))}") from None
        return self._programs[key]

    def _check_uniforms(self, pass_: Pass, program: moderngl.Program, file: str) -> None:
        params = pass_.all_params
        options = {name for name, p in params.items() if p.type == "enum"}
        known = (set(params) - options) | set(pass_.inputs) | set(self.manifest.bindings)
        for name in program:
            if isinstance(program[name], moderngl.Uniform) and name in options:
                raise HarnessError(
                    f"shader {file} (pass {pass_.name}) declares uniform {name!r}, but an option is "
                    f"compiled in: read the define {params[name].option_define} instead"
                )
            if isinstance(program[name], moderngl.Uniform) and name not in known:
                raise HarnessError(
                    f"shader {file} (pass {pass_.name}) uses uniform {name!r}, which the "
                    "manifest declares neither as a parameter, an input slot nor a binding"
                )
