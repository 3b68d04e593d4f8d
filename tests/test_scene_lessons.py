"""The lessons of several objects (20–22, the Red Book's material.c, teapots.c and scene.c): each claim of their
notes, tested in the direction the note states it, on the pictures `lighting-lab render` draws."""

from __future__ import annotations

import numpy as np
import pytest

from app.core import presets
from app.core.camera import model_matrix, projection_matrix, view_matrix
from app.core.geometry import object_mesh
from app.core.model import Scene
from app.gpu.offscreen import render_image
from app.gpu.renderer import Renderer
from tests.conftest import PRESETS
from tests.test_preset_library import press

LESSONS = PRESETS / "lessons"


def lesson(stem: str) -> Scene:
    return presets.load(LESSONS / f"{stem}.json")


def drawn(renderer: Renderer, scene: Scene, shading: str | None = None) -> np.ndarray:
    """The scene at its own viewport's size, (H, W, 3) int16."""
    assert scene.camera.viewport is not None
    size = (scene.camera.viewport[0], scene.camera.viewport[1])
    return render_image(renderer, scene, size, shading).astype(np.int16)  # type: ignore[arg-type]


def pixel_of(scene: Scene, index: int, point: tuple[float, float, float]) -> tuple[int, int]:
    """Where object `index`'s object-space `point` lands in the picture at the viewport's size: (column, row)."""
    assert scene.camera.viewport is not None
    width, height = scene.camera.viewport
    model_view = view_matrix(scene.camera) @ model_matrix(scene.objects[index].transform)
    clip = projection_matrix(scene.camera, width / height) @ model_view @ np.array([*point, 1.0])
    x, y = clip[0] / clip[3], clip[1] / clip[3]
    return int((x + 1.0) / 2.0 * width), int((1.0 - y) / 2.0 * height)


def object_pixels(renderer: Renderer, scene: Scene, index: int) -> np.ndarray:
    """Where object `index` is drawn: a (H, W) mask, from the picture of the scene with that object alone."""
    alone = scene.copy()
    alone.objects = [alone.objects[index]]
    pixels = drawn(renderer, alone)
    background = np.round(np.asarray(scene.view.background) * 255.0)
    mask: np.ndarray = np.abs(pixels - background).max(axis=2) > 0
    return mask


# ---- 20 · A plate of materials (material.c) ----


def test_20_the_bottom_of_each_sphere_is_e_cm_plus_a_cm_times_a_cs(renderer: Renderer) -> None:
    """"black in the top row's first three spheres, grey (0.28) and yellow (0.32, 0.32, 0.08) in the rows below,
    and e_cm added on the right"."""
    scene = lesson("20-plate-of-materials")
    assert len(scene.objects) == 12
    pixels = drawn(renderer, scene)
    a_cs = np.asarray(scene.light_model.ambient[:3])
    for index, item in enumerate(scene.objects):
        front = item.material.front
        expected = np.asarray(front.emission[:3]) + np.asarray(front.ambient[:3]) * a_cs
        column, row = pixel_of(scene, index, (0.0, -0.9, 0.2))  # near the bottom, turned away from the light
        assert np.abs(pixels[row, column] - np.round(expected * 255.0)).max() <= 1, (item.name, pixels[row, column])
    top_left = [pixel_of(scene, index, (0.0, -0.9, 0.2)) for index in range(3)]
    assert all(pixels[row, column].max() == 0 for column, row in top_left)  # black: no a_cm, no e_cm
    shades = {index: tuple(np.round(pixels[pixel_of(scene, index, (0.0, -0.9, 0.2))[::-1]]).tolist())
              for index in (4, 8)}
    assert shades[4] == (71, 71, 71) and shades[8] == (82, 82, 20)  # 0.28 grey; (0.32, 0.32, 0.08) yellow


def test_20_shininess_5_gives_a_wider_highlight_than_shininess_100(renderer: Renderer) -> None:
    scene = lesson("20-plate-of-materials")
    pixels = drawn(renderer, scene)
    brightness = pixels.sum(axis=2)
    diffuse_only = brightness[object_pixels(renderer, scene, 0)].max()  # the same sphere without s_cm
    highlight = brightness > diffuse_only + 30
    wide = (highlight & object_pixels(renderer, scene, 1)).sum()
    small = (highlight & object_pixels(renderer, scene, 2)).sum()
    assert small > 0 and wide > 4 * small, (wide, small)


# ---- 21 · 24 materials at once (teapots.c) ----


def test_21_the_teapots_are_squashed_to_16_18_of_their_height(renderer: Renderer) -> None:
    scene = lesson("21-24-materials-at-once")
    assert len(scene.objects) == 24
    mesh = object_mesh(scene.objects[0].shape)
    extent = np.ptp(mesh.positions, axis=0)  # the teapot's own width (x) and height (y)
    mask = object_pixels(renderer, scene, 0)
    rows, columns = np.nonzero(mask)
    measured = (np.ptp(rows) + 1) / (np.ptp(columns) + 1)
    isotropic = float(extent[1] / extent[0])
    assert measured == pytest.approx(isotropic * 16.0 / 18.0, rel=0.04)
    assert measured < 0.93 * isotropic


def test_21_plastic_highlights_are_nearly_grey_and_gold_s_is_tinted(renderer: Renderer) -> None:
    """Solo the specular term (Shift+5): the plastics' highlights have R, G and B within 0.1 of each other; gold's
    is gold."""
    scene = lesson("21-24-materials-at-once")
    specular = drawn(renderer, press(scene, "Shift+5"))
    names = [item.name for item in scene.objects]

    def brightest(name: str) -> np.ndarray:
        mask = object_pixels(renderer, scene, names.index(name))
        inside = specular[mask]
        peak: np.ndarray = inside[np.argmax(inside.sum(axis=1))]
        return peak

    for plastic in ("black plastic", "cyan plastic", "green plastic", "red plastic", "white plastic",
                    "yellow plastic"):
        peak = brightest(plastic)
        assert peak.max() > 100 and np.ptp(peak) <= 0.1 * 255 + 2, (plastic, peak)
    gold = brightest("gold")
    assert gold[0] - gold[2] > 0.2 * 255 * gold[0] / 255, gold  # R well above B, as in gold's s_cm


def test_21_glfrontface_changes_nothing_one_sided_but_culling_shows_it(renderer: Renderer) -> None:
    scene = lesson("21-24-materials-at-once")
    shown = drawn(renderer, scene)
    ccw = scene.copy()
    for item in ccw.objects:
        item.faces.front_face = "ccw"
    assert np.array_equal(drawn(renderer, ccw), shown)  # one-sided: the front/back choice picks no material
    culled = scene.copy()
    for item in culled.objects:
        item.faces.cull_face = "back"
    assert np.abs(drawn(renderer, culled) - shown).max() <= 1  # GL_CW: the outsides are the front faces
    for item in ccw.objects:
        item.faces.cull_face = "back"
    outsides_gone = drawn(renderer, ccw)
    teapot = object_pixels(renderer, scene, 0)
    changed = np.abs(outsides_gone - shown).max(axis=2)[teapot] > 8
    assert changed.mean() > 0.5  # GL_CCW and culling: the outside is culled, the far inside shows


# ---- 22 · Three objects, one light (scene.c) ----


def test_22_the_cone_points_up_and_each_object_is_where_its_matrix_puts_it(renderer: Renderer) -> None:
    scene = lesson("22-three-objects-one-light")
    assert [item.shape.kind for item in scene.objects] == ["glutSolidTorus", "glutSolidCone", "glutSolidSphere"]
    tip, base = pixel_of(scene, 1, (0.0, 0.0, 1.8)), pixel_of(scene, 1, (0.0, 0.0, 0.0))
    assert tip[1] < base[1] - 100  # +z of the cone is up on the screen: its tip points up
    size = (scene.camera.viewport[0], scene.camera.viewport[1])  # type: ignore[index]
    assert renderer.probe_hit(scene, size, tip).object == 1  # type: ignore[union-attr]
    assert renderer.probe_hit(scene, size, pixel_of(scene, 2, (0.3, 0.3, 0.9))).object == 2  # type: ignore[union-attr]


def test_22_one_light_for_all_the_sphere_is_bright_upper_right_dark_lower_left(renderer: Renderer) -> None:
    scene = lesson("22-three-objects-one-light")
    pixels = drawn(renderer, scene)
    upper_right = pixels[pixel_of(scene, 2, (0.55, 0.55, 0.6))[::-1]].sum()
    lower_left = pixels[pixel_of(scene, 2, (-0.55, -0.55, 0.6))[::-1]].sum()
    assert upper_right > 3 * lower_left + 150, (upper_right, lower_left)


def test_22_rotations_and_translations_keep_the_normals_unit(renderer: Renderer) -> None:
    """"the normals stay unit without GL_NORMALIZE": turning GL_NORMALIZE on changes no pixel by more than a
    rounding."""
    scene = lesson("22-three-objects-one-light")
    assert {item.transform.normals for item in scene.objects} == {"none"}
    normalized = scene.copy()
    for item in normalized.objects:
        item.transform.normals = "normalize"
    assert np.abs(drawn(renderer, normalized) - drawn(renderer, scene)).max() <= 1
