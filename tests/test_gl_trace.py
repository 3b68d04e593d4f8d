"""The pure parts of `lighting-lab import`: cutting a recorded frame into draw groups, capturing the vertices GL
received (immediate mode, client arrays, buffer objects, display lists), GL's primitive assembly, the projection
read back as glFrustum's or glOrtho's numbers, and the mesh files written. The whole path, with real programs
under apitrace, is tests/test_import.py's."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from app import gl_import
from app.core import camera as camera_math
from app.core import gl_trace, trace_scene
from app.core.gl_trace import Call
from app.core.mesh_files import read_mesh_file
from app.core.model import projection_checks


def _calls(*specs: tuple[str, dict[str, object]]) -> list[Call]:
    return [Call(no, name, dict(args)) for no, (name, args) in enumerate(specs, start=1)]


def _signed_area(points: np.ndarray) -> float:
    a, b, c = points
    (ux, uy), (vx, vy) = b[:2] - a[:2], c[:2] - a[:2]
    return float(ux * vy - uy * vx)


@pytest.mark.parametrize(("mode", "count", "expected"), [
    (gl_trace.GL_TRIANGLES, 7, [[0, 1, 2], [3, 4, 5]]),
    (gl_trace.GL_TRIANGLE_STRIP, 5, [[0, 1, 2], [2, 1, 3], [2, 3, 4]]),
    (gl_trace.GL_TRIANGLE_FAN, 5, [[0, 1, 2], [0, 2, 3], [0, 3, 4]]),
    (gl_trace.GL_QUADS, 9, [[0, 1, 3], [1, 2, 3], [4, 5, 7], [5, 6, 7]]),
    (gl_trace.GL_QUAD_STRIP, 6, [[2, 0, 3], [0, 1, 3], [4, 2, 5], [2, 3, 5]]),
    (gl_trace.GL_POLYGON, 5, [[1, 2, 0], [2, 3, 0], [3, 4, 0]]),
    (gl_trace.GL_LINES, 4, []),
    (gl_trace.GL_TRIANGLE_STRIP, 2, []),
])
def test_primitive_assembly_is_mesas_split_with_the_provoking_vertex_last(mode: int, count: int,
                                                                         expected: list[list[int]]) -> None:
    assert gl_trace.triangles(mode, count).tolist() == expected


@pytest.mark.parametrize("mode", [gl_trace.GL_TRIANGLE_STRIP, gl_trace.GL_TRIANGLE_FAN, gl_trace.GL_QUADS,
                                  gl_trace.GL_QUAD_STRIP, gl_trace.GL_POLYGON])
def test_every_assembled_triangle_keeps_the_primitives_winding(mode: int) -> None:
    """A primitive's triangles all have one winding: a counter-clockwise fan, polygon or quad gives
    counter-clockwise triangles, and a strip's triangles all wind as its first."""
    if mode in (gl_trace.GL_TRIANGLE_STRIP, gl_trace.GL_QUAD_STRIP):  # two rows of vertices along x
        points = np.array([[0, 0], [0, 1], [1, 0], [1, 1], [2, 0], [2, 1]], dtype=float)
    else:  # a convex counter-clockwise hexagon (its first four corners for one quad)
        angles = np.linspace(0, 2 * np.pi, 7)[:-1]
        points = np.stack([np.cos(angles), np.sin(angles)], axis=1)
        if mode == gl_trace.GL_QUADS:
            points = points[:4]
    points3 = np.concatenate([points, np.zeros((len(points), 1))], axis=1)
    areas = [_signed_area(points3[t]) for t in gl_trace.triangles(mode, len(points))]
    strip = mode in (gl_trace.GL_TRIANGLE_STRIP, gl_trace.GL_QUAD_STRIP)
    expected_sign = np.sign(_signed_area(points3[[0, 1, 2]])) if mode == gl_trace.GL_TRIANGLE_STRIP else \
        np.sign(_signed_area(points3[[0, 1, 3]])) if mode == gl_trace.GL_QUAD_STRIP else 1.0
    assert len(areas) >= (4 if strip else 2) and all(np.sign(area) == expected_sign for area in areas)


def test_integer_colours_and_normals_map_as_gl_2_1_table_2_9() -> None:
    assert gl_trace._normalized([255, 0, 51], gl_trace.GL_UNSIGNED_BYTE) == [1.0, 0.0, 0.2]
    assert gl_trace._normalized([127, -128], gl_trace.GL_BYTE) == [1.0, -1.0]
    assert gl_trace._normalized([0.25], gl_trace.GL_FLOAT) == [0.25]


def test_the_first_frame_ends_at_swap_buffers_or_for_a_single_buffered_program_at_glflush() -> None:
    calls = _calls(("glClear", {}), ("glFlush", {}), ("glXSwapBuffers", {}), ("glClear", {}),
                   ("glXSwapBuffers", {}))
    double, complete = gl_trace.frame_calls(calls, 1, double_buffered=True)
    assert complete and [c.name for c in double] == ["glClear", "glFlush", "glXSwapBuffers"]
    single, complete = gl_trace.frame_calls(calls, 1, double_buffered=False)
    assert complete and [c.name for c in single] == ["glClear", "glFlush"]
    second, complete = gl_trace.frame_calls(calls, 2, double_buffered=True)
    assert complete and [c.no for c in second] == [4, 5]
    assert gl_trace.frame_calls(calls, 3, double_buffered=True)[1] is False
    assert gl_trace.frames_in(calls, True) == 2


def test_double_buffering_is_read_from_the_visual_the_program_asked_for() -> None:
    fb = _calls(("glXChooseFBConfig", {"attribList": [8, 1, 5, 1, 12, 1, 0]}))
    assert gl_import.double_buffered(fb)
    single = _calls(("glXChooseFBConfig", {"attribList": [8, 1, 12, 1, 0]}), ("glXSwapBuffers", {}))
    assert not gl_import.double_buffered(single)
    visual = _calls(("glXChooseVisual", {"attribList": [4, 5, 0]}))
    assert gl_import.double_buffered(visual)


def test_vertex_data_calls_keep_a_group_and_state_changes_split_it() -> None:
    v = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    calls = _calls(
        ("glEnableClientState", {"array": gl_trace.GL_VERTEX_ARRAY}),
        ("glVertexPointer", {"size": 3, "type": gl_trace.GL_FLOAT, "stride": 0, "pointer": v}),
        ("glDrawArrays", {"mode": gl_trace.GL_TRIANGLES, "first": 0, "count": 3}),
        ("glVertexPointer", {"size": 3, "type": gl_trace.GL_FLOAT, "stride": 0, "pointer": v}),
        ("glColor3f", {"red": 1.0, "green": 0.0, "blue": 0.0}),
        ("glDrawArrays", {"mode": gl_trace.GL_TRIANGLES, "first": 0, "count": 3}),
        ("glTranslatef", {"x": 1.0, "y": 0.0, "z": 0.0}),
        ("glBegin", {"mode": gl_trace.GL_TRIANGLES}),
        ("glVertex3f", {"x": 0.0, "y": 0.0, "z": 0.0}),
        ("glVertex3f", {"x": 1.0, "y": 0.0, "z": 0.0}),
        ("glVertex3f", {"x": 0.0, "y": 1.0, "z": 0.0}),
        ("glEnd", {}),
    )
    groups, _problems = gl_trace.draw_groups(calls)
    assert [(g.state_call, g.first_call) for g in groups] == [(2, 3), (7, 8)]
    gl_trace.capture(calls, groups, {2: ((0.5, 0.5, 0.5, 1.0), (0, 0, 1)), 7: ((0, 1, 0, 1), (0, 0, 1))})
    first, second = groups[0].primitives
    assert first.colors[0].tolist() == [0.5, 0.5, 0.5, 1.0]  # the current colour the state dump gives
    assert second.colors[0].tolist() == [1.0, 0.0, 0.0, 1.0]  # after the glColor between the draws
    assert groups[1].primitives[0].positions.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
    assert groups[1].primitives[0].colors[0].tolist() == [0, 1, 0, 1]


def test_strided_arrays_in_buffer_objects_and_byte_colours_are_read_as_gl_reads_them() -> None:
    # interleaved position (3 floats), normal (3 floats), colour (4 ubytes): 28 bytes a vertex
    vertices = b"".join(struct.pack("<6f4B", i, 2 * i, 0, 0, 0, 1, 255, 51 * i, 0, 255) for i in range(4))
    indices = struct.pack("<6I", 0, 1, 2, 2, 1, 3)
    calls = _calls(
        ("glBindBuffer", {"target": gl_trace.GL_ARRAY_BUFFER, "buffer": 1}),
        ("glBufferData", {"target": gl_trace.GL_ARRAY_BUFFER, "size": len(vertices), "data": vertices,
                          "usage": 0x88E4}),
        ("glBindBuffer", {"target": gl_trace.GL_ELEMENT_ARRAY_BUFFER, "buffer": 2}),
        ("glBufferData", {"target": gl_trace.GL_ELEMENT_ARRAY_BUFFER, "size": len(indices), "data": indices,
                          "usage": 0x88E4}),
        ("glEnableClientState", {"array": gl_trace.GL_VERTEX_ARRAY}),
        ("glEnableClientState", {"array": gl_trace.GL_NORMAL_ARRAY}),
        ("glEnableClientState", {"array": gl_trace.GL_COLOR_ARRAY}),
        ("glVertexPointer", {"size": 3, "type": gl_trace.GL_FLOAT, "stride": 28, "pointer": 0}),
        ("glNormalPointer", {"type": gl_trace.GL_FLOAT, "stride": 28, "pointer": 12}),
        ("glColorPointer", {"size": 4, "type": gl_trace.GL_UNSIGNED_BYTE, "stride": 28, "pointer": 24}),
        ("glDrawElements", {"mode": gl_trace.GL_TRIANGLES, "count": 6, "type": gl_trace.GL_UNSIGNED_INT,
                            "indices": 0}),
    )
    groups, _ = gl_trace.draw_groups(calls)
    gl_trace.capture(calls, groups, {})
    (primitive,) = groups[0].primitives
    assert primitive.positions[:, 0].tolist() == [0, 1, 2, 2, 1, 3]
    assert primitive.positions[:, 1].tolist() == [0, 2, 4, 4, 2, 6]
    assert primitive.normals.tolist() == [[0, 0, 1]] * 6
    assert primitive.colors[:, 1].tolist() == pytest.approx([0.0, 0.2, 0.4, 0.4, 0.2, 0.6])


def test_a_display_list_plays_at_glcalllist_with_its_state_changes_applied_to_the_dump() -> None:
    listed = _calls(("glTranslatef", {"x": 0.0, "y": 2.0, "z": 0.0}),
                    ("glMaterialfv", {"face": 0x0404, "pname": 0x1201, "params": [0.9, 0.1, 0.1, 1.0]}),
                    ("glBegin", {"mode": gl_trace.GL_TRIANGLES}),
                    ("glVertex3f", {"x": 0.0, "y": 0.0, "z": 0.0}), ("glVertex3f", {"x": 1.0, "y": 0.0, "z": 0.0}),
                    ("glVertex3f", {"x": 0.0, "y": 1.0, "z": 0.0}), ("glEnd", {}))
    frame = [Call(40, "glLoadIdentity", {}), Call(41, "glCallList", {"list": 1})]
    groups, _ = gl_trace.draw_groups(frame, {1: listed})
    (group,) = groups
    assert group.state_call == 40 and [c.name for c in group.listed_changes] == ["glTranslatef", "glMaterialfv"]
    gl_trace.capture(frame, groups, {}, {1: listed})
    assert len(group.primitives[0].positions) == 3
    dumped = {"GL_MATRIX_MODE": "GL_MODELVIEW", "GL_MODELVIEW_MATRIX": list(np.eye(4).reshape(-1)),
              "GL_FRONT": {"GL_DIFFUSE": [0.8, 0.8, 0.8, 1.0]}, "GL_BACK": {}}
    lines: list[str] = []
    after = trace_scene.apply_listed_changes(dumped, group.listed_changes, lines)
    assert after["GL_MODELVIEW_MATRIX"][12:16] == [0.0, 2.0, 0.0, 1.0]
    assert after["GL_FRONT"]["GL_DIFFUSE"] == [0.9, 0.1, 0.1, 1.0]
    assert dumped["GL_FRONT"]["GL_DIFFUSE"] == [0.8, 0.8, 0.8, 1.0] and not lines  # the dump itself unchanged


@pytest.mark.parametrize(("matrix", "kind", "numbers"), [
    (camera_math.frustum(-0.7, 0.5, -0.4, 0.6, 1.5, 30.0), "frustum", (-0.7, 0.5, -0.4, 0.6, 1.5, 30.0)),
    (camera_math.perspective(40.0, 4 / 3, 1.0, 20.0), "frustum", None),
    (camera_math.ortho(0.0, 16.0, 0.0, 19.2, -10.0, 10.0), "ortho", (0.0, 16.0, 0.0, 19.2, -10.0, 10.0)),
])
def test_the_projection_matrix_is_read_back_as_glfrustums_or_glorthos_numbers(
        matrix: np.ndarray, kind: str, numbers: tuple[float, ...] | None) -> None:
    values = [float(v) for v in matrix.T.reshape(-1)]
    camera, problem = trace_scene.projection_camera(values, [0, 0, 400, 300])
    assert problem is None and camera.projection == kind and camera.viewport == [400, 300]
    if numbers is not None:
        got = (camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far)
        assert got == pytest.approx(numbers)
    rebuilt = camera_math.projection_matrix(camera, 4 / 3)
    np.testing.assert_allclose(rebuilt, matrix, rtol=1e-9, atol=1e-12)


def test_a_projection_that_is_neither_frustum_nor_ortho_is_carried_as_the_matrix() -> None:
    skewed = camera_math.perspective(40.0, 1.0, 1.0, 20.0) @ camera_math.look_at(
        np.array([1.0, 2.0, 5.0]), np.zeros(3), np.array([0.0, 1.0, 0.0]))  # gluLookAt on the projection stack
    values = [float(v) for v in skewed.T.reshape(-1)]
    camera, problem = trace_scene.projection_camera(values, [0, 0, 10, 10])
    assert problem is None and camera.projection == "matrix" and camera.projection_matrix == values
    assert all(problem is None for _key, problem in projection_checks(camera))
    for aspect in (1.0, 4 / 3, 0.25):
        assert camera_math.projection_matrix(camera, aspect).tolist() == skewed.tolist()


def test_a_singular_projection_is_named_and_leaves_the_default_camera() -> None:
    flattened = np.diag([1.0, 1.0, 1.0, 0.0])  # w = 0 for every vertex: GL clips everything away
    camera, problem = trace_scene.projection_camera([float(v) for v in flattened.T.reshape(-1)], [0, 0, 10, 10])
    assert problem is not None and "singular" in problem
    assert camera.projection == "perspective" and camera.projection_matrix is None


def test_a_captured_mesh_file_reads_back_to_the_same_float32_numbers(tmp_path: Path) -> None:
    rng = np.random.default_rng(3)
    positions = rng.normal(size=(30, 3)).astype(np.float32)
    normals = rng.normal(size=(30, 3)).astype(np.float32)
    indices = np.arange(30, dtype=np.uint32).reshape(-1, 3)
    mesh = gl_trace_mesh(positions, normals, indices)
    (tmp_path / "m.obj").write_text(gl_import.obj_text(mesh, None))
    (part,) = read_mesh_file("m.obj", tmp_path).parts
    got = {tuple(p) + tuple(n) for p, n in zip(part.mesh.positions.tolist(), part.mesh.normals.tolist(),
                                                strict=True)}
    assert got == {tuple(p) + tuple(n) for p, n in zip(positions.tolist(), normals.tolist(), strict=True)}
    assert part.mesh.positions[part.mesh.indices].tolist() == positions[indices].tolist()


def gl_trace_mesh(positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> object:
    from app.core.geometry import Mesh

    return Mesh(positions, normals, indices)


def test_drawing_that_import_does_not_read_is_named() -> None:
    """Evaluators and glRect draw without glBegin or glDraw*: named once each, never silently dropped."""
    calls = _calls(("glEvalMesh2", {"mode": 0x1B02, "i1": 0, "i2": 8, "j1": 0, "j2": 8}),
                   ("glRectf", {"x1": 0.0, "y1": 0.0, "x2": 1.0, "y2": 1.0}),
                   ("glEvalMesh2", {"mode": 0x1B02, "i1": 0, "i2": 8, "j1": 0, "j2": 8}))
    groups, problems = gl_trace.draw_groups(calls)
    assert groups == [] and len(problems) == 2
    assert "glEvalMesh2" in problems[0] and "glRectf" in problems[1]
