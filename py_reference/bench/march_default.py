"""The ray-marching demo's default among a run's fog cases: at each size, the case that
the manifest's defaults are there (integration and resolution auto chosen by the screen,
choose_by_rays), how many scenes it looks converged on, and whether any single-frame
setting that looks converged on every scene of that size is faster. A default cannot be
tuned to a scene, so the bar is a setting for all of them: the one whose slowest scene is
the fastest ("the winner"). The default holds when it is the winner, or when on every
scene its speed-up's interval reaches the winner's (the two cannot be told apart)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..manifest import load_manifest
from ..pass_graph import choose_by_rays
from ..paths import SHADERS_DIR
from .march_methods import spans_label

_SPOT = re.compile(r", (no spot|spot (\d+) steps)$")


@dataclass(frozen=True)
class Setting:
    """A fog setting as the benchmark names it, with its spot light's part taken off: on a
    scene without a spot, every spot_steps is the one case (named "no spot")."""

    method: str
    setting: str
    spot_steps: int | None

    def name(self) -> str:
        spot = f", spot {self.spot_steps} steps" if self.spot_steps is not None else ""
        return f"{self.method}, {self.setting}{spot}"


def _split(record: dict) -> tuple[str, str, int | None]:
    """(method, setting without its spot part, the spot's steps or None where none is named)."""
    found = _SPOT.search(record["setting"])
    if not found:
        return record["method"], record["setting"], None
    steps = int(found.group(2)) if found.group(2) else None
    return record["method"], record["setting"][: found.start()], steps


def _single_frames(records: list[dict], width: int, height: int) -> dict[str, list[dict]]:
    """This size's single-frame fog cases, by scene."""
    out: dict[str, list[dict]] = {}
    for r in records:
        if r["family"] == "march" and (r["width"], r["height"]) == (width, height) and r.get("frames", 1) == 1:
            out.setdefault(r["scene"], []).append(r)
    return out


def _record_of(cases: list[dict], setting: Setting) -> dict | None:
    """The scene's case of this setting: its own spot steps, or its "no spot" case."""
    for r in cases:
        method, rest, steps = _split(r)
        if (method, rest) == (setting.method, setting.setting) and (
            steps == setting.spot_steps or r["setting"].endswith(", no spot")
        ):
            return r
    return None


def _default_setting(values: dict) -> Setting | None:
    """The fog at these (chosen) values as a setting of the benchmark's, named as its cases
    are (spans_label), where it has such cases: the sun in spans, on a grid of rays or at
    epipolar samples."""
    if values["integration"] not in ("spans", "epipolar"):
        return None
    gap = values["epipolar_slice_gap"] if values["integration"] == "epipolar" else None
    method, setting = spans_label(values["resolution"], values["spot_steps"], gap)
    return Setting(*_split({"method": method, "setting": setting}))


def _speedup(record: dict) -> tuple[float, float, float] | None:
    if not record.get("time_ratio"):
        return None
    return 1 / record["time_ratio"], 1 / record["time_ratio_high"], 1 / record["time_ratio_low"]


def march_default(results: dict, width: int, height: int) -> dict | None:
    """The demo's default at this size against the fastest setting converged on every scene:
    {values, setting, scenes: {scene: record}, converged, winner, winner_scenes, holds}; None
    where the run has no fog cases at this size."""
    by_scene = _single_frames(results["records"], width, height)
    if not by_scene:
        return None
    manifest = load_manifest(SHADERS_DIR / "manifest.json")
    values = choose_by_rays(manifest, manifest.defaults("volumetric"), (width, height))
    default = _default_setting(values)
    mine = {s: _record_of(cases, default) for s, cases in by_scene.items()} if default else {}
    candidates = {Setting(*_split(r)) for cases in by_scene.values() for r in cases}
    everywhere = {}
    for setting in candidates:
        found = {s: _record_of(cases, setting) for s, cases in by_scene.items()}
        if all(r is not None and r["looks_converged"] and _speedup(r) for r in found.values()):
            everywhere[setting] = found
    # The winner: the slowest scene the fastest (a default serves them all).
    winner = max(everywhere, key=lambda s: min(_speedup(r)[0] for r in everywhere[s].values()), default=None)
    found = [r for r in mine.values() if r is not None]
    converged = sum(r["looks_converged"] for r in found)
    holds = None
    if winner is not None and len(found) == len(by_scene):
        holds = winner == default or all(
            _speedup(mine[s]) and _speedup(mine[s])[2] >= _speedup(r)[1] for s, r in everywhere[winner].items()
        )
    return {
        "values": values,
        "setting": default.name() if default else None,
        "scenes": mine,
        "measured": len(found) == len(by_scene),
        "converged": converged,
        "scene_count": len(by_scene),
        "winner": winner.name() if winner else None,
        "winner_scenes": everywhere.get(winner, {}),
        "holds": holds,
    }


def describe(values: dict) -> str:
    """The default's setting in the article's words."""
    lines = f", lines {values['epipolar_slice_gap']:g} px apart" if values["integration"] == "epipolar" else ""
    return (
        f"{values['integration']} at {values['resolution']} resolution{lines}, the spot in {values['spot_steps']} steps"
    )


def verdict(found: dict) -> str:
    """Whether the default is the winner, in the article's words."""
    if found["holds"] is None:
        return "cannot be compared (no setting looks converged on every scene, or the default was not measured)"
    if found["winner"] == found["setting"]:
        return "is the fastest setting that looks converged on every scene"
    if found["holds"]:
        return f"is even with the fastest setting that looks converged on every scene ({found['winner']})"
    return f"is slower than {found['winner']}, which looks converged on every scene"
