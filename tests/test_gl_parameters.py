"""The one table of GL lighting parameters (app/core/gl_parameters.py): a row for each parameter the C export
writes, each with its term, symbol and help text; the C export and the Code view name the same symbol and term
for each because both read the row (a changed row changes both); the preset reader's keys and ranges, the
uniform block's members and the JSON Schema's ranges are the table's."""

from __future__ import annotations

import dataclasses
import json
import re
from typing import Any

import pytest

from app.core import code_tokens, export_c, gl_parameters, help_text, presets
from app.core.gl_parameters import PARAMETERS, GlParameter
from app.core.model import (
    COLOR_CONTROLS,
    MAX_MAGNITUDE,
    TERM_NAMES,
    LightModel,
    Material,
    Scene,
    default_light,
    opengl_defaults,
)
from app.gpu import uniforms
from tests.conftest import PRESETS

SCHEMA = json.loads(presets.schema_path().read_text(encoding="utf-8"))
_CALL = re.compile(r"^\s*(glMaterialfv?|glLightfv?|glLightModel[fi]v?)\((.*)\);\s*/\* (.*) \*/$")

# The term each parameter belongs to: the switch whose "off" the C export writes as GL state in its place
# (export_c.TERM_AS_GL_STATE). s_rli is in spot_i alone (eq. 2.5), so it is the spot term's, as c_rli is.
EXPECTED_TERMS = {
    ("material", "emission"): "emission", ("material", "ambient"): None, ("material", "diffuse"): None,
    ("material", "specular"): None, ("material", "shininess"): None,
    ("light", "position"): None, ("light", "ambient"): "ambient", ("light", "diffuse"): "diffuse",
    ("light", "specular"): "specular", ("light", "spot_direction"): "spot", ("light", "spot_exponent"): "spot",
    ("light", "spot_cutoff"): "spot", ("light", "constant_attenuation"): "attenuation",
    ("light", "linear_attenuation"): "attenuation", ("light", "quadratic_attenuation"): "attenuation",
    ("light_model", "ambient"): "global_ambient", ("light_model", "local_viewer"): None,
    ("light_model", "two_side"): None, ("light_model", "color_control"): None,
}


def everything_set() -> Scene:
    """A scene in which every GL parameter differs from GL's initial value, so that the snippet writes each."""
    scene = opengl_defaults()
    scene.material.front = Material([0.1, 0.0, 0.0, 1.0], [0.3, 0.2, 0.1, 1.0], [0.7, 0.5, 0.3, 0.9],
                                    [0.8, 0.8, 0.8, 1.0], 30.0)
    scene.material.back = Material([0.0, 0.1, 0.0, 1.0], [0.1, 0.1, 0.3, 1.0], [0.2, 0.3, 0.9, 1.0],
                                   [0.5, 0.5, 0.5, 1.0], 12.0)
    scene.light_model = LightModel([0.1, 0.1, 0.15, 1.0], True, True, "separate_specular_color")
    light = scene.lights[2]
    light.enabled, light.space, light.position = True, "world", [0.5, 2.0, 1.0, 1.0]
    light.ambient, light.diffuse, light.specular = [0.1, 0.0, 0.1, 1.0], [0.9, 0.8, 0.7, 1.0], [0.5, 0.5, 0.4, 1.0]
    light.spot_direction, light.spot_exponent, light.spot_cutoff = [0.0, -1.0, -0.3], 6.0, 40.0
    light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 0.5, 0.2, 0.05
    return scene


def written(scene: Scene) -> list[tuple[str, str, str, str]]:
    """Every (function, target, pname, comment) of a glMaterial/glLight/glLightModel call in the snippet."""
    found = []
    for line in export_c.c_snippet(scene).splitlines():
        match = _CALL.match(line)
        if match:
            arguments = [argument.strip() for argument in match[2].split(",")]
            target, pname = ("", arguments[0]) if match[1].startswith("glLightModel") else arguments[:2]
            found.append((match[1], target, pname, match[3]))
    return found


def _owner(function: str) -> gl_parameters.Owner:
    return "material" if function.startswith("glMaterial") else "light_model" if "Model" in function else "light"


def test_the_table_has_one_row_for_each_parameter_the_export_writes() -> None:
    rows = {(row.owner, row.gl_name): row for row in PARAMETERS}
    assert len(rows) == len(PARAMETERS), "one row per (owner, GL name)"
    assert len({(row.owner, row.attribute) for row in PARAMETERS}) == len(PARAMETERS)
    scenes = [everything_set(), *(presets.load(path) for path in presets.preset_files(PRESETS))]
    seen = set()
    for scene in scenes:
        for function, _, pname, _ in written(scene):
            assert (_owner(function), pname) in rows, f"{function}({pname}) has no row"
            seen.add((_owner(function), pname))
    assert seen == set(rows), f"rows the export never writes: {set(rows) - seen}"


def test_each_row_is_a_field_of_its_owner_with_gl_s_default_type() -> None:
    owners = {"material": Material(), "light": default_light(1), "light_model": LightModel()}
    for row in PARAMETERS:
        value = getattr(owners[row.owner], row.attribute)
        kind = {"colour": list, "position": list, "direction": list, "boolean": bool, "choice": str}.get(row.rule,
                                                                                                         float)
        assert isinstance(value, kind), row
        if row.rule == "choice":
            assert row.choices == COLOR_CONTROLS and set(row.choices) == set(gl_parameters.CHOICE_GL_NAMES)


def test_the_term_of_each_row() -> None:
    assert {(row.owner, row.attribute): row.term for row in PARAMETERS} == EXPECTED_TERMS
    assert {row.term for row in PARAMETERS} - {None} == set(TERM_NAMES) == set(export_c.TERM_AS_GL_STATE)


@pytest.mark.parametrize("row", [row for row in PARAMETERS if row.term is not None], ids=lambda row: row.help_key)
def test_a_term_off_replaces_its_parameters_by_derived_gl_state(row: GlParameter) -> None:
    """With the row's term off the export does not write the scene's value for it (a derived 0, 1-0-0 or 180, or
    nothing at all), and the Code view binds no number to it."""
    scene = everything_set()
    setattr(scene.terms, row.term or "", False)
    for function, target, pname, comment in written(scene):
        if (_owner(function), pname) == (row.owner, row.gl_name):
            assert "0 here: the app's" in comment, (function, target, pname, comment)
    assert (row.owner, row.gl_name) not in _bound_rows(scene)


def _bound_rows(scene: Scene) -> set[tuple[str, str]]:
    """(owner, GL name) of every number the Code view binds."""
    owners = {"material": "material", "lights": "light", "light_model": "light_model"}
    found = set()
    for span in code_tokens.c_code(scene).bound():
        assert span.binding is not None
        found.add((owners[re.split(r"[.\[]", span.binding.fields[0])[0]], span.binding.gl_name))
    return found


def test_each_row_has_its_help_text_with_the_same_symbol_and_gl_name() -> None:
    for row in PARAMETERS:
        entry = help_text.ENTRIES[row.help_key]
        assert entry.symbol == row.symbol_of(), row
        assert entry.gl_token == row.gl_name, row


def _bound_symbols(scene: Scene) -> dict[tuple[str, str], set[str]]:
    """(target, pname) → the symbols (without a component) the Code view binds on that call's numbers."""
    found: dict[tuple[str, str], set[str]] = {}
    for span in code_tokens.c_code(scene).bound():
        binding = span.binding
        assert binding is not None
        found.setdefault((binding.target, binding.gl_name), set()).add(binding.symbol.split("[")[0])
    return found


def test_the_c_export_and_the_code_view_name_the_same_symbol_and_term() -> None:
    scene = everything_set()
    bound = _bound_symbols(scene)
    checked = 0
    for function, target, pname, comment in written(scene):
        row = gl_parameters.by_gl_name(_owner(function), pname)
        assert row is not None
        light = target.removeprefix("GL_LIGHT")
        symbol = row.symbol_of(light if row.owner == "light" else None)
        assert (comment.startswith(f"{symbol}: {row.meaning}")
                or comment.startswith(f"{symbol}: light {light}'s {row.meaning}, ")), comment
        if row.rule in ("boolean", "choice"):
            continue  # glLightModeli's GL_TRUE or token: no number to bind
        key = (target or pname, pname)
        assert bound.get(key) == {symbol}, (key, bound.get(key), symbol)
        checked += 1
    assert checked >= 14
    for term in TERM_NAMES:  # each switched-off value's comment names its row's term
        off = everything_set()
        setattr(off.terms, term, False)
        for function, _, pname, comment in written(off):
            named = re.search(r"0 here: the app's (\w+) term is off", comment)
            if named is not None:
                row = gl_parameters.by_gl_name(_owner(function), pname)
                assert row is not None and named[1] == row.term == term, (pname, comment)


def test_a_changed_row_changes_the_export_and_the_code_view(monkeypatch: pytest.MonkeyPatch) -> None:
    scene = everything_set()
    changed = tuple(dataclasses.replace(row, symbol="s_XX", meaning="the exponent of a test", term="diffuse")
                    if row.gl_name == "GL_SHININESS" else row for row in PARAMETERS)
    monkeypatch.setattr(gl_parameters, "PARAMETERS", changed)
    snippet = export_c.c_snippet(scene)
    assert "glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);  /* s_XX: the exponent of a test */" in snippet
    assert {"s_XX"} == _bound_symbols(scene)[("GL_FRONT", "GL_SHININESS")]
    scene.terms.diffuse = False  # the row's (changed) term: both now treat s_rm as that term's GL state
    assert "/* s_XX: the exponent of a test; 0 here: the app's diffuse term is off */" in export_c.c_snippet(scene)
    assert ("GL_FRONT", "GL_SHININESS") not in _bound_symbols(scene)


def test_the_preset_keys_and_ranges_are_the_tables() -> None:
    assert gl_parameters.keys("material") == presets._MATERIAL_KEYS
    assert gl_parameters.keys("light_model") == presets._LIGHT_MODEL_KEYS
    assert ("enabled", "space", *gl_parameters.keys("light")) == presets._LIGHT_KEYS
    assert presets._SHININESS_RANGE == gl_parameters.parameter("material", "shininess").bounds == (0.0, 128.0)
    assert gl_parameters.parameter("light", "spot_exponent").bounds == presets._SPOT_EXPONENT_RANGE


def test_the_uniform_block_is_packed_by_the_tables_names() -> None:
    """Every member of the block's structs that has a row is filled from the scene field of that name; the rest
    (the eye-space placement, cos c_rli, c_es as a bool) are derived, and named so."""
    for owner, layout, derived in (("material", uniforms.MATERIAL_STATE, set()),
                                   ("light", uniforms.LIGHT_STATE, {"spot_cos_cutoff"}),
                                   ("light_model", uniforms.LIGHT_MODEL_STATE, {"separate_specular_color"})):
        names = set(layout.names or ())
        table = set(gl_parameters.keys(owner))
        assert names - table == derived, owner
    assert gl_parameters.keys("material") == uniforms._MATERIAL_MEMBERS


# ---- the JSON Schema ----


def _target(reference: str) -> dict[str, Any]:
    node = SCHEMA
    for part in reference.removeprefix("#/").split("/"):
        node = node[part]
    return node


def _resolve(node: dict[str, Any]) -> dict[str, Any]:
    """`node` with its $ref chain merged in (its own keys over the referred ones'; bounds come from _bounds)."""
    if "$ref" not in node:
        return node
    return {**_resolve(_target(node["$ref"])), **{key: value for key, value in node.items() if key != "$ref"}}


def _bounds(node: dict[str, Any]) -> tuple[float, float]:
    """(minimum, maximum) of a number's schema: every bound along its $ref chain applies (draft 2020-12)."""
    low, high = node.get("minimum", float("-inf")), node.get("maximum", float("inf"))
    if "$ref" in node:
        inner = _bounds(_target(node["$ref"]))
        low, high = max(low, inner[0]), min(high, inner[1])
    return float(low), float(high)


def _objects_with(keys: tuple[str, ...]) -> list[dict[str, Any]]:
    """Every object schema, anywhere in the schema, whose properties hold all of `keys`."""
    found = []

    def walk(node: Any) -> None:
        if isinstance(node, dict):
            properties = node.get("properties")
            if isinstance(properties, dict) and set(keys) <= set(properties):
                found.append(properties)
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(SCHEMA)
    return found


def _schema_rule(node: dict[str, Any]) -> tuple[object, ...]:
    """A property's legal values as the table states them: (rule, low, high, also, choices)."""
    resolved = _resolve(node)
    if resolved.get("type") == "boolean":
        return ("boolean", None, None, None, ())
    if "enum" in resolved:
        return ("choice", None, None, None, tuple(resolved["enum"]))
    if "anyOf" in resolved:  # GL_SPOT_CUTOFF: a range, or one value
        ranges = [_bounds(option) for option in resolved["anyOf"] if "const" not in option]
        values = [option["const"] for option in resolved["anyOf"] if "const" in option]
        assert len(ranges) == 1 and len(values) == 1, node
        return ("spot_cutoff", *ranges[0], float(values[0]), ())
    if resolved.get("type") == "array":
        items = _bounds(resolved["items"])
        lengths = (resolved["minItems"], resolved["maxItems"])
        not_zero = resolved.get("not", {}).get("const")
        rule = ("colour" if lengths == (3, 4) else "position" if lengths == (4, 4) and not_zero == [0, 0, 0, 0]
                else "direction" if lengths == (3, 3) and not_zero == [0, 0, 0] else f"array {lengths}")
        return (rule, *items, None, ())
    low, high = _bounds(node)
    return ("attenuation" if (low, high) == (0.0, MAX_MAGNITUDE) else "exponent", low, high, None, ())


@pytest.mark.parametrize("owner", gl_parameters.OWNERS)
def test_the_schema_s_ranges_are_the_tables(owner: gl_parameters.Owner) -> None:
    """Wherever the schema describes an owner's keys (its $defs or its properties, in any version), each key's
    legal values are its row's."""
    places = _objects_with(gl_parameters.keys(owner))
    assert places, f"the schema describes no object with {owner}'s keys"
    for properties in places:
        for row in gl_parameters.of(owner):
            expected = (row.rule, row.low, row.high, row.also, row.choices)
            assert _schema_rule(properties[row.attribute]) == expected, (owner, row.attribute)
