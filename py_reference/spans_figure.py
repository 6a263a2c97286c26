"""The article's figure of one ray's spans (index.html#spans): the sun's shadow map
around the ray's projection, the texels and tiles the walk fetched, each lit or shadowed
or passed down to smaller tiles, and the lit spans along the ray. Drawn from the shaders'
own shadow map (GL) and the NumPy twin of the walk (reference/lib/shadow_walk_tiles.py),
so the figure is the walk the shader makes; `python -m py_reference figure-spans` writes
it at build time (the Makefile): one SVG, the map inside it as a PNG (an SVG shown by an
<img> may load nothing from outside itself)."""

from __future__ import annotations

import base64
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import frame_loop
from .errors import HarnessError
from .image_io import write_image
from .reference.lib.fog_segment import fog_segment
from .reference.lib.shadow_walk import shadow_walk_begin
from .reference.lib.shadow_walk_tiles import tile_walk_begin, tile_walk_next
from .reference.lib.view_ray import view_directions_from
from .reference.shadow_tiles import tiles as tiles_atlas
from .scene import Scene

FIND_SIZE = (64, 36)  # the rays searched for the one with the most lit spans
PAD = 6  # texels of map shown around the ray's projection
SCALE = 4  # figure pixels per texel


@dataclass
class Fetch:
    level: int
    tile: tuple[int, int]  # index at its level
    moved: bool  # the ray's part in it was taken (else the walk went down a level)
    t: tuple[float, float]  # [t_start, t_next]
    split: float
    lit: tuple[bool, bool]


@dataclass
class RayWalk:
    fetches: list[Fetch]
    runs: list[tuple[float, float]]  # the lit spans, [start, end]
    segment: tuple[float, float]  # the ray's part in the fog
    direction: np.ndarray  # the ray's, in the world (from the camera)
    texel0: np.ndarray  # the ray's projection at t = 0, in texels, and per unit of t
    texel_rate: np.ndarray


def _walks(gl, scene: Scene, size: tuple[int, int], params: dict, shadow_map: np.ndarray):
    """The tiled walk of every ray of a size x size grid of pixels (the harness's camera)."""
    constants = gl.manifest.constants
    levels, bias = int(constants["SHADOW_TILE_LEVELS"]), float(constants["SHADOW_BIAS"])
    empty = float(constants["SHADOW_TILE_EMPTY"])
    atlas = tiles_atlas(shadow_map, levels, empty)
    bindings = scene.bindings(*size)
    directions = view_directions_from(
        bindings["projectionMatrixInverse"], bindings["cameraMatrixWorld"], *size
    ).reshape(-1, 3)
    depth = frame_loop.render(gl, scene, size, "depth", {})[..., 0].reshape(-1).astype(np.float64)
    ray_end = np.where(depth > 0, np.minimum(depth, params["max_distance"]), params["max_distance"])
    enter, exit_ = fog_segment(scene.camera_position, directions, ray_end, params["fog_top"])
    view, projection = scene.sun_shadow_camera()
    walk, _, _ = shadow_walk_begin(shadow_map, view, projection, scene.camera_position, directions, enter, exit_)
    start_texel0, start_rate = walk.texel0.copy(), walk.texel_rate.copy()
    tiled = tile_walk_begin(walk, levels, empty)
    n = len(directions)
    fetches: list[list[Fetch]] = [[] for _ in range(n)]
    width, height = walk.size
    for _ in range(2 * (width + height + 2) + levels):
        level, texel = tiled.level.copy(), tiled.walk.texel.copy()
        going, moved, t_start, t_split, t_next, lit_first, lit_second = tile_walk_next(tiled, shadow_map, atlas, bias)
        if not going.any():
            break
        for i in np.flatnonzero(going):
            fetches[i].append(
                Fetch(
                    int(level[i]),
                    (int(texel[i, 0]), int(texel[i, 1])),
                    bool(moved[i]),
                    (float(t_start[i]), float(t_next[i])),
                    float(t_split[i]),
                    (bool(lit_first[i]), bool(lit_second[i])),
                )
            )
    return [
        RayWalk(
            fetches[i],
            _runs(fetches[i], enter[i], exit_[i], walk.t_end[i]),
            (float(enter[i]), float(exit_[i])),
            directions[i],
            start_texel0[i],
            start_rate[i],
        )
        for i in range(n)
    ]


def _runs(fetches: list[Fetch], enter: float, exit_: float, leave: float) -> list[tuple[float, float]]:
    """The lit spans the walk's parts give, as lib/sun_spans.glsl joins them: past the map
    the ray is lit, up to the segment's end."""
    runs, lit_from = [], float(enter)
    for f in fetches:
        if not f.moved:
            continue
        for at, lit in ((f.t[0], f.lit[0]), (f.split, f.lit[1])):
            if lit and lit_from is None:
                lit_from = at
            elif not lit and lit_from is not None:
                if at > lit_from:
                    runs.append((lit_from, at))
                lit_from = None
    if lit_from is None:
        lit_from = float(leave)
    if exit_ > lit_from:
        runs.append((lit_from, float(exit_)))
    return runs


def chosen_walk(gl, scene: Scene, params: dict) -> tuple[RayWalk, np.ndarray]:
    """The ray (of a coarse grid) whose walk finds the most lit spans, and the sun's map."""
    shadow_map = frame_loop.render(gl, scene, (8, 8), "sun_shadow", {})
    walks = [w for w in _walks(gl, scene, FIND_SIZE, params, shadow_map) if w.fetches]
    if not walks:
        raise HarnessError("no ray of the scene crosses the sun's shadow map inside the fog: no spans to draw")
    return max(walks, key=lambda w: (len(w.runs), -len(w.fetches))), shadow_map


def _svg(walk: RayWalk, crop: tuple[int, int, int, int], png: bytes) -> str:
    x0, y0, x1, y1 = crop  # texels, GL's rows (y up)
    w, h = (x1 - x0) * SCALE, (y1 - y0) * SCALE
    strip = 46
    to_x = lambda tx: (tx - x0) * SCALE  # noqa: E731
    to_y = lambda ty: (y1 - ty) * SCALE  # noqa: E731
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w} {h + strip}" role="img" '
        f'aria-labelledby="spans-figure-title">',
        "<title id=\"spans-figure-title\">One ray's walk through the sun's shadow map, and its lit spans</title>",
        f'<image href="data:image/png;base64,{base64.b64encode(png).decode()}" x="0" y="0" width="{w}" '
        f'height="{h}" style="image-rendering:pixelated"/>',
    ]
    for f in walk.fetches:
        side = 1 << f.level
        tx, ty = f.tile[0] * side, f.tile[1] * side
        if f.moved:
            colour = "#f2b134" if f.lit[0] and f.lit[1] else "#2f4b7c" if not (f.lit[0] or f.lit[1]) else "#c0504d"
            style = f'fill="{colour}" fill-opacity="0.45" stroke="{colour}"'
        else:
            style = 'fill="none" stroke="#888" stroke-dasharray="3 2"'
        parts.append(
            f'<rect class="fetch level-{f.level}{"" if f.moved else " down"}" x="{to_x(tx):.1f}" '
            f'y="{to_y(ty + side):.1f}" width="{side * SCALE}" height="{side * SCALE}" {style} stroke-width="1"/>'
        )
    t_a, t_b = walk.segment
    (ax, ay), (bx, by) = (walk.texel0 + walk.texel_rate * t for t in (t_a, t_b))
    parts.append(
        f'<line x1="{to_x(ax):.1f}" y1="{to_y(ay):.1f}" x2="{to_x(bx):.1f}" y2="{to_y(by):.1f}" '
        'stroke="#fff" stroke-width="1.5"/>'
    )
    # The strip: the ray's part in the fog, its lit spans filled.
    span = lambda t: 8 + (w - 16) * (t - t_a) / max(t_b - t_a, 1e-9)  # noqa: E731
    parts.append(f'<rect x="8" y="{h + 12}" width="{w - 16}" height="14" fill="#2f4b7c"/>')
    for a, b in walk.runs:
        parts.append(
            f'<rect class="lit-span" x="{span(a):.1f}" y="{h + 12}" width="{span(b) - span(a):.2f}" height="14" '
            'fill="#f2b134"/>'
        )
    parts += [
        f'<text x="8" y="{h + 42}" font-size="11" fill="#9aa4b2">{t_a:.1f} m</text>',
        f'<text x="{w - 8}" y="{h + 42}" font-size="11" fill="#9aa4b2" text-anchor="end">{t_b:.1f} m</text>',
        "</svg>",
    ]
    return "\n".join(parts) + "\n"


def map_image(shadow_map: np.ndarray, crop: tuple[int, int, int, int]) -> np.ndarray:
    """The crop of the map as a display image: nearer occluders darker, no occluder white."""
    x0, y0, x1, y1 = crop
    height = shadow_map.shape[0]
    depth = shadow_map[height - y1 : height - y0, x0:x1, 0].astype(np.float64)
    drawn = depth > 0
    grey = np.ones_like(depth)
    if drawn.any():
        low, high = depth[drawn].min(), depth[drawn].max()
        grey = np.where(drawn, 0.15 + 0.6 * (depth - low) / max(high - low, 1e-9), 1.0)
    image = np.repeat(np.repeat(grey, SCALE, axis=0), SCALE, axis=1)
    return np.stack([image] * 3 + [np.ones_like(image)], axis=-1)


def write_spans_figure(gl, scene: Scene, params: dict, out: Path) -> RayWalk:
    """Write the figure to out (.svg), whole or not at all."""
    if out.suffix != ".svg":
        raise HarnessError(f"output {out}: the figure is an .svg")
    if not out.parent.is_dir():
        raise HarnessError(f"output folder {out.parent} does not exist")
    walk, shadow_map = chosen_walk(gl, scene, params)
    corners = [
        (f.tile[0] << f.level, f.tile[1] << f.level, (f.tile[0] + 1) << f.level, (f.tile[1] + 1) << f.level)
        for f in walk.fetches
    ]
    size = shadow_map.shape[0]
    x0 = max(min(c[0] for c in corners) - PAD, 0)
    y0 = max(min(c[1] for c in corners) - PAD, 0)
    x1 = min(max(c[2] for c in corners) + PAD, size)
    y1 = min(max(c[3] for c in corners) + PAD, size)
    crop = (x0, y0, x1, y1)
    with tempfile.TemporaryDirectory(dir=out.parent) as folder:
        png = Path(folder) / "map.png"
        write_image(png, map_image(shadow_map, crop))
        svg = Path(folder) / "figure.svg"
        svg.write_text(_svg(walk, crop, png.read_bytes()))
        os.chmod(svg, 0o644)
        os.replace(svg, out)
    return walk
