"""`export_glsl`: the exported GLSL 330 pair compiles under moderngl and draws, for every shipped preset and for
scenes that reach what the presets do not (the object transform under each normal rule, ColorMaterial in each
mode and face, glFrontFace and culling, several objects with a pair each, unlit ones among them), the renderer's
per-fragment picture within TOLERANCE; it is really specialised (no uniforms, no disabled light, no switched-off
term); write_glsl writes atomically and says clearly what is wrong with a folder it cannot write.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterator
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from app import presets
from app.core.export_glsl import (
    FRAGMENT_FILE,
    VERSION_LINE,
    VERTEX_FILE,
    GlslExportError,
    glsl_float,
    glsl_pair,
    glsl_pairs,
    write_glsl,
)
from app.core.geometry import Lines, mesh_vertex_colors, object_mesh
from app.core.model import COLOR_MATERIAL_MODES, NORMAL_RULES, Scene, SceneObject, opengl_defaults
from app.core.state import Lens
from tests.conftest import PRESETS
from tests.strategies import scenes

SIZE = (320, 240)  # the pictures compared: 4:3 as the default 800x600, a sixth of the pixels
TOLERANCE = 2  # of 255, per channel, on every pixel (the object's and the background's); measured: 1
ROUNDED_PIXELS = SIZE[0] * SIZE[1] // 1000  # pixels that may differ at all (measured: at most 4 of 76800)
SHIPPED = sorted([*PRESETS.glob("lessons/*.json"), *PRESETS.glob("materials/*/*.json"),
                  PRESETS / "opengl-defaults.json"])
PER_FRAGMENT = Lens(show_lights=False, shading="per_fragment")


# ---- scenes that reach what the shipped presets do not ----


def _everything() -> Scene:
    """Three lights of every kind, local viewer, two-sided, separate specular, seen from under a plane (back faces)."""
    scene = opengl_defaults()
    scene.name = "everything at once"
    scene.shape.kind = "plane"
    scene.shape.tessellation = 8
    scene.camera.eye = [1.0, -2.5, 3.0]
    front, back = scene.material.front, scene.material.back
    front.emission, front.specular, front.shininess = [0.05, 0.0, 0.1, 1.0], [0.8, 0.8, 0.8, 1.0], 20.0
    back.emission, back.ambient, back.diffuse = [0.0, 0.1, 0.0, 1.0], [0.3, 0.1, 0.1, 1.0], [0.2, 0.5, 0.9, 0.5]
    back.specular, back.shininess = [1.0, 0.9, 0.5, 1.0], 64.0
    model = scene.light_model
    model.local_viewer, model.two_side, model.color_control = True, True, "separate_specular_color"
    spot = scene.lights[0]
    spot.space, spot.position, spot.spot_direction = "world", [0.3, -1.5, 0.4, 1.0], [0.0, 1.0, 0.0]
    spot.spot_cutoff, spot.spot_exponent = 50.0, 6.0
    spot.constant_attenuation, spot.linear_attenuation, spot.quadratic_attenuation = 0.5, 0.3, 0.2
    spot.ambient = [0.1, 0.1, 0.2, 1.0]
    head = scene.lights[1]
    head.enabled, head.position = True, [-0.4, 0.2, 1.0, 0.0]
    head.diffuse, head.specular, head.ambient = [0.3, 0.2, 0.1, 1.0], [0.5, 0.5, 0.5, 1.0], [0.05, 0.05, 0.05, 1.0]
    point = scene.lights[2]
    point.enabled, point.space, point.position = True, "world", [-1.0, -0.5, -0.5, 2.0]
    point.diffuse, point.specular, point.constant_attenuation = [0.6, 0.3, 0.9, 1.0], [0.4, 0.4, 0.4, 1.0], 2.0
    scene.lights[3].enabled = False
    scene.lights[3].diffuse = [9.0, 9.0, 9.0, 1.0]  # off: must not appear
    return scene


def _directional_spots() -> Scene:
    """Directional lights with cones (one constant spot_i inside, one outside: dropped), s_rm = 0 (0⁰ = 1), a
    mixed two-sided shininess, and a spot with exponent 0 at c_rli = 90 with the attenuation term switched off."""
    scene = opengl_defaults()
    scene.name = "directional spots"
    scene.shape.kind = "torus"
    scene.shape.tessellation = 32
    scene.camera.eye = [0.5, 3.0, 3.5]
    scene.material.front.specular, scene.material.front.shininess = [0.6, 0.6, 0.6, 1.0], 0.0
    scene.material.back.specular, scene.material.back.shininess = [0.6, 0.2, 0.2, 1.0], 10.0
    scene.light_model.two_side = True
    inside = scene.lights[0]
    inside.position, inside.spot_direction, inside.spot_cutoff, inside.spot_exponent = (
        [0.2, 0.5, 1.0, 0.0], [-0.1, -0.4, -1.0], 30.0, 3.0)
    outside = scene.lights[1]
    outside.enabled, outside.position, outside.diffuse = True, [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 1.0]
    outside.spot_direction, outside.spot_cutoff = [0.0, 0.0, -1.0], 10.0
    wide = scene.lights[2]
    wide.enabled, wide.space, wide.position = True, "world", [0.0, 2.0, 0.0, 1.0]
    wide.diffuse, wide.specular = [0.4, 0.4, 0.1, 1.0], [0.3, 0.3, 0.3, 1.0]
    wide.spot_direction, wide.spot_cutoff, wide.spot_exponent = [0.0, -1.0, 0.0], 90.0, 0.0
    wide.constant_attenuation, wide.quadratic_attenuation = 0.2, 1.0
    scene.terms.attenuation = False
    return scene


def _solo_specular() -> Scene:
    """The specular term alone on the teapot, a spot switched off (spot_i = 1), an infinite viewer with a
    positional light and a directional one."""
    scene = opengl_defaults()
    scene.name = "specular solo"
    scene.shape.kind = "teapot"
    scene.shape.tessellation = 16
    scene.material.front.specular, scene.material.front.shininess = [1.0, 1.0, 1.0, 1.0], 40.0
    scene.lights[0].position, scene.lights[0].spot_cutoff = [1.0, 1.0, 3.0, 1.0], 5.0
    scene.lights[0].linear_attenuation = 0.1
    scene.lights[1].enabled, scene.lights[1].position = True, [-1.0, 0.5, 0.5, 0.0]
    scene.lights[1].specular = [0.8, 0.4, 0.0, 1.0]
    for term in ("emission", "global_ambient", "ambient", "diffuse", "spot"):
        setattr(scene.terms, term, False)
    return scene


def _scaled(rule: str) -> Scene:
    """A sphere rotated and scaled non-uniformly (2, 0.5, 1) under the normal rule `rule`, with a highlight: the
    normals' length (M⁻¹)ᵀn changes n·VP and n·ĥ unless GL_NORMALIZE makes them unit."""
    scene = opengl_defaults()
    scene.name = f"scaled, normals {rule}"
    scene.shape.tessellation = 32
    scene.material.front.specular, scene.material.front.shininess = [0.7, 0.7, 0.7, 1.0], 30.0
    scene.lights[0].position = [0.5, 0.7, 1.0, 0.0]
    scene.lights[1].enabled, scene.lights[1].position = True, [-1.0, 0.5, 1.0, 1.0]
    scene.lights[1].diffuse, scene.lights[1].specular = [0.3, 0.4, 0.2, 1.0], [0.5, 0.5, 0.5, 1.0]
    scene.transform.scale, scene.transform.normals = [2.0, 0.5, 1.0], rule  # type: ignore[assignment]
    scene.transform.rotation_axis, scene.transform.rotation_deg = [1.0, 1.0, 0.0], 30.0
    return scene


def _uniform_scale(rule: str) -> Scene:
    """The torus scaled by 1.6 in every axis (and mirrored in x): the normals (M⁻¹)ᵀn are 1/1.6 long, and
    GL_RESCALE_NORMAL's f = 1.6 makes them unit again."""
    scene = opengl_defaults()
    scene.name = f"uniform scale, normals {rule}"
    scene.shape.kind, scene.shape.tessellation = "torus", 32
    scene.material.front.specular, scene.material.front.shininess = [0.5, 0.5, 0.5, 1.0], 12.0
    scene.transform.scale, scene.transform.normals = [-1.6, 1.6, 1.6], rule  # type: ignore[assignment]
    scene.camera.eye = [0.0, 2.0, 5.0]
    return scene


CHECKER = ([0.9, 0.2, 0.1, 1.0], [0.1, 0.6, 0.95, 0.4])  # colour, second colour: also an alpha below 1


def _color_material(mode: str, face: str, two_side: bool, pattern: str, front_face: str = "ccw") -> Scene:
    """ColorMaterial(face, mode) on a coarse teapot seen from above, a vertex-colour checker or gradient, every
    colour of the material non-zero so that each tracked one shows, a highlight for GL_SPECULAR, a second light
    from below. glFrontFace(GL_CW) makes the whole outside back faces: two-sided, the back material lights it."""
    scene = opengl_defaults()
    scene.name = f"ColorMaterial {face} {mode}{' two-sided' if two_side else ''}, {pattern}"
    scene.shape.kind, scene.shape.tessellation = "teapot", 8
    scene.camera.eye = [1.0, 2.5, 3.5]
    for material in (scene.material.front, scene.material.back):
        material.emission, material.specular, material.shininess = [0.05, 0.02, 0.0, 1.0], [0.4, 0.4, 0.4, 1.0], 16.0
    scene.material.back.diffuse, scene.material.back.ambient = [0.2, 0.7, 0.3, 1.0], [0.1, 0.3, 0.1, 1.0]
    scene.light_model.two_side = two_side
    scene.lights[0].position = [0.3, 1.0, 0.6, 0.0]
    scene.lights[1].enabled, scene.lights[1].position = True, [0.0, -1.0, 0.3, 0.0]  # lights the inside too
    scene.lights[1].diffuse, scene.lights[1].ambient = [0.5, 0.4, 0.6, 1.0], [0.1, 0.1, 0.1, 1.0]
    scene.lights[1].specular = [0.6, 0.6, 0.6, 1.0]
    scene.color_material.enabled = True
    scene.color_material.face, scene.color_material.mode = face, mode  # type: ignore[assignment]
    scene.vertex_color.pattern = pattern  # type: ignore[assignment]
    scene.vertex_color.color, scene.vertex_color.second_color = (list(c) for c in CHECKER)
    scene.faces.front_face = front_face  # type: ignore[assignment]
    return scene


def _cw_culled() -> Scene:
    """glFrontFace(GL_CW) with back faces culled, two-sided: the cube's outside (CCW) is now back and culled, so
    its inside shows, as front faces with the front material and n; and the same with front faces culled."""
    scene = opengl_defaults()
    scene.name = "CW front face, back faces culled"
    scene.shape.kind, scene.shape.tessellation = "cube", 4
    scene.camera.eye = [2.0, 1.5, 3.0]
    scene.material.back.diffuse = [0.9, 0.3, 0.1, 1.0]
    scene.light_model.two_side = True
    scene.lights[0].position = [-1.0, -0.5, -1.0, 0.0]  # from behind: it lights the inside faces' n
    scene.faces.front_face, scene.faces.cull_face = "cw", "back"
    return scene


def _ccw_front_culled() -> Scene:
    scene = _cw_culled()
    scene.name = "CCW front face, front faces culled, a rotated torus"
    scene.shape.kind, scene.shape.tessellation = "torus", 24
    scene.transform.rotation_axis, scene.transform.rotation_deg = [1.0, 0.0, 0.0], 60.0
    scene.faces.front_face, scene.faces.cull_face = "ccw", "front"
    return scene


def _several(name: str) -> Scene:
    """A scene of several objects (tests/many_objects.py), per fragment: a pair per object, drawn in order."""
    from tests.many_objects import many_kinds, red_book_scene, red_book_teapots
    from tests.test_fixed_function import three_objects

    scene = {"three_objects": three_objects, "scene_c": red_book_scene, "teapots_c": red_book_teapots,
             "many_kinds": many_kinds}[name](*(() if name == "three_objects" else (SIZE,)))
    scene.view.shading = "per_fragment"
    return scene


def _look_at_on_the_projection() -> Scene:
    """Three objects under a projection with a gluLookAt folded in, per fragment (the C export's scene)."""
    from tests.test_export import many_object_scenes

    scene = many_object_scenes()["three_objects_look_at_on_the_projection"]
    scene.view.shading = "per_fragment"
    return scene


SYNTHETIC: dict[str, Callable[[], Scene]] = {
    "everything": _everything, "directional-spots": _directional_spots, "solo-specular": _solo_specular,
    **{f"scaled-{rule}": partial(_scaled, rule) for rule in NORMAL_RULES},
    **{f"uniform-scale-{rule}": partial(_uniform_scale, rule) for rule in NORMAL_RULES},
    **{f"color-material-{mode}": partial(_color_material, mode, "front_and_back", True, ("checker", "gradient")[i % 2],
                                         ("ccw", "cw")[i % 2])
       for i, mode in enumerate(COLOR_MATERIAL_MODES)},
    "color-material-front-two-sided": partial(_color_material, "ambient_and_diffuse", "front", True, "checker", "cw"),
    "color-material-back-two-sided": partial(_color_material, "diffuse", "back", True, "gradient", "cw"),
    "color-material-front-one-sided": partial(_color_material, "ambient", "front", False, "gradient"),
    "color-material-back-one-sided": partial(_color_material, "ambient_and_diffuse", "back", False, "checker"),
    "color-material-single": partial(_color_material, "emission", "front_and_back", False, "single"),
    "cw-back-culled": _cw_culled, "ccw-front-culled": _ccw_front_culled,
    **{f"several-{name}": partial(_several, name) for name in ("three_objects", "scene_c", "teapots_c", "many_kinds")},
    "look-at-on-the-projection": _look_at_on_the_projection,
}


# ---- drawing the exported pair ----

Draw = Callable[[Scene], tuple[np.ndarray, np.ndarray]]


@pytest.fixture(scope="module")
def draw(renderer: object) -> Iterator[Draw]:
    """draw(scene) -> (exported pair's image, renderer's per-fragment image), both (H, W, 3) uint8, on the module's
    one context and one target."""
    import moderngl

    from app.gpu.renderer import Renderer

    assert isinstance(renderer, Renderer)
    ctx = renderer.ctx
    target = renderer.create_target(SIZE)

    def images(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
        renderer.render_to_target(scene, target, PER_FRAGMENT)
        expected = target.read_rgb()
        target.framebuffer.use()
        ctx.viewport = (0, 0, *SIZE)
        red, green, blue = scene.view.background
        target.framebuffer.clear(color=(red, green, blue, 1.0), depth=1.0)
        for index, (_, vertex, fragment) in enumerate(glsl_pairs(scene, SIZE)):  # each object with its own pair
            draw_object(scene.objects[index], scene.folder, vertex, fragment)
        return target.read_rgb(), expected

    def draw_object(item: SceneObject, folder: str, vertex: str, fragment: str) -> None:
        program = ctx.program(vertex_shader=vertex, fragment_shader=fragment)
        mesh = object_mesh(item.shape, folder)
        normals = mesh.normals if mesh.normals is not None else np.zeros_like(mesh.positions)
        vbo = ctx.buffer(np.hstack([mesh.positions, normals]).astype(np.float32).tobytes())
        colors = ctx.buffer(mesh_vertex_colors(mesh, item.vertex_color).astype(np.float32).tobytes())
        ibo = ctx.buffer(mesh.indices.astype(np.uint32).tobytes())
        # a scene without diffuse or specular terms reads no normal: the compiler drops the attribute
        layout = ("3f 3f", "position", "normal") if "normal" in program else ("3f 12x", "position")
        content = [(vbo, *layout)]
        if "color" in program:  # ColorMaterial tracks a colour that reaches the picture, or the object is unlit
            content.append((colors, "4f", "color"))
        vao = ctx.vertex_array(program, content, index_buffer=ibo, index_element_size=4)
        try:
            ctx.enable(moderngl.DEPTH_TEST)
            ctx.disable(moderngl.BLEND)
            # the face state the header asks for: glFrontFace, and glEnable(GL_CULL_FACE) with glCullFace
            ctx.front_face = item.faces.front_face
            if item.faces.cull_face == "none":
                ctx.disable(moderngl.CULL_FACE)
            else:
                ctx.cull_face = item.faces.cull_face
                ctx.enable(moderngl.CULL_FACE)
            vao.render(moderngl.LINES if isinstance(mesh, Lines) else moderngl.TRIANGLES)
        finally:
            ctx.disable(moderngl.CULL_FACE)
            ctx.front_face = "ccw"
            for resource in (vao, ibo, colors, vbo, program):
                resource.release()

    yield images
    renderer.release_target(target)


def _assert_same_picture(exported: np.ndarray, expected: np.ndarray) -> None:
    """Every pixel within TOLERANCE, and all but a few (float rounding at a clamp or a threshold) exactly equal:
    a term missing or added, however small, would change the many pixels it lights."""
    difference = np.abs(exported.astype(np.int16) - expected.astype(np.int16)).max(axis=2)
    assert int(difference.max()) <= TOLERANCE
    assert int(np.count_nonzero(difference)) <= ROUNDED_PIXELS


@pytest.mark.gl
@pytest.mark.parametrize("path", SHIPPED, ids=[str(path.relative_to(PRESETS)) for path in SHIPPED])
def test_shipped_preset_draws_the_renderers_picture(draw: Draw, path: Path) -> None:
    scene = presets.load(path)
    exported, expected = draw(scene)
    assert len(np.unique(exported.reshape(-1, 3), axis=0)) > 1, "the object is drawn"
    _assert_same_picture(exported, expected)


@pytest.mark.gl
@pytest.mark.parametrize("name", SYNTHETIC)
def test_scene_beyond_the_presets_draws_the_renderers_picture(draw: Draw, name: str) -> None:
    exported, expected = draw(SYNTHETIC[name]())
    _assert_same_picture(exported, expected)


@pytest.mark.gl
@pytest.mark.parametrize("mode", ["ambient_and_diffuse", "emission", "specular"])
def test_a_mesh_files_own_colours_draw_the_renderers_picture(draw: Draw, tmp_path: Path, mode: str) -> None:
    """The pattern "mesh": each pair reads the mesh's colours as `in vec4 color`, unlit and tracked by ColorMaterial
    (with a highlight for the tracked s_cm)."""
    from tests.test_mesh_colors import colours_scene, write_mesh

    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    scene.objects[1].color_material.mode = mode  # type: ignore[assignment]
    scene.objects[1].material.front.shininess = 10.0
    exported, expected = draw(scene)
    assert len(np.unique(exported.reshape(-1, 3), axis=0)) > 50, "the colours are mixed across the triangles"
    _assert_same_picture(exported, expected)


@pytest.mark.gl
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=scenes())
def test_any_legal_scene_draws_the_renderers_picture(draw: Draw, scene: Scene) -> None:
    """Every value the rules allow (±1e6, negative colours, any name in the header comment), with ColorMaterial,
    the vertex colours, the transform, the normal rule and the face state drawn too."""
    _assert_same_picture(*draw(scene))


# ---- the text: specialised, no uniforms, round-trip numbers ----


def _code(source: str) -> str:
    """The source without its // comments."""
    return "\n".join(line.split("//", 1)[0] for line in source.splitlines())


def _header(source: str) -> str:
    """The comment lines at the top of the source as one line of text (the layout wraps them anywhere)."""
    lines = source.splitlines()[1:]
    end = next(i for i, line in enumerate(lines) if not line.startswith("//"))
    return " ".join(line[2:].strip() for line in lines[:end])


@pytest.mark.parametrize("path", SHIPPED, ids=[str(path.relative_to(PRESETS)) for path in SHIPPED])
def test_no_uniform_state(path: Path) -> None:
    for source in (source for _, *pair in glsl_pairs(presets.load(path)) for source in pair):
        assert source.startswith(VERSION_LINE + "\n") and source.endswith("}\n")
        assert "uniform" not in _code(source)


def test_disabled_light_and_switched_off_terms_are_absent() -> None:
    fragment = _code(glsl_pair(_everything())[1])
    assert "_cl3" not in fragment and "9.0" not in fragment  # light 3 is off
    assert all(f"_cl{i}" in fragment for i in range(3))
    solo = _code(glsl_pair(_solo_specular())[1])
    for absent in ("emission", "a_cs", "ambient", "diffuse", "a_cl", "d_cl", "spot", "cos_c_rl"):
        assert absent not in solo, absent
    assert "s_cl0" in solo and "s_cl1" in solo and "att" in solo  # the highlight, attenuated by light 0's distance


def test_factors_exactly_one_are_absent() -> None:
    """att_i = 1 (directional, or k = (1, 0, 0)) and spot_i = 1 (c_rli = 180) leave no code; a directional
    spot is one constant, and a cone that misses the whole object removes its light."""
    defaults = _code(glsl_pair(opengl_defaults())[1])
    for absent in ("att", "spot", "k_0", "distance", "position_eye", "to_light"):
        assert absent not in defaults, absent
    assert "const vec3 VP_pl0 = vec3(0.0, 0.0, 1.0);" in defaults  # GL_LIGHT0's default direction, constant
    spots = _code(glsl_pair(_directional_spots())[1])
    assert "const float spot_0 =" in spots and "_cl1" not in spots  # light 1's cone misses the object
    assert "att" not in spots and "k_02" not in spots  # the attenuation term is off
    assert "float spot = cos_angle < cos_c_rl2 ? 0.0 : 1.0;" in spots  # s_rl2 = 0: 1 inside the cone


def test_a_loaded_projection_is_the_vertex_shaders_projection_constant_column_by_column() -> None:
    scene = _look_at_on_the_projection()
    vertex, _fragment = glsl_pair(scene, index=0)
    assert "the scene's projection matrix (glLoadMatrix on GL_PROJECTION)" in _header(vertex)
    constant = _code(vertex).split("const mat4 projection = mat4(", 1)[1].split(")", 1)[0]
    numbers = [np.float32(float(v)) for v in constant.replace("\n", " ").split(",")]
    assert numbers == np.float32(scene.camera.projection_matrix).tolist()  # mat4(): column by column, as glLoadMatrix


def test_numbers_round_trip_to_the_uploaded_float32() -> None:
    for value in (0.8, 76.8, 1.0, 1e-6, 0.1 + 2e-9, 123456.789, -0.0, 0.633, 1 / 3):
        text = glsl_float(value)
        assert np.float32(float(text)) == np.float32(value)
        assert re.fullmatch(r"-?\d+\.\d+(e[+-]\d+)?|-?\d+(\.\d+)?e[+-]\d+", text), text


# ---- writing ----


def test_write_glsl_writes_the_pair(tmp_path: Path) -> None:
    scene = presets.load(PRESETS / "lessons" / "13-two-sided.json")
    paths = write_glsl(scene, tmp_path / "new" / "folder")
    assert [path.name for path in paths] == [VERTEX_FILE, FRAGMENT_FILE]
    assert tuple(path.read_text(encoding="utf-8") for path in paths) == glsl_pair(scene)


def test_write_glsl_is_atomic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / VERTEX_FILE).write_text("old vertex")

    def fail(source: str, destination: str) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(GlslExportError, match=r"cannot write .*lighting\.vert: No space left on device"):
        write_glsl(opengl_defaults(), tmp_path)
    assert (tmp_path / VERTEX_FILE).read_text() == "old vertex"
    assert sorted(path.name for path in tmp_path.iterdir()) == [VERTEX_FILE]  # no temporary file left


def test_write_glsl_refuses_a_file_as_the_folder(tmp_path: Path) -> None:
    path = tmp_path / "shaders"
    path.write_text("not a folder")
    with pytest.raises(GlslExportError, match=r"is a file, not a folder; give a folder for lighting\.vert"):
        write_glsl(opengl_defaults(), path)
    assert path.read_text() == "not a folder"


def test_write_glsl_checks_both_targets_first(tmp_path: Path) -> None:
    (tmp_path / VERTEX_FILE).write_text("old vertex")
    (tmp_path / FRAGMENT_FILE).mkdir()
    with pytest.raises(GlslExportError, match=r"lighting\.frag' is a folder, not a file a shader can replace"):
        write_glsl(opengl_defaults(), tmp_path)
    assert (tmp_path / VERTEX_FILE).read_text() == "old vertex"


def test_write_glsl_says_why_a_folder_cannot_be_made(tmp_path: Path) -> None:
    (tmp_path / "file").write_text("")
    message = r"cannot use '.*file/sub' for the GLSL pair: Not a directory; give a folder you can write to$"
    with pytest.raises(GlslExportError, match=message):
        write_glsl(opengl_defaults(), tmp_path / "file" / "sub")


def test_the_header_states_the_face_state_the_transform_and_the_normal_rule() -> None:
    """Culling and glFrontFace are pipeline state, not shader code: the header says how to draw."""
    vertex, fragment = glsl_pair(_cw_culled())
    for source in (vertex, fragment):
        assert "Draw with the depth test on, glEnable(GL_CULL_FACE), glCullFace(GL_BACK), glFrontFace(GL_CW)" in (
            _header(source))
    assert "gl_FrontFacing" in _code(fragment)
    defaults = _header(glsl_pair(opengl_defaults())[0])
    assert "no culling, glFrontFace(GL_CCW)" in defaults and "model matrix is the identity" in defaults
    scaled = glsl_pair(_scaled("none"))
    assert "glRotate(30, 1, 1, 0) then glScale(2, 0.5, 1) after the view" in _header(scaled[0])
    assert "neither GL_NORMALIZE nor GL_RESCALE_NORMAL" in _header(scaled[1])
    assert "normal_length" in _code(scaled[0]) and "normal_length" in _code(scaled[1])
    assert "vec3 n = safe_normalize(normal_eye) * normal_length;" in scaled[1]
    rescaled = _code(glsl_pair(_uniform_scale("rescale_normal"))[1])
    assert "const float rescale_f = 1.6;" in rescaled  # (M⁻¹)ᵀn is 1/1.6 long: f = 1.6 makes it unit
    assert "normal_length" not in _code(glsl_pair(_uniform_scale("normalize"))[1])


def test_color_material_reads_the_vertex_colour_only_where_a_face_tracks_it() -> None:
    """`in vec4 color;` is in the interface exactly where ColorMaterial replaces a colour of a material the pair
    lights with: glColorMaterial(GL_BACK, ...) one-sided tracks nothing (the front material lights both sides)."""
    vertex, fragment = glsl_pair(_color_material("ambient_and_diffuse", "front_and_back", True, "checker"))
    assert "in vec4 color;" in _code(vertex) and "in vec4 color, each vertex's current colour" in _header(vertex)
    assert "tracked_material(front_material, vertex_color)" in fragment
    assert "tracked_material(back_material, vertex_color)" in fragment
    assert "glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) with GL_COLOR_MATERIAL on" in _header(vertex)
    front_only = glsl_pair(_color_material("diffuse", "front", True, "gradient"))[1]
    assert "tracked_material(front_material" in front_only and "tracked_material(back_material" not in front_only
    untracked = glsl_pair(_color_material("diffuse", "back", False, "gradient"))
    assert not any(re.search(r"\b(vertex_)?color\b|tracked_material", _code(source)) for source in untracked)


def test_lesson_18_exports_its_vertex_colours() -> None:
    vertex, fragment = glsl_pair(presets.load(PRESETS / "lessons" / "18-glcolor-with-lighting.json"))
    assert "in vec4 color;" in _code(vertex) and "material.diffuse = color.rgb;" in _code(fragment)


# ---- several objects: a pair per object ----


def test_a_scene_of_several_objects_gets_a_pair_per_object(tmp_path: Path) -> None:
    scene = _several("three_objects")
    pairs = glsl_pairs(scene)
    assert [stem for stem, _, _ in pairs] == ["object0", "object1", "object2"]
    for index, (_, vertex, fragment) in enumerate(pairs):
        assert (vertex, fragment) == glsl_pair(scene, index=index)
        for source in (vertex, fragment):
            assert f"objects[{index}] of 3" in source.splitlines()[1] and "One pair per object" in _header(source)
            assert "uniform" not in _code(source)
    assert "glOrtho(-2.5, 2.5, -1.9, 1.9, -10, 10)" in _header(pairs[0][1])
    assert "glRotate(20, 1, 0, 0) then glTranslate(-1.3, 0, -1) then glScale(0.9, 0.9, 0.9)" in _header(pairs[0][1])
    unlit_vertex, unlit_fragment = pairs[2][1:]  # the cube, drawn unlit in its vertex colours
    assert "drawn unlit (GL_LIGHTING off)" in _header(unlit_vertex)
    assert "vertex_color = clamp(color, 0.0, 1.0);" in unlit_vertex and "frag_color = vertex_color;" in unlit_fragment
    assert glsl_pairs(opengl_defaults()) == [("lighting", *glsl_pair(opengl_defaults()))]
    paths = write_glsl(scene, tmp_path)
    assert [path.name for path in paths] == [f"object{i}.{kind}" for i in range(3) for kind in ("vert", "frag")]
    assert [path.read_text(encoding="utf-8") for path in paths] == [text for _, *pair in pairs for text in pair]


def test_several_objects_check_every_target_before_writing(tmp_path: Path) -> None:
    (tmp_path / "object0.vert").write_text("old vertex")
    (tmp_path / "object2.frag").mkdir()
    with pytest.raises(GlslExportError, match=r"object2\.frag' is a folder, not a file a shader can replace"):
        write_glsl(_several("three_objects"), tmp_path)
    assert (tmp_path / "object0.vert").read_text() == "old vertex"
    with pytest.raises(GlslExportError, match=r"give a folder for the 3 pairs object0\.vert … object2\.frag"):
        write_glsl(_several("three_objects"), tmp_path / "object0.vert")
