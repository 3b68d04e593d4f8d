"""Tier 3 and 5: every view with several objects (lessons 20–22): each figure draws every object with its own
material and modelview, a viewport keeps its shape in the figures as in `render`, `render --view` and `probe` read
the object at the pixel, and the readout of a pin is lit by the state of the object it is on."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.core import actions, analysis, presets
from app.core.document import Document
from app.core.equations import TEXTBOOK
from app.core.figure_images import quantize
from app.core.model import Scene
from app.core.state import LabState, Lens, Pin
from app.core.views_state import SplitOptions
from app.gpu.figures import Figures
from app.gpu.offscreen import render_image
from app.gpu.renderer import Renderer
from tests.conftest import PRESETS
from tests.test_scene_lessons import pixel_of

LESSONS = PRESETS / "lessons"
SEVERAL = ["20-plate-of-materials", "21-24-materials-at-once", "22-three-objects-one-light"]
FIGURE = Lens(show_lights=False)


def lesson(stem: str) -> Scene:
    return presets.load(LESSONS / f"{stem}.json")


def small_size(scene: Scene) -> tuple[int, int]:
    """A picture a third of the scene's viewport, of its shape: quick, and drawn as the viewport is."""
    assert scene.camera.viewport is not None
    return scene.camera.viewport[0] // 3, scene.camera.viewport[1] // 3


def masks(renderer: Renderer, scene: Scene, size: tuple[int, int]) -> list[np.ndarray]:
    """Where each object is drawn when it is drawn alone: one (H, W) bool mask an object."""
    background = quantize(np.asarray(scene.view.background[:3])).astype(np.int16)
    found = []
    for index in range(len(scene.objects)):
        alone = render_image(renderer, scene.solo(index), size).astype(np.int16)
        found.append(np.abs(alone - background).max(axis=2) > 0)
    return found


def drawn_on(picture: np.ndarray, mask: np.ndarray, background: np.ndarray) -> float:
    """The share of `mask`'s pixels where `picture` (H, W, 3) is not the background."""
    return float((np.abs(picture.astype(np.int16) - background).max(axis=2) > 0)[mask].mean())


@pytest.fixture(scope="module")
def figures(renderer):
    with Figures(renderer) as instance:
        yield instance


@pytest.mark.gl
@pytest.mark.parametrize("stem", SEVERAL)
def test_every_figure_draws_every_object(figures: Figures, stem: str) -> None:
    """The GL picture and each figure of the Picture modes and the Decomposition cover every object's pixels (a
    figure that drew only objects[0] leaves the others' pixels as background)."""
    scene = lesson(stem)
    size = small_size(scene)
    objects = masks(figures.renderer, scene, size)
    background = quantize(np.asarray(scene.view.background[:3])).astype(np.int16)
    gl_picture = figures.image(scene, size, FIGURE)
    assert np.array_equal(gl_picture, render_image(figures.renderer, scene, size))
    split_picture, split = figures.split(scene, size, FIGURE, SplitOptions(position=0.5))
    student, phong = figures.student_rule(scene, size, FIGURE), figures.phong(scene, size, FIGURE, TEXTBOOK)
    other = scene.copy()
    other.objects[-1].material.front.diffuse = [0.0, 0.0, 1.0, 1.0]
    compared, differences = figures.compare(scene, other, size, FIGURE)
    decomposition = figures.decomposition(scene, size, FIGURE)
    pictures = {"image": gl_picture, "clamp overlay": figures.clamp_overlay(scene, size, FIGURE).image,
                "split": split_picture, "split per vertex": split.a, "split per fragment": split.b,
                "student's rule": student.b, "textbook Phong": phong.b, "A": compared.a, "B": compared.b,
                "decomposition's picture": decomposition.final}
    for index, mask in enumerate(objects):
        assert mask.sum() > 20, (stem, index)
        for name, picture in pictures.items():
            assert drawn_on(picture, mask, background) > 0.9, (stem, index, name)
        assert decomposition.covered[mask].mean() > 0.9, (stem, index)
    assert [difference.path for difference in differences] == [f"objects[{len(scene.objects) - 1}]"
                                                                ".material.front.diffuse"]
    assert compared.largest > 0 and not compared.difference[objects[0] & ~objects[-1]].any()


@pytest.mark.gl
def test_the_decomposition_lights_each_object_with_its_own_material(figures: Figures) -> None:
    """Lesson 20 (material.c): e_cm only on the right column's spheres, a_cm*a_cs only below the top row, the
    specular term only on the spheres with s_cm (the second and third column)."""
    scene = lesson("20-plate-of-materials")
    size = small_size(scene)
    objects = masks(figures.renderer, scene, size)
    terms = {term.name: term.color for term in figures.decomposition(scene, size, FIGURE).terms}
    for index, (item, mask) in enumerate(zip(scene.objects, objects, strict=True)):
        front = item.material.front
        inside = {name: float(np.abs(color[mask]).max()) for name, color in terms.items()}
        assert (inside["emission"] > 0.1) == any(front.emission[:3]), (index, inside)
        assert (inside["global_ambient"] > 0.05) == any(front.ambient[:3]), (index, inside)
        assert (inside["specular"] > 0.1) == any(front.specular[:3]), (index, inside)


@pytest.mark.gl
def test_a_viewport_keeps_its_shape_in_the_figures_as_in_render(figures: Figures) -> None:
    """Lesson 20's 600×450 window in a square picture: the figures draw it at its aspect, centred, with the
    background around it, as render_image does; the float pictures mark the bars off the objects."""
    scene = lesson("20-plate-of-materials")
    size = (160, 160)
    framed = figures.image(scene, size, FIGURE)
    assert np.array_equal(framed, render_image(figures.renderer, scene, size))
    inside = figures.image(scene, (160, 120), FIGURE)
    assert np.array_equal(framed[20:140], inside)  # 160×120 of the window's 4:3, 20 rows of background above
    assert (framed[:20] == quantize(np.asarray(scene.view.background[:3]))).all()
    total = figures.sum_image(scene, size, FIGURE)
    assert total.shape == (160, 160, 4) and not total[:20, ..., 3].any() and not total[140:, ..., 3].any()
    assert figures.decomposition(scene, size, FIGURE).covered[20:140].any()


def render(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", *args], capture_output=True, text=True, timeout=120)


@pytest.mark.gl
@pytest.mark.parametrize("view", ["decomposition", "clamp", "split", "student-rule", "phong", "compare"])
def test_render_view_draws_every_object_of_lesson_22(tmp_path, renderer: Renderer, view: str) -> None:
    """`render --view` at a size of another shape than lesson 22's 500×500 window: the picture (or the figure's
    first panel) covers every object, framed as render frames the lit picture."""
    path = LESSONS / "22-three-objects-one-light.json"
    scene = presets.load(path)
    out = tmp_path / "figure.png"
    extra = ["--against", str(path)] if view == "compare" else []
    result = render("render", str(path), "-o", str(out), "--view", view, "--size", "240x200", *extra)
    assert result.returncode == 0, result.stderr
    written = np.asarray(Image.open(out).convert("RGB")).astype(np.int16)
    background = quantize(np.asarray(scene.view.background[:3])).astype(np.int16)
    objects = masks(renderer, scene, (240, 200))
    if view in ("decomposition", "compare"):  # a layout: the objects' panel is in it, at 240×200
        assert written.shape[0] > 200 and written.shape[1] > 2 * 240
        return
    assert written.shape == (200, 240, 3)
    for index, mask in enumerate(objects):
        assert drawn_on(written, mask, background) > 0.9, (view, index)
    assert (written[:, :20] == background).all()  # 200×200 of the square window, 20 columns of background


@pytest.mark.gl
def test_probe_reads_the_object_at_the_pixel_and_its_modelview() -> None:
    """`probe --json` on lesson 22's cone: the object's index, its modelview, and the readout of the cone's own
    state; the text names the object and writes M's calls."""
    path = LESSONS / "22-three-objects-one-light.json"
    scene = presets.load(path)
    x, y = pixel_of(scene, 1, (0.0, 0.0, 1.5))  # the cone's upper part, above the torus
    result = render("probe", str(path), "--pixel", f"{x},{y}", "--json")
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["object"] == 1
    assert np.allclose(report["M (rows)"], analysis.object_modelview(scene, 1))
    text = render("probe", str(path), "--pixel", f"{x},{y}").stdout
    assert "on object 1  cone — glutSolidCone(1, 2, 15, 15)" in text
    assert "M = View · glRotate(20, 1, 0, 0) · glTranslate(-0.75, -0.5, 0) · glRotate(270, 1, 0, 0)" in text


def pin_from(renderer: Renderer, scene: Scene, pixel: tuple[int, int], size: tuple[int, int]) -> tuple[Pin, object]:
    """A pin where the viewport would put it on a click at `pixel`, and the renderer's hit there."""
    from app.core.camera import view_matrix

    hit = renderer.probe_hit(scene, size, pixel)
    assert hit is not None
    inverse = np.linalg.inv(view_matrix(scene.camera))
    world = inverse @ np.append(hit.position, 1.0)
    normal = inverse[:3, :3] @ hit.normal
    return Pin(world[:3].tolist(), (normal / np.linalg.norm(normal)).tolist(), hit.face, hit.object), hit


@pytest.mark.gl
@pytest.mark.parametrize("rule", ["none", "rescale_normal", "normalize"])
def test_a_pin_is_lit_with_its_objects_material_normal_rule_and_scale(renderer: Renderer, rule: str) -> None:
    """A pin keeps the normal's direction only: its readout is the probe's at the same pixel, with the length the
    object's scale gives the normal (lesson 19's glScale(2, 2, 2)), and the material of the object it is on."""
    scene = lesson("22-three-objects-one-light")
    scene.objects[2].transform.scale = [2.0, 2.0, 2.0]
    scene.objects[2].transform.normals = rule  # type: ignore[assignment]
    scene.objects[2].material.front.diffuse = [0.9, 0.1, 0.1, 1.0]
    size = (500, 500)
    pin, hit = pin_from(renderer, scene, pixel_of(scene, 2, (0.3, 0.3, 0.9)), size)
    assert pin.object == 2
    pinned = analysis.pinned_readout(scene, pin)
    direct = analysis.readout(scene.solo(2), hit.position, hit.normal, hit.face)  # type: ignore[attr-defined]
    assert pinned is not None
    assert np.allclose(pinned.color, direct.color, atol=1e-6)
    assert np.linalg.norm(pinned.normal) == pytest.approx(0.5 if rule == "none" else 1.0, abs=1e-3)
    diffuse = next(term for term in pinned.terms if term.kind == "diffuse")
    assert diffuse.value[0] > 5 * diffuse.value[1]  # the sphere's red d_cm, not the torus's grey
    n = next(segment for segment in analysis.vector_segments(scene, pinned) if segment.name == "n")
    assert np.linalg.norm(n.end - n.start) == pytest.approx(analysis.VECTOR_LENGTH)  # drawn unit, labelled
    assert n.label == ("n  ‖n‖ = 0.5" if rule == "none" else "n")


def test_the_probe_lines_name_the_object_and_write_its_modelview() -> None:
    scene = lesson("22-three-objects-one-light")
    title, calls, *rows, normals, lights = analysis.object_lines(scene, 2)
    assert title == "on object 2  sphere — glutSolidSphere(1, 15, 15)"
    assert calls.startswith("M = View · glRotate(20, 1, 0, 0) · glTranslate(0.75, 0, -1): ")
    matrix = np.array([[float(value) for value in row.strip(" []").split()] for row in rows])
    assert np.allclose(matrix, analysis.object_modelview(scene, 2), atol=5e-4)
    assert "(M⁻¹)^T" in normals and "neither" in normals and "P_pli" in lights


def test_a_library_material_goes_onto_the_selected_object_alone(tmp_path) -> None:
    state = LabState(Document(tmp_path))
    assert actions.open_preset(state, LESSONS / "22-three-objects-one-light.json", shipped=True)
    state.document.commit_edit()
    before = [item.material for item in state.scene.copy().objects]
    state.lens.selected_object = 1
    groups = actions.material_presets()
    assert set(groups) == {"gems", "metals", "plastics", "rubbers"} and sum(map(len, groups.values())) == 24
    ruby = next(path for path in groups["gems"] if path.stem == "ruby")
    assert actions.material_name(ruby) == "ruby"
    assert actions.apply_material(state, ruby)
    assert state.scene.objects[1].material == presets.load(ruby).material
    assert [state.scene.objects[index].material for index in (0, 2)] == [before[0], before[2]]
    assert "ruby" in state.status and "object 1" in state.status
    state.document.commit_edit()
    actions.undo(state)
    assert [item.material for item in state.scene.objects] == before
    broken = tmp_path / "broken.json"
    broken.write_text("{")
    assert not actions.apply_material(state, broken) and state.error
    assert [item.material for item in state.scene.objects] == before
