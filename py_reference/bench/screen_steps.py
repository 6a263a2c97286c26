"""One frame of the screen-space rays as GPU steps, from the occlusion map to the
composite (with a black scene, so its output is the upsampled rays alone): the project's
blur through the pass graph, or a peer method's rays through the plain composite; and
the blur's converged look."""

from __future__ import annotations

from ..gl_passes import GLPasses
from ..scene import Scene
from .gpu_chain import GpuChain, PassStep, graph_steps

CONVERGED_TAPS = 4096  # the end rule's error falls as 1/N (BRIEF section 3), the midpoint's faster
# The timed frame starts from the scene's maps, drawn before it; a black scene, so that
# the composite's output is the upsampled rays alone.
SCREEN_GIVEN = {"scene": "black_full", "occlusion": "occlusion", "depth": "depth"}
NO_NEAR_LIGHT = {"near_light_radius": 0.0}  # the composite makes no rays again around the light
# The composite of rays alone (a look, a peer's rays, the floors): one bilinear read, no
# near-light box, nothing accumulated.
PLAIN_COMPOSITE = dict(NO_NEAR_LIGHT, rays_upsample="bilinear", accumulate="off")


def screen_steps(
    gl: GLPasses, chain: GpuChain, scene: Scene, size, values: dict, frame: int = 0, rays: str | None = None
) -> list[PassStep]:
    """One frame of the screen-space rays through the pass graph, from the occlusion map
    to the composite (graph_steps), with `values` of the blur and the composite (the
    sun's come from the scene). `rays`: a resident texture of rays that a peer method
    made, which the composite reads instead of the blur's."""
    given = dict(SCREEN_GIVEN, **({"rays": rays} if rays else {}))
    return graph_steps(gl, chain, scene, size, "composite", dict(values, method="screen"), given, frame, out="result")


def own_defaults(gl: GLPasses, pass_name: str) -> dict:
    """A pass's own defaults without the values that come from the scene (light_uv,
    light_radius): graph_steps takes those from the scene."""
    return {
        name: value
        for name, value in gl.manifest.defaults(pass_name).items()
        if not gl.manifest.params[name].from_scene
    }


def invariant_look(gl: GLPasses, **values) -> dict:
    """Blur parameters of a converged look: invariant, full resolution, every tap, evenly
    spaced midpoint taps (which converge from their side as graded taps do from theirs)."""
    return dict(
        own_defaults(gl, "radial_blur"),
        mode="invariant",
        samples=CONVERGED_TAPS,
        tap_cutoff=0.0,
        tap_spacing="uniform",
        tap_placement="middle",
        rays_resolution="full",
        **values,
    )


def peer_composite(gl, chain, scene, size, rays: str, divisor: int) -> list[PassStep]:
    """The composite of a peer method's rays, made at 1/divisor resolution: bilinear,
    without the near-light box (which is the project's, not the peer's)."""
    return screen_steps(
        gl, chain, scene, size, dict(PLAIN_COMPOSITE, rays_resolution=_resolution(gl, divisor)), rays=rays
    )


def _resolution(gl: GLPasses, divisor: int) -> str:
    """The rays_resolution whose divisor a peer's last pass has."""
    values = gl.manifest.get_pass("radial_blur").output_divisor[1]
    return next(name for name, d in values.items() if d == divisor)
