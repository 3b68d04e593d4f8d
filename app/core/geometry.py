"""Triangle meshes of the lit objects (sphere, teapot, torus, cube, plane) and of the light markers.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it); numpy and stdlib only.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from app.core import teapot_data
from app.core.i18n import _

if TYPE_CHECKING:
    from app.core.mesh_files import MeshPart
from app.core.model import (
    CHECKER_CELL,
    MESH_COLORS,
    MESH_FILE,
    OBJECTS,
    SHAPE_CALLS,
    TESSELLATION_RANGE,
    Shape,
    VertexColor,
)

TORUS_MAJOR_RADIUS = 0.7  # R: centre of the tube to the y axis; R + r = 1 fits the unit sphere
TORUS_MINOR_RADIUS = 0.3  # r: radius of the tube
CUBE_HALF_SIDE = 1.0 / math.sqrt(3.0)  # the corners lie on the unit sphere
PLANE_HALF_SIDE = 2.0  # the plane is x, z ∈ [−2, 2] (design.md, "Objects")
ARROW_SHAFT_RADIUS = 0.05
ARROW_HEAD_RADIUS = 0.12
ARROW_HEAD_LENGTH = 0.3


@dataclass(frozen=True, eq=False)
class Mesh:
    """An indexed triangle mesh in object space, which is world space (the model matrix is the identity).

    positions: (N, 3) float32, object space.
    normals:   (N, 3) float32, unit length, object space; per vertex, for smooth shading.
    indices:   (M, 3) uint32, one row per triangle, counter-clockwise seen from the side its normals
               point to, so the outside is the front face under glFrontFace(GL_CCW).
    colors:    (N, 4) float32 RGBA or None: the mesh's own colour of each vertex, the glColor a program sends
               with it (a mesh file's `v x y z r g b`); the vertex colour pattern "mesh" draws with them. None
               for a mesh without colours (every shape but a mesh file that has them).
    Meshes built here have read-only arrays (they may be cached and shared). eq=False: two meshes
    compare by identity, since comparing arrays elementwise has no single truth value.
    """

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray
    colors: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = len(self.positions)
        for name, array, dtype in (
            ("positions", self.positions, np.float32),
            ("normals", self.normals, np.float32),
            ("indices", self.indices, np.uint32),
        ):
            if array.dtype != dtype or array.ndim != 2 or array.shape[1] != 3:
                raise ValueError(f"Mesh.{name} must be an (N, 3) {np.dtype(dtype).name} array, "
                                 f"got {array.shape} {array.dtype}")
        if self.normals.shape[0] != n:
            raise ValueError(f"Mesh has {n} positions but {self.normals.shape[0]} normals")
        if self.indices.size and int(self.indices.max()) >= n:
            raise ValueError(f"Mesh.indices refer to vertex {int(self.indices.max())} of {n}")
        colors = self.colors
        if colors is not None and (colors.dtype != np.float32 or colors.shape != (n, 4)):
            raise ValueError(f"Mesh.colors must be None or an ({n}, 4) float32 array, one RGBA per vertex, "
                             f"got {colors.shape} {colors.dtype}")


@dataclass(frozen=True, eq=False)
class Lines:
    """Line segments in object space, as a glutWire* call draws them.

    positions: (N, 3) float32, object space: the vertices the call sends.
    normals:   (N, 3) float32, object space: the normal sent with each (GL lights lines with them).
    indices:   (L, 2) uint32, one row per segment in the order GL draws them; column 1 is the segment's
               provoking vertex (GL 2.1 Table 2.12: i + 1 of a strip or loop, 2i of GL_LINES), the one a
               flat-shaded line takes its colour from.
    The arrays are read-only. eq=False: two Lines compare by identity.
    """

    positions: np.ndarray
    normals: np.ndarray
    indices: np.ndarray

    def __post_init__(self) -> None:
        n = len(self.positions)
        for name, array, dtype, columns in (("positions", self.positions, np.float32, 3),
                                            ("normals", self.normals, np.float32, 3),
                                            ("indices", self.indices, np.uint32, 2)):
            if array.dtype != dtype or array.ndim != 2 or array.shape[1] != columns:
                raise ValueError(f"Lines.{name} must be an (N, {columns}) {np.dtype(dtype).name} array, "
                                 f"got {array.shape} {array.dtype}")
        if self.normals.shape[0] != n:
            raise ValueError(f"Lines has {n} positions but {self.normals.shape[0]} normals")
        if self.indices.size and int(self.indices.max()) >= n:
            raise ValueError(f"Lines.indices refer to vertex {int(self.indices.max())} of {n}")



def shape_key(shape: Shape, folder: str = "") -> tuple[object, ...]:
    """What an object's mesh is made from, as a hashable key: keyed_mesh(shape_key(shape)) builds it. The app's
    shapes have the key (kind, tessellation), as the light markers have."""
    if shape.kind in OBJECTS:
        return (shape.kind, shape.tessellation)
    if shape.kind == MESH_FILE:
        return (shape.kind, folder or ".", shape.path, shape.part)
    return (shape.kind, *(float(shape.parameters[p.name]) for p in SHAPE_CALLS[shape.kind]))


def object_mesh(shape: Shape, folder: str = "") -> Mesh | Lines:
    """The mesh of an object's shape, in the shape's own object space: one of the app's shapes (build_mesh),
    a GLUT or GLU call's (gl_shapes), or a mesh file's part (mesh_files, its path relative to `folder`).
    Cached; the arrays are read-only."""
    return keyed_mesh(shape_key(shape, folder))


def keyed_mesh(key: tuple[object, ...]) -> Mesh | Lines:
    """The mesh of shape_key(shape, folder)."""
    kind = str(key[0])
    if kind in OBJECTS:
        return build_mesh(kind, int(key[1]))  # type: ignore[call-overload]
    if kind == MESH_FILE:
        return mesh_file_part(str(key[1]), str(key[2]), str(key[3])).mesh
    from app.core import gl_shapes  # noqa: PLC0415 (gl_shapes builds on this module's Mesh and Lines)

    return gl_shapes.shape_mesh(kind, *(float(value) for value in key[1:]))  # type: ignore[arg-type]


def mesh_file_part(folder: str, path: str, part: str) -> MeshPart:
    """The part `part` (an MTL material's name) of the mesh file at `path`, relative to `folder`. Raises
    mesh_files.MeshFileError (one line) where the file cannot be read or has no such part."""
    from app.core import mesh_files  # noqa: PLC0415 (tinyobjloader loads only where a scene has a mesh file)

    read = mesh_files.read_mesh_file(path, folder)
    for found in read.parts:
        if found.name == part:
            return found
    names = ", ".join(f'"{found.name}"' for found in read.parts)
    raise mesh_files.MeshFileError(path, _("has no part {part}; its parts are {names}").format(
        part=f'"{part}"', names=names))


def build_mesh(kind: str, tessellation: int) -> Mesh:
    """The mesh of scene object `kind` ("sphere", "teapot", "torus", "cube", "plane").

    `tessellation` (an integer in [4, 256]) is the number of segments around the sphere's and the
    torus's axis and around the teapot's (4 patches around, max(3, tessellation // 4) segments along
    each patch side), of cells along each side of the plane, and 8 times the number of cells along each
    side of a cube face (at least 1). Results are cached; their arrays are read-only.
    """
    if kind not in OBJECTS:
        raise ValueError(f"object {kind!r} is not known; use one of {', '.join(OBJECTS)}")
    low, high = TESSELLATION_RANGE
    if isinstance(tessellation, bool) or not isinstance(tessellation, (int, np.integer)):
        raise ValueError(f"tessellation must be an integer from {low} to {high}, got {tessellation!r}")
    if not low <= tessellation <= high:
        raise ValueError(f"tessellation {tessellation} is not allowed; use an integer from {low} to {high}")
    return _build_mesh_cached(kind, int(tessellation))


@lru_cache(maxsize=32)
def _build_mesh_cached(kind: str, tessellation: int) -> Mesh:
    if kind == "sphere":
        return uv_sphere(tessellation)
    if kind == "teapot":
        return teapot(max(3, tessellation // 4))
    if kind == "torus":
        return torus(tessellation)
    if kind == "cube":
        return cube(max(1, tessellation // 8))
    return plane(tessellation)


def vertex_colors(positions: np.ndarray, vertex_color: VertexColor, mesh_colors: np.ndarray | None = None
                  ) -> np.ndarray:
    """The current colour glColor of each vertex (N, 4) float64, from object-space positions (N, 3) and the
    scene's pattern (model.VertexColor): one colour, a gradient along object x, a checker of CHECKER_CELL
    cubes, or ("mesh") the mesh's own colours `mesh_colors` (N, 4), its Mesh.colors: white (1, 1, 1, 1), GL's
    initial current colour, where the mesh has none (None), as tinyobjloader reads a `v` line without colour.
    The same colours go to the GPU, to the numpy equation and to the C and GLSL exports."""
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    if vertex_color.pattern == MESH_COLORS:
        if mesh_colors is None:
            return np.ones((len(positions), 4))
        colors = np.asarray(mesh_colors, dtype=np.float64)
        if colors.shape != (len(positions), 4):
            raise ValueError(f"mesh_colors must be ({len(positions)}, 4), one RGBA per position, got {colors.shape}")
        return colors.copy()
    first = np.asarray(vertex_color.color, dtype=np.float64)
    second = np.asarray(vertex_color.second_color, dtype=np.float64)
    if vertex_color.pattern == "gradient" and len(positions):
        x = positions[:, 0]
        span = float(x.max() - x.min())
        t = (x - x.min()) / span if span > 0.0 else np.zeros(len(x))
        return first + t[:, None] * (second - first)
    if vertex_color.pattern == "checker":
        cells = np.floor(positions / CHECKER_CELL).astype(np.int64).sum(axis=1)
        return np.where((cells % 2 == 0)[:, None], first, second)
    return np.broadcast_to(first, (len(positions), 4)).copy()


def mesh_vertex_colors(mesh: Mesh | Lines, vertex_color: VertexColor) -> np.ndarray:
    """vertex_colors of `mesh`'s positions, with its own colours (Mesh.colors; Lines have none) for "mesh"."""
    return vertex_colors(mesh.positions, vertex_color, mesh.colors if isinstance(mesh, Mesh) else None)


def uv_sphere(segments: int, radius: float = 1.0) -> Mesh:
    """A UV sphere centred at the origin, poles on the y axis.

    `segments` (≥ 4) longitude segments around y and segments // 2 latitude bands from pole to pole;
    (segments // 2 + 1) × (segments + 1) vertices (the seam and the poles are duplicated).
    Normals are the positions divided by `radius`: for radius 1 they are the same numbers.
    """
    _check_at_least("segments", segments, 4)
    bands = segments // 2
    theta = np.linspace(0.0, math.pi, bands + 1)  # polar angle from +y
    phi = np.linspace(0.0, 2.0 * math.pi, segments + 1)  # longitude from +z towards +x
    sin_theta, cos_theta = np.sin(theta), np.cos(theta)
    sin_theta[[0, -1]] = 0.0  # poles exactly on the axis
    cos_theta[[0, -1]] = (1.0, -1.0)
    t, p = np.meshgrid(sin_theta, phi, indexing="ij")
    c, _longitude = np.meshgrid(cos_theta, phi, indexing="ij")
    unit = np.stack([t * np.sin(p), c, t * np.cos(p)], axis=-1).reshape(-1, 3)
    indices = _grid_triangles(bands + 1, segments + 1, collapsed_u0=True, collapsed_u1=True)
    mesh = _mesh(unit * radius, unit, indices)
    return Mesh(mesh.normals, mesh.normals, mesh.indices) if radius == 1.0 else mesh


def torus(segments: int, major_radius: float = TORUS_MAJOR_RADIUS,
          minor_radius: float = TORUS_MINOR_RADIUS) -> Mesh:
    """A torus around the y axis, centred at the origin; R + r = 1 by default so it fits the unit sphere.

    `segments` (≥ 4) around the major circle and m = max(3, segments // 2) around the tube;
    (segments + 1) × (m + 1) vertices (both seams duplicated).
    """
    _check_at_least("segments", segments, 4)
    tube_segments = max(3, segments // 2)
    alpha = np.linspace(0.0, 2.0 * math.pi, segments + 1)  # around y, from +z towards +x
    beta = np.linspace(0.0, 2.0 * math.pi, tube_segments + 1)  # around the tube, from outside upwards
    a, b = np.meshgrid(alpha, beta, indexing="ij")
    normals = np.stack([np.cos(b) * np.sin(a), np.sin(b), np.cos(b) * np.cos(a)], axis=-1)
    ring = major_radius * np.stack([np.sin(a), np.zeros_like(a), np.cos(a)], axis=-1)
    positions = ring + minor_radius * normals
    indices = _grid_triangles(segments + 1, tube_segments + 1)
    return _mesh(positions.reshape(-1, 3), normals.reshape(-1, 3), indices)


def cube(cells: int, half_side: float = CUBE_HALF_SIDE) -> Mesh:
    """An axis-aligned cube centred at the origin; by default its corners lie on the unit sphere.

    Each of the 6 faces has its own (cells + 1)² vertices on a regular grid, all with the face's exact
    normal, so edges stay sharp and per-vertex lighting has vertices inside the faces. Faces are in the
    order +x, −x, +y, −y, +z, −z.
    """
    _check_at_least("cells", cells, 1)
    eye = np.identity(3)
    x, y, z = eye
    # (normal, a, b) with a × b = normal: rows run along a, columns along b, so the grid is CCW outside.
    faces = ((x, y, z), (-x, z, y), (y, z, x), (-y, x, z), (z, x, y), (-z, y, x))
    steps = np.linspace(-half_side, half_side, cells + 1)
    s, t = np.meshgrid(steps, steps, indexing="ij")
    face_indices = _grid_triangles(cells + 1, cells + 1)
    positions, normals, indices = [], [], []
    for k, (normal, a, b) in enumerate(faces):
        grid = half_side * normal + s[..., None] * a + t[..., None] * b
        positions.append(grid.reshape(-1, 3))
        normals.append(np.broadcast_to(normal, ((cells + 1) ** 2, 3)))
        indices.append(face_indices + k * (cells + 1) ** 2)
    return _mesh(np.concatenate(positions), np.concatenate(normals), np.concatenate(indices))


def plane(cells: int, half_side: float = PLANE_HALF_SIDE) -> Mesh:
    """The square x, z ∈ [−half_side, half_side] at y = 0, normal +y, as cells × cells squares.

    Vertex i · (cells + 1) + j is at (x_j, 0, z_i), with x_j and z_i both
    np.linspace(−half_side, half_side, cells + 1) rounded to float32.
    """
    _check_at_least("cells", cells, 1)
    steps = np.linspace(-half_side, half_side, cells + 1)
    z, x = np.meshgrid(steps, steps, indexing="ij")
    positions = np.stack([x, np.zeros_like(x), z], axis=-1).reshape(-1, 3)
    normals = np.broadcast_to(np.array([0.0, 1.0, 0.0]), positions.shape)
    return _mesh(positions, normals, _grid_triangles(cells + 1, cells + 1))


def teapot(segments_per_patch: int) -> Mesh:
    """The Utah teapot: Newell's 32 bicubic Bézier patches, y up, centred and fitted into the unit sphere.

    The data (app/teapot_data.py, z up) is turned y up by (x, y, z) → (x, z, −y), so the spout points to
    +x and the handle to −x; then the centre of the bounding box moves to the origin and a uniform scale
    puts the farthest surface point on the unit sphere. Each patch is evaluated on a
    (segments_per_patch + 1)² grid of its own; vertices are patch-major (patch p owns vertices
    p·(s+1)² to (p+1)·(s+1)² − 1), in the patch order of the data. Seam vertices are duplicated, with
    identical positions on both sides. Normals are ∂P/∂u × ∂P/∂v, from the analytic partials.
    `segments_per_patch` must be ≥ 3: with fewer, the triangles across the spout's lip fold over.
    """
    _check_at_least("segments_per_patch", segments_per_patch, 3)
    nets = _teapot_nets()  # (32, 4, 4, 3), fitted, ∂P/∂u × ∂P/∂v outward
    s = segments_per_patch
    basis, slope = _bernstein(np.linspace(0.0, 1.0, s + 1))  # (s+1, 4) each
    positions = _evaluate(nets, basis, basis)  # (32, s+1, s+1, 3)
    du, dv, duv = _evaluate(nets, slope, basis), _evaluate(nets, basis, slope), _evaluate(nets, slope, slope)
    normals = np.cross(du, dv)
    # Where column 0 of a net is a single point (the knob top, the bottom centre), the edge v = 0 does not
    # move with u: ∂P/∂u = 0 there and so is the cross product. Near it ∂P/∂u ≈ v ∂²P/∂u∂v, so the limit
    # of the normal as v → 0 is ∂²P/∂u∂v × ∂P/∂v: ±y here, as the knob top and the bottom are flat.
    collapsed = np.all(nets[:, :, 0] == nets[:, :1, 0], axis=(1, 2))  # (32,)
    normals[collapsed, :, 0] = np.cross(duv[collapsed, :, 0], dv[collapsed, :, 0])
    per_patch = (s + 1) ** 2
    plain = _grid_triangles(s + 1, s + 1)
    pole = _grid_triangles(s + 1, s + 1, collapsed_v0=True)
    indices = [(pole if collapsed[p] else plain) + p * per_patch for p in range(len(nets))]
    return _mesh(positions.reshape(-1, 3), normals.reshape(-1, 3), np.concatenate(indices))


def cone(segments: int) -> Mesh:
    """A closed cone marker: apex at the origin, axis along −z, height 1, base radius 1 (half angle 45°).

    Scale x and y by tan(spot_cutoff) to give it a spot light's cone (then transform its normals by the
    inverse transpose). Side normals are exact for the unscaled cone; the base disk at z = −1 faces −z.
    """
    _check_at_least("segments", segments, 3)
    return _lathe(((0.0, 0.0), (1.0, -1.0), (0.0, -1.0)), segments)


def arrow(segments: int) -> Mesh:
    """A closed arrow marker of length 1 from the origin (tail) to (0, 0, −1) (tip), along −z.

    A cylinder shaft of radius ARROW_SHAFT_RADIUS, then a cone head of radius ARROW_HEAD_RADIUS and
    length ARROW_HEAD_LENGTH. Each flat or straight piece has its own vertices, so creases stay sharp.
    """
    _check_at_least("segments", segments, 3)
    neck = -(1.0 - ARROW_HEAD_LENGTH)
    profile = ((0.0, 0.0), (ARROW_SHAFT_RADIUS, 0.0), (ARROW_SHAFT_RADIUS, neck),
               (ARROW_HEAD_RADIUS, neck), (0.0, -1.0))
    return _lathe(profile, segments)


def _lathe(profile: Sequence[tuple[float, float]], segments: int) -> Mesh:
    """Revolve a polyline of (radius, z) points around the z axis, each segment a band of its own.

    Walking the profile, the outside must be on the left, the side of (−dz, dr) in the (r, z) plane;
    each band gets that normal, so a straight band is flat-shaded along the profile.
    """
    phi = np.linspace(0.0, 2.0 * math.pi, segments + 1)
    cos_phi, sin_phi = np.cos(phi), np.sin(phi)
    first_vertex = 0
    positions, normals, indices = [], [], []
    for (r0, z0), (r1, z1) in zip(profile[:-1], profile[1:], strict=True):
        dr, dz = r1 - r0, z1 - z0
        length = math.hypot(dr, dz)
        rows = np.array([[r0, z0], [r1, z1]])
        ring = np.stack([rows[:, None, 0] * cos_phi, rows[:, None, 0] * sin_phi,
                         np.broadcast_to(rows[:, None, 1], (2, segments + 1))], axis=-1)
        normal = np.stack([-dz * cos_phi, -dz * sin_phi, np.full_like(phi, dr)], axis=-1) / length
        positions.append(ring.reshape(-1, 3))
        normals.append(np.broadcast_to(normal, (2, segments + 1, 3)).reshape(-1, 3))
        indices.append(_grid_triangles(2, segments + 1, collapsed_u0=r0 == 0.0, collapsed_u1=r1 == 0.0)
                       + first_vertex)
        first_vertex += 2 * (segments + 1)
    return _mesh(np.concatenate(positions), np.concatenate(normals), np.concatenate(indices))


def _grid_triangles(rows: int, columns: int, *, collapsed_u0: bool = False, collapsed_u1: bool = False,
                    collapsed_v0: bool = False) -> np.ndarray:
    """Triangles of a rows × columns vertex grid, vertex (i, j) at index i · columns + j: (T, 3) int64.

    With u along the rows (i) and v along the columns (j), each quad gives (i,j)(i+1,j)(i+1,j+1) and
    (i,j)(i+1,j+1)(i,j+1): counter-clockwise seen from the side of ∂P/∂u × ∂P/∂v. A collapsed edge
    (first row u0, last row u1, first column v0) is a single point; the triangles it flattens are left out.
    """
    i, j = np.meshgrid(np.arange(rows - 1), np.arange(columns - 1), indexing="ij")
    a = i * columns + j
    b, c, d = a + columns, a + columns + 1, a + 1
    first = np.stack([a, b, c], axis=-1)
    second = np.stack([a, c, d], axis=-1)
    keep_first = ~((collapsed_v0 & (j == 0)) | (collapsed_u1 & (i == rows - 2)))
    keep_second = ~(collapsed_u0 & (i == 0))
    return np.concatenate([first[keep_first], second[keep_second]])


def _bernstein(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein weights B_i(u) and their derivatives dB_i/du, for parameters u of any shape.

    Returns two arrays of shape u.shape + (4,).
    """
    w = 1.0 - u
    basis = np.stack([w * w * w, 3.0 * u * w * w, 3.0 * u * u * w, u * u * u], axis=-1)
    slope = np.stack([-3.0 * w * w, 3.0 * w * w - 6.0 * u * w, 6.0 * u * w - 3.0 * u * u, 3.0 * u * u], axis=-1)
    return basis, slope


def _evaluate(nets: np.ndarray, weights_u: np.ndarray, weights_v: np.ndarray) -> np.ndarray:
    """Σ_ij weights_u[i] · weights_v[j] · nets[i, j] for each patch.

    nets (P, 4, 4, 3); weights (n, 4) shared by all patches, or (P, n, 4) per patch. Returns (P, n_u, n_v, 3).
    """
    wu = np.broadcast_to(weights_u, (len(nets), *weights_u.shape[-2:]))
    wv = np.broadcast_to(weights_v, (len(nets), *weights_v.shape[-2:]))
    points: np.ndarray = np.einsum("pui,pijc,pvj->puvc", wu, nets, wv, optimize=True)
    return points


@lru_cache(maxsize=1)
def _teapot_nets() -> np.ndarray:
    """The 32 control nets turned y up, fitted into the unit sphere and oriented: (32, 4, 4, 3) float64.

    In the data every patch has ∂P/∂u × ∂P/∂v pointing inwards (GLUT draws it with glFrontFace(GL_CW));
    swapping u and v turns all of them outwards (tests/test_geometry.py checks each patch).
    """
    data = np.array(teapot_data.VERTICES, dtype=np.float64)
    y_up = np.stack([data[:, 0], data[:, 2], -data[:, 1]], axis=-1)
    nets = y_up[np.array(teapot_data.PATCHES)].reshape(-1, 4, 4, 3).transpose(0, 2, 1, 3)
    centre, radius = _teapot_fit(nets)
    fitted: np.ndarray = (nets - centre) * (1.0 / radius)
    fitted.flags.writeable = False
    return fitted


def _teapot_fit(nets: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre of the surface's bounding box, and the largest distance of a surface point from it.

    Dense samples give the box and each patch's farthest sample; two rounds of finer sampling around
    those pin the farthest distance down to ~1e-8, so every tessellation stays inside the unit sphere.
    """
    count = len(nets)
    u = np.linspace(0.0, 1.0, 65)
    basis = _bernstein(u)[0]
    samples = _evaluate(nets, basis, basis)
    flat = samples.reshape(count, -1, 3)
    centre = 0.5 * (flat.min(axis=(0, 1)) + flat.max(axis=(0, 1)))
    best = np.argmax(np.linalg.norm(flat - centre, axis=-1), axis=1)
    best_u, best_v = u[best // 65], u[best % 65]
    window = 1.0 / 64.0
    farthest = 0.0
    for _round in range(2):
        offsets = np.linspace(-window, window, 33)
        us = np.clip(best_u[:, None] + offsets, 0.0, 1.0)  # (32, 33)
        vs = np.clip(best_v[:, None] + offsets, 0.0, 1.0)
        points = _evaluate(nets, _bernstein(us)[0], _bernstein(vs)[0])
        distance = np.linalg.norm(points - centre, axis=-1).reshape(count, -1)
        best = np.argmax(distance, axis=1)
        best_u = us[np.arange(count), best // 33]
        best_v = vs[np.arange(count), best % 33]
        farthest = float(distance.max())
        window /= 16.0
    return centre, farthest * (1.0 + 1e-9)


def _mesh(positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> Mesh:
    """A Mesh with float32 positions, renormalised float32 normals and uint32 indices, all read-only."""
    normals = np.asarray(normals, dtype=np.float64)
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    arrays = (np.ascontiguousarray(positions, dtype=np.float32),
              np.ascontiguousarray(normals, dtype=np.float32),
              np.ascontiguousarray(indices, dtype=np.uint32))
    for array in arrays:
        array.flags.writeable = False
    return Mesh(*arrays)


def _check_at_least(name: str, value: int, minimum: int) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be an integer ≥ {minimum}, got {value!r}")
