"""A pass of the manifest, typed: its programs, slots, parameters and the rules that say
when it reads an input, when its output is a constant or one of its inputs, and how big
its output is. Built by manifest.load_manifest; read by the planner and the executors."""

from __future__ import annotations

from dataclasses import dataclass

from .errors import HarnessError
from .froxel_grid import atlas_size, grid_of
from .params import Param, holds, shown
from .shadow_rows import rows_size
from .sizes import reduced

OUTPUT_DIVISOR_DEFINE = "OUTPUT_DIVISOR"  # a pass with output_divisor gets its value as this #define
LINES_DIVISOR_DEFINE = "LINES_DIVISOR"  # a rows_of pass gets the divisor of the march whose lines it serves


@dataclass(frozen=True)
class Program:
    vertex: str
    fragment: str


@dataclass(frozen=True)
class ByRays:
    """An option of an output divisor's parameter that is no divisor of its own (the
    manifest's by_rays): on a given screen it stands for the first of `choices` whose grid
    of rays has at least `least_rays` of them, else the last (the march's resolution auto:
    half, or full on a screen too small for half). Its twin is chooseByRays in
    site/src/core/pass_graph.js."""

    param: str
    option: str
    least_rays: int
    choices: tuple[str, ...]

    def choice(self, screen: tuple[int, int], divisors: dict[str, int]) -> str:
        """The option `option` stands for on a screen of this size, `divisors` the output
        divisor's values (Pass.by_rays_choice)."""
        for choice in self.choices:
            width, height = reduced(screen, divisors[choice])
            if width * height >= self.least_rays:
                return choice
        return self.choices[-1]


@dataclass(frozen=True)
class OptionByRays:
    """An option of a parameter that stands for one of two of its others by the screen's
    size (the manifest's option_by_rays): the first of `choices` where the grid of rays at
    the output divisor's value `at` has at least `least_rays` of them (and there the
    divisor's by_rays option stands for `at`), else the second (the march's integration
    auto: epipolar at a third on a large screen, else spans). Its twin is chooseByRays in
    site/src/core/pass_graph.js."""

    param: str
    option: str
    least_rays: int
    at: str
    choices: tuple[str, str]

    def first_fits(self, screen: tuple[int, int], divisors: dict[str, int]) -> bool:
        """Whether the first choice is the one on a screen of this size."""
        width, height = reduced(screen, divisors[self.at])
        return width * height >= self.least_rays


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
    by_rays: ByRays | None = None  # output_divisor's by_rays, on the pass that owns its parameter
    option_by_rays: OptionByRays | None = None  # an option of another of its parameters chosen by the screen
    history: dict[str, str] | None = None  # input slot -> the slot whose previous frame it is
    held_view_history: bool = False  # its history is of the same view: carried only while camera and sun hold
    light_history: bool = False  # its history is of the same lights: carried only while sun and spot hold
    skip_when: tuple[dict, ...] = ()  # any of these parameter values: the output is skip_output
    skip_output: tuple[float, ...] = (0.0, 0.0, 0.0, 1.0)
    passes_constant: str | None = None  # an input whose constant value this pass passes on
    identity_when: dict | None = None  # {"input": slot, "constants": {slot: rgba}}: output = input
    black_when_black: str | None = None  # an input slot: black everywhere, this pass's output is black
    needs_light_on_screen: str | None = None  # a parameter holding the sun's projection: unusable, output black
    # other passes whose parameter values this one also reads: (pass, names or None for all)
    reads_params_of: tuple[tuple[str, tuple[str, ...] | None], ...] = ()
    shared_params: dict[str, Param] | None = None  # those parameters (filled in by load_manifest)
    input_with: dict[str, str] | None = None  # slot -> the slot that must be computed for it to be read
    input_divisors: dict[str, tuple[str, dict[str, int], dict | None]] | None = None  # slot -> output_divisor
    # of its producer and its only_when, for inputs made by reads_params_of (whose values this pass knows): rays
    sequence_params: dict[str, Param] | None = None  # the manifest's sequence_params (frame), which every pass reads
    reads_frame_when: dict[str, tuple[str, ...]] | None = None  # the values under which the output moves with
    # the frame number (jitter); None: always, {}: never. Read for reusing a froxel grid of an earlier frame.

    def reads_frame(self, params: dict) -> bool:
        when = self.reads_frame_when
        return when is None or (bool(when) and holds(when, params))

    slice_sweep: dict[str, str] | None = None  # main drawn once per slice of its grid, then a merge program
    # (the manifest's slice_sweep: uniform names of the slice, the carry atlas, even and odd, the merge role)
    grid: dict[str, str] | None = None  # role (width, height, slices, near, far) -> parameter: the output is that
    # froxel grid's atlas (froxel_grid.py), sized by those values, not by the image
    tiles_of: str | None = None  # the manifest's tiles_of: the output is the tiles' atlas of this input's map
    # (shadow_tiles.py), not sized by the image
    tiles_size: tuple[int, int] | None = None  # that atlas's size (from the map's, by load_manifest)
    rows_of: str | None = None  # the manifest's rows_of: the output is this input map's rows along the epipolar
    # slices of the lines of rows_lines_of's march (shadow_rows.py), sized by the map, the screen and the slices
    rows_lines_of: str | None = None
    rows_map_size: tuple[int, int] | None = None  # the map's size (its producer's fixed size, by load_manifest)
    rows_levels: int | None = None  # SHADOW_ROW_LEVELS
    lines_divisor: tuple[str, dict[str, int], dict | None] | None = None  # rows_lines_of's output_divisor and
    # its only_when (filled in by load_manifest)
    reference: str | None = None  # "module.function" of py_reference/reference/ that computes the output in
    # NumPy; None only for a geometry pass whose map is taken from GL (depth, shadow maps: rasterised only)

    def input_divisor(self, slot: str, params: dict) -> int | None:
        """How many times smaller than the output an input is, where this pass knows it."""
        if slot not in (self.input_divisors or {}):
            return None
        return _divisor(self.input_divisors[slot], params)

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
        name, values = self.output_divisor
        divisor = divisor_value(name, values, params)  # refused first: an option the screen chooses is chosen first
        if self.divisor_only_when and not holds(self.divisor_only_when, params):
            return 1  # e.g. a froxel grid, read at full resolution
        return divisor

    def by_rays_choice(self, screen: tuple[int, int]) -> str:
        """What its by_rays option stands for on a screen of this size."""
        return self.by_rays.choice(screen, self.output_divisor[1])

    def lines_divisor_of(self, params: dict) -> int:
        """A rows_of pass: the divisor of the march whose lines its rows follow."""
        return _divisor(self.lines_divisor, params)

    def output_size(self, params: dict, screen: tuple[int, int]) -> tuple[int, int]:
        """The output's size for a full-resolution screen of this size."""
        if self.rows_of is not None:
            divisor, gap = self.lines_divisor_of(params), params["epipolar_slice_gap"]
            return rows_size(screen, divisor, gap, self.rows_map_size, self.rows_levels)
        if self.grid is not None:
            return atlas_size(*grid_of(self.grid, params))
        if self.tiles_size is not None:
            return self.tiles_size
        return reduced(screen, self.divisor(params))

    def identity_by_values(self, values: dict) -> bool:
        """Whether these values (of every pass: names are unique) make the output its
        identity_when input, by the rule's `values`: any one of its conditions, each a
        {parameter: allowed values} that must all hold (e.g. the temporal pass under a
        froxel grid, or with its blend off)."""
        return any(holds(condition, values) for condition in (self.identity_when or {}).get("values", ()))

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
        if self.rows_of is not None:
            defines[LINES_DIVISOR_DEFINE] = self.lines_divisor_of(params)
        for slot in self.input_divisors or {}:
            defines[input_divisor_define(slot)] = self.input_divisor(slot, params)  # e.g. RAYS_DIVISOR 2
        return defines

    def needs(self, slot: str, params: dict) -> bool:
        """Whether this pass reads `slot` with these parameter values."""
        condition = (self.input_when or {}).get(slot)
        return condition is None or holds(condition, params)


def _divisor(divisor: tuple[str, dict[str, int], dict | None], params: dict) -> int:
    """Another pass's output divisor (param, value -> divisor, only_when) for these values:
    1 where its only_when does not hold (e.g. the march's under a froxel grid)."""
    name, values, only_when = divisor
    value = divisor_value(name, values, params)  # refused first, as Pass.divisor does
    return 1 if only_when and not holds(only_when, params) else value


def divisor_value(name: str, values: dict[str, int], params: dict) -> int:
    """The divisor that parameter `name`'s value names; a HarnessError for an option the
    screen chooses (resolution auto), which resolve_params replaces first (the message
    is outputDivisor's in site/src/core/manifest.js)."""
    value = params[name]
    if value not in values:
        raise HarnessError(f"parameter {name}: {shown(value)} names no divisor; the screen's size chooses one")
    return values[value]


def input_divisor_define(slot: str) -> str:
    """The #define of an input's divisor where its pass knows it (Pass.input_divisors)."""
    return f"{slot.upper()}_DIVISOR"
