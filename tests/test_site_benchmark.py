"""The article's performance section draws the committed benchmark results: a real chart,
one panel per group of the JSON, the same Pareto front (time ratio against FLIP's
99th percentile) as the harness computes, and the targets table."""

from __future__ import annotations

import json

import pytest
from image_checks import assert_informative
from site_page import OpenedPage

from py_reference.bench.targets import front_of, groups
from py_reference.paths import BENCHMARK_DIR

RESULTS = json.loads((BENCHMARK_DIR / "results.json").read_text())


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
