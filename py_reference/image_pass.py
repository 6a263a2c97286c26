"""One image pass on given images: the slots and sizes checked against the manifest,
inputs its values do not read filled with black (an absent history with "no frames"),
then drawn by an executor (GL or NumPy). Shared by `pass` on the command line and by the
frame loop (frame_loop.py)."""

from __future__ import annotations

import numpy as np

from .errors import HarnessError
from .froxel_grid import check_grid
from .manifest import Manifest
from .pass_graph import choose_by_rays
from .scene import Scene
from .shadow_rows import rows_problem
from .sizes import ceil_div, reduced


def _divided(manifest: Manifest, slot: str, width: int, height: int) -> list[tuple[int, tuple[int, int]]]:
    """(divisor, size) pairs a reduced-resolution slot may have next to full-size inputs
    (none for other slots)."""
    for producer in manifest.passes.values():
        if slot in producer.outputs and producer.output_divisor:
            return [(d, reduced((width, height), d)) for d in producer.output_divisor[1].values()]
    return []


def _free_size(manifest: Manifest, slot: str) -> bool:
    """Inputs of their own size: shadow maps, data textures, reduced-resolution results,
    froxel grids (and their histories), a shadow map's tiles and its rows."""
    if slot in manifest.data:
        return True
    slot = manifest.history_slots.get(slot, slot)
    return any(
        slot in p.outputs and (p.size is not None or p.output_divisor or p.grid or p.tiles_of or p.rows_of)
        for p in manifest.passes.values()
    )


def screen_of(manifest: Manifest, pass_, inputs: dict[str, np.ndarray]) -> tuple[int, int] | None:
    """The full-resolution size of a pass's given inputs (those not of their own size):
    the first one's, or None where none is given. run_image_pass checks that they agree."""
    sized = [inputs[s] for s in pass_.inputs if s in inputs and not _free_size(manifest, s)]
    return tuple(sized[0].shape[1::-1]) if sized else None


def run_image_pass(
    executor,
    pass_name: str,
    inputs: dict[str, np.ndarray],
    params: dict,
    scene: Scene | None = None,
    extra_bindings: dict | None = None,
    screen: tuple[int, int] | None = None,
) -> np.ndarray:
    """One image pass on given images, after checking the slots and sizes agree. Inputs
    the parameters do not read may be left out; they are filled with black. A froxel
    grid pass (its output sized by its grid) needs `screen`, the size of the image whose
    camera frustum the grid divides."""
    manifest = executor.manifest
    pass_ = manifest.get_pass(pass_name)
    if pass_.kind != "image":
        raise HarnessError(
            f"pass {pass_name} draws scene geometry and takes no images; use `render SCENE --stage {pass_.outputs[0]}`"
        )
    if pass_.needs_scene and scene is None:
        raise HarnessError(
            f"pass {pass_name} needs a scene's camera and lights; use `render SCENE --stage {pass_.outputs[0]}`"
        )
    unknown = set(inputs) - set(pass_.inputs)
    if unknown:
        raise HarnessError(
            f"pass {pass_name} has no input slot {sorted(unknown)[0]!r}; its slots: {', '.join(pass_.inputs)}"
        )
    inputs = dict(inputs)
    for slot in pass_.inputs:
        if slot not in inputs and slot in manifest.data:
            inputs[slot] = executor.load_data(slot)
    # A missing history is the first frame of a shot: black, with historyValid 0.
    missing = [
        s for s in pass_.inputs if s not in inputs and pass_.needs(s, params) and s not in manifest.history_slots
    ]
    if missing:
        raise HarnessError(f"pass {pass_name} needs input slot {missing[0]!r} (--in {missing[0]}=IMAGE)")
    _check_tiles(manifest, pass_, inputs)
    if pass_.tiles_of is not None:
        return executor.run_image(pass_name, {s: inputs[s] for s in pass_.inputs}, params, None, pass_.tiles_size)
    if pass_.grid is not None:
        if screen is None:
            raise HarnessError(
                f"pass {pass_name} divides a screen camera's frustum; use `render SCENE --stage {pass_.outputs[0]}`"
            )
        check_grid(pass_.grid, params, getattr(executor, "max_size", None))
        for slot in pass_.inputs:
            if slot not in inputs:
                inputs[slot] = constant(1, 1, EMPTY) if slot in manifest.history_slots else black(1, 1)
        bindings = dict(scene.bindings(*screen), **(extra_bindings or {}))
        return executor.run_image(
            pass_name, {s: inputs[s] for s in pass_.inputs}, params, bindings, pass_.output_size(params, screen)
        )
    sized = [s for s in pass_.inputs if s in inputs and not _free_size(manifest, s)]
    sizes = {slot: inputs[slot].shape[1::-1] for slot in sized}
    if len(set(sizes.values())) > 1:
        shown = ", ".join(f"{s} {w}x{h}" for s, (w, h) in sizes.items())
        raise HarnessError(f"pass {pass_name}: input sizes differ ({shown})")
    if not sizes:
        raise HarnessError(f"pass {pass_name} needs at least one of {', '.join(pass_.inputs)}")
    width, height = next(iter(sizes.values()))
    params = choose_by_rays(manifest, params, (width, height))  # e.g. resolution auto, for a pass run alone
    for slot in pass_.inputs:
        known = pass_.input_divisor(slot, params)
        if slot in inputs and known is not None:
            # This pass knows the divisor from the producer's values (e.g. the composite the blur's).
            expected = reduced((width, height), known)
            if inputs[slot].shape[1::-1] != expected:
                w, h = inputs[slot].shape[1::-1]
                name = pass_.input_divisors[slot][0]
                raise HarnessError(
                    f"pass {pass_name}: input sizes differ ({slot} {w}x{h}, where {width}x{height} "
                    f"inputs and {name}={params[name]} take {expected[0]}x{expected[1]})"
                )
            continue
        made_at = [size for _, size in _divided(manifest, slot, width, height)]  # the sizes a reduced slot may have
        if slot in inputs and made_at and inputs[slot].shape[1::-1] not in made_at:
            w, h = inputs[slot].shape[1::-1]
            allowed = " or ".join(f"{a}x{b}" for a, b in sorted(set(made_at)))
            raise HarnessError(
                f"pass {pass_name}: input sizes differ ({slot} {w}x{h}, where {width}x{height} inputs take {allowed})"
            )
        if slot in inputs and made_at:
            # A reader infers the divisor as ceil(full / reduced) (volumetric_upsample.frag): at
            # widths of a few pixels two divisors give one size and it would guess wrong.
            w = inputs[slot].shape[1]
            implied = ceil_div(width, w)
            if reduced((width, height), implied) != inputs[slot].shape[1::-1] or (
                implied,
                inputs[slot].shape[1::-1],
            ) not in _divided(manifest, slot, width, height):
                raise HarnessError(
                    f"pass {pass_name}: {width}x{height} is too small to tell which resolution "
                    f"{slot} ({w}x{inputs[slot].shape[0]}) was made at; use a larger size"
                )
    for slot in pass_.inputs:
        if slot not in inputs:
            # An absent history is empty: alpha 0 says no frames (accumulate.glsl), and the
            # temporal pass reads historyValid 0 anyway.
            inputs[slot] = constant(width, height, EMPTY) if slot in manifest.history_slots else black(width, height)
    bindings = dict(scene.bindings(width, height), **(extra_bindings or {})) if pass_.needs_scene else None
    size = pass_.output_size(params, (width, height))  # reduced by its divisor, or its rows' (rows_of)
    if pass_.rows_of is not None:
        problem = rows_problem(size, (width, height), getattr(executor, "max_size", None))
        if problem:
            raise HarnessError(f"pass {pass_name}: {problem}")
    return executor.run_image(pass_name, {s: inputs[s] for s in pass_.inputs}, params, bindings, size)


def _check_tiles(manifest: Manifest, pass_, inputs: dict[str, np.ndarray]) -> None:
    """A HarnessError where a shadow map is not the size its tiles are laid out for
    (SHADOW_MAP_SIZE), or where tiles given beside their map are not that map's: the walk
    would read the wrong tiles, with no error of its own."""
    for maker in manifest.passes.values():
        if maker.tiles_of is None or maker.tiles_of not in inputs:
            continue
        (tiles,) = maker.outputs
        w, h = inputs[maker.tiles_of].shape[1::-1]
        if pass_ is maker or tiles in inputs:
            expected = manifest.fixed_size(manifest.producer_of(maker.tiles_of))
            if (w, h) != expected:
                raise HarnessError(
                    f"pass {pass_.name}: {maker.tiles_of} is {w}x{h}; its tiles ({tiles}) are laid out for the "
                    f"{expected[0]}x{expected[1]} map of SHADOW_MAP_SIZE"
                )
        if tiles in inputs and inputs[tiles].shape[1::-1] != maker.tiles_size:
            tw, th = inputs[tiles].shape[1::-1]
            raise HarnessError(
                f"pass {pass_.name}: {tiles} is {tw}x{th}, not the {maker.tiles_size[0]}x{maker.tiles_size[1]} "
                f"atlas of a {w}x{h} {maker.tiles_of} (SHADOW_TILE_LEVELS levels)"
            )


EMPTY = (0.0, 0.0, 0.0, 0.0)  # a history with no frames in it


def black(width: int, height: int) -> np.ndarray:
    return constant(width, height, (0.0, 0.0, 0.0, 1.0))


def constant(width: int, height: int, value) -> np.ndarray:
    """A constant image as a read-only broadcast view: it costs nothing until a pass
    that reads it uploads it."""
    return np.broadcast_to(np.asarray(value, np.float32), (height, width, 4))
