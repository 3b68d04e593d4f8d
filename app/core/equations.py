"""The figures' equations beside GL's: the student's rule and the textbook Phong formula, with its mapping table
and the list of what GL adds, as data the app shows and the renderer draws (issue 11).

Pure core: must not import moderngl, glfw or imgui_bundle. Symbols stay as written; the words go through
app.core.i18n (marked with N_ here, translated with _ where they are drawn).

The textbook formula, as the seed's summary writes it (the classroom's Phong model with Blinn's half vector):

    I_λ = I_aλ·k_aλ + Σ_i f_att(d_i)·I_lλ·{ k_dλ (N∘L_i) + k_sλ (N∘H_i)^n }

is drawn as GL's equation (GL 2.1 §2.14.1, eqs. 2.2–2.5) with each of GL's additions switched off:

- e_cm off: no emission term.                              (Scene.terms.emission off)
- spot_i off: spot_i = 1.                                  (Scene.terms.spot off)
- a_cli off: no per-light ambient term att_i·spot_i·a_cm*a_cli; I_aλ·k_aλ ↔ a_cs*a_cm is the only ambient.
                                                            (Scene.terms.ambient off)
- separate d_cli/s_cli off: the textbook has one light colour I_lλ for both terms; it is d_cli: s_cli is
  replaced by d_cli in the specular term.                  (every light's specular := its diffuse)
- f_i off: the highlight is not switched off where n·VP_pli ≤ 0 (f_i = 1 everywhere).   (Equation.f_key "none")
- local viewer off: the viewer at (0, 0, ∞) of eye space, V = (0, 0, 1), GL's default v_bs = FALSE.
- two-sided off: both faces lit with the front material and n, GL's t_bs = FALSE.
- separate specular off: one sum, clamped once, GL's c_es = SINGLE_COLOR.

Each addition switched on keeps that part of GL's state as the scene sets it. Every addition on, the half vector
and an unclamped f_att is GL's equation; every addition off is the textbook's. N∘L and N∘H read as the clamped
⊙ (a cosine below 0 counts 0), as GL's n⊙VP_pli and n⊙ĥ_i; the textbook variants are the reflection vector
(Phong's (R∘V)^n with R = 2(N·L)N − L instead of Blinn's (N∘H)^n) and f_att = min(1, 1/(k_0 + k_1 d + k_2 d²)).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from app.core.i18n import N_
from app.core.lighting import (
    GL_EQUATION,
    Equation,
    FKey,
    FloatArray,
    SpecularVector,
    dot,
    eye_space_lights,
    light_vector,
    safe_normalize,
)
from app.core.model import Scene

Addition = Literal["emission", "spot", "light_ambient", "separate_light_colors", "specular_switch", "local_viewer",
                   "two_side", "separate_specular"]

#: The student's rule (the summary's f_i): f_i keyed on n⊙ĥ_i instead of n⊙VP_pli. It is wrong: GL 2.1 eq. 2.2
#: keys f_i on n⊙VP_pli.
STUDENT_RULE = Equation(f_key="n_dot_h")


@dataclass(frozen=True)
class GLAddition:
    """One thing GL's equation has that the textbook formula has not."""

    key: Addition
    symbol: str  # as the spec writes it; never translated
    what: str  # N_-marked words: what GL adds (translate with _ when drawn)
    source: str  # where GL 2.1 says it: N_-marked ("eq." and "Table" are words), translate with _ when drawn


GL_ADDITIONS: tuple[GLAddition, ...] = (
    GLAddition("emission", "e_cm", N_("the material's emission, added unlit"),
               N_("GL 2.1 §2.14.1, the c_pri equation")),
    GLAddition("spot", "spot_i", N_("the spotlight factor"), N_("GL 2.1 eq. 2.5")),
    GLAddition("light_ambient", "a_cm*a_cli", N_("each light's own ambient term, attenuated"),
               N_("GL 2.1 §2.14.1, the c_pri equation")),
    GLAddition("separate_light_colors", "d_cli, s_cli",
               N_("separate diffuse and specular light colours (off: d_cli for both)"), N_("GL 2.1 Table 2.10")),
    GLAddition("specular_switch", "f_i", N_("no highlight where n·VP_pli ≤ 0"), N_("GL 2.1 eq. 2.2")),
    GLAddition("local_viewer", "v_bs", N_("the viewer at the eye (off: at (0, 0, ∞))"), N_("GL 2.1 eq. 2.3")),
    GLAddition("two_side", "t_bs", N_("back faces lit with the back material and −n"), "GL 2.1 §2.14.1"),
    GLAddition("separate_specular", "c_es", N_("c_sec clamped apart from c_pri, then summed"),
               "GL 2.1 §2.14.1, §2.14.6, §3.9"),
)
ADDITIONS: tuple[Addition, ...] = tuple(addition.key for addition in GL_ADDITIONS)


@dataclass(frozen=True)
class MappingRow:
    """One row of the mapping table: a textbook symbol and the GL symbol(s) it stands for."""

    textbook: str
    gl: str
    note: str = ""  # N_-marked words, or ""


MAPPING: tuple[MappingRow, ...] = (
    MappingRow("I_aλ·k_aλ", "a_cs*a_cm"),
    MappingRow("f_att(d_i)", "att_i", N_("eq. 2.4; the textbook may clamp it to 1")),
    MappingRow("I_lλ", "d_cli, s_cli", N_("one colour in the textbook: d_cli where GL's are not kept apart")),
    MappingRow("k_dλ", "d_cm"),
    MappingRow("k_sλ", "s_cm", N_("a colour (GL_SPECULAR)")),
    MappingRow("n", "s_rm", N_("the exponent (GL_SHININESS)")),
    MappingRow("N∘L_i", "n⊙VP_pli"),
    MappingRow("H_i", "ĥ_i", N_("eq. 2.3")),
)


@dataclass(frozen=True)
class PhongOptions:
    """The textbook formula's variant and the GL additions kept: what the textbook-Phong figure draws.

    The default is the textbook formula itself (no addition, the half vector, f_att not clamped).
    """

    specular_vector: SpecularVector = "half"  # (N∘H)^n, or the reflection vector's (R∘V)^n
    clamp_attenuation: bool = False  # f_att = min(att_i, 1)
    additions: frozenset[Addition] = field(default_factory=frozenset)  # GL's additions switched on

    def with_addition(self, key: Addition, on: bool) -> PhongOptions:
        """These options with one addition switched on or off."""
        kept = self.additions | {key} if on else self.additions - {key}
        return PhongOptions(self.specular_vector, self.clamp_attenuation, frozenset(kept))


TEXTBOOK = PhongOptions()  # the textbook formula: no GL addition, H, f_att not clamped
ALL_ADDITIONS = PhongOptions(additions=frozenset(ADDITIONS))  # with the half vector: GL's equation itself
PHONG_VARIANTS: dict[str, PhongOptions] = {  # the command line's --phong-variant
    "half": TEXTBOOK,
    "reflection": PhongOptions(specular_vector="reflection"),
    "half-clamped": PhongOptions(clamp_attenuation=True),
    "reflection-clamped": PhongOptions(specular_vector="reflection", clamp_attenuation=True),
    "gl": ALL_ADDITIONS,
}


def phong_equation(options: PhongOptions) -> Equation:
    """The equation lit_colors and the shaders evaluate for `options`."""
    f_key: FKey = "n_dot_vp" if "specular_switch" in options.additions else "none"
    return Equation(f_key=f_key, specular_vector=options.specular_vector,
                    clamp_attenuation=options.clamp_attenuation)


def phong_scene(scene: Scene, options: PhongOptions) -> Scene:
    """A copy of `scene` with the GL additions that `options` switches off taken out of its state (the module's
    list), to be drawn with phong_equation(options). The term switches the scene has off stay off."""
    mapped = scene.copy()
    kept = options.additions
    terms = mapped.terms
    terms.emission = terms.emission and "emission" in kept
    terms.spot = terms.spot and "spot" in kept
    terms.ambient = terms.ambient and "light_ambient" in kept
    if "separate_light_colors" not in kept:
        for light in mapped.lights:
            light.specular = list(light.diffuse)
    model = mapped.light_model
    model.local_viewer = model.local_viewer and "local_viewer" in kept
    model.two_side = model.two_side and "two_side" in kept
    if "separate_specular" not in kept:
        model.color_control = "single_color"
    return mapped


def textbook_phong(scene: Scene, V: FloatArray, N: FloatArray, options: PhongOptions = TEXTBOOK,
                   view: FloatArray | None = None) -> FloatArray:
    """The textbook formula written out, with no GL addition: I_λ (N, 3), clamped to [0, 1] once, at points V
    (N, 3) with normals N (N, 3, normalised here), eye space, front material; the scene's term switches apply
    (global_ambient, diffuse, specular, attenuation). Independent of lit_colors, to check phong_scene against.

    options' specular vector and f_att clamp apply; its additions must be empty (that is the textbook formula).
    """
    if options.additions:
        raise ValueError("textbook_phong is the formula without GL's additions; draw those with phong_scene")
    material, terms = scene.material.front, scene.terms
    k_a, k_d, k_s = (np.asarray(c[:3], dtype=np.float64) for c in (material.ambient, material.diffuse,
                                                                   material.specular))
    I_a = np.asarray(scene.light_model.ambient[:3], dtype=np.float64)
    n_exponent = material.shininess
    N = safe_normalize(N)
    viewer = np.array([0.0, 0.0, 1.0])  # V of the textbook: toward the viewer at infinity
    intensity = np.zeros((len(V), 3))
    if terms.global_ambient:
        intensity += I_a * k_a
    for eye_light in eye_space_lights(scene, view):
        light = eye_light.light
        L, distance = light_vector(eye_light.position, V)
        f_att = np.ones(len(V))
        if terms.attenuation and not light.is_directional:
            denominator = (light.constant_attenuation + light.linear_attenuation * distance
                           + light.quadratic_attenuation * distance ** 2)
            f_att = 1.0 / np.maximum(denominator, 1e-6)
            if options.clamp_attenuation:
                f_att = np.minimum(f_att, 1.0)
        I_l = np.asarray(light.diffuse[:3], dtype=np.float64)
        N_L = np.maximum(dot(N, L), 0.0)
        if options.specular_vector == "half":
            H = safe_normalize(L + viewer)
            cosine = np.maximum(dot(N, H), 0.0)
        else:
            R = 2.0 * dot(N, L)[:, None] * N - L
            cosine = np.maximum(dot(R, np.broadcast_to(viewer, R.shape)), 0.0)
        highlight = np.ones(len(V)) if n_exponent == 0.0 else cosine ** n_exponent
        bracket = np.zeros((len(V), 3))
        if terms.diffuse:
            bracket += N_L[:, None] * k_d
        if terms.specular:
            bracket += highlight[:, None] * k_s
        intensity += f_att[:, None] * I_l * bracket
    result: FloatArray = np.clip(intensity, 0.0, 1.0)
    return result


__all__ = ["ADDITIONS", "ALL_ADDITIONS", "GL_ADDITIONS", "GL_EQUATION", "MAPPING", "PHONG_VARIANTS", "STUDENT_RULE",
           "TEXTBOOK", "GLAddition", "MappingRow", "PhongOptions", "phong_equation", "phong_scene", "textbook_phong"]
