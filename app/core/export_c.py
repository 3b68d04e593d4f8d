"""The scene as OpenGL 1.x/2.1 C code: the glLight/glMaterial/glLightModel calls that set it and, for a scene
written object by object, the glPushMatrix … glPopMatrix block that draws each object (`c_snippet`); and a whole
program that draws the app's per-vertex (or flat) picture with fixed-function lighting (`c_program`): GLFW 3, or
GLUT where freeglut draws a shape, since freeglut 3 draws only into a current GLUT window's context.

Pure core: must not import moderngl, glfw or imgui_bundle; it writes text and runs nothing.
The snippet sets only state that differs from GL's initial values (GL 2.1 Tables 6.12, 6.13) and can change
the picture, each call commented with the spec symbol it sets; tests/test_export.py compiles the program for
every shipped preset and compares its frame with `lighting-lab render --shading per_vertex` (`flat` for a flat
preset).
"""

from __future__ import annotations

import textwrap
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from app.core import gl_parameters
from app.core.camera import light_in_eye_space, projection_matrix, view_matrix
from app.core.geometry import Lines, build_mesh, keyed_mesh, mesh_vertex_colors, shape_key, vertex_colors
from app.core.model import (
    MAX_LIGHTS,
    MESH_COLORS,
    MESH_FILE,
    OBJECTS,
    SHAPE_CALLS,
    SPOT_CUTOFF_NONE,
    Camera,
    LightModel,
    Material,
    Scene,
    SceneObject,
    VertexColor,
    default_light,
)

DEFAULT_WINDOW_SIZE = (800, 600)  # as `lighting-lab render`
SNIPPET_FUNCTION = "set_up_lighting"
TRANSFORM_FUNCTION = "apply_object_transform"
_GL_FACE_NAMES = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
_GL_COLOR_MATERIAL_MODES = {"emission": "GL_EMISSION", "ambient": "GL_AMBIENT", "diffuse": "GL_DIFFUSE",
                            "specular": "GL_SPECULAR", "ambient_and_diffuse": "GL_AMBIENT_AND_DIFFUSE"}
_TRACKED_SYMBOLS = {"emission": "e_cm", "ambient": "a_cm", "diffuse": "d_cm", "specular": "s_cm",
                    "ambient_and_diffuse": "a_cm and d_cm"}

# What each term switch of the app becomes in GL state, which has no switches (GL 2.1 §2.14.1 term by term).
TERM_AS_GL_STATE = {
    "emission": "e_cm = 0 (both faces)",
    "global_ambient": "a_cs = 0",
    "ambient": "a_cli = 0 (every light)",
    "diffuse": "d_cli = 0 (every light; d_cm keeps its alpha, the lit alpha)",
    "specular": "s_cli = 0 (every light)",
    "attenuation": "k_0i, k_1i, k_2i = 1, 0, 0 (att_i = 1)",
    "spot": "c_rli = 180 (spot_i = 1)",
}
_DEFAULT_POSITION = [0.0, 0.0, 1.0, 0.0]  # P_pli, eye space (GL 2.1 Table 6.13)
_DEFAULT_SPOT_DIRECTION = [0.0, 0.0, -1.0]  # s_dli, eye space
_COLOR_CONTROL_TOKENS = (  # GL 1.2 names, absent from the GL 1.1 <GL/gl.h> of some systems
    ("GL_LIGHT_MODEL_COLOR_CONTROL", "0x81F8"),
    ("GL_SINGLE_COLOR", "0x81F9"),
    ("GL_SEPARATE_SPECULAR_COLOR", "0x81FA"),
)


def scene_as_gl_state(scene: Scene) -> Scene:
    """A copy of `scene` with every term switch on and each switched-off term zeroed in GL state instead.

    GL has no term switches, but each has an exact equivalent in GL state (TERM_AS_GL_STATE; GL 2.1
    §2.14.1): the copy gives GL's picture of the scene as the app shows it with its switches. A solo is
    the other additive terms switched off, so it is covered too. Alphas are kept (the lit alpha is d_cm's).
    """
    gl_scene = scene.copy()
    terms = gl_scene.terms
    for item in gl_scene.objects if not terms.emission else ():
        if not item.lighting:
            continue  # an unlit object has its vertex colours, which no term switch reaches
        for material in (item.material.front, item.material.back):
            material.emission = [0.0, 0.0, 0.0, material.emission[3]]
        if item.color_material.enabled and item.color_material.mode == "emission":  # e_cm is glColor
            vertex_color = item.vertex_color
            if vertex_color.pattern == MESH_COLORS:  # the mesh's colours, alpha 1 each: all become (0, 0, 0, 1)
                item.vertex_color = VertexColor(pattern="single", color=[0.0, 0.0, 0.0, 1.0])
            else:
                vertex_color.color = [0.0, 0.0, 0.0, vertex_color.color[3]]
                vertex_color.second_color = [0.0, 0.0, 0.0, vertex_color.second_color[3]]
    if not terms.global_ambient:
        gl_scene.light_model.ambient = [0.0, 0.0, 0.0, gl_scene.light_model.ambient[3]]
    for light in gl_scene.lights:
        if not terms.ambient:
            light.ambient = [0.0, 0.0, 0.0, light.ambient[3]]
        if not terms.diffuse:
            light.diffuse = [0.0, 0.0, 0.0, light.diffuse[3]]
        if not terms.specular:
            light.specular = [0.0, 0.0, 0.0, light.specular[3]]
        if not terms.attenuation:
            light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 1.0, 0.0, 0.0
        if not terms.spot:
            light.spot_cutoff = SPOT_CUTOFF_NONE
    for name in vars(terms):
        setattr(terms, name, True)
    return gl_scene


# ---- C text ----


def c_float(value: float) -> str:
    """A C float literal that rounds to the same float32 as the app's uniform: 0.8f, 76.8f, 1e-06f."""
    text = repr(float(value))
    return f"{text}f" if ("." in text or "e" in text) else f"{text}.0f"


def _c_vector(values: Iterable[float]) -> str:
    return "{" + ", ".join(c_float(v) for v in values) + "}"


def _c_comment(text: str) -> str:
    """`text` made safe inside /* */ (a preset's name or notes may hold anything)."""
    safe = "".join(ch if ch.isprintable() else " " for ch in text)
    return safe.replace("*/", "* /").replace("/*", "/ *")


def _c_string(text: str) -> str:
    """A C string literal of `text`, ASCII only (other characters as \\x escapes of their UTF-8 bytes)."""
    out = []
    for byte in text.encode("utf-8"):
        ch = chr(byte)
        if ch in '"\\':
            out.append("\\" + ch)
        elif 32 <= byte < 127 and ch != "?":  # '?' escaped: no trigraphs
            out.append(ch)
        else:
            out.append(f"\\{byte:03o}")
    return '"' + "".join(out) + '"'


def _vector_call(lines: list[str], function: str, arguments: str, name: str, values: list[float],
                 comment: str) -> None:
    """`const GLfloat name[] = {...};` and the call that takes it: glLightfv(GL_LIGHT0, GL_DIFFUSE, d_cl0)."""
    lines.append(f"    const GLfloat {name}[] = {_c_vector(values)};")
    lines.append(f"    {function}({arguments}, {name});  /* {comment} */")


def _switched_off(note: str | None, terms_off: set[str]) -> str:
    return f"; 0 here: the app's {note} term is off" if note in terms_off else ""


_FACE_WORDS = {"GL_FRONT": "", "GL_BACK": ", back face", "GL_FRONT_AND_BACK": ", both faces"}


def _material_lines(gl_scene: Scene, terms_off: set[str]) -> list[str]:
    """glMaterial calls for what differs from GL's initial material (Table 6.12), front and back.

    One-sided lighting uses only the front material, so the back one is left out then; a value both faces
    share is set once, for GL_FRONT_AND_BACK.
    """
    default = Material()
    front, back = gl_scene.material.front, gl_scene.material.back
    two_side = gl_scene.light_model.two_side
    lines: list[str] = []
    for row in gl_parameters.of("material"):
        values = {"GL_FRONT": getattr(front, row.attribute), "GL_BACK": getattr(back, row.attribute)}
        faces = [face for face in ("GL_FRONT", "GL_BACK") if (face == "GL_FRONT" or two_side)
                 and values[face] != getattr(default, row.attribute)]
        if len(faces) == 2 and values["GL_FRONT"] == values["GL_BACK"]:
            faces = ["GL_FRONT_AND_BACK"]
        for face in faces:
            value = values["GL_BACK" if face == "GL_BACK" else "GL_FRONT"]
            comment = f"{row.symbol}: {row.meaning}{_FACE_WORDS[face]}{_switched_off(row.term, terms_off)}"
            if isinstance(value, list):
                name = f"{row.symbol}_back" if face == "GL_BACK" else row.symbol
                _vector_call(lines, "glMaterialfv", f"{face}, {row.gl_name}", name, value, comment)
            else:
                lines.append(f"    glMaterialf({face}, {row.gl_name}, {c_float(value)});  /* {comment} */")
    return lines


def _light_model_lines(gl_scene: Scene, terms_off: set[str]) -> list[str]:
    """glLightModel calls for what differs from GL's initial light model (Table 6.12)."""
    model, default = gl_scene.light_model, LightModel()
    lines: list[str] = []
    for row in gl_parameters.of("light_model"):
        value = getattr(model, row.attribute)
        if value == getattr(default, row.attribute):
            continue
        comment = f"{row.symbol}: {row.meaning}{_switched_off(row.term, terms_off)}"
        if row.rule == "colour":
            _vector_call(lines, "glLightModelfv", row.gl_name, row.symbol, value, comment)
        else:
            gl_value = gl_parameters.CHOICE_GL_NAMES[value] if row.rule == "choice" else "GL_TRUE" if value \
                else "GL_FALSE"
            lines.append(f"    glLightModeli({row.gl_name}, {gl_value});  /* {comment} */")
    return lines


def _light_lines(gl_scene: Scene, index: int, terms_off: set[str]) -> list[str]:
    """glLight calls for light `index`'s colours, spot and attenuation that differ from its initial state
    (Table 6.13: light 0 has white diffuse and specular, the others black), then glEnable(GL_LIGHTi)."""
    light, default = gl_scene.lights[index], default_light(index)
    target = f"GL_LIGHT{index}"
    lines: list[str] = []
    for row in gl_parameters.of("light"):
        value = getattr(light, row.attribute)
        if row.rule in ("position", "direction") or value == getattr(default, row.attribute):
            continue  # positions and spot directions are placed under a modelview: _placement_lines
        if row.attribute == "spot_exponent" and not light.is_spot:
            continue  # s_rli is used only inside a cone
        name = row.symbol_of(index)
        if row.rule == "colour":
            _vector_call(lines, "glLightfv", f"{target}, {row.gl_name}", name, value,
                         f"{name}: {row.meaning} of light {index}{_switched_off(row.term, terms_off)}")
        else:
            lines.append(f"    glLightf({target}, {row.gl_name}, {c_float(value)});  "
                         f"/* {name}: {row.meaning}{_switched_off(row.term, terms_off)} */")
    lines.append(f"    glEnable({target});  /* light {index} on: its terms join the sum */")
    return lines


def _placement_lines(gl_scene: Scene, view: np.ndarray) -> tuple[list[str], list[str]]:
    """glLightfv(GL_POSITION / GL_SPOT_DIRECTION) calls of the enabled lights, (eye-space, world-space).

    GL multiplies a position (4×4) and a spot direction (upper 3×3) by the modelview current at the call and
    keeps the result in eye coordinates (GL 2.1 §2.14.2): an "eye" light is given under the identity, a
    "world" light after the view matrix. A call is written where the stored eye-space value differs from
    GL's initial (0, 0, 1, 0) and (0, 0, −1); a spot direction only for a spot light (c_rli ≠ 180).
    """
    position_row, direction_row = (gl_parameters.parameter("light", key) for key in ("position", "spot_direction"))
    eye_lines: list[str] = []
    world_lines: list[str] = []
    for index, light in enumerate(gl_scene.lights):
        if not light.enabled:
            continue
        position, direction = light_in_eye_space(light, view)
        lines = world_lines if light.space == "world" else eye_lines
        space = "world space, moved by the view" if light.space == "world" else "eye space"
        kind = "directional" if light.is_directional else "positional"
        if [float(v) for v in position] != _DEFAULT_POSITION:
            name = position_row.symbol_of(index)
            _vector_call(lines, "glLightfv", f"GL_LIGHT{index}, {position_row.gl_name}", name, light.position,
                         f"{name}: light {index}'s {position_row.meaning}, {space}; w = {light.position[3]:g}: {kind}")
        if light.is_spot and [float(v) for v in direction] != _DEFAULT_SPOT_DIRECTION:
            name = direction_row.symbol_of(index)
            _vector_call(lines, "glLightfv", f"GL_LIGHT{index}, {direction_row.gl_name}", name,
                         light.spot_direction, f"{name}: light {index}'s {direction_row.meaning}, {space}")
    return eye_lines, world_lines


def _has_world_placement(scene: Scene) -> bool:
    return bool(_placement_lines(scene_as_gl_state(scene), view_matrix(scene.camera))[1])


def _header_lines(scene: Scene, gl_scene: Scene) -> list[str]:
    terms_off = [name for name in TERM_AS_GL_STATE if not getattr(scene.terms, name)]
    lines = [
        f"/* Lighting Lab scene \"{_c_comment(scene.name or 'untitled')}\" as OpenGL 1.x/2.1 lighting state",
        " * (GL 2.1 spec §2.14; each call is commented with the symbol it sets).",
        " * Only what differs from GL's initial state (GL 2.1 Tables 6.12, 6.13) and can change the picture is",
        " * set: state that cannot (disabled lights, the back material of one-sided lighting, the spot",
        " * direction and exponent of a light with c_rli = 180) is left out.",
    ]
    if terms_off:
        lines.append(" * GL has no term switches; the app's switched-off terms are written as the GL state that")
        lines.append(" * gives the same picture:")
        lines += [f" *   {name} off: {TERM_AS_GL_STATE[name]}" for name in terms_off]
    if scene.view.shading == "flat":
        lines.append(" * The preset shades flat: glShadeModel(GL_FLAT), each triangle in its last vertex's colour.")
    if scene.view.shading == "per_fragment":
        lines.append(" * The preset shades per fragment, which GL 1.x/2.1 cannot: GL lights each vertex and")
        lines.append(" * interpolates the colours (glShadeModel(GL_SMOOTH), its default), as the app's per-vertex")
        lines.append(" * shading does.")
    disabled = [i for i, light in enumerate(gl_scene.lights) if not light.enabled
                and _light_differs(gl_scene, i)]
    if disabled:
        names = ", ".join(f"GL_LIGHT{i}" for i in disabled)
        lines.append(f" * {names}: off in this scene; its settings are left out.")
    lines.append(" */")
    return lines


def _light_differs(scene: Scene, index: int) -> bool:
    light, default = scene.lights[index], default_light(index)
    default.enabled, default.space = light.enabled, light.space
    return light != default


def one_object_layout(scene: Scene) -> bool:
    """Whether the scene is written as one object's lighting and transform (what Lighting Lab wrote before scenes
    held several objects, kept so): one lit object of the app's own shapes, no modelview steps, and a perspective
    camera placed by gluLookAt with no viewport of its own. Every other scene is written object by object
    (_objects_snippet)."""
    item, camera = scene.objects[0], scene.camera
    return (len(scene.objects) == 1 and item.shape.kind in OBJECTS and item.lighting and not item.transform.steps
            and camera.projection == "perspective" and camera.view_matrix is None and camera.viewport is None)


def c_snippet(scene: Scene) -> str:
    """The scene as C functions of GL 1.x/2.1 calls, with a comment: `set_up_lighting`, and for a scene written
    object by object (one_object_layout false) `draw_objects`.

    set_up_lighting takes the view matrix (16 GLfloats, column-major, what gluLookAt loads) when a light is in
    world space, else nothing. It keeps the caller's modelview matrix (glPushMatrix/glPopMatrix) and leaves
    GL_MODELVIEW as the matrix mode. Of one object, it also sets the object's material and state, and
    `apply_object_transform` its rotation and scale. draw_objects draws every object, each between glPushMatrix
    and glPopMatrix, with the view on the modelview; its meshes' arrays and draw_mesh are the program's
    (c_program). The text starts with the header comment and ends with a newline.
    """
    if not one_object_layout(scene):
        return _objects_snippet(scene)
    gl_scene = scene_as_gl_state(scene)
    terms_off = {name for name in TERM_AS_GL_STATE if not getattr(scene.terms, name)}
    lines = _header_lines(scene, gl_scene)
    material = _material_lines(gl_scene, terms_off)
    object_state = _normal_lines(scene)
    if material:
        object_state += ["", "    /* the material (glMaterial) */", *material]
    object_state += _color_material_lines(scene)
    object_state += _face_lines(scene)
    lines += _lighting_function(scene, gl_scene, terms_off, object_state)
    if not scene.transform.is_identity:
        lines += ["", *_transform_function(scene)]
    return "\n".join(lines) + "\n"


def _lighting_function(scene: Scene, gl_scene: Scene, terms_off: set[str], object_state: list[str]) -> list[str]:
    """set_up_lighting: GL_LIGHTING on, the shade model, `object_state` (one object's state, or nothing), the light
    model, the lights and their placement; with the GL 1.2 tokens it needs defined before it."""
    view = view_matrix(scene.camera)
    model = _light_model_lines(gl_scene, terms_off)
    eye_lines, world_lines = _placement_lines(gl_scene, view)
    lines: list[str] = []
    if gl_scene.light_model.color_control != LightModel().color_control:
        for token, value in _COLOR_CONTROL_TOKENS:
            lines += [f"#ifndef {token}", f"#define {token} {value}", "#endif"]
    parameter = "const GLfloat view[16]" if world_lines else "void"
    lines += [f"static void {SNIPPET_FUNCTION}({parameter})", "{",
              "    glEnable(GL_LIGHTING);  /* lighting on: each vertex gets the lit colour c (GL 2.1 §2.14.1) */"]
    if scene.view.shading == "flat":
        lines.append("    glShadeModel(GL_FLAT);  /* flat shading: each triangle takes the colour of its provoking "
                     "vertex, the last (GL 2.1 §2.14.7) */")
    lines += object_state
    if model:
        lines += ["", "    /* the light model (glLightModel) */", *model]
    for index in range(MAX_LIGHTS):
        light = gl_scene.lights[index]
        if light.enabled:
            space = "world space" if light.space == "world" else "eye space (it moves with the eye)"
            lines += ["", f"    /* light {index}: {light.kind}, in {space} */",
                      *_light_lines(gl_scene, index, terms_off)]
    if eye_lines or world_lines:
        lines += ["",
                  "    /* positions and spot directions: GL transforms them by the modelview current at the call",
                  "       and keeps them in eye coordinates (GL 2.1 §2.14.2) */",
                  "    glMatrixMode(GL_MODELVIEW);",
                  "    glPushMatrix();"]
        if eye_lines:
            lines += ["    glLoadIdentity();  /* eye-space lights: given in eye coordinates, as a headlight */",
                      *eye_lines]
        if world_lines:
            lines += ["    glLoadMatrixf(view);  /* world-space lights: after the view matrix, as after gluLookAt */",
                      *world_lines]
        lines.append("    glPopMatrix();")
    lines.append("}")
    return lines


def _normal_lines(scene: Scene) -> list[str]:
    """GL_NORMALIZE or GL_RESCALE_NORMAL (GL 2.1 §2.11.3); neither is GL's initial state. Written only where the
    object is scaled: the mesh's normals are unit and a rotation or the view keeps them so, so the rule cannot
    change the picture otherwise."""
    rule = scene.transform.normals
    if scene.transform.scale == [1.0, 1.0, 1.0]:
        return []
    if rule == "normalize":
        return ["    glEnable(GL_NORMALIZE);  /* each eye normal (M⁻¹)ᵀn is made unit (GL 2.1 §2.11.3) */"]
    if rule == "rescale_normal":
        return ["    glEnable(GL_RESCALE_NORMAL);  /* each eye normal is scaled by f = 1/√(m31²+m32²+m33²) of M⁻¹ "
                "(GL 2.1 §2.11.3) */"]
    return ["    /* neither GL_NORMALIZE nor GL_RESCALE_NORMAL: the eye normals (M⁻¹)ᵀn are used as they are, and",
            "       the dot products scale with their length (GL 2.1 §2.11.3) */"]


def _color_material_lines(scene: Scene) -> list[str]:
    """glColorMaterial after the glMaterial calls, so that they set the colours it does not track (§2.14.3)."""
    color_material = scene.color_material
    if not color_material.enabled:
        return []
    face, mode = _GL_FACE_NAMES[color_material.face], _GL_COLOR_MATERIAL_MODES[color_material.mode]
    return ["", "    /* ColorMaterial: the vertex colour (glColor, the mesh's colour array) stands for "
            f"{_TRACKED_SYMBOLS[color_material.mode]} (GL 2.1 §2.14.3) */",
            f"    glColorMaterial({face}, {mode});",
            "    glEnable(GL_COLOR_MATERIAL);"]


def _face_lines(scene: Scene) -> list[str]:
    faces = scene.faces
    lines = []
    if faces.front_face == "cw":
        lines.append("    glFrontFace(GL_CW);  /* clockwise triangles are front faces (GL 2.1 §2.14.7) */")
    if faces.cull_face != "none":
        lines += [f"    glCullFace({_GL_FACE_NAMES[faces.cull_face]});  /* {faces.cull_face} faces are not drawn "
                  "(GL 2.1 §3.5.1) */",
                  "    glEnable(GL_CULL_FACE);"]
    return ["", "    /* faces */", *lines] if lines else []


def _transform_function(scene: Scene) -> list[str]:
    """The object transform, glRotate then glScale: M = View · R · S. Called on the modelview after the view is
    loaded and after set_up_lighting placed the lights, so that it moves the object and not the lights."""
    transform = scene.transform
    lines = ["/* The object transform: call it with the view matrix on the modelview, after set_up_lighting has",
             " * placed the lights (a later glRotate/glScale does not move them), before drawing. */",
             f"static void {TRANSFORM_FUNCTION}(void)", "{", "    glMatrixMode(GL_MODELVIEW);"]
    if transform.rotation_deg != 0.0:
        axis = ", ".join(c_float(v) for v in transform.rotation_axis)
        lines.append(f"    glRotatef({c_float(transform.rotation_deg)}, {axis});  /* R: degrees about the axis */")
    if transform.scale != [1.0, 1.0, 1.0]:
        factors = ", ".join(c_float(v) for v in transform.scale)
        lines.append(f"    glScalef({factors});  /* S: per object axis */")
    return [*lines, "}"]


# ---- a scene object by object ----

DRAW_FUNCTION = "draw_objects"
MESH_FUNCTION = "draw_mesh"
_STATE_BITS = "GL_ENABLE_BIT | GL_LIGHTING_BIT | GL_POLYGON_BIT"
_MATERIAL_FACES = ("front", "back")
_NORMAL_ENABLES = {"normalize": ("GL_NORMALIZE",), "rescale_normal": ("GL_RESCALE_NORMAL",), "none": ()}


@dataclass
class _GLState:
    """What GL holds between two objects' blocks of draw_objects, as far as they set it: each face's material
    (None where it is not known: a colour ColorMaterial tracked while the last object was drawn), the normal rule's
    enables, the faces, ColorMaterial and GL_LIGHTING. It starts as set_up_lighting leaves GL: GL's initial state
    with lighting on."""

    material: dict[str, dict[str, object]] = field(default_factory=lambda: {
        face: {row.attribute: getattr(Material(), row.attribute) for row in gl_parameters.of("material")}
        for face in _MATERIAL_FACES})
    enabled: set[str] = field(default_factory=lambda: {"GL_LIGHTING"})
    front_face: str = "ccw"
    cull_face: str = "back"  # glCullFace's mode; whether culling is on is "GL_CULL_FACE" in `enabled`
    color_material: tuple[str, str] = ("front_and_back", "ambient_and_diffuse")


def _enable_line(state: _GLState, capability: str, on: bool, comment: str) -> list[str]:
    """glEnable/glDisable(capability) where GL's state is not that already."""
    if (capability in state.enabled) == on:
        return []
    (state.enabled.add if on else state.enabled.discard)(capability)
    return [f"    gl{'Enable' if on else 'Disable'}({capability});  /* {comment} */"]


def _tracked(item: SceneObject) -> dict[str, tuple[str, ...]]:
    """face → the material colours the object's ColorMaterial tracks on it (none where it is off)."""
    color_material = item.color_material
    if not color_material.enabled:
        return {face: () for face in _MATERIAL_FACES}
    colours = ("ambient", "diffuse") if color_material.mode == "ambient_and_diffuse" else (color_material.mode,)
    return {face: colours if color_material.face in (face, "front_and_back") else () for face in _MATERIAL_FACES}


def _object_material_lines(gl_scene: Scene, item: SceneObject, state: _GLState, suffix: str,
                           terms_off: set[str]) -> list[str]:
    """glMaterial calls for what differs from the material GL holds (state), face by face; a value both faces get
    is set once, for GL_FRONT_AND_BACK. One-sided lighting uses the front material only, so the back one is left
    out then; so is what the object's own ColorMaterial tracks (its vertex colours set it)."""
    faces = _MATERIAL_FACES if gl_scene.light_model.two_side else ("front",)
    tracked = _tracked(item)
    lines: list[str] = []
    for row in gl_parameters.of("material"):
        wanted = {face: getattr(getattr(item.material, face), row.attribute) for face in faces}
        changed = [face for face in faces if row.attribute not in tracked[face]
                   and state.material[face][row.attribute] != wanted[face]]
        for face in changed:
            state.material[face][row.attribute] = wanted[face]
        targets = ["GL_FRONT_AND_BACK"] if len(changed) == 2 and wanted["front"] == wanted["back"] else \
            [_GL_FACE_NAMES[face] for face in changed]
        for target in targets:
            value = wanted["back" if target == "GL_BACK" else "front"]
            comment = f"{row.symbol}: {row.meaning}{_FACE_WORDS[target]}{_switched_off(row.term, terms_off)}"
            if isinstance(value, list):
                name = f"{row.symbol}{'_back' if target == 'GL_BACK' else ''}{suffix}"
                _vector_call(lines, "glMaterialfv", f"{target}, {row.gl_name}", name, value, comment)
            else:
                assert isinstance(value, float)
                lines.append(f"    glMaterialf({target}, {row.gl_name}, {c_float(value)});  /* {comment} */")
    return lines


def _object_normal_lines(item: SceneObject, state: _GLState) -> list[str]:
    """GL_NORMALIZE / GL_RESCALE_NORMAL as the object's rule asks, where GL's state differs (GL 2.1 §2.11.3).
    GL_NORMALIZE makes n unit whatever GL_RESCALE_NORMAL did, so with it on the other may stay as it is."""
    rule = item.transform.normals
    words = {"GL_NORMALIZE": "each eye normal (M⁻¹)ᵀn is made unit (GL 2.1 §2.11.3)",
             "GL_RESCALE_NORMAL": "each eye normal is scaled by f = 1/√(m31²+m32²+m33²) of M⁻¹ (GL 2.1 §2.11.3)"}
    off = "the eye normals (M⁻¹)ᵀn are used as they are (GL 2.1 §2.11.3)"
    lines = _enable_line(state, "GL_NORMALIZE", rule == "normalize", words["GL_NORMALIZE"] if rule == "normalize"
                         else "its normals are not made unit (GL 2.1 §2.11.3)")
    if rule != "normalize":
        lines += _enable_line(state, "GL_RESCALE_NORMAL", rule == "rescale_normal",
                              words["GL_RESCALE_NORMAL"] if rule == "rescale_normal" else off)
    return lines


def _object_face_lines(item: SceneObject, state: _GLState) -> list[str]:
    """glFrontFace and face culling where GL's state differs (GL 2.1 §2.14.1, §3.5.1)."""
    faces = item.faces
    lines = []
    if faces.front_face != state.front_face:
        state.front_face = faces.front_face
        winding = "clockwise" if faces.front_face == "cw" else "counter-clockwise"
        lines.append(f"    glFrontFace(GL_{faces.front_face.upper()});  /* {winding} triangles are front faces "
                     "(GL 2.1 §2.14.1) */")
    if faces.cull_face != "none" and faces.cull_face != state.cull_face:
        state.cull_face = faces.cull_face
        lines.append(f"    glCullFace({_GL_FACE_NAMES[faces.cull_face]});  /* {faces.cull_face} faces are not drawn "
                     "(GL 2.1 §3.5.1) */")
    lines += _enable_line(state, "GL_CULL_FACE", faces.cull_face != "none",
                          "culling on (GL 2.1 §3.5.1)" if faces.cull_face != "none" else "every face drawn")
    return lines


def _object_color_material_lines(item: SceneObject, state: _GLState, lit: bool) -> list[str]:
    """glColorMaterial and GL_COLOR_MATERIAL on, for a lit object whose ColorMaterial is on (GL 2.1 §2.14.3); the
    colours it tracks are not known after the object (the last vertex's colour stays in the material)."""
    color_material = item.color_material
    if not (lit and color_material.enabled):
        return []
    lines = []
    wanted = (color_material.face, color_material.mode)
    if wanted != state.color_material:
        state.color_material = wanted
        lines.append(f"    glColorMaterial({_GL_FACE_NAMES[wanted[0]]}, {_GL_COLOR_MATERIAL_MODES[wanted[1]]});  "
                     f"/* the vertex colour stands for {_TRACKED_SYMBOLS[wanted[1]]} (GL 2.1 §2.14.3) */")
    lines += _enable_line(state, "GL_COLOR_MATERIAL", True, "ColorMaterial on")
    for face, colours in _tracked(item).items():
        for colour in colours:
            state.material[face][colour] = None
    return lines


def _vertex_colours_seen(item: SceneObject) -> bool:
    """Whether the object's vertex colours show: drawn unlit, or lit with ColorMaterial on."""
    return not item.lighting or item.color_material.enabled


@dataclass
class _Meshes:
    """The arrays the program holds: each distinct mesh of the objects drawn from arrays (by geometry.shape_key),
    in order of first use, and the objects whose colour arrays it holds (object index → the mesh's key and the
    object's vertex colours, as GL state)."""

    keys: list[tuple[object, ...]] = field(default_factory=list)
    colors: dict[int, tuple[tuple[object, ...], VertexColor]] = field(default_factory=dict)

    def name(self, key: tuple[object, ...]) -> str:
        if key not in self.keys:
            self.keys.append(key)
        return f"mesh{self.keys.index(key)}"


def _draws_arrays(item: SceneObject) -> bool:
    """Whether the object is drawn from arrays: the app's shapes and mesh files always; a GLUT or GLU shape whose
    vertex colours show and vary, which its call cannot send (it draws in the one current colour)."""
    if item.shape.kind not in SHAPE_CALLS:
        return True
    return _vertex_colours_seen(item) and item.vertex_color.pattern != "single"


def c_double(value: float) -> str:
    """A C double literal as a program writes one, the shortest that gives `value` back: 1.0, 0.275, -2.5."""
    text = repr(float(value))
    return text if ("." in text or "e" in text or "n" in text) else f"{text}.0"


def _shape_call(item: SceneObject) -> str:
    """The GLUT or GLU call of the object's shape, with its arguments as C literals: glutSolidTorus(0.275, 0.85,
    15, 15)."""
    shape = item.shape
    values = [str(int(shape.parameters[p.name])) if p.integer else c_double(shape.parameters[p.name])
              for p in SHAPE_CALLS[shape.kind]]
    return f"{shape.kind}({', '.join(([] if shape.kind.startswith('glut') else ['quadric']) + values)})"


def _draw_lines(gl_scene: Scene, index: int, meshes: _Meshes) -> list[str]:
    """The object's draw call: its GLUT or GLU call, or draw_mesh of its arrays."""
    item = gl_scene.objects[index]
    if not _draws_arrays(item):
        source = "freeglut" if item.shape.kind.startswith("glut") else "GLU"
        return [f"    {_shape_call(item)};  /* {source}'s mesh, in the call's own object space */"]
    key = shape_key(item.shape, gl_scene.folder)
    name = meshes.name(key)
    colours = "NULL"
    if _vertex_colours_seen(item) and item.vertex_color.pattern != "single":
        meshes.colors[index] = (key, item.vertex_color)
        colours = f"object{index}_colors"
    mode = "GL_LINES" if item.shape.is_wire else "GL_TRIANGLES"
    return [f"    {MESH_FUNCTION}({mode}, {name}_positions, {name}_normals, {colours}, {name.upper()}_INDEX_COUNT, "
            f"{name}_indices);"]


def _object_title(gl_scene: Scene, index: int) -> str:
    """The comment that opens an object's block, `objects[i]` first (the Code view finds the block by it)."""
    item = gl_scene.objects[index]
    shape = item.shape
    if shape.kind in OBJECTS:
        what = f"Lighting Lab's {shape.kind}, tessellation {shape.tessellation}"
    elif shape.kind == MESH_FILE:
        what = f"{_c_comment(shape.path)}" + (f", material {_c_comment(shape.part)}" if shape.part else "")
    elif _draws_arrays(item):
        what = f"{shape.kind}'s mesh as arrays: its vertex colours vary, and the call sends one current colour"
    else:
        what = shape.kind
    name = f" \"{_c_comment(item.name)}\"" if item.name else ""
    return f"/* objects[{index}]{name}: {what}, {'lit' if item.lighting else 'unlit: in its vertex colours'} */"


def _object_lines(gl_scene: Scene, index: int, state: _GLState, meshes: _Meshes, terms_off: set[str]) -> list[str]:
    """One object's block of draw_objects: glPushMatrix, its modelview calls, its state where GL's differs, its
    colour, its draw call, glPopMatrix."""
    item = gl_scene.objects[index]
    suffix = f"_{index}" if len(gl_scene.objects) > 1 else ""
    transform = item.transform
    lines = [f"    {_object_title(gl_scene, index)}",
             "    glPushMatrix();  /* its modelview: the view, then its calls in order (GL 2.1 §2.11.2) */"]
    for number, step in enumerate(transform.steps):
        values = ", ".join(c_float(v) for v in step.values)
        if step.call == "matrix":
            name = f"step{number}{suffix}"
            lines += [f"    const GLfloat {name}[] = {{{values}}};  /* column by column */",
                      f"    glMultMatrixf({name});"]
        else:
            lines.append(f"    gl{step.call.capitalize()}f({values});")
    if transform.rotation_deg != 0.0:
        axis = ", ".join(c_float(v) for v in transform.rotation_axis)
        lines.append(f"    glRotatef({c_float(transform.rotation_deg)}, {axis});  /* R: degrees about the axis */")
    if transform.scale != [1.0, 1.0, 1.0]:
        lines.append(f"    glScalef({', '.join(c_float(v) for v in transform.scale)});  /* S: per object axis */")
    lit = item.lighting
    if lit:
        if not item.color_material.enabled or state.color_material != (item.color_material.face,
                                                                       item.color_material.mode):
            lines += _enable_line(state, "GL_COLOR_MATERIAL", False, "ColorMaterial off: GL ignores glMaterial "
                                  "for the colours it tracks (GL 2.1 §2.14.3)")
        lines += _object_material_lines(gl_scene, item, state, suffix, terms_off)
        lines += _object_normal_lines(item, state)
    if not item.shape.is_wire:
        lines += _object_face_lines(item, state)
    lines += _object_color_material_lines(item, state, lit)
    if _vertex_colours_seen(item) and item.vertex_color.pattern == "single":
        derived = lit and item.color_material.enabled and item.color_material.mode == "emission"
        lines.append(f"    glColor4f({', '.join(c_float(v) for v in item.vertex_color.color)});  "
                     f"/* the current colour: every vertex's{_switched_off('emission' if derived else None, terms_off)}"
                     " */")
    lines += _enable_line(state, "GL_LIGHTING", lit, "lighting on: each vertex gets the lit colour c (GL 2.1 "
                          "§2.14.1)" if lit else "lighting off: each vertex keeps its colour (GL 2.1 §2.14)")
    lines += _draw_lines(gl_scene, index, meshes)
    lines.append("    glPopMatrix();")
    return lines


def _objects_header_lines(scene: Scene, gl_scene: Scene) -> list[str]:
    """The header comment of a scene written object by object."""
    lines = _header_lines(scene, gl_scene)[:-1]
    count = len(scene.objects)
    lines[0] = (f"/* Lighting Lab scene \"{_c_comment(scene.name or 'untitled')}\" as OpenGL 1.x/2.1 lighting state "
                "and drawing")
    lines[1] = " * (GL 2.1 spec §2.14; each lighting call is commented with the symbol it sets)."
    text = (f"{DRAW_FUNCTION} draws the scene's {count} object{'s' if count > 1 else ''} in order, each between "
            "glPushMatrix and glPopMatrix (GL 2.1 §2.11.2) with its modelview calls, its state and its draw call. "
            "Each of its glMaterial, glEnable/glDisable, glFrontFace, glCullFace and glColorMaterial calls sets what "
            "differs from the state GL holds when the block starts: before the first object, the state "
            "set_up_lighting leaves (GL's initial material, normal rule, faces and ColorMaterial, lighting on); after "
            "it, what the previous object left. An object without a glMaterial call has the material of the one "
            "before it; a colour that ColorMaterial tracked is set again, as it holds the last colour drawn "
            "(ColorMaterial, GL 2.1 §2.14.3). glPushAttrib/glPopAttrib around the objects give every frame that same "
            "starting state.")
    if any(_draws_arrays(item) for item in scene.objects):
        text += (f" {MESH_FUNCTION} and the meshN_ and objectN_ arrays are the program's (lighting-lab export PRESET "
                 "--c).")
    return [*lines, *textwrap.wrap(text, 112, initial_indent=" * ", subsequent_indent=" * ",
                                   break_on_hyphens=False), " */"]


def _objects_snippet(scene: Scene, meshes: _Meshes | None = None) -> str:
    """c_snippet of a scene written object by object: set_up_lighting (the lights and the light model) and
    draw_objects. `meshes` collects the arrays the objects draw from, for c_program."""
    gl_scene = scene_as_gl_state(scene)
    terms_off = {name for name in TERM_AS_GL_STATE if not getattr(scene.terms, name)}
    meshes = _Meshes() if meshes is None else meshes
    lines = _objects_header_lines(scene, gl_scene)
    lines += _lighting_function(scene, gl_scene, terms_off, [])
    state = _GLState()
    body: list[str] = []
    for index in range(len(gl_scene.objects)):
        body += ["", *_object_lines(gl_scene, index, state, meshes, terms_off)]
    lines += ["", "/* The objects, with the view matrix on the modelview and the lights placed. */",
              f"static void {DRAW_FUNCTION}(void)", "{"]
    if any(_is_glu(item) and not _draws_arrays(item) for item in gl_scene.objects):
        lines += ["    static GLUquadric *quadric = NULL;  /* made once: GLU_FILL, GLU_SMOOTH normals, outside */",
                  "    if (!quadric && !(quadric = gluNewQuadric()))",
                  "        return;  /* out of memory */"]
    lines += ["    glMatrixMode(GL_MODELVIEW);",
              f"    glPushAttrib({_STATE_BITS});  /* the state the blocks change, restored at the end */",
              *body, "", "    glPopAttrib();", "}"]
    return "\n".join(lines) + "\n"


def _uses_glut(scene: Scene) -> bool:
    """Whether a GLUT shape is drawn by its call: freeglut 3 draws only into the current GLUT window's context."""
    return any(item.shape.kind.startswith("glut") and not _draws_arrays(item) for item in scene.objects)


def _is_glu(item: SceneObject) -> bool:
    """Whether the object's shape is a GLU quadric's (gluSphere, gluCylinder, gluDisk)."""
    return item.shape.kind in SHAPE_CALLS and not item.shape.kind.startswith("glut")


def _uses_glu(scene: Scene) -> bool:
    """Whether the program calls GLU: gluPerspective, or a quadric drawn by its call."""
    return scene.camera.projection == "perspective" or any(
        _is_glu(item) and not _draws_arrays(item) for item in scene.objects)


def _projection_lines(camera: Camera) -> list[str]:
    """load_projection: gluPerspective with the window's aspect, glFrustum / glOrtho with the scene's numbers, or
    glLoadMatrixf with the scene's 16 ("matrix")."""
    lines = ["static void load_projection(int width, int height)", "{"]
    words = ("the scene's numbers, for its window's shape, which draw keeps" if camera.viewport is not None
             else "the scene's numbers, whatever the window's shape: another shape stretches the picture")
    if camera.projection == "matrix":
        columns = np.asarray(projection_matrix(camera, 1.0).T, dtype=np.float32)
        lines += ["    static const GLfloat projection[16] = {  /* column by column, as glLoadMatrixf takes it */",
                  *(f"        {_flat(column)}," for column in columns),
                  "    };",
                  f"    (void)width;  /* {words} */",
                  "    (void)height;",
                  "    glMatrixMode(GL_PROJECTION);",
                  "    glLoadMatrixf(projection);  /* the program's own projection matrix (GL 2.1 §2.11.2) */"]
    elif camera.projection == "perspective":
        lines += ["    const double aspect = (double)width / (double)(height > 0 ? height : 1);",
                  "    glMatrixMode(GL_PROJECTION);",
                  "    glLoadIdentity();",
                  f"    gluPerspective({c_double(camera.fov_y_deg)}, aspect, {c_double(camera.near)}, "
                  f"{c_double(camera.far)});  /* fov_y in degrees, width / height, near, far (GLU 1.3) */"]
    else:
        numbers = ", ".join(c_double(getattr(camera, key)) for key in ("left", "right", "bottom", "top", "near",
                                                                         "far"))
        call = "glFrustum" if camera.projection == "frustum" else "glOrtho"
        lines += [f"    (void)width;  /* {words} */",
                  "    (void)height;",
                  "    glMatrixMode(GL_PROJECTION);",
                  "    glLoadIdentity();",
                  f"    {call}({numbers});  /* left, right, bottom, top, near, far (GL 2.1 §2.11.2) */"]
    return [*lines, "}"]


def _flat_rows(array: np.ndarray, per_line: int) -> str:
    """A numeric array's values as C initialiser text, `per_line` rows of it a line, no braces within."""
    rows = [", ".join(_c_number(v) for v in row) for row in array.tolist()]
    return ",\n".join("    " + ", ".join(rows[i:i + per_line]) for i in range(0, len(rows), per_line))


def _mesh_lines(scene: Scene, meshes: _Meshes) -> list[str]:
    """draw_mesh and the arrays of every mesh and colour array the objects draw from."""
    if not meshes.keys:
        return []
    lines = ["/* ---- the meshes the objects draw from arrays, in their object space ---- */", "",
             "/* Draws the triangles (or lines) of one mesh; normals and colors may be NULL (not sent). */",
             f"static void {MESH_FUNCTION}(GLenum mode, const GLfloat *positions, const GLfloat *normals, "
             "const GLfloat *colors,",
             "                      GLsizei index_count, const GLuint *indices)",
             "{",
             "    glEnableClientState(GL_VERTEX_ARRAY);",
             "    glVertexPointer(3, GL_FLOAT, 0, positions);",
             "    if (normals) {",
             "        glEnableClientState(GL_NORMAL_ARRAY);",
             "        glNormalPointer(GL_FLOAT, 0, normals);",
             "    }",
             "    if (colors) {",
             "        glEnableClientState(GL_COLOR_ARRAY);",
             "        glColorPointer(4, GL_FLOAT, 0, colors);",
             "    }",
             "    glDrawElements(mode, index_count, GL_UNSIGNED_INT, indices);",
             "    glDisableClientState(GL_COLOR_ARRAY);  /* freeglut's and GLU's calls send no arrays but their own */",
             "    glDisableClientState(GL_NORMAL_ARRAY);",
             "    glDisableClientState(GL_VERTEX_ARRAY);",
             "}"]
    for number, key in enumerate(meshes.keys):
        mesh = keyed_mesh(key)
        name = f"mesh{number}"
        kind = str(key[0])
        what = (f"Lighting Lab's {kind}, tessellation {key[1]} (app/core/geometry.py)" if kind in OBJECTS else
                f"the OBJ file {_c_comment(str(key[1]))}" + (f", material {_c_comment(str(key[2]))}" if key[2] else "")
                if kind == MESH_FILE else f"what {kind} sends (app/core/gl_shapes.py)")
        lines += ["", f"/* {name}: {what} */",
                  f"#define {name.upper()}_INDEX_COUNT {mesh.indices.size}",
                  f"static const GLfloat {name}_positions[] = {{",
                  _flat_rows(mesh.positions, 4), "};"]
        lines += [f"static const GLfloat {name}_normals[] = {{", _flat_rows(mesh.normals, 4), "};"]
        primitive = "segments" if isinstance(mesh, Lines) else "triangles, in the order GL assembles them"
        lines += [f"static const GLuint {name}_indices[] = {{  /* {primitive} */",
                  _flat_rows(mesh.indices.astype(np.int64), 6), "};"]
    for index, (key, vertex_color) in meshes.colors.items():
        colors = mesh_vertex_colors(keyed_mesh(key), vertex_color).astype(np.float32)
        pattern = "the mesh file's own (v x y z r g b)" if vertex_color.pattern == MESH_COLORS else vertex_color.pattern
        lines += ["", f"static const GLfloat object{index}_colors[] = {{  /* objects[{index}]'s glColor per vertex: "
                  f"{pattern} */", _flat_rows(colors, 3), "};"]
    return [*lines, ""]


def _draw_function_head(scene: Scene) -> list[str]:
    """draw()'s viewport, clear and projection. A scene with a viewport of its own (the window its projection's
    numbers were written for) is drawn in the largest rectangle of that shape in the window, centred, as
    `lighting-lab render` draws it (camera.fitted_size: the same double arithmetic, rint's ties to even as
    Python's round); without one, in the whole window."""
    red, green, blue = scene.view.background
    lines = ["static void draw(int width, int height)", "{"]
    viewport = scene.camera.viewport
    if viewport is None:
        lines.append("    glViewport(0, 0, width, height);  /* the whole window (GL 2.1 §2.11.1) */")
        size = "width, height"
    else:
        lines += [f"    /* the scene's window shape, {viewport[0]}x{viewport[1]}, as large as the window holds it, "
                  "centred */",
                  f"    const double scale = fmin((double)width / {viewport[0]}.0, "
                  f"(double)height / {viewport[1]}.0);",
                  f"    const int shown_width = (int)fmax(1.0, fmin(width, rint({viewport[0]}.0 * scale)));",
                  f"    const int shown_height = (int)fmax(1.0, fmin(height, rint({viewport[1]}.0 * scale)));",
                  "    const int left = (width - shown_width) / 2, top = (height - shown_height) / 2;",
                  "    glViewport(left, height - top - shown_height, shown_width, shown_height);  /* GL 2.1 §2.11.1 */"]
        size = "shown_width, shown_height"
    return [*lines,
            f"    glClearColor({c_float(red)}, {c_float(green)}, {c_float(blue)}, 1.0f);",
            "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  /* the whole window: the viewport does not "
            "limit it */",
            f"    load_projection({size});"]


def _objects_program(scene: Scene, size: tuple[int, int]) -> str:
    """c_program of a scene written object by object."""
    width, height = size
    camera = scene.camera
    meshes = _Meshes()
    snippet = _objects_snippet(scene, meshes)
    view_gl = np.asarray(view_matrix(camera).T, dtype=np.float32).reshape(-1)
    glut = _uses_glut(scene)
    packages = "glut glu gl" if glut else "glfw3 glu gl" if _uses_glu(scene) else "glfw3 gl"
    if camera.view_matrix is not None:
        view_words = "the scene's view matrix: world to eye, column-major, as glLoadMatrixf takes it"
    else:
        eye, target, up = (", ".join(f"{v:g}" for v in vector) for vector in (camera.eye, camera.target, camera.up))
        view_words = f"gluLookAt(eye {eye}, target {target}, up {up}): world to eye, column-major"
    includes = ["#include <GL/glut.h>"] if glut else ["#include <GLFW/glfw3.h>",
                                                      *(["#include <GL/glu.h>"] if _uses_glu(scene) else [])]
    name = _c_comment(scene.name or "untitled")
    parts = [
        f"/* \"{name}\": a Lighting Lab scene as an OpenGL 1.x/2.1 program with fixed-function lighting.",
        " * Written by `lighting-lab export PRESET --c FILE.c`; it draws what `lighting-lab render PRESET",
        f" * --shading {gl_shading(scene)}` draws.",
        " *",
        f" * Build: cc FILE.c $(pkg-config --cflags --libs {packages}) -lm -o scene",
        f" * Run:   ./scene [--size WxH] [--ppm OUT.ppm]   (window {width}x{height} by default; Esc closes it)",
        " *        --ppm draws one frame, writes it as a binary PPM and exits (headless: xvfb-run -a ./scene ...).",
        *([" * A GLUT program: freeglut draws its shapes only into the context of a current GLUT window."]
          if glut else []),
        " */",
        *includes,
        "#include <math.h>",
        "#include <stdio.h>",
        "#include <stdlib.h>",
        "#include <string.h>",
        "",
        *_mesh_lines(scene, meshes),
        "/* ---- the lighting and the objects (lighting-lab export PRESET --c-snippet) ---- */",
        "",
        snippet.rstrip("\n"),
        "",
        "/* ---- the camera ---- */",
        "",
        f"/* {view_words} */",
        f"static const GLfloat camera_view[16] = {{{_flat(view_gl)}}};",
        "",
        *_projection_lines(camera),
        "",
        "/* ---- drawing ---- */",
        "",
        *_draw_function_head(scene),
        "    glMatrixMode(GL_MODELVIEW);",
        "    glLoadMatrixf(camera_view);  /* the view; each object's block multiplies its own calls onto it */",
        f"    {DRAW_FUNCTION}();",
        "}",
        "",
        (_GLUT_MAIN if glut else _PROGRAM_MAIN).replace("@WIDTH@", str(width)).replace("@HEIGHT@", str(height))
        .replace("@TITLE@", _c_string(f"Lighting Lab: {scene.name or 'untitled'}"))
        .replace("@SET_UP_LIGHTING@", f"{SNIPPET_FUNCTION}({'camera_view' if _has_world_placement(scene) else ''})"),
    ]
    return "\n".join(parts)


# ---- the whole program ----


def _c_rows(array: np.ndarray, per_line: int) -> str:
    """Rows of a numeric (N, k) array as C initialiser text: `{a, b, c}, ` groups, `per_line` rows a line.

    Floats are written with 9 significant digits, which give back the same float32.
    """
    formatted = [("{" + ", ".join(_c_number(v) for v in row) + "}") for row in array.tolist()]
    return ",\n".join("    " + ", ".join(formatted[i:i + per_line]) for i in range(0, len(formatted), per_line))


def _c_number(value: float | int) -> str:
    return str(value) if isinstance(value, int) else f"{value:.9g}"


def _flat(values: np.ndarray) -> str:
    return ", ".join(_c_number(v) for v in values.tolist())


def _color_array_lines(scene: Scene, positions: np.ndarray) -> list[str]:
    """Each vertex's glColor (geometry.vertex_colors of the scene's pattern), where ColorMaterial tracks it; with
    the emission term off and e_cm tracked, the colours are 0 (scene_as_gl_state)."""
    if not scene.color_material.enabled:
        return []
    colors = vertex_colors(positions, scene_as_gl_state(scene).vertex_color).astype(np.float32)
    pattern = scene.vertex_color.pattern
    return [f"static const GLfloat colors[VERTEX_COUNT][4] = {{  /* glColor per vertex: {pattern} */",
            _c_rows(colors, 3), "};"]


def gl_shading(scene: Scene) -> str:
    """The shading GL 1.x/2.1 draws the scene in: "flat" for a flat scene, else "per_vertex" (GL cannot shade
    per fragment, so a per-fragment scene is drawn per vertex)."""
    return "flat" if scene.view.shading == "flat" else "per_vertex"


def window_size(scene: Scene) -> tuple[int, int]:
    """The exported program's window (width, height) by default: the scene's viewport where it has one, else
    DEFAULT_WINDOW_SIZE."""
    viewport = scene.camera.viewport
    return (viewport[0], viewport[1]) if viewport is not None else DEFAULT_WINDOW_SIZE


def c_program(scene: Scene, size: tuple[int, int] | None = None) -> str:
    """A complete C program (GL 1.x/2.1 with GLFW 3, or with freeglut where a GLUT shape is drawn by its call)
    that draws the scene as the app's per-vertex renderer does (its flat shading, for a flat scene: the snippet
    calls glShadeModel(GL_FLAT)).

    The same meshes (app/core/geometry.py, as static arrays drawn with glDrawElements) or the same GLUT and GLU
    calls, the view matrix (app/core/camera.py) and projection, the background, the depth test, and the lighting
    of c_snippet(scene). `size` (width, height) is the window's default (default window_size(scene));
    `--size WxH` changes it at run time and `--ppm FILE` writes the first frame as a binary PPM and exits. The
    text ends with a newline.
    """
    if size is None:
        size = window_size(scene)
    if not one_object_layout(scene):
        return _objects_program(scene, size)
    width, height = size
    camera = scene.camera
    view = view_matrix(camera)
    mesh = build_mesh(scene.shape.kind, scene.shape.tessellation)
    view_gl = np.asarray(view.T, dtype=np.float32).reshape(-1)  # column-major, float32 as the app uploads it
    red, green, blue = scene.view.background
    calls_view = _has_world_placement(scene)
    eye, target, up = (", ".join(f"{v:g}" for v in vector) for vector in (camera.eye, camera.target, camera.up))
    name = _c_comment(scene.name or "untitled")
    parts = [
        f"/* \"{name}\": a Lighting Lab scene as an OpenGL 1.x/2.1 program with fixed-function lighting.",
        " * Written by `lighting-lab export PRESET --c FILE.c`; it draws what `lighting-lab render PRESET",
        f" * --shading {gl_shading(scene)}` draws.",
        " *",
        " * Build: cc FILE.c $(pkg-config --cflags --libs glfw3 gl) -lm -o scene",
        f" * Run:   ./scene [--size WxH] [--ppm OUT.ppm]   (window {width}x{height} by default; Esc closes it)",
        " *        --ppm draws one frame, writes it as a binary PPM and exits (headless: xvfb-run -a ./scene ...).",
        " */",
        "#include <GLFW/glfw3.h>",
        "#include <math.h>",
        "#include <stdio.h>",
        "#include <stdlib.h>",
        "#include <string.h>",
        "",
        "/* ---- the lighting (lighting-lab export PRESET --c-snippet) ---- */",
        "",
        c_snippet(scene).rstrip("\n"),
        "",
        "/* ---- the camera: the app's own matrices (app/core/camera.py) ---- */",
        "",
        f"/* gluLookAt(eye {eye}, target {target}, up {up}): world to eye, column-major */",
        f"static const GLfloat camera_view[16] = {{{_flat(view_gl)}}};",
        "",
        f"/* gluPerspective({camera.fov_y_deg!r}, width / height, {camera.near!r}, {camera.far!r}), written out */",
        "static void load_projection(int width, int height)",
        "{",
        "    const double pi = 3.14159265358979323846;",
        f"    const double fov_y_deg = {camera.fov_y_deg!r}, near = {camera.near!r}, far = {camera.far!r};",
        "    const double aspect = (double)width / (double)(height > 0 ? height : 1);",
        "    const double f = 1.0 / tan(fov_y_deg * (pi / 180.0) / 2.0);",
        "    GLdouble projection[16] = {0};  /* column-major */",
        "    projection[0] = f / aspect;",
        "    projection[5] = f;",
        "    projection[10] = (far + near) / (near - far);",
        "    projection[11] = -1.0;",
        "    projection[14] = 2.0 * far * near / (near - far);",
        "    glMatrixMode(GL_PROJECTION);",
        "    glLoadMatrixd(projection);",
        "}",
        "",
        f"/* ---- the mesh: Lighting Lab's {scene.shape.kind}, tessellation {scene.shape.tessellation} "
        "(app/core/geometry.py), object space = world space ---- */",
        "",
        f"#define VERTEX_COUNT {len(mesh.positions)}",
        f"#define INDEX_COUNT {mesh.indices.size}",
        "static const GLfloat positions[VERTEX_COUNT][3] = {",
        _c_rows(mesh.positions, 4),
        "};",
        "static const GLfloat normals[VERTEX_COUNT][3] = {  /* unit length */",
        _c_rows(mesh.normals, 4),
        "};",
        "static const GLuint indices[INDEX_COUNT] = {  /* triangles, counter-clockwise seen from outside */",
        _c_rows(mesh.indices.astype(np.int64), 6).replace("{", "").replace("}", ""),
        "};",
        *_color_array_lines(scene, mesh.positions),
        "",
        "/* ---- drawing ---- */",
        "",
        "static void draw(int width, int height)",
        "{",
        "    glViewport(0, 0, width, height);",
        f"    glClearColor({c_float(red)}, {c_float(green)}, {c_float(blue)}, 1.0f);",
        "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);",
        "    load_projection(width, height);",
        "    glMatrixMode(GL_MODELVIEW);",
        *(["    glLoadMatrixf(camera_view);  /* the object's model matrix is the identity */"]
          if scene.transform.is_identity else
          ["    glLoadMatrixf(camera_view);",
           f"    {TRANSFORM_FUNCTION}();  /* then the object transform: View · R · S, the lights already placed */"]),
        "    glEnableClientState(GL_VERTEX_ARRAY);",
        "    glEnableClientState(GL_NORMAL_ARRAY);",
        "    glVertexPointer(3, GL_FLOAT, 0, positions);",
        "    glNormalPointer(GL_FLOAT, 0, normals);",
        *(["    glEnableClientState(GL_COLOR_ARRAY);", "    glColorPointer(4, GL_FLOAT, 0, colors);"]
          if scene.color_material.enabled else []),
        "    glDrawElements(GL_TRIANGLES, INDEX_COUNT, GL_UNSIGNED_INT, indices);",
        "}",
        "",
        _PROGRAM_MAIN.replace("@WIDTH@", str(width)).replace("@HEIGHT@", str(height))
        .replace("@TITLE@", _c_string(f"Lighting Lab: {scene.name or 'untitled'}"))
        .replace("@SET_UP_LIGHTING@", f"{SNIPPET_FUNCTION}({'camera_view' if calls_view else ''})"),
    ]
    return "\n".join(parts)


# Both programs' command line: --ppm FILE (write the first frame and exit) and --size WxH.
_ARGUMENTS = r"""    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--ppm") == 0 && i + 1 < argc) {
            @PPM@ = argv[++i];
        } else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
            char end;
            if (sscanf(argv[++i], "%dx%d%c", &width, &height, &end) != 2 || width < 1 || height < 1) {
                fprintf(stderr, "scene: size '%s' is not WIDTHxHEIGHT, e.g. 800x600\n", argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, "scene: unknown argument '%s'; use [--size WxH] [--ppm OUT.ppm]\n", argv[i]);
            return 2;
        }
    }
"""
_WRITE_PPM = r"""/* The frame in the back buffer (what the next swap shows) as a binary PPM, top row first. */
static int write_ppm(const char *path, int width, int height)
{
    unsigned char *pixels = malloc((size_t)width * (size_t)height * 3);
    FILE *file;
    int row, ok;
    if (!pixels) {
        fprintf(stderr, "scene: out of memory for a %dx%d picture\n", width, height);
        return 0;
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    file = fopen(path, "wb");
    if (!file) {
        fprintf(stderr, "scene: cannot write %s\n", path);
        free(pixels);
        return 0;
    }
    fprintf(file, "P6\n%d %d\n255\n", width, height);
    for (row = height - 1; row >= 0; --row)  /* GL's rows run bottom-up */
        fwrite(pixels + (size_t)row * (size_t)width * 3, 3, (size_t)width, file);
    ok = fclose(file) == 0;
    free(pixels);
    if (!ok)
        fprintf(stderr, "scene: cannot write %s\n", path);
    return ok;
}

"""
_PROGRAM_MAIN = _WRITE_PPM + r"""static void on_glfw_error(int code, const char *description)
{
    fprintf(stderr, "scene: GLFW error 0x%x: %s\n", code, description);
}

static void on_key(GLFWwindow *window, int key, int scancode, int action, int mods)
{
    (void)scancode;
    (void)mods;
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS)
        glfwSetWindowShouldClose(window, GLFW_TRUE);
}

int main(int argc, char **argv)
{
    int width = @WIDTH@, height = @HEIGHT@, i;
    const char *ppm = NULL;
    GLFWwindow *window;
    GLenum error;
@ARGUMENTS@    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        return 1;
    glfwWindowHint(GLFW_SAMPLES, 0);  /* no multisampling, as the app's figures */
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  /* no gamma step: the framebuffer gets the lit colour */
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_RESIZABLE, ppm ? GLFW_FALSE : GLFW_TRUE);
    window = glfwCreateWindow(width, height, @TITLE@, NULL, NULL);
    if (!window) {
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSetKeyCallback(window, on_key);
    glfwSwapInterval(1);

    @SET_UP_LIGHTING@;
    glEnable(GL_DEPTH_TEST);  /* the nearest surface wins, as in the app */
    error = glGetError();
    if (error != GL_NO_ERROR)
        fprintf(stderr, "scene: GL error 0x%04x while setting up the lighting\n", error);

    while (!glfwWindowShouldClose(window)) {
        int frame_width, frame_height;
        glfwGetFramebufferSize(window, &frame_width, &frame_height);
        draw(frame_width, frame_height);
        if (ppm) {
            int ok = write_ppm(ppm, frame_width, frame_height) && glGetError() == GL_NO_ERROR
                     && error == GL_NO_ERROR;
            glfwTerminate();
            return ok ? 0 : 1;
        }
        glfwSwapBuffers(window);
        glfwPollEvents();
    }
    glfwTerminate();
    return 0;
}
""".replace("@ARGUMENTS@", _ARGUMENTS.replace("@PPM@", "ppm"))
_GLUT_MAIN = _WRITE_PPM + r"""static const char *ppm_path = NULL;
static GLenum setup_error = GL_NO_ERROR;

static void display(void)
{
    int width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
    draw(width, height);
    if (ppm_path) {
        int ok = write_ppm(ppm_path, width, height) && glGetError() == GL_NO_ERROR && setup_error == GL_NO_ERROR;
        exit(ok ? 0 : 1);
    }
    glutSwapBuffers();
}

static void on_key(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27)  /* Esc */
        exit(0);
}

int main(int argc, char **argv)
{
    int width = @WIDTH@, height = @HEIGHT@, i;
    glutInit(&argc, argv);  /* takes GLUT's own options (-display, -geometry, ...) out of argv */
@ARGUMENTS@    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);  /* no multisampling, no sRGB step */
    glutInitWindowSize(width, height);
    glutCreateWindow(@TITLE@);  /* and its context, current: freeglut draws its shapes there */

    @SET_UP_LIGHTING@;
    glEnable(GL_DEPTH_TEST);  /* the nearest surface wins, as in the app */
    setup_error = glGetError();
    if (setup_error != GL_NO_ERROR)
        fprintf(stderr, "scene: GL error 0x%04x while setting up the lighting\n", setup_error);

    glutDisplayFunc(display);  /* with --ppm, the first frame is written and the program exits */
    glutKeyboardFunc(on_key);
    glutMainLoop();
    return 0;
}
""".replace("@ARGUMENTS@", _ARGUMENTS.replace("@PPM@", "ppm_path"))
