"""Tier 3: a scene of several objects in the renderer. Each object's lighting block is uploaded only when it
changed, so editing one object uploads one block whatever the number of the others, and an unchanged frame
uploads none; what an object reuses from the frame before (its matrices, the variant it shares with the
others) still follows every edit. `python -m app.bench --only objects` times it; these tests check behaviour."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest

from app.core import camera as camera_math
from app.core import presets
from app.core.model import Scene, Step
from app.gpu.renderer import Renderer, RenderTarget
from tests.conftest import PRESETS

pytestmark = pytest.mark.gl

SIZE = (160, 180)  # teapots.c's glOrtho box, 16 wide and 18 tall, at 10 pixels a unit


def teapots() -> Scene:
    """Lesson 21: teapots.c's 24 teapots, each with its own glTranslate and glMaterial."""
    return presets.load(PRESETS / "lessons" / "21-24-materials-at-once.json")


@pytest.fixture
def target(renderer: Renderer) -> Iterator[RenderTarget]:
    made = renderer.create_target(SIZE)
    yield made
    renderer.release_target(made)


def uploads(renderer: Renderer, scene: Scene, target: RenderTarget) -> int:
    """The lighting blocks that drawing `scene` once into `target` uploaded."""
    before = renderer.blocks_uploaded
    renderer.render_to_target(scene, target)
    return renderer.blocks_uploaded - before


def changed_units(before: np.ndarray, after: np.ndarray) -> np.ndarray:
    """The glOrtho (x, y) of each pixel that differs between two SIZE pictures: (N, 2), 10 pixels a unit."""
    rows, columns = np.nonzero(np.abs(before.astype(int) - after.astype(int)).max(axis=2))
    return np.column_stack([(columns + 0.5) / 10.0, 18.0 - (rows + 0.5) / 10.0])


def near(points: np.ndarray, centre: list[float]) -> bool:
    """Every point inside the 4 × 3 cell of teapots.c's grid around `centre` (x, y)."""
    return bool(np.all(np.abs(points - np.array(centre[:2])) < [2.0, 1.5]))


def test_editing_one_objects_material_uploads_its_block_alone(renderer: Renderer, target: RenderTarget) -> None:
    """A slider drag on one teapot's s_rm: one block a frame, and only that teapot's pixels change; an unchanged
    frame, or the same value again, uploads none."""
    scene = teapots()
    uploads(renderer, scene, target)
    assert uploads(renderer, scene, target) == 0, "an unchanged frame uploads no block"
    before = target.read_rgb()
    edited = scene.objects[9]
    for shininess in (5.0, 60.0, 100.0):  # three frames of a drag
        edited.material.front.shininess = shininess
        assert uploads(renderer, scene, target) == 1, f"s_rm {shininess}: the edited object's block alone"
    assert uploads(renderer, scene, target) == 0
    changed = changed_units(before, target.read_rgb())
    assert len(changed) > 0, "the edited teapot's highlight changed"
    assert near(changed, edited.transform.steps[0].values), "no other teapot changed"


def test_a_light_edit_uploads_every_objects_block(renderer: Renderer, target: RenderTarget) -> None:
    """The lights are in every object's block: an edit of one reaches all 24 objects."""
    scene = teapots()
    uploads(renderer, scene, target)
    scene.lights[0].diffuse = [0.5, 0.5, 1.0, 1.0]
    assert uploads(renderer, scene, target) == len(scene.objects) == 24


def test_moving_one_object_redraws_it_at_its_new_place_and_uploads_no_block(renderer: Renderer,
                                                                            target: RenderTarget) -> None:
    """A modelview step is no part of the lighting block (the light is in eye space), yet the object's matrices,
    reused from frame to frame, follow it."""
    scene = teapots()
    uploads(renderer, scene, target)
    before = target.read_rgb()
    moved = scene.objects[14]
    old_place = list(moved.transform.steps[0].values)
    moved.transform.steps[0] = Step("translate", [old_place[0], old_place[1] + 0.5, old_place[2]])
    assert uploads(renderer, scene, target) == 0
    changed = changed_units(before, target.read_rgb())
    assert len(changed) > 0
    assert near(changed, old_place), "only the moved teapot's pixels changed"
    assert changed[:, 1].max() > old_place[1] + 0.8, "it is drawn higher up"


def _with_loaded_projection(scene: Scene) -> Scene:
    """The same scene with its projection given as the matrix its GL call makes ("matrix", glLoadMatrix)."""
    loaded = scene.copy()
    loaded.camera.projection = "matrix"
    loaded.camera.projection_matrix = [float(v) for v in camera_math.projection_matrix(scene.camera, 1.0).T.reshape(-1)]
    return loaded


@pytest.mark.parametrize("kind", ["frustum", "ortho"])
def test_a_loaded_projection_draws_what_its_gl_call_draws_pixel_for_pixel(renderer: Renderer, target: RenderTarget,
                                                                          kind: str) -> None:
    """glLoadMatrix of glFrustum's (or glOrtho's) own matrix is that call: the same picture, to the bit; and an
    edit of the loaded matrix is drawn at the next frame (the renderer's matrices are cached by what makes them)."""
    scene = teapots()
    if kind == "frustum":
        scene.camera.projection = "frustum"
        scene.camera.left, scene.camera.right, scene.camera.bottom, scene.camera.top = -1.6, 1.6, -1.8, 1.8
        scene.camera.near, scene.camera.far = 1.0, 40.0
        scene.camera.view_matrix = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
                                    -8.0, -9.0, -10.0, 1.0]  # teapots.c's grid 10 units in front of the eye
    renderer.render_to_target(scene, target)
    by_call = target.read_rgb()
    loaded = _with_loaded_projection(scene)
    renderer.render_to_target(loaded, target)
    assert np.array_equal(target.read_rgb(), by_call)
    assert np.count_nonzero(np.abs(by_call.astype(int) - by_call[0, 0].astype(int)).max(axis=2)) > 1000
    assert loaded.camera.projection_matrix is not None
    loaded.camera.projection_matrix[0] *= 0.5  # half as wide
    renderer.render_to_target(loaded, target)
    assert not np.array_equal(target.read_rgb(), by_call)
