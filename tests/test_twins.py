"""The site's core and the harness are twins in shape: each module of site/src/core/ has a
Python module of the same name in py_reference/, and their public names are the same
(snake_case there, camelCase here; a Python class's public methods count, since the JS
core writes free functions over the parsed manifest where Python has typed classes).
Every name one twin has and the other lacks is declared below with the reason; the test
fails on an undeclared difference, and on a declared one that is no longer a difference."""

from __future__ import annotations

import ast
import re

import pytest

from py_reference.paths import REPO_ROOT

CORE = REPO_ROOT / "site" / "src" / "core"
PY = REPO_ROOT / "py_reference"
# Python modules whose classes' methods are a JS twin's free functions.
CLASSES_FROM = {"manifest": ("manifest", "pass_spec")}

DECLARED = {
    "frames": {
        "js": {"readsFrame": "Python's Pass.reads_frame (pass_spec.py): the JS reads raw passes"},
    },
    "shadow_tiles": {
        "python": {
            "levelOffsets": "where each level starts, for the reference that reads the atlas; the site only sizes it",
        },
        "js": {
            "tilesOutputSize": "the atlas of a tiles_of pass; Python's loader fills Pass.tiles_size with it",
        },
    },
    "shadow_rows": {
        "python": {
            "rowSamples": "a row's columns, for the reference that reads the rows; the site only sizes them",
            "pairTexels": "as rowSamples",
            "levelNodes": "as rowSamples",
            "levelOffset": "as rowSamples",
            "checkLevels": "the Python loader's check of SHADOW_ROW_LEVELS",
        },
        "js": {
            "epipolarLayout": "Python's layout in py_reference/epipolar_layout.py (the reference's lines read it too)",
            "rowsOutputSize": "the rows of a rows_of pass; Python's Pass.output_size calls rows_size",
        },
    },
    "froxel_grid": {
        "python": {
            "GRID_ROLES": "the roles the Python loader checks a grid's parameters against",
            "SIZE_ROLES": "the grid's integer roles, for the loader's check",
            "checkGrid": "raises; its JS twin gridProblem returns the same message (test_site_froxel_grid)",
            "fitMessage": "the part of check_grid's message that says which grids fit",
        },
        "js": {
            "gridProblem": "check_grid's message, returned rather than raised",
            "boundaryDepth": "reference/lib/froxel_grid.py boundary_depth: in Python it is the reference's",
        },
    },
    "glsl_include": {
        "python": {
            "ANY_INCLUDE": "the resolver's patterns, module constants in Python, local in JS",
            "INCLUDE_LINE": "as ANY_INCLUDE",
            "VERSION_LINE": "as ANY_INCLUDE",
            "FlatSource": "the flattened source's class; JS returns a plain {text, lineMap}",
            "origin": "FlatSource.origin; JS's free function originOf",
            "preludeLines": "the prelude's lines for a dialect; JS keeps them in DIALECT_HEADERS",
        },
        "js": {
            "ShaderSourceError": "JS's error class; Python raises HarnessError",
            "originOf": "FlatSource.origin in Python",
        },
    },
    "manifest": {
        "python": {
            "Manifest": "the typed manifest; JS reads the loaded JSON",
            "Pass": "the typed pass (pass_spec.py); JS reads the loaded JSON",
            "Program": "a pass's program's files, typed",
            "ByRays": "an output divisor's by_rays rule, typed; JS reads the loaded JSON",
            "choice": "ByRays.choice; JS chooseByRays (core/pass_graph.js) works it out",
            "byRaysChoice": "Pass.by_rays_choice; JS chooseByRays (core/pass_graph.js) works it out",
            "OptionByRays": "a pass's option_by_rays rule, typed; JS reads the loaded JSON",
            "firstFits": "OptionByRays.first_fits; JS chooseByRays (core/pass_graph.js) works it out",
            "divisorValue": "the divisor a value names, or the error for one the screen chooses: in outputDivisor",
            "SCHEMA_NAME": "the schema's file beside the manifest; the site bundles it by its path",
            "OUTPUT_DIVISOR_DEFINE": "written as a literal in optionDefines",
            "LINES_DIVISOR_DEFINE": "written as a literal in optionDefines",
            "linesDivisorOf": "Pass.lines_divisor_of; JS takes outputDivisor of the rows_of pass's lines_of",
            "allParams": "Pass.all_params; JS passParams",
            "divisor": "Pass.divisor; JS outputDivisor",
            "fixedSize": "Manifest.fixed_size; JS outputSize (core/pass_graph.js) reads the size constant",
            "getPass": "a checked lookup; JS indexes manifest.passes",
            "identityByValues": "Pass.identity_by_values; JS identityInput (core/frames.js) holds both rules",
            "inputDivisor": "Pass.input_divisor; JS optionDefines works it out",
            "inputDivisorDefine": "the #define's name; written inline in optionDefines",
            "needs": "Pass.needs; JS needs in core/pass_graph.js",
            "outputSize": "Pass.output_size; JS outputSize in core/pass_graph.js",
            "params": "Manifest.params; JS paramsByName",
            "readsFrame": "Pass.reads_frame; JS readsFrame in core/frames.js",
            "skipped": "Pass.skipped; JS skipped in core/pass_graph.js",
        },
        "js": {
            "outputDivisor": "Pass.divisor in Python",
            "paramsByName": "Manifest.params in Python",
            "passParams": "Pass.all_params in Python",
        },
    },
    "manifest_shape": {
        "js": {"checkedManifest": "Python's load_manifest (manifest.py) checks the shape and loads, as one call"},
    },
    "params": {
        "python": {
            "PARAM_TYPES": "the types the Python loader knows; the schema says them to both",
            "SCALAR_TYPES": "as PARAM_TYPES",
            "Param": "the typed parameter; JS reads the loaded JSON",
            "defaultDefine": "Param.default_define; written inline in glslDefines",
            "defineNames": "Param.define_names; written inline in glslDefines",
            "optionDefine": "Param.option_define; written inline in optionDefines",
        },
        "js": {"format": "a value as the address writes it; the harness takes text from its command line only"},
    },
    "pass_graph": {
        "python": {
            "passesFor": "the passes a stage reads, for resolving their values; the site keeps one flat set of values",
            "resolveParams": "each pass's values from the command line's overrides; the site's controls hold them",
        },
        "js": {
            "freeSize": "_free_size in image_pass.py (its size checks); the site sizes targets itself",
            "lightUnusable": "inline in Python's plan (own_constant)",
            "needs": "Pass.needs in Python",
            "outputSize": "Pass.output_size in Python",
            "skipped": "Pass.skipped in Python",
            "waitsOn": "Pass.input_with, read inline in Python",
        },
    },
}


def camel(name: str) -> str:
    if name.isupper():
        return name
    first, *rest = name.split("_")
    return first + "".join(part.title() for part in rest)


def python_names(module: str) -> set[str]:
    names = set()
    for source in CLASSES_FROM.get(module, (module,)):
        for node in ast.parse((PY / f"{source}.py").read_text()).body:
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                names.add(node.name)
            if isinstance(node, ast.ClassDef):
                names |= {m.name for m in node.body if isinstance(m, ast.FunctionDef)}
            if isinstance(node, ast.Assign):
                names |= {t.id for t in node.targets if isinstance(t, ast.Name) and t.id != "__all__"}
    return {camel(n) for n in names if not n.startswith("_")}


def js_names(module: str) -> set[str]:
    text = (CORE / f"{module}.js").read_text()
    return set(re.findall(r"^export (?:async )?(?:function|const|class|let) ([A-Za-z_$][\w$]*)", text, re.M))


def core_modules() -> list[str]:
    return sorted(p.stem for p in CORE.glob("*.js"))


def test_every_core_module_has_a_python_twin():
    assert core_modules() == sorted(DECLARED), "a core module without an entry here (or an entry without its module)"
    for module in core_modules():
        assert (PY / f"{module}.py").is_file(), f"site/src/core/{module}.js has no py_reference/{module}.py"


@pytest.mark.parametrize("module", core_modules())
def test_twins_have_the_same_names_but_those_declared(module):
    python, js = python_names(module), js_names(module)
    declared = DECLARED[module]
    assert js, f"found no exports in {module}.js"  # the walk sees what is there
    assert python - js == set(declared.get("python", {})), f"{module}: names only in the Python"
    assert js - python == set(declared.get("js", {})), f"{module}: names only in the JavaScript"
