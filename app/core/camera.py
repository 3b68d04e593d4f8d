"""View and projection matrices with gluLookAt / gluPerspective conventions, and light placement.

Pure core: must not import moderngl, glfw or imgui_bundle. Matrices are (4, 4) float64 numpy arrays
that act on column vectors (p_eye = view @ p_world), i.e. the math convention, not GL's storage order.
"""

from __future__ import annotations

import math

import numpy as np

from app.core.model import Camera, Light, Step, Transform


def unit(vector: np.ndarray) -> np.ndarray:
    """vector / |vector| for one non-zero vector (3,), scaled first so tiny or huge components stay exact."""
    scaled = vector / np.max(np.abs(vector))
    result: np.ndarray = scaled / np.sqrt(scaled @ scaled)
    return result


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b of two 3-vectors: np.cross's very products and differences, without its general machinery (a
    tenth of its time; the camera and the light markers take several a frame while a drag goes on)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    """gluLookAt: world → eye. The eye ends at the origin looking down −z with `up` along +y."""
    eye = np.asarray(eye, dtype=np.float64)
    forward = unit(np.asarray(target, dtype=np.float64) - eye)
    side = unit(cross(forward, unit(np.asarray(up, dtype=np.float64))))
    true_up = cross(side, forward)
    view = np.identity(4)
    view[0, :3] = side
    view[1, :3] = true_up
    view[2, :3] = -forward
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """gluPerspective: eye → clip space."""
    f = 1.0 / math.tan(math.radians(fov_y_deg) / 2.0)
    projection = np.zeros((4, 4))
    projection[0, 0] = f / aspect
    projection[1, 1] = f
    projection[2, 2] = (far + near) / (near - far)
    projection[2, 3] = 2.0 * far * near / (near - far)
    projection[3, 2] = -1.0
    return projection


def frustum(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """glFrustum: eye → clip space (GL 2.1 §2.11.2)."""
    projection = np.zeros((4, 4))
    projection[0, 0] = 2.0 * near / (right - left)
    projection[0, 2] = (right + left) / (right - left)
    projection[1, 1] = 2.0 * near / (top - bottom)
    projection[1, 2] = (top + bottom) / (top - bottom)
    projection[2, 2] = -(far + near) / (far - near)
    projection[2, 3] = -2.0 * far * near / (far - near)
    projection[3, 2] = -1.0
    return projection


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """glOrtho: eye → clip space (GL 2.1 §2.11.2)."""
    projection = np.identity(4)
    projection[0, 0] = 2.0 / (right - left)
    projection[0, 3] = -(right + left) / (right - left)
    projection[1, 1] = 2.0 / (top - bottom)
    projection[1, 3] = -(top + bottom) / (top - bottom)
    projection[2, 2] = -2.0 / (far - near)
    projection[2, 3] = -(far + near) / (far - near)
    return projection


def gl_matrix(values: list[float]) -> np.ndarray:
    """16 numbers column by column, as glLoadMatrix and glMultMatrix take them, as a (4, 4) matrix."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T.copy()


def view_matrix(camera: Camera) -> np.ndarray:
    """World → eye: the camera's view matrix where it has one, else gluLookAt(eye, target, up)."""
    if camera.view_matrix is not None:
        return gl_matrix(camera.view_matrix)
    return look_at(np.array(camera.eye), np.array(camera.target), np.array(camera.up))


def rotation_matrix(angle_deg: float, axis: list[float]) -> np.ndarray:
    """glRotate(angle, x, y, z) (4, 4): counter-clockwise by angle_deg about the unit axis (GL 2.1 §2.11.2)."""
    x, y, z = unit(np.asarray(axis, dtype=np.float64))
    angle = math.radians(angle_deg)
    c, s = math.cos(angle), math.sin(angle)
    rotation = np.identity(4)
    rotation[:3, :3] = [[x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s],
                        [y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s],
                        [x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c]]
    return rotation


def step_matrix(step: Step) -> np.ndarray:
    """The (4, 4) matrix one modelview call multiplies by (GL 2.1 §2.11.2)."""
    if step.call == "rotate":
        return rotation_matrix(step.values[0], step.values[1:])
    if step.call == "matrix":
        return gl_matrix(step.values)
    matrix = np.identity(4)
    if step.call == "translate":
        matrix[:3, 3] = step.values
    else:
        matrix[:3, :3] = np.diag(np.asarray(step.values, dtype=np.float64))
    return matrix


def model_matrix(transform: Transform) -> np.ndarray:
    """The object's model matrix (4, 4), object → world: its steps in order, then glRotate and glScale:
    steps · R · S (the identity by default)."""
    model = np.identity(4)
    if transform.rotation_deg != 0.0:
        model = rotation_matrix(transform.rotation_deg, transform.rotation_axis)
    model[:3, :3] = model[:3, :3] * np.asarray(transform.scale, dtype=np.float64)  # R · diag(scale)
    for step in reversed(transform.steps):
        model = step_matrix(step) @ model
    return model


def normal_matrix(model_view: np.ndarray) -> np.ndarray:
    """(M⁻¹)ᵀ of the modelview's upper 3×3 (3, 3): object normals to eye normals (GL 2.1 §2.11.3)."""
    result: np.ndarray = np.linalg.inv(model_view[:3, :3]).T
    return result


def rescale_factor(model_view: np.ndarray) -> float:
    """GL_RESCALE_NORMAL's f = 1/√(m31² + m32² + m33²), m_3j the third row of M⁻¹'s upper 3×3 (GL 2.1 §2.11.3;
    Mesa's STATE_NORMAL_SCALE): a unit object normal comes out unit when M scales uniformly."""
    third_row = np.linalg.inv(model_view[:3, :3])[2]
    return float(1.0 / math.sqrt(float(third_row @ third_row)))


def to_eye_space(view: np.ndarray, positions: np.ndarray, normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World (N, 3) positions and normals to eye space by `view`, as GL's modelview does under an identity
    model matrix; the normal matrix is view's 3×3 itself, since gluLookAt's view is a rigid motion."""
    rotation = view[:3, :3]
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    normals = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    return positions @ rotation.T + view[:3, 3], normals @ rotation.T


def projection_matrix(camera: Camera, aspect: float) -> np.ndarray:
    """Eye → clip space by the camera's projection (4, 4); `aspect` (width / height) is gluPerspective's, the
    picture's. glFrustum, glOrtho and a loaded matrix ("matrix", glLoadMatrix) take their numbers as given, so a
    picture of another aspect stretches them, as GL does."""
    if camera.projection == "matrix" and camera.projection_matrix is not None:
        return gl_matrix(camera.projection_matrix)
    if camera.projection == "frustum":
        return frustum(camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far)
    if camera.projection == "ortho":
        return ortho(camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far)
    return perspective(camera.fov_y_deg, aspect, camera.near, camera.far)


def light_in_eye_space(light: Light, view: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The light's position P_pli (4,) and spot direction s_dli (3,, unnormalised) in eye space.

    An "eye" light is used as given (glLight under an identity modelview, a headlight). A "world"
    light is transformed as glLight after gluLookAt: position by the full 4×4, direction by the 3×3.
    """
    position = np.asarray(light.position, dtype=np.float64)
    direction = np.asarray(light.spot_direction, dtype=np.float64)
    if light.space == "world":
        return view @ position, view[:3, :3] @ direction
    return position.copy(), direction.copy()


def light_in_world_space(light: Light, view: np.ndarray, view_inverse: np.ndarray | None = None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """The light's position (4,) and spot direction (3,) in world space (an "eye" light moves with the eye).
    view_inverse: np.linalg.inv(view), where the caller has it (once for all the lights)."""
    position = np.asarray(light.position, dtype=np.float64)
    direction = np.asarray(light.spot_direction, dtype=np.float64)
    if light.space == "eye":
        inverse = np.linalg.inv(view) if view_inverse is None else view_inverse
        return inverse @ position, inverse[:3, :3] @ direction
    return position, direction


def as_look_at(camera: Camera) -> None:
    """Replace the camera's view matrix (if it has one) by the look-at that makes the same view: eye = −Rᵀt,
    looking down the matrix's −z with its +y up, the target at the eye's distance from the world's origin (1 at
    least). Turning the camera needs a target to turn around."""
    if camera.view_matrix is None:
        return
    view = gl_matrix(camera.view_matrix)
    rotation, translation = view[:3, :3], view[:3, 3]
    eye = -rotation.T @ translation
    forward = -rotation[2]
    distance = max(float(np.linalg.norm(eye)), 1.0)
    camera.eye = [float(v) for v in eye]
    camera.target = [float(v) for v in eye + distance * forward]
    camera.up = [float(v) for v in rotation[1]]
    camera.view_matrix = None


def orbit(camera: Camera, yaw_deg: float, pitch_deg: float) -> None:
    """Turn the eye around the target: yaw about the up axis, pitch about the camera's side axis.

    Pitch stops 1° short of the poles so `up` never becomes parallel to the view direction.
    """
    as_look_at(camera)
    target = np.array(camera.target, dtype=np.float64)
    up = np.array(camera.up, dtype=np.float64)
    up /= np.linalg.norm(up)
    offset = np.array(camera.eye, dtype=np.float64) - target
    radius = float(np.linalg.norm(offset))
    direction = offset / radius
    elevation = math.degrees(math.asin(float(np.clip(direction @ up, -1.0, 1.0))))
    pitch_deg = float(np.clip(elevation + pitch_deg, -89.0, 89.0)) - elevation
    offset = _rotate(offset, up, math.radians(yaw_deg))
    side = cross(up, offset)
    if np.linalg.norm(side) > 1e-12:
        offset = _rotate(offset, side / np.linalg.norm(side), -math.radians(pitch_deg))
    camera.eye = [float(v) for v in target + offset]


def dolly(camera: Camera, factor: float, min_distance: float = 0.2, max_distance: float = 50.0) -> None:
    """Move the eye toward (factor < 1) or away from (factor > 1) the target."""
    as_look_at(camera)
    target = np.array(camera.target, dtype=np.float64)
    offset = np.array(camera.eye, dtype=np.float64) - target
    distance = float(np.linalg.norm(offset))
    new_distance = float(np.clip(distance * factor, min_distance, max_distance))
    camera.eye = [float(v) for v in target + offset * (new_distance / distance)]


def pan(camera: Camera, dx: float, dy: float) -> None:
    """Shift eye and target together along the camera's side (dx) and up (dy) axes, in world units."""
    as_look_at(camera)
    view = view_matrix(camera)
    shift = dx * view[0, :3] + dy * view[1, :3]
    camera.eye = [float(v) for v in np.array(camera.eye) + shift]
    camera.target = [float(v) for v in np.array(camera.target) + shift]


def _rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation of v about the unit axis by angle (radians)."""
    c, s = math.cos(angle), math.sin(angle)
    return v * c + cross(axis, v) * s + axis * float(axis @ v) * (1.0 - c)


def fitted_size(size: tuple[int, int], viewport: list[int] | None) -> tuple[int, int]:
    """The largest picture of the viewport's aspect ratio inside `size` (width, height): the scene's own window
    shape, which its projection's numbers were written for; `size` itself where the scene has no viewport."""
    width, height = size
    if viewport is None or width <= 0 or height <= 0:
        return size
    scale = min(width / viewport[0], height / viewport[1])
    return max(1, min(width, round(viewport[0] * scale))), max(1, min(height, round(viewport[1] * scale)))
