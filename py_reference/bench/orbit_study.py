"""A reader dragging the ray-marching demo (issue 22, "moving-camera look cases"): the
camera orbits its target by ORBIT_DEGREES a frame about the vertical for ORBIT_FRAMES
frames, and each fog method draws the sequence with its history carried from frame to
frame (or without one). Each frame from SCORED_FROM on is scored against that frame
drawn alone and converged: HDR-FLIP mean and 99th percentile of the frame a viewer sees
(the scene through the fog, method volumetric), averaged over the scored frames. A
history that only wins on a held view shows here as worse than the same method without
it."""

from __future__ import annotations

import dataclasses
import statistics

import numpy as np

from .. import frame_loop, pass_graph
from ..gl_passes import GLPasses
from ..scene import Scene
from ..sizes import reduced
from .march_methods import BASELINE_STEPS
from .metrics import flip_map, looks_converged
from .targets import EVEN

ORBIT_DEGREES = 1.0  # a frame: a slow drag of the demo's orbit controls
ORBIT_FRAMES = 12
SCORED_FROM = 6  # frames 6-11: every history has had six frames to settle or to lag
ORBIT_SIZE = (320, 180)
CONVERGED_STEPS = 1024  # per frame, full resolution, no jitter, no history: each frame's truth
CONVERGED = {
    "integration": "per_pixel",
    "steps": CONVERGED_STEPS,
    "resolution": "full",
    "jitter": "none",
    "transmittance_cutoff": 0.0,
    "temporal": "off",
}
# The demo's default (the manifest's), and each method with a history, with it and without.
DEFAULT = "the demo's default (the manifest's: integration and resolution auto)"
MARCH = {"integration": "per_pixel", "steps": BASELINE_STEPS, "resolution": "half"}
METHODS = {
    DEFAULT: {},
    "per-pixel march, jittered, no history": {**MARCH, "temporal": "off"},
    "per-pixel march + its history": {**MARCH, "temporal": "on"},
    "froxel grid, no history": {"integration": "froxel", "froxel_history": "off"},
    "froxel grid + its history": {"integration": "froxel", "froxel_history": "on"},
}


def orbit_shots(scene: Scene, frames: int = ORBIT_FRAMES, degrees: float = ORBIT_DEGREES) -> list[Scene]:
    """The camera turned about the vertical through its target by `degrees` a frame,
    its distance to the target and its height kept: frame 0 is the scene's own view."""
    out = []
    for i in range(frames):
        angle = np.radians(degrees * i)
        c, s = np.cos(angle), np.sin(angle)
        offset = scene.camera_position - scene.camera_target
        turned = np.array([c * offset[0] + s * offset[2], offset[1], -s * offset[0] + c * offset[2]])
        out.append(dataclasses.replace(scene, camera_position=scene.camera_target + turned))
    return out


def orbit(
    gl: GLPasses,
    scene: Scene,
    methods: dict[str, dict] = METHODS,
    size: tuple[int, int] = ORBIT_SIZE,
    frames: int = ORBIT_FRAMES,
    scored_from: int = SCORED_FROM,
    converged: dict = CONVERGED,
    progress=None,
) -> list[dict]:
    """One row per method: FLIP mean and p99 over the scored frames against each frame
    converged alone, and whether it looks converged by the benchmark's rule."""
    if not 0 <= scored_from < frames:
        raise ValueError(f"scored frames start at {scored_from}, past the {frames} frames of the orbit")
    shots = orbit_shots(scene, frames)
    scored = range(scored_from, frames)
    fog_alone = {"method": "volumetric"}
    truths = {i: frame_loop.render(gl, shots[i], size, "composite", {**converged, **fog_alone}) for i in scored}
    rows = []
    for name, values in methods.items():
        drawn = frame_loop.render_sequence(gl, shots, size, "composite", {**values, **fog_alone})
        maps = [flip_map(truths[i], drawn[i]["composite"]) for i in scored]
        march = pass_graph.resolve_params(
            gl.manifest, pass_graph.passes_for(gl.manifest, "volumetric"), values, False, screen=size
        )["volumetric"]
        width, height = reduced(size, gl.manifest.get_pass("volumetric").divisor(march))
        row = {
            "scene": scene.name,
            "method": name,
            "integration": march["integration"],
            "resolution": march["resolution"],  # as drawn: resolution auto's choice at this size
            "rays": width * height,  # the march's output's pixels (under a froxel grid, a lookup each)
            "flip": statistics.mean(float(m.mean()) for m in maps),
            "flip_p99": statistics.mean(float(np.percentile(m, 99)) for m in maps),
            "frames": frames,
            "scored": f"{scored.start}-{scored.stop - 1}",
            "degrees_per_frame": ORBIT_DEGREES,
            "width": size[0],
            "height": size[1],
        }
        row["looks_converged"] = looks_converged(row)
        rows.append(row)
        if progress:
            print(f"[orbit] {scene.name}, {name}: flip {row['flip']:.4f} / p99 {row['flip_p99']:.4f}", file=progress)
    return rows


def table(rows: list[dict]) -> str:
    """The rows as a markdown table."""
    lines = [
        "| scene | method | FLIP mean | FLIP p99 | looks converged |",
        "|---|---|---:|---:|---|",
    ]
    for r in rows:
        converged = "yes" if r["looks_converged"] else "no"
        lines.append(f"| {r['scene']} | {r['method']} | {r['flip']:.4f} | {r['flip_p99']:.4f} | {converged} |")
    return "\n".join(lines)


# The pairs whose comparison the article quotes: a method with its history, and without.
FROXEL_PAIR = ("froxel grid + its history", "froxel grid, no history")
PER_PIXEL_PAIR = ("per-pixel march + its history", "per-pixel march, jittered, no history")


def _pairs(rows: list[dict], pair: tuple[str, str]) -> list[tuple[dict, dict]]:
    """(with, without) rows of each scene that has both methods of the pair, in run order."""
    by = {(r["scene"], r["method"]): r for r in rows}
    scenes = dict.fromkeys(r["scene"] for r in rows)
    return [(by[(s, pair[0])], by[(s, pair[1])]) for s in scenes if (s, pair[0]) in by and (s, pair[1]) in by]


def history_helps(rows: list[dict], pair: tuple[str, str]) -> dict[str, bool]:
    """Per scene: whether the method with its history is closer to each frame's truth than
    the same method without it, by FLIP mean and by p99 both, by more than EVEN (a history
    that trades a lower mean for worse blocks or trails is not better, nor one even with none)."""
    return {
        w["scene"]: w["flip"] < o["flip"] * (1 - EVEN) and w["flip_p99"] < o["flip_p99"] * (1 - EVEN)
        for w, o in _pairs(rows, pair)
    }


def history_no_worse(rows: list[dict], pair: tuple[str, str]) -> dict[str, bool]:
    """Per scene: whether the method with its history is no further from each frame's
    truth than the same method without it, by FLIP mean and p99 both, up to EVEN."""
    return {
        w["scene"]: w["flip"] <= o["flip"] * (1 + EVEN) and w["flip_p99"] <= o["flip_p99"] * (1 + EVEN)
        for w, o in _pairs(rows, pair)
    }


def _listed(scenes: list[str]) -> str:
    names = [f"the {n.lower()}" for n in scenes]
    if not names:
        return "no scene"
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def orbit_figures(rows: list[dict]) -> dict[str, str]:
    """The figures the article quotes from an orbit run, each derived here (the site's
    build puts them where the text writes {{orbit.NAME}}); "not measured" where the run
    lacks the methods."""
    from .figures import MISSING, _n, _percent, _range

    froxel = history_helps(rows, FROXEL_PAIR)

    def worse(pair):
        no_worse = history_no_worse(rows, pair)
        return [
            f"{w['scene']} ({_n(w['flip'], 3)} / {_n(w['flip_p99'], 3)} against {_n(o['flip'], 3)} / "
            f"{_n(o['flip_p99'], 3)})"
            for w, o in _pairs(rows, pair)
            if not no_worse[w["scene"]]
        ]

    per_pixel = [w["flip"] / o["flip"] for w, o in _pairs(rows, PER_PIXEL_PAIR) if o["flip"] > 0]
    histories = [history_no_worse(rows, pair) for pair in (FROXEL_PAIR, PER_PIXEL_PAIR)]
    even = [s for s in histories[0] if all(h.get(s) for h in histories)]
    size = {f"{r['width']}x{r['height']}" for r in rows}
    default = [r for r in rows if r["method"] == DEFAULT]
    return {
        "default_integration": ", ".join(sorted({r.get("integration", MISSING) for r in default})) or MISSING,
        "default_resolution": ", ".join(sorted({r.get("resolution", MISSING) for r in default})) or MISSING,
        "default_rays": ", ".join(sorted({f"{r['rays']:,}" for r in default if "rays" in r})) or MISSING,
        "default_flip": _range([r["flip"] for r in default], 2),
        "default_flip_p99": _range([r["flip_p99"] for r in default], 2),
        "default_converged_on": _listed([r["scene"] for r in default if r["looks_converged"]]) if default else MISSING,
        "default_scenes": str(len(default)) if default else MISSING,
        "degrees": _n(ORBIT_DEGREES, 3),
        "frames": str(rows[0]["frames"]) if rows else MISSING,
        "size": ", ".join(sorted(size)) or MISSING,
        "froxel_history_better_on": _listed([s for s, won in froxel.items() if won]) if froxel else MISSING,
        "froxel_history_scenes": str(len(froxel)) if froxel else MISSING,
        "froxel_history_worse_on": _listed(worse(FROXEL_PAIR)) if froxel else MISSING,
        "per_pixel_history_worse_on": _listed(worse(PER_PIXEL_PAIR)) if per_pixel else MISSING,
        "per_pixel_history_ratio": _range(per_pixel, 3) if per_pixel else MISSING,
        "histories_no_worse_on": _listed(even) if all(histories) else MISSING,
        "even": _percent(EVEN),
    }


def results(rows: list[dict], generated: str) -> dict:
    """What bench-orbit --out writes: the rows, and the article's figures derived from them."""
    return {"generated": generated, "rows": rows, "figures": orbit_figures(rows)}
