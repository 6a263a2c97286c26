"""The march's defaults chosen by the screen's size. Its resolution auto (the manifest's
output_divisor by_rays): half, or full on a screen so small that half would have fewer
rays than the upsample needs to look converged. Its integration auto (the pass's
option_by_rays): epipolar at a third of the rays where a third has as many as 1280x720's,
else spans. Each is chosen once per frame from the screen's size, alike in the harness and
the site, and refused, with one message, where no size is known."""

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
INTEGRATION = MARCH.option_by_rays
DIVISORS = MARCH.output_divisor[1]
# Sizes about the rule's edge (the least rays, 57,600, are 320x180: half of 640x360, and
# of 639x359 by ceil), the orbit study's, the goldens', the benchmark's, and extremes.
# And about integration auto's (102,480 rays at a third: 1280x720's, and 1279x720's by ceil).
SCREENS = [
    (1, 1),
    (160, 90),
    (320, 180),
    (638, 358),
    (639, 359),
    (640, 360),
    (641, 200),
    (1278, 720),
    (1279, 720),
    (1280, 720),
    (3840, 2160),
]


def chosen(values: dict, screen) -> dict:
    passes = pass_graph.passes_for(MANIFEST, "volumetric")
    return pass_graph.resolve_params(MANIFEST, passes, values, False, screen=screen)["volumetric"]


def test_the_default_is_auto_and_it_chooses_by_the_rays():
    assert MANIFEST.param(RULE.param).default == RULE.option
    assert RULE.choices == ("half", "full")  # what the values below are written for
    for screen in SCREENS:
        width, height = reduced(screen, DIVISORS["half"])
        assert MARCH.by_rays_choice(screen) == ("half" if width * height >= RULE.least_rays else "full"), screen
    # The orbit study's size is marched at full, the benchmark's two at half.
    assert [MARCH.by_rays_choice(s) for s in ((320, 180), (640, 360), (1280, 720))] == ["full", "half", "half"]


def test_integration_auto_is_epipolar_at_a_third_where_a_third_has_the_rays():
    assert MANIFEST.param(INTEGRATION.param).default == INTEGRATION.option == "auto"
    assert (INTEGRATION.at, INTEGRATION.choices) == ("third", ("epipolar", "spans"))
    assert INTEGRATION.least_rays == (1280 // 3 + 1) * (720 // 3)  # 1280x720's third, by ceil
    for screen in SCREENS:
        width, height = reduced(screen, DIVISORS["third"])
        wide = width * height >= INTEGRATION.least_rays
        values = chosen({}, screen)
        expected = ("epipolar", "third") if wide else ("spans", MARCH.by_rays_choice(screen))
        assert (values["integration"], values["resolution"]) == expected, screen
    # The orbit study's size, the benchmark's two: spans at full and half, epipolar at a third.
    sizes = ((320, 180), (640, 360), (1280, 720))
    pairs = [(v["integration"], v["resolution"]) for v in (chosen({}, s) for s in sizes)]
    assert pairs == [("spans", "full"), ("spans", "half"), ("epipolar", "third")]
    # A resolution given is kept; an integration given keeps resolution auto's own rule.
    assert chosen({"resolution": "quarter"}, (1280, 720))["resolution"] == "quarter"
    assert chosen({"integration": "epipolar"}, (1280, 720))["resolution"] == "half"
    assert chosen({"integration": "per_pixel"}, (1280, 720))["integration"] == "per_pixel"


def test_the_site_chooses_as_the_harness():
    given = ({}, {"resolution": "third"}, {"resolution": "quarter"}, {"integration": "epipolar"})
    given += ({"integration": "froxel"},)
    cases = [{"call": "chooseByRays", "values": v, "screen": list(s)} for s in SCREENS for v in given]
    answers = run_node("site/tools/core_cases.mjs", cases)
    for case, answer in zip(cases, answers, strict=True):
        python = chosen(case["values"], tuple(case["screen"]))
        for name in ("integration", "resolution"):
            assert answer["value"][name] == python[name], (case, name)


@pytest.mark.parametrize(
    "screen, choice",
    [
        ((320, 180), {"integration": "spans", "resolution": "full"}),
        ((640, 360), {"integration": "spans", "resolution": "half"}),
        ((1280, 720), {"integration": "epipolar", "resolution": "third"}),
    ],
)
def test_a_frame_at_auto_is_the_frame_at_its_choice(gl, screen, choice):
    """Every pass of the frame sees the choice: the march's size, its depth blocks or its
    lines' shadow rows, the upsample's reads (the same image to the bit)."""
    scene = shipped_scene("forest")
    auto = frame_loop.render_slots(gl, scene, screen, "volumetric", {})
    chosen_frame = frame_loop.render_slots(gl, scene, screen, "volumetric", choice)
    assert auto["volumetric_raw"].shape[1::-1] == reduced(screen, DIVISORS[choice["resolution"]])
    np.testing.assert_array_equal(auto["volumetric"], chosen_frame["volumetric"])
    assert auto["volumetric"][..., :3].max() > 0.01  # the forest's shafts, not black


def test_auto_where_no_screen_is_known_is_one_message():
    passes = pass_graph.passes_for(MANIFEST, "volumetric")
    with pytest.raises(HarnessError, match="integration: auto is chosen by the screen's size.*one of epipolar, spans"):
        pass_graph.resolve_params(MANIFEST, passes, {}, False, screen=None)
    spans = {"integration": "spans"}
    with pytest.raises(HarnessError, match="resolution: auto is chosen by the screen's size.*give one of half, full"):
        pass_graph.resolve_params(MANIFEST, passes, spans, False, screen=None)
    given = pass_graph.resolve_params(MANIFEST, passes, dict(spans, resolution="third"), False, screen=None)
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


@pytest.mark.parametrize(
    "rule, message",
    [
        ({"option": "sideways"}, "option_by_rays option must be an option of one of its own enum parameters"),
        ({"param": "steps"}, "option_by_rays option must be an option of one of its own enum parameters"),
        ({"choices": ["epipolar", "auto"]}, "option_by_rays choices must be other options of integration"),
        ({"choices": ["epipolar", "sideways"]}, "option_by_rays choices must be other options of integration"),
        ({"at": "eighth"}, "option_by_rays at must be a value of its output divisor"),
    ],
)
def test_a_bad_option_by_rays_rule_is_one_message(tmp_path, rule, message):
    def edit(raw):
        raw["passes"]["volumetric"]["option_by_rays"].update(rule)

    with pytest.raises(HarnessError, match=message):
        load_manifest(edited(tmp_path, edit))
