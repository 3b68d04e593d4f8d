"""The printable worksheet of a challenge round (`lighting-lab challenge SET --sheet OUT.pdf`): an A4 PDF made
with fpdf2, two challenges a page, each with its question, its pictures side by side (labelled under them), what
the kind adds (predict's inputs at the marked point, which_term's seven terms, which_equation's letters) and a
box for the answer (match: one per free parameter, with its symbol and range). Every page names the set, the
level and the seed, so a loose page can be matched to its key.

Fonts: hello_imgui's DroidSans for the words and imgui-bundle's Inconsolata for predict's inputs (the UI's own
fonts, found without importing imgui_bundle), with the shipped Hangul subset (app/fonts) and Latin Modern Math as
fallbacks: the subset holds no ASCII, and DroidSans has no Hangul nor ⊙. A character none of them has is
reported in `Worksheet.missing`, not drawn as a silent gap.

Pure core: must not import moderngl, glfw or imgui_bundle. The pictures come from the caller
(app/gpu/challenge_pictures.render), already drawn.
"""

from __future__ import annotations

import importlib.util
import logging
import math
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fpdf import FPDF
from PIL import Image

from app.core import challenges
from app.core.challenges import Challenge, ChallengeSet
from app.core.i18n import _, current_language, lesson_text

HANGUL_FONT = Path(__file__).resolve().parent.parent / "fonts" / "lighting-lab-hangul.ttf"  # the shipped subset
WORDS, CODE, HANGUL, MATHS = "LightingLab", "LightingLabCode", "LightingLabHangul", "LightingLabMaths"

# A4 portrait, in millimetres
PAGE_WIDTH, PAGE_HEIGHT = 210.0, 297.0
MARGIN = 15.0
WIDTH = PAGE_WIDTH - 2 * MARGIN  # the text column
HEADER_Y = 8.0  # the line naming set, level, seed and page
TOP = 18.0  # where a page's content starts
BOTTOM = PAGE_HEIGHT - 12.0  # where it must end
PER_PAGE = 2  # challenges a page
GAP = 5.0  # between pictures, and between a block's parts
PICTURE_WIDTH = 80.0  # one or two pictures; three share the column
INPUTS_SIZE, INPUTS_LINE = 8.0, 3.6  # predict's inputs: points, line height in mm
BOX_HEIGHT = 11.0  # an answer box
CHOICE_SIZE, TICK = 9.0, 4.5  # a choice: points; its tick box with the space after it, mm
RULE = "________"  # where the answer is written
ALIAS_PAGES = "{nb}"  # fpdf2 replaces it by the page count when it writes the file


class WorksheetError(Exception):
    """The worksheet cannot be made (its fonts are not where imgui-bundle puts them): one line."""


@dataclass(frozen=True)
class Worksheet:
    """The PDF's bytes, its page count, and the characters no font of it has (drawn as gaps; empty when all
    are there)."""

    data: bytes
    pages: int
    missing: frozenset[str]


def font_files() -> dict[str, Path]:
    """The worksheet's fonts by family: DroidSans, Inconsolata and Latin Modern Math from imgui-bundle's assets,
    the Hangul subset from app/fonts. WorksheetError where one is not there."""
    spec = importlib.util.find_spec("imgui_bundle")  # finds the package without importing it
    if spec is None or spec.origin is None:
        raise WorksheetError(_("imgui-bundle is not installed, and the worksheet takes its fonts from it"))
    assets = Path(spec.origin).parent / "assets" / "fonts"
    files = {WORDS: assets / "DroidSans.ttf", CODE: assets / "Inconsolata-Medium.ttf", HANGUL: HANGUL_FONT,
             MATHS: assets / "latex" / "latinmodern-math.otf"}
    for path in files.values():
        if not path.is_file():
            raise WorksheetError(_("the font {path} is missing; reinstall Lighting Lab").format(path=path))
    return files


class _Sheet(FPDF):
    """fpdf2's document with the line that names set, level, seed and page at the top of every page."""

    def __init__(self, set_id: str, level: int, seed: int) -> None:
        super().__init__(orientation="portrait", unit="mm", format="A4")
        self.round = set_id, level, seed

    def header(self) -> None:
        self.set_font(WORDS, size=8)
        self.set_text_color(110)
        self.set_xy(MARGIN, HEADER_Y)
        self.cell(WIDTH, 4, running_head(*self.round, self.page_no()), align="R")
        self.set_text_color(0)


def running_head(set_id: str, level: int, seed: int, page: int) -> str:
    """The line at the top of each page; fpdf2 puts the page count where it reads {nb}."""
    return _("Lighting Lab · {set} · level {level} · seed {seed} · page {page}/{pages}").format(
        set=set_id, level=level, seed=seed, page=page, pages=ALIAS_PAGES)


def title(challenge_set: ChallengeSet, level: int) -> str:
    """The sheet's title: the set's and the level's, in the current language."""
    return f"{lesson_text(challenge_set.title)} — {lesson_text(challenge_set.levels[level - 1].title)}"


def worksheet(challenge_set: ChallengeSet, level: int, seed: int, round_: Sequence[Challenge],
              pictures: Sequence[Sequence[tuple[str, np.ndarray]]]) -> Worksheet:
    """The worksheet of a round (challenges.draw_round), `pictures[i]` the labelled (H, W, 3) uint8 pictures of
    challenge i (challenge_pictures.render). WorksheetError where its fonts are missing."""
    pdf = _Sheet(challenge_set.id, level, seed)
    for family, path in font_files().items():
        pdf.add_font(family, "", str(path))
    pdf.set_fallback_fonts([HANGUL, MATHS])
    pdf.set_auto_page_break(False)
    pdf.set_margins(MARGIN, TOP, MARGIN)
    pdf.set_lang(current_language())
    pdf.set_title(title(challenge_set, level))
    pdf.set_creator("Lighting Lab")
    pdf.add_page()
    pdf.set_font(WORDS, size=16)
    pdf.set_xy(MARGIN, TOP)
    pdf.multi_cell(WIDTH, 8, title(challenge_set, level), align="L", new_x="LMARGIN", new_y="NEXT")
    pdf.set_font(WORDS, size=10)
    pdf.cell(WIDTH, 7, _("Name: {rule}").format(rule=RULE * 4), new_x="LMARGIN", new_y="NEXT")
    pdf.ln(3)
    on_page = 0
    for number, (challenge, shown) in enumerate(zip(round_, pictures, strict=True), start=1):
        if on_page == PER_PAGE or pdf.get_y() + _block_height(pdf, number, challenge, shown) > BOTTOM:
            pdf.add_page()
            pdf.set_xy(MARGIN, TOP)
            on_page = 0
        _block(pdf, number, challenge, shown)
        on_page += 1
    with _quiet_fpdf():
        data = bytes(pdf.output())
    missing = frozenset(chr(code) for font in pdf.fonts.values() for code in getattr(font, "missing_glyphs", ()))
    return Worksheet(data, pdf.pages_count, missing)


@contextmanager
def _quiet_fpdf() -> Iterator[None]:
    """fpdf2 logs a font's missing glyphs while it writes; Worksheet.missing says it once, the caller's way."""
    logger = logging.getLogger("fpdf")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


# ---- one challenge ----


def _question(number: int, challenge: Challenge) -> str:
    return f"{number}. {challenges.question_text(challenge)}"


def _picture_width(challenge: Challenge, count: int) -> float:
    if challenge.kind == "predict" or count <= 2:
        return PICTURE_WIDTH
    return (WIDTH - GAP * (count - 1)) / count


def _pictures_height(challenge: Challenge, shown: Sequence[tuple[str, np.ndarray]]) -> float:
    """The pictures' row with their labels (predict: the taller of the picture and its inputs)."""
    if not shown:
        return 0.0
    rows, columns = (int(side) for side in shown[0][1].shape[:2])
    height = _picture_width(challenge, len(shown)) * rows / columns + 5.0
    if challenge.kind == "predict":
        height = max(height, len(challenges.inputs_lines(challenge)) * INPUTS_LINE)
    return height


def _answer_text(challenge: Challenge) -> list[str]:
    """What each answer box says: match one per free parameter with its symbol and range."""
    if challenge.kind == "match":
        return [f"{entry['symbol']} = {RULE * 2}   ({challenges.number_text(entry['low'])}–"
                f"{challenges.number_text(entry['high'])})" for entry in challenge.free]
    if challenge.kind == "predict":
        return [_("Answer (to within ±{tolerance}):").format(tolerance=challenges.number_text(challenge.tolerance))]
    return [_("Answer:")]


def _choices(challenge: Challenge) -> list[str]:
    """which_term: the seven terms numbered 1–7 as the app's keys; which_equation: the pictures' letters."""
    if challenge.kind == "which_term":
        return [f"{index} {challenges.term_name(term)}" for index, term in enumerate(challenge.choices, start=1)]
    if challenge.kind == "which_equation":
        return list(challenge.choices)
    return []


def _choice_rows(pdf: FPDF, choices: list[str]) -> list[list[tuple[str, float]]]:
    """The choices flowed into rows across the column: (text, width with its tick box)."""
    pdf.set_font(WORDS, size=CHOICE_SIZE)
    rows: list[list[tuple[str, float]]] = [[]]
    used = 0.0
    for choice in choices:
        width = TICK + pdf.get_string_width(choice) + 4.0
        if rows[-1] and used + width > WIDTH:
            rows.append([])
            used = 0.0
        rows[-1].append((choice, width))
        used += width
    return rows if rows[0] else []


def _block_height(pdf: FPDF, number: int, challenge: Challenge, shown: Sequence[tuple[str, np.ndarray]]) -> float:
    pdf.set_font(WORDS, size=11)
    question = pdf.multi_cell(WIDTH, 5.5, _question(number, challenge), align="L", dry_run=True,
                              output="HEIGHT")
    assert isinstance(question, (int, float))  # what output="HEIGHT" returns
    rows = len(_choice_rows(pdf, _choices(challenge)))
    return question + GAP / 2 + _pictures_height(challenge, shown) + rows * 7.0 + BOX_HEIGHT + 2 * GAP


def _block(pdf: FPDF, number: int, challenge: Challenge, shown: Sequence[tuple[str, np.ndarray]]) -> None:
    pdf.set_font(WORDS, size=11)
    pdf.multi_cell(WIDTH, 5.5, _question(number, challenge), align="L", new_x="LMARGIN", new_y="NEXT")
    top = pdf.get_y() + GAP / 2
    _pictures(pdf, challenge, shown, top)
    y = top + _pictures_height(challenge, shown)
    for row in _choice_rows(pdf, _choices(challenge)):
        x = MARGIN
        for text, width in row:
            pdf.set_draw_color(60)
            pdf.rect(x, y + 1.6, 3.2, 3.2)
            pdf.set_xy(x + TICK, y)
            pdf.cell(width - TICK, 6.5, text)
            x += width
        y += 7.0
    _answer_boxes(pdf, _answer_text(challenge), y + 1.0)
    pdf.set_xy(MARGIN, y + 1.0 + BOX_HEIGHT + 2 * GAP)


def _pictures(pdf: FPDF, challenge: Challenge, shown: Sequence[tuple[str, np.ndarray]], top: float) -> None:
    """The pictures side by side, each framed and labelled under it; predict's inputs beside its picture."""
    width = _picture_width(challenge, len(shown))
    row = len(shown) * width + GAP * (len(shown) - 1)
    x = MARGIN if challenge.kind == "predict" else MARGIN + (WIDTH - row) / 2
    for label, pixels in shown:
        height = width * pixels.shape[0] / pixels.shape[1]
        pdf.image(Image.fromarray(np.ascontiguousarray(pixels), mode="RGB"), x=x, y=top, w=width, h=height)
        pdf.set_draw_color(160)
        pdf.rect(x, top, width, height)
        pdf.set_font(WORDS, size=9)
        pdf.set_xy(x, top + height + 0.5)
        pdf.cell(width, 4.5, _(label), align="C")
        x += width + GAP
    if challenge.kind == "predict":
        pdf.set_font(CODE, size=INPUTS_SIZE)
        left = MARGIN + width + GAP
        for index, line in enumerate(challenges.inputs_lines(challenge)):
            pdf.set_xy(left, top + index * INPUTS_LINE)
            pdf.cell(WIDTH - width - GAP, INPUTS_LINE, line)


def _answer_boxes(pdf: FPDF, texts: list[str], top: float) -> None:
    """One box per text across the column, the text at its left."""
    width = (WIDTH - GAP * (len(texts) - 1)) / len(texts)
    pdf.set_font(WORDS, size=10)
    pdf.set_draw_color(0)
    for index, text in enumerate(texts):
        x = MARGIN + index * (width + GAP)
        pdf.rect(x, top, width, BOX_HEIGHT)
        pdf.set_xy(x + 2.0, top + 1.0)
        pdf.cell(width - 4.0, 5.0, text)


def pages_for(count: int) -> int:
    """The pages a round of `count` challenges takes (PER_PAGE a page)."""
    return math.ceil(count / PER_PAGE)
