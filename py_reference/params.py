"""A shader parameter as the manifest declares it (type, default, range, step, unit,
meaning) and what every runtime does with one: check a value, parse it from text, write
it in a message, hand it to a uniform or a #define. The twin of site/src/core/params.js.
Nothing here repeats a value from the manifest."""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import HarnessError

SCALAR_TYPES = {"float", "int"}
VECTOR_SIZES = {"vec2": 2, "vec3": 3}
PARAM_TYPES = SCALAR_TYPES | set(VECTOR_SIZES) | {"enum"}
SEQUENCE = "sequence"  # the pass_name of sequence_params: parameters of the frame sequence, read by every pass
# How a number is written on the command line and in the site's address and fields
# (NUMBER_TEXT in site/src/core/manifest.js): decimal, with an optional exponent.
NUMBER_TEXT = re.compile(r"^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$")


def holds(condition: dict, values: dict) -> bool:
    """Whether a condition on parameter values holds: every parameter it names has one of
    the values it allows ({param: (allowed, ...)}; the empty condition holds). The one
    reading of input_when, only_when, reads_frame_when and identity_when's values (holds
    in site/src/core/params.js)."""
    return all(values.get(name) in allowed for name, allowed in condition.items())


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
