"""The sun's shadow map along the epipolar slices (sun_shadow_rows.frag) and the walk
along them (lib/shadow_walk_rows.glsl): the pass against its reference, its layout in
the harness and the site, the walk's light and fetches against the tile walk's for the
same rays, the rays that cannot follow their row, when the planner draws the rows, and
the messages for rows that do not fit."""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pytest
from support.node import run_node
from support.scenes import shipped_scene
from test_skipping import Recording
from thresholds import (
    ROWS_AGAINST_TILES_F64_RELATIVE,
    ROWS_AGAINST_TILES_RELATIVE,
    ROWS_FETCH_SHARE,
    ROWS_TIE_FRACTION,
)

from py_reference import frame_loop, image_pass, shadow_rows
from py_reference.errors import HarnessError
from py_reference.gl_passes import GLPasses
from py_reference.paths import SHADERS_DIR
from py_reference.reference import epipolar
from py_reference.reference.lib import shadow_rows as row_lib
from py_reference.reference.lib.fog_segment import fog_segment
from py_reference.reference.lib.shadow_walk import shadow_walk_begin
from py_reference.reference.lib.shadow_walk_rows import row_walk_begin
from py_reference.reference.lib.sun_spans import sun_spans

SIZE = (160, 90)
THIRD = {"integration": "epipolar", "resolution": "third", "epipolar_slice_gap": 6.0}
ROW_PARAMS = ("integration", "resolution", "epipolar_slice_gap")  # the rows pass's, read of the march


@pytest.mark.parametrize("name", ["colonnade", "forest", "window_wall"])
def test_the_pass_matches_its_reference(gl, ref, name):
    """Depths of the map's own texels, picked by the same floors in float32 and float64:
    the same texels but where a line passes within rounding of a texel's edge."""
    scene = shipped_scene(name)
    slots = frame_loop.render_slots(gl, scene, SIZE, "volumetric", THIRD)
    values = {k: THIRD[k] for k in ROW_PARAMS}
    inputs = {"depth": slots["depth"], "sun_shadow": slots["sun_shadow"]}
    shader = slots["sun_shadow_rows"]
    expected = image_pass.run_image_pass(ref, "sun_shadow_rows", inputs, values, scene)
    levels = gl.manifest.constants["SHADOW_ROW_LEVELS"]
    assert shader.shape[1::-1] == shadow_rows.rows_size(SIZE, 3, 6.0, (1024, 1024), levels)
    assert shader.shape == expected.shape
    empty = gl.manifest.constants["SHADOW_TILE_EMPTY"]
    assert (expected < empty).any() and (expected == empty).any(), f"{name}: rows of no occluder, or all occluder"
    differ = float((shader != expected).any(axis=-1).mean())
    assert differ <= ROWS_TIE_FRACTION, f"{name}: {differ:.2e} of the texels differ"


def test_the_site_lays_the_rows_out_as_the_harness():
    """The rows' size and the message for rows that do not fit, in both runtimes."""
    cases = [
        [[w, h], d, gap, [n, n], levels]
        for w, h in ((640, 360), (1280, 720), (97, 55), (1, 1))
        for d, gap in ((2, 4.0), (3, 6.0), (4, 8.0), (1, 1.0))
        for n, levels in ((1024, 4), (1024, 1), (37, 3))
    ]
    module = (
        "import { rowsSize, rowsProblem } from './site/src/core/shadow_rows.js';"
        "let cases = ''; for await (const chunk of process.stdin) cases += chunk;"
        "console.log(JSON.stringify(JSON.parse(cases).map(([s, d, g, m, l]) => {"
        "  const size = rowsSize(s, d, g, m, l); return [size, rowsProblem(size, s, 1000)]; })));"
    )
    for (screen, d, gap, map_size, levels), (size, problem) in zip(cases, run_node(module, cases, inline=True)):
        expected = shadow_rows.rows_size(tuple(screen), d, gap, tuple(map_size), levels)
        assert tuple(size) == expected, (screen, d, gap, map_size, levels)
        assert problem == shadow_rows.rows_problem(expected, tuple(screen), 1000), (screen, d, gap)
    assert any(problem for _, problem in run_node(module, cases, inline=True)), "no case is refused"


def _tile_walk_only(tmp_path):
    """The shaders with every ray of the lines off its row: all of them take the tile walk."""
    shaders = tmp_path / "shaders"
    shutil.copytree(SHADERS_DIR, shaders)
    manifest = json.loads((shaders / "manifest.json").read_text())
    manifest["constants"]["SHADOW_ROW_DRIFT"]["value"] = -1.0
    (shaders / "manifest.json").write_text(json.dumps(manifest, indent=2))
    return shaders


@pytest.mark.parametrize("name", ["colonnade", "forest", "window_wall"])
def test_the_row_walk_gives_the_tile_walks_light_in_fewer_fetches(gl, gl_ctx, tmp_path, name):
    """The texels a ray along its row crosses, in order, are those the tile walk visits,
    so the light is the same to float32 rounding of the spans' ends; and whole nodes of
    the row are taken where 2D tiles are mixed. Measured at 160x90 (a half's lines 4 px
    apart) the mean fetches a ray, rows against tiles: colonnade 43 against 97, forest 46
    against 89, window wall 42 against 69; the light 1.2e-6, 5.1e-6 and 3.2e-6 of the
    peak apart."""
    scene = shipped_scene(name)
    tiles = GLPasses(gl_ctx, _tile_walk_only(tmp_path))
    values = dict(THIRD, resolution="half", epipolar_slice_gap=4.0)
    light = {}
    fetches = {}
    for walk, executor in (("rows", gl), ("tiles", tiles)):
        light[walk] = frame_loop.render_slots(executor, scene, SIZE, "volumetric", values)["volumetric_raw"]
        steps = frame_loop.render_slots(executor, scene, SIZE, "volumetric", dict(values, march_view="steps"))
        fetches[walk] = float(steps["volumetric_raw"][..., 0].mean()) * 1024  # over the map's width
    peak = float(np.abs(light["tiles"][..., :3]).max())
    apart = float(np.abs(light["rows"] - light["tiles"])[..., :3].max()) / peak
    print(f"{name}: rows {apart:.2e} of the peak from tiles; fetches {fetches['rows']:.0f} / {fetches['tiles']:.0f}")
    assert peak > 0 and apart <= ROWS_AGAINST_TILES_RELATIVE, f"{name}: {apart:.3g} of the peak apart"
    np.testing.assert_array_equal(light["rows"][..., 3], light["tiles"][..., 3])  # the density: no walk
    assert fetches["rows"] <= ROWS_FETCH_SHARE * fetches["tiles"], fetches


@pytest.mark.parametrize("fraction", [0.02, 0.98])
def test_rays_from_an_eye_beside_a_columns_edge_read_its_column(gl, gl_ctx, tmp_path, fraction):
    """The eye's point in the map within a fiftieth of a texel of a column's edge, the sun
    ahead on the screen so that the rays near its point barely move across the map (their
    whole walk in the eye's column): every row still starts at the eye's column, and the
    light is the tile walk's."""
    base = shipped_scene("colonnade")
    bindings = base.bindings(*SIZE)
    view, projection = np.asarray(bindings["sunShadowViewMatrix"]), np.asarray(bindings["sunShadowProjectionMatrix"])
    eye = row_lib.map_point(base.camera_position, view, projection, (1024, 1024))
    per_metre = projection[0, 0] * 0.5 * 1024  # texels a metre along the light's x axis
    shift = (np.floor(eye[0]) + fraction - eye[0]) / per_metre
    along = shift * view[0, :3]  # the light's x axis in the world
    eye_at, target_at = base.camera_position + along, base.camera_target + along
    scene = dataclasses.replace(base, camera_position=eye_at, camera_target=target_at)
    moved = row_lib.map_point(scene.camera_position, view, projection, (1024, 1024))
    assert abs(moved[0] - np.floor(moved[0]) - fraction) < 1e-3
    params = dict(gl.manifest.defaults("volumetric"), **dict(THIRD, resolution="half", epipolar_slice_gap=4.0))
    lines = epipolar.lines_for(scene.bindings(*SIZE), SIZE, (80, 45), params, gl.manifest.constants)
    rows = row_lib.rows_of(lines, scene.bindings(*SIZE), (1024, 1024))
    assert rows.meets.all() and (0 <= moved).all() and (moved < 1024).all(), "the eye should be inside the map"
    column = np.floor(np.where(rows.major == 0, moved[0], moved[1])).astype(int)
    np.testing.assert_array_equal(rows.first, column)  # every row starts at the eye's own column
    tiles = GLPasses(gl_ctx, _tile_walk_only(tmp_path))
    values = dict(THIRD, resolution="half", epipolar_slice_gap=4.0)
    rows = frame_loop.render_slots(gl, scene, SIZE, "volumetric", values)["volumetric_raw"]
    walked = frame_loop.render_slots(tiles, scene, SIZE, "volumetric", values)["volumetric_raw"]
    apart = float(np.abs(rows - walked)[..., :3].max()) / float(np.abs(walked[..., :3]).max())
    assert apart <= ROWS_AGAINST_TILES_RELATIVE, f"{apart:.3g} of the peak apart"


def test_a_ray_off_its_row_takes_the_tile_walk(gl):
    """A ray whose projection leaves its row (here: each ray given the slice a tenth of the
    lines round from its own) is walked through the tiles, and its light is the tile
    walk's exactly; the rays on their rows get the rows' light."""
    scene = shipped_scene("forest")
    slots = frame_loop.render_slots(gl, scene, SIZE, "volumetric", THIRD)
    bindings = scene.bindings(*SIZE)
    constants = gl.manifest.constants
    params = dict(gl.manifest.defaults("volumetric"), **THIRD)
    depth = slots["depth"][..., 0].astype(np.float64)
    directions, surface, _, _, slices, lines = epipolar.sample_rays(depth, bindings, params, constants, 3)
    origin = np.asarray(bindings["cameraPosition"], float)
    end = np.where(surface > 0, np.minimum(surface, params["max_distance"]), params["max_distance"])
    enter, exit_ = fog_segment(origin, directions, end, params["fog_top"])
    exit_ = np.maximum(exit_, enter)
    rows = row_lib.rows_of(lines, bindings, (1024, 1024))
    view, projection = np.asarray(bindings["sunShadowViewMatrix"]), np.asarray(bindings["sunShadowProjectionMatrix"])
    to_sun = np.asarray(bindings["sunDirection"], float) / np.linalg.norm(bindings["sunDirection"])
    levels, drift = int(constants["SHADOW_ROW_LEVELS"]), constants["SHADOW_ROW_DRIFT"]
    wrong = (slices + lines.slices // 10) % lines.slices

    def light(row_slices):
        along = None
        if row_slices is not None:
            along = (slots["sun_shadow_rows"], rows, row_slices, levels, drift)
        common = (slots["sun_shadow"], slots["sun_shadow_tiles"], int(constants["SHADOW_TILE_LEVELS"]))
        return sun_spans(
            *common, float(constants["SHADOW_TILE_EMPTY"]), view, projection, constants["SHADOW_BIAS"], params,
            to_sun, origin, directions, enter, exit_, along,
        )[0]  # fmt: skip

    walk, _, _ = shadow_walk_begin(slots["sun_shadow"], view, projection, origin, directions, enter, exit_)
    _, follows = row_walk_begin(walk, rows, wrong, levels, drift)
    meets = walk.t < walk.t_end
    assert (~follows & meets).mean() > 0.5, "most rays should leave a row that is not theirs"
    tiles, misled, own = light(None), light(wrong), light(slices)
    np.testing.assert_array_equal(misled[~follows], tiles[~follows])
    apart = np.abs(own - tiles).max() / np.abs(tiles).max()
    print(f"float64: the rows' light {apart:.2e} of the peak from the tiles'")
    assert apart <= ROWS_AGAINST_TILES_F64_RELATIVE


def test_the_rows_are_drawn_for_epipolar_samples_only(gl):
    """The planner draws the rows for the march at epipolar samples, and not for spans on
    a grid of rays, nor where there is no medium (the march's output is then a constant)."""
    scene = shipped_scene("colonnade")
    for values, drawn in (
        (THIRD, True),
        ({"integration": "spans"}, False),
        (dict(THIRD, sigma_s=[0.0, 0.0, 0.0], sigma_a=[0.0, 0.0, 0.0]), False),
    ):
        recording = Recording(gl)
        frame_loop.render_slots(recording, scene, (64, 36), "volumetric", values)
        assert ("sun_shadow_rows" in recording.ran) == drawn, values


def test_rows_that_do_not_fit_are_refused_with_the_gap_that_fits(gl, monkeypatch):
    """Where the slices outnumber the largest texture's rows: one message naming the
    least gap that fits (in the parameter's steps of half a pixel), before anything is
    drawn with them; a smaller screen of the same gap is drawn."""
    monkeypatch.setattr(gl, "max_size", 1500)  # the shadow maps (1024) fit, 2000 slices do not
    with pytest.raises(HarnessError, match=r"2000 epipolar slices.*set epipolar_slice_gap to 1.5 or more at 640x360"):
        frame_loop.render(gl, shipped_scene("colonnade"), (640, 360), "volumetric", dict(THIRD, epipolar_slice_gap=1.0))
    frame_loop.render(gl, shipped_scene("colonnade"), (64, 36), "volumetric", dict(THIRD, epipolar_slice_gap=1.0))


@pytest.mark.parametrize("levels", [0, 11, -1])
def test_a_tree_of_no_level_or_past_its_root_is_refused(levels):
    with pytest.raises(HarnessError, match=f"SHADOW_ROW_LEVELS is {levels}: a row of 1024 columns takes 1 to 10"):
        shadow_rows.check_levels(levels, 1024)
