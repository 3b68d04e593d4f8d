"""Tier 1: the figures' pure core: the textbook mapping, the scene diff, the colour maps (issue 11)."""

from __future__ import annotations

import numpy as np

from app.core import figure_images as fig
from app.core.equations import (
    ADDITIONS,
    ALL_ADDITIONS,
    MAPPING,
    TEXTBOOK,
    PhongOptions,
    phong_equation,
    phong_scene,
    textbook_phong,
)
from app.core.lighting import GL_EQUATION, evaluate
from app.core.model import opengl_defaults
from app.core.scene_diff import scene_differences


def lit_scene():
    scene = opengl_defaults()
    light = scene.lights[0]
    light.position = [2.0, 1.5, 2.0, 1.0]
    light.diffuse, light.specular = [0.9, 0.7, 0.5, 1.0], [0.3, 0.9, 0.6, 1.0]
    light.linear_attenuation, light.constant_attenuation = 0.3, 0.4
    scene.material.front.specular = [0.8, 0.8, 0.8, 1.0]
    scene.material.front.shininess = 12.0
    return scene


def points(count: int = 400):
    rng = np.random.default_rng(3)
    normals = rng.normal(size=(count, 3))
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    return normals - [0.0, 0.0, 5.0], normals  # on the unit sphere 5 in front of the eye


def test_every_addition_kept_is_gls_equation_unchanged() -> None:
    scene = lit_scene()
    assert phong_scene(scene, ALL_ADDITIONS) == scene
    assert phong_equation(ALL_ADDITIONS) == GL_EQUATION


def test_the_mapped_scene_without_additions_is_the_textbook_formula_written_out() -> None:
    scene = lit_scene()
    scene.material.front.emission = [0.2, 0.0, 0.1, 1.0]
    scene.lights[0].ambient = [0.3, 0.3, 0.3, 1.0]
    V, n = points()
    for options in (TEXTBOOK, PhongOptions(specular_vector="reflection"), PhongOptions(clamp_attenuation=True)):
        mapped = evaluate(phong_scene(scene, options), V, n, equation=phong_equation(options)).color[:, :3]
        assert np.abs(mapped - textbook_phong(scene, V, n, options)).max() < 1e-12


def test_each_addition_changes_the_state_it_names_only() -> None:
    scene = lit_scene()
    for key in ADDITIONS:
        one = phong_scene(scene, ALL_ADDITIONS.with_addition(key, False))
        changed = {d.path.split(".")[0].split("[")[0] for d in scene_differences(scene, one)}
        assert changed <= {"terms", "lights", "light_model"}


def test_the_mapping_table_keeps_the_symbols() -> None:
    assert ("k_sλ", "s_cm") in {(row.textbook, row.gl) for row in MAPPING}
    assert ("n", "s_rm") in {(row.textbook, row.gl) for row in MAPPING}


def test_scene_differences_name_the_preset_paths() -> None:
    a, b = lit_scene(), lit_scene()
    b.lights[0].diffuse = [1.0, 0.0, 0.0, 1.0]
    b.material.front.shininess = 40.0
    b.light_model.local_viewer = True
    b.name = "other"
    paths = [d.path for d in scene_differences(a, b)]
    assert paths == ["material.front.shininess", "light_model.local_viewer", "lights[0].diffuse"]
    assert scene_differences(a, a.copy()) == []
    assert "12 → 40" in scene_differences(a, b)[0].text()


def test_a_negative_term_is_shown_on_the_diverging_map_not_black() -> None:
    term = np.full((4, 4, 3), -0.25, dtype=np.float32)
    shown = fig.show_term(term, np.ones((4, 4), bool), (0.0, 0.0, 0.0))
    assert shown.signed and shown.scale == 0.25 and shown.image.max() > 0
    positive = fig.show_term(-term, np.ones((4, 4), bool), (0.0, 0.0, 0.0))
    assert not positive.signed and (positive.image == 64).all()


def test_a_negative_too_small_to_show_in_8_bits_is_no_reason_for_the_diverging_map() -> None:
    """Per vertex the interpolation's rounding gives a term that is never negative values such as −1e−13 between
    vertices: the term is drawn in its colours, as 8 bits round it, not as "negative" (issue 21)."""
    term = np.full((4, 4, 3), 0.5, dtype=np.float32)
    term[1, 2] = -1e-13
    term[2, 1] = 1.0 + 1e-7
    shown = fig.show_term(term, np.ones((4, 4), bool), (0.0, 0.0, 0.0))
    assert not shown.signed and not shown.over_one and (shown.image == fig.quantize(term)).all()
    term[1, 2] = -0.01  # 2.55 steps below 0: a negative that shows
    assert fig.show_term(term, np.ones((4, 4), bool), (0.0, 0.0, 0.0)).signed


def test_the_wipe_takes_a_left_of_the_divider_and_b_right() -> None:
    a, b = np.zeros((2, 10, 3), np.uint8), np.full((2, 10, 3), 9, np.uint8)
    wiped = fig.wipe(a, b, 0.3)
    assert (wiped[:, :3] == 0).all() and (wiped[:, 3:] == 9).all()
