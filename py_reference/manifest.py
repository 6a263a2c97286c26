"""The shader manifest (shaders/manifest.json) loaded once: its shape checked against
shaders/manifest.schema.json, its prose ("about") left out, its parameters and passes
typed (params.Param, pass_spec.Pass), and every rule that ties one part to another
(slots, parameters, files, #define names) checked, each with one clear message.

Everything about a parameter (type, default, range, step, unit, meaning) is read from
the manifest; nothing here repeats a value from it.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import shadow_rows, shadow_tiles
from .errors import HarnessError
from .froxel_grid import GRID_ROLES
from .json_file import read_json
from .manifest_shape import shape_problem
from .params import SEQUENCE, VECTOR_SIZES, Param, shown
from .pass_spec import (
    LINES_DIVISOR_DEFINE,
    OUTPUT_DIVISOR_DEFINE,
    ByRays,
    OptionByRays,
    Pass,
    Program,
    input_divisor_define,
)

__all__ = ["SEQUENCE", "VECTOR_SIZES", "Manifest", "Param", "Pass", "Program", "load_manifest", "shown"]

SCHEMA_NAME = "manifest.schema.json"  # beside the manifest: the shape both loaders check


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


def _without_about(section: dict | None) -> dict:
    """A section with its prose left out."""
    return {k: v for k, v in (section or {}).items() if k != "about"}


def _param(pass_name: str, name: str, spec: dict) -> Param:
    """A parameter of a manifest whose shape is checked: the rules the schema cannot say."""
    param = Param(
        name=name,
        pass_name=pass_name,
        type=spec["type"],
        default=spec["default"],
        meaning=spec["meaning"],
        unit=spec["unit"],
        min=spec.get("min"),
        max=spec.get("max"),
        step=spec.get("step"),
        options=tuple(spec.get("options", ())),
        from_scene=bool(spec.get("from_scene", False)),
    )
    if param.type != "enum" and not param.min < param.max:
        raise HarnessError(f"manifest: parameter {pass_name}.{name}: needs min < max")
    try:
        param.check(param.default)
    except HarnessError as error:
        raise HarnessError(f"manifest: default of {error}") from None
    return param


def _condition(section: dict) -> dict[str, tuple]:
    return {name: tuple(values) for name, values in _without_about(section).items()}


def _output_divisor(name: str, spec: dict, raw: dict) -> dict | None:
    """The pass's output_divisor: its own, or with {"as": other} that pass's (a pass whose
    output matches another's in size, declared once)."""
    divisor = spec.get("output_divisor")
    if divisor is None or "as" not in divisor:
        return divisor
    other = raw["passes"].get(divisor["as"], {}).get("output_divisor")
    if other is None or "as" in other:
        raise HarnessError(
            f"manifest: pass {name}: output_divisor as {divisor['as']!r} "
            "names no pass with an output divisor of its own"
        )
    return other


def _by_rays(where: str, divisor: dict | None, params: dict[str, Param]) -> ByRays | None:
    """The output divisor's by_rays rule, checked: an option of the pass's own parameter
    that names no divisor, standing for divisors that are its values."""
    rule = (divisor or {}).get("by_rays")
    if rule is None:
        return None
    param = params.get(divisor["param"])
    values = divisor["values"]
    if param is None or param.type != "enum" or rule["option"] not in param.options or rule["option"] in values:
        raise HarnessError(
            f"{where}: output_divisor's by_rays option must be an option of its own parameter "
            f"{divisor['param']} that names no divisor"
        )
    if not set(rule["choices"]) <= set(values):
        raise HarnessError(f"{where}: output_divisor's by_rays choices must be among its values")
    missing = [o for o in param.options if o not in values and o != rule["option"]]
    if missing:
        raise HarnessError(f"{where}: output_divisor has no value for {', '.join(missing)}")
    return ByRays(divisor["param"], rule["option"], rule["least_rays"], tuple(rule["choices"]))


def _option_by_rays(where: str, spec: dict, params: dict[str, Param], by_rays: ByRays | None) -> OptionByRays | None:
    """The pass's option_by_rays rule, checked: an option of one of its own enum
    parameters standing for two of its others, counted at a value of its output divisor
    that has a by_rays rule of its own (which the first choice sets)."""
    rule = spec.get("option_by_rays")
    if rule is None:
        return None
    param = params.get(rule["param"])
    if param is None or param.type != "enum" or rule["option"] not in param.options:
        raise HarnessError(f"{where}: option_by_rays option must be an option of one of its own enum parameters")
    if rule["option"] in rule["choices"] or not set(rule["choices"]) <= set(param.options):
        raise HarnessError(f"{where}: option_by_rays choices must be other options of {rule['param']}")
    divisor = spec.get("output_divisor") or {}
    if by_rays is None or rule["at"] not in divisor.get("values", {}):
        raise HarnessError(
            f"{where}: option_by_rays at must be a value of its output divisor, which needs a by_rays rule"
        )
    return OptionByRays(rule["param"], rule["option"], rule["least_rays"], rule["at"], tuple(rule["choices"]))


def _pass(name: str, spec: dict, raw: dict, constants: dict, bindings: dict, folder: Path, params: dict) -> Pass:
    """One pass, typed, with the rules that tie it to the rest of the manifest checked."""
    where = f"manifest: pass {name}"
    programs = {role: Program(vertex=p["vertex"], fragment=p["fragment"]) for role, p in spec["programs"].items()}
    for file in (f for program in programs.values() for f in (program.vertex, program.fragment)):
        if not (folder / file).is_file():
            raise HarnessError(f"{where}: no shader file {file}")
    input_when = {slot: _condition(condition) for slot, condition in spec.get("input_when", {}).items()}
    shared = {
        name: param
        for read in spec.get("reads_params_of", [])
        for name, param in raw["passes"].get(read["pass"], {}).get("params", {}).items()
        if name in read.get("params", [name])
    }
    for slot, condition in input_when.items():
        if slot not in spec["inputs"] or not set(condition) <= set(params) | set(shared):
            raise HarnessError(f"{where}: input_when names an unknown slot or parameter")
    black_when_black = (spec.get("black_when_black") or {}).get("input")
    if black_when_black is not None and black_when_black not in spec["inputs"]:
        raise HarnessError(f"{where}: black_when_black names {black_when_black!r}, not an input")
    light_param = (spec.get("needs_light_on_screen") or {}).get("param")
    if light_param is not None and (light_param not in params or params[light_param].type != "vec2"):
        raise HarnessError(f"{where}: needs_light_on_screen names {light_param!r}, not a vec2 parameter of the pass")
    grid = _without_about(spec.get("grid")) or None
    if grid is not None:
        kinds = {**{r: "int" for r in GRID_ROLES[:3]}, **{r: "float" for r in GRID_ROLES[3:]}}
        merged = {**shared, **spec["params"]}
        if any(merged.get(param, {}).get("type") != kinds[role] for role, param in grid.items()):
            raise HarnessError(
                f"{where}: grid must name int parameters for width, height and slices and float ones for near and far"
            )
    sweep = _without_about(spec.get("slice_sweep")) or None
    if sweep is not None and (
        grid is None
        or sweep["merge"] not in programs
        or not {sweep[k] for k in ("slice", "carry", "even", "odd")} <= set(bindings)
    ):
        raise HarnessError(
            f"{where}: slice_sweep needs a grid, a merge program and bindings for slice, carry, even, odd"
        )
    if spec.get("size") is not None and spec["size"] not in constants:
        raise HarnessError(f"{where}: size {spec['size']!r} is not a constant")
    tiles_size = _tiles_size(where, spec, raw, constants)
    rows_of = spec.get("rows_of") or {}
    rows_map_size = _fixed_map_size(where, "rows_of", rows_of["input"], spec, raw, constants) if rows_of else None
    rows_levels = None
    if rows_of:
        if rows_of["lines_of"] not in [read["pass"] for read in spec.get("reads_params_of", [])]:
            raise HarnessError(f"{where}: rows_of's lines_of must name a pass in its reads_params_of")
        if "SHADOW_ROW_LEVELS" not in constants:
            raise HarnessError(f"{where}: rows_of needs the constant SHADOW_ROW_LEVELS")
        rows_levels = int(constants["SHADOW_ROW_LEVELS"])
        shadow_rows.check_levels(rows_levels, shadow_rows.row_samples(rows_map_size))
    divisor = _output_divisor(name, spec, raw)
    frame_when = spec.get("reads_frame_when")  # absent: always; false: never; {param: values}
    return Pass(
        name=name,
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
        output_divisor=(divisor["param"], divisor["values"]) if divisor else None,
        divisor_only_when=_condition(divisor.get("only_when")) or None if divisor else None,
        by_rays=(by_rays := _by_rays(where, spec.get("output_divisor"), params)),
        option_by_rays=_option_by_rays(where, spec, params, by_rays),
        history=spec.get("history"),
        held_view_history="held_view_history" in spec,
        light_history="light_history" in spec,
        skip_when=tuple(spec.get("skip_when", {}).get("any", ())),
        skip_output=tuple(spec.get("skip_when", {}).get("output", (0.0, 0.0, 0.0, 1.0))),
        passes_constant=spec.get("passes_constant"),
        identity_when=spec.get("identity_when"),
        black_when_black=black_when_black,
        needs_light_on_screen=light_param,
        reads_params_of=tuple(
            (read["pass"], tuple(read["params"]) if "params" in read else None)
            for read in spec.get("reads_params_of", [])
        ),
        input_with=_without_about(spec.get("input_with")) or None,
        grid=grid,
        tiles_of=(spec.get("tiles_of") or {}).get("input"),
        tiles_size=tiles_size,
        rows_of=rows_of.get("input"),
        rows_lines_of=rows_of.get("lines_of"),
        rows_map_size=rows_map_size,
        rows_levels=rows_levels,
        reference=spec.get("reference"),
        slice_sweep=sweep,
        reads_frame_when=_condition(frame_when or {}) if "reads_frame_when" in spec else None,
    )


def _fixed_map_size(where: str, rule: str, slot: str, spec: dict, raw: dict, constants: dict) -> tuple[int, int]:
    """The size of the map a tiles_of or rows_of rule reads: an input made by a pass of a fixed size."""
    maps = [p for p in raw["passes"].values() if slot in p["outputs"] and p.get("size") in constants]
    if slot not in spec["inputs"] or not maps:
        raise HarnessError(f"{where}: {rule} names {slot!r}, not an input made by a pass of a fixed size")
    n = int(constants[maps[0]["size"]])
    return n, n


def _tiles_size(where: str, spec: dict, raw: dict, constants: dict) -> tuple[int, int] | None:
    """The size of a pass's tiles' atlas (its tiles_of), from the size of the map it tiles."""
    slot = (spec.get("tiles_of") or {}).get("input")
    if slot is None:
        return None
    map_size = _fixed_map_size(where, "tiles_of", slot, spec, raw, constants)
    if "SHADOW_TILE_LEVELS" not in constants:
        raise HarnessError(f"{where}: tiles_of needs the constant SHADOW_TILE_LEVELS")
    return shadow_tiles.atlas_size(map_size, int(constants["SHADOW_TILE_LEVELS"]))


def _linked(passes: dict[str, Pass], sequence: dict[str, Param]) -> dict[str, Pass]:
    """Each pass given what it reads of others: the values of reads_params_of (and the
    divisors of its outputs), the sequence's; input_with's order checked."""
    linked = {}
    for name, pass_ in passes.items():
        shared, divisors = {}, {}
        for other_name, names in pass_.reads_params_of:
            other = passes.get(other_name)
            if other is None or other.reads_params_of:
                raise HarnessError(f"manifest: pass {name}: reads_params_of names no pass with parameters of its own")
            if names is not None and not set(names) <= set(other.params):
                raise HarnessError(
                    f"manifest: pass {name}: reads_params_of names parameters pass {other_name} does not have"
                )
            picked = {n: p for n, p in other.params.items() if names is None or n in names}
            if set(picked) & set(shared):
                raise HarnessError(f"manifest: pass {name}: reads_params_of reads one parameter twice")
            shared.update(picked)
            divisors |= {
                s: (*other.output_divisor, other.divisor_only_when)
                for s in other.outputs
                if other.output_divisor and s in pass_.inputs
            }
        if pass_.reads_params_of:
            pass_ = dataclasses.replace(pass_, shared_params=shared, input_divisors=divisors or None)
        if pass_.rows_of is not None:
            lines = passes[pass_.rows_lines_of]
            if lines.output_divisor is None or "epipolar_slice_gap" not in shared:
                raise HarnessError(
                    f"manifest: pass {name}: rows_of's lines_of must name a pass with an output divisor "
                    "and the parameter epipolar_slice_gap, read through reads_params_of"
                )
            pass_ = dataclasses.replace(pass_, lines_divisor=(*lines.output_divisor, lines.divisor_only_when))
        linked[name] = dataclasses.replace(pass_, sequence_params=sequence)
        for slot, needed in (pass_.input_with or {}).items():
            if slot not in pass_.inputs or needed not in pass_.inputs[: pass_.inputs.index(slot)]:
                raise HarnessError(
                    f"manifest: pass {name}: input_with must name two of its inputs, "
                    "the one that must be computed first"
                )
        rule = (pass_.identity_when or {}).get("values", [])
        every = set(sequence) | {n for p in passes.values() for n in p.params}
        if pass_.identity_when and (
            pass_.identity_when["input"] not in pass_.inputs or not all(set(_condition(c)) <= every for c in rule)
        ):
            raise HarnessError(
                f"manifest: pass {name}: identity_when's values must be conditions on parameters, and its input a slot"
            )
    return linked


def load_manifest(path: Path) -> Manifest:
    """The manifest at `path`, its shape checked against manifest.schema.json beside it."""
    raw = read_json(path, "shader manifest")
    problem = shape_problem(raw, read_json(Path(path).parent / SCHEMA_NAME, "the manifest's schema"))
    if problem:
        raise HarnessError(problem)
    # Typed, since JSON writes 1.0 as 1 to a JavaScript reader: a float constant must
    # reach GLSL as a float literal in both runtimes (glsl_defines; glslDefines in the site).
    constants = {
        name: int(spec["value"]) if spec["type"] == "int" else float(spec["value"])
        for name, spec in _without_about(raw["constants"]).items()
    }
    bindings = {name: spec["type"] for name, spec in _without_about(raw["bindings"]).items()}
    sequence = {name: _param(SEQUENCE, name, spec) for name, spec in _without_about(raw["sequence_params"]).items()}
    declared_by = {name: "the sequence" for name in sequence}
    passes: dict[str, Pass] = {}
    for pass_name, spec in raw["passes"].items():
        params = {}
        for name, pspec in _without_about(spec["params"]).items():
            if name in declared_by:
                raise HarnessError(
                    f"manifest: parameter {name!r} is declared by both {declared_by[name]} "
                    f"and {pass_name}; names must be unique so that --set NAME is unambiguous"
                )
            declared_by[name] = pass_name
            params[name] = _param(pass_name, name, pspec)
        passes[pass_name] = _pass(pass_name, spec, raw, constants, bindings, Path(path).parent, params)
    passes = _linked(passes, sequence)
    display = raw["display_pass"]
    if display not in passes or passes[display].kind != "image" or len(passes[display].inputs) != 1:
        raise HarnessError("manifest: display_pass must name an image pass with one input")
    _check_define_names(constants, passes)
    data = {slot: d["file"] for slot, d in _without_about(raw["data"]).items()}
    return Manifest(Path(path), constants, passes, bindings, data, sequence, display)


def _check_define_names(constants: dict, passes: dict[str, Pass]) -> None:
    """Constants, option indices (MODE_CLASSIC) and option values (MODE) share the GLSL
    preprocessor's one namespace; two meanings for one name would compile silently wrong."""
    seen: dict[str, str] = {name: "a constant" for name in constants}
    seen[OUTPUT_DIVISOR_DEFINE] = "a pass's output divisor"
    seen[LINES_DIVISOR_DEFINE] = "the divisor of the march a pass's rows serve"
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
