"""Draws a Scene into any moderngl framebuffer; owns every GL object it creates.

The same code draws into the app's viewport, into an offscreen EGL context for `lighting-lab render`,
and in tests. It reads the scene and never writes it.
"""

from __future__ import annotations

import time
from collections import OrderedDict
from dataclasses import dataclass

import moderngl
import numpy as np

from app.core import geometry
from app.core.camera import model_matrix, normal_matrix, projection_matrix, rescale_factor, view_matrix
from app.core.lighting import EyeLight, Face, eye_space_lights, tracked_face
from app.core.markers import light_markers
from app.core.model import MAX_OBJECTS, MESH_COLORS, SHADINGS, TERM_NAMES, Faces, Scene, Shading, Shape, VertexColor
from app.core.resources import shaders_dir
from app.core.state import FIGURE, Lens
from app.gpu.programs import (
    COLOR_MATERIAL_CODES,
    F_KEYS,
    FACTOR_VIEWS,
    NORMAL_RULE_CODES,
    SHADING_DEFINES,
    SPECULAR_VECTORS,
    Variant,
    VariantCache,
    load_shader_source,
    uniform_shaders_forced,
    variant_for,
    variants_to_warm,
    with_defines,
)
from app.gpu.uniforms import lighting_block, with_materials

GL_VERSION_REQUIRED = 330
# Each program's vertex and fragment shader in shaders/. Flat is the per-vertex pair compiled with
# programs.SHADING_DEFINES["flat"]. The probe shares per_fragment's vertex stage, so it sees the very position
# and normal that per-pixel shading lights.
PROGRAMS = {
    "flat": ("per_vertex.vert", "per_vertex.frag"),
    "per_vertex": ("per_vertex.vert", "per_vertex.frag"),
    "per_fragment": ("per_fragment.vert", "per_fragment.frag"),
    "marker": ("marker.vert", "marker.frag"),
    "probe": ("per_fragment.vert", "probe.frag"),
    "present": ("present.vert", "present.frag"),
    "unlit": ("unlit.vert", "unlit.frag"),
    "unlit_flat": ("unlit.vert", "unlit.frag"),
}
# Programs compiled with defines of their own (the shadings' are programs.SHADING_DEFINES)
PROGRAM_DEFINES = {"unlit_flat": {"FLAT_SHADING": "1"}}
MARKER_MESHES = {"point": ("sphere_marker", 16), "spot": ("cone", 24), "directional": ("arrow", 16)}
MAX_CACHED_MESHES = 16 + MAX_OBJECTS  # every object's mesh, and some for a tessellation slider to go through
MAX_VERTEX_COLORS = 8  # colour buffers kept per mesh: objects of one mesh in as many vertex colour patterns
# the lighting programs found during a frame, by what of an object they depend on (Renderer._draw_object)
_FramePrograms = dict[tuple[object, ...], tuple[str | Variant, moderngl.Program]]
WARM_MESH = ("cube", 4)  # what warm() draws each variant with: the vertex layout of every object, 768 triangles


class RendererError(RuntimeError):
    """The GL context cannot run Lighting Lab (too old, or the shaders do not compile)."""


_MARKER_BUILDERS = {"sphere_marker": geometry.uv_sphere, "cone": geometry.cone, "arrow": geometry.arrow}


def uniform(program: moderngl.Program, name: str) -> moderngl.Uniform:
    """The uniform `name` of `program` (a program's members are uniforms, uniform blocks, attributes and varyings;
    moderngl types `program[name]` as any of them)."""
    member = program[name]
    assert isinstance(member, moderngl.Uniform), f"{name} is not a uniform of the program"
    return member


def _bind_matrices(program: moderngl.Program, model_view: np.ndarray, projection: np.ndarray) -> None:
    """A program's model_view, projection and normal_matrix (the inverse transpose of model_view's 3×3)."""
    normal = column_major(normal_matrix(model_view)) if "normal_matrix" in program else b""
    _write_matrices(program, _ObjectMatrices(column_major(model_view), column_major(projection), normal, 1.0))


def _write_matrices(program: moderngl.Program, matrices: _ObjectMatrices) -> None:
    """A program's model_view, projection and normal_matrix uniforms from their bytes.

    A variant that needs no normal (no diffuse or specular term) has no normal_matrix: the compiler drops it.
    """
    uniform(program, "model_view").write(matrices.model_view)
    uniform(program, "projection").write(matrices.projection)
    if "normal_matrix" in program:
        uniform(program, "normal_matrix").write(matrices.normal_matrix)


def _marker_mesh(kind: str, segments: int) -> geometry.Mesh:
    return _MARKER_BUILDERS[kind](segments)


def column_major(matrix: np.ndarray) -> bytes:
    """A (4, 4) or (3, 3) matrix (numpy's row-major, acting on column vectors) as GL uniform bytes."""
    return np.ascontiguousarray(matrix.T, dtype=np.float32).tobytes()


@dataclass(frozen=True)
class _ObjectMatrices:
    """One object's matrices as uniform bytes (column_major), and GL_RESCALE_NORMAL's f for its modelview."""

    model_view: bytes  # View · the object's model matrix
    projection: bytes
    normal_matrix: bytes  # (M⁻¹)ᵀ of model_view's 3×3
    normal_scale: float


@dataclass
class _MeshBuffers:
    vbo: moderngl.Buffer
    ibo: moderngl.Buffer
    # one per program that drew it (a name of PROGRAMS, or a variant) and vertex colours
    vaos: dict[tuple[str | Variant, tuple[object, ...]], moderngl.VertexArray]
    index_size: int  # bytes per index: 2, or 4 for a mesh of more than 65536 vertices
    positions: np.ndarray  # (N, 3) object space, for the vertex colours
    mesh_colors: np.ndarray | None  # (N, 4) the mesh's own colours (Mesh.colors), for the pattern "mesh"
    # (N, 4) float32 buffers of each vertex's current colour (geometry.vertex_colors), by the VertexColor they
    # were made from, least recently used first; a vertex array is made per program and colours
    colors: OrderedDict[tuple[object, ...], moderngl.Buffer]
    lines: bool = False  # the indices are pairs (glutWire*), drawn as GL_LINES

    def release(self) -> None:
        for vao in self.vaos.values():
            vao.release()
        self.vbo.release()
        self.ibo.release()
        for colors in self.colors.values():
            colors.release()


@dataclass(frozen=True)
class ProbeHit:
    """The surface under one pixel, as the renderer's probe finds it."""

    position: np.ndarray  # V (3,), eye space, interpolated as per-fragment shading interpolates it
    normal: np.ndarray  # n (3,), eye space: (M⁻¹)ᵀn as per-fragment shading has it before the normal rule (unit
    #                     under an identity transform), not yet −n
    face: Face  # "front" or "back", as GL selects it from the window-space orientation
    triangle: int  # gl_PrimitiveID: the row of the object's Mesh.indices drawn at the pixel
    object: int = 0  # the index of the object drawn there, in Scene.objects


class RenderTarget:
    """Colour texture(s) with a depth buffer to draw a scene into; made and released by the Renderer.

    The first colour texture holds what is shown (8-bit RGBA by default); the probe's target has three
    float textures instead.
    """

    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], colours: int = 1, dtype: str = "f1") -> None:
        self.size = size
        self.textures = [ctx.texture(size, 4, dtype=dtype) for _ in range(colours)]
        for texture in self.textures:
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)  # pixels are the lit colours, unfiltered
        self.texture = self.textures[0]
        self.depth = ctx.depth_renderbuffer(size)
        self.framebuffer = ctx.framebuffer(color_attachments=self.textures, depth_attachment=self.depth)

    @property
    def texture_id(self) -> int:
        """The GL texture name, for imgui.image."""
        return int(self.texture.glo)

    def read_rgb(self) -> np.ndarray:
        """The pixels as (H, W, 3) uint8, top row first (GL's rows are bottom-up)."""
        width, height = self.size
        data = np.frombuffer(self.framebuffer.read(components=3, alignment=1), dtype=np.uint8)
        return data.reshape(height, width, 3)[::-1].copy()

    def read_rgb_pixel(self, x: int, y: int) -> tuple[int, int, int]:
        """One pixel (x right, y down from the top-left, as read_rgb's rows) of the shown 8-bit image."""
        data = self.framebuffer.read(viewport=(x, self.size[1] - 1 - y, 1, 1), components=3, alignment=1)
        r, g, b = data[:3]
        return r, g, b

    def read_float_pixel(self, x: int, y: int, attachment: int) -> np.ndarray:
        """One pixel (x, y in GL's bottom-up rows) of a float colour texture: (4,) float64."""
        data = self.framebuffer.read(viewport=(x, y, 1, 1), components=4, attachment=attachment, dtype="f4")
        return np.frombuffer(data, dtype=np.float32).astype(np.float64)

    def release(self) -> None:
        self.framebuffer.release()
        self.depth.release()
        for texture in self.textures:
            texture.release()


class Renderer:
    """Draws scenes with one moderngl context. Call release() when done (or use it as a context manager).

    The object is lit by a specialised program variant (app/gpu/programs.py) unless `specialised` is False,
    which draws with the uniform-driven programs of `programs`; by default it is False only where
    LIGHTING_LAB_UNIFORM_SHADERS is set. Call warm() when a scene is opened, so that a toggle never waits
    for a compile.
    """

    def __init__(self, ctx: moderngl.Context, specialised: bool | None = None) -> None:
        if ctx.version_code < GL_VERSION_REQUIRED:
            raise RendererError(
                f"OpenGL {ctx.version_code // 100}.{ctx.version_code % 100 // 10} found; Lighting Lab needs 3.3. "
                "Update the graphics driver, or run with Mesa (LIBGL_ALWAYS_SOFTWARE=1).")
        self.ctx = ctx
        self.programs: dict[str, moderngl.Program] = {}  # by PROGRAMS' names; the shadings' names: the fallback
        self.specialised = not uniform_shaders_forced() if specialised is None else specialised
        self.variants = VariantCache(ctx, self._drop_vertex_arrays)
        self.shader_error: str | None = None
        self._meshes: OrderedDict[tuple[object, ...], _MeshBuffers] = OrderedDict()  # least recently used first
        self._targets: list[RenderTarget] = []
        self._probe_target: RenderTarget | None = None  # the probe's float target, kept for the last size
        block_size = len(lighting_block(Scene(), np.identity(4)))
        self._ubos = [ctx.buffer(reserve=block_size) for _ in range(MAX_OBJECTS)]  # one per object, by index
        self._ubo_contents = [b""] * MAX_OBJECTS
        self.blocks_uploaded = 0  # lighting blocks written since the renderer was made (app.bench reads it)
        self.mesh_error: str | None = None  # the last mesh file that could not be drawn, in one line
        # each object slot's matrices, with what they were made from (_object_matrices)
        self._matrices: list[tuple[tuple[object, ...], _ObjectMatrices] | None] = [None] * MAX_OBJECTS
        self._eye_space_key: tuple[object, ...] | None = None
        self._eye_space_cache: tuple[np.ndarray, list[EyeLight]] = (np.identity(4), [])
        self._present_vao: moderngl.VertexArray | None = None  # present()'s quad, made from gl_VertexID
        if not self.reload_shaders():
            raise RendererError(f"the shaders do not compile: {self.shader_error}")

    # ---- shaders ----

    def reload_shaders(self) -> bool:
        """(Re)compile every program from shaders/ and forget the variants of the old sources. On failure
        keep the last good programs and variants, set `shader_error` to the compiler's log, and return False.

        The sources are kept in memory, so variants compiled later come from the same text as `programs`.
        """
        folder = shaders_dir()
        new_programs: dict[str, moderngl.Program] = {}
        try:
            sources = {name: (load_shader_source(folder / vertex), load_shader_source(folder / fragment))
                       for name, (vertex, fragment) in PROGRAMS.items()}
            for name, (vertex, fragment) in sources.items():
                defines = SHADING_DEFINES.get(name) or PROGRAM_DEFINES.get(name)
                if defines:
                    vertex, fragment = (with_defines(source, defines) for source in (vertex, fragment))
                new_programs[name] = self.ctx.program(vertex_shader=vertex, fragment_shader=fragment)
            check = VariantCache(self.ctx, lambda variant: None)  # the defines' code paths must compile too
            check.set_sources({shading: sources[shading] for shading in SHADINGS})
            for shading in SHADINGS:
                check.program(variant_for(Scene(), shading))
            check.clear()
        except (moderngl.Error, OSError) as error:
            for program in new_programs.values():
                program.release()
            self.shader_error = str(error).strip()
            return False
        self.variants.set_sources({shading: sources[shading] for shading in SHADINGS})
        for program in self.programs.values():
            program.release()
        self._release_meshes()  # their vertex arrays belong to the old programs
        self._release_present()
        self.programs = new_programs
        self.shader_error = None
        return True

    def lighting_program(self, scene: Scene, lens: Lens = FIGURE) -> tuple[str | Variant, moderngl.Program]:
        """The program that lights `scene` as `lens` asks, with its key: a Variant, compiled now if it is new,
        or the shading's name for the uniform-driven fallback (`specialised` False).

        A variant that fails to compile (a bug in the defines' code paths) turns specialisation off, says so
        in `shader_error`, and the fallback draws: the lesson goes on.
        """
        shading: Shading = lens.shading or scene.view.shading
        if self.specialised:
            variant = variant_for(scene, shading, lens.factor_view, lens.equation, lens.unclamped)
            try:
                return variant, self.variants.program(variant)
            except moderngl.Error as error:
                self._stop_specialising(error)
        return shading, self.programs[shading]

    def _stop_specialising(self, error: moderngl.Error) -> None:
        self.specialised = False
        self.shader_error = f"a specialised shader failed, the uniform-driven one draws: {str(error).strip()}"

    def warm(self, scene: Scene, lens: Lens = FIGURE, seconds: float | None = None) -> int:
        """Make ready every variant that draws `scene` as `lens` shows it or one toggle away from it (the other
        shading, a term switched or soloed, a factor shown, a light-model flag, a light switched on or off, made
        directional or positional, given a cone or not: programs.variants_to_warm), nearest first: compile it
        and draw it once off screen, since llvmpipe compiles a program's machine code at its first draw.

        Call it when a scene is opened, so that a toggle never waits for a compile. With `seconds` it stops
        once that much time has passed (after one variant at least); call it again (on a later frame) while it
        returns more than 0.
        Returns how many of those variants are still not ready; 0 with the uniform-driven fallback.
        """
        if not self.specialised:
            return 0
        start = time.perf_counter()
        cold = [variant for variant in variants_to_warm(scene, lens) if variant not in self.variants]
        if not cold:
            return 0
        target = RenderTarget(self.ctx, (8, 8))  # the viewport's formats: 8-bit RGBA and a depth buffer
        try:
            while cold:  # one variant at least, so that a small budget still gets on
                variant = cold.pop(0)
                self._begin_pass(target.framebuffer, (0.0, 0.0, 0.0, 1.0))
                program = self.variants.program(variant)
                self.bind_scene(program, scene, 1.0, lens)
                vao, index_count = self._mesh(*WARM_MESH, variant)
                vao.render(moderngl.TRIANGLES, vertices=index_count)
                self.ctx.finish()
                if seconds is not None and time.perf_counter() - start >= seconds:
                    break
        except moderngl.Error as error:
            self._stop_specialising(error)
            cold = []
        finally:
            target.release()
            self._use_window_framebuffer()
        return len(cold)

    def _drop_vertex_arrays(self, key: str | Variant) -> None:
        """Release the vertex arrays of a program about to be released."""
        for buffers in self._meshes.values():
            for vao_key in [vao_key for vao_key in buffers.vaos if vao_key[0] == key]:
                buffers.vaos.pop(vao_key).release()

    # ---- meshes ----

    def _mesh(self, kind: str, tessellation: int, program_key: str | Variant,
              vertex_color: VertexColor | None = None) -> tuple[moderngl.VertexArray, int]:
        """The vertex array of one of the app's shapes or a marker (`kind` at `tessellation`) for the program
        `program_key`, and its index count; see _shape_mesh."""
        return self._mesh_buffers((kind, tessellation), program_key, vertex_color)[:2]

    def _shape_mesh(self, shape: Shape, folder: str, program_key: str | Variant,
                    vertex_color: VertexColor | None = None) -> tuple[moderngl.VertexArray, int, bool]:
        """The vertex array of an object's shape for the program `program_key` (a name of PROGRAMS, or a variant),
        its index count, and whether its indices are lines. vertex_color: the object's per-vertex colours
        (default: GL's initial current colour, white)."""
        return self._mesh_buffers(geometry.shape_key(shape, folder), program_key, vertex_color)

    def _mesh_buffers(self, key: tuple[object, ...], program_key: str | Variant, vertex_color: VertexColor | None
                      ) -> tuple[moderngl.VertexArray, int, bool]:
        buffers = self._meshes.get(key)
        if buffers is None:
            kind = key[0]
            mesh: geometry.Mesh | geometry.Lines
            if isinstance(kind, str) and kind in _MARKER_BUILDERS:
                mesh = _marker_mesh(kind, int(key[1]))  # type: ignore[call-overload]
            else:
                mesh = geometry.keyed_mesh(key)
            lines = isinstance(mesh, geometry.Lines)
            normals = mesh.normals if mesh.normals is not None else np.zeros_like(mesh.positions)
            interleaved = np.hstack([mesh.positions, normals]).astype(np.float32)
            # 16-bit indices where they reach every vertex: half the index bytes for the driver to read
            index_type = np.uint16 if len(mesh.positions) <= 1 << 16 else np.uint32
            buffers = _MeshBuffers(self.ctx.buffer(interleaved.tobytes()),
                                   self.ctx.buffer(mesh.indices.astype(index_type).tobytes()), {},
                                   np.dtype(index_type).itemsize, mesh.positions,
                                   mesh.colors if isinstance(mesh, geometry.Mesh) else None, OrderedDict(), lines)
            self._meshes[key] = buffers
            while len(self._meshes) > MAX_CACHED_MESHES:  # a tessellation slider must not fill the GPU
                _, oldest = self._meshes.popitem(last=False)
                oldest.release()
        self._meshes.move_to_end(key)
        vertex_color = vertex_color or VertexColor()
        colors_key: tuple[object, ...] = ((MESH_COLORS,) if vertex_color.pattern == MESH_COLORS else  # its own only
                                          (vertex_color.pattern, tuple(vertex_color.color),
                                           tuple(vertex_color.second_color)))
        colors = buffers.colors.get(colors_key)
        if colors is None:
            values = geometry.vertex_colors(buffers.positions, vertex_color, buffers.mesh_colors)
            colors = self.ctx.buffer(np.ascontiguousarray(values, dtype=np.float32).tobytes())
            buffers.colors[colors_key] = colors
            while len(buffers.colors) > MAX_VERTEX_COLORS:
                old_key, oldest_colors = buffers.colors.popitem(last=False)
                for vao_key in [vao_key for vao_key in buffers.vaos if vao_key[1] == old_key]:
                    buffers.vaos.pop(vao_key).release()
                oldest_colors.release()
        buffers.colors.move_to_end(colors_key)
        vao = buffers.vaos.get((program_key, colors_key))
        if vao is None:
            program = (self.variants.program(program_key) if isinstance(program_key, Variant)
                       else self.programs[program_key])
            # A variant with no diffuse or specular term reads no normal: the compiler dropped in_normal.
            attributes = ("3f 3f", "in_position", "in_normal") if "in_normal" in program else ("3f 12x", "in_position")
            content = [(buffers.vbo, *attributes)]
            if "in_color" in program:  # only where ColorMaterial tracks a colour: else the compiler dropped it
                content.append((colors, "4f", "in_color"))
            vao = self.ctx.vertex_array(program, content,
                                        index_buffer=buffers.ibo, index_element_size=buffers.index_size)
            buffers.vaos[(program_key, colors_key)] = vao
        return vao, buffers.ibo.size // buffers.index_size, buffers.lines

    def _release_meshes(self) -> None:
        for buffers in self._meshes.values():
            buffers.release()
        self._meshes.clear()

    # ---- targets ----

    @property
    def cached_mesh_count(self) -> int:
        """Meshes held on the GPU (at most MAX_CACHED_MESHES), for the soak's report."""
        return len(self._meshes)

    @property
    def target_count(self) -> int:
        """Render targets made and not yet released (the viewport's, thumbnails), for the soak's report."""
        return len(self._targets)

    def create_target(self, size: tuple[int, int]) -> RenderTarget:
        """A texture target of `size` (width, height); release it with release_target (or release())."""
        target = RenderTarget(self.ctx, size)
        self._targets.append(target)
        return target

    def release_target(self, target: RenderTarget) -> None:
        if target in self._targets:
            self._targets.remove(target)
            target.release()

    def render_to_target(self, scene: Scene, target: RenderTarget, lens: Lens = FIGURE) -> None:
        """Draw into `target`, then bind the window's framebuffer again (ImGui draws into it next)."""
        self.render(scene, target.framebuffer, lens)
        self._use_window_framebuffer()

    def present(self, target: RenderTarget, rect: tuple[int, int, int, int],
                clip: tuple[int, int, int, int] | None = None) -> None:
        """Copy `target`'s picture onto the window's framebuffer at `rect` (x, y from the bottom left, width,
        height, in framebuffer pixels), only inside `clip` (the same form) if given: unblended and nearest,
        before ImGui draws its windows over the rest. The app's 3D view is put on screen this way rather than
        as an ImGui image, which ImGui would draw blended, after the rest of its window: on llvmpipe that
        costs a tenth of a frame while dragging (python -m app.bench)."""
        screen = self.ctx.screen
        if screen is None:
            return
        if self._present_vao is None:
            self._present_vao = self.ctx.vertex_array(self.programs["present"], [])
        kept = screen.viewport
        screen.use()
        self.ctx.disable(moderngl.BLEND | moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        self.ctx.viewport = rect
        self.ctx.scissor = clip
        target.texture.use(0)
        self._present_vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        self.ctx.scissor = None
        self.ctx.viewport = kept

    def _release_present(self) -> None:
        if self._present_vao is not None:
            self._present_vao.release()
            self._present_vao = None

    def _use_window_framebuffer(self) -> None:
        if self.ctx.screen is not None:  # a headless context has no window framebuffer
            self.ctx.screen.use()

    # ---- drawing ----

    def render(self, scene: Scene, framebuffer: moderngl.Framebuffer, lens: Lens = FIGURE,
               clear: tuple[float, float, float, float] | None = None) -> None:
        """Clear `framebuffer` to the scene background (or `clear`, RGBA) and draw the scene's objects in order
        over its whole viewport, as `lens` asks: its shading (default the scene's), a factor shown alone, the
        light markers, a figure's equation, the sum before the clamp. The default lens draws a figure: the
        objects alone, in the scene's shading."""
        width, height = framebuffer.size
        red, green, blue = scene.view.background[:3]
        self._begin_pass(framebuffer, clear or (red, green, blue, 1.0))
        view, eye_lights = self._eye_space(scene)
        aspect = width / max(height, 1)
        programs: _FramePrograms = {}  # this frame's variants
        scene_block = lighting_block(scene, view, eye_lights)  # the light model and lights every object shares
        for index in range(len(scene.objects)):
            self._draw_object(scene.solo(index) if len(scene.objects) > 1 else scene, index, lens, aspect, view,
                              eye_lights, programs, scene_block)
        self.ctx.disable(moderngl.CULL_FACE)
        self.ctx.front_face = "ccw"
        if lens.show_lights:
            self._draw_markers(scene, aspect)

    def _draw_object(self, scene: Scene, slot: int, lens: Lens, aspect: float, view: np.ndarray,
                     eye_lights: list[EyeLight], programs: _FramePrograms, scene_block: bytes) -> None:
        """Draw the one object of `scene` (a scene.solo(i)): lit by its variant, with its lighting block in
        uniform buffer `slot`; or unlit, in its vertex colours, as GL draws it with GL_LIGHTING off.

        programs: the variants found so far this frame. An object's variant depends on the object only through
        its ColorMaterial and normal rule (the rest is the scene's and the lens's), so objects that share them
        share the variant, and variant_for, which reads every light, runs once for them a frame. scene_block: the
        frame's lighting_block, of which an object's own block differs only in its materials."""
        item = scene.objects[0]
        key: str | Variant
        if item.lighting:
            color_material = item.color_material
            shared = (color_material.enabled, color_material.face, color_material.mode, item.transform.normals)
            if shared not in programs:
                programs[shared] = self.lighting_program(scene, lens)
            key, program = programs[shared]
            self.bind_scene(program, scene, aspect, lens, view, eye_lights, slot=slot, scene_block=scene_block)
        else:
            key = "unlit_flat" if (lens.shading or scene.view.shading) == "flat" else "unlit"
            program = self.programs[key]
            _write_matrices(program, self._object_matrices(slot, scene, view, aspect))
        try:
            vao, index_count, lines = self._shape_mesh(item.shape, scene.folder, key, item.vertex_color)
        except ValueError as error:  # a mesh file gone or changed since the preset was opened: draw the rest
            self.mesh_error = str(error)
            return
        self._set_faces(item.faces)
        vao.render(moderngl.LINES if lines else moderngl.TRIANGLES, vertices=index_count)

    def _object_matrices(self, slot: int, scene: Scene, view: np.ndarray, aspect: float) -> _ObjectMatrices:
        """The matrices of the one object of `scene` (a scene.solo(i)) drawn from object slot `slot`, computed again
        only when what they are made of changed: the view (4, 4), the object's transform, the projection and the
        picture's aspect. Made anew they cost about 50 µs an object in numpy: 3 ms a frame at 64 objects."""
        transform, camera = scene.transform, scene.camera
        key = (view.tobytes(), tuple((step.call, *step.values) for step in transform.steps), *transform.scale,
               *transform.rotation_axis, transform.rotation_deg, aspect, camera.projection, camera.fov_y_deg,
               camera.near, camera.far, camera.left, camera.right, camera.bottom, camera.top,
               *(camera.projection_matrix or ()))
        cached = self._matrices[slot]
        if cached is not None and cached[0] == key:
            return cached[1]
        model_view = view @ model_matrix(transform)
        matrices = _ObjectMatrices(column_major(model_view), column_major(projection_matrix(camera, aspect)),
                                   column_major(normal_matrix(model_view)), rescale_factor(model_view))
        self._matrices[slot] = (key, matrices)
        return matrices

    def _eye_space(self, scene: Scene) -> tuple[np.ndarray, list[EyeLight]]:
        """The camera's view matrix (4, 4) and eye_space_lights(scene, view), computed again only when what they
        are made of changed (a quarter of a millisecond a frame in numpy): the camera's placement, and each
        light's object, switch, space, position, spot direction and cutoff. The cached lights keep their
        objects alive, so an id in the key cannot be reused by another light."""
        camera = scene.camera
        key = (tuple(camera.eye), tuple(camera.target), tuple(camera.up),
               tuple((id(light), light.enabled, light.space, tuple(light.position), tuple(light.spot_direction),
                      light.spot_cutoff) for light in scene.lights))
        if key != self._eye_space_key:
            view = view_matrix(camera)
            self._eye_space_cache = (view, eye_space_lights(scene, view))
            self._eye_space_key = key
        return self._eye_space_cache

    def _begin_pass(self, framebuffer: moderngl.Framebuffer, clear_color: tuple[float, float, float, float]) -> None:
        """The GL state every pass needs, set at its start (no pass relies on what the last one left)."""
        framebuffer.use()
        self.ctx.viewport = (0, 0, *framebuffer.size)
        self.ctx.enable(moderngl.DEPTH_TEST)
        self.ctx.disable(moderngl.CULL_FACE | moderngl.BLEND)
        self.ctx.front_face = "ccw"
        self.ctx.provoking_vertex = moderngl.LAST_VERTEX_CONVENTION  # flat shading's vertex, as GL 2.1 has it
        framebuffer.clear(color=clear_color, depth=1.0)

    def _set_faces(self, faces: Faces) -> None:
        """glFrontFace and glCullFace/GL_CULL_FACE for the object (gl_FrontFacing follows glFrontFace, so the
        two-sided choice does too); the markers are drawn with GL's defaults again."""
        self.ctx.front_face = faces.front_face
        if faces.cull_face == "none":
            self.ctx.disable(moderngl.CULL_FACE)
        else:
            self.ctx.cull_face = faces.cull_face
            self.ctx.enable(moderngl.CULL_FACE)

    def _draw_markers(self, scene: Scene, aspect: float) -> None:
        program = self.programs["marker"]
        view = view_matrix(scene.camera)
        projection = projection_matrix(scene.camera, aspect)
        for marker in light_markers(scene, view):
            _bind_matrices(program, view @ marker.model, projection)
            uniform(program, "color").value = marker.color
            vao, index_count = self._mesh(*MARKER_MESHES[marker.kind], "marker")
            vao.render(moderngl.TRIANGLES, vertices=index_count)

    def bind_scene(self, program: moderngl.Program, scene: Scene, aspect: float, lens: Lens = FIGURE,
                   view: np.ndarray | None = None, eye_lights: list[EyeLight] | None = None, slot: int = 0,
                   scene_block: bytes | None = None) -> None:
        """Set a lighting program's matrices, term switches, factor view and LightingState block (a variant
        has the switches and the factor view as constants instead of uniforms).

        Each object of a scene has its block in a uniform buffer of its own (`slot`: its index), uploaded only
        when its lighting state changed since it was last drawn: editing one object uploads one block. view (4, 4)
        and eye_lights: the scene camera's view matrix and eye_space_lights(scene, view), and scene_block the
        lighting_block of the scene with any of its objects, where the caller has them.
        """
        if view is None:
            view = view_matrix(scene.camera)
        if scene_block is None:
            block = lighting_block(scene, view, eye_lights)
        else:
            block = with_materials(scene_block, scene.material)
        ubo = self._ubos[slot]
        if block != self._ubo_contents[slot]:
            ubo.write(block)
            self._ubo_contents[slot] = block
            self.blocks_uploaded += 1
        matrices = self._object_matrices(slot, scene, view, aspect)
        _write_matrices(program, matrices)
        if "normal_scale" in program:  # GL_RESCALE_NORMAL's f (the compiler drops it under another rule)
            uniform(program, "normal_scale").value = matrices.normal_scale
        if "factor_view" in program:  # the uniform-driven fallback
            for name in TERM_NAMES:
                uniform(program, f"term_{name}").value = bool(getattr(scene.terms, name))
            uniform(program, "factor_view").value = FACTOR_VIEWS[lens.factor_view]
            equation = lens.equation
            for name, value in (("f_key", F_KEYS[equation.f_key]),
                                ("specular_vector", SPECULAR_VECTORS[equation.specular_vector]),
                                ("clamp_attenuation", equation.clamp_attenuation), ("unclamped", lens.unclamped)):
                if name in program:  # the compiler drops what a scene cannot reach (no specular term: no f_key)
                    uniform(program, name).value = value
            tracks = (tracked_face(scene, "front"), scene.light_model.two_side and tracked_face(scene, "back"))
            for name, value in (("normal_rule", NORMAL_RULE_CODES[scene.transform.normals]),
                                ("color_material_front", tracks[0]), ("color_material_back", tracks[1]),
                                ("color_material_mode", COLOR_MATERIAL_CODES[scene.color_material.mode])):
                if name in program:
                    uniform(program, name).value = value
        block_member = program["LightingState"]
        assert isinstance(block_member, moderngl.UniformBlock)
        block_member.binding = 0
        ubo.bind_to_uniform_block(0)

    # ---- the probe ----

    def probe(self, scene: Scene, size: tuple[int, int], pixel: tuple[int, int]
              ) -> tuple[np.ndarray, np.ndarray, Face] | None:
        """The surface under `pixel` (x right, y down) of a view `size` (width, height) of the scene:
        its eye-space position (3,), unit normal (3,) and face ("front"/"back"), as per-pixel shading
        sees them; None where the object does not cover the pixel. probe_hit also names the triangle."""
        hit = self.probe_hit(scene, size, pixel)
        return None if hit is None else (hit.position, hit.normal, hit.face)

    def probe_hit(self, scene: Scene, size: tuple[int, int], pixel: tuple[int, int]) -> ProbeHit | None:
        """The surface under `pixel` (x right, y down from the top-left) of a view `size` (width, height)
        of the scene, with the object and triangle drawn there; None where no object covers the pixel (or only
        an object drawn as lines). Its position and normal are in the eye space of that object's modelview."""
        width, height = size
        x, y = pixel[0], height - 1 - pixel[1]  # GL rows are bottom-up
        if not (0 <= x < width and 0 <= y < height):
            return None
        if self._probe_target is None or self._probe_target.size != size:
            if self._probe_target is not None:
                self._probe_target.release()
            self._probe_target = RenderTarget(self.ctx, size, colours=3, dtype="f4")  # position, normal, triangle
        target = self._probe_target
        self._begin_pass(target.framebuffer, (0.0, 0.0, 0.0, 0.0))
        self.ctx.scissor = (x, y, 1, 1)  # only the one pixel is rasterised
        program = self.programs["probe"]
        view, projection = view_matrix(scene.camera), projection_matrix(scene.camera, width / max(height, 1))
        for index, item in enumerate(scene.objects):
            if item.shape.is_wire:
                continue  # a line has no surface to light
            _bind_matrices(program, view @ model_matrix(item.transform), projection)
            uniform(program, "object_index").value = float(index)
            try:
                vao, index_count, _lines = self._shape_mesh(item.shape, scene.folder, "probe")
            except ValueError as error:
                self.mesh_error = str(error)
                continue
            self._set_faces(item.faces)  # a culled face is not under the pixel
            vao.render(moderngl.TRIANGLES, vertices=index_count)
        self.ctx.disable(moderngl.CULL_FACE)
        self.ctx.front_face = "ccw"
        self.ctx.scissor = None
        position, normal, triangle = (target.read_float_pixel(x, y, attachment) for attachment in (0, 1, 2))
        self._use_window_framebuffer()
        if position[3] < 0.5:
            return None
        return ProbeHit(position[:3], normal[:3], "front" if normal[3] > 0.5 else "back", int(round(triangle[0])),
                        int(round(triangle[1])))

    def release(self) -> None:
        if self._probe_target is not None:
            self._probe_target.release()
            self._probe_target = None
        for target in self._targets:
            target.release()
        self._targets.clear()
        self._release_meshes()
        self._release_present()
        self.variants.clear()
        for program in self.programs.values():
            program.release()
        self.programs.clear()
        for ubo in self._ubos:
            ubo.release()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()
