"""What one benchmark case is: a method at one quality setting, the GPU steps of a frame,
and the look its error is measured against."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from .gpu_chain import GpuChain, PassStep, Step


@dataclass
class Case:
    family: str  # "screen" or "march"
    method: str  # e.g. "classic (GPU Gems)", "project: invariant"
    setting: str  # e.g. "64 taps, full, bilinear"
    taps_per_pixel: float  # texture taps (or march steps) per full-resolution pixel
    build: Callable[[GpuChain, int], list[Step | PassStep]]  # the timed steps of frame i; the last writes the image
    look: str  # key of the converged reference this case converges to
    frames: int = 1  # > 1: temporal accumulation, error after this many frames, time of the last
    extra: dict = field(default_factory=dict)  # settings recorded with the result
    values: dict | None = None  # the pass graph's values a case of the product's passes draws (None: a peer's)
