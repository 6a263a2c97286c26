"""Figures the article's text derives from the code's defaults, held to the manifest and
the scenes (as the benchmark's figures are held to the results): a default changed in
shaders/manifest.json or a scene fails here until the sentence is changed with it."""
from __future__ import annotations

import json
import math
import re

from py_reference.manifest import load_manifest
from py_reference.paths import REPO_ROOT, SCENES_DIR, SHADERS_DIR

ARTICLE = " ".join((REPO_ROOT / "site" / "index.html").read_text().split())
MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
DEFAULTS = MANIFEST.defaults("volumetric")


def _paragraph(anchor: str) -> str:
    start = ARTICLE.index(anchor)
    return ARTICLE[ARTICLE.rindex("<p>", 0, start):ARTICLE.index("</p>", start)]


def test_the_froxel_cell_shape_is_the_defaults_own():
    """#froxels: exponential slices keep the cells' shape; at the defaults a slice is
    (far/near)^(1/(slices-1)) - 1 of its distance deep, a cell 2 tan(fov/2)/rows wide."""
    text = _paragraph("That shape is not a cube")
    fov = json.loads((SCENES_DIR / "colonnade.json").read_text())["camera"]["fov_y_deg"]
    slices, rows, columns = DEFAULTS["froxel_slices"], DEFAULTS["froxel_height"], DEFAULTS["froxel_width"]
    near, far = DEFAULTS["froxel_near"], DEFAULTS["max_distance"]
    depth = (far / near) ** (1 / (slices - 1)) - 1
    width = 2 * math.tan(math.radians(fov / 2)) / rows
    cubic = math.log(far / near) / math.log1p(width)
    for figure in (f"{columns}×{rows} columns", f"{slices} slices", f"ending {near:g} m", f"at {far:g} m", f"{fov}°",
                   f"{far:g}^{{1/{slices - 1}}}", f"{depth * 100:.1f}\\,\\%", f"{fov / 2:g}^\\circ / {rows}",
                   f"{width * 100:.2f}\\,\\%", f"about {depth / width:.1f} times deeper", f"about {cubic:.0f} slices"):
        assert figure in text, figure


def test_the_froxel_defaults_are_assassins_creed_ivs():
    assert (DEFAULTS["froxel_width"], DEFAULTS["froxel_height"], DEFAULTS["froxel_slices"]) == (160, 90, 64)
    assert "160×90 columns and 64 slices (Wroński 2014), the grid's defaults here" in ARTICLE


def test_the_temporal_variance_figure_is_the_blends():
    """#production: alpha / (2 - alpha) of one frame's variance at the default blend."""
    alpha = MANIFEST.defaults("temporal")["temporal_blend"]
    assert f"\\alpha = {alpha:g}" in ARTICLE and round(1 / (alpha / (2 - alpha))) == 19 and "a nineteenth" in ARTICLE


def test_no_sentence_of_the_step_integral_loses_a_digit_it_keeps():
    """#step-integral: 6e-8 / 1e-3 = 6e-5: three digits lost, about four kept (issue 23, item 4)."""
    assert re.search(r"6\\times10\^\{-5\}\\\): of float32's seven digits, three are lost and about four are kept",
                     ARTICLE)
