"""Fixtures: one GL context for the session (moderngl's own tests do the same), the GL
and NumPy executors, the shipped scenes, and a GL error check after every test."""

from __future__ import annotations

import pytest
from support.scenes import SCENE_FILES, shipped_scene

from py_reference.gl_context import create_context
from py_reference.gl_passes import GLPasses
from py_reference.reference import ReferencePasses
from py_reference.scene_file import load_scene


@pytest.fixture(scope="session")
def gl_ctx():
    ctx = create_context()
    yield ctx
    ctx.release()


@pytest.fixture(scope="session")
def gl(gl_ctx) -> GLPasses:
    return GLPasses(gl_ctx)


@pytest.fixture(scope="session")
def ref() -> ReferencePasses:
    return ReferencePasses()


@pytest.fixture(autouse=True)
def no_gl_error(request):
    yield
    if "gl_ctx" in request.fixturenames or "gl" in request.fixturenames:
        ctx = request.getfixturevalue("gl_ctx")
        ctx.__enter__()  # the test may have made another context current (the CLI's own)
        assert ctx.error == "GL_NO_ERROR", f"GL error left behind by {request.node.name}"


@pytest.fixture
def open_sky(tmp_path):
    """The first scene with no primitives and no spot light: nothing casts a shadow and
    every ray escapes, for tests against closed forms."""
    import json

    raw = json.loads(SCENE_FILES[0].read_text())
    raw["primitives"] = []
    raw.pop("spot_lights", None)
    path = tmp_path / "open_sky.json"
    path.write_text(json.dumps(raw))
    return load_scene(path)


@pytest.fixture(params=[f.stem for f in SCENE_FILES])
def scene(request):
    return shipped_scene(request.param)


# -- the site, in headless Chromium -------------------------------------------------------
@pytest.fixture(scope="session")
def site_origin(tmp_path_factory):
    from browser import StaticServer, build_site

    server = StaticServer(build_site(tmp_path_factory.mktemp("dist")))
    yield server.origin
    server.close()


@pytest.fixture(scope="session")
def playwright_instance():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        yield p


def _launch(playwright_instance, backend: str, extra=()):
    from browser import BACKENDS, CHROMIUM, QUIET

    assert CHROMIUM.exists(), "Debian's chromium is missing: run `make test`, which installs it"
    return playwright_instance.chromium.launch(
        executable_path=str(CHROMIUM), args=QUIET + BACKENDS[backend] + list(extra)
    )


@pytest.fixture(scope="session")
def chromium(playwright_instance):
    browser = _launch(playwright_instance, "swiftshader")
    yield browser
    browser.close()


@pytest.fixture(scope="session")
def launch(playwright_instance):
    """Start another Chromium: launch(backend, extra_args)."""
    started = []

    def start(backend: str, extra=()):
        started.append(_launch(playwright_instance, backend, extra))
        return started[-1]

    yield start
    for browser in started:
        browser.close()


# -- markers, from what a test uses (registered in pyproject.toml) --------------------------
# A test is `browser` when it needs the built site or a browser, `gl` when it needs a GL
# context, by its fixtures: the marks cannot drift from what the tests do. `slow` is
# marked by hand where a measured run takes long (README: `make test-fast` leaves them out).
BROWSER_FIXTURES = {"site_origin", "playwright_instance", "chromium", "launch"}
GL_FIXTURES = {"gl_ctx", "gl"}
# Slow: seconds each took on a quiet 2-core machine (pytest --durations, 2026-12-18).
SLOW = {
    "tests/test_bench.py::test_every_output_is_written": 39.2,  # a small whole run, in its fixture
    "tests/test_bench.py::test_the_froxel_study_at_a_small_scale": 13.7,
    "tests/test_froxel_pass.py::test_a_held_view_approaches_the_ground_truth": 14.4,
    "tests/test_froxel_pass.py::test_a_held_view_converges_with_the_history": 11.0,
    "tests/test_froxel_pass.py::test_history_follows_a_moving_camera": 8.7,
    "tests/test_skipping.py::test_rays_that_miss_the_fog_layer_are_not_marched": 7.9,
    "tests/test_temporal_pass.py::test_accumulation_on_a_short_camera_path": 5.6,
    "tests/test_temporal_pass.py::test_accumulated_jitter_approaches_the_ground_truth": 5.6,
}


def pytest_collection_modifyitems(config, items):
    for item in items:
        used = set(getattr(item, "fixturenames", ()))
        if used & BROWSER_FIXTURES:
            item.add_marker(pytest.mark.browser)
        if used & GL_FIXTURES:
            item.add_marker(pytest.mark.gl)
        if item.nodeid.split("[")[0] in SLOW:
            item.add_marker(pytest.mark.slow)
