"""The curves of the Plots view: att_i over d, spot_i over the angle off the spot axis, n⊙VP_pli and
f_i·(n⊙ĥ_i)^s_rm over the angle θ from n to VP_pli, and the same two as polar lobes.

Pure core: must not import moderngl, glfw or imgui_bundle. Every value is app.core.lighting's own function
called on an array of sample points, so a curve is the equation itself and not a second copy of it; `marked`
gives the pinned point's place on each curve from its analysis.Readout. Vectors are in eye space.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from app.core.analysis import LightFactors, Readout
from app.core.camera import unit
from app.core.lighting import (
    EyeLight,
    FloatArray,
    attenuation,
    diffuse_factor,
    dot,
    half_vector,
    specular_factor,
    specular_switch,
    spot_factor,
)
from app.core.model import Light

SAMPLES = 721  # points per curve: 0.25° steps over 180°
DISTANCE_MAX = 10.0  # the att_i plot's default d range, eye-space units (the default camera is 5 away)
F_CUT_DEG = 90.0  # θ where n·VP_pli = cos θ reaches 0: f_i = 0 beyond it (eq. 2.2)


# ---- att_i over d (eq. 2.4) ----


@dataclass(frozen=True)
class AttenuationCurve:
    """att_i over the distance d = ‖VP_pli‖ from a vertex to the light."""

    distance: FloatArray  # d (N,), eye-space units, from 0
    att: FloatArray  # att_i (N,) by eq. 2.4: 1/(k_0i + k_1i·d + k_2i·d²); 1 for a directional light
    textbook: FloatArray  # min(att_i, 1) (N,), the clamped form of textbooks (Foley et al.); GL does not clamp


def distance_range(marked_distance: float | None) -> float:
    """The d range of the att_i plot: DISTANCE_MAX, or more (a round number) to show a pin farther away."""
    if marked_distance is None or marked_distance <= 0.8 * DISTANCE_MAX:
        return DISTANCE_MAX
    step = 10.0 ** math.floor(math.log10(marked_distance))
    return math.ceil(1.25 * marked_distance / step) * step


def attenuation_curve(light: Light, d_max: float = DISTANCE_MAX, distance: FloatArray | None = None
                      ) -> AttenuationCurve:
    """att_i of `light` at SAMPLES distances over [0, d_max], or at the given `distance` (N,)."""
    d = np.linspace(0.0, d_max, SAMPLES) if distance is None else np.asarray(distance, dtype=np.float64)
    att = attenuation(light, d)
    return AttenuationCurve(distance=d, att=att, textbook=np.minimum(att, 1.0))


# ---- spot_i over the angle off the spot axis (eq. 2.5) ----


@dataclass(frozen=True)
class SpotCurve:
    """spot_i over the angle between the spot axis ŝ_dli and the ray P_pliV from the light to a vertex."""

    angle_deg: FloatArray  # (N,) degrees, 0 on the axis
    spot: FloatArray  # spot_i (N,) by eq. 2.5
    cutoff_deg: float | None  # c_rli; None when c_rli = 180 (spot_i = 1 at every angle)


def _perpendicular(v: FloatArray) -> FloatArray:
    """A unit vector (3,) perpendicular to the unit vector v (3,)."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(v[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    return unit(np.cross(v, helper))


def spot_curve(eye_light: EyeLight, angle_deg: FloatArray | None = None) -> SpotCurve:
    """spot_i of one light for rays at SAMPLES angles over [0°, 180°] off its axis (with the cutoff and the
    angle just past it among them, so the drop to 0 is drawn upright), or at the given `angle_deg` (N,).

    The rays P_pliV(α) = cos α·ŝ_dli + sin α·u (u ⟂ ŝ_dli) go to spot_factor as VP_pli = −P_pliV.
    """
    cutoff = eye_light.light.spot_cutoff if eye_light.is_spot else None
    if angle_deg is None:
        angles = np.linspace(0.0, 180.0, SAMPLES)
        if cutoff is not None:
            angles = np.union1d(angles, [cutoff, np.nextafter(cutoff, math.inf)])
    else:
        angles = np.asarray(angle_deg, dtype=np.float64)
    alpha = np.radians(angles)[:, None]
    axis = eye_light.spot_direction  # ŝ_dli, unit, eye space
    light_to_vertex = np.cos(alpha) * axis + np.sin(alpha) * _perpendicular(axis)  # P_pliV (N, 3), unit
    return SpotCurve(angle_deg=angles, spot=spot_factor(eye_light, -light_to_vertex), cutoff_deg=cutoff)


# ---- n⊙VP_pli and f_i·(n⊙ĥ_i)^s_rm over θ (eqs. 2.2, 2.3) ----


@dataclass(frozen=True)
class SweepPlane:
    """Where the θ plots move the light: VP_pli(θ) = cos θ·n + sin θ·t, a unit vector in the plane of n and
    t, while the viewer stays put (VP_e fixed). θ is the angle from n to VP_pli; θ > 0 toward t."""

    normal: FloatArray  # n's direction (3,), unit, eye space
    tangent: FloatArray  # t (3,), unit, ⟂ n: toward the pinned point's light
    toward_eye: FloatArray  # VP_e (3,), unit, eye space, as eq. 2.3 uses it
    normal_length: float = 1.0  # ‖n‖ as the equation uses it: 1 under GL_NORMALIZE, else what §2.11.3 left

    @property
    def key(self) -> tuple[float, ...]:
        """The plane as numbers, for a cache."""
        return (*np.concatenate([self.normal, self.tangent, self.toward_eye]).tolist(), self.normal_length)

    def in_plane(self, v: FloatArray) -> tuple[float, float]:
        """(v·t, v·n): a vector (3,) as the polar lobe view draws it, n up (projected, if v leaves the plane)."""
        return float(v @ self.tangent), float(v @ self.normal)


# Without a pin: the surface faces the infinite viewer, n = VP_e = (0, 0, 1), the light swept through x.
FACING_VIEWER = SweepPlane(normal=np.array([0.0, 0.0, 1.0]), tangent=np.array([1.0, 0.0, 0.0]),
                           toward_eye=np.array([0.0, 0.0, 1.0]))


def sweep_plane(readout: Readout, factors: LightFactors) -> SweepPlane:
    """The plane of the pinned point's n and its VP_pli, with its own VP_e: at θ = the pin's angle the
    swept light is the real one, so the curves pass through the pin's readout."""
    length = float(np.linalg.norm(readout.normal))  # not 1 where a scaled normal is not normalised (§2.11.3)
    n = readout.normal / length if length > 0.0 else np.array([0.0, 0.0, 1.0])
    tangent = factors.VP - dot(n, factors.VP) * n
    if np.linalg.norm(tangent) < 1e-9:  # the light straight along ±n: any plane through n holds it
        tangent = readout.toward_eye - dot(n, readout.toward_eye) * n
    tangent = unit(tangent) if np.linalg.norm(tangent) >= 1e-9 else _perpendicular(n)
    return SweepPlane(normal=n, tangent=tangent, toward_eye=readout.toward_eye, normal_length=length)


@dataclass(frozen=True)
class AngleCurves:
    """The diffuse and specular factors (before att_i·spot_i and the colours) as the light sweeps a plane."""

    theta_deg: FloatArray  # θ (N,), degrees, −180..180: the signed angle from n to VP_pli(θ)
    n_odot_vp: FloatArray  # n⊙VP_pli (N,): the diffuse factor
    specular: FloatArray  # f_i·(n⊙ĥ_i)^s_rm (N,): the specular factor
    f: FloatArray  # f_i (N,) (eq. 2.2)
    if_f_tested_h: FloatArray  # (N,) the specular factor if f_i were keyed on n·ĥ_i (a misreading of eq. 2.2)

    def lobe(self, radius: FloatArray) -> tuple[FloatArray, FloatArray]:
        """A polar lobe: the point at distance radius[k] (N,) along VP_pli(θ_k), as (x along t, y along n)."""
        theta = np.radians(self.theta_deg)
        return radius * np.sin(theta), radius * np.cos(theta)


def angle_curves(plane: SweepPlane, shininess: float, theta_deg: FloatArray | None = None) -> AngleCurves:
    """The factors at SAMPLES·2 − 1 angles over [−180°, 180°], or at the given `theta_deg` (N,), for the
    material's s_rm `shininess`."""
    theta = np.linspace(-180.0, 180.0, 2 * SAMPLES - 1) if theta_deg is None else np.asarray(theta_deg, float)
    radians = np.radians(theta)[:, None]
    VP = np.cos(radians) * plane.normal + np.sin(radians) * plane.tangent  # VP_pli(θ) (N, 3), unit
    n = plane.normal_length * plane.normal  # n as the equation uses it: its length scales both products
    n_dot_vp = dot(VP, n)
    n_dot_h = dot(half_vector(VP, plane.toward_eye), n)
    return AngleCurves(
        theta_deg=theta,
        n_odot_vp=diffuse_factor(n_dot_vp),
        specular=specular_factor(n_dot_vp, n_dot_h, shininess),
        f=specular_switch(n_dot_vp),
        if_f_tested_h=specular_factor(n_dot_h, n_dot_h, shininess),  # f_i's test given n·ĥ_i instead of n·VP_pli
    )


# ---- the pinned point on each curve ----


Point = tuple[float, float]


@dataclass(frozen=True)
class Marked:
    """The pinned point on each plot, as (x, y) in the plot's own axes, from its readout."""

    attenuation: Point | None  # (d, att_i by eq. 2.4); None for a directional light (no distance)
    spot: Point | None  # (degrees off the spot axis, spot_i by eq. 2.5); None when c_rli = 180
    diffuse: Point  # (θ in degrees, n⊙VP_pli)
    specular: Point  # (θ in degrees, f_i·(n⊙ĥ_i)^s_rm)
    diffuse_lobe: Point  # the diffuse point in the polar view (x along t, y along n)
    specular_lobe: Point  # the specular point in the polar view


def factors_of(readout: Readout, index: int) -> LightFactors | None:
    """Light `index`'s factors in the readout; None if that light is not enabled."""
    return next((f for f in readout.lights if f.index == index), None)


def marked(readout: Readout, index: int) -> Marked | None:
    """Where the pinned point of `readout` lies on each plot of light `index`; None if it is not enabled."""
    factors = factors_of(readout, index)
    if factors is None:
        return None
    theta = factors.angle_to_light_deg
    specular = factors.f * factors.specular_power
    sin_theta, cos_theta = math.sin(math.radians(theta)), math.cos(math.radians(theta))
    return Marked(
        attenuation=None if factors.distance is None else (factors.distance, factors.att_formula),
        spot=None if factors.spot_angle_deg is None else (factors.spot_angle_deg, factors.spot_formula),
        diffuse=(theta, factors.n_odot_vp),
        specular=(theta, specular),
        diffuse_lobe=(factors.n_odot_vp * sin_theta, factors.n_odot_vp * cos_theta),
        specular_lobe=(specular * sin_theta, specular * cos_theta),
    )
