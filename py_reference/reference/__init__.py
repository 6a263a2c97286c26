"""NumPy reference of every pass, float64 and vectorised. Each image pass's reference
takes the same input images as its shader, so a comparison tests the pass's own
arithmetic; the geometry passes ray-cast the analytic primitives."""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import HarnessError
from ..manifest import Manifest, Pass, load_manifest
from ..paths import SHADERS_DIR
from ..scene import Scene
from . import froxel
from .composite import composite
from .display import display
from .occlusion import occlusion
from .radial_blur import radial_blur
from .scene import scene_colour
from .temporal import temporal
from .volumetric import upsample, volumetric
from ..blue_noise import load_noise


# One entry per image pass, one signature: (manifest, pass, inputs by slot, values,
# bindings) -> RGBA image. The geometry passes' references ray-cast a scene instead.
ImageReference = Callable[[Manifest, Pass, dict, dict, "dict | None"], np.ndarray]

IMAGE_REFERENCES: dict[str, ImageReference] = {
    "radial_blur": lambda m, p, i, v, b: radial_blur(
        i["occlusion"], v, m.constants["REFERENCE_SAMPLES"], p.divisor(v), m.constants["GOLDEN_RATIO_FRACTION"]),
    "froxel_scatter": lambda m, p, i, v, b: froxel.scatter(p.grid, i, v, b, m.constants),
    "froxel_integrate": lambda m, p, i, v, b: froxel.integrate(p.grid, i, v, b, m.constants),
    "volumetric": lambda m, p, i, v, b: froxel.lookup(m.producer_of("froxel_integrated").grid, i, v, b, p.divisor(v))
    if v["integration"] == "froxel" else volumetric(i, v, b, m.constants, p.divisor(v)),
    "volumetric_upsample": lambda m, p, i, v, b: upsample(i["volumetric_raw"], i["depth"], v, m.constants),
    "temporal": lambda m, p, i, v, b: temporal(i["volumetric_frame"], i["history"], i["depth"], v, b),
    "composite": lambda m, p, i, v, b: composite(
        i["scene"], i["rays"], i["volumetric"], i.get("depth"), i.get("occlusion"), i.get("composite_history"), v,
        m.constants, p.input_divisor("rays", v)),
    "display": lambda m, p, i, v, b: display(i["image"], v),
}
GEOMETRY_REFERENCES = {"occlusion": occlusion, "scene": scene_colour}
# Rasterised depth and shadow maps: the references of the passes that read them take the
# harness's own maps as inputs, and the ground truth ray-casts instead.
NOT_RASTERISED = ("depth", "sun_shadow", "spot_shadow")


class ReferencePasses:
    """The NumPy executor of the pass graph, twin of gl_passes.GLPasses."""

    def __init__(self, shaders_dir: Path = SHADERS_DIR):
        self.manifest: Manifest = load_manifest(Path(shaders_dir) / "manifest.json")

    def run_geometry(self, pass_name: str, scene: Scene, size: tuple[int, int], params: dict) -> np.ndarray:
        if pass_name in NOT_RASTERISED:
            raise HarnessError(
                f"the NumPy reference does not rasterise {pass_name}; its passes take it from GL "
                "(run without --reference for the volumetric stages)"
            )
        return GEOMETRY_REFERENCES[pass_name](scene, size, params)

    def load_data(self, slot: str) -> np.ndarray:
        return load_noise(self.manifest.path.parent / self.manifest.data[slot])

    def run_image(self, pass_name: str, inputs: dict[str, np.ndarray], params: dict, bindings: dict | None = None,
                  size: tuple[int, int] | None = None) -> np.ndarray:
        return IMAGE_REFERENCES[pass_name](self.manifest, self.manifest.get_pass(pass_name), inputs, params, bindings)
