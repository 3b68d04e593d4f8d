"""Tests of app/geometry.py: shapes, winding, normals, closedness and the teapot's fit and seams."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from app.core import geometry
from app.core.geometry import Mesh, build_mesh

KINDS = ("sphere", "teapot", "torus", "cube", "plane")
TESSELLATIONS = (4, 5, 17, 64)
TEAPOT_PATCHES = 32
HANDLE_PATCHES = range(12, 16)
SPOUT_PATCHES = range(16, 20)
KNOB_PATCHES = range(20, 24)
BOTTOM_PATCHES = range(28, 32)


def corners(mesh: Mesh) -> np.ndarray:
    """(M, 3, 3) float64: the three corners of every triangle."""
    result: np.ndarray = mesh.positions.astype(np.float64)[mesh.indices]
    return result


def face_normals(mesh: Mesh) -> np.ndarray:
    """(M, 3) float64: (b − a) × (c − a), the CCW geometric normal, length = twice the area."""
    c = corners(mesh)
    return np.cross(c[:, 1] - c[:, 0], c[:, 2] - c[:, 0])


def signed_volume(mesh: Mesh) -> float:
    """Σ a · (b × c) / 6: the enclosed volume of a closed mesh, positive when it winds CCW outside."""
    c = corners(mesh)
    return float(np.einsum("tc,tc->", c[:, 0], np.cross(c[:, 1], c[:, 2])) / 6.0)


def directed_edges(mesh: Mesh) -> np.ndarray:
    """(3M, 6): each triangle edge as (start, end) positions rounded to 1e-6, so seams match."""
    c = np.round(corners(mesh), 6) + 0.0  # + 0.0 turns −0.0 into 0.0
    return np.concatenate([np.concatenate([c[:, k], c[:, (k + 1) % 3]], axis=1) for k in range(3)])


def teapot_grid(tessellation: int) -> tuple[Mesh, np.ndarray, np.ndarray]:
    """The teapot mesh with its vertices as (32, s+1, s+1, 3) positions and normals (patch-major)."""
    mesh = build_mesh("teapot", tessellation)
    side = math.isqrt(len(mesh.positions) // TEAPOT_PATCHES)
    shape = (TEAPOT_PATCHES, side, side, 3)
    return mesh, mesh.positions.reshape(shape), mesh.normals.reshape(shape)


def winding_number(mesh: Mesh, points: np.ndarray) -> np.ndarray:
    """Generalised winding number of `mesh` at `points` (Q, 3): ≈ 1 inside, ≈ 0 outside, even with gaps.

    Sum of the signed solid angles of the triangles (Van Oosterom & Strackee) over 4π.
    """
    c = corners(mesh)
    result = []
    for chunk in np.array_split(points, max(1, len(points) // 16)):
        a, b, d = (c[None, :, k] - chunk[:, None] for k in range(3))
        la, lb, ld = (np.linalg.norm(x, axis=-1) for x in (a, b, d))
        numerator = np.einsum("qtc,qtc->qt", a, np.cross(b, d))
        denominator = (la * lb * ld + np.einsum("qtc,qtc->qt", a, b) * ld
                       + np.einsum("qtc,qtc->qt", a, d) * lb + np.einsum("qtc,qtc->qt", b, d) * la)
        result.append(2.0 * np.arctan2(numerator, denominator).sum(axis=1) / (4.0 * math.pi))
    return np.concatenate(result)


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
@pytest.mark.parametrize("kind", KINDS)
def test_arrays_have_the_documented_types(kind: str, tessellation: int) -> None:
    mesh = build_mesh(kind, tessellation)
    for array, dtype in ((mesh.positions, np.float32), (mesh.normals, np.float32), (mesh.indices, np.uint32)):
        assert array.dtype == dtype
        assert array.ndim == 2 and array.shape[1] == 3
        assert array.flags.c_contiguous
        assert not array.flags.writeable
    assert mesh.normals.shape == mesh.positions.shape
    assert len(mesh.indices) > 0
    assert int(mesh.indices.max()) < len(mesh.positions)
    assert np.all(np.isfinite(mesh.positions)) and np.all(np.isfinite(mesh.normals))
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
@pytest.mark.parametrize("kind", KINDS)
def test_triangles_wind_ccw_around_their_vertex_normals(kind: str, tessellation: int) -> None:
    mesh = build_mesh(kind, tessellation)
    geometric = face_normals(mesh)
    assert np.linalg.norm(geometric, axis=1).min() > 1e-12, "degenerate triangles are left out"
    mean_normal = mesh.normals.astype(np.float64)[mesh.indices].sum(axis=1)
    agreement = np.einsum("tc,tc->t", geometric, mean_normal)
    assert np.count_nonzero(agreement <= 0.0) == 0


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
@pytest.mark.parametrize("kind", KINDS)
def test_no_edge_is_walked_twice_in_the_same_direction(kind: str, tessellation: int) -> None:
    """Neighbouring triangles, also across patch seams, agree on the orientation."""
    _, counts = np.unique(directed_edges(build_mesh(kind, tessellation)), axis=0, return_counts=True)
    assert counts.max() == 1


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
@pytest.mark.parametrize("kind", ["sphere", "torus", "cube"])
def test_closed_meshes_are_watertight(kind: str, tessellation: int) -> None:
    """Every edge is met once in each direction: closed, so the signed volume is the enclosed one."""
    edges = directed_edges(build_mesh(kind, tessellation))
    forward = {e.tobytes() for e in edges}
    backward = {np.concatenate([e[3:], e[:3]]).tobytes() for e in edges}
    assert forward == backward


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
@pytest.mark.parametrize("kind", ["sphere", "teapot", "torus", "cube"])
def test_objects_fit_the_unit_sphere(kind: str, tessellation: int) -> None:
    radius = np.linalg.norm(build_mesh(kind, tessellation).positions.astype(np.float64), axis=1)
    assert radius.max() <= 1.0 + 1e-6
    if kind == "teapot":
        assert radius.max() >= (0.99 if tessellation >= 16 else 0.95)
    else:
        assert radius.max() >= 1.0 - 1e-6


@pytest.mark.parametrize(
    ("kind", "volume"),
    [
        ("sphere", 4.0 / 3.0 * math.pi),
        ("torus", 2.0 * math.pi**2 * geometry.TORUS_MAJOR_RADIUS * geometry.TORUS_MINOR_RADIUS**2),
        ("cube", (2.0 * geometry.CUBE_HALF_SIDE) ** 3),
    ],
)
def test_closed_meshes_enclose_their_analytic_volume(kind: str, volume: float) -> None:
    """Positive: the triangles wind CCW seen from outside. Close: the mesh is the right solid."""
    assert signed_volume(build_mesh(kind, 64)) == pytest.approx(volume, rel=0.01)
    assert signed_volume(build_mesh(kind, 256)) == pytest.approx(volume, rel=0.001)
    for tessellation in TESSELLATIONS:
        assert 0.0 < signed_volume(build_mesh(kind, tessellation)) < volume


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
def test_sphere_normals_are_its_positions(tessellation: int) -> None:
    mesh = build_mesh("sphere", tessellation)
    np.testing.assert_array_equal(mesh.normals, mesh.positions)
    bands = tessellation // 2
    assert len(mesh.positions) == (bands + 1) * (tessellation + 1)
    assert len(mesh.indices) == 2 * tessellation * bands - 2 * tessellation  # one triangle per pole quad
    assert mesh.positions[:, 1].max() == 1.0 and mesh.positions[:, 1].min() == -1.0


def test_uv_sphere_radius_scales_positions_not_normals() -> None:
    mesh = geometry.uv_sphere(16, radius=2.5)
    np.testing.assert_allclose(mesh.positions, 2.5 * mesh.normals, atol=1e-6)


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
def test_plane_is_an_exact_regular_grid(tessellation: int) -> None:
    mesh = build_mesh("plane", tessellation)
    steps = np.linspace(-2.0, 2.0, tessellation + 1).astype(np.float32)
    grid = mesh.positions.reshape(tessellation + 1, tessellation + 1, 3)
    np.testing.assert_array_equal(grid[:, :, 0], np.broadcast_to(steps[None, :], grid.shape[:2]))
    np.testing.assert_array_equal(grid[:, :, 2], np.broadcast_to(steps[:, None], grid.shape[:2]))
    assert np.all(grid[:, :, 1] == 0.0)
    assert np.all(mesh.normals == np.array([0.0, 1.0, 0.0], dtype=np.float32))
    assert len(mesh.indices) == 2 * tessellation**2
    assert np.all(face_normals(mesh)[:, 1] > 0.0)  # the +y side is the front


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
def test_cube_faces_are_flat_with_exact_normals(tessellation: int) -> None:
    mesh = build_mesh("cube", tessellation)
    cells = max(1, tessellation // 8)
    assert len(mesh.positions) == 6 * (cells + 1) ** 2
    assert len(mesh.indices) == 6 * 2 * cells**2
    normals = mesh.normals.astype(np.float64)
    assert np.all(np.sort(np.abs(normals), axis=1) == [0.0, 0.0, 1.0])  # each an exact axis
    heights = np.einsum("nc,nc->n", mesh.positions.astype(np.float64), normals)
    np.testing.assert_allclose(heights, geometry.CUBE_HALF_SIDE, atol=1e-6)
    assert len(np.unique(normals, axis=0)) == 6


def test_cube_has_vertices_inside_its_faces_at_the_default_tessellation() -> None:
    """Per-vertex lighting needs vertices inside the faces, not only at the 8 corners."""
    mesh = build_mesh("cube", 64)
    on_planes = np.sum(np.isclose(np.abs(mesh.positions), geometry.CUBE_HALF_SIDE, atol=1e-6), axis=1)
    assert np.count_nonzero(on_planes == 1) == 6 * (64 // 8 - 1) ** 2


@pytest.mark.parametrize("tessellation", TESSELLATIONS)
def test_torus_normals_point_away_from_the_tube_centre(tessellation: int) -> None:
    mesh = build_mesh("torus", tessellation)
    p = mesh.positions.astype(np.float64)
    around_y = np.hypot(p[:, 0], p[:, 2])
    ring = geometry.TORUS_MAJOR_RADIUS * np.stack([p[:, 0] / around_y, np.zeros(len(p)), p[:, 2] / around_y], 1)
    np.testing.assert_allclose(p - ring, geometry.TORUS_MINOR_RADIUS * mesh.normals, atol=1e-6)
    assert math.isclose(geometry.TORUS_MAJOR_RADIUS + geometry.TORUS_MINOR_RADIUS, 1.0)


@pytest.mark.parametrize(
    ("tessellation", "triangles"), [(4, 32 * 2 * 9 - 8 * 3), (16, 32 * 2 * 16 - 8 * 4), (64, 32 * 2 * 256 - 8 * 16)]
)
def test_teapot_triangle_count(tessellation: int, triangles: int) -> None:
    """max(3, tessellation // 4) segments per patch side; the 8 patches with a pole lose one triangle per pole quad."""
    assert len(build_mesh("teapot", tessellation).indices) == triangles


@pytest.mark.parametrize("tessellation", [4, 16, 64])
def test_teapot_is_y_up_with_the_knob_on_top(tessellation: int) -> None:
    """The highest vertices are the knob's pole, the lowest the bottom's centre, on one vertical axis."""
    mesh, positions, _ = teapot_grid(tessellation)
    patch_of = np.arange(len(mesh.positions)) // positions[0, :, :, 0].size
    y = mesh.positions[:, 1]
    top, bottom = y == y.max(), y == y.min()
    assert set(patch_of[top].tolist()) == set(KNOB_PATCHES)
    assert set(patch_of[bottom].tolist()) == set(BOTTOM_PATCHES)
    assert len(np.unique(mesh.positions[top | bottom][:, [0, 2]], axis=0)) == 1
    np.testing.assert_allclose(mesh.normals[top], np.broadcast_to([0.0, 1.0, 0.0], (int(top.sum()), 3)),
                               atol=1e-6)
    np.testing.assert_allclose(mesh.normals[bottom],
                               np.broadcast_to([0.0, -1.0, 0.0], (int(bottom.sum()), 3)), atol=1e-6)


def test_teapot_is_centred_with_the_spout_toward_plus_x() -> None:
    mesh, positions, _ = teapot_grid(256)
    low, high = mesh.positions.min(axis=0), mesh.positions.max(axis=0)
    np.testing.assert_allclose(low + high, 0.0, atol=1e-4)  # bounding box centred
    patch_of = np.arange(len(mesh.positions)) // positions[0, :, :, 0].size
    assert patch_of[np.argmax(mesh.positions[:, 0])] in SPOUT_PATCHES
    assert patch_of[np.argmin(mesh.positions[:, 0])] in HANDLE_PATCHES
    spout_tip = mesh.positions[np.argmax(mesh.positions[:, 0])]
    assert spout_tip[1] > 0.2 and abs(spout_tip[2]) < 0.1  # raised, in the symmetry plane z = 0
    assert np.allclose(high[2], -low[2]) and high[1] - low[1] < high[0] - low[0]


def test_teapot_is_symmetric_across_z() -> None:
    mesh = build_mesh("teapot", 32)
    mirrored = mesh.positions * np.array([1, 1, -1], dtype=np.float32)
    original = {tuple(p) for p in np.round(mesh.positions.astype(np.float64), 5) + 0.0}
    assert {tuple(p) for p in np.round(mirrored.astype(np.float64), 5) + 0.0} == original


@pytest.mark.parametrize("tessellation", [4, 16, 64])
def test_teapot_seams_have_identical_vertices(tessellation: int) -> None:
    """Patch edges that meet (the data shares their control points) meet exactly: no cracks.

    64 meeting edge pairs: rim, upper and lower body 8 each (4 around, 4 to the next ring), bottom 4
    around + 6 pairs of its 4 pole edges, knob 4 around + 6 pole pairs + 4 to the lid, lid 4 around,
    handle and spout 6 each (two halves meeting at y = 0 twice, upper to lower part twice).
    """
    _, positions, _ = teapot_grid(tessellation)
    edges = np.concatenate([positions[:, 0], positions[:, -1], positions[:, :, 0], positions[:, :, -1]])
    edges = edges.astype(np.float64)  # (4 · 32, s+1, 3)
    owner = np.tile(np.arange(TEAPOT_PATCHES), 4)
    meeting = np.zeros((len(edges), len(edges)), dtype=bool)
    for candidate in (edges, edges[:, ::-1]):  # the same or the opposite direction
        gap = np.abs(edges[:, None] - candidate[None, :]).max(axis=(2, 3))  # (128, 128)
        close = (gap < 1e-3) & (owner[:, None] < owner[None, :])
        assert np.all(gap[close] == 0.0)
        meeting |= close
    assert np.count_nonzero(meeting) == 64


@pytest.mark.parametrize("tessellation", [16, 64])
def test_teapot_normals_are_continuous_across_smooth_seams(tessellation: int) -> None:
    """Seam vertices of neighbouring patches coincide exactly; their normals agree except at creases.

    The only place where patches meet at an angle is data point 68, where the lower handle (patches
    14, 15) touches the body (patches 5, 6, 9, 10). The handle's and spout's other ends and the lid's
    edge do not share vertices with the body or the rim.
    """
    mesh, positions, _ = teapot_grid(tessellation)
    per_patch = positions[0, :, :, 0].size
    patch_of = np.arange(len(mesh.positions)) // per_patch
    _, group = np.unique(mesh.positions, axis=0, return_inverse=True)
    group = group.ravel()
    order = np.argsort(group, kind="stable")
    splits = np.flatnonzero(np.diff(group[order])) + 1
    smooth_seam_vertices, creases = 0, []
    for members in np.split(order, splits):
        patches = set(patch_of[members].tolist())
        if len(patches) < 2:
            continue
        n = mesh.normals[members].astype(np.float64)
        spread = np.linalg.norm(n[:, None] - n[None, :], axis=-1).max()
        if spread > 1e-4:
            creases.append(patches)
        else:
            smooth_seam_vertices += len(members)
    assert creases == [{5, 6, 9, 10, 14, 15}]
    assert smooth_seam_vertices > TEAPOT_PATCHES * 3 * (tessellation // 4)  # the checks were not vacuous


def test_every_teapot_patch_faces_outward() -> None:
    """Just outside a patch (along its normals) the teapot's winding number is ≈ 0, just inside ≈ 1.

    The winding number needs no closed surface, so the lid gap and the open spout do not matter.
    """
    mesh, positions, normals = teapot_grid(32)
    samples = [2, 4, 6]  # interior vertices of the 9 × 9 grid of each patch
    points = positions[:, samples][:, :, samples].reshape(-1, 3).astype(np.float64)
    directions = normals[:, samples][:, :, samples].reshape(-1, 3).astype(np.float64)
    step = 0.005
    outside = winding_number(mesh, points + step * directions).reshape(TEAPOT_PATCHES, -1)
    inside = winding_number(mesh, points - step * directions).reshape(TEAPOT_PATCHES, -1)
    assert np.all(outside < 0.5), np.flatnonzero(np.any(outside >= 0.5, axis=1))
    assert np.all(inside > 0.5), np.flatnonzero(np.any(inside <= 0.5, axis=1))


def test_teapot_triangles_face_the_side_of_each_vertex_normal() -> None:
    """Stronger than the mean-normal check: at the default tessellation no vertex normal is folded over."""
    mesh = build_mesh("teapot", 64)
    geometric = face_normals(mesh)
    geometric /= np.linalg.norm(geometric, axis=1, keepdims=True)
    cosines = np.einsum("tc,tkc->tk", geometric, mesh.normals.astype(np.float64)[mesh.indices])
    assert cosines.min() > 0.5


def test_teapot_encloses_a_positive_volume() -> None:
    assert signed_volume(build_mesh("teapot", 64)) > 0.5


@pytest.mark.parametrize("segments", [3, 8, 32])
def test_cone_marker(segments: int) -> None:
    mesh = geometry.cone(segments)
    p = mesh.positions.astype(np.float64)
    assert p[:, 2].max() == 0.0 and p[:, 2].min() == -1.0
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 1]).max(), 1.0, atol=1e-6)
    polygon_area = segments / 2.0 * math.sin(2.0 * math.pi / segments)
    assert signed_volume(mesh) == pytest.approx(polygon_area / 3.0, rel=1e-5)
    base = np.isclose(p[:, 2], -1.0) & (mesh.normals[:, 2] < 0)
    np.testing.assert_array_equal(mesh.normals[base], np.broadcast_to([0, 0, -1], (int(base.sum()), 3)))
    check_marker(mesh)


@pytest.mark.parametrize("segments", [3, 8, 32])
def test_arrow_marker(segments: int) -> None:
    mesh = geometry.arrow(segments)
    p = mesh.positions.astype(np.float64)
    assert p[:, 2].max() == 0.0 and p[:, 2].min() == pytest.approx(-1.0)
    polygon_area = segments / 2.0 * math.sin(2.0 * math.pi / segments)
    shaft = polygon_area * geometry.ARROW_SHAFT_RADIUS**2 * (1.0 - geometry.ARROW_HEAD_LENGTH)
    head = polygon_area * geometry.ARROW_HEAD_RADIUS**2 * geometry.ARROW_HEAD_LENGTH / 3.0
    assert signed_volume(mesh) == pytest.approx(shaft + head, rel=1e-5)
    check_marker(mesh)


def check_marker(mesh: Mesh) -> None:
    """Watertight, consistently CCW outside, unit normals agreeing with the winding."""
    edges = directed_edges(mesh)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert counts.max() == 1
    assert {e.tobytes() for e in edges} == {np.concatenate([e[3:], e[:3]]).tobytes() for e in edges}
    np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)
    mean_normal = mesh.normals.astype(np.float64)[mesh.indices].sum(axis=1)
    assert np.all(np.einsum("tc,tc->t", face_normals(mesh), mean_normal) > 0.0)


@pytest.mark.parametrize(
    ("kind", "tessellation", "message"),
    [
        ("donut", 64, "not known"),
        ("sphere", 3, "4 to 256"),
        ("sphere", 257, "4 to 256"),
        ("sphere", 64.0, "integer"),
        ("sphere", True, "integer"),
        ("sphere", "64", "integer"),
    ],
)
def test_build_mesh_rejects_bad_arguments(kind: str, tessellation: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        build_mesh(kind, tessellation)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("function", "argument", "name"),
    [(geometry.uv_sphere, 3, "segments"), (geometry.torus, 3, "segments"), (geometry.cone, 2, "segments"),
     (geometry.arrow, 2, "segments"), (geometry.teapot, 2, "segments_per_patch"), (geometry.cube, 0, "cells"),
     (geometry.plane, 0, "cells")],
)
def test_builders_reject_too_few_segments(function: Callable[[int], Mesh], argument: int, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        function(argument)


def test_build_mesh_caches_read_only_meshes() -> None:
    first = build_mesh("torus", 24)
    assert build_mesh("torus", np.int64(24)) is first  # type: ignore[arg-type]
    with pytest.raises(ValueError):
        first.positions[0, 0] = 5.0


def test_mesh_checks_its_arrays() -> None:
    positions = np.zeros((3, 3), dtype=np.float32)
    with pytest.raises(ValueError, match="indices"):
        Mesh(positions, positions, np.array([[0, 1, 3]], dtype=np.uint32))
    with pytest.raises(ValueError, match="float32"):
        Mesh(positions.astype(np.float64), positions, np.array([[0, 1, 2]], dtype=np.uint32))


@pytest.mark.parametrize(
    ("function", "argument"),
    [(geometry.uv_sphere, 64), (geometry.teapot, 16), (geometry.torus, 64), (geometry.cube, 8),
     (geometry.plane, 64)],
)
def test_default_tessellation_builds_a_whole_mesh(function: Callable[[int], Mesh], argument: int) -> None:
    """The arguments that build_mesh(kind, 64) uses, called directly so that the mesh cache is bypassed: every
    triangle refers to a vertex of the mesh and has an area."""
    mesh = function(argument)
    assert len(mesh.indices) > 0 and int(mesh.indices.max()) < len(mesh.positions)
    corners = mesh.positions[mesh.indices].astype(np.float64)
    areas = np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
    assert (areas > 0).mean() > 0.99
