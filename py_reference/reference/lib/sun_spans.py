"""NumPy twin of shaders/lib/sun_spans.glsl, float64, vectorised over rays: the sun's
single scattering along each view ray, exact span by span of constant visibility, the
spans from the walk through the sun's shadow map and its tiles (shadow_walk_tiles.py), or
along the ray's epipolar slice's row of the map (shadow_walk_rows.py)."""

from __future__ import annotations

import numpy as np

from .fog_lights import fog_sun_depth
from .fog_optical_depth import fog_optical_depth
from .shadow_walk import shadow_walk_begin
from .shadow_walk_rows import row_walk_begin, row_walk_next
from .shadow_walk_tiles import tile_walk_begin, tile_walk_next
from .step_integral_dimmed import step_integral_dimmed


class _Runs:
    """Where each ray's lit run began (nan in shadow) and the light of its runs ended."""

    def __init__(self, params, to_sun, origin, directions, enter):
        self.params, self.to_sun = params, to_sun
        self.origin, self.directions = np.asarray(origin, float), directions
        self.sigma_t = np.asarray(params["sigma_s"], float) + np.asarray(params["sigma_a"], float)
        dimmed = params["sun_transmittance"] == "on" and to_sun[1] > 1e-6
        lean = directions[:, 1] / to_sun[1] if dimmed else np.zeros(len(directions))
        self.rate = self.sigma_t * (1 - lean)[:, None]
        self.lit_from = np.array(enter, float, copy=True)
        self.sum = np.zeros((len(directions), 3))

    def span(self, rows, a, b):
        """The integral of rho T_view T_sun over [a, b] of the given rays (sunSpan)."""
        top, falloff = self.params["fog_top"], self.params["height_falloff"]
        origin = np.broadcast_to(self.origin, (len(rows), 3))
        pa = origin + a[:, None] * self.directions[rows]
        pb = origin + b[:, None] * self.directions[rows]
        view_depth = fog_optical_depth(origin, pa, top, falloff)
        span_depth = fog_optical_depth(pa, pb, top, falloff)
        tau0 = self.sigma_t * view_depth[:, None] + fog_sun_depth(self.params, self.to_sun, pa)
        out = step_integral_dimmed(self.rate[rows], span_depth[:, None], tau0)
        return np.where((b > a)[:, None], out, 0.0)

    def at(self, going, a, lit):
        """The next stretch from a of each going ray, lit or not (spanRunsNote)."""
        starts = going & lit & np.isnan(self.lit_from)
        ends = np.flatnonzero(going & ~lit & ~np.isnan(self.lit_from))
        if len(ends):
            self.sum[ends] += self.span(ends, self.lit_from[ends], a[ends])
            self.lit_from[ends] = np.nan
        self.lit_from = np.where(starts, a, self.lit_from)


def sun_spans(
    shadow_map, tiles, levels, empty, view, projection, bias, params, to_sun, origin, directions, enter, exit_,
    rows=None,
):  # fmt: skip
    """The integral of rho T_view T_sun over the lit parts of each ray's [enter, exit]
    (n, 3), before sigma_s, phase and colour; and the fetches each walk made (n,).
    tiles: the map's tiles (shadow_tiles.frag's atlas) of `levels` levels, `empty` SHADOW_TILE_EMPTY.
    rows: for rays of epipolar slices, (texture, Rows, each ray's slice, SHADOW_ROW_LEVELS,
    SHADOW_ROW_DRIFT): the rays that follow their slice's row walk it (sunSpansLightAlongRow)."""
    walk, _, leave = shadow_walk_begin(shadow_map, view, projection, origin, directions, enter, exit_)
    width, height = walk.size
    runs = _Runs(params, to_sun, origin, directions, enter)
    everyone = np.ones(len(directions), bool)
    walked = np.zeros(len(directions), np.int64)
    on_row = np.zeros(len(directions), bool)
    if rows is not None:
        texture, lines_rows, slices, row_levels, drift = rows
        along, on_row = row_walk_begin(walk, lines_rows, slices, row_levels, drift)
        for _ in range(2 * (lines_rows.samples + 2) + row_levels):  # the walk's bound (shadow_walk_rows.glsl)
            going, moved, *pieces = row_walk_next(along, texture, bias)
            if not going.any():
                break
            for t_start, t_split, lit_first, lit_second in pieces:
                runs.at(going & moved, t_start, lit_first)
                runs.at(going & moved, t_split, lit_second)
            walked += going
    walk = tile_walk_begin(walk, levels, empty)
    walk.done = on_row.copy()  # those walked their rows
    for _ in range(2 * (width + height + 2) + levels):  # the walk's bound (shadow_walk_tiles.glsl)
        going, moved, t_start, t_split, t_next, lit_first, lit_second = tile_walk_next(walk, shadow_map, tiles, bias)
        if not going.any():
            break
        runs.at(going & moved, t_start, lit_first)
        runs.at(going & moved, t_split, lit_second)
        walked += going
    runs.at(everyone, leave, everyone)  # past the map, lit
    runs.at(everyone, np.asarray(exit_, float), ~everyone)  # the end closes the last run
    return runs.sum, walked
