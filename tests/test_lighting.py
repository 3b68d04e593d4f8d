"""Tier 2 (pure): app.lighting.evaluate against the measured vectors of spec.md §4.5 and against
properties of the equation that the spec states."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.core import lighting
from app.core.model import ATTENUATION_DENOMINATOR_MIN, Scene, opengl_defaults, scene_problem
from tests.strategies import scenes

SIN60, COS60 = math.sin(math.radians(60)), 0.5


def lit(scene: Scene, V, n, face="front"):
    return lighting.evaluate(scene, np.array([V], float), np.array([n], float), face)


def color(scene: Scene, V, n, face="front") -> np.ndarray:
    return lit(scene, V, n, face).color[0]


def spot_scene() -> Scene:
    """E5: a positional spot light with attenuation and a specular material."""
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [0.0, 0.0, 0.0, 1.0]
    light.ambient = [0.1, 0.1, 0.1, 1.0]
    light.spot_cutoff, light.spot_exponent = 30.0, 2.0
    light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 1.0, 0.5, 0.25
    scene.material.front.specular = [0.5, 0.5, 0.5, 1.0]
    scene.material.front.shininess = 10.0
    return scene


def grey(value: float, alpha: float = 1.0) -> list[float]:
    return [value, value, value, alpha]


# ---- spec.md §4.5, measured on Mesa ----


def test_e1_defaults() -> None:
    np.testing.assert_allclose(color(opengl_defaults(), (0, 0, -5), (0, 0, 1)), grey(0.84), atol=1e-6)


def test_e2_and_e2b_diffuse_cosine_and_back_of_one_sided_surface() -> None:
    scene = opengl_defaults()
    np.testing.assert_allclose(color(scene, (0, 0, -5), (SIN60, 0, COS60)), grey(0.44), atol=1e-6)
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, -1)), grey(0.04), atol=1e-6)


def test_e3_zero_shininess_gives_the_full_specular_colour() -> None:
    scene = opengl_defaults()
    scene.material.front.specular = [1, 1, 1, 1]
    result = lit(scene, (0, 0, -5), (SIN60, 0, COS60))
    np.testing.assert_allclose(result.color[0], grey(1.0), atol=1e-6)
    assert result.lights[0].specular[0] == pytest.approx([1.0, 1.0, 1.0])  # unclamped 1.44 in all


def emerald(scene: Scene) -> Scene:
    front = scene.material.front
    front.ambient = [0.0215, 0.1745, 0.0215, 1.0]
    front.diffuse = [0.07568, 0.61424, 0.07568, 1.0]
    front.specular = [0.633, 0.727811, 0.633, 1.0]
    front.shininess = 0.6 * 128
    scene.lights[0].position = [0.0, 3.0, 3.0, 0.0]
    return scene


def test_e4_emerald_under_the_teapots_light() -> None:
    scene = emerald(opengl_defaults())
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, 1)), [0.059261, 0.470898, 0.059261, 1], atol=1e-6)
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0.382683, 0.923880)), [0.7072, 1.0, 0.7072, 1],
                               atol=2e-5)


def test_e5_positional_spot_with_attenuation() -> None:
    scene = spot_scene()
    result = lit(scene, (0.5, 0, -2), (0, 0, 1))
    np.testing.assert_allclose(result.color[0], grey(0.423341), atol=1e-6)
    assert result.lights[0].att[0] == pytest.approx(0.323282, abs=1e-6)
    assert result.lights[0].spot[0] == pytest.approx(0.941176, abs=1e-6)
    np.testing.assert_allclose(color(scene, (1.5, 0, -2), (0, 0, 1)), grey(0.04), atol=1e-6)  # E5b: outside


def test_e5c_local_viewer() -> None:
    scene = spot_scene()
    scene.light_model.local_viewer = True
    np.testing.assert_allclose(color(scene, (0.5, 0, -2), (0, 0, 1)), grey(0.394581), atol=1e-6)


def test_e5d_separate_specular_colour() -> None:
    scene = spot_scene()
    scene.light_model.color_control = "separate_specular_color"
    result = lit(scene, (0.5, 0, -2), (0, 0, 1))
    np.testing.assert_allclose(result.primary[0], grey(0.282230), atol=1e-6)
    np.testing.assert_allclose(result.secondary[0], grey(0.141111), atol=1e-6)
    assert round(result.color[0, 0] * 255) == 108


def test_e6_f_is_keyed_on_n_dot_vp_not_on_n_dot_h() -> None:
    scene = opengl_defaults()
    scene.lights[0].position = [0.0, 1.0, -0.2, 0.0]
    scene.material.front.specular = [1, 1, 1, 1]
    scene.material.front.shininess = 1.0
    result = lit(scene, (0, 0, -5), (0, 0, 1))
    np.testing.assert_allclose(result.color[0], grey(0.04), atol=1e-6)
    term = result.lights[0]
    assert term.n_odot_h[0] == pytest.approx(0.633988, abs=1e-6)  # the summary's rule would light it: 0.674
    assert term.f[0] == 0.0


@pytest.mark.parametrize(("direction", "expected"), [
    ((0.0, 0.0, -1.0), 0.84),  # E7: the cone axis along the light: spot = 1
    ((1.0, 0.0, 0.0), 0.04),  # E7b: a directional light outside its own cone: spot = 0
    ((0.5, 0.0, -1.0), 0.04 + 0.8 * 0.894427 ** 4),  # E7c
])
def test_e7_spot_factor_applies_to_directional_lights(direction, expected) -> None:
    scene = opengl_defaults()
    scene.lights[0].spot_cutoff, scene.lights[0].spot_exponent = 30.0, 4.0
    scene.lights[0].spot_direction = list(direction)
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, 1)), grey(expected), atol=1e-6)


def test_e11_zero_to_the_zero_is_one_where_n_odot_h_is_zero() -> None:
    scene = opengl_defaults()
    scene.material.front.specular = [1, 1, 1, 1]
    scene.material.front.diffuse = [0, 0, 0, 1]
    scene.light_model.local_viewer = True
    scene.lights[0].position = [0.1, -1.0, 0.0, 0.0]
    result = lit(scene, (5, 0, 0), (1, 0, 0))
    assert result.lights[0].n_odot_h[0] == 0.0
    np.testing.assert_allclose(result.color[0], grey(1.0), atol=1e-6)


def test_e12_two_sided_lighting_uses_the_back_material_and_minus_n() -> None:
    scene = opengl_defaults()
    scene.material.back.ambient = [0.0, 0.0, 1.0, 1.0]
    scene.material.back.diffuse = [1.0, 0.0, 0.0, 0.25]
    scene.light_model.two_side = True
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, -1), "back"), [1.0, 0.0, 0.2, 0.25], atol=1e-6)
    scene.light_model.two_side = False
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, -1), "back"), grey(0.04), atol=1e-6)


# ---- properties the spec states ----


def test_att_and_spot_scale_the_per_light_ambient_too() -> None:
    scene = spot_scene()
    scene.light_model.ambient = [0, 0, 0, 1]
    scene.material.front.diffuse = [0, 0, 0, 1]
    scene.material.front.specular = [0, 0, 0, 1]
    result = lit(scene, (0.5, 0, -2), (0, 0, -1))  # facing away: only the per-light ambient is left
    term = result.lights[0]
    np.testing.assert_allclose(term.ambient[0], 0.2 * 0.1 * term.att[0] * term.spot[0])
    np.testing.assert_allclose(result.color[0, :3], 0.02 * 0.323282 * 0.941176, atol=1e-6)


def test_a_directional_light_is_never_attenuated() -> None:
    scene = opengl_defaults()
    scene.lights[0].linear_attenuation = 5.0
    scene.lights[0].quadratic_attenuation = 3.0
    np.testing.assert_allclose(color(scene, (0, 0, -5), (0, 0, 1)), grey(0.84), atol=1e-12)


def test_cutoff_180_means_no_spot_for_any_light_and_cutoff_boundary_is_inside() -> None:
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [0.0, 0.0, 0.0, 1.0]
    light.spot_direction = [1.0, 0.0, 0.0]  # points away from the vertex
    assert lit(scene, (0, 0, -2), (0, 0, 1)).lights[0].spot[0] == 1.0
    light.spot_direction = [0.0, 0.0, -1.0]
    light.spot_cutoff, light.spot_exponent = 45.0, 3.0
    V = (2.0 * math.sin(math.radians(45.0)), 0.0, -2.0 * math.cos(math.radians(45.0)))
    light.spot_cutoff = math.degrees(math.acos(-V[2] / 2.0))  # exactly on the cone: the spec's ≥ is inside
    spot = lit(scene, V, (0, 0, 1)).lights[0].spot[0]
    assert spot == pytest.approx(math.cos(math.radians(45.0)) ** 3)


def test_spot_exponent_zero_inside_the_cone_is_one_even_at_cosine_zero() -> None:
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [0.0, 0.0, 0.0, 1.0]
    light.spot_cutoff = 90.0
    light.spot_direction = [0.0, 0.0, -1.0]
    assert lit(scene, (1.0, 0.0, 0.0), (-1, 0, 0)).lights[0].spot[0] == 1.0  # 0⁰ = 1, on the 90° boundary


def test_term_switches_remove_exactly_their_term() -> None:
    scene = spot_scene()
    scene.material.front.emission = [0.1, 0.2, 0.3, 1.0]
    V, n = (0.5, 0.0, -2.0), (0.0, 0.3, 1.0)
    full = lit(scene, V, n)
    term = full.lights[0]
    parts = {
        "emission": np.array([0.1, 0.2, 0.3]),
        "global_ambient": full.global_ambient[0],
        "ambient": term.ambient[0],
        "diffuse": term.diffuse[0],
        "specular": term.specular[0],
    }
    total = sum(parts.values())
    np.testing.assert_allclose(full.color[0, :3], np.clip(total, 0, 1), atol=1e-12)
    for name, part in parts.items():
        switched = scene.copy()
        setattr(switched.terms, name, False)
        np.testing.assert_allclose(lit(switched, V, n).color[0, :3], np.clip(total - part, 0, 1), atol=1e-12)
    no_att = scene.copy()
    no_att.terms.attenuation = False
    assert lit(no_att, V, n).lights[0].att[0] == 1.0
    no_spot = scene.copy()
    no_spot.terms.spot = False
    assert lit(no_spot, V, n).lights[0].spot[0] == 1.0


def test_alpha_is_the_diffuse_alpha_clamped_and_secondary_alpha_is_one() -> None:
    scene = opengl_defaults()
    scene.material.front.diffuse = [0.8, 0.8, 0.8, 1.7]
    scene.material.front.emission = [0, 0, 0, 0.2]
    scene.light_model.color_control = "separate_specular_color"
    result = lit(scene, (0, 0, -5), (0, 0, 1))
    assert result.color[0, 3] == 1.0 and result.secondary[0, 3] == 1.0
    scene.material.front.diffuse[3] = 0.3
    assert lit(scene, (0, 0, -5), (0, 0, 1)).color[0, 3] == pytest.approx(0.3)


def test_separate_specular_differs_only_with_negative_colours() -> None:
    """clamp(clamp(P) + clamp(S)) = clamp(P + S) when P, S ≥ 0 (spec §1.8); a negative S shows it."""
    scene = spot_scene()
    single = lit(scene, (0.5, 0, -2), (0, 0, 1)).color
    scene.light_model.color_control = "separate_specular_color"
    np.testing.assert_allclose(lit(scene, (0.5, 0, -2), (0, 0, 1)).color, single, atol=1e-12)
    scene.material.front.specular = [-2.0, -2.0, -2.0, 1.0]
    separate = lit(scene, (0.5, 0, -2), (0, 0, 1)).color
    scene.light_model.color_control = "single_color"
    single = lit(scene, (0.5, 0, -2), (0, 0, 1)).color
    assert separate[0, 0] > 0.2 and single[0, 0] == 0.0


def test_world_lights_move_with_the_camera_and_eye_lights_do_not() -> None:
    scene = opengl_defaults()
    scene.lights[0].position = [0.0, 0.0, 1.0, 0.0]
    scene.camera.eye = [5.0, 0.0, 0.0]  # looking down −x: the world's +z is the eye's +x... or −x
    V, n = (0, 0, -5), (0, 0, 1)
    assert color(scene, V, n)[0] == pytest.approx(0.84)  # a headlight lights what faces the eye
    scene.lights[0].space = "world"
    assert color(scene, V, n)[0] == pytest.approx(0.04)  # world +z is perpendicular to this view


@settings(max_examples=60, deadline=None)
@given(st.floats(0.0, 128.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.booleans())
def test_colour_is_always_clamped_and_finite(shininess, x, y, local_viewer) -> None:
    scene = spot_scene()
    scene.material.front.shininess = shininess
    scene.material.front.emission = [2.0, -1.0, 0.5, 1.0]
    scene.light_model.local_viewer = local_viewer
    result = lit(scene, (x, y, -2.0), (x, y, 1.0))
    assert np.all(np.isfinite(result.color)) and np.all((result.color >= 0) & (result.color <= 1))


PER_VERTEX_TERMS = ["att", "spot", "n_odot_vp", "n_odot_h", "f", "ambient_scale", "diffuse_scale", "specular_scale"]


@pytest.mark.parametrize("factor_view", [None, "spot"])
def test_evaluate_in_chunks_equals_evaluate_of_its_parts_exactly(factor_view) -> None:
    """evaluate works in chunks of at most CHUNK_ROWS vertices; no row may depend on how many rows there are or
    where the chunks fall."""
    scene = opengl_defaults()
    scene.material.front.specular, scene.material.front.shininess = [1.0, 1.0, 1.0, 1.0], 40.0
    for index, light in enumerate(scene.lights):
        light.enabled, light.diffuse = True, [0.3, 0.3, 0.3, 1.0]
        light.position = [math.cos(index), 1.5, math.sin(index) + 2.0, float(index != 7)]  # 7 is directional
        light.spot_cutoff, light.spot_exponent, light.linear_attenuation = 50.0, 4.0 + index / 3, 0.2
    rng = np.random.default_rng(2)
    count = 4 * lighting.CHUNK_ROWS + 3
    V, n = rng.normal(size=(count, 3)), rng.normal(size=(count, 3))
    whole = lighting.evaluate(scene, V, n, factor_view=factor_view)  # 5 chunks
    for split in (count // 2, lighting.CHUNK_ROWS - 1):  # parts of other sizes, chunked elsewhere
        parts = [lighting.evaluate(scene, V[rows], n[rows], factor_view=factor_view)
                 for rows in (slice(0, split), slice(split, count))]
        for name in ["color", "primary", "secondary", "emission", "global_ambient"]:
            np.testing.assert_array_equal(getattr(whole, name), np.concatenate([getattr(p, name) for p in parts]))
        assert [t.index for t in whole.lights] == list(range(8))
        for i, terms in enumerate(whole.lights):
            for name in PER_VERTEX_TERMS:
                np.testing.assert_array_equal(getattr(terms, name),
                                              np.concatenate([getattr(p.lights[i], name) for p in parts]), name)
            for name in ["ambient_color", "diffuse_color", "specular_color"]:
                np.testing.assert_array_equal(getattr(terms, name), getattr(parts[0].lights[i], name))


# ---- no legal scene gives NaN or inf (app.model's rules, the whole parameter space) ----


def special_points(scene: Scene) -> np.ndarray:
    """Eye-space points where GL's equation is undefined or extreme: each light's own point (d = 0), a
    point right next to it, the eye itself (VP_e of a local viewer), and points far away."""
    points = [np.zeros(3), np.array([0.0, 0.0, -1e6]), np.array([3e6, -3e6, 3e6])]
    for eye_light in lighting.eye_space_lights(scene):
        if eye_light.position[3] != 0.0:
            points += [eye_light.position[:3], eye_light.position[:3] + 1e-9]
    return np.array(points)


@settings(max_examples=150, deadline=None)
@given(scene=scenes(), random_points=st.lists(st.lists(st.floats(-10.0, 10.0), min_size=6, max_size=6),
                                              min_size=1, max_size=8))
def test_no_legal_scene_gives_nan_or_inf_anywhere(scene: Scene, random_points: list[list[float]]) -> None:
    assert scene_problem(scene) is None
    random = np.array(random_points)
    V = np.vstack([random[:, :3], special_points(scene)])
    n = np.vstack([random[:, 3:], np.tile([0.0, 1.0, 0.0], (len(V) - len(random), 1))])
    for face in ("front", "back"):
        result = lighting.evaluate(scene, V, n, face)
        arrays = [result.color, result.primary, result.secondary]
        for term in result.lights:
            arrays += [term.att, term.spot, term.n_odot_vp, term.n_odot_h, term.f, term.ambient, term.diffuse,
                       term.specular]
        for array in arrays:
            assert np.all(np.isfinite(array))
        assert np.all((result.color >= 0.0) & (result.color <= 1.0))


def test_a_vertex_at_a_positional_light_gets_no_diffuse_and_bounded_att() -> None:
    """At d = 0 GL divides by zero; here VP_pli = 0 (no diffuse, f_i = 0) and att_i = 1/max(k0, 10⁻⁶)."""
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [0.0, 0.0, -2.0, 1.0]
    light.constant_attenuation, light.quadratic_attenuation = 0.0, 1.0
    light.ambient = [0.5, 0.5, 0.5, 1.0]
    term = lit(scene, (0.0, 0.0, -2.0), (0.0, 0.0, 1.0)).lights[0]
    assert term.n_odot_vp[0] == 0.0 and term.f[0] == 0.0
    assert term.att[0] == pytest.approx(1.0 / ATTENUATION_DENOMINATOR_MIN)


def test_a_directional_light_at_any_scale_of_xyz_has_the_same_direction() -> None:
    """Only P_pli's direction matters for w = 0: tiny and huge (x, y, z) light alike."""
    colours = []
    for scale in (1e-300, 1.0, 1e6):
        scene = opengl_defaults()
        scene.lights[0].position = [0.0, scale, scale, 0.0]
        colours.append(color(scene, (0.0, 0.0, -5.0), (0.0, 0.0, 1.0)))
    assert np.allclose(colours[0], colours[1]) and np.allclose(colours[1], colours[2])
