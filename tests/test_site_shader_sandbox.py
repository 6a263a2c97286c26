"""The Shader Sandbox page in headless Chromium, and the harness on what it downloads:
an edit changes the picture and the difference view; a compile error in a lib/ file, a
missing include and an include cycle are reported at their file and line (the page's
line map is the Python resolver's); a lost context comes back to the last program that
drew; a shared link carries the edits and a damaged one is refused with a notice; the
downloaded folder passes `goldens check --shaders DIR` unedited and fails it edited; the
article's page does not load the editor."""

from __future__ import annotations

import subprocess
import sys
import zipfile

import numpy as np
import pytest
from image_checks import assert_informative
from site_page import OpenedPage

from py_reference.glsl_include import build_source
from py_reference.paths import REPO_ROOT, SHADERS_DIR

PAGE = "#shader-sandbox"
VIEW = "#shader-sandbox .demo-view"
CANVAS = "#shader-sandbox .demo-view canvas"
BLUR = (SHADERS_DIR / "radial_blur.frag").read_text()
BRIGHTER = BLUR.replace(
    "radialBlurRays(occlusion, uv, gl_FragCoord.xy)", "2.0 * radialBlurRays(occlusion, uv, gl_FragCoord.xy)"
)
LIB = "lib/radial_blur_sum.glsl"


@pytest.fixture
def sandbox(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/shader_sandbox.html", viewport=(1440, 900))
    opened.wait_frames(VIEW)
    yield opened
    opened.page.evaluate("localStorage.clear()")
    opened.close()


def edit(opened, file: str, text: str) -> None:
    """The edit a reader types, through the editor, then the check without the debounce."""
    frames = opened.frames(VIEW)
    opened.page.evaluate(
        "([f, t]) => { window.shaderSandbox.edit(f, t); window.shaderSandbox.checkNow(); }", [file, text]
    )
    opened.wait_frames(VIEW, frames + 1)
    opened.page.wait_for_timeout(200)


def problems(opened) -> list[str]:
    return opened.page.locator(f"{PAGE} .problems li").all_inner_texts()


def test_an_edit_changes_the_picture_and_the_difference(sandbox):
    before = sandbox.canvas(CANVAS)
    assert_informative(before, "preview")
    assert sandbox.page.eval_on_selector(PAGE, "e => e.dataset.difference") == "0"
    edit(sandbox, "radial_blur.frag", BRIGHTER)
    after = sandbox.canvas(CANVAS)
    assert np.abs(after - before).max() > 0.1, "doubling the rays changed nothing"
    assert int(sandbox.page.eval_on_selector(PAGE, "e => e.dataset.difference")) > 20
    assert problems(sandbox) == []
    assert "radial_blur.frag *" in sandbox.page.locator(f"{PAGE} .tabs").inner_text()
    assert sandbox.own_messages() == []


def test_a_compile_error_in_a_lib_file_is_reported_at_its_line(sandbox, gl):
    lines = (SHADERS_DIR / LIB).read_text().split("\n")
    at = next(i for i, line in enumerate(lines) if "illumination *= tapDecay" in line) + 1  # 1-based, the line after
    lines.insert(at - 1, "        float broken = undefinedThing;")
    broken = "\n".join(lines)
    good = sandbox.canvas(CANVAS)
    edit(sandbox, LIB, broken)
    reported = problems(sandbox)
    assert reported and reported[0].startswith(f"{LIB}:{at}:") and "undefinedThing" in reported[0], reported
    # The Python resolver maps the same flattened line to the same place.
    files = {p.relative_to(SHADERS_DIR).as_posix(): p.read_text() for p in SHADERS_DIR.rglob("*.*")}
    shaders = SHADERS_DIR.parent / "tests" / "output" / "sandbox_shaders"
    for name, text in files.items():
        (shaders / name).parent.mkdir(parents=True, exist_ok=True)
        (shaders / name).write_text(broken if name == LIB else text)
    flat = build_source(shaders, "radial_blur.frag", "gl330", {})
    line = next(i for i, text in enumerate(flat.text.split("\n")) if "undefinedThing" in text)
    assert flat.line_map[line] == (LIB, at)
    # The last program that compiled keeps drawing.
    assert np.array_equal(sandbox.canvas(CANVAS), good)


@pytest.mark.parametrize("case", ["missing include", "include cycle"])
def test_include_problems_are_reported_at_the_include_line(sandbox, case):
    lines = (SHADERS_DIR / LIB).read_text().split("\n")
    target = "nope.glsl" if case == "missing include" else "radial_blur_rays.glsl"
    lines.insert(2, f'#include "{target}"')
    edit(sandbox, LIB, "\n".join(lines))
    reported = problems(sandbox)
    assert reported and reported[0].startswith(f"{LIB}:3:"), reported
    assert ("cannot read shader lib/nope.glsl" if case == "missing include" else "include cycle") in reported[0]
    assert_informative(sandbox.canvas(CANVAS), "preview after a broken include")


def test_a_lost_context_comes_back_to_the_last_program_that_drew(sandbox):
    edit(sandbox, "radial_blur.frag", BRIGHTER)
    sandbox.page.wait_for_function("document.querySelector('#shader-sandbox').dataset.drawn === '1'")
    drew = sandbox.canvas(CANVAS)
    # A second edit, and the context lost before it draws a frame (as an endless loop would).
    sandbox.page.evaluate(
        """([t]) => {
        window.shaderSandbox.edit('radial_blur.frag', t);
        window.shaderSandbox.checkNow();
        const gl = document.querySelector('#shader-sandbox canvas').getContext('webgl2');
        window.__lose = gl.getExtension('WEBGL_lose_context');
        window.__lose.loseContext();
    }""",
        [
            BLUR.replace(
                "radialBlurRays(occlusion, uv, gl_FragCoord.xy)", "0.5 * radialBlurRays(occlusion, uv, gl_FragCoord.xy)"
            )
        ],
    )
    sandbox.page.wait_for_function("document.querySelector('#shader-sandbox .demo-view').dataset.context === 'lost'")
    frames = sandbox.frames(VIEW)
    sandbox.page.evaluate("window.__lose.restoreContext()")
    sandbox.wait_frames(VIEW, frames + 1)
    sandbox.page.wait_for_timeout(300)
    notice = sandbox.page.locator(f"{PAGE} .notice")
    assert notice.is_visible() and "last version that drew a frame" in notice.inner_text()
    assert np.abs(sandbox.canvas(CANVAS) - drew).max() <= 1 / 255


def test_a_shared_link_carries_the_edits_and_a_damaged_one_is_refused(chromium, site_origin, sandbox):
    edit(sandbox, "radial_blur.frag", BRIGHTER)
    sandbox.page.locator(f"{PAGE} button.share").click()
    sandbox.page.wait_for_function("location.hash.startsWith('#edits=')")
    link = sandbox.page.url
    edited = sandbox.canvas(CANVAS)
    sandbox.page.evaluate("localStorage.clear()")
    other = OpenedPage(chromium, link, viewport=(1440, 900))
    other.wait_frames(VIEW)
    other.page.wait_for_function("document.querySelector('#shader-sandbox').dataset.drawn === '1'")
    assert np.abs(other.canvas(CANVAS) - edited).max() <= 1 / 255
    other.page.evaluate("localStorage.clear()")
    other.close()
    damaged = OpenedPage(chromium, link[:-12] + "x" * 12, viewport=(1440, 900))
    damaged.wait_frames(VIEW)
    notice = damaged.page.locator(f"{PAGE} .notice")
    assert notice.is_visible() and "damaged" in notice.inner_text()
    assert "radial_blur.frag *" not in damaged.page.locator(f"{PAGE} .tabs").inner_text()
    damaged.close()


def harness_check(folder) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "py_reference", "goldens", "check", "--shaders", str(folder), "--scene", "window_wall"],
        capture_output=True,
        text=True,
        cwd=REPO_ROOT,
    )


def test_the_downloaded_folder_goes_to_the_harness(sandbox, tmp_path):
    def download(name):
        with sandbox.page.expect_download() as info:
            sandbox.page.locator(f"{PAGE} button.download").click()
        path = tmp_path / f"{name}.zip"
        info.value.save_as(path)
        with zipfile.ZipFile(path) as z:
            z.extractall(tmp_path / name)
        return tmp_path / name / "shaders"

    unedited = download("unedited")
    assert (unedited / "manifest.json").is_file() and (unedited / "data").is_dir()
    result = harness_check(unedited)
    assert result.returncode == 0, result.stdout + result.stderr
    edit(sandbox, "radial_blur.frag", BRIGHTER)
    result = harness_check(download("edited"))
    assert result.returncode == 2
    assert "window_wall/rays" in result.stderr and "window_wall/composite" in result.stderr, result.stderr
    assert "window_wall/occlusion" not in result.stderr
    assert "python -m py_reference goldens check --shaders" in sandbox.page.locator(f"{PAGE} .how").inner_text()


def test_the_article_page_does_not_load_the_editor(chromium, site_origin):
    opened = OpenedPage(chromium, f"{site_origin}/index.html#sandbox")
    opened.wait_frames("#sandbox .demo-view")
    assert not [u for u in opened.requests if "shader_sandbox" in u or "codemirror" in u.lower()]
    assert opened.page.locator("nav.site-nav a", has_text="Shader Sandbox").count() == 1
    opened.close()


def test_a_uniform_of_the_wrong_type_is_reported_at_its_line(sandbox):
    values = (SHADERS_DIR / "lib/radial_blur_values.glsl").read_text()
    lines = values.split("\n")
    at = next(i for i, line in enumerate(lines) if line.strip() == "uniform float density;") + 1
    lines[at - 1] = "uniform int density;"
    edit(sandbox, "lib/radial_blur_values.glsl", "\n".join(lines))
    reported = problems(sandbox)
    assert reported and reported[0].startswith(f"lib/radial_blur_values.glsl:{at}:") and "is a float" in reported[0], (
        reported
    )


def test_a_commented_uniform_gets_a_slider_that_moves_the_picture(sandbox):
    text = BLUR.replace(
        "uniform sampler2D occlusion;", "uniform sampler2D occlusion;\nuniform float haze; // slider 0 4 1"
    ).replace("radialBlurRays(occlusion, uv, gl_FragCoord.xy)", "haze * radialBlurRays(occlusion, uv, gl_FragCoord.xy)")
    edit(sandbox, "radial_blur.frag", text)
    assert problems(sandbox) == []
    slider = sandbox.page.locator(f"{PAGE} input[name=edit-haze]")
    assert slider.input_value() == "1"
    before = sandbox.canvas(CANVAS)
    frames = sandbox.frames(VIEW)
    slider.focus()
    sandbox.page.keyboard.press("End")
    sandbox.wait_frames(VIEW, frames + 1)
    sandbox.page.wait_for_timeout(200)
    assert sandbox.canvas(CANVAS).mean() > before.mean() + 0.02


def test_edits_survive_a_reload_and_reset_undoes_them(sandbox):
    edit(sandbox, "radial_blur.frag", BRIGHTER)
    sandbox.page.reload()
    sandbox.wait_frames(VIEW)
    sandbox.page.wait_for_function("document.querySelector('#shader-sandbox').dataset.drawn === '1'")
    assert "radial_blur.frag *" in sandbox.page.locator(f"{PAGE} .tabs").inner_text()
    sandbox.page.locator(f"{PAGE} button.reset-all").click()
    sandbox.page.wait_for_function("document.querySelector('#shader-sandbox').dataset.difference === '0'")
    assert "*" not in sandbox.page.locator(f"{PAGE} .tabs").inner_text()
    assert sandbox.page.evaluate("localStorage.getItem('god-rays-shader-edits')").count("radial_blur") == 0


def test_a_link_too_long_for_an_address_is_refused_with_a_message(sandbox):
    noise = "".join(f"{x:02x}" for x in np.random.default_rng(0).integers(0, 256, 12000))
    edit(sandbox, "radial_blur.frag", BLUR + f"\n// {noise}\n")
    sandbox.page.locator(f"{PAGE} button.share").click()
    result = sandbox.page.locator(f"{PAGE} .share-result")
    result.wait_for()
    assert "No link" in result.inner_text() and "download the shader folder" in result.inner_text()
    assert "#edits=" not in sandbox.page.url


DIMMER = BLUR.replace(
    "radialBlurRays(occlusion, uv, gl_FragCoord.xy)", "0.5 * radialBlurRays(occlusion, uv, gl_FragCoord.xy)"
)
SAVED = "localStorage.getItem('god-rays-shader-edits') ?? ''"


def _shared_link(sandbox, text: str) -> str:
    """A link to an edit of radial_blur.frag, made in the sandbox's own browser context."""
    edit(sandbox, "radial_blur.frag", text)
    sandbox.page.locator(f"{PAGE} button.share").click()
    sandbox.page.wait_for_function("location.hash.startsWith('#edits=')")
    return sandbox.page.url


def test_a_shared_link_is_a_view_that_keeps_the_readers_own_edits(chromium, site_origin, sandbox):
    """Issue 23, item 23: the reader's own edit, then someone's link, then the plain page:
    the own edit is still there; 'Keep' takes the link's instead, and says so."""
    link = _shared_link(sandbox, DIMMER)
    reader = OpenedPage(chromium, f"{site_origin}/shader_sandbox.html", viewport=(1440, 900))
    reader.wait_frames(VIEW)
    edit(reader, "radial_blur.frag", BRIGHTER)
    own = reader.page.evaluate(SAVED)
    assert "2.0 * radialBlurRays" in own
    reader.page.goto("about:blank")  # a link opened anew, as from another page
    reader.page.goto(link)
    reader.wait_frames(VIEW)
    notice = reader.page.locator(f"{PAGE} .notice")
    assert "shared link" in notice.inner_text() and "Your own saved edits (1 file) are kept" in notice.inner_text()
    assert reader.page.evaluate(SAVED) == own, "opening a link overwrote the reader's saved edits"
    edit(reader, "radial_blur.frag", DIMMER + "\n// changed while looking\n")  # an edit of the link's view
    assert reader.page.evaluate(SAVED) == own, "an edit of a link's view was saved over the reader's own"
    reader.page.goto(f"{site_origin}/shader_sandbox.html")
    reader.wait_frames(VIEW)
    reader.page.wait_for_function("document.querySelector('#shader-sandbox').dataset.drawn === '1'")
    assert "radial_blur.frag *" in reader.page.locator(f"{PAGE} .tabs").inner_text()
    assert reader.page.evaluate(SAVED) == own
    reader.page.goto("about:blank")
    reader.page.goto(link)
    reader.wait_frames(VIEW)
    reader.page.locator(f"{PAGE} .notice button.keep-link").click()
    assert "now your own" in notice.inner_text()
    assert "0.5 * radialBlurRays" in reader.page.evaluate(SAVED)
    reader.page.evaluate("localStorage.clear()")
    reader.close()


def test_back_to_own_edits_leaves_the_link(chromium, site_origin, sandbox):
    link = _shared_link(sandbox, DIMMER)
    reader = OpenedPage(chromium, f"{site_origin}/shader_sandbox.html", viewport=(1440, 900))
    reader.wait_frames(VIEW)
    edit(reader, "radial_blur.frag", BRIGHTER)
    reader.page.goto("about:blank")
    reader.page.goto(link)
    reader.wait_frames(VIEW)
    reader.page.locator(f"{PAGE} .notice button.back-to-own").click()
    reader.page.wait_for_function("document.querySelector('#shader-sandbox .notice').textContent.includes('Back to')")
    assert "#edits=" not in reader.page.url
    assert "2.0 * radialBlurRays" in reader.page.evaluate("window.shaderSandbox.text('radial_blur.frag')")
    reader.page.evaluate("localStorage.clear()")
    reader.close()


def _raw_deflate_link(payload: str) -> str:
    import base64
    import zlib

    packer = zlib.compressobj(9, zlib.DEFLATED, -15)  # raw DEFLATE, as fflate's deflateSync writes
    packed = packer.compress(payload.encode()) + packer.flush()
    return base64.urlsafe_b64encode(packed).decode().rstrip("=")


@pytest.mark.parametrize(
    "size, message", [(4_000_000, "unpack to more than 256 KB"), (20_000_000, "characters long, more than the 8000")]
)
def test_a_crafted_link_is_refused_before_it_is_unpacked(chromium, site_origin, size, message):
    """Issue 23, item 24: a link under 8000 characters carrying a 4 MB file, and a longer
    one carrying 20 MB, each refused with its notice within seconds, nothing saved."""
    import json

    encoded = _raw_deflate_link(json.dumps({"version": "x", "changed": {"radial_blur.frag": "/" * size}}))
    assert (len(encoded) < 8000) == (size < 10_000_000)
    opened = OpenedPage(chromium, f"{site_origin}/shader_sandbox.html#edits={encoded}", viewport=(1440, 900))
    opened.page.wait_for_function(
        f"document.querySelector('{PAGE} .notice').textContent.includes('{message}')", timeout=5000
    )  # the crafted 4 MB link took 18.5 s before the bound
    opened.wait_frames(VIEW)
    assert opened.page.evaluate(SAVED) == ""
    assert "*" not in opened.page.locator(f"{PAGE} .tabs").inner_text()
    opened.close()


def test_a_file_past_the_editors_bound_is_refused(sandbox):
    sandbox.page.evaluate("(t) => window.shaderSandbox.edit('radial_blur.frag', t)", BLUR + "//" + "x" * 70000)
    notice = sandbox.page.locator(f"{PAGE} .notice")
    assert "more than the 65536 the editor takes for one file" in notice.inner_text()
    assert "*" not in sandbox.page.locator(f"{PAGE} .tabs").inner_text()


def test_a_compile_error_shows_where_the_eye_is(sandbox):
    """Issue 23, item 20: with the editor in view, the message of a compile error is on
    screen, above the code (it was below the fold); the pass picker names passes whole."""
    sandbox.page.locator(f"{PAGE} .editor").scroll_into_view_if_needed()
    edit(sandbox, "radial_blur.frag", BLUR.replace("void main", "void main broken"))
    message = sandbox.page.locator(f"{PAGE} .problems li").first
    box, editor = message.bounding_box(), sandbox.page.locator(f"{PAGE} .editor").bounding_box()
    height = sandbox.page.viewport_size["height"]
    assert 0 <= box["y"] and box["y"] + box["height"] <= height, f"message off screen at y={box['y']:.0f}"
    assert box["y"] < editor["y"], "the message is not over the editor"
    options = sandbox.page.eval_on_selector_all(f"{PAGE} #pass-picker option", "o => o.map(e => e.textContent)")
    assert "radial_blur" in options and all(" " not in o for o in options)
    assert len(sandbox.page.locator(f"{PAGE} .pass-meaning").inner_text()) > 20
