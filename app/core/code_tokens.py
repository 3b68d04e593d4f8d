"""The exported code as lines of coloured spans for the Code view, and the numbers of the C snippet bound to
the scene fields they set (`glLightfv(GL_LIGHT0, GL_DIFFUSE, d_cl0)`'s second float: lights[0].diffuse[1]).

Pure core: must not import moderngl, glfw or imgui_bundle. Bindings come from app/core/gl_parameters.py's table,
by (function, pname), read off export_c's text, so a call it does not know stays plain text; in a scene of
several objects, a number in an object's block of draw_objects (opened by its `/* objects[i]` comment) is that
object's, and so are its modelview calls, its glColor and its GLUT or GLU call's arguments. A number is bound only where
the text is the scene's own value: what export_c writes for a switched-off term (d_cli = 0 for diffuse off)
is GL state derived from the switches, not the scene's value, and stays plain text.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Literal, cast

from app.core import export_c, gl_parameters
from app.core.gl_parameters import GlParameter
from app.core.model import (
    ATTENUATION_KEYS,
    MAX_MAGNITUDE,
    SCALE_RANGE,
    SHAPE_CALLS,
    Scene,
    SceneObject,
    Shape,
    Step,
    check_attenuation,
    check_direction,
    check_finite,
    check_numbers,
    check_position,
    check_range,
    check_scale,
    check_spot_cutoff,
    check_step,
    shape_problem,
)

Kind = Literal["keyword", "gl_name", "number", "comment", "punctuation", "identifier", "string", "space"]
# A GL parameter's rule (gl_parameters.Rule, for the numbers the snippet binds), a modelview call's number's, or a
# GLUT or GLU call's argument's (a size or radius, or a count of slices, stacks …)
Rule = Literal["colour", "exponent", "spot_cutoff", "attenuation", "position", "direction", "scale", "angle", "axis",
               "translation", "matrix", "size", "count"]
KINDS: tuple[Kind, ...] = ("keyword", "gl_name", "number", "comment", "punctuation", "identifier", "string",
                           "space")

C_KEYWORDS = frozenset((
    "const", "static", "void", "int", "unsigned", "char", "float", "double", "return", "if", "else", "for",
    "while", "struct", "sizeof", "GLfloat", "GLdouble", "GLint", "GLuint", "GLenum", "GLboolean",
))
GLSL_KEYWORDS = frozenset((
    "const", "void", "float", "int", "bool", "true", "false", "return", "if", "else", "for", "while", "in", "out",
    "inout", "uniform", "layout", "flat", "smooth", "struct", "vec2", "vec3", "vec4", "mat3", "mat4", "location",
))

_TOKEN = re.compile(r"""
    (?P<comment>/\*.*?\*/|//[^\n]*)
  | (?P<string>"(?:\\.|[^"\\\n])*")
  | (?P<preprocessor>\#[ \t]*[A-Za-z_]\w*)
  | (?P<number>0[xX][0-9A-Fa-f]+|(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?[fFuUlL]*)
  | (?P<word>[A-Za-z_]\w*)
  | (?P<space>[ \t]+)
  | (?P<newline>\n)
  | (?P<other>.)
""", re.VERBOSE | re.DOTALL)
_UNARY_AFTER = frozenset("{(,=")  # a '-' after one of these (or at the start) is a number's sign
_GROUP_KINDS: dict[str, Kind] = {"comment": "comment", "string": "string", "preprocessor": "keyword",
                                 "number": "number", "space": "space", "newline": "space", "other": "punctuation"}


# ---- bindings ----


@dataclass(frozen=True)
class Binding:
    """One number of the snippet and the scene field(s) it sets.

    fields: attribute paths into the scene ("lights[0].diffuse", "material.front.shininess", and an object's
    fields under "objects[3]." where the scene has several); two for a GL_FRONT_AND_BACK call, which sets both
    faces. component: the index into a vector field (a shape's parameter name for its dict), None for a scalar.
    symbol: the spec's symbol with its component ("d_cl0[1]"); gl_name: the pname ("GL_DIFFUSE") or the call.
    low, high: the drag's legal range; speed: its change per pixel. object: the object's index where the scene
    has several, else None.
    """

    fields: tuple[str, ...]
    component: int | str | None
    rule: Rule
    symbol: str
    gl_name: str
    target: str  # GL_LIGHT0, GL_FRONT, GL_LIGHT_MODEL_AMBIENT; x, y, z of a transform call
    low: float
    high: float
    speed: float
    object: int | None = None


_COLOUR_RANGE = (-MAX_MAGNITUDE, MAX_MAGNITUDE)  # GL allows any finite real; this app bounds magnitudes
# A drag's change per pixel, by rule. A GL parameter's legal range is its row's (app/core/gl_parameters.py); a
# GLUT or GLU call's argument's is its model.ShapeParameter's; the modelview calls' numbers have these.
_SPEEDS: dict[Rule, float] = {"colour": 0.005, "exponent": 0.25, "spot_cutoff": 0.25, "attenuation": 0.005,
                              "position": 0.02, "direction": 0.02, "scale": 0.01, "angle": 0.5, "axis": 0.02,
                              "translation": 0.02, "matrix": 0.01, "size": 0.01, "count": 0.1}
_TRANSFORM_RANGES: dict[Rule, tuple[float, float]] = {
    "scale": (-SCALE_RANGE[1], SCALE_RANGE[1]),  # |S| < 0.01 is refused by check_scale as the drag passes 0
    "angle": (-360.0, 360.0),
    "axis": _COLOUR_RANGE,
    "translation": _COLOUR_RANGE,
    "matrix": _COLOUR_RANGE,
}
# The functions that set GL lighting parameters: the owner they set (which one comes from the call's first
# argument: a face or a light; the light model has none).
_OWNERS: dict[str, gl_parameters.Owner] = {
    "glMaterialfv": "material", "glMaterialf": "material", "glLightfv": "light", "glLightf": "light",
    "glLightModelfv": "light_model", "glLightModelf": "light_model",
}


def parameter_of(function: str, pname: str) -> GlParameter | None:
    """The GL parameter a call sets (glLightfv with GL_DIFFUSE: a light's d_cli), from app/core/gl_parameters.py's
    table, read at every call; None for a function or pname the table does not hold."""
    owner = _OWNERS.get(function)
    return None if owner is None else gl_parameters.by_gl_name(owner, pname)


# One object's R and S (export_c's apply_object_transform, or the end of its draw_objects block): each argument's
# field, component and rule; the symbol is R or S (the model matrix View · steps · R · S).
TRANSFORM_CALLS: dict[str, list[tuple[str, int | None, Rule, str]]] = {
    "glScalef": [("transform.scale", k, "scale", "xyz"[k]) for k in range(3)],
    "glRotatef": [("transform.rotation_deg", None, "angle", "angle"),
                  *(("transform.rotation_axis", k, "axis", "xyz"[k]) for k in range(3))],
}
# A modelview step's call (model.Step) and the rule of each of its numbers
STEP_FUNCTIONS = {"translate": "glTranslatef", "rotate": "glRotatef", "scale": "glScalef", "matrix": "glMultMatrixf"}
_STEP_RULES: dict[str, list[tuple[Rule, str]]] = {
    "translate": [("translation", "xyz"[k]) for k in range(3)],
    "rotate": [("angle", "angle"), *(("axis", "xyz"[k]) for k in range(3))],
    "scale": [("scale", "xyz"[k]) for k in range(3)],
    "matrix": [("matrix", f"m[{k}]") for k in range(16)],
}
_FACES = {"GL_FRONT": ("front",), "GL_BACK": ("back",), "GL_FRONT_AND_BACK": ("front", "back")}
_LIGHT = re.compile(r"GL_LIGHT([0-7])")
_OBJECT_MARK = re.compile(r"/\* objects\[(\d+)\]")  # the comment that opens an object's block of draw_objects
_PATH_PART = re.compile(r"(\w+)\[(\d+)\]")


def _resolve(scene: Scene, path: str) -> tuple[object, str]:
    """The object holding the last attribute of `path`, and that attribute: "lights[2].diffuse",
    "objects[3].transform.steps[0].values"."""
    *owners, attribute = path.split(".")
    owner: object = scene
    for part in owners:
        match = _PATH_PART.fullmatch(part)
        owner = getattr(owner, match[1])[int(match[2])] if match else getattr(owner, part)
    return owner, attribute


def _field_value(scene: Scene, path: str, component: int | str | None) -> float:
    owner, attribute = _resolve(scene, path)
    value = getattr(owner, attribute)
    return float(value if component is None else value[component])


def bound_value(scene: Scene, binding: Binding) -> float:
    """The scene's value of the number (its first field's, for GL_FRONT_AND_BACK)."""
    return _field_value(scene, binding.fields[0], binding.component)


def number_text(binding: Binding, value: float) -> str:
    """The number as export_c writes it: a GLfloat literal (c_float), or a GLUT/GLU call's argument."""
    if binding.rule == "count":
        return str(int(value))
    return export_c.c_double(value) if binding.rule == "size" else export_c.c_float(value)


def _rule_problem(binding: Binding, owner: object, attribute: str, new: float | list[float] | dict[str, float]
                  ) -> str | None:
    """The rule of app/core/model.py that the new field value breaks, in its own words; None if legal."""
    rule = binding.rule
    if isinstance(owner, Step) and isinstance(new, list):
        return check_step(Step(owner.call, new))
    if isinstance(owner, Shape) and isinstance(new, dict):
        found = shape_problem(Shape(kind=owner.kind, parameters=new))
        return None if found is None else found[1]
    if isinstance(new, list):
        vector_rules = {"colour": check_numbers, "position": check_position, "direction": check_direction,
                        "scale": check_scale, "axis": check_direction}
        return vector_rules[rule](new)
    assert isinstance(new, float)
    if rule == "angle":
        return check_finite(new)
    if rule == "spot_cutoff":
        return check_spot_cutoff(new)
    if rule == "attenuation":
        k = [new if key == attribute else float(getattr(owner, key)) for key in ATTENUATION_KEYS]
        return check_attenuation(*k)
    return check_range(new, binding.low, binding.high)  # an exponent: its row's range


def apply_edit(scene: Scene, binding: Binding, value: float) -> str | None:
    """Set the bound field(s) of `scene` to `value` if the scene's rules allow it (a count rounded to a whole
    number); returns None when set, else the rule broken (and the scene is left as it was)."""
    if binding.rule == "count":
        value = float(round(value))
    changes = []
    for path in binding.fields:
        owner, attribute = _resolve(scene, path)
        old = getattr(owner, attribute)
        new: float | list[float] | dict[str, float] = float(value)
        if isinstance(binding.component, str):
            new = {**old, binding.component: float(value)}
        elif binding.component is not None:
            new = [float(value) if n == binding.component else v for n, v in enumerate(old)]
        problem = _rule_problem(binding, owner, attribute, new)
        if problem is not None:
            return problem
        changes.append((owner, attribute, new))
    for owner, attribute, new in changes:
        setattr(owner, attribute, new)
    return None


# ---- tokens ----


@dataclass
class Span:
    """A run of one kind of text on one line; `binding` is set on a number that edits the scene."""

    text: str
    kind: Kind
    binding: Binding | None = None


@dataclass
class Code:
    """Text as lines of spans; joining every line's spans with newlines gives the text back."""

    text: str
    lines: list[list[Span]] = field(default_factory=list)

    def bound(self) -> list[Span]:
        """Every bound number, in reading order."""
        return [span for line in self.lines for span in line if span.binding is not None]


def tokenise(text: str, keywords: frozenset[str] = C_KEYWORDS) -> list[Span]:
    """C or GLSL text as a flat list of spans, newlines as "space" spans of "\\n" (a comment that runs over
    lines is one span here). gl*/GL_*/gl_* words are GL names, `keywords` and #directives are keywords."""
    spans: list[Span] = []
    significant = ""  # the last non-space text, to tell a sign from a minus
    for match in _TOKEN.finditer(text):
        kind, token = match.lastgroup, match[0]
        if kind == "number" and spans and spans[-1].text == "-" and (not significant or significant in _UNARY_AFTER):
            spans.pop()
            token = "-" + token
        elif kind == "other" and token == "-":
            spans.append(Span(token, "punctuation"))
            continue  # `significant` stays what came before the '-'
        if kind == "word":
            is_gl = re.match(r"gl[A-Z_]|GL_", token) is not None
            spans.append(Span(token, "gl_name" if is_gl else "keyword" if token in keywords else "identifier"))
        else:
            spans.append(Span(token, _GROUP_KINDS[kind or "other"]))
        if kind not in ("space", "newline"):
            significant = token
    return spans


def _as_lines(spans: list[Span]) -> list[list[Span]]:
    lines: list[list[Span]] = [[]]
    for span in spans:
        parts = span.text.split("\n")
        for n, part in enumerate(parts):
            if n:
                lines.append([])
            if part:
                lines[-1].append(Span(part, span.kind, span.binding))
    if lines and not lines[-1]:
        lines.pop()  # the text's final newline
    return lines


def _calls(spans: list[Span]) -> list[tuple[int, str, list[list[int]]]]:
    """Every `glName(arg, arg, ...)` (and GLUT's and GLU's calls): the index of its name's span, its name, and
    each argument as indices of its significant spans."""
    significant = [n for n, span in enumerate(spans) if span.kind not in ("space", "comment")]
    calls = []
    for position, n in enumerate(significant[:-1]):
        is_call = spans[n].kind == "gl_name" or spans[n].text.startswith("glu")  # GLUT's and GLU's: identifiers
        if not is_call or spans[significant[position + 1]].text != "(":
            continue
        arguments: list[list[int]] = [[]]
        depth = 0
        for m in significant[position + 2:]:
            text = spans[m].text
            if text == ")" and depth == 0:
                calls.append((n, spans[n].text, arguments))
                break
            depth += {"(": 1, "{": 1, ")": -1, "}": -1}.get(text, 0)
            if text == "," and depth == 0:
                arguments.append([])
            else:
                arguments[-1].append(m)
    return calls


def _arrays(spans: list[Span]) -> dict[str, list[int]]:
    """`NAME[] = {n, n, ...}`: each array's name and the indices of its number spans."""
    significant = [n for n, span in enumerate(spans) if span.kind not in ("space", "comment")]
    texts = [spans[n].text for n in significant]
    arrays: dict[str, list[int]] = {}
    for position, n in enumerate(significant):
        if spans[n].kind == "identifier" and texts[position + 1:position + 5] == ["[", "]", "=", "{"]:
            numbers = []
            for m in significant[position + 5:]:
                if spans[m].text == "}":
                    break
                if spans[m].kind == "number":
                    numbers.append(m)
            arrays[spans[n].text] = numbers
    return arrays


def _owner_paths(function: str, target: str, prefix: str) -> tuple[str, ...] | None:
    """The scene paths a call's first argument names: a face's material (of the object whose block it is in:
    `prefix`), a light, or the light model."""
    if function.startswith("glMaterial"):
        faces = _FACES.get(target)
        return None if faces is None else tuple(f"{prefix}material.{face}" for face in faces)
    if function.startswith("glLightModel"):
        return ("light_model",)
    match = _LIGHT.fullmatch(target)
    return None if match is None else (f"lights[{match[1]}]",)


def _blocks(scene: Scene, spans: list[Span]) -> list[tuple[int, int]]:
    """(span index, object index) of each comment that opens an object's block of draw_objects, in order."""
    found = []
    for n, span in enumerate(spans):
        match = _OBJECT_MARK.match(span.text) if span.kind == "comment" else None
        if match is not None and int(match[1]) < len(scene.objects):
            found.append((n, int(match[1])))
    return found


def _modelview_calls(item: SceneObject) -> list[tuple[str, int | None]]:
    """The modelview calls export_c writes for an object, in order: (function, step index), None for R and S."""
    transform = item.transform
    calls: list[tuple[str, int | None]] = [(STEP_FUNCTIONS[step.call], n) for n, step in enumerate(transform.steps)]
    if transform.rotation_deg != 0.0:
        calls.append(("glRotatef", None))
    if transform.scale != [1.0, 1.0, 1.0]:
        calls.append(("glScalef", None))
    return calls


def _bind(scene: Scene, spans: list[Span]) -> None:
    """Set the binding of every number of a known call that is the scene's own value: the lighting calls (by
    gl_parameters' table), each object's modelview calls, glColor and GLUT/GLU calls."""
    arrays = _arrays(spans)
    blocks = _blocks(scene, spans)
    several = len(scene.objects) > 1
    modelview = {index: _modelview_calls(scene.objects[index]) for _, index in blocks}
    for position, function, arguments in _calls(spans):
        index = next((item for start, item in reversed(blocks) if start < position), None)
        context = _Context(scene, spans, arrays, index if several else None,
                           f"objects[{index}]." if index is not None and several else "")
        if function in ("glTranslatef", "glRotatef", "glScalef", "glMultMatrixf"):
            if index is None:
                if function in TRANSFORM_CALLS:
                    _bind_transform(context, function, arguments)  # apply_object_transform: R, S
            elif modelview[index] and modelview[index][0][0] == function:
                step = modelview[index].pop(0)[1]
                if step is None:
                    _bind_transform(context, function, arguments)
                else:
                    _bind_step(context, step, function, arguments)
        elif index is not None and function == "glColor4f":
            _bind_color(context, index, arguments)
        elif index is not None and function == scene.objects[index].shape.kind:
            _bind_shape(context, index, arguments)
        else:
            _bind_parameter(context, function, arguments)


@dataclass(frozen=True)
class _Context:
    """What binding one call needs: the scene, the spans, the arrays, and the object whose block it is in (its
    index where the scene has several, and the prefix of its fields' paths)."""

    scene: Scene
    spans: list[Span]
    arrays: dict[str, list[int]]
    object: int | None
    prefix: str

    def bind(self, n: int, binding: Binding) -> None:
        """Bind span n if it is a number whose text is the bound field's value, as export_c writes it."""
        span = self.spans[n]
        try:
            values = {_field_value(self.scene, path, binding.component) for path in binding.fields}
        except (IndexError, KeyError, TypeError):
            return  # more numbers than the field has components: not what the table says
        if span.kind == "number" and len(values) == 1 and number_text(binding, values.pop()) == span.text:
            span.binding = binding


def _single(arguments: list[list[int]]) -> list[int] | None:
    """Each argument's one span, or None where an argument is more than one token."""
    return None if any(len(argument) != 1 for argument in arguments) else [argument[0] for argument in arguments]


def _bind_parameter(context: _Context, function: str, arguments: list[list[int]]) -> None:
    """glMaterial*(face, pname, value), glLight*(light, pname, value), glLightModel*(pname, value)."""
    names = 1 if function.startswith("glLightModel") else 2
    spans = context.spans
    single = _single(arguments)
    if single is None or len(single) != names + 1:
        return
    target, pname = spans[single[0]].text, spans[single[names - 1]].text
    parameter = parameter_of(function, pname)
    owners = _owner_paths(function, target, context.prefix)
    if parameter is None or owners is None or parameter.rule in ("boolean", "choice"):
        return
    if parameter.term is not None and not getattr(context.scene.terms, parameter.term):
        return  # export_c wrote the switch's GL state (0, 1-0-0 or 180), not the scene's field
    value_span = single[names]
    numbers = context.arrays.get(spans[value_span].text, []) if function.endswith("v") else [value_span]
    light = _LIGHT.fullmatch(target)
    symbol = parameter.symbol_of(light[1] if light else "")
    rule = cast(Rule, parameter.rule)  # a number's rule (not boolean or choice: those are glLightModeli's)
    low, high = parameter.bounds
    fields = tuple(f"{owner}.{parameter.attribute}" for owner in owners)
    scalar = rule in ("exponent", "spot_cutoff", "attenuation")
    for component, n in enumerate(numbers):
        context.bind(n, Binding(fields, None if scalar else component, rule,
                                symbol if scalar else f"{symbol}[{component}]", pname, target, low, high,
                                _SPEEDS[rule], context.object))


def _bind_transform(context: _Context, function: str, arguments: list[list[int]]) -> None:
    """glScalef(x, y, z) and glRotatef(angle, x, y, z) of the object's S and R: each number is its field."""
    parameters = TRANSFORM_CALLS[function]
    single = _single(arguments)
    if single is None or len(single) != len(parameters):
        return
    symbol = "S" if function == "glScalef" else "R"
    for (path, component, rule, name), n in zip(parameters, single, strict=True):
        low, high = _TRANSFORM_RANGES[rule]
        context.bind(n, Binding((context.prefix + path,), component, rule, symbol, function, name, low, high,
                                _SPEEDS[rule], context.object))


def _bind_step(context: _Context, step: int, function: str, arguments: list[list[int]]) -> None:
    """A modelview step's glTranslatef/glRotatef/glScalef(numbers) or glMultMatrixf(array): each number is its
    value."""
    item = context.scene.objects[context.object or 0]
    rules = _STEP_RULES[item.transform.steps[step].call]
    single = _single(arguments)
    if single is None:
        return
    numbers = context.arrays.get(context.spans[single[0]].text, []) if function == "glMultMatrixf" else single
    if len(numbers) != len(rules):
        return
    path = f"{context.prefix}transform.steps[{step}].values"
    for component, ((rule, name), n) in enumerate(zip(rules, numbers, strict=True)):
        low, high = _TRANSFORM_RANGES[rule]
        context.bind(n, Binding((path,), component, rule, f"steps[{step}]", function, name, low, high,
                                _SPEEDS[rule], context.object))


def _bind_color(context: _Context, index: int, arguments: list[list[int]]) -> None:
    """glColor4f(r, g, b, a): the object's vertex colour (its single pattern), unless the emission term is off
    and ColorMaterial makes it e_cm (export_c then writes 0)."""
    item = context.scene.objects[index]
    if not context.scene.terms.emission and item.color_material.enabled and item.color_material.mode == "emission":
        return
    single = _single(arguments)
    if single is None or len(single) != 4:
        return
    for component, n in enumerate(single):
        context.bind(n, Binding((f"{context.prefix}vertex_color.color",), component, "colour", f"c[{component}]",
                                "glColor4f", "RGBA"[component], *_COLOUR_RANGE, _SPEEDS["colour"], context.object))


def _bind_shape(context: _Context, index: int, arguments: list[list[int]]) -> None:
    """A GLUT or GLU call's arguments (after GLU's quadric): each is its shape parameter."""
    shape = context.scene.objects[index].shape
    parameters = SHAPE_CALLS[shape.kind]
    single = _single(arguments)
    if single is None:
        return
    numbers = single[len(single) - len(parameters):]
    if len(numbers) != len(parameters):
        return
    for number, (parameter, n) in enumerate(zip(parameters, numbers, strict=True)):
        rule: Rule = "count" if parameter.integer else "size"
        context.bind(n, Binding((f"{context.prefix}shape.parameters",), parameter.name, rule, parameter.name,
                                shape.kind, f"argument {number + 1 + len(single) - len(parameters)}",
                                parameter.low, parameter.high, _SPEEDS[rule], context.object))


def c_code(scene: Scene) -> Code:
    """export_c.c_snippet(scene) as lines of spans, its scene parameters bound."""
    text = export_c.c_snippet(scene)
    spans = tokenise(text, C_KEYWORDS)
    _bind(scene, spans)
    return Code(text, _as_lines(spans))


def glsl_code(text: str) -> Code:
    """GLSL source as lines of spans (nothing bound: its numbers are derived from the scene)."""
    return Code(text, _as_lines(tokenise(text, GLSL_KEYWORDS)))
