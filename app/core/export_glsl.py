"""The scene's lighting as a GLSL 330 vertex/fragment pair specialised to it, one per object (`glsl_pair`,
`glsl_pairs`, `write_glsl`; glsl_pair says why one per object): the GL 2.1 equation (§2.14.1, eqs. 2.1–2.5) per
fragment, every value a constant; `lighting-lab export PRESET --glsl DIR`.

Pure core: must not import moderngl, glfw or imgui_bundle; it writes text and runs nothing. The pair computes what
shaders/per_fragment.* compute for the scene's per-fragment picture, term for term and in the same order, with
what cannot change this scene's colour left out: the object transform folded into the constant matrices, the
normal rule (GL 2.1 §2.11.3) and ColorMaterial (§2.14.3, the vertex colour an input) as the app applies them;
tests/test_export_glsl.py compiles it for every shipped preset and compares its frame with the renderer's
(`lighting-lab render PRESET --shading per_fragment`).
"""

from __future__ import annotations

import os
import re
import textwrap
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.core.camera import fitted_size, model_matrix, normal_matrix, projection_matrix, rescale_factor, view_matrix
from app.core.files import NotARegularFile, atomic_write_bytes, kind_of
from app.core.geometry import mesh_vertex_colors, object_mesh
from app.core.lighting import TRACKED_COLORS, EyeLight, eye_space_lights, tracked_face
from app.core.model import ATTENUATION_DENOMINATOR_MIN, MESH_COLORS, MESH_FILE, OBJECTS, Camera, Material, Scene

DEFAULT_SIZE = (800, 600)  # as `lighting-lab render`: the projection's aspect ratio is width / height
VERTEX_FILE = "lighting.vert"
FRAGMENT_FILE = "lighting.frag"
VERSION_LINE = "#version 330 core"
ADDITIVE = ("emission", "global_ambient", "ambient", "diffuse", "specular")  # the terms a switch removes
GL_MODES = {"emission": "GL_EMISSION", "ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE", "specular": "GL_SPECULAR",
            "ambient_and_diffuse": "GL_AMBIENT_AND_DIFFUSE"}
GL_FACES = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}


class GlslExportError(OSError):
    """The shader pair cannot be written where it was asked for; the message says why and what to do."""


# ---- numbers ----


def glsl_float(value: float) -> str:
    """A GLSL float literal of the float32 the app uploads for `value`, in its shortest round-trip form:
    0.8, 76.8, 1.0, 1e-06."""
    text = str(np.float32(value) + np.float32(0.0))  # -0.0 as 0.0: the same picture, easier to read
    return text if any(mark in text for mark in ".e") else f"{text}.0"


def _vec3(values: Iterable[float]) -> str:
    return "vec3(" + ", ".join(glsl_float(v) for v in values) + ")"


def _mat(matrix: np.ndarray) -> str:
    """A mat3/mat4 constructor of a (k, k) matrix (numpy's rows act on column vectors), column by column."""
    size = matrix.shape[0]
    columns = [", ".join(glsl_float(v) for v in matrix[:, column]) for column in range(size)]
    indent = " " * 4
    return f"mat{size}(\n" + ",\n".join(indent + column for column in columns) + ")"


def _f32(values: Sequence[float] | np.ndarray) -> np.ndarray:
    """The float32 values the app uploads, as float64 for the arithmetic done here."""
    return np.asarray(values, dtype=np.float32).astype(np.float64)


def _comment(text: str) -> str:
    """`text` as one printable line inside a // comment (a preset's name may hold anything)."""
    return "".join(ch if ch.isprintable() else " " for ch in text)


# ---- what the scene needs ----


@dataclass(frozen=True)
class _LightPlan:
    """What one enabled light adds to this scene's colour, and which of its factors are not exactly 1."""

    slot: int  # i of GL_LIGHTi
    eye_light: EyeLight
    ambient: bool  # att_i·spot_i·a_cm*a_cli is in the sum
    diffuse: bool  # att_i·spot_i·(n⊙VP_pli) d_cm*d_cli
    specular: bool  # att_i·spot_i·f_i (n⊙ĥ_i)^s_rm s_cm*s_cli
    attenuation: str  # "none" (att_i = 1), "constant" (k_1i = k_2i = 0) or "distance"
    spot: str  # "none" (spot_i = 1), "constant" (a directional light's cone) or "cone"
    constant_attenuation: float  # att_i where attenuation is "constant"
    constant_spot: float  # spot_i where spot is "constant"

    @property
    def positional(self) -> bool:
        return bool(self.eye_light.position[3] != 0.0)


def _nonzero_product(a: Sequence[float], b: Sequence[float]) -> bool:
    """Whether the colour product a*b (RGB) can be anything but exactly 0."""
    return bool(np.any(_f32(a[:3]) * _f32(b[:3]) != 0.0))


@dataclass(frozen=True)
class _Face:
    """One material the pair lights with: its face, its glMaterial values, and the colours ColorMaterial
    replaces by the vertex colour there (§2.14.3; empty where the face's material is not tracked)."""

    name: str  # "front" (front faces, and back faces when one-sided) or "back" (two-sided back faces)
    material: Material
    tracked: tuple[str, ...]  # of "emission", "ambient", "diffuse", "specular"
    vertex_colors: tuple[tuple[float, ...], ...]  # the colours a vertex can have (a pattern's ends; _pattern_colors)

    def values(self, key: str) -> list[Sequence[float]]:
        """Every value colour `key` takes on this face: the vertex colours where it is tracked (every colour
        between two of them is their mix, so a channel that is 0 at both ends is 0 everywhere), else the
        material's."""
        return list(self.vertex_colors) if key in self.tracked else [getattr(self.material, key)]


def _any_product(faces: Sequence[_Face], key: str, other: Sequence[float]) -> bool:
    """Whether a colour product key*other can be anything but exactly 0 on some face."""
    return any(_nonzero_product(value, other) for face in faces for value in face.values(key))


def _directional_spot(eye_light: EyeLight) -> float:
    """spot_i (eq. 2.5) of a directional light with a cone: one number for every V, as lighting.glsl computes it."""
    VP = _f32(eye_light.position[:3])
    cos_angle = float(-VP @ _f32(eye_light.spot_direction))  # P_pliV·ŝ_dli
    if cos_angle < float(np.float32(eye_light.spot_cos_cutoff)):
        return 0.0
    exponent = float(np.float32(eye_light.light.spot_exponent))
    return 1.0 if exponent == 0.0 else float(max(cos_angle, 0.0) ** exponent)


def _plan_light(scene: Scene, eye_light: EyeLight, faces: list[_Face]) -> _LightPlan | None:
    """What `eye_light` adds with the scene's switches and values; None where it adds nothing anywhere."""
    light, terms = eye_light.light, scene.terms
    ambient = terms.ambient and _any_product(faces, "ambient", light.ambient)
    diffuse = terms.diffuse and _any_product(faces, "diffuse", light.diffuse)
    specular = terms.specular and _any_product(faces, "specular", light.specular)
    if not (ambient or diffuse or specular):
        return None
    positional = eye_light.position[3] != 0.0
    spot, constant_spot = "none", 1.0
    if terms.spot and eye_light.is_spot:
        if positional:
            spot = "cone"
        else:
            constant_spot = _directional_spot(eye_light)
            if constant_spot == 0.0:  # the whole object is outside the cone
                return None
            spot = "none" if constant_spot == 1.0 else "constant"
    attenuation, constant_attenuation = "none", 1.0
    if terms.attenuation and positional:
        k0, k1, k2 = (float(np.float32(k)) for k in (light.constant_attenuation, light.linear_attenuation,
                                                     light.quadratic_attenuation))
        if k1 != 0.0 or k2 != 0.0:
            attenuation = "distance"
        elif k0 != 1.0:
            attenuation = "constant"
            constant_attenuation = 1.0 / max(k0, ATTENUATION_DENOMINATOR_MIN)
    return _LightPlan(eye_light.index, eye_light, ambient, diffuse, specular, attenuation, spot,
                      constant_attenuation, constant_spot)


@dataclass(frozen=True)
class _Plan:
    """The specialisation: every choice the pair makes for the scene."""

    faces: list[_Face]  # the front, and the back when two-sided
    emission: bool  # e_cm is in the sum
    global_ambient: bool  # a_cm*a_cs
    lights: list[_LightPlan]
    local_viewer: bool  # v_bs, where a highlight needs VP_e
    separate_specular: bool  # c_es = SEPARATE_SPECULAR_COLOR, where there is a specular term
    shininess: str  # "zero" (s_rm = 0 on every face lit), "nonzero" or "mixed"
    normal_rule: str  # the scene's transform.normals: "none", "rescale_normal" or "normalize" (§2.11.3)
    rescale: float  # GL_RESCALE_NORMAL's f for the model-view (used with "rescale_normal")

    @property
    def tracks(self) -> bool:
        """Whether a face's material follows the vertex colour (ColorMaterial): the pair reads `color`."""
        return any(face.tracked for face in self.faces)

    @property
    def two_side(self) -> bool:
        return len(self.faces) == 2

    @property
    def specular(self) -> bool:
        return any(light.specular for light in self.lights)

    @property
    def reads_normal(self) -> bool:
        """Whether n is needed: a diffuse or specular term."""
        return any(light.diffuse or light.specular for light in self.lights)

    @property
    def half_vector(self) -> bool:
        """Whether n·ĥ_i is needed: a highlight with s_rm ≠ 0 on some face."""
        return self.specular and self.shininess != "zero"


def _model_view(scene: Scene) -> np.ndarray:
    """object → eye (4, 4): the view times the object's model matrix R·S, as the renderer uploads it."""
    return np.asarray(view_matrix(scene.camera) @ model_matrix(scene.transform))


def _pattern_colors(scene: Scene) -> tuple[tuple[float, ...], ...]:
    """The colours a vertex of the scene's object can have, from which every other is mixed: the pattern's one or
    two, or each distinct colour of the mesh's own ("mesh": geometry.mesh_vertex_colors, as float32 reaches the
    shader)."""
    pattern = scene.vertex_color
    if pattern.pattern == MESH_COLORS:
        colors = mesh_vertex_colors(object_mesh(scene.shape, scene.folder), pattern).astype(np.float32)
        return tuple(tuple(float(v) for v in row) for row in np.unique(colors, axis=0))
    if pattern.pattern == "single":
        return (tuple(pattern.color),)
    return (tuple(pattern.color), tuple(pattern.second_color))


def _plan(scene: Scene) -> _Plan:
    model, terms = scene.light_model, scene.terms
    colors = _pattern_colors(scene)
    mode = TRACKED_COLORS[scene.color_material.mode]
    faces = [_Face("front", scene.material.front, mode if tracked_face(scene, "front") else (), colors)]
    if model.two_side:
        faces.append(_Face("back", scene.material.back, mode if tracked_face(scene, "back") else (), colors))
    lights = [plan for plan in (_plan_light(scene, eye_light, faces) for eye_light in eye_space_lights(scene))
              if plan is not None]
    emission = terms.emission and _any_product(faces, "emission", [1.0, 1.0, 1.0])
    global_ambient = terms.global_ambient and _any_product(faces, "ambient", model.ambient)
    zero = [float(np.float32(face.material.shininess)) == 0.0 for face in faces]
    shininess = "zero" if all(zero) else "nonzero" if not any(zero) else "mixed"
    specular = any(light.specular for light in lights)
    return _Plan(faces, emission, global_ambient, lights,
                 local_viewer=specular and shininess != "zero" and model.local_viewer,
                 separate_specular=specular and model.color_control == "separate_specular_color",
                 shininess=shininess, normal_rule=scene.transform.normals,
                 rescale=rescale_factor(_model_view(scene)))


# ---- the header both files share ----


def _header(scene: Scene, plan: _Plan, size: tuple[int, int], stage: str, which: str = "") -> list[str]:
    name = _comment(scene.name or "untitled")
    width, height = size
    camera = scene.camera
    off = [term for term in (*ADDITIVE, "attenuation", "spot") if not getattr(scene.terms, term)]
    lines = [
        VERSION_LINE,
        f"// Lighting Lab scene \"{name}\"{which}: {stage} of its lighting per fragment",
        "// (the GL 2.1 lighting equation, §2.14.1, eqs. 2.1–2.5, evaluated at every pixel).",
        "// Written by `lighting-lab export PRESET --glsl DIR` (app/core/export_glsl.py); the pair draws what",
        f"// `lighting-lab render PRESET --shading per_fragment --size {width}x{height}` draws.",
        "// Specialised to this scene: every material, light and light-model value is a constant; disabled lights,",
        "// switched-off terms and terms whose colour product is 0 are left out, and so are att_i and spot_i where",
        "// they are exactly 1 (a directional light, k = (1, 0, 0), no cone).",
        *([_SEVERAL_WORDS] if which else []),
    ]
    if off:
        lines.append(f"// The app's term switches are honoured as its render honours them; off here: {', '.join(off)}.")
    else:
        lines.append("// The app's term switches are honoured as its render honours them; all are on here.")
    lines += [
        f"// The camera is folded in: {_camera_words(camera, size)}; {_model_words(scene)}",
        "// Lights are in eye space for this camera (a world-space light as glLight after gluLookAt keeps it, an",
        "// eye-space one as given): export again for another view.",
        f"// Normals: {_NORMAL_RULE_WORDS[plan.normal_rule]}",
        f"// Interface: in vec3 position, normal (object space, {_mesh_words(scene)})"
        + (f"; in vec4 color, each vertex's current colour glColor (geometry.vertex_colors), which ColorMaterial "
           f"tracks: {_color_material_words(scene, plan)}" if plan.tracks else "")
        + "; no uniforms.",
        f"// Draw with the depth test on, {_faces_words(scene)}; no gamma step (the lit colour as it is).",
    ]
    return lines


_NORMAL_RULE_WORDS = {
    "normalize": "GL_NORMALIZE (GL 2.1 §2.11.3): n = (M⁻¹)ᵀn made unit at every pixel.",
    "rescale_normal": "GL_RESCALE_NORMAL (GL 2.1 §2.11.3): n = f·(M⁻¹)ᵀn, f = 1/√(m31² + m32² + m33²) of M⁻¹ (unit "
                      "under a uniform scale), GL_NORMALIZE off; per pixel, the interpolated direction made unit at "
                      "the interpolated length ‖(M⁻¹)ᵀn‖, as the app draws it.",
    "none": "neither GL_NORMALIZE nor GL_RESCALE_NORMAL (GL's initial state, GL 2.1 §2.11.3): n = (M⁻¹)ᵀn as "
            "transformed, its length scaling every n·VP and n·ĥ; per pixel, the interpolated direction made unit at "
            "the interpolated length ‖(M⁻¹)ᵀn‖, as the app draws it.",
}


def _aspect(scene: Scene, size: tuple[int, int]) -> float:
    """gluPerspective's aspect ratio for a picture of `size`: the scene's viewport's shape where it has one (render
    draws such a scene at that shape, centred: camera.fitted_size), else the picture's."""
    width, height = fitted_size(size, scene.camera.viewport)
    return width / max(height, 1)


def _camera_words(camera: Camera, size: tuple[int, int]) -> str:
    """The view and the projection folded into the vertex shader, as a program's calls."""
    if camera.view_matrix is not None:
        view = "the scene's view matrix (glLoadMatrix)"
    else:
        eye, target, up = (", ".join(f"{v:g}" for v in vector) for vector in (camera.eye, camera.target, camera.up))
        view = f"gluLookAt(eye ({eye}), target ({target}), up ({up}))"
    if camera.projection == "matrix":
        projection = "the scene's projection matrix (glLoadMatrix on GL_PROJECTION)"
    elif camera.projection == "perspective":
        width, height = fitted_size(size, camera.viewport)
        projection = f"gluPerspective({camera.fov_y_deg:g}, {width}/{height}, {camera.near:g}, {camera.far:g})"
    else:
        numbers = ", ".join(f"{getattr(camera, key):g}" for key in ("left", "right", "bottom", "top", "near", "far"))
        projection = f"gl{camera.projection.capitalize()}({numbers})"
    return f"{view} and\n// {projection}"


def _mesh_words(scene: Scene) -> str:
    """What the object's mesh is: the attributes the vertex shader reads come from it."""
    shape = scene.shape
    if shape.kind in OBJECTS:
        return "the app's mesh: app/core/geometry.py"
    if shape.kind == MESH_FILE:
        return f"the mesh file {_comment(shape.path)}" + (f"'s {_comment(shape.part)} part" if shape.part else "")
    return f"the mesh {shape.kind} sends: app/core/gl_shapes.py"


def _model_words(scene: Scene) -> str:
    """The object's model matrix, in GL calls."""
    transform = scene.transform
    if transform.is_identity:
        return "the object's model matrix is the identity."
    calls = [f"gl{'MultMatrix' if step.call == 'matrix' else step.call.capitalize()}("
             + ", ".join(f"{v:g}" for v in step.values) + ")" for step in transform.steps]
    if transform.rotation_deg != 0.0:
        axis = ", ".join(f"{v:g}" for v in transform.rotation_axis)
        calls.append(f"glRotate({transform.rotation_deg:g}, {axis})")
    if transform.scale != [1.0, 1.0, 1.0]:
        calls.append(f"glScale({', '.join(f'{v:g}' for v in transform.scale)})")
    product = "View·steps·R·S" if transform.steps else "View·R·S"
    return f"so is the object's model matrix, {' then '.join(calls)} after the view (M = {product})."


def _color_material_words(scene: Scene, plan: _Plan) -> str:
    """glColorMaterial's face and mode, and which material(s) of this pair follow the colour."""
    color_material = scene.color_material
    tracked = [face.name for face in plan.faces if face.tracked]
    materials = " and ".join(f"{name}_material" for name in tracked)
    return (f"glColorMaterial({GL_FACES[color_material.face]}, {GL_MODES[color_material.mode]}) with "
            f"GL_COLOR_MATERIAL on (GL 2.1 §2.14.3): {materials} take it for "
            f"{', '.join(_SYMBOLS[key] for key in TRACKED_COLORS[color_material.mode])}")


_SYMBOLS = {"emission": "e_cm", "ambient": "a_cm", "diffuse": "d_cm (and the lit alpha A)", "specular": "s_cm"}


def _faces_words(scene: Scene) -> str:
    """glFrontFace and culling as the scene has them: pipeline state the draw call sets, not the shaders."""
    faces = scene.faces
    front = f"glFrontFace(GL_{faces.front_face.upper()})"
    if faces.cull_face == "none":
        return f"no culling, {front} (gl_FrontFacing: {faces.front_face.upper()} windings are front)"
    return (f"glEnable(GL_CULL_FACE), glCullFace(GL_{faces.cull_face.upper()}), {front} (gl_FrontFacing: "
            f"{faces.front_face.upper()} windings are front)")


# ---- the vertex shader ----


def _vertex_source(scene: Scene, plan: _Plan, size: tuple[int, int], which: str) -> str:
    model_view = _model_view(scene)
    projection = projection_matrix(scene.camera, _aspect(scene, size))
    length = plan.reads_normal and plan.normal_rule != "normalize"
    lines = _header(scene, plan, size, "the vertex shader", which)
    lines += [
        "",
        ("// object → eye: the view matrix, as the renderer uploads it" if scene.transform.is_identity else
         "// object → eye: the view matrix times the model matrix R·S, as the renderer uploads it"
         if not scene.transform.steps else
         "// object → eye: the view matrix times the model matrix steps·R·S, as the renderer uploads it"),
        f"const mat4 model_view = {_mat(model_view)};",
        "// (M⁻¹)ᵀ, the inverse transpose of model_view's 3×3, for normals (GL 2.1 §2.11.3)",
        f"const mat3 normal_matrix = {_mat(normal_matrix(model_view))};",
        "// eye → clip",
        f"const mat4 projection = {_mat(projection)};",
        "",
        "in vec3 position;  // object space",
        "in vec3 normal;    // object space, unit" + ("" if plan.reads_normal else
                                                     "; unread here (no diffuse or specular term): inactive"),
    ]
    if plan.tracks:
        lines.append("in vec4 color;     // glColor, the vertex's current colour, which ColorMaterial tracks")
    lines += [
        "",
        "out vec3 position_eye;  // V, eye space",
        "out vec3 normal_eye;    // (M⁻¹)ᵀn, eye space: its direction is renormalised per fragment",
    ]
    if length:
        lines.append("out float normal_length;  // ‖(M⁻¹)ᵀn‖, interpolated: the length the normal rule starts from")
    if plan.tracks:
        lines.append("out vec4 vertex_color;  // glColor, interpolated")
    lines += [
        "",
        "void main() {",
        "    vec4 V = model_view * vec4(position, 1.0);  // V, eye space",
        "    position_eye = V.xyz;",
        "    normal_eye = normal_matrix * normal;",
        *(["    normal_length = length(normal_eye);"] if length else []),
        *(["    vertex_color = color;"] if plan.tracks else []),
        "    gl_Position = projection * V;",
        "}",
    ]
    return "\n".join(lines) + "\n"


# ---- the fragment shader ----


def _material_lines(plan: _Plan) -> list[str]:
    """The Material struct with the members this scene reads, and one constant of it per face lit."""
    members: list[tuple[str, str, str, str]] = []  # (type, name, symbol, GL name or meaning)
    if plan.emission:
        members.append(("vec3", "emission", "e_cm", "GL_EMISSION"))
    if plan.global_ambient or any(light.ambient for light in plan.lights):
        members.append(("vec3", "ambient", "a_cm", "GL_AMBIENT"))
    if any(light.diffuse for light in plan.lights):
        members.append(("vec3", "diffuse", "d_cm", "GL_DIFFUSE"))
    if plan.specular:
        members.append(("vec3", "specular", "s_cm", "GL_SPECULAR"))
        if plan.shininess != "zero":
            members.append(("float", "shininess", "s_rm", "GL_SHININESS, the specular exponent"))
    members.append(("float", "alpha", "A", "d_cm's alpha clamped to [0, 1]: the lit alpha"))
    width = max(len(f"{kind} {name};") for kind, name, _, _ in members)
    lines = ["// ---- the material (glMaterial; GL 2.1 Table 2.10), only what this scene reads ----",
             "struct Material {"]
    lines += [f"    {f'{kind} {name};':<{width}}  // {symbol}, {meaning}" for kind, name, symbol, meaning in members]
    lines.append("};")
    for face in plan.faces:
        material = face.material
        values = []
        for kind, name, _, _ in members:
            if name == "alpha":
                values.append(glsl_float(min(max(float(np.float32(material.diffuse[3])), 0.0), 1.0)))
            elif kind == "float":
                values.append(glsl_float(getattr(material, name)))
            else:
                values.append(_vec3(getattr(material, name)[:3]))
        gl_face = "GL_FRONT" if face.name == "front" else "GL_BACK, two-sided lighting's back faces"
        if face.tracked:
            gl_face += "; ColorMaterial replaces " + ", ".join(_SYMBOLS[key] for key in face.tracked) + " below"
        lines.append(f"const Material {face.name}_material = Material(  // {gl_face}")
        lines += [f"    {value}{',' if i < len(values) - 1 else ''}  // {members[i][2]}"
                  for i, value in enumerate(values)]
        lines.append(");")
    if plan.tracks:
        mode = next(face.tracked for face in plan.faces if face.tracked)
        present = {name for _, name, _, _ in members}
        lines += ["",
                  "// ColorMaterial (GL 2.1 §2.14.3): `material` with the tracked colour(s) replaced by the vertex's "
                  "current colour",
                  "Material tracked_material(Material material, vec4 color) {"]
        for key in mode:
            if key in present:
                lines.append(f"    material.{key} = color.rgb;  // {_SYMBOLS[key].split(' ')[0]}")
            if key == "diffuse":
                lines.append("    material.alpha = clamp(color.a, 0.0, 1.0);  // A, d_cm's alpha: the lit alpha")
        lines += ["    return material;", "}"]
    return lines


def _light_constant_lines(scene: Scene, plan: _Plan) -> list[str]:
    lines: list[str] = []
    if plan.reads_normal and plan.normal_rule == "rescale_normal":
        lines += ["", "// ---- the normal rule (glEnable(GL_RESCALE_NORMAL), GL 2.1 §2.11.3) ----",
                  f"const float rescale_f = {glsl_float(plan.rescale)};  // f = 1/√(m31² + m32² + m33²), "
                  "m_3j the third row of model_view's M⁻¹"]
    if plan.global_ambient:
        lines += ["", "// ---- the light model (glLightModel) ----",
                  f"const vec3 a_cs = {_vec3(scene.light_model.ambient[:3])};  // a_cs, GL_LIGHT_MODEL_AMBIENT"]
    for light in plan.lights:
        i, eye_light = light.slot, light.eye_light
        source = eye_light.light
        space = "world space, here in eye space for this camera" if source.space == "world" else "eye space"
        lines += ["", f"// ---- light {i} (GL_LIGHT{i}): {source.kind}, given in {space} ----"]
        if light.positional:
            lines.append(f"const vec3 P_pl{i} = {_vec3(eye_light.position[:3])};  "
                         f"// P_pl{i}, eye space: GL_POSITION's xyz/w")
        else:
            lines.append(f"const vec3 VP_pl{i} = {_vec3(eye_light.position[:3])};  "
                         f"// VP_pl{i}: GL_POSITION's xyz, unit, eye space (w = 0: the same at every V)")
        if light.ambient:
            lines.append(f"const vec3 a_cl{i} = {_vec3(source.ambient[:3])};  // a_cl{i}, GL_AMBIENT")
        if light.diffuse:
            lines.append(f"const vec3 d_cl{i} = {_vec3(source.diffuse[:3])};  // d_cl{i}, GL_DIFFUSE")
        if light.specular:
            lines.append(f"const vec3 s_cl{i} = {_vec3(source.specular[:3])};  // s_cl{i}, GL_SPECULAR")
        if light.attenuation == "distance":
            for k, attribute, gl_name in ((0, "constant_attenuation", "GL_CONSTANT_ATTENUATION"),
                                          (1, "linear_attenuation", "GL_LINEAR_ATTENUATION"),
                                          (2, "quadratic_attenuation", "GL_QUADRATIC_ATTENUATION")):
                value = getattr(source, attribute)
                if k == 0 or value != 0.0:
                    lines.append(f"const float k_{k}{i} = {glsl_float(value)};  // k_{k}{i}, {gl_name}")
        elif light.attenuation == "constant":
            lines.append(f"const float att_{i} = {glsl_float(light.constant_attenuation)};  "
                         f"// att_{i} = 1/k_0{i} (eq. 2.4): k_1{i} = k_2{i} = 0, the same at every V")
        if light.spot == "cone":
            lines += [f"const vec3 s_dl{i} = {_vec3(eye_light.spot_direction)};  "
                      f"// ŝ_dl{i}: GL_SPOT_DIRECTION, unit, eye space",
                      f"const float cos_c_rl{i} = {glsl_float(eye_light.spot_cos_cutoff)};  "
                      f"// cos(c_rl{i}), GL_SPOT_CUTOFF {source.spot_cutoff:g}° as a cosine"]
            if source.spot_exponent != 0.0:
                lines.append(f"const float s_rl{i} = {glsl_float(source.spot_exponent)};  "
                             f"// s_rl{i}, GL_SPOT_EXPONENT")
        elif light.spot == "constant":
            lines.append(f"const float spot_{i} = {glsl_float(light.constant_spot)};  // spot_{i} = "
                         f"(P_pl{i}V⊙ŝ_dl{i})^s_rl{i} (eq. 2.5), cone {source.spot_cutoff:g}°, exponent "
                         f"{source.spot_exponent:g}: directional, the same at every V")
        if not light.positional and plan.half_vector and light.specular and not plan.local_viewer:
            half = _f32(eye_light.position[:3]) + np.array([0.0, 0.0, 1.0])
            length = float(np.sqrt(half @ half))
            unit = half / length if length > 0.0 else half * 0.0
            note = "" if length > 0.0 else "; h_i = 0 (the light shines at the viewer): taken as 0, no highlight"
            lines.append(f"const vec3 h_hat_{i} = {_vec3(unit)};  // ĥ_{i} = normalize(VP_pl{i} + (0, 0, 1)) "
                         f"(eq. 2.3): infinite viewer, the same at every V{note}")
    return lines


def _light_block(plan: _Plan, light: _LightPlan) -> list[str]:
    """The body of the sum for one light: its terms added to ambient_and_diffuse and specular."""
    i, source = light.slot, light.eye_light.light
    body: list[str] = []
    needs_vp = light.diffuse or light.specular or light.spot == "cone"
    vp = "VP"
    if light.positional and (needs_vp or light.attenuation == "distance"):
        body += [f"vec3 to_light = P_pl{i} - V;  // from V to P_pl{i}, eye space",
                 "float squared = dot(to_light, to_light);",
                 f"float inverse = squared > 0.0 ? inversesqrt(squared) : 0.0;  // 1/‖VP_pl{i}‖, 0 at the light"]
        if needs_vp:
            body.append(f"vec3 VP = to_light * inverse;  // VP_pl{i}, unit, eye space")
        if light.attenuation == "distance":
            body.append(f"float distance = squared * inverse;  // ‖VP_pl{i}‖")
    elif not light.positional:
        vp = f"VP_pl{i}"
    factors: list[str] = []
    if light.attenuation == "distance":
        k1, k2 = source.linear_attenuation != 0.0, source.quadratic_attenuation != 0.0
        denominator = " + ".join([f"k_0{i}", *([f"k_1{i} * distance"] if k1 else []),
                                  *([f"k_2{i} * distance * distance"] if k2 else [])])
        if float(np.float32(source.constant_attenuation)) < ATTENUATION_DENOMINATOR_MIN:  # never 1/0
            denominator = f"max({denominator}, {glsl_float(ATTENUATION_DENOMINATOR_MIN)})"
        body.append(f"float att = 1.0 / ({denominator});  // att_{i} (eq. 2.4)")
        factors.append("att")
    elif light.attenuation == "constant":
        factors.append(f"att_{i}")
    if light.spot == "cone":
        body.append(f"float cos_angle = dot(-{vp}, s_dl{i});  // P_pl{i}V·ŝ_dl{i}, unclamped for the cone test")
        inside = (f"pow(max(cos_angle, 0.0), s_rl{i})" if source.spot_exponent != 0.0 else "1.0")
        body.append(f"float spot = cos_angle < cos_c_rl{i} ? 0.0 : {inside};  // spot_{i} (eq. 2.5)"
                    + ("" if source.spot_exponent != 0.0 else f": s_rl{i} = 0, 1 inside the cone"))
        factors.append("spot")
    elif light.spot == "constant":
        factors.append(f"spot_{i}")
    scale = ""
    if len(factors) == 2:
        body.append(f"float scale = {factors[0]} * {factors[1]};  "
                    "// att_i·spot_i scales all three terms, the per-light ambient included")
        scale = "scale * "
    elif factors:
        scale = f"{factors[0]} * "
    symbols = "·".join(f"{name}_{i}" for name in ("att", "spot")
                       if (name == "att" and light.attenuation != "none") or (name == "spot" and light.spot != "none"))
    symbols = f"{symbols}·" if symbols else ""
    if light.ambient:
        ambient = f"{scale}(material.ambient * a_cl{i})" if scale else f"material.ambient * a_cl{i}"
        body.append(f"ambient_and_diffuse += {ambient};  // {symbols}a_cm*a_cl{i}")
    if light.diffuse or light.specular:
        body.append(f"float n_dot_vp = dot(n, {vp});  // n·VP_pl{i}, unclamped: f_{i} needs its sign")
    if light.diffuse:
        body.append(f"ambient_and_diffuse += {scale}max(n_dot_vp, 0.0) * (material.diffuse * d_cl{i});  "
                    f"// {symbols}(n⊙VP_pl{i}) d_cm*d_cl{i}")
    if light.specular:
        body.append(f"float f = n_dot_vp > 0.0 ? 1.0 : 0.0;  // f_{i} (eq. 2.2): the light in front of the surface")
        if plan.shininess == "zero":
            highlight, note = "f", f"f_{i} (n⊙ĥ_{i})^s_rm = f_{i}: s_rm = 0, and 0⁰ = 1"
        else:
            if plan.local_viewer or light.positional:
                body.append(f"float n_dot_h = dot(n, safe_normalize({vp} + toward_eye));  // n·ĥ_{i} (eq. 2.3)")
            else:
                body.append(f"float n_dot_h = dot(n, h_hat_{i});  // n·ĥ_{i} (eq. 2.3)")
            power = "f * pow(max(n_dot_h, 0.0), material.shininess)"
            if plan.shininess == "mixed":
                body.append(f"float highlight = material.shininess == 0.0 ? f : {power};  "
                            f"// f_{i} (n⊙ĥ_{i})^s_rm; f_{i} where s_rm = 0 (0⁰ = 1)")
            else:
                body.append(f"float highlight = {power};  // f_{i} (n⊙ĥ_{i})^s_rm")
            highlight, note = "highlight", f"f_{i} (n⊙ĥ_{i})^s_rm"
        body.append(f"specular += {scale}{highlight} * (material.specular * s_cl{i});  "
                    f"// {symbols}{note} s_cm*s_cl{i}")
    kind = source.kind
    return [f"    {{  // light {i}: {kind}", *(f"        {line}" for line in body), "    }"]


def _fragment_source(scene: Scene, plan: _Plan, size: tuple[int, int], which: str) -> str:
    body: list[str] = []
    unlit = []
    if plan.emission:
        unlit.append(("material.emission", "e_cm"))
    if plan.global_ambient:
        unlit.append(("material.ambient * a_cs", "a_cm*a_cs"))
    if unlit:
        body.append(f"    vec3 unlit = {unlit[0][0]};  // {unlit[0][1]}: the scene colour, never attenuated")
        body += [f"    unlit += {expression};  // {symbol}" for expression, symbol in unlit[1:]]
    sums = []
    if any(light.ambient or light.diffuse for light in plan.lights):
        body.append("    vec3 ambient_and_diffuse = vec3(0.0);")
        sums.append("ambient_and_diffuse")
    if plan.specular:
        body.append("    vec3 specular = vec3(0.0);")
    if plan.local_viewer:
        body.append("    vec3 toward_eye = safe_normalize(-V);  // VP_e (eq. 2.3): the local viewer, at the eye")
    elif plan.half_vector and any(light.positional and light.specular for light in plan.lights):
        body.append("    const vec3 toward_eye = vec3(0.0, 0.0, 1.0);  // VP_e (eq. 2.3): the viewer at (0, 0, ∞)")
    for light in plan.lights:
        body += _light_block(plan, light)
    primary_terms = (["unlit"] if unlit else []) + sums
    if plan.separate_specular:
        primary = " + ".join(primary_terms) or "vec3(0.0)"
        body += [f"    vec3 primary = clamp({primary}, 0.0, 1.0);  // c_pri, clamped (§2.14.6)",
                 "    vec3 secondary = clamp(specular, 0.0, 1.0);  // c_sec, separate specular colour, clamped "
                 "(§2.14.6)",
                 "    return vec4(clamp(primary + secondary, 0.0, 1.0), material.alpha);  "
                 "// colour sum (§3.9), alpha A from c_pri"]
    else:
        total = " + ".join(primary_terms + (["specular"] if plan.specular else [])) or "vec3(0.0)"
        body += [f"    vec3 primary = clamp({total}, 0.0, 1.0);  // c_pri, clamped (§2.14.6)",
                 "    return vec4(primary, material.alpha);  // colour sum (§3.9): c_sec = 0, so c = c_pri"]
    text = "\n".join(line.split("//", 1)[0] for line in body)  # the code, without its comments
    uses_v = re.search(r"\bV\b", text) is not None
    uses_n = re.search(r"\bn\b", text) is not None
    parameters = ", ".join([*(["vec3 V"] if uses_v else []), *(["vec3 n"] if uses_n else []),
                            "Material material"])
    arguments_front = ", ".join([*(["position_eye"] if uses_v else []), *(["n"] if uses_n else [])])
    arguments_back = ", ".join([*(["position_eye"] if uses_v else []), *(["-n"] if uses_n else [])])
    needs_normalize = uses_n or "safe_normalize" in text

    lines = _header(scene, plan, size, "the fragment shader", which)
    lines += ["//",
              "//   c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ a_cm*a_cli + (n⊙VP_pli) d_cm*d_cli "
              "+ f_i (n⊙ĥ_i)^s_rm s_cm*s_cli ]",
              "//",
              f"// Here: {_summary(plan)}.",
              "// As shaders/lighting.glsl, where GL leaves a result undefined: a zero vector's unit vector is 0",
              "// (h_i = 0, V at a light), 0⁰ = 1 (s_rm = 0: the highlight is f_i), and att_i's denominator is at",
              "// least 1e-06.",
              ""]
    if uses_v:
        lines.append("in vec3 position_eye;  // V, eye space, interpolated")
    if uses_n:
        lines.append("in vec3 normal_eye;    // (M⁻¹)ᵀn, eye space, interpolated (its direction renormalised below)")
        if plan.normal_rule != "normalize":
            lines.append("in float normal_length;  // ‖(M⁻¹)ᵀn‖, interpolated")
    if plan.tracks:
        lines.append("in vec4 vertex_color;  // glColor, interpolated")
    lines += ["", "out vec4 frag_color;", ""]
    lines += _material_lines(plan)
    lines += _light_constant_lines(scene, plan)
    if needs_normalize:
        lines += ["",
                  "// v / |v|, or 0 where v = 0 (GLSL's normalize is undefined there)",
                  "vec3 safe_normalize(vec3 v) {",
                  "    float squared = dot(v, v);",
                  "    return squared > 0.0 ? v * inversesqrt(squared) : vec3(0.0);",
                  "}"]
    lines += ["",
              f"// The lit colour c{_at(uses_v, uses_n, plan.normal_rule == 'normalize')} with `material` "
              "(GL 2.1 §2.14.1):",
              "// c_pri and c_sec clamped (§2.14.6), then their sum clamped (§3.9).",
              f"vec4 lit_color({parameters}) {{", *body, "}", "",
              "void main() {"]
    if uses_n:
        lines.append(_NORMAL_LINES[plan.normal_rule])
    front_material, back_material = (f"tracked_material({face.name}_material, vertex_color)" if face.tracked
                                     else f"{face.name}_material" for face in (*plan.faces, plan.faces[0])[:2])
    if plan.two_side:
        lines += ["    // t_bs: front faces take the front material and n, back faces the back material and −n",
                  f"    frag_color = gl_FrontFacing ? lit_color({arguments_front + ', ' if arguments_front else ''}"
                  f"{front_material})",
                  f"                                : lit_color({arguments_back + ', ' if arguments_back else ''}"
                  f"{back_material});"]
    else:
        lines.append(f"    frag_color = lit_color({arguments_front + ', ' if arguments_front else ''}{front_material});"
                     "  // one-sided (t_bs false): the front material and n on both faces")
    lines.append("}")
    return "\n".join(lines) + "\n"


_NORMAL_LINES = {
    "normalize": "    vec3 n = safe_normalize(normal_eye);  // n, unit, eye space (0 where it vanishes): GL_NORMALIZE",
    "rescale_normal": "    vec3 n = safe_normalize(normal_eye) * normal_length * rescale_f;  // n = f·(M⁻¹)ᵀn, eye "
                      "space: GL_RESCALE_NORMAL, the direction renormalised at its interpolated length",
    "none": "    vec3 n = safe_normalize(normal_eye) * normal_length;  // n = (M⁻¹)ᵀn, eye space, not made unit "
            "(neither GL_NORMALIZE nor GL_RESCALE_NORMAL): the direction renormalised at its interpolated length",
}


def _at(uses_v: bool, uses_n: bool, unit: bool = True) -> str:
    """Where lit_color evaluates c, in words, from what it reads."""
    normal = "unit normal n" if unit else "normal n (not unit: the normal rule's)"
    if uses_v and uses_n:
        return f" at V with {normal} (eye space)"
    if uses_v:
        return " at V (eye space)"
    if uses_n:
        return f" for the {normal} (eye space)"
    return " (the same at every fragment)"


def _summary(plan: _Plan) -> str:
    """The terms and flags of the specialised sum, in words."""
    parts = [*(["e_cm"] if plan.emission else []), *(["a_cm*a_cs"] if plan.global_ambient else [])]
    for light in plan.lights:
        terms = [name for name, on in (("ambient", light.ambient), ("diffuse", light.diffuse),
                                       ("specular", light.specular)) if on]
        parts.append(f"light {light.slot} ({'/'.join(terms)})")
    flags = [("local viewer" if plan.local_viewer else "infinite viewer") if plan.half_vector else "",
             "two-sided" if plan.two_side else "one-sided",
             "separate specular colour" if plan.separate_specular else "single colour"]
    return (", ".join(parts) or "nothing lights the object") + "; " + ", ".join(flag for flag in flags if flag)


# ---- the pair ----


MAX_LINE = 120  # longer lines put their comment on a line of its own above the code, or wrap


def _laid_out(source: str) -> str:
    """`source` with every line longer than MAX_LINE made shorter: a comment-only line wrapped, a trailing
    comment moved to a line of its own above its code (same indentation)."""
    lines: list[str] = []
    for line in source.splitlines():
        if len(line) <= MAX_LINE:
            lines.append(line)
            continue
        indent = line[:len(line) - len(line.lstrip())]
        if line.lstrip().startswith("//"):
            lines += textwrap.wrap(line.lstrip()[2:].strip(), MAX_LINE - len(indent) - 3,
                                   initial_indent=f"{indent}// ", subsequent_indent=f"{indent}// ",
                                   break_on_hyphens=False)
            continue
        code, mark, comment = line.partition("  // ")
        if not mark:
            lines.append(line)
            continue
        lines += textwrap.wrap(comment, MAX_LINE - len(indent) - 3, initial_indent=f"{indent}// ",
                               subsequent_indent=f"{indent}// ", break_on_hyphens=False)
        lines.append(code)
    return "\n".join(lines) + "\n"


_SEVERAL_WORDS = ("// One pair per object: draw the scene's objects in order, each with its own pair and mesh, into "
                  "one framebuffer with the depth test on.")


def glsl_pair(scene: Scene, size: tuple[int, int] = DEFAULT_SIZE, index: int = 0) -> tuple[str, str]:
    """The per-fragment lighting of object `index` of the scene as (vertex, fragment) GLSL 330 core sources
    specialised to it.

    The vertex shader reads `in vec3 position; in vec3 normal;` (object space: the object's mesh,
    geometry.object_mesh) and has the camera and the object's model matrix folded in (model-view = view · steps ·
    R · S, and the projection for `size` (width, height), as the renderer draws a target of that size); the
    fragment shader holds every lighting value as a constant, with the eye-space light positions of this camera.
    No uniforms. Each text starts with `#version 330 core` and ends with a newline. The normal rule and
    ColorMaterial are applied as the app's per-fragment shader applies them, and where ColorMaterial tracks a
    colour the vertex shader also reads `in vec4 color;` (geometry.vertex_colors). An object drawn unlit gets a
    pair that passes its vertex colours on (_unlit_pair). glFrontFace and culling are the draw call's: the header
    says how.

    A scene of several objects gets a pair per object (glsl_pairs), not one pair for all: each object has its own
    material, ColorMaterial, normal rule, faces and lighting switch, and its pair is specialised to them exactly as
    a scene of one object's is (every value a constant, nothing left out that the object needs, nothing for the
    caller to set), so each pair is the pair the one-object tests check. One shared pair would need the material
    and the model-view as uniforms (or a constant table and an index), the terms of every object at once, and
    branches for the normal rules, ColorMaterial and the unlit objects. The cost is repetition: teapots.c's 24
    teapots are 24 pairs that differ in their material and model-view constants only.
    """
    several = len(scene.objects) > 1
    alone = scene.solo(index) if several else scene
    which = f", objects[{index}] of {len(scene.objects)}" if several else ""
    if alone.objects[0].name and several:
        which += f" (\"{_comment(alone.objects[0].name)}\")"
    if not alone.objects[0].lighting:
        return _unlit_pair(alone, size, which)
    plan = _plan(alone)
    return _laid_out(_vertex_source(alone, plan, size, which)), _laid_out(_fragment_source(alone, plan, size, which))


def glsl_pairs(scene: Scene, size: tuple[int, int] = DEFAULT_SIZE) -> list[tuple[str, str, str]]:
    """(file stem, vertex source, fragment source) of every pair the scene needs, in drawing order: "lighting" for a
    scene of one object (lighting.vert, lighting.frag), "object0", "object1", … for each object of several."""
    if len(scene.objects) == 1:
        return [(VERTEX_FILE.removesuffix(".vert"), *glsl_pair(scene, size))]
    return [(f"object{index}", *glsl_pair(scene, size, index)) for index in range(len(scene.objects))]


def _unlit_pair(scene: Scene, size: tuple[int, int], which: str) -> tuple[str, str]:
    """The pair of an object drawn with GL_LIGHTING off (the one object of `scene`): each vertex has its current
    colour, clamped to [0, 1], interpolated across the primitive (GL 2.1 §2.14, §2.14.6)."""
    width, height = size
    name = _comment(scene.name or "untitled")
    model_view = _model_view(scene)
    projection = projection_matrix(scene.camera, _aspect(scene, size))
    header = [
        VERSION_LINE,
        f"// Lighting Lab scene \"{name}\"{which}: {{stage}} of an object drawn unlit (GL_LIGHTING off): each",
        "// vertex has its current colour glColor, clamped to [0, 1] (GL 2.1 §2.14.6), interpolated across the",
        "// primitive. Written by `lighting-lab export PRESET --glsl DIR` (app/core/export_glsl.py); the pair draws",
        f"// what `lighting-lab render PRESET --shading per_fragment --size {width}x{height}` draws of it.",
        *([_SEVERAL_WORDS] if which else []),
        f"// The camera is folded in: {_camera_words(scene.camera, size)}; {_model_words(scene)}",
        f"// Interface: in vec3 position (object space, {_mesh_words(scene)}); in vec4 color, each vertex's",
        "// current colour (geometry.vertex_colors); no uniforms.",
        f"// Draw with the depth test on, {_faces_words(scene)}"
        + ("; as GL_LINES (the mesh's segments)" if scene.shape.is_wire else "") + ".",
    ]
    vertex = [
        *(line.replace("{stage}", "the vertex shader") for line in header),
        "",
        "// object → eye: the view matrix times the object's model matrix, as the renderer uploads it",
        f"const mat4 model_view = {_mat(model_view)};",
        "// eye → clip",
        f"const mat4 projection = {_mat(projection)};",
        "",
        "in vec3 position;  // object space",
        "in vec4 color;     // glColor, the vertex's current colour, any real",
        "",
        "out vec4 vertex_color;  // clamped, interpolated",
        "",
        "void main() {",
        "    vertex_color = clamp(color, 0.0, 1.0);",
        "    gl_Position = projection * model_view * vec4(position, 1.0);  // as the renderer's unlit.vert",
        "}",
    ]
    fragment = [
        *(line.replace("{stage}", "the fragment shader") for line in header),
        "",
        "in vec4 vertex_color;  // glColor, clamped and interpolated",
        "",
        "out vec4 frag_color;",
        "",
        "void main() {",
        "    frag_color = vertex_color;",
        "}",
    ]
    return _laid_out("\n".join(vertex) + "\n"), _laid_out("\n".join(fragment) + "\n")


def write_glsl(scene: Scene, folder: str | os.PathLike[str], size: tuple[int, int] = DEFAULT_SIZE) -> list[Path]:
    """Write glsl_pairs(scene, size) into `folder`: `lighting.vert` and `lighting.frag` for a scene of one object,
    `objectI.vert` and `objectI.frag` for each object I of several; returns their paths, in drawing order.

    The folder is created if it is missing. Each file is replaced atomically (a temporary file renamed over it:
    never half-written), and every target is checked before any is written, so a target that cannot be
    replaced leaves all the files as they were. Raises GlslExportError, with a one-line message that says what to
    do, where the folder or a file cannot be written.
    """
    pairs = glsl_pairs(scene, size)
    names = (f"{pairs[0][0]}.vert and {pairs[0][0]}.frag" if len(pairs) == 1 else
             f"the {len(pairs)} pairs {pairs[0][0]}.vert … {pairs[-1][0]}.frag")
    directory = Path(folder)
    try:
        kind = kind_of(os.stat(directory).st_mode)
    except FileNotFoundError:
        kind = "missing"
    except OSError as error:
        raise GlslExportError(f"cannot use '{directory}' for the GLSL pair: {error.strerror or error}; "
                              "give a folder you can write to") from error
    if kind is None:
        raise GlslExportError(f"'{directory}' is a file, not a folder; give a folder for {names}")
    if kind == "missing":
        try:
            directory.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise GlslExportError(f"cannot create the folder '{directory}' for the GLSL pair: "
                                  f"{error.strerror or error}; give a folder you can write to") from error
    elif kind != "a folder":
        raise GlslExportError(f"'{directory}' is {kind}, not a folder; give a folder for {names}")
    outputs = [(directory / f"{stem}{suffix}", text) for stem, vertex, fragment in pairs
               for suffix, text in ((".vert", vertex), (".frag", fragment))]
    for path, _ in outputs:
        try:
            target_kind = kind_of(os.stat(path).st_mode)
        except FileNotFoundError:
            continue
        except OSError as error:
            raise GlslExportError(f"cannot write {path}: {error.strerror or error}") from error
        if target_kind is not None:
            raise GlslExportError(f"'{path}' is {target_kind}, not a file a shader can replace; move it away or "
                                  "give another folder")
    if not os.access(directory, os.W_OK):
        raise GlslExportError(f"cannot write into the folder '{directory}': permission denied; give a folder you "
                              "can write to")
    for path, text in outputs:
        try:
            atomic_write_bytes(path, text.encode("utf-8"))
        except NotARegularFile as error:
            raise GlslExportError(f"'{path}' is {error.kind}, not a file a shader can replace") from error
        except OSError as error:
            raise GlslExportError(f"cannot write {path}: {error.strerror or error}") from error
    return [path for path, _ in outputs]
