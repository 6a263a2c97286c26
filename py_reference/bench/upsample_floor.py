"""Where reduced-resolution rays lose their accuracy. The error a half or quarter
resolution blur keeps however many taps it takes (its floor) is measured with the
converged blur (4096 taps) at that resolution, upsampled by the composite, against the
converged blur at full resolution; and how much of it lies within NEAR_LIGHT_RADIUS of
the light, where the rays are brightest and sharpest (the sun's disc and whatever
crosses it). A floor that lies nearly all there says what to fix: the few pixels around
the light, not the rest of the image."""
from __future__ import annotations

import numpy as np

from ..gl_passes import GLPasses
from .gpu_chain import GpuChain

NEAR_LIGHT_RADIUS = 0.05  # of the image height: 36 px at 1280x720, 9 px at 320x180


def near_light_mask(size, light_uv) -> np.ndarray:
    """Pixels (rows top-down) whose centre is within NEAR_LIGHT_RADIUS of the light."""
    width, height = size
    ys, xs = np.mgrid[0:height, 0:width]
    light_x, light_y = light_uv[0] * width, (1.0 - light_uv[1]) * height  # uv has y up
    return np.hypot(xs + 0.5 - light_x, ys + 0.5 - light_y) < NEAR_LIGHT_RADIUS * height


def floor_record(upsampled: np.ndarray, reference: np.ndarray, peak: float, near: np.ndarray) -> dict:
    """RMSE (fraction of peak) of the whole frame, and the share of its square near the light."""
    squared = ((upsampled[..., :3].astype(np.float64) - reference[..., :3]) / peak) ** 2
    total = float(squared.sum())
    near_share = float(squared[near].sum()) / total if total > 0 else 0.0
    return {"rmse": float(np.sqrt(squared.mean())), "near_light_share": near_share,
            "rmse_without_near_light": float(np.sqrt(squared[~near].sum() / squared.size)),
            "near_light_pixels": float(near.mean()), "near_light_radius": NEAR_LIGHT_RADIUS}


def upsample_floors(gl: GLPasses, chain: GpuChain, size, light_uv, reference: np.ndarray, peak: float,
                    render) -> list[dict]:
    """One floor record per reduced resolution; `render(params)` draws the converged look
    at those blur parameters through the composite and returns its rays."""
    from .screen_methods import invariant_look

    divisors = gl.manifest.get_pass("radial_blur").output_divisor[1]
    near = near_light_mask(size, light_uv)
    out = []
    for resolution, divisor in divisors.items():
        if divisor == 1:
            continue
        upsampled = render(dict(invariant_look(gl, light_uv), rays_resolution=resolution))
        out.append(dict(resolution=resolution, **floor_record(upsampled, reference, peak, near)))
    return out
