"""A mesh file's own vertex colours (`v x y z r g b`, the vertex colour pattern "mesh"): the renderer draws them (an
unlit object shows them, a lit one through ColorMaterial), the numpy equation lights the same colours as the GPU,
presets keep the pattern in version 4 only, and the model refuses it on a shape that is not a mesh file's. The C
and GLSL exports are drawn and compared in tests/test_export.py and tests/test_export_glsl.py."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from app.core import actions, analysis, geometry, mesh_files, presets
from app.core.document import Document
from app.core.export_c import c_program, scene_as_gl_state
from app.core.lighting import evaluate_object
from app.core.model import (
    MESH_COLORS,
    Scene,
    SceneObject,
    Shape,
    Step,
    VertexColor,
    opengl_defaults,
    scene_problem,
    set_shape,
    vertex_color_patterns,
)
from app.core.presets import PresetError, dumps, loads
from app.core.state import LabState
from tests.test_schema import schema_accepts

SIZE = (160, 120)  # the glOrtho box below, 4 × 3 units, at 40 pixels a unit
# Two triangles facing +z: one in a single colour (0.5, 0.1, 0), one with a colour per corner. Colours at most 0.5,
# so the lit sum (a_cs·c + (n⊙VP)·c = 1.2·c here) stays below the clamp.
OBJ = """# vertex colours as an immediate-mode program's glColor3f calls give them
v -0.9 -0.5 0 0.5 0.1 0
v -0.1 -0.5 0 0.5 0.1 0
v -0.5 0.5 0 0.5 0.1 0
v 0.1 -0.5 0 0.5 0 0
v 0.9 -0.5 0 0 0.5 0
v 0.5 0.5 0 0 0 0.5
vn 0 0 1
f 1//1 2//1 3//1
f 4//1 5//1 6//1
"""
ONE_COLOUR = (0.5, 0.1, 0.0)
UNLIT_Y, LIT_Y = 0.75, -0.75  # the two objects' glTranslate along y


def write_mesh(folder: Path, text: str = OBJ, name: str = "colours.obj") -> str:
    (folder / name).write_text(text, encoding="utf-8")
    mesh_files._CACHE.clear()
    return name


def colours_scene(folder: Path, name: str = "colours.obj") -> Scene:
    """The mesh file drawn twice in its own colours under glOrtho, seen along −z: unlit above, lit with
    ColorMaterial (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) below, by GL_LIGHT0 from +z."""
    scene = opengl_defaults()
    scene.folder = str(folder)
    scene.view.shading = "per_vertex"
    camera = scene.camera
    camera.projection = "ortho"
    camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far = -2.0, 2.0, -1.5, 1.5, 1.0, 10.0
    camera.eye, camera.target, camera.up = [0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]
    unlit = SceneObject(name="unlit", shape=Shape("mesh_file", path=name), lighting=False,
                        vertex_color=VertexColor(pattern=MESH_COLORS))
    unlit.transform.steps = [Step("translate", [0.0, UNLIT_Y, 0.0])]
    lit = SceneObject(name="lit", shape=Shape("mesh_file", path=name), vertex_color=VertexColor(pattern=MESH_COLORS))
    lit.color_material.enabled = True
    lit.transform.steps = [Step("translate", [0.0, LIT_Y, 0.0])]
    scene.objects = [unlit, lit]
    assert scene_problem(scene) is None
    return scene


def pixel_of(x: float, y: float) -> tuple[int, int]:
    """The pixel (column, row from the top) of world point (x, y) in SIZE."""
    return int((x + 2.0) * 40.0), int((1.5 - y) * 40.0)


ONE_COLOUR_CENTRE = (-0.5, -1.0 / 6.0)  # the centroid of the one-colour triangle, object space
MIXED_CENTRE = (0.5, -1.0 / 6.0)


# ---- pure ----


def test_vertex_colors_gives_the_meshs_own_colours_or_white() -> None:
    positions = np.zeros((2, 3))
    own = np.array([[0.1, 0.2, 0.3, 1.0], [-1.0, 2.0, 0.5, 1.0]], dtype=np.float32)
    pattern = VertexColor(pattern=MESH_COLORS, color=[0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(geometry.vertex_colors(positions, pattern, own), own.astype(np.float64))
    np.testing.assert_array_equal(geometry.vertex_colors(positions, pattern), np.ones((2, 4)))  # none: white
    single = VertexColor(color=[0.3, 0.3, 0.3, 1.0])  # the other patterns ignore the mesh's colours
    np.testing.assert_array_equal(geometry.vertex_colors(positions, single, own), np.full((2, 4), [0.3, 0.3, 0.3, 1]))
    with pytest.raises(ValueError, match="one RGBA per position"):
        geometry.vertex_colors(np.zeros((3, 3)), pattern, own)


def test_a_mesh_checks_its_colours() -> None:
    mesh = geometry.build_mesh("cube", 8)
    assert mesh.colors is None
    with pytest.raises(ValueError, match="Mesh.colors"):
        geometry.Mesh(mesh.positions, mesh.normals, mesh.indices, np.ones((len(mesh.positions), 3), np.float32))
    with pytest.raises(ValueError, match="Mesh.colors"):
        geometry.Mesh(mesh.positions, mesh.normals, mesh.indices, np.ones((len(mesh.positions), 4)))


def test_only_a_mesh_file_may_have_its_colours_and_a_shape_change_keeps_the_object_legal() -> None:
    item = SceneObject(shape=Shape("mesh_file", path="colours.obj"), vertex_color=VertexColor(pattern=MESH_COLORS))
    assert MESH_COLORS in vertex_color_patterns(item.shape)
    assert MESH_COLORS not in vertex_color_patterns(Shape("teapot"))
    scene = opengl_defaults()
    scene.objects = [item]
    assert scene_problem(scene) is None
    item.shape = Shape("sphere")
    assert scene_problem(scene) == ("vertex_color.pattern", '"mesh" takes each vertex\'s colour from a mesh file, and '
                                    'sphere is not one; use "single", "gradient" or "checker"')
    set_shape(item, Shape("torus"))
    assert item.vertex_color.pattern == "single" and scene_problem(scene) is None
    item.vertex_color.pattern = "checker"
    set_shape(item, Shape("mesh_file", path="colours.obj"))
    assert item.vertex_color.pattern == "checker", "a pattern the new shape may have stays"


def test_evaluate_object_lights_the_meshs_colours(tmp_path: Path) -> None:
    write_mesh(tmp_path)
    scene = colours_scene(tmp_path).solo(1)
    mesh = geometry.object_mesh(scene.shape, scene.folder)
    assert isinstance(mesh, geometry.Mesh) and mesh.colors is not None
    lit = evaluate_object(scene, mesh.positions, mesh.normals, mesh_colors=mesh.colors)
    # a_cm·a_cs + (n⊙VP)·d_cm·d_cl with a_cm = d_cm = c: 0.2·c + 1·c
    np.testing.assert_allclose(lit.color[:, :3], 1.2 * mesh.colors[:, :3].astype(np.float64), atol=1e-6)
    white = evaluate_object(scene, mesh.positions, mesh.normals)  # the pattern without the mesh's colours
    np.testing.assert_allclose(white.color[:, :3], 1.0, atol=1e-6)


def test_adding_a_mesh_file_with_colours_draws_it_in_them(tmp_path: Path) -> None:
    lab = LabState(Document(tmp_path / "home"))
    write_mesh(tmp_path)
    plain = write_mesh(tmp_path, OBJ.replace(" 0.5 0.1 0\n", "\n").replace(" 0.5 0 0\n", "\n")
                       .replace(" 0 0.5 0\n", "\n").replace(" 0 0 0.5\n", "\n"), "plain.obj")
    assert actions.add_mesh_file(lab, tmp_path / "colours.obj")
    assert actions.add_mesh_file(lab, tmp_path / plain)
    assert [item.vertex_color.pattern for item in lab.scene.objects] == ["single", MESH_COLORS, "single"]


def test_with_the_emission_term_off_a_tracked_e_cm_is_black_in_gl_state(tmp_path: Path) -> None:
    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    scene.objects[1].color_material.mode = "emission"
    scene.terms.emission = False
    gl_scene = scene_as_gl_state(scene)
    assert gl_scene.objects[1].vertex_color == VertexColor(pattern="single", color=[0.0, 0.0, 0.0, 1.0])
    assert gl_scene.objects[0].vertex_color.pattern == MESH_COLORS, "an unlit object keeps its colours"


def test_the_c_program_sends_the_meshs_colours_with_glcolorpointer(tmp_path: Path) -> None:
    write_mesh(tmp_path)
    source = c_program(colours_scene(tmp_path), SIZE)
    assert "objects[0]'s glColor per vertex: the mesh file's own (v x y z r g b)" in source
    assert "objects[1]'s glColor per vertex: the mesh file's own (v x y z r g b)" in source
    assert "0.5, 0.100000001, 0, 1" in source  # the one-colour triangle's corners, as float32 reaches GL


# ---- presets ----


def test_a_preset_keeps_the_pattern_in_version_4(tmp_path: Path) -> None:
    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    path = tmp_path / "colours.json"
    presets.save(scene, path)
    text = path.read_text(encoding="utf-8")
    data = json.loads(text)
    assert data["version"] == 4 and [item["vertex_color"]["pattern"] for item in data["objects"]] == ["mesh"] * 2
    assert schema_accepts(text) is True
    again = presets.load(path)
    assert again == scene
    assert path.read_bytes() == dumps(again, presets.schema_reference(path)).encode("utf-8")


def test_a_version_3_file_with_a_pattern_of_its_own_is_written_as_before() -> None:
    """"mesh" is version 4's: a scene that version 3 holds is still written as version 3, its patterns as before
    (every shipped preset is also read and written again byte for byte in tests/test_presets.py)."""
    scene = opengl_defaults()
    scene.color_material.enabled, scene.vertex_color.pattern = True, "checker"
    text = dumps(scene)
    assert json.loads(text)["version"] == 3 and '"pattern": "checker"' in text and "mesh" not in text
    assert dumps(loads(text)) == text


def refused(data: dict[str, Any], folder: Path) -> PresetError:
    path = folder / "refused.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(PresetError) as caught:
        presets.load(path)
    assert "\n" not in str(caught.value)
    assert schema_accepts(json.dumps(data)) is False, "the schema refuses it too"
    return caught.value


def test_the_pattern_is_refused_in_version_3_and_on_a_shape_that_is_no_mesh_file(tmp_path: Path) -> None:
    version_3 = json.loads(dumps(opengl_defaults()))
    version_3["version"] = 3
    version_3["vertex_color"] = {"pattern": "mesh"}
    error = refused(version_3, tmp_path)
    assert error.path == "vertex_color.pattern"
    assert '"mesh" is not allowed; use one of "single", "gradient", "checker"' in str(error)
    write_mesh(tmp_path)
    data = json.loads(dumps(colours_scene(tmp_path)))
    data["objects"][1]["shape"] = {"kind": "teapot"}
    error = refused(data, tmp_path)
    assert error.path == "objects[1].vertex_color.pattern" and "teapot is not one" in str(error)


# ---- on GL: the renderer draws the colours, and the numpy equation agrees ----


@pytest.mark.gl
def test_an_unlit_object_shows_the_mesh_files_colours_and_a_lit_one_lights_them(renderer: Any, tmp_path: Path
                                                                               ) -> None:
    from app.gpu.offscreen import render_image

    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    image = render_image(renderer, scene, SIZE).astype(int)
    x, y = ONE_COLOUR_CENTRE
    unlit = image[pixel_of(x, y + UNLIT_Y)[::-1]]
    lit = image[pixel_of(x, y + LIT_Y)[::-1]]
    np.testing.assert_allclose(unlit, np.round(255 * np.array(ONE_COLOUR)), atol=1)  # glColor as it is
    np.testing.assert_allclose(lit, np.round(255 * 1.2 * np.array(ONE_COLOUR)), atol=2)  # a_cs·c + (n⊙VP)·c
    mixed = image[pixel_of(MIXED_CENTRE[0], MIXED_CENTRE[1] + UNLIT_Y)[::-1]]
    assert all(40 <= channel <= 130 for channel in mixed), f"the three corners' colours mix: {mixed}"
    scene.objects[1].color_material.enabled = False  # without ColorMaterial the colours change nothing lit
    grey = render_image(renderer, scene, SIZE).astype(int)[pixel_of(x, y + LIT_Y)[::-1]]
    np.testing.assert_allclose(grey, np.round(255 * np.full(3, 0.2 * 0.2 + 0.8)), atol=2)
    for item in scene.objects:
        item.vertex_color = VertexColor()
    white = render_image(renderer, scene, SIZE).astype(int)[pixel_of(x, y + UNLIT_Y)[::-1]]
    np.testing.assert_array_equal(white, [255, 255, 255])


@pytest.mark.gl
def test_a_mesh_without_colours_is_white_under_the_pattern(renderer: Any, tmp_path: Path) -> None:
    from app.gpu.offscreen import render_image

    plain = OBJ
    for colour in (" 0.5 0.1 0\n", " 0.5 0 0\n", " 0 0.5 0\n", " 0 0 0.5\n"):
        plain = plain.replace(colour, "\n")
    write_mesh(tmp_path, plain, "plain.obj")
    image = render_image(renderer, colours_scene(tmp_path, "plain.obj"), SIZE).astype(int)
    x, y = ONE_COLOUR_CENTRE
    np.testing.assert_array_equal(image[pixel_of(x, y + UNLIT_Y)[::-1]], [255, 255, 255])


@pytest.mark.gl
@pytest.mark.parametrize("shading", ["per_vertex", "flat"])
def test_the_numpy_equation_lights_the_colours_the_gpu_draws(renderer: Any, tmp_path: Path, shading: str) -> None:
    """The Probe's per-vertex blend (and flat's provoking vertex) of the lit object, at pixels of both triangles,
    is the rendered pixel: the same mesh colours reach the GPU and the numpy equation."""
    from app.gpu.offscreen import render_image

    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    scene.view.shading = shading  # type: ignore[assignment]
    image = render_image(renderer, scene, SIZE).astype(np.float64) / 255.0
    checked = 0
    for x, y in (ONE_COLOUR_CENTRE, MIXED_CENTRE, (0.3, -0.35), (0.6, 0.1)):
        pixel = pixel_of(x, y + LIT_Y)
        hit = renderer.probe_hit(scene, SIZE, pixel)
        assert hit is not None and hit.object == 1, pixel
        blend = analysis.pixel_blend(analysis.object_scene(scene, 1), shading, hit.triangle, hit.position, hit.face)
        assert blend is not None
        np.testing.assert_allclose(blend.color[:3], image[pixel[1], pixel[0]], atol=2 / 255)
        checked += 1
    assert checked == 4
