"""Fixtures: one GL context for the session (moderngl's own tests do the same), the GL
and NumPy executors, the shipped scenes, and a GL error check after every test."""

from __future__ import annotations

import json
from pathlib import Path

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
# context, by its fixtures: the marks cannot drift from what the tests do. `slow` by what a
# whole run measured (README: `make test-fast` leaves them out).
BROWSER_FIXTURES = {"site_origin", "playwright_instance", "chromium", "launch"}
GL_FIXTURES = {"gl_ctx", "gl"}
# Slow: what a whole run measured, in tests/slow_tests.json (written by tools/slow_tests.py
# from that run's durations; README: how to measure again). A test whose setup was slow
# takes with it every test of its module that uses the same fixture of that module, so
# that leaving one out does not move the cost to the next.
SLOW_TESTS = json.loads((Path(__file__).parent / "slow_tests.json").read_text())


def _slow(items) -> set[str]:
    slow = set(SLOW_TESTS["calls"]) | set(SLOW_TESTS["setups"])
    heavy: dict[str, set[str]] = {}  # module -> its own fixtures a slow setup used
    for item in items:
        if item.nodeid in SLOW_TESTS["setups"]:
            module = item.nodeid.split("::")[0]
            defs = getattr(item, "_fixtureinfo").name2fixturedefs
            heavy.setdefault(module, set()).update(n for n, d in defs.items() if d and d[-1].baseid == module)
    for item in items:
        if heavy.get(item.nodeid.split("::")[0], set()) & set(getattr(item, "fixturenames", ())):
            slow.add(item.nodeid)
    return slow


def pytest_collection_modifyitems(config, items):
    slow = _slow(items)
    for item in items:
        used = set(getattr(item, "fixturenames", ()))
        if used & BROWSER_FIXTURES:
            item.add_marker(pytest.mark.browser)
        if used & GL_FIXTURES:
            item.add_marker(pytest.mark.gl)
        if item.nodeid in slow:
            item.add_marker(pytest.mark.slow)
