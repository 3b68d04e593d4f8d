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
from typing import Literal

from app.core.i18n import N_, _

MAX_LIGHTS = 8  # GL_MAX_LIGHTS on Mesa; the minimum GL 2.1 §2.14.1 allows

SHININESS_RANGE = (0.0, 128.0)  # GL_SHININESS s_rm, Table 2.10
SPOT_EXPONENT_RANGE = (0.0, 128.0)  # GL_SPOT_EXPONENT s_rli
SPOT_CUTOFF_MAX_CONE = 90.0  # GL_SPOT_CUTOFF c_rli: [0, 90] or exactly 180
SPOT_CUTOFF_NONE = 180.0  # "not a spotlight": spot_i = 1
TESSELLATION_RANGE = (4, 256)

ColorControl = Literal["single_color", "separate_specular_color"]
Space = Literal["eye", "world"]
ObjectKind = Literal["sphere", "teapot", "torus", "cube", "plane"]
Shading = Literal["flat", "per_vertex", "per_fragment"]
ColorMaterialFace = Literal["front", "back", "front_and_back"]
ColorMaterialMode = Literal["emission", "ambient", "diffuse", "specular", "ambient_and_diffuse"]
VertexColorPattern = Literal["single", "gradient", "checker"]
NormalRule = Literal["none", "rescale_normal", "normalize"]
FrontFace = Literal["ccw", "cw"]
CullFace = Literal["none", "back", "front"]

COLOR_CONTROLS: tuple[ColorControl, ...] = ("single_color", "separate_specular_color")
SPACES: tuple[Space, ...] = ("eye", "world")
OBJECTS: tuple[ObjectKind, ...] = ("sphere", "teapot", "torus", "cube", "plane")
SHADINGS: tuple[Shading, ...] = ("flat", "per_vertex", "per_fragment")
COLOR_MATERIAL_FACES: tuple[ColorMaterialFace, ...] = ("front", "back", "front_and_back")
COLOR_MATERIAL_MODES: tuple[ColorMaterialMode, ...] = (
    "emission", "ambient", "diffuse", "specular", "ambient_and_diffuse",
)
VERTEX_COLOR_PATTERNS: tuple[VertexColorPattern, ...] = ("single", "gradient", "checker")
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
    """What is drawn and how."""

    object: ObjectKind = "sphere"
    # "flat": glShadeModel(GL_FLAT), one colour per triangle; "per_vertex": Gouraud, GL's default (GL_SMOOTH);
    # "per_fragment": the same equation at every pixel, which GL 1.x/2.1 does not draw
    shading: Shading = "per_fragment"
    tessellation: int = 64
    background: list[float] = field(default_factory=lambda: [0.1, 0.1, 0.1])  # RGB, no gamma


@dataclass
class Camera:
    """gluLookAt + gluPerspective parameters. World space is right-handed, y up."""

    eye: list[float] = field(default_factory=lambda: [0.0, 0.0, 5.0])
    target: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    up: list[float] = field(default_factory=lambda: [0.0, 1.0, 0.0])
    fov_y_deg: float = 45.0
    near: float = 0.1
    far: float = 100.0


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
    `color` and `second_color` alternating over object-space cubes of side CHECKER_CELL."""

    pattern: VertexColorPattern = "single"
    color: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0, 1.0])
    second_color: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 1.0])


CHECKER_CELL = 0.5  # object-space side of the checker's cubes


@dataclass
class Transform:
    """The object's model matrix, glRotate(rotation_deg, rotation_axis) then glScale(scale) after the view (and
    after the lights are placed), so M = View · R · S; and what GL does to the normals it transforms by
    (M⁻¹)ᵀ (GL 2.1 §2.11.3). Lighting Lab's default is GL_NORMALIZE on, unlike GL's initial state (both off):
    presets before format version 3 were all lit with normalised normals, as teapots.c lights its teapots."""

    scale: list[float] = field(default_factory=lambda: [1.0, 1.0, 1.0])  # per object axis; may be negative
    rotation_axis: list[float] = field(default_factory=lambda: [0.0, 1.0, 0.0])  # object space, not all 0
    rotation_deg: float = 0.0  # about rotation_axis, counter-clockwise looking down the axis (glRotate)
    normals: NormalRule = "normalize"  # "none", "rescale_normal" (GL_RESCALE_NORMAL), "normalize" (GL_NORMALIZE)

    @property
    def is_identity(self) -> bool:
        return self.scale == [1.0, 1.0, 1.0] and self.rotation_deg == 0.0


@dataclass
class Faces:
    """glFrontFace and face culling (GL 2.1 §2.14.7, §3.5.1): which winding is front, and which faces are not
    drawn. GL's defaults: GL_CCW, culling off."""

    front_face: FrontFace = "ccw"
    cull_face: CullFace = "none"  # "back"/"front": glEnable(GL_CULL_FACE) with glCullFace(GL_BACK/GL_FRONT)


def _default_lights() -> list[Light]:
    return [default_light(i) for i in range(MAX_LIGHTS)]


@dataclass
class Scene:
    """The whole scene. `lights` always holds exactly MAX_LIGHTS entries; entry i is GL_LIGHTi."""

    name: str = ""
    notes: str = ""
    material: Materials = field(default_factory=Materials)
    light_model: LightModel = field(default_factory=LightModel)
    lights: list[Light] = field(default_factory=_default_lights)
    terms: Terms = field(default_factory=Terms)
    view: View = field(default_factory=View)
    camera: Camera = field(default_factory=Camera)
    color_material: ColorMaterial = field(default_factory=ColorMaterial)
    vertex_color: VertexColor = field(default_factory=VertexColor)
    transform: Transform = field(default_factory=Transform)
    faces: Faces = field(default_factory=Faces)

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

    The same rules, in the same words, as the preset loader applies to a file (field paths as in presets).
    """
    for face in ("front", "back"):
        material: Material = getattr(scene.material, face)
        for key in ("emission", "ambient", "diffuse", "specular"):
            problem = check_numbers(getattr(material, key))
            if problem is not None:
                return f"material.{face}.{key}", problem
        problem = check_range(material.shininess, *SHININESS_RANGE)
        if problem is not None:
            return f"material.{face}.shininess", problem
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
    view = scene.view
    if not TESSELLATION_RANGE[0] <= view.tessellation <= TESSELLATION_RANGE[1]:
        return "view.tessellation", check_range(view.tessellation, *TESSELLATION_RANGE) or ""
    problem = check_numbers(view.background)
    if problem is not None:
        return "view.background", problem
    for key in ("color", "second_color"):
        problem = check_numbers(getattr(scene.vertex_color, key))
        if problem is not None:
            return f"vertex_color.{key}", problem
    transform = scene.transform
    checks = [("scale", check_scale(transform.scale)), ("rotation_axis", check_direction(transform.rotation_axis)),
              ("rotation_deg", check_finite(transform.rotation_deg))]
    found = next(((key, problem) for key, problem in checks if problem is not None), None)
    if found is not None:
        return f"transform.{found[0]}", found[1]
    return _camera_problem(scene.camera)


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
        ("fov_y_deg", check_fov(camera.fov_y_deg)),
        ("near", check_near(camera.near) or check_finite(camera.near)),
        ("far", check_finite(camera.far) or check_far(camera.near, camera.far)),
    ]
    found = next(((key, problem) for key, problem in checks if problem is not None), None)
    if found is not None:
        return f"camera.{found[0]}", found[1]
    problem = check_target(camera.eye, camera.target)
    if problem is not None:
        return "camera.target", problem
    problem = check_up(camera.eye, camera.target, camera.up)
    return ("camera.up", problem) if problem is not None else None
