"""Tier 1: app.core.analysis, the equation taken apart at a point (what the Probe view and the vectors show)."""

from __future__ import annotations

import numpy as np
import pytest

from app.core import analysis, presets
from app.core.camera import orbit, to_eye_space, view_matrix
from app.core.lighting import evaluate, eye_space_lights, light_vector
from app.core.model import Scene, opengl_defaults
from app.core.state import Pin
from tests.conftest import PRESETS

POINTS = [((0.0, 0.0, -4.0), (0.0, 0.0, 1.0)), ((0.6, -0.3, -4.2), (0.6, -0.3, 0.74)),
          ((-0.9, 0.2, -4.4), (-0.9, 0.2, -0.4))]  # (V, n) in eye space


def busy_scene() -> Scene:
    """Two lights (a positional spot with attenuation, a coloured directional one) on a shiny material."""
    scene = opengl_defaults()
    scene.material.front.specular, scene.material.front.shininess = [0.8, 0.8, 0.8, 1.0], 20.0
    spot = scene.lights[1]
    spot.enabled, spot.position, spot.spot_direction = True, [1.0, 1.0, 0.0, 1.0], [-0.3, -0.3, -1.0]
    spot.diffuse, spot.specular, spot.ambient = [0.9, 0.4, 0.2, 1.0], [1.0, 1.0, 1.0, 1.0], [0.1, 0.1, 0.1, 1.0]
    spot.spot_cutoff, spot.spot_exponent, spot.linear_attenuation = 40.0, 4.0, 0.3
    return scene


@pytest.mark.parametrize(("V", "n"), POINTS)
@pytest.mark.parametrize("color_control", ["single_color", "separate_specular_color"])
def test_the_terms_add_up_to_what_evaluate_gives(V, n, color_control) -> None:
    scene = busy_scene()
    scene.light_model.color_control = color_control
    r = analysis.readout(scene, np.array(V), np.array(n))
    result = evaluate(scene, np.array([V]), np.array([n]))
    np.testing.assert_allclose(np.clip(r.primary_sum, 0, 1), result.primary[0, :3], atol=1e-12)
    np.testing.assert_allclose(np.clip(r.secondary_sum, 0, 1), result.secondary[0, :3], atol=1e-12)
    np.testing.assert_allclose(r.color, result.color[0], atol=1e-12)
    assert len(r.terms) == 2 + 3 * len(r.lights) and [f.index for f in r.lights] == [0, 1]


def test_a_switched_off_term_keeps_its_value_but_adds_nothing() -> None:
    scene = busy_scene()
    scene.terms.diffuse = False
    r = analysis.readout(scene, *map(np.array, POINTS[1]))
    diffuse = [t for t in r.terms if t.kind == "diffuse"]
    assert all(not t.on for t in diffuse) and any(np.abs(t.value).max() > 0.05 for t in diffuse)
    on = analysis.readout(busy_scene(), *map(np.array, POINTS[1]))
    np.testing.assert_allclose(r.primary_sum, on.primary_sum - sum(t.value for t in diffuse), atol=1e-12)


def test_the_factors_are_the_equations_own() -> None:
    scene = busy_scene()
    V, n = map(np.array, POINTS[1])
    r = analysis.readout(scene, V, n)
    spot = r.lights[1]
    eye_light = eye_space_lights(scene)[1]
    VP, distance = light_vector(eye_light.position, V[None])
    np.testing.assert_allclose(spot.VP, VP[0])
    assert spot.distance == pytest.approx(float(distance[0]))
    assert spot.denominator == pytest.approx(1.0 + 0.3 * float(distance[0]))
    assert spot.att == pytest.approx(1.0 / spot.denominator)
    unit_n = n / np.linalg.norm(n)
    assert spot.n_dot_vp == pytest.approx(float(unit_n @ VP[0])) and spot.n_odot_vp == max(spot.n_dot_vp, 0.0)
    assert spot.specular_power == pytest.approx(spot.n_odot_h ** 20.0)
    assert spot.spot_cos is not None and spot.spot_cos_cutoff == pytest.approx(np.cos(np.radians(40.0)))
    assert r.lights[0].distance is None and r.lights[0].att == 1.0 and r.lights[0].spot_cos is None


def test_lesson_11_dark_side_f_is_0_although_n_dot_h_is_positive() -> None:
    scene = presets.load(PRESETS / "lessons" / "11-light-behind-surface.json")
    V, n = to_eye_space(view_matrix(scene.camera), np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, 1.0]))
    f = analysis.readout(scene, V[0], n[0]).lights[0]
    assert f.f == 0 and f.n_dot_vp < 0 and f.n_dot_h > 0.3
    assert "f_i = 0" in f.f_reason and "no highlight although n·ĥ_i" in f.f_reason
    text = "\n".join(analysis.text_lines(analysis.readout(scene, V[0], n[0]), "per_fragment"))
    assert "f_i = 0" in text and "(eq. 2.2)" in text


def test_the_vectors_are_unit_from_v_and_end_where_the_numbers_say() -> None:
    scene = busy_scene()
    scene.light_model.local_viewer = True
    r = analysis.readout(scene, *map(np.array, POINTS[1]))
    segments = analysis.vector_segments(scene, r)
    expected = {"n": r.normal, "VP_e": r.toward_eye}
    for segment in segments:
        direction = (segment.end - segment.start) / analysis.VECTOR_LENGTH
        assert np.linalg.norm(direction) == pytest.approx(1.0)
        if segment.name in expected:
            np.testing.assert_allclose(direction, expected[segment.name])
        if segment.name in ("VP", "h"):
            factors = r.lights[[f.index for f in r.lights].index(segment.light)]
            np.testing.assert_allclose(direction, factors.VP if segment.name == "VP" else factors.h)
        if segment.name != "spot":
            np.testing.assert_allclose(segment.start, r.position)
    spot = next(s for s in segments if s.name == "spot")
    np.testing.assert_allclose(spot.start, eye_space_lights(scene)[1].position[:3])  # from the light
    assert {s.name for s in segments} == {"n", "VP_e", "VP", "h", "spot"}
    assert not next(s for s in segments if s.name == "VP_e").dashed  # a local viewer is a point


def test_a_pin_stays_on_its_surface_point_while_the_camera_orbits() -> None:
    scene = busy_scene()
    pin = Pin([0.6, 0.0, 0.8], [0.6, 0.0, 0.8], "front")
    before = analysis.pinned_readout(scene, pin)
    orbit(scene.camera, 40.0, 15.0)
    after = analysis.pinned_readout(scene, pin)
    assert before is not None and after is not None
    assert not np.allclose(before.position, after.position)  # seen from elsewhere
    world = np.linalg.inv(view_matrix(scene.camera)) @ np.append(after.position, 1.0)
    np.testing.assert_allclose(world[:3], pin.position, atol=1e-12)  # the same surface point
    assert analysis.pinned_readout(scene, None) is None
