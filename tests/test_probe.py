"""The equation at a pixel (app.core.analysis and the renderer's probe): the readout's terms add up to
evaluate; per fragment its colour is the rendered pixel, per vertex the three vertices' blend is, flat the
provoking vertex's colour is; the
probe names the triangle drawn at the pixel; Copy's text and Export's CSV carry the same numbers."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.core import analysis, geometry, presets
from app.core.camera import to_eye_space, view_matrix
from app.core.lighting import evaluate
from app.core.model import Scene, opengl_defaults
from app.gpu.offscreen import render_image
from tests import strategies
from tests.conftest import PRESETS
from tests.test_shaders import SIZE, triangle_ids

PIXEL_TOLERANCE = 2 / 255
LESSONS = ["05-specular-high-shininess", "08-attenuation", "10-spot-per-fragment", "11-light-behind-surface",
           "13-two-sided", "14-separate-specular"]


def lesson(name: str) -> Scene:
    return presets.load(PRESETS / "lessons" / f"{name}.json")


def grid_pixels() -> list[tuple[int, int]]:
    """A 16 × 12 grid over a SIZE picture, (x, y) with y down from the top-left."""
    xs = np.linspace(3, SIZE[0] - 4, 16).round().astype(int)
    ys = np.linspace(3, SIZE[1] - 4, 12).round().astype(int)
    return [(int(x), int(y)) for y in ys for x in xs]


# ---- pure: the readout is the equation ----


@settings(max_examples=60, deadline=None)
@given(scene=strategies.scenes(), seed=st.integers(0, 2**32 - 1), face=st.sampled_from(["front", "back"]))
def test_for_every_legal_scene_the_readouts_terms_add_up_to_evaluate(scene, seed, face) -> None:
    rng = np.random.default_rng(seed)
    V = rng.uniform(-5.0, 5.0, 3)
    n = rng.normal(size=3)
    r = analysis.readout(scene, V, n, face)
    lit = evaluate(scene, V[None], n[None], face)
    np.testing.assert_allclose(np.clip(r.primary_sum, 0.0, 1.0), lit.primary[0, :3], atol=1e-9)
    np.testing.assert_allclose(np.clip(r.secondary_sum, 0.0, 1.0), lit.secondary[0, :3], atol=1e-9)
    np.testing.assert_allclose(r.color, lit.color[0], atol=1e-9)
    unclamped = lit.emission[0] + lit.global_ambient[0] + sum(
        (t.ambient[0] + t.diffuse[0] + t.specular[0] for t in lit.lights), np.zeros(3))
    np.testing.assert_allclose(r.primary_sum + r.secondary_sum, unclamped, rtol=1e-9, atol=1e-9)


def test_the_csv_has_a_row_per_symbol_with_the_readouts_numbers() -> None:
    scene = lesson("14-separate-specular")
    scene.terms.diffuse = False
    r = analysis.readout(scene, np.array([0.2, 0.3, -3.0]), np.array([0.1, 0.2, 1.0]))
    rows = list(csv.reader(io.StringIO(analysis.as_csv(r, shown=np.array([255, 128, 0])))))
    assert tuple(rows[0]) == analysis.CSV_HEADER
    by_symbol = {(row[0], row[1]): row[2:] for row in rows[1:]}
    assert by_symbol[("face", "")][3] == "front"
    np.testing.assert_allclose([float(v) for v in by_symbol[("c", "")]], r.color, atol=1e-5)
    for term in r.terms:
        cells = by_symbol[(term.symbol, "" if term.light is None else str(term.light))]
        np.testing.assert_allclose([float(v) for v in cells[:3]], term.value, atol=1e-5)
        assert cells[3] == ("on" if term.on else "off")
    assert any(row[3] == "off" for key, row in by_symbol.items() if "d_cm*d_cl" in key[0])
    f = r.lights[0]
    assert float(by_symbol[("n·ĥ_i", "0")][3]) == pytest.approx(f.n_dot_h, abs=1e-5)
    assert float(by_symbol[("f_i", "0")][3]) == f.f
    np.testing.assert_allclose([float(v) for v in by_symbol[("shown (8-bit/255)", "")][:3]], [1.0, 128 / 255, 0.0])


def test_the_blend_weights_are_the_barycentric_coordinates_of_the_point() -> None:
    triangle = np.array([[0.0, 0.0, -2.0], [1.0, 0.0, -3.0], [0.0, 2.0, -4.0]])
    weights = np.array([0.2, 0.5, 0.3])
    np.testing.assert_allclose(analysis.barycentric(triangle, weights @ triangle), weights, atol=1e-12)
    with pytest.raises(ValueError, match="no area"):
        analysis.barycentric(np.zeros((3, 3)), np.zeros(3))


def test_per_vertex_two_sided_the_back_face_blends_the_back_colours() -> None:
    """A plane seen from below, two-sided: the vertices are lit with the back material and −n."""
    scene = opengl_defaults()
    scene.light_model.two_side = True
    scene.material.back.diffuse = [0.0, 0.0, 1.0, 1.0]
    mesh = geometry.build_mesh("plane", 4)
    scene.camera.eye = [0.3, -3.0, 0.5]
    view_point = mesh.positions[mesh.indices[5]].astype(float).mean(axis=0)
    V, _ = to_eye_space(view_matrix(scene.camera), view_point, np.zeros(3))
    blend = analysis.vertex_blend(scene, mesh.positions, mesh.normals, mesh.indices[5], V[0], "back")
    np.testing.assert_allclose(blend.weights, [1 / 3] * 3, atol=1e-9)
    assert blend.color[2] > 0.5 and blend.color[0] < 0.1, "lit blue by the back material, the light on −n's side"
    readout = analysis.readout(scene, V[0], mesh.normals[mesh.indices[5][0]].astype(float) @ view_matrix(
        scene.camera)[:3, :3].T, "back")
    np.testing.assert_allclose(blend.normals, np.tile(readout.normal, (3, 1)), atol=1e-9)  # one convention: −n
    json = analysis.blend_json(blend)
    assert np.allclose(json["n_k"], [readout.normal] * 3)


# ---- on GL: the probe at pixels of the rendered picture ----


@pytest.mark.gl
@pytest.mark.parametrize("name", LESSONS)
def test_per_fragment_the_readouts_colour_is_the_rendered_pixel(renderer, name) -> None:
    scene = lesson(name)
    image = render_image(renderer, scene, SIZE, "per_fragment").astype(np.float64) / 255.0
    ids = triangle_ids(renderer.ctx, scene, geometry.build_mesh(scene.shape.kind, scene.shape.tessellation))
    worst, faces = 0.0, set()
    for x, y in grid_pixels():
        hit = renderer.probe_hit(scene, SIZE, (x, y))
        assert (hit is None) == (ids[y, x] == 0), (x, y)
        if hit is None:
            continue
        assert hit.triangle == ids[y, x] - 1, (x, y)
        faces.add(hit.face)
        r = analysis.readout(scene, hit.position, hit.normal, hit.face)
        worst = max(worst, float(np.abs(r.color[:3] - image[y, x]).max()))
    assert (ids[[y for _, y in grid_pixels()], [x for x, _ in grid_pixels()]] > 0).sum() >= 20
    assert worst <= PIXEL_TOLERANCE, f"{name}: the readout is {worst * 255:.2f}/255 off the pixel"
    if name.startswith("13"):
        assert faces == {"front", "back"}, "lesson 13 shows both faces"


@pytest.mark.gl
@pytest.mark.parametrize("name", LESSONS)
def test_per_vertex_the_vertices_blend_is_the_rendered_pixel(renderer, name) -> None:
    scene = lesson(name)
    image = render_image(renderer, scene, SIZE, "per_vertex").astype(np.float64) / 255.0
    worst, hits = 0.0, 0
    for x, y in grid_pixels():
        hit = renderer.probe_hit(scene, SIZE, (x, y))
        if hit is None:
            continue
        hits += 1
        blend = analysis.triangle_blend(scene, hit.triangle, hit.position, hit.face)
        assert blend.weights.sum() == pytest.approx(1.0)
        assert blend.weights.min() >= -1e-3, (x, y, blend.weights)  # the point is inside its triangle
        np.testing.assert_allclose(blend.weights @ blend.positions, hit.position, atol=1e-4)
        worst = max(worst, float(np.abs(blend.color[:3] - image[y, x]).max()))
    assert hits >= 20
    assert worst <= PIXEL_TOLERANCE, f"{name}: the blend is {worst * 255:.2f}/255 off the pixel"


@pytest.mark.gl
@pytest.mark.parametrize("name", LESSONS)
def test_flat_the_provoking_vertexs_colour_is_the_rendered_pixel(renderer, name) -> None:
    """Flat (glShadeModel(GL_FLAT)): the whole triangle is its last vertex's colours, which the readout's lines
    and JSON name, while the equation at the point and the vertices' blend may differ from the pixel."""
    scene = lesson(name)
    image = render_image(renderer, scene, SIZE, "flat").astype(np.float64) / 255.0
    worst, hits, differs = 0.0, 0, False
    for x, y in grid_pixels():
        hit = renderer.probe_hit(scene, SIZE, (x, y))
        if hit is None:
            continue
        hits += 1
        shown, last = image[y, x], hit
        blend = analysis.pixel_blend(scene, "flat", hit.triangle, hit.position, hit.face)
        assert blend is not None and blend.flat
        np.testing.assert_array_equal(blend.shading_weights, [0.0, 0.0, 1.0])
        worst = max(worst, float(np.abs(blend.color[:3] - image[y, x]).max()))
        smooth = analysis.pixel_blend(scene, "per_vertex", hit.triangle, hit.position, hit.face)
        assert smooth is not None
        differs |= float(np.abs(smooth.color[:3] - blend.color[:3]).max()) > 2 * PIXEL_TOLERANCE
    assert hits >= 20
    assert worst <= PIXEL_TOLERANCE, f"{name}: the provoking vertex is {worst * 255:.2f}/255 off the pixel"
    if name != "10-spot-per-fragment":  # no vertex of its coarse plane is in the cone: all have one colour
        assert differs, f"{name}: flat and per vertex must differ somewhere for this test to mean anything"
    r = analysis.readout(scene, last.position, last.normal, last.face)
    lines = analysis.shown_lines(r, shown * 255, blend) + analysis.blend_lines(blend)
    assert "the provoking vertex's colour" in lines[1] and "vertex 3's colour" in lines[1]
    assert sum("← provoking" in line for line in lines) == 1 and lines[-1].startswith("pixel = clamp(c_pri_3")
    data = analysis.blend_json(blend)
    assert data["provoking k"] == 3 and data["c (provoking vertex)"] == blend.color.tolist()
    assert "c (provoking vertex)" in analysis.as_csv(r, shown * 255, blend)


@pytest.mark.gl
def test_per_vertex_separate_specular_is_summed_after_the_interpolation(renderer) -> None:
    """GL 2.1 §3.9: c_pri and c_sec are interpolated apart and summed per pixel, so where a vertex has
    c_pri + c_sec > 1 the pixel is brighter than the vertices' clamped sums interpolated."""
    scene = opengl_defaults()
    scene.shape.tessellation = 8
    scene.light_model.color_control = "separate_specular_color"
    scene.material.front.diffuse = [0.9, 0.6, 0.3, 1.0]
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 4.0
    scene.lights[0].position = [1.0, 1.0, 2.0, 0.0]
    image = render_image(renderer, scene, SIZE, "per_vertex").astype(np.float64) / 255.0
    worst, largest_gap = 0.0, 0.0
    for x, y in grid_pixels():
        hit = renderer.probe_hit(scene, SIZE, (x, y))
        if hit is None:
            continue
        blend = analysis.triangle_blend(scene, hit.triangle, hit.position, hit.face)
        summed_first = blend.weights @ np.clip(blend.primary[:, :3] + blend.secondary[:, :3], 0.0, 1.0)
        largest_gap = max(largest_gap, float(np.abs(blend.color[:3] - summed_first).max()))
        worst = max(worst, float(np.abs(blend.color[:3] - image[y, x]).max()))
    assert largest_gap > 0.05, "the scene must tell the two orders apart"
    assert worst <= PIXEL_TOLERANCE


@pytest.mark.gl
def test_per_vertex_the_pixel_is_the_blend_not_the_equation_at_the_point(renderer) -> None:
    """Lesson 10's coarse plane per vertex: under the spot the equation is bright, but no vertex is in
    the cone, so the pixel (and the blend) is dark; the lines say so."""
    scene = lesson("10-spot-per-fragment")
    image = render_image(renderer, scene, SIZE, "per_vertex")
    brightest = np.unravel_index(render_image(renderer, scene, SIZE, "per_fragment").sum(axis=2).argmax(),
                                 image.shape[:2])
    y, x = int(brightest[0]), int(brightest[1])
    hit = renderer.probe_hit(scene, SIZE, (x, y))
    assert hit is not None
    r = analysis.readout(scene, hit.position, hit.normal, hit.face)
    blend = analysis.triangle_blend(scene, hit.triangle, hit.position, hit.face)
    assert r.color[:3].max() - blend.color[:3].max() > 0.3
    assert np.abs(blend.color[:3] - image[y, x] / 255.0).max() <= PIXEL_TOLERANCE
    lines = analysis.shown_lines(r, image[y, x], blend) + analysis.blend_lines(blend)
    assert "interpolated from the three vertices' colours" in lines[2]
    assert analysis.triple(blend.color[:3]) in lines[1] and analysis.triple(r.color[:3]) in lines[1]
    assert sum(line.startswith("  vertex ") for line in lines) == 3


@pytest.mark.gl
def test_lesson_11s_dark_side_shows_f_0_although_n_dot_h_is_positive(renderer) -> None:
    scene = lesson("11-light-behind-surface")
    image = render_image(renderer, scene, SIZE, "per_fragment").astype(np.float64) / 255.0
    dark_side = 0
    for x, y in grid_pixels():
        hit = renderer.probe_hit(scene, SIZE, (x, y))
        if hit is None:
            continue
        r = analysis.readout(scene, hit.position, hit.normal, hit.face)
        f = r.lights[0]
        if f.n_dot_vp <= 0.0 and f.n_dot_h > 0.0:
            dark_side += 1
            assert f.f == 0 and f.specular_power > 0.0
            specular = next(t for t in r.terms if t.kind == "specular")
            assert not specular.value.any(), "f_i = 0 removes the highlight"
            assert np.abs(r.color[:3] - image[y, x]).max() <= PIXEL_TOLERANCE
            assert "f_i = 0" in f.f_reason and "no highlight although n·ĥ_i" in f.f_reason
            assert f"  {f.f_reason}" in analysis.text_lines(r, "per_fragment")
    assert dark_side >= 5, "the grid must cross lesson 11's dark side where n·ĥ > 0"


@pytest.mark.gl
def test_probe_keeps_returning_position_normal_and_face(renderer) -> None:
    scene = opengl_defaults()
    centre = (SIZE[0] // 2, SIZE[1] // 2)
    hit = renderer.probe_hit(scene, SIZE, centre)
    position, normal, face = renderer.probe(scene, SIZE, centre)
    np.testing.assert_array_equal(position, hit.position)
    np.testing.assert_array_equal(normal, hit.normal)
    assert face == hit.face == "front"
    assert renderer.probe(scene, SIZE, (0, 0)) is None and renderer.probe_hit(scene, SIZE, (0, 0)) is None
