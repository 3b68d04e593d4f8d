"""Tier 3: the figures drawn on the GPU (app/gpu/figures.py) against the numpy equation, pixel by pixel (issue 11)."""

from __future__ import annotations

from functools import partial
from unittest import mock

import numpy as np
import pytest

from app.core import geometry
from app.core.equations import ALL_ADDITIONS, STUDENT_RULE, TEXTBOOK, PhongOptions, phong_equation, phong_scene
from app.core.lighting import GL_EQUATION, Equation, evaluate
from app.core.model import Scene, opengl_defaults
from app.core.state import Lens
from app.core.views_state import DecompositionOptions, SplitOptions
from app.gpu.figures import Figures
from app.gpu.renderer import Renderer
from tests import test_shaders
from tests.test_shaders import SIZE, expected_pixels, triangle_ids

pytestmark = pytest.mark.gl
PER_FRAGMENT = Lens(show_lights=False, shading="per_fragment")


@pytest.fixture(scope="module")
def figures(renderer):
    with Figures(renderer) as instance:
        yield instance


def grazing_scene(shininess: float = 3.0, tessellation: int = 48) -> Scene:
    """A light from the side and a little behind: where n·VP_pli ≤ 0 < n·ĥ_i the student's rule lights a highlight;
    a second light, positional and attenuated."""
    scene = opengl_defaults()
    scene.lights[0].position = [1.0, 0.3, -0.6, 0.0]
    scene.lights[1].enabled = True
    scene.lights[1].position = [-1.5, 1.0, 2.0, 1.0]
    scene.lights[1].diffuse, scene.lights[1].specular = [0.4, 0.5, 0.9, 1.0], [0.9, 0.3, 0.2, 1.0]
    scene.lights[1].linear_attenuation, scene.lights[1].constant_attenuation = 0.1, 0.2
    scene.material.front.specular = [0.9, 0.9, 0.9, 1.0]
    scene.material.front.shininess = shininess
    scene.shape.tessellation = tessellation
    return scene


def numpy_image(scene: Scene, equation: Equation, renderer: Renderer) -> tuple[np.ndarray, np.ndarray]:
    mesh = geometry.build_mesh(scene.shape.kind, scene.shape.tessellation)
    with mock.patch.object(test_shaders, "evaluate", partial(evaluate, equation=equation)):
        return expected_pixels(scene, mesh, triangle_ids(renderer.ctx, scene, mesh))


def largest_error(figures: Figures, scene: Scene, drawn: np.ndarray, equation: Equation) -> float:
    mask, expected = numpy_image(scene, equation, figures.renderer)
    assert mask.sum() > 500
    return float(np.abs(drawn.astype(np.float64)[mask] / 255.0 - expected).max())


def test_the_students_rule_matches_numpy_and_differs_from_gl(figures) -> None:
    scene = grazing_scene()
    comparison = figures.student_rule(scene, SIZE, PER_FRAGMENT)
    assert largest_error(figures, scene, comparison.b, STUDENT_RULE) <= 2 / 255
    assert largest_error(figures, scene, comparison.a, GL_EQUATION) <= 2 / 255
    assert comparison.largest > 20, "the scene must show where the wrong rule draws a highlight"


@pytest.mark.parametrize("options", [TEXTBOOK, PhongOptions(specular_vector="reflection"),
                                     PhongOptions(clamp_attenuation=True),
                                     ALL_ADDITIONS.with_addition("specular_switch", False)],
                         ids=["half", "reflection", "clamped", "all-but-f_i"])
def test_textbook_phong_matches_numpy(figures, options) -> None:
    scene = grazing_scene()
    scene.material.front.emission = [0.1, 0.0, 0.05, 1.0]
    scene.lights[1].ambient = [0.2, 0.2, 0.2, 1.0]
    comparison = figures.phong(scene, SIZE, PER_FRAGMENT, options)
    assert largest_error(figures, phong_scene(scene, options), comparison.b, phong_equation(options)) <= 2 / 255


@pytest.mark.parametrize("shading", ["per_fragment", "per_vertex"])
def test_every_addition_kept_draws_gls_picture(figures, shading) -> None:
    lens = Lens(show_lights=False, shading=shading)
    assert figures.phong(grazing_scene(), SIZE, lens, ALL_ADDITIONS).largest == 0


def test_without_additions_the_textbook_with_h_is_gls_picture_where_they_add_nothing(figures) -> None:
    """e_cm = 0, a_cli = 0, d_cli = s_cli, no cone, infinite viewer, one-sided, one colour, and a headlight
    (ĥ = VP_pli, so f_i never switches a highlight off): GL's additions add nothing, and the pictures agree."""
    scene = opengl_defaults()
    scene.material.front.specular = [0.7, 0.7, 0.7, 1.0]
    scene.material.front.shininess = 20.0
    assert figures.phong(scene, SIZE, PER_FRAGMENT, TEXTBOOK).largest <= 1


def test_the_uniform_driven_fallback_draws_the_same_figures(renderer, figures) -> None:
    scene = grazing_scene()
    fallback = Figures(Renderer(renderer.ctx, specialised=False))
    try:
        reflection = phong_equation(PhongOptions(specular_vector="reflection", clamp_attenuation=True))
        for equation in (STUDENT_RULE, reflection):
            lens = Lens(show_lights=False, shading="per_fragment", equation=equation)
            difference = np.abs(figures.image(scene, SIZE, lens).astype(int) - fallback.image(scene, SIZE, lens))
            assert difference.max() <= 1
        sums = [drawer.sum_image(scene, SIZE, PER_FRAGMENT) for drawer in (figures, fallback)]
        assert np.abs(sums[0] - sums[1]).max() < 1e-5
    finally:
        fallback.release()
        fallback.renderer.release()


def bright_scene() -> Scene:
    """Sums above 1 (two strong lights) and a negative light colour, so both clamps show."""
    scene = grazing_scene()
    scene.lights[0].position = [0.3, 0.4, 1.0, 0.0]
    scene.lights[0].diffuse = [1.6, 1.2, -1.5, 1.0]
    scene.material.front.emission = [0.0, 0.1, 0.0, 1.0]
    scene.lights[1].ambient = [0.1, 0.1, 0.1, 1.0]
    return scene


FLOAT_ROUNDING = 3e-5  # float32: a few ulp of sums up to 2 (per vertex each part is interpolated on its own)


@pytest.mark.parametrize("shading", ["per_fragment", "per_vertex"])
@pytest.mark.parametrize("per_light", [False, True])
def test_the_parts_add_up_to_the_sum(figures, shading, per_light) -> None:
    lens = Lens(show_lights=False, shading=shading)
    result = figures.decomposition(bright_scene(), SIZE, lens, DecompositionOptions(per_light=per_light))
    assert len(result.terms) == (8 if per_light else 5)  # 2 + 3 terms × 2 lights
    total = sum(term.color for term in result.terms)
    assert np.abs(total - result.total).max() < FLOAT_ROUNDING


def clamped_sum(result) -> np.ndarray:
    return np.rint(np.clip(result.total, 0.0, 1.0) * 255.0)


def test_per_fragment_the_clamp_of_the_sum_is_the_picture(figures) -> None:
    result = figures.decomposition(bright_scene(), SIZE, PER_FRAGMENT)
    assert np.abs(clamped_sum(result) - result.final)[result.covered].max() <= 1


def test_per_vertex_the_clamp_of_the_sum_is_the_picture_where_no_vertex_clamps(figures) -> None:
    """GL clamps c_pri and c_sec at each vertex and then interpolates (GL 2.1 §2.14.6): where no vertex leaves
    [0, 1] the clamp of the interpolated sum is the picture; where vertices clamp, it is not."""
    lens = Lens(show_lights=False, shading="per_vertex")
    calm = grazing_scene()
    calm.material.front.specular = [0.2, 0.2, 0.2, 1.0]
    result = figures.decomposition(calm, SIZE, lens)
    assert figures.clamp_overlay(calm, SIZE, lens).share == 0.0
    assert np.abs(clamped_sum(result) - result.final)[result.covered].max() <= 1
    bright = figures.decomposition(bright_scene(), SIZE, lens)
    assert np.abs(clamped_sum(bright) - bright.final)[bright.covered].max() > 1


def separate_specular_lesson() -> Scene:
    """Lesson 14: a negative diffuse light and a white highlight, GL_SEPARATE_SPECULAR_COLOR, per vertex."""
    from app.core import presets
    from app.core.resources import presets_dir

    scene = presets.load(presets_dir() / "lessons" / "14-separate-specular.json")
    assert scene.light_model.color_control == "separate_specular_color"
    return scene


@pytest.mark.parametrize("shading", ["per_fragment", "per_vertex", "flat"])
def test_with_separate_specular_the_clamped_sums_added_and_clamped_are_the_picture(figures, shading) -> None:
    """GL clamps c_pri (e_cm, a_cm*a_cs, ambient, diffuse) and c_sec (specular) apart, then adds them and clamps
    again (GL 2.1 §2.14.6, §3.9): that colour sum is the picture within 1/255; the clamp of the one sum c_pri + c_sec
    is not (issue 21: (7, 45, 84) shown for a pixel drawn (58, 58, 84))."""
    result = figures.decomposition(separate_specular_lesson(), SIZE, Lens(show_lights=False, shading=shading))
    sums, covered = result.separate, result.covered
    assert sums is not None
    primary = sum(term.color for term in result.terms if not term.secondary)
    secondary = sum(term.color for term in result.terms if term.secondary)
    assert np.abs(primary - sums.primary).max() < FLOAT_ROUNDING
    assert np.abs(secondary - sums.secondary).max() < FLOAT_ROUNDING
    assert sums.primary_clamped.min() >= 0.0 and sums.secondary_clamped.max() <= 1.0
    colour_sum = np.rint(sums.colour_sum() * 255.0)
    assert np.abs(colour_sum - result.final)[covered].max() <= 1
    assert np.abs(clamped_sum(result) - result.final)[covered].max() > 40
    if shading == "per_fragment":  # clamped where the pixel is lit: the clamp of the pixel's own sums
        assert np.abs(sums.primary_clamped - np.clip(sums.primary, 0.0, 1.0))[covered].max() < 1e-5


def test_per_vertex_clamp_c_pri_is_clamped_at_the_vertices_then_interpolated(figures) -> None:
    """Per vertex clamp(c_pri) is not the clamp of the interpolated c_pri where the vertices of a triangle clamp
    differently: GL clamps at each vertex, then interpolates (GL 2.1 §2.14.6)."""
    scene = separate_specular_lesson()
    scene.shape.tessellation = 8
    sums = figures.decomposition(scene, SIZE, Lens(show_lights=False, shading="per_vertex")).separate
    assert sums is not None
    assert np.abs(sums.primary_clamped - np.clip(sums.primary, 0.0, 1.0)).max() > 8 / 255


def test_the_single_colour_mode_has_no_separate_sums(figures) -> None:
    scene = separate_specular_lesson()
    scene.light_model.color_control = "single_color"
    result = figures.decomposition(scene, SIZE, PER_FRAGMENT)
    assert result.separate is None
    assert np.abs(clamped_sum(result) - result.final)[result.covered].max() <= 1


# Sizes at which llvmpipe's per-vertex interpolation gives lesson 14's specular term values such as −1e−13 between
# vertices (found by rendering sizes 40–460); on any driver the term must be drawn in its colours.
@pytest.mark.parametrize("side", [196, 235, 253, 355])
def test_a_per_vertex_term_that_is_never_negative_is_not_drawn_as_negative(figures, side) -> None:
    from app.core import figure_images as fig

    result = figures.decomposition(separate_specular_lesson(), (side, side), Lens(show_lights=False))
    specular = result.terms[-1]
    assert specular.name == "specular" and specular.color[result.covered].min() > -fig.SEEN
    shown = fig.show_term(specular.color, result.covered, result.background)
    assert not shown.signed and (shown.image[result.covered] == fig.quantize(specular.color)[result.covered]).all()


def test_the_sum_before_the_clamp_matches_numpy(figures) -> None:
    scene = bright_scene()
    mesh = geometry.build_mesh(scene.shape.kind, scene.shape.tessellation)
    with mock.patch.object(test_shaders, "evaluate", partial(evaluate, unclamped=True)):
        mask, expected = expected_pixels(scene, mesh, triangle_ids(figures.renderer.ctx, scene, mesh))
    drawn = figures.sum_image(scene, SIZE, PER_FRAGMENT)
    assert np.abs(drawn[..., :3][mask] - expected).max() < 1e-4
    assert (drawn[..., :3][mask] < 0).any() and (drawn[..., :3][mask] > 1).any()


def test_a_switched_off_term_is_empty(figures) -> None:
    scene = bright_scene()
    scene.terms.specular = False
    result = figures.decomposition(scene, SIZE, PER_FRAGMENT)
    specular = next(term for term in result.terms if term.name == "specular")
    assert not specular.on and not specular.color.any()


def test_the_clamp_overlay_marks_the_pixels_that_leave_0_1(figures) -> None:
    scene = bright_scene()
    overlay = figures.clamp_overlay(scene, SIZE, PER_FRAGMENT)
    total = figures.sum_image(scene, SIZE, PER_FRAGMENT)
    covered = total[..., 3] > 0.5
    outside = covered & ((total[..., :3] > 1) | (total[..., :3] < 0)).any(axis=2)
    assert overlay.share == pytest.approx(outside.sum() / covered.sum()) and 0.05 < overlay.share < 1
    assert overlay.below.any() and overlay.above.any()
    plain = figures.image(scene, SIZE, PER_FRAGMENT)
    assert (overlay.image[~(overlay.above | overlay.below)] == plain[~(overlay.above | overlay.below)]).all()
    assert figures.clamp_overlay(opengl_defaults(), SIZE, PER_FRAGMENT).share == 0.0


def test_the_split_is_per_vertex_left_and_per_fragment_right(figures) -> None:
    scene = grazing_scene()
    scene.shape.tessellation = 8
    picture, comparison = figures.split(scene, SIZE, PER_FRAGMENT, SplitOptions(position=0.25))
    column = SIZE[0] // 4
    vertex = figures.image(scene, SIZE, Lens(show_lights=False, shading="per_vertex"))
    fragment = figures.image(scene, SIZE, PER_FRAGMENT)
    assert (picture[:, :column] == vertex[:, :column]).all() and (picture[:, column:] == fragment[:, column:]).all()
    assert comparison.largest > 5
