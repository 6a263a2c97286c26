"""The site as a reader meets it, in headless Chromium on a phone (390x844) and a desktop
(1440x900): every page fits the width, the navigation reaches every page, the wheel
scrolls the page over a demo until zoom is engaged, the camera keeps out of the floor
and the geometry, a demo's picture stays in view while its controls are used, the frame
time shown is the real one, live regions speak only of settled states, the sun's sway
keeps the sun in sight, and every "try this look" link opens its preset."""

from __future__ import annotations

import math
from urllib.parse import parse_qs, urlparse

import numpy as np
import pytest
from image_checks import assert_informative
from site_page import OpenedPage

VIEWPORTS = {"phone": (390, 844), "desktop": (1440, 900)}
PAGES = ("index.html", "games.html", "shader_sandbox.html")
SANDBOX = "#sandbox .demo-view"
SANDBOX_CANVAS = "#sandbox canvas"
# site/src/ui/camera_limits.js: MARGIN above the floor; the URL keeps 3 decimals.
FLOOR_MARGIN = 0.15


def camera_of(page) -> np.ndarray:
    return np.array([float(x) for x in parse_qs(urlparse(page.url).query)["camera"][0].split(",")])


@pytest.mark.parametrize("viewport", VIEWPORTS, ids=list(VIEWPORTS))
@pytest.mark.parametrize("name", PAGES)
def test_no_page_overflows_sideways(chromium, site_origin, name, viewport):
    opened = OpenedPage(chromium, f"{site_origin}/{name}", viewport=VIEWPORTS[viewport])
    # Scroll through, so that what mounts as the reader comes near it (ui/lazy_mount.js:
    # demos, figures) has mounted its controls; then wait until nothing is pending. (It
    # waited for the network to be idle first, which once took over 30 s in a whole run.)
    height = opened.page.evaluate("document.documentElement.scrollHeight")
    for y in range(0, height, VIEWPORTS[viewport][1]):
        opened.page.evaluate(f"window.scrollTo(0, {y})")
        opened.page.wait_for_timeout(150)
    opened.page.wait_for_function("!document.querySelector('[data-mounted=pending]')", timeout=90_000)
    scroll, client = opened.page.evaluate(
        "[document.documentElement.scrollWidth, document.documentElement.clientWidth]"
    )
    assert scroll <= client, f"{name} at {viewport}: {scroll} px of content in {client} px"
    wide = opened.page.evaluate("""() => [...document.querySelectorAll('body *')]
        .filter(e => e.getBoundingClientRect().right > document.documentElement.clientWidth + 1
                     // (wide content scrolling in its own box, tables, code, is fine; KaTeX's
                     // hidden MathML and its clipped SVG strokes are not seen)
                     && !e.closest('.table-scroll, .cm-scroller, pre, .katex-display, .katex-mathml, .katex svg'))
        .map(e => `${e.tagName}.${e.getAttribute('class')} in #${e.closest('[id]')?.id}`).slice(0, 5)""")
    assert wide == [], f"{name} at {viewport}: wider than the page: {wide}"
    assert [m for m in opened.own_messages() if "GL Driver" not in m] == []
    opened.close()


def test_navigation_reaches_every_page(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html", viewport=VIEWPORTS["phone"])
    page = opened.page
    nav = page.locator("nav.site-nav")
    assert nav.locator("[aria-current=page]").inner_text() == "Home"
    nav.get_by_role("link", name="Games").click()
    page.wait_for_url("**/games.html")
    assert page.locator("nav.site-nav [aria-current=page]").inner_text() == "Games"
    assert page.locator("article.game").count() >= 10
    page.locator("nav.site-nav").get_by_role("link", name="Shader Sandbox").click()
    page.wait_for_url("**/shader_sandbox.html")
    assert page.locator("nav.site-nav [aria-current=page]").inner_text() == "Shader Sandbox"
    page.locator("nav.site-nav").get_by_role("link", name="Home").click()
    page.wait_for_url("**/index.html")
    assert page.locator("h1").inner_text() == "God rays"
    assert page.locator("nav.site-nav a[href*=passes]").count() == 0, "the pass lab is a test page"
    opened.close()


@pytest.fixture
def sandbox(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#sandbox", viewport=VIEWPORTS["desktop"])
    opened.wait_frames(SANDBOX)
    yield opened
    opened.close()


def test_wheel_scrolls_the_page_until_zoom_is_engaged(sandbox):
    page = sandbox.page
    page.wait_for_function("new URLSearchParams(location.search).get('camera')")
    camera = camera_of(page)
    box = page.locator(SANDBOX_CANVAS).bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    scrolled = page.evaluate("window.scrollY")
    page.mouse.wheel(0, 400)
    page.wait_for_timeout(400)
    assert page.evaluate("window.scrollY") > scrolled, "the wheel over the picture did not scroll the page"
    assert page.locator("#sandbox .wheel-hint").is_visible(), "no hint saying how to zoom"
    assert np.array_equal(camera_of(page), camera), "the wheel zoomed before zoom was engaged"
    # Engaged by a click: now the wheel zooms and the page stays.
    box = page.locator(SANDBOX_CANVAS).bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    scrolled = page.evaluate("window.scrollY")
    page.mouse.wheel(0, -400)
    page.wait_for_function(
        "([c]) => new URLSearchParams(location.search).get('camera') !== c",
        arg=[parse_qs(urlparse(page.url).query)["camera"][0]],
        timeout=5000,
    )
    assert page.evaluate("window.scrollY") == scrolled
    distance = lambda c: float(np.linalg.norm(c[:3] - c[3:]))  # noqa: E731
    assert distance(camera_of(page)) < distance(camera)


def test_camera_stays_out_of_the_floor_and_the_geometry(sandbox):
    page = sandbox.page
    page.wait_for_function("new URLSearchParams(location.search).get('camera')")
    start = camera_of(page)
    box = page.locator(SANDBOX_CANVAS).bounding_box()
    centre = (box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    for dy in (-400, -400, -400, 400, 400, 400, 400, 400):  # orbit far over the top and far under
        page.mouse.move(*centre)
        page.mouse.down()
        page.mouse.move(centre[0] + 60, centre[1] + dy, steps=8)
        page.mouse.up()
        page.wait_for_timeout(250)
        assert camera_of(page)[1] >= FLOOR_MARGIN - 1e-3, "the camera went under the floor"
    page.mouse.click(*centre)
    for _ in range(40):  # zoom in for a long time
        page.mouse.wheel(0, -600)
    page.wait_for_timeout(500)
    camera = camera_of(page)
    limit = np.linalg.norm(start[:3] - start[3:]) / 4
    assert np.linalg.norm(camera[:3] - camera[3:]) >= limit - 1e-2, "zoomed closer than the limit"
    assert camera[1] >= FLOOR_MARGIN - 1e-3
    assert_informative(sandbox.canvas(SANDBOX_CANVAS), "sandbox after a long drag and zoom")


@pytest.mark.parametrize("viewport", VIEWPORTS, ids=list(VIEWPORTS))
def test_the_picture_stays_in_view_while_a_control_has_focus(chromium, site_origin, viewport):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#sandbox", viewport=VIEWPORTS[viewport])
    opened.wait_frames(SANDBOX)
    opened.unfold("#sandbox")
    page = opened.page
    names = page.eval_on_selector_all(
        "#sandbox .controls input[type=range], #sandbox .controls select", "els => els.map(e => e.id)"
    )
    assert len(names) > 10
    for control in (names[0], names[len(names) // 2], names[-1]):
        page.locator(f"#{control}").focus()
        page.wait_for_timeout(100)
        top, bottom = page.eval_on_selector(
            SANDBOX_CANVAS, "c => [c.getBoundingClientRect().top, c.getBoundingClientRect().bottom]"
        )
        assert top >= -1 and bottom <= page.viewport_size["height"] + 1, (
            f"at {viewport}, with {control} focused the picture is at {top:.0f}..{bottom:.0f}"
        )
    opened.close()


def test_frame_time_shown_is_the_interval_between_presented_frames(chromium, site_origin):
    """With no GPU timer in this browser the demo shows the time between presented frames;
    either way it is within a factor of two of what a reader waits, measured here while the
    demo draws its first settling frames (with its history on: off, the default, it draws
    one frame and stops)."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html?temporal=on#raymarch", viewport=(560, 1200))
    page = opened.page
    page.locator("#raymarch .demo-view").scroll_into_view_if_needed()
    opened.wait_frames("#raymarch .demo-view")
    intervals = page.evaluate("""() => new Promise((done) => {
        const view = document.querySelector('#raymarch .demo-view');
        const times = [];
        setTimeout(() => done(null), 120000);  // never wait for ever: no frames is an answer
        new MutationObserver(() => {
            times.push(performance.now());
            if (times.length === 6) done(times.slice(1).map((t, i) => t - times[i]));
        }).observe(view, { attributes: true, attributeFilter: ['data-frames'] });
    })""")
    assert intervals is not None, "the demo drew fewer than 6 frames in 2 minutes while its history settled"
    waited = float(np.median(intervals))
    shown = float(page.eval_on_selector("#raymarch", "e => e.dataset.frameMs"))
    clock = page.eval_on_selector("#raymarch", "e => e.dataset.frameClock")
    assert clock in page.locator("#raymarch .status").inner_text()
    assert waited / 2 <= shown <= waited * 2, f"shows {shown:.1f} ms a frame; frames came every {waited:.1f} ms"
    opened.close()


def test_live_regions_announce_only_settled_states(chromium, site_origin):
    """Over 3 s of the sun's sway, every aria-live region together changes at most about
    once a second (it changed 50 times in 3 s when each frame's status was announced)."""
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html#sandbox", reduced_motion="no-preference", viewport=VIEWPORTS["desktop"]
    )
    opened.wait_frames(SANDBOX)
    page = opened.page
    changes = page.evaluate("""() => new Promise((done) => {
        let count = 0;
        const watch = new MutationObserver((records) => (count += records.length));
        for (const e of document.querySelectorAll('[aria-live]'))
            watch.observe(e, { childList: true, characterData: true, subtree: true });
        setTimeout(() => done(count), 3000);
    })""")
    assert opened.frames(SANDBOX) > 3, "the sun did not move"
    assert changes <= 4, f"{changes} announcements in 3 s"
    # Not by having none: the sandbox's status has its live region, and it speaks once the
    # sun stops (at most one SETTLE_MS, 1 s, later).
    assert page.locator("#sandbox [aria-live]").count() >= 1
    page.locator("#sandbox button", has_text="Pause the sun").click()
    page.wait_for_function(
        "() => document.querySelector('#sandbox [aria-live]').textContent.includes('Showing the')", timeout=5000
    )
    for canvas in page.eval_on_selector_all(
        "canvas", "cs => cs.map(c => [c.getAttribute('role'), c.getAttribute('aria-label')])"
    ):
        assert canvas[0] == "img" and len(canvas[1] or "") > 20, f"canvas without a role and label: {canvas}"
    opened.close()


def test_the_sun_sway_keeps_the_sun_in_sight(chromium, site_origin):
    """The default scene's sun sways where it stays on screen and unblocked: at every
    moment sampled over 3 s, the picture is near white at the sun's screen position."""
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html#sandbox", reduced_motion="no-preference", viewport=VIEWPORTS["desktop"]
    )
    opened.wait_frames(SANDBOX)
    page = opened.page
    azimuths = set()
    for _ in range(6):
        page.wait_for_timeout(500)
        image = opened.canvas(SANDBOX_CANVAS)
        u, v = (float(x) for x in page.eval_on_selector("#sandbox", "e => e.dataset.lightUv").split(","))
        height, width = image.shape[:2]
        x, y = int(u * width), int((1 - v) * height)
        around = image[max(y - 6, 0) : y + 7, max(x - 6, 0) : x + 7]
        assert around.size and around.min(axis=-1).max() > 0.95, f"no sun at ({u:.2f}, {v:.2f})"
        azimuths.add(page.locator("#sandbox input[name=sun-azimuth]").input_value())
    assert len(azimuths) > 2, "the sun did not sway"
    opened.close()


def test_setting_the_sun_stops_its_motion_and_says_so(chromium, site_origin):
    """Issue 23, item 16: the azimuth a reader sets while the sun sways is kept (the sway
    used to overwrite it within 200 ms): the motion stops, and the notice says why."""
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html#sandbox", reduced_motion="no-preference", viewport=VIEWPORTS["desktop"]
    )
    opened.wait_frames(SANDBOX)
    page = opened.page
    page.wait_for_function("document.querySelector('#sandbox button[aria-pressed=true]') !== null")
    slider = page.locator("#sandbox input[name=sun-azimuth]")
    slider.evaluate("(e) => { e.value = '20'; e.dispatchEvent(new Event('input', { bubbles: true })); }")
    page.wait_for_timeout(800)
    assert float(slider.input_value()) == 20.0, "the sway overwrote the azimuth the reader set"
    assert "stopped moving" in page.locator("#sandbox .notice").inner_text()
    assert page.locator("#sandbox button", has_text="Move the sun").get_attribute("aria-pressed") == "false"
    opened.close()


def test_every_try_this_look_link_opens_its_preset(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/games.html", viewport=VIEWPORTS["desktop"])
    links = opened.page.eval_on_selector_all(
        "article.game",
        """arts => arts.map(a => [
        a.id, a.querySelector('a.try')?.getAttribute('href'), a.querySelector('.source a')?.href,
        a.querySelector('.family').textContent])""",
    )
    assert len(links) >= 10
    for game, href, source, family in links:
        assert source, f"{game}: needs a linked source"
        if family == "Not published":  # no technique to show: no look either
            assert href is None, f"{game}: offers a look for a technique nobody published"
            continue
        assert href, f"{game}: needs a 'try this look' link"
        demo = "#" + urlparse(href).fragment
        # Each look opens the demo of its own family: screen space in the sandbox, marches and grids in
        # the ray-marching demo.
        expected = "#sandbox" if family.startswith("Screen space") else "#raymarch"
        assert family.startswith(("Screen space", "Ray marching")) and demo == expected, f"{game}: links to {demo}"
        opened.page.goto(f"{site_origin}/{href.lstrip('./')}")
        opened.wait_frames(f"{demo} .demo-view" if demo == "#raymarch" else SANDBOX)
        notice = opened.page.locator("#sandbox .notice[role=status]")
        assert notice.is_hidden(), f"{game}: {notice.inner_text()}"
        query = parse_qs(urlparse(href).query)
        if demo == "#sandbox":
            assert opened.page.locator("#sandbox-scene").input_value() == query["scene"][0]
        for name, (value,) in query.items():
            if name == "scene":
                continue
            shown = opened.page.eval_on_selector(f"{demo} [name={name}]", "e => e.dataset.value ?? e.value")
            assert shown == value or math.isclose(float(shown), float(value)), f"{game}: {name} is {shown}, not {value}"
        image = opened.canvas(f"{demo} canvas")
        assert_informative(image, f"{game}'s look")
        assert image.std() > 0.05, f"{game}'s look is nearly flat"
    assert opened.own_messages() == []
    opened.close()


def test_a_setting_past_the_frame_budget_asks_first(sandbox):
    """4096 taps at full resolution took 8.2 s a frame in SwiftShader, with the tab frozen:
    such a change waits for a yes, and "Go back" returns to the last picture's values."""
    page = sandbox.page
    sandbox.wait_settled()
    sandbox.unfold("#sandbox")
    page.locator("#sandbox select[name=rays_resolution]").select_option("full")
    sandbox.wait_settled()
    before = sandbox.canvas(SANDBOX_CANVAS)
    page.locator("#sandbox input[name=samples]").focus()
    page.keyboard.press("End")  # 4096 taps
    ask = page.locator("#sandbox .ask")
    ask.wait_for(state="visible", timeout=5000)
    assert "could take up to" in ask.inner_text()
    page.wait_for_timeout(500)
    assert np.array_equal(sandbox.canvas(SANDBOX_CANVAS), before), "drew the costly setting before the reader agreed"
    ask.get_by_role("button", name="Go back").click()
    ask.wait_for(state="hidden")
    assert page.eval_on_selector("#sandbox input[name=samples]", "e => e.dataset.value") == "32"


def test_a_phone_sees_the_figures_legend_and_that_equations_scroll(chromium, site_origin):
    """Issue 23, item 21, at 390 px: the Beer-Lambert figure's legend lies under its
    plot, not over the curves; a display equation wider than the column scrolls and
    shows a glow at the edge where it runs on."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html", viewport=VIEWPORTS["phone"])
    page = opened.page
    # The figure is mounted as the reader comes near it (ui/lazy_mount.js).
    page.locator("#transmittance-figure").scroll_into_view_if_needed()
    page.locator("#transmittance-figure[data-mounted=true]").wait_for()
    canvas = page.locator("#transmittance-figure canvas").bounding_box()
    legend = page.locator("#transmittance-figure .legend")
    assert legend.locator("li").count() == 3
    assert legend.bounding_box()["y"] >= canvas["y"] + canvas["height"] - 1
    wide = page.eval_on_selector_all(
        ".katex-display",
        """es => es.filter(e => e.scrollWidth > e.clientWidth + 1)
                 .map(e => getComputedStyle(e).backgroundImage)""",
    )
    assert wide, "no display equation overflows at 390 px: nothing to check"
    assert all(image.count("gradient") == 4 for image in wide), wide
    opened.close()
