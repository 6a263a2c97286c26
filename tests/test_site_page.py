"""The article in headless Chromium: it loads cleanly, every demo draws, the controls
act, state survives in the URL, a lost context comes back, and people who ask for less
motion or have no WebGL2 are served."""

from __future__ import annotations

import math
from urllib.parse import parse_qs, urlparse

import numpy as np
import pytest
from image_checks import assert_informative
from site_page import OpenedPage

from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
SANDBOX = "#sandbox .demo-view"
SANDBOX_CANVAS = "#sandbox canvas"
TAPS = "#taps .demo-view"


@pytest.fixture
def article(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#sandbox")
    opened.wait_frames(SANDBOX)
    # The tests act once the held view is refined. While it refines, every frame blocks
    # the page for its GPU time (software compositing reads each WebGL frame back, 350 ms
    # on SwiftShader): a reader's click is still handled within 0.6 s (measured with
    # page.mouse.click), but Playwright's checks before a click wait for several frames
    # each and a radio's check() took up to 47 s (2026-12-18).
    opened.wait_settled()
    yield opened
    opened.close()


def test_loads_without_messages_and_with_webgl2(article, site_origin):
    assert article.page.evaluate("!!document.createElement('canvas').getContext('webgl2')")
    article.page.wait_for_timeout(300)
    assert article.own_messages() == []
    foreign = [u for u in article.requests if not (u.startswith(site_origin) or u.startswith("data:"))]
    assert foreign == [], f"fetched from another origin: {foreign}"


def test_equations_are_typeset_at_build_time(article):
    assert article.page.locator(".katex").count() > 20
    scripts = article.page.eval_on_selector_all("script[src]", "s => s.map(e => e.src)")
    assert not any("katex" in s for s in scripts)
    assert article.page.locator("text=$$").count() == 0


def test_every_demo_draws_a_real_picture(article):
    image = article.canvas(SANDBOX_CANVAS)
    assert_informative(image, "sandbox canvas")
    # Its refinement of the held view done: until then each frame rewrites the status
    # beneath the picture, the section's box moves and the screenshot waits for it to hold.
    article.wait_settled()
    article.screenshot("#sandbox", "sandbox")
    article.page.locator("#taps").scroll_into_view_if_needed()
    article.wait_frames(TAPS)
    assert_informative(article.canvas("#taps canvas"), "taps canvas")
    article.screenshot("#taps", "taps")
    for figure in ("#transmittance-figure", "#phase-figure", "#froxel-figure"):
        article.page.locator(figure).scroll_into_view_if_needed()
        article.page.locator(f"{figure}[data-mounted=true]").wait_for()  # mounted as it comes near
        assert_informative(article.canvas(f"{figure} canvas"), figure)
        label = article.page.eval_on_selector(f"{figure} canvas", "c => c.getAttribute('aria-label')")
        assert len(label) > 40, "figure without a text alternative"
        article.screenshot(figure, figure.lstrip("#"))


def test_the_froxel_figure_follows_its_slices(article):
    """The grid figure redraws with the slice count, and its text says the slices' depths
    by the shaders' rule (lib/froxel_grid.glsl): the last slice of 64 out to 60 m from a
    1 m first slice is 60 (1 - 60^(-1/63)) = 3.8 m deep."""
    figure = "#froxel-figure"
    article.page.locator(figure).scroll_into_view_if_needed()
    article.page.locator(f"{figure}[data-mounted=true]").wait_for()
    before = article.canvas(f"{figure} canvas")
    assert "the last 3.8 m" in article.page.locator(f"{figure} .live").inner_text()
    slider = article.page.locator(f"{figure} input[name=froxel_slices]")
    spec = MANIFEST.params["froxel_slices"]  # a count over two decades: a log-scale slider of 1000 positions
    slider.fill(str(round(1000 * math.log(8 / spec.min) / math.log(spec.max / spec.min))))
    slider.dispatch_event("input")
    article.page.wait_for_timeout(100)
    assert np.abs(article.canvas(f"{figure} canvas") - before).max() > 0.05
    assert "8 slices from the eye" in article.page.locator(f"{figure} .live").inner_text()


def test_sliders_change_the_picture_and_work_from_the_keyboard(article):
    before = article.canvas(SANDBOX_CANVAS)
    frames = article.frames(SANDBOX)
    slider = article.page.locator("#sandbox input[name=decay]")
    slider.focus()
    for _ in range(30):
        article.page.keyboard.press("ArrowLeft")
    article.wait_frames(SANDBOX, frames + 1)
    article.page.wait_for_timeout(200)
    after = article.canvas(SANDBOX_CANVAS)
    assert float(slider.input_value()) < MANIFEST.params["decay"].default
    assert np.abs(after - before).max() > 0.05, "moving decay left the picture as it was"
    labels = article.page.eval_on_selector_all(
        "#sandbox .controls input, #sandbox .controls select", "els => els.map(e => e.labels && e.labels.length)"
    )
    assert all(labels), "a control without a label"


def test_every_shader_parameter_has_a_control(article):
    names = set(article.page.eval_on_selector_all("#sandbox .controls [name]", "els => els.map(e => e.name)"))
    for pass_name in ("radial_blur", "occlusion", "display"):
        for name, param in MANIFEST.passes[pass_name].params.items():
            if not param.from_scene:
                assert name in names, f"no control for {name}"
    # The composite's upsample, near-light box and held-view mean go with the blur's rays;
    # its method stays screen in the sandbox (the ray-marching demo has the fog), and
    # accumulate is the "Refine a held view" button's; frame is the pipeline's counter.
    assert {"rays_upsample", "denoise_taps", "near_light_radius", "accumulate_frames"} <= names
    assert not {"method", "accumulate", "frame"} & names
    assert (
        article.page.locator("#sandbox button", has_text="Refine a held view").get_attribute("aria-pressed") == "true"
    )
    # samples spans 1 to 4096: its slider moves on a log scale and holds the value itself.
    value, text = article.page.eval_on_selector(
        "#sandbox input[name=samples]", "e => [e.dataset.value, e.getAttribute('aria-valuetext')]"
    )
    assert int(value) == MANIFEST.params["samples"].default and text.startswith(value)


def test_inspector_shows_each_stage_and_runs_only_what_it_needs(article):
    seen = {}
    for stage in ("occlusion", "rays", "scene", "composite"):
        frames = article.frames(SANDBOX)
        article.page.locator(f"#sandbox input[name=stage][value={stage}]").check()
        article.wait_frames(SANDBOX, frames + 1)
        seen[stage] = article.canvas(SANDBOX_CANVAS)
        assert_informative(seen[stage], f"stage {stage}")
    passes = article.page.eval_on_selector("#sandbox", "e => e.dataset.passes")
    assert passes == "scene,occlusion,radial_blur,composite"
    article.page.locator("#sandbox input[name=stage][value=scene]").check()
    article.page.wait_for_timeout(300)
    assert article.page.eval_on_selector("#sandbox", "e => e.dataset.passes") == "scene"
    assert np.abs(seen["occlusion"] - seen["composite"]).max() > 0.1


def test_rays_at_a_reduced_resolution_fill_the_view(chromium, site_origin):
    """The rays alone at half and quarter resolution are stretched to the canvas: the
    display pass reads texel for texel, so unstretched they filled only the bottom-left
    quarter or sixteenth of it. Against the full-resolution rays, as displayed (8 bit):
    measured mean difference 4.3e-4 (half) and 1.2e-3 (quarter) on window_wall, where the
    rays' mean is 0.086 and the unstretched view was black over 3/4 or 15/16 of it."""
    shown = {}
    for resolution in ("full", "half", "quarter"):
        opened = OpenedPage(chromium, f"{site_origin}/index.html?stage=rays&rays_resolution={resolution}#sandbox")
        opened.wait_frames(SANDBOX)
        shown[resolution] = opened.canvas(SANDBOX_CANVAS)
        assert opened.own_messages() == []
        opened.close()
    assert_informative(shown["full"], "full-resolution rays")
    for resolution in ("half", "quarter"):
        difference = float(np.abs(shown[resolution] - shown["full"]).mean())
        assert difference < 0.01, f"rays at {resolution} resolution: mean difference {difference:.3g} from full"


def test_split_view_compares_two_settings(article):
    page = article.page
    # The split view draws single frames (a held view's refinement would mix the halves):
    # compare it with a single frame.
    page.locator("#sandbox button", has_text="Refine a held view").click()
    article.wait_settled()
    before = article.canvas(SANDBOX_CANVAS)
    frames = article.frames(SANDBOX)
    page.locator("#sandbox button", has_text="Pin these settings").click()
    # One change at a time: two requests within a frame are drawn as one (it timed out
    # waiting for a second frame when the pin and the key came that close).
    article.wait_frames(SANDBOX, frames + 1)
    frames = article.frames(SANDBOX)
    slider = page.locator("#sandbox input[name=exposure]")
    slider.focus()
    page.keyboard.press("End")
    article.wait_frames(SANDBOX, frames + 1)
    page.wait_for_timeout(300)
    after = article.canvas(SANDBOX_CANVAS)
    half = after.shape[1] // 2
    # Right: the pinned settings, as before. Left: the live ones, at maximum exposure.
    assert np.abs(after[:, half + 1 :] - before[:, half + 1 :]).max() <= 1 / 255
    assert after[:, :half].mean() > before[:, :half].mean() + 0.02
    # The picture says which half is which (issue 23, item 22).
    left, right = page.locator("#sandbox .split-label.left"), page.locator("#sandbox .split-label.right")
    assert left.is_visible() and "live" in left.inner_text() and right.is_visible() and "pinned" in right.inner_text()
    assert left.bounding_box()["x"] < right.bounding_box()["x"]
    article.screenshot("#sandbox .demo-view", "sandbox-split")
    page.locator("#sandbox button", has_text="Unpin the right half").click()
    assert left.is_hidden() and right.is_hidden()


def test_a_preset_is_named_only_while_its_values_are_shown(article):
    """Issue 23, item 22: after a preset is picked and then a slider moved, the menu no
    longer names the preset."""
    page = article.page
    picker = page.locator("#sandbox-preset")
    picker.select_option(index=1)
    assert picker.input_value() == "0"
    slider = page.locator("#sandbox input[name=exposure]")
    slider.focus()
    page.keyboard.press("ArrowRight")
    assert picker.input_value() == ""


def test_url_keeps_the_state(chromium, site_origin, article):
    page = article.page
    article.unfold("#sandbox")
    page.locator("#sandbox select[name=mode]").select_option("classic")
    page.locator("#sandbox-scene").select_option("forest")
    page.wait_for_function("location.search.includes('scene=forest') && location.search.includes('mode=classic')")
    query = parse_qs(urlparse(page.url).query)
    assert query["mode"] == ["classic"] and query["scene"] == ["forest"] and len(query["camera"][0].split(",")) == 6
    again = OpenedPage(chromium, page.url)
    again.wait_frames(SANDBOX)
    assert again.page.locator("#sandbox select[name=mode]").input_value() == "classic"
    assert again.page.locator("#sandbox-scene").input_value() == "forest"
    assert again.page.locator("#sandbox .notice").is_hidden()
    again.close()


def test_invalid_url_values_fall_back_to_defaults_with_a_notice(chromium, site_origin):
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html?decay=7&samples=abc&density=NaN&mode=fast&scene=moon&bogus=1#sandbox"
    )
    opened.wait_frames(SANDBOX)
    notice = opened.page.locator("#sandbox .notice")
    assert notice.is_visible()
    text = notice.inner_text()
    for word in ("decay", "samples", "density", "mode", "moon", "bogus"):
        assert word in text
    assert float(opened.page.locator("#sandbox input[name=decay]").input_value()) == MANIFEST.params["decay"].default
    assert (
        int(opened.page.eval_on_selector("#sandbox input[name=samples]", "e => e.dataset.value"))
        == MANIFEST.params["samples"].default
    )
    assert_informative(opened.canvas(SANDBOX_CANVAS), "sandbox after a bad URL")
    opened.close()


def test_orbit_by_dragging_moves_the_camera(article):
    page = article.page
    before = parse_qs(urlparse(page.url).query).get("camera")
    box = page.locator(SANDBOX_CANVAS).bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] / 2 + 120, box["y"] + box["height"] / 2 + 30, steps=6)
    page.mouse.up()
    page.mouse.wheel(0, 300)
    page.wait_for_function(
        "([b]) => new URLSearchParams(location.search).get('camera') !== b", arg=[before and before[0]]
    )
    after = parse_qs(urlparse(page.url).query)["camera"]
    assert after != before


def test_lost_context_is_restored_without_reload(article):
    page = article.page
    frames = article.frames(SANDBOX)
    page.evaluate("""() => {
        const gl = document.querySelector('#sandbox canvas').getContext('webgl2');
        window.__lose = gl.getExtension('WEBGL_lose_context');
        window.__lose.loseContext();
    }""")
    page.wait_for_function("document.querySelector('#sandbox .demo-view').dataset.context === 'lost'")
    page.evaluate("window.__lose.restoreContext()")
    page.wait_for_function("document.querySelector('#sandbox .demo-view').dataset.context === 'restored'")
    article.wait_frames(SANDBOX, frames + 1)
    assert_informative(article.canvas(SANDBOX_CANVAS), "sandbox after context restore")
    assert [m for m in article.own_messages() if "CONTEXT_LOST" not in m] == []


def test_reduced_motion_renders_only_on_change(article):
    """A held view is refined (accumulate_frames frames of jittered taps), then the
    sandbox draws nothing until something changes; a change starts the refinement again."""
    frames = MANIFEST.defaults("composite")["accumulate_frames"]
    refined = f"() => document.querySelector('#sandbox').dataset.refined === '{frames}'"
    article.page.wait_for_function(refined, timeout=60000)
    settled = article.frames(SANDBOX)
    article.page.wait_for_timeout(1000)
    assert article.frames(SANDBOX) == settled, "frames drawn while nothing changed"
    assert "refined: the mean of" in article.page.text_content("#sandbox .status")
    assert article.page.locator("#sandbox button", has_text="Move the sun").is_visible()
    article.page.locator("#sandbox input[name=exposure]").focus()
    article.page.keyboard.press("ArrowRight")
    article.page.wait_for_function("() => Number(document.querySelector('#sandbox').dataset.refined) < 3")
    article.page.wait_for_function(refined, timeout=60000)


def test_refining_a_held_view_brings_it_closer_to_converged(chromium, site_origin):
    """The sandbox's refined frame is closer to the converged picture (128 graded taps at
    full resolution: the benchmark measured 32 of them within HDR-FLIP 0.006 of the
    4096-tap integral) than its first frame; the benchmark's held-view cases measure how
    much closer."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html?scene=colonnade#sandbox")
    opened.wait_frames(SANDBOX)
    first = opened.canvas(SANDBOX_CANVAS)
    frames = MANIFEST.defaults("composite")["accumulate_frames"]
    opened.page.wait_for_function(
        f"() => document.querySelector('#sandbox').dataset.refined === '{frames}'", timeout=60000
    )
    refined = opened.canvas(SANDBOX_CANVAS)
    # Its first frame, before any refinement joins it (which would change it little).
    opened.page.goto(f"{site_origin}/index.html?scene=colonnade&samples=128&rays_resolution=full&tap_cutoff=0#sandbox")
    opened.wait_frames(SANDBOX, 1, timeout=120000)
    converged = opened.canvas(SANDBOX_CANVAS)
    assert_informative(converged, "converged sandbox")
    assert np.abs(refined - converged).mean() < np.abs(first - converged).mean()
    opened.close()


def test_without_reduced_motion_the_sun_moves(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#sandbox", reduced_motion="no-preference")
    opened.wait_frames(SANDBOX)
    frames = opened.frames(SANDBOX)
    opened.page.wait_for_timeout(1500)
    assert opened.frames(SANDBOX) > frames + 2
    opened.page.locator("#sandbox button", has_text="Pause the sun").click()
    opened.close()


def test_offscreen_demo_pauses(article):
    frames_taps = article.frames(TAPS)
    assert frames_taps == 0, "the taps figure drew before it was on screen"


def test_taps_figure_answers_a_click(article):
    page = article.page
    article.wait_settled()
    page.locator("#taps").scroll_into_view_if_needed()
    article.wait_frames(TAPS)
    box = page.locator("#taps canvas").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.1, box["y"] + box["height"] * 0.9)
    page.wait_for_timeout(300)
    caption = page.locator("#taps .live").inner_text()
    assert "Pixel at (0.10, 0.10)" in caption and "closer together toward the sun" in caption, caption
    assert page.eval_on_selector("#taps", "e => e.dataset.taps") == str(16)
    graded = page.eval_on_selector_all(
        "#taps .overlay .tap", "ts => ts.map(t => [+t.getAttribute('cx'), +t.getAttribute('cy')])"
    )
    assert len(graded) == 16
    # Graded taps crowd toward the sun; evenly spaced ones do not (the sun is up and right
    # of this pixel, so the taps' spacing along the line shrinks, then stays equal).
    page.locator("#taps select[name=tap_spacing]").select_option("uniform")
    page.wait_for_function("() => document.querySelector('#taps .live').textContent.includes('evenly spaced')")
    even = page.eval_on_selector_all(
        "#taps .overlay .tap", "ts => ts.map(t => [+t.getAttribute('cx'), +t.getAttribute('cy')])"
    )

    def gaps(taps):
        return np.hypot(*np.diff(np.array(taps), axis=0).T)

    assert gaps(graded)[-1] < 0.5 * gaps(graded)[0], gaps(graded)
    np.testing.assert_allclose(gaps(even), gaps(even)[0], rtol=1e-3)


def test_taps_figure_accumulates_a_held_view(article):
    """With accumulation on, a held view goes on drawing jittered frames into the mean
    until accumulate_frames, then stops; the picture changes from the single frame."""
    page = article.page
    article.wait_settled()  # the sandbox's own refinement done: the CPU is the figure's
    page.locator("#taps").scroll_into_view_if_needed()
    article.wait_frames(TAPS)
    frames = article.frames(TAPS)
    page.locator("#taps select[name=view]").select_option("composite")
    article.wait_frames(TAPS, frames + 1, timeout=60000)
    page.wait_for_timeout(300)
    single = article.canvas("#taps canvas")
    page.locator("#taps button", has_text="Accumulate").click()
    mean = MANIFEST.defaults("composite")["accumulate_frames"]
    page.wait_for_function(
        f"() => document.querySelector('#taps .live').textContent.includes('the mean of {mean} frames')", timeout=120000
    )
    settled = article.frames(TAPS)
    page.wait_for_timeout(500)
    assert article.frames(TAPS) == settled, "drawing went on after the mean was full"
    assert np.abs(article.canvas("#taps canvas") - single).max() > 0


def test_without_webgl2_each_demo_shows_a_still_and_a_reason(launch, site_origin):
    browser = launch("swiftshader", ["--disable-webgl", "--disable-3d-apis"])
    opened = OpenedPage(browser, f"{site_origin}/index.html")
    opened.page.wait_for_selector("#sandbox img.still")
    for demo in ("#sandbox", "#taps"):
        opened.page.locator(demo).scroll_into_view_if_needed()
        assert opened.page.locator(f"{demo} .reason").inner_text().startswith("WebGL2 is not available")
        opened.page.wait_for_function("(s) => document.querySelector(`${s} img.still`).complete", arg=demo)
        assert opened.page.eval_on_selector(f"{demo} img.still", "i => i.naturalWidth > 0")
    # The control panel is really hidden: [hidden] wins over its class's display: grid.
    assert opened.page.locator("#sandbox .controls").is_hidden()
    assert opened.own_messages() == []
    opened.close()


def test_pixel_ratio_is_capped_and_resizing_redraws(chromium, site_origin):
    # 800 px tall, the sandbox alone in view (at 1400 the ray-marching demo drew too, at
    # twice the pixel ratio, and the test took 149 s).
    context = chromium.new_context(
        viewport={"width": 900, "height": 800}, device_scale_factor=3, reduced_motion="reduce"
    )
    page = context.new_page()
    page.goto(f"{site_origin}/index.html#sandbox")
    page.wait_for_function("Number(document.querySelector('#sandbox .demo-view').dataset.frames || 0) >= 1")
    width, css = page.eval_on_selector(SANDBOX_CANVAS, "c => [c.width, c.clientWidth]")
    assert width == round(css * 2), f"drawing buffer {width} for {css} CSS px at ratio 3: not capped at 2"
    frames = int(page.eval_on_selector(SANDBOX, "e => e.dataset.frames"))
    page.set_viewport_size({"width": 600, "height": 800})
    page.wait_for_function(
        "([n]) => Number(document.querySelector('#sandbox .demo-view').dataset.frames) > n", arg=[frames]
    )
    new_width, new_css = page.eval_on_selector(SANDBOX_CANVAS, "c => [c.width, c.clientWidth]")
    assert new_css < css and new_width == round(new_css * 2)
    context.close()
