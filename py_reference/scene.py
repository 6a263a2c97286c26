"""A scene: camera, sun, spot light and primitives, and what the passes derive from
them (view and projection, the light cameras, the sun on screen, the uniforms). Read
from its file by scene_file.py."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import camera as cam
from .errors import HarnessError
from .paths import SCENES_DIR


@dataclass(frozen=True)
class Primitive:
    type: str
    model: np.ndarray  # unit shape to world
    color: tuple[float, float, float]

    @property
    def normal_matrix(self) -> np.ndarray:
        return np.linalg.inv(self.model[:3, :3]).T


@dataclass(frozen=True)
class SpotLight:
    position: np.ndarray
    direction: np.ndarray  # unit, along the cone's axis
    cone_angle_deg: float  # half-angle
    color: np.ndarray
    intensity: float
    range: float  # how far its shadow map reaches


# The unit shapes' boxes (meshes.py), for the sun's shadow camera, and the spot's shadow
# camera: scenes/format/shapes_and_shadows.json, which the site reads too.
_DERIVED = json.loads((SCENES_DIR / "format" / "shapes_and_shadows.json").read_text())
UNIT_EXTENT = _DERIVED["unit_half_extent"]
SPOT_SHADOW_MARGIN_DEG = _DERIVED["spot_shadow_margin_deg"]  # the spot's shadow camera sees a little past its cone
SPOT_SHADOW_NEAR = _DERIVED["spot_shadow_near"]


@dataclass(frozen=True)
class Scene:
    name: str
    path: Path
    camera_position: np.ndarray
    camera_target: np.ndarray
    camera_up: np.ndarray
    fov_y_deg: float
    near: float
    far: float
    sun_direction: np.ndarray  # unit, toward the sun
    sun_angular_diameter_deg: float
    sun_color: np.ndarray
    sun_intensity: float
    sky_color: np.ndarray
    primitives: tuple[Primitive, ...]
    spot: SpotLight | None = None

    def camera_to_world(self) -> np.ndarray:
        return cam.look_at(self.camera_position, self.camera_target, self.camera_up)

    def view(self) -> np.ndarray:
        return np.linalg.inv(self.camera_to_world())

    def projection(self, width: int, height: int) -> np.ndarray:
        return cam.perspective(self.fov_y_deg, width / height, self.near, self.far)

    def light_uv(self, width: int, height: int) -> tuple[np.ndarray, float]:
        """Screen UV of the sun and its clip w (<= 0: behind the camera)."""
        return cam.screen_position(self.sun_direction, self.view(), self.projection(width, height))

    def light_radius(self, width: int, height: int, rim_points: int) -> float:
        """The sun disc's radius on screen in image heights: the farthest of `rim_points`
        points of its rim (the manifest's SUN_RIM_POINTS) from its projected centre
        (perspective stretches it away from the view axis). 0 when any of it is behind
        the camera: then there are no rays to grade."""
        centre, w = self.light_uv(width, height)
        if w <= 0:
            return 0.0
        d = cam.normalized(self.sun_direction)
        across = cam.normalized(np.cross(d, cam.any_up(d)))
        other = np.cross(across, d)
        half = np.radians(self.sun_angular_diameter_deg / 2)
        radius = 0.0
        for k in range(rim_points):
            phi = 2 * np.pi * k / rim_points
            rim = np.cos(half) * d + np.sin(half) * (np.cos(phi) * across + np.sin(phi) * other)
            uv, rim_w = cam.screen_position(rim, self.view(), self.projection(width, height))
            if rim_w <= 0:
                return 0.0
            radius = max(radius, float(np.hypot((uv[0] - centre[0]) * width / height, uv[1] - centre[1])))
        return radius

    def from_scene(self, name: str, width: int, height: int, constants: dict):
        """The value of a from_scene parameter (the manifest marks them) for this view;
        constants: the manifest's."""
        if name == "light_uv":
            uv, _ = self.light_uv(width, height)
            return [float(uv[0]), float(uv[1])]
        if name == "light_radius":
            return self.light_radius(width, height, int(constants["SUN_RIM_POINTS"]))
        raise HarnessError(f"the scene has no value for parameter {name!r}")

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        corners = []
        for p in self.primitives:
            e = UNIT_EXTENT[p.type]
            cube = np.array([[x, y, z, 1.0] for x in (-e, e) for y in (-e, e) for z in (-e, e)])
            corners.append((cube @ p.model.T)[:, :3])
        if not corners:
            return np.full(3, -1.0), np.full(3, 1.0)
        points = np.vstack(corners)
        return points.min(axis=0), points.max(axis=0)

    def sun_shadow_camera(self) -> tuple[np.ndarray, np.ndarray]:
        """View and orthographic projection of the sun looking at the scene's bounds."""
        low, high = self.bounds()
        centre = (low + high) / 2
        radius = max(float(np.linalg.norm(high - low)) / 2, 1e-3)
        eye = centre + self.sun_direction * 2 * radius
        view = np.linalg.inv(cam.look_at(eye, centre, cam.any_up(self.sun_direction)))
        cube = np.array(
            [[x, y, z, 1.0] for x in (low[0], high[0]) for y in (low[1], high[1]) for z in (low[2], high[2])]
        )
        seen = cube @ view.T
        near, far = -seen[:, 2].max(), -seen[:, 2].min()
        pad = 1e-3 * radius
        projection = cam.orthographic(
            seen[:, 0].min() - pad,
            seen[:, 0].max() + pad,
            seen[:, 1].min() - pad,
            seen[:, 1].max() + pad,
            max(near - pad, 1e-3),
            far + pad,
        )
        return view, projection

    def spot_shadow_camera(self) -> tuple[np.ndarray, np.ndarray]:
        spot = self.spot
        if spot is None:
            return np.eye(4), np.eye(4)
        view = np.linalg.inv(cam.look_at(spot.position, spot.position + spot.direction, cam.any_up(spot.direction)))
        fov = 2 * (spot.cone_angle_deg + SPOT_SHADOW_MARGIN_DEG)
        return view, cam.perspective(fov, 1.0, SPOT_SHADOW_NEAR, spot.range)

    def has_camera(self, which: str) -> bool:
        return which != "spot" or self.spot is not None

    def camera(self, which: str, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
        """View and projection of the scene camera or of a light's shadow camera."""
        if which == "sun":
            return self.sun_shadow_camera()
        if which == "spot":
            return self.spot_shadow_camera()
        return self.view(), self.projection(width, height)

    def bindings(self, width: int, height: int) -> dict[str, np.ndarray | float]:
        """Values of the manifest's scene-wide bindings for an image of this size."""
        projection = self.projection(width, height)
        sun_view, sun_projection = self.sun_shadow_camera()
        spot_view, spot_projection = self.spot_shadow_camera()
        spot = self.spot
        return {
            # A single frame has no history; render_sequence sets these for the frames after it.
            "previousViewMatrix": self.view(),
            "previousProjectionMatrix": projection,
            "historyValid": 0,
            "cameraPosition": self.camera_position,
            "sunShadowViewMatrix": sun_view,
            "sunShadowProjectionMatrix": sun_projection,
            "spotPosition": spot.position if spot else np.zeros(3),
            "spotDirection": spot.direction if spot else np.array([0.0, -1.0, 0.0]),
            "spotColor": spot.color if spot else np.zeros(3),
            "spotIntensity": spot.intensity if spot else 0.0,
            "spotConeAngle": spot.cone_angle_deg if spot else 0.0,
            "spotShadowViewMatrix": spot_view,
            "spotShadowProjectionMatrix": spot_projection,
            "projectionMatrix": projection,
            "viewMatrix": self.view(),
            "projectionMatrixInverse": np.linalg.inv(projection),
            "viewProjectionMatrix": projection @ self.view(),
            "cameraMatrixWorld": self.camera_to_world(),
            "sunDirection": self.sun_direction,
            "sunAngularDiameter": self.sun_angular_diameter_deg,
            "sunColor": self.sun_color,
            "sunIntensity": self.sun_intensity,
            "skyColor": self.sky_color,
        }
