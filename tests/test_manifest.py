"""The manifest is well formed, and bad manifests or values are refused clearly."""

from __future__ import annotations

import json
import shutil

import pytest

from py_reference.errors import HarnessError
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")


def test_the_issue_passes_and_parameters_are_declared():
    assert {"occlusion", "radial_blur", "composite"} <= set(MANIFEST.passes)
    blur = MANIFEST.passes["radial_blur"]
    assert {"density", "weight", "decay", "exposure", "samples", "light_uv", "mode"} <= set(blur.params)
    assert blur.inputs == ("occlusion",)
    assert blur.params["mode"].default == "invariant"
    assert MANIFEST.constants["REFERENCE_SAMPLES"] == 64


@pytest.mark.parametrize("param", list(MANIFEST.params.values()), ids=lambda p: p.name)
def test_every_parameter_is_complete(param):
    assert param.meaning and param.unit is not None
    assert param.check(param.default) == param.default
    if param.type != "enum":
        assert param.min < param.max and param.step > 0


def test_enum_options_become_glsl_defines():
    defines = MANIFEST.glsl_defines()
    assert defines["MODE_CLASSIC"] == 0 and defines["MODE_INVARIANT"] == 1
    assert defines["TONEMAP_ACES"] == MANIFEST.params["tonemap"].options.index("aces")


@pytest.mark.parametrize(
    "name, text, message",
    [
        ("samples", "0", "outside its range"),
        ("samples", "1.5", "not an integer"),
        ("density", "nan", "not a number"),  # no "nan" or "inf" in NUMBER_TEXT
        ("density", "1e400", "not finite"),
        ("light_uv", "0.5", "needs 2"),
        ("light_uv", "0.5,x", "needs 2 comma-separated numbers"),
        ("mode", "fast", "not one of classic, invariant"),
    ],
)
def test_bad_values_are_refused(name, text, message):
    with pytest.raises(HarnessError, match=message):
        MANIFEST.params[name].parse(text)


def test_light_uv_may_lie_outside_the_screen():
    assert MANIFEST.params["light_uv"].parse("-1.5,2.25") == [-1.5, 2.25]


def edited(tmp_path, edit):
    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    path = tmp_path / "shaders" / "manifest.json"
    raw = json.loads(path.read_text())
    edit(raw)
    path.write_text(json.dumps(raw))
    return path


def test_more_tile_levels_than_the_shadow_map_has_is_one_message(tmp_path):
    """Levels past the one a single tile across would tile nothing (shadow_tiles.py)."""

    def edit(raw):
        raw["constants"]["SHADOW_TILE_LEVELS"]["value"] = 11

    with pytest.raises(HarnessError, match="SHADOW_TILE_LEVELS is 11: a map of 1024x1024 texels has levels 1 to 10"):
        load_manifest(edited(tmp_path, edit))


@pytest.mark.parametrize(
    "read, message",
    [
        ({"pass": "volumetric", "params": ["sigma_t"]}, "names parameters pass volumetric does not have"),
        ({"pass": "froxel_scatter"}, "reads_params_of names no pass with parameters of its own"),
        ({"pass": "radial_blur", "params": ["decay"]}, "reads_params_of reads one parameter twice"),
    ],
    ids=["a parameter the pass lacks", "a pass that reads another's", "one parameter twice"],
)
def test_a_bad_reads_params_of_is_one_message(tmp_path, read, message):
    """The composite reads the blur's values and the fog's extinction (reads_params_of,
    a list); each way of naming them wrongly gets its own message."""

    def edit(raw):
        raw["passes"]["composite"]["reads_params_of"].append(read)

    with pytest.raises(HarnessError, match=message):
        load_manifest(edited(tmp_path, edit))


@pytest.mark.parametrize("other", ["nothing", "scene", "march_depth"], ids=["no pass", "no divisor", "itself an as"])
def test_an_output_divisor_as_another_pass_must_name_one_with_its_own(tmp_path, other):
    """march_depth's size is the march's (output_divisor {"as": "volumetric"}): declared
    once; one that names no pass, a pass without a divisor or another "as" is refused."""
    march, depth = MANIFEST.get_pass("volumetric"), MANIFEST.get_pass("march_depth")
    assert depth.output_divisor == march.output_divisor and depth.divisor_only_when == march.divisor_only_when

    def edit(raw):
        raw["passes"]["volumetric_upsample"]["output_divisor"] = {"as": other}

    message = f"output_divisor as '{other}' names no pass with an output divisor of its own"
    with pytest.raises(HarnessError, match=message):
        load_manifest(edited(tmp_path, edit))


def test_the_composite_reads_the_fogs_extinction_alone():
    """Of the fog's parameters the composite reads sigma_s and sigma_a (to dim what lies
    behind per channel), not its options, which would recompile it with every fog change."""
    fog = set(MANIFEST.passes["volumetric"].params)
    assert set(MANIFEST.passes["composite"].all_params) & fog == {"sigma_s", "sigma_a"}


def test_duplicate_parameter_name_is_refused(tmp_path):
    def edit(raw):
        raw["passes"]["composite"]["params"]["decay"] = raw["passes"]["radial_blur"]["params"]["decay"]

    with pytest.raises(HarnessError, match="declared by both radial_blur and composite"):
        load_manifest(edited(tmp_path, edit))


def test_default_outside_range_is_refused(tmp_path):
    def edit(raw):
        raw["passes"]["radial_blur"]["params"]["decay"]["default"] = 1.5

    with pytest.raises(HarnessError, match="default of parameter decay"):
        load_manifest(edited(tmp_path, edit))


def test_missing_shader_file_is_refused(tmp_path):
    def edit(raw):
        raw["passes"]["composite"]["programs"]["main"]["fragment"] = "nope.frag"

    with pytest.raises(HarnessError, match="no shader file nope.frag"):
        load_manifest(edited(tmp_path, edit))


def test_options_are_compiled_in_as_defines():
    """An enum's value and a divisor reach GLSL as #defines (Pass.option_defines)."""
    blur = MANIFEST.passes["radial_blur"]
    values = dict(MANIFEST.defaults("radial_blur"), mode="classic", rays_resolution="quarter")
    defines = blur.option_defines(values)
    assert defines["MODE"] == MANIFEST.glsl_defines()["MODE_CLASSIC"]
    assert defines["OUTPUT_DIVISOR"] == blur.divisor(values) == 4


def test_a_define_with_two_meanings_is_refused(tmp_path):
    import json
    import shutil

    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    path = tmp_path / "shaders" / "manifest.json"
    raw = json.loads(path.read_text())
    raw["constants"]["MODE"] = {"type": "int", "value": 1, "meaning": "clashes with radial_blur's option mode"}
    path.write_text(json.dumps(raw))
    with pytest.raises(HarnessError, match="define MODE would be both a constant and the value of mode"):
        load_manifest(path)


@pytest.mark.parametrize("spec", [{"value": 1.0}, {"type": "int", "value": 0.5}, {"type": "double", "value": 1.0}])
def test_a_constant_needs_its_type(tmp_path, spec):
    """JSON gives the site 1.0 as 1, GLSL's int: a constant says which it is."""
    import json
    import shutil

    shutil.copytree(SHADERS_DIR, tmp_path / "shaders")
    path = tmp_path / "shaders" / "manifest.json"
    raw = json.loads(path.read_text())
    raw["constants"]["SOME_CONSTANT"] = dict(spec, meaning="a test")
    path.write_text(json.dumps(raw))
    with pytest.raises(HarnessError, match="manifest: constants/SOME_CONSTANT(/type|/value)?: "):
        load_manifest(path)


def test_planner_rules_name_what_the_pass_has(tmp_path):
    """The rules the planners read from the manifest (no pass name in a planner) must name
    an input slot and a vec2 parameter of their own pass."""
    manifest = load_manifest(SHADERS_DIR / "manifest.json")
    blur = manifest.passes["radial_blur"]
    assert (blur.black_when_black, blur.needs_light_on_screen) == ("occlusion", "light_uv")

    def bad_input(raw):
        raw["passes"]["radial_blur"]["black_when_black"]["input"] = "scene"

    def bad_param(raw):
        raw["passes"]["radial_blur"]["needs_light_on_screen"]["param"] = "decay"

    with pytest.raises(HarnessError, match="black_when_black names 'scene', not an input"):
        load_manifest(edited(tmp_path / "input", bad_input))
    with pytest.raises(HarnessError, match="needs_light_on_screen names 'decay', not a vec2 parameter"):
        load_manifest(edited(tmp_path / "param", bad_param))


def test_every_pass_has_a_reference():
    """The manifest names each pass's NumPy reference (`reference`), and it is a function
    of py_reference/reference/ of its kind's one signature; the rasterised depth and
    shadow maps are the one exception (the passes that read them take GL's, and the
    ground truth ray-casts instead)."""
    import inspect

    from py_reference.reference import reference_of

    rasterised_only = set()
    for name, pass_ in MANIFEST.passes.items():
        function = reference_of(MANIFEST, pass_)
        if function is None:
            rasterised_only.add(name)
            continue
        arity = 5 if pass_.kind == "image" else 3  # (manifest, pass, inputs, values, bindings); (scene, size, values)
        assert len(inspect.signature(function).parameters) == arity, f"{name}: {pass_.reference}"
    assert rasterised_only == {"depth", "sun_shadow", "spot_shadow"}


def test_a_reference_that_is_not_there_is_refused(tmp_path):
    from py_reference.reference import reference_of

    def missing(raw):
        raw["passes"]["display"]["reference"] = "display.no_such_function"

    broken = load_manifest(edited(tmp_path / "missing", missing))
    with pytest.raises(HarnessError, match="is not a function of py_reference/reference/"):
        reference_of(broken, broken.get_pass("display"))

    def none(raw):
        del raw["passes"]["display"]["reference"]

    with pytest.raises(HarnessError, match="manifest: passes/display: 'reference' is a required property"):
        load_manifest(edited(tmp_path / "none", none))


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda raw: raw["passes"]["composite"].update(idenity_when={}), "passes/composite: Additional properties"),
        (lambda raw: raw["passes"]["radial_blur"]["params"]["decay"].pop("unit"), "decay: 'unit' is a required"),
        (lambda raw: raw["passes"]["scene"].update(kind="compute"), "passes/scene/kind: 'compute' is not one of"),
        (lambda raw: raw["passes"]["radial_blur"]["params"]["mode"].pop("options"), "'options' is a required"),
        (lambda raw: raw["passes"]["volumetric"]["params"]["steps"].update(step=0), "steps/step: 0 is less than"),
    ],
    ids=["a misspelt rule", "a parameter without its unit", "an unknown kind", "an enum without options", "step 0"],
)
def test_the_schema_refuses_a_bad_shape_with_one_message(tmp_path, edit, message):
    """shaders/manifest.schema.json says the file's shape; the loader gives its first
    complaint, at its place in the file."""
    with pytest.raises(HarnessError, match=message):
        load_manifest(edited(tmp_path, edit))
