"""Where reduced-resolution rays lose their accuracy. The error a half or quarter
resolution blur keeps however many taps it takes (its floor) is measured with the
converged blur (4096 taps) at that resolution, upsampled by the composite, against the
converged blur at full resolution; and how much of it lies in the composite's near-light
box at its default radius (the pixels near_light.vert covers), where the rays are
brightest and sharpest: the sun's disc and whatever crosses it. A floor that lies nearly
all there says what to fix: the few pixels around the light, not the rest of the image."""

from __future__ import annotations

import numpy as np

from ..gl_passes import GLPasses
from ..reference.composite import near_light_mask


def floor_record(upsampled: np.ndarray, reference: np.ndarray, peak: float, near: np.ndarray) -> dict:
    """RMSE (fraction of peak) of the whole frame, and the share of its square near the light."""
    squared = ((upsampled[..., :3].astype(np.float64) - reference[..., :3]) / peak) ** 2
    total = float(squared.sum())
    near_share = float(squared[near].sum()) / total if total > 0 else 0.0
    return {
        "rmse": float(np.sqrt(squared.mean())),
        "near_light_share": near_share,
        "rmse_without_near_light": float(np.sqrt(squared[~near].sum() / squared.size)),
        "near_light_pixels": float(near.mean()),
    }


def upsample_floors(gl: GLPasses, size, light_uv, reference: np.ndarray, peak: float, render) -> list[dict]:
    """One floor record per reduced resolution; `render(params)` draws the converged look
    at those blur parameters through the composite and returns its rays."""
    from .screen_steps import invariant_look

    divisors = gl.manifest.get_pass("radial_blur").output_divisor[1]
    composite = dict(gl.manifest.defaults("composite"), method="screen")  # the default near_light_radius
    out = []
    for resolution, divisor in divisors.items():
        if divisor == 1:
            continue
        params = dict(invariant_look(gl), rays_resolution=resolution)
        near = near_light_mask(dict(composite, **params, light_uv=light_uv), size, divisor)
        upsampled = render(params)
        out.append(
            dict(
                resolution=resolution,
                near_light_radius=composite["near_light_radius"],
                **floor_record(upsampled, reference, peak, near),
            )
        )
    return out
