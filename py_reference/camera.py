"""Camera and transform matrices, in the conventions of GL and three.js.

Matrices are float64 NumPy arrays, row-major, acting on column vectors (M @ v); the GL
side uploads their transpose, which is GL's column-major order.
"""

from __future__ import annotations

import math

import numpy as np


def normalized(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def look_at(position, target, up) -> np.ndarray:
    """Camera-to-world matrix (three.js camera.matrixWorld) of a camera at `position`
    looking at `target`; the camera looks down its own -Z axis."""
    position = np.asarray(position, dtype=np.float64)
    back = normalized(position - np.asarray(target, dtype=np.float64))
    right = normalized(np.cross(up, back))
    true_up = np.cross(back, right)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = right, true_up, back, position
    return m


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """The GL projection matrix (three.js PerspectiveCamera.projectionMatrix)."""
    f = 1.0 / math.tan(math.radians(fov_y_deg) / 2.0)
    return np.array(
        [
            [f / aspect, 0.0, 0.0, 0.0],
            [0.0, f, 0.0, 0.0],
            [0.0, 0.0, (far + near) / (near - far), 2.0 * far * near / (near - far)],
            [0.0, 0.0, -1.0, 0.0],
        ]
    )


def orthographic(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """The GL orthographic projection (three.js OrthographicCamera.projectionMatrix)."""
    return np.array(
        [
            [2 / (right - left), 0.0, 0.0, -(right + left) / (right - left)],
            [0.0, 2 / (top - bottom), 0.0, -(top + bottom) / (top - bottom)],
            [0.0, 0.0, -2 / (far - near), -(far + near) / (far - near)],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def any_up(direction) -> np.ndarray:
    """An up vector not parallel to `direction`."""
    return np.array([1.0, 0.0, 0.0]) if abs(normalized(direction)[1]) > 0.99 else np.array([0.0, 1.0, 0.0])


def euler_xyz(rotation_deg) -> np.ndarray:
    """Rotation matrix of three.js Euler angles in its default 'XYZ' order: Rx @ Ry @ Rz."""
    x, y, z = (math.radians(a) for a in rotation_deg)
    cx, sx, cy, sy, cz, sz = math.cos(x), math.sin(x), math.cos(y), math.sin(y), math.cos(z), math.sin(z)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rx @ ry @ rz


def compose(position, rotation_deg, scale) -> np.ndarray:
    """T @ R @ S, the order of three.js Object3D.matrix."""
    m = np.eye(4)
    m[:3, :3] = euler_xyz(rotation_deg) * np.asarray(scale, dtype=np.float64)[None, :]
    m[:3, 3] = position
    return m


def screen_position(direction, view: np.ndarray, projection: np.ndarray) -> tuple[np.ndarray, float]:
    """UV of a direction at infinity (the sun) and its clip w; w <= 0 means the direction
    points behind the camera, where a screen position has no meaning."""
    clip = projection @ view @ np.append(normalized(direction), 0.0)
    w = clip[3]
    uv = (clip[:2] / w) * 0.5 + 0.5 if w != 0 else np.array([np.inf, np.inf])
    return uv, w
