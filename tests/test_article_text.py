"""The article's text held to what it quotes. Figures derived from the code's defaults
are held to the manifest and the scenes (as the benchmark's figures are held to the
results): a default changed in shaders/manifest.json or a scene fails here until the
sentence changes with it. And every citation has its reference, every reference a
citation."""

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
    return ARTICLE[ARTICLE.rindex("<p>", 0, start) : ARTICLE.index("</p>", start)]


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
    for figure in (
        f"{columns}×{rows} columns",
        f"{slices} slices",
        f"ending {near:g} m",
        f"at {far:g} m",
        f"{fov}°",
        f"{far:g}^{{1/{slices - 1}}}",
        f"{depth * 100:.1f}\\,\\%",
        f"{fov / 2:g}^\\circ / {rows}",
        f"{width * 100:.2f}\\,\\%",
        f"about {depth / width:.1f} times deeper",
        f"about {cubic:.0f} slices",
    ):
        assert figure in text, figure


def test_the_froxel_defaults_are_assassins_creed_ivs():
    assert (DEFAULTS["froxel_width"], DEFAULTS["froxel_height"], DEFAULTS["froxel_slices"]) == (160, 90, 64)
    assert re.search(r"160×90 columns and 64 slices \(<a [^>]+>Wroński 2014</a>\), the grid's defaults here", ARTICLE)


def test_the_temporal_variance_figure_is_the_blends():
    """#production: alpha / (2 - alpha) of one frame's variance at the default blend."""
    alpha = MANIFEST.defaults("temporal")["temporal_blend"]
    assert f"\\alpha = {alpha:g}" in ARTICLE and round(1 / (alpha / (2 - alpha))) == 19 and "a nineteenth" in ARTICLE


def test_the_per_pixel_history_is_off_as_the_article_says():
    """#production says the demo starts with the per-pixel history off, since it loses
    under motion: the manifest's default."""
    assert MANIFEST.defaults("temporal")["temporal"] == "off"
    assert re.search(r'starts with it off\s+\(<code id="temporal-default">temporal</code> off\)', ARTICLE)


def test_the_froxel_history_default_follows_the_orbit_study():
    """The grid's history is on by default only where the committed moving-camera study
    (benchmark/orbit.json, bench-orbit) finds it better on every scene, by FLIP mean and
    p99 both; #froxels says the default the manifest holds."""
    from py_reference.bench.orbit_study import FROXEL_PAIR, history_helps

    rows = json.loads((REPO_ROOT / "benchmark" / "orbit.json").read_text())["rows"]
    helps = history_helps(rows, FROXEL_PAIR)
    assert len(helps) >= 3, f"the orbit study holds the froxel grid's pair on {sorted(helps)} only"
    expected = "on" if all(helps.values()) else "off"
    assert DEFAULTS["froxel_history"] == expected, f"history better on {helps}: the default should be {expected}"
    assert re.search(
        rf'starts with it {expected} \(<code id="froxel-history-default">froxel_history</code> {expected}\)', ARTICLE
    )


def test_the_ray_marching_demo_opens_with_the_integration_the_article_says():
    """The demo's hint says it opens with integration auto, and the epipolar item states its
    rule: the lines on a screen whose third has 1280x720's rays (the pass's option_by_rays),
    6 px apart (epipolar_slice_gap's default), else the grid of spans."""
    rule = MANIFEST.get_pass("volumetric").option_by_rays
    assert DEFAULTS["integration"] == rule.option == "auto" and rule.choices == ("epipolar", "spans")
    assert rule.at == "third" and rule.least_rays == 427 * 240 == -(-1280 // 3) * -(-720 // 3)
    assert '<code id="integration-default">integration</code> <code>auto</code>' in ARTICLE
    assert "On a screen as large as 1280×720 they go to samples along lines" in ARTICLE
    assert "as many as a grid at a third of the resolution has (<code>epipolar</code>" in ARTICLE
    assert "whose third has as many rays as 1280×720's (427×240)" in ARTICLE
    assert f"on lines {DEFAULTS['epipolar_slice_gap']:g} px apart, looks converged" in ARTICLE
    # The spot's own steps under spans, the demo's control the hint names.
    assert DEFAULTS["spot_steps"] < DEFAULTS["steps"] and "in its own <code>spot_steps</code>" in ARTICLE


def test_the_march_resolution_is_auto_by_the_rule_the_article_states():
    """#spans and the demo's hint: resolution auto keeps half only where it leaves as many
    rays as half of 640x360 has, else full (the manifest's output_divisor by_rays)."""
    rule = MANIFEST.get_pass("volumetric").by_rays
    assert DEFAULTS["resolution"] == rule.option == "auto" and rule.choices == ("half", "full")
    assert rule.least_rays == (640 // 2) * (360 // 2)
    assert "<code>auto</code> keeps half only where it leaves as many rays as half of 640×360 has" in ARTICLE
    assert '<code id="resolution-default">resolution</code> <code>auto</code> choose by the screen' in ARTICLE
    assert "a grid at half resolution (<code>spans</code>), or at full resolution on a screen too small" in ARTICLE


def test_no_sentence_of_the_step_integral_loses_a_digit_it_keeps():
    """#step-integral: 6e-8 / 1e-3 = 6e-5: three digits lost, about four kept (issue 23, item 4)."""
    assert re.search(
        r"6\\times10\^\{-5\}\\\): of float32's seven digits, three are lost and about four are kept", ARTICLE
    )


def _citations(html: str) -> tuple[list[str], list[str]]:
    cited = re.findall(r'<a class="cite" href="#ref-([a-z0-9-]+)"', html)
    listed = re.findall(r'<li id="ref-([a-z0-9-]+)"', html)
    return cited, listed


def test_every_citation_has_its_reference_and_every_reference_is_cited():
    """The article's references (footer, li id="ref-KEY") and its citations (a class="cite"
    href="#ref-KEY"): none dangling, none listed but never cited, none listed twice."""
    cited, listed = _citations(ARTICLE)
    assert len(listed) == len(set(listed)), "a reference is listed twice"
    assert sorted(set(cited) - set(listed)) == [], "citations without a reference"
    assert sorted(set(listed) - set(cited)) == [], "references the text never cites"
    assert {"baran2010", "engelhardt2010", "chen2011", "yusov2013", "andersson2021"} <= set(cited)


def test_a_dangling_citation_is_caught():
    cited, listed = _citations(ARTICLE.replace('href="#ref-chen2011"', 'href="#ref-chen2012"', 1))
    assert set(cited) - set(listed) == {"chen2012"}


def test_every_equation_of_the_article_names_its_test_and_back():
    """Each equation the code implements (div.equation in the article) is named by the
    test that holds the shader to it (index.html#ANCHOR in that test's text), and every
    anchor a test names is in the article: a reader can follow the text to its check."""
    anchors = set(re.findall(r'<div class="equation" id="([a-z-]+)"', ARTICLE))
    named = {}
    for test in (REPO_ROOT / "tests").glob("test_*.py"):
        text = test.read_text()
        if "index.html#eq-" not in text or test.name == "test_article_text.py":
            continue
        for anchor in re.findall(r"#(eq-[a-z-]+)", text):
            named.setdefault(anchor, set()).add(test.name)
    assert len(anchors) >= 7
    assert sorted(anchors - set(named)) == [], "equations no test names"
    assert sorted(set(named) - anchors) == [], "anchors a test names that the article lacks"
