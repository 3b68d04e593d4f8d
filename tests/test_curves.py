"""Tier 2 (pure): the Plots view's curves are the equation's own functions, and the pinned point marked on
each plot lies on its curve and is the readout's number."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from app.core import analysis, curves
from app.core.lighting import eye_space_lights, material_for
from app.core.model import Scene, opengl_defaults
from app.core.state import Pin
from tests import strategies


def spot_scene() -> Scene:
    """A positional spot light with attenuation and a specular material (E5 of the measured cases)."""
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [0.0, 0.0, 0.0, 1.0]
    light.spot_cutoff, light.spot_exponent = 30.0, 2.0
    light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 1.0, 0.5, 0.25
    scene.material.front.specular = [0.5, 0.5, 0.5, 1.0]
    scene.material.front.shininess = 10.0
    return scene


def light_behind_scene() -> Scene:
    """E6: the light behind the surface while n·ĥ > 0: f_i = 0, no highlight."""
    scene = opengl_defaults()
    scene.lights[0].position = [0.0, 1.0, -0.2, 0.0]
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 1.0
    return scene


def test_att_is_eq_2_4_and_the_textbook_curve_is_its_min_with_1() -> None:
    light = spot_scene().lights[0]
    curve = curves.attenuation_curve(light, 8.0)
    assert curve.distance[0] == 0.0 and curve.distance[-1] == 8.0
    for d in (0.0, 0.5, 2.061553, 7.3):
        expected = 1.0 / (1.0 + 0.5 * d + 0.25 * d * d)  # eq. 2.4 with k = (1, 0.5, 0.25)
        assert curves.attenuation_curve(light, distance=np.array([d])).att[0] == pytest.approx(expected, rel=1e-12)
        assert np.interp(d, curve.distance, curve.att) == pytest.approx(expected, rel=1e-3)
    assert np.array_equal(curve.textbook, np.minimum(curve.att, 1.0))

    light.constant_attenuation = 0.25  # k_0i < 1: GL's att_i exceeds 1 near the light; the textbook's stops at 1
    curve = curves.attenuation_curve(light)
    assert curve.att[0] == pytest.approx(4.0) and curve.textbook[0] == 1.0
    light.position[3] = 0.0  # directional: att_i = 1 at every distance
    assert np.all(curves.attenuation_curve(light).att == 1.0)


def test_the_distance_range_grows_to_show_a_far_pin() -> None:
    assert curves.distance_range(None) == curves.DISTANCE_MAX
    assert curves.distance_range(3.0) == curves.DISTANCE_MAX
    far = curves.distance_range(23.0)
    assert far >= 1.25 * 23.0 and far == 30.0


def test_spot_is_the_exponent_inside_the_cone_and_zero_beyond_the_cutoff() -> None:
    scene = spot_scene()
    (eye_light,) = eye_space_lights(scene)
    curve = curves.spot_curve(eye_light)
    assert curve.cutoff_deg == 30.0 and 30.0 in curve.angle_deg
    inside = curve.angle_deg <= 29.99
    assert np.allclose(curve.spot[inside], np.cos(np.radians(curve.angle_deg[inside])) ** 2, atol=1e-12)
    assert np.all(curve.spot[curve.angle_deg > 30.0] == 0.0)
    assert curve.spot[curve.angle_deg > 30.0].size > 500

    scene.lights[0].spot_cutoff = 180.0  # not a spot light: spot_i = 1 at every angle
    (eye_light,) = eye_space_lights(scene)
    curve = curves.spot_curve(eye_light)
    assert curve.cutoff_deg is None and np.all(curve.spot == 1.0)


def test_specular_is_0_where_f_is_0_even_where_n_dot_h_is_positive() -> None:
    angles = curves.angle_curves(curves.FACING_VIEWER, 5.0)
    behind = np.abs(angles.theta_deg) > curves.F_CUT_DEG
    assert np.all(angles.f[behind] == 0.0) and np.all(angles.specular[behind] == 0.0)
    assert np.all(angles.f[~behind] == 1.0) and np.all(angles.n_odot_vp[behind] == 0.0)
    # n·ĥ > 0 almost all the way round (ĥ halfway between VP_pli and VP_e = n): f_i alone cuts the highlight.
    assert np.all(angles.if_f_tested_h[behind & (np.abs(angles.theta_deg) < 179.0)] > 0.0)
    assert np.allclose(angles.n_odot_vp, np.maximum(np.cos(np.radians(angles.theta_deg)), 0.0), atol=1e-12)
    facing = np.abs(angles.theta_deg) <= 90.0  # ĥ at θ/2 from n: (n⊙ĥ)^s_rm = cos(θ/2)^5
    assert np.allclose(angles.specular[facing], np.cos(np.radians(angles.theta_deg[facing]) / 2) ** 5, atol=1e-12)


def test_e6_the_highlight_the_misreading_of_f_would_give() -> None:
    scene = light_behind_scene()
    readout = analysis.readout(scene, np.array([0.0, 0.0, -5.0]), np.array([0.0, 0.0, 1.0]))
    mark = curves.marked(readout, 0)
    assert mark is not None and mark.specular[1] == 0.0
    (factors,) = readout.lights
    theta = np.array([mark.specular[0]])
    at_pin = curves.angle_curves(curves.sweep_plane(readout, factors), 1.0, theta)
    assert at_pin.specular[0] == 0.0
    assert at_pin.if_f_tested_h[0] == pytest.approx(0.633988, abs=1e-6)  # n⊙ĥ, what f_i from n·ĥ would keep


def check_marks_on_curves(scene: Scene, readout: analysis.Readout, interpolate: bool) -> None:
    """Each of the light's marked points equals its readout and lies on its plot's curve: exactly at the
    point's own x, and (if `interpolate`) within 1e-3 between the drawn samples."""
    shininess = material_for(scene, readout.face).shininess
    for eye_light in eye_space_lights(scene):
        factors = curves.factors_of(readout, eye_light.index)
        mark = curves.marked(readout, eye_light.index)
        assert factors is not None and mark is not None
        light = eye_light.light

        if light.is_directional:
            assert mark.attenuation is None
        else:
            assert mark.attenuation is not None
            d, att = mark.attenuation
            assert (d, att) == (factors.distance, factors.att_formula)
            exact = curves.attenuation_curve(light, distance=np.array([d])).att[0]
            assert exact == pytest.approx(att, rel=1e-12, abs=1e-12)
            if interpolate:
                curve = curves.attenuation_curve(light, curves.distance_range(d))
                assert np.interp(d, curve.distance, curve.att) == pytest.approx(att, rel=1e-3)

        if not light.is_spot:
            assert mark.spot is None
        else:
            assert mark.spot is not None
            angle, spot = mark.spot
            assert spot == factors.spot_formula and angle == pytest.approx(
                math.degrees(math.acos(np.clip(factors.spot_cos, -1, 1))))
            if abs(math.cos(math.radians(angle)) - eye_light.spot_cos_cutoff) > 1e-9:  # not on the cone's edge
                exact = curves.spot_curve(eye_light, np.array([angle])).spot[0]
                assert exact == pytest.approx(spot, rel=1e-9, abs=1e-12)
            if interpolate:
                curve = curves.spot_curve(eye_light)
                assert np.interp(angle, curve.angle_deg, curve.spot) == pytest.approx(spot, abs=1e-3)

        theta, diffuse = mark.diffuse
        assert mark.specular[0] == theta and diffuse == factors.n_odot_vp
        assert mark.specular[1] == factors.f * factors.specular_power
        plane = curves.sweep_plane(readout, factors)
        at_pin = curves.angle_curves(plane, shininess, np.array([theta]))
        assert at_pin.n_odot_vp[0] == pytest.approx(diffuse, rel=1e-9, abs=1e-9)
        if abs(factors.n_dot_vp) > 1e-9:  # f_i is not on its edge; relative: a long normal (§2.11.3) makes it huge
            assert at_pin.specular[0] == pytest.approx(mark.specular[1], rel=1e-9, abs=1e-6)
            assert at_pin.f[0] == factors.f
        x, y = at_pin.lobe(at_pin.specular)
        assert (x[0], y[0]) == pytest.approx(mark.specular_lobe, rel=1e-9, abs=1e-6)
        x, y = at_pin.lobe(at_pin.n_odot_vp)
        assert (x[0], y[0]) == pytest.approx(mark.diffuse_lobe, rel=1e-9, abs=1e-9)
        if interpolate:
            full = curves.angle_curves(plane, shininess)
            assert np.interp(theta, full.theta_deg, full.n_odot_vp) == pytest.approx(diffuse, abs=1e-3)
            assert np.interp(theta, full.theta_deg, full.specular) == pytest.approx(mark.specular[1], abs=2e-3)


@pytest.mark.parametrize("point", [(0.5, 0.0, -2.0), (1.5, 0.0, -2.0), (0.2, -0.4, -1.0)])
def test_the_marked_points_lie_on_their_curves_and_equal_the_readout(point) -> None:
    scene = spot_scene()
    scene.lights[1].enabled = True  # and a directional light: no distance, no spot
    scene.lights[1].position = [0.3, 0.8, 0.5, 0.0]
    readout = analysis.readout(scene, np.array(point), np.array([0.0, 0.3, 1.0]))
    check_marks_on_curves(scene, readout, interpolate=True)


def test_a_pin_in_world_space_is_marked_where_the_readout_says() -> None:
    scene = spot_scene()
    scene.lights[0].space = "world"
    scene.lights[0].position = [0.0, 0.0, 4.0, 1.0]
    scene.camera.eye = [1.0, 2.0, 4.0]
    scene.light_model.local_viewer = True
    pin = Pin(position=[0.3, 0.2, 0.93], normal=[0.3, 0.2, 0.93], face="front")
    readout = analysis.pinned_readout(scene, pin)
    assert readout is not None
    check_marks_on_curves(scene, readout, interpolate=True)
    mark = curves.marked(readout, 0)
    assert mark is not None and mark.spot is not None and 0.0 < mark.spot[1] < 1.0  # inside the cone
    assert curves.marked(readout, 3) is None  # a light that is off has no marks


@settings(max_examples=60, deadline=None)
@given(scene=strategies.scenes(), seed=st.integers(0, 2**32 - 1), face=st.sampled_from(["front", "back"]))
def test_every_marked_point_is_on_its_curve_for_any_legal_scene(scene: Scene, seed: int, face: str) -> None:
    rng = np.random.default_rng(seed)
    V = rng.uniform(-3.0, 3.0, 3)
    n = rng.normal(size=3)
    readout = analysis.readout(scene, V, n / np.linalg.norm(n), face)  # type: ignore[arg-type]
    # A light shining straight at the viewer has h_i = 0 and no ĥ_i (eq. 2.3 leaves it undefined; both
    # take it as 0): the swept curve, which rebuilds VP_pli from θ, is off by rounding there. Not a pin.
    assume(all(float(np.linalg.norm(f.VP + readout.toward_eye)) > 1e-6 for f in readout.lights))
    check_marks_on_curves(scene, readout, interpolate=False)
