"""NumPy reference of every pass, float64 and vectorised. Each image pass's reference
takes the same input images as its shader, so a comparison tests the pass's own
arithmetic; the geometry passes ray-cast the analytic primitives."""

from __future__ import annotations

import importlib
import importlib.util
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import HarnessError
from ..executor import Executor
from ..manifest import Manifest, Pass, load_manifest
from ..paths import SHADERS_DIR
from ..scene import Scene


def reference_of(manifest: Manifest, pass_: Pass) -> Callable | None:
    """The function the manifest's `reference` names for a pass ("module.function" of this
    package), or None for a geometry pass that is rasterised only. An image pass's has one
    signature, (manifest, pass, inputs by slot, values, bindings) -> RGBA image; a
    geometry pass's ray-casts the scene: (scene, size, values) -> RGBA image."""
    if pass_.reference is None:
        return None
    module, name = pass_.reference.split(".")
    found = importlib.util.find_spec(f"{__package__}.{module}")
    function = getattr(importlib.import_module(f"{__package__}.{module}"), name, None) if found else None
    if not callable(function):
        raise HarnessError(
            f"pass {pass_.name}: its reference {pass_.reference} is not a function of py_reference/reference/"
        )
    return function


class ReferencePasses(Executor):
    """The NumPy executor of the pass graph, twin of gl_passes.GLPasses."""

    def __init__(self, shaders_dir: Path = SHADERS_DIR):
        self.manifest: Manifest = load_manifest(Path(shaders_dir) / "manifest.json")

    def run_geometry(self, pass_name: str, scene: Scene, size: tuple[int, int], params: dict) -> np.ndarray:
        reference = reference_of(self.manifest, self.manifest.get_pass(pass_name))
        if reference is None:
            raise HarnessError(
                f"the NumPy reference does not rasterise {pass_name}; its passes take it from GL "
                "(run without --reference for the volumetric stages)"
            )
        return reference(scene, size, params)

    def run_image(self, pass_name: str, inputs: dict, params: dict, bindings=None, size=None) -> np.ndarray:
        pass_ = self.manifest.get_pass(pass_name)
        return reference_of(self.manifest, pass_)(self.manifest, pass_, inputs, params, bindings)
