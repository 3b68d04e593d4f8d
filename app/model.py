"""The scene: every piece of OpenGL 1.x/2.1 lighting state, with GL's defaults and legal ranges.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it). The scene is the
single source of truth: the panel edits it in place, the renderer reads it, presets serialise it.
References are to spec.md (GL 2.1 spec §2.14.1, Tables 2.10, 6.12, 6.13).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Literal

MAX_LIGHTS = 8  # GL_MAX_LIGHTS on Mesa; the spec's minimum (spec.md §2.2)

SHININESS_RANGE = (0.0, 128.0)  # GL_SHININESS s_rm, Table 2.10
SPOT_EXPONENT_RANGE = (0.0, 128.0)  # GL_SPOT_EXPONENT s_rli
SPOT_CUTOFF_MAX_CONE = 90.0  # GL_SPOT_CUTOFF c_rli: [0, 90] or exactly 180
SPOT_CUTOFF_NONE = 180.0  # "not a spotlight": spot_i = 1
TESSELLATION_RANGE = (4, 256)

ColorControl = Literal["single_color", "separate_specular_color"]
Space = Literal["eye", "world"]
ObjectKind = Literal["sphere", "teapot", "torus", "cube", "plane"]
Shading = Literal["per_vertex", "per_fragment"]

COLOR_CONTROLS: tuple[ColorControl, ...] = ("single_color", "separate_specular_color")
SPACES: tuple[Space, ...] = ("eye", "world")
OBJECTS: tuple[ObjectKind, ...] = ("sphere", "teapot", "torus", "cube", "plane")
SHADINGS: tuple[Shading, ...] = ("per_vertex", "per_fragment")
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

    def copy(self) -> Scene:
        return copy.deepcopy(self)


def opengl_defaults() -> Scene:
    """GL's initial lighting state with GL_LIGHT0 enabled: the scene of presets/opengl-defaults.json."""
    scene = Scene(name="OpenGL defaults")
    scene.lights[0].enabled = True
    return scene


# ---- legal values: one function per rule, each returning None or the rule broken, for presets and UI ----


def check_finite(value: float) -> str | None:
    return None if math.isfinite(value) else f"{value} is not a finite number"


def check_range(value: float, low: float, high: float) -> str | None:
    if not math.isfinite(value) or not low <= value <= high:
        return f"{value} is not allowed; use {low:g}–{high:g}"
    return None


def check_spot_cutoff(value: float) -> str | None:
    if math.isfinite(value) and (0.0 <= value <= SPOT_CUTOFF_MAX_CONE or value == SPOT_CUTOFF_NONE):
        return None
    return f"{value} is not allowed; use 0–90, or 180 for no spot"


def check_attenuation(k0: float, k1: float, k2: float) -> str | None:
    """Each factor ≥ 0 (GL_INVALID_VALUE otherwise), and not all 0 (att = 1/0)."""
    for k in (k0, k1, k2):
        if not math.isfinite(k) or k < 0.0:
            return f"{k} is not allowed; attenuation factors must be finite and ≥ 0"
    if k0 == 0.0 and k1 == 0.0 and k2 == 0.0:
        return "all three attenuation factors are 0, which divides by zero; make one of them > 0"
    return None


def check_direction(values: list[float]) -> str | None:
    if not all(math.isfinite(v) for v in values):
        return f"{values} has a component that is not a finite number"
    if all(v == 0.0 for v in values):
        return "the direction (0, 0, 0) has no direction; give a non-zero vector"
    return None
