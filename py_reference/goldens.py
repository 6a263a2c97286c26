"""Golden images: each shipped scene rendered through every stage at a small size and
kept as float EXR under tests/golden/SCENE/STAGE.exr. `check` compares the current
render with them through OpenImageIO; only `update` (make update-goldens) writes them.

Thresholds, declared here once, are fractions of the expected image's peak value, since
the stages are HDR (a sun disc of 20 next to a sky of 0.01):
- a pixel fails when any channel is off by more than FAIL_THRESHOLD: 1e-3, a hundred
  times the float32 differences the passes show against their own float64 reference
  (about 1e-5 of peak), and a quarter of one 8-bit step;
- the comparison fails when more than FAIL_PERCENT of pixels fail: 0.1 %, as three.js's
  screenshot tests allow, room for a GL driver that rasterises a few silhouette pixels
  of tessellated shapes differently;
- and it fails at once when any pixel is off by more than HARD_FAIL: 0.1 of peak, which
  no rounding makes, only a changed shape or parameter.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

from . import frame_loop, pass_graph
from .errors import HarnessError
from .image_io import read_image, write_image
from .manifest import SEQUENCE
from .paths import GOLDEN_DIR, REPO_ROOT
from .scene_file import load_scene, scene_files

FAIL_THRESHOLD = 1e-3
FAIL_PERCENT = 0.1
HARD_FAIL = 0.1
GOLDEN_SIZE = (160, 90)
# Each run of the graph: its settings, and the golden name of each slot it keeps. The
# first keeps every slot it computes on the way to the graph's ends (the stages no pass
# reads), under the slot's own name, but the fixed-size shadow maps (1024^2), which are
# checked through the fog that reads them: a new pass of the default graph has a golden
# without a line here. Its settings add everything the composite can: the fog beside the
# rays. The second draws the fog through the froxel grid and keeps what differs (its
# atlases, and the fog and composite under other names); the third and the fourth the
# fog in spans and at epipolar samples (whose sun's shadow rows, holding 1e30 where no
# occluder is, are checked through the fog that reads them, as the tiles are). The march
# is at half resolution, so that the upsample is checked: the default (auto) chooses full
# on a screen this small.
GOLDEN_SETTINGS = {"method": "both", "integration": "per_pixel", "resolution": "half"}
GOLDEN_RUNS = (
    (GOLDEN_SETTINGS, None),
    (
        dict(GOLDEN_SETTINGS, integration="froxel"),
        {
            "froxel_scattering": "froxel_scattering",
            "froxel_integrated": "froxel_integrated",
            "volumetric": "volumetric_froxel",
            "composite": "composite_froxel",
        },
    ),
    (
        dict(GOLDEN_SETTINGS, integration="spans"),
        {"volumetric": "volumetric_spans", "composite": "composite_spans"},
    ),
    (
        dict(GOLDEN_SETTINGS, integration="epipolar", resolution="half"),
        {"volumetric": "volumetric_epipolar", "composite": "composite_epipolar"},
    ),
)


def ends(manifest) -> list[str]:
    """The stages no pass reads: rendering each of them computes every other stage."""
    read = {slot for p in manifest.passes.values() for slot in p.inputs}
    return [slot for slot in pass_graph.stages(manifest) if slot not in read]


def _run_values(manifest, settings: dict, stage: str) -> dict:
    """The run's settings that belong to a pass on the way to `stage` (or to the sequence)."""
    names = {p.name for p in pass_graph.passes_for(manifest, stage)}
    names |= {other for p in pass_graph.passes_for(manifest, stage) for other, _ in p.reads_params_of}
    return {k: v for k, v in settings.items() if manifest.param(k).pass_name in names | {SEQUENCE}}


def golden_runs(manifest) -> list[tuple[dict, dict[str, str]]]:
    """GOLDEN_RUNS with the first run's slots spelled out for this manifest."""
    out = []
    for settings, kept in GOLDEN_RUNS:
        if kept is None:
            kept = {}
            for stage in ends(manifest):
                values = _run_values(manifest, settings, stage)
                passes = pass_graph.passes_for(manifest, stage)
                params = pass_graph.resolve_params(
                    manifest, passes, values, from_scene_allowed=False, screen=GOLDEN_SIZE
                )
                for pass_ in pass_graph.passes_for(manifest, stage, params):
                    if pass_.size is None:
                        kept.update({slot: slot for slot in pass_.outputs})
        out.append((settings, kept))
    return out


def golden_stages(manifest) -> list[str]:
    """The names of a scene's goldens."""
    return [name for _, kept in golden_runs(manifest) for name in kept.values()]


FAILURE_DIR = REPO_ROOT / "tests" / "output" / "golden"


@dataclass(frozen=True)
class Comparison:
    fail_percent: float
    max_error: float  # fraction of peak
    rms_error: float  # fraction of peak
    peak: float

    @property
    def passed(self) -> bool:
        return self.fail_percent <= FAIL_PERCENT and self.max_error <= HARD_FAIL

    def __str__(self) -> str:
        return (
            f"{self.fail_percent:.3f}% of pixels over {FAIL_THRESHOLD:g} of peak "
            f"(limit {FAIL_PERCENT}%), max error {self.max_error:.3g} of peak "
            f"(limit {HARD_FAIL}), rms {self.rms_error:.3g}, peak {self.peak:.4g}"
        )


def _buf(image: np.ndarray) -> oiio.ImageBuf:
    buf = oiio.ImageBuf(oiio.ImageSpec(image.shape[1], image.shape[0], image.shape[2], oiio.FLOAT))
    buf.set_pixels(oiio.ROI(), np.ascontiguousarray(image, dtype=np.float32))
    return buf


def compare(actual: np.ndarray, expected: np.ndarray) -> Comparison:
    """OpenImageIO's compare of two images, both scaled by the expected image's peak."""
    if actual.shape != expected.shape:
        raise HarnessError(f"image sizes differ: {actual.shape[1::-1]} vs {expected.shape[1::-1]}")
    peak = float(np.abs(expected[..., :3]).max())
    if peak == 0:
        raise HarnessError("the expected image is black; a golden image must show something")
    scale = 1.0 / peak
    result = oiio.ImageBufAlgo.compare(_buf(actual * scale), _buf(expected * scale), FAIL_THRESHOLD, FAIL_THRESHOLD)
    pixels = actual.shape[0] * actual.shape[1]
    return Comparison(100.0 * result.nfail / pixels, result.maxerror, result.rms_error, peak)


def golden_path(scene_stem: str, stage: str) -> Path:
    return GOLDEN_DIR / scene_stem / f"{stage}.exr"


def render_stages(executor, scene_file: Path) -> dict[str, np.ndarray]:
    """Every golden of a scene at the golden size, by name, from one run of the graph per
    GOLDEN_RUNS entry (each rendering the graph's ends)."""
    scene = load_scene(scene_file)
    manifest = executor.manifest
    out = {}
    for settings, kept in golden_runs(manifest):
        slots = {}
        for stage in ends(manifest):
            slots.update(
                frame_loop.render_slots(executor, scene, GOLDEN_SIZE, stage, _run_values(manifest, settings, stage))
            )
        out.update({name: slots[slot] for slot, name in kept.items()})
    return out


def write_failure(name: str, actual: np.ndarray, expected: np.ndarray) -> Path:
    """actual, expected and |difference| as EXR, and as PNG to look at."""
    from .reference.display import display

    folder = FAILURE_DIR / name
    folder.mkdir(parents=True, exist_ok=True)
    diff = np.abs(actual - expected)
    diff[..., 3] = 1.0
    for label, image in (("actual", actual), ("expected", expected), ("diff", diff)):
        write_image(folder / f"{label}.exr", image)
        write_image(folder / f"{label}.png", display(image, {"display_exposure": 0.0, "tonemap": "aces"}))
    return folder


def _gl():
    from .gl_context import create_context
    from .gl_passes import GLPasses

    return create_context(), GLPasses


def check(shaders_dir: Path, only: list[str] | None = None) -> list[str]:
    """Names of the goldens that differ; artifacts for each go under tests/output/golden."""
    ctx, GLPasses = _gl()
    executor = GLPasses(ctx, shaders_dir)
    failures = []
    for file in scene_files(only):
        for stage, image in render_stages(executor, file).items():
            path = golden_path(file.stem, stage)
            name = f"{file.stem}/{stage}"
            if not path.is_file():
                print(f"{name}: no golden image at {path}; run `make update-goldens`")
                failures.append(name)
                continue
            expected = read_image(path)
            result = compare(image, expected)
            print(f"{name}: {'ok' if result.passed else 'DIFFERS'}: {result}")
            if not result.passed:
                print(f"  actual, expected, diff in {write_failure(name, image, expected)}")
                failures.append(name)
    return failures


def update(shaders_dir: Path, only: list[str] | None = None) -> None:
    """Render and write every golden, saying for each what changed."""
    ctx, GLPasses = _gl()
    executor = GLPasses(ctx, shaders_dir)
    for file in scene_files(only):
        for stage, image in render_stages(executor, file).items():
            if float(np.abs(image[..., :3]).max()) == float(np.abs(image[..., :3]).min()):
                raise HarnessError(f"{file.stem}/{stage} renders a constant image; refusing to keep it as golden")
            path = golden_path(file.stem, stage)
            old = read_image(path) if path.is_file() else None
            if old is not None and old.shape != image.shape:
                state = (
                    f"replaced: size changed from {old.shape[1]}x{old.shape[0]} to {image.shape[1]}x{image.shape[0]}"
                )
            elif old is not None:
                result = compare(image, old)
                if result.max_error == 0:
                    # Not rewritten: a fresh file differs in its header (time stamp), and a
                    # diff that lists untouched goldens hides the ones that changed.
                    print(f"{file.stem}/{stage}: unchanged, kept: {result}")
                    continue
                state = f"replaced: {result}"
            else:
                state = "new"
            path.parent.mkdir(parents=True, exist_ok=True)
            write_image(path, image)
            print(f"{file.stem}/{stage}: {state}")
