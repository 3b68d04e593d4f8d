"""The OpenGL 2.1 lighting equation (GL 2.1 §2.14.1) in numpy: the executable spec of shaders/lighting.glsl.

Pure core: must not import moderngl, glfw or imgui_bundle. Each function of the GLSL has a twin of the same
name here (safe_normalize, scaled_normal, tracked_material, light_vector, attenuation, spot_factor, eye_vector,
half_vector, diffuse_factor, specular_switch, specular_factor, lit_colors, color_sum; tests/test_twins.py checks
it), and one name means one quantity in both: n_dot_vp is the unclamped n·VP_pli, n_odot_vp the clamped
n⊙VP_pli, likewise n_dot_h and n_odot_h. The factor view is a branch of lit_colors in both. All vectors are in
eye space; arrays are float64, vectorised over N.

Where GL leaves a result undefined, this module (and its GLSL twin) gives it one meaning, so that no legal
scene (app.model's rules) yields NaN or inf: a unit vector of a zero vector is 0 (VP_pli at the light
itself, ĥ_i when the light shines straight at the viewer, VP_e at the eye), and att_i's denominator
k0 + k1·d + k2·d² is taken as at least ATTENUATION_DENOMINATOR_MIN, so att_i ≤ 10⁶ where GL would divide
by (nearly) zero. Both only touch points at or next to a light, or straight behind it for the viewer.

    c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ a_cm*a_cli + (n⊙VP_pli) d_cm*d_cli + f_i (n⊙ĥ_i)^s_rm s_cm*s_cli ]
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from app.core.camera import light_in_eye_space, model_matrix, normal_matrix, rescale_factor, unit, view_matrix
from app.core.geometry import vertex_colors
from app.core.model import (
    ATTENUATION_DENOMINATOR_MIN,
    SPECULAR_FACTOR_MAX,
    ColorMaterialMode,
    Light,
    LightModel,
    Material,
    NormalRule,
    Scene,
    Terms,
)

FloatArray = NDArray[np.float64]
Face = Literal["front", "back"]
FactorView = Literal["attenuation", "spot"]  # the factor view of lit_colors: that factor alone
FKey = Literal["n_dot_vp", "n_dot_h", "none"]
SpecularVector = Literal["half", "reflection"]

NO_SPOT = -1.0  # spot_cos_cutoff for c_rli = 180 (no spot), as GLSL 1.20's gl_LightSource[i].spotCosCutoff
# evaluate lights this many vertices at a time, so that each term's temporaries (256 KiB an array) stay in the
# CPU's cache; every step is row by row, so the result does not depend on it. 32768 rather than 16384: about a
# tenth less time at 1M × 8 lights on 2 cores (fewer numpy calls; runs that alternate the two)
CHUNK_ROWS = 32_768


@dataclass(frozen=True)
class Equation:
    """Which equation lit_colors evaluates: GL's (the default), or a figure's variant of it (app/core/equations.py).

    GL 2.1 eq. 2.2 keys f_i on n·VP_pli and eq. 2.3 takes the half vector ĥ_i; att_i (eq. 2.4) is not clamped.
    """

    f_key: FKey = "n_dot_vp"  # f_i = 1 where this is > 0: n·VP_pli (GL), n·ĥ_i (the student's rule), none (f_i = 1)
    specular_vector: SpecularVector = "half"  # the highlight's cosine: n·ĥ_i, or R·VP_e with R reflection_vector
    clamp_attenuation: bool = False  # the textbook's f_att = min(att_i, 1) in place of att_i


GL_EQUATION = Equation()


@dataclass(frozen=True)
class EyeLight:
    """One enabled light, reduced to what the equation uses, in eye space (uploaded as-is to the GPU)."""

    index: int  # i of GL_LIGHTi
    position: FloatArray  # P_pli (4,), eye space: (x/w, y/w, z/w, 1) for a point, (unit xyz, 0) for a direction
    spot_direction: FloatArray  # ŝ_dli (3,), unit, eye space
    spot_cos_cutoff: float  # cos(c_rli), or NO_SPOT when c_rli = 180
    is_spot: bool  # c_rli ≠ 180
    light: Light  # the scene's light, for its colours, exponent and attenuation factors


def eye_space_lights(scene: Scene, view: FloatArray | None = None) -> list[EyeLight]:
    """The enabled lights of `scene` in eye space. `view` defaults to the scene camera's view matrix."""
    if view is None:
        view = view_matrix(scene.camera)
    lights = []
    for index, light in enumerate(scene.lights):
        if not light.enabled:
            continue
        position, direction = light_in_eye_space(light, view)
        lights.append(EyeLight(
            index=index,
            position=dehomogenize(position),
            spot_direction=unit(direction),
            spot_cos_cutoff=cos_cutoff(light.spot_cutoff) if light.is_spot else NO_SPOT,
            is_spot=light.is_spot,
            light=light,
        ))
    return lights


def dehomogenize(position: FloatArray) -> FloatArray:
    """P_pli (4,) as the equation uses it: the point (x/w, y/w, z/w, 1), or the unit direction (xyz, 0)."""
    if position[3] == 0.0:
        return np.append(unit(position[:3]), 0.0)
    return np.append(position[:3] / position[3], 1.0)


def cos_cutoff(spot_cutoff_deg: float) -> float:
    """cos(c_rli), exactly 0 at 90° (math.cos gives 6e-17, which would put the 90° boundary outside)."""
    if spot_cutoff_deg == 90.0:
        return 0.0
    return max(math.cos(math.radians(spot_cutoff_deg)), 0.0)


# ---- one function per term, twins of shaders/lighting.glsl ----


def dot(a: FloatArray, b: FloatArray) -> FloatArray:
    """Row-wise dot product of (N, 3) arrays (or an (N, 3) array and a (3,) vector): shape (N,)."""
    result: FloatArray = a[..., 0] * b[..., 0]  # written out: several times faster than einsum for 3 terms
    result += a[..., 1] * b[..., 1]
    result += a[..., 2] * b[..., 2]
    return result


def safe_normalize(v: FloatArray) -> FloatArray:
    """Unit vectors along the rows of v (N, 3); a zero row stays 0 (its direction is undefined)."""
    return _unit_and_length(v)[0]


def _unit_and_length(v: FloatArray) -> tuple[FloatArray, FloatArray]:
    """safe_normalize(v) (N, 3) and the lengths ‖v‖ (N,) it divided by, computed once for both."""
    length = np.sqrt(dot(v, v))
    inverse = np.divide(1.0, length, out=np.zeros_like(length), where=length > 0.0)
    return v * inverse[..., None], length


def scaled_normal(n: FloatArray, rule: NormalRule, rescale: float) -> FloatArray:
    """The eye normal (N, 3) the equation uses, from (M⁻¹)ᵀn (N, 3) by GL's rule (GL 2.1 §2.11.3): "normalize"
    (GL_NORMALIZE) makes it unit; "rescale_normal" (GL_RESCALE_NORMAL) multiplies it by `rescale`, the f of
    camera.rescale_factor; "none" leaves it as transformed, so every dot product with it scales by its length."""
    if rule == "normalize":
        return safe_normalize(n)
    if rule == "rescale_normal":
        return n * rescale
    return n


def used_normals(scene: Scene, normals: FloatArray, view: FloatArray | None = None) -> FloatArray:
    """The normals (N, 3) the equation uses, from eye normals (M⁻¹)ᵀn (N, 3): scaled_normal by the scene's rule,
    GL_RESCALE_NORMAL's f from view · model (view: the camera's by default), as evaluate applies it."""
    rule = scene.transform.normals
    if rule != "rescale_normal":
        return scaled_normal(np.asarray(normals, dtype=np.float64), rule, 1.0)
    if view is None:
        view = view_matrix(scene.camera)
    rescale = rescale_factor(view @ model_matrix(scene.transform))
    return scaled_normal(np.asarray(normals, dtype=np.float64), rule, rescale)


@dataclass(frozen=True)
class TrackedMaterial:
    """A face's material with ColorMaterial applied: each colour (4,) for the whole object, or (N, 4), the
    vertices' current colours, where glColorMaterial's mode tracks it."""

    emission: FloatArray
    ambient: FloatArray
    diffuse: FloatArray
    specular: FloatArray
    shininess: float


AnyMaterial = Material | TrackedMaterial
TRACKED_COLORS: dict[ColorMaterialMode, tuple[str, ...]] = {
    "emission": ("emission",), "ambient": ("ambient",), "diffuse": ("diffuse",), "specular": ("specular",),
    "ambient_and_diffuse": ("ambient", "diffuse"),
}


def tracked_material(material: Material, color: FloatArray, mode: ColorMaterialMode) -> TrackedMaterial:
    """`material` with the colour(s) glColorMaterial's `mode` names replaced by the current colour `color`
    (N, 4) (GL 2.1 §2.14.3): e_cm, a_cm, d_cm (its alpha then is the lit alpha), s_cm, or a_cm and d_cm."""
    colors = {key: np.asarray(getattr(material, key), dtype=np.float64)
              for key in ("emission", "ambient", "diffuse", "specular")}
    for key in TRACKED_COLORS[mode]:
        colors[key] = np.asarray(color, dtype=np.float64)
    return TrackedMaterial(shininess=material.shininess, **colors)


def light_vector(position: FloatArray, V: FloatArray) -> tuple[FloatArray, FloatArray]:
    """VP_pli (N, 3), the unit vector from V to the light, and the distance ‖VP_pli‖ (N,), eye space.

    position: P_pli as `dehomogenize` gives it. Directional light (w = 0): VP_pli = P.xyz (unit) for every
    vertex, distance 0 (unused: att_i = 1). Positional light: VP_pli points to P.xyz; 0 at the light itself.
    """
    if position[3] == 0.0:
        return np.broadcast_to(position[:3], V.shape), np.zeros(len(V))
    return _unit_and_length(position[:3] - V)


def attenuation(light: Light, distance: FloatArray) -> FloatArray:
    """att_i (N,): 1/(k0 + k1·d + k2·d²) for a positional light, exactly 1 for a directional one (eq. 2.4).

    A denominator below ATTENUATION_DENOMINATOR_MIN (only at or next to the light with k0 ≈ 0) counts as
    that minimum, so att_i ≤ 10⁶ and is never 1/0.
    """
    if light.is_directional:
        return np.ones_like(distance)
    k0, k1, k2 = light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation
    denominator = k1 * distance + k0  # k0 + k1·d, then + k2·d², in place
    denominator += k2 * distance * distance
    np.maximum(denominator, ATTENUATION_DENOMINATOR_MIN, out=denominator)
    return np.divide(1.0, denominator, out=denominator)


def spot_factor(eye_light: EyeLight, VP: FloatArray) -> FloatArray:
    """spot_i (N,) (eq. 2.5): 1 when c_rli = 180, for any light; else (P_pliV⊙ŝ_dli)^s_rli inside the
    cone (cosine ≥ cos c_rli) and 0 outside. Directional lights get it too: one constant for all V."""
    if not eye_light.is_spot:
        return np.ones(len(VP))
    cos_angle = dot(VP, -eye_light.spot_direction)  # P_pliV·ŝ_dli, P_pliV = −VP_pli
    # The cone test uses the unclamped cosine, where eq. 2.5 writes the clamped P_pliV⊙ŝ_dli: a deviation
    # shared with Mesa, visible only at c_rli = 90 with s_rli = 0 (eq. 2.5 as written would light the whole
    # half-space behind the light there, since 0 ≥ cos 90°).
    inside = cos_angle >= eye_light.spot_cos_cutoff
    exponent = eye_light.light.spot_exponent
    if exponent == 0.0:
        return inside.astype(np.float64)
    in_cone = _power(np.maximum(cos_angle, 0.0, out=cos_angle), exponent)
    in_cone *= inside  # 0 outside the cone
    return in_cone


def eye_vector(V: FloatArray, local_viewer: bool) -> FloatArray:
    """VP_e, the unit vector from V toward the viewer: normalised −V (N, 3) for a local viewer, else
    (0, 0, 1) (3,), the viewer at (0, 0, ∞)."""
    return safe_normalize(-V) if local_viewer else np.array([0.0, 0.0, 1.0])


def half_vector(VP: FloatArray, toward_eye: FloatArray) -> FloatArray:
    """ĥ_i (N, 3), unit (eq. 2.3): normalised VP_pli + VP_e. Where the light shines straight at the
    viewer h_i = 0 and the spec leaves ĥ_i undefined; it is taken as 0 here (no highlight, as Mesa)."""
    return safe_normalize(VP + toward_eye)


def diffuse_factor(n_dot_vp: FloatArray) -> FloatArray:
    """n⊙VP_pli = max(n·VP_pli, 0) (N,): Lambert's cosine, from the unclamped n·VP_pli."""
    return np.maximum(n_dot_vp, 0.0)


def specular_switch(n_dot_vp: FloatArray) -> FloatArray:
    """f_i (N,) (eq. 2.2): 1 where n⊙VP_pli ≠ 0, i.e. n·VP_pli > 0 (the light is in front of the
    surface), else 0. Keyed on n·VP, NOT on n·h: a light behind the surface gives no highlight."""
    return (n_dot_vp > 0.0).astype(np.float64)


def specular_key(n_dot_vp: FloatArray, n_dot_h: FloatArray, f_key: FKey) -> FloatArray:
    """What f_i is keyed on (N,): GL's n·VP_pli (eq. 2.2), the student's n·ĥ_i, or 1 (no f_i: f_i = 1)."""
    if f_key == "n_dot_h":
        return n_dot_h
    if f_key == "none":
        return np.ones_like(n_dot_vp)
    return n_dot_vp


def reflection_vector(VP: FloatArray, n: FloatArray) -> FloatArray:
    """R (N, 3), VP_pli reflected about n: 2(n·VP_pli)n − VP_pli, eye space (unit when both are)."""
    return 2.0 * dot(n, VP)[..., None] * n - VP


def specular_factor(n_dot_vp: FloatArray, n_dot_h: FloatArray, shininess: float) -> FloatArray:
    """f_i·(n⊙ĥ_i)^s_rm (N,) from the unclamped n·VP_pli and n·ĥ_i. s_rm is a scalar exponent; 0⁰ = 1, so
    with s_rm = 0 the factor is f_i even where n⊙ĥ_i = 0. At most SPECULAR_FACTOR_MAX (a long normal)."""
    f = specular_switch(n_dot_vp)
    if shininess == 0.0:
        return f
    n_odot_h = np.maximum(n_dot_h, 0.0)  # n⊙ĥ_i
    f *= _power(n_odot_h, shininess)
    np.minimum(f, SPECULAR_FACTOR_MAX, out=f)
    return f


def _power(base: FloatArray, exponent: float) -> FloatArray:
    """base^exponent (N,) for base ≥ 0 and exponent > 0 (s_rm, s_rli: 0–128), equal to np.power's within a few
    ulp, at a fraction of its cost."""
    if float(exponent).is_integer() and exponent <= 128.0:
        return _whole_power(base, int(exponent))
    # At base 0 np.power leaves its vector loop for a slow path (5× slower over a clamped cosine that is 0 at
    # half the points), so 0 is raised as 1 and the result set to 0 there.
    is_zero = base == 0.0
    result: FloatArray = np.power(base + is_zero, exponent)
    result *= ~is_zero
    return result


def _whole_power(base: FloatArray, exponent: int) -> FloatArray:
    """base^exponent (N,) for a whole exponent ≥ 1 by repeated squaring: at most 14 multiplications for 128."""
    result: FloatArray | None = None
    square = base  # base^(2^k)
    while True:
        if exponent & 1:
            result = square.copy() if result is None else np.multiply(result, square, out=result)
        exponent >>= 1
        if exponent == 0:
            assert result is not None
            return result
        square = square * square if square is base else np.multiply(square, square, out=square)


# ---- the whole equation ----


@dataclass(frozen=True)
class LightTerms:
    """What light i contributes at each of N vertices, with every factor of its term.

    Each RGB contribution is a per-vertex scale (N,) times a colour product (3,); the properties
    `ambient`, `diffuse` and `specular` give them as (N, 3) arrays.
    """

    index: int  # i of GL_LIGHTi
    att: FloatArray  # att_i (N,), 1 where the attenuation switch is off
    spot: FloatArray  # spot_i (N,), 1 where the spot switch is off
    n_odot_vp: FloatArray  # n⊙VP_pli (N,), clamped at 0
    n_odot_h: FloatArray  # n⊙ĥ_i (N,), clamped at 0
    f: FloatArray  # f_i (N,)
    ambient_scale: FloatArray  # att·spot (N,); 0 where the ambient switch is off
    diffuse_scale: FloatArray  # att·spot·(n⊙VP_pli) (N,); 0 where the diffuse switch is off
    specular_scale: FloatArray  # att·spot·f_i·(n⊙ĥ_i)^s_rm (N,); 0 where the specular switch is off
    ambient_color: FloatArray  # a_cm*a_cli (3,), or (N, 3) where ColorMaterial tracks a_cm
    diffuse_color: FloatArray  # d_cm*d_cli (3,), or (N, 3) where ColorMaterial tracks d_cm
    specular_color: FloatArray  # s_cm*s_cli (3,), or (N, 3) where ColorMaterial tracks s_cm

    @property
    def ambient(self) -> FloatArray:
        """att·spot·a_cm*a_cli (N, 3)."""
        return self.ambient_scale[:, None] * self.ambient_color

    @property
    def diffuse(self) -> FloatArray:
        """att·spot·(n⊙VP_pli) d_cm*d_cli (N, 3)."""
        return self.diffuse_scale[:, None] * self.diffuse_color

    @property
    def specular(self) -> FloatArray:
        """att·spot·f_i (n⊙ĥ_i)^s_rm s_cm*s_cli (N, 3)."""
        return self.specular_scale[:, None] * self.specular_color


@dataclass(frozen=True)
class LitColors:
    """What lit_colors gives at N vertices: c_pri and c_sec, and every term they were summed from."""

    primary: FloatArray  # (N, 4) c_pri, clamped to [0, 1]
    secondary: FloatArray  # (N, 4) c_sec, clamped; (0,0,0,1) under single_color
    emission: FloatArray  # (N, 3) e_cm (a read-only broadcast view unless tracked); 0 where the switch is off
    global_ambient: FloatArray  # (N, 3) a_cm*a_cs (a read-only broadcast view unless tracked); 0 where off
    lights: list[LightTerms]  # one per enabled light, in index order


@dataclass(frozen=True)
class LightingResult(LitColors):
    """The lit colour of N vertices and every term that made it (unclamped, RGB, unless stated)."""

    color: FloatArray  # (N, 4) the final colour: color_sum(c_pri, c_sec), alpha = d_cm alpha


def material_for(scene: Scene, face: Face) -> Material:
    """The back material lights back faces only in two-sided mode; otherwise the front one does."""
    if face == "back" and scene.light_model.two_side:
        return scene.material.back
    return scene.material.front


def rgb(color: list[float] | FloatArray) -> FloatArray:
    """The RGB of a colour: (3,) of one RGBA colour, (N, 3) of per-vertex colours (N, 4)."""
    return np.asarray(color, dtype=np.float64)[..., :3]


def light_terms(
    eye_light: EyeLight, material: AnyMaterial, terms: Terms, V: FloatArray, n: FloatArray, toward_eye: FloatArray,
    equation: Equation = GL_EQUATION,
) -> LightTerms:
    """Light i's term of the sum at N vertices V (N, 3) with unit normals n (N, 3), eye space: the body
    of lit_colors' loop over the lights. `equation` other than GL's changes f_i's key, the highlight's vector and
    att_i's clamp (LightTerms.att and .f stay GL's att_i and f_i; the scales are the equation's)."""
    light = eye_light.light
    VP, distance = light_vector(eye_light.position, V)  # VP_pli, unit, eye space
    count = len(V)
    att = attenuation(light, distance) if terms.attenuation else np.ones(count)
    spot = spot_factor(eye_light, VP) if terms.spot else np.ones(count)
    # att_i·spot_i scales all three terms, the per-light ambient included (the textbook's f_att: min(att_i, 1))
    scale = (np.minimum(att, 1.0) if equation.clamp_attenuation else att) * spot
    n_dot_vp = dot(n, VP)  # n·VP_pli, unclamped: f_i needs its sign
    n_dot_h = dot(n, half_vector(VP, toward_eye))  # n·ĥ_i, unclamped
    specular_cosine = (dot(reflection_vector(VP, n), np.broadcast_to(toward_eye, V.shape))
                       if equation.specular_vector == "reflection" else n_dot_h)  # n·ĥ_i or R·VP_e, unclamped
    specular = specular_factor(specular_key(n_dot_vp, n_dot_h, equation.f_key), specular_cosine, material.shininess)
    n_odot_vp = diffuse_factor(n_dot_vp)
    zero = np.zeros(count)
    return LightTerms(
        index=eye_light.index,
        att=att,
        spot=spot,
        n_odot_vp=n_odot_vp,
        n_odot_h=np.maximum(n_dot_h, 0.0),
        f=specular_switch(n_dot_vp),
        ambient_scale=scale if terms.ambient else zero,
        diffuse_scale=scale * n_odot_vp if terms.diffuse else zero,
        specular_scale=scale * specular if terms.specular else zero,
        ambient_color=rgb(material.ambient) * rgb(light.ambient),
        diffuse_color=rgb(material.diffuse) * rgb(light.diffuse),
        specular_color=rgb(material.specular) * rgb(light.specular),
    )


def _sum_of(scales: list[FloatArray], colors: list[FloatArray], count: int) -> FloatArray:
    """Σ_k scales[k] (N,) × colors[k] (3,) or (N, 3) as (N, 3), term by term in order, so that every row is
    rounded the same way whatever N is (a matrix product's rounding depends on N, and evaluate works in chunks)."""
    total, product = np.zeros((3, count)), np.empty((3, count))  # one row per channel, returned transposed
    for scale, color in zip(scales, colors, strict=True):
        total += np.multiply(color.T if color.ndim == 2 else color[:, None], scale, out=product)
    return total.T


def lit_colors(
    V: FloatArray,
    n: FloatArray,
    material: AnyMaterial,
    eye_lights: list[EyeLight],
    light_model: LightModel,
    terms: Terms,
    factor_view: FactorView | None = None,
    equation: Equation = GL_EQUATION,
    unclamped: bool = False,
) -> LitColors:
    """c_pri and c_sec (N, 4), each clamped to [0, 1] (GL 2.1 §2.14.6), at N vertices V (N, 3) with normals n
    (N, 3) as scaled_normal gives them, eye space, lit with `material` (the face's, tracked_material's where
    ColorMaterial applies).

    The GLSL twin reads eye_lights, light_model, terms and factor_view from its uniforms and writes only
    the two colours; this one also returns the terms they were summed from. factor_view "attenuation" or
    "spot" is the factor view: c_pri = Σ_i att_i·d_cli or Σ_i spot_i·d_cli (no material, no n⊙VP_pli),
    clamped, alpha 1, and c_sec = 0; the terms stay those of the lit colour. `equation`: GL's, or a figure's
    variant (light_terms). `unclamped`: c_pri = the whole sum before any clamp, alpha 1, c_sec = 0.
    """
    count = len(V)
    emission = rgb(material.emission) if terms.emission else np.zeros(3)  # e_cm
    global_ambient = rgb(material.ambient) * rgb(light_model.ambient) if terms.global_ambient else np.zeros(3)
    unlit = emission + global_ambient  # the scene colour, never attenuated
    toward_eye = eye_vector(V, light_model.local_viewer)  # VP_e, eye space
    lights = [light_terms(eye_light, material, terms, V, n, toward_eye, equation) for eye_light in eye_lights]
    ambient_and_diffuse = _sum_of(
        [t.ambient_scale for t in lights] + [t.diffuse_scale for t in lights],
        [t.ambient_color for t in lights] + [t.diffuse_color for t in lights], count)
    specular = _sum_of([t.specular_scale for t in lights], [t.specular_color for t in lights], count)

    alpha = np.clip(np.asarray(material.diffuse, dtype=np.float64)[..., 3], 0.0, 1.0)  # A is d_cm's alpha
    primary = np.empty((count, 4))
    secondary = np.zeros((count, 4))
    secondary[:, 3] = 1.0
    if factor_view is not None:
        factor_shown = _sum_of([t.spot if factor_view == "spot" else t.att for t in lights],
                               [rgb(eye_light.light.diffuse) for eye_light in eye_lights], count)
        np.clip(factor_shown, 0.0, 1.0, out=primary[:, :3])
        primary[:, 3] = 1.0
    elif unclamped:
        primary[:, :3] = unlit + ambient_and_diffuse + specular
        primary[:, 3] = 1.0
    elif light_model.color_control == "separate_specular_color":
        np.clip(unlit + ambient_and_diffuse, 0.0, 1.0, out=primary[:, :3])
        np.clip(specular, 0.0, 1.0, out=secondary[:, :3])
        primary[:, 3] = alpha
    else:
        np.clip(unlit + ambient_and_diffuse + specular, 0.0, 1.0, out=primary[:, :3])
        primary[:, 3] = alpha
    return LitColors(
        primary=primary,
        secondary=secondary,
        emission=np.broadcast_to(emission, (count, 3)),
        global_ambient=np.broadcast_to(global_ambient, (count, 3)),
        lights=lights,
    )


def color_sum(primary: FloatArray, secondary: FloatArray, unclamped: bool = False) -> FloatArray:
    """Colour sum (GL 2.1 §3.9): clamp(c_pri + c_sec) (N, 4), alpha from c_pri; not clamped if `unclamped`."""
    color = primary.copy()
    color[:, :3] = primary[:, :3] + secondary[:, :3]
    if not unclamped:
        np.clip(color[:, :3], 0.0, 1.0, out=color[:, :3])
    return color


def tracked_face(scene: Scene, face: Face) -> bool:
    """Whether ColorMaterial replaces colours of the material that lights `face` (the back material only lights
    back faces in two-sided mode; otherwise the front material, and glColorMaterial's front, does)."""
    color_material = scene.color_material
    side = "back" if face == "back" and scene.light_model.two_side else "front"
    return color_material.enabled and color_material.face in (side, "front_and_back")


def evaluate(
    scene: Scene,
    positions: FloatArray,
    normals: FloatArray,
    face: Face = "front",
    view: FloatArray | None = None,
    factor_view: FactorView | None = None,
    equation: Equation = GL_EQUATION,
    unclamped: bool = False,
    colors: FloatArray | None = None,
) -> LightingResult:
    """Light N vertices as GL would: lit_colors, then color_sum.

    positions: (N, 3) vertex positions V, eye space. normals: (N, 3) eye normals (M⁻¹)ᵀn, before GL's normal
    rule: scaled_normal applies the scene's (transform.normals; GL_RESCALE_NORMAL's f from view · model).
    face: "back" lights the back face (the back material and −n when two-sided; the front material and n
    otherwise, as GL does). view: world → eye (4, 4) for lights in "world" space; defaults to the scene camera's
    view matrix. factor_view: "attenuation" or "spot" gives the colours the renderer's factor view shows
    (lit_colors' branch), with the same terms. equation and unclamped: a figure's variant of the equation, and
    the sum before the clamp (lit_colors). colors: (N, 4) each vertex's current colour (glColor), which
    ColorMaterial tracks; default the scene's vertex_color.color at every vertex (evaluate_object gives the
    pattern's).

    More than CHUNK_ROWS vertices are lit in chunks of equal size (at most CHUNK_ROWS), on every core; the result is
    the same, bit for bit, as lighting them in one go.
    """
    V = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    normals = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    if view is None:
        view = view_matrix(scene.camera)
    material, eye_lights = material_for(scene, face), eye_space_lights(scene, view)
    flip = face == "back" and scene.light_model.two_side
    rule = scene.transform.normals
    rescale = rescale_factor(view @ model_matrix(scene.transform)) if rule == "rescale_normal" else 1.0
    tracked = tracked_face(scene, face)
    current = (np.broadcast_to(np.asarray(scene.vertex_color.color, dtype=np.float64), (len(V), 4))
               if colors is None else np.asarray(colors, dtype=np.float64).reshape(-1, 4))

    def lit_chunk(rows: slice) -> LitColors:
        n = scaled_normal(np.asfortranarray(normals[rows]), rule, rescale)  # eye space
        if flip:
            n = -n
        face_material = tracked_material(material, current[rows], scene.color_material.mode) if tracked else material
        # column-major: each coordinate of the chunk's (rows, 3) vectors is one contiguous run
        return lit_colors(np.asfortranarray(V[rows]), n, face_material, eye_lights, scene.light_model, scene.terms,
                          factor_view, equation, unclamped)

    count = len(V)
    if count <= CHUNK_ROWS:
        lit = lit_chunk(slice(0, count))
        return LightingResult(primary=lit.primary, secondary=lit.secondary, emission=lit.emission,
                              global_ambient=lit.global_ambient, lights=lit.lights,
                              color=color_sum(lit.primary, lit.secondary, unclamped))
    primary, secondary, color = np.empty((count, 4)), np.empty((count, 4)), np.empty((count, 4))
    per_vertex = {name: [np.empty(count) for _ in eye_lights] for name in _PER_VERTEX_TERMS}
    if tracked:  # the colour products differ from vertex to vertex too
        per_vertex |= {name: [np.empty((count, 3)) for _ in eye_lights] for name in _PRODUCTS}
        emission, global_ambient = np.empty((count, 3)), np.empty((count, 3))

    size = -(-count // -(-count // CHUNK_ROWS))  # chunks of at most CHUNK_ROWS, all alike: the cores share evenly

    def fill(start: int) -> LitColors:
        rows = slice(start, start + size)
        lit = lit_chunk(rows)
        primary[rows], secondary[rows] = lit.primary, lit.secondary
        color[rows] = color_sum(lit.primary, lit.secondary, unclamped)
        for name, arrays in per_vertex.items():
            for array, chunk_terms in zip(arrays, lit.lights, strict=True):
                array[rows] = getattr(chunk_terms, name)
        if tracked:
            emission[rows], global_ambient[rows] = lit.emission, lit.global_ambient
        return lit

    # numpy lets go of the GIL inside each operation, so chunks on other cores run while one thread is in Python
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        *_, lit = pool.map(fill, range(0, count, size))
    lights = []
    for i, chunk_terms in enumerate(lit.lights):  # untracked, the last chunk's colour products serve for all
        whole: dict[str, Any] = {name: arrays[i] for name, arrays in per_vertex.items()}
        lights.append(replace(chunk_terms, **whole))
    if not tracked:
        emission = np.broadcast_to(lit.emission[0], (count, 3))
        global_ambient = np.broadcast_to(lit.global_ambient[0], (count, 3))
    return LightingResult(primary=primary, secondary=secondary, emission=emission, global_ambient=global_ambient,
                          lights=lights, color=color)


def evaluate_object(
    scene: Scene,
    positions: FloatArray,
    normals: FloatArray,
    face: Face = "front",
    colors: FloatArray | None = None,
    mesh_colors: FloatArray | None = None,
) -> LightingResult:
    """Light N vertices given in object space, as GL does under the modelview M = View · R · S (the camera's view
    and the scene's transform): V = M·p, n = (M⁻¹)ᵀn (GL 2.1 §2.11.3), then evaluate with the scene's normal rule.

    positions, normals: (N, 3) object space. colors: (N, 4) the vertices' current colours; default the scene's
    pattern over these positions (geometry.vertex_colors; a gradient spans their x range), with `mesh_colors`
    (N, 4), the mesh's own colours (Mesh.colors), for the pattern "mesh".
    """
    positions = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    view = view_matrix(scene.camera)
    model_view = view @ model_matrix(scene.transform)
    V = positions @ model_view[:3, :3].T + model_view[:3, 3]
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3) @ normal_matrix(model_view).T
    if colors is None:
        colors = vertex_colors(positions, scene.vertex_color, mesh_colors)
    return evaluate(scene, V, n, face, view, colors=colors)


_PRODUCTS = ("ambient_color", "diffuse_color", "specular_color")
_PER_VERTEX_TERMS = ("att", "spot", "n_odot_vp", "n_odot_h", "f", "ambient_scale", "diffuse_scale", "specular_scale")
