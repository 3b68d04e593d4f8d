"""Tier 3: the GLSL shaders on real GL (Mesa llvmpipe through EGL) against app.lighting.evaluate.

Per fragment, pixel by pixel: a test-only pass writes each pixel's triangle id, the pixel's eye-space
position and normal are then reconstructed exactly (ray–triangle barycentrics = perspective-correct
interpolation) and lit with the numpy equation. Per vertex: transform feedback captures the colours
the vertex shader computes at every vertex, and flat-coloured pixels check the fragment stage. Flat: every
pixel inside a triangle is the numpy equation at the triangle's provoking (last) vertex.
The renderer draws with its specialised variants (app/gpu/programs.py); transform feedback checks both a
variant and the uniform-driven program, and tests/test_specialised.py compares the two on random scenes.
"""

from __future__ import annotations

import os
import subprocess
import sys

import moderngl
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.core import geometry
from app.core.camera import projection_matrix, to_eye_space, view_matrix
from app.core.lighting import evaluate
from app.core.model import PROVOKING_VERTEX, Material, Scene, opengl_defaults
from app.core.resources import shaders_dir
from app.core.state import Lens
from app.gpu.offscreen import render_image
from app.gpu.programs import variant_for, with_defines
from app.gpu.renderer import Renderer, column_major, load_shader_source
from tests import strategies
from tests.conftest import REPO
from tests.test_lighting import special_points

pytestmark = pytest.mark.gl

SIZE = (160, 120)
PIXEL_TOLERANCE = 2 / 255

ID_VERTEX_SHADER = """
#version 330 core
uniform mat4 model_view;
uniform mat4 projection;
in vec3 in_position;
void main() { gl_Position = projection * model_view * vec4(in_position, 1.0); }
"""
ID_FRAGMENT_SHADER = """
#version 330 core
out uint triangle_id;
void main() { triangle_id = uint(gl_PrimitiveID + 1); }
"""


def triangle_ids(ctx: moderngl.Context, scene: Scene, mesh: geometry.Mesh) -> np.ndarray:
    """(H, W) int array, top row first: 1 + the index of the triangle covering each pixel, 0 for none."""
    program = ctx.program(vertex_shader=ID_VERTEX_SHADER, fragment_shader=ID_FRAGMENT_SHADER)
    program["model_view"].write(column_major(view_matrix(scene.camera)))
    program["projection"].write(column_major(projection_matrix(scene.camera, SIZE[0] / SIZE[1])))
    vbo = ctx.buffer(mesh.positions.astype(np.float32).tobytes())
    ibo = ctx.buffer(mesh.indices.astype(np.uint32).tobytes())
    vao = ctx.vertex_array(program, [(vbo, "3f", "in_position")], index_buffer=ibo, index_element_size=4)
    ids = ctx.texture(SIZE, 1, dtype="u4")
    depth = ctx.depth_renderbuffer(SIZE)
    framebuffer = ctx.framebuffer(color_attachments=[ids], depth_attachment=depth)
    try:
        framebuffer.use()
        ctx.viewport = (0, 0, *SIZE)
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.disable(moderngl.CULL_FACE)
        framebuffer.clear(depth=1.0)
        ids.write(np.zeros(SIZE[0] * SIZE[1], dtype=np.uint32).tobytes())
        vao.render(moderngl.TRIANGLES)
        data = np.frombuffer(ids.read(), dtype=np.uint32).reshape(SIZE[1], SIZE[0])
    finally:
        for resource in (framebuffer, depth, ids, vao, ibo, vbo, program):
            resource.release()
    return data[::-1].astype(np.int64)


def expected_pixels(scene: Scene, mesh: geometry.Mesh, ids: np.ndarray, factor_view: str | None = None
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The numpy equation (or its factor view) at every pixel whose 3×3 neighbourhood lies on the mesh.

    Returns (mask (H, W) bool, colours (count, 3)) for the masked pixels in row-major order.
    """
    height, width = ids.shape
    covered = ids > 0
    interior = covered.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            interior &= np.roll(np.roll(covered, dy, axis=0), dx, axis=1)
    interior[[0, -1], :] = False
    interior[:, [0, -1]] = False
    rows, cols = np.nonzero(interior)
    triangles = mesh.indices[ids[rows, cols] - 1]

    view = view_matrix(scene.camera)
    projection = projection_matrix(scene.camera, width / height)
    positions_eye, _ = to_eye_space(view, mesh.positions, mesh.normals)
    normals_eye = (np.linalg.inv(view[:3, :3]).T @ mesh.normals.astype(np.float64).T).T
    # The ray from the eye through each pixel centre, eye space (rows are top-down, NDC y is up).
    ndc_x = 2.0 * (cols + 0.5) / width - 1.0
    ndc_y = 1.0 - 2.0 * (rows + 0.5) / height
    rays = np.stack([ndc_x / projection[0, 0], ndc_y / projection[1, 1], -np.ones_like(ndc_x)], axis=1)

    p0, p1, p2 = (positions_eye[triangles[:, k]] for k in range(3))
    edge1, edge2 = p1 - p0, p2 - p0
    pvec = np.cross(rays, edge2)
    det = np.einsum("ij,ij->i", edge1, pvec)
    tvec = -p0
    b1 = np.einsum("ij,ij->i", tvec, pvec) / det
    qvec = np.cross(tvec, edge1)
    b2 = np.einsum("ij,ij->i", rays, qvec) / det
    b0 = 1.0 - b1 - b2
    bary = np.stack([b0, b1, b2], axis=1)[:, :, None]
    position = (bary * np.stack([p0, p1, p2], axis=1)).sum(axis=1)
    normal = (bary * normals_eye[triangles]).sum(axis=1)
    # Front-facing ⇔ the triangle is counter-clockwise as seen from the eye.
    front = np.einsum("ij,ij->i", np.cross(edge1, edge2), -p0) > 0

    colors = np.empty((len(rows), 3))
    for face, selected in (("front", front), ("back", ~front)):
        if selected.any():
            result = evaluate(scene, position[selected], normal[selected], face, view, factor_view)
            colors[selected] = result.color[:, :3]
    return interior, colors


def lit_scenes() -> dict[str, Scene]:
    """Scenes that exercise every part of the shader."""
    scenes: dict[str, Scene] = {}

    scene = opengl_defaults()
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 20.0
    scene.lights[0].position = [1.0, 2.0, 3.0, 0.0]
    scenes["directional_specular"] = scene

    scene = opengl_defaults()
    scene.light_model.local_viewer = True
    scene.material.front = shiny_material()
    light = scene.lights[0]
    light.space = "world"
    light.position = [0.5, 1.5, 0.5, 1.0]
    light.ambient = [0.2, 0.1, 0.0, 1.0]
    light.spot_direction = [-0.2, -1.0, 0.0]
    light.spot_cutoff = 40.0
    light.spot_exponent = 8.0
    light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 0.5, 0.3, 0.2
    second = scene.lights[5]
    second.enabled = True
    second.position = [-2.0, 1.0, 4.0, 2.0]
    second.diffuse = [0.1, 0.4, 0.9, 1.0]
    second.specular = [1.5, 0.2, -0.3, 1.0]
    third = scene.lights[7]
    third.enabled = True
    third.space = "world"
    third.position = [0.0, 1.0, 0.2, 0.0]
    third.spot_direction = [0.0, -1.0, -0.3]
    third.spot_cutoff = 60.0
    third.spot_exponent = 2.0
    third.diffuse = [0.3, 0.3, 0.0, 1.0]
    fourth = scene.lights[2]  # a 90° cone pointing away: nothing behind it is lit
    fourth.enabled = True
    fourth.space = "world"
    fourth.position = [0.0, 0.6, 0.0, 1.0]
    fourth.spot_direction = [0.0, 1.0, 0.0]
    fourth.spot_cutoff = 90.0
    fourth.diffuse = [0.0, 0.8, 0.2, 1.0]
    fourth.ambient = [0.0, 0.3, 0.0, 1.0]
    scenes["spots_attenuation_local_viewer"] = scene

    scene = opengl_defaults()  # spec.md §5 item 1: f_i is keyed on n·VP, not on n·h
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 1.0
    scene.lights[0].space = "world"
    scene.lights[0].position = [0.3, -0.25, 1.0, 0.0]  # just below the plane's horizon
    scene.lights[1].enabled = True
    scene.lights[1].space = "world"
    scene.lights[1].position = [-1.0, -0.1, 0.5, 0.0]
    scene.lights[1].specular = [0.0, 0.5, 1.0, 1.0]
    scenes["lights_just_behind_the_surface"] = scene

    scene = scenes["spots_attenuation_local_viewer"].copy()
    scene.light_model.color_control = "separate_specular_color"
    scene.material.front.emission = [0.1, -0.2, 0.05, 1.0]
    scene.terms.global_ambient = False
    scene.terms.attenuation = False
    scenes["separate_specular_terms_off"] = scene

    scene = scenes["spots_attenuation_local_viewer"].copy()
    scene.terms.diffuse = False
    scene.terms.spot = False
    scene.terms.emission = False
    scenes["diffuse_and_spot_off"] = scene
    return scenes


def shiny_material() -> Material:
    return Material(emission=[0.02, 0.0, 0.05, 1.0], ambient=[0.3, 0.2, 0.1, 1.0],
                    diffuse=[0.7, 0.6, 0.4, 0.8], specular=[0.9, 0.9, 0.7, 1.0], shininess=45.0)


def cameras() -> dict[str, tuple[list[float], list[float]]]:
    """Eye and target: above the plane at an angle, and from below (the plane's back face)."""
    return {"above": ([1.0, 3.5, 4.0], [0.0, 0.0, 0.0]), "below": ([0.5, -3.0, 3.5], [0.0, 0.3, 0.0])}


def render_and_compare(renderer: Renderer, scene: Scene, factor_view: str | None = None) -> float:
    mesh = geometry.build_mesh(scene.shape.kind, scene.shape.tessellation)
    target = renderer.create_target(SIZE)
    try:
        lens = Lens(show_lights=False, shading="per_fragment", factor_view=factor_view)
        renderer.render(scene, target.framebuffer, lens)
        pixels = target.read_rgb().astype(np.float64) / 255.0
    finally:
        renderer.release_target(target)
    mask, expected = expected_pixels(scene, mesh, triangle_ids(renderer.ctx, scene, mesh), factor_view)
    assert mask.sum() > 500, "the object covers too few pixels for a meaningful comparison"
    return float(np.abs(pixels[mask] - expected).max())


@pytest.mark.parametrize("camera", cameras())
@pytest.mark.parametrize("name", lit_scenes())
@pytest.mark.parametrize("two_side", [False, True])
def test_per_fragment_plane_matches_numpy_on_every_pixel(renderer, name, camera, two_side) -> None:
    scene = lit_scenes()[name]
    scene.shape.kind = "plane"
    scene.shape.tessellation = 8
    scene.camera.eye, scene.camera.target = cameras()[camera]
    scene.light_model.two_side = two_side
    scene.material.back.diffuse = [0.1, 0.9, 0.2, 1.0]
    scene.material.back.ambient = [0.5, 0.0, 0.5, 1.0]
    assert render_and_compare(renderer, scene) <= PIXEL_TOLERANCE


@pytest.mark.parametrize("kind", ["sphere", "teapot", "torus", "cube"])
def test_per_fragment_objects_match_numpy_on_every_pixel(renderer, kind) -> None:
    scene = lit_scenes()["spots_attenuation_local_viewer"]
    scene.shape.kind = kind
    scene.shape.tessellation = 24
    scene.camera.eye = [1.5, 1.0, 3.0]
    scene.light_model.two_side = True
    assert render_and_compare(renderer, scene) <= PIXEL_TOLERANCE


@pytest.mark.parametrize("factor", ["attenuation", "spot"])
@pytest.mark.parametrize("kind", ["plane", "sphere"])
def test_the_factor_view_matches_numpy_on_every_pixel(renderer, factor, kind) -> None:
    scene = lit_scenes()["spots_attenuation_local_viewer"]
    scene.shape.kind = kind
    scene.shape.tessellation = 16
    scene.camera.eye, scene.camera.target = cameras()["above"]
    assert render_and_compare(renderer, scene, factor) <= PIXEL_TOLERANCE


def test_the_factor_view_is_drawn_per_vertex_too(renderer) -> None:
    """Per vertex the factor is computed at the vertices: the coarse plane's spot lands between them."""
    scene = opengl_defaults()
    scene.shape.kind = "plane"
    scene.shape.tessellation = 4
    scene.camera.eye = [0.0, 4.0, 3.0]
    light = scene.lights[0]
    light.space = "world"
    light.position = [0.5, 1.0, 0.5, 1.0]  # above the middle of one 1×1 cell: no vertex is in the cone
    light.spot_direction = [0.0, -1.0, 0.0]
    light.spot_cutoff = 20.0
    bright = {}
    for shading in SHADINGS_FOR_FACTOR:
        target = renderer.create_target(SIZE)
        renderer.render(scene, target.framebuffer, Lens(show_lights=False, shading=shading, factor_view="spot"))
        bright[shading] = int((target.read_rgb().max(axis=2) > 128).sum())
        renderer.release_target(target)
    assert bright["per_fragment"] > 200 and bright["per_vertex"] == 0


SHADINGS_FOR_FACTOR = ("per_vertex", "per_fragment")


VARYINGS = ["v_front_primary", "v_front_secondary", "v_back_primary", "v_back_secondary"]


def vertex_colors(renderer: Renderer, scene: Scene, mesh: geometry.Mesh, specialised: bool = False) -> np.ndarray:
    """The per_vertex shader's outputs at every vertex, by transform feedback: (N, 4 varyings, 4); from the
    uniform-driven program, or from the scene's specialised variant."""
    ctx = renderer.ctx
    source = load_shader_source(shaders_dir() / "per_vertex.vert")
    if specialised:
        source = with_defines(source, variant_for(scene, "per_vertex").defines())
    program = ctx.program(vertex_shader=source, varyings=VARYINGS)
    vbo = ctx.buffer(np.hstack([mesh.positions, mesh.normals]).astype(np.float32).tobytes())
    attributes = ("3f 3f", "in_position", "in_normal") if "in_normal" in program else ("3f 12x", "in_position")
    vao = ctx.vertex_array(program, [(vbo, *attributes)])
    out = ctx.buffer(reserve=len(mesh.positions) * len(VARYINGS) * 16)
    # A headless context has no default framebuffer, and a draw without one fails even when rasterizer
    # discard makes it draw nothing.
    target = ctx.simple_framebuffer((1, 1))
    try:
        target.use()
        renderer.bind_scene(program, scene, SIZE[0] / SIZE[1])
        _ = ctx.error  # clear a stale flag (moderngl's framebuffer setup can leave one); check the draw alone
        vao.transform(out, moderngl.POINTS, vertices=len(mesh.positions))
        assert ctx.error == "GL_NO_ERROR"
        return np.frombuffer(out.read(), dtype=np.float32).reshape(-1, len(VARYINGS), 4).astype(np.float64)
    finally:
        for resource in (target, out, vao, vbo, program):
            resource.release()


@pytest.mark.parametrize("name", lit_scenes())
@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("kind", ["sphere", "plane"])
@pytest.mark.parametrize("specialised", [True, False], ids=["specialised", "uniform-driven"])
def test_per_vertex_colours_match_numpy_at_the_vertices(renderer, name, two_side, kind, specialised) -> None:
    scene = lit_scenes()[name]
    scene.shape.kind = kind
    scene.light_model.two_side = two_side
    scene.material.back.diffuse = [0.1, 0.9, 0.2, 0.5]
    mesh = geometry.build_mesh(kind, 16)
    got = vertex_colors(renderer, scene, mesh, specialised)
    view = view_matrix(scene.camera)
    positions, normals = to_eye_space(view, mesh.positions, mesh.normals)
    for column, face in ((0, "front"), (2, "back")):
        expected = evaluate(scene, positions, normals, face, view)
        np.testing.assert_allclose(got[:, column], expected.primary, atol=1e-4)
        np.testing.assert_allclose(got[:, column + 1], expected.secondary, atol=1e-4)


def test_per_vertex_pixels_are_the_colour_sum_of_the_vertex_colours(renderer) -> None:
    """With a directional light and an infinite viewer every vertex of the plane has the same colour,
    so every covered pixel must show exactly clamp(c_pri + c_sec) of that colour."""
    scene = opengl_defaults()
    scene.shape.kind = "plane"
    scene.shape.tessellation = 4
    scene.camera.eye = [0.0, 4.0, 3.0]
    scene.light_model.color_control = "separate_specular_color"
    scene.material.front.specular = [0.6, 0.3, 0.1, 1.0]
    scene.material.front.shininess = 0.0  # a constant specular factor f_i = 1
    scene.lights[0].position = [0.0, 1.0, 1.0, 0.0]
    pixels = render_image(renderer, scene, SIZE, "per_vertex").astype(np.float64) / 255.0
    view = view_matrix(scene.camera)
    expected = evaluate(scene, view[:3, 3][None], (view[:3, :3] @ [0.0, 1.0, 0.0])[None], "front", view).color[0, :3]
    background = np.all(np.abs(pixels - scene.view.background) <= 1 / 255, axis=2)
    assert (~background).sum() > 2000
    assert np.abs(pixels[~background] - expected).max() <= 1 / 255


@pytest.mark.parametrize("name", lit_scenes())
@pytest.mark.parametrize("two_side", [False, True])
@pytest.mark.parametrize("kind", ["sphere", "plane"])
@pytest.mark.parametrize("specialised", [True, False], ids=["specialised", "uniform-driven"])
def test_flat_pixels_are_the_equation_at_each_triangles_last_vertex(renderer, name, two_side, kind,
                                                                     specialised) -> None:
    """glShadeModel(GL_FLAT): each triangle in the colours of its provoking vertex, the last of its three in
    index order (GL 2.1 §2.14.7), front or back by the triangle's facing; checked on every pixel whose 3×3
    neighbourhood lies in one triangle."""
    scene = lit_scenes()[name]
    scene.shape.kind, scene.shape.tessellation = kind, 8
    scene.camera.eye, scene.camera.target = cameras()["above" if kind == "sphere" else "below"]
    scene.light_model.two_side = two_side
    scene.material.back.diffuse = [0.1, 0.9, 0.2, 1.0]
    mesh = geometry.build_mesh(kind, 8)
    renderer.specialised = specialised
    try:
        pixels = render_image(renderer, scene, SIZE, "flat").astype(np.float64) / 255.0
    finally:
        renderer.specialised = True
    ids = triangle_ids(renderer.ctx, scene, mesh)
    inside = ids > 0
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inside &= np.roll(np.roll(ids, dy, axis=0), dx, axis=1) == ids
    inside[[0, -1], :] = inside[:, [0, -1]] = False
    rows, cols = np.nonzero(inside)
    assert len(rows) > 500, "the object covers too few pixels for a meaningful comparison"
    triangles = mesh.indices[ids[rows, cols] - 1]
    view = view_matrix(scene.camera)
    positions, normals = to_eye_space(view, mesh.positions, mesh.normals)
    corners = positions[triangles]  # (count, 3, 3), eye space
    front = np.einsum("ij,ij->i", np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]),
                      -corners[:, 0]) > 0
    provoking = triangles[:, PROVOKING_VERTEX]
    expected = np.empty((len(rows), 3))
    for face, selected in (("front", front), ("back", ~front)):
        if selected.any():
            lit = evaluate(scene, positions[provoking[selected]], normals[provoking[selected]], face, view)
            expected[selected] = lit.color[:, :3]
    assert np.abs(pixels[rows, cols] - expected).max() <= PIXEL_TOLERANCE
    assert (~front).any() == (kind == "plane"), "the plane is seen from below: its back faces"


def test_a_shader_that_fails_to_compile_keeps_the_last_good_program(renderer, tmp_path, monkeypatch) -> None:
    good = dict(renderer.programs)
    broken = tmp_path / "shaders"
    broken.mkdir()
    for source in shaders_dir().iterdir():
        (broken / source.name).write_text(source.read_text())
    (broken / "lighting.glsl").write_text((broken / "lighting.glsl").read_text().replace(
        "return max(n_dot_vp, 0.0);", "return max(n_dot_vp, 0.0) + undefined_name;"))
    monkeypatch.setattr("app.gpu.renderer.shaders_dir", lambda: broken)
    assert renderer.reload_shaders() is False
    assert "undefined_name" in renderer.shader_error
    assert renderer.programs == good
    pixels = render_image(renderer, opengl_defaults(), SIZE)
    assert pixels[SIZE[1] // 2, SIZE[0] // 2].tolist() == [214, 214, 214]  # 0.84 · 255, still drawn
    monkeypatch.undo()
    assert renderer.reload_shaders() is True and renderer.shader_error is None


def test_include_keeps_line_numbers_of_the_main_file(tmp_path) -> None:
    (tmp_path / "inc.glsl").write_text("float a;\nfloat b;\n")
    (tmp_path / "main.vert").write_text('#version 330 core\n#include "inc.glsl"\nvoid main() {}\n')
    source = load_shader_source(tmp_path / "main.vert").splitlines()
    assert source == ["#version 330 core", "#line 1 1", "float a;", "float b;", "", "#line 3 0", "void main() {}"]


def test_shaders_compile_on_a_context_that_is_exactly_gl_3_3() -> None:
    """MESA_GL_VERSION_OVERRIDE makes llvmpipe report 3.3 core, so GLSL above 330 would fail here."""
    env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.3", MESA_GLSL_VERSION_OVERRIDE="330")
    code = ("from app.gpu.offscreen import headless_renderer, render_image\n"
            "from app.core.model import opengl_defaults\n"
            "with headless_renderer() as r:\n"
            "    assert r.ctx.version_code == 330, r.ctx.version_code\n"
            "    for shading in ('flat', 'per_vertex', 'per_fragment'):\n"
            "        render_image(r, opengl_defaults(), (32, 32), shading)\n"
            "print('ok')\n")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr


def test_the_mesh_cache_stays_bounded_as_the_tessellation_slider_moves(renderer) -> None:
    from app.gpu.renderer import MAX_CACHED_MESHES

    scene = opengl_defaults()
    for tessellation in range(4, 40):
        scene.shape.tessellation = tessellation
        render_image(renderer, scene, (32, 24))
    assert len(renderer._meshes) <= MAX_CACHED_MESHES
    scene.shape.tessellation = 4  # long evicted: built again, and still drawn right
    assert render_image(renderer, scene, SIZE)[SIZE[1] // 2, SIZE[0] // 2].tolist() == [214, 214, 214]


def test_the_probe_finds_the_surface_that_per_pixel_shading_lights(renderer) -> None:
    """The viewport's Alt+hover probe: evaluate at the probed point reproduces the rendered pixel."""
    scene = lit_scenes()["spots_attenuation_local_viewer"]
    scene.light_model.two_side = True
    rng = np.random.default_rng(7)
    for kind in ("sphere", "teapot", "torus", "plane"):
        scene.shape.kind = kind
        scene.shape.tessellation = 24
        scene.camera.eye = [1.5, 1.8, 3.0]
        image = render_image(renderer, scene, SIZE, "per_fragment").astype(np.float64) / 255.0
        hits = 0
        for x, y in zip(rng.integers(0, SIZE[0], 60), rng.integers(0, SIZE[1], 60), strict=True):
            hit = renderer.probe(scene, SIZE, (int(x), int(y)))
            if hit is None:
                continue
            hits += 1
            position, normal, face = hit
            assert np.linalg.norm(normal) == pytest.approx(1.0, abs=1e-5)
            lit = evaluate(scene, position[None], normal[None], face).color[0, :3]
            assert np.abs(lit - image[y, x]).max() <= PIXEL_TOLERANCE, (kind, x, y)
        assert hits >= 5, f"{kind}: the probe found too few surface pixels"
    scene.shape.kind = "sphere"
    scene.camera.eye = [0.0, 0.0, 5.0]
    assert renderer.probe(scene, SIZE, (0, 0)) is None  # the corner shows only the background
    position, normal, face = renderer.probe(scene, SIZE, (SIZE[0] // 2, SIZE[1] // 2))
    assert face == "front" and position[2] == pytest.approx(-4.0, abs=1e-2) and normal[2] > 0.999


# ---- no legal scene makes the shaders compute NaN or inf ----
# The final colours are clamped, and clamp() may hide a NaN (llvmpipe turns it into 0), so a test-only
# vertex shader captures every raw factor the equation's GLSL functions compute, by transform feedback.

RAW_VERTEX_SHADER = """
#version 330 core
#include "lighting.glsl"
uniform mat4 model_view;
uniform mat4 projection;
uniform mat3 normal_matrix;
uniform int slot;        // which enabled light to take apart
in vec3 in_position;     // V, eye space
in vec3 in_normal;       // n, eye space
out vec4 colors;         // c_pri.rgb + c_sec.r from lit_colors (clamped)
out vec4 vp_distance;    // VP_pli, ‖VP_pli‖
out vec4 factors;        // att_i, spot_i, n·VP_pli, n·ĥ_i
out vec4 terms;          // f_i·(n⊙ĥ_i)^s_rm, n⊙VP_pli, |VP_e|, the light's unclamped ambient+diffuse+specular (r)
void main() {
    vec3 n = safe_normalize(in_normal);
    vec4 primary, secondary;
    lit_colors(in_position, n, front_material, primary, secondary);
    colors = vec4(primary.rgb, secondary.r);
    LightState light = lights[slot];
    float distance;
    vec3 VP = light_vector(light, IS_POSITIONAL(slot), in_position, distance);
    vec3 toward_eye = eye_vector(in_position, LOCAL_VIEWER);
    float att = attenuation(light, IS_POSITIONAL(slot), distance);
    float spot = spot_factor(light, IS_SPOT(slot), VP);
    float n_dot_vp = dot(n, VP);
    float n_dot_h = dot(n, half_vector(VP, toward_eye));
    float specular = specular_factor(n_dot_vp, n_dot_h, front_material.shininess);
    float sum = att * spot * (front_material.ambient.r * light.ambient.r
                              + diffuse_factor(n_dot_vp) * front_material.diffuse.r * light.diffuse.r
                              + specular * front_material.specular.r * light.specular.r);
    vp_distance = vec4(VP, distance);
    factors = vec4(att, spot, n_dot_vp, n_dot_h);
    terms = vec4(specular, diffuse_factor(n_dot_vp), length(toward_eye), sum);
    gl_Position = projection * model_view * vec4(in_position, 1.0) + vec4(normal_matrix * in_normal, 0.0);
}
"""
RAW_VARYINGS = ["colors", "vp_distance", "factors", "terms"]


@pytest.fixture(scope="module")
def raw_program(renderer, tmp_path_factory):
    folder = tmp_path_factory.mktemp("raw")
    (folder / "lighting.glsl").write_text((shaders_dir() / "lighting.glsl").read_text())
    (folder / "raw.vert").write_text(RAW_VERTEX_SHADER)
    program = renderer.ctx.program(vertex_shader=load_shader_source(folder / "raw.vert"), varyings=RAW_VARYINGS)
    yield program
    program.release()


def raw_factors(renderer: Renderer, program: moderngl.Program, scene: Scene, V: np.ndarray, n: np.ndarray,
                slot: int) -> np.ndarray:
    """The raw GLSL factors at eye-space points V (N, 3) with normals n (N, 3): (N, 4 varyings, 4)."""
    ctx = renderer.ctx
    vbo = ctx.buffer(np.hstack([V, n]).astype(np.float32).tobytes())
    vao = ctx.vertex_array(program, [(vbo, "3f 3f", "in_position", "in_normal")])
    out = ctx.buffer(reserve=len(V) * len(RAW_VARYINGS) * 16)
    target = ctx.simple_framebuffer((1, 1))
    try:
        target.use()
        renderer.bind_scene(program, scene, 1.0)
        program["slot"].value = slot
        vao.transform(out, moderngl.POINTS, vertices=len(V))
        return np.frombuffer(out.read(), dtype=np.float32).reshape(-1, len(RAW_VARYINGS), 4)
    finally:
        for resource in (target, out, vao, vbo):
            resource.release()


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(scene=strategies.scenes(), seed=st.integers(0, 2**32 - 1))
def test_no_legal_scene_makes_the_shaders_compute_nan_or_inf(renderer, raw_program, scene, seed) -> None:
    rng = np.random.default_rng(seed)
    V = np.vstack([rng.uniform(-10.0, 10.0, (16, 3)), special_points(scene)])
    n = np.vstack([rng.normal(size=(16, 3)), np.tile([0.0, 1.0, 0.0], (len(V) - 16, 1))])
    scene.lights[0].enabled = True  # at least one light to take apart
    for slot in range(sum(light.enabled for light in scene.lights)):
        values = raw_factors(renderer, raw_program, scene, V, n, slot)
        assert np.all(np.isfinite(values)), (slot, values[~np.isfinite(values).all(axis=(1, 2))])
