"""The article's performance section draws the committed benchmark results: a real chart,
one panel per group of the JSON, the same Pareto front (paired time ratio against FLIP's
99th percentile) as the harness computes, and the targets table with its intervals; and
every benchmark figure the article's text quotes is one the committed results hold."""

from __future__ import annotations

import json
import math
import re
from html.parser import HTMLParser

import pytest
from image_checks import assert_informative
from site_page import OpenedPage

from py_reference.bench.figures import MISSING, article_figures
from py_reference.bench.orbit_study import orbit_figures
from py_reference.bench.targets import front_of, groups, targets
from py_reference.paths import BENCHMARK_DIR, REPO_ROOT

RESULTS = json.loads((BENCHMARK_DIR / "results.json").read_text())
ORBIT = json.loads((BENCHMARK_DIR / "orbit.json").read_text())  # bench-orbit's run


@pytest.fixture
def section(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#performance")
    opened.page.locator("#benchmark-figure").scroll_into_view_if_needed()
    opened.page.wait_for_function(
        "document.querySelector('#benchmark-figure .live').textContent.length > 0", timeout=10000
    )
    assert opened.own_messages() == []
    yield opened
    opened.close()


def test_chart_draws_and_names_the_machine(section):
    assert_informative(section.canvas("#benchmark-figure canvas"), "benchmark chart")
    section.screenshot("#performance", "benchmark")
    machine = section.page.text_content("#benchmark-figure .machine")
    assert RESULTS["machine"]["gl_renderer"] in machine and RESULTS["machine"]["cpu"] in machine
    rows = section.page.locator("#performance table.targets tbody tr").count()
    assert rows == len(RESULTS["targets"]) > 0
    cells = section.page.eval_on_selector_all(
        "#performance table.targets tbody tr td:last-child", "c => c.map(e => e.textContent)"
    )
    for t, cell in zip(RESULTS["targets"], cells):
        if t["speedup"]:
            # The page writes three significant digits (toPrecision(3)): within 5e-3 of each bound.
            shown = re.search(r"\(([\d.e+-]+) to ([\d.e+-]+)\)", cell)
            assert shown, cell
            for text, bound in zip(shown.groups(), (t["speedup_low"], t["speedup_high"])):
                assert math.isclose(float(text), bound, rel_tol=5e-3), cell
            assert ("drifted" in cell) == t["drifted"]


def test_the_article_quotes_the_committed_figures(section):
    """The built page says what results.json's figures say, where the source has {{bench.NAME}}."""
    text = " ".join(section.page.text_content("#performance").split())
    for name in _placeholders():
        assert " ".join(RESULTS["figures"][name].split()) in text, name
    assert "{{" not in text


class _SectionText(HTMLParser):
    """The text of the article's performance section as written in site/index.html."""

    def __init__(self):
        super().__init__()
        self.depth, self.parts = 0, []

    def handle_starttag(self, tag, attrs):
        if self.depth or (tag == "section" and ("id", "performance") in attrs):
            self.depth += tag not in ("br", "img", "input", "meta")

    def handle_endtag(self, tag):
        if self.depth:
            self.depth -= 1

    def handle_data(self, data):
        if self.depth:
            self.parts.append(data)


def _section_source() -> str:
    parser = _SectionText()
    parser.feed((REPO_ROOT / "site" / "index.html").read_text())
    assert parser.parts, "site/index.html has no section#performance"
    return " ".join(parser.parts)


def _placeholders(source: str = "bench") -> list[str]:
    return re.findall(r"\{\{" + source + r"\.([a-z0-9_]+)\}\}", _section_source())


# The one number the section may write itself: the percentile that defines FLIP p99
# (metrics.py's np.percentile(..., 99)), a definition and not a measurement.
DEFINITIONS = re.compile(r"\b99th\b")


def test_the_performance_section_types_no_figure_by_hand():
    """Every number in the section's text comes from the results: a digit outside a
    {{bench.NAME}} or {{orbit.NAME}} (a figure typed by hand, which a new run would leave
    behind) fails."""
    text = DEFINITIONS.sub("", re.sub(r"\{\{(bench|orbit)\.[a-z0-9_]+\}\}", "", _section_source()))
    typed = [m.group(0) for m in re.finditer(r"\S*\d\S*", text)]
    assert typed == [], f"numbers typed into the performance section: {typed}"
    assert len(_placeholders()) > 20


def test_every_quoted_figure_is_in_the_committed_results():
    missing = sorted(set(_placeholders()) - set(RESULTS["figures"]))
    assert missing == [], f"the article quotes figures the results do not hold: {missing}"
    unmeasured = sorted(n for n in set(_placeholders()) if RESULTS["figures"][n] == MISSING)
    assert unmeasured == [], f"the committed run did not measure: {unmeasured} (a whole run does)"
    orbit = set(_placeholders("orbit"))
    assert orbit and orbit <= set(ORBIT["figures"]), f"orbit.json lacks {sorted(orbit - set(ORBIT['figures']))}"
    assert not [n for n in orbit if ORBIT["figures"][n] == MISSING], "the committed orbit run lacks a method quoted"


def test_the_committed_figures_and_targets_are_the_results_own():
    """results.json's figures and targets are what figures.py and report.py derive from its
    records today (after a change to either: bench --rewrite --out benchmark)."""
    assert RESULTS["targets"] == json.loads(json.dumps(targets(RESULTS)))
    assert RESULTS["figures"] == article_figures(RESULTS)
    assert ORBIT["figures"] == orbit_figures(ORBIT["rows"])  # bench-orbit derives them


def test_a_figure_edited_in_the_results_is_caught(monkeypatch):
    """The check above fails when the committed JSON says one thing and its records another."""
    edited = json.loads(json.dumps(RESULTS))
    edited["figures"]["screen_speedups_1280"] = "31 times"
    assert edited["figures"] != article_figures(edited)


def test_every_panel_shows_the_harness_pareto_front(section):
    """The front, folded under the figure as a table, is the harness's front of (paired
    ratio, FLIP p99), the figure's own axes, for every panel."""
    options = section.page.eval_on_selector_all("#benchmark-figure option", "o => o.map(e => e.value)")
    grouped = groups(RESULTS["records"])
    assert len(options) == len(grouped)
    for (family, scene, width, height), records in grouped.items():
        section.page.select_option("#benchmark-figure select", f"{family}|{scene}|{width}x{height}")
        rows = section.page.eval_on_selector_all(
            "#benchmark-figure details.front tbody tr", "rs => rs.map(r => r.cells[0].textContent)"
        )
        front = front_of(records, "flip_p99", time="time_ratio")
        assert rows == [f"{r['method']}, {r['setting']}" for r in front], (family, scene, width)


def test_each_method_has_a_marker_of_its_own(section):
    """Issue 23, item 19: the legend shows each method of the panel with its marker, and
    no two methods of the results share both colour (i mod 10) and shape (i mod 9)."""
    methods = list(dict.fromkeys(r["method"] for r in RESULTS["records"]))
    assert len({(i % 10, i % 9) for i in range(len(methods))}) == len(methods)
    key = section.page.eval_on_selector("#benchmark-figure select", "s => s.value")
    family, scene, size = key.split("|")
    panel = {
        r["method"]
        for r in RESULTS["records"]
        if (r["family"], r["scene"], f"{r['width']}x{r['height']}") == (family, scene, size)
        and r["flip_p99"] is not None
    }
    items = section.page.eval_on_selector_all("#benchmark-figure .legend li", "ls => ls.map(l => l.textContent)")
    assert sorted(items) == sorted(panel)
    assert section.page.locator("#benchmark-figure .legend canvas.swatch-marker").count() == len(panel)


def test_a_phone_can_tap_a_point_and_read_the_axis(chromium, site_origin):
    """At 390 px: the x axis's labels do not run together, and a finger's tap on a point
    reads its setting (issue 23, item 19)."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html#performance", viewport=(390, 844))
    opened.page.locator("#benchmark-figure").scroll_into_view_if_needed()
    opened.page.wait_for_function("document.querySelector('#benchmark-figure .live').textContent.length > 0")
    layout = json.loads(opened.page.eval_on_selector("#benchmark-figure canvas", "c => c.dataset.layout"))
    labels = layout["labels"]
    assert len(labels) >= 2 and all(a[1] + 4 <= b[0] for a, b in zip(labels, labels[1:])), labels
    x, y = layout["points"][0]
    opened.page.eval_on_selector(
        "#benchmark-figure canvas",
        """(c, [x, y]) => { const b = c.getBoundingClientRect();
            c.dispatchEvent(new PointerEvent('pointerdown', { clientX: b.left + x + 3, clientY: b.top + y - 3,
                                                               pointerType: 'touch', bubbles: true })); }""",
        [x, y],
    )
    tip = opened.page.locator("#benchmark-figure .point-tip")
    assert tip.is_visible() and "times the baseline's time" in tip.inner_text()
    opened.close()
