"""A scene from a GL program's frame: the draw groups of app/core/gl_trace.py and GL's state at each, as
`glretrace -D` dumps it (its "parameters": glGet's values by GL name), made into the lab's objects, lights,
light model and camera, with one line for each thing the scene cannot carry.

What maps how (GL 2.1 §2.14):
- The lights as GL holds them: positions and spot directions in eye space (GL transformed them by the modelview
  current at glLight), so each is an "eye" light and the camera's view is the identity (a look-at from the
  origin down −z, its target at the objects' depth so that turning the camera turns around them): every
  object's modelview is its one matrix step, M = the program's GL_MODELVIEW_MATRIX at its draw.
- The projection: glFrustum's or glOrtho's numbers where GL_PROJECTION_MATRIX is one of them (gluPerspective
  and gluOrtho2D are), with the viewport's size, so a render at the program's window size is its frame.
- Each draw group is an object: its mesh (a mesh file written beside the preset), material front and back,
  ColorMaterial, vertex colours, normal rule (GL_NORMALIZE, GL_RESCALE_NORMAL), faces and GL_LIGHTING.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from app.core import gl_trace
from app.core.geometry import Mesh
from app.core.i18n import N_, _
from app.core.model import (
    MAX_OBJECTS,
    MESH_FILE,
    SHININESS_RANGE,
    SPOT_CUTOFF_NONE,
    Camera,
    ColorMaterial,
    Faces,
    Light,
    LightModel,
    Material,
    Materials,
    Scene,
    SceneObject,
    Shape,
    Step,
    Transform,
    VertexColor,
    check_projection_matrix,
    default_light,
)

MAX_LIGHTS = 8
_IDENTITY = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
_COLOR_MATERIAL_MODES = {"GL_EMISSION": "emission", "GL_AMBIENT": "ambient", "GL_DIFFUSE": "diffuse",
                         "GL_SPECULAR": "specular", "GL_AMBIENT_AND_DIFFUSE": "ambient_and_diffuse"}
_COLOR_MATERIAL_FACES = {"GL_FRONT": "front", "GL_BACK": "back", "GL_FRONT_AND_BACK": "front_and_back"}
# What the scene cannot carry, by the glIsEnabled name that turns it on ({name}: that name), translated when named.
_NOT_CARRIED_ENABLES = {
    "GL_FOG": N_("fog ({name})"),
    "GL_BLEND": N_("blending ({name})"), "GL_STENCIL_TEST": N_("the stencil test ({name})"),
    "GL_ALPHA_TEST": N_("the alpha test ({name})"), "GL_COLOR_LOGIC_OP": N_("a logic op ({name})"),
    "GL_POLYGON_STIPPLE": N_("polygon stipple ({name})"),
    "GL_TEXTURE_GEN_S": N_("texture coordinate generation ({name})"),
    "GL_POLYGON_OFFSET_FILL": N_("polygon offset ({name})"),
    **{f"GL_CLIP_PLANE{i}": N_("a user clip plane ({name})") for i in range(6)},
}


@dataclass
class ImportedObject:
    """One object of the imported scene and the mesh it draws (written as `file_name`)."""

    item: SceneObject
    mesh: Mesh
    colors: np.ndarray | None  # (N, 4) per-vertex colours where they vary and matter, else None
    file_name: str = ""


@dataclass
class ImportedScene:
    scene: Scene
    objects: list[ImportedObject]
    not_carried: list[str] = field(default_factory=list)  # one line each, in the order found
    window: tuple[int, int] = (0, 0)


def _true(parameters: dict[str, Any], name: str) -> bool:
    return parameters.get(name) in ("GL_TRUE", True, 1)


def _floats(values: Any, count: int) -> list[float]:
    return [float(v) for v in list(values)[:count]]


def projection_camera(matrix: Sequence[float], viewport: Sequence[int]) -> tuple[Camera, str | None]:
    """The camera whose projection is `matrix` (16 numbers, column by column, GL_PROJECTION_MATRIX) and whose
    view is the identity; (camera, problem). glFrustum's and glOrtho's matrices come back as those calls' numbers;
    any other (a gluLookAt or gluPickMatrix on the projection stack, a hand-made matrix) as the matrix itself
    ("matrix"); problem names a matrix no scene can hold (singular, or not finite)."""
    m = np.asarray(matrix, dtype=np.float64).reshape(4, 4).T  # rows
    camera = Camera(view_matrix=list(_IDENTITY), viewport=[max(1, int(viewport[2])), max(1, int(viewport[3]))])
    off_diagonal = [m[0, 1], m[1, 0], m[2, 0], m[2, 1]]
    if np.allclose(m[3], [0.0, 0.0, 0.0, 1.0]) and not any(off_diagonal) and m[0, 2] == 0 and m[1, 2] == 0:
        a, b, c = m[0, 0], m[1, 1], m[2, 2]
        if a and b and c:
            camera.projection = "ortho"
            camera.left, camera.right = (-1.0 - m[0, 3]) / a, (1.0 - m[0, 3]) / a
            camera.bottom, camera.top = (-1.0 - m[1, 3]) / b, (1.0 - m[1, 3]) / b
            # z_ndc = c z + d: near plane z = −n maps to −1, far −f to +1
            camera.near, camera.far = (1.0 + m[2, 3]) / c, (m[2, 3] - 1.0) / c
            return camera, None
    if np.allclose(m[3], [0.0, 0.0, -1.0, 0.0]) and not any(off_diagonal) and m[0, 3] == 0 and m[1, 3] == 0:
        a, b = m[2, 2], m[2, 3]
        if a not in (1.0, -1.0) and m[0, 0] and m[1, 1]:
            near, far = b / (a - 1.0), b / (a + 1.0)
            if near > 0 and far > 0 and math.isfinite(near) and math.isfinite(far):
                width, height = 2.0 * near / m[0, 0], 2.0 * near / m[1, 1]
                camera.projection = "frustum"
                camera.left = (m[0, 2] * width - width) / 2.0
                camera.right = camera.left + width
                camera.bottom = (m[1, 2] * height - height) / 2.0
                camera.top = camera.bottom + height
                camera.near, camera.far = near, far
                return camera, None
    camera.projection, camera.projection_matrix = "matrix", [float(v) for v in matrix]
    if check_projection_matrix(camera.projection_matrix) is not None:  # no scene holds it: it draws nothing
        camera.projection, camera.projection_matrix = Camera().projection, None
        return camera, _("the projection matrix is singular or not finite, so GL draws nothing with it; the scene's "
                         "camera is left as Lighting Lab's default")
    return camera, None


_TEXTURE_TARGETS = ("GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_RECTANGLE")


def texturing(parameters: dict[str, Any]) -> list[str]:
    """The texture targets enabled on any texture unit: glretrace dumps a unit's enabled target as the bound
    texture's parameters (a dict) in place of GL_FALSE."""
    enabled: list[str] = []
    for unit in range(32):
        held = parameters.get(f"GL_TEXTURE{unit}")
        if not isinstance(held, dict):
            continue
        for target in _TEXTURE_TARGETS:
            value = held.get(target, "GL_FALSE")
            if value not in ("GL_FALSE", False, 0, None) and target not in enabled:
                enabled.append(target)
    return enabled


def _material(values: dict[str, Any]) -> Material:
    low, high = SHININESS_RANGE
    return Material(emission=_floats(values["GL_EMISSION"], 4), ambient=_floats(values["GL_AMBIENT"], 4),
                    diffuse=_floats(values["GL_DIFFUSE"], 4), specular=_floats(values["GL_SPECULAR"], 4),
                    shininess=min(high, max(low, float(values["GL_SHININESS"]))))


def _light(index: int, values: dict[str, Any] | None) -> Light:
    if values is None:
        return default_light(index)
    cutoff = float(values["GL_SPOT_CUTOFF"])
    return Light(enabled=True, space="eye", position=_floats(values["GL_POSITION"], 4),
                 ambient=_floats(values["GL_AMBIENT"], 4), diffuse=_floats(values["GL_DIFFUSE"], 4),
                 specular=_floats(values["GL_SPECULAR"], 4),
                 spot_direction=_floats(values["GL_SPOT_DIRECTION"], 3),
                 spot_exponent=float(values["GL_SPOT_EXPONENT"]),
                 spot_cutoff=SPOT_CUTOFF_NONE if cutoff == SPOT_CUTOFF_NONE else cutoff,
                 constant_attenuation=float(values["GL_CONSTANT_ATTENUATION"]),
                 linear_attenuation=float(values["GL_LINEAR_ATTENUATION"]),
                 quadratic_attenuation=float(values["GL_QUADRATIC_ATTENUATION"]))


def lights_of(parameters: dict[str, Any]) -> list[Light]:
    """The 8 lights as GL holds them at a dump (glretrace dumps the enabled ones; the others keep GL's
    defaults, disabled)."""
    return [_light(i, parameters.get(f"GL_LIGHT{i}")) for i in range(MAX_LIGHTS)]


def light_model_of(parameters: dict[str, Any]) -> LightModel:
    control = parameters.get("GL_LIGHT_MODEL_COLOR_CONTROL", "GL_SINGLE_COLOR")
    return LightModel(ambient=_floats(parameters["GL_LIGHT_MODEL_AMBIENT"], 4),
                      local_viewer=_true(parameters, "GL_LIGHT_MODEL_LOCAL_VIEWER"),
                      two_side=_true(parameters, "GL_LIGHT_MODEL_TWO_SIDE"),
                      color_control="separate_specular_color" if control == "GL_SEPARATE_SPECULAR_COLOR"
                      else "single_color")


def _group_mesh(group: gl_trace.DrawGroup, not_carried: list[str]) -> tuple[Mesh, np.ndarray] | None:
    positions, normals, colors, indices = [], [], [], []
    first = 0
    for primitive in group.primitives:
        if primitive.mode in gl_trace.POINT_AND_LINE_MODES:
            not_carried.append(_("{mode} at call {call}: points and lines are not carried (Lighting Lab draws "
                                 "triangles); left out").format(mode=gl_trace.MODE_NAMES[primitive.mode],
                                                                call=primitive.call))
            continue
        triangles = gl_trace.triangles(primitive.mode, len(primitive.positions))
        if not len(triangles):
            continue
        positions.append(primitive.positions)
        normals.append(primitive.normals)
        colors.append(primitive.colors)
        indices.append(triangles + first)
        first += len(primitive.positions)
    if not indices:
        return None
    mesh = Mesh(np.concatenate(positions).astype(np.float32), np.concatenate(normals).astype(np.float32),
                np.concatenate(indices).astype(np.uint32))
    return mesh, np.concatenate(colors)


def _faces(parameters: dict[str, Any]) -> tuple[Faces, str | None]:
    faces = Faces(front_face="cw" if parameters.get("GL_FRONT_FACE") == "GL_CW" else "ccw")
    if _true(parameters, "GL_CULL_FACE"):
        mode = parameters.get("GL_CULL_FACE_MODE", "GL_BACK")
        if mode == "GL_FRONT_AND_BACK":
            return faces, _("glCullFace(GL_FRONT_AND_BACK) culls every polygon: the object draws nothing")
        faces.cull_face = "front" if mode == "GL_FRONT" else "back"
    return faces, None


def _vertex_color(colors: np.ndarray, lit: bool, color_material: ColorMaterial,
                  parameters: dict[str, Any]) -> tuple[VertexColor, np.ndarray | None]:
    """One colour where every vertex has it (or where the colours do not show: lit without ColorMaterial),
    else the mesh's own colours."""
    current = _floats(parameters.get("GL_CURRENT_COLOR", [1, 1, 1, 1]), 4)
    if not len(colors):
        return VertexColor(color=current), None
    shown = not lit or color_material.enabled
    if not shown or np.all(colors == colors[0]):
        return VertexColor(color=[float(v) for v in colors[0]]), None
    return VertexColor(pattern="mesh", color=[float(v) for v in colors[0]]), colors


def build(groups: Sequence[gl_trace.DrawGroup], dumps: dict[int, dict[str, Any]], name: str,
          frame_problems: Sequence[str] = ()) -> ImportedScene:
    """The scene of a frame's draw groups, with `dumps[group.state_call]` the GL state of each ("parameters")."""
    not_carried: list[str] = list(frame_problems)
    objects: list[ImportedObject] = []
    shading: set[str] = set()
    first_lit: dict[str, Any] | None = None
    reference: dict[str, Any] | None = None
    for group in groups:
        p = dumps[group.state_call]
        if group.listed_changes:
            p = apply_listed_changes(p, group.listed_changes, not_carried)
        reference = reference or p
        lit = _true(p, "GL_LIGHTING")
        for key, what in _NOT_CARRIED_ENABLES.items():
            if _true(p, key):
                _once(not_carried, _("{what} is not carried: the objects are drawn without it").format(
                    what=_(what).format(name=key)))
        for target in texturing(p):
            _once(not_carried, _("texturing ({target}) is not carried: the objects are drawn without it").format(
                target=target))
        if p.get("GL_CURRENT_PROGRAM", 0) not in (0, None):
            _once(not_carried, _("shaders (glUseProgram) are not carried: the objects are lit by the fixed-function "
                                 "equation instead"))
        if list(p.get("GL_POLYGON_MODE", ["GL_FILL", "GL_FILL"])) != ["GL_FILL", "GL_FILL"]:
            _once(not_carried, _("glPolygonMode other than GL_FILL is not carried: the polygons are drawn filled"))
        if not _true(p, "GL_DEPTH_TEST"):
            _once(not_carried, _("drawing without the depth test is not carried: Lighting Lab always tests depth"))
        for problem in group.problems:
            _once(not_carried, problem)
        captured = _group_mesh(group, not_carried)
        if captured is None:
            continue
        mesh, colors = captured
        faces, face_problem = _faces(p)
        if face_problem:
            _once(not_carried, face_problem)
            continue
        if lit:
            first_lit = first_lit or p
            if lights_of(p) != lights_of(first_lit):
                _once(not_carried, _("the lights change between draw calls (call {call}); the scene has one set of "
                                     "lights: taken as at the first lit draw").format(call=group.first_call))
            if light_model_of(p) != light_model_of(first_lit):
                _once(not_carried, _("the light model changes between draw calls; taken as at the first lit draw"))
            shading.add(str(p.get("GL_SHADE_MODEL", "GL_SMOOTH")))
        color_material = ColorMaterial(
            enabled=_true(p, "GL_COLOR_MATERIAL"),
            face=_COLOR_MATERIAL_FACES.get(str(p.get("GL_COLOR_MATERIAL_FACE")), "front_and_back"),  # type: ignore[arg-type]
            mode=_COLOR_MATERIAL_MODES.get(str(p.get("GL_COLOR_MATERIAL_PARAMETER")), "ambient_and_diffuse"))  # type: ignore[arg-type]
        vertex_color, vertex_colors = _vertex_color(colors, lit, color_material, p)
        normals = ("normalize" if _true(p, "GL_NORMALIZE") else
                   "rescale_normal" if _true(p, "GL_RESCALE_NORMAL") else "none")
        modelview = _floats(p["GL_MODELVIEW_MATRIX"], 16)
        transform = Transform(steps=[Step(call="matrix", values=modelview)], normals=normals)  # type: ignore[arg-type]
        item = SceneObject(name=gl_trace.group_title(group), shape=Shape(kind=MESH_FILE),
                           material=Materials(front=_material(p["GL_FRONT"]), back=_material(p["GL_BACK"])),
                           color_material=color_material, vertex_color=vertex_color, transform=transform,
                           faces=faces, lighting=lit)
        objects.append(ImportedObject(item, mesh, vertex_colors))
    if reference is None:
        raise ValueError("no draw call drew triangles")
    if len(objects) > MAX_OBJECTS:
        _once(not_carried, _("the frame draws {count} objects; a scene holds {most}: the first {most} are "
                             "imported").format(count=len(objects), most=MAX_OBJECTS))
        del objects[MAX_OBJECTS:]
    viewport = [int(v) for v in reference.get("GL_VIEWPORT", [0, 0, 800, 600])]
    camera, projection_problem = projection_camera(_floats(reference["GL_PROJECTION_MATRIX"], 16), viewport)
    if projection_problem:
        _once(not_carried, projection_problem)
    _pivot_on_the_objects(camera, objects)
    if viewport[0] or viewport[1]:
        _once(not_carried, _("the viewport starts at ({x}, {y}), not the window's corner; the picture is drawn in "
                             "the whole window").format(x=viewport[0], y=viewport[1]))
    for group in groups:
        p = dumps[group.state_call]
        if _floats(p["GL_PROJECTION_MATRIX"], 16) != _floats(reference["GL_PROJECTION_MATRIX"], 16) or \
                [int(v) for v in p.get("GL_VIEWPORT", viewport)] != viewport:
            _once(not_carried, _("the projection or viewport changes between draw calls (call {call}); the scene "
                                 "has one camera: taken as at the first draw").format(call=group.first_call))
    lit_state = first_lit or reference
    scene = Scene(name=name, light_model=light_model_of(lit_state), lights=lights_of(lit_state), camera=camera,
                  objects=[o.item for o in objects] if objects else [SceneObject()])
    scene.view.shading = "flat" if shading == {"GL_FLAT"} else "per_vertex"
    if len(shading) > 1:
        _once(not_carried, _("glShadeModel changes between draw calls; the scene has one shade model: smooth"))
    scene.view.background = _floats(reference.get("GL_COLOR_CLEAR_VALUE", [0, 0, 0, 1]), 3)
    return ImportedScene(scene, objects, not_carried, (camera.viewport or [800, 600])[0:2])  # type: ignore[arg-type]


def _pivot_on_the_objects(camera: Camera, objects: Sequence[ImportedObject]) -> None:
    """Give the identity view a look-at that turns around the objects: the eye at the origin looking down −z
    (the same identity view, exactly), the target at the depth of the objects' centre, so that dragging to turn
    the camera in the app turns it around what the program drew, not around a point just before the eye."""
    centres = []
    for imported in objects:
        positions = np.asarray(imported.mesh.positions, dtype=np.float64)
        if not len(positions):
            continue
        box = (positions.min(axis=0) + positions.max(axis=0)) / 2.0
        modelview = np.asarray(imported.item.transform.steps[0].values, dtype=np.float64).reshape(4, 4).T
        centres.append((modelview @ np.append(box, 1.0))[:3])
    depth = -float(np.mean(centres, axis=0)[2]) if centres else 1.0
    camera.view_matrix = None
    camera.eye, camera.target, camera.up = [0.0, 0.0, 0.0], [0.0, 0.0, -max(depth, 1e-3)], [0.0, 1.0, 0.0]


def _once(lines: list[str], line: str) -> None:
    if line not in lines:
        lines.append(line)


# ---- state changes inside a display list (GL's state cannot be dumped there) ----

_ENUMS = {0x0404: "GL_FRONT", 0x0405: "GL_BACK", 0x0408: "GL_FRONT_AND_BACK", 0x1200: "GL_AMBIENT",
          0x1201: "GL_DIFFUSE", 0x1202: "GL_SPECULAR", 0x1203: "GL_POSITION", 0x1204: "GL_SPOT_DIRECTION",
          0x1205: "GL_SPOT_EXPONENT", 0x1206: "GL_SPOT_CUTOFF", 0x1207: "GL_CONSTANT_ATTENUATION",
          0x1208: "GL_LINEAR_ATTENUATION", 0x1209: "GL_QUADRATIC_ATTENUATION", 0x1600: "GL_EMISSION",
          0x1601: "GL_SHININESS", 0x1602: "GL_AMBIENT_AND_DIFFUSE", 0x1700: "GL_MODELVIEW",
          0x1701: "GL_PROJECTION", 0x1702: "GL_TEXTURE", 0x1D00: "GL_FLAT", 0x1D01: "GL_SMOOTH", 0x0900: "GL_CW",
          0x0901: "GL_CCW"}
_LISTED_ENABLES = {0x0B50: "GL_LIGHTING", 0x0BA1: "GL_NORMALIZE", 0x803A: "GL_RESCALE_NORMAL",
                   0x0B57: "GL_COLOR_MATERIAL", 0x0B44: "GL_CULL_FACE", 0x0B71: "GL_DEPTH_TEST"}
GL_LIGHT0 = 0x4000


def _matrix_of(call: gl_trace.Call) -> np.ndarray | None:
    """The matrix a glLoadMatrix/glMultMatrix/glTranslate/glRotate/glScale/glFrustum/glOrtho call gives
    (rows), from the camera module's own matrices; None for another call."""
    from app.core import camera as camera_math  # noqa: PLC0415 (camera builds on the model too)

    name, values = call.name.rstrip("fd"), [v for k, v in call.args.items() if k != "_listed"]
    steps = {"glLoadMatrix": "matrix", "glMultMatrix": "matrix", "glTranslate": "translate", "glScale": "scale",
             "glRotate": "rotate"}
    if name in steps:
        numbers = [float(v) for v in values[0]] if steps[name] == "matrix" else [float(v) for v in values]
        return camera_math.step_matrix(Step(call=steps[name], values=numbers))  # type: ignore[arg-type]
    if call.name in ("glFrustum", "glOrtho"):
        make = camera_math.frustum if call.name == "glFrustum" else camera_math.ortho
        return make(*(float(v) for v in values[:6]))
    return None


def apply_listed_changes(parameters: dict[str, Any], changes: Sequence[gl_trace.Call],
                         not_carried: list[str]) -> dict[str, Any]:
    """GL's state after a display list's `changes` (calls made inside the list before a draw), from the state
    dumped at its glCallList: matrices, glMaterial, glLight, the enables and modes the scene carries. Any other
    state change is named in not_carried and left out."""
    import copy  # noqa: PLC0415

    p = copy.deepcopy(parameters)
    mode = str(p.get("GL_MATRIX_MODE", "GL_MODELVIEW"))
    key = {"GL_MODELVIEW": "GL_MODELVIEW_MATRIX", "GL_PROJECTION": "GL_PROJECTION_MATRIX"}
    stacks: dict[str, list[list[float]]] = {"GL_MODELVIEW_MATRIX": [], "GL_PROJECTION_MATRIX": []}
    for call in changes:
        name, values = call.name, [v for k, v in call.args.items() if k != "_listed"]
        target = key.get(mode)
        if name.startswith(("glColor", "glNormal3")):
            continue  # vertex data: the capture follows it
        if name == "glMatrixMode":
            mode = _ENUMS.get(int(values[0]), "GL_TEXTURE")
        elif name == "glLoadIdentity" and target:
            p[target] = list(_IDENTITY)
        elif name == "glPushMatrix" and target:
            stacks[target].append(list(p[target]))
        elif name == "glPopMatrix" and target and stacks[target]:
            p[target] = stacks[target].pop()
        elif target and (matrix := _matrix_of(call)) is not None:
            current = np.asarray(p[target], dtype=np.float64).reshape(4, 4).T
            result = matrix if name.startswith("glLoadMatrix") else current @ matrix
            p[target] = [float(v) for v in result.T.reshape(-1)]
        elif name.startswith("glMaterial"):
            face, pname = _ENUMS.get(int(values[0]), ""), _ENUMS.get(int(values[1]), "")
            numbers = values[2] if isinstance(values[2], (list, tuple)) else [values[2]]
            for side in (["GL_FRONT", "GL_BACK"] if face == "GL_FRONT_AND_BACK" else [face]):
                for field_name in (["GL_AMBIENT", "GL_DIFFUSE"] if pname == "GL_AMBIENT_AND_DIFFUSE" else [pname]):
                    p[side][field_name] = (float(numbers[0]) if field_name == "GL_SHININESS"
                                           else [float(v) for v in numbers[:4]])
        elif name.startswith("glLight") and not name.startswith("glLightModel"):
            light, pname = int(values[0]) - GL_LIGHT0, _ENUMS.get(int(values[1]), "")
            numbers = values[2] if isinstance(values[2], (list, tuple)) else [values[2]]
            held = p.get(f"GL_LIGHT{light}")
            if held is None:
                _once(not_carried, _("{name} on a disabled light inside a display list (call {call}) is not "
                                     "carried").format(name=name, call=call.no))
                continue
            modelview = np.asarray(p["GL_MODELVIEW_MATRIX"], dtype=np.float64).reshape(4, 4).T
            if pname == "GL_POSITION":
                held[pname] = [float(v) for v in modelview @ np.asarray(numbers[:4], dtype=np.float64)]
            elif pname == "GL_SPOT_DIRECTION":
                held[pname] = [float(v) for v in modelview[:3, :3] @ np.asarray(numbers[:3], dtype=np.float64)]
            elif pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR"):
                held[pname] = [float(v) for v in numbers[:4]]
            else:
                held[pname] = float(numbers[0])
        elif name in ("glEnable", "glDisable") and int(values[0]) in _LISTED_ENABLES:
            p[_LISTED_ENABLES[int(values[0])]] = "GL_TRUE" if name == "glEnable" else "GL_FALSE"
        elif name == "glShadeModel":
            p["GL_SHADE_MODEL"] = _ENUMS.get(int(values[0]), "GL_SMOOTH")
        elif name == "glFrontFace":
            p["GL_FRONT_FACE"] = _ENUMS.get(int(values[0]), "GL_CCW")
        elif name == "glCullFace":
            p["GL_CULL_FACE_MODE"] = _ENUMS.get(int(values[0]), "GL_BACK")
        elif name == "glColorMaterial":
            p["GL_COLOR_MATERIAL_FACE"] = _ENUMS.get(int(values[0]), "GL_FRONT_AND_BACK")
            p["GL_COLOR_MATERIAL_PARAMETER"] = _ENUMS.get(int(values[1]), "GL_AMBIENT_AND_DIFFUSE")
        else:
            _once(not_carried, _("{name} inside a display list (call {call}) is not carried: the draws after it "
                                 "have the state at the glCallList").format(name=name, call=call.no))
    return p
