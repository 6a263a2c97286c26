"""The sun's shadow map in tiles (shadow_tiles.frag) and the walk that takes them whole
(lib/shadow_walk_tiles.glsl): the pass against its reference, its layout in the harness
and the site, the tiled walk's lit runs against the texel-by-texel walk's, and the
messages for tiles that do not fit their map."""

from __future__ import annotations

import numpy as np
import pytest
from support.node import run_node
from support.scenes import shipped_scene
from support.texel_walk import close_runs, texel_runs

from py_reference import frame_loop, image_pass, shadow_tiles
from py_reference.errors import HarnessError
from py_reference.reference.lib.shadow_walk import shadow_walk_begin
from py_reference.reference.lib.shadow_walk_tiles import tile_walk_begin, tile_walk_next
from py_reference.reference.raycast import view_directions
from py_reference.reference.shadow_tiles import tiles

LEVELS_NAME, EMPTY_NAME = "SHADOW_TILE_LEVELS", "SHADOW_TILE_EMPTY"  # the manifest constants


def _sun_map(gl, name: str) -> np.ndarray:
    return frame_loop.render(gl, shipped_scene(name), (8, 8), "sun_shadow", {})


def test_the_pass_matches_its_reference_exactly(gl, ref):
    """The nearest and farthest of float32 depths are float32 depths: no rounding, so the
    GL atlas is the reference's to the bit, on a shipped scene's map and on one with
    holes (texels with nothing drawn) and a tile all empty."""
    shipped = _sun_map(gl, "forest")
    n = shipped.shape[0]
    rng = np.random.default_rng(7)
    holes = rng.uniform(1.0, 80.0, (n, n, 4)).astype(np.float32)
    holes[rng.random((n, n)) < 0.3, 0] = 0.0
    holes[:64, -64:, 0] = 0.0  # a whole top-level tile with nothing in it
    for name, shadow_map in {"forest": shipped, "random with holes": holes}.items():
        shader = image_pass.run_image_pass(gl, "sun_shadow_tiles", {"sun_shadow": shadow_map}, {})
        expected = image_pass.run_image_pass(ref, "sun_shadow_tiles", {"sun_shadow": shadow_map}, {})
        assert shader.shape == expected.shape
        assert (expected[..., 0] < expected[..., 1]).any(), f"{name}: no tile holds two depths"
        np.testing.assert_array_equal(shader[..., :2], expected[..., :2], err_msg=name)
    empty = gl.manifest.constants[EMPTY_NAME]
    assert (expected[..., 0] == empty).any(), "the empty tile is not empty"


def test_the_site_lays_the_tiles_out_as_the_harness():
    cases = [[w, h, levels] for w, h in ((1024, 1024), (1000, 600), (7, 3), (640, 1)) for levels in (1, 2, 3)]
    module = (
        "import { atlasSize } from './site/src/core/shadow_tiles.js';"
        "let cases = ''; for await (const chunk of process.stdin) cases += chunk;"
        "console.log(JSON.stringify(JSON.parse(cases).map(([w, h, l]) => atlasSize([w, h], l))));"
    )
    for (w, h, levels), js in zip(cases, run_node(module, cases, inline=True)):
        assert tuple(js) == shadow_tiles.atlas_size((w, h), levels), (w, h, levels)


def test_tiles_that_do_not_fit_their_map_are_refused(gl):
    """A map of another size than the one its tiles are laid out for, and tiles given
    beside a map they were not made from: the walk would read the wrong tiles and draw
    wrong light with no error of its own."""
    scene = shipped_scene("colonnade")
    slots = frame_loop.render_slots(gl, scene, (16, 9), "volumetric", {"integration": "spans"})
    params = dict(gl.manifest.defaults("volumetric"), integration="spans")
    small = np.zeros((512, 512, 4), np.float32)
    with pytest.raises(HarnessError, match="sun_shadow is 512x512; its tiles .* are laid out for the 1024x1024 map"):
        image_pass.run_image_pass(gl, "sun_shadow_tiles", {"sun_shadow": small}, {})
    inputs = {k: slots[k] for k in ("depth", "march_depth", "sun_shadow", "spot_shadow")}
    with pytest.raises(HarnessError, match=r"sun_shadow_tiles is 8x8, not the \d+x512 atlas of a 1024x1024"):
        image_pass.run_image_pass(gl, "volumetric", dict(inputs, sun_shadow_tiles=small[:8, :8]), params, scene)


@pytest.mark.parametrize("name", ["colonnade", "forest", "window_wall"])
def test_the_tiled_walk_gives_the_texel_walks_runs(gl, name):
    """In float64 the tiled walk's lit runs are the texel walk's, to the last bit but for
    runs that touch at a corner: every boundary is a texel edge or a texel's split, each
    computed by the same expression in both. And it fetches fewer: measured mean / p99
    fetches against texels walked over 80x45 rays at 4 levels, colonnade 118 / 196
    against 311 / 912 (the GL steps view agrees)."""
    scene = shipped_scene(name)
    shadow_map = frame_loop.render(gl, scene, (8, 8), "sun_shadow", {})
    constants = gl.manifest.constants
    levels, bias = int(constants[LEVELS_NAME]), float(constants["SHADOW_BIAS"])
    atlas = tiles(shadow_map, levels, float(constants[EMPTY_NAME]))
    view, projection = scene.sun_shadow_camera()
    directions = view_directions(scene, 80, 45).reshape(-1, 3)
    n = len(directions)
    enter, exit_ = np.zeros(n), np.full(n, 60.0)
    expected, walked = texel_runs(shadow_map, view, projection, scene.camera_position, directions, enter, exit_, bias)

    walk, _, _ = shadow_walk_begin(shadow_map, view, projection, scene.camera_position, directions, enter, exit_)
    t_end = walk.t_end.copy()
    tiled = tile_walk_begin(walk, levels, float(constants[EMPTY_NAME]))
    runs: list[list[tuple[float, float]]] = [[] for _ in range(n)]
    lit_from = np.full(n, np.nan)
    fetched = np.zeros(n, np.int64)
    width, height = walk.size
    for _ in range(2 * (width + height + 2) + levels):
        going, moved, t_start, t_split, t_next, lit_first, lit_second = tile_walk_next(tiled, shadow_map, atlas, bias)
        if not going.any():
            break
        fetched += going
        close_runs(runs, lit_from, going & moved, t_start, lit_first)
        close_runs(runs, lit_from, going & moved, t_split, lit_second)
    assert not (~tiled.done & (tiled.walk.t < t_end)).any(), "a walk ran past its bound"
    close_runs(runs, lit_from, np.ones(n, bool), t_end, np.zeros(n, bool))
    assert sum(len(r) for r in expected) > 2 * n, "too few lit runs to tell the walks apart"
    for i in range(n):
        a, b = np.array(runs[i]).reshape(-1, 2), np.array(expected[i]).reshape(-1, 2)
        assert a.shape == b.shape and np.allclose(a, b, rtol=0, atol=1e-9), f"ray {i}: {a} against {b}"
    assert fetched.mean() < 0.5 * walked.mean(), f"{fetched.mean():.0f} fetches against {walked.mean():.0f} texels"
