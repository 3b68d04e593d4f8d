"""Practice: challenge sets that ask, check and explain (the Challenges view, `lighting-lab challenge`).

A challenge set is a JSON file (presets/challenges/*.json, checked by presets/challenges/challenge-set.schema.json):
a kind, a base preset and levels. A round is drawn from (set, level, seed) with Python's own generator seeded by
that text, so the same three give the same challenges on every machine; each level's constraints rule out
degenerate ones, checked with the numpy equation at the object's visible vertices (a term that changes the
picture, a highlight that shows, a spot that reaches the object, pictures that differ).

The kinds:
- which_term: a picture with one term or factor off (or one term alone); the answer is the term's name.
- match: the target picture beside the student's; only the challenge's parameters are free; scored by the CIEDE2000
  difference (colour-science) that 95% of the object's pixels stay within, with a pass threshold per level.
- predict: the inputs at a marked point, as the Probe shows them; the student types one number.
- which_equation: two or three pictures of one scene by different equations or shadings; which is GL's.

Pure core: must not import moderngl, glfw or imgui_bundle. Pictures come from the caller (`Pictures`).
"""

from __future__ import annotations

import csv
import io
import json
import math
import random
import re
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from app.core import analysis, geometry, presets
from app.core.camera import model_matrix, view_matrix
from app.core.equations import PHONG_VARIANTS, STUDENT_RULE, phong_equation, phong_scene
from app.core.i18n import N_, _, lesson_text
from app.core.lighting import GL_EQUATION, Equation, evaluate
from app.core.model import OBJECTS, TERM_NAMES, Scene
from app.core.resources import presets_dir

FORMAT = "lighting-lab-challenges"
VERSION = 1
KINDS = ("which_term", "match", "predict", "which_equation")
ADDITIVE = ("emission", "global_ambient", "ambient", "diffuse", "specular")
POINTS_FIRST_TRY, POINTS_SECOND_TRY = 2, 1  # PhET's Game screens: full points on the first try, half on the second
MAX_STARS = 3
PICTURE_SIZE = (320, 240)  # a challenge's pictures, in the view and on paper
DRAWS = 400  # tries at drawing one challenge before the level's constraints are called impossible
SAMPLE_TESSELLATION = 32  # the mesh the constraints are checked on
DIFFERENT = 0.04  # a vertex colour differs by at least this much (of 1) somewhere: two pictures are told apart
EQUATION_LABELS = {"gl": N_("GL's equation (GL 2.1 §2.14.1)"), "student": N_("the summary's rule: f_i on n⊙ĥ_i"),
                   "textbook": N_("textbook Phong (the reflection vector, no f_i)"),
                   "per_vertex": N_("per vertex (Gouraud), as GL 1.x/2.1 draws it"),
                   "per_fragment": N_("per fragment (the equation per pixel)"), "flat": N_("flat (GL_FLAT)")}
QUANTITIES = {"n_dot_vp": "n⊙VP_pl0", "att": "att_0", "spot": "spot_0",
              "diffuse_red": N_("the red of the diffuse term"),
              "specular_red": N_("the red of the specular term"), "c_red": N_("the red of c")}


class ChallengeError(Exception):
    """A challenge set that cannot be read, or a level that cannot be drawn: one line that says what to fix."""


# ---- parameter paths: "material.front.shininess", "lights[0].position[1]" ----

_STEP = re.compile(r"([a-z_]+)|\[(\d+)\]")


def _steps(path: str) -> list[str | int]:
    steps: list[str | int] = []
    for name, index in _STEP.findall(path.replace(".", " ")):
        steps.append(name if name else int(index))
    return steps


def get_path(scene: Scene, path: str) -> Any:
    """The value at a parameter path of the scene (its first object's material for "material.…")."""
    value: Any = scene
    for step in _steps(path):
        value = value[step] if isinstance(step, int) else getattr(value, step)
    return value


def set_path(scene: Scene, path: str, value: Any) -> None:
    """Set the value at a parameter path (a ValueError for a path the scene does not have)."""
    steps = _steps(path)
    try:
        owner: Any = scene
        for step in steps[:-1]:
            owner = owner[step] if isinstance(step, int) else getattr(owner, step)
        last = steps[-1]
        if isinstance(last, int):
            owner[last] = value
        else:
            getattr(owner, last)
            setattr(owner, last, value)
    except (AttributeError, IndexError, TypeError) as error:
        raise ValueError(f"no parameter {path}") from error


def symbol(path: str) -> str:
    """The equation's symbol of a path: "material.front.shininess" → "s_rm", "lights[0].spot_cutoff" → "c_rl0"."""
    names = {"shininess": "s_rm", "emission": "e_cm", "spot_cutoff": "c_rl{i}", "spot_exponent": "s_rl{i}",
             "constant_attenuation": "k_0{i}", "linear_attenuation": "k_1{i}", "quadratic_attenuation": "k_2{i}",
             "position": "P_pl{i}", "spot_direction": "s_dl{i}"}
    steps = _steps(path)
    light = steps[1] if steps[0] == "lights" else None
    owner = steps[0]
    name = next((s for s in reversed(steps) if isinstance(s, str)), "")
    if name in ("ambient", "diffuse", "specular"):
        base = {"ambient": "a", "diffuse": "d", "specular": "s"}[name]
        text = f"{base}_cl{light}" if owner == "lights" else ("a_cs" if owner == "light_model" else f"{base}_cm")
    else:
        text = names.get(name, name).format(i=light)
    index = steps[-1]
    if isinstance(index, int) and (owner != "lights" or len(steps) > 3):
        text += "." + ("xyzw" if name in ("position", "spot_direction") else "rgba")[index]
    return text


# ---- the sets ----


@dataclass(frozen=True)
class Level:
    """One level of a set: how many challenges a round has, its question, its kind's settings (`spec`) and the
    preset it starts from (its own "base", else the set's)."""

    title: str
    question: str
    count: int
    spec: dict[str, Any]
    base: Scene


@dataclass(frozen=True)
class ChallengeSet:
    id: str
    title: str
    description: str
    kind: str
    base: Scene
    levels: tuple[Level, ...]
    path: Path

    @property
    def texts(self) -> list[str]:
        """Every text of the set a student reads (the lessons catalogue translates the shipped sets')."""
        return [self.title, self.description, *(t for level in self.levels for t in (level.title, level.question))]


def schema_path() -> Path:
    return challenges_dir() / "challenge-set.schema.json"


def challenges_dir() -> Path:
    return presets_dir() / "challenges"


def _fail(path: Path, what: str) -> ChallengeError:
    return ChallengeError(_("{path}: {what}; fix the challenge set file").format(path=path, what=what))


def load_set(path: str | Path) -> ChallengeSet:
    """Read a challenge set (ChallengeError with one line when it cannot be)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise ChallengeError(_("cannot read {path}: {reason}").format(path=path, reason=error.strerror or error)
                             ) from error
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise _fail(path, _("not JSON ({reason})").format(reason=error)) from error
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise _fail(path, _('"format" is not "{format}"').format(format=FORMAT))
    if data.get("version") != VERSION:
        raise _fail(path, _('"version" is not {version}').format(version=VERSION))
    for key, kind in (("id", str), ("title", str), ("description", str), ("kind", str), ("base", str),
                      ("levels", list)):
        if not isinstance(data.get(key), kind):
            raise _fail(path, _('"{key}" is missing or of the wrong type').format(key=key))
    if data["kind"] not in KINDS:
        raise _fail(path, _('"kind" is not one of {kinds}').format(kinds=", ".join(KINDS)))
    if not re.fullmatch(r"[a-z0-9-]+", data["id"]):
        raise _fail(path, _('"id" may hold only a–z, 0–9 and "-"'))
    try:
        base = presets.load(path.parent / data["base"])
    except presets.PresetError as error:
        raise _fail(path, _("its base preset: {reason}").format(reason=error)) from error
    levels = []
    for number, level in enumerate(data["levels"], start=1):
        if not isinstance(level, dict) or not isinstance(level.get("title"), str) \
                or not isinstance(level.get("question"), str) or not isinstance(level.get("count"), int) \
                or not 1 <= level["count"] <= 20:
            raise _fail(path, _("level {number} needs a title, a question and a count from 1 to 20").format(
                number=number))
        spec = {key: value for key, value in level.items() if key not in ("title", "question", "count", "base")}
        level_base = base
        if isinstance(level.get("base"), str):
            try:
                level_base = presets.load(path.parent / level["base"])
            except presets.PresetError as error:
                raise _fail(path, _("level {number}'s base preset: {reason}").format(number=number, reason=error)
                            ) from error
        problem = _spec_problem(data["kind"], spec, level_base)
        if problem is not None:
            raise _fail(path, _("level {number}: {problem}").format(number=number, problem=problem))
        levels.append(Level(level["title"], level["question"], level["count"], spec, level_base))
    if not levels:
        raise _fail(path, _("it has no level"))
    return ChallengeSet(data["id"], data["title"], data["description"], data["kind"], base, tuple(levels), path)


def _spec_problem(kind: str, spec: dict[str, Any], base: Scene) -> str | None:
    """What is wrong with a level's settings for its kind, or None."""
    for entry in spec.get("vary", []):
        try:
            get_path(base, entry["path"])
        except (KeyError, ValueError, AttributeError, IndexError, TypeError):
            return _("vary: {entry} names no parameter of the base preset").format(entry=json.dumps(entry))
    if kind == "which_term":
        terms, mode = spec.get("terms"), spec.get("mode")
        if mode not in ("off", "alone") or not isinstance(terms, list) or not terms \
                or any(t not in (ADDITIVE if mode == "alone" else TERM_NAMES) for t in terms):
            return _('which_term needs "mode" ("off" or "alone") and "terms" (term names; "alone" takes the '
                     'first five only)')
    elif kind == "match":
        free = spec.get("free")
        if not isinstance(free, list) or not free or not isinstance(spec.get("pass_delta_e"), (int, float)):
            return _('match needs "free" (parameters with "path", "low", "high") and "pass_delta_e"')
        for entry in free:
            try:
                float(get_path(base, entry["path"]))
                low, high = float(entry["low"]), float(entry["high"])
            except (KeyError, ValueError, AttributeError, IndexError, TypeError):
                return _("free: {entry} is not a number parameter with low and high").format(entry=json.dumps(entry))
            if not low < high:
                return _("free: {entry} needs low < high").format(entry=json.dumps(entry))
        if not 1 <= int(spec.get("choose", len(free))) <= len(free):
            return _('"choose" is more than "free" has')
    elif kind == "predict":
        ask = spec.get("ask")
        if not isinstance(ask, list) or not ask or any(a not in QUANTITIES for a in ask) \
                or not isinstance(spec.get("tolerance"), (int, float)):
            return _('predict needs "ask" ({names}) and "tolerance"').format(names=", ".join(QUANTITIES))
    else:
        pictures = spec.get("pictures")
        if not isinstance(pictures, list) or not 2 <= len(pictures) <= 3 or any(p not in EQUATION_LABELS
                                                                                for p in pictures) \
                or spec.get("answer", "gl") not in pictures:
            return _('which_equation needs "pictures": two or three of {names}, and its "answer" among them').format(
                names=", ".join(EQUATION_LABELS))
    return None


def set_files(folders: Sequence[Path] = ()) -> list[Path]:
    """The shipped sets (presets/challenges) and those of `folders`, each folder's in name order."""
    files = []
    for folder in (challenges_dir(), *folders):
        if folder.is_dir():
            files += sorted(p for p in folder.glob("*.json") if not p.name.endswith(".schema.json"))
    return files


def shipped_sets() -> list[ChallengeSet]:
    return [load_set(path) for path in set_files()]


def find_set(name: str, folders: Sequence[Path] = ()) -> ChallengeSet:
    """A set by its id (or by its file's path)."""
    if name.endswith(".json") and Path(name).is_file():
        return load_set(name)
    for path in set_files(folders):
        challenge_set = load_set(path)
        if challenge_set.id == name:
            return challenge_set
    raise ChallengeError(_("no challenge set {name}; `lighting-lab challenge --list` lists them").format(name=name))


# ---- challenges ----


@dataclass
class Challenge:
    """One challenge of a round. `scene` is what the question is about (the picture to name, the target to
    match, the scene at the marked point); `start` the student's scene where they edit one (match); `answer` what
    is right: a term's name or a picture's letter (str), a number, or parameter paths and numbers (match)."""

    id: str
    kind: str
    question: str
    scene: Scene
    answer: str | float | dict[str, float]
    choices: list[str] = field(default_factory=list)  # which_term: term names; which_equation: "A", "B", …
    start: Scene | None = None  # match: the student's scene, the free parameters at their start values
    free: list[dict[str, Any]] = field(default_factory=list)  # match: {"path", "low", "high", "symbol"}
    pass_delta_e: float = 0.0  # match: the picture_delta_e that passes
    tolerance: float = 0.0  # predict: |typed − answer| that passes
    quantity: str = ""  # predict: a key of QUANTITIES
    point: tuple[np.ndarray, np.ndarray] | None = None  # predict: V and n, eye space
    pictures: list[str] = field(default_factory=list)  # which_equation: what each picture A, B, … is
    shown: Scene | None = None  # which_term: the picture's scene (the term off or alone)
    mode: str = ""  # which_term: "off" or "alone"


def _rng(set_id: str, level: int, seed: int) -> random.Random:
    return random.Random(f"lighting-lab/{set_id}/{level}/{seed}")  # seeded by text: the same on every machine


def draw_round(challenge_set: ChallengeSet, level: int, seed: int) -> list[Challenge]:
    """The `count` challenges of level `level` (from 1) for `seed`; ChallengeError where the level's constraints
    rule out every instance."""
    if not 1 <= level <= len(challenge_set.levels):
        raise ChallengeError(_("{set} has levels 1–{last}, not {level}").format(
            set=challenge_set.id, last=len(challenge_set.levels), level=level))
    spec = challenge_set.levels[level - 1]
    rng = _rng(challenge_set.id, level, seed)
    draw = {"which_term": _draw_which_term, "match": _draw_match, "predict": _draw_predict,
            "which_equation": _draw_which_equation}[challenge_set.kind]
    challenges: list[Challenge] = []
    for number in range(1, spec.count + 1):
        for _attempt in range(DRAWS):
            scene = _varied(spec.base, spec.spec.get("vary", []), rng)
            challenge = draw(scene, spec, rng, challenges)
            if challenge is not None:
                challenge.id = f"{challenge_set.id}-{level}-{seed}-{number}"
                challenge.question = spec.question
                challenges.append(challenge)
                break
        else:
            raise ChallengeError(_("{set} level {level}: no challenge meets the level's constraints in {tries} "
                                   "draws; widen its ranges").format(set=challenge_set.id, level=level, tries=DRAWS))
    return challenges


def _varied(base: Scene, vary: list[dict[str, Any]], rng: random.Random) -> Scene:
    """The base scene with each `vary` entry drawn: a number in [low, high], a colour of a random hue at a
    brightness in [low, high] ("colour"), or a direction in the viewer's half ("direction", w kept)."""
    scene = base.copy()
    for entry in vary:
        path = entry["path"]
        if "colour" in entry:
            low, high = entry["colour"]
            hue, value = rng.random(), rng.uniform(low, high)
            saturation = rng.uniform(*entry.get("saturation", [0.3, 0.9]))
            rgb = _hsv(hue, saturation, value)
            set_path(scene, path, [*rgb, 1.0])
        elif "direction" in entry:
            old = list(get_path(scene, path))
            azimuth, elevation = rng.uniform(-1.2, 1.2), rng.uniform(-0.9, 0.9)
            radius = float(entry.get("radius", 1.0))
            xyz = [radius * math.sin(azimuth) * math.cos(elevation), radius * math.sin(elevation),
                   radius * math.cos(azimuth) * math.cos(elevation)]
            set_path(scene, path, [round(v, 3) for v in xyz] + old[3:])
        else:
            value = rng.uniform(float(entry["low"]), float(entry["high"]))
            set_path(scene, path, round(value, int(entry.get("digits", 2))))
    return scene


def _hsv(h: float, s: float, v: float) -> list[float]:
    i = int(h * 6) % 6
    f = h * 6 - math.floor(h * 6)
    p, q, t = v * (1 - s), v * (1 - f * s), v * (1 - (1 - f) * s)
    rgb = [(v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q)][i]
    return [round(c, 3) for c in rgb]


@dataclass(frozen=True)
class Sample:
    """The object's visible vertices, eye space: where the constraints look."""

    positions: np.ndarray
    normals: np.ndarray


def sample(scene: Scene) -> Sample:
    """The first object's vertices that face the viewer, in eye space (a coarser mesh of its shape)."""
    shape = scene.objects[0].shape
    coarse = geometry.build_mesh(shape.kind, min(shape.tessellation, SAMPLE_TESSELLATION)) \
        if shape.kind in OBJECTS else geometry.object_mesh(shape, scene.folder)
    model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
    positions = coarse.positions @ model_view[:3, :3].T + model_view[:3, 3]
    normals = coarse.normals @ np.linalg.inv(model_view[:3, :3])
    facing = np.einsum("ij,ij->i", normals, -positions) > 0.0
    return Sample(positions[facing], normals[facing])


def vertex_colours(scene: Scene, where: Sample, equation: Equation = GL_EQUATION) -> np.ndarray:
    """The lit colours (N, 3) at the sample's vertices, by `equation`."""
    result = evaluate(scene, where.positions, where.normals, equation=equation)
    colours: np.ndarray = result.color[:, :3]
    return colours


def differs(a: np.ndarray, b: np.ndarray, amount: float = DIFFERENT) -> bool:
    return bool(np.abs(a - b).max() >= amount)


def _draw_which_term(scene: Scene, level: Level, rng: random.Random, before: list[Challenge]) -> Challenge | None:
    terms, mode = level.spec["terms"], level.spec["mode"]
    term = rng.choice(terms)
    where = sample(scene)
    shown = _with_terms(scene, term, mode)
    picture = vertex_colours(shown, where)
    if not differs(picture, vertex_colours(scene, where)):
        return None  # the term changes nothing here
    for other in terms:  # the picture must name one term only
        if other != term and not differs(picture, vertex_colours(_with_terms(scene, other, mode), where)):
            return None
    if mode == "alone" and float(picture.max()) < 0.08:
        return None  # too dark to see
    if before and before[-1].answer == term and rng.random() < 0.7:
        return None  # not the same term twice in a row, mostly
    return Challenge("", "which_term", "", scene, term, choices=list(TERM_NAMES), shown=shown, mode=mode)


def _with_terms(scene: Scene, term: str, mode: str) -> Scene:
    shown = scene.copy()
    for name in TERM_NAMES:
        if mode == "off":
            setattr(shown.terms, name, name != term)
        elif name in ADDITIVE:
            setattr(shown.terms, name, name == term)
    return shown


def _draw_match(scene: Scene, level: Level, rng: random.Random, before: list[Challenge]) -> Challenge | None:
    free_all = level.spec["free"]
    chosen = rng.sample(free_all, int(level.spec.get("choose", len(free_all))))
    target, start = scene.copy(), scene.copy()
    free = []
    for entry in chosen:
        low, high = float(entry["low"]), float(entry["high"])
        value = math.exp(rng.uniform(math.log(low), math.log(high))) if entry.get("log") else rng.uniform(low, high)
        value = round(value, int(entry.get("digits", 2)))
        digits = int(entry.get("digits", 2))
        begin = float(entry["start"]) if "start" in entry else round(rng.uniform(low, high), digits)
        set_path(target, entry["path"], value)
        set_path(start, entry["path"], begin)
        free.append({"path": entry["path"], "low": low, "high": high, "symbol": symbol(entry["path"]),
                     "log": bool(entry.get("log", False))})
    for entry in free:  # the start a quarter of the range (of its logarithm, for a "log" one) from the target
        low, high, log = entry["low"], entry["high"], entry["log"]
        value, begin = float(get_path(target, entry["path"])), float(get_path(start, entry["path"]))
        scale = (lambda v: math.log(max(v, 1e-9))) if log else (lambda v: v)  # noqa: E731
        if abs(scale(value) - scale(begin)) < 0.25 * (scale(high) - scale(low)):
            return None
    where = sample(scene)
    wanted, first = vertex_colours(target, where), vertex_colours(start, where)
    threshold = float(level.spec["pass_delta_e"])
    if score_delta_e(wanted, first) < 2.0 * threshold:
        return None  # the start already (nearly) matches
    if float(wanted.max()) < 0.1:
        return None
    answer = {entry["path"]: float(get_path(target, entry["path"])) for entry in free}
    return Challenge("", "match", "", target, answer, start=start, free=free, pass_delta_e=threshold)


def _draw_predict(scene: Scene, level: Level, rng: random.Random, before: list[Challenge]) -> Challenge | None:
    quantity = rng.choice(level.spec["ask"])
    where = sample(scene)
    if not len(where.positions):
        return None
    index = rng.randrange(len(where.positions))
    V, n = where.positions[index], where.normals[index]
    readout = analysis.readout(scene, V, n / np.linalg.norm(n))
    if not readout.lights:
        return None
    light = readout.lights[0]
    terms = {t.kind: t for t in readout.terms if t.light == light.index}
    value = {"n_dot_vp": light.n_odot_vp, "att": light.att, "spot": light.spot,
             "diffuse_red": float(terms["diffuse"].value[0]) if "diffuse" in terms else 0.0,
             "specular_red": float(terms["specular"].value[0]) if "specular" in terms else 0.0,
             "c_red": float(readout.color[0])}[quantity]
    if quantity in ("n_dot_vp", "diffuse_red") and value < 0.05:
        return None  # a point the light does not reach says little
    if quantity == "spot" and not 0.05 < value < 0.98:
        return None
    if quantity == "specular_red" and value < 0.02:
        return None
    return Challenge("", "predict", "", scene, round(float(value), 4), tolerance=float(level.spec["tolerance"]),
                     quantity=quantity, point=(V, n / np.linalg.norm(n)))


def _draw_which_equation(scene: Scene, level: Level, rng: random.Random, before: list[Challenge]
                         ) -> Challenge | None:
    pictures = list(level.spec["pictures"])
    rng.shuffle(pictures)
    # Shadings differ inside the triangles, not at the vertices: the level's ranges (a coarse mesh, a tight
    # highlight or cone) see to those. Equations must differ at the vertices.
    if not any(p in ("per_vertex", "per_fragment", "flat") for p in pictures):
        where = sample(scene)
        colours = [vertex_colours(picture_scene(scene, p), where, picture_equation(p)) for p in pictures]
        for i in range(len(colours)):
            for j in range(i):
                if not differs(colours[i], colours[j], 0.08):
                    return None
    letters = [chr(ord("A") + i) for i in range(len(pictures))]
    truth = level.spec.get("answer", "gl")
    return Challenge("", "which_equation", "", scene, letters[pictures.index(truth)], choices=letters,
                     pictures=pictures)


def picture_scene(scene: Scene, picture: str) -> Scene:
    """The scene that draws one of which_equation's pictures (the textbook's has GL's additions taken out; a
    shading's is the scene in that shading)."""
    if picture == "textbook":
        return phong_scene(scene, PHONG_VARIANTS["reflection"])
    if picture in ("per_vertex", "per_fragment", "flat"):
        shaded = scene.copy()
        shaded.view.shading = picture  # type: ignore[assignment]
        return shaded
    return scene


def picture_equation(picture: str) -> Equation:
    if picture == "student":
        return STUDENT_RULE
    if picture == "textbook":
        return phong_equation(PHONG_VARIANTS["reflection"])
    return GL_EQUATION


# ---- what a challenge shows ----


@dataclass(frozen=True)
class Picture:
    """One picture of a challenge: its label (English: translated where it is shown, with _()), the scene and the
    equation it is drawn with."""

    label: str
    scene: Scene
    equation: Equation = GL_EQUATION


def pictures_of(challenge: Challenge, answer: dict[str, float] | None = None) -> list[Picture]:
    """The pictures a challenge shows, in order, labelled (in English, for _()): which_term the scene with
    every term on and the picture to name; match the target and the student's scene (with `answer`'s values);
    predict the scene (the point is marked on it: point_pixel); which_equation A, B, (C)."""
    if challenge.kind == "which_term":
        everything = challenge.scene.copy()
        for name in TERM_NAMES:
            setattr(everything.terms, name, True)
        assert challenge.shown is not None
        return [Picture(N_("every term on"), everything), Picture(N_("which term?"), challenge.shown)]
    if challenge.kind == "match":
        assert challenge.start is not None
        mine = answered_scene(challenge, answer) if answer is not None else challenge.start
        return [Picture(N_("target"), challenge.scene), Picture(N_("yours"), mine)]
    if challenge.kind == "predict":
        return [Picture(N_("the marked point"), challenge.scene)]
    return [Picture(letter, picture_scene(challenge.scene, kind), picture_equation(kind))
            for letter, kind in zip(challenge.choices, challenge.pictures, strict=True)]


def point_pixel(challenge: Challenge, size: tuple[int, int]) -> tuple[float, float]:
    """predict: where the marked point is in a picture of `size` (x right, y down, pixels)."""
    from app.core.camera import fitted_size, projection_matrix

    assert challenge.point is not None
    width, height = size
    fitted = fitted_size(size, challenge.scene.camera.viewport)
    clip = projection_matrix(challenge.scene.camera, fitted[0] / fitted[1]) @ np.append(challenge.point[0], 1.0)
    x, y = clip[0] / clip[3], clip[1] / clip[3]
    left, top = (width - fitted[0]) / 2, (height - fitted[1]) / 2
    return left + (x + 1) / 2 * fitted[0], top + (1 - y) / 2 * fitted[1]


# ---- checking ----


def _colour() -> Any:
    """colour-science, imported quietly and without its side effect: at import it sets NumPy's print options to
    1.13's legacy (str(np.float32(123456.79)) is then '123457.0'), which would change every number the GLSL and
    C exports write afterwards, so they are put back."""
    options = np.get_printoptions()
    try:
        with warnings.catch_warnings():  # it warns of the optional SciPy and Matplotlib at import
            warnings.simplefilter("ignore")
            import colour
    finally:
        np.set_printoptions(**options)
    return colour


SCORE_PERCENTILE = 95  # match's score: the CIEDE2000 difference that 95% of the object's pixels stay within


def delta_e(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The CIEDE2000 difference of each pair of sRGB colours (…, 3) in [0, 1], as colour-science computes it
    (the colours as the screen shows them: sRGB-encoded, D65)."""
    colour = _colour()
    lab_a = colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.clip(a, 0.0, 1.0)))
    lab_b = colour.XYZ_to_Lab(colour.sRGB_to_XYZ(np.clip(b, 0.0, 1.0)))
    result: np.ndarray = np.asarray(colour.delta_E(lab_a, lab_b, method="CIE 2000"), dtype=np.float64)
    return result


def score_delta_e(a: np.ndarray, b: np.ndarray) -> float:
    """match's score of two sets of colours: the SCORE_PERCENTILE-th percentile of their ΔE00 (a highlight
    in the wrong place counts even where it covers a tenth of the object, as a mean would not let it)."""
    return float(np.percentile(delta_e(a, b), SCORE_PERCENTILE)) if len(a) else 0.0


def picture_delta_e(target: np.ndarray, answer: np.ndarray, background: Sequence[float]) -> float:
    """score_delta_e over the object's pixels of two (H, W, 3) uint8 pictures: the pixels where either shows the
    object (not the background colour)."""
    back = np.rint(np.clip(np.asarray(background[:3]), 0, 1) * 255)
    on_object = ((np.abs(target.astype(int) - back).max(axis=2) > 0)
                 | (np.abs(answer.astype(int) - back).max(axis=2) > 0))
    if not on_object.any():
        return 0.0
    return score_delta_e(target[on_object] / 255.0, answer[on_object] / 255.0)


# Pictures(scene, equation) → (H, W, 3) uint8 at PICTURE_SIZE: the caller's renderer (GPU layer)
Pictures = Callable[[Scene, Equation], np.ndarray]


@dataclass(frozen=True)
class Verdict:
    correct: bool
    expected: str | float | dict[str, float]
    delta_e: float | None = None  # match: picture_delta_e of the answer's picture against the target's


def answered_scene(challenge: Challenge, answer: dict[str, float]) -> Scene:
    """The student's scene (match) with the answer's values at the free paths."""
    assert challenge.start is not None
    scene = challenge.start.copy()
    for path, value in answer.items():
        set_path(scene, path, float(value))
    return scene


def check(challenge: Challenge, answer: object, pictures: Pictures | None = None) -> Verdict:
    """Whether `answer` is right. Of the wrong type or out of range it is wrong, never an error. match needs
    `pictures` (the object's pixels are compared)."""
    expected = challenge.answer
    if challenge.kind in ("which_term", "which_equation"):
        return Verdict(isinstance(answer, str) and answer == expected, expected)
    if challenge.kind == "predict":
        ok = isinstance(answer, (int, float)) and not isinstance(answer, bool) and math.isfinite(answer) \
            and abs(float(answer) - float(expected)) <= challenge.tolerance + 1e-12  # type: ignore[arg-type]
        return Verdict(bool(ok), expected)
    if not isinstance(answer, dict) or set(answer) != {entry["path"] for entry in challenge.free}:
        return Verdict(False, expected)
    for entry in challenge.free:
        value = answer[entry["path"]]
        if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value) \
                or not entry["low"] <= value <= entry["high"]:
            return Verdict(False, expected)
    assert pictures is not None, "match is scored on pictures"
    target = pictures(challenge.scene, GL_EQUATION)
    mine = pictures(answered_scene(challenge, answer), GL_EQUATION)
    delta = picture_delta_e(target, mine, challenge.scene.view.background)
    return Verdict(delta <= challenge.pass_delta_e, expected, delta)


def points(correct_on_try: int | None) -> int:
    """What a challenge earns: answered right on try 1 or 2, or not (None)."""
    return {1: POINTS_FIRST_TRY, 2: POINTS_SECOND_TRY}.get(correct_on_try or 0, 0)


def stars(score: int, max_score: int) -> int:
    """0–3 stars for a level's score: 3 for full marks."""
    return 0 if max_score <= 0 else int(MAX_STARS * score // max_score)


# ---- hints and answers ----


def term_name(term: str) -> str:
    from app.core.term_switches import TERM_NAMES_SHOWN

    return _(TERM_NAMES_SHOWN[term])


def hint(challenge: Challenge, answer: object) -> str:
    """What to look at after a wrong first try (without giving the answer away)."""
    if challenge.kind == "which_term":
        expected = str(challenge.answer)
        if expected in ("emission", "global_ambient"):
            return _("Look at the whole object: the term you are after adds the same colour at every point, "
                     "whatever the light and the normal.")
        if expected == "ambient":
            return _("The term you are after is flat like a_cm*a_cs, but it belongs to the light: att_i·spot_i "
                     "scale it.")
        if expected == "diffuse":
            return _("Look at the shading from light to dark across the object: it follows n⊙VP_pli.")
        if expected == "specular":
            return _("Look for the highlight: it depends on the viewer, through ĥ_i.")
        if expected == "attenuation":
            return _("Compare near and far: the factor you are after makes the light fall off with distance.")
        return _("Look at the edge of the lit area: the factor you are after cuts the light off outside a cone.")
    if challenge.kind == "predict":
        return {
            "n_dot_vp": _("n⊙VP_pli is the cosine between n and the unit vector to the light, 0 if negative."),
            "att": _("att_i = 1 / (k_0i + k_1i·d + k_2i·d²), d the distance from V to the light."),
            "spot": _("spot_i = (P_pliV·ŝ_dli)^s_rli inside the cone, 0 outside it; P_pliV = −VP_pli."),
            "diffuse_red": _("The diffuse term is att_i·spot_i·(n⊙VP_pli)·d_cm*d_cli: multiply the red channels."),
            "specular_red": _("The specular term is att_i·spot_i·f_i·(n⊙ĥ_i)^s_rm·s_cm*s_cli, ĥ_i the unit "
                              "vector of VP_pli + VP_e."),
            "c_red": _("c adds e_cm, a_cm*a_cs and each light's three terms, then clamps to [0, 1]."),
        }[challenge.quantity]
    if challenge.kind == "which_equation":
        if "flat" in challenge.pictures and challenge.answer == challenge.choices[challenge.pictures.index("flat")]:
            return _("glShadeModel(GL_FLAT) fills each triangle with one colour, its last vertex's: look for facets.")
        if "gl" in challenge.pictures:
            return _("GL keys f_i on n⊙VP_pli (eq. 2.2): no highlight where the light is behind the surface. At the "
                     "same s_rm, the textbook's reflection vector makes a smaller highlight than GL's ĥ_i.")
        return _("GL 1.x/2.1 lights each vertex and blends the colours across a triangle: a highlight or a cone "
                 "between the vertices is smeared or lost.")
    return match_hint(challenge, answer)


def match_hint(challenge: Challenge, answer: object) -> str:
    """The analysis the app has: the term whose vertex colours differ most from the target's, and which way."""
    if not isinstance(answer, dict):
        return _("Move the free sliders until your picture matches the target.")
    try:
        mine = answered_scene(challenge, {k: float(v) for k, v in answer.items()})
    except (ValueError, TypeError):
        return _("Move the free sliders until your picture matches the target.")
    where = sample(challenge.scene)
    target_terms, my_terms = term_colours(challenge.scene, where), term_colours(mine, where)
    term = max(target_terms, key=lambda t: float(np.abs(target_terms[t] - my_terms[t]).mean()))
    mine_total, target_total = float(my_terms[term].sum()), float(target_terms[term].sum())
    name = term_name(term)
    if term == "specular" and any(e["path"].endswith("shininess") for e in challenge.free):
        broad_mine, broad_target = _spread(my_terms[term]), _spread(target_terms[term])
        if broad_mine > broad_target:
            return _("The highlight is too broad: s_rm is too low.")
        return _("The highlight is too small: s_rm is too high.")
    channel = int(np.argmax(np.abs(my_terms[term].sum(axis=0) - target_terms[term].sum(axis=0))))
    colour_name = (_("red"), _("green"), _("blue"))[channel]
    if mine_total > target_total:
        return _("The {term} term is too bright, most of all in {colour}.").format(term=name, colour=colour_name)
    return _("The {term} term is too dark, most of all in {colour}.").format(term=name, colour=colour_name)


def _spread(values: np.ndarray) -> float:
    brightness = values.sum(axis=1)
    peak = float(brightness.max())
    return 0.0 if peak <= 0 else float((brightness > 0.5 * peak).mean())


def term_colours(scene: Scene, where: Sample) -> dict[str, np.ndarray]:
    """Each additive term's colours (N, 3) at the sample's vertices, summed over the lights."""
    result = evaluate(scene, where.positions, where.normals)
    colours = {"emission": np.broadcast_to(result.emission, where.positions.shape).copy(),
               "global_ambient": np.broadcast_to(result.global_ambient, where.positions.shape).copy()}
    for name in ("ambient", "diffuse", "specular"):
        total = np.zeros(where.positions.shape)
        for light in result.lights:
            total = total + getattr(light, name)
        colours[name] = total
    return colours


def why(challenge: Challenge) -> str:
    """The answer, with why, after the second wrong try."""
    if challenge.kind == "which_term":
        term = str(challenge.answer)
        reasons = WHY_ALONE if challenge.mode == "alone" else WHY_OFF
        return _("It is {term}: {reason}").format(term=term_name(term), reason=_(reasons[term]))
    if challenge.kind == "which_equation":
        letter = str(challenge.answer)
        labels = "; ".join(f"{chr(ord('A') + i)}: {_(EQUATION_LABELS[p])}" for i, p in enumerate(challenge.pictures))
        return _("It is {letter}. {labels}. {reason}").format(letter=letter, labels=labels,
                                                              reason=hint(challenge, None))
    if challenge.kind == "predict":
        return _("It is {value}. {reason}").format(value=number_text(float(challenge.answer)),  # type: ignore[arg-type]
                                                   reason=hint(challenge, None))
    assert isinstance(challenge.answer, dict)
    values = ", ".join(f"{entry['symbol']} = {number_text(challenge.answer[entry['path']])}"
                       for entry in challenge.free)
    return _("The target has {values}.").format(values=values)


WHY_OFF = {  # what the picture lost with the term off (the lessons' words)
    "emission": N_("with it off, every point lost the same colour, e_cm, whatever the light and the normal."),
    "global_ambient": N_("with it off, every point lost the same colour, a_cm*a_cs, whatever the light and the "
                         "normal."),
    "ambient": N_("with it off, every point lost a_cm*a_cli, the light's ambient, scaled by att_i·spot_i only."),
    "diffuse": N_("with it off, the shading from light to dark that follows n⊙VP_pli is gone; the flat terms and "
                  "the highlight stay."),
    "specular": N_("with it off, the highlight is gone; it follows ĥ_i, so it moves with the viewer."),
    "attenuation": N_("with it off, att_i = 1 everywhere: the light no longer falls off with the distance."),
    "spot": N_("with it off, spot_i = 1 everywhere: the light reaches beyond its cone."),
}
WHY_ALONE = {  # what the picture shows with the term alone
    "emission": N_("alone, it is one flat colour, e_cm, at every point: no light, normal or viewer in it."),
    "global_ambient": N_("alone, it is one flat colour, a_cm*a_cs, at every point: no light, normal or viewer in it."),
    "ambient": N_("alone, it is a_cm*a_cli times att_i·spot_i: flat, unless the light falls off or has a cone."),
    "diffuse": N_("alone, it is the shading from light to dark that follows n⊙VP_pli, with no highlight."),
    "specular": N_("alone, it is the highlight only: att_i·spot_i·f_i·(n⊙ĥ_i)^s_rm·s_cm*s_cli, fading to black away "
                   "from it."),
}


def number_text(value: float) -> str:
    return f"{value:.4f}".rstrip("0").rstrip(".") if value != int(value) else str(int(value))


def question_text(challenge: Challenge) -> str:
    """The question, translated, with what it is about: the quantity asked for (predict)."""
    text = lesson_text(challenge.question)
    if challenge.kind == "predict":
        quantity = QUANTITIES[challenge.quantity]
        asked = _(quantity) if " " in quantity else quantity  # a symbol stays as written
        if asked not in text:
            text = _("{question} Asked for: {quantity}.").format(question=text, quantity=asked)
    if any(kind in challenge.pictures for kind in ("per_vertex", "per_fragment", "flat")):
        return text  # the pictures are the shadings: their labels say which
    shading = challenge.scene.view.shading
    return _("{question} The pictures: {shading}.").format(question=text,
                                                         shading=_(EQUATION_LABELS[shading]))


def inputs_lines(challenge: Challenge) -> list[str]:
    """predict: the inputs at the marked point as the Probe shows them, without the results."""
    assert challenge.point is not None
    V, n = challenge.point
    readout = analysis.readout(challenge.scene, V, n)
    light = readout.lights[0]
    scene = challenge.scene
    source = scene.lights[light.index]
    material = scene.material.front
    lines = [f"V = {analysis.triple(V)}", f"n = {analysis.triple(readout.normal)}",
             f"VP_pl{light.index} = {analysis.triple(light.VP)}"]
    if light.distance is not None:
        lines.append(f"‖VP_pl{light.index}‖ = d = {light.distance:.4f}")
    lines.append(f"VP_e = {analysis.triple(readout.toward_eye)}")
    if challenge.quantity in ("specular_red", "c_red"):
        lines.append(f"ĥ_{light.index} = {analysis.triple(light.h)}")
    lines += [f"e_cm = {analysis.triple(np.asarray(material.emission[:3]))}",
              f"a_cm = {analysis.triple(np.asarray(material.ambient[:3]))}",
              f"d_cm = {analysis.triple(np.asarray(material.diffuse[:3]))}",
              f"s_cm = {analysis.triple(np.asarray(material.specular[:3]))}", f"s_rm = {material.shininess:g}",
              f"a_cs = {analysis.triple(np.asarray(scene.light_model.ambient[:3]))}",
              f"a_cl{light.index} = {analysis.triple(np.asarray(source.ambient[:3]))}",
              f"d_cl{light.index} = {analysis.triple(np.asarray(source.diffuse[:3]))}",
              f"s_cl{light.index} = {analysis.triple(np.asarray(source.specular[:3]))}",
              f"k_0{light.index}, k_1{light.index}, k_2{light.index} = {source.constant_attenuation:g}, "
              f"{source.linear_attenuation:g}, {source.quadratic_attenuation:g}"]
    if source.is_spot:
        lines += [f"ŝ_dl{light.index} = {analysis.triple(_eye_spot(scene, light.index))}",
                  f"c_rl{light.index} = {source.spot_cutoff:g}, s_rl{light.index} = {source.spot_exponent:g}"]
    return lines


def _eye_spot(scene: Scene, index: int) -> np.ndarray:
    from app.core.lighting import eye_space_lights

    light = next(e for e in eye_space_lights(scene) if e.index == index)
    return light.spot_direction


def worked_lines(challenge: Challenge) -> list[str]:
    """predict: the Probe's worked readout at the point, after the answer."""
    assert challenge.point is not None
    V, n = challenge.point
    return analysis.text_lines(analysis.readout(challenge.scene, V, n), challenge.scene.view.shading)


# ---- the key, answers and results ----


def key_json(challenge_set: ChallengeSet, level: int, seed: int, challenges: Sequence[Challenge]) -> dict[str, object]:
    return {"set": challenge_set.id, "seed": seed, "level": level,
            "challenges": [{"id": c.id, "kind": c.kind, "answer": c.answer} for c in challenges]}


def check_answers(challenge_set: ChallengeSet, level: int, seed: int, data: object, pictures: Pictures | None
                  ) -> dict[str, object]:
    """Score answers in the key's shape. A file of another shape raises ChallengeError (the caller's exit 2); an
    answer out of range or of the wrong type is wrong. Answers are matched to challenges by id."""
    if not isinstance(data, dict) or not isinstance(data.get("challenges"), list) \
            or not all(isinstance(c, dict) and isinstance(c.get("id"), str) for c in data["challenges"]):
        raise ChallengeError(_('the answers are not in the key\'s shape: {"challenges": [{"id": …, "answer": …}, …]}'))
    challenges = draw_round(challenge_set, level, seed)
    given = {c["id"]: c.get("answer") for c in data["challenges"]}
    results = []
    for challenge in challenges:
        verdict = check(challenge, given.get(challenge.id), pictures) if challenge.id in given \
            else Verdict(False, challenge.answer)
        results.append({"id": challenge.id, "correct": verdict.correct, "expected": verdict.expected,
                        **({"delta_e": round(verdict.delta_e, 3)} if verdict.delta_e is not None else {})})
    score = sum(1 for r in results if r["correct"])
    return {"set": challenge_set.id, "level": level, "seed": seed, "score": score, "max_score": len(challenges),
            "challenges": results}


RESULT_FIELDS = ("time", "set", "level", "seed", "challenge", "tries", "score")


def result_line(time_text: str, challenge_set: str, level: int, seed: int, challenge: str, tries: int, score: int
                ) -> str:
    """One answered challenge as a JSON line of the results file."""
    return json.dumps(dict(zip(RESULT_FIELDS, (time_text, challenge_set, level, seed, challenge, tries, score),
                               strict=True)), ensure_ascii=False) + "\n"


def read_results(text: str) -> list[dict[str, object]]:
    """The results file's lines that are whole (a line cut by a crash is skipped)."""
    rows = []
    for line in text.splitlines():
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(row, dict) and all(key in row for key in RESULT_FIELDS):
            rows.append(row)
    return rows


def results_csv(rows: Sequence[dict[str, object]]) -> str:
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=RESULT_FIELDS, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def read_results_csv(text: str, student: str) -> list[dict[str, object]]:
    """A results CSV (File > Export results) as rows with a "student" column (the file's name). Raises
    ChallengeError where the header is not the export's."""
    reader = csv.DictReader(io.StringIO(text))
    if reader.fieldnames is None or list(reader.fieldnames)[:len(RESULT_FIELDS)] != list(RESULT_FIELDS):
        raise ChallengeError(_("not a Lighting Lab results file (its first line is not {header})").format(
            header=",".join(RESULT_FIELDS)))
    return [{"student": student, **row} for row in reader]
