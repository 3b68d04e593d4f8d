"""app/core/gl_shapes.py against the real libraries: every triangle and segment freeglut 3.4 and Mesa's libGLU send
to GL, read back through GL_FEEDBACK, is the mesh's, in order, with the same vertex positions and normals to the bit.

How the feedback shows both exactly: GL_4D_COLOR_TEXTURE gives each vertex's texture coordinates as floats, and
texture generation under identity matrices makes them GL_OBJECT_LINEAR → (x, y, z) in one pass and GL_NORMAL_MAP →
the normal as sent (no GL_NORMALIZE) in a second. Feedback lists the triangles as GL assembled them (strips, fans
and quad strips split, degenerate ones kept), so positions[indices] must equal it row for row.
GLU is called through PyOpenGL on the EGL context of tests/ffgl.py; freeglut needs glutInit and a window, so
tests/gl_shapes_glut.c is compiled once and run under an Xvfb of the test's own (needs cc, pkg-config,
freeglut3-dev, libglu1-mesa-dev and xvfb; missing, they fail the tests where LIGHTING_LAB_REQUIRE_REFERENCE=1, as
in CI, and skip them elsewhere).
"""

from __future__ import annotations

import ctypes
import math
import os
import shlex
import shutil
import subprocess
from collections.abc import Callable, Iterator
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from app.core import gl_shapes
from app.core.geometry import Mesh
from app.core.gl_shapes import FRONT_FACE_WINDING, SHAPE_PARAMETERS, Lines
from tests.conftest import REPO
from tests.ffgl import FixedFunctionGL, FixedFunctionUnavailable, reference_unavailable
from tests.toolchain import toolchain_unavailable, xvfb_display

GL_LINE_TOKEN, GL_LINE_RESET_TOKEN, GL_POLYGON_TOKEN = 0x0702, 0x0707, 0x0703
GL_CCW = 0x0901
VERTEX_FLOATS = 12  # GL_4D_COLOR_TEXTURE: x y z w, r g b a, s t r q
TRIANGLE_RECORD = 2 + 3 * VERTEX_FLOATS  # token, count (3), vertices
LINE_RECORD = 1 + 2 * VERTEX_FLOATS
STATE_INTS = 5  # gl_shapes_glut.c's header: floats written, vertex and normal arrays enabled, front face, error

# Each call with the parameters the Red Book programs use, the smallest legal ones and some odd ones.
GLUT_CALLS: list[tuple[str, tuple[float, ...]]] = [
    ("glutSolidSphere", (1.0, 15, 15)), ("glutSolidSphere", (1.0, 20, 16)), ("glutSolidSphere", (0.5, 1, 2)),
    ("glutSolidSphere", (2.0, 7, 3)), ("glutSolidSphere", (1.0, 250, 250)),
    ("glutSolidTorus", (0.275, 0.85, 15, 15)), ("glutSolidTorus", (0.3, 1.0, 2, 2)),
    ("glutSolidTorus", (0.5, 1.5, 7, 11)),
    ("glutSolidCone", (1.0, 2.0, 15, 15)), ("glutSolidCone", (0.5, 1.0, 1, 1)), ("glutSolidCone", (1.5, 0.3, 8, 3)),
    ("glutSolidCone", (0.0, 1.0, 4, 2)),
    ("glutSolidCube", (1.0,)), ("glutSolidCube", (2.5,)), ("glutSolidCube", (0.1,)),
    ("glutSolidTeapot", (1.0,)),
    ("glutWireSphere", (1.0, 15, 15)), ("glutWireSphere", (0.5, 1, 2)), ("glutWireSphere", (2.0, 2, 5)),
    ("glutWireTorus", (0.275, 0.85, 15, 15)), ("glutWireTorus", (0.3, 1.0, 2, 2)),
    ("glutWireCone", (1.0, 2.0, 15, 15)), ("glutWireCone", (0.5, 1.0, 1, 1)),
    ("glutWireCube", (1.0,)), ("glutWireCube", (3.0,)),
    ("glutWireTeapot", (1.0,)),
]
# freeglut computes the teapots' normals at the process's first call only: these run in a second process.
TEAPOT_SIZES_THEN_ONE = (0.5, 1.0)

GLU_CALLS: list[tuple[str, tuple[float, ...]]] = [
    ("gluSphere", (1.0, 20, 20)), ("gluSphere", (0.75, 15, 10)), ("gluSphere", (1.0, 2, 1)),
    ("gluSphere", (1.5, 7, 3)), ("gluSphere", (1.0, 8, 12)), ("gluSphere", (1.0, 239, 239)),
    ("gluCylinder", (0.5, 0.3, 1.0, 12, 3)), ("gluCylinder", (0.5, 0.3, 1.0, 15, 5)),
    ("gluCylinder", (1.0, 1.0, 2.0, 2, 1)), ("gluCylinder", (0.0, 1.0, 1.0, 5, 2)),
    ("gluCylinder", (1.0, 0.5, 0.0, 6, 1)), ("gluCylinder", (0.2, 0.7, 3.0, 239, 40)),
    ("gluDisk", (0.2, 0.5, 10, 2)), ("gluDisk", (0.25, 1.0, 20, 4)), ("gluDisk", (0.0, 1.0, 12, 3)),
    ("gluDisk", (0.0, 1.0, 2, 1)), ("gluDisk", (0.5, 0.5, 3, 2)),
]

FUNCTIONS: dict[str, Callable[..., Mesh | Lines]] = {
    "glutSolidSphere": gl_shapes.glut_solid_sphere, "glutWireSphere": gl_shapes.glut_wire_sphere,
    "glutSolidTorus": gl_shapes.glut_solid_torus, "glutWireTorus": gl_shapes.glut_wire_torus,
    "glutSolidCone": gl_shapes.glut_solid_cone, "glutWireCone": gl_shapes.glut_wire_cone,
    "glutSolidCube": gl_shapes.glut_solid_cube, "glutWireCube": gl_shapes.glut_wire_cube,
    "glutSolidTeapot": gl_shapes.glut_solid_teapot, "glutWireTeapot": gl_shapes.glut_wire_teapot,
    "gluSphere": gl_shapes.glu_sphere, "gluCylinder": gl_shapes.glu_cylinder, "gluDisk": gl_shapes.glu_disk,
}


def shape(call: str, args: tuple[float, ...]) -> Mesh | Lines:
    """gl_shapes' answer to `call`(*args), the integer parameters passed as ints."""
    kinds = [kind for _, kind, *_ in SHAPE_PARAMETERS[call]]
    return FUNCTIONS[call](*(int(a) if kind == "int" else float(a) for a, kind in zip(args, kinds, strict=True)))


def call_id(call: tuple[str, tuple[float, ...]]) -> str:
    return f"{call[0]}({', '.join(f'{a:g}' for a in call[1])})"


def c_call(call: str, args: tuple[float, ...]) -> str:
    return " ".join([call, *(repr(float(a)) for a in args)])


# ---- the feedback, parsed ----

def triangles(feedback: np.ndarray) -> np.ndarray:
    """(T, 3, 3) float32: the (s, t, r) of each vertex of each feedback triangle, in GL's order."""
    records = feedback.reshape(-1, TRIANGLE_RECORD)
    assert np.all(records[:, 0] == GL_POLYGON_TOKEN) and np.all(records[:, 1] == 3), "not all 3-vertex polygons"
    return records[:, 2:].reshape(-1, 3, VERTEX_FLOATS)[:, :, 8:11]


def segments(feedback: np.ndarray) -> np.ndarray:
    """(L, 2, 3) float32: the (s, t, r) of both vertices of each feedback line segment, in GL's order."""
    records = feedback.reshape(-1, LINE_RECORD)
    assert np.all(np.isin(records[:, 0], (GL_LINE_TOKEN, GL_LINE_RESET_TOKEN))), "not all line segments"
    return records[:, 1:].reshape(-1, 2, VERTEX_FLOATS)[:, :, 8:11]


def assert_same_as_gl(mesh: Mesh | Lines, positions: np.ndarray, normals: np.ndarray,
                      approximate_normals: np.ndarray | None = None) -> None:
    """The feedback's primitives (positions and normals, (P, k, 3) each) are the mesh's, row for row, exactly.

    approximate_normals: (N,) bool, vertices whose normal's x and y are left out (GLU's unset memory).
    """
    assert positions.shape == normals.shape == (*mesh.indices.shape, 3), (positions.shape, mesh.indices.shape)
    np.testing.assert_array_equal(positions, mesh.positions[mesh.indices])
    expected = mesh.normals[mesh.indices].copy()
    if approximate_normals is not None:
        loose = approximate_normals[mesh.indices]
        expected[loose, :2] = normals[loose, :2]
    np.testing.assert_array_equal(normals, expected)


# ---- freeglut, through the compiled program ----

@pytest.fixture(scope="module")
def glut_program(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """tests/gl_shapes_glut.c compiled against freeglut, libGL and libGLU, warnings as errors."""
    for tool in ("cc", "pkg-config", "Xvfb"):
        if shutil.which(tool) is None:
            toolchain_unavailable(f"{tool} is not installed (Debian: apt install build-essential pkg-config xvfb)")
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", "glut", "gl", "glu"], capture_output=True, text=True)
    if flags.returncode != 0:
        toolchain_unavailable(f"pkg-config finds no glut, gl or glu: {flags.stderr.strip()} "
                              "(Debian: apt install freeglut3-dev libglu1-mesa-dev)")
    binary = tmp_path_factory.mktemp("glut") / "gl_shapes_glut"
    built = subprocess.run(["cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror",
                            str(REPO / "tests" / "gl_shapes_glut.c"), *shlex.split(flags.stdout), "-o", str(binary)],
                           capture_output=True, text=True, timeout=120)
    assert built.returncode == 0, built.stderr[-3000:]
    return binary


@pytest.fixture(scope="module")
def display(glut_program: Path) -> Iterator[str]:
    with xvfb_display() as number:
        yield number


def run_glut(binary: Path, display: str, calls: list[str]) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """For each call: (state after the position pass (5,), position feedback, normal feedback), float32 arrays."""
    env = {key: value for key, value in os.environ.items() if key not in ("WAYLAND_DISPLAY", "XAUTHORITY")}
    env["DISPLAY"] = display
    result = subprocess.run([str(binary), *calls], env=env, capture_output=True, timeout=60)
    assert result.returncode == 0, result.stderr.decode()[-2000:]
    data, offset, passes = result.stdout, 0, []
    while offset < len(data):
        state = np.frombuffer(data, dtype=np.int32, count=STATE_INTS, offset=offset)
        offset += 4 * STATE_INTS
        assert state[0] >= 0, f"feedback buffer overflowed ({state})"
        passes.append((state, np.frombuffer(data, dtype=np.float32, count=int(state[0]), offset=offset)))
        offset += 4 * int(state[0])
    assert len(passes) == 2 * len(calls)
    return [(passes[k][0], passes[k][1], passes[k + 1][1]) for k in range(0, len(passes), 2)]


@pytest.fixture(scope="module")
def glut_feedback(glut_program: Path, display: str) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Every call of GLUT_CALLS, run in one process: call string → (state, position feedback, normal feedback)."""
    calls = [c_call(name, args) for name, args in GLUT_CALLS]
    return dict(zip(calls, run_glut(glut_program, display, calls), strict=True))


@pytest.mark.gl
@pytest.mark.parametrize("call", GLUT_CALLS, ids=call_id)
def test_freeglut_sends_the_mesh(call: tuple[str, tuple[float, ...]],
                                 glut_feedback: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]) -> None:
    state, position_feedback, normal_feedback = glut_feedback[c_call(*call)]
    assert state[4] == 0, f"GL error 0x{state[4]:04x}"
    mesh = shape(*call)
    parse = segments if isinstance(mesh, Lines) else triangles
    assert_same_as_gl(mesh, parse(position_feedback), parse(normal_feedback))


@pytest.mark.gl
def test_freeglut_turns_both_client_arrays_off_and_leaves_the_front_face(
        glut_feedback: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]) -> None:
    for call, (state, _, _) in glut_feedback.items():
        assert (state[1], state[2], state[3]) == (0, 0, GL_CCW), call


@pytest.mark.gl
@pytest.mark.parametrize("name", ["glutSolidTeapot", "glutWireTeapot"])
def test_freeglut_keeps_the_first_teapots_normals(name: str, glut_program: Path, display: str) -> None:
    """In a new process the teapot of size 0.5 is exactly gl_shapes' of size 0.5; a later one of size 1 has the
    positions of size 1 and the normals of size 0.5 (freeglut computes them once)."""
    first, later = run_glut(glut_program, display, [c_call(name, (size,)) for size in TEAPOT_SIZES_THEN_ONE])
    small, one = (shape(name, (size,)) for size in TEAPOT_SIZES_THEN_ONE)
    parse = triangles if name == "glutSolidTeapot" else segments
    assert_same_as_gl(small, parse(first[1]), parse(first[2]))
    np.testing.assert_array_equal(parse(later[1]), one.positions[one.indices])
    np.testing.assert_array_equal(parse(later[2]), small.normals[small.indices])


# ---- GLU, through PyOpenGL on the EGL context ----

@pytest.fixture(scope="module")
def glu() -> Iterator[tuple[ModuleType, ModuleType]]:
    """PyOpenGL's GL and GLU on a compatibility context, set up to record texture-generated feedback."""
    try:
        context = FixedFunctionGL()
    except FixedFunctionUnavailable as error:
        reference_unavailable(error)
    with context:
        from OpenGL import GL, GLU

        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
        GL.glDisable(GL.GL_LIGHTING)
        texture = GL.glGenTextures(1)  # texture coordinates reach the feedback only while a texture is enabled
        GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 1, 1, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, b"\xff" * 4)
        GL.glEnable(GL.GL_TEXTURE_2D)
        for coordinate, plane in ((GL.GL_S, (1, 0, 0, 0)), (GL.GL_T, (0, 1, 0, 0)), (GL.GL_R, (0, 0, 1, 0))):
            GL.glTexGenfv(coordinate, GL.GL_OBJECT_PLANE, np.array(plane, dtype=np.float32))
        for generated in (GL.GL_TEXTURE_GEN_S, GL.GL_TEXTURE_GEN_T, GL.GL_TEXTURE_GEN_R):
            GL.glEnable(generated)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        GL.glScalef(1.0 / 256, 1.0 / 256, 1.0 / 256)  # nothing is clipped
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        try:
            yield GL, GLU
        finally:
            GL.glDeleteTextures([texture])


def glu_feedback(GL: ModuleType, draw: Callable[[], None], mode: int) -> np.ndarray:
    """The GL_4D_COLOR_TEXTURE feedback of `draw` with (s, t, r) generated by `mode`."""
    from OpenGL.raw.GL.VERSION import GL_1_0 as raw  # the wrapped calls would parse the records in Python

    for coordinate in (GL.GL_S, GL.GL_T, GL.GL_R):
        GL.glTexGeni(coordinate, GL.GL_TEXTURE_GEN_MODE, mode)
    buffer = np.zeros(1 << 23, dtype=np.float32)
    raw.glFeedbackBuffer(buffer.size, GL.GL_4D_COLOR_TEXTURE, buffer.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
    raw.glRenderMode(GL.GL_FEEDBACK)
    draw()
    written = raw.glRenderMode(GL.GL_RENDER)
    assert 0 <= written < buffer.size, "feedback buffer overflowed"
    assert GL.glGetError() == GL.GL_NO_ERROR
    return buffer[:written].copy()


@pytest.mark.gl
@pytest.mark.parametrize("call", GLU_CALLS, ids=call_id)
def test_glu_sends_the_mesh_and_leaves_its_last_normal_current(call: tuple[str, tuple[float, ...]],
                                                               glu: tuple[ModuleType, ModuleType]) -> None:
    GL, GLU = glu
    name, args = call
    quadric = GLU.gluNewQuadric()
    try:
        def draw() -> None:
            getattr(GLU, name)(quadric, *(int(a) if kind == "int" else float(a)
                                          for a, (_, kind, *_) in zip(args, SHAPE_PARAMETERS[name], strict=True)))

        positions = triangles(glu_feedback(GL, draw, GL.GL_OBJECT_LINEAR))
        normals = triangles(glu_feedback(GL, draw, GL.GL_NORMAL_MAP))
        current_normal = np.asarray(GL.glGetFloatv(GL.GL_CURRENT_NORMAL), dtype=np.float32).reshape(3)
    finally:
        GLU.gluDeleteQuadric(quadric)
    mesh = shape(name, args)
    loose = None
    slices, stacks = (int(args[1]), int(args[2])) if name == "gluSphere" else (0, 0)
    if stacks > slices:  # the −z pole (the first vertex of the second fan) has GLU's unset memory in x and y
        loose = np.zeros(len(mesh.positions), dtype=bool)
        loose[slices + 2] = True
        assert np.all(np.abs(normals[loose[mesh.indices], :2]) < 1e-3), "GLU's pole normal is not nearly (0, 0, −1)"
    assert_same_as_gl(mesh, positions, normals, loose)
    np.testing.assert_array_equal(current_normal, mesh.normals[-1])


# ---- the module itself ----

SOLIDS = [(name, tuple(default for _, _, default, _, _ in parameters))
          for name, parameters in SHAPE_PARAMETERS.items()]


@pytest.mark.parametrize("call", SOLIDS, ids=call_id)
def test_defaults_give_read_only_cached_arrays_of_the_documented_types(call: tuple[str, tuple[float, ...]]) -> None:
    result = shape(*call)
    assert shape(*call) is result
    columns = 2 if isinstance(result, Lines) else 3
    for array, dtype, width in ((result.positions, np.float32, 3), (result.normals, np.float32, 3),
                                (result.indices, np.uint32, columns)):
        assert array.dtype == dtype and array.ndim == 2 and array.shape[1] == width
        assert not array.flags.writeable
        assert np.all(np.isfinite(array))
    assert len(result.positions) < 1_000_000


@pytest.mark.parametrize("name", sorted(FRONT_FACE_WINDING))
def test_front_face_winding_is_the_winding_on_the_normals_side(name: str) -> None:
    """Seen from where the vertex normals point, every triangle of some size turns the way the table says.

    "Of some size": over 1/100 of the median area. That leaves out the zero-area triangles at freeglut's poles and
    GLU's apexes, and 12 slivers (about 1e-5 at size 1) at the teapot's knob, where freeglut's lid patch starts
    from three near-duplicate points and folds over.
    """
    mesh = shape(name, tuple(default for _, _, default, _, _ in SHAPE_PARAMETERS[name]))
    corners = mesh.positions.astype(np.float64)[mesh.indices]
    turning = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])  # CCW normal, 2 · area
    area = np.linalg.norm(turning, axis=1)
    sizeable = area > 1e-2 * np.median(area)
    side = np.einsum("tc,tkc->tk", turning[sizeable], mesh.normals[mesh.indices[sizeable]].astype(np.float64))
    expected = 1.0 if FRONT_FACE_WINDING[name] == "ccw" else -1.0
    assert np.all(np.sign(side) == expected), FRONT_FACE_WINDING[name]


def test_the_provoking_vertex_is_last_in_strips_fans_and_quad_strips() -> None:
    """A strip's, fan's and quad strip's triangle ends with its last-sent vertex (GL 2.1 Table 2.12)."""
    strip = gl_shapes.strip_triangles([[10, 11, 12, 13, 14]])
    np.testing.assert_array_equal(strip, [[10, 11, 12], [12, 11, 13], [12, 13, 14]])
    np.testing.assert_array_equal(gl_shapes.fan_triangles(5), [[0, 1, 2], [0, 2, 3], [0, 3, 4]])
    np.testing.assert_array_equal(gl_shapes.quad_strip_triangles(6), [[2, 0, 3], [0, 1, 3], [4, 2, 5], [2, 3, 5]])


@pytest.mark.parametrize("name", sorted(SHAPE_PARAMETERS))
def test_every_parameter_out_of_its_range_is_refused_saying_the_range(name: str) -> None:
    defaults = [default for _, _, default, _, _ in SHAPE_PARAMETERS[name]]
    for k, (parameter, kind, _, low, high) in enumerate(SHAPE_PARAMETERS[name]):
        step = 1 if kind == "int" else 1e-3
        for wrong in (low - step, high + step, *((2.5, True) if kind == "int" else (math.nan, math.inf, "1"))):
            arguments = [*defaults]
            arguments[k] = wrong
            with pytest.raises(ValueError, match=rf"{name}: {parameter} .*{low}.*{high}"):
                FUNCTIONS[name](*arguments)
        for right in (low, high):
            arguments = [*defaults]
            arguments[k] = right
            try:
                FUNCTIONS[name](*arguments)
            except ValueError as error:  # only a rule between parameters may refuse it (gluDisk's inner ≤ outer)
                assert "is not allowed" not in str(error), error


def test_shapes_the_libraries_cannot_draw_are_refused() -> None:
    with pytest.raises(ValueError, match="glutSolidCone: .*length 0"):
        gl_shapes.glut_solid_cone(0.0, 0.0, 10, 2)
    with pytest.raises(ValueError, match="gluCylinder: .*GLU_INVALID_VALUE"):
        gl_shapes.glu_cylinder(0.5, 0.5, 0.0, 10, 2)
    with pytest.raises(ValueError, match="gluDisk: inner 0.6 is larger than outer 0.5"):
        gl_shapes.glu_disk(0.6, 0.5, 10, 2)
