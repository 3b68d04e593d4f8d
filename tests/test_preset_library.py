"""The shipped preset library: the 24 classic materials hold spec.md §6's numbers exactly, every lesson
scene shows what its notes claim (checked with the numpy equation, or on rendered pixels, each claim in
the direction its sentence states), and no shipped text cites the internal spec.md."""

from __future__ import annotations

import ast
import math
import re
from pathlib import Path

import numpy as np
import pytest

from app.core import analysis, presets, term_switches
from app.core.camera import model_matrix, normal_matrix, orbit, projection_matrix, rescale_factor, view_matrix
from app.core.geometry import build_mesh
from app.core.lighting import evaluate, eye_space_lights, eye_vector, half_vector, light_vector
from app.core.model import PROVOKING_VERTEX, SHADINGS, TERM_NAMES, Scene
from app.core.state import Lens
from app.gpu.renderer import Renderer
from tests.conftest import PRESETS, REPO

MATERIALS = PRESETS / "materials"
LESSONS = PRESETS / "lessons"
PICTURES = PRESETS / "pictures"

# spec.md §6 (teapots.c), copied independently of the presets: name → (ambient, diffuse, specular,
# shininess fraction, the table's GL_SHININESS column). Groups in the order of teapots.c's columns.
TABLE: dict[str, dict[str, tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...], float, float]]] = {
    "gems": {
        "emerald": ((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6, 76.8),
        "jade": ((0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1, 12.8),
        "obsidian": ((0.05375, 0.05, 0.06625), (0.18275, 0.17, 0.22525), (0.332741, 0.328634, 0.346435), 0.3, 38.4),
        "pearl": ((0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088, 11.264),
        "ruby": ((0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6, 76.8),
        "turquoise": ((0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102), (0.297254, 0.30829, 0.306678), 0.1, 12.8),
    },
    "metals": {
        "brass": ((0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
                  (0.992157, 0.941176, 0.807843), 0.21794872, 27.897436),
        "bronze": ((0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144), (0.393548, 0.271906, 0.166721), 0.2, 25.6),
        "chrome": ((0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6, 76.8),
        "copper": ((0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828), (0.256777, 0.137622, 0.086014), 0.1, 12.8),
        "gold": ((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4, 51.2),
        "silver": ((0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754), (0.508273, 0.508273, 0.508273), 0.4,
                   51.2),
    },
    "plastics": {
        "black plastic": ((0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.50, 0.50, 0.50), 0.25, 32.0),
        "cyan plastic": ((0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25,
                         32.0),
        "green plastic": ((0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25, 32.0),
        "red plastic": ((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25, 32.0),
        "white plastic": ((0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.70, 0.70, 0.70), 0.25, 32.0),
        "yellow plastic": ((0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.60, 0.60, 0.50), 0.25, 32.0),
    },
    "rubbers": {
        "black rubber": ((0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 0.078125, 10.0),
        "cyan rubber": ((0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125, 10.0),
        "green rubber": ((0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125, 10.0),
        "red rubber": ((0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125, 10.0),
        "white rubber": ((0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 0.078125, 10.0),
        "yellow rubber": ((0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125, 10.0),
    },
}
MATERIAL_ROWS = [(group, name, *row) for group, rows in TABLE.items() for name, row in rows.items()]

LESSON_STEMS = [
    "01-emission-alone", "02-global-ambient-only", "03-lambert-diffuse", "04-specular-low-shininess",
    "05-specular-high-shininess", "06-infinite-viewer", "07-local-viewer", "08-attenuation",
    "09-spot-per-vertex-coarse", "10-spot-per-fragment", "11-light-behind-surface", "12-directional-spot",
    "13-two-sided", "14-separate-specular", "15-eye-vs-world-light", "16-coloured-lights", "17-flat-shading",
    "18-glcolor-with-lighting", "19-scaled-normals", "20-plate-of-materials", "21-24-materials-at-once",
    "22-three-objects-one-light",
]
KEY_HELP = ("1–7 toggle emission, global ambient, ambient, diffuse, specular, attenuation, spot; "
            "Shift+1–5 solo one of the first five; 0 turns all on")
SMALL = (320, 240)  # render size for the pixel tests: big enough to count, small enough to be quick


def lesson(stem: str) -> Scene:
    return presets.load(LESSONS / f"{stem}.json")


def rgb(color: list[float]) -> np.ndarray:
    return np.asarray(color[:3], dtype=np.float64)


def mesh_in_eye_space(scene: Scene, view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The scene object's vertices: world positions (N, 3), eye positions (N, 3), eye normals (N, 3)."""
    mesh = build_mesh(scene.shape.kind, scene.shape.tessellation)
    view = view_matrix(scene.camera) if view is None else view
    world = mesh.positions.astype(np.float64)
    eye = world @ view[:3, :3].T + view[:3, 3]
    normals = mesh.normals.astype(np.float64) @ np.linalg.inv(view[:3, :3])  # inverse transpose, row vectors
    return world, eye, normals


def to_eye(scene: Scene, world_points: np.ndarray) -> np.ndarray:
    view = view_matrix(scene.camera)
    eye: np.ndarray = np.asarray(world_points, dtype=np.float64) @ view[:3, :3].T + view[:3, 3]
    return eye


def plane_normal_eye(scene: Scene, count: int) -> np.ndarray:
    return np.broadcast_to(view_matrix(scene.camera)[:3, :3] @ np.array([0.0, 1.0, 0.0]), (count, 3))


def unit(v: np.ndarray | list[float]) -> np.ndarray:
    a = np.asarray(v, dtype=np.float64)
    unit_vectors: np.ndarray = a / np.linalg.norm(a, axis=-1, keepdims=True)
    return unit_vectors


def without_text(scene: Scene) -> Scene:
    copy = scene.copy()
    copy.name = copy.notes = ""
    return copy


def object_mask(pixels: np.ndarray, scene: Scene) -> np.ndarray:
    background = np.round(np.asarray(scene.view.background) * 255.0)
    mask: np.ndarray = np.abs(pixels.astype(np.int16) - background).max(axis=2) > 2
    return mask


# ---- every file ----


def test_every_preset_under_presets_loads() -> None:
    files = presets.preset_files(PRESETS)
    assert len(files) >= 1 + 24 + len(LESSON_STEMS)
    for path in files:
        presets.load(path)  # raises PresetError with the file name


@pytest.mark.parametrize("path", sorted([*MATERIALS.rglob("*.json"), *LESSONS.glob("*.json")]),
                         ids=lambda p: f"{p.parent.name}/{p.name}")
def test_library_files_are_written_by_dumps_with_every_key(path: Path) -> None:
    """Written with app.presets.dumps: every key explicit, all 8 lights, and loading gives them back exactly."""
    assert path.read_text(encoding="utf-8") == presets.dumps(presets.load(path), presets.schema_reference(path))


def test_each_lesson_has_a_name_notes_with_the_keys_and_a_small_picture() -> None:
    from PIL import Image

    assert sorted(p.stem for p in LESSONS.glob("*.json")) == LESSON_STEMS
    for stem in LESSON_STEMS:
        scene = lesson(stem)
        assert scene.name.startswith(f"{int(stem[:2])} · ")
        assert len(scene.notes) > 200 and KEY_HELP in scene.notes
        picture = PICTURES / f"{stem}.png"
        with Image.open(picture) as image:
            assert image.size == (400, 300)
        assert picture.stat().st_size < 150_000
    sheet = PICTURES / "materials.png"
    with Image.open(sheet) as image:
        assert image.width <= 1200
    assert sheet.stat().st_size < 150_000
    # the README's other pictures, by section
    folders = ["presenting", "views", "views-app", "code", "korean", "import", "web", "challenges"]
    readme_pictures = ["materials.png", "opengl-defaults.png", "app.png", *folders]
    assert sorted(p.name for p in PICTURES.iterdir()) == sorted([*(f"{s}.png" for s in LESSON_STEMS),
                                                                  *readme_pictures])
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    for folder in folders:  # each picture there is one the README shows
        for picture in (PICTURES / folder).iterdir():
            assert f"presets/pictures/{folder}/{picture.name}" in readme, picture


def test_the_presenting_pictures_are_the_scripts_and_the_readme_shows_each() -> None:
    from tests.presenting_screenshots import CHOSEN, TOUCH_CHOSEN

    folder = PICTURES / "presenting"
    assert sorted(p.name for p in folder.iterdir()) == sorted([*CHOSEN, *TOUCH_CHOSEN])
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    for name in [*CHOSEN, *TOUCH_CHOSEN]:
        assert f"presets/pictures/presenting/{name}" in readme
        assert (folder / name).stat().st_size < 150_000


# ---- the 24 classic materials (spec.md §6, teapots.c) ----


def test_material_library_is_exactly_the_24_of_the_table_in_four_groups() -> None:
    found = sorted(str(p.relative_to(MATERIALS)) for p in MATERIALS.rglob("*.json"))
    expected = sorted(f"{group}/{name.replace(' ', '-')}.json" for group, name, *_ in MATERIAL_ROWS)
    assert found == expected
    assert len(found) == 24


@pytest.mark.parametrize(("group", "name", "ambient", "diffuse", "specular", "fraction", "column"), MATERIAL_ROWS,
                         ids=[row[1] for row in MATERIAL_ROWS])
def test_material_preset_holds_the_table_values_exactly(
    group: str, name: str, ambient: tuple[float, ...], diffuse: tuple[float, ...], specular: tuple[float, ...],
    fraction: float, column: float,
) -> None:
    scene = presets.load(MATERIALS / group / f"{name.replace(' ', '-')}.json")
    assert scene.name == name
    front = scene.material.front
    assert front.ambient == [*ambient, 1.0]
    assert front.diffuse == [*diffuse, 1.0]
    assert front.specular == [*specular, 1.0]
    assert front.emission == [0.0, 0.0, 0.0, 1.0]
    # Stored: the fraction times 128 as teapots.c computes it (shine * 128.0), here in double precision.
    # It equals the table's ×128 column, which rounds brass's 27.89743616 to 27.897436.
    assert front.shininess == fraction * 128.0
    assert abs(front.shininess - column) <= 5e-7
    assert scene.material.back == front  # two-sided, with the outside as in teapots.c
    assert "128" in scene.notes and "teapots.c" in scene.notes


@pytest.mark.parametrize("path", sorted(MATERIALS.rglob("*.json")), ids=lambda p: p.stem)
def test_material_preset_is_lit_as_in_teapots_c(path: Path) -> None:
    scene = presets.load(path)
    model = scene.light_model
    assert model.ambient == [0.2, 0.2, 0.2, 1.0]
    assert not model.local_viewer
    assert model.two_side
    assert model.color_control == "single_color"
    light = scene.lights[0]
    assert light.enabled and light.space == "eye"  # teapots.c sets it under an identity modelview
    assert light.position == [0.0, 3.0, 3.0, 0.0]
    assert light.ambient == [0.0, 0.0, 0.0, 1.0]
    assert light.diffuse == [1.0, 1.0, 1.0, 1.0]
    assert light.specular == [1.0, 1.0, 1.0, 1.0]
    assert (light.spot_cutoff, light.constant_attenuation, light.linear_attenuation,
            light.quadratic_attenuation) == (180.0, 1.0, 0.0, 0.0)
    assert not any(other.enabled for other in scene.lights[1:])
    assert all(getattr(scene.terms, name) for name in TERM_NAMES)
    assert scene.shape.kind == "teapot"
    assert scene.view.shading == "per_vertex"  # Gouraud, as teapots.c


# ---- lesson scenes: what the notes say, checked ----
#
# Every sentence of a note that claims a visible effect ("press 6: the centre darkens") has an assertion
# here, in the direction the sentence states and on the region it names. Keys are pressed as the app
# presses them (term_switches.apply_shortcut); pictures are rendered with the lesson's own shading
# unless the sentence names the other one.

SHADING_SENTENCE = {
    "flat": "Shading: flat (glShadeModel(GL_FLAT)), as GL 1.x/2.1 draws it with that setting.",
    "per_vertex": "Shading: per vertex (Gouraud), as GL 1.x/2.1 draws it.",
    "per_fragment": "Shading: per fragment, the same equation at every pixel, which GL 1.x/2.1 does not do",
}
PER_FRAGMENT_LESSONS = {"04-specular-low-shininess", "05-specular-high-shininess", "10-spot-per-fragment",
                        "11-light-behind-surface"}
FLAT_LESSONS = {"17-flat-shading"}


def press(scene: Scene, *keys: str) -> Scene:
    """A copy of the scene after pressing the keys as the app does, e.g. press(scene, "6", "Shift+5")."""
    pressed = scene.copy()
    state = term_switches.TermSwitchState()
    for key in keys:
        shortcut = term_switches.find_shortcut(key.removeprefix("Shift+"), key.startswith("Shift+"))
        assert shortcut is not None and shortcut.action != "show", key
        term_switches.apply_shortcut(pressed.terms, state, Lens(), shortcut)
    return pressed


def picture(renderer: Renderer, scene: Scene, shading: str | None = None,
            factor_view: str | None = None) -> np.ndarray:
    """The scene rendered at SMALL as (H, W, 3) int16, so that differences may be negative."""
    target = renderer.create_target(SMALL)
    try:
        renderer.render(scene, target.framebuffer, Lens(show_lights=False, shading=shading, factor_view=factor_view))
        return target.read_rgb().astype(np.int16)
    finally:
        renderer.release_target(target)


def pixel_of(scene: Scene, world_points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows and columns (top row first) of world points (N, 3) in a SMALL picture of the scene."""
    width, height = SMALL
    points = np.hstack([np.asarray(world_points, dtype=np.float64), np.ones((len(world_points), 1))])
    clip = points @ (projection_matrix(scene.camera, width / height) @ view_matrix(scene.camera)).T
    ndc = clip[:, :2] / clip[:, 3:]
    columns = np.floor((ndc[:, 0] + 1.0) / 2.0 * width).astype(int)
    rows = np.floor((1.0 - ndc[:, 1]) / 2.0 * height).astype(int)
    assert ((columns >= 0) & (columns < width) & (rows >= 0) & (rows < height)).all(), "a point is out of view"
    return rows, columns


def brightness(pixels: np.ndarray) -> np.ndarray:
    summed: np.ndarray = pixels.astype(np.int16).sum(axis=-1)
    return summed


def test_each_lesson_says_which_shading_its_picture_is() -> None:
    """GL 1.x/2.1 lights per vertex; a per-fragment lesson says so, and why it is per fragment."""
    assert set(SHADING_SENTENCE) == set(SHADINGS)
    for stem in LESSON_STEMS:
        expected = ("per_fragment" if stem in PER_FRAGMENT_LESSONS else "flat" if stem in FLAT_LESSONS
                    else "per_vertex")
        scene = lesson(stem)
        assert scene.view.shading == expected, stem
        assert SHADING_SENTENCE[scene.view.shading] in scene.notes, stem
        for other in SHADINGS:
            if other != scene.view.shading:
                assert SHADING_SENTENCE[other] not in scene.notes, stem
        if scene.view.shading == "per_fragment":
            assert "per-vertex" in scene.notes, f"{stem}: say what GL's per-vertex picture shows"


def test_01_emission_alone_is_e_cm_everywhere(renderer: Renderer) -> None:
    scene = lesson("01-emission-alone")
    _, V, n = mesh_in_eye_space(scene)
    e_cm = rgb(scene.material.front.emission)
    assert e_cm.max() > 0.3
    assert np.array_equal(evaluate(scene, V, n).color[:, :3], np.broadcast_to(e_cm, V.shape))
    pixels = picture(renderer, scene)
    inside = object_mask(pixels, scene)
    assert inside.sum() > 5000
    assert np.abs(pixels[inside] - np.round(e_cm * 255)).max() <= 1  # a flat disc: no shape at all
    # Press 0: the shading appears on top of the glow, and no point gets darker.
    all_on = picture(renderer, press(scene, "0"))
    assert np.ptp(brightness(all_on[inside])) > 150
    assert (all_on[inside] >= pixels[inside] - 1).all()
    # Press 1: with the other terms off the disc goes black; press 1 again: the glow is back.
    assert picture(renderer, press(scene, "1"))[inside].max() == 0
    assert np.array_equal(picture(renderer, press(scene, "1", "1")), pixels)


def test_02_global_ambient_only_is_one_colour_a_cm_times_a_cs(renderer: Renderer) -> None:
    scene = lesson("02-global-ambient-only")
    _, V, n = mesh_in_eye_space(scene)
    expected = rgb(scene.material.front.ambient) * rgb(scene.light_model.ambient)
    assert expected.max() > 0.3
    for face in ("front", "back"):
        color = evaluate(scene, V, n, face).color[:, :3]
        assert np.allclose(color, expected, rtol=0, atol=1e-15)
    pixels = picture(renderer, scene)
    inside = object_mask(pixels, scene)
    assert inside.sum() > 5000 and np.ptp(pixels[inside], axis=0).max() <= 1  # a flat cut-out
    # 4, 5 or 0: the terms with n in them bring the shape back.
    for keys in (("4",), ("5",), ("0",)):
        assert np.ptp(brightness(picture(renderer, press(scene, *keys))[inside])) > 60, keys
    # 1 and 3 add nothing: e_cm is black and light 0's a_cli is (0, 0, 0).
    assert scene.material.front.emission[:3] == [0.0, 0.0, 0.0]
    assert scene.lights[0].ambient[:3] == [0.0, 0.0, 0.0]
    for key in ("1", "3"):
        assert np.array_equal(picture(renderer, press(scene, key)), pixels), key
    # Drag a_cs up: the whole silhouette brightens evenly, by a_cm times the step.
    brighter = scene.copy()
    brighter.light_model.ambient = [c + 0.1 for c in scene.light_model.ambient[:3]] + [1.0]
    raised = picture(renderer, brighter)
    assert np.ptp(raised[inside], axis=0).max() <= 1
    step = raised[inside] - pixels[inside]
    assert np.abs(step - rgb(scene.material.front.ambient) * 0.1 * 255).max() <= 1.5
    assert (step.sum(axis=1) > 20).all()


def test_03_lambert_diffuse_is_n_odot_vp_times_d_cm_d_cli_and_follows_the_light(renderer: Renderer) -> None:
    scene = lesson("03-lambert-diffuse")
    light = scene.lights[0]
    assert light.space == "world" and light.position[3] == 0.0
    assert scene.material.front.specular[:3] == [0.0, 0.0, 0.0]
    _, V, n = mesh_in_eye_space(scene)
    world_normals = unit(build_mesh(scene.shape.kind, scene.shape.tessellation).normals.astype(np.float64))
    n_odot_vp = np.maximum(world_normals @ unit(light.position[:3]), 0.0)  # in world space: dots don't change
    result = evaluate(scene, V, n)
    diffuse_color = rgb(scene.material.front.diffuse) * rgb(light.diffuse)
    assert np.allclose(result.lights[0].diffuse, n_odot_vp[:, None] * diffuse_color, rtol=0, atol=1e-12)
    assert not result.lights[0].specular.any()
    facing_viewer = n[:, 2] > 0.2
    assert (n_odot_vp[facing_viewer] == 0).mean() > 0.1  # the shadow line crosses the visible side
    # Move the light: the brightest point moves to the normal that points at it.
    for direction in ([-1.0, 0.2, 0.8], [0.0, 1.0, 0.0]):
        moved = scene.copy()
        moved.lights[0].position = [*direction, 0.0]
        brightest = int(np.argmax(evaluate(moved, V, n).lights[0].diffuse_scale))
        assert np.dot(world_normals[brightest], unit(direction)) > 0.99
    # Orbit the camera: the diffuse shading stays where it is on the sphere.
    turned = scene.copy()
    orbit(turned.camera, 70.0, 20.0)
    _, V2, n2 = mesh_in_eye_space(turned)
    assert np.allclose(evaluate(turned, V2, n2).lights[0].diffuse, result.lights[0].diffuse, atol=1e-12)
    # In the picture: Shift+4 leaves the diffuse term alone, and the side away from the light goes black.
    pixels = picture(renderer, scene)
    inside = object_mask(pixels, scene)
    diffuse_only = picture(renderer, press(scene, "Shift+4"))
    dark_side = inside & (diffuse_only.max(axis=2) == 0)
    lit_side = inside & (diffuse_only.min(axis=2) > 40)
    assert dark_side.sum() > 0.15 * inside.sum() and lit_side.sum() > 0.3 * inside.sum()
    assert pixels[dark_side].min() > 0  # with every term on, the ambient keeps it visible
    # Press 2: the dark side goes black and the lit side loses the same small amount, a_cm*a_cs.
    no_global = picture(renderer, press(scene, "2"))
    assert no_global[dark_side].max() == 0
    a_cm_a_cs = rgb(scene.material.front.ambient) * rgb(scene.light_model.ambient) * 255
    loss = pixels[lit_side] - no_global[lit_side]
    unclamped = pixels[lit_side].max(axis=1) < 250
    assert np.abs(loss[unclamped] - a_cm_a_cs).max() <= 1.5
    assert (loss[unclamped].sum(axis=1) > 40).all()
    # Key 3 changes nothing: a_cli = (0, 0, 0), GL's default, so a_cm*a_cli = 0.
    assert light.ambient[:3] == [0.0, 0.0, 0.0]
    assert np.array_equal(picture(renderer, press(scene, "3")), pixels)


def bright_highlight_pixels(pixels: np.ndarray) -> int:
    return int((pixels.min(axis=2) > 200).sum())  # white: the red diffuse alone has little green or blue


def test_04_05_higher_shininess_gives_a_smaller_highlight_with_the_same_peak(renderer: Renderer) -> None:
    low, high = lesson("04-specular-low-shininess"), lesson("05-specular-high-shininess")
    assert low.material.front.shininess < high.material.front.shininess
    same = without_text(high)
    same.material.front.shininess = low.material.front.shininess
    assert same == without_text(low)  # nothing else differs
    low_count = bright_highlight_pixels(picture(renderer, low))
    high_count = bright_highlight_pixels(picture(renderer, high))
    assert high_count > 20
    assert low_count > 5 * high_count
    # Where n = ĥ_i the specular term is s_cm*s_cli = (0.8, 0.8, 0.8) for every s_rm.
    peak = rgb(low.material.front.specular) * rgb(low.lights[0].specular)
    assert np.allclose(peak, 0.8)
    (eye_light,) = eye_space_lights(low)
    h = unit(unit(eye_light.position[:3]) + np.array([0.0, 0.0, 1.0]))  # directional light, infinite viewer
    for shininess in (0.0, 6.0, 50.0, 100.0, 128.0):
        scene = low.copy()
        scene.material.front.shininess = shininess
        assert np.allclose(evaluate(scene, h[None] * -3.0, h[None]).lights[0].specular[0], peak, atol=1e-12)
    # Shift+5: the brightest pixel of the highlight alone is 204/255 in both lessons.
    for scene in (low, high):
        specular_only = picture(renderer, press(scene, "Shift+5"))
        assert np.abs(specular_only.max(axis=(0, 1)) - 204).max() <= 1
        # On the lit sphere it looks almost white only because the red diffuse is added and clamped.
        full = picture(renderer, scene)
        brightest = full.reshape(-1, 3)[int(np.argmax(brightness(full)))]
        assert brightest[0] == 255 and brightest[1:].min() > 205
    # Per vertex, what GL draws, the vertices miss lesson 5's small highlight: smaller and dimmer.
    gl_high = picture(renderer, high, "per_vertex")
    assert bright_highlight_pixels(gl_high) < 0.5 * high_count
    assert picture(renderer, press(high, "Shift+5"), "per_vertex").max() < 200


def highlight_point(scene: Scene) -> np.ndarray:
    world, V, n = mesh_in_eye_space(scene)
    specular = evaluate(scene, V, n).lights[0].specular_scale
    point: np.ndarray = world[int(np.argmax(specular))]
    return point


def test_06_07_local_viewer_changes_vp_e_and_moves_the_highlight(renderer: Renderer) -> None:
    infinite, local = lesson("06-infinite-viewer"), lesson("07-local-viewer")
    assert not infinite.light_model.local_viewer and local.light_model.local_viewer
    same = without_text(local)
    same.light_model.local_viewer = False
    assert same == without_text(infinite)
    assert local.shape.kind == "plane"
    _, V, n = mesh_in_eye_space(local)
    # Lesson 6: VP_e is (0, 0, 1) everywhere, yet ĥ_i changes across the plane: the light is positional.
    (eye_light,) = eye_space_lights(infinite)
    assert eye_light.position[3] != 0.0
    VP, _ = light_vector(eye_light.position, V)
    h_infinite = half_vector(VP, eye_vector(V, False))
    assert np.array_equal(eye_vector(V, False), [0.0, 0.0, 1.0])
    spread = np.degrees(np.arccos(np.clip(h_infinite @ h_infinite[0], -1.0, 1.0)))
    assert spread.max() > 25.0
    # Lesson 7: what the local viewer changes is VP_e (VP_pli is the same), and with it ĥ_i.
    toward_eye = eye_vector(V, True)
    assert np.allclose(toward_eye, unit(-V))
    h_local = half_vector(VP, toward_eye)
    assert np.degrees(np.arccos(np.clip((h_local * h_infinite).sum(axis=1), -1.0, 1.0))).max() > 20.0
    assert np.abs(evaluate(local, V, n).lights[0].n_odot_h - evaluate(infinite, V, n).lights[0].n_odot_h).max() > 0.3
    # Local viewer: the highlight is where a mirror shows the light, on the line from the eye to the
    # light's mirror image below the plane. Infinite viewer: far from there, nearer to you.
    light = np.asarray(local.lights[0].position[:3]) / local.lights[0].position[3]
    eye = np.asarray(local.camera.eye)
    mirrored = light * [1.0, -1.0, 1.0]
    mirror_point = eye + (mirrored - eye) * (eye[1] / (eye[1] - mirrored[1]))
    assert np.linalg.norm(highlight_point(local) - mirror_point) < 0.1
    assert np.linalg.norm(highlight_point(infinite) - mirror_point) > 0.8
    assert np.linalg.norm(highlight_point(infinite) - eye) < np.linalg.norm(mirror_point - eye) - 0.4
    # In the pictures: lesson 6's highlight is stretched towards you, down to the bottom of the view;
    # the local viewer's jumps (its centre moves) and is smaller.
    highlights = []
    for scene in (infinite, local):
        rows, cols = np.nonzero(picture(renderer, scene).min(axis=2) > 200)
        assert len(rows) > 100
        highlights.append((rows, cols))
    (rows_6, cols_6), (rows_7, cols_7) = highlights
    assert rows_6.max() == SMALL[1] - 1 and rows_7.max() < SMALL[1] - 20
    assert np.ptp(rows_6) > 1.5 * np.ptp(rows_7)
    assert len(rows_7) < 0.5 * len(rows_6)
    assert np.hypot(rows_6.mean() - rows_7.mean(), cols_6.mean() - cols_7.mean()) > 30


def test_08_attenuation_falls_off_monotonically_from_the_point_under_the_light() -> None:
    scene = lesson("08-attenuation")
    light = scene.lights[0]
    assert scene.shape.kind == "plane" and light.position[3] == 1.0 and light.space == "world"
    assert light.linear_attenuation > 0 and light.quadratic_attenuation > 0
    above = np.asarray(light.position[:3]) / light.position[3]
    assert 0 < above[1] <= 1.0 and max(abs(above[0]), abs(above[2])) < 0.5  # close above the plane
    radii = np.linspace(0.0, 1.9, 40)
    for angle in np.linspace(0.0, 2 * math.pi, 8, endpoint=False):
        world = np.stack([above[0] + radii * math.cos(angle), np.zeros_like(radii),
                          above[2] + radii * math.sin(angle)], axis=1)
        V = to_eye(scene, world)
        n = plane_normal_eye(scene, len(V))
        result = evaluate(scene, V, n)
        brightness_along = result.color[:, :3].sum(axis=1)
        assert np.all(np.diff(brightness_along) < 0)  # strictly darker with distance, no clamped plateau
        assert np.all(np.diff(result.lights[0].att) < 0)
        assert result.lights[0].att[-1] < 0.35 * result.lights[0].att[0]
        unattenuated = press(scene, "6")  # only the cosine is left, a much gentler fall-off
        plain = evaluate(unattenuated, V, n).lights[0].diffuse_scale
        with_att = result.lights[0].diffuse_scale
        assert with_att[-1] / with_att[0] < 0.5 * plain[-1] / plain[0]
        # The plane shows att × n⊙VP_pli times d_cm*d_cli (plus the flat a_cm*a_cs).
        assert np.allclose(with_att, result.lights[0].att * result.lights[0].n_odot_vp, atol=1e-15)


def test_08_att_is_above_1_under_the_light_so_key_6_darkens_the_centre(renderer: Renderer) -> None:
    scene = lesson("08-attenuation")
    light = scene.lights[0]
    k = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
    assert k == (0.2, 0.3, 0.5)
    height = light.position[1] / light.position[3]
    assert height == 0.8
    under = np.array([[0.0, 0.0, 0.0]])
    att_under = evaluate(scene, to_eye(scene, under), plane_normal_eye(scene, 1)).lights[0].att[0]
    assert att_under == pytest.approx(1 / (0.2 + 0.24 + 0.32)) and att_under == pytest.approx(1.32, abs=0.005)
    # att < 1 only where d > 1: more than 0.6 from the centre.
    for radius, below_one in ((0.55, False), (0.65, True)):
        point = np.array([[radius, 0.0, 0.0]])
        att = evaluate(scene, to_eye(scene, point), plane_normal_eye(scene, 1)).lights[0].att[0]
        assert (att < 1.0) == below_one
    assert math.hypot(0.6, height) == pytest.approx(1.0)
    # Press 6 (att = 1): the centre darkens and the outside brightens.
    before = picture(renderer, scene)
    after = picture(renderer, press(scene, "6"))
    angles = np.linspace(0.0, 2 * math.pi, 12, endpoint=False)
    for radius, darkens in ((0.0, True), (0.3, True), (0.5, True), (0.8, False), (1.2, False), (1.7, False)):
        ring = np.stack([radius * np.cos(angles), np.zeros_like(angles), radius * np.sin(angles)], axis=1)
        rows, cols = pixel_of(scene, ring)
        change = brightness(after[rows, cols]) - brightness(before[rows, cols])
        assert ((change < -10) if darkens else (change > 10)).all(), (radius, change)
    rows, cols = pixel_of(scene, under)
    assert brightness(before[rows, cols])[0] - brightness(after[rows, cols])[0] > 100  # 253 → 196 in red
    # Shift+6 shows att alone: clamp(att·d_cli), brightest under the light.
    att_only = picture(renderer, scene, factor_view="attenuation")
    expected = np.round(np.clip(att_under * rgb(light.diffuse), 0.0, 1.0) * 255)
    assert np.abs(att_only[rows, cols][0] - expected).max() <= 2
    far_rows, far_cols = pixel_of(scene, np.array([[1.5, 0.0, 0.0]]))
    assert brightness(att_only[far_rows, far_cols])[0] < 0.5 * brightness(att_only[rows, cols])[0]


def test_08_a_plain_1_over_d_needs_k0_0_too() -> None:
    scene = lesson("08-attenuation")
    world = np.stack([np.linspace(0.0, 1.9, 20), np.zeros(20), np.zeros(20)], axis=1)
    V, n = to_eye(scene, world), plane_normal_eye(scene, 20)
    d = np.linalg.norm(world - np.asarray(scene.lights[0].position[:3]), axis=1)
    plain = scene.copy()
    plain.lights[0].constant_attenuation, plain.lights[0].linear_attenuation = 0.0, 1.0
    plain.lights[0].quadratic_attenuation = 0.0
    assert np.allclose(evaluate(plain, V, n).lights[0].att * d, 1.0, atol=1e-12)  # k = (0, 1, 0): 1/d
    k0_left = plain.copy()
    k0_left.lights[0].constant_attenuation = 0.2  # k2 = 0, k1 = 1 alone: 1/(0.2 + d), not 1/d
    assert np.abs(evaluate(k0_left, V, n).lights[0].att * d - 1.0).max() > 0.15


def bright_pixels(pixels: np.ndarray) -> int:
    return int((pixels.astype(np.int16).sum(axis=2) > 400).sum())


def test_09_10_coarse_plane_per_vertex_loses_the_spot_per_fragment_shows_it(renderer: Renderer) -> None:
    coarse, fine = lesson("09-spot-per-vertex-coarse"), lesson("10-spot-per-fragment")
    assert coarse.view.shading == "per_vertex" and fine.view.shading == "per_fragment"
    same = without_text(fine)
    same.view.shading = "per_vertex"
    assert same == without_text(coarse)
    assert coarse.shape.kind == "plane" and coarse.shape.tessellation == 4  # 4 × 4 cells of 1 × 1
    light = coarse.lights[0]
    assert light.is_spot and light.position[3] != 0.0
    _, V, n = mesh_in_eye_space(coarse)
    assert not evaluate(coarse, V, n).lights[0].spot.any()  # every vertex is outside the cone
    under = np.asarray(light.position[:3]) / light.position[3] * [1.0, 0.0, 1.0]
    assert np.array_equal(under, [0.5, 0.0, 0.5])  # the centre of one cell
    at_centre = evaluate(coarse, to_eye(coarse, under[None]), plane_normal_eye(coarse, 1)).lights[0]
    assert at_centre.spot[0] > 0.9
    # The lit disc has radius 0.55: over the cell's edges (0.5 away) but short of its corners (0.71).
    radius = light.position[1] / light.position[3] * math.tan(math.radians(light.spot_cutoff))
    assert radius == pytest.approx(0.55, abs=0.005)
    for offset, lit in (([0.0, 0.0, 0.53], True), ([0.53, 0.0, 0.0], True), ([0.0, 0.0, 0.57], False)):
        point = (under + offset)[None]
        assert (evaluate(coarse, to_eye(coarse, point), plane_normal_eye(coarse, 1)).lights[0].spot[0] > 0) == lit
    per_vertex = bright_pixels(picture(renderer, coarse))
    per_fragment = bright_pixels(picture(renderer, fine))
    assert per_fragment > 1000
    assert per_vertex < 0.05 * per_fragment


def test_09_a_light_over_a_vertex_flashes_up_a_patch_larger_than_the_cone(renderer: Renderer) -> None:
    scene = lesson("09-spot-per-vertex-coarse")
    unlit = scene.copy()
    unlit.lights[0].enabled = False
    dark = picture(renderer, unlit)
    over_vertex = scene.copy()
    over_vertex.lights[0].position = [1.0, 1.5, 1.0, 1.0]  # above the vertex (1, 0, 1)
    gouraud = np.abs(picture(renderer, over_vertex) - dark).max(axis=2) > 20
    cone = np.abs(picture(renderer, over_vertex, "per_fragment") - dark).max(axis=2) > 20
    assert cone.sum() > 1000
    assert gouraud.sum() > 2 * cone.sum()  # blocky, angular and far larger than the real cone
    # The classic fix, a finer mesh: at tessellation 64 the spot is back, per vertex.
    finer = scene.copy()
    finer.shape.tessellation = 64
    assert bright_pixels(picture(renderer, finer)) > 0.8 * bright_pixels(picture(renderer, finer, "per_fragment"))


@pytest.mark.parametrize("stem", ["09-spot-per-vertex-coarse", "10-spot-per-fragment"])
def test_09_10_key_7_lights_the_whole_plane(renderer: Renderer, stem: str) -> None:
    scene = lesson(stem)
    before = picture(renderer, scene)
    after = picture(renderer, press(scene, "7"))  # spot_i = 1 everywhere
    surface = object_mask(before, scene)
    assert surface.sum() > 0.3 * surface.size
    assert (brightness(after[surface]) > brightness(before[surface]) + 30).mean() > 0.97


def test_11_light_behind_the_surface_gives_no_highlight_although_n_dot_h_is_positive() -> None:
    scene = lesson("11-light-behind-surface")
    light = scene.lights[0]
    assert light.position[3] == 0.0 and not scene.light_model.local_viewer
    _, V, n = mesh_in_eye_space(scene)
    n = unit(n)
    (eye_light,) = eye_space_lights(scene)
    VP = unit(eye_light.position[:3])  # directional: the same for every point
    h = unit(VP + np.array([0.0, 0.0, 1.0]))  # infinite viewer
    behind = (n @ VP < 0) & (n @ h > 0) & (n[:, 2] > 0.1)  # light behind the surface, n·ĥ > 0, visible
    assert behind.sum() > 0.15 * (n[:, 2] > 0.1).sum()
    result = evaluate(scene, V, n)
    terms = result.lights[0]
    assert not terms.f[behind].any() and not terms.specular[behind].any()
    material = scene.material.front
    unlit = rgb(material.emission) + rgb(material.ambient) * (rgb(scene.light_model.ambient) + rgb(light.ambient))
    assert np.allclose(result.color[behind, :3], unlit, atol=1e-12)
    # The summary's f (1 where n⊙h > 0) would light these points with (n⊙ĥ)^s_rm s_cm*s_cli.
    summary_specular = np.maximum(n[behind] @ h, 0.0)[:, None] ** material.shininess * (
        rgb(material.specular) * rgb(light.specular))
    summary_color = np.clip(unlit + summary_specular, 0.0, 1.0)
    assert (summary_color - result.color[behind, :3]).max() > 0.4


def test_11_the_cut_is_a_sharp_line_per_fragment_and_smeared_per_vertex(renderer: Renderer) -> None:
    scene = press(lesson("11-light-behind-surface"), "Shift+5")
    assert scene.view.shading == "per_fragment"
    for shading, sharp in (("per_fragment", True), ("per_vertex", False)):
        highlight = picture(renderer, scene, shading).max(axis=2)
        rows = highlight.max(axis=1) > 100
        assert rows.sum() > 80
        steepest = np.median(np.diff(highlight, axis=1).max(axis=1)[rows])  # the rise across the cut
        assert (steepest > 60) if sharp else (steepest < 30), (shading, steepest)


def test_12_directional_spot_is_one_constant_between_zero_and_one() -> None:
    scene = lesson("12-directional-spot")
    light = scene.lights[0]
    assert light.position[3] == 0.0 and light.spot_cutoff == 40.0 and light.spot_exponent == 6.0
    _, V, n = mesh_in_eye_space(scene)
    result = evaluate(scene, V, n)
    spot = result.lights[0].spot
    assert np.ptp(spot) == 0.0
    travel = -unit(light.position[:3])  # P_pliV: from the light towards every point
    cosine = float(travel @ unit(light.spot_direction))
    assert math.degrees(math.acos(cosine)) == pytest.approx(25.0, abs=0.01)
    assert 0.0 < spot[0] < 1.0
    assert spot[0] == pytest.approx(cosine**light.spot_exponent, rel=1e-12)
    assert spot[0] == pytest.approx(0.55, abs=0.005)
    # Key 7: the light's terms grow by 1/spot_i ≈ 1.8; a_cm*a_cs, which spot_i does not multiply, stays.
    unspotted = evaluate(press(scene, "7"), V, n)
    for part in ("ambient", "diffuse", "specular"):
        assert np.allclose(getattr(unspotted.lights[0], part) * spot[0], getattr(result.lights[0], part), atol=1e-12)
    assert 1 / spot[0] == pytest.approx(1.8, abs=0.01)
    assert np.array_equal(unspotted.global_ambient, result.global_ambient) and result.global_ambient.any()


def test_12_key_7_brightens_the_lit_side_and_leaves_the_rest(renderer: Renderer) -> None:
    scene = lesson("12-directional-spot")
    unlit = scene.copy()
    unlit.lights[0].enabled = False
    only_a_cm_a_cs = picture(renderer, unlit)
    before = picture(renderer, scene)
    after = picture(renderer, press(scene, "7"))
    surface = object_mask(before, scene)
    lit = surface & (brightness(before) > brightness(only_a_cm_a_cs) + 30)
    unreached = surface & (np.abs(before - only_a_cm_a_cs).max(axis=2) <= 1)
    assert lit.sum() > 3000 and unreached.sum() > 300
    assert (brightness(after[lit]) > brightness(before[lit])).mean() > 0.99
    assert 0.5 < np.median(brightness(before[lit]) / brightness(after[lit])) < 0.75  # 0.55, and the unscaled ambient
    assert np.abs(after[unreached] - before[unreached]).max() <= 1  # the side the light does not reach
    # More than 40° away the whole light goes out (spot_i = 0): only a_cm*a_cs is left.
    away = scene.copy()
    tilt = math.radians(45.0)
    travel = -unit(scene.lights[0].position[:3])
    side = unit(np.cross(travel, [0.0, 1.0, 0.0]))
    away.lights[0].spot_direction = [float(c) for c in math.cos(tilt) * travel + math.sin(tilt) * side]
    _, V, n = mesh_in_eye_space(away)
    assert not evaluate(away, V, n).lights[0].spot.any()
    assert np.abs(picture(renderer, away) - only_a_cm_a_cs).max() <= 1


def test_13_two_sided_back_faces_show_the_back_material(renderer: Renderer) -> None:
    scene = lesson("13-two-sided")
    front, back = scene.material.front, scene.material.back
    assert scene.light_model.two_side and front != back
    assert scene.lights[0].space == "eye" and scene.lights[0].position[2] > 0  # a headlight, on your side
    _, V, n = mesh_in_eye_space(scene)
    as_front = scene.copy()
    as_front.material.front = back
    assert np.array_equal(evaluate(scene, V, n, "back").color, evaluate(as_front, V, -n, "front").color)
    # In the picture both faces are visible: the inside (back faces, seen through the near-plane cut)
    # is blue, the outside gold; one-sided, the inside goes dark.
    two = picture(renderer, scene)
    one_sided = scene.copy()
    one_sided.light_model.two_side = False
    one = picture(renderer, one_sided)
    inside = np.abs(two - one).max(axis=2) > 40
    outside = object_mask(two, scene) & ~inside
    assert inside.sum() > 0.1 * two.shape[0] * two.shape[1]
    assert outside.sum() > 0.1 * two.shape[0] * two.shape[1]
    assert np.median(two[inside][:, 2] - two[inside][:, 0]) > 60  # blue back material
    assert np.median(two[outside][:, 0] - two[outside][:, 2]) > 60  # gold front material
    assert np.median(one[inside].sum(axis=1)) < np.median(two[inside].sum(axis=1)) / 3
    # Back faces are not always dark one-sided: with the light behind the sphere the inside is lit gold
    # (the front material, the outward n facing that light), while the outside goes dark.
    behind = one_sided.copy()
    behind.lights[0].position = [-0.3, -0.4, -1.0, 0.0]
    lit_from_behind = picture(renderer, behind)
    assert np.median(lit_from_behind[inside][:, 0] - lit_from_behind[inside][:, 2]) > 60
    assert np.median(brightness(lit_from_behind[inside])) > 3 * np.median(brightness(one[inside]))
    assert np.median(brightness(lit_from_behind[outside])) < np.median(brightness(two[outside])) / 3


def test_14_separate_specular_keeps_the_highlight_over_a_negative_diffuse(renderer: Renderer) -> None:
    scene = lesson("14-separate-specular")
    assert scene.light_model.color_control == "separate_specular_color"
    assert scene.lights[0].diffuse[:3] == [-0.6, -0.6, -0.6]
    _, V, n = mesh_in_eye_space(scene)
    result = evaluate(scene, V, n)
    n_odot_vp = result.lights[0].n_odot_vp
    # c_pri loses its red beyond n⊙VP = 0.31, its green beyond 0.63, and is black only beyond 0.94.
    primary = result.primary[:, :3]
    for channel, threshold in ((0, 0.3125), (1, 0.625), (2, 0.9375)):
        assert np.array_equal(primary[:, channel] <= 1e-12, n_odot_vp >= threshold - 1e-12), channel
    black = primary.max(axis=1) <= 1e-12
    assert black.any() and n_odot_vp[black].min() > 0.94 - 1e-3
    # c_sec is added after that clamp: on the black patch the colour is the highlight at full strength.
    assert np.allclose(result.color[black, :3], result.secondary[black, :3], atol=1e-12)
    assert result.secondary[black, :3].max() > 0.9
    # Single colour: the negative diffuse eats the highlight (dimmer, smaller).
    single = scene.copy()
    single.light_model.color_control = "single_color"
    separate_picture, single_picture = picture(renderer, scene), picture(renderer, single)
    assert bright_highlight_pixels(single_picture) < 0.5 * bright_highlight_pixels(separate_picture)
    assert bright_highlight_pixels(separate_picture) > 100
    assert brightness(single_picture).max() < brightness(separate_picture).max() - 60
    assert (brightness(single_picture) <= brightness(separate_picture) + 1).all()


def test_14_with_colours_at_least_0_the_modes_agree_per_fragment_but_not_per_vertex(renderer: Renderer) -> None:
    scene = lesson("14-separate-specular")
    assert scene.view.shading == "per_vertex" and scene.shape.tessellation == 64
    positive = scene.copy()
    positive.lights[0].diffuse = [0.6, 0.6, 0.6, 1.0]
    single = positive.copy()
    single.light_model.color_control = "single_color"
    _, V, n = mesh_in_eye_space(positive)
    assert np.array_equal(evaluate(positive, V, n).color, evaluate(single, V, n).color)  # at any one point
    assert np.abs(picture(renderer, positive, "per_fragment") - picture(renderer, single, "per_fragment")).max() <= 1
    # Per vertex c_pri and c_sec are clamped at the vertices, interpolated and summed per pixel:
    # between vertices with c_pri + c_sec > 1 separate specular is brighter, by up to about 20/255 here.
    over_one = evaluate(positive, V, n)
    assert ((over_one.primary[:, :3] + over_one.secondary[:, :3]) > 1.0).any()
    largest = {}
    for tessellation in (64, 16):
        positive.shape.tessellation = single.shape.tessellation = tessellation
        separate_pixels, single_pixels = picture(renderer, positive), picture(renderer, single)
        assert (separate_pixels >= single_pixels - 1).all()
        largest[tessellation] = int((separate_pixels - single_pixels).max())
    assert 12 <= largest[64] <= 30
    assert largest[16] > largest[64] + 10  # more on a coarser mesh


def test_14_per_vertex_the_modes_differ_only_where_the_clamped_sums_cross_1(renderer: Renderer) -> None:
    """The help of light_model.color_control: with colours ≥ 0 the modes agree at every vertex; per vertex they
    differ only inside triangles where clamp(c_pri) + clamp(c_sec) is above 1 at some vertices and below 1 at
    others, and there separate specular is brighter."""
    scene = lesson("14-separate-specular")
    scene.lights[0].diffuse = [0.6, 0.6, 0.6, 1.0]
    _, V, n = mesh_in_eye_space(scene)

    def both(separate: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        single = separate.copy()
        single.light_model.color_control = "single_color"
        result = evaluate(separate, V, n)
        assert np.array_equal(result.color, evaluate(single, V, n).color)  # at every vertex
        sums = result.primary[:, :3] + result.secondary[:, :3]  # each part clamped at its vertex
        return sums, picture(renderer, separate), picture(renderer, single)

    dim = scene.copy()  # every vertex below 1: the same pictures
    dim.lights[0].diffuse, dim.lights[0].specular = [0.3, 0.3, 0.3, 1.0], [0.3, 0.3, 0.3, 1.0]
    sums, separate, single = both(dim)
    assert sums.max() < 1.0 and sums.max() > 0.5
    assert np.abs(separate - single).max() <= 1
    no_highlight = scene.copy()  # c_pri alone above 1 at some vertices: the unclamped sum crosses 1, not this one
    no_highlight.lights[0].diffuse = [2.0, 2.0, 2.0, 1.0]
    no_highlight.material.front.specular = [0.0, 0.0, 0.0, 1.0]
    sums, separate, single = both(no_highlight)
    unclamped = evaluate(no_highlight, V, n, unclamped=True).primary[:, :3]  # c_pri + c_sec before any clamp
    assert sums.max() <= 1.0 and (unclamped > 1.0).any() and (unclamped < 1.0).any()
    assert np.abs(separate - single).max() <= 1
    sums, separate, single = both(scene)  # the lesson's highlight: some vertices above 1, their neighbours below
    assert (sums > 1.0).any() and (sums < 1.0).any()
    assert (separate >= single - 1).all() and (separate - single).max() >= 10


def test_15_orbiting_moves_the_world_light_in_eye_space_not_the_eye_light() -> None:
    scene = lesson("15-eye-vs-world-light")
    assert [light.space for light in scene.lights[:2]] == ["eye", "world"]
    turned = scene.copy()
    orbit(turned.camera, 90.0, 0.0)
    before, after = eye_space_lights(scene), eye_space_lights(turned)
    assert np.array_equal(before[0].position, after[0].position)
    assert np.linalg.norm(before[1].position - after[1].position) > 0.5
    # On the teapot: the world light's term stays on the same vertices, the headlight's moves.
    _, V, n = mesh_in_eye_space(scene)
    _, V2, n2 = mesh_in_eye_space(turned)
    lights_before, lights_after = evaluate(scene, V, n).lights, evaluate(turned, V2, n2).lights
    assert np.allclose(lights_before[1].diffuse, lights_after[1].diffuse, atol=1e-9)
    assert np.abs(lights_before[0].diffuse - lights_after[0].diffuse).max() > 0.3


def test_16_each_coloured_light_adds_its_own_hue_and_all_three_make_a_grey(renderer: Renderer) -> None:
    scene = lesson("16-coloured-lights")
    enabled = [light for light in scene.lights if light.enabled]
    assert len(enabled) == 3
    directions = [unit(light.position[:3]) for light in enabled]
    for a in range(3):
        for b in range(a + 1, 3):
            assert np.dot(directions[a], directions[b]) < 0.5  # from different sides
    _, V, n = mesh_in_eye_space(scene)
    result = evaluate(scene, V, n)
    for channel, terms in enumerate(result.lights):
        own = terms.ambient + terms.diffuse + terms.specular
        others = [c for c in range(3) if c != channel]
        assert not own[:, others].any()  # light i adds only its own hue
        assert own[:, channel].max() > 0.6
        peak = int(np.argmax(terms.diffuse_scale))
        color = result.color[peak, :3]
        assert color[channel] > color[others].max() + 0.4
        # Untick its Enabled box: its hue leaves the sphere (only a_cm*a_cs is left in that channel).
        without = scene.copy()
        without.lights[terms.index].enabled = False
        assert evaluate(without, V, n).color[:, channel].max() == pytest.approx(0.8 * 0.05)
    # Where two overlap the colours add: yellow, cyan and magenta.
    c = result.color[:, :3]
    for pair in ((0, 1), (1, 2), (0, 2)):
        rest = 3 - sum(pair)
        assert ((c[:, pair].min(axis=1) > 0.3) & (c[:, rest] < 0.1)).any(), pair
    # Where all three reach, around the point that faces you, a neutral grey (0.36, 0.36, 0.40), not white.
    facing = int(np.argmax(unit(n)[:, 2]))
    assert all(terms.n_odot_vp[facing] > 0 for terms in result.lights)
    assert np.allclose(c[facing], [0.36, 0.36, 0.40], atol=0.005)
    assert [round(float(terms.n_odot_vp[facing]), 2) for terms in result.lights] == [0.39, 0.39, 0.45]
    assert c.min(axis=1).max() < 0.45  # nowhere white
    centre = picture(renderer, scene)[SMALL[1] // 2, SMALL[0] // 2]
    assert np.abs(centre - c[facing] * 255).max() <= 2


def test_17_flat_each_triangle_is_its_last_vertexs_colour_and_the_highlight_whole_triangles(
        renderer: Renderer) -> None:
    """Every triangle one colour, its last vertex's; the highlight a few whole triangles, those whose last vertex
    is the brightest vertex, on one side of it; dragging light 0 makes them jump to other triangles."""
    from tests.test_shaders import SIZE as ID_SIZE
    from tests.test_shaders import triangle_ids

    scene = lesson("17-flat-shading")
    assert (scene.shape.kind, scene.view.shading, scene.shape.tessellation) == ("sphere", "flat", 16)
    mesh = build_mesh("sphere", 16)
    last = mesh.indices[:, PROVOKING_VERTEX]
    highlights = []
    for position in ([1.0, 0.8, 0.6, 0.0], [0.0, 1.0, 1.0, 0.0], [-1.0, 0.0, 1.0, 0.0]):  # light 0 dragged
        moved = scene.copy()
        moved.lights[0].position = position
        target = renderer.create_target(ID_SIZE)
        try:
            renderer.render(moved, target.framebuffer, Lens(show_lights=False))
            pixels = target.read_rgb().astype(np.int16)
        finally:
            renderer.release_target(target)
        ids = triangle_ids(renderer.ctx, moved, mesh)
        inside = ids > 0  # pixels whose 3×3 neighbourhood lies in one triangle
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                inside &= np.roll(np.roll(ids, dy, axis=0), dx, axis=1) == ids
        triangles = ids[inside] - 1
        _, V, n = mesh_in_eye_space(moved)
        vertex_colours = np.round(evaluate(moved, V, n).color[:, :3] * 255.0)
        # Each triangle one colour: the equation at its last vertex.
        assert np.abs(pixels[inside] - vertex_colours[last[triangles]]).max() <= 1
        seen = np.unique(triangles)
        value = vertex_colours.sum(axis=1)
        brightest = value[np.unique(mesh.indices[seen])].max()
        bright = set(np.unique(triangles[brightness(pixels[inside]) >= brightest - 3]).tolist())
        assert 1 <= len(bright) <= 4, bright
        assert all(value[last[t]] >= brightest - 3 for t in bright), "their last vertex is the brightest"
        # On one side of it: a triangle with the brightest vertex as its first or second corner is darker.
        corners = {int(v) for t in bright for v in mesh.indices[t] if value[v] >= brightest - 3}
        beside = [t for t in seen if set(mesh.indices[t][:PROVOKING_VERTEX].tolist()) & corners and t not in bright]
        assert beside and all(value[last[t]] < brightest - 30 for t in beside)
        highlights.append(frozenset(bright))
    assert len(set(highlights)) == 3, "the bright facets jump to other triangles as the light moves"
    # Pin a point: the Probe lists the triangle's three vertices and marks the last, whose colour the pixel is.
    hit = renderer.probe_hit(scene, ID_SIZE, (ID_SIZE[0] // 2, ID_SIZE[1] // 2))
    assert hit is not None
    blend = analysis.pixel_blend(scene, "flat", hit.triangle, hit.position, hit.face)
    assert blend is not None
    lines = analysis.blend_lines(blend)
    assert [line.startswith("  vertex ") for line in lines] == [False, True, True, True, False]
    assert "← provoking" in lines[3] and f"#{last[hit.triangle]}" in lines[3]


def test_17_per_vertex_the_facets_are_gone_and_a_finer_mesh_brings_flat_closer(renderer: Renderer) -> None:
    scene = lesson("17-flat-shading")

    def largest_step(pixels: np.ndarray, mask: np.ndarray) -> int:
        """The largest colour step between neighbouring pixels inside the object."""
        inner = mask & np.roll(mask, 1, 0) & np.roll(mask, -1, 0) & np.roll(mask, 1, 1) & np.roll(mask, -1, 1)
        steps = np.maximum(np.abs(pixels - np.roll(pixels, 1, 1)).max(axis=2),
                           np.abs(pixels - np.roll(pixels, 1, 0)).max(axis=2))
        return int(steps[inner].max())

    flat, smooth = picture(renderer, scene), picture(renderer, scene, "per_vertex")
    mask = object_mask(flat, scene) & object_mask(smooth, scene)
    assert largest_step(flat, mask) > 60 and largest_step(smooth, mask) < 15  # facets, then none
    finer = scene.copy()
    finer.shape.tessellation = 64
    fine_flat, fine_smooth = picture(renderer, finer), picture(renderer, finer, "per_vertex")
    fine_mask = object_mask(fine_flat, finer) & object_mask(fine_smooth, finer)
    coarse_gap = np.abs(flat - smooth).max(axis=2)[mask].mean()
    fine_gap = np.abs(fine_flat - fine_smooth).max(axis=2)[fine_mask].mean()
    assert fine_gap < 0.5 * coarse_gap, (coarse_gap, fine_gap)


# ---- the texts a student sees ----

INTERNAL_CITATIONS = [
    re.compile(r"spec\.md"),
    re.compile(r"(?<!GL 2\.1 )(?<!GL 1\.5 )\bspec\s*(?:§|E\d)"),  # "spec §5 item 1", "spec E7"
    re.compile(r"\bE\d{1,2}[a-d]?\b"),  # the measured test vectors' ids: E5d, E7–E7c
]


def shipped_texts() -> list[tuple[str, str]]:
    """(where, text) for everything a student can read: preset names and notes, the app's strings
    (docstrings excluded: those are for developers), and the README."""
    texts = [("README.md", (REPO / "README.md").read_text(encoding="utf-8"))]
    for path in presets.preset_files(PRESETS):
        scene = presets.load(path)
        texts += [(f"{path.name} name", scene.name), (f"{path.name} notes", scene.notes)]
    for path in sorted((REPO / "app").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        docstrings = {id(node.body[0].value) for node in ast.walk(tree)
                      if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                      and node.body and isinstance(node.body[0], ast.Expr)
                      and isinstance(node.body[0].value, ast.Constant)}
        texts += [(f"app/{path.name}:{node.lineno}", node.value) for node in ast.walk(tree)
                  if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings]
    return texts


def test_18_the_vertex_colours_stand_for_a_cm_and_d_cm_and_do_nothing_without_color_material(
        renderer: Renderer) -> None:
    """On: red on the left, blue on the right. Off: the glMaterial grey, the same whatever the vertex colours."""
    scene = lesson("18-glcolor-with-lighting")
    assert scene.color_material.enabled and scene.vertex_color.pattern == "gradient"
    assert (scene.color_material.face, scene.color_material.mode) == ("front_and_back", "ambient_and_diffuse")
    on = picture(renderer, scene)
    mask = object_mask(on, scene)
    columns = np.nonzero(mask.any(axis=0))[0]
    quarter = (columns.max() - columns.min()) // 4
    left, right = mask.copy(), mask.copy()
    left[:, columns.min() + quarter:] = False
    right[:, : columns.max() - quarter] = False
    assert on[left][:, 0].mean() > on[left][:, 2].mean() + 30  # red on the left
    assert on[right][:, 2].mean() > on[right][:, 0].mean() + 30  # blue on the right
    off = scene.copy()
    off.color_material.enabled = False
    grey = picture(renderer, off)
    assert np.abs(grey[mask][:, 0] - grey[mask][:, 1]).max() <= 1
    assert np.abs(grey[mask][:, 1] - grey[mask][:, 2]).max() <= 1
    other = off.copy()
    other.vertex_color.pattern, other.vertex_color.color = "checker", [0.0, 1.0, 0.0, 1.0]
    assert np.array_equal(picture(renderer, other), grey)


def test_18_with_gl_diffuse_the_side_away_from_the_light_turns_a_dim_grey(renderer: Renderer) -> None:
    """Where the light does not reach (only the ambient terms: the picture does not change when keys 4 and 5
    switch diffuse and specular off), ambient_and_diffuse shows the vertex colour, GL_DIFFUSE a dim grey."""
    scene = lesson("18-glcolor-with-lighting")
    full = picture(renderer, scene)
    unlit = object_mask(full, scene) & (np.abs(full - picture(renderer, press(scene, "4", "5"))).max(axis=2) == 0)
    assert unlit.sum() > 500
    assert (full[unlit].max(axis=1) - full[unlit].min(axis=1)).mean() > 20  # coloured
    diffuse_only = scene.copy()
    diffuse_only.color_material.mode = "diffuse"
    dim = picture(renderer, diffuse_only)[unlit]
    assert (dim.max(axis=1) - dim.min(axis=1)).max() <= 1 and dim.max() < 60  # grey, and dim


def with_normals(scene: Scene, rule: str, scale: list[float] | None = None) -> Scene:
    """A copy of the scene with the normal rule `rule` (and the scale `scale`), as the Object section sets them."""
    changed = scene.copy()
    changed.transform.normals = rule  # type: ignore[assignment]
    if scale is not None:
        changed.transform.scale = scale
    return changed


def test_19_scale_2_without_a_normal_rule_halves_the_normals_the_diffuse_term_and_kills_the_highlight(
        renderer: Renderer) -> None:
    """GL's initial state (neither rule) after glScale(2, 2, 2): (M⁻¹)ᵀn is half as long, so the lit part is
    a_cm's terms plus half the diffuse term, no pixel has the highlight, and the unlit side is unchanged."""
    scene = lesson("19-scaled-normals")
    assert scene.transform.scale == [2.0, 2.0, 2.0] and scene.transform.normals == "none"
    model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
    assert np.allclose(np.linalg.norm(normal_matrix(model_view) @ unit([0.3, -0.5, 0.8]), axis=-1), 0.5)
    none, normalized = picture(renderer, scene), picture(renderer, with_normals(scene, "normalize"))
    mask = object_mask(normalized, scene)
    assert brightness(none)[mask].mean() < brightness(normalized)[mask].mean() - 60  # darker
    # the diffuse term alone (specular off), above the ambient terms (diffuse off too): half as bright
    ambient = picture(renderer, press(scene, "4", "5"))
    half = picture(renderer, press(scene, "5"))[..., 1] - ambient[..., 1]
    full = picture(renderer, press(with_normals(scene, "normalize"), "5"))[..., 1] - ambient[..., 1]
    lit = mask & (full > 20)
    assert lit.sum() > 5000
    assert np.abs(half[lit] - full[lit] / 2.0).max() <= 1.5  # green: never clamped
    # the highlight: s_cm*s_cli lifts blue far above what diffuse and ambient reach (0.045 + 0.3 at most)
    assert (normalized[mask][:, 2] > 150).sum() > 50 and none[mask][:, 2].max() < 100
    # where the light does not reach (the picture is the ambient terms' alone), nothing changes
    unlit = mask & (np.abs(normalized - ambient).max(axis=2) == 0)
    assert unlit.sum() > 200
    assert np.abs(none[unlit] - normalized[unlit]).max() <= 1


def test_19_rescale_normal_fixes_a_uniform_scale_as_normalize_does(renderer: Renderer) -> None:
    """f = 1/√(m31² + m32² + m33²) of M⁻¹ is 2 after glScale(2, 2, 2): GL_RESCALE_NORMAL's picture is
    GL_NORMALIZE's within 1/255."""
    scene = lesson("19-scaled-normals")
    assert rescale_factor(view_matrix(scene.camera) @ model_matrix(scene.transform)) == pytest.approx(2.0)
    rescaled = picture(renderer, with_normals(scene, "rescale_normal"))
    normalized = picture(renderer, with_normals(scene, "normalize"))
    assert np.abs(rescaled - normalized).max() <= 1
    assert np.abs(rescaled - picture(renderer, scene)).max() > 100  # and it is a change: the highlight is back


def test_19_for_scale_2_1_1_rescale_normal_changes_nothing_and_only_normalize_lights_the_ends(
        renderer: Renderer) -> None:
    """Scale (2, 1, 1): M⁻¹'s third row is (0, 0, 1), f = 1, so GL_RESCALE_NORMAL's picture is the one without a
    rule; the normals facing left and right are shortened, and the lit parts of both ends are dimmer than
    GL_NORMALIZE lights them."""
    scene = lesson("19-scaled-normals")
    scale = [2.0, 1.0, 1.0]
    stretched = with_normals(scene, "rescale_normal", scale)
    assert rescale_factor(view_matrix(scene.camera) @ model_matrix(stretched.transform)) == pytest.approx(1.0)
    rescaled = picture(renderer, stretched)
    assert np.abs(rescaled - picture(renderer, with_normals(scene, "none", scale))).max() <= 1
    normalized = picture(renderer, with_normals(scene, "normalize", scale))
    assert np.abs(rescaled - normalized).max() > 30  # it differs from GL_NORMALIZE
    mask = object_mask(normalized, scene)
    columns = np.nonzero(mask.any(axis=0))[0]
    quarter = (columns.max() - columns.min()) // 4
    ambient = picture(renderer, press(with_normals(scene, "normalize", scale), "4", "5"))
    for end in (slice(None, columns.min() + quarter), slice(columns.max() - quarter, None)):
        lit = mask.copy()
        lit[:, :] = False
        lit[:, end] = mask[:, end]
        lit &= np.abs(normalized - ambient).max(axis=2) > 10
        assert lit.sum() > 300
        assert brightness(rescaled)[lit].mean() < brightness(normalized)[lit].mean() - 20


def test_no_shipped_text_cites_the_internal_reference() -> None:
    """spec.md is not shipped: cite the GL 2.1 specification by its own sections and equations."""
    texts = shipped_texts()
    assert len(texts) > 100
    found = [(where, match.group(0)) for where, text in texts for pattern in INTERNAL_CITATIONS
             for match in pattern.finditer(text)]
    assert not found, found
    # The check catches what the lessons used to say.
    for old in ("(spec §5 item 1)", "(spec E7–E7c)", "(spec §1.8, E5d)", "(spec.md §3)"):
        assert any(pattern.search(old) for pattern in INTERNAL_CITATIONS), old


def test_the_readme_says_which_shading_each_picture_is() -> None:
    text = (REPO / "README.md").read_text(encoding="utf-8")
    for stem in LESSON_STEMS:
        (row,) = [line for line in text.splitlines() if line.startswith(f"| {int(stem[:2])} · ")]
        shading = row.split("|")[3].strip()
        expected = {"flat": "flat (GL)", "per_vertex": "per vertex (GL)", "per_fragment": "per fragment"}[
            lesson(stem).view.shading]
        assert shading == expected, stem
        assert f"presets/pictures/{stem}.png" in row
    (caption,) = [p for p in text.split("\n\n") if "`presets/opengl-defaults.json` (GL's initial state" in p]
    defaults = presets.load(PRESETS / "opengl-defaults.json").view.shading
    assert defaults.replace("_", " ") in caption
    materials = [presets.load(p).view.shading for p in MATERIALS.rglob("*.json")]
    (paragraph,) = [p for p in text.split("\n\n") if "presets/materials/" in p]
    assert set(materials) == {"per_vertex"} and "per vertex" in paragraph and "two-sided" in paragraph
    assert "GL 1.x/2.1 computes" in text and "not what GL 1.x/2.1 draws" in text
