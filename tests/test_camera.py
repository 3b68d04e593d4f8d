"""Pure: the camera matrices against pyglm's gluLookAt/gluPerspective, camera moves, light placement
and the viewport's light markers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pyglm import glm

from app.core import camera
from app.core.markers import ARROW_DISTANCE, light_anchors, light_markers
from app.core.model import Camera, opengl_defaults

vectors = st.tuples(*[st.floats(-10, 10, allow_nan=False)] * 3)


def glm_matrix(matrix) -> np.ndarray:
    return np.array(matrix.to_list()).T  # pyglm lists columns; numpy here holds rows


@settings(max_examples=50, deadline=None)
@given(vectors, vectors)
def test_look_at_matches_glm(eye, target) -> None:
    if np.linalg.norm(np.subtract(eye, target)) < 1e-3:
        return
    up = (0.0, 1.0, 0.0)
    if np.linalg.norm(np.cross(np.subtract(target, eye), up)) < 1e-3:
        return
    expected = glm_matrix(glm.lookAt(glm.vec3(eye), glm.vec3(target), glm.vec3(up)))
    # glm computes in float32: the translation, a dot product with the eye, is good to ~1e-6 of |eye|
    scale = max(1.0, float(np.linalg.norm(eye)))
    np.testing.assert_allclose(camera.look_at(np.array(eye), np.array(target), np.array(up)), expected,
                               atol=1e-5 * scale)


@pytest.mark.parametrize(("fov", "aspect", "near", "far"), [(45, 4 / 3, 0.1, 100), (90, 1, 1, 10), (20, 2.5, 0.5, 7)])
def test_perspective_matches_glm(fov, aspect, near, far) -> None:
    expected = glm_matrix(glm.perspective(glm.radians(fov), aspect, near, far))
    np.testing.assert_allclose(camera.perspective(fov, aspect, near, far), expected, atol=1e-6)


def test_orbit_keeps_distance_target_and_stops_short_of_the_pole() -> None:
    cam = Camera(eye=[0.0, 0.0, 5.0])
    camera.orbit(cam, 90.0, 0.0)
    np.testing.assert_allclose(cam.eye, [5.0, 0.0, 0.0], atol=1e-9)
    camera.orbit(cam, 0.0, 200.0)
    assert np.linalg.norm(cam.eye) == pytest.approx(5.0)
    elevation = math.degrees(math.asin(cam.eye[1] / 5.0))
    assert elevation == pytest.approx(89.0)
    camera.view_matrix(cam)  # still a valid view: up is not parallel to the view direction


def test_dolly_and_pan() -> None:
    cam = Camera()
    camera.dolly(cam, 0.5)
    assert cam.eye == pytest.approx([0.0, 0.0, 2.5])
    camera.dolly(cam, 1e-6)
    assert np.linalg.norm(cam.eye) == pytest.approx(0.2)
    camera.pan(cam, 1.0, 2.0)
    assert cam.eye == pytest.approx([1.0, 2.0, 0.2]) and cam.target == pytest.approx([1.0, 2.0, 0.0])


def test_world_lights_are_transformed_like_gl_light_after_glu_look_at() -> None:
    scene = opengl_defaults()
    scene.camera.eye = [5.0, 0.0, 0.0]
    light = scene.lights[0]
    light.space = "world"
    light.position = [0.0, 0.0, 2.0, 1.0]
    light.spot_direction = [0.0, 0.0, -2.0]
    view = camera.view_matrix(scene.camera)
    position, direction = camera.light_in_eye_space(light, view)
    np.testing.assert_allclose(position, view @ [0.0, 0.0, 2.0, 1.0])
    np.testing.assert_allclose(direction, view[:3, :3] @ [0.0, 0.0, -2.0])  # unnormalised, as GL stores it
    light.space = "eye"
    np.testing.assert_allclose(camera.light_in_eye_space(light, view)[0], [0.0, 0.0, 2.0, 1.0])


def test_markers_for_point_spot_and_directional_lights() -> None:
    scene = opengl_defaults()  # light 0: a headlight straight at the object, seen end-on: no arrow
    scene.camera.eye = [0.0, 0.0, 5.0]
    point, spot, sun = scene.lights[1], scene.lights[2], scene.lights[3]
    for light in (point, spot, sun):
        light.enabled = True
        light.space = "world"
    point.position = [1.0, 2.0, 0.0, 2.0]  # the point is xyz/w
    spot.position = [0.0, 2.0, 0.0, 1.0]
    spot.spot_direction = [0.0, -1.0, 0.0]
    spot.spot_cutoff = 30.0
    sun.position = [1.0, 0.0, 0.0, 0.0]
    markers = {m.index: m for m in light_markers(scene, camera.view_matrix(scene.camera))}
    assert sorted(markers) == [1, 2, 3]
    assert markers[1].kind == "point" and markers[1].position_world == pytest.approx([0.5, 1.0, 0.0])
    assert markers[2].kind == "spot"
    # The cone's axis (its −z) points along the spot direction, and its radius/height is tan(cutoff).
    axis = markers[2].model[:3, :3] @ [0.0, 0.0, -1.0]
    assert axis / np.linalg.norm(axis) == pytest.approx([0.0, -1.0, 0.0])
    radius = np.linalg.norm(markers[2].model[:3, 0])
    assert radius / np.linalg.norm(axis) == pytest.approx(math.tan(math.radians(30.0)))
    tip = markers[3].model @ [0.0, 0.0, -1.0, 1.0]
    assert markers[3].kind == "directional" and tip[:3] == pytest.approx([ARROW_DISTANCE, 0.0, 0.0])


def test_every_enabled_light_has_an_anchor_and_end_on_arrows_say_which_way() -> None:
    scene = opengl_defaults()  # light 0: GL's headlight (0, 0, 1, 0) in eye space, its light going away
    scene.camera.eye = [0.0, 0.0, 5.0]
    view = camera.view_matrix(scene.camera)
    behind = scene.lights[1]
    behind.enabled, behind.space, behind.position = True, "world", [0.0, 0.0, -1.0, 0.0]  # towards the eye
    tilted = scene.lights[2]
    tilted.enabled, tilted.space = True, "eye"
    tilted.position = [math.sin(math.radians(22.0)), 0.0, math.cos(math.radians(22.0)), 0.0]  # 22° off axis
    anchors = {a.index: a for a in light_anchors(scene, view)}
    assert sorted(anchors) == [0, 1, 2]
    assert anchors[0].end_on and not anchors[0].toward_viewer  # ⊗: GL's headlight seen from behind
    assert anchors[1].end_on and anchors[1].toward_viewer  # ⊙
    assert not anchors[2].end_on  # 22° off the line of sight: the arrow itself is drawn
    assert sorted(m.index for m in light_markers(scene, view)) == [2]  # end-on arrows: the sign instead


@pytest.mark.parametrize(("clip", "expected"), [
    ((0.0, 0.0, 0.5, 1.0), None),  # on the image
    ((3.0, 0.0, 0.5, 1.0), (190.0, 50.0, 1.0, 0.0)),  # right of it: on the right edge, pointing right
    ((0.0, 2.0, 0.5, 1.0), (100.0, 10.0, 0.0, -1.0)),  # above it: on the top edge, pointing up
    ((1.0, 0.0, 0.5, -1.0), (190.0, 50.0, 1.0, 0.0)),  # behind the eye, to its right: turn right
])
def test_a_light_off_the_image_is_pointed_at_from_its_edge(clip, expected) -> None:
    from app.ui.views.viewport import edge_position

    got = edge_position(np.array(clip), (200, 100), 10.0)
    assert got == (None if expected is None else pytest.approx(expected))


def test_vector_labels_at_a_pin_cover_neither_each_other_nor_an_arrow() -> None:
    """VP_e, VP_pl0 and ĥ_0 ending close together (lesson 11's pin, seen nearly end-on): spread, so that no label
    hides the VP arrow or another label."""
    from app.ui.views.viewport import _crosses, _overlap, place_labels

    pin = (480.0, 370.0)
    arrows = [(pin, (700.0, 300.0), (170.0, 16.0)),  # VP_pl0  θ = 74° to n
              (pin, (660.0, 300.0), (120.0, 16.0)),  # ĥ_0  n·ĥ = 0.94
              (pin, (590.0, 368.0), (190.0, 16.0)),  # VP_e = (0, 0, 1): viewer at infinity
              (pin, (600.0, 369.0), (20.0, 16.0))]  # n
    corners = place_labels(arrows, 4.0, (0.0, 0.0, 800.0, 640.0))
    rects = [(x, y, size[0], size[1]) for (x, y), (_start, _end, size) in zip(corners, arrows, strict=True)]
    for k, rect in enumerate(rects):
        assert not any(_overlap(rect, other) for other in rects[:k]), (k, rects)
        assert not any(_crosses(rect, start, end) for start, end, _size in arrows), (k, rect)
        assert rect[0] >= 0.0 and rect[0] + rect[2] <= 800.0
    lone = place_labels([((100.0, 100.0), (200.0, 100.0), (40.0, 14.0))], 4.0, (0.0, 0.0, 800.0, 640.0))
    assert lone == [(204.0, 93.0)]  # alone: just past its arrow's end


def test_vector_labels_at_2x_stay_inside_the_image_and_off_the_legend() -> None:
    """The README's 1280×720 picture at UI scale 2: two lights' VP, ĥ and the infinite viewer's VP_e at a pin near
    the top of a small image, the lights' legend in its top-left corner. Every label is whole inside the image,
    covers neither the legend nor another label, and no arrow."""
    from app.ui.views.viewport import _crosses, _overlap, place_labels

    image, legend = (16.0, 158.0, 758.0, 488.0), (24.0, 168.0, 494.0, 72.0)
    pin = (335.0, 340.0)
    arrows = [(pin, (285.0, 283.0), (26.0, 30.0)),  # n
              (pin, (352.0, 318.0), (232.0, 30.0)),  # VP_pl0  θ = 38° to n
              (pin, (348.0, 320.0), (232.0, 30.0)),  # VP_pl1  θ = 45° to n
              (pin, (340.0, 322.0), (172.0, 30.0)),  # ĥ_0  n·ĥ = 0.79
              (pin, (342.0, 321.0), (172.0, 30.0)),  # ĥ_1  n·ĥ = 0.75
              (pin, (335.0, 300.0), (382.0, 30.0))]  # VP_e = (0, 0, 1): viewer at infinity
    corners = place_labels(arrows, 4.0, image, [legend])
    rects = [(x, y, size[0], size[1]) for (x, y), (_start, _end, size) in zip(corners, arrows, strict=True)]
    for k, rect in enumerate(rects):
        assert not _overlap(rect, legend), (k, rect)
        assert not any(_overlap(rect, other) for other in rects[:k]), (k, rects)
        assert not any(_crosses(rect, start, end) for start, end, _size in arrows), (k, rect)
        assert image[0] <= rect[0] and rect[0] + rect[2] <= image[0] + image[2], (k, rect)
        assert image[1] <= rect[1] and rect[1] + rect[3] <= image[1] + image[3], (k, rect)


def test_a_black_lights_label_is_not_drawn_black_on_the_dark_label_box() -> None:
    from app.ui import theme

    assert theme.label_ink((0.0, 0.0, 0.0, 1.0)) == theme.palette().legend_text
    assert theme.label_ink((1.0, 0.55, 0.9, 1.0)) == (1.0, 0.55, 0.9, 1.0)  # a readable colour is kept


def test_lights_at_one_place_are_one_sign_with_all_their_numbers_and_the_brightest_colour() -> None:
    """GL's defaults with all eight lights enabled: all at (0, 0, 1, 0); the white headlight is the one drawn."""
    from app.core.markers import light_numbers, light_places

    scene = opengl_defaults()
    for light in scene.lights:
        light.enabled = True
    view = camera.view_matrix(scene.camera)
    (place,) = light_places(scene, view)
    assert place.label == "L0–L7" and place.anchor.index == 0
    for light in scene.lights:
        light.space = "world"  # fixed in the world, not to the eye: seen from the side, the arrows are drawn
    scene.camera.eye = [2.0, 1.0, 3.0]  # one of them, white
    view = camera.view_matrix(scene.camera)
    markers = light_markers(scene, view)
    assert [m.index for m in markers] == [0] and markers[0].color == (1.0, 1.0, 1.0)
    scene.lights[0].enabled = False
    assert light_places(scene, camera.view_matrix(scene.camera))[0].label == "L1–L7"
    assert [light_numbers(n) for n in ([3], [0, 1], [0, 1, 2, 5], [0, 2, 3])] == ["L3", "L0,1", "L0–2,5", "L0,2,3"]


@pytest.mark.parametrize(("factor", "key"), [("attenuation", "6"), ("spot", "7")])
def test_showing_a_switched_off_factor_says_it_is_off_not_that_it_is_shown(factor, key, tmp_path) -> None:
    """Key 6 then Shift+6 on lesson 8: att_i is 1 everywhere, and the words say so (spot_i, key 7, alike)."""
    from app.core.document import Document
    from app.core.state import LabState
    from app.ui.views.viewport import factor_view_banner, term_caption

    state = LabState(Document(tmp_path / "home"))
    state.lens.factor_view = factor
    symbol = "att_i" if factor == "attenuation" else "spot_i"
    assert factor_view_banner(state).startswith(f"Showing {symbol} alone")
    assert term_caption(state) == f"showing {symbol} alone"
    setattr(state.scene.terms, factor, False)
    banner = factor_view_banner(state)
    assert "Showing" not in banner and f"{symbol} is switched off (key {key})" in banner and f"{symbol} = 1" in banner
    assert "switched off" in term_caption(state) and f"{symbol} = 1 everywhere" in term_caption(state)


def test_a_view_matrix_turns_into_the_look_at_of_the_same_view_when_the_camera_moves() -> None:
    from app.core.camera import as_look_at, gl_matrix, orbit, rotation_matrix, view_matrix
    from app.core.model import Camera

    view = rotation_matrix(20.0, [1.0, 0.0, 0.0])
    view[:3, 3] = [0.5, -0.25, -6.0]
    camera = Camera(view_matrix=[float(v) for v in view.T.reshape(-1)])
    assert np.allclose(view_matrix(camera), view)
    as_look_at(camera)
    assert camera.view_matrix is None and np.allclose(view_matrix(camera), view, atol=1e-12)
    moved = Camera(view_matrix=[float(v) for v in view.T.reshape(-1)])
    orbit(moved, 10.0, 0.0)
    assert moved.view_matrix is None and not np.allclose(view_matrix(moved), gl_matrix(list(view.T.reshape(-1))))


def _columns(matrix: np.ndarray) -> list[float]:
    return [float(v) for v in matrix.T.reshape(-1)]


def test_a_loaded_projection_matrix_is_used_as_given_whatever_the_pictures_aspect() -> None:
    skewed = camera.perspective(40.0, 1.0, 1.0, 20.0) @ camera.look_at(
        np.array([1.0, 2.0, 5.0]), np.zeros(3), np.array([0.0, 1.0, 0.0]))  # gluLookAt on GL_PROJECTION
    scene_camera = Camera(projection="matrix", projection_matrix=_columns(skewed))
    for aspect in (0.5, 1.0, 16 / 9):
        assert camera.projection_matrix(scene_camera, aspect).tolist() == skewed.tolist()


def test_orbit_dolly_and_pan_move_the_view_and_keep_a_loaded_projection() -> None:
    projection = _columns(camera.frustum(-0.3, 0.5, -0.4, 0.4, 1.0, 30.0))
    moved = Camera(projection="matrix", projection_matrix=list(projection))
    before = camera.view_matrix(moved)
    camera.orbit(moved, 15.0, 5.0)
    camera.dolly(moved, 0.8)
    camera.pan(moved, 0.1, -0.2)
    assert moved.projection == "matrix" and moved.projection_matrix == projection
    assert not np.allclose(camera.view_matrix(moved), before)


@pytest.mark.parametrize(("values", "words"), [
    (None, "write 16 numbers"),
    ([1.0] * 15, "write 16 numbers"),
    ([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, math.inf], "not a finite number"),
    ([0.0] * 16, "singular"),
    ([1.0, 2.0, 3.0, 4.0] * 4, "singular"),  # four equal columns
    (_columns(np.diag([1.0, 1.0, 1.0, 0.0])), "singular"),  # w = 0 everywhere
])
def test_a_projection_matrix_is_16_finite_numbers_and_invertible(values: list[float] | None, words: str) -> None:
    from app.core.model import projection_checks

    ((key, problem),) = projection_checks(Camera(projection="matrix", projection_matrix=values))
    assert key == "projection_matrix" and problem is not None and words in problem and "\n" not in problem


@pytest.mark.parametrize("matrix", [
    camera.perspective(45.0, 1.0, 0.001, 1e5),  # a tiny determinant in big units: still invertible
    camera.ortho(0.0, 800.0, 0.0, 600.0, -1.0, 1.0),  # gluOrtho2D on a window's pixels
    camera.frustum(-1e-4, 1e-4, -1e-4, 1e-4, 1e-3, 1.0),
])
def test_an_invertible_projection_matrix_passes_whatever_its_scale(matrix: np.ndarray) -> None:
    from app.core.model import projection_checks

    assert projection_checks(Camera(projection="matrix", projection_matrix=_columns(matrix))) == [
        ("projection_matrix", None)]
