"""What runs the passes: the GL executor (gl_passes.GLPasses) and the NumPy one
(reference.ReferencePasses) have this one interface, so that the frame loop, the
commands and the tests drive either. Images are float32 RGBA arrays, rows top-down."""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from .blue_noise import load_noise
from .manifest import Manifest
from .scene import Scene

Size = tuple[int, int]


class Executor(ABC):
    manifest: Manifest

    @abstractmethod
    def run_geometry(self, pass_name: str, scene: Scene, size: Size, params: dict) -> np.ndarray:
        """A geometry pass of the scene at `size` with these values."""

    @abstractmethod
    def run_image(self, pass_name: str, inputs: dict, params: dict, bindings=None, size: Size | None = None):
        """An image pass on its input images by slot (checked by image_pass.run_image_pass)."""

    def load_data(self, slot: str) -> np.ndarray:
        """A data slot's image, from its file beside the manifest (the blue noise)."""
        return load_noise(self.manifest.path.parent / self.manifest.data[slot])
