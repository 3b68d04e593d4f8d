"""The scene: every piece of OpenGL 1.x/2.1 lighting state, with GL's defaults and legal ranges.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it). The scene is the
single source of truth: the panel edits it in place, the renderer reads it, presets serialise it.
References are to the GL 2.1 specification (§2.14.1, Tables 2.10, 6.12, 6.13).
"""

from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass, field
from typing import Generic, Literal, TypeVar, overload

from app.core.i18n import N_, _, lesson_text

MAX_LIGHTS = 8  # GL_MAX_LIGHTS on Mesa; the minimum GL 2.1 §2.14.1 allows

SHININESS_RANGE = (0.0, 128.0)  # GL_SHININESS s_rm, Table 2.10
SPOT_EXPONENT_RANGE = (0.0, 128.0)  # GL_SPOT_EXPONENT s_rli
SPOT_CUTOFF_MAX_CONE = 90.0  # GL_SPOT_CUTOFF c_rli: [0, 90] or exactly 180
SPOT_CUTOFF_NONE = 180.0  # "not a spotlight": spot_i = 1
TESSELLATION_RANGE = (4, 256)

ColorControl = Literal["single_color", "separate_specular_color"]
Space = Literal["eye", "world"]
ObjectKind = Literal["sphere", "teapot", "torus", "cube", "plane"]  # the app's own shapes
ProjectionKind = Literal["perspective", "frustum", "ortho", "matrix"]
StepCall = Literal["translate", "rotate", "scale", "matrix"]
Shading = Literal["flat", "per_vertex", "per_fragment"]
ColorMaterialFace = Literal["front", "back", "front_and_back"]
ColorMaterialMode = Literal["emission", "ambient", "diffuse", "specular", "ambient_and_diffuse"]
VertexColorPattern = Literal["single", "gradient", "checker", "mesh"]
NormalRule = Literal["none", "rescale_normal", "normalize"]
FrontFace = Literal["ccw", "cw"]
CullFace = Literal["none", "back", "front"]

COLOR_CONTROLS: tuple[ColorControl, ...] = ("single_color", "separate_specular_color")
SPACES: tuple[Space, ...] = ("eye", "world")
OBJECTS: tuple[ObjectKind, ...] = ("sphere", "teapot", "torus", "cube", "plane")
PROJECTIONS: tuple[ProjectionKind, ...] = ("perspective", "frustum", "ortho", "matrix")
STEP_CALLS: tuple[StepCall, ...] = ("translate", "rotate", "scale", "matrix")
STEP_LENGTHS: dict[StepCall, int] = {"translate": 3, "rotate": 4, "scale": 3, "matrix": 16}
MAX_OBJECTS = 64  # a scene's objects: material.c's 12 spheres and teapots.c's 24 teapots with room to spare
MAX_STEPS = 32  # glTranslate/glRotate/glScale/glMultMatrix calls of one object's modelview part
SHADINGS: tuple[Shading, ...] = ("flat", "per_vertex", "per_fragment")
COLOR_MATERIAL_FACES: tuple[ColorMaterialFace, ...] = ("front", "back", "front_and_back")
COLOR_MATERIAL_MODES: tuple[ColorMaterialMode, ...] = (
    "emission", "ambient", "diffuse", "specular", "ambient_and_diffuse",
)
VERTEX_COLOR_PATTERNS: tuple[VertexColorPattern, ...] = ("single", "gradient", "checker", "mesh")
MESH_COLORS: VertexColorPattern = "mesh"  # the mesh file's own colours: a mesh-file shape only
NORMAL_RULES: tuple[NormalRule, ...] = ("none", "rescale_normal", "normalize")
FRONT_FACES: tuple[FrontFace, ...] = ("ccw", "cw")
CULL_FACES: tuple[CullFace, ...] = ("none", "back", "front")
SCALE_RANGE = (0.01, 100.0)  # |scale| per axis: glScale(0) makes the modelview singular (its normals undefined),
#   and far outside this range an unnormalised normal's (n⊙ĥ_i)^s_rm overflows GL's 32-bit floats
# Flat shading colours a whole triangle with one vertex's lit colours: for independent triangles (GL_TRIANGLES)
# triangle i takes vertex 3i, its last (GL 2.1 §2.14.7; GL 3.2's GL_LAST_VERTEX_CONVENTION, the default).
PROVOKING_VERTEX = 2  # of a triangle's three vertices, in index-buffer order
TERM_NAMES: tuple[str, ...] = (
    "emission", "global_ambient", "ambient", "diffuse", "specular", "attenuation", "spot",
)


@dataclass
class Material:
    """glMaterial state of one face. Colours are RGBA and may be any finite real (never clamped)."""

    emission: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])  # e_cm
    ambient: list[float] = field(default_factory=lambda: [0.2, 0.2, 0.2, 1.0])  # a_cm
    diffuse: list[float] = field(default_factory=lambda: [0.8, 0.8, 0.8, 1.0])  # d_cm; its alpha is the lit alpha
    specular: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])  # s_cm, a colour
    shininess: float = 0.0  # s_rm, a scalar exponent in [0, 128]


@dataclass
class Materials:
    """Front and back material; independent, with the same GL defaults."""

    front: Material = field(default_factory=Material)
    back: Material = field(default_factory=Material)


@dataclass
class LightModel:
    """glLightModel state."""

    ambient: list[float] = field(default_factory=lambda: [0.2, 0.2, 0.2, 1.0])  # a_cs
    local_viewer: bool = False  # v_bs: viewer at (0,0,0) instead of (0,0,∞)
    two_side: bool = False  # t_bs: back faces use the back material and −n
    color_control: ColorControl = "single_color"  # c_es


@dataclass
class Light:
    """glLight state of one light. Defaults are those of GL_LIGHT1..7; see default_light(0)."""

    enabled: bool = False
    space: Space = "eye"  # "eye": given in eye coordinates (a headlight); "world": moved by the view matrix
    position: list[float] = field(default_factory=lambda: [0.0, 0.0, 1.0, 0.0])  # P_pli, w = 0: directional
    ambient: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])  # a_cli
    diffuse: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])  # d_cli
    specular: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])  # s_cli
    spot_direction: list[float] = field(default_factory=lambda: [0.0, 0.0, -1.0])  # s_dli, used normalised
    spot_exponent: float = 0.0  # s_rli, an exponent in [0, 128]
    spot_cutoff: float = SPOT_CUTOFF_NONE  # c_rli, half-angle in degrees: [0, 90] or 180
    constant_attenuation: float = 1.0  # k_0i
    linear_attenuation: float = 0.0  # k_1i
    quadratic_attenuation: float = 0.0  # k_2i

    @property
    def is_directional(self) -> bool:
        return self.position[3] == 0.0

    @property
    def is_spot(self) -> bool:
        return self.spot_cutoff != SPOT_CUTOFF_NONE

    @property
    def kind(self) -> str:
        """In GL's words: "directional" (w = 0) or "positional", with " spot" when c_rli ≠ 180."""
        kind = "directional" if self.is_directional else "positional"
        return f"{kind} spot" if self.is_spot else kind


def default_light(index: int) -> Light:
    """GL's initial state of GL_LIGHT<index>: light 0 has white diffuse and specular, the others black."""
    if not 0 <= index < MAX_LIGHTS:
        raise IndexError(f"light index {index} is outside 0..{MAX_LIGHTS - 1}")
    light = Light()
    if index == 0:
        light.diffuse = [1.0, 1.0, 1.0, 1.0]
        light.specular = [1.0, 1.0, 1.0, 1.0]
    return light


@dataclass
class Terms:
    """Term switches. False removes a term; attenuation/spot False set att_i = 1 / spot_i = 1."""

    emission: bool = True
    global_ambient: bool = True
    ambient: bool = True
    diffuse: bool = True
    specular: bool = True
    attenuation: bool = True
    spot: bool = True


@dataclass
class View:
    """How the scene is drawn (each object's shape is its own: SceneObject.shape)."""

    # "flat": glShadeModel(GL_FLAT), one colour per triangle; "per_vertex": Gouraud, GL's default (GL_SMOOTH);
    # "per_fragment": the same equation at every pixel, which GL 1.x/2.1 does not draw
    shading: Shading = "per_fragment"
    background: list[float] = field(default_factory=lambda: [0.1, 0.1, 0.1])  # RGB, no gamma


@dataclass
class Camera:
    """The view and projection, with the numbers a program gives them. World space is right-handed, y up.

    The view: gluLookAt(eye, target, up), or `view_matrix` (16 numbers column by column, as glLoadMatrix takes
    them) where it is set. The projection: gluPerspective(fov_y_deg, the picture's width/height, near, far),
    glFrustum(left, right, bottom, top, near, far), glOrtho(left, right, bottom, top, near, far), or
    glLoadMatrix(projection_matrix) ("matrix": 16 numbers column by column, any invertible matrix a program put
    on GL_PROJECTION, such as a gluLookAt or gluPickMatrix there). `viewport` (width, height) in pixels, where
    set, is the picture's size (a program's window); without it the picture takes the size it is drawn at. A
    preset keeps the numbers of its own projection only.
    """

    eye: list[float] = field(default_factory=lambda: [0.0, 0.0, 5.0])
    target: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    up: list[float] = field(default_factory=lambda: [0.0, 1.0, 0.0])
    fov_y_deg: float = 45.0
    near: float = 0.1
    far: float = 100.0
    projection: ProjectionKind = "perspective"
    left: float = -1.0  # frustum and ortho: the near plane's edges (glFrustum, glOrtho)
    right: float = 1.0
    bottom: float = -1.0
    top: float = 1.0
    view_matrix: list[float] | None = None
    viewport: list[int] | None = None
    projection_matrix: list[float] | None = None  # "matrix": 16 numbers column by column (glLoadMatrix)


@dataclass
class ColorMaterial:
    """glColorMaterial(face, mode) and GL_COLOR_MATERIAL (GL 2.1 §2.14.3): while enabled, the chosen material
    colour(s) of the chosen face(s) are the vertex's current colour (glColor). GL's defaults: off,
    GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE."""

    enabled: bool = False
    face: ColorMaterialFace = "front_and_back"
    mode: ColorMaterialMode = "ambient_and_diffuse"  # a_cm and d_cm; GL_SHININESS cannot be tracked


@dataclass
class VertexColor:
    """The current colour glColor of each vertex (RGBA, any finite real). With lighting on it shows only through
    ColorMaterial. "single": `color` everywhere (GL's initial current colour is (1, 1, 1, 1)); "gradient": from
    `color` at the mesh's smallest object-space x to `second_color` at its largest, linear in x; "checker":
    `color` and `second_color` alternating over object-space cubes of side CHECKER_CELL; "mesh" (MESH_COLORS, a
    mesh file's shape only): the mesh file's own colour of each vertex (`v x y z r g b`), alpha 1, as a program
    sends it with glColor3f before each glVertex (white, GL's initial current colour, for a vertex the file gives
    no colour); `color` and `second_color` are then unused."""

    pattern: VertexColorPattern = "single"
    color: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0, 1.0])
    second_color: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])


CHECKER_CELL = 0.5  # object-space side of the checker's cubes


@dataclass
class Transform:
    """The object's model matrix: its `steps` (glTranslate, glRotate, glScale, glMultMatrix as a program calls
    them), then glRotate(rotation_deg, rotation_axis) and glScale(scale), after the view (and after the lights are
    placed), so M = View · steps · R · S; and what GL does to the normals it transforms by
    (M⁻¹)ᵀ (GL 2.1 §2.11.3). Lighting Lab's default is GL_NORMALIZE on, unlike GL's initial state (both off):
    presets before format version 3 were all lit with normalised normals, as teapots.c lights its teapots."""

    # The calls before the rotation and scale, in the order a program writes them: M = View · steps · R · S
    steps: list[Step] = field(default_factory=list)
    scale: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])  # per object axis; may be negative
    rotation_axis: list[float] = field(default_factory=lambda: [0.0, 1.0, 0.0])  # object space, not all 0
    rotation_deg: float = 0.0  # about rotation_axis, counter-clockwise looking down the axis (glRotate)
    normals: NormalRule = "normalize"  # "none", "rescale_normal" (GL_RESCALE_NORMAL), "normalize" (GL_NORMALIZE)

    @property
    def is_identity(self) -> bool:
        return not self.steps and self.scale == [1.0, 1.0, 1.0] and self.rotation_deg == 0.0


@dataclass
class Faces:
    """glFrontFace and face culling (GL 2.1 §2.14.7, §3.5.1): which winding is front, and which faces are not
    drawn. GL's defaults: GL_CCW, culling off."""

    front_face: FrontFace = "ccw"
    cull_face: CullFace = "none"  # "back"/"front": glEnable(GL_CULL_FACE) with glCullFace(GL_BACK/GL_FRONT)


@dataclass
class Step:
    """One call of an object's modelview part, as a program writes it (GL 2.1 §2.11.2): glTranslate(x, y, z),
    glRotate(angle, x, y, z), glScale(x, y, z) or glMultMatrix(m) with m's 16 numbers column by column, as GL
    takes them."""

    call: StepCall = "translate"
    values: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])


@dataclass(frozen=True)
class ShapeParameter:
    """One argument of a GLUT or GLU shape call: its name (the C parameter's, in snake case), whether it is a
    GLint, the value the Red Book programs give it, and the range Lighting Lab takes (a size or radius > 0 where 0
    draws nothing; counts within what the library draws: GLUT_MAX_DIVISIONS, GLU_MAX_SLICES, GLU_MAX_STACKS)."""

    name: str
    integer: bool
    default: float
    low: float
    high: float
    above_low: bool = False  # the value must be > low, not ≥ low


def _size(name: str, default: float) -> ShapeParameter:
    return ShapeParameter(name, False, default, 0.0, 100.0, above_low=True)


def _radius(name: str, default: float) -> ShapeParameter:
    """A GLU radius that may be 0: gluCylinder's base or top (a cone), gluDisk's inner (a full disk)."""
    return ShapeParameter(name, False, default, 0.0, 100.0)


def _count(name: str, default: int, low: int, high: int) -> ShapeParameter:
    return ShapeParameter(name, True, default, low, high)


GLUT_MAX_DIVISIONS = 250  # freeglut indexes with GLushort: 250 × 250 keeps a shape under 65 536 vertices
GLU_MAX_SLICES = 239  # GLU draws any larger slices (a sphere's stacks too) as 239
GLU_MAX_STACKS = 1000  # gluCylinder's stacks and gluDisk's loops
_SPHERE = (_size("radius", 1.0), _count("slices", 20, 1, GLUT_MAX_DIVISIONS),
           _count("stacks", 16, 2, GLUT_MAX_DIVISIONS))
_TORUS = (_size("inner_radius", 0.275), _size("outer_radius", 0.85), _count("sides", 15, 2, GLUT_MAX_DIVISIONS),
          _count("rings", 15, 2, GLUT_MAX_DIVISIONS))
_CONE = (_size("base", 1.0), _size("height", 2.0), _count("slices", 15, 1, GLUT_MAX_DIVISIONS),
         _count("stacks", 15, 1, GLUT_MAX_DIVISIONS))
# The shapes of GLUT (freeglut 3) and GLU, by the name of the call that draws them; an object drawn by one of
# them has that call's own object space, orientation and winding (app/core/gl_shapes.py). The defaults are the
# Red Book programs' calls (light.c's sphere, scene.c's torus and cone, quadric.c's GLU shapes); each range
# lies inside what the library takes (gl_shapes.SHAPE_PARAMETERS), without the sizes of 0 that draw nothing.
SHAPE_CALLS: dict[str, tuple[ShapeParameter, ...]] = {
    "glutSolidSphere": _SPHERE,
    "glutSolidTorus": _TORUS,
    "glutSolidCone": _CONE,
    "glutSolidCube": (_size("size", 1.0),),
    "glutSolidTeapot": (ShapeParameter("size", False, 1.0, 0.001, 100.0),),
    "glutWireSphere": _SPHERE,
    "glutWireTorus": _TORUS,
    "glutWireCone": _CONE,
    "glutWireCube": (_size("size", 1.0),),
    "glutWireTeapot": (ShapeParameter("size", False, 1.0, 0.001, 100.0),),
    "gluSphere": (_size("radius", 0.75), _count("slices", 15, 2, GLU_MAX_SLICES),
                  _count("stacks", 10, 1, GLU_MAX_SLICES)),
    "gluCylinder": (_radius("base", 0.5), _radius("top", 0.3), _size("height", 1.0),
                    _count("slices", 15, 2, GLU_MAX_SLICES), _count("stacks", 5, 1, GLU_MAX_STACKS)),
    "gluDisk": (_radius("inner", 0.25), ShapeParameter("outer", False, 1.0, 0.001, 100.0),
                _count("slices", 20, 2, GLU_MAX_SLICES), _count("loops", 4, 1, GLU_MAX_STACKS)),
}
MESH_FILE = "mesh_file"  # a shape read from a Wavefront OBJ file (with its MTL)
SHAPE_KINDS: tuple[str, ...] = (*OBJECTS, *SHAPE_CALLS, MESH_FILE)
# The app's own shapes as the UI names them (translated where shown)
OBJECT_NAMES: dict[str, str] = {"sphere": N_("sphere"), "teapot": N_("teapot"), "torus": N_("torus"),
                                "cube": N_("cube"), "plane": N_("plane")}
STEP_CALL_NAMES: dict[str, str] = {"translate": "glTranslate", "rotate": "glRotate", "scale": "glScale",
                                   "matrix": "glMultMatrix"}


@dataclass
class Shape:
    """What an object draws: one of the app's shapes (OBJECTS, fitted into the unit sphere, at `tessellation`),
    a GLUT or GLU call (SHAPE_CALLS) with its arguments, or a mesh file's part."""

    kind: str = "sphere"
    tessellation: int = 64  # the app's shapes only; see geometry.build_mesh
    parameters: dict[str, float] = field(default_factory=dict)  # a call's arguments by name, every one present
    path: str = ""  # mesh_file: the OBJ file, relative to the preset's folder ('/' between folders)
    part: str = ""  # mesh_file: the MTL material whose faces are drawn ("": the faces before any usemtl)

    @property
    def is_wire(self) -> bool:
        """Drawn as lines, as glutWire* draws: only unlit objects may be (SceneObject.lighting False)."""
        return self.kind.startswith("glutWire")

    @property
    def call(self) -> str:
        """The shape as the C call that draws it: "glutSolidTorus(0.275, 0.85, 15, 15)"; "" for the app's shapes
        and mesh files."""
        if self.kind not in SHAPE_CALLS:
            return ""
        values = [_number_text(self.parameters[p.name]) for p in SHAPE_CALLS[self.kind]]
        quadric = [] if self.kind.startswith("glut") else ["quadric"]
        return f"{self.kind}({', '.join(quadric + values)})"


def shape_call(kind: str, **arguments: float) -> Shape:
    """The Shape of GLUT or GLU call `kind` with `arguments` by name; the others take SHAPE_CALLS' defaults."""
    parameters = {p.name: float(arguments.pop(p.name, p.default)) for p in SHAPE_CALLS[kind]}
    if arguments:
        raise TypeError(f"{kind} takes no {', '.join(arguments)}")
    return Shape(kind=kind, parameters=parameters)


@dataclass
class SceneObject:
    """One object of the scene and its own GL state: what it draws, its material, ColorMaterial and vertex
    colours, its modelview part, its faces, and whether GL_LIGHTING is on while it is drawn (off: it has the
    current colour of each vertex, as GL draws it unlit)."""

    name: str = ""
    shape: Shape = field(default_factory=Shape)
    material: Materials = field(default_factory=Materials)
    color_material: ColorMaterial = field(default_factory=ColorMaterial)
    vertex_color: VertexColor = field(default_factory=VertexColor)
    transform: Transform = field(default_factory=Transform)
    faces: Faces = field(default_factory=Faces)
    lighting: bool = True


def shape_text(shape: Shape) -> str:
    """What draws an object, as the object list and the Probe name it: the app's shape (translated), the GLUT or
    GLU call with its numbers, or the mesh file (and its MTL material)."""
    if shape.kind in OBJECT_NAMES:
        return _(OBJECT_NAMES[shape.kind])
    if shape.kind == MESH_FILE:
        return f"{shape.path} ({shape.part})" if shape.part else shape.path
    return shape.call


def object_title(item: SceneObject, index: int) -> str:
    """How the views name an object: its index in Scene.objects, and its name (a shipped lesson's translated) or
    what draws it; "(unlit)" where GL_LIGHTING is off for it."""
    unlit = "" if item.lighting else "  " + _("(unlit)")
    return f"{index}  {lesson_text(item.name) if item.name else shape_text(item.shape)}{unlit}"


def step_text(step: Step) -> str:
    """One modelview call as a program writes it: "glTranslate(0.75, 0, -1)", "glMultMatrix(m)"."""
    if step.call == "matrix":
        return "glMultMatrix(m)"
    return f"{STEP_CALL_NAMES[step.call]}({', '.join(_number_text(v) for v in step.values)})"


def transform_calls(transform: Transform) -> list[str]:
    """The object's modelview calls after the view, in program order: its steps, then glRotate and glScale where
    they are not the identity (M = View · steps · R · S)."""
    calls = [step_text(step) for step in transform.steps]
    if transform.rotation_deg != 0.0:
        calls.append(step_text(Step("rotate", [transform.rotation_deg, *transform.rotation_axis])))
    if transform.scale != [1.0, 1.0, 1.0]:
        calls.append(step_text(Step("scale", list(transform.scale))))
    return calls


def _default_lights() -> list[Light]:
    return [default_light(i) for i in range(MAX_LIGHTS)]


def _one_object() -> list[SceneObject]:
    return [SceneObject()]


_Field = TypeVar("_Field")


class _FirstObjects(Generic[_Field]):
    """A field of SceneObject read and written through the Scene: objects[0]'s (scene.material is
    scene.objects[0].material). Not a dataclass field of the scene: its class attribute has no annotation."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    @overload
    def __get__(self, scene: None, owner: type | None = None) -> _FirstObjects[_Field]: ...

    @overload
    def __get__(self, scene: Scene, owner: type | None = None) -> _Field: ...

    def __get__(self, scene: Scene | None, owner: type | None = None) -> _Field | _FirstObjects[_Field]:
        if scene is None:
            return self
        value: _Field = getattr(scene.objects[0], self.name)
        return value

    def __set__(self, scene: Scene, value: _Field) -> None:
        setattr(scene.objects[0], self.name, value)


@dataclass
class Scene:
    """The whole scene. `lights` always holds exactly MAX_LIGHTS entries; entry i is GL_LIGHTi. `objects` holds
    1 to MAX_OBJECTS objects, drawn in order, each with its own state; the lights, the light model, the terms,
    the shading and the camera are the scene's.

    scene.material, .color_material, .vertex_color, .transform, .faces and .shape are objects[0]'s: the state of
    a scene of one object, as preset versions 1–3 hold it. Every function of one object reads it there, and is
    called with `scene.solo(i)` for object i of a larger scene.
    """

    name: str = ""
    notes: str = ""
    light_model: LightModel = field(default_factory=LightModel)
    lights: list[Light] = field(default_factory=_default_lights)
    terms: Terms = field(default_factory=Terms)
    view: View = field(default_factory=View)
    camera: Camera = field(default_factory=Camera)
    objects: list[SceneObject] = field(default_factory=_one_object)
    # The folder the scene's preset is in, where its mesh files' paths start ("" for a scene of no file: the
    # working folder). Not part of the scene: presets.load sets it, and two scenes compare without it.
    folder: str = field(default="", compare=False, repr=False)

    # objects[0]'s own state, read and written through the scene (a scene of one object, as versions 1–3 hold it)
    material = _FirstObjects[Materials]()
    color_material = _FirstObjects[ColorMaterial]()
    vertex_color = _FirstObjects[VertexColor]()
    transform = _FirstObjects[Transform]()
    faces = _FirstObjects[Faces]()
    shape = _FirstObjects[Shape]()

    def solo(self, index: int) -> Scene:
        """This scene with object `index` alone (shared, not copied: an edit of it edits this scene's object)."""
        alone = object.__new__(Scene)
        alone.__dict__.update(self.__dict__)
        alone.objects = [self.objects[index]]
        return alone

    def copy(self) -> Scene:
        """A deep copy (the viewport keeps one a frame while a drag changes the scene: a tenth of deepcopy's
        time, for a scene is dataclasses, lists and scalars; anything else is deep-copied as deepcopy would)."""
        copied = _copied(self)
        assert isinstance(copied, Scene)
        return copied


_SCALARS = (bool, int, float, str, type(None))


def _copied(value: object) -> object:
    kind = type(value)
    if kind in _SCALARS:
        return value
    if kind is list:
        return [_copied(item) for item in value]  # type: ignore[attr-defined]
    if kind is dict:
        return {key: _copied(item) for key, item in value.items()}  # type: ignore[attr-defined]
    if dataclasses.is_dataclass(value) and not isinstance(value, type) and hasattr(value, "__dict__"):
        new = object.__new__(kind)
        new.__dict__.update({name: _copied(item) for name, item in value.__dict__.items()})
        return new
    return copy.deepcopy(value)


def opengl_defaults() -> Scene:
    """GL's initial lighting state with GL_LIGHT0 enabled: the scene of presets/opengl-defaults.json (with
    Lighting Lab's GL_NORMALIZE on, see Transform)."""
    scene = Scene(name="OpenGL defaults")
    scene.lights[0].enabled = True
    return scene


# ---- legal values ----
# One function per rule, each returning None or the rule broken in words that say what to do. The preset
# loader, the panel, the CLI and the JSON Schema's tests all use these, so a rule is stated once.

MAX_MAGNITUDE = 1e6  # this app's bound on every number: GL computes in 32-bit floats, which overflow past 3.4e38
# f_i·(n⊙ĥ_i)^s_rm is at most this: a normal longer than 1 (GL_NORMALIZE off and a scaled object, GL 2.1
# §2.11.3) raised to s_rm ≤ 128 can pass float32's 3.4e38, where GL's inf times a colour 0 is NaN; any value
# this large is clamped to 1 (or 0) in the lit colour all the same, so the picture does not change.
SPECULAR_FACTOR_MAX = 1e38
ATTENUATION_DENOMINATOR_MIN = 1e-6  # k0 + k1·d + k2·d² below this is taken as this: att_i ≤ 10⁶, never 1/0
FOV_MIN_DEG = 0.01  # fov_y_deg ≥ this and < 180: a narrower angle overflows the 32-bit projection matrix


def _number_text(value: float) -> str:
    """A number as a user wrote it: 120 for 120.0, 1e+06 for a million."""
    if math.isfinite(value) and float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return f"{value:g}" if math.isfinite(value) else str(value)


def check_finite(value: float) -> str | None:
    """A finite number within ±MAX_MAGNITUDE."""
    if not math.isfinite(value):
        return _("{value} is not a finite number; write a plain number").format(value=_number_text(value))
    if abs(value) > MAX_MAGNITUDE:
        return _("{value} is too large; Lighting Lab takes numbers within ±1e6 (GL computes in 32-bit floats, "
                 "where larger values overflow the equation)").format(value=_number_text(value))
    return None


def check_numbers(values: list[float]) -> str | None:
    """check_finite for each component of a colour or vector: the first problem found."""
    return next((problem for problem in map(check_finite, values) if problem is not None), None)


def check_range(value: float, low: float, high: float) -> str | None:
    if not math.isfinite(value) or not low <= value <= high:
        return _("{value} is not allowed; use {low}–{high}").format(value=_number_text(value), low=f"{low:g}",
                                                                    high=f"{high:g}")
    return None


def check_spot_cutoff(value: float) -> str | None:
    if math.isfinite(value) and (0.0 <= value <= SPOT_CUTOFF_MAX_CONE or value == SPOT_CUTOFF_NONE):
        return None
    return _("{value} is not allowed; use 0–90, or 180 for no spot").format(value=_number_text(value))


def check_attenuation_factor(value: float) -> str | None:
    """One of k_0i, k_1i, k_2i: ≥ 0 (GL_INVALID_VALUE otherwise, GL 2.1 Table 2.10)."""
    problem = check_finite(value)
    if problem is not None:
        return problem
    if value < 0.0:
        return _("{value} is not allowed; attenuation factors must be ≥ 0 (GL 2.1 Table 2.10)").format(
            value=_number_text(value))
    return None


ALL_ZERO_ATTENUATION = N_(  # in English; _(ALL_ZERO_ATTENUATION) where it is shown
    "k_0i, k_1i and k_2i are all 0; GL allows that (Table 2.10 asks only for ≥ 0), but att_i = 1/0 "
    "follows, so Lighting Lab refuses it: make one of them > 0"
)


def check_attenuation(k0: float, k1: float, k2: float) -> str | None:
    """Each factor ≥ 0, as GL requires; and, as this app requires, not all three 0 (att_i = 1/0)."""
    for k in (k0, k1, k2):
        problem = check_attenuation_factor(k)
        if problem is not None:
            return problem
    if k0 == 0.0 and k1 == 0.0 and k2 == 0.0:
        return _(ALL_ZERO_ATTENUATION)
    return None


def check_direction(values: list[float]) -> str | None:
    """A direction (spot direction, camera up): finite components, not all 0."""
    problem = check_numbers(values)
    if problem is not None:
        return problem
    if all(v == 0.0 for v in values):
        return _("(0, 0, 0) has no direction; give a non-zero vector")
    return None


def check_position(values: list[float]) -> str | None:
    """P_pli (x, y, z, w): w = 0 is a direction, which (0, 0, 0) is not; otherwise the point is xyz/w."""
    problem = check_numbers(values)
    if problem is not None:
        return problem
    xyz, w = values[:3], values[3]
    if w == 0.0:
        if all(v == 0.0 for v in xyz):
            return _("(0, 0, 0, 0) is no light: w = 0 makes it directional, and (x, y, z) = (0, 0, 0) has no "
                     "direction; give x, y or z a value, or set w = 1 for a light at a point")
        return None
    if any(abs(v) > MAX_MAGNITUDE * abs(w) for v in xyz):
        return _("the light's point xyz/w lies beyond ±1e6 (w = {w}); make w larger, or set w = 0 for a "
                 "directional light").format(w=_number_text(w))
    return None


def check_scale(values: list[float]) -> str | None:
    """The object's scale per axis: |factor| within SCALE_RANGE (either sign: a negative factor mirrors)."""
    problem = check_numbers(values)
    if problem is not None:
        return problem
    low, high = SCALE_RANGE
    for value in values:
        if not low <= abs(value) <= high:
            return _("{value} is not allowed; scale each axis by 0.01–100 (or −100 to −0.01 to mirror it): 0 "
                     "flattens the object and leaves its normals undefined").format(value=_number_text(value))
    return None


def check_fov(value: float) -> str | None:
    if math.isfinite(value) and FOV_MIN_DEG <= value < 180.0:
        return None
    return _("{value} is not allowed; use an angle of at least 0.01° and less than 180°, such as 45").format(
        value=_number_text(value))


def check_near(value: float) -> str | None:
    if math.isfinite(value) and value > 0.0:
        return None
    return _("{value} is not allowed; near must be > 0, such as 0.1").format(value=_number_text(value))


def check_far(near: float, far: float) -> str | None:
    if far > near:
        return None
    return _("{far} is not allowed; far must be greater than near ({near})").format(far=_number_text(far),
                                                                                   near=_number_text(near))


_PARALLEL_SINE = 1e-6  # |up × view direction| of unit vectors below this counts as parallel


def _unit(vector: list[float]) -> list[float]:
    """vector / |vector|, scaled first so that tiny finite components neither vanish nor overflow."""
    largest = max(abs(v) for v in vector)
    scaled = [v / largest for v in vector]
    length = math.hypot(*scaled)
    return [v / length for v in scaled]


def check_target(eye: list[float], target: list[float]) -> str | None:
    if all(t == e for t, e in zip(target, eye, strict=True)):
        return _("equals the eye, so there is no view direction; move the eye or the target")
    return None


def check_up(eye: list[float], target: list[float], up: list[float]) -> str | None:
    """`up` must cross the view direction, or the camera's roll is undefined (gluLookAt)."""
    forward, unit_up = _unit([t - e for t, e in zip(target, eye, strict=True)]), _unit(up)
    side = [forward[1] * unit_up[2] - forward[2] * unit_up[1], forward[2] * unit_up[0] - forward[0] * unit_up[2],
            forward[0] * unit_up[1] - forward[1] * unit_up[0]]
    if math.hypot(*side) >= _PARALLEL_SINE:
        return None
    across = min(([1, 0, 0], [0, 1, 0], [0, 0, 1]), key=lambda axis: abs(forward[axis.index(1)]))
    shown = ", ".join(_number_text(v) for v in up)
    return _("[{up}] is parallel to the view direction (eye to target), so the camera's roll is undefined; use "
             "an up vector across it, such as {across}").format(up=shown, across=across)


def scene_problem(scene: Scene) -> tuple[str, str] | None:
    """The first rule `scene` breaks, as (field path, rule), or None if the whole scene is legal.

    The same rules, in the same words, as the preset loader applies to a file (field paths as in presets: an
    object's fields under "objects[i]." where the scene has several, else as version 1–3 files name them).
    """
    problem = check_numbers(scene.light_model.ambient)
    if problem is not None:
        return "light_model.ambient", problem
    if len(scene.lights) != MAX_LIGHTS:
        return "lights", _("the scene holds {count} lights; a scene holds exactly {lights}").format(
            count=len(scene.lights), lights=MAX_LIGHTS)
    for index, light in enumerate(scene.lights):
        found = _light_problem(light)
        if found is not None:
            return f"lights[{index}].{found[0]}".rstrip("."), found[1]
    problem = check_numbers(scene.view.background)
    if problem is not None:
        return "view.background", problem
    problem = check_object_count(len(scene.objects))
    if problem is not None:
        return "objects", problem
    for index, item in enumerate(scene.objects):
        found = object_problem(item)
        if found is not None:
            prefix = f"objects[{index}]." if len(scene.objects) > 1 else ""
            return prefix + found[0], found[1]
    return _camera_problem(scene.camera)


def check_object_count(count: int) -> str | None:
    if 1 <= count <= MAX_OBJECTS:
        return None
    return _("the scene holds {count} objects; a scene holds 1 to {most}").format(count=count, most=MAX_OBJECTS)


def object_problem(item: SceneObject) -> tuple[str, str] | None:
    """The first rule one object breaks, as (field path within the object, rule), or None."""
    for face in ("front", "back"):
        material: Material = getattr(item.material, face)
        for key in ("emission", "ambient", "diffuse", "specular"):
            problem = check_numbers(getattr(material, key))
            if problem is not None:
                return f"material.{face}.{key}", problem
        problem = check_range(material.shininess, *SHININESS_RANGE)
        if problem is not None:
            return f"material.{face}.shininess", problem
    found = shape_problem(item.shape)
    if found is not None:
        return f"shape.{found[0]}".rstrip("."), found[1]
    if item.shape.is_wire and item.lighting:
        return "lighting", _("{call} draws lines, which Lighting Lab draws unlit only; set \"lighting\": false, or "
                             "draw the solid shape").format(call=item.shape.kind)
    if item.vertex_color.pattern == MESH_COLORS and item.shape.kind != MESH_FILE:
        return "vertex_color.pattern", _('"mesh" takes each vertex\'s colour from a mesh file, and {kind} is not '
                                         'one; use "single", "gradient" or "checker"').format(kind=item.shape.kind)
    for key in ("color", "second_color"):
        problem = check_numbers(getattr(item.vertex_color, key))
        if problem is not None:
            return f"vertex_color.{key}", problem
    transform = item.transform
    if len(transform.steps) > MAX_STEPS:
        return "transform.steps", _("has {count} calls; an object takes at most {most}").format(
            count=len(transform.steps), most=MAX_STEPS)
    for index, step in enumerate(transform.steps):
        problem = check_step(step)
        if problem is not None:
            return f"transform.steps[{index}]", problem
    checks = [("scale", check_scale(transform.scale)), ("rotation_axis", check_direction(transform.rotation_axis)),
              ("rotation_deg", check_finite(transform.rotation_deg))]
    found = next(((key, problem) for key, problem in checks if problem is not None), None)
    if found is not None:
        return f"transform.{found[0]}", found[1]
    return None


def vertex_color_patterns(shape: Shape) -> tuple[VertexColorPattern, ...]:
    """The vertex colour patterns an object of `shape` may have: every one for a mesh file's shape, all but
    MESH_COLORS for any other (only a mesh file carries colours of its own)."""
    return tuple(pattern for pattern in VERTEX_COLOR_PATTERNS if pattern != MESH_COLORS or shape.kind == MESH_FILE)


def set_shape(item: SceneObject, shape: Shape) -> None:
    """Give `item` the shape `shape`, keeping it legal: a pattern the new shape cannot have (the mesh's own
    colours, off a mesh file) becomes "single", with the pattern's first colour."""
    item.shape = shape
    if item.vertex_color.pattern not in vertex_color_patterns(shape):
        item.vertex_color.pattern = "single"


def shape_problem(shape: Shape) -> tuple[str, str] | None:
    """The first rule a shape breaks, as (key within the shape, rule), or None."""
    if shape.kind not in SHAPE_KINDS:
        return "kind", _("{value} is not a shape Lighting Lab draws; use one of {choices}").format(
            value=shape.kind, choices=", ".join(SHAPE_KINDS))
    if shape.kind in OBJECTS:
        problem = check_range(shape.tessellation, *TESSELLATION_RANGE)
        return None if problem is None else ("tessellation", problem)
    if shape.kind == MESH_FILE:
        if not shape.path:
            return "path", _("is empty; give the OBJ file's name, relative to the preset's folder")
        return None
    for parameter in SHAPE_CALLS[shape.kind]:
        if parameter.name not in shape.parameters:
            return parameter.name, _("missing; {call} takes {names}").format(
                call=shape.kind, names=", ".join(p.name for p in SHAPE_CALLS[shape.kind]))
        problem = check_shape_parameter(parameter, shape.parameters[parameter.name])
        if problem is not None:
            return parameter.name, problem
    if shape.kind == "gluCylinder" and shape.parameters["base"] == 0.0 == shape.parameters["top"]:
        return "top", _("base and top are both 0, which draws nothing; give one of them a radius")
    if shape.kind == "gluDisk" and shape.parameters["inner"] >= shape.parameters["outer"]:
        return "inner", _("{inner} is not allowed; inner must be less than outer ({outer})").format(
            inner=_number_text(shape.parameters["inner"]), outer=_number_text(shape.parameters["outer"]))
    return None


def check_shape_parameter(parameter: ShapeParameter, value: float) -> str | None:
    if parameter.integer and not float(value).is_integer():
        return _("{value} is not a whole number; {name} counts pieces").format(value=_number_text(value),
                                                                              name=parameter.name)
    if parameter.above_low and math.isfinite(value) and value <= parameter.low:
        return _("{value} is not allowed; {name} must be > {low} and at most {high}").format(
            value=_number_text(value), name=parameter.name, low=_number_text(parameter.low),
            high=_number_text(parameter.high))
    return check_range(value, parameter.low, parameter.high)


def check_step(step: Step) -> str | None:
    """One modelview call: its number of values, finite; glRotate's axis not (0, 0, 0); glScale within
    SCALE_RANGE; glMultMatrix's matrix affine (last row 0, 0, 0, 1) with an invertible 3×3 (its normals)."""
    if step.call not in STEP_LENGTHS:
        return _("{value} is not a call Lighting Lab knows; use one of {choices}").format(
            value=step.call, choices=", ".join(STEP_CALLS))
    length = STEP_LENGTHS[step.call]
    if len(step.values) != length:
        return _("gl{call} takes {length} numbers, not {count}").format(
            call=step.call.capitalize() if step.call != "matrix" else "MultMatrix", length=length,
            count=len(step.values))
    problem = check_numbers(step.values)
    if problem is not None:
        return problem
    if step.call == "rotate":
        return check_direction(step.values[1:])
    if step.call == "scale":
        return check_scale(step.values)
    if step.call == "matrix":
        return check_matrix(step.values)
    return None


def check_matrix(values: list[float]) -> str | None:
    """16 numbers column by column (as glLoadMatrix/glMultMatrix take them): affine, with an invertible 3×3."""
    problem = check_numbers(values)
    if problem is not None:
        return problem
    if [values[3], values[7], values[11], values[15]] != [0.0, 0.0, 0.0, 1.0]:
        return _("the matrix's last row is not 0, 0, 0, 1; Lighting Lab takes affine matrices (rotations, "
                 "scales, shears and translations): numbers 4, 8, 12 and 16 must be 0, 0, 0, 1")
    a, b, c = values[0:3], values[4:7], values[8:11]
    determinant = (a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
                   + c[0] * (a[1] * b[2] - a[2] * b[1]))
    if abs(determinant) < 1e-12:
        return _("the matrix flattens space (its 3×3 part has determinant 0), which leaves the normals undefined; "
                 "give it three independent columns")
    return None


def _light_problem(light: Light) -> tuple[str, str] | None:
    checks: list[tuple[str, str | None]] = [
        ("position", check_position(light.position)),
        *((key, check_numbers(getattr(light, key))) for key in ("ambient", "diffuse", "specular")),
        ("spot_direction", check_direction(light.spot_direction)),
        ("spot_exponent", check_range(light.spot_exponent, *SPOT_EXPONENT_RANGE)),
        ("spot_cutoff", check_spot_cutoff(light.spot_cutoff)),
        *((key, check_attenuation_factor(getattr(light, key))) for key in ATTENUATION_KEYS),
        ("", check_attenuation(light.constant_attenuation, light.linear_attenuation,
                               light.quadratic_attenuation)),
    ]
    return next(((key, problem) for key, problem in checks if problem is not None), None)


ATTENUATION_KEYS = ("constant_attenuation", "linear_attenuation", "quadratic_attenuation")


def _camera_problem(camera: Camera) -> tuple[str, str] | None:
    checks: list[tuple[str, str | None]] = [
        ("eye", check_numbers(camera.eye)),
        ("target", check_numbers(camera.target)),
        ("up", check_direction(camera.up)),
        *projection_checks(camera),
        ("view_matrix", check_view_matrix(camera.view_matrix) if camera.view_matrix is not None else None),
        ("viewport", check_viewport(camera.viewport) if camera.viewport is not None else None),
    ]
    found = next(((key, problem) for key, problem in checks if problem is not None), None)
    if found is not None:
        return f"camera.{found[0]}", found[1]
    problem = check_target(camera.eye, camera.target)
    if problem is not None:
        return "camera.target", problem
    problem = check_up(camera.eye, camera.target, camera.up)
    return ("camera.up", problem) if problem is not None else None


def projection_checks(camera: Camera) -> list[tuple[str, str | None]]:
    """(key, problem) of the numbers the camera's projection takes, as GL refuses them (GL 2.1 §2.11.2:
    glFrustum's near and far > 0, left ≠ right, bottom ≠ top; glOrtho's near ≠ far), with this app's rules for
    gluPerspective's angle; a loaded matrix (glLoadMatrix) must be invertible, or it draws nothing."""
    if camera.projection == "matrix":
        return [("projection_matrix", check_projection_matrix(camera.projection_matrix))]
    if camera.projection == "perspective":
        return [("fov_y_deg", check_fov(camera.fov_y_deg)),
                ("near", check_near(camera.near) or check_finite(camera.near)),
                ("far", check_finite(camera.far) or check_far(camera.near, camera.far))]
    checks: list[tuple[str, str | None]] = [
        (key, check_finite(getattr(camera, key))) for key in ("left", "right", "bottom", "top", "near", "far")]
    checks += [("right", _("equals left, which GL refuses; give the two edges different values")
                if camera.left == camera.right else None),
               ("top", _("equals bottom, which GL refuses; give the two edges different values")
                if camera.bottom == camera.top else None)]
    if camera.projection == "frustum":
        checks += [("near", check_near(camera.near)), ("far", check_far(camera.near, camera.far))]
    else:
        checks += [("far", _("equals near, which GL refuses; give the two planes different distances")
                    if camera.near == camera.far else None)]
    return checks


def check_projection_matrix(values: list[float] | None) -> str | None:
    """A loaded projection (glLoadMatrix on GL_PROJECTION): 16 finite numbers column by column, and invertible,
    since a singular projection flattens every vertex onto a plane or a line and draws nothing."""
    if values is None or len(values) != 16:
        return _("is not a matrix; write 16 numbers, column by column as glLoadMatrix takes them")
    problem = check_numbers(values)
    if problem is not None:
        return problem
    if abs(_relative_determinant(values)) < 1e-12:
        return _("the projection matrix is singular (determinant 0), so GL would draw nothing; give it four "
                 "independent columns")
    return None


def _relative_determinant(values: list[float]) -> float:
    """The determinant of the 4×4 matrix `values` (16 finite numbers) scaled so its largest entry is 1, by
    Gaussian elimination with partial pivoting: near 0 where the matrix is singular, whatever its units."""
    scale = max(abs(v) for v in values)
    if scale == 0.0:
        return 0.0
    rows = [[values[row + 4 * column] / scale for column in range(4)] for row in range(4)]
    determinant = 1.0
    for column in range(4):
        pivot = max(range(column, 4), key=lambda row: abs(rows[row][column]))
        if rows[pivot][column] == 0.0:
            return 0.0
        if pivot != column:
            rows[column], rows[pivot] = rows[pivot], rows[column]
            determinant = -determinant
        determinant *= rows[column][column]
        for row in range(column + 1, 4):
            factor = rows[row][column] / rows[column][column]
            rows[row] = [a - factor * b for a, b in zip(rows[row], rows[column], strict=True)]
    return determinant


def check_view_matrix(values: list[float]) -> str | None:
    """A camera's view matrix: affine and rigid (a rotation and a translation), as gluLookAt's is; a scale
    belongs to the objects' steps, where GL's normal matrix undoes it."""
    problem = check_matrix(values)
    if problem is not None:
        return problem
    columns = [values[0:3], values[4:7], values[8:11]]
    for i, a in enumerate(columns):
        for j, b in enumerate(columns):
            if abs(sum(x * y for x, y in zip(a, b, strict=True)) - (1.0 if i == j else 0.0)) > 1e-5:
                return _("the view matrix is not a rotation and a translation; Lighting Lab takes a rigid view (as "
                         "gluLookAt makes): put scales and shears into the objects' steps")
    return None


MAX_VIEWPORT = 8192  # pixels a side: GL_MAX_VIEWPORT_DIMS on llvmpipe is larger, a program's window never


def check_viewport(values: list[int]) -> str | None:
    if len(values) == 2 and all(type(v) is int and 1 <= v <= MAX_VIEWPORT for v in values):
        return None
    return _("is not a size; write [width, height] in pixels, each 1 to {most}").format(most=MAX_VIEWPORT)
