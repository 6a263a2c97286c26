"""Work a frame does not need is not done, and skipping never changes the picture: each
skip is checked against the unskipped result."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from image_checks import assert_informative
from support.scenes import shipped_scene
from thresholds import FOG_CLIP_CONVERGED_STEPS, FOG_CLIP_GAIN, FOG_CLIP_TRANSMITTANCE

from py_reference import frame_loop, image_pass, pass_graph
from py_reference.reference.lib.scene_through_fog import fog_transmittance
from py_reference.reference.radial_blur import tap_weight_and_decay

SIZE = (64, 36)


class Recording:
    """An executor that forwards to another and notes each pass it runs."""

    def __init__(self, inner):
        self.inner, self.manifest, self.ran = inner, inner.manifest, []

    def run_geometry(self, pass_name, *args):
        self.ran.append(pass_name)
        return self.inner.run_geometry(pass_name, *args)

    def run_image(self, pass_name, *args):
        self.ran.append(pass_name)
        return self.inner.run_image(pass_name, *args)

    def load_data(self, slot):
        return self.inner.load_data(slot)


@pytest.fixture
def window_wall():
    return shipped_scene("window_wall")


@pytest.mark.parametrize(
    "stage, expected",
    [
        ("occlusion", ["occlusion"]),
        ("rays", ["occlusion", "radial_blur"]),
        ("scene", ["scene"]),
    ],
)
def test_a_stage_runs_only_what_it_needs(gl, window_wall, stage, expected):
    recording = Recording(gl)
    frame_loop.render(recording, window_wall, SIZE, stage, {})
    assert recording.ran == expected


def test_screen_method_runs_no_march(gl, window_wall):
    recording = Recording(gl)
    frame_loop.render(recording, window_wall, SIZE, "composite", {"method": "screen"})
    assert not {"volumetric", "sun_shadow", "spot_shadow", "depth"} & set(recording.ran)


def test_sun_behind_the_camera_runs_no_occlusion_or_blur(gl, window_wall):
    behind = dataclasses.replace(window_wall, camera_target=2 * window_wall.camera_position - window_wall.camera_target)
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, behind, SIZE, "composite", {"method": "screen"})
    assert recording.ran == ["scene"], "the composite of the scene and nothing is the scene"
    assert not slots["rays"][..., :3].any()
    # The near-light box's occlusion is not made either: the composite reads black there.
    black = image_pass.black(*SIZE)
    unskipped = image_pass.run_image_pass(
        gl,
        "composite",
        {"scene": slots["scene"], "rays": slots["rays"], "occlusion": black},
        dict(gl.manifest.defaults("composite"), method="screen"),
    )
    np.testing.assert_array_equal(slots["composite"], unskipped)


def test_with_the_sun_behind_the_camera_the_near_light_box_adds_nothing(gl, window_wall):
    """With fog (method both) the composite runs though the rays are a constant; the
    occlusion map its near-light box would read is not made (input_with) and it reads
    black, so the frame equals the one without a box, and the map is not drawn."""
    behind = dataclasses.replace(window_wall, camera_target=2 * window_wall.camera_position - window_wall.camera_target)
    recording = Recording(gl)
    settings = {"method": "both", "steps": 8, "sky": 0.5}  # a bright sky: the map would not be black
    boxed = frame_loop.render_slots(recording, behind, SIZE, "composite", settings)
    assert "occlusion" not in recording.ran and "radial_blur" not in recording.ran
    without = frame_loop.render(gl, behind, SIZE, "composite", dict(settings, near_light_radius=0.0))
    assert boxed["composite"][..., :3].max() > 0
    np.testing.assert_array_equal(boxed["composite"], without)


@pytest.mark.parametrize("setting", [{"exposure": 0.0}, {"weight": 0.0}])
def test_no_blur_when_it_adds_nothing(gl, window_wall, setting):
    recording = Recording(gl)
    setting = dict(setting, rays_resolution="full")  # compared with a blur at the map's size
    slots = frame_loop.render_slots(recording, window_wall, SIZE, "rays", setting)
    assert recording.ran == [], "neither the blur nor the occlusion map it would read should run"
    occlusion = frame_loop.render(gl, window_wall, SIZE, "occlusion", {})
    unskipped = gl.run_image(
        "radial_blur",
        {"occlusion": occlusion},
        {**gl.manifest.defaults("radial_blur"), "light_uv": [0.5, 0.5], **setting},
    )
    np.testing.assert_array_equal(slots["rays"], unskipped)


@pytest.mark.parametrize("resolution", ["full", "half"])
def test_no_blur_for_a_black_occlusion_map(gl, window_wall, resolution):
    behind_pillar = np.array([0.6, 0.3, -1.0])  # onto the solid wall right of the windows
    hidden = dataclasses.replace(window_wall, sun_direction=behind_pillar / np.linalg.norm(behind_pillar))
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, hidden, SIZE, "rays", {"sky": 0.0, "rays_resolution": resolution})
    assert not slots["occlusion"][..., :3].any(), "the sun should be behind the wall"
    assert "radial_blur" not in recording.ran
    unskipped = image_pass.run_image_pass(
        gl,
        "radial_blur",
        {"occlusion": slots["occlusion"]},
        dict(gl.manifest.defaults("radial_blur"), light_uv=[0.5, 0.6], rays_resolution=resolution),
    )
    np.testing.assert_array_equal(slots["rays"], unskipped)  # the same size, and black


def test_tap_cutoff_costs_at_most_its_share(gl, window_wall):
    """Stopping once the remaining weight is below tap_cutoff of the whole changes a
    pixel by at most tap_cutoff * exposure * (total weight) * (brightest texel)."""
    occlusion = frame_loop.render(gl, window_wall, SIZE, "occlusion", {})
    for mode, decay, samples in (("classic", 0.9, 256), ("invariant", 0.8, 128)):
        params = dict(
            gl.manifest.defaults("radial_blur"),
            mode=mode,
            decay=decay,
            samples=samples,
            light_uv=[0.5, 0.6],
            rays_resolution="full",
        )
        cut = gl.run_image("radial_blur", {"occlusion": occlusion}, params)
        full = gl.run_image("radial_blur", {"occlusion": occlusion}, dict(params, tap_cutoff=0.0))
        assert_informative(full, "rays")
        weight, tap_decay = tap_weight_and_decay(params, gl.manifest.constants["REFERENCE_SAMPLES"])
        total = weight * float(np.sum(tap_decay ** np.arange(samples)))
        bound = params["tap_cutoff"] * params["exposure"] * total * float(occlusion[..., :3].max())
        assert np.abs(cut - full).max() <= bound * 1.01
        assert np.abs(cut - full).max() > 0, f"{mode}: the cutoff took every tap anyway"


def test_no_march_without_a_medium(gl, window_wall):
    clear = {"sigma_s": [0.0] * 3, "sigma_a": [0.0] * 3, "resolution": "full", "integration": "per_pixel"}
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, window_wall, SIZE, "volumetric", clear)
    assert recording.ran == [], "no march, no shadow maps, no depth, no upsample, no history"
    params = dict(gl.manifest.defaults("volumetric"), **clear)
    maps = {k: frame_loop.render(gl, window_wall, SIZE, k, {}) for k in ("depth", "sun_shadow", "spot_shadow")}
    maps["march_depth"] = maps["depth"]  # at full resolution a block is one texel
    unskipped = image_pass.run_image_pass(gl, "volumetric", maps, params, window_wall)
    np.testing.assert_array_equal(slots["volumetric_raw"], unskipped)
    np.testing.assert_array_equal(slots["volumetric"], unskipped)  # upsample and temporal pass it on


def test_no_copy_passes_for_a_full_resolution_march_without_a_blend(gl, window_wall):
    """At full resolution the upsample would copy the march, and with the blend off the
    temporal pass would copy the frame (identity_when): neither is drawn, and the fog is
    what those two passes, run anyway, make of the march; with the blend on and a history
    the temporal pass runs."""
    values = {"integration": "per_pixel", "resolution": "full", "temporal": "off"}
    recording = Recording(gl)
    slots = frame_loop.render_slots(recording, window_wall, SIZE, "volumetric", values)
    assert recording.ran == ["depth", "sun_shadow", "spot_shadow", "volumetric"]
    params = pass_graph.resolve_params(
        gl.manifest, pass_graph.passes_for(gl.manifest, "volumetric"), values, False, SIZE
    )
    raw = slots["volumetric_raw"]
    maps = {k: slots[k] for k in ("depth", "march_depth")}
    upsampled = image_pass.run_image_pass(
        gl, "volumetric_upsample", dict(maps, volumetric_raw=raw), params["volumetric_upsample"], window_wall
    )
    blended = image_pass.run_image_pass(
        gl,
        "temporal",
        {"volumetric_frame": upsampled, "history": raw},
        params["temporal"],
        window_wall,
    )
    assert raw[..., :3].max() > 0
    np.testing.assert_array_equal(upsampled, raw)
    np.testing.assert_array_equal(blended, raw)
    np.testing.assert_array_equal(slots["volumetric"], raw)
    recording.ran = []
    frame_loop.render_sequence(recording, [window_wall] * 2, SIZE, "volumetric", dict(values, temporal="on"))
    assert recording.ran.count("temporal") == 2 and "volumetric_upsample" not in recording.ran


def test_rays_that_miss_the_fog_layer_are_not_marched(gl, window_wall):
    """Ground fog under the eye: rays that climb never enter it and take no steps, and
    clipping each ray to the layer gives the integral of the unclipped march."""
    from py_reference.reference.volumetric import volumetric

    low = dict(integration="per_pixel", fog_top=1.0, resolution="full", jitter="none", transmittance_cutoff=0.0)
    steps_view = frame_loop.render(gl, window_wall, SIZE, "volumetric", dict(low, march_view="steps"))
    missed = steps_view[..., 0] == 0
    assert 0.3 < missed.mean() < 0.9, f"{missed.mean():.0%} of rays missed the layer"
    slots = frame_loop.render_slots(gl, window_wall, SIZE, "volumetric", low)
    clipped = slots["volumetric_raw"].astype(np.float64)
    assert (clipped[missed] == [0, 0, 0, 0]).all()  # no light, no fog in the way
    assert_informative(clipped[~missed], "ground fog")
    # The clip only moves the steps: against the converged unclipped march, the clipped
    # march is closer than the unclipped one of the same step count.
    params = dict(gl.manifest.defaults("volumetric"), **low)
    maps = {k: slots[k] for k in ("depth", "sun_shadow", "spot_shadow")}
    maps["blue_noise"] = gl.load_data("blue_noise")
    bindings, constants = window_wall.bindings(*SIZE), gl.manifest.constants
    converged = volumetric(
        maps, dict(params, steps=FOG_CLIP_CONVERGED_STEPS), bindings, constants, 1, clip_to_fog=False
    )
    unclipped = volumetric(maps, params, bindings, constants, 1, clip_to_fog=False)
    peak = converged[..., :3].max()

    def rmse(image):
        return float(np.sqrt(np.mean((image - converged)[..., :3] ** 2)) / peak)

    assert rmse(clipped) <= FOG_CLIP_GAIN * rmse(unclipped), (
        f"clipped {rmse(clipped):.3g}, unclipped {rmse(unclipped):.3g}"
    )
    extinction = np.add(params["sigma_s"], params["sigma_a"])
    behind = fog_transmittance(clipped, extinction) - fog_transmittance(converged, extinction)
    assert np.abs(behind).max() <= FOG_CLIP_TRANSMITTANCE


def test_absorbing_medium_skips_its_lights_and_keeps_its_transmittance(gl, ref, window_wall):
    absorbing = {"sigma_s": [0.0] * 3, "sigma_a": [0.05, 0.1, 0.2], "resolution": "full", "integration": "per_pixel"}
    slots = frame_loop.render_slots(gl, window_wall, SIZE, "volumetric", absorbing)
    raw = slots["volumetric_raw"]
    extinction = absorbing["sigma_a"]
    assert (raw[..., :3] == 0).all() and fog_transmittance(raw, extinction).min() < 0.5
    expected = image_pass.run_image_pass(
        ref,
        "volumetric",
        {k: slots[k] for k in ("depth", "march_depth", "sun_shadow", "spot_shadow")},
        dict(gl.manifest.defaults("volumetric"), **absorbing),
        window_wall,
    )
    assert np.abs(fog_transmittance(raw, extinction) - fog_transmittance(expected, extinction)).max() <= 1e-6


def test_shadow_maps_are_drawn_again_only_when_a_light_moves(gl, window_wall):
    still = [window_wall] * 3
    turned = dataclasses.replace(
        window_wall, sun_direction=np.array([0.2, 0.3, -1.0]) / np.linalg.norm([0.2, 0.3, -1.0])
    )
    for shots, sun_maps in ((still, 1), (still[:2] + [turned], 2)):
        recording = Recording(gl)
        frames = frame_loop.render_sequence(recording, shots, SIZE, "volumetric", {"steps": 8})
        assert recording.ran.count("sun_shadow") == sun_maps
        assert recording.ran.count("spot_shadow") == 1
        fresh = frame_loop.render_slots(gl, shots[-1], SIZE, "volumetric", {"steps": 8, "frame": 2})
        np.testing.assert_array_equal(frames[-1]["sun_shadow"], fresh["sun_shadow"])
