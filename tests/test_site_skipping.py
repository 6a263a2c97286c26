"""The site's pipeline plans a frame as the harness does: in each case where a pass's
output is known without running it (skip_when, the sun behind the camera, a constant
passed on, a composite with nothing to add), the browser runs exactly the passes that
py_reference.pass_graph runs, and its picture is the one it draws with no shortcut. Where
it learns what the harness sees on the CPU (an occlusion query finding the occlusion map
black), it skips that blur a frame or more later, with the same picture."""

from __future__ import annotations

import base64
import json

import numpy as np
import pytest
from image_checks import assert_informative
from site_page import OpenedPage
from test_skipping import Recording
from thresholds import SITE_SKIP_RELATIVE

from py_reference import frame_loop
from py_reference.paths import REPO_ROOT
from py_reference.scene_file import load_scene

SIZE = (64, 36)  # small: SwiftShader marches the fog in software
WINDOW_WALL = json.loads((REPO_ROOT / "scenes" / "window_wall.json").read_text())
NO_MEDIUM = {"sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3}


def sun_behind_the_camera(raw: dict) -> dict:
    """The camera turned round on its spot, as test_skipping.py does it."""
    camera = raw["camera"]
    target = [2 * p - t for p, t in zip(camera["position"], camera["target"])]
    return dict(raw, camera=dict(camera, target=target))


# name: (scene, stage, overrides). Each but the first skips something.
CASES = {
    "nothing skipped": (WINDOW_WALL, "composite", {}),
    "exposure 0": (WINDOW_WALL, "composite", {"exposure": 0.0}),
    "weight 0 under fog": (WINDOW_WALL, "composite", {"weight": 0.0, "method": "both"}),
    "sun behind the camera": (sun_behind_the_camera(WINDOW_WALL), "composite", {"method": "screen"}),
    "no medium, the fog alone": (WINDOW_WALL, "volumetric", NO_MEDIUM),
    "no medium, full resolution": (WINDOW_WALL, "volumetric", dict(NO_MEDIUM, resolution="full")),
    "no medium, composite": (WINDOW_WALL, "composite", dict(NO_MEDIUM, method="volumetric")),
    "composite identity": (WINDOW_WALL, "composite", dict(NO_MEDIUM, method="both", exposure=0.0)),
    "fog at full resolution, no blend": (WINDOW_WALL, "volumetric", {"resolution": "full", "temporal": "off"}),
}


@pytest.fixture(scope="module")
def lab(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/passes.html")
    opened.page.wait_for_selector("body[data-ready=true]")
    yield opened
    assert opened.own_messages() == []
    opened.close()


def site_frame(lab, raw, stage, overrides, shortcuts=True):
    result = lab.page.evaluate(
        "([s, stage, v, o]) => passLab.frame(s, stage, v, o)",
        [raw, stage, overrides, {"width": SIZE[0], "height": SIZE[1], "shortcuts": shortcuts}],
    )
    data = np.frombuffer(base64.b64decode(result["image"]["data"]), dtype="<f4")
    image = np.flipud(data.reshape(result["image"]["height"], result["image"]["width"], 4))
    return result["ran"], image


def harness_ran(gl, raw, stage, overrides, tmp_path) -> list[str]:
    """The passes frame_loop.render_slots draws for the same scene, stage and values."""
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(raw))
    recording = Recording(gl)
    frame_loop.render_slots(recording, load_scene(path), SIZE, stage, overrides)
    return recording.ran


@pytest.mark.parametrize("case", CASES)
def test_the_site_runs_the_passes_the_harness_runs(lab, gl, tmp_path, case):
    raw, stage, overrides = CASES[case]
    ran, _ = site_frame(lab, raw, stage, overrides)
    assert ran == harness_ran(gl, raw, stage, overrides, tmp_path)


@pytest.mark.parametrize("case", [c for c in CASES if c != "nothing skipped"])
def test_a_skip_leaves_the_picture_as_it_was(lab, case):
    raw, stage, overrides = CASES[case]
    ran, skipped = site_frame(lab, raw, stage, overrides)
    all_ran, unskipped = site_frame(lab, raw, stage, overrides, shortcuts=False)
    assert set(ran) < set(all_ran), f"{case}: nothing was skipped ({ran})"
    if stage == "composite":
        assert_informative(unskipped, f"{case}: unskipped {stage}")
    # A fog of no medium, drawn, is all zero as the skip's output is (nothing scattered,
    # nothing in the way): its difference is then absolute.
    difference = float(np.abs(skipped.astype(np.float64) - unskipped).max())
    error = difference / (float(np.abs(unskipped).max()) or 1.0)
    print(f"{case}: ran {ran} instead of {all_ran}; max difference {error:.3g} of peak")
    assert error <= SITE_SKIP_RELATIVE, f"{case}: skipped and unskipped {stage} differ by {error:.3g} of peak"


def test_the_sandbox_plans_the_same_way(chromium, site_origin, gl, tmp_path):
    """The article's own pipeline, not only the lab's: exposure 0 on its slider leaves it
    drawing what the harness draws."""
    article = OpenedPage(chromium, f"{site_origin}/index.html#sandbox")
    sandbox = "#sandbox .demo-view"
    article.wait_frames(sandbox)
    frames = article.frames(sandbox)
    article.page.locator("#sandbox input[name=exposure]").focus()
    article.page.keyboard.press("Home")  # the slider's minimum, 0
    article.wait_frames(sandbox, frames + 1)
    article.page.wait_for_timeout(300)  # a frame asked for before the key press may come first
    assert float(article.page.locator("#sandbox input[name=exposure]").input_value()) == 0.0
    passes = article.page.eval_on_selector("#sandbox", "e => e.dataset.passes")
    assert passes.split(",") == harness_ran(gl, WINDOW_WALL, "composite", {"exposure": 0.0}, tmp_path)
    assert "radial_blur (" in article.page.locator("#sandbox .status").inner_text()
    assert article.own_messages() == []
    article.close()


# The sun turned onto the solid wall right of the windows (test_skipping.py's
# test_no_blur_for_a_black_occlusion_map), with no sky: the occlusion map is black.
BEHIND_THE_WALL = (np.array([0.6, 0.3, -1.0]) / np.linalg.norm([0.6, 0.3, -1.0])).tolist()
VISIBLE_SUN = WINDOW_WALL["sun"]["direction"]  # in the upper middle window
NO_SKY = {"sky": 0.0}
STEPS = 40  # frames to wait at most for an occlusion query's answer


def with_sun(raw: dict, direction) -> dict:
    return dict(raw, sun=dict(raw["sun"], direction=list(direction)))


def harness_occlusion(gl, raw, tmp_path) -> np.ndarray:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(raw))
    return frame_loop.render(gl, load_scene(path), SIZE, "occlusion", NO_SKY)


class Session:
    """One pipeline kept over frames in the lab (passLab.open, step, close), each frame a
    task of its own, so that an occlusion query can answer between them."""

    def __init__(self, lab, raw):
        self.page = lab.page
        self.page.evaluate("([s, size]) => passLab.open(s, size)", [raw, {"width": SIZE[0], "height": SIZE[1]}])

    def step(self, stage, values, sun=None):
        result = self.page.evaluate("([stage, v, o]) => passLab.step(stage, v, o)", [stage, values, {"sun": sun}])
        data = np.frombuffer(base64.b64decode(result["image"]["data"]), dtype="<f4")
        image = np.flipud(data.reshape(result["image"]["height"], result["image"]["width"], 4))
        return result["ran"], result["notRun"], image

    def frames_until_no_blur(self, stage, values):
        """Frames with one key until one does not blur (at most STEPS): the passes of
        each, and the last frame's passes not run and image."""
        history = []
        for _ in range(STEPS):
            ran, not_run, image = self.step(stage, values)
            history.append(ran)
            if "radial_blur" not in ran:
                break
            self.page.wait_for_timeout(25)
        return history, not_run, image

    def close(self):
        self.page.evaluate("() => passLab.close()")


@pytest.fixture
def session(lab):
    """Opens a Session on a scene; closed after the test."""
    opened = []

    def open_on(raw):
        opened.append(Session(lab, raw))
        return opened[-1]

    yield open_on
    for s in opened:
        s.close()


def test_a_black_occlusion_map_is_not_blurred(lab, session, gl, tmp_path):
    """The sun behind the wall, no sky: once a frame's occlusion query has answered, a
    frame with the same view runs neither the blur nor the map, and its rays are the
    unskipped ones (black) exactly."""
    hidden = with_sun(WINDOW_WALL, BEHIND_THE_WALL)
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(hidden))
    recording = Recording(gl)
    harness = frame_loop.render_slots(recording, load_scene(path), SIZE, "rays", NO_SKY)
    assert not harness["occlusion"][..., :3].any(), "the sun should be behind the wall"
    assert "radial_blur" not in recording.ran, "the harness skips this blur too"
    history, not_run, rays = session(hidden).frames_until_no_blur("rays", NO_SKY)
    print(f"passes frame by frame: {history}")
    assert history[0] == ["occlusion", "radial_blur"], "no answer yet: the first frame blurs as usual"
    assert history[-1] == [], f"the blur still ran after {len(history)} frames of one view"
    assert any(n.startswith("radial_blur (its occlusion map is black") for n in not_run), not_run
    _, unskipped = site_frame(lab, hidden, "rays", NO_SKY, shortcuts=False)
    np.testing.assert_array_equal(rays, np.broadcast_to(np.float32([0, 0, 0, 1]), rays.shape))
    np.testing.assert_array_equal(rays, unskipped)


def test_a_visible_sun_is_always_blurred(session, gl, tmp_path):
    """The control: the sun in its window, no sky. The query finds it, so every frame
    blurs, and the rays are the harness's."""
    visible = with_sun(WINDOW_WALL, VISIBLE_SUN)
    assert harness_occlusion(gl, visible, tmp_path)[..., :3].any(), "the sun should be in its window"
    lab_session = session(visible)
    for _ in range(8):
        ran, _, rays = lab_session.step("rays", NO_SKY)
        assert ran == ["occlusion", "radial_blur"]
        lab_session.page.wait_for_timeout(25)
    assert_informative(rays, "rays of a visible sun")


def test_a_new_view_blurs_on_its_first_frame(session):
    """No stale skip: with the answer "black" in hand for the sun behind the wall, the
    frame that turns the sun into the window blurs at once; turning it back, the kept
    answer for that view skips at once."""
    lab_session = session(with_sun(WINDOW_WALL, BEHIND_THE_WALL))
    history, _, _ = lab_session.frames_until_no_blur("rays", NO_SKY)
    assert history[-1] == [], f"the blur still ran after {len(history)} frames of one view"
    ran, _, rays = lab_session.step("rays", NO_SKY, sun=VISIBLE_SUN)
    assert ran == ["occlusion", "radial_blur"], "the frame that moved the sun must blur"
    assert_informative(rays, "rays of the sun just moved into view")
    ran, _, rays = lab_session.step("rays", NO_SKY, sun=BEHIND_THE_WALL)
    assert ran == [], "the answer for the sun behind the wall is kept by its key"
    assert not rays[..., :3].any()
