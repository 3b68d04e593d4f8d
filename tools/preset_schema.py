"""Write the parts of presets/preset.schema.json that the model's tables make: `$defs.shape`, one alternative per
shape (the app's own, each GLUT and GLU call of model.SHAPE_CALLS with its parameters' ranges and defaults, a mesh
file), and the vertex colour patterns of versions 1–3 and of version 4's objects, with version 4's rule that
"mesh" (a mesh file's own colours) needs a mesh file's shape. tests/test_objects.py fails while the file and the
tables disagree; run `python -m tools.preset_schema`.
"""

from __future__ import annotations

import json
from typing import Any

from app.core.model import MESH_COLORS, MESH_FILE, OBJECTS, SHAPE_CALLS, TESSELLATION_RANGE, VERTEX_COLOR_PATTERNS
from app.core.presets import PATTERNS_BEFORE_VERSION_4, schema_path

LINE = 118  # a value fits on one line up to this width, as the rest of the file is laid out


def shape_definition() -> dict[str, Any]:
    """The JSON Schema of an object's "shape"."""
    own = {"type": "object", "additionalProperties": False, "required": ["kind"],
           "properties": {"kind": {"enum": list(OBJECTS)},
                          "tessellation": {"type": "integer", "minimum": TESSELLATION_RANGE[0],
                                           "maximum": TESSELLATION_RANGE[1]}},
           "description": "one of Lighting Lab's own shapes, fitted into the unit sphere"}
    calls = []
    for call, parameters in SHAPE_CALLS.items():
        properties: dict[str, Any] = {"kind": {"const": call}}
        for parameter in parameters:
            low = "exclusiveMinimum" if parameter.above_low else "minimum"
            number = int if parameter.integer else float
            properties[parameter.name] = {"type": "integer" if parameter.integer else "number",
                                          low: number(parameter.low), "maximum": number(parameter.high),
                                          "description": f"default {parameter.default:g}"}
        calls.append({"type": "object", "additionalProperties": False, "required": ["kind"], "properties": properties,
                      "description": f"{call}({', '.join(p.name for p in parameters)}), in that call's own object "
                                     "space and winding"})
    mesh_file = {"type": "object", "additionalProperties": False, "required": ["kind", "path"], "properties": {
        "kind": {"const": "mesh_file"},
        "path": {"type": "string", "minLength": 1,
                 "not": {"anyOf": [{"pattern": "^[/\\\\]"}, {"pattern": "^.:"},
                                   {"pattern": "(^|[/\\\\])\\.\\.([/\\\\]|$)"}]},
                 "description": "a Wavefront OBJ file, relative to the preset's folder and inside it"},
        "part": {"type": "string", "description": "the MTL material whose faces this object draws; \"\" for the faces "
                                                 "before any usemtl"}},
        "description": "a part of a mesh file"}
    return {"oneOf": [own, *calls, mesh_file],
            "description": "What the object draws; default {\"kind\": \"sphere\", \"tessellation\": 64}."}


def pattern_definition(version_4: bool) -> dict[str, Any]:
    """The JSON Schema of vertex_color.pattern: in a version 4 object, or in a file of versions 1–3."""
    return {"enum": list(VERTEX_COLOR_PATTERNS if version_4 else PATTERNS_BEFORE_VERSION_4),
            "description": "default single" + (f"; {MESH_COLORS}: the mesh file's own colour of each vertex (v x y z r "
                                               "g b), a mesh file's shape only" if version_4 else "")}


def mesh_colors_rule() -> dict[str, Any]:
    """A version 4 object's rule: the pattern "mesh" needs a mesh file's shape (model.object_problem)."""
    return {"if": {"required": ["vertex_color"], "properties": {"vertex_color": {
                "required": ["pattern"], "properties": {"pattern": {"const": MESH_COLORS}}}}},
            "then": {"required": ["shape"], "properties": {"shape": {
                "required": ["kind"], "properties": {"kind": {"const": MESH_FILE}}}},
                "description": f"{MESH_COLORS}: the mesh file's colours, which only a mesh file has"}}


def formatted(value: object, depth: int = 0, key_width: int = 0) -> str:
    """JSON laid out as the schema file is: a value on one line where it fits, else one item per line."""
    line = json.dumps(value, ensure_ascii=False)
    if len(line) + 2 * depth + key_width <= LINE or not isinstance(value, dict | list) or not value:
        return line
    inner = "  " * (depth + 1)
    if isinstance(value, dict):
        items = [f"{inner}{json.dumps(key, ensure_ascii=False)}: {formatted(item, depth + 1, len(key) + 4)}"
                 for key, item in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + "  " * depth + "}"
    return "[\n" + ",\n".join(inner + formatted(item, depth + 1) for item in value) + "\n" + "  " * depth + "]"


def main() -> None:
    path = schema_path()
    schema = json.loads(path.read_text(encoding="utf-8"))
    defs = schema["$defs"]
    defs["shape"] = shape_definition()
    defs["versions_1_to_3"]["properties"]["vertex_color"]["properties"]["pattern"] = pattern_definition(False)
    defs["object"]["properties"]["vertex_color"]["properties"]["pattern"] = pattern_definition(True)
    defs["object"]["allOf"] = [mesh_colors_rule()]
    path.write_text(formatted(schema) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
