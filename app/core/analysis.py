"""What the views show in numbers: the equation taken apart at one surface point.

Pure core: must not import moderngl, glfw or imgui_bundle. Every number comes from app.core.lighting (the
same functions the shaders twin); the probe view, the tooltip, `lighting-lab probe` and the plots only
lay these numbers out. Vectors are in eye space.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np

from app.core import help_text
from app.core.camera import model_matrix, normal_matrix, to_eye_space, view_matrix
from app.core.geometry import Mesh, object_mesh, vertex_colors
from app.core.i18n import N_, _
from app.core.lighting import (
    EyeLight,
    Face,
    LightingResult,
    attenuation,
    color_sum,
    dot,
    evaluate,
    eye_space_lights,
    eye_vector,
    half_vector,
    light_vector,
    material_for,
    safe_normalize,
    spot_factor,
    used_normals,
)
from app.core.model import (
    PROVOKING_VERTEX,
    SPECULAR_FACTOR_MAX,
    Scene,
    Shading,
    object_title,
    shape_text,
    transform_calls,
)
from app.core.state import Pin
from app.core.term_switches import ADDITIVE_TERMS

TermKind = Literal["emission", "global_ambient", "ambient", "diffuse", "specular"]


@dataclass(frozen=True)
class Term:
    """One term of the sum at the point: what it adds with its switch on, and whether it is on."""

    kind: TermKind
    symbol: str  # as the equation writes it, e.g. "att_0·spot_0·(n⊙VP_pl0) d_cm*d_cl0"
    value: np.ndarray  # (3,) RGB it adds when on (unclamped; GL allows negative colours)
    on: bool  # its term switch
    light: int | None = None  # i of GL_LIGHTi for the per-light terms

    @property
    def added(self) -> np.ndarray:
        """(3,) what it adds to the sum now: its value, or 0 while switched off."""
        return self.value if self.on else np.zeros(3)


@dataclass(frozen=True)
class LightFactors:
    """Every factor of light i's term at the point, raw and clamped, with the reasons for f_i and spot_i."""

    index: int  # i of GL_LIGHTi
    kind: str  # "directional", "positional", "positional spot", …
    VP: np.ndarray  # VP_pli (3,), unit, from V toward the light
    distance: float | None  # ‖VP_pli‖, the distance to the light; None for a directional light
    denominator: float | None  # k_0i + k_1i·d + k_2i·d² (eq. 2.4); None for a directional light
    att: float  # att_i as the equation uses it (1 while the attenuation switch is off)
    att_formula: float  # att_i by eq. 2.4, whatever the switch
    spot_cos: float | None  # P_pliV·ŝ_dli, the cosine of the angle off the spot axis; None when c_rli = 180
    spot_cos_cutoff: float | None  # cos(c_rli); None when c_rli = 180
    spot: float  # spot_i as the equation uses it (1 while the spot switch is off)
    spot_formula: float  # spot_i by eq. 2.5, whatever the switch
    h: np.ndarray  # ĥ_i (3,), unit half vector (eq. 2.3)
    n_dot_vp: float  # n·VP_pli, unclamped
    n_odot_vp: float  # n⊙VP_pli = max(n·VP_pli, 0)
    n_dot_h: float  # n·ĥ_i, unclamped
    n_odot_h: float  # n⊙ĥ_i = max(n·ĥ_i, 0)
    f: int  # f_i (eq. 2.2)
    f_reason: str
    specular_power: float  # (n⊙ĥ_i)^s_rm, 0⁰ = 1, at most SPECULAR_FACTOR_MAX (as the equation has it)
    spot_reason: str
    normal_length: float = 1.0  # ‖n‖ as the equation uses n: 1 under GL_NORMALIZE, else what (M⁻¹)ᵀ left (§2.11.3)

    @property
    def angle_to_light_deg(self) -> float:
        """θ between n and VP_pli, in degrees (n·VP_pli = ‖n‖ cos θ: a scaled normal scales the product, not θ)."""
        cosine = self.n_dot_vp / self.normal_length if self.normal_length > 0.0 else 0.0
        return math.degrees(math.acos(float(np.clip(cosine, -1.0, 1.0))))

    @property
    def spot_angle_deg(self) -> float | None:
        """The angle between the spot axis and the ray from the light to V, in degrees."""
        return None if self.spot_cos is None else math.degrees(math.acos(float(np.clip(self.spot_cos, -1, 1))))


@dataclass(frozen=True)
class Readout:
    """The equation at one point, term by term and light by light, before and after the clamp."""

    position: np.ndarray  # V (3,), eye space
    normal: np.ndarray  # n (3,), eye space, as the equation uses it (unit under GL_NORMALIZE) and as the face is
    # lit (−n for a two-sided back face)
    face: Face
    local_viewer: bool
    toward_eye: np.ndarray  # VP_e (3,): normalised −V for a local viewer, else (0, 0, 1)
    separate_specular: bool  # c_es = SEPARATE_SPECULAR_COLOR: the specular terms go into c_sec
    terms: list[Term]  # e_cm, a_cm*a_cs, then per light: ambient, diffuse, specular
    lights: list[LightFactors]
    result: LightingResult  # evaluate() at the point, with the scene's switches

    @property
    def primary_sum(self) -> np.ndarray:
        """(3,) c_pri before its clamp: every term that is on, less the specular ones under c_es = separate."""
        return sum((t.added for t in self.terms if not (self.separate_specular and t.kind == "specular")),
                   np.zeros(3))

    @property
    def secondary_sum(self) -> np.ndarray:
        """(3,) c_sec before its clamp (0 under c_es = single colour)."""
        if not self.separate_specular:
            return np.zeros(3)
        return sum((t.added for t in self.terms if t.kind == "specular"), np.zeros(3))

    @property
    def color(self) -> np.ndarray:
        """(4,) the final colour at the point: clamp(c_pri) + clamp(c_sec), clamped (GL 2.1 §2.14.6, §3.9)."""
        color: np.ndarray = self.result.color[0]
        return color


# The words of the readout, translated where a line is made (app.core.i18n); symbols, numbers and GL names
# stay outside the messages or in {placeholders}.
FACE_WORDS = {"front": N_("front face"), "back": N_("back face")}
KIND_WORDS = {"directional": N_("directional"), "positional": N_("positional"),
              "directional spot": N_("directional spot"), "positional spot": N_("positional spot")}


def face_word(face: str) -> str:
    """"front face" / "back face" in the current language."""
    return _(FACE_WORDS[face]) if face in FACE_WORDS else face


def kind_word(kind: str) -> str:
    """A light's kind ("positional spot", …) in the current language."""
    return _(KIND_WORDS[kind]) if kind in KIND_WORDS else kind


def _f_reason(n_dot_vp: float, n_dot_h: float) -> str:
    if n_dot_vp > 0.0:
        return _("f_i = 1: n·VP_pli = {n_dot_vp} > 0, the light is in front of the surface (eq. 2.2)").format(
            n_dot_vp=f"{n_dot_vp:.3f}")
    if n_dot_h > 0.0:
        return _("f_i = 0: n·VP_pli = {n_dot_vp} ≤ 0, the light is behind the surface (eq. 2.2); no highlight "
                 "although n·ĥ_i = {n_dot_h} > 0").format(n_dot_vp=f"{n_dot_vp:.3f}", n_dot_h=f"{n_dot_h:.3f}")
    return _("f_i = 0: n·VP_pli = {n_dot_vp} ≤ 0, the light is behind the surface (eq. 2.2)").format(
        n_dot_vp=f"{n_dot_vp:.3f}")


def _spot_reason(eye_light: EyeLight, spot_cos: float | None, spot: float) -> str:
    if spot_cos is None:
        return _("spot_i = 1: c_rli = 180, not a spot light (eq. 2.5)")
    numbers = {"cos": f"{spot_cos:.3f}", "cutoff": f"{eye_light.light.spot_cutoff:g}",
               "cos_cutoff": f"{eye_light.spot_cos_cutoff:.3f}"}
    if spot_cos >= eye_light.spot_cos_cutoff:
        return _("inside the cone: P_pliV·ŝ_dli = {cos} ≥ cos({cutoff}°) = {cos_cutoff}, "
                 "spot_i = {cos}^{exponent} = {spot} (eq. 2.5)").format(
            **numbers, exponent=f"{eye_light.light.spot_exponent:g}", spot=f"{spot:.3f}")
    return _("outside the cone: P_pliV·ŝ_dli = {cos} < cos({cutoff}°) = {cos_cutoff}, spot_i = 0 (eq. 2.5)"
             ).format(**numbers)


def light_factors(scene: Scene, eye_light: EyeLight, V: np.ndarray, n: np.ndarray, face: Face) -> LightFactors:
    """Light i's factors at eye-space point V (3,) with normal n (3,) as the equation uses it and as lit
    (already −n if so): unit under GL_NORMALIZE, else as long as the normal rule leaves it."""
    light = eye_light.light
    points = V[None]
    VP, distance = light_vector(eye_light.position, points)
    toward_eye = eye_vector(points, scene.light_model.local_viewer)
    h = half_vector(VP, toward_eye)[0]
    n_dot_vp = float(dot(n, VP[0]))
    n_dot_h = float(dot(n, h))
    att_formula = float(attenuation(light, distance)[0])
    spot_formula = float(spot_factor(eye_light, VP)[0])
    spot_cos = float(-dot(VP[0], eye_light.spot_direction)) if eye_light.is_spot else None
    shininess = material_for(scene, face).shininess
    with np.errstate(over="ignore"):  # a long normal's power (§2.11.3) is capped as the equation caps it
        power = 1.0 if shininess == 0.0 else min(float(np.power(max(n_dot_h, 0.0), shininess)), SPECULAR_FACTOR_MAX)
    positional = not light.is_directional
    d = float(distance[0])
    return LightFactors(
        index=eye_light.index,
        kind=light.kind,
        VP=np.array(VP[0]),
        distance=d if positional else None,
        denominator=(light.constant_attenuation + light.linear_attenuation * d + light.quadratic_attenuation * d * d)
        if positional else None,
        att=att_formula if scene.terms.attenuation else 1.0,
        att_formula=att_formula,
        spot_cos=spot_cos,
        spot_cos_cutoff=eye_light.spot_cos_cutoff if eye_light.is_spot else None,
        spot=spot_formula if scene.terms.spot else 1.0,
        spot_formula=spot_formula,
        h=h,
        n_dot_vp=n_dot_vp,
        n_odot_vp=max(n_dot_vp, 0.0),
        n_dot_h=n_dot_h,
        n_odot_h=max(n_dot_h, 0.0),
        f=int(n_dot_vp > 0.0),
        f_reason=_f_reason(n_dot_vp, n_dot_h),
        specular_power=power,
        spot_reason=_spot_reason(eye_light, spot_cos, spot_formula),
        normal_length=float(np.linalg.norm(n)),
    )


def readout(scene: Scene, position: np.ndarray, normal: np.ndarray, face: Face = "front") -> Readout:
    """The equation at eye-space point `position` (3,) with normal `normal` (3,) on `face`, taken apart."""
    V = np.asarray(position, dtype=np.float64).reshape(3)
    given = np.asarray(normal, dtype=np.float64).reshape(1, 3)  # (M⁻¹)ᵀn (1, 3): evaluate applies the normal rule
    used = used_normals(scene, given)[0]  # as the equation uses it: unit under GL_NORMALIZE
    n = -used if face == "back" and scene.light_model.two_side else used  # as the face is lit
    result = evaluate(scene, V[None], given, face)
    every = scene.copy()  # the same equation with every additive term on: what each term would add
    every.terms = dataclasses.replace(every.terms, **dict.fromkeys(ADDITIVE_TERMS, True))
    parts = evaluate(every, V[None], given, face)
    switches = scene.terms
    terms = [Term("emission", "e_cm", parts.emission[0].copy(), switches.emission),
             Term("global_ambient", "a_cm*a_cs", parts.global_ambient[0].copy(), switches.global_ambient)]
    for light_terms in parts.lights:
        i = light_terms.index
        factor = f"att_{i}·spot_{i}·"
        terms += [
            Term("ambient", f"{factor}a_cm*a_cl{i}", light_terms.ambient[0].copy(), switches.ambient, i),
            Term("diffuse", f"{factor}(n⊙VP_pl{i}) d_cm*d_cl{i}", light_terms.diffuse[0].copy(), switches.diffuse, i),
            Term("specular", f"{factor}f_{i}·(n⊙ĥ_{i})^s_rm s_cm*s_cl{i}", light_terms.specular[0].copy(),
                 switches.specular, i),
        ]
    lights = [light_factors(scene, eye_light, V, n, face) for eye_light in eye_space_lights(scene)]
    return Readout(
        position=V, normal=n, face=face, local_viewer=scene.light_model.local_viewer,
        toward_eye=eye_vector(V[None], scene.light_model.local_viewer).reshape(-1, 3)[0],
        separate_specular=scene.light_model.color_control == "separate_specular_color",
        terms=terms, lights=lights, result=result,
    )


# ---- text: the tooltip, Copy, and `lighting-lab probe` ----


def triple(values: np.ndarray) -> str:
    return "(" + ", ".join(f"{float(v):.3f}" for v in values) + ")"


def text_lines(r: Readout, shading: Shading) -> list[str]:
    """The readout as lines of plain text, the equation written out with the numbers of this point."""
    viewer = (_("VP_e = {VP_e}  (local viewer: toward the eye)") if r.local_viewer
              else _("VP_e = {VP_e}  (infinite viewer: (0, 0, 1))"))
    lines = [
        _("{face} at V = {V}, n = {n}  (eye space)").format(face=face_word(r.face), V=triple(r.position),
                                                            n=triple(r.normal)),
        viewer.format(VP_e=triple(r.toward_eye)),
        _(help_text.PROBE_NOTE[shading]),
        "c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ a_cm*a_cli + (n⊙VP_pli) d_cm*d_cli + f_i (n⊙ĥ_i)^s_rm s_cm*s_cli ]",
    ]
    for term in r.terms:
        state = "" if term.on else "   " + _("[switched off: adds nothing]")
        lines.append(f"  {term.symbol:<44} {triple(term.value)}{state}")
    for f in r.lights:
        lines.append(f"GL_LIGHT{f.index} ({kind_word(f.kind)}): VP_pl{f.index} = {triple(f.VP)}")
        if f.distance is not None and f.denominator is not None:
            lines.append("  " + _("‖VP_pli‖ = {distance};  k_0i + k_1i·d + k_2i·d² = {denominator};  "
                                  "att_i = {att} (eq. 2.4)").format(distance=f"{f.distance:.3f}",
                                                                     denominator=f"{f.denominator:.4f}",
                                                                     att=f"{f.att_formula:.4f}"))
        else:
            lines.append("  " + _("directional: att_i = 1 (eq. 2.4)"))
        lines.append(f"  {f.spot_reason}")
        lines.append(f"  n·VP_pli = {f.n_dot_vp:.4f} → n⊙VP_pli = {f.n_odot_vp:.4f}  (θ = {f.angle_to_light_deg:.1f}°)")
        lines.append(f"  ĥ_i = {triple(f.h)};  n·ĥ_i = {f.n_dot_h:.4f} → n⊙ĥ_i = {f.n_odot_h:.4f};  "
                     f"(n⊙ĥ_i)^s_rm = {f.specular_power:.4f}")
        lines.append(f"  {f.f_reason}")
    before = r.primary_sum + r.secondary_sum
    split = f"  (c_pri {triple(r.primary_sum)} + c_sec {triple(r.secondary_sum)})" if r.separate_specular else ""
    lines.append(_("sum before the clamp = {sum}").format(sum=triple(before)) + split)
    lines.append(_("c = {c}, alpha {alpha}  (each colour clamped to [0, 1], GL 2.1 §2.14.6)").format(
        c=triple(r.color[:3]), alpha=f"{r.color[3]:.3f}"))
    return lines


def as_json(r: Readout) -> dict[str, object]:
    """Every number of the readout keyed by its symbol (for `lighting-lab probe --json` and Export)."""
    def vec(v: np.ndarray) -> list[float]:
        return [float(x) for x in v]

    return {
        "V": vec(r.position), "n": vec(r.normal), "face": r.face, "VP_e": vec(r.toward_eye),
        "terms": [{"term": t.kind, "symbol": t.symbol, "light": t.light, "value": vec(t.value), "on": t.on}
                  for t in r.terms],
        "lights": [{
            "i": f.index, "kind": f.kind, "VP_pli": vec(f.VP), "‖VP_pli‖": f.distance,
            "k_0i + k_1i·d + k_2i·d²": f.denominator, "att_i": f.att, "att_i (eq. 2.4)": f.att_formula,
            "P_pliV·ŝ_dli": f.spot_cos, "cos(c_rli)": f.spot_cos_cutoff, "spot_i": f.spot,
            "spot_i (eq. 2.5)": f.spot_formula, "ĥ_i": vec(f.h), "n·VP_pli": f.n_dot_vp, "n⊙VP_pli": f.n_odot_vp,
            "n·ĥ_i": f.n_dot_h, "n⊙ĥ_i": f.n_odot_h, "f_i": f.f, "(n⊙ĥ_i)^s_rm": f.specular_power,
        } for f in r.lights],
        "c_pri before the clamp": vec(r.primary_sum), "c_sec before the clamp": vec(r.secondary_sum),
        "c_pri": vec(r.result.primary[0]), "c_sec": vec(r.result.secondary[0]), "c": vec(r.color),
    }


def object_scene(scene: Scene, index: int) -> Scene:
    """The scene with object `index` alone (scene.solo), or the scene itself where it holds one object: what the
    functions of one object read the object's material, normal rule and transform from."""
    return scene.solo(index) if len(scene.objects) > 1 else scene


def object_modelview(scene: Scene, index: int) -> np.ndarray:
    """Object `index`'s modelview M = View · steps · R · S (4, 4): object space to eye space (GL 2.1 §2.11.2)."""
    model_view: np.ndarray = view_matrix(scene.camera) @ model_matrix(scene.objects[index].transform)
    return model_view


def eye_normal(model_view: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """The eye normal (M⁻¹)ᵀn (3,) of the unit object normal n whose eye normal points along `direction` (3,):
    what GL's normal transformation makes of it (GL 2.1 §2.11.3), before its normal rule, with the length a scaled
    modelview gives it. n ∝ Mᵀ·direction, M the modelview's upper 3×3."""
    toward = np.asarray(direction, dtype=np.float64).reshape(3)
    n_object = safe_normalize((model_view[:3, :3].T @ toward)[None])[0]
    result: np.ndarray = normal_matrix(model_view) @ n_object
    return result


def pinned_readout(scene: Scene, pin: Pin | None) -> Readout | None:
    """The readout at a pin (world space), seen from the scene's camera, lit with the state of the object it is
    on: its material, its normal rule and the normal its modelview makes (a pin keeps only the normal's direction;
    its length under a scale comes from the object's transform, as GL_RESCALE_NORMAL or neither rule lights it).
    None without a pin (or with a pin on an object the scene no longer has)."""
    if pin is None or not 0 <= pin.object < len(scene.objects):
        return None
    V, n = to_eye_space(view_matrix(scene.camera), np.array(pin.position), np.array(pin.normal))
    n_eye = eye_normal(object_modelview(scene, pin.object), n[0])
    return readout(object_scene(scene, pin.object), V[0], n_eye, pin.face)


NORMAL_RULE_WORDS = {"none": N_("neither (the normal as transformed)"), "rescale_normal": "GL_RESCALE_NORMAL",
                     "normalize": "GL_NORMALIZE"}


def object_lines(scene: Scene, index: int) -> list[str]:
    """Object `index` as the Probe names it: its index and name or call, then its modelview M = View · steps · R · S
    written as the calls and as the matrix (4 rows), which takes its vertices and normals to eye space, where the
    lights already are (GL 2.1 §2.11.2, §2.11.3, §2.14.1)."""
    item = scene.objects[index]
    model_view = object_modelview(scene, index)
    calls = " · ".join(["View", *transform_calls(item.transform)])
    rule = item.transform.normals
    title = object_title(item, index) + (f" — {shape_text(item.shape)}" if item.name else "")
    lines = [_("on object {title}").format(title=title),
             _("M = {calls}: object space to eye space (GL 2.1 §2.11.2)").format(calls=calls)]
    lines += ["  [" + "  ".join(f"{value:8.3f}" for value in row) + " ]" for row in model_view]
    lines.append(_("V = M·p and n = (M⁻¹)^T·n_object (GL 2.1 §2.11.3), then {rule}").format(
        rule=_(NORMAL_RULE_WORDS[rule]) if rule == "none" else NORMAL_RULE_WORDS[rule]))
    lines.append(_("P_pli and ŝ_dli are in eye space already: a world light moved by View alone, an eye light as "
                   "given (glLight comes before the object's calls)"))
    return lines


VECTOR_LENGTH = 0.7  # how long the vectors at a pinned point are drawn, in world (= eye) units


@dataclass(frozen=True)
class Segment:
    """A vector of the equation drawn at the pinned point: from `start` to `end` (eye space)."""

    name: str  # "n", "VP", "VP_e", "h", "spot" (Lens.vectors)
    label: str  # what the view writes beside it, with its angle where one belongs
    start: np.ndarray  # (3,) eye space
    end: np.ndarray  # (3,) eye space
    light: int | None = None  # whose vector it is (drawn in that light's colour)
    dashed: bool = False  # a direction with no point behind it: the infinite viewer's (0, 0, 1)


def vector_segments(scene: Scene, r: Readout, length: float = VECTOR_LENGTH) -> list[Segment]:
    """The vectors the equation uses at the readout's point V, each drawn as a unit vector `length` long from V
    (n labelled with its length where a scale left it other than 1): n, VP_pli and ĥ_i per light, VP_e, and for
    a spot light its axis ŝ_dli drawn from the light (positional) to show the angle to the cutoff."""
    V = r.position
    normal_length = float(np.linalg.norm(r.normal))  # not 1 under a scale without GL_NORMALIZE (§2.11.3)
    shown = "n" if abs(normal_length - 1.0) < 1e-3 else f"n  ‖n‖ = {normal_length:.3g}"
    segments = [Segment("n", shown, V, V + length * safe_normalize(r.normal[None])[0])]
    viewer = _("VP_e (local viewer)") if r.local_viewer else _("VP_e = (0, 0, 1): viewer at infinity")
    segments.append(Segment("VP_e", viewer, V, V + length * r.toward_eye, dashed=not r.local_viewer))
    for f, eye_light in zip(r.lights, eye_space_lights(scene), strict=True):
        i = f.index
        label = _("VP_pl{i}  θ = {angle}° to n").format(i=i, angle=f"{f.angle_to_light_deg:.0f}")
        segments.append(Segment("VP", label, V, V + length * f.VP, i))
        if float(np.linalg.norm(f.h)) > 0.0:
            segments.append(Segment("h", f"ĥ_{i}  n·ĥ = {f.n_dot_h:.2f}", V, V + length * f.h, i))
        if f.spot_angle_deg is not None:
            cutoff = eye_light.light.spot_cutoff
            source = eye_light.position[:3] if eye_light.position[3] != 0.0 else V - 2.0 * length * f.VP
            label = _("ŝ_d{i}: {angle}° off the axis, cutoff {cutoff}°").format(
                i=i, angle=f"{f.spot_angle_deg:.0f}", cutoff=f"{cutoff:g}")
            segments.append(Segment("spot", label, source, source + length * eye_light.spot_direction, i))
    return segments


# ---- per vertex: the pixel is the three vertices' colours, interpolated ----


@dataclass(frozen=True)
class VertexBlend:
    """Per vertex (Gouraud, as GL 1.x/2.1 draws it) a pixel is not the equation at its point: it is the
    colours lit at the triangle's three vertices, interpolated (GL 2.1 §3.5.1), then summed (§3.9). Flat
    (glShadeModel(GL_FLAT), GL 2.1 §2.14.7) it is the colours of one of them, the provoking vertex: the last."""

    vertices: np.ndarray  # (3,) int, the triangle's rows of the mesh's positions and normals
    positions: np.ndarray  # V_k (3, 3), the vertices, eye space
    normals: np.ndarray  # n_k (3, 3), unit, eye space, as the face is lit: −n_k on a two-sided back face, the
    # convention of Readout.normal (probe --json's "n" and the blend's "n_k" agree)
    face: Face  # the face GL selects for the whole triangle from its window-space orientation
    primary: np.ndarray  # c_pri at each vertex (3, 4), clamped to [0, 1] (GL 2.1 §2.14.6)
    secondary: np.ndarray  # c_sec at each vertex (3, 4), clamped; (0, 0, 0, 1) under single colour
    weights: np.ndarray  # w_k (3,), Σ w_k = 1: the barycentric coordinates of the point in the eye-space
    # triangle, which are GL's perspective-correct weights at the pixel (per vertex; flat uses none)
    flat: bool = False  # flat shading: the pixel is the provoking vertex's colours, not a blend

    @property
    def shading_weights(self) -> np.ndarray:
        """(3,) what each vertex gives the pixel: w_k per vertex; flat, 1 for the provoking vertex, else 0."""
        return np.eye(3)[PROVOKING_VERTEX] if self.flat else self.weights

    @property
    def primary_blend(self) -> np.ndarray:
        """(4,) Σ_k w_k·c_pri,k: the interpolated primary colour (flat: the provoking vertex's)."""
        blended: np.ndarray = self.shading_weights @ self.primary
        return blended

    @property
    def secondary_blend(self) -> np.ndarray:
        """(4,) Σ_k w_k·c_sec,k: the interpolated secondary colour (flat: the provoking vertex's)."""
        blended: np.ndarray = self.shading_weights @ self.secondary
        return blended

    @property
    def color(self) -> np.ndarray:
        """(4,) the pixel: clamp(Σ w_k·c_pri,k + Σ w_k·c_sec,k), alpha from c_pri (GL 2.1 §3.9); flat, the
        provoking vertex's clamp(c_pri + c_sec)."""
        color: np.ndarray = color_sum(self.primary_blend[None], self.secondary_blend[None])[0]
        return color


def barycentric(triangle: np.ndarray, point: np.ndarray) -> np.ndarray:
    """The weights w (3,), Σ w = 1, with Σ w_k·triangle[k] = `point` (3,) projected onto the plane of
    `triangle` (3, 3); negative outside it."""
    a, b, c = np.asarray(triangle, dtype=np.float64).reshape(3, 3)
    p = np.asarray(point, dtype=np.float64).reshape(3)
    normal = np.cross(b - a, c - a)
    area2 = float(normal @ normal)  # (2 × the area)²
    if area2 == 0.0:
        raise ValueError("the triangle has no area, so a point in it has no barycentric coordinates")
    w_a = float(np.cross(b - p, c - p) @ normal) / area2
    w_b = float(np.cross(c - p, a - p) @ normal) / area2
    return np.array([w_a, w_b, 1.0 - w_a - w_b])


def vertex_blend(scene: Scene, mesh_positions: np.ndarray, mesh_normals: np.ndarray,
                 triangle_vertices: np.ndarray, position_eye: np.ndarray, face: Face, flat: bool = False,
                 mesh_colors: np.ndarray | None = None) -> VertexBlend:
    """How per-vertex (or, `flat`, flat) shading colours the point `position_eye` (3,), eye space, of one
    triangle.

    mesh_positions, mesh_normals: (N, 3) the object's mesh, object space; triangle_vertices: (3,)
    the triangle's rows of them (a row of Mesh.indices, in its order: the last is flat's provoking vertex);
    face: the face drawn there; mesh_colors: (N, 4) the mesh's own colours (Mesh.colors), which the pattern
    "mesh" gives the vertices. Each vertex is lit with evaluate, the front or back colour as GL selects
    (the per_vertex shader's twin).
    """
    vertices = np.asarray(triangle_vertices, dtype=np.int64).reshape(3)
    view = view_matrix(scene.camera)
    model_view = view @ model_matrix(scene.transform)  # the object's modelview (GL 2.1 §2.11.3)
    positions = np.asarray(mesh_positions, dtype=np.float64)[vertices] @ model_view[:3, :3].T + model_view[:3, 3]
    normals = np.asarray(mesh_normals, dtype=np.float64)[vertices] @ normal_matrix(model_view).T
    colors = vertex_colors(np.asarray(mesh_positions), scene.vertex_color, mesh_colors)[vertices]  # whole mesh
    lit = evaluate(scene, positions, normals, face, view, colors=colors)  # evaluate takes −n itself
    as_lit = -1.0 if face == "back" and scene.light_model.two_side else 1.0
    return VertexBlend(vertices=vertices, positions=positions, normals=as_lit * safe_normalize(normals), face=face,
                       primary=lit.primary, secondary=lit.secondary, weights=barycentric(positions, position_eye),
                       flat=flat)


def triangle_blend(scene: Scene, triangle: int, position_eye: np.ndarray, face: Face, flat: bool = False
                   ) -> VertexBlend:
    """vertex_blend on triangle `triangle` (a row of Mesh.indices, as the renderer's probe names it) of the
    scene's object, at its tessellation."""
    mesh = object_mesh(scene.shape, scene.folder)
    assert mesh.normals is not None, "a probe never hits lines"
    return vertex_blend(scene, mesh.positions, mesh.normals, mesh.indices[triangle], position_eye, face, flat,
                        mesh.colors if isinstance(mesh, Mesh) else None)


def pixel_blend(scene: Scene, shading: Shading, triangle: int, position_eye: np.ndarray, face: Face
                ) -> VertexBlend | None:
    """What makes the pixel at `position_eye` of triangle `triangle` in `shading`: the vertices' blend per
    vertex, the provoking vertex flat, None per fragment (there the pixel is the equation at the point)."""
    if shading == "per_fragment":
        return None
    return triangle_blend(scene, triangle, position_eye, face, flat=shading == "flat")


def blend_lines(blend: VertexBlend) -> list[str]:
    """The blend as lines of plain text: each vertex's colours and weight (flat: which one is provoking),
    and the pixel."""
    if blend.flat:
        return _flat_lines(blend)
    lines = [_("per vertex (Gouraud, as GL 1.x/2.1 draws it) the pixel is not the equation at V: it is "
               "interpolated from the three vertices' colours, with w_k the barycentric coordinates of V in the "
               "triangle (perspective-correct, GL 2.1 §3.5.1)")]
    for k in range(3):
        lines.append("  " + _("vertex {k} (#{row}) at V = {V}, w_{k} = {weight}:  c_pri = {c_pri}, c_sec = {c_sec}"
                              ).format(k=k + 1, row=int(blend.vertices[k]), V=triple(blend.positions[k]),
                                       weight=f"{blend.weights[k]:.4f}", c_pri=triple(blend.primary[k, :3]),
                                       c_sec=triple(blend.secondary[k, :3])))
    lines.append(_("pixel = clamp(Σ w_k·c_pri + Σ w_k·c_sec) = clamp({c_pri} + {c_sec}) = {c}  (colour sum, "
                   "GL 2.1 §3.9)").format(c_pri=triple(blend.primary_blend[:3]),
                                          c_sec=triple(blend.secondary_blend[:3]), c=triple(blend.color[:3])))
    return lines


def _flat_lines(blend: VertexBlend) -> list[str]:
    k_provoking = PROVOKING_VERTEX + 1
    lines = [_("flat (glShadeModel(GL_FLAT), GL 2.1 §2.14.7) the pixel is not the equation at V: the whole "
               "triangle takes the colours of its provoking vertex, vertex {k}, the last of its three"
               ).format(k=k_provoking)]
    for k in range(3):
        mark = "  " + _("← provoking: the triangle's colour") if k == PROVOKING_VERTEX else ""
        lines.append("  " + _("vertex {k} (#{row}) at V = {V}:  c_pri = {c_pri}, c_sec = {c_sec}").format(
            k=k + 1, row=int(blend.vertices[k]), V=triple(blend.positions[k]), c_pri=triple(blend.primary[k, :3]),
            c_sec=triple(blend.secondary[k, :3])) + mark)
    lines.append(_("pixel = clamp(c_pri_{k} + c_sec_{k}) = clamp({c_pri} + {c_sec}) = {c}  (colour sum, GL 2.1 §3.9)"
                   ).format(k=k_provoking, c_pri=triple(blend.primary_blend[:3]),
                            c_sec=triple(blend.secondary_blend[:3]), c=triple(blend.color[:3])))
    return lines


def shown_lines(r: Readout, shown: np.ndarray, blend: VertexBlend | None = None) -> list[str]:
    """The colour a rendered image shows at the probed pixel, `shown` (3,) 8-bit, beside the equation's
    value at the point, and per vertex (`blend` given) beside the vertices' blend the pixel really is."""
    pixel = np.asarray(shown, dtype=np.float64).reshape(3)
    eight_bit = ", ".join(str(int(v)) for v in pixel)
    lines = [_("shown at the pixel = ({eight_bit})/255 = {shown}").format(eight_bit=eight_bit,
                                                                         shown=triple(pixel / 255.0))]
    c = triple(r.color[:3])
    if blend is None:
        lines.append("  " + _("the equation at V: c = {c}  (per fragment the pixel is c, in 8 bits)").format(c=c))
    elif blend.flat:
        lines.append("  " + _("the provoking vertex's colour: {blend}  (flat the pixel is vertex {k}'s colour, in "
                              "8 bits; the equation at V gives c = {c})").format(
            blend=triple(blend.color[:3]), k=PROVOKING_VERTEX + 1, c=c))
    else:
        lines.append("  " + _("the vertices' blend: {blend}  (per vertex the pixel is this blend, in 8 bits; the "
                              "equation at V gives c = {c})").format(blend=triple(blend.color[:3]), c=c))
    return lines


def blend_json(blend: VertexBlend) -> dict[str, object]:
    """The blend's numbers keyed by their symbols (k = 1, 2, 3 in each list); flat, the provoking vertex's k
    and its colour instead of the interpolated sums."""
    data: dict[str, object] = {
        "vertices": [int(v) for v in blend.vertices], "face": blend.face,
        "V_k": blend.positions.tolist(), "n_k": blend.normals.tolist(), "w_k": blend.weights.tolist(),
        "c_pri_k": blend.primary.tolist(), "c_sec_k": blend.secondary.tolist(),
    }
    if blend.flat:
        return data | {"provoking k": PROVOKING_VERTEX + 1, "c (provoking vertex)": blend.color.tolist()}
    return data | {"Σ w_k·c_pri_k": blend.primary_blend.tolist(), "Σ w_k·c_sec_k": blend.secondary_blend.tolist(),
                   "c (interpolated)": blend.color.tolist()}


CSV_HEADER = ("symbol", "light", "r or x", "g or y", "b or z", "value")


def as_csv(r: Readout, shown: np.ndarray | None = None, blend: VertexBlend | None = None) -> str:
    """The readout as CSV text, one row per symbol with as_json's keys, every number at full precision: a
    colour or a vector fills the three component columns (a colour's alpha goes into value), a number fills
    value, a term's value is its switch (on/off). With `shown` (3,) 8-bit and `blend`, their rows follow."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_HEADER)

    def row(symbol: str, light: int | None, value: object) -> None:
        cells: list[object] = [symbol, "" if light is None else light]
        if isinstance(value, list) and len(value) in (3, 4):
            cells += [float(v) for v in value[:3]] + ([float(value[3])] if len(value) == 4 else [""])
        elif isinstance(value, float):
            cells += ["", "", "", value]
        else:
            cells += ["", "", "", "" if value is None else value]
        writer.writerow(cells)

    data = as_json(r)
    for key in ("face", "V", "n", "VP_e"):
        row(key, None, data[key])
    for term in r.terms:
        writer.writerow([term.symbol, "" if term.light is None else term.light,
                         *(float(v) for v in term.value), "on" if term.on else "off"])
    for f, factors in zip(r.lights, cast(list[dict[str, object]], data["lights"]), strict=True):
        for key, value in factors.items():
            if key != "i":
                row(key, f.index, value)
    for key in ("c_pri before the clamp", "c_sec before the clamp", "c_pri", "c_sec", "c"):
        row(key, None, data[key])
    if blend is not None:
        for k in range(3):
            row(f"V_{k + 1} (vertex #{int(blend.vertices[k])})", None, blend.positions[k].tolist())
            row(f"w_{k + 1}", None, float(blend.weights[k]))
            row(f"c_pri_{k + 1}", None, blend.primary[k].tolist())
            row(f"c_sec_{k + 1}", None, blend.secondary[k].tolist())
        row("c (provoking vertex)" if blend.flat else "c (interpolated)", None, blend.color.tolist())
    if shown is not None:
        row("shown (8-bit/255)", None, [float(v) / 255.0 for v in np.asarray(shown).reshape(3)])
    return out.getvalue()
