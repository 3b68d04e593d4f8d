"""GLUT's and GLU's shapes exactly as freeglut 3.4 and Mesa's libGLU 9.0 (Debian 12) send them to GL: one function
per call, with that call's parameters, object space, vertex order, winding and normals.

Each solid is a geometry.Mesh whose rows of `indices` are the triangles GL assembles, in GL's order, so Gouraud
interpolation and the flat-shading colour come out as GL draws them; unlike geometry's meshes these keep the
libraries' own normals (float-computed, not renormalised), their degenerate triangles, and the teapot's clockwise
winding (FRONT_FACE_WINDING). The wire shapes are `Lines`. Results are cached; their arrays are read-only.
Pure core: must not import moderngl, glfw, imgui_bundle or OpenGL (a test checks it); numpy and stdlib only.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from functools import lru_cache

import numpy as np

from app.core import teapot_data
from app.core.geometry import Lines, Mesh

# How GL 2.1 assembles a primitive into triangles, as Mesa does it (GL leaves the split of a quad open; Mesa
# splits along the diagonal that keeps the quad's provoking vertex in both halves). Every triangle keeps the
# primitive's winding and has its provoking vertex (GL 2.1 Table 2.12, glProvokingVertex's default
# GL_LAST_VERTEX_CONVENTION) last, in column 2 of `indices`, which is the vertex the app takes for flat shading:
#   GL_TRIANGLES       (3i, 3i+1, 3i+2)
#   GL_TRIANGLE_STRIP  (i, i+1, i+2) for even i, (i+1, i, i+2) for odd i
#   GL_TRIANGLE_FAN    (0, i+1, i+2)
#   GL_QUAD_STRIP      quad i of v = 2i: (v+2, v, v+3), (v, v+1, v+3)
#   (GL_QUADS          (a, b, d), (b, c, d) of quad (a, b, c, d); no call here draws quads: freeglut's cube sends
#                      its own (a, b, c), (a, c, d) as GL_TRIANGLES)
# Degenerate triangles (a repeated vertex, as at freeglut's poles) are kept: GL assembles them and draws nothing.

#: The winding of each solid's outside, seen from the side its normals point to, in the order GL receives the
#: vertices (which these meshes keep): "ccw" draws the outside as the front face under GL's default
#: glFrontFace(GL_CCW); "cw" needs glFrontFace(GL_CW) for that (no call here sets it itself).
FRONT_FACE_WINDING: dict[str, str] = {
    "glutSolidSphere": "ccw",
    "glutSolidTorus": "ccw",
    "glutSolidCone": "ccw",
    "glutSolidCube": "ccw",
    "glutSolidTeapot": "cw",
    "gluSphere": "ccw",
    "gluCylinder": "ccw",
    "gluDisk": "ccw",
}

GLUT_MAX_DIVISIONS = 250  # freeglut indexes with GLushort: 250 × 250 keeps every shape under 65 536 vertices
GLU_MAX_SLICES = 239  # GLU's caches hold 240 angles: it draws any larger slices (sphere: stacks) as 239
GLU_MAX_STACKS = 1000  # cylinder stacks and disk loops: 239 slices × 1000 stacks stays under 1 000 000 vertices
MAX_SIZE = 100.0  # the largest radius, height or size taken: the lab's scenes are about 1 across

#: Each call's parameters, in its order: (name in snake_case, "float" or "int", default, minimum, maximum), both
#: ends allowed. The defaults are the Red Book programs' calls: glutSolidSphere(1.0, 20, 16) in light.c, the torus
#: (0.275, 0.85, 15, 15) and cone (1.0, 2.0, 15, 15) of scene.c, glutSolidTeapot(1.0), and quadric.c's
#: gluSphere(0.75, 15, 10), gluCylinder(0.5, 0.3, 1.0, 15, 5) and gluDisk(0.25, 1.0, 20, 4).
SHAPE_PARAMETERS: dict[str, tuple[tuple[str, str, float | int, float | int, float | int], ...]] = {
    "glutSolidSphere": (("radius", "float", 1.0, 0.0, MAX_SIZE),
                        ("slices", "int", 20, 1, GLUT_MAX_DIVISIONS),
                        ("stacks", "int", 16, 2, GLUT_MAX_DIVISIONS)),
    "glutSolidTorus": (("inner_radius", "float", 0.275, 0.0, MAX_SIZE),
                       ("outer_radius", "float", 0.85, 0.0, MAX_SIZE),
                       ("sides", "int", 15, 2, GLUT_MAX_DIVISIONS),
                       ("rings", "int", 15, 2, GLUT_MAX_DIVISIONS)),
    "glutSolidCone": (("base", "float", 1.0, 0.0, MAX_SIZE),
                      ("height", "float", 2.0, 0.0, MAX_SIZE),
                      ("slices", "int", 15, 1, GLUT_MAX_DIVISIONS),
                      ("stacks", "int", 15, 1, GLUT_MAX_DIVISIONS)),
    "glutSolidCube": (("size", "float", 1.0, 0.0, MAX_SIZE),),
    "glutSolidTeapot": (("size", "float", 1.0, 0.001, MAX_SIZE),),
    "gluSphere": (("radius", "float", 0.75, 0.0, MAX_SIZE),
                  ("slices", "int", 15, 2, GLU_MAX_SLICES),
                  ("stacks", "int", 10, 1, GLU_MAX_SLICES)),
    "gluCylinder": (("base", "float", 0.5, 0.0, MAX_SIZE),
                    ("top", "float", 0.3, 0.0, MAX_SIZE),
                    ("height", "float", 1.0, 0.0, MAX_SIZE),
                    ("slices", "int", 15, 2, GLU_MAX_SLICES),
                    ("stacks", "int", 5, 1, GLU_MAX_STACKS)),
    "gluDisk": (("inner", "float", 0.25, 0.0, MAX_SIZE),
                ("outer", "float", 1.0, 0.001, MAX_SIZE),
                ("slices", "int", 20, 2, GLU_MAX_SLICES),
                ("loops", "int", 4, 1, GLU_MAX_STACKS)),
}
for _solid, _wire in (("glutSolidSphere", "glutWireSphere"), ("glutSolidTorus", "glutWireTorus"),
                      ("glutSolidCone", "glutWireCone"), ("glutSolidCube", "glutWireCube"),
                      ("glutSolidTeapot", "glutWireTeapot")):
    SHAPE_PARAMETERS[_wire] = SHAPE_PARAMETERS[_solid]

GLUT_SOLID_TEAPOT_DIVISIONS = 8  # freeglut evaluates each teapot patch on an 8 × 8 grid (10 × 10 for the wire one)
GLUT_WIRE_TEAPOT_DIVISIONS = 10
# freeglut's teapot: 10 input patches (rim, body ×2, lid ×2, bottom, handle ×2, spout ×2), the same control
# points as teapot_data (all equal as float32), given here as indices into teapot_data.VERTICES.
FREEGLUT_TEAPOT_PATCHES: tuple[tuple[int, ...], ...] = (
    (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
    (12, 13, 14, 15, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59),
    (56, 57, 58, 59, 84, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95),
    (203, 204, 205, 203, 206, 207, 208, 209, 210, 210, 210, 210, 211, 212, 213, 214),
    (211, 212, 213, 214, 233, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244),
    (269, 269, 269, 269, 299, 304, 305, 278, 296, 302, 303, 274, 95, 94, 93, 92),
    (120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135),
    (132, 133, 134, 135, 144, 145, 146, 147, 148, 149, 150, 151, 68, 152, 153, 154),
    (161, 162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176),
    (173, 174, 175, 176, 185, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196),
)
_TEAPOT_ROTATED_PATCHES = 6  # rim, body, lid and bottom go round all four quadrants; handle and spout are mirrored
_TEAPOT_Z_OFFSET = 1.575  # freeglut centres the teapot: y = (z − 1.575) · size / 2
_F32_PI = float(np.float32(math.pi))  # (GLfloat)M_PI


# ---- freeglut 3.4 (src/fg_geometry.c, src/fg_teapot.c), drawn through its GL 1.1 vertex-array path ----

def glut_solid_sphere(radius: float, slices: int, stacks: int) -> Mesh:
    """glutSolidSphere: a sphere of `radius` around the origin, poles on the z axis (+z first).

    Vertices: the +z pole, then stacks − 1 rings of `slices` from +z towards −z, then the −z pole:
    slices · (stacks − 1) + 2. Ring i is at polar angle π i / stacks; vertex j of a ring at azimuth −2π j / slices
    (x = cos, y = sin), so the rings run clockwise seen from +z. Normals are the unit directions (x, y, z) freeglut
    computes in float, the positions those times radius. Drawn as `stacks` GL_TRIANGLE_STRIPs of 2 · slices
    triangles, one per stack; in the two polar strips every second triangle repeats the pole (zero area).
    GL state: it enables GL_VERTEX_ARRAY and GL_NORMAL_ARRAY, points them at its arrays (freed when it returns),
    draws with glDrawElements and disables both arrays again, whatever they were before; the current normal is
    then indeterminate (GL 2.1 §2.8). Nothing else: no glFrontFace, no matrix. The outside winds CCW.
    """
    values = _checked("glutSolidSphere", radius, slices, stacks)
    return _glut_sphere(*values)[0]


def glut_wire_sphere(radius: float, slices: int, stacks: int) -> Lines:
    """glutWireSphere: the vertices and normals of glutSolidSphere, drawn as `slices` GL_LINE_STRIPs from pole to
    pole (one per azimuth) and then stacks − 1 GL_LINE_LOOPs (one per ring). GL state as glutSolidSphere."""
    values = _checked("glutWireSphere", radius, slices, stacks)
    return _glut_sphere(*values)[1]


def glut_solid_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Mesh:
    """glutSolidTorus: a torus around the z axis, centred at the origin; the tube has radius `inner_radius`, its
    centre circle radius `outer_radius`.

    Vertex j · sides + i is side i of ring j: ring j at azimuth ψ = 2π j / rings (CCW seen from +z), side i at
    φ = −2π i / sides round the tube; position (cos ψ (R + r cos φ), sin ψ (R + r cos φ), r sin φ), normal
    (cos ψ cos φ, sin ψ cos φ, sin φ), all in float as freeglut computes them: rings · sides vertices, no seam
    duplicated. Drawn as `sides` GL_TRIANGLE_STRIPs of 2 · rings triangles, strip i between sides i and i + 1 all
    round the ring. GL state as glutSolidSphere. The outside winds CCW.
    """
    values = _checked("glutSolidTorus", inner_radius, outer_radius, sides, rings)
    return _glut_torus(*values)[0]


def glut_wire_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> Lines:
    """glutWireTorus: the vertices and normals of glutSolidTorus, drawn as `rings` GL_LINE_LOOPs round the tube
    (one per ring), then `sides` GL_LINE_LOOPs round the z axis (one per side). GL state as glutSolidSphere."""
    values = _checked("glutWireTorus", inner_radius, outer_radius, sides, rings)
    return _glut_torus(*values)[1]


def glut_solid_cone(base: float, height: float, slices: int, stacks: int) -> Mesh:
    """glutSolidCone: a cone with its base disk of radius `base` at z = 0 and its apex at (0, 0, height).

    Vertices: the base's centre and a ring of `slices` on the base, all with normal (0, 0, −1); then stacks + 1
    rings of the side, from z = 0 up to the apex (z and the radius stepped in float as freeglut does, so the last
    ring is at the apex up to rounding), with the side normals (cos θ · h/l, sin θ · h/l, b/l), l = √(h² + b²):
    slices · (stacks + 2) + 1. Vertex j of a ring is at azimuth −2π j / slices. Drawn as stacks + 1
    GL_TRIANGLE_STRIPs of 2 · slices triangles: the base (every second one repeats the centre), then one per
    stack. GL state as glutSolidSphere. The outside winds CCW.
    """
    values = _checked("glutSolidCone", base, height, slices, stacks)
    _check_cone_side("glutSolidCone", float(values[0]), float(values[1]))
    return _glut_cone(*values)[0]


def glut_wire_cone(base: float, height: float, slices: int, stacks: int) -> Lines:
    """glutWireCone: the vertices and normals of glutSolidCone, drawn as one GL_LINES call of `slices` segments from
    the base ring to the apex ring (side normals), then `stacks` GL_LINE_LOOPs, the rings of the side from z = 0
    upwards (not the apex ring). GL state as glutSolidSphere."""
    values = _checked("glutWireCone", base, height, slices, stacks)
    _check_cone_side("glutWireCone", float(values[0]), float(values[1]))
    return _glut_cone(*values)[1]


def glut_solid_cube(size: float) -> Mesh:
    """glutSolidCube: the axis-aligned cube of side `size` centred at the origin.

    24 vertices, 4 per face with the face's normal, faces in freeglut's order +z, +x, +y, −x, −y, −z; each face's
    quad (a, b, c, d), CCW seen from outside, is split by freeglut itself into (a, b, c), (a, c, d) and drawn as
    GL_TRIANGLES: 12 triangles. GL state as glutSolidSphere. The outside winds CCW.
    """
    (value,) = _checked("glutSolidCube", size)
    return _glut_cube(float(value))[0]


def glut_wire_cube(size: float) -> Lines:
    """glutWireCube: the 24 vertices of glutSolidCube, drawn as one GL_LINE_LOOP per face: 24 segments, each edge
    twice (once with each face's normal). GL state as glutSolidSphere."""
    (value,) = _checked("glutWireCube", size)
    return _glut_cube(float(value))[1]


def glut_solid_teapot(size: float) -> Mesh:
    """glutSolidTeapot: the Utah teapot, y up, spout towards +x, about 1.6 · size tall and centred on y = 0.

    freeglut evaluates its 10 Bézier patches (the control points (x, y, z) of the z-up data mapped to
    (x, z − 1.575, −y) · size / 2) on an 8 × 8 grid each, in float, and copies rim, body, lid and bottom round
    the y axis into all four quadrants and the handle and spout mirrored in z: 32 patches of 64 vertices,
    patch-major, each grid row-major (row along the patch's first parameter). Normals are ∂P/∂v × ∂P/∂u,
    normalised, except the lid's top row (0, 1, 0) and the bottom's centre row (0, −1, 0). Drawn as one
    GL_TRIANGLES call: per grid cell (a, a + 8, a + 9), (a, a + 9, a + 1), 3136 triangles.
    Winding: the triangles are clockwise seen from outside, where the normals point (but for 12 slivers of about
    1e−5 · size² at the knob, where the lid patch starts from near-duplicate points and folds over, and the
    zero-area ones at the bottom's centre); freeglut 3.4 does not call
    glFrontFace (GLUT's original did not either), so a program culling or lighting two-sided sets
    glFrontFace(GL_CW) around the call itself, as the Red Book's teapots.c does.
    GL state as glutSolidSphere, and it also enables, fills and disables GL_TEXTURE_COORD_ARRAY (grid (u, v) in
    [0, 1]², not kept here). freeglut computes the normals once, at the process's first glutSolidTeapot call, and
    reuses them for any later size: those differ from these (computed at `size`) by float rounding only.
    """
    (value,) = _checked("glutSolidTeapot", size)
    return _glut_teapot_solid(float(value))


def glut_wire_teapot(size: float) -> Lines:
    """glutWireTeapot: the teapot of glutSolidTeapot evaluated on a 10 × 10 grid per patch (3200 vertices, normals
    as there), drawn as 640 GL_LINE_STRIPs of 10 vertices: for each patch its 10 columns, then for each patch its
    10 rows. GL state as glutSolidSphere; its normals too are computed at the first glutWireTeapot call."""
    (value,) = _checked("glutWireTeapot", size)
    return _glut_teapot_wire(float(value))


# ---- Mesa libGLU 9.0 (src/libutil/quad.c), a quadric of gluNewQuadric's defaults: GLU_FILL, GLU_SMOOTH,
# GLU_OUTSIDE, no texture coordinates; immediate mode (glBegin/glNormal3f/glVertex3f/glEnd) ----

def glu_sphere(radius: float, slices: int, stacks: int) -> Mesh:
    """gluSphere: a sphere of `radius` around the origin, poles on the z axis.

    Azimuth θ_i = 2π i / slices is measured from +y towards +x (x = sin, y = cos), polar angle φ_j = π j / stacks
    from +z. Vertices are GL's vertex stream, one per glVertex3f call, each with the normal current then:
    the +z fan (the pole, then ring 1 from i = slices down to 0), the −z fan (the pole, then ring stacks − 1 from
    i = 0 up to slices), then stacks − 2 GL_QUAD_STRIPs from ring 1 down to ring stacks − 1, each vertex pair
    (ring j + 1, ring j). Normals are (sin θ sin φ, cos θ sin φ, cos φ) as GLU computes them in float. Triangles:
    2 · slices per fan and per strip.
    One GLU quirk is kept: the −z pole's normal is (sin θ_stacks · sin φ_stacks, cos θ_stacks · sin φ_stacks,
    cos φ_stacks), the azimuth cache indexed by `stacks`, sin φ_stacks = sin(float(π)) ≈ −8.7e−8. With stacks >
    slices GLU reads that cache past what it set (unset memory); this gives x = y = 0 there.
    GL state: it leaves the current normal at the last normal it sent (that of the last vertex here); nothing
    else. The outside winds CCW.
    """
    values = _checked("gluSphere", radius, slices, stacks)
    return _glu_sphere(*values)


def glu_cylinder(base: float, top: float, height: float, slices: int, stacks: int) -> Mesh:
    """gluCylinder: the side of a cylinder (or cone) along +z, radius `base` at z = 0 and `top` at z = height;
    no end caps.

    Vertices: one GL_QUAD_STRIP per stack j (from z = 0 up), each vertex pair (ring j, ring j + 1) at azimuth
    θ_i = 2π i / slices, i = 0 … slices (x = r sin θ, y = r cos θ), both with the normal
    (sin θ · h/l, cos θ · h/l, (base − top)/l), l = √((base − top)² + h²): 2 · (slices + 1) vertices and
    2 · slices triangles per stack. GL state: the current normal is left at the last one sent. The outside winds
    CCW.
    """
    values = _checked("gluCylinder", base, top, height, slices, stacks)
    base_f, top_f, height_f = (float(v) for v in values[:3])
    delta = _f32(base_f - top_f)
    if _f32(math.sqrt(_f32(delta * delta) + height_f * height_f)) == 0.0:
        raise ValueError("gluCylinder: base equals top and height is 0, a cylinder of no side; GLU reports "
                         "GLU_INVALID_VALUE and draws nothing. Give it a height or two radii")
    return _glu_cylinder(*values)


def glu_disk(inner: float, outer: float, slices: int, loops: int) -> Mesh:
    """gluDisk: the annulus inner ≤ r ≤ outer in the plane z = 0, normal (0, 0, 1).

    Azimuth θ_i = 2π i / slices from +y towards +x (x = r sin θ, y = r cos θ). With inner = 0 the innermost loop is
    a GL_TRIANGLE_FAN (the centre, then i = slices down to 0); each other loop, from the outside in, is a
    GL_QUAD_STRIP whose vertex pairs are (outer ring, inner ring) at i = 0 … slices. 2 · slices triangles per
    strip, slices per fan. GLU sends the normal once, before the first vertex: every vertex has (0, 0, 1), and it
    stays the current normal afterwards. The outside (+z) winds CCW.
    """
    values = _checked("gluDisk", inner, outer, slices, loops)
    if values[0] > values[1]:
        raise ValueError(f"gluDisk: inner {values[0]} is larger than outer {values[1]}; GLU reports "
                         "GLU_INVALID_VALUE and draws nothing. Use inner ≤ outer")
    return _glu_disk(*values)


# ---- the arithmetic of the C code, step by step ----

def _f32(value: float) -> float:
    """`value` rounded to the nearest float32, as a C assignment to a GLfloat does.

    A float32 operation written as _f32(a op b) on float32-valued a and b is exact: the double result of +, −, ×,
    ÷ or √ rounds to the same float32 as the float operation would (53 ≥ 2 · 24 + 2 bits).
    """
    return float(np.float32(value))


def _fg_circle_table(n: int, half_circle: bool) -> tuple[np.ndarray, np.ndarray]:
    """freeglut's fghCircleTable: (sin, cos) of |n| + 1 angles, float32; a negative n runs the circle backwards.

    angle = (1 or 2) · (float)π / n in float, each value (float)sin(angle · i); the last entry is (0, −1) for a
    half circle, else a copy of the first.
    """
    size = abs(n)
    angle = _f32(_f32((1 if half_circle else 2) * _F32_PI) / (n if n else 1))
    sines, cosines = [0.0], [1.0]
    for i in range(1, size):
        step = _f32(angle * i)
        sines.append(_f32(math.sin(step)))
        cosines.append(_f32(math.cos(step)))
    if half_circle:
        sines.append(0.0)
        cosines.append(-1.0)
    else:
        sines.append(sines[0])
        cosines.append(cosines[0])
    return np.array(sines, dtype=np.float32), np.array(cosines, dtype=np.float32)


@lru_cache(maxsize=32)
def _glut_sphere(radius: float, slices: int, stacks: int) -> tuple[Mesh, Lines]:
    r = np.float32(radius)
    sin1, cos1 = _fg_circle_table(-slices, False)
    sin2, cos2 = _fg_circle_table(stacks, True)
    x = cos1[None, :slices] * sin2[1:stacks, None]  # (stacks − 1, slices), float32 products as in C
    y = sin1[None, :slices] * sin2[1:stacks, None]
    z = np.broadcast_to(cos2[1:stacks, None], x.shape)
    unit = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    pole = np.array([[0.0, 0.0, 1.0]], dtype=np.float32)
    normals = np.concatenate([pole, unit, -pole])
    positions = np.concatenate([pole * r, unit * r, -pole * r])
    last = len(positions) - 1
    strips: list[list[int]] = []
    strips.append([k for j in range(slices) for k in (j + 1, 0)] + [1, 0])
    for i in range(stacks - 2):
        offset = 1 + i * slices
        strips.append([k for j in range(slices) for k in (offset + j + slices, offset + j)]
                      + [offset + slices, offset])
    offset = 1 + (stacks - 2) * slices
    strips.append([k for j in range(slices) for k in (last, offset + j)] + [last, offset])
    meridians = [[0, *(1 + i + j * slices for j in range(stacks - 1)), last] for i in range(slices)]
    rings = [[1 + i * slices + j for j in range(slices)] for i in range(stacks - 1)]
    segments = _line_strip_segments(meridians) + _line_loop_segments(rings)
    return (_frozen_mesh(positions, normals, strip_triangles(strips)),
            _frozen_lines(positions, normals, segments))


@lru_cache(maxsize=32)
def _glut_torus(inner_radius: float, outer_radius: float, sides: int, rings: int) -> tuple[Mesh, Lines]:
    tube, centre = np.float32(inner_radius), np.float32(outer_radius)
    sin_psi, cos_psi = _fg_circle_table(rings, False)
    sin_phi, cos_phi = _fg_circle_table(-sides, False)
    reach = centre + cos_phi[:sides] * tube  # (sides,): R + r cos φ, float
    x = cos_psi[:rings, None] * reach[None, :]  # (rings, sides)
    y = sin_psi[:rings, None] * reach[None, :]
    z = np.broadcast_to(sin_phi[None, :sides] * tube, x.shape)
    positions = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    normals = np.stack([cos_psi[:rings, None] * cos_phi[None, :sides],
                        sin_psi[:rings, None] * cos_phi[None, :sides],
                        np.broadcast_to(sin_phi[None, :sides], x.shape)], axis=-1).reshape(-1, 3)
    strips = []
    for i in range(sides):
        step = 1 if i < sides - 1 else -i
        strips.append([k for j in range(rings) for k in (j * sides + i, j * sides + i + step)] + [i, i + step])
    round_tube = [[j * sides + i for i in range(sides)] for j in range(rings)]
    round_axis = [[j * sides + i for j in range(rings)] for i in range(sides)]
    return (_frozen_mesh(positions, normals, strip_triangles(strips)),
            _frozen_lines(positions, normals, _line_loop_segments(round_tube + round_axis)))


@lru_cache(maxsize=32)
def _glut_cone(base: float, height: float, slices: int, stacks: int) -> tuple[Mesh, Lines]:
    b, h = _f32(base), _f32(height)
    sines, cosines = _fg_circle_table(-slices, False)
    z_step, r_step = _f32(h / stacks), _f32(b / stacks)
    length = _fg_cone_slant(b, h)
    cos_n, sin_n = np.float32(h / length), np.float32(b / length)  # (GLfloat)(height / sqrt(…))
    down = np.array([0.0, 0.0, -1.0], dtype=np.float32)
    positions = [np.zeros((1, 3), dtype=np.float32)]
    normals = [down[None, :]]
    ring_cos, ring_sin = cosines[:slices], sines[:slices]
    z, r = 0.0, b
    ring = np.stack([ring_cos * np.float32(r), ring_sin * np.float32(r), np.full(slices, z, np.float32)], axis=-1)
    positions.append(ring)
    normals.append(np.broadcast_to(down, (slices, 3)))
    side = np.stack([ring_cos * cos_n, ring_sin * cos_n, np.full(slices, sin_n, np.float32)], axis=-1)
    for _ in range(stacks + 1):
        positions.append(np.stack([ring_cos * np.float32(r), ring_sin * np.float32(r),
                                   np.full(slices, z, np.float32)], axis=-1))
        normals.append(side)
        z, r = _f32(z + z_step), _f32(r - r_step)
    strips = [[k for j in range(slices) for k in (0, j + 1)] + [0, 1]]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        strips.append([k for j in range(slices) for k in (offset + j, offset + j + slices)]
                      + [offset, offset + slices])
    all_positions, all_normals = np.concatenate(positions), np.concatenate(normals)
    generators = [[1 + i + slices, 1 + i + (stacks + 1) * slices] for i in range(slices)]
    rings = [[1 + (i + 1) * slices + j for j in range(slices)] for i in range(stacks)]
    return (_frozen_mesh(all_positions, all_normals, strip_triangles(strips)),
            _frozen_lines(all_positions, all_normals, generators + _line_loop_segments(rings)))


def _fg_cone_slant(base: float, height: float) -> float:
    """√(h² + b²) as freeglut's cone computes it: the squares and their sum in float, the root in double."""
    return math.sqrt(_f32(_f32(height * height) + _f32(base * base)))


def _check_cone_side(call: str, base: float, height: float) -> None:
    if _fg_cone_slant(_f32(base), _f32(height)) == 0.0:
        raise ValueError(f"{call}: base {base} and height {height} give a side of length 0 in float, where "
                         "freeglut's normals are 0/0 (NaN); make one of them larger")


# freeglut's cube: corners, face normals and each face's corners (CCW seen from outside)
_CUBE_CORNERS = ((0.5, 0.5, 0.5), (-0.5, 0.5, 0.5), (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5),
                 (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5), (-0.5, -0.5, -0.5))
_CUBE_FACE_NORMALS = ((0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1))
_CUBE_FACES = ((0, 1, 2, 3), (0, 3, 4, 5), (0, 5, 6, 1), (1, 6, 7, 2), (7, 4, 3, 2), (4, 7, 6, 5))


@lru_cache(maxsize=32)
def _glut_cube(size: float) -> tuple[Mesh, Lines]:
    corners = np.array(_CUBE_CORNERS, dtype=np.float32)
    positions = corners[np.array(_CUBE_FACES).reshape(-1)] * np.float32(size)
    normals = np.repeat(np.array(_CUBE_FACE_NORMALS, dtype=np.float32), 4, axis=0)
    quads = np.arange(24).reshape(6, 4)
    triangles = np.stack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]], axis=1).reshape(-1, 3)
    return (_frozen_mesh(positions, normals, triangles),
            _frozen_lines(positions, normals, _line_loop_segments(quads.tolist())))


def _fg_bernstein(divisions: int) -> tuple[np.ndarray, np.ndarray]:
    """freeglut's pregenBernstein: the cubic Bernstein weights and their derivatives at s / (n − 1), float32,
    each (n, 4), with the C's grouping of the products."""
    x = np.arange(divisions, dtype=np.float32) / np.float32(divisions - 1)
    w = np.float32(1.0) - x
    three, six = np.float32(3.0), np.float32(6.0)
    ww, xx = w * w, x * x
    basis = np.stack([w * ww, three * x * ww, three * xx * w, x * xx], axis=-1)
    slope = np.stack([np.float32(-3.0) * ww, three * ww - six * x * w, six * x * w - three * xx, three * xx],
                     axis=-1)
    return basis, slope


def _fg_teapot(size: float, divisions: int) -> tuple[np.ndarray, np.ndarray]:
    """freeglut's fghTeaset for the teapot: positions and normals (32 · divisions², 3) float32, patch-major."""
    scale, half = np.float32(size), np.float32(2.0)
    points = np.array(teapot_data.VERTICES, dtype=np.float32)[np.array(FREEGLUT_TEAPOT_PATCHES)]  # (10, 16, 3)
    nets = np.stack([points[..., 0] * scale / half,
                     (points[..., 2] - np.float32(_TEAPOT_Z_OFFSET)) * scale / half,
                     -points[..., 1] * scale / half], axis=-1).reshape(-1, 4, 4, 3)  # cp[i][j]
    basis, slope = _fg_bernstein(divisions)
    count = len(nets)
    vertex: np.ndarray = np.zeros((count, divisions, divisions, 3), dtype=np.float32)  # [patch, u, v]
    along_v: np.ndarray = np.zeros_like(vertex)  # tan1: ∂P/∂v
    along_u: np.ndarray = np.zeros_like(vertex)  # tan2: ∂P/∂u
    for i in range(4):
        row = np.zeros((count, divisions, 3), dtype=np.float32)  # vert_0[v], Σ_j B_j(v) cp[i][j]
        row_slope = np.zeros_like(row)  # vert_1[v]
        for j in range(4):
            row = row + basis[None, :, j, None] * nets[:, None, i, j]
            row_slope = row_slope + slope[None, :, j, None] * nets[:, None, i, j]
        vertex = vertex + basis[None, :, i, None, None] * row[:, None]
        along_v = along_v + basis[None, :, i, None, None] * row_slope[:, None]
        along_u = along_u + slope[None, :, i, None, None] * row[:, None]
    t1, t2 = along_v, along_u
    normal = np.stack([t1[..., 1] * t2[..., 2] - t1[..., 2] * t2[..., 1],
                       t1[..., 2] * t2[..., 0] - t1[..., 0] * t2[..., 2],
                       t1[..., 0] * t2[..., 1] - t1[..., 1] * t2[..., 0]], axis=-1)
    length = np.sqrt(normal[..., 0] * normal[..., 0] + normal[..., 1] * normal[..., 1]
                     + normal[..., 2] * normal[..., 2])
    with np.errstate(invalid="ignore", divide="ignore"):  # the lid's top row is 0/0, replaced below
        normal = normal / length[..., None]
    normal[3, 0] = (0.0, 1.0, 0.0)  # the lid's top
    normal[5, 0] = (0.0, -1.0, 0.0)  # the bottom's centre
    positions: list[np.ndarray] = []
    normals: list[np.ndarray] = []
    for p in range(count):
        for array, out in ((vertex[p], positions), (normal[p], normals)):
            x, y, z = array[..., 0], array[..., 1], array[..., 2]
            if p < _TEAPOT_ROTATED_PATCHES:  # the patch, then turned 90°, 180° and 270° about y
                copies = [array, np.stack([z, y, -x], axis=-1), np.stack([-x, y, -z], axis=-1),
                          np.stack([-z, y, x], axis=-1)]
            else:  # the patch, then mirrored in z with its rows reversed (to keep the winding)
                copies = [array, np.stack([x, y, -z], axis=-1)[::-1]]
            out.extend(copy.reshape(-1, 3) for copy in copies)
    return np.concatenate(positions), np.concatenate(normals)


@lru_cache(maxsize=8)
def _glut_teapot_solid(size: float) -> Mesh:
    n = GLUT_SOLID_TEAPOT_DIVISIONS
    positions, normals = _fg_teapot(size, n)
    r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (r * n + c).reshape(-1)
    cell = np.stack([np.stack([a, a + n, a + n + 1], axis=-1), np.stack([a, a + n + 1, a + 1], axis=-1)], axis=1)
    patches = np.arange(len(positions) // (n * n))[:, None, None] * (n * n)
    return _frozen_mesh(positions, normals, (cell.reshape(-1, 3)[None] + patches).reshape(-1, 3))


@lru_cache(maxsize=8)
def _glut_teapot_wire(size: float) -> Lines:
    n = GLUT_WIRE_TEAPOT_DIVISIONS
    positions, normals = _fg_teapot(size, n)
    grid = np.arange(len(positions)).reshape(-1, n, n)  # [patch, row, column]
    columns = grid.transpose(0, 2, 1).reshape(-1, n)  # for each patch, each column c: rows 0 … n − 1
    rows = grid.reshape(-1, n)
    return _frozen_lines(positions, normals, _line_strip_segments(np.concatenate([columns, rows]).tolist()))


@lru_cache(maxsize=32)
def _glu_sphere(radius: float, slices: int, stacks: int) -> Mesh:
    # cache 1a/2a: azimuth; 1b: radius · (sin, cos) of the polar angle; 2b: (sin, cos) of the polar angle
    sin_a, cos_a = [], []
    for i in range(slices):
        angle = _f32(2 * math.pi * i / slices)
        sin_a.append(_f32(math.sin(angle)))
        cos_a.append(_f32(math.cos(angle)))
    sin_a.append(sin_a[0])
    cos_a.append(cos_a[0])
    sin_b, cos_b, r_sin_b, r_cos_b = [], [], [], []
    for j in range(stacks + 1):
        angle = _f32(math.pi * j / stacks)
        sin_b.append(_f32(math.sin(angle)))
        cos_b.append(_f32(math.cos(angle)))
        r_sin_b.append(_f32(radius * math.sin(angle)))
        r_cos_b.append(_f32(radius * math.cos(angle)))
    r_sin_b[0] = r_sin_b[stacks] = 0.0  # "make sure it comes to a point"
    stream = _VertexStream()

    def ring(i: int, ring_radius: float, z: float, normal_sin: float, normal_cos: float) -> None:
        stream.normal(_f32(sin_a[i] * normal_sin), _f32(cos_a[i] * normal_sin), normal_cos)
        stream.vertex(_f32(ring_radius * sin_a[i]), _f32(ring_radius * cos_a[i]), z)

    stream.normal(_f32(sin_a[0] * sin_b[0]), _f32(cos_a[0] * sin_b[0]), cos_b[0])
    stream.begin("fan")
    stream.vertex(0.0, 0.0, _f32(radius))
    for i in range(slices, -1, -1):
        ring(i, r_sin_b[1], r_cos_b[1], sin_b[1], cos_b[1])
    # GLU indexes the azimuth cache with `stacks` here; past `slices` it reads memory it never set
    pole_sin, pole_cos = (sin_a[stacks], cos_a[stacks]) if stacks <= slices else (0.0, 0.0)
    stream.normal(_f32(pole_sin * sin_b[stacks]), _f32(pole_cos * sin_b[stacks]), cos_b[stacks])
    stream.begin("fan")
    stream.vertex(0.0, 0.0, _f32(-radius))
    for i in range(slices + 1):
        ring(i, r_sin_b[stacks - 1], r_cos_b[stacks - 1], sin_b[stacks - 1], cos_b[stacks - 1])
    for j in range(1, stacks - 1):
        stream.begin("quad_strip")
        for i in range(slices + 1):
            ring(i, r_sin_b[j + 1], r_cos_b[j + 1], sin_b[j + 1], cos_b[j + 1])
            ring(i, r_sin_b[j], r_cos_b[j], sin_b[j], cos_b[j])
    return stream.mesh()


@lru_cache(maxsize=32)
def _glu_cylinder(base: float, top: float, height: float, slices: int, stacks: int) -> Mesh:
    delta = _f32(base - top)  # GLfloat deltaRadius
    length = _f32(math.sqrt(_f32(delta * delta) + height * height))
    z_normal = _f32(delta / length)
    xy_ratio = _f32(height / length)
    sines, cosines, normal_sin, normal_cos = [], [], [], []
    for i in range(slices):
        angle = _f32(2 * math.pi * i / slices)
        sines.append(_f32(math.sin(angle)))
        cosines.append(_f32(math.cos(angle)))
        normal_sin.append(_f32(xy_ratio * math.sin(angle)))
        normal_cos.append(_f32(xy_ratio * math.cos(angle)))
    for cache in (sines, cosines, normal_sin, normal_cos):
        cache.append(cache[0])
    sin_i, cos_i = np.array(sines, dtype=np.float32), np.array(cosines, dtype=np.float32)
    normals = np.stack([normal_sin, normal_cos, [z_normal] * (slices + 1)], axis=-1).astype(np.float32)
    positions = []
    for j in range(stacks):
        pair = []
        for k in (j, j + 1):
            z = _f32(k * height / stacks)
            r = np.float32(_f32(base - _f32(delta * _f32(_f32(k) / stacks))))
            pair.append(np.stack([r * sin_i, r * cos_i, np.full(slices + 1, z, np.float32)], axis=-1))
        positions.append(np.stack(pair, axis=1).reshape(-1, 3))  # (ring j, ring j + 1) at each i
    vertices_per_strip = 2 * (slices + 1)
    triangles = np.concatenate([quad_strip_triangles(vertices_per_strip) + j * vertices_per_strip
                                for j in range(stacks)])
    # both vertices of a pair get the normal sent before them
    return _frozen_mesh(np.concatenate(positions), np.tile(np.repeat(normals, 2, axis=0), (stacks, 1)), triangles)


@lru_cache(maxsize=32)
def _glu_disk(inner: float, outer: float, slices: int, loops: int) -> Mesh:
    delta = _f32(outer - inner)
    sweep = math.pi * 360.0 / 180.0  # (PI · sweepAngle) / 180, gluDisk's sweep of 360°
    sines, cosines = [], []
    for i in range(slices + 1):
        angle = _f32(0.0 + sweep * i / slices)
        sines.append(_f32(math.sin(angle)))
        cosines.append(_f32(math.cos(angle)))
    sines[slices], cosines[slices] = sines[0], cosines[0]
    sin_i, cos_i = np.array(sines, dtype=np.float32), np.array(cosines, dtype=np.float32)

    def loop_radius(k: int) -> np.float32:
        return np.float32(_f32(outer - _f32(delta * _f32(_f32(k) / loops))))

    def ring(radius: np.float32) -> np.ndarray:
        return np.stack([radius * sin_i, radius * cos_i, np.zeros(slices + 1, np.float32)], axis=-1)

    positions, triangles, first = [], [], 0
    strips = loops
    if inner == 0.0:
        strips = loops - 1
        fan = np.concatenate([np.zeros((1, 3), np.float32), ring(loop_radius(loops - 1))[::-1]])
        positions.append(fan)
        triangles.append(fan_triangles(len(fan)))
        first = len(fan)
    for j in range(strips):
        positions.append(np.stack([ring(loop_radius(j)), ring(loop_radius(j + 1))], axis=1).reshape(-1, 3))
        triangles.append(quad_strip_triangles(2 * (slices + 1)) + first)
        first += 2 * (slices + 1)
    all_positions = np.concatenate(positions)
    normals = np.broadcast_to(np.array([0.0, 0.0, 1.0], dtype=np.float32), all_positions.shape)
    return _frozen_mesh(all_positions, normals, np.concatenate(triangles))


class _VertexStream:
    """What GL receives from immediate mode: each glVertex3f with the current normal, and each glBegin's
    primitive, assembled into triangles as GL does."""

    def __init__(self) -> None:
        self.positions: list[tuple[float, float, float]] = []
        self.normals: list[tuple[float, float, float]] = []
        self.primitives: list[tuple[str, int]] = []  # (mode, first vertex)
        self.current_normal = (0.0, 0.0, 1.0)  # GL's initial current normal

    def normal(self, x: float, y: float, z: float) -> None:
        self.current_normal = (x, y, z)

    def vertex(self, x: float, y: float, z: float) -> None:
        self.positions.append((x, y, z))
        self.normals.append(self.current_normal)

    def begin(self, mode: str) -> None:
        self.primitives.append((mode, len(self.positions)))

    def mesh(self) -> Mesh:
        ends = [first for _, first in self.primitives[1:]] + [len(self.positions)]
        triangles = []
        for (mode, first), end in zip(self.primitives, ends, strict=True):
            assemble = fan_triangles if mode == "fan" else quad_strip_triangles
            triangles.append(assemble(end - first) + first)
        return _frozen_mesh(np.array(self.positions, dtype=np.float32), np.array(self.normals, dtype=np.float32),
                            np.concatenate(triangles))


# ---- primitive assembly (see the table at the top) ----

def strip_triangles(strips: Sequence[Sequence[int]]) -> np.ndarray:
    """The triangles of GL_TRIANGLE_STRIPs given as vertex-index lists: (T, 3) int64."""
    triangles = []
    for strip in strips:
        s = np.asarray(strip, dtype=np.int64)
        i = np.arange(len(s) - 2)
        odd = i % 2 == 1
        triangles.append(np.stack([np.where(odd, s[i + 1], s[i]), np.where(odd, s[i], s[i + 1]), s[i + 2]], axis=-1))
    return np.concatenate(triangles)


def fan_triangles(count: int) -> np.ndarray:
    """The triangles of a GL_TRIANGLE_FAN of `count` vertices 0 … count − 1: (count − 2, 3) int64."""
    i = np.arange(count - 2)
    return np.stack([np.zeros_like(i), i + 1, i + 2], axis=-1)


def quad_strip_triangles(count: int) -> np.ndarray:
    """The triangles of a GL_QUAD_STRIP of `count` vertices 0 … count − 1, as Mesa splits it: (count − 2, 3)."""
    v = np.arange(0, count - 3, 2)
    return np.stack([np.stack([v + 2, v, v + 3], axis=-1), np.stack([v, v + 1, v + 3], axis=-1)],
                    axis=1).reshape(-1, 3)


def _line_strip_segments(strips: Sequence[Sequence[int]]) -> list[list[int]]:
    return [[strip[k], strip[k + 1]] for strip in strips for k in range(len(strip) - 1)]


def _line_loop_segments(loops: Sequence[Sequence[int]]) -> list[list[int]]:
    """GL_LINE_LOOPs: a strip closed by (last, first); a loop of one vertex draws nothing."""
    return [segment for loop in loops if len(loop) > 1
            for segment in _line_strip_segments([[*loop, loop[0]]])]


def _frozen(array: np.ndarray, dtype: type[np.generic]) -> np.ndarray:
    result = np.ascontiguousarray(array, dtype=dtype)
    result.flags.writeable = False
    return result


def _frozen_mesh(positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> Mesh:
    """A Mesh of these exact values (no renormalising: the normals are the library's), read-only."""
    return Mesh(_frozen(positions, np.float32), _frozen(normals, np.float32), _frozen(indices, np.uint32))


def _frozen_lines(positions: np.ndarray, normals: np.ndarray, segments: Sequence[Sequence[int]]) -> Lines:
    indices = np.array(segments, dtype=np.uint32).reshape(-1, 2)
    return Lines(_frozen(positions, np.float32), _frozen(normals, np.float32), _frozen(indices, np.uint32))


def _checked(call: str, *values: object) -> tuple[float | int, ...]:
    """`values` checked against SHAPE_PARAMETERS[call], as Python floats and ints (the cache's keys)."""
    checked: list[float | int] = []
    for (name, kind, _default, low, high), value in zip(SHAPE_PARAMETERS[call], values, strict=True):
        if kind == "int":
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise ValueError(f"{call}: {name} must be an integer from {low} to {high}, got {value!r}")
            number: float | int = int(value)
        else:
            if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
                raise ValueError(f"{call}: {name} must be a number from {low} to {high}, got {value!r}")
            number = float(value)
            if not math.isfinite(number):
                raise ValueError(f"{call}: {name} {value!r} is not a finite number; use {low} to {high}")
        if not low <= number <= high:
            reasons = _BELOW_REASONS if number < low else _ABOVE_REASONS
            raise ValueError(f"{call}: {name} {value!r} is not allowed; use {low} to {high}"
                             f"{reasons.get((call.replace('Wire', 'Solid'), name), '')}")
        checked.append(number)
    return tuple(checked)


_GLUT_DRAWS_NOTHING = " (freeglut draws nothing below that)"
_GLUT_WRAPS = " (freeglut's 16-bit indices would wrap beyond that)"
_GLU_DRAWS_NOTHING = " (GLU reports GLU_INVALID_VALUE and draws nothing below that)"
_GLU_CLAMPS = " (GLU draws 239 for anything larger)"
_BELOW_REASONS = {
    **{("glutSolidSphere", name): _GLUT_DRAWS_NOTHING for name in ("slices", "stacks")},
    **{("glutSolidTorus", name): _GLUT_DRAWS_NOTHING for name in ("sides", "rings")},
    **{("glutSolidCone", name): _GLUT_DRAWS_NOTHING for name in ("slices", "stacks")},
    ("glutSolidTeapot", "size"): " (at 0 freeglut's normals are 0/0, below it the teapot is turned inside out)",
    **{("gluSphere", name): _GLU_DRAWS_NOTHING for name in ("radius", "slices", "stacks")},
    **{("gluCylinder", name): _GLU_DRAWS_NOTHING for name in ("base", "top", "height", "slices", "stacks")},
    **{("gluDisk", name): _GLU_DRAWS_NOTHING for name in ("inner", "outer", "slices", "loops")},
}
_ABOVE_REASONS = {
    **{("glutSolidSphere", name): _GLUT_WRAPS for name in ("slices", "stacks")},
    **{("glutSolidTorus", name): _GLUT_WRAPS for name in ("sides", "rings")},
    **{("glutSolidCone", name): _GLUT_WRAPS for name in ("slices", "stacks")},
    **{(call, "slices"): _GLU_CLAMPS for call in ("gluSphere", "gluCylinder", "gluDisk")},
    ("gluSphere", "stacks"): _GLU_CLAMPS,
}


SOLIDS: dict[str, Callable[..., Mesh]] = {
    "glutSolidSphere": glut_solid_sphere, "glutSolidTorus": glut_solid_torus, "glutSolidCone": glut_solid_cone,
    "glutSolidCube": glut_solid_cube, "glutSolidTeapot": glut_solid_teapot,
    "gluSphere": glu_sphere, "gluCylinder": glu_cylinder, "gluDisk": glu_disk,
}
WIRES: dict[str, Callable[..., Lines]] = {
    "glutWireSphere": glut_wire_sphere, "glutWireTorus": glut_wire_torus, "glutWireCone": glut_wire_cone,
    "glutWireCube": glut_wire_cube, "glutWireTeapot": glut_wire_teapot,
}


def shape_mesh(call: str, *values: float) -> Mesh | Lines:
    """The mesh of `call` with its arguments in order (the integers may come as floats, as a scene holds them)."""
    arguments = [int(value) if kind == "int" else float(value)
                 for (_name, kind, *_rest), value in zip(SHAPE_PARAMETERS[call], values, strict=True)]
    return SOLIDS[call](*arguments) if call in SOLIDS else WIRES[call](*arguments)
