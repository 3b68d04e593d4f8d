"""The "Challenges" view: practice that asks and checks (issue 24), after PhET's Game screens. Choose a set and a
level; one challenge at a time; Check; a hint after a wrong try, the answer with why after the second; points and
stars; a new round with new numbers (or the seed a teacher gives the class). The round's state is
app/core/practice.py, its challenges app/core/challenges.py, its pictures app/gpu/challenge_pictures.py, drawn
only when the challenge or (match) the student's values change. Each answered challenge is one line of the
config folder's results.jsonl; File > Export results writes them as CSV, and *Results of a class…* shows a
folder of such CSV files (one per student) as one table.

UI layer.
"""

from __future__ import annotations

import random
from pathlib import Path

from imgui_bundle import hello_imgui, imgui

from app.core import challenges, practice, presets
from app.core.challenges import ChallengeError, ChallengeSet
from app.core.document import home_dir
from app.core.i18n import _, lesson_text, tr_id
from app.core.model import TERM_NAMES
from app.core.state import LabState
from app.gpu.figures import Figures
from app.gpu.renderer import Renderer
from app.ui import theme
from app.ui.layout import button_width, next_item_width, same_line_if_fits, wrapped
from app.ui.views.figure_modes import Textures, use_window_framebuffer

STAR_POINTS = 5


def results_path() -> Path:
    return home_dir() / practice.RESULTS_FILE


class ChallengesView:
    """The view's state: the sets, the round being played, the pictures' textures, what was typed."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.figures = Figures(renderer)
        self.textures = Textures(renderer)
        self.sets: list[ChallengeSet] = []
        self.problem = ""  # a round that could not be drawn: one line
        self.set_problem = ""  # a set of an added folder that could not be read: one line
        self.set_index = 0
        self.level = 1
        self.seed = 1
        self.round: practice.Practice | None = None
        self.typed = 0.0  # predict's answer box
        self.values: dict[str, float] = {}  # match: the free parameters' values
        self._drawn: tuple[object, ...] | None = None  # what the textures show: (challenge id, values)
        self.labels: list[str] = []
        self.best: dict[tuple[str, int], int] = {}  # (set, level) → the most stars of a whole round
        self.table: list[dict[str, object]] = []  # Results of a class: every student's rows
        self.table_folder = ""
        self.totals = ""  # each student's total of that table, one line
        self._folders: tuple[str, ...] | None = None  # the preset folders whose challenges/ sets are listed

    # ---- the sets, rounds and results ----

    def _load_sets(self, folders: tuple[str, ...]) -> None:
        """The shipped sets, then those in the `challenges` folder of each preset folder added in the Presets view
        (as the shipped ones are in presets/challenges); a set that cannot be read is left out, with its line."""
        self.sets, problems = [], []
        for path in challenges.set_files([Path(folder) / presets.CHALLENGES_FOLDER for folder in folders]):
            try:
                self.sets.append(challenges.load_set(path))
            except ChallengeError as error:
                problems.append(str(error))
        self.set_problem = problems[0] if problems else ""
        self._folders = folders
        self.set_index = min(self.set_index, max(len(self.sets) - 1, 0))
        self._read_best()

    def _read_best(self) -> None:
        try:
            rows = challenges.read_results(results_path().read_text(encoding="utf-8"))
        except OSError:
            rows = []
        self.best = {(s.id, level): stars for s in self.sets for level, stars in practice.best_stars(rows, s).items()}

    def _record(self, line: str) -> None:
        try:
            practice.append_result(results_path(), line)
        except OSError as error:
            self.problem = _("The result was not kept: {reason}").format(reason=error.strerror or error)
        self._read_best()

    def start(self, set_id: str | None = None, level: int | None = None, seed: int | None = None) -> None:
        """A new round: of the chosen (or given) set and level, from `seed` (default: new numbers)."""
        if set_id is not None:
            self.set_index = next(i for i, s in enumerate(self.sets) if s.id == set_id)
        if level is not None:
            self.level = level
        self.seed = seed if seed is not None else random.randrange(1, 100_000)
        try:
            self.round = practice.Practice.start(self.sets[self.set_index], self.level, self.seed, self._record)
            self.problem = ""
        except ChallengeError as error:
            self.round, self.problem = None, str(error)
        self._new_challenge()

    def _new_challenge(self) -> None:
        self.typed = 0.0
        self._drawn = None
        challenge = self.round.current if self.round is not None else None
        self.values = ({entry["path"]: float(challenges.get_path(challenge.start, entry["path"]))
                        for entry in challenge.free} if challenge is not None and challenge.start is not None else {})

    def answer(self, value: object) -> None:
        """Check an answer to the current challenge (a term's name, a letter, a number, or for match the free
        values: None)."""
        if self.round is None or self.round.current is None:
            return
        if self.round.current.kind == "match":
            value = dict(self.values)
        from app.gpu.challenge_pictures import drawer

        self.round.submit(value, drawer(self.figures))
        use_window_framebuffer(self.renderer)

    def next(self) -> None:
        if self.round is not None:
            self.round.next()
            self._new_challenge()

    def _pictures(self) -> None:
        """Draw the current challenge's pictures into textures when the challenge or the free values changed."""
        challenge = self.round.current if self.round is not None else None
        if challenge is None:
            return
        key = (challenge.id, tuple(sorted(self.values.items())))
        if key == self._drawn:
            return
        from app.gpu.challenge_pictures import render

        answer = dict(self.values) if challenge.kind == "match" else None
        pictures = render(self.figures, challenge, challenges.PICTURE_SIZE, answer)
        use_window_framebuffer(self.renderer)
        self.labels = []
        for number, (label, pixels) in enumerate(pictures):
            self.textures.put(f"picture{number}", pixels)
            self.labels.append(label)
        self._drawn = key

    def release(self) -> None:
        self.textures.release()
        self.figures.release()

    # ---- the view ----

    def gui(self, state: LabState) -> None:
        folders = tuple(state.document.settings.preset_folders)
        if folders != self._folders:
            self._load_sets(folders)
        if not self.sets:
            wrapped(self.set_problem or _("No challenge set was found."), theme.vec4(theme.palette().note))
            return
        if self.round is None and not self.problem:
            self.start(seed=self.seed)
        self._chooser()
        if self.set_problem:
            wrapped(self.set_problem, theme.vec4(theme.palette().note))
        if self.problem:
            wrapped(self.problem, theme.vec4(theme.palette().note))
        if self.round is not None:
            self._round_gui(state)
        imgui.separator()
        self._results_gui(state)

    def _chooser(self) -> None:
        current = self.sets[self.set_index]
        next_item_width(18, tr_id("Set", "challenges.set"))
        if imgui.begin_combo(tr_id("Set", "challenges.set"), lesson_text(current.title)):
            for index, challenge_set in enumerate(self.sets):
                if imgui.selectable(f"{lesson_text(challenge_set.title)}###set.{challenge_set.id}",
                                    index == self.set_index)[0] and index != self.set_index:
                    self.set_index, self.level = index, 1
                    self.start(seed=self.seed)
            imgui.end_combo()
        level = current.levels[self.level - 1]
        next_item_width(18, tr_id("Level", "challenges.level"))
        if imgui.begin_combo(tr_id("Level", "challenges.level"), self._level_label(current, self.level, level.title)):
            for number, each in enumerate(current.levels, start=1):
                if imgui.selectable(f"{self._level_label(current, number, each.title)}###level.{number}",
                                    number == self.level)[0] and number != self.level:
                    self.level = number
                    self.start(seed=self.seed)
            imgui.end_combo()
        next_item_width(8, tr_id("Seed", "challenges.seed"))
        changed, seed = imgui.input_int(tr_id("Seed", "challenges.seed"), self.seed, 1, 10,
                                        imgui.InputTextFlags_.enter_returns_true)
        if changed and seed >= 0:
            self.start(seed=seed)
        same_line_if_fits(button_width(tr_id("New round", "challenges.new_round")))
        if imgui.button(tr_id("New round", "challenges.new_round")):
            self.start()
        if imgui.is_item_hovered():
            imgui.set_tooltip(_("New numbers: the same level with another seed. A class given one seed gets the "
                                "same challenges on every machine."))

    def _level_label(self, challenge_set: ChallengeSet, number: int, title: str) -> str:
        stars = self.best.get((challenge_set.id, number), 0)
        return _("{number} · {title} ({stars} of {most} stars)").format(
            number=number, title=lesson_text(title), stars=stars, most=challenges.MAX_STARS)

    def _round_gui(self, state: LabState) -> None:
        run = self.round
        assert run is not None
        challenge = run.current
        imgui.text(_("Score {score} of {max_score}").format(score=run.score, max_score=run.max_score))
        if challenge is None:
            imgui.text(_("Round over: {stars} of {most} stars").format(stars=run.stars, most=challenges.MAX_STARS))
            draw_stars(run.stars)
            wrapped(_("Press New round for new numbers, or choose another level."))
            state.digit_keys_taken = False
            return
        progress = _("challenge {number} of {count}").format(number=run.index + 1, count=len(run.challenges))
        same_line_if_fits(imgui.calc_text_size(progress).x)
        imgui.text_disabled(progress)
        wrapped(challenges.question_text(challenge))
        self._pictures()
        self._show_pictures()
        answering = not run.finished
        state.digit_keys_taken = answering and challenge.kind == "which_term" and imgui.is_window_focused(
            imgui.FocusedFlags_.root_and_child_windows)
        if challenge.kind == "which_term":
            self._term_buttons(answering)
        elif challenge.kind == "which_equation":
            for number, letter in enumerate(challenge.choices):
                if number:
                    same_line_if_fits(4 * hello_imgui.em_size())
                imgui.begin_disabled(not answering)
                if imgui.button(f"{letter}###answer.{letter}", imgui.ImVec2(4 * hello_imgui.em_size(), 0)):
                    self.answer(letter)
                imgui.end_disabled()
        elif challenge.kind == "predict":
            for line in challenges.inputs_lines(challenge):
                imgui.text(line)
            next_item_width(10, tr_id("Your answer", "challenges.typed"))
            imgui.begin_disabled(not answering)
            _typed, self.typed = imgui.input_float(tr_id("Your answer", "challenges.typed"), self.typed, 0.0, 0.0,
                                                   "%.4f")
            same_line_if_fits(button_width(tr_id("Check", "challenges.check")))
            if imgui.button(tr_id("Check", "challenges.check")):
                self.answer(float(self.typed))
            imgui.end_disabled()
        else:
            self._free_sliders(answering)
        self._feedback(challenge)

    def _show_pictures(self) -> None:
        count = len(self.labels)
        if not count:
            return
        spacing = imgui.get_style().item_spacing.x
        width = min(challenges.PICTURE_SIZE[0], (imgui.get_content_region_avail().x - spacing * (count - 1)) / count)
        height = width * challenges.PICTURE_SIZE[1] / challenges.PICTURE_SIZE[0]
        for number, label in enumerate(self.labels):
            if number:
                imgui.same_line()
            imgui.begin_group()
            self.textures.show(f"picture{number}", (width, height))
            imgui.text(_(label))  # translated as drawn: a live change of language shows at once
            imgui.end_group()

    def _term_buttons(self, answering: bool) -> None:
        imgui.begin_disabled(not answering)
        for key, term in enumerate(TERM_NAMES, start=1):
            label = f"{key} · {challenges.term_name(term)}###answer.{term}"
            if key > 1:
                same_line_if_fits(button_width(label))
            if imgui.button(label) or (answering and imgui.is_window_focused(
                    imgui.FocusedFlags_.root_and_child_windows) and not imgui.get_io().want_text_input
                    and imgui.is_key_pressed(getattr(imgui.Key, f"_{key}"), False)):
                self.answer(term)
        imgui.end_disabled()

    def _free_sliders(self, answering: bool) -> None:
        challenge = self.round.current if self.round is not None else None
        assert challenge is not None
        imgui.begin_disabled(not answering)
        for entry in challenge.free:
            flags = imgui.SliderFlags_.logarithmic.value if entry.get("log") else 0
            next_item_width(16, entry["symbol"])
            _moved, value = imgui.slider_float(f"{entry['symbol']}###free.{entry['path']}", self.values[entry["path"]],
                                          entry["low"], entry["high"], "%.2f", flags)
            self.values[entry["path"]] = float(value)
        if imgui.button(tr_id("Check", "challenges.check")):
            self.answer(None)
        imgui.end_disabled()
        if self.round is not None and self.round.delta_e is not None:
            score = _("ΔE00 {value:.1f}, passes at {limit:g}").format(value=self.round.delta_e,
                                                                     limit=challenge.pass_delta_e)
            same_line_if_fits(imgui.calc_text_size(score).x)
            imgui.text(score)

    def _feedback(self, challenge: challenges.Challenge) -> None:
        run = self.round
        assert run is not None
        if run.feedback == "correct":
            wrapped(_("Right! {points} points.").format(points=run.earned[-1]),
                    theme.vec4(theme.palette().terms["diffuse"]))
        elif run.feedback == "hint":
            wrapped(_("Not yet. Hint: {hint} Try again.").format(hint=run.message),
                    theme.vec4(theme.palette().note))
        elif run.feedback == "answer":
            wrapped(run.message, theme.vec4(theme.palette().note))
        if run.finished and challenge.kind == "predict":  # the Probe's readout, worked, once it is over
            for line in challenges.worked_lines(challenge):
                imgui.text(line)
        if run.finished and imgui.button(tr_id("Next", "challenges.next")):
            self.next()

    def _results_gui(self, state: LabState) -> None:
        if imgui.button(tr_id("Export results…", "challenges.export")):
            state.wants_path = "results"
        same_line_if_fits(button_width(tr_id("Results of a class…", "challenges.class")))
        if imgui.button(tr_id("Results of a class…", "challenges.class")):
            state.wants_path = "results_folder"
        if state.results_folder is not None and state.results_folder != self.table_folder:
            self.table_folder = state.results_folder
            self.table, problems = read_class(Path(state.results_folder))
            self.totals = class_totals(self.table)
            if problems:
                state.status = problems[0]
        if self.table:
            self._table()

    def _table(self) -> None:
        columns = ("student", *challenges.RESULT_FIELDS)
        flags = imgui.TableFlags_.borders | imgui.TableFlags_.row_bg | imgui.TableFlags_.scroll_y
        height = min(20, len(self.table) + 1) * imgui.get_text_line_height_with_spacing()
        if imgui.begin_table("##class", len(columns), flags, imgui.ImVec2(0, height)):
            for column in columns:
                imgui.table_setup_column(column)
            imgui.table_headers_row()
            for row in self.table:
                imgui.table_next_row()
                for column in columns:
                    imgui.table_next_column()
                    imgui.text(str(row.get(column, "")))
            imgui.end_table()
        wrapped(self.totals)


def class_totals(rows: list[dict[str, object]]) -> str:
    """Each student's total score of a class's table, as one line ("ana: 18; ben: 12")."""
    totals: dict[str, int] = {}
    for row in rows:
        try:
            totals[str(row["student"])] = totals.get(str(row["student"]), 0) + int(str(row["score"]))
        except (KeyError, ValueError):
            continue
    return "; ".join(f"{student}: {total}" for student, total in sorted(totals.items()))


def read_class(folder: Path) -> tuple[list[dict[str, object]], list[str]]:
    """Every results CSV of `folder` (one per student, named after the file) as one table, and one line for
    each file that is not such a file."""
    rows: list[dict[str, object]] = []
    problems = []
    for path in sorted(folder.glob("*.csv")):
        try:
            rows += challenges.read_results_csv(path.read_text(encoding="utf-8"), path.stem)
        except (OSError, UnicodeDecodeError, ChallengeError) as error:
            problems.append(f"{path.name}: {error}")
    if not rows and not problems:
        problems.append(_("{folder} holds no results file (.csv)").format(folder=folder))
    return rows, problems


def draw_stars(earned: int, most: int = challenges.MAX_STARS) -> None:
    """`most` stars in a row, the first `earned` filled (PhET's Game screens show a level's score so): an item of
    its own, drawn with the draw list (the fonts have no star glyph)."""
    import math

    size = 1.6 * hello_imgui.em_size()
    origin = imgui.get_cursor_screen_pos()
    imgui.dummy(imgui.ImVec2(most * size * 1.1, size))
    draw = imgui.get_window_draw_list()
    gold = imgui.get_color_u32(imgui.ImVec4(1.0, 0.78, 0.1, 1.0))
    dim = imgui.get_color_u32(imgui.get_style().color_(imgui.Col_.text_disabled))
    for index in range(most):
        centre = imgui.ImVec2(origin.x + (index + 0.5) * size * 1.1, origin.y + size / 2)
        points: list[imgui.ImVec2Like] = []
        for k in range(2 * STAR_POINTS):
            radius = size / 2 if k % 2 == 0 else size / 5
            angle = -math.pi / 2 + k * math.pi / STAR_POINTS
            points.append(imgui.ImVec2(centre.x + radius * math.cos(angle), centre.y + radius * math.sin(angle)))
        if index < earned:
            for k in range(2 * STAR_POINTS):  # a concave polygon: filled as triangles from the centre
                draw.add_triangle_filled(centre, points[k], points[(k + 1) % len(points)], gold)
        else:
            draw.add_polyline(points, dim, 1.5, imgui.ImDrawFlags_.closed)
