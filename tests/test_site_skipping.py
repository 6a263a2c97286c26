"""The site's pipeline plans a frame as the harness does: in each case where a pass's
output is known without running it (skip_when, the sun behind the camera, a constant
passed on, a composite with nothing to add), the browser runs exactly the passes that
py_reference.pass_graph runs, and its picture is the one it draws with no shortcut."""
from __future__ import annotations

import base64
import json

import numpy as np
import pytest

from py_reference import pass_graph
from py_reference.paths import REPO_ROOT
from py_reference.scene import load_scene
from image_checks import assert_informative
from site_page import OpenedPage
from test_skipping import Recording
from thresholds import SITE_SKIP_RELATIVE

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
    """The passes pass_graph.render_slots draws for the same scene, stage and values."""
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(raw))
    recording = Recording(gl)
    pass_graph.render_slots(recording, load_scene(path), SIZE, stage, overrides)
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
    error = float(np.abs(skipped.astype(np.float64) - unskipped).max()) / float(np.abs(unskipped).max())
    print(f"{case}: ran {ran} instead of {all_ran}; max difference {error:.3g} of peak")
    assert error <= SITE_SKIP_RELATIVE, f"{case}: skipped and unskipped {stage} differ by {error:.3g} of peak"


def test_the_sandbox_plans_the_same_way(chromium, site_origin, gl, tmp_path):
    """The article's own pipeline, not only the lab's: exposure 0 on its slider leaves it
    drawing what the harness draws."""
    article = OpenedPage(chromium, f"{site_origin}/index.html")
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
