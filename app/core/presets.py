"""Presets: JSON files in format version 1, 2 or 3 (design.md; version 2 adds flat shading, version 3 the object
state: ColorMaterial, the vertex colours, the object transform with its normal rule, and the faces) to and from a
Scene, with one-line errors.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it).
"""

from __future__ import annotations

import difflib
import json
import math
import numbers
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, NoReturn, TypeVar

from app.core import gl_parameters
from app.core.files import (
    FileTooLarge,
    NotARegularFile,
    atomic_write_bytes,
    is_symlink_loop,
    one_line,
    read_regular_file,
)
from app.core.i18n import N_, _, ngettext
from app.core.model import (
    ALL_ZERO_ATTENUATION,
    ATTENUATION_KEYS,
    COLOR_CONTROLS,
    COLOR_MATERIAL_FACES,
    COLOR_MATERIAL_MODES,
    CULL_FACES,
    FRONT_FACES,
    MAX_LIGHTS,
    MAX_STEPS,
    MESH_COLORS,
    MESH_FILE,
    NORMAL_RULES,
    OBJECTS,
    PROJECTIONS,
    SHADINGS,
    SHAPE_CALLS,
    SHAPE_KINDS,
    SPACES,
    STEP_CALLS,
    STEP_LENGTHS,
    TERM_NAMES,
    TESSELLATION_RANGE,
    VERTEX_COLOR_PATTERNS,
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
    ShapeParameter,
    Step,
    Terms,
    Transform,
    VertexColor,
    VertexColorPattern,
    View,
    check_attenuation,
    check_attenuation_factor,
    check_direction,
    check_far,
    check_finite,
    check_fov,
    check_near,
    check_object_count,
    check_position,
    check_range,
    check_scale,
    check_shape_parameter,
    check_spot_cutoff,
    check_step,
    check_target,
    check_up,
    check_view_matrix,
    check_viewport,
    default_light,
    object_problem,
    projection_checks,
    shape_problem,
)
from app.core.resources import presets_dir

FORMAT = "lighting-lab-preset"
VERSION = 4  # the newest format version this Lighting Lab reads
FIRST_VERSION = 1
_EXAMPLE = f'{{"format": "{FORMAT}", "version": {FIRST_VERSION}, ...}}'  # a preset's first keys, in messages
# The format version that brought each shading in (the others are version 1's). A preset is written with the
# lowest version that holds it, so an older Lighting Lab still opens every preset that does not use "flat"
# and refuses one that does, saying it is from a newer Lighting Lab (design.md: "a file from a newer version
# is refused with a message that says so").
SHADING_SINCE_VERSION = {"flat": 2}
# Version 3 brought these sections. A file of an older version has none of them: it was drawn with what their
# defaults say (ColorMaterial off, white vertices, no object transform, GL_NORMALIZE on, GL_CCW, no culling),
# which _object_state_before_version_3 gives it; a scene that differs from them is written as version 3.
OBJECT_STATE_VERSION = 3
OBJECT_STATE_KEYS = ("color_material", "vertex_color", "transform", "faces")
MAX_PRESET_BYTES = 1024 * 1024  # a larger file is refused before it is parsed
# Version 4 brought several objects, each with its own shape and object state (the version 3 sections and the
# material move into "objects"), GLUT's, GLU's and mesh files' shapes, glFrustum and glOrtho, a view matrix and
# the viewport's size.
OBJECTS_VERSION = 4

# The keys of each object, in the order of design.md's example; dumps writes them in this order.
_TOP_KEYS = (
    "$schema", "format", "version", "name", "notes", "material", "light_model", "lights", "terms", "view", "camera",
    *OBJECT_STATE_KEYS,
)
_MATERIALS_KEYS = ("front", "back")
_MATERIAL_KEYS = gl_parameters.keys("material")  # the GL parameters' keys and ranges are gl_parameters' table's
_LIGHT_MODEL_KEYS = gl_parameters.keys("light_model")
_LIGHT_KEYS = ("enabled", "space", *gl_parameters.keys("light"))
_SHININESS_RANGE = gl_parameters.parameter("material", "shininess").bounds
_SPOT_EXPONENT_RANGE = gl_parameters.parameter("light", "spot_exponent").bounds
_VIEW_KEYS = ("object", "shading", "tessellation", "background")
_CAMERA_KEYS = ("eye", "target", "up", "fov_y_deg", "near", "far")
# version 4
_TOP_KEYS_4 = ("$schema", "format", "version", "name", "notes", "light_model", "lights", "terms", "view", "camera",
               "objects")
_VIEW_KEYS_4 = ("shading", "background")
_CAMERA_KEYS_4 = ("eye", "target", "up", "view_matrix", "projection", "viewport")
_PERSPECTIVE_KEYS = ("kind", "fov_y_deg", "near", "far")
_BOX_KEYS = ("kind", "left", "right", "bottom", "top", "near", "far")  # glFrustum's and glOrtho's numbers
_MATRIX_KEYS = ("kind", "matrix")  # glLoadMatrix's 16 numbers on GL_PROJECTION
_OBJECT_KEYS = ("name", "shape", "material", "color_material", "vertex_color", "transform", "faces", "lighting")
_COLOR_MATERIAL_KEYS = ("enabled", "face", "mode")
_VERTEX_COLOR_KEYS = ("pattern", "color", "second_color")
# Version 3's patterns: "mesh" (a mesh file's own colours) came with version 4, as mesh files did.
PATTERNS_BEFORE_VERSION_4: tuple[VertexColorPattern, ...] = tuple(p for p in VERTEX_COLOR_PATTERNS if p != MESH_COLORS)
_TRANSFORM_KEYS = ("scale", "rotation_axis", "rotation_deg", "normals")
_TRANSFORM_KEYS_WITH_STEPS = ("steps", *_TRANSFORM_KEYS)
_FACES_KEYS = ("front_face", "cull_face")

_COLOR = N_("4 numbers [r, g, b, a], or 3 [r, g, b] for alpha 1")  # what to write, translated where shown
_POSITION = N_("4 numbers [x, y, z, w], w = 0 for a directional light")
_DIRECTION = N_("3 numbers [x, y, z]")
_RGB = N_("3 numbers [r, g, b]")
_SCALE = N_("3 numbers [x, y, z], a factor per object axis")
_MATRIX = N_("16 numbers, column by column as glLoadMatrix takes them")
_STEP_NUMBERS = {"translate": N_("3 numbers [x, y, z], as glTranslate takes them"),
                 "rotate": N_("4 numbers [angle, x, y, z], as glRotate takes them"),
                 "scale": N_("3 numbers [x, y, z], as glScale takes them"), "matrix": _MATRIX}
_LONGEST_INT_TEXT = 400  # longer integer literals are beyond any float; parse them as ±inf

_Choice = TypeVar("_Choice", bound=str)
_Check = Callable[[float], str | None]


class PresetError(ValueError):
    """A preset that cannot be read or written. str(error) is one line: `source: path: rule`.

    source: the file name, or "<text>"; path: the field (`lights[2].spot_cutoff`), "" for the whole file;
    rule: what is wrong and what to do.
    """

    def __init__(self, source: str, path: str, rule: str) -> None:
        self.source = source
        self.path = path
        self.rule = rule
        where = f"{source}: {path}: " if path else f"{source}: "
        super().__init__(one_line(where + rule))

    def __reduce__(self) -> tuple[type[PresetError], tuple[str, str, str]]:
        return (PresetError, (self.source, self.path, self.rule))


# ---- reading ----


def load(path: str | os.PathLike[str]) -> Scene:
    """Read a preset file. Raises PresetError (one line) if it is missing, unreadable or not a preset.

    Only a regular file (or a symbolic link to one) is read: a folder, a FIFO, a device or a symbolic link
    loop is refused before it is opened, and nothing here waits on a pipe (the file is opened non-blocking).
    """
    source = os.fsdecode(path)
    try:
        data = read_regular_file(path, MAX_PRESET_BYTES)
    except FileNotFoundError as error:
        raise PresetError(source, "", _("no such file; check the file name and folder")) from error
    except FileTooLarge as error:
        rule = _("is larger than 1 MiB, far more than any preset; check that this is the right file")
        raise PresetError(source, "", rule) from error
    except PermissionError as error:
        rule = _("permission denied; make the file readable or copy it elsewhere")
        raise PresetError(source, "", rule) from error
    except OSError as error:
        rule = _file_problem(error, _("is {kind}, not a preset file; choose a .json file")) or _(
            "cannot be read ({reason}); check the file").format(reason=error.strerror or error)
        raise PresetError(source, "", rule) from error
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        rule = _("is not valid UTF-8 (byte {byte} on line {line}); save it as UTF-8").format(
            byte=f"0x{data[error.start]:02x}", line=line)
        raise PresetError(source, "", rule) from error
    scene = loads(text, source)
    scene.folder = os.path.dirname(os.path.abspath(path))
    check_mesh_files(scene, source)
    check_scene_size(scene, source)
    return scene


MAX_SCENE_VERTICES = 4_000_000  # every object's mesh together: what llvmpipe still lights in a few frames a second


def check_scene_size(scene: Scene, source: str) -> None:
    """Refuse a scene whose meshes together hold more than MAX_SCENE_VERTICES vertices. Raises PresetError."""
    from app.core.geometry import object_mesh  # noqa: PLC0415 (geometry builds on this module's model)

    if len(scene.objects) == 1:
        return  # one object's mesh is bounded by its own shape's limits
    total = sum(len(object_mesh(item.shape, scene.folder).positions) for item in scene.objects)
    if total > MAX_SCENE_VERTICES:
        _fail(source, "objects", _("the objects' meshes hold {count} vertices together; Lighting Lab draws at most "
                                   "{most}: use fewer slices and stacks, or fewer objects").format(
            count=f"{total:,}", most=f"{MAX_SCENE_VERTICES:,}"))


def check_mesh_files(scene: Scene, source: str, rule: str = "{reason}") -> None:
    """Read every mesh file the scene draws (relative to scene.folder), so that a missing or broken one refuses
    the preset with one line instead of failing when it is drawn. Raises PresetError whose rule is `rule` with
    the mesh file's problem as {reason}."""
    from app.core import mesh_files  # noqa: PLC0415 (tinyobjloader loads only where a scene has a mesh file)
    from app.core.geometry import mesh_file_part  # noqa: PLC0415 (geometry builds on this module's model)

    for index, item in enumerate(scene.objects):
        if item.shape.kind == MESH_FILE:
            prefix = f"objects[{index}]." if len(scene.objects) > 1 or needs_version_4(scene) else ""
            try:
                mesh_file_part(scene.folder, item.shape.path, item.shape.part)
            except mesh_files.MeshFileError as error:
                _fail(source, f"{prefix}shape.path", rule.format(reason=str(error)))


def loads(text: str, source: str = "<text>") -> Scene:
    """Read a preset from JSON text; `source` names it in error messages. Raises PresetError."""
    if len(text) > MAX_PRESET_BYTES or len(text.encode("utf-8", "surrogatepass")) > MAX_PRESET_BYTES:
        _fail(source, "", _("is larger than 1 MiB, far more than any preset; check that this is the right text"))
    text = text.removeprefix("\ufeff")  # a UTF-8 byte order mark, as some Windows editors write
    if not text.strip():
        _fail(source, "", _("is empty; a preset is one JSON object {example}").format(example=_EXAMPLE))
    try:
        data = parse_json(text)
    except json.JSONDecodeError as error:
        problem = error.msg.removesuffix(" at").removesuffix(" starting")  # "Unterminated string starting at"
        rule = _("is not valid JSON at line {line}, column {column} ({problem}); fix the text there (often a "
                 "missing comma, quote or bracket)").format(line=error.lineno, column=error.colno, problem=problem)
        raise PresetError(source, "", rule) from error
    except RecursionError as error:
        rule = _("is nested too deeply to be a preset; check that this is the right file")
        raise PresetError(source, "", rule) from error
    return read_scene(source, data)


def parse_json(text: str) -> object:
    """JSON text as Python values the preset rules can read: objects remember keys written twice, NaN and
    Infinity come back as markers to refuse, huge integer literals as floats. Raises json.JSONDecodeError."""
    return json.loads(text, object_pairs_hook=_JsonObject.from_pairs, parse_constant=_NonFinite,
                      parse_int=_parse_int)


class _JsonObject(dict[str, object]):
    """A JSON object that remembers keys written twice, which plain json.loads keeps silently."""

    duplicates: list[str]

    @classmethod
    def from_pairs(cls, pairs: list[tuple[str, object]]) -> _JsonObject:
        obj = cls()
        obj.duplicates = []
        for key, value in pairs:
            if key in obj and key not in obj.duplicates:
                obj.duplicates.append(key)
            obj[key] = value
        return obj


class _NonFinite:
    """NaN, Infinity or -Infinity as written in the file (Python's json accepts them); refused as a number."""

    def __init__(self, text: str) -> None:
        self.text = text


def _parse_int(text: str) -> int | float:
    return int(text) if len(text) <= _LONGEST_INT_TEXT else float(text)


def read_scene(source: str, data: object) -> Scene:
    if not isinstance(data, dict):
        _fail(source, "", _("the top level is {value}, not an object; a preset is one JSON object {example}").format(
            value=describe(data), example=_EXAMPLE))
    version = _check_format_and_version(source, data)
    if version >= OBJECTS_VERSION:
        return _read_scene_4(source, data)
    top = Section(source, "", data, _TOP_KEYS)
    top.string("$schema", "")  # where an editor finds the JSON Schema; nothing for the scene
    view = top.section("view", _VIEW_KEYS)
    shape = Shape(kind=view.choice("object", "sphere", OBJECTS),
                  tessellation=view.integer("tessellation", Shape().tessellation, _in_range(TESSELLATION_RANGE)))
    return Scene(
        **_read_lighting(top),
        view=_read_view(view, version),
        camera=_read_camera(top.section("camera", _CAMERA_KEYS)),
        objects=[SceneObject(shape=shape, material=_read_materials(top.section("material", _MATERIALS_KEYS)),
                             **_read_object_state(top, version))],
    )


def _read_lighting(top: Section) -> dict[str, Any]:
    """What every version holds alike, by Scene field: the name, the notes, the light model, the lights, the
    term switches."""
    return {"name": top.string("name", ""), "notes": top.string("notes", ""),
            "light_model": _read_light_model(top.section("light_model", _LIGHT_MODEL_KEYS)),
            "lights": _read_lights(top), "terms": _read_terms(top.section("terms", TERM_NAMES))}


def _read_scene_4(source: str, data: dict[str, object]) -> Scene:
    """A version 4 file: the scene's lighting, view and camera, and its list of objects."""
    for key in ("material", *OBJECT_STATE_KEYS):
        if key in data:
            _fail(source, key, _("version 4 keeps it in each object; move it into objects[i].{key}").format(key=key))
    top = Section(source, "", data, _TOP_KEYS_4)
    top.string("$schema", "")
    view = top.section("view", _VIEW_KEYS_4)
    entries = top.values.get("objects", [{}])
    if not isinstance(entries, list):
        top.fail("objects", _("{value} is not an array; write a list of objects [{{...}}]").format(
            value=describe(entries)))
    problem = check_object_count(len(entries))
    if problem is not None:
        top.fail("objects", problem)
    objects = [_read_object(Section(source, f"objects[{index}]", entry, _OBJECT_KEYS))
               for index, entry in enumerate(entries)]
    return Scene(
        **_read_lighting(top),
        view=_read_view(view, OBJECTS_VERSION),
        camera=_read_camera_4(top.section("camera", _CAMERA_KEYS_4)),
        objects=objects,
    )


def _read_object(section: Section) -> SceneObject:
    state = _read_object_sections(section, _TRANSFORM_KEYS_WITH_STEPS)
    item = SceneObject(name=section.string("name", ""), shape=_read_shape(section),
                       material=_read_materials(section.section("material", _MATERIALS_KEYS)),
                       lighting=section.boolean("lighting", True), **state)
    found = object_problem(item)
    if found is not None:  # a field path within the object, such as vertex_color.pattern
        _fail(section.source, f"{section.path}.{found[0]}" if section.path else found[0], found[1])
    return item


def _read_shape(parent: Section) -> Shape:
    raw = parent.values.get("shape", {})
    kind_value = raw.get("kind", "sphere") if isinstance(raw, dict) else "sphere"
    kind = kind_value if isinstance(kind_value, str) and kind_value in SHAPE_KINDS else None
    if kind in SHAPE_CALLS:
        keys: tuple[str, ...] = ("kind", *(p.name for p in SHAPE_CALLS[kind]))
    elif kind == MESH_FILE:
        keys = ("kind", "path", "part")
    else:
        keys = ("kind", "tessellation")
    section = parent.section("shape", keys)
    kind = section.choice("kind", "sphere", SHAPE_KINDS)
    if kind in SHAPE_CALLS:
        parameters = {p.name: section.number(p.name, p.default, _shape_check(p)) for p in SHAPE_CALLS[kind]}
        shape = Shape(kind=kind, parameters=parameters)
    elif kind == MESH_FILE:
        shape = Shape(kind=kind, path=section.string("path", ""), part=section.string("part", ""))
        problem = check_mesh_path(shape.path)
        if problem is not None:
            section.fail("path", problem)
    else:
        shape = Shape(kind=kind, tessellation=section.integer("tessellation", Shape().tessellation,
                                                              _in_range(TESSELLATION_RANGE)))
    found = shape_problem(shape)
    if found is not None:
        section.fail(found[0], found[1])
    return shape


def _shape_check(parameter: ShapeParameter) -> _Check:
    return lambda value: check_shape_parameter(parameter, value)


def check_mesh_path(path: str) -> str | None:
    """A mesh file's path as a preset writes it: relative to the preset's folder, '/' between folders, never
    leaving the folder (no '..', not absolute)."""
    if not path:
        return _("is empty; give the OBJ file's name, relative to the preset's folder")
    parts = path.replace("\\", "/").split("/")
    if path.startswith(("/", "\\")) or (len(path) > 1 and path[1] == ":") or ".." in parts:
        return _("{path} leaves the preset's folder; a mesh file's path must stay inside it: copy the file next "
                 "to the preset and write its name").format(path=json.dumps(path, ensure_ascii=False))
    return None


def _read_steps(section: Section) -> list[Step]:
    entries = section.values.get("steps", [])
    if not isinstance(entries, list):
        section.fail("steps", _('{value} is not an array; write a list such as [{{"translate": [0, 1, 0]}}, '
                                '{{"rotate": [90, 1, 0, 0]}}]').format(value=describe(entries)))
    if len(entries) > MAX_STEPS:
        section.fail("steps", _("has {count} calls; an object takes at most {most}").format(
            count=len(entries), most=MAX_STEPS))
    steps = []
    for index, entry in enumerate(entries):
        path = f"{_join(section.path, 'steps')}[{index}]"
        if not isinstance(entry, dict) or len(entry) != 1:
            _fail(section.source, path, _('{value} is not one call; write an object with one key: "translate", '
                                          '"rotate", "scale" or "matrix"').format(value=describe(entry)))
        step_section = Section(section.source, path, entry, STEP_CALLS)
        call = next(iter(entry))
        step = Step(call=call, values=step_section.vector(call, [], (STEP_LENGTHS[call],), _STEP_NUMBERS[call]))
        problem = check_step(step)
        if problem is not None:
            step_section.fail(call, problem)
        steps.append(step)
    return steps


def _read_object_state(top: Section, version: int) -> dict[str, Any]:
    """The sections version 3 brought, by SceneObject field; for an older file, what it was drawn with."""
    if version < OBJECT_STATE_VERSION:
        for key in OBJECT_STATE_KEYS:
            if key in top.values:
                top.fail(key, _('needs "version": {since} (version {version} has no {key}); write "version": '
                                '{since}').format(since=OBJECT_STATE_VERSION, version=version, key=key))
        return _object_state_before_version_3()
    return _read_object_sections(top, _TRANSFORM_KEYS, PATTERNS_BEFORE_VERSION_4)


def _read_object_sections(top: Section, transform_keys: tuple[str, ...],
                          patterns: tuple[VertexColorPattern, ...] = VERTEX_COLOR_PATTERNS) -> dict[str, Any]:
    color_material = top.section("color_material", _COLOR_MATERIAL_KEYS)
    vertex_color = top.section("vertex_color", _VERTEX_COLOR_KEYS)
    transform = top.section("transform", transform_keys)
    faces = top.section("faces", _FACES_KEYS)
    cm, vc, tr, fa = ColorMaterial(), VertexColor(), Transform(), Faces()
    return {
        "color_material": ColorMaterial(
            enabled=color_material.boolean("enabled", cm.enabled),
            face=color_material.choice("face", cm.face, COLOR_MATERIAL_FACES),
            mode=color_material.choice("mode", cm.mode, COLOR_MATERIAL_MODES)),
        "vertex_color": VertexColor(
            pattern=vertex_color.choice("pattern", vc.pattern, patterns),
            color=vertex_color.color("color", vc.color),
            second_color=vertex_color.color("second_color", vc.second_color)),
        "transform": Transform(
            steps=_read_steps(transform) if "steps" in transform_keys else [],
            scale=transform.vector("scale", tr.scale, (3,), _SCALE, check_scale),
            rotation_axis=transform.vector("rotation_axis", tr.rotation_axis, (3,), _DIRECTION, check_direction),
            rotation_deg=transform.number("rotation_deg", tr.rotation_deg),
            normals=transform.choice("normals", tr.normals, NORMAL_RULES)),
        "faces": Faces(front_face=faces.choice("front_face", fa.front_face, FRONT_FACES),
                       cull_face=faces.choice("cull_face", fa.cull_face, CULL_FACES)),
    }


def _object_state_before_version_3() -> dict[str, Any]:
    """The migration of a version 1 or 2 file: the object state every Lighting Lab before version 3 drew with.
    No ColorMaterial (the vertex colour white, unused while lighting is on), the object untransformed, each
    normal renormalised in eye space (as GL_NORMALIZE: what those versions' numpy, shaders and C export did),
    glFrontFace(GL_CCW) and no culling."""
    return {"color_material": ColorMaterial(enabled=False), "vertex_color": VertexColor(),
            "transform": Transform(scale=[1.0, 1.0, 1.0], rotation_deg=0.0, normals="normalize"),
            "faces": Faces(front_face="ccw", cull_face="none")}


def _check_format_and_version(source: str, data: dict[str, object]) -> int:
    """Checked before anything else: a newer file may hold keys this version does not know. Returns the
    file's version."""
    if "format" not in data:
        _fail(source, "format", _('missing; a Lighting Lab preset starts with "format": "{format}"').format(
            format=FORMAT))
    if data["format"] != FORMAT:
        _fail(source, "format", _('{value} is not "{format}", so this is not a Lighting Lab preset; choose a '
                                  "preset file").format(value=describe(data["format"]), format=FORMAT))
    if "version" not in data:
        _fail(source, "version", _('missing; add "version": {first}').format(first=FIRST_VERSION))
    version = data["version"]
    if isinstance(version, bool) or not isinstance(version, int):
        _fail(source, "version", _('{value} is not an integer; write "version": {first} (no quotes)').format(
            value=describe(version), first=FIRST_VERSION))
    if version > VERSION:
        _fail(source, "version", _("{version} is from a newer Lighting Lab (this one reads versions "
                                   "{first}–{last}); upgrade Lighting Lab to open this preset").format(
            version=version, first=FIRST_VERSION, last=VERSION))
    if version < FIRST_VERSION:
        _fail(source, "version", _('{version} is not allowed; the first version is {first}, write "version": '
                                   "{first}").format(version=version, first=FIRST_VERSION))
    return version


def _read_materials(section: Section) -> Materials:
    """A missing face takes GL's default material (the back does not copy the front)."""
    return Materials(
        front=_read_material(section.section("front", _MATERIAL_KEYS)),
        back=_read_material(section.section("back", _MATERIAL_KEYS)),
    )


def _read_material(section: Section) -> Material:
    default = Material()
    return Material(
        emission=section.color("emission", default.emission),
        ambient=section.color("ambient", default.ambient),
        diffuse=section.color("diffuse", default.diffuse),
        specular=section.color("specular", default.specular),
        shininess=section.number("shininess", default.shininess, _in_range(_SHININESS_RANGE)),
    )


def _read_light_model(section: Section) -> LightModel:
    default = LightModel()
    return LightModel(
        ambient=section.color("ambient", default.ambient),
        local_viewer=section.boolean("local_viewer", default.local_viewer),
        two_side=section.boolean("two_side", default.two_side),
        color_control=section.choice("color_control", default.color_control, COLOR_CONTROLS),
    )


def _read_lights(top: Section) -> list[Light]:
    """Entry i is GL_LIGHTi, enabled unless it says otherwise; unlisted lights keep GL's defaults (off)."""
    lights = [default_light(i) for i in range(MAX_LIGHTS)]
    entries = top.values.get("lights", [])
    if not isinstance(entries, list):
        _fail(top.source, "lights", _("{value} is not an array; write a list of light objects [{{...}}]").format(
            value=describe(entries)))
    if len(entries) > MAX_LIGHTS:
        _fail(top.source, "lights", _("has {count} entries; GL has {lights} lights (GL_LIGHT0..7), remove {extra}"
                                      ).format(count=len(entries), lights=MAX_LIGHTS, extra=len(entries) - MAX_LIGHTS))
    for index, entry in enumerate(entries):
        lights[index] = _read_light(Section(top.source, f"lights[{index}]", entry, _LIGHT_KEYS), index)
    return lights


def _read_light(section: Section, index: int) -> Light:
    default = default_light(index)
    light = Light(
        enabled=section.boolean("enabled", True),
        space=section.choice("space", default.space, SPACES),
        position=section.vector("position", default.position, (4,), _POSITION, check_position),
        ambient=section.color("ambient", default.ambient),
        diffuse=section.color("diffuse", default.diffuse),
        specular=section.color("specular", default.specular),
        spot_direction=section.vector(
            "spot_direction", default.spot_direction, (3,), _DIRECTION, check_direction
        ),
        spot_exponent=section.number("spot_exponent", default.spot_exponent, _in_range(_SPOT_EXPONENT_RANGE)),
        spot_cutoff=section.number("spot_cutoff", default.spot_cutoff, check_spot_cutoff),
        **{key: section.number(key, getattr(default, key), check_attenuation_factor) for key in ATTENUATION_KEYS},
    )
    if check_attenuation(light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation):
        section.fail("", _(ALL_ZERO_ATTENUATION))  # each factor alone passed, so the three are all 0
    return light


def _read_terms(section: Section) -> Terms:
    default = Terms()
    return Terms(**{name: section.boolean(name, getattr(default, name)) for name in TERM_NAMES})


def _read_view(section: Section, version: int) -> View:
    default = View()
    shading = section.choice("shading", default.shading, SHADINGS)
    since = SHADING_SINCE_VERSION.get(shading, FIRST_VERSION)
    if since > version:
        older = [name for name in SHADINGS if SHADING_SINCE_VERSION.get(name, FIRST_VERSION) <= version]
        section.fail("shading", f'"{shading}" needs "version": {since} (version {version} has '
                     f'{_quoted(older, quote=chr(34))} only); write "version": {since}')
    return View(shading=shading, background=section.vector("background", default.background, (3,), _RGB))


def _read_camera(section: Section) -> Camera:
    default = Camera()
    camera = Camera(
        eye=section.vector("eye", default.eye, (3,), _DIRECTION),
        target=section.vector("target", default.target, (3,), _DIRECTION),
        up=section.vector("up", default.up, (3,), _DIRECTION, check_direction),
        fov_y_deg=section.number("fov_y_deg", default.fov_y_deg, check_fov),
        near=section.number("near", default.near, check_near),
        far=section.number("far", default.far),
    )
    problem = check_far(camera.near, camera.far)
    if problem is not None and "far" not in section.values:
        section.fail("near", _("{near} is not allowed; near must be less than far ({far}, the default), or give a "
                               "larger far").format(near=_number_text(camera.near), far=_number_text(camera.far)))
    if problem is not None:
        section.fail("far", problem)
    _check_look_at(section, camera)
    return camera


def _check_look_at(section: Section, camera: Camera) -> None:
    """The look-at's rules that relate its vectors: the target is not the eye, up is not along the view."""
    problem = check_target(camera.eye, camera.target)
    if problem is not None:
        section.fail("target", problem)
    problem = check_up(camera.eye, camera.target, camera.up)
    if problem is not None:
        section.fail("up", problem)


def _read_camera_4(section: Section) -> Camera:
    """Version 4's camera: the look-at or a view matrix, the projection as its GL call's numbers, the viewport."""
    default = Camera()
    raw = section.values.get("projection", {})
    kind_value = raw.get("kind", "perspective") if isinstance(raw, dict) else "perspective"
    keys = _projection_keys(kind_value)
    projection = section.section("projection", keys)
    camera = Camera(
        eye=section.vector("eye", default.eye, (3,), _DIRECTION),
        target=section.vector("target", default.target, (3,), _DIRECTION),
        up=section.vector("up", default.up, (3,), _DIRECTION, check_direction),
        projection=projection.choice("kind", default.projection, PROJECTIONS),
    )
    if camera.projection == "matrix":
        if "matrix" not in projection.values:
            projection.fail("matrix", _("is missing; a \"matrix\" projection needs it: write {meaning}").format(
                meaning=_(_MATRIX)))
        camera.projection_matrix = projection.vector("matrix", [], (16,), _MATRIX)
    else:
        for key in keys[1:]:
            setattr(camera, key, projection.number(key, getattr(default, key)))
    for key, problem in projection_checks(camera):
        if problem is not None:
            projection.fail("matrix" if key == "projection_matrix" else key, problem)
    if "view_matrix" in section.values:
        camera.view_matrix = section.vector("view_matrix", [], (16,), _MATRIX, check_view_matrix)
    if "viewport" in section.values:
        value = section.values["viewport"]
        if not isinstance(value, list) or check_viewport(value) is not None:
            section.fail("viewport", check_viewport(value if isinstance(value, list) else []) or "")
        camera.viewport = [int(v) for v in value]
    _check_look_at(section, camera)
    return camera


def _projection_keys(kind: object) -> tuple[str, ...]:
    """The keys of version 4's `projection` object of this kind: its GL call's numbers."""
    if kind == "matrix":
        return _MATRIX_KEYS
    return _BOX_KEYS if kind in ("frustum", "ortho") else _PERSPECTIVE_KEYS


def _in_range(bounds: tuple[float, float]) -> _Check:
    return lambda value: check_range(value, *bounds)


class Section:
    """One JSON object of a preset, read key by key; every error names the key's field path."""

    def __init__(self, source: str, path: str, value: object, keys: Sequence[str]) -> None:
        if not isinstance(value, dict):
            _fail(source, path, _("{value} is not an object; write {{...}} with keys such as {keys}").format(
                value=describe(value), keys=_quoted(keys[:3])))
        for key in value.duplicates if isinstance(value, _JsonObject) else ():
            _fail(source, _join(path, key), _("appears twice in one object; keep one of them"))
        for key in value:
            if key not in keys:
                _fail(source, _join(path, key), unknown_key_rule(key, keys))
        self.source = source
        self.path = path
        self.values: dict[str, object] = value

    def fail(self, key: str, rule: str) -> NoReturn:
        _fail(self.source, _join(self.path, key) if key else self.path, rule)

    def section(self, key: str, keys: Sequence[str]) -> Section:
        """The object under key; an empty one (all defaults) when the key is missing."""
        return Section(self.source, _join(self.path, key), self.values.get(key, {}), keys)

    def number(self, key: str, default: float, check: _Check | None = None) -> float:
        if key not in self.values:
            return default
        return _number(self.source, _join(self.path, key), self.values[key], check)

    def integer(self, key: str, default: int, check: _Check) -> int:
        if key not in self.values:
            return default
        value = self.values[key]
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(key, _("{value} is not an integer; write a whole number, no decimal point").format(
                value=describe(value)))
        problem = check(value)
        if problem is not None:
            self.fail(key, problem)
        return value

    def boolean(self, key: str, default: bool) -> bool:
        if key not in self.values:
            return default
        value = self.values[key]
        if not isinstance(value, bool):
            self.fail(key, _("{value} is not true or false; write true or false (no quotes)").format(
                value=describe(value)))
        return value

    def string(self, key: str, default: str) -> str:
        if key not in self.values:
            return default
        value = self.values[key]
        if not isinstance(value, str):
            self.fail(key, _("{value} is not a string; write text in double quotes").format(value=describe(value)))
        try:
            value.encode("utf-8")
        except UnicodeEncodeError as error:
            self.fail(key, _("holds an unpaired UTF-16 surrogate ({code}) at character {position}, which UTF-8 "
                             "cannot store; remove it").format(code=f"\\u{ord(value[error.start]):04x}",
                                                               position=error.start))
        return value

    def choice(self, key: str, default: _Choice, allowed: tuple[_Choice, ...]) -> _Choice:
        if key not in self.values:
            return default
        value = self.values[key]
        for option in allowed:
            if isinstance(value, str) and value == option:
                return option
        self.fail(key, _("{value} is not allowed; use one of {choices}").format(
            value=describe(value), choices=_quoted(allowed, quote=chr(34))))

    def color(self, key: str, default: list[float]) -> list[float]:
        rgba = self.vector(key, default, (4, 3), _COLOR)
        return rgba if len(rgba) == 4 else [*rgba, 1.0]

    def vector(
        self, key: str, default: list[float], lengths: tuple[int, ...], meaning: str,
        check: Callable[[list[float]], str | None] | None = None,
    ) -> list[float]:
        if key not in self.values:
            return list(default)
        path = _join(self.path, key)
        value = self.values[key]
        if not isinstance(value, list):
            _fail(self.source, path, _("{value} is not an array; write {meaning}").format(
                value=describe(value), meaning=_(meaning)))
        if len(value) not in lengths:
            _fail(self.source, path, ngettext("has {count} entry; write {meaning}", "has {count} entries; write "
                                              "{meaning}", len(value)).format(count=len(value), meaning=_(meaning)))
        vector = [_number(self.source, f"{path}[{i}]", v) for i, v in enumerate(value)]
        problem = check(vector) if check is not None else None
        if problem is not None:
            _fail(self.source, path, problem)
        return vector


def _number(source: str, path: str, value: object, check: _Check | None = None) -> float:
    """A finite JSON number (int or float, never true/false), returned as a float."""
    if isinstance(value, _NonFinite):
        _fail(source, path, _("{value} is not allowed; presets hold finite numbers only, write a number").format(
            value=value.text))
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(source, path, _("{value} is not a number; write a number such as 0.5 (no quotes)").format(
            value=describe(value)))
    try:
        number = float(value)
    except OverflowError:
        number = math.copysign(math.inf, value)
    problem = check_finite(number)
    if problem is not None:
        _fail(source, path, problem)
    problem = check(value) if check is not None else None
    if problem is not None:
        _fail(source, path, problem)
    return number


# ---- writing ----


SCHEMA_NAME = "preset.schema.json"  # the JSON Schema (draft 2020-12) of this format, in the presets folder


def schema_path() -> Path:
    """The JSON Schema shipped with Lighting Lab (presets/preset.schema.json; inside the package when installed)."""
    return presets_dir() / SCHEMA_NAME


def schema_reference(path: str | os.PathLike[str]) -> str:
    """The `$schema` value for a preset saved at `path`: "./preset.schema.json" if the folder holds a copy
    of the schema (a teacher's shared folder); relative ("./…", "../…") inside Lighting Lab's own presets
    folder, so the shipped presets move with it; else the file:// URI of the installed schema."""
    schema = schema_path().resolve()
    folder = Path(os.path.realpath(path)).parent
    if (folder / SCHEMA_NAME).is_file():
        return f"./{SCHEMA_NAME}"
    if folder.is_relative_to(schema.parent):
        relative = os.path.relpath(schema, folder).replace(os.sep, "/")
        return relative if relative.startswith("../") else f"./{relative}"
    return schema.as_uri()


def is_preset_name(name: str) -> bool:
    """A preset's file name: a .json file that is not a JSON Schema (*.schema.json)."""
    return name.endswith(".json") and not name.endswith(".schema.json")


CHALLENGES_FOLDER = "challenges"  # challenge sets (core/challenges.py) live there, not presets: never listed


def preset_files(folder: Path) -> list[Path]:
    """The preset files under `folder`, sorted, but those in CHALLENGES_FOLDER folders (the shipped library; the
    browser walks folders with bounds, in core/preset_folders)."""
    return sorted(path for path in folder.rglob("*.json") if is_preset_name(path.name)
                  and CHALLENGES_FOLDER not in path.relative_to(folder).parts[:-1])


def dumps(scene: Scene, schema: str | None = None) -> str:
    """The scene as preset JSON text with every key, all 8 lights, 2-space indent and a final newline.

    schema: the `$schema` value (an editor's link to the JSON Schema); defaults to the installed schema's
    file:// URI. Raises PresetError naming the field if the scene holds an illegal value.
    loads(dumps(s)) == s exactly.
    """
    return _dumps(scene, "<scene>", schema_path().resolve().as_uri() if schema is None else schema)


def save(scene: Scene, path: str | os.PathLike[str]) -> None:
    """Write the scene to a preset file atomically: a temporary file in its folder, renamed over the target.

    On any error the target is left as it was and the temporary file is removed. Raises PresetError if the
    scene holds an illegal value or the file cannot be written.
    """
    source = os.fsdecode(path)
    data = _dumps(scene, source, schema_reference(path)).encode("utf-8")
    folder = os.path.dirname(os.path.realpath(path))
    if not os.path.isdir(folder):
        _fail(source, "", _("the folder {folder} does not exist; create it or choose another folder").format(
            folder=folder))
    there = scene.copy()  # the scene as the saved file will hold it: its mesh files' paths start from its folder
    there.folder = os.path.dirname(os.path.abspath(path))
    check_mesh_files(there, source, _("is not in the folder the preset is saved to ({reason}); copy the mesh file "
                                      "there first, or save the preset next to it"))
    check_scene_size(there, source)
    try:
        atomic_write_bytes(path, data)
    except OSError as error:
        reason = error.strerror or str(error)
        rule = _file_problem(error, _("is {kind}, not a file to save into; choose another file name")) or _(
            "cannot be written ({reason}); check that the folder is writable and the disk is not full, or choose "
            "another place").format(reason=reason)
        raise PresetError(source, "", rule) from error


def _dumps(scene: Scene, source: str, schema: str) -> str:
    if len(scene.lights) != MAX_LIGHTS:
        _fail(source, "lights", _("the scene holds {count} lights; a scene holds exactly {lights}").format(
            count=len(scene.lights), lights=MAX_LIGHTS))
    data = {"$schema": schema, **_scene_to_json(scene)}
    read_scene(source, data)  # the same rules as loading: an illegal value is never written
    return _format_json(data) + "\n"


def written_version(scene: Scene) -> int:
    """The lowest format version that holds `scene`: 4 where it has several objects or anything else version 4
    brought (needs_version_4), 3 where its object state differs from what version 1 and 2 files were drawn with,
    else 2 where it is shaded flat, else 1."""
    if needs_version_4(scene):
        return OBJECTS_VERSION
    before = _object_state_before_version_3()
    if any(getattr(scene.objects[0], key) != value for key, value in before.items()):
        return OBJECT_STATE_VERSION
    return SHADING_SINCE_VERSION.get(scene.view.shading, FIRST_VERSION)


def needs_version_4(scene: Scene) -> bool:
    """Whether the scene holds what only version 4 can say: several objects, an object's name, a shape that is
    not one of the app's, modelview steps, an unlit object, the mesh's own vertex colours ("mesh", which only a
    mesh file's shape has anyway); glFrustum, glOrtho or a loaded projection matrix, a view matrix, a viewport."""
    camera = scene.camera
    if len(scene.objects) != 1 or camera.projection != "perspective" or camera.view_matrix is not None \
            or camera.viewport is not None:
        return True
    item = scene.objects[0]
    return bool(item.name or item.shape.kind not in OBJECTS or item.transform.steps or not item.lighting
                or item.vertex_color.pattern == MESH_COLORS)


def _scene_to_json(scene: Scene) -> dict[str, object]:
    version = written_version(scene)
    model, view, camera = scene.light_model, scene.view, scene.camera
    head: dict[str, object] = {
        "format": FORMAT,
        "version": version,
        "name": scene.name,
        "notes": scene.notes,
    }
    lighting = {
        "light_model": {
            "ambient": _out(model.ambient), "local_viewer": model.local_viewer, "two_side": model.two_side,
            "color_control": model.color_control,
        },
        "lights": [_light_to_json(light) for light in scene.lights],
        "terms": {name: getattr(scene.terms, name) for name in TERM_NAMES},
    }
    if version >= OBJECTS_VERSION:
        return {**head, **lighting, "view": {"shading": view.shading, "background": _out(view.background)},
                "camera": _camera_to_json_4(camera), "objects": [_object_to_json(item) for item in scene.objects]}
    item = scene.objects[0]
    return {
        **head,
        "material": _materials_to_json(item.material),
        **lighting,
        "view": {
            "object": item.shape.kind, "shading": view.shading, "tessellation": _out(item.shape.tessellation),
            "background": _out(view.background),
        },
        "camera": {key: _out(getattr(camera, key)) for key in _CAMERA_KEYS},
        **(_object_state_to_json(item, _TRANSFORM_KEYS) if version >= OBJECT_STATE_VERSION else {}),
    }


def _object_state_to_json(item: SceneObject, transform_keys: tuple[str, ...]) -> dict[str, object]:
    """Version 3's sections, every key; an older version's file leaves them out (its version says them)."""
    transform = {key: _out(getattr(item.transform, key)) for key in transform_keys if key != "steps"}
    if "steps" in transform_keys:
        transform = {"steps": [{step.call: _out(step.values)} for step in item.transform.steps], **transform}
    return {
        "color_material": {key: getattr(item.color_material, key) for key in _COLOR_MATERIAL_KEYS},
        "vertex_color": {key: _out(getattr(item.vertex_color, key)) for key in _VERTEX_COLOR_KEYS},
        "transform": transform,
        "faces": {key: getattr(item.faces, key) for key in _FACES_KEYS},
    }


def _object_to_json(item: SceneObject) -> dict[str, object]:
    return {"name": item.name, "shape": _shape_to_json(item.shape), "material": _materials_to_json(item.material),
            **_object_state_to_json(item, _TRANSFORM_KEYS_WITH_STEPS), "lighting": item.lighting}


def _shape_to_json(shape: Shape) -> dict[str, object]:
    if shape.kind in SHAPE_CALLS:
        return {"kind": shape.kind, **{p.name: _out(shape.parameters.get(p.name)) for p in SHAPE_CALLS[shape.kind]}}
    if shape.kind == MESH_FILE:
        return {"kind": shape.kind, "path": shape.path, "part": shape.part}
    return {"kind": shape.kind, "tessellation": _out(shape.tessellation)}


def _camera_to_json_4(camera: Camera) -> dict[str, object]:
    data: dict[str, object] = {key: _out(getattr(camera, key)) for key in ("eye", "target", "up")}
    if camera.view_matrix is not None:
        data["view_matrix"] = _out(camera.view_matrix)
    if camera.projection == "matrix":
        data["projection"] = {"kind": camera.projection, "matrix": _out(camera.projection_matrix)}
    else:
        keys = _projection_keys(camera.projection)
        data["projection"] = {"kind": camera.projection, **{key: _out(getattr(camera, key)) for key in keys[1:]}}
    if camera.viewport is not None:
        data["viewport"] = list(camera.viewport)
    return data


def _materials_to_json(materials: Materials) -> dict[str, object]:
    return {"front": _material_to_json(materials.front), "back": _material_to_json(materials.back)}


def _material_to_json(material: Material) -> dict[str, object]:
    return {key: _out(getattr(material, key)) for key in _MATERIAL_KEYS}


def _light_to_json(light: Light) -> dict[str, object]:
    return {key: light.enabled if key == "enabled" else _out(getattr(light, key)) for key in _LIGHT_KEYS}


def _out(value: object) -> object:
    """A scene value for JSON: integral floats as ints (1.0 → 1; exact, since loads makes them floats again).

    Non-numbers, booleans and non-finite numbers pass unchanged so that validation names them.
    """
    if isinstance(value, list | tuple):
        return [_out(v) for v in value]
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    number = float(value)
    negative_zero = number == 0.0 and math.copysign(1.0, number) < 0.0  # kept as -0.0, not 0
    if number.is_integer() and abs(number) < 2.0**53 and not negative_zero:
        return int(number)
    return number


def _format_json(value: object, depth: int = 0) -> str:
    """JSON with objects and lists of objects one item per line, and lists of numbers on one line."""
    inner = "  " * (depth + 1)
    if isinstance(value, dict) and len(value) == 1 and all(isinstance(v, list) for v in value.values()):
        return json.dumps(value, ensure_ascii=False, allow_nan=False)  # a modelview step: {"rotate": [90, 1, 0, 0]}
    if isinstance(value, dict) and value:
        items = [f"{inner}{json.dumps(k, ensure_ascii=False)}: {_format_json(v, depth + 1)}"
                 for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * depth + "}"
    if isinstance(value, list) and any(isinstance(v, dict | list) for v in value):
        items = [inner + _format_json(v, depth + 1) for v in value]
        return "[\n" + ",\n".join(items) + "\n" + "  " * depth + "]"
    return json.dumps(value, ensure_ascii=False, allow_nan=False)


# ---- messages ----


def _fail(source: str, path: str, rule: str) -> NoReturn:
    raise PresetError(source, path, rule)


def _join(path: str, key: str) -> str:
    segment = key if key.isidentifier() else f"[{json.dumps(key, ensure_ascii=False)}]"
    return segment if not path else f"{path}{segment}" if segment.startswith("[") else f"{path}.{segment}"


def close_key(key: str, keys: Sequence[str]) -> str | None:
    """The key of `keys` that `key` was most likely meant to be (a typo, another case, an abbreviation), or None."""
    close = difflib.get_close_matches(key, keys, n=1) or difflib.get_close_matches(key.lower(), keys, n=1)
    if not close and len(key) >= 3:  # an abbreviation: "fov" for "fov_y_deg"
        close = [known for known in keys if known.startswith(key.lower())]
        close = close if len(close) == 1 else []
    return close[0] if close else None


def unknown_key_rule(key: str, keys: Sequence[str]) -> str:
    guess = close_key(key, keys)
    if guess is not None:
        return _("unknown key; did you mean '{key}'?").format(key=guess)
    return _("unknown key; the keys here are {keys}").format(keys=_quoted(keys))


def _quoted(words: Sequence[str], quote: str = "'") -> str:
    return ", ".join(f"{quote}{word}{quote}" for word in words)


def describe(value: object) -> str:
    """A short JSON-like picture of a value for a message: "10", true, null, an array, an object."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, _NonFinite):
        return value.text
    if isinstance(value, str):
        return json.dumps(value if len(value) <= 40 else value[:40] + "…", ensure_ascii=False)
    if isinstance(value, int | float):
        return _number_text(value)
    if isinstance(value, dict):
        return _("an object")
    if isinstance(value, list):
        return _("an array")
    return _("a {type}").format(type=type(value).__name__)


def _number_text(value: float) -> str:
    """A number as written: 120 for 120.0, so messages echo what the user typed."""
    if isinstance(value, int) and value.bit_length() > 128:
        return _("a huge integer")
    if isinstance(value, float) and value.is_integer() and abs(value) < 1e16:
        return str(int(value))
    return repr(value)


def _file_problem(error: OSError, not_a_file: str) -> str | None:
    """The rule for a path that is no regular file (`not_a_file`: the whole rule, translated, with {kind} for
    what the path is), or None for other errors."""
    if isinstance(error, NotARegularFile):
        return not_a_file.format(kind=error.kind)
    if is_symlink_loop(error):
        return _("is a symbolic link loop (the link leads back to itself); fix or remove the link, or choose the "
                 "file it should point to")
    return None
