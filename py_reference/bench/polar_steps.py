"""The polar integral's four GPU passes (shaders/polar_integral/) for a plan of
reference/polar_integral.py: local sums along each radius, block sums, prefix sums, and
the gather that reads each pixel's ray from them. A benchmark method, not a pass of the
manifest: the site does not draw it (shaders/README.md says why)."""

from __future__ import annotations

from ..reference.polar_integral import MAX_MOMENTS, PolarPlan
from .gpu_chain import GpuChain, Step

PASSES = ("local_sums", "block_sums", "prefix", "gather")


def polar_steps(chain: GpuChain, p: PolarPlan, source: str = "occlusion", out: str = "rays") -> list[Step]:
    grid = {
        "light_uv": p.light_uv,
        "aspect": p.aspect,
        "radius_grid": (p.radius_start, p.radius_step),
        "angle_grid": (p.angle_start, p.angle_step),
        "radius_scale": p.radius_scale,
        "cells": p.cells,
        "block": p.block,
    }
    k = p.moments
    program = {name: chain.peer_program(f"polar_integral/{name}.frag") for name in PASSES}
    coefficients = tuple(p.coefficients) + (0.0,) * (MAX_MOMENTS - k)
    width, height = p.occlusion_size
    return [
        Step(program["local_sums"], {"occlusion": source}, "polar_local", (k * p.cells, p.rows), grid),
        Step(program["block_sums"], {"local_sums": "polar_local"}, "polar_blocks", (k * p.blocks, p.rows), grid),
        Step(
            program["prefix"],
            {"local_sums": "polar_local", "block_sums": "polar_blocks"},
            "polar_prefix",
            (k * (p.cells + 1), p.rows),
            grid,
        ),
        Step(
            program["gather"],
            {"prefix": "polar_prefix"},
            out,
            p.out_size,
            dict(
                grid,
                moments=k,
                coefficients=coefficients,
                density=p.density,
                ray_scale=p.ray_scale,
                angle_mid=p.angle_mid,
                uv_per_pixel=(p.divisor / width, p.divisor / height),
            ),
        ),
    ]
