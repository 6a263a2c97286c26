"""The site's froxel grid layout and size check (site/src/core/froxel_grid.js) give the
harness's (py_reference/froxel_grid.py) tiles, atlas sizes and messages, over grids from
the smallest to past the largest texture of a WebGL2 device."""

from __future__ import annotations

import itertools

from support.node import run_node

from py_reference.errors import HarnessError
from py_reference.froxel_grid import atlas_size, atlas_tiles, check_grid
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")


def test_js_and_python_agree_on_the_grid():
    grid = MANIFEST.get_pass("froxel_scatter").grid
    defaults = MANIFEST.defaults("volumetric")
    cases = [
        {"values": dict(defaults, froxel_width=w, froxel_height=h, froxel_slices=s), "maxSize": m}
        for w, h, s, m in itertools.product((2, 97, 256), (2, 54, 256), (2, 5, 64, 65, 255, 256), (2048, 16384))
    ]
    cases.append({"values": dict(defaults, froxel_near=70.0), "maxSize": 16384})  # beyond max_distance
    refused = 0
    for case, js in zip(cases, run_node("site/tools/froxel_grid_cases.mjs", cases)):
        values = case["values"]
        width, height, slices = (values[grid[r]] for r in ("width", "height", "slices"))
        assert js["tiles"] == atlas_tiles(slices) and tuple(js["atlas"]) == atlas_size(width, height, slices)
        try:
            check_grid(grid, values, case["maxSize"])
            python = None
        except HarnessError as error:
            python = str(error).replace("this GL driver's", "this browser's")
            refused += 1
        assert js["problem"] == python, values
    assert refused > 10  # the cases reach past the limit
