"""The Code view's tokens and live numbers (app/core/code_tokens.py), without a window: every bound number of
the C snippet is the scene value it claims, an edit through it changes exactly that field, and the numbers
export_c derives from the term switches stay plain text."""

from __future__ import annotations

import dataclasses
import re

import pytest

from app.core import code_tokens, export_c, presets
from app.core.code_tokens import Binding, apply_edit, bound_value, c_code, glsl_code, tokenise
from app.core.export_glsl import glsl_pair
from app.core.model import TERM_NAMES, Scene, opengl_defaults
from tests.conftest import PRESETS

SHIPPED = sorted([*PRESETS.glob("lessons/*.json"), *PRESETS.glob("materials/*/*.json"),
                  PRESETS / "opengl-defaults.json"])


def _leaves(value: object, path: str = "") -> dict[str, object]:
    """Every scalar of a scene by its path ("lights[0].diffuse[1]")."""
    if dataclasses.is_dataclass(value):
        return {k: v for f in dataclasses.fields(value) for k, v in
                _leaves(getattr(value, f.name), f"{path}.{f.name}" if path else f.name).items()}
    if isinstance(value, list):
        return {k: v for n, item in enumerate(value) for k, v in _leaves(item, f"{path}[{n}]").items()}
    if isinstance(value, dict):  # a GLUT or GLU shape's parameters, by name
        return {f"{path}[{key}]": item for key, item in value.items()}
    return {path: value}


def changed_paths(before: Scene, after: Scene) -> set[str]:
    """The paths of the scalars that differ, an object's by the path a scene of one object gives it
    ("material.front.emission[0]", the field Scene.material reads)."""
    old, new = _leaves(before), _leaves(after)
    prefix = "objects[0]." if len(before.objects) == 1 else ""
    return {path.removeprefix(prefix) for path in old if old[path] != new[path]}


def claimed_paths(binding: Binding) -> set[str]:
    suffix = "" if binding.component is None else f"[{binding.component}]"
    return {path + suffix for path in binding.fields}


def numbers(scene: Scene) -> list[tuple[int, code_tokens.Span]]:
    """Every number span of the snippet with its line number."""
    return [(n, span) for n, line in enumerate(c_code(scene).lines) for span in line if span.kind == "number"]


def derived_lines(text: str) -> set[int]:
    """The lines whose numbers export_c derives instead of copying a scene field: a call its comment marks as
    a switched-off term's GL state ("0 here: the app's … term is off"), with the array it reads; the #define
    of a GL 1.2 token and the function's view[16] parameter."""
    lines = text.split("\n")
    derived = {n for n, line in enumerate(lines) if line.startswith("#define") or "view[16]" in line}
    for n, line in enumerate(lines):
        if "0 here: the app's" in line:
            derived.add(n)
            array = re.search(r", (\w+)\);", line)
            if array is not None and n > 0 and f" {array[1]}[] = " in lines[n - 1]:
                derived.add(n - 1)
    return derived


def variants(path) -> list[Scene]:
    """The preset as shipped, and with each term switched off in turn."""
    scene = presets.load(path)
    found = [scene]
    for term in TERM_NAMES:
        off = scene.copy()
        setattr(off.terms, term, False)
        found.append(off)
    return found


def test_the_spans_give_the_text_back_and_have_a_kind_each() -> None:
    scene = presets.load(PRESETS / "lessons" / "10-spot-per-fragment.json")
    for code in (c_code(scene), glsl_code(glsl_pair(scene)[1])):
        assert "\n".join("".join(span.text for span in line) for line in code.lines) + "\n" == code.text
        assert {span.kind for line in code.lines for span in line} <= set(code_tokens.KINDS)


def test_kinds_of_a_c_line() -> None:
    spans = [s for s in tokenise("    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -30.0f);  /* c_rl0 */") if s.kind != "space"]
    assert [(s.text, s.kind) for s in spans] == [
        ("glLightf", "gl_name"), ("(", "punctuation"), ("GL_LIGHT0", "gl_name"), (",", "punctuation"),
        ("GL_SPOT_CUTOFF", "gl_name"), (",", "punctuation"), ("-30.0f", "number"), (")", "punctuation"),
        (";", "punctuation"), ("/* c_rl0 */", "comment")]
    spans = [s for s in tokenise('static const GLfloat x = a - 1e-06f; "s"') if s.kind != "space"]
    assert [(s.text, s.kind) for s in spans] == [
        ("static", "keyword"), ("const", "keyword"), ("GLfloat", "keyword"), ("x", "identifier"),
        ("=", "punctuation"), ("a", "identifier"), ("-", "punctuation"), ("1e-06f", "number"),
        (";", "punctuation"), ('"s"', "string")]


def test_a_comment_over_lines_is_comment_on_each_line() -> None:
    code = code_tokens.Code("", code_tokens._as_lines(tokenise("/* one\n * two */ x\n")))
    assert [[(s.text, s.kind) for s in line] for line in code.lines] == [
        [("/* one", "comment")], [(" * two */", "comment"), (" ", "space"), ("x", "identifier")]]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_every_bound_number_is_the_scene_value_it_claims(path) -> None:
    for scene in variants(path):
        code = c_code(scene)
        assert code.text == export_c.c_snippet(scene)
        for span in code.bound():
            assert span.text == code_tokens.number_text(span.binding, bound_value(scene, span.binding)), span.binding
            for field in span.binding.fields:
                single = dataclasses.replace(span.binding, fields=(field,))
                assert bound_value(scene, single) == bound_value(scene, span.binding)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_unbound_numbers_are_exactly_those_export_c_derives(path) -> None:
    for scene in variants(path):
        derived = derived_lines(export_c.c_snippet(scene))
        for line, span in numbers(scene):
            assert (span.binding is None) == (line in derived), (line, span.text, scene.terms)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_an_edit_changes_exactly_its_field_and_the_code_follows(path) -> None:
    scene = presets.load(path)
    objects = {None, 0, 1, len(scene.objects) - 1}  # of a scene of many objects, the first two and the last
    for n, span in enumerate(c_code(scene).bound()):
        binding = span.binding
        if binding.object not in objects:
            continue  # the same calls as the objects edited: 24 teapots' edits would take 15 s
        edited = scene.copy()
        old = bound_value(scene, binding)
        step = 1.0 if binding.rule == "count" else 0.125  # a count of slices or stacks takes whole numbers
        new = old + step if old + step <= binding.high else old - step
        if binding.rule == "attenuation" and old == 0.0:
            new = 0.125
        assert apply_edit(edited, binding, new) is None, binding
        assert changed_paths(scene, edited) == claimed_paths(binding)
        assert bound_value(edited, binding) == new
        after = [s for s in c_code(edited).bound() if s.binding == binding]
        assert [s.text for s in after] == [code_tokens.number_text(binding, new)], (n, binding)


def test_front_and_back_edit_both_faces() -> None:
    scene = opengl_defaults()
    scene.light_model.two_side = True
    for face in (scene.material.front, scene.material.back):
        face.shininess = 20.0
    (shininess,) = [s for s in c_code(scene).bound() if s.binding.gl_name == "GL_SHININESS"]
    assert shininess.binding.target == "GL_FRONT_AND_BACK"
    assert apply_edit(scene, shininess.binding, 64.0) is None
    assert scene.material.front.shininess == scene.material.back.shininess == 64.0


def test_refused_edits_leave_the_scene_and_say_why() -> None:
    scene = opengl_defaults()
    scene.material.front.shininess = 20.0
    scene.lights[0].position = [0.0, 0.0, 0.0, 1.0]
    scene.lights[0].spot_cutoff = 30.0
    scene.lights[0].linear_attenuation = 0.5
    scene.lights[0].constant_attenuation = 0.0
    bound = {s.binding.symbol: s.binding for s in c_code(scene).bound()}
    before = scene.copy()
    assert "0–128" in (apply_edit(scene, bound["s_rm"], 200.0) or "")
    assert "0–90" in (apply_edit(scene, bound["c_rl0"], 95.0) or "")
    assert "all 0" in (apply_edit(scene, bound["k_10"], 0.0) or "")
    assert "finite" in (apply_edit(scene, bound["P_pl0[3]"], float("nan")) or "")
    assert scene == before
    assert bound["s_rm"].low == 0.0 and bound["s_rm"].high == 128.0


def test_a_call_the_table_does_not_know_is_plain_text() -> None:
    text = "    glMaterialf(GL_FRONT, GL_SOMETHING_NEW, 2.0f);\n    glNormal3f(0.0f, 1.0f, 0.0f);\n"
    spans = tokenise(text)
    code_tokens._bind(opengl_defaults(), spans)
    assert all(span.binding is None for span in spans)
    assert [span.text for span in spans if span.kind == "number"] == ["2.0f", "0.0f", "1.0f", "0.0f"]


def test_glsl_is_coloured_and_has_no_bindings() -> None:
    vertex, fragment = glsl_pair(opengl_defaults())
    code = glsl_code(fragment)
    kinds = {span.text: span.kind for line in code.lines for span in line}
    assert kinds["vec3"] == "keyword" and kinds["#version"] == "keyword" and code.bound() == []


def test_the_object_transform_numbers_are_live_and_keep_the_scale_rule() -> None:
    scene = presets.load(PRESETS / "lessons" / "19-scaled-normals.json")  # glScalef(2, 2, 2)
    scene.transform.rotation_deg, scene.transform.rotation_axis = 30.0, [1.0, 1.0, 0.0]
    spans = [span for span in c_code(scene).bound() if span.binding.gl_name in ("glScalef", "glRotatef")]
    assert [(s.binding.fields[0], s.binding.component, s.text) for s in spans] == [
        ("transform.rotation_deg", None, "30.0f"), ("transform.rotation_axis", 0, "1.0f"),
        ("transform.rotation_axis", 1, "1.0f"), ("transform.rotation_axis", 2, "0.0f"),
        ("transform.scale", 0, "2.0f"), ("transform.scale", 1, "2.0f"), ("transform.scale", 2, "2.0f")]
    scale_x = spans[4].binding
    assert apply_edit(scene, scale_x, 0.5) is None and scene.transform.scale == [0.5, 2.0, 2.0]
    assert "glScalef(0.5f, 2.0f, 2.0f);" in c_code(scene).text  # the code follows the edit
    problem = apply_edit(scene, scale_x, 0.0)  # glScale(0) would make the modelview singular: refused
    assert problem is not None and "0.01–100" in problem and scene.transform.scale == [0.5, 2.0, 2.0]


def test_the_cutoffs_tooltip_names_both_legal_ranges() -> None:
    """GL_SPOT_CUTOFF takes 0–90 or 180: the live number's tooltip says both, not "0 to 90" alone."""
    from app.ui.views.code import number_tooltip

    scene = presets.load(PRESETS / "lessons" / "10-spot-per-fragment.json")
    bindings = [span.binding for line in c_code(scene).lines for span in line if span.binding is not None]
    cutoff = next(binding for binding in bindings if binding.rule == "spot_cutoff")
    tooltip = number_tooltip(cutoff)
    assert "Range: 0 to 90, or 180: no spot light" in tooltip
    exponent = next(binding for binding in bindings if binding.gl_name == "GL_SPOT_EXPONENT")
    assert number_tooltip(exponent).endswith("Range: 0 to 128")


# ---- several objects ----


def test_each_objects_numbers_bind_to_its_own_fields() -> None:
    """In a scene of several objects a number in objects[i]'s block sets objects[i]'s field: its material, its
    modelview steps, R and S, its glColor and its GLUT or GLU call's arguments; an edit changes only that."""
    from tests.many_objects import many_kinds
    from tests.test_fixed_function import three_objects

    for scene in (three_objects(), many_kinds((320, 240))):
        bound = c_code(scene).bound()
        kinds = {span.binding.gl_name for span in bound if span.binding.object is not None}
        assert {"GL_DIFFUSE", "glTranslatef", "glRotatef", "glScalef"} <= kinds
        for span in bound:
            binding = span.binding
            if binding.object is None:
                assert all(path.startswith(("lights[", "light_model")) for path in binding.fields), binding
                continue
            assert all(path.startswith(f"objects[{binding.object}].") for path in binding.fields), binding
            edited = scene.copy()
            old = bound_value(scene, binding)
            step = 1.0 if binding.rule == "count" else 0.125
            new = old + step if old + step <= binding.high else old - step
            if binding.rule == "matrix" and binding.component in (3, 7, 11, 15):  # the last row of an affine matrix
                assert "last row is not 0, 0, 0, 1" in (apply_edit(edited, binding, new) or "") and edited == scene
                continue
            assert apply_edit(edited, binding, new) is None, binding
            assert changed_paths(scene, edited) == claimed_paths(binding), binding
    kinds = {span.binding.gl_name for span in c_code(many_kinds((320, 240))).bound()}
    assert {"glColor4f", "gluSphere", "gluCylinder", "gluDisk", "glutWireCube", "glMultMatrixf"} <= kinds
    shear = [span.binding for span in c_code(many_kinds((320, 240))).bound()
             if span.binding.gl_name == "glMultMatrixf"]
    assert [(b.fields, b.component) for b in shear] == [(("objects[6].transform.steps[1].values",), k)
                                                         for k in range(16)]


def test_a_scene_of_one_object_keeps_its_paths_object_by_object_too() -> None:
    """One GLUT teapot with a step is written object by object, and its numbers keep the one-object paths."""
    from app.core.model import Step, shape_call

    scene = opengl_defaults()
    scene.shape = shape_call("glutSolidTeapot", size=1.5)
    scene.transform.steps = [Step("translate", [0.5, 0.0, 0.0])]
    scene.material.front.diffuse = [0.9, 0.2, 0.1, 1.0]
    fields = {span.binding.fields[0] for span in c_code(scene).bound()}
    assert fields == {"material.front.diffuse", "transform.steps[0].values", "shape.parameters"}
    assert all(span.binding.object is None for span in c_code(scene).bound())


def test_every_live_number_of_many_objects_has_its_own_widget_id() -> None:
    from app.ui.views.code import number_id

    scene = presets.load(PRESETS / "lessons" / "21-24-materials-at-once.json")
    ids = [number_id(span.binding) for span in c_code(scene).bound()]
    assert len(ids) == len(set(ids)) > 24 * 13
    assert "objects[5].GL_FRONT.GL_DIFFUSE.d_cm[1]" in ids


def test_a_calls_count_takes_whole_numbers_and_a_step_keeps_its_rule() -> None:
    from tests.many_objects import red_book_scene

    scene = red_book_scene((320, 240))
    bound = {(span.binding.object, span.binding.symbol, span.binding.target): span.binding
             for span in c_code(scene).bound()}
    sides = bound[(0, "sides", "argument 3")]
    assert apply_edit(scene, sides, 17.4) is None and scene.objects[0].shape.parameters["sides"] == 17.0
    assert "glutSolidTorus(0.275, 0.85, 17, 15);" in c_code(scene).text
    assert "is not allowed" in (apply_edit(scene, bound[(2, "radius", "argument 1")], 0.0) or "")
    angle = bound[(1, "steps[1]", "angle")]
    assert apply_edit(scene, angle, 45.0) is None and scene.objects[1].transform.steps[1].values[0] == 45.0
    axis = bound[(1, "steps[1]", "x")]
    assert "no direction" in (apply_edit(scene, axis, 0.0) or "")  # glRotate(45, 0, 0, 0): refused
    assert scene.objects[1].transform.steps[1].values == [45.0, 1.0, 0.0, 0.0]


@pytest.mark.parametrize("name", ["three_objects", "many_kinds", "scene_c"])
def test_several_objects_numbers_are_bound_unless_derived(name: str) -> None:
    """Every number of a several-object snippet is bound to the field it shows, or derived (a switched-off term's
    GL state), with each term switched off in turn: ColorMaterial's e_cm as glColor with emission off included."""
    from tests.many_objects import many_kinds, red_book_scene
    from tests.test_fixed_function import three_objects

    scene = {"three_objects": three_objects, "many_kinds": lambda: many_kinds((320, 240)),
             "scene_c": lambda: red_book_scene((320, 240))}[name]()
    scene.objects[-1].color_material.enabled, scene.objects[-1].color_material.mode = True, "emission"
    scene.objects[-1].lighting, scene.objects[-1].vertex_color.pattern = True, "single"
    for variant in [scene, *(_with_term_off(scene, term) for term in TERM_NAMES)]:
        code = c_code(variant)
        derived = derived_lines(code.text)
        for line, span in ((n, s) for n, spans in enumerate(code.lines) for s in spans if s.kind == "number"):
            assert (span.binding is None) == (line in derived), (line, span.text, variant.terms)
            if span.binding is not None:
                assert span.text == code_tokens.number_text(span.binding, bound_value(variant, span.binding))


def _with_term_off(scene: Scene, term: str) -> Scene:
    off = scene.copy()
    setattr(off.terms, term, False)
    return off
