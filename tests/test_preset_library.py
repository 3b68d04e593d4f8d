"""The shipped preset library: the 24 classic materials hold spec.md §6's numbers exactly, and every
lesson scene shows what its notes claim (checked with the numpy equation, or on rendered pixels)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from app import presets
from app.camera import orbit, view_matrix
from app.geometry import build_mesh
from app.lighting import evaluate, eye_space_lights
from app.model import TERM_NAMES, Scene
from app.offscreen import render_image
from app.renderer import Renderer
from tests.conftest import PRESETS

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
    "13-two-sided", "14-separate-specular", "15-eye-vs-world-light", "16-coloured-lights",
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
    mesh = build_mesh(scene.view.object, scene.view.tessellation)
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
    files = sorted(PRESETS.rglob("*.json"))
    assert len(files) >= 1 + 24 + len(LESSON_STEMS)
    for path in files:
        presets.load(path)  # raises PresetError with the file name


@pytest.mark.parametrize("path", sorted([*MATERIALS.rglob("*.json"), *LESSONS.glob("*.json")]),
                         ids=lambda p: f"{p.parent.name}/{p.name}")
def test_library_files_are_written_by_dumps_with_every_key(path: Path) -> None:
    """Written with app.presets.dumps: every key explicit, all 8 lights, and loading gives them back exactly."""
    assert path.read_text(encoding="utf-8") == presets.dumps(presets.load(path))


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
    readme_pictures = ["materials.png", "opengl-defaults.png", "app.png"]
    assert sorted(p.name for p in PICTURES.iterdir()) == sorted([*(f"{s}.png" for s in LESSON_STEMS),
                                                                  *readme_pictures])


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
    assert scene.view.object == "teapot"
    assert scene.view.shading == "per_vertex"  # Gouraud, as teapots.c


# ---- lesson scenes: what the notes say, checked ----


def test_01_emission_alone_is_e_cm_everywhere(renderer: Renderer) -> None:
    scene = lesson("01-emission-alone")
    _, V, n = mesh_in_eye_space(scene)
    e_cm = rgb(scene.material.front.emission)
    assert e_cm.max() > 0.3
    assert np.array_equal(evaluate(scene, V, n).color[:, :3], np.broadcast_to(e_cm, V.shape))
    pixels = render_image(renderer, scene, SMALL).astype(np.int16)
    inside = object_mask(pixels, scene)
    assert inside.sum() > 5000
    assert np.abs(pixels[inside] - np.round(e_cm * 255)).max() <= 1  # a flat disc: no shape at all
    lit = scene.copy()
    lit.terms.diffuse = lit.terms.specular = True  # the material is lit once the other terms are switched on
    assert np.ptp(evaluate(lit, V, n).color[:, :3], axis=0).max() > 0.3


def test_02_global_ambient_only_is_one_colour_a_cm_times_a_cs() -> None:
    scene = lesson("02-global-ambient-only")
    _, V, n = mesh_in_eye_space(scene)
    expected = rgb(scene.material.front.ambient) * rgb(scene.light_model.ambient)
    assert expected.max() > 0.3
    for face in ("front", "back"):
        color = evaluate(scene, V, n, face).color[:, :3]
        assert np.allclose(color, expected, rtol=0, atol=1e-15)
    shaded = scene.copy()
    shaded.terms.diffuse = shaded.terms.specular = True
    assert np.ptp(evaluate(shaded, V, n).color[:, :3], axis=0).max() > 0.3  # n brings the shape back


def test_03_lambert_diffuse_is_n_dot_vp_times_d_cm_d_cli_and_follows_the_light() -> None:
    scene = lesson("03-lambert-diffuse")
    light = scene.lights[0]
    assert light.space == "world" and light.position[3] == 0.0
    assert scene.material.front.specular[:3] == [0.0, 0.0, 0.0]
    _, V, n = mesh_in_eye_space(scene)
    world_normals = unit(build_mesh(scene.view.object, scene.view.tessellation).normals.astype(np.float64))
    n_dot_vp = np.maximum(world_normals @ unit(light.position[:3]), 0.0)  # in world space: dots don't change
    result = evaluate(scene, V, n)
    diffuse_color = rgb(scene.material.front.diffuse) * rgb(light.diffuse)
    assert np.allclose(result.lights[0].diffuse, n_dot_vp[:, None] * diffuse_color, rtol=0, atol=1e-12)
    assert not result.lights[0].specular.any()
    facing_viewer = n[:, 2] > 0.2
    assert (n_dot_vp[facing_viewer] == 0).mean() > 0.1  # the shadow line crosses the visible side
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


def bright_highlight_pixels(pixels: np.ndarray) -> int:
    return int((pixels.min(axis=2) > 200).sum())  # white: the red diffuse alone has little green or blue


def test_04_05_higher_shininess_gives_a_smaller_highlight(renderer: Renderer) -> None:
    low, high = lesson("04-specular-low-shininess"), lesson("05-specular-high-shininess")
    assert low.material.front.shininess < high.material.front.shininess
    same = without_text(high)
    same.material.front.shininess = low.material.front.shininess
    assert same == without_text(low)  # nothing else differs
    low_count = bright_highlight_pixels(render_image(renderer, low, SMALL))
    high_count = bright_highlight_pixels(render_image(renderer, high, SMALL))
    assert high_count > 20
    assert low_count > 5 * high_count


def highlight_point(scene: Scene) -> np.ndarray:
    world, V, n = mesh_in_eye_space(scene)
    specular = evaluate(scene, V, n).lights[0].specular_scale
    point: np.ndarray = world[int(np.argmax(specular))]
    return point


def test_06_07_local_viewer_changes_h_and_moves_the_highlight(renderer: Renderer) -> None:
    infinite, local = lesson("06-infinite-viewer"), lesson("07-local-viewer")
    assert not infinite.light_model.local_viewer and local.light_model.local_viewer
    same = without_text(local)
    same.light_model.local_viewer = False
    assert same == without_text(infinite)
    assert local.view.object == "plane"
    _, V, n = mesh_in_eye_space(local)
    h_infinite = evaluate(infinite, V, n).lights[0].n_dot_h
    h_local = evaluate(local, V, n).lights[0].n_dot_h
    assert np.abs(h_local - h_infinite).max() > 0.3
    # Local viewer: the highlight is where a mirror shows the light, on the line from the eye to the
    # light's mirror image below the plane. Infinite viewer: far from there.
    light = np.asarray(local.lights[0].position[:3]) / local.lights[0].position[3]
    eye = np.asarray(local.camera.eye)
    mirrored = light * [1.0, -1.0, 1.0]
    mirror_point = eye + (mirrored - eye) * (eye[1] / (eye[1] - mirrored[1]))
    assert np.linalg.norm(highlight_point(local) - mirror_point) < 0.1
    assert np.linalg.norm(highlight_point(infinite) - mirror_point) > 0.8
    # In the pictures: the centre of the highlight moves.
    centres = []
    for scene in (infinite, local):
        pixels = render_image(renderer, scene, SMALL)
        rows, cols = np.nonzero(pixels.min(axis=2) > 200)
        assert len(rows) > 100
        centres.append(np.array([rows.mean(), cols.mean()]))
    assert np.linalg.norm(centres[0] - centres[1]) > 30


def test_08_attenuation_falls_off_monotonically_from_the_point_under_the_light() -> None:
    scene = lesson("08-attenuation")
    light = scene.lights[0]
    assert scene.view.object == "plane" and light.position[3] == 1.0 and light.space == "world"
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
        brightness = result.color[:, :3].sum(axis=1)
        assert np.all(np.diff(brightness) < 0)  # strictly darker with distance, no clamped plateau
        assert np.all(np.diff(result.lights[0].att) < 0)
        assert result.lights[0].att[-1] < 0.35 * result.lights[0].att[0]
        unattenuated = scene.copy()
        unattenuated.terms.attenuation = False  # key 6: only the cosine is left, a much gentler fall-off
        plain = evaluate(unattenuated, V, n).lights[0].diffuse_scale
        with_att = result.lights[0].diffuse_scale
        assert with_att[-1] / with_att[0] < 0.5 * plain[-1] / plain[0]


def bright_pixels(pixels: np.ndarray) -> int:
    return int((pixels.astype(np.int16).sum(axis=2) > 400).sum())


def test_09_10_coarse_plane_per_vertex_loses_the_spot_per_fragment_shows_it(renderer: Renderer) -> None:
    coarse, fine = lesson("09-spot-per-vertex-coarse"), lesson("10-spot-per-fragment")
    assert coarse.view.shading == "per_vertex" and fine.view.shading == "per_fragment"
    same = without_text(fine)
    same.view.shading = "per_vertex"
    assert same == without_text(coarse)
    assert coarse.view.object == "plane" and coarse.view.tessellation <= 8
    light = coarse.lights[0]
    assert light.is_spot and light.position[3] != 0.0
    _, V, n = mesh_in_eye_space(coarse)
    assert not evaluate(coarse, V, n).lights[0].spot.any()  # every vertex is outside the cone
    under = np.asarray(light.position[:3]) / light.position[3] * [1.0, 0.0, 1.0]
    at_centre = evaluate(coarse, to_eye(coarse, under[None]), plane_normal_eye(coarse, 1)).lights[0]
    assert at_centre.spot[0] > 0.9
    per_vertex = bright_pixels(render_image(renderer, coarse, SMALL))
    per_fragment = bright_pixels(render_image(renderer, fine, SMALL))
    assert per_fragment > 1000
    assert per_vertex < 0.05 * per_fragment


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


def test_12_directional_spot_is_one_constant_between_zero_and_one() -> None:
    scene = lesson("12-directional-spot")
    light = scene.lights[0]
    assert light.position[3] == 0.0 and light.spot_cutoff != 180.0 and light.spot_exponent > 0
    _, V, n = mesh_in_eye_space(scene)
    result = evaluate(scene, V, n)
    spot = result.lights[0].spot
    assert np.ptp(spot) == 0.0
    travel = -unit(light.position[:3])  # P_pliV: from the light towards every point
    cosine = float(travel @ unit(light.spot_direction))
    assert cosine > math.cos(math.radians(light.spot_cutoff))
    assert 0.0 < spot[0] < 1.0
    assert spot[0] == pytest.approx(cosine**light.spot_exponent, rel=1e-12)
    unspotted = scene.copy()
    unspotted.terms.spot = False  # key 7: everything brightens by the same factor
    assert np.allclose(evaluate(unspotted, V, n).lights[0].diffuse * spot[0], result.lights[0].diffuse, atol=1e-12)


def test_13_two_sided_back_faces_show_the_back_material(renderer: Renderer) -> None:
    scene = lesson("13-two-sided")
    front, back = scene.material.front, scene.material.back
    assert scene.light_model.two_side and front != back
    _, V, n = mesh_in_eye_space(scene)
    as_front = scene.copy()
    as_front.material.front = back
    assert np.array_equal(evaluate(scene, V, n, "back").color, evaluate(as_front, V, -n, "front").color)
    # In the picture both faces are visible: the inside (back faces, seen through the near-plane cut)
    # is blue, the outside gold; one-sided, the inside goes dark.
    two = render_image(renderer, scene, SMALL).astype(np.int16)
    one_sided = scene.copy()
    one_sided.light_model.two_side = False
    one = render_image(renderer, one_sided, SMALL).astype(np.int16)
    inside = np.abs(two - one).max(axis=2) > 40
    outside = object_mask(two, scene) & ~inside
    assert inside.sum() > 0.1 * two.shape[0] * two.shape[1]
    assert outside.sum() > 0.1 * two.shape[0] * two.shape[1]
    assert np.median(two[inside][:, 2] - two[inside][:, 0]) > 60  # blue back material
    assert np.median(two[outside][:, 0] - two[outside][:, 2]) > 60  # gold front material
    assert np.median(one[inside].sum(axis=1)) < np.median(two[inside].sum(axis=1)) / 3


def test_14_separate_specular_differs_from_single_colour_only_because_of_a_negative_colour() -> None:
    scene = lesson("14-separate-specular")
    assert scene.light_model.color_control == "separate_specular_color"
    _, V, n = mesh_in_eye_space(scene)
    single = scene.copy()
    single.light_model.color_control = "single_color"
    separate_color = evaluate(scene, V, n).color
    assert np.abs(separate_color - evaluate(single, V, n).color).max() > 0.3
    assert min(scene.lights[0].diffuse[:3]) < 0  # the negative light colour is what makes the difference
    positive, positive_single = scene.copy(), single.copy()
    for s in (positive, positive_single):
        s.lights[0].diffuse = [abs(c) for c in s.lights[0].diffuse]
    assert np.allclose(evaluate(positive, V, n).color, evaluate(positive_single, V, n).color, atol=1e-12)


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


def test_16_each_coloured_light_adds_its_own_hue() -> None:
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
    assert (np.sort(result.color[:, :3], axis=1)[:, 1] > 0.3).any()  # where two lights overlap, hues add

