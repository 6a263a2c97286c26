"""The march's resolution auto, its default (the manifest's output_divisor by_rays): half,
or full on a screen so small that half would have fewer rays than the upsample needs to
look converged. It is chosen once per frame from the screen's size, alike in the harness
and the site, and refused, with one message, where no size is known."""

from __future__ import annotations

import numpy as np
import pytest
from support.node import run_node
from support.scenes import shipped_scene
from test_manifest import edited

from py_reference import frame_loop, pass_graph
from py_reference.errors import HarnessError
from py_reference.manifest import load_manifest
from py_reference.paths import SHADERS_DIR
from py_reference.sizes import reduced

MANIFEST = load_manifest(SHADERS_DIR / "manifest.json")
MARCH = MANIFEST.get_pass("volumetric")
RULE = MARCH.by_rays
DIVISORS = MARCH.output_divisor[1]
# Sizes about the rule's edge (the least rays, 57,600, are 320x180: half of 640x360, and
# of 639x359 by ceil), the orbit study's, the goldens', the benchmark's, and extremes.
SCREENS = [(1, 1), (160, 90), (320, 180), (638, 358), (639, 359), (640, 360), (641, 200), (1280, 720), (3840, 2160)]


def test_the_default_is_auto_and_it_chooses_by_the_rays():
    assert MANIFEST.param(RULE.param).default == RULE.option
    assert RULE.choices == ("half", "full")  # what the values below are written for
    for screen in SCREENS:
        width, height = reduced(screen, DIVISORS["half"])
        assert MARCH.by_rays_choice(screen) == ("half" if width * height >= RULE.least_rays else "full"), screen
    # The orbit study's size is marched at full, the benchmark's two at half.
    assert [MARCH.by_rays_choice(s) for s in ((320, 180), (640, 360), (1280, 720))] == ["full", "half", "half"]


def test_the_site_chooses_as_the_harness():
    cases = [
        {"call": "chooseByRays", "values": v, "screen": list(s)} for s in SCREENS for v in ({}, {"resolution": "third"})
    ]
    answers = run_node("site/tools/core_cases.mjs", cases)
    for case, answer in zip(cases, answers, strict=True):
        passes = pass_graph.passes_for(MANIFEST, "volumetric")
        python = pass_graph.resolve_params(MANIFEST, passes, case["values"], False, screen=tuple(case["screen"]))
        assert answer["value"]["resolution"] == python["volumetric"]["resolution"], case


@pytest.mark.parametrize("screen, chosen", [((320, 180), "full"), ((640, 360), "half")])
def test_a_frame_at_auto_is_the_frame_at_its_choice(gl, screen, chosen):
    """Every pass of the frame sees the choice: the march's size, its depth blocks, the
    upsample's reads (the same image to the bit)."""
    scene = shipped_scene("forest")
    auto = frame_loop.render_slots(gl, scene, screen, "volumetric", {})
    chosen_frame = frame_loop.render_slots(gl, scene, screen, "volumetric", {"resolution": chosen})
    assert auto["volumetric_raw"].shape[1::-1] == reduced(screen, DIVISORS[chosen])
    np.testing.assert_array_equal(auto["volumetric"], chosen_frame["volumetric"])
    assert auto["volumetric"][..., :3].max() > 0.01  # the forest's shafts, not black


def test_auto_where_no_screen_is_known_is_one_message():
    passes = pass_graph.passes_for(MANIFEST, "volumetric")
    with pytest.raises(HarnessError, match="resolution: auto is chosen by the screen's size.*give one of half, full"):
        pass_graph.resolve_params(MANIFEST, passes, {}, False, screen=None)
    given = pass_graph.resolve_params(MANIFEST, passes, {"resolution": "third"}, False, screen=None)
    assert given["volumetric_upsample"]["resolution"] == "third"  # a pass that reads the march's values
    with pytest.raises(HarnessError, match='parameter resolution: "auto" names no divisor'):
        MANIFEST.get_pass("volumetric").divisor(dict(MANIFEST.defaults("volumetric")))


@pytest.mark.parametrize(
    "rule, message",
    [
        ({"option": "half"}, "by_rays option must be an option of its own parameter resolution that names no divisor"),
        ({"option": "nope"}, "by_rays option must be an option of its own parameter"),
        ({"choices": ["half", "eighth"]}, "by_rays choices must be among its values"),
    ],
)
def test_a_bad_by_rays_rule_is_one_message(tmp_path, rule, message):
    def edit(raw):
        raw["passes"]["volumetric"]["output_divisor"]["by_rays"].update(rule)

    with pytest.raises(HarnessError, match=message):
        load_manifest(edited(tmp_path, edit))
