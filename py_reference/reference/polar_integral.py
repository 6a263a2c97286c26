"""The polar integral of the invariant radial blur (shaders/polar_integral/): a candidate
method that computes each ray's integral exactly, up to resampling, instead of summing
taps (BRIEF section 3). The occlusion map is resampled on a polar grid around the light,
prefix-summed along each radius, and each pixel's ray read as a difference of two prefix
values. The blur weighs occlusion at radius r of a ray from distance rho by
decay^(R s) = exp(-a (1 - r / rho)), a = -R ln(decay) / density; that kernel is not one
exponential in r, so it is fitted by a polynomial in x = r / rho and the scan keeps one
prefix per power of r (a moment).

`plan` lays the grid out (the GL passes and this reference read the same plan);
`polar_rays` is the NumPy reference of the four passes, float64."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import HarnessError
from ..sizes import ceil_div, reduced
from .sampling import bilinear, rgba

MAX_MOMENTS = 8  # POLAR_MAX_MOMENTS in shaders/polar_integral/gather.frag


@dataclass(frozen=True)
class PolarPlan:
    light_uv: tuple[float, float]
    aspect: float
    radius_start: float  # where column 0 starts (image heights)
    radius_step: float
    cells: int
    block: int
    angle_start: float  # row 0's angle (radians)
    angle_step: float
    rows: int
    angle_mid: float
    radius_scale: float
    coefficients: tuple[float, ...]  # c_n of exp(-a (1 - x)) ~ sum_n c_n x^n on [1 - density, 1]
    density: float
    ray_scale: float  # exposure * weight * REFERENCE_SAMPLES
    divisor: int
    occlusion_size: tuple[int, int]

    @property
    def moments(self) -> int:
        return len(self.coefficients)

    @property
    def blocks(self) -> int:
        return ceil_div(self.cells, self.block)

    @property
    def out_size(self) -> tuple[int, int]:
        width, height = self.occlusion_size
        return reduced((width, height), self.divisor)

    def grid_texels(self) -> dict[str, int]:
        """Texels each pass draws: the three scan passes' grids and the gather's image."""
        k = self.moments
        width, height = self.out_size
        return {
            "local_sums": k * self.cells * self.rows,
            "block_sums": k * self.blocks * self.rows,
            "prefix": k * (self.cells + 1) * self.rows,
            "gather": width * height,
        }

    def fetches(self) -> int:
        """Texture fetches of the four passes together (local_sums: the cells of a block up
        to each, (block + 1) / 2 on average; block_sums: the blocks before each)."""
        texels = self.grid_texels()
        k, rows = self.moments, self.rows
        local = k * rows * sum(c % self.block + 1 for c in range(self.cells))
        blocks = k * rows * sum(range(self.blocks))
        return local + blocks + 2 * texels["prefix"] + 2 * (2 * k + 4) * texels["gather"]


def fit_kernel(decay: float, density: float, reference_samples: int, moments: int) -> tuple[float, ...]:
    """Monomial coefficients of exp(-a (1 - x)) interpolated at Chebyshev points of
    [1 - density, 1] with `moments` terms: the error falls as (a density / 4)^K / K!."""
    a = -reference_samples * math.log(decay) / density
    low = 1.0 - density
    fit = np.polynomial.Chebyshev.interpolate(lambda x: np.exp(-a * (1.0 - x)), moments - 1, domain=[low, 1.0])
    coefficients = fit.convert(kind=np.polynomial.Polynomial, domain=[-1, 1], window=[-1, 1]).coef
    return tuple(float(c) for c in np.pad(coefficients, (0, moments - len(coefficients))))


def plan(
    occlusion_size: tuple[int, int],
    divisor: int,
    params: dict,
    reference_samples: int,
    moments: int,
    cells_per_pixel: float = 1.0,
    rows_per_pixel: float = 1.0,
) -> PolarPlan:
    """The grid for rays at 1/divisor of occlusion_size: radii from the nearest tap any
    pixel's ray takes to the farthest pixel, a cell every 1/cells_per_pixel output pixels;
    angles over the arc the image spans seen from the light (the whole circle when the
    light is on the image), a row every 1/rows_per_pixel output pixels at the farthest
    pixel, with one row to spare at each end so that a bilinear read needs no wrap."""
    density, decay = params["density"], params["decay"]
    if params["mode"] != "invariant":
        raise HarnessError("the polar integral computes the invariant blur's ray integral (mode invariant)")
    if not 0.0 < density <= 1.0:
        raise HarnessError(f"the polar integral needs 0 < density <= 1 (rays that stop at the light), not {density}")
    if not 0.0 < decay <= 1.0:
        raise HarnessError(f"the polar integral needs 0 < decay <= 1, not {decay}")
    if not 1 <= moments <= MAX_MOMENTS:
        raise HarnessError(f"the polar integral keeps 1 to {MAX_MOMENTS} moments, not {moments}")
    width, height = occlusion_size
    aspect = width / height
    lu, lv = (float(c) for c in params["light_uv"])
    corners = np.array([((x - lu) * aspect, y - lv) for x in (0.0, 1.0) for y in (0.0, 1.0)])
    far = float(np.max(np.hypot(*corners.T)))
    near = float(np.hypot(max(-lu, lu - 1.0, 0.0) * aspect, max(-lv, lv - 1.0, 0.0)))
    pixel = divisor / height  # an output pixel, in image heights
    radius_start = (1.0 - density) * near
    radius_step = pixel / cells_per_pixel
    cells = max(1, math.ceil((far - radius_start) / radius_step))
    if near == 0.0:
        mid, half = 0.0, math.pi
    else:  # off the image: the arc that its corners span, less than half a turn
        mid = math.atan2(0.5 - lv, (0.5 - lu) * aspect)
        half = float(np.max(np.abs(np.angle(np.exp(1j * (np.arctan2(corners[:, 1], corners[:, 0]) - mid))))))
    angle_step = pixel / (rows_per_pixel * far)
    rows = math.ceil(2 * half / angle_step) + 3
    return PolarPlan(
        light_uv=(lu, lv),
        aspect=aspect,
        radius_start=radius_start,
        radius_step=radius_step,
        cells=cells,
        block=max(1, math.ceil(math.sqrt(cells))),
        angle_start=mid - half - angle_step,
        angle_step=angle_step,
        rows=rows,
        angle_mid=mid,
        radius_scale=radius_start + cells * radius_step,
        coefficients=fit_kernel(decay, density, reference_samples, moments),
        density=density,
        ray_scale=params["exposure"] * params["weight"] * reference_samples,
        divisor=divisor,
        occlusion_size=(width, height),
    )


def moment_weight(p: PolarPlan, column, r, n: int):
    """polarGridWeight: the integral of (r / radius_scale)^n dr from column's boundary to r."""
    start = p.radius_start + column * p.radius_step
    return p.radius_scale * ((r / p.radius_scale) ** (n + 1) - (start / p.radius_scale) ** (n + 1)) / (n + 1)


def prefix_sums(occlusion: np.ndarray, p: PolarPlan) -> np.ndarray:
    """The prefix pass's grid: (moments, rows, cells + 1, 3), the integral of
    (r / radius_scale)^n occlusion dr from radius_start to each cell boundary, occlusion
    taken at each cell's middle and constant over the cell."""
    image = occlusion[..., :3].astype(np.float64)
    angle = p.angle_start + np.arange(p.rows)[:, None] * p.angle_step
    k = np.arange(p.cells)[None, :]
    r = p.radius_start + (k + 0.5) * p.radius_step
    u = p.light_uv[0] + np.cos(angle) / p.aspect * r
    v = p.light_uv[1] + np.sin(angle) * r
    samples = bilinear(image, u, v)  # (rows, cells, 3)
    weights = np.stack([moment_weight(p, k, r + 0.5 * p.radius_step, n) for n in range(p.moments)])
    cells = samples[None] * weights[..., None]
    return np.concatenate([np.zeros(cells.shape[:2] + (1, 3)), np.cumsum(cells, axis=2)], axis=2)


def polar_rays(occlusion: np.ndarray, p: PolarPlan) -> np.ndarray:
    """The gather pass's output (RGBA, rows top-down) at the plan's output size."""
    prefix = prefix_sums(occlusion, p)
    width, height = p.out_size
    x = (np.arange(width) + 0.5)[None, :]
    y = (np.arange(height)[::-1] + 0.5)[:, None]
    u, v = np.broadcast_arrays(x * p.divisor / p.occlusion_size[0], y * p.divisor / p.occlusion_size[1])
    px, py = (u - p.light_uv[0]) * p.aspect, v - p.light_uv[1]
    rho = np.maximum(np.hypot(px, py), 1e-6)
    mx, my = math.cos(p.angle_mid), math.sin(p.angle_mid)
    angle = p.angle_mid + np.arctan2(mx * py - my * px, mx * px + my * py)
    row = (angle - p.angle_start) / p.angle_step

    below = np.clip(np.floor(row), 0, p.rows - 1)
    t = np.clip(row - below, 0.0, 1.0)[..., None]
    rows = below.astype(np.intp), np.minimum(below + 1, p.rows - 1).astype(np.intp)

    def boundary(n, column):
        # Column c holds the prefix at radius_start + c * radius_step; rows blended linearly.
        c = column.astype(np.intp)
        return prefix[n][rows[0], c] * (1 - t) + prefix[n][rows[1], c] * t

    def cell_below(r):
        return np.clip(np.floor((r - p.radius_start) / p.radius_step), 0, p.cells - 1)

    near = (1.0 - p.density) * rho
    columns = {"far": cell_below(rho), "near": cell_below(near)}
    occlusion_in = {key: (boundary(0, c + 1) - boundary(0, c)) / p.radius_step for key, c in columns.items()}
    total = np.zeros(rho.shape + (3,))
    for n, c in enumerate(p.coefficients):
        far_prefix = (
            boundary(n, columns["far"]) + occlusion_in["far"] * moment_weight(p, columns["far"], rho, n)[..., None]
        )
        near_prefix = (
            boundary(n, columns["near"]) + occlusion_in["near"] * moment_weight(p, columns["near"], near, n)[..., None]
        )
        total += c * (p.radius_scale / rho)[..., None] ** n * (far_prefix - near_prefix)
    return rgba(total * (p.ray_scale / (p.density * rho))[..., None])
