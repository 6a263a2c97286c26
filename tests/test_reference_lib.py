"""py_reference/reference/lib/ mirrors shaders/lib/: each GLSL chunk has a NumPy twin of
the same name, one file each, that says which chunk it is the twin of, and no twin is
left over from a chunk that is gone. The twins that still live inside a pass's
reference are listed below with where they are: a chunk added to that list is a chunk
without a file of its own, which the list makes visible rather than allowed silently."""

from __future__ import annotations

import importlib

from py_reference.paths import REPO_ROOT, SHADERS_DIR

LIB = REPO_ROOT / "py_reference" / "reference" / "lib"

# Chunks whose NumPy twin is part of a pass's reference, entangled with it: the radial
# blur's tap layout (one function gives every chunk's taps) and the polar integral's plan.
INSIDE_A_PASS_REFERENCE = {
    "radial_blur_rays": "reference/radial_blur.py (first_offset, rays_at)",
    "radial_blur_sum": "reference/radial_blur.py (tap_layout, rays_at)",
    "radial_blur_graded_sum": "reference/radial_blur.py (_graded_taps, _graded_tau, tap_layout)",
    "radial_blur_values": "reference/radial_blur.py (tap_weight_and_decay, taps_to_take, cutoff_s)",
    "polar_grid": "reference/polar_integral.py (moment_weight, plan)",
    "shadow_tiles": "py_reference/shadow_tiles.py (level_size, level_offsets): the layout, which also sizes the atlas",
}


def chunks() -> set[str]:
    return {p.stem for p in (SHADERS_DIR / "lib").glob("*.glsl")}


def twins() -> set[str]:
    return {p.stem for p in LIB.glob("*.py") if p.stem != "__init__"}


def test_every_chunk_has_its_twin():
    missing = chunks() - twins() - set(INSIDE_A_PASS_REFERENCE)
    assert not missing, f"shaders/lib chunks with no NumPy twin in reference/lib/: {sorted(missing)}"


def test_no_twin_without_its_chunk():
    assert twins() <= chunks(), f"twins of no chunk: {sorted(twins() - chunks())}"
    assert set(INSIDE_A_PASS_REFERENCE) <= chunks() - twins(), "a listed chunk has its own file now: unlist it"


def test_each_twin_names_its_chunk_and_defines_a_function_of_its_name():
    for name in sorted(twins()):
        module = importlib.import_module(f"py_reference.reference.lib.{name}")
        assert f"shaders/lib/{name}.glsl" in (module.__doc__ or ""), f"{name}.py does not say what it is a twin of"
        assert callable(getattr(module, name, None)) or any(
            callable(v) and getattr(v, "__module__", None) == module.__name__ for v in vars(module).values()
        ), f"{name}.py defines no function"
