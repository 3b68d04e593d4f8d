"""Tier-2 test oracle: the installed driver's real fixed-function lighting, read back through GL_FEEDBACK.

A helper module for tests, not a test file. It opens a legacy compatibility-profile context through
EGL (no window, no X), loads a `Scene` into glLight/glMaterial/glLightModel state and returns the lit
vertex colours GL computes, as floats (spec.md §4.5 used the same method for its measured vectors), or
the picture GL draws of the scene's mesh, glShadeModel(GL_SMOOTH) or glShadeModel(GL_FLAT).
"""

from __future__ import annotations

import ctypes
import os
from collections.abc import Iterator
from contextlib import contextmanager
from types import ModuleType
from typing import Any, NoReturn

import numpy as np

from app.core.camera import model_matrix, projection_matrix, view_matrix
from app.core.export_c import scene_as_gl_state as scene_with_terms_as_gl_state  # the export maps switches so too
from app.core.geometry import Lines, mesh_vertex_colors, object_mesh, vertex_colors
from app.core.model import MAX_LIGHTS, Material, Scene

# GL_3D_COLOR in RGBA mode: x, y, z (window space), r, g, b, a per vertex (GL 2.1 spec §5.3, Table 5.2).
_VERTEX_FLOATS = 7
_POINT_RECORD = 1 + _VERTEX_FLOATS  # GL_POINT_TOKEN, vertex
_TRIANGLE_RECORD = 2 + 3 * _VERTEX_FLOATS  # GL_POLYGON_TOKEN, count (= 3), 3 vertices
_BATCH = 8192  # vertices per feedback call: 8192 * 23 floats = 750 KiB of feedback buffer
_PBUFFER_SIZE = 64


class FixedFunctionUnavailable(RuntimeError):
    """No EGL display, no desktop-GL binding or no compatibility-profile context on this machine."""


#: Set (to anything but "" or "0") where the reference must be there: `.ci/run` sets it to 1.
REQUIRE_REFERENCE = "LIGHTING_LAB_REQUIRE_REFERENCE"


def reference_required() -> bool:
    return os.environ.get(REQUIRE_REFERENCE, "") not in ("", "0")


def reference_unavailable(reason: object) -> NoReturn:
    """The one way a test reacts to a missing reference: it fails where one is required, else it skips.

    Both say why, so a machine that lost its fixed-function GL is never mistaken for a green run.
    """
    import pytest

    if reference_required():
        pytest.fail(f"the fixed-function GL reference is required here ({REQUIRE_REFERENCE}=1) but unavailable: "
                    f"{reason}", pytrace=False)
    pytest.skip(f"no fixed-function GL reference ({REQUIRE_REFERENCE}=1 would make this a failure): {reason}")


@contextmanager
def _environment(**values: str) -> Iterator[None]:
    """Set environment variables for the duration of the block, then restore the old values."""
    saved = {name: os.environ.get(name) for name in values}
    os.environ.update(values)
    try:
        yield
    finally:
        for name, old in saved.items():
            if old is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = old


def _import_gl() -> tuple[ModuleType, ModuleType]:
    """PyOpenGL's EGL and GL modules, on a platform that can bind GL to an EGL context.

    PyOpenGL picks its platform once, at the first `import OpenGL`, so PYOPENGL_PLATFORM=egl is set
    around this import. Whether the platform really serves EGL is checked by what it can do, not by
    its class name (3.1.x calls it EGLPlatform; 4.x uses LinuxPlatform for EGL and GLX alike): it must
    load libEGL here, and `_check_platform_sees` later checks that it sees the EGL context as current.
    """
    with _environment(PYOPENGL_PLATFORM="egl"):
        import OpenGL.platform
        from OpenGL import EGL, GL
    platform = OpenGL.platform.PLATFORM
    try:
        library = platform.EGL
    except Exception as error:  # 3.1.x raises ImportError or OSError, 4.x returns None
        library = None
        reason = f": {error}"
    else:
        reason = ""
    if not library:
        raise FixedFunctionUnavailable(f"PyOpenGL's {_platform_name(platform)} platform cannot load libEGL{reason}")
    return EGL, GL


def _platform_name(platform: object) -> str:
    return f"{type(platform).__module__}.{type(platform).__name__}"


def _check_platform_sees(context: Any) -> None:
    """PyOpenGL's GL calls go to the context its platform reports as current: it has to be this EGL one."""
    import OpenGL.platform

    platform = OpenGL.platform.PLATFORM
    seen = ctypes.cast(platform.GetCurrentContext() or 0, ctypes.c_void_p).value or 0
    expected = ctypes.cast(context, ctypes.c_void_p).value or 0
    # PyOpenGL 3.1.7 declares eglGetCurrentContext as returning a C int: only the low 32 bits survive.
    if not seen or (seen - expected) % 2**32:
        raise FixedFunctionUnavailable(
            f"PyOpenGL's {_platform_name(platform)} platform does not see the current EGL context "
            "(something imported OpenGL before tests/ffgl.py, without PYOPENGL_PLATFORM=egl, and PyOpenGL "
            "chose a platform that looks for GLX contexts only); set PYOPENGL_PLATFORM=egl before anything "
            "imports OpenGL"
        )


class FixedFunctionGL:
    """A compatibility-profile GL context (EGL, surfaceless, pbuffer) whose fixed-function lighting is the oracle.

    Use as a context manager, one per thread at a time. `close()` releases the context, the EGL thread
    state and the display, so that a later moderngl/GLX context in the same process still works
    (setup-notes.md, "EGL then GLX").
    """

    def __init__(self) -> None:
        try:
            self._EGL, self._GL = _import_gl()
        except (ImportError, AttributeError, OSError) as error:  # no PyOpenGL, no libEGL, no GL library
            raise FixedFunctionUnavailable(f"PyOpenGL's EGL binding cannot be imported: {error!r}") from error
        self._display: Any = None
        self._surface: Any = None
        self._context: Any = None
        try:
            self._open()
        except FixedFunctionUnavailable:
            self.close()
            raise
        except Exception as error:  # ctypes/EGL errors of every kind mean "no oracle here"
            self.close()
            raise FixedFunctionUnavailable(f"no EGL compatibility context: {error!r}") from error

    # ---- context lifetime ----

    def _open(self) -> None:
        EGL, GL = self._EGL, self._GL
        with _environment(EGL_PLATFORM="surfaceless"):
            self._display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
        if not self._display:
            raise FixedFunctionUnavailable("eglGetDisplay returned no display")
        major, minor = EGL.EGLint(), EGL.EGLint()
        if not EGL.eglInitialize(self._display, ctypes.pointer(major), ctypes.pointer(minor)):
            raise FixedFunctionUnavailable("eglInitialize failed")
        config_attributes = (EGL.EGLint * 13)(
            EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
            EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8,
            EGL.EGL_NONE,
        )
        config, count = EGL.EGLConfig(), EGL.EGLint()
        if not EGL.eglChooseConfig(self._display, config_attributes, ctypes.pointer(config), 1,
                                   ctypes.pointer(count)) or count.value < 1:
            raise FixedFunctionUnavailable("no EGL config with a pbuffer and desktop OpenGL")
        size = (EGL.EGLint * 5)(EGL.EGL_WIDTH, _PBUFFER_SIZE, EGL.EGL_HEIGHT, _PBUFFER_SIZE, EGL.EGL_NONE)
        self._surface = EGL.eglCreatePbufferSurface(self._display, config, size)
        if not self._surface:
            raise FixedFunctionUnavailable("eglCreatePbufferSurface failed")
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise FixedFunctionUnavailable("eglBindAPI(EGL_OPENGL_API) failed")
        # No context attributes: Mesa then gives its highest compatibility-profile version.
        self._context = EGL.eglCreateContext(self._display, config, EGL.EGL_NO_CONTEXT, None)
        if not self._context:
            raise FixedFunctionUnavailable("eglCreateContext failed")
        self._make_current()
        _check_platform_sees(self._context)
        renderer = GL.glGetString(GL.GL_RENDERER)
        version = GL.glGetString(GL.GL_VERSION)
        if not renderer or not version:
            raise FixedFunctionUnavailable("glGetString(GL_RENDERER) returned nothing")
        self.renderer = renderer.decode()
        self.version = version.decode()
        profile = GL.glGetIntegerv(GL.GL_CONTEXT_PROFILE_MASK) if int(self.version.split(".")[0]) >= 3 else 0
        if int(profile) & GL.GL_CONTEXT_CORE_PROFILE_BIT:
            raise FixedFunctionUnavailable(f"{self.renderer} gave a core-profile context ({self.version})")
        if int(GL.glGetIntegerv(GL.GL_MAX_LIGHTS)) < MAX_LIGHTS:
            raise FixedFunctionUnavailable(f"{self.renderer} has fewer than {MAX_LIGHTS} lights")
        GL.glViewport(0, 0, _PBUFFER_SIZE, _PBUFFER_SIZE)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)

    def _make_current(self) -> None:
        EGL = self._EGL
        if not EGL.eglMakeCurrent(self._display, self._surface, self._surface, self._context):
            raise FixedFunctionUnavailable("eglMakeCurrent failed")

    def close(self) -> None:
        """Release the context, the surface, this thread's EGL state and the display. Idempotent."""
        EGL = self._EGL
        if self._display:
            EGL.eglMakeCurrent(self._display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
            if self._context:
                EGL.eglDestroyContext(self._display, self._context)
            if self._surface:
                EGL.eglDestroySurface(self._display, self._surface)
            EGL.eglReleaseThread()
            EGL.eglTerminate(self._display)
        self._display = self._surface = self._context = None

    def __enter__(self) -> FixedFunctionGL:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    # ---- the oracle ----

    def lit_colors(self, scene: Scene, positions_eye: np.ndarray, normals_eye: np.ndarray,
                   face: str = "front", colors: np.ndarray | None = None) -> np.ndarray:
        """GL's lit colour of each vertex: (N, 4) float64 RGBA, clamped to [0, 1].

        positions_eye, normals_eye: (N, 3), eye space (drawn under MODELVIEW = identity, with the scene's
        GL_NORMALIZE / GL_RESCALE_NORMAL, whose f is 1 there). colors: (N, 4) each vertex's glColor (a
        GL_COLOR_ARRAY), which the scene's ColorMaterial tracks; default the scene's vertex_color.color.
        face: "front" draws GL_POINTS (points always take the front colour); "back" draws one clockwise
        triangle per vertex, which GL lights with the back colour (the back material and −n when
        two_side is on, else the front colour).
        With SEPARATE_SPECULAR_COLOR the result is the colour sum clamp(c_pri + c_sec) of GL 2.1 §3.9,
        what the framebuffer would get; `primary_secondary` gives the two parts.
        """
        primary, secondary = self.primary_secondary(scene, positions_eye, normals_eye, face, colors)
        if secondary is None:
            return primary
        summed = primary.copy()
        summed[:, :3] = np.clip(primary[:, :3] + secondary[:, :3], 0.0, 1.0)
        return summed

    def lit_object(self, scene: Scene, positions: np.ndarray, normals: np.ndarray, face: str = "front",
                   colors: np.ndarray | None = None) -> np.ndarray:
        """GL's lit colour (N, 4) of vertices given in object space (N, 3), drawn under the modelview
        View · R · S of the scene's camera and transform, as glLight's placement and then glRotate/glScale
        leave it: GL itself transforms the normals by (M⁻¹)ᵀ and applies GL_NORMALIZE / GL_RESCALE_NORMAL.
        colors: (N, 4) glColor per vertex; default the scene's pattern over these positions."""
        if colors is None:
            colors = vertex_colors(positions, scene.vertex_color)
        model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
        primary, secondary = self.primary_secondary(scene, positions, normals, face, colors, model_view)
        if secondary is None:
            return primary
        summed = primary.copy()
        summed[:, :3] = np.clip(primary[:, :3] + secondary[:, :3], 0.0, 1.0)
        return summed

    def primary_secondary(self, scene: Scene, positions_eye: np.ndarray, normals_eye: np.ndarray,
                          face: str = "front", colors: np.ndarray | None = None,
                          model_view: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """GL's clamped (c_pri, c_sec), each (N, 4); c_sec is None with SINGLE_COLOR.

        Feedback returns only the primary colour. c_sec is measured with a second draw of the same scene
        in SINGLE_COLOR mode with every term but the specular one zeroed: that colour is exactly the
        clamped specular sum Σ att·spot·f·(n⊙ĥ)^s_rm s_cm*s_cli (GL 2.1 §2.14.1), alpha aside (c_sec.a = 1).
        """
        primary = self._lit(scene, positions_eye, normals_eye, face, colors, model_view)
        if scene.light_model.color_control != "separate_specular_color":
            return primary, None
        specular_only = scene.copy()
        specular_only.light_model.color_control = "single_color"
        for name in ("emission", "global_ambient", "ambient", "diffuse"):
            setattr(specular_only.terms, name, False)
        if colors is not None and scene.color_material.enabled and scene.color_material.mode == "emission":
            colors = np.array(colors, dtype=np.float64)  # e_cm is glColor: zeroed as the emission term is
            colors[:, :3] = 0.0
        secondary = self._lit(scene_with_terms_as_gl_state(specular_only), positions_eye, normals_eye, face, colors,
                              model_view)
        secondary[:, 3] = 1.0
        return primary, secondary

    def _lit(self, scene: Scene, positions_given: np.ndarray, normals_given: np.ndarray, face: str,
             colors: np.ndarray | None = None, model_view: np.ndarray | None = None) -> np.ndarray:
        """Feedback colours of points (front) or back-facing triangles (back) at the given vertices: eye space
        under an identity modelview, or object space under `model_view` (4, 4)."""
        given = np.ascontiguousarray(positions_given, dtype=np.float32).reshape(-1, 3)
        normals = np.ascontiguousarray(normals_given, dtype=np.float32).reshape(-1, 3)
        if colors is None:
            colors = np.broadcast_to(np.asarray(scene.vertex_color.color), (len(given), 4))
        rgba = np.ascontiguousarray(colors, dtype=np.float32).reshape(-1, 4)
        if model_view is None:
            model_view = np.identity(4)
        # eye-space positions, for the projection box and the back triangles' corners
        positions = (given.astype(np.float64) @ model_view[:3, :3].T + model_view[:3, 3]).astype(np.float32)
        if positions.shape != normals.shape:
            raise ValueError(f"positions {positions.shape} and normals {normals.shape} differ in shape")
        if face not in ("front", "back"):
            raise ValueError(f"face {face!r} is not allowed; use 'front' or 'back'")
        if not all(getattr(scene.terms, name) for name in vars(scene.terms)):
            raise ValueError("GL has no term switches: pass scene_with_terms_as_gl_state(scene)")
        self._make_current()
        self._load_lighting_state(scene, faces=False)
        # A CW triangle (V, V + (0,d,0), V + (d,0,0)): window-space area −d²/2 < 0 with an orthographic
        # projection, so glFrontFace(GL_CCW) makes it back-facing. Only V's own colour is read.
        offset = 0.05 * max(1.0, float(np.ptp(positions[:, :2]))) if len(positions) else 1.0
        self._load_projection(positions, offset)
        self._GL.glLoadMatrixd(np.ascontiguousarray(model_view.T, dtype=np.float64))
        inverse = np.linalg.inv(model_view)
        lit = np.empty((len(positions), 4))
        for start in range(0, len(positions), _BATCH):
            stop = min(start + _BATCH, len(positions))
            if face == "front":
                lit[start:stop] = self._feedback_points(given[start:stop], normals[start:stop], rgba[start:stop])
            else:
                lit[start:stop] = self._feedback_back_triangles(
                    positions[start:stop], normals[start:stop], rgba[start:stop], offset, inverse)
        self._GL.glLoadIdentity()
        return lit

    def image(self, scene: Scene, size: tuple[int, int], first_vertex: bool = False) -> np.ndarray:
        """What the driver's fixed-function pipeline draws of the scene at `size` (width, height): (H, W, 3)
        uint8, top row first, as RenderTarget.read_rgb gives the app's picture.

        The scene's mesh (app/core/geometry.py, its index order) under the app's view and projection matrices
        (app/core/camera.py), lit by glLight/glMaterial/glLightModel, GL_NORMALIZE on, the depth test on, the
        background cleared, into a framebuffer object: glShadeModel(GL_FLAT) for a "flat" scene, GL_SMOOTH for a
        "per_vertex" one (GL cannot draw "per_fragment"). Switched-off terms become GL state
        (scene_with_terms_as_gl_state). `first_vertex` switches the provoking vertex to
        GL_FIRST_VERTEX_CONVENTION (GL 3.2), a wrong picture for tests that must tell the two apart.
        """
        GL = self._GL
        if scene.view.shading == "per_fragment":
            raise ValueError("GL's fixed-function pipeline lights vertices only: draw 'flat' or 'per_vertex'")
        scene = scene_with_terms_as_gl_state(scene)
        width, height = size
        self._make_current()
        framebuffer = GL.glGenFramebuffers(1)
        colour, depth = GL.glGenRenderbuffers(2)
        try:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
            for renderbuffer, storage, attachment in ((colour, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                                      (depth, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
                GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
                GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, storage, width, height)
                GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, renderbuffer)
            if GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) != GL.GL_FRAMEBUFFER_COMPLETE:
                raise RuntimeError("the reference's framebuffer object is incomplete")
            GL.glViewport(0, 0, width, height)
            GL.glEnable(GL.GL_DEPTH_TEST)
            GL.glDepthFunc(GL.GL_LESS)
            GL.glClearColor(*scene.view.background, 1.0)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            for index in range(len(scene.objects)):
                self._draw_object(scene.solo(index), size, first_vertex)
            GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
            data = GL.glReadPixels(0, 0, width, height, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)
            error = GL.glGetError()
            if error != GL.GL_NO_ERROR:
                raise RuntimeError(f"drawing the reference picture raised GL error 0x{error:04x}")
        finally:
            GL.glProvokingVertex(GL.GL_LAST_VERTEX_CONVENTION)
            GL.glDisable(GL.GL_DEPTH_TEST)
            GL.glDisable(GL.GL_CULL_FACE)
            GL.glFrontFace(GL.GL_CCW)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
            GL.glDeleteRenderbuffers(2, [colour, depth])
            GL.glDeleteFramebuffers(1, [framebuffer])
            GL.glViewport(0, 0, _PBUFFER_SIZE, _PBUFFER_SIZE)
        pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 3)
        return pixels[::-1].copy()

    def _draw_object(self, scene: Scene, size: tuple[int, int], first_vertex: bool) -> None:
        """Draw the one object of `scene` (a scene.solo(i)) as a program does: its glMaterial, normal rule and
        face state, GL_LIGHTING on or off, the modelview View · its model matrix, its mesh's arrays (lines for
        glutWire*)."""
        GL = self._GL
        item = scene.objects[0]
        mesh = object_mesh(item.shape, scene.folder)
        positions = np.ascontiguousarray(mesh.positions, dtype=np.float32)
        normals = np.ascontiguousarray(mesh.normals if mesh.normals is not None else np.zeros_like(positions),
                                       dtype=np.float32)
        rgba = np.ascontiguousarray(mesh_vertex_colors(mesh, item.vertex_color), dtype=np.float32)
        indices = np.ascontiguousarray(mesh.indices, dtype=np.uint32).reshape(-1)
        self._load_lighting_state(scene, GL.GL_FLAT if scene.view.shading == "flat" else GL.GL_SMOOTH)
        (GL.glEnable if item.lighting else GL.glDisable)(GL.GL_LIGHTING)
        GL.glProvokingVertex(GL.GL_FIRST_VERTEX_CONVENTION if first_vertex else GL.GL_LAST_VERTEX_CONVENTION)
        width, height = size
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(projection_matrix(scene.camera, width / height).T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        # the lights are placed (in _load_lighting_state), then the object's transform: View · steps · R · S
        GL.glLoadMatrixd(np.ascontiguousarray((view_matrix(scene.camera) @ model_matrix(item.transform)).T))
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, rgba)
        mode = GL.GL_LINES if isinstance(mesh, Lines) else GL.GL_TRIANGLES
        GL.glDrawElements(mode, indices.size, GL.GL_UNSIGNED_INT, indices)

    def _load_lighting_state(self, scene: Scene, shade_model: int | None = None, faces: bool = True) -> None:
        """The scene's glLight/glMaterial/glLightModel/glColorMaterial state, its normal rule, with
        glShadeModel(`shade_model`), GL_SMOOTH unless given (feedback reads a triangle's own vertex colours only
        under GL_SMOOTH), and with `faces` the scene's glFrontFace and culling (else GL_CCW, no culling: feedback
        picks the face by the winding of its own triangles)."""
        GL = self._GL
        GL.glGetError()  # stale errors from elsewhere must not be blamed on this scene
        # glMaterial sets a tracked colour only while ColorMaterial is off (GL 2.1 §2.14.3)
        GL.glDisable(GL.GL_COLOR_MATERIAL)
        for gl_face, material in ((GL.GL_FRONT, scene.material.front), (GL.GL_BACK, scene.material.back)):
            _load_material(GL, gl_face, material)
        model = scene.light_model
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, _rgba(model.ambient))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(model.local_viewer))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(model.two_side))
        GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL,
                         GL.GL_SEPARATE_SPECULAR_COLOR if model.color_control == "separate_specular_color"
                         else GL.GL_SINGLE_COLOR)
        # GL stores matrices column-major: the transpose of our row-major (math-convention) array.
        view_gl = np.ascontiguousarray(view_matrix(scene.camera).T, dtype=np.float64)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        for index, light in enumerate(scene.lights):
            gl_light = GL.GL_LIGHT0 + index
            # Position and spot direction are transformed by the modelview current when they are given.
            if light.space == "world":
                GL.glLoadMatrixd(view_gl)
            else:
                GL.glLoadIdentity()
            GL.glLightfv(gl_light, GL.GL_POSITION, np.asarray(light.position, dtype=np.float32))
            GL.glLightfv(gl_light, GL.GL_SPOT_DIRECTION, np.asarray(light.spot_direction, dtype=np.float32))
            GL.glLoadIdentity()
            GL.glLightfv(gl_light, GL.GL_AMBIENT, _rgba(light.ambient))
            GL.glLightfv(gl_light, GL.GL_DIFFUSE, _rgba(light.diffuse))
            GL.glLightfv(gl_light, GL.GL_SPECULAR, _rgba(light.specular))
            GL.glLightf(gl_light, GL.GL_SPOT_EXPONENT, float(light.spot_exponent))
            GL.glLightf(gl_light, GL.GL_SPOT_CUTOFF, float(light.spot_cutoff))
            GL.glLightf(gl_light, GL.GL_CONSTANT_ATTENUATION, float(light.constant_attenuation))
            GL.glLightf(gl_light, GL.GL_LINEAR_ATTENUATION, float(light.linear_attenuation))
            GL.glLightf(gl_light, GL.GL_QUADRATIC_ATTENUATION, float(light.quadratic_attenuation))
            (GL.glEnable if light.enabled else GL.glDisable)(gl_light)
        GL.glLoadIdentity()  # vertices and normals are already in eye space
        GL.glEnable(GL.GL_LIGHTING)
        rule = scene.transform.normals
        (GL.glEnable if rule == "normalize" else GL.glDisable)(GL.GL_NORMALIZE)
        (GL.glEnable if rule == "rescale_normal" else GL.glDisable)(GL.GL_RESCALE_NORMAL)
        color_material = scene.color_material
        GL.glColorMaterial(_GL_FACES[color_material.face], _GL_COLOR_MATERIAL_MODES[color_material.mode])
        (GL.glEnable if color_material.enabled else GL.glDisable)(GL.GL_COLOR_MATERIAL)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        GL.glDisable(GL.GL_TEXTURE_2D)
        GL.glDisable(GL.GL_FOG)
        GL.glShadeModel(GL.GL_SMOOTH if shade_model is None else shade_model)
        GL.glFrontFace(GL.GL_CW if faces and scene.faces.front_face == "cw" else GL.GL_CCW)
        if faces and scene.faces.cull_face != "none":
            GL.glCullFace(GL.GL_BACK if scene.faces.cull_face == "back" else GL.GL_FRONT)
            GL.glEnable(GL.GL_CULL_FACE)
        else:
            GL.glDisable(GL.GL_CULL_FACE)
        GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
        error = GL.glGetError()
        if error != GL.GL_NO_ERROR:
            raise ValueError(f"GL refused the scene's lighting state (GL error 0x{error:04x}); "
                             "check shininess, spot exponent/cutoff and attenuation ranges")

    def _load_projection(self, positions: np.ndarray, offset: float) -> None:
        """An orthographic box around all points (and the triangles' extra corners): nothing is clipped.

        Lighting happens in eye space before projection, so the projection only has to keep every
        vertex inside the view volume; near/far come from the data because eye z can be anything.
        """
        GL = self._GL
        if len(positions):
            low = positions.min(axis=0).astype(np.float64)
            high = positions.max(axis=0).astype(np.float64)
        else:
            low = high = np.zeros(3)
        high = high.copy()
        high[:2] += offset
        margin = 0.01 * float(np.max(high - low)) + 1.0
        low, high = low - margin, high + margin
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadIdentity()
        # glOrtho's near/far are distances along −z: eye z ∈ [low_z, high_z] ⇔ near = −high_z, far = −low_z.
        GL.glOrtho(low[0], high[0], low[1], high[1], -high[2], -low[2])
        GL.glMatrixMode(GL.GL_MODELVIEW)

    def _feedback(self, mode: int, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                  floats: int) -> np.ndarray:
        """Draw the arrays in GL_FEEDBACK mode (GL_3D_COLOR) and return the raw feedback floats."""
        GL = self._GL
        from OpenGL.raw.GL.VERSION import GL_1_0 as raw  # the wrapped calls would parse records in Python

        buffer = np.zeros(floats + 16, dtype=np.float32)
        raw.glFeedbackBuffer(buffer.size, GL.GL_3D_COLOR, buffer.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        GL.glVertexPointer(3, GL.GL_FLOAT, 0, positions)
        GL.glNormalPointer(GL.GL_FLOAT, 0, normals)
        GL.glColorPointer(4, GL.GL_FLOAT, 0, colors)
        raw.glRenderMode(GL.GL_FEEDBACK)
        GL.glDrawArrays(mode, 0, len(positions))
        written = raw.glRenderMode(GL.GL_RENDER)
        if written != floats:
            raise RuntimeError(f"feedback wrote {written} floats, expected {floats} (clipped or overflowed)")
        return buffer[:floats]

    def _feedback_points(self, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray) -> np.ndarray:
        GL = self._GL
        records = self._feedback(GL.GL_POINTS, positions, normals, colors, len(positions) * _POINT_RECORD)
        records = records.reshape(len(positions), _POINT_RECORD)
        if not np.all(records[:, 0] == GL.GL_POINT_TOKEN):
            raise RuntimeError("feedback records are not all GL_POINT_TOKEN")
        return records[:, 4:8].astype(np.float64)

    def _feedback_back_triangles(self, positions: np.ndarray, normals: np.ndarray, colors: np.ndarray,
                                 offset: float, inverse_model_view: np.ndarray) -> np.ndarray:
        """positions: eye space; the corners are drawn in object space (inverse_model_view maps them there)."""
        GL = self._GL
        corners = np.repeat(positions.astype(np.float64), 3, axis=0)
        corners[1::3, 1] += offset  # V + (0, d, 0)
        corners[2::3, 0] += offset  # V + (d, 0, 0)
        corners = corners @ inverse_model_view[:3, :3].T + inverse_model_view[:3, 3]
        if np.array_equal(inverse_model_view, np.identity(4)):
            corners[0::3] = positions  # V itself, exactly as given
        records = self._feedback(GL.GL_TRIANGLES, np.ascontiguousarray(corners, dtype=np.float32),
                                 np.repeat(normals, 3, axis=0), np.repeat(colors, 3, axis=0),
                                 len(positions) * _TRIANGLE_RECORD)
        records = records.reshape(len(positions), _TRIANGLE_RECORD)
        if not (np.all(records[:, 0] == GL.GL_POLYGON_TOKEN) and np.all(records[:, 1] == 3)):
            raise RuntimeError("feedback records are not all 3-vertex GL_POLYGON_TOKEN records (clipped?)")
        vertices = records[:, 2:].reshape(len(positions), 3, _VERTEX_FLOATS)
        # V is the corner with the smallest window x + y, whichever order GL reports the corners in.
        first = np.argmin(vertices[:, :, 0] + vertices[:, :, 1], axis=1)
        return vertices[np.arange(len(positions)), first, 3:7].astype(np.float64)


_GL_FACES = {"front": 0x0404, "back": 0x0405, "front_and_back": 0x0408}  # GL_FRONT, GL_BACK, GL_FRONT_AND_BACK
_GL_COLOR_MATERIAL_MODES = {"emission": 0x1600, "ambient": 0x1200, "diffuse": 0x1201, "specular": 0x1202,
                            "ambient_and_diffuse": 0x1602}  # GL_EMISSION, GL_AMBIENT, …, GL_AMBIENT_AND_DIFFUSE


def _rgba(color: list[float]) -> np.ndarray:
    return np.asarray(color, dtype=np.float32)


def _load_material(GL: ModuleType, gl_face: int, material: Material) -> None:
    GL.glMaterialfv(gl_face, GL.GL_EMISSION, _rgba(material.emission))
    GL.glMaterialfv(gl_face, GL.GL_AMBIENT, _rgba(material.ambient))
    GL.glMaterialfv(gl_face, GL.GL_DIFFUSE, _rgba(material.diffuse))
    GL.glMaterialfv(gl_face, GL.GL_SPECULAR, _rgba(material.specular))
    GL.glMaterialf(gl_face, GL.GL_SHININESS, float(material.shininess))
