"""The shader manifest (shaders/manifest.json): loading, validation and parameter values.

Everything about a parameter (type, default, range, step, unit, meaning) is read from
the manifest; nothing here repeats a value from it.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import HarnessError
from .froxel_grid import GRID_ROLES, atlas_size, grid_of
from .sizes import reduced

SCALAR_TYPES = {"float", "int"}
VECTOR_SIZES = {"vec2": 2, "vec3": 3}
PARAM_TYPES = SCALAR_TYPES | set(VECTOR_SIZES) | {"enum"}
PASS_KINDS = {"geometry", "image"}
OUTPUT_DIVISOR_DEFINE = "OUTPUT_DIVISOR"  # a pass with output_divisor gets its value as this #define
SEQUENCE = "sequence"  # the pass_name of sequence_params: parameters of the frame sequence, read by every pass
# How a number is written on the command line and in the site's address and fields
# (NUMBER_TEXT in site/src/core/manifest.js): decimal, with an optional exponent.
NUMBER_TEXT = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$")


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def shown(value: Any) -> str:
    """A value as the messages write it, the same text in both runtimes (shown() in
    site/src/core/manifest.js): strings quoted as JSON, lists in brackets, numbers by
    JavaScript's rules, since a JavaScript number cannot tell 1.0 from 1."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(shown(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k), ensure_ascii=False)}: {shown(v)}" for k, v in value.items()) + "}"
    if _is_number(value):
        return _number_text(float(value))
    return json.dumps(str(value), ensure_ascii=False)


def _number_text(x: float) -> str:
    """ECMAScript's Number::toString: the shortest digits that read back as x, positional
    from 1e-6 up to 1e21, else with an exponent; NaN and Infinity by their names."""
    if math.isnan(x):
        return "NaN"
    if math.isinf(x):
        return "Infinity" if x > 0 else "-Infinity"
    if x.is_integer() and abs(x) < 1e21:
        return str(int(x))
    if 1e-6 <= abs(x) < 1e21:
        return np.format_float_positional(x, unique=True, trim="-")
    mantissa, exponent = repr(x).split("e")
    return f"{mantissa}e{int(exponent):+d}"


@dataclass(frozen=True)
class Param:
    name: str
    pass_name: str
    type: str
    default: Any
    meaning: str
    unit: str
    min: float | None = None
    max: float | None = None
    step: float | None = None
    options: tuple[str, ...] = ()
    from_scene: bool = False

    def parse(self, text: str) -> Any:
        """A value from command-line text ("0.5", "64", "0.4,0.6", "classic"), checked.
        A number is written as NUMBER_TEXT says (no "nan" or "inf"), as in the site."""
        where = f"parameter {self.name}"
        if self.type == "enum":
            return self.check(text)
        if self.type in VECTOR_SIZES:
            size, parts = VECTOR_SIZES[self.type], text.split(",")
            if len(parts) != size or not all(NUMBER_TEXT.match(part) for part in parts):
                raise HarnessError(f"{where}: needs {size} comma-separated numbers, got {shown(text)}")
            return self.check([float(part) for part in parts])
        if not NUMBER_TEXT.match(text):
            raise HarnessError(f"{where}: {shown(text)} is not a number")
        return self.check(float(text))

    def check(self, value: Any) -> Any:
        """The value itself if it is valid for this parameter, else a HarnessError. An int
        may be given as a float with no fraction (JSON read by JavaScript cannot tell 2.0
        from 2, and the site checks alike: check() in site/src/core/manifest.js)."""
        where = f"parameter {self.name}"
        if self.type == "enum":
            if not isinstance(value, str) or value not in self.options:
                raise HarnessError(f"{where}: {shown(value)} is not one of {', '.join(self.options)}")
            return value
        if self.type in VECTOR_SIZES:
            size = VECTOR_SIZES[self.type]
            if not isinstance(value, (list, tuple)) or len(value) != size or not all(map(_is_number, value)):
                raise HarnessError(f"{where}: needs {size} comma-separated numbers, got {shown(value)}")
            parts = [float(v) for v in value]
        elif self.type == "int":
            if not _is_number(value) or not float(value).is_integer():
                raise HarnessError(f"{where}: {shown(value)} is not an integer")
            parts = [int(value)]
        else:
            if not _is_number(value):
                raise HarnessError(f"{where}: {shown(value)} is not a number")
            parts = [float(value)]
        for part in parts:
            if not math.isfinite(part):
                raise HarnessError(f"{where}: {shown(value)} is not finite")
            if not (self.min <= part <= self.max):
                raise HarnessError(
                    f"{where}: {shown(value)} is outside its range [{shown(self.min)}, {shown(self.max)}]"
                )
        if self.type in VECTOR_SIZES:
            return list(parts)
        return parts[0]

    def uniform_value(self, value: Any) -> Any:
        """What the GL uniform receives: enums become their option index."""
        if self.type == "enum":
            return self.options.index(value)
        if self.type in VECTOR_SIZES:
            return tuple(value)
        return value

    def define_names(self) -> dict[str, int]:
        """GLSL #defines for an enum's options, e.g. MODE_CLASSIC 0, MODE_INVARIANT 1, and
        its default's index as MODE_DEFAULT: a lib/ chunk that reads the option falls back
        on it (#ifndef MODE) when compiled by itself, without a second copy of the default."""
        if self.type != "enum":
            return {}
        names = {f"{self.name}_{option}".upper(): i for i, option in enumerate(self.options)}
        names[self.default_define] = self.options.index(self.default)
        return names

    @property
    def default_define(self) -> str:
        return f"{self.option_define}_DEFAULT"

    @property
    def option_define(self) -> str:
        """The #define that compiles an enum's chosen option in: MODE is MODE_INVARIANT's index."""
        return self.name.upper()


@dataclass(frozen=True)
class Program:
    vertex: str
    fragment: str


@dataclass(frozen=True)
class Pass:
    name: str
    kind: str
    meaning: str
    programs: dict[str, Program]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    params: dict[str, Param]
    needs_scene: bool = False  # image passes that read scene bindings (camera, lights)
    camera: str = "scene"  # geometry passes: the scene camera, or a light's ("sun", "spot")
    size: str | None = None  # a constant naming a fixed target size; None: the image's size
    input_when: dict[str, dict[str, tuple[str, ...]]] | None = None  # slot -> {param: values}
    output_divisor: tuple[str, dict[str, int]] | None = None  # (param, value -> divisor)
    divisor_only_when: dict[str, tuple[str, ...]] | None = None  # output_divisor's only_when: else 1
    history: dict[str, str] | None = None  # input slot -> the slot whose previous frame it is
    held_view_history: bool = False  # its history is of the same view: carried only while camera and sun hold
    skip_when: tuple[dict, ...] = ()  # any of these parameter values: the output is skip_output
    skip_output: tuple[float, ...] = (0.0, 0.0, 0.0, 1.0)
    passes_constant: str | None = None  # an input whose constant value this pass passes on
    identity_when: dict | None = None  # {"input": slot, "constants": {slot: rgba}}: output = input
    black_when_black: str | None = None  # an input slot: black everywhere, this pass's output is black
    needs_light_on_screen: str | None = None  # a parameter holding the sun's projection: unusable, output black
    reads_params_of: str | None = None  # another pass whose parameter values this one also reads
    shared_params: dict[str, Param] | None = None  # that pass's parameters (filled in by load_manifest)
    input_with: dict[str, str] | None = None  # slot -> the slot that must be computed for it to be read
    input_divisors: dict[str, tuple[str, dict[str, int]]] | None = None  # slot -> output_divisor of its
    # producer, for inputs made by reads_params_of (whose values this pass knows): e.g. rays
    sequence_params: dict[str, Param] | None = None  # the manifest's sequence_params (frame), which every pass reads
    reads_frame_when: dict[str, tuple[str, ...]] | None = None  # the values under which the output moves with
    # the frame number (jitter); None: always, {}: never. Read for reusing a froxel grid of an earlier frame.

    def reads_frame(self, params: dict) -> bool:
        when = self.reads_frame_when
        return when is None or (bool(when) and all(params[k] in v for k, v in when.items()))

    slice_sweep: dict[str, str] | None = None  # main drawn once per slice of its grid, then a merge program
    # (the manifest's slice_sweep: uniform names of the slice, the carry atlas, even and odd, the merge role)
    grid: dict[str, str] | None = None  # role (width, height, slices, near, far) -> parameter: the output is that
    # froxel grid's atlas (froxel_grid.py), sized by those values, not by the image
    reference: str | None = None  # "module.function" of py_reference/reference/ that computes the output in
    # NumPy; None only for a geometry pass whose map is taken from GL (depth, shadow maps: rasterised only)

    def input_divisor(self, slot: str, params: dict) -> int | None:
        """How many times smaller than the output an input is, where this pass knows it."""
        if slot not in (self.input_divisors or {}):
            return None
        name, values = self.input_divisors[slot]
        return values[params[name]]

    @property
    def all_params(self) -> dict[str, Param]:
        """The parameters this pass's programs read: the sequence's, its own and those of
        reads_params_of."""
        return {**(self.sequence_params or {}), **(self.shared_params or {}), **self.params}

    def skipped(self, params: dict) -> bool:
        """Whether these values make the pass's output a constant (see skip_when)."""
        return any(all(params[k] == v for k, v in condition.items()) for condition in self.skip_when)

    def divisor(self, params: dict) -> int:
        """How many times smaller than its first input this pass's output is."""
        if self.output_divisor is None:
            return 1
        if self.divisor_only_when and not all(params[k] in v for k, v in self.divisor_only_when.items()):
            return 1  # e.g. a froxel grid, read at full resolution
        name, values = self.output_divisor
        return values[params[name]]

    def output_size(self, params: dict, screen: tuple[int, int]) -> tuple[int, int]:
        """The output's size for a full-resolution screen of this size."""
        if self.grid is not None:
            return atlas_size(*grid_of(self.grid, params))
        return reduced(screen, self.divisor(params))

    def identity_by_values(self, values: dict) -> bool:
        """Whether these values (of every pass: names are unique) make the output its
        identity_when input, by the rule's `values`: any one of its conditions, each a
        {parameter: allowed values} that must all hold (e.g. the temporal pass under a
        froxel grid, or with its blend off)."""
        return any(
            all(values.get(name) in allowed for name, allowed in condition.items())
            for condition in (self.identity_when or {}).get("values", ())
        )

    def option_defines(self, params: dict) -> dict[str, int]:
        """The #defines of this pass's enum values (e.g. MODE 1), which pick its program.
        An enum picks code, so it is compiled in rather than passed as a uniform: CPU
        rasterisers (llvmpipe, SwiftShader) run both sides of a branch under a mask, and
        the composite's unused depth-aware upsample made it 3x slower (24.7 against
        8.1 ms at 1280x720 on llvmpipe)."""
        defines = {}
        for name, param in self.all_params.items():
            if param.type != "enum":
                continue
            if name not in params:
                raise HarnessError(f"pass {self.name}: no value for its option {shown(name)}, which picks its program")
            defines[param.option_define] = param.options.index(param.check(params[name]))
        if self.output_divisor is not None:
            defines[OUTPUT_DIVISOR_DEFINE] = self.divisor(params)  # the shader's one source for it
        for slot in self.input_divisors or {}:
            defines[input_divisor_define(slot)] = self.input_divisor(slot, params)  # e.g. RAYS_DIVISOR 2
        return defines

    def needs(self, slot: str, params: dict) -> bool:
        """Whether this pass reads `slot` with these parameter values."""
        condition = (self.input_when or {}).get(slot)
        return condition is None or all(params[name] in values for name, values in condition.items())


@dataclass(frozen=True)
class Manifest:
    path: Path
    constants: dict[str, int | float]
    passes: dict[str, Pass]
    bindings: dict[str, str]  # uniform name -> GLSL type
    data: dict[str, str]  # slot -> file (relative to the manifest) that fills it
    sequence_params: dict[str, Param] = dataclasses.field(default_factory=dict)  # e.g. frame: read by every pass
    display_pass: str = ""  # the pass that puts a stage on screen (tone map, sRGB): not a stage of its own

    @property
    def params(self) -> dict[str, Param]:
        """Every parameter of every pass and of the sequence, by its (globally unique) name."""
        return {
            **self.sequence_params,
            **{name: p for pass_ in self.passes.values() for name, p in pass_.params.items()},
        }

    def param(self, name: str) -> Param:
        """A parameter by its name, or a HarnessError naming every one there is."""
        if name not in self.params:
            raise HarnessError(f"unknown parameter {shown(name)}; known: {', '.join(sorted(self.params))}")
        return self.params[name]

    def defaults(self, pass_name: str) -> dict[str, Any]:
        """The defaults of every parameter a pass's programs read (reads_params_of included)."""
        return {name: p.default for name, p in self.get_pass(pass_name).all_params.items()}

    def get_pass(self, name: str) -> Pass:
        if name not in self.passes:
            raise HarnessError(f"unknown pass {name!r}; passes are {', '.join(self.passes)}")
        return self.passes[name]

    def producer_of(self, slot: str) -> Pass | None:
        """The pass that writes `slot`; None for a data slot, filled from a file."""
        for pass_ in self.passes.values():
            if slot in pass_.outputs:
                return pass_
        if slot in self.data or slot in self.history_slots:
            return None
        raise HarnessError(f"no pass produces slot {slot!r}")

    @property
    def history_slots(self) -> dict[str, str]:
        """Slots that carry a slot of the previous frame, e.g. history -> volumetric."""
        return {k: v for p in self.passes.values() for k, v in (p.history or {}).items()}

    def fixed_size(self, pass_: Pass) -> tuple[int, int] | None:
        if pass_.size is None:
            return None
        n = int(self.constants[pass_.size])
        return n, n

    def glsl_defines(self) -> dict[str, int | float]:
        """Constants and enum option indices, prepended to every shader as #defines."""
        defines: dict[str, int | float] = dict(self.constants)
        for param in self.params.values():
            defines.update(param.define_names())
        return defines


def _param(pass_name: str, name: str, spec: dict) -> Param:
    where = f"manifest: parameter {pass_name}.{name}"
    ptype = spec.get("type")
    if ptype not in PARAM_TYPES:
        raise HarnessError(f"{where}: type {ptype!r} is not one of {sorted(PARAM_TYPES)}")
    for key in ("default", "meaning", "unit"):
        if key not in spec:
            raise HarnessError(f"{where}: missing {key!r}")
    param = Param(
        name=name,
        pass_name=pass_name,
        type=ptype,
        default=spec["default"],
        meaning=spec["meaning"],
        unit=spec["unit"],
        min=spec.get("min"),
        max=spec.get("max"),
        step=spec.get("step"),
        options=tuple(spec.get("options", ())),
        from_scene=bool(spec.get("from_scene", False)),
    )
    if ptype == "enum":
        if not param.options:
            raise HarnessError(f"{where}: an enum needs options")
    else:
        for key in ("min", "max", "step"):
            if not isinstance(spec.get(key), (int, float)):
                raise HarnessError(f"{where}: missing numeric {key!r}")
        if not param.min < param.max or param.step <= 0:
            raise HarnessError(f"{where}: needs min < max and step > 0")
    try:
        param.check(param.default)
    except HarnessError as error:
        raise HarnessError(f"manifest: default of {error}") from None
    return param


def load_manifest(path: Path) -> Manifest:
    try:
        raw = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as error:
        raise HarnessError(f"cannot read shader manifest {path}: {error}") from None
    constants = {}
    for name, spec in raw.get("constants", {}).items():
        # Typed, since JSON writes 1.0 as 1 to a JavaScript reader: a float constant must
        # reach GLSL as a float literal in both runtimes (glsl_defines; glslDefines in the site).
        kind = spec.get("type")
        if (
            kind not in SCALAR_TYPES
            or not isinstance(spec.get("value"), (int, float))
            or (kind == "int" and not float(spec["value"]).is_integer())
        ):
            raise HarnessError(f"manifest: constant {name} needs a type (int or float) and a number of that type")
        constants[name] = int(spec["value"]) if kind == "int" else float(spec["value"])
    bindings = {name: spec["type"] for name, spec in raw.get("bindings", {}).items() if name != "about"}
    passes: dict[str, Pass] = {}
    seen_params: dict[str, str] = {}
    sequence = {}
    for name, pspec in raw.get("sequence_params", {}).items():
        if name != "about":
            sequence[name] = _param(SEQUENCE, name, pspec)
            seen_params[name] = "the sequence"
    for pass_name, spec in raw["passes"].items():
        if spec.get("kind") not in PASS_KINDS:
            raise HarnessError(f"manifest: pass {pass_name}: kind must be one of {PASS_KINDS}")
        params = {}
        for name, pspec in spec.get("params", {}).items():
            if name in seen_params:
                raise HarnessError(
                    f"manifest: parameter {name!r} is declared by both {seen_params[name]} "
                    f"and {pass_name}; names must be unique so that --set NAME is unambiguous"
                )
            seen_params[name] = pass_name
            params[name] = _param(pass_name, name, pspec)
        programs = {role: Program(vertex=p["vertex"], fragment=p["fragment"]) for role, p in spec["programs"].items()}
        for program in programs.values():
            for file in (program.vertex, program.fragment):
                if not (Path(path).parent / file).is_file():
                    raise HarnessError(f"manifest: pass {pass_name}: no shader file {file}")
        input_when = {
            slot: {name: tuple(values) for name, values in condition.items()}
            for slot, condition in spec.get("input_when", {}).items()
        }
        shared = raw["passes"].get((spec.get("reads_params_of") or {}).get("pass"), {}).get("params", {})
        for slot, condition in input_when.items():
            if slot not in spec["inputs"] or not set(condition) <= set(params) | set(shared):
                raise HarnessError(f"manifest: pass {pass_name}: input_when names an unknown slot or parameter")
        black_when_black = (spec.get("black_when_black") or {}).get("input")
        if black_when_black is not None and black_when_black not in spec["inputs"]:
            raise HarnessError(f"manifest: pass {pass_name}: black_when_black names {black_when_black!r}, not an input")
        light_param = (spec.get("needs_light_on_screen") or {}).get("param")
        if light_param is not None and (light_param not in params or params[light_param].type != "vec2"):
            raise HarnessError(
                f"manifest: pass {pass_name}: needs_light_on_screen names {light_param!r}, "
                "not a vec2 parameter of the pass"
            )
        grid = {k: v for k, v in spec.get("grid", {}).items() if k != "about"} or None
        if grid is not None:
            kinds = {**{r: "int" for r in GRID_ROLES[:3]}, **{r: "float" for r in GRID_ROLES[3:]}}
            merged = {**shared, **spec.get("params", {})}
            if set(grid) != set(GRID_ROLES) or any(
                merged.get(name, {}).get("type") != kinds[role] for role, name in grid.items()
            ):
                raise HarnessError(
                    f"manifest: pass {pass_name}: grid must name int parameters for "
                    f"width, height and slices and float ones for near and far"
                )
        sweep = {k: v for k, v in spec.get("slice_sweep", {}).items() if k != "about"} or None
        if sweep is not None and (
            grid is None
            or set(sweep) != {"slice", "carry", "even", "odd", "merge"}
            or sweep["merge"] not in programs
            or not {sweep[k] for k in ("slice", "carry", "even", "odd")} <= set(bindings)
        ):
            raise HarnessError(
                f"manifest: pass {pass_name}: slice_sweep needs a grid, a merge program and "
                "bindings for slice, carry, even and odd"
            )
        reference = spec.get("reference")
        if (reference is None and spec["kind"] == "image") or (
            reference is not None and not re.fullmatch(r"[a-z_][a-z0-9_]*\.[a-z_][a-z0-9_]*", str(reference))
        ):
            raise HarnessError(
                f"manifest: pass {pass_name}: reference must name a module.function of "
                "py_reference/reference/ (only a geometry pass may have none: its map is rasterised only)"
            )
        if spec.get("size") is not None and spec["size"] not in constants:
            raise HarnessError(f"manifest: pass {pass_name}: size {spec['size']!r} is not a constant")
        passes[pass_name] = Pass(
            name=pass_name,
            kind=spec["kind"],
            meaning=spec["meaning"],
            programs=programs,
            inputs=tuple(spec["inputs"]),
            outputs=tuple(spec["outputs"]),
            params=params,
            needs_scene=bool(spec.get("needs_scene", False)),
            camera=spec.get("camera", "scene"),
            size=spec.get("size"),
            input_when=input_when or None,
            output_divisor=(spec["output_divisor"]["param"], spec["output_divisor"]["values"])
            if "output_divisor" in spec
            else None,
            divisor_only_when={
                k: tuple(v) for k, v in spec["output_divisor"].get("only_when", {}).items() if k != "about"
            }
            or None
            if "output_divisor" in spec
            else None,
            history=spec.get("history"),
            held_view_history="held_view_history" in spec,
            skip_when=tuple(spec.get("skip_when", {}).get("any", ())),
            skip_output=tuple(spec.get("skip_when", {}).get("output", (0.0, 0.0, 0.0, 1.0))),
            passes_constant=spec.get("passes_constant"),
            identity_when=spec.get("identity_when"),
            black_when_black=black_when_black,
            needs_light_on_screen=light_param,
            reads_params_of=(spec.get("reads_params_of") or {}).get("pass"),
            input_with={k: v for k, v in spec.get("input_with", {}).items() if k != "about"} or None,
            grid=grid,
            reference=reference,
            slice_sweep=sweep,
            # false: never reads it; {param: values}: reads it under those values
            reads_frame_when={k: tuple(v) for k, v in (spec["reads_frame_when"] or {}).items() if k != "about"}
            if "reads_frame_when" in spec
            else None,
        )
    for name, pass_ in list(passes.items()):
        if pass_.reads_params_of is not None:
            other = passes.get(pass_.reads_params_of)
            if other is None or other.reads_params_of is not None:
                raise HarnessError(f"manifest: pass {name}: reads_params_of names no pass with parameters of its own")
            divisors = {
                slot: other.output_divisor for slot in other.outputs if other.output_divisor and slot in pass_.inputs
            }
            passes[name] = dataclasses.replace(pass_, shared_params=dict(other.params), input_divisors=divisors or None)
        passes[name] = dataclasses.replace(passes[name], sequence_params=sequence)
        for slot, needed in (pass_.input_with or {}).items():
            if slot not in pass_.inputs or needed not in pass_.inputs[: pass_.inputs.index(slot)]:
                raise HarnessError(
                    f"manifest: pass {name}: input_with must name two of its inputs, the one "
                    "that must be computed first"
                )
    data = {slot: d["file"] for slot, d in raw.get("data", {}).items() if slot != "about"}
    every = set(sequence) | {n for p in passes.values() for n in p.params}
    for name, pass_ in passes.items():
        rule = (pass_.identity_when or {}).get("values", [])
        if rule and (
            pass_.identity_when.get("input") not in pass_.inputs
            or not isinstance(rule, list)
            or not all(isinstance(c, dict) and c and set(c) <= every for c in rule)
        ):
            raise HarnessError(
                f"manifest: pass {name}: identity_when's values must be a list of conditions "
                "on parameters, and its input a slot"
            )
    display = raw.get("display_pass")
    if display not in passes or passes[display].kind != "image" or len(passes[display].inputs) != 1:
        raise HarnessError("manifest: display_pass must name an image pass with one input")
    _check_define_names(constants, passes)
    return Manifest(
        path=Path(path),
        constants=constants,
        passes=passes,
        bindings=bindings,
        data=data,
        sequence_params=sequence,
        display_pass=display,
    )


def input_divisor_define(slot: str) -> str:
    """The #define of an input's divisor where its pass knows it (Pass.input_divisors)."""
    return f"{slot.upper()}_DIVISOR"


def _check_define_names(constants: dict, passes: dict[str, Pass]) -> None:
    """Constants, option indices (MODE_CLASSIC) and option values (MODE) share the GLSL
    preprocessor's one namespace; two meanings for one name would compile silently wrong."""
    seen: dict[str, str] = {name: "a constant" for name in constants}
    seen[OUTPUT_DIVISOR_DEFINE] = "a pass's output divisor"
    for pass_ in passes.values():
        for slot in pass_.input_divisors or {}:
            seen[input_divisor_define(slot)] = f"the divisor of input {slot}"
    for pass_ in passes.values():
        for param in pass_.params.values():
            if param.type != "enum":
                continue
            names = {
                **{n: f"an option of {param.name}" for n in param.define_names()},
                param.default_define: f"the default of {param.name}",
                param.option_define: f"the value of {param.name}",
            }
            for name, meaning in names.items():
                if name in seen:
                    raise HarnessError(f"manifest: GLSL define {name} would be both {seen[name]} and {meaning}")
                seen[name] = meaning
