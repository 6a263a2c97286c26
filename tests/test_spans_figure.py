"""The article's figure of one ray's spans (py_reference/spans_figure.py, index.html
#spans-figure): the walk it draws is the shader's (the twin's fetches, and lit spans that
are the texel walk's), the ray it picks shows several spans, the article shows it at its
own size, and bad output paths get one message and no file."""

from __future__ import annotations

import re

import numpy as np
import pytest
from support.scenes import shipped_scene
from support.texel_walk import texel_runs

from py_reference import frame_loop
from py_reference.cli import main
from py_reference.errors import HarnessError
from py_reference.paths import REPO_ROOT
from py_reference.reference.lib.shadow_walk import shadow_walk_begin
from py_reference.spans_figure import write_spans_figure

SCENE = "window_wall"  # the article's figure: the window bars' shadows cut the ray


@pytest.fixture(scope="module")
def drawn(gl, tmp_path_factory):
    out = tmp_path_factory.mktemp("figure") / "spans_ray.svg"
    params = gl.manifest.defaults("volumetric")
    return write_spans_figure(gl, shipped_scene(SCENE), params, out), out.read_text()


def test_the_figure_draws_the_walk_and_its_spans(gl, drawn):
    walk, svg = drawn
    assert len(walk.runs) >= 3, "the figure's ray should cross several shadows"
    assert svg.count('class="fetch') == len(walk.fetches)
    assert svg.count('class="lit-span"') == len(walk.runs)
    assert "data:image/png;base64," in svg  # the map inside: an <img> loads nothing else
    # Its spans are the texel walk's (the oracle of tests/test_shadow_tiles.py), for a ray
    # that stays inside the map (past it, both take the ray as lit).
    scene = shipped_scene(SCENE)
    shadow_map = frame_loop.render(gl, scene, (8, 8), "sun_shadow", {})
    view, projection = scene.sun_shadow_camera()
    origin, rays = scene.camera_position, walk.direction[None]
    enter, exit_ = (np.array([t]) for t in walk.segment)
    _, _, leave = shadow_walk_begin(shadow_map, view, projection, origin, rays, enter, exit_)
    assert leave[0] >= exit_[0] - 1e-9, "the figure's ray leaves the map"
    bias = float(gl.manifest.constants["SHADOW_BIAS"])
    (expected,), _ = texel_runs(shadow_map, view, projection, origin, rays, enter, exit_, bias)
    np.testing.assert_allclose(np.array(walk.runs), np.array(expected), rtol=0, atol=1e-9)


def test_the_article_shows_the_figure_at_its_size(drawn):
    _, svg = drawn
    width, height = re.search(r'viewBox="0 0 (\d+) (\d+)"', svg).groups()
    article = (REPO_ROOT / "site" / "index.html").read_text()
    tag = re.search(r'<img src="stills/spans_ray.svg"[^>]*>', article).group(0)
    assert f'width="{width}"' in tag and f'height="{height}"' in tag


@pytest.mark.parametrize(
    "name, message", [("figure.png", "the figure is an .svg"), ("missing/figure.svg", "does not exist")]
)
def test_a_bad_output_is_one_message_and_no_file(tmp_path, capsys, name, message):
    out = tmp_path / name
    code = main(["figure-spans", str(REPO_ROOT / "scenes" / f"{SCENE}.json"), "--out", str(out)])
    assert code == 2 and message in capsys.readouterr().err
    assert list(tmp_path.rglob("*")) == []


def test_no_ray_in_the_fog_is_one_message(gl, tmp_path):
    """A layer the camera sees none of (its top below the ground): nothing to draw, and no file."""
    params = dict(gl.manifest.defaults("volumetric"), fog_top=-1.0)
    with pytest.raises(HarnessError, match="no spans to draw"):
        write_spans_figure(gl, shipped_scene(SCENE), params, tmp_path / "never.svg")
    assert list(tmp_path.iterdir()) == []
