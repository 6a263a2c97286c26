"""The ray-marching demo in headless Chromium: it draws, shows its frame time, each
optimisation's control changes what it draws, and it compares with screen space. A
narrow page keeps SwiftShader's software march quick."""

from __future__ import annotations

import numpy as np
import pytest
from image_checks import assert_informative
from site_page import OpenedPage

from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR

RAYMARCH = "#raymarch .demo-view"
MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")


@pytest.fixture(scope="module")
def demo(chromium, site_origin):
    # The march: the optimisations below are its controls (the default, the sun in spans,
    # keeps only the spot's), and its frames are the quicker on SwiftShader, whose long
    # frames block the page (a locator's scroll timed out under the spans default).
    opened = OpenedPage(chromium, f"{site_origin}/index.html?integration=per_pixel#raymarch", viewport=(560, 1200))
    opened.page.locator(RAYMARCH).scroll_into_view_if_needed()
    opened.wait_frames(RAYMARCH)
    opened.unfold("#raymarch")
    yield opened
    opened.close()


def change(demo, name, value):
    frames = demo.frames(RAYMARCH)
    demo.page.locator(f"#raymarch select[name={name}]").select_option(value)
    # The demo draws only while its picture is on screen: look at it, as a reader would
    # (after the section's screenshot the page can rest with the picture scrolled away).
    demo.page.locator(RAYMARCH).scroll_into_view_if_needed()
    demo.wait_frames(RAYMARCH, frames + 1)
    demo.page.wait_for_timeout(100)
    return demo.canvas("#raymarch canvas")


def test_draws_with_its_frame_time(demo):
    demo.page.wait_for_function("Number(document.querySelector('#raymarch').dataset.frameMs) > 0")
    assert_informative(demo.canvas("#raymarch canvas"), "ray-marching demo")
    status = demo.page.locator("#raymarch .status").inner_text()
    assert "ms" in status
    # Its resolution auto chose as the harness would for its drawing buffer's size.
    size = tuple(demo.page.eval_on_selector("#raymarch canvas", "c => [c.width, c.height]"))
    chosen = MANIFEST.get_pass("volumetric").by_rays_choice(size)
    assert demo.page.eval_on_selector("#raymarch", "r => r.dataset.marchResolution") == chosen, size
    assert f"marched at {chosen} resolution (auto)" in status, status
    demo.screenshot("#raymarch", "raymarch")


def test_each_optimisation_changes_the_picture(demo):
    # The history is off by default, so each change draws one frame, not a settling run.
    # It goes on last, over jittered frames (a history of identical frames blends to the
    # same picture), and off again, so that the views below draw one frame each.
    before = demo.canvas("#raymarch canvas")
    # resolution quarter first: auto is half or full by the canvas's size (full on this
    # narrow page, with nothing to upsample), and quarter is neither.
    changes = (("jitter", "none"), ("resolution", "quarter"), ("upsample", "bilinear"), ("jitter", "blue_noise"))
    for name, value in changes + (("temporal", "on"), ("temporal", "off")):
        after = change(demo, name, value)
        assert np.abs(after - before).max() > 1 / 255, f"{name}={value} changed nothing"
        before = after
    after = change(demo, "march_view", "steps")
    assert np.abs(after - before).max() > 0.05, "the steps view looks like the light"
    before = change(demo, "march_view", "light")
    after = change(demo, "method", "screen")
    assert np.abs(after - before).max() > 0.05
    assert demo.own_messages() == []


def test_compares_with_screen_space(demo):
    frames = demo.frames(RAYMARCH)
    demo.page.locator("#raymarch button", has_text="Compare with screen space").click()
    demo.wait_frames(RAYMARCH, frames + 1)
    assert "Left: screen-space rays" in demo.page.locator("#raymarch .status").inner_text()
    demo.screenshot("#raymarch .demo-view", "raymarch-compare")


def test_the_froxel_grid_is_a_method_of_its_own(demo):
    """integration froxel: another picture, the march's own controls (steps) hidden and
    the grid's shown; back to per_pixel, the other way round."""
    before = change(demo, "integration", "per_pixel")
    steps = demo.page.locator("#raymarch input[name=steps]").locator("xpath=ancestor::*[contains(@class,'control')][1]")
    slices = demo.page.locator("#raymarch input[name=froxel_slices]").locator(
        "xpath=ancestor::*[contains(@class,'control')][1]"
    )
    assert steps.is_visible() and not slices.is_visible()
    after = change(demo, "integration", "froxel")
    assert_informative(after, "froxel fog")
    assert np.abs(after - before).max() > 1 / 255, "the grid drew what the march did"
    assert slices.is_visible() and not steps.is_visible()
    demo.screenshot("#raymarch", "raymarch-froxel")
    assert "ms" in demo.page.locator("#raymarch .status").inner_text()
    assert "fitProblem" not in demo.page.eval_on_selector("#raymarch", "e => JSON.stringify(e.dataset)")
    change(demo, "integration", "per_pixel")
    assert steps.is_visible()
    assert demo.own_messages() == []


def test_its_settings_live_in_the_address(chromium, site_origin):
    """Issue 23, item 18: a change to the ray-marching demo is in the address (with
    #raymarch), a reload brings it back, and the sandbox neither takes it nor warns."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html#raymarch", viewport=(560, 1200))
    opened.page.locator(RAYMARCH).scroll_into_view_if_needed()
    opened.wait_frames(RAYMARCH)
    change(opened, "temporal", "on")
    opened.page.wait_for_function("location.search.includes('temporal=on') && location.hash === '#raymarch'")
    link = opened.page.url
    opened.page.goto(link)
    opened.page.locator(RAYMARCH).scroll_into_view_if_needed()
    opened.wait_frames(RAYMARCH)
    assert opened.page.eval_on_selector("#raymarch [name=temporal]", "e => e.value") == "on"
    assert opened.page.locator("#raymarch .notice").is_hidden()
    assert opened.page.locator("#sandbox .notice").is_hidden()
    opened.close()


def test_a_bad_setting_in_its_address_gets_its_notice(chromium, site_origin):
    opened = OpenedPage(
        chromium, f"{site_origin}/index.html?steps=many&tap_spacing=graded#raymarch", viewport=(560, 1200)
    )
    opened.page.locator(RAYMARCH).scroll_into_view_if_needed()
    opened.wait_frames(RAYMARCH)
    notice = opened.page.locator("#raymarch .notice").inner_text()
    assert "steps" in notice and '"tap_spacing" is not a setting of this demo' in notice
    assert opened.page.eval_on_selector("#raymarch [name=steps]", "e => e.dataset.value ?? e.value") == "64"
    opened.close()


def test_a_drag_draws_fewer_pixels_then_the_held_view_at_full_size(chromium, site_origin):
    """Issue 23, item 15: while the camera moves, a frame that would pass the motion budget
    is drawn with fewer pixels (ui/motion_scale.js), stretched to the canvas, every pointer
    move is handled, and once the view is held it is drawn again at full size. SwiftShader's
    frames here take more than the budget, so the drag must draw smaller ones. A page of
    its own: the module's page has its method and comparison changed by the tests above."""
    opened = OpenedPage(chromium, f"{site_origin}/index.html?integration=per_pixel#raymarch", viewport=(560, 1200))
    page = opened.page
    page.locator(RAYMARCH).scroll_into_view_if_needed()
    page.wait_for_function("Number(document.querySelector('#raymarch').dataset.frameMs) > 0", timeout=120_000)
    page.wait_for_timeout(1500)  # a second measured frame: the scale is chosen from measured frames
    full_width = page.eval_on_selector("#raymarch canvas", "c => c.width")
    # Every frame's scale and status as drawn, and the pointer moves the canvas received.
    page.evaluate(
        """() => {
      const root = document.querySelector('#raymarch'), canvas = root.querySelector('canvas');
      window.dragLog = [];
      canvas.dataset.moves = '0';
      canvas.addEventListener('pointermove', (e) => {
        if (e.buttons) canvas.dataset.moves = String(Number(canvas.dataset.moves) + 1);
      });
      const said = () => window.dragLog.push([canvas.width, root.querySelector('.status').innerText]);
      const watched = { attributes: true, attributeFilter: ['data-frame-ms', 'data-draw-scale'] };
      new MutationObserver(said).observe(root, watched);
    }"""
    )
    box = page.locator(RAYMARCH).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    moves = 40  # each waits until the page has handled it
    for i in range(1, moves + 1):
        page.mouse.move(x + 150 * i / moves, y + 30 * i / moves)
    page.mouse.up()
    handled = int(page.eval_on_selector("#raymarch canvas", "c => c.dataset.moves"))
    log = page.evaluate("window.dragLog")
    assert handled == moves
    assert min(width for width, _ in log) < full_width, f"the drag was drawn at full size: {log}"
    assert any("while the view moves" in said for _, said in log), log  # the frame time says at what size
    # Held: drawn again at full size, within a few of SwiftShader's frames.
    page.wait_for_function(
        "(w) => document.querySelector('#raymarch canvas').width === w"
        " && document.querySelector('#raymarch').dataset.drawScale === '1'",
        arg=full_width,
        timeout=60_000,
    )
    assert_informative(opened.canvas("#raymarch canvas"), "the held view after a drag")
    assert opened.own_messages() == []
    opened.close()
