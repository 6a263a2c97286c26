"""The page opened at a demo draws that demo first (ui/lazy_mount.js; issue 23, item 15's
first frame): the other demos near it load their code only after its first frame, and a
figure far from the view is mounted only when the reader comes near it, and the formulas'
hidden MathML joins the layout after that frame. On a software GPU
each demo's code, context and shaders hold the page's one thread for a few hundred ms."""

from __future__ import annotations

from site_page import OpenedPage


def chunk_starts(page, *names: str) -> dict[str, float]:
    """When the page began fetching each named chunk (ms from its navigation)."""
    return page.evaluate(
        """(names) => Object.fromEntries(names.map((n) => [n, (performance.getEntriesByType('resource')
             .find((r) => r.name.split('/').pop().startsWith(n + '-')) || {}).startTime ?? null]))""",
        list(names),
    )


# At the sandbox's first frame: how many formulas' MathML had joined the layout.
COUNT_MATHML_AT_FIRST_FRAME = """
document.addEventListener("demo-first-frame", () => {
  window.mathmlAtFirstFrame ??= [...document.querySelectorAll(".katex-mathml")].filter(
    (e) => getComputedStyle(e).display !== "none").length;
}, true);
"""


def test_the_demo_opened_at_is_drawn_before_the_others_load(chromium, site_origin):
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html#sandbox", viewport=(1280, 900), init_script=COUNT_MATHML_AT_FIRST_FRAME
    )
    page = opened.page
    page.wait_for_function("document.querySelector('#sandbox .demo-view').dataset.firstFrameMs", timeout=60_000)
    first_frame = float(page.eval_on_selector("#sandbox .demo-view", "e => e.dataset.firstFrameMs"))
    # The taps figure sits just above the sandbox: near, so it loads, but after that frame.
    page.wait_for_function(
        "performance.getEntriesByType('resource').some((r) => r.name.split('/').pop().startsWith('taps_figure-'))",
        timeout=60_000,
    )
    starts = chunk_starts(page, "taps_figure")
    assert starts["taps_figure"] is not None, "the taps figure near the sandbox never loaded"
    assert starts["taps_figure"] >= first_frame, (starts, first_frame)
    # The Beer-Lambert figure, near the top of the page, is a whole article away: not mounted
    # (its legend is the mount's), until the reader scrolls to it.
    legend = page.locator("#transmittance-figure .legend li")
    assert legend.count() == 0
    page.locator("#transmittance-figure").scroll_into_view_if_needed()
    legend.first.wait_for()
    assert legend.count() == 3
    # The formulas' MathML (for assistive technology) waited for the first frame, and is
    # all there soon after it, laid out (ui/deferred_mathml.js).
    assert page.evaluate("window.mathmlAtFirstFrame") == 0
    page.wait_for_function("document.querySelectorAll('.katex-mathml:not([data-shown])').length === 0", timeout=20_000)
    displayed = page.evaluate(
        "[...document.querySelectorAll('.katex-mathml')].map((e) => getComputedStyle(e).display !== 'none')"
    )
    assert len(displayed) > 100 and all(displayed), f"{sum(displayed)} of {len(displayed)} shown"
    assert opened.own_messages() == []
    opened.close()
