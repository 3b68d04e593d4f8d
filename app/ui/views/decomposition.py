"""The "Decomposition" view: the equation's terms as pictures, laid out as the equation is written,
e_cm + a_cm*a_cs + Σ ambient + Σ diffuse + Σ specular = the sum before the clamp → the picture GL draws (issue 11);
with GL_SEPARATE_SPECULAR_COLOR the two sums c_pri and c_sec apart, each with its clamp, then their colour sum.

UI layer. The pictures come from app/gpu/figures.py (Figures.decomposition), drawn again only when the scene, the
lens, the size or "each light apart" change. A switched-off term is an empty picture with its label; a term with a
negative channel is drawn on the diverging colour map with its legend, not clipped to black.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable

import numpy as np
from imgui_bundle import imgui

from app.core import figure_images as fig
from app.core.i18n import N_, _, current_language
from app.core.state import LabState
from app.core.views_state import DecompositionOptions
from app.gpu.figures import Decomposition, Figures, Term, clamp_words, sum_caption
from app.gpu.renderer import Renderer
from app.ui import theme
from app.ui.layout import wrap_lines, wrapped
from app.ui.views.figure_modes import Textures, figure_lens, shading_word, use_window_framebuffer

TITLE = N_("Decomposition")
MIN_PICTURE_EM = 5.0
LEGEND_BAR_EM = 0.6  # the height of the diverging map's colour bar


@dataclasses.dataclass(frozen=True)
class Shown:
    """One picture of the strip: its texture's name, its label lines, the operator after it, its legend."""

    texture: str
    lines: list[str]  # the symbol as written, then words
    operator: str
    legend: float | None = None  # the diverging map's ±scale, when the picture is drawn on it
    new_row: bool = False  # starts a row of its own: the next line of the equation


@dataclasses.dataclass(frozen=True)
class Box:
    """Something the view drew last frame, in screen pixels (tests check that nothing is cut or overlaps)."""

    kind: str  # "symbol", "words", "picture", "legend", "bar", "scale", "operator"
    text: str
    picture: int  # the index in `shown` it belongs to
    rect: tuple[float, float, float, float]  # x0, y0, x1, y1


class DecompositionView:
    """Public for tests: `renders` (how many times the terms were drawn), `result` (the last Decomposition),
    `textures.images` ("term0", "term1", …, "sum", "final"; with separate specular "primary", "primary.clamped",
    "secondary", "secondary.clamped": what each picture shows), `shown` (their labels), `boxes` (what the last
    frame drew where)."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.figures = Figures(renderer)
        self.textures = Textures(renderer)
        self._inputs: tuple[object, ...] | None = None
        self.result: Decomposition | None = None
        self.shown: list[Shown] = []
        self.boxes: list[Box] = []
        self.renders = 0

    def release(self) -> None:
        self.figures.release()
        self.textures.release()
        self._inputs = None

    def gui(self, state: LabState) -> None:
        views = state.views
        changed, per_light = imgui.checkbox(_("each light apart") + "###decomposition.per_light",
                                            views.decomposition.per_light)
        if changed:
            views.decomposition = DecompositionOptions(per_light=per_light)
        imgui.set_item_tooltip(_("Σ over the lights, or each enabled light's ambient, diffuse and specular terms "
                                 "as pictures of their own."))
        wrapped(_description(state), disabled=True)
        em = imgui.get_font_size()
        gap = 1.6 * em  # room for the + and = between the pictures
        line = imgui.get_text_line_height_with_spacing()
        available = imgui.get_content_region_avail()
        side = _picture_side(available.x, available.y, self._groups(state), gap, 4 * line + 3.2 * em,
                             MIN_PICTURE_EM * em)
        self._compute(state, (side, side))
        self._draw(side, gap)

    def _groups(self, state: LabState) -> list[int]:
        """How many pictures each row of the equation has (the rows that start anew), for the pictures' size."""
        lights = sum(light.enabled for light in state.scene.lights)
        per_light = state.views.decomposition.per_light
        if state.scene.light_model.color_control != "separate_specular_color":
            return [2 + (2 + 3 * lights if per_light else 5)]
        primary, secondary = (2 + 2 * lights, lights) if per_light else (4, 1)
        return [primary + 2, secondary + 2, 3]

    def _compute(self, state: LabState, size: tuple[int, int]) -> None:
        lens = figure_lens(state)
        language = current_language()  # the labels are made here: View > Language makes them again
        inputs = (state.scene, lens, size, state.views.decomposition, language)
        if inputs == self._inputs:
            return
        result = self.figures.decomposition(state.scene, size, lens, state.views.decomposition)
        use_window_framebuffer(self.renderer)
        self.renders += 1
        self._inputs = (state.scene.copy(), dataclasses.replace(lens), size, state.views.decomposition, language)
        self.result = result
        self.textures.images.clear()
        terms = [self._term(index, term, result) for index, term in enumerate(result.terms)]
        self.textures.put("final", result.final)
        final = Shown("final", [_("clamp"), _("the picture GL draws (GL 2.1 §2.14.6, §3.9)")], "")
        if result.separate is None:
            total = self._put("sum", result.total, result)
            self.shown = [*_joined(terms, "="),
                          Shown("sum", ["c_pri + c_sec", sum_caption(total)], "→", _legend(total)), final]
            return
        sums = result.separate
        clamped = clamp_words(result.shading)
        secondary = {index for index, term in enumerate(result.terms) if term.secondary}
        rows: list[list[Shown]] = []
        for name, symbol, parts, before, after in (
                ("primary", "c_pri", [shown for index, shown in enumerate(terms) if index not in secondary],
                 sums.primary, sums.primary_clamped),
                ("secondary", "c_sec", [shown for index, shown in enumerate(terms) if index in secondary],
                 sums.secondary, sums.secondary_clamped)):
            unclamped = self._put(name, before, result)
            self._put(f"{name}.clamped", after, result)
            rows.append([*_joined(parts, "="),
                         Shown(name, [symbol, sum_caption(unclamped)], "→", _legend(unclamped)),
                         Shown(f"{name}.clamped", [f"clamp({symbol})", clamped], "")])
        rows.append([Shown("primary.clamped", ["clamp(c_pri)", clamped], "+"),
                     Shown("secondary.clamped", ["clamp(c_sec)", clamped], "→"), final])
        self.shown = [dataclasses.replace(shown, new_row=index == 0) for row in rows
                      for index, shown in enumerate(row)]

    def _term(self, index: int, term: Term, result: Decomposition) -> Shown:
        """Term `index`'s picture put in its texture, and its label."""
        name = f"term{index}"
        if term.on:
            picture = self._put(name, term.color, result)
            lines = [term.symbol, _(TERM_WORDS[term.name])]
        else:
            background = fig.quantize(np.asarray(result.background[:3]))
            self.textures.put(name, np.broadcast_to(background, term.color.shape).copy())
            picture, lines = None, [term.symbol, _("switched off")]
        if term.light is not None:
            lines[1] += f" · GL_LIGHT{term.light}"
        return Shown(name, lines, "+", _legend(picture))

    def _put(self, name: str, image: fig.FloatImage, result: Decomposition) -> fig.ShownTerm:
        """An unclamped image put in texture `name` as show_term draws it."""
        shown = fig.show_term(image, result.covered, result.background)
        self.textures.put(name, shown.image)
        return shown

    def _draw(self, side: int, gap: float) -> None:
        """The pictures in rows, each with its label above, its legend under it and its operator after it; a row's
        labels take as many lines as its longest, so no formula is cut."""
        origin = imgui.get_cursor_screen_pos()
        width = imgui.get_content_region_avail().x
        columns = max(1, int((width + gap) // (side + gap)))
        draw = imgui.get_window_draw_list()
        colours = theme.palette()
        colour = imgui.color_convert_float4_to_u32(imgui.get_style().color_(imgui.Col_.text))
        muted = imgui.color_convert_float4_to_u32(imgui.get_style().color_(imgui.Col_.text_disabled))
        line = imgui.get_text_line_height_with_spacing()
        em = imgui.get_font_size()
        measure: Callable[[str], float] = lambda s: imgui.calc_text_size(s).x  # noqa: E731
        labels = [(formula_lines(shown.lines[0], side, measure),
                   [part for words in shown.lines[1:] for part in wrap_lines(words, side, measure)])
                  for shown in self.shown]
        legends = [None if shown.legend is None else _legend_lines(shown.legend, side, measure)
                   for shown in self.shown]
        self.boxes = []
        y = origin.y
        for row in _rows(self.shown, columns):
            label_height = max(len(symbol) + len(words) for symbol, words in (labels[i] for i in row)) * line
            row_legends = [legend for legend in (legends[i] for i in row) if legend is not None]
            legend_height = max((0.2 * em + (len(caption) + len(scale)) * line + LEGEND_BAR_EM * em + 0.4 * em
                                 for caption, scale in row_legends), default=0.0)
            for column, index in enumerate(row):
                shown, x = self.shown[index], origin.x + column * (side + gap)
                symbol, words = labels[index]
                for number, text in enumerate(symbol + words):
                    kind = "symbol" if number < len(symbol) else "words"
                    self._text(draw, x, y + number * line, text, colour if kind == "symbol" else muted, kind, index)
                top = y + label_height
                imgui.set_cursor_screen_pos(imgui.ImVec2(x, top))
                self.textures.show(shown.texture, (side, side))
                draw.add_rect(imgui.get_item_rect_min(), imgui.get_item_rect_max(), theme.u32(colours.marker_outline))
                self.boxes.append(Box("picture", shown.texture, index, (x, top, x + side, top + side)))
                legend = legends[index]
                if legend is not None and shown.legend is not None:
                    self._legend(draw, x, top + side + 0.2 * em, side, legend, muted, index)
                if shown.operator:
                    size = imgui.calc_text_size(shown.operator)
                    self._text(draw, x + side + (gap - size.x) / 2, top + (side - size.y) / 2, shown.operator,
                               colour, "operator", index)
            y += label_height + side + legend_height + 0.3 * em  # a little room above the next row's labels
        imgui.set_cursor_screen_pos(origin)
        imgui.dummy(imgui.ImVec2(min(width, columns * (side + gap)), y - origin.y))

    def _text(self, draw: imgui.ImDrawList, x: float, y: float, text: str, colour: int, kind: str,
              index: int) -> None:
        draw.add_text(imgui.ImVec2(x, y), colour, text)
        size = imgui.calc_text_size(text)
        self.boxes.append(Box(kind, text, index, (x, y, x + size.x, y + size.y)))

    def _legend(self, draw: imgui.ImDrawList, x: float, y: float, width: float,
                lines: tuple[list[str], list[list[tuple[str, float]]]], colour: int, index: int) -> None:
        """The diverging map's legend under a picture: its caption, the colour bar from −scale through 0 (black)
        to +scale, and those three values under the bar's left end, middle and right end."""
        caption, scale = lines
        line = imgui.get_text_line_height_with_spacing()
        for number, text in enumerate(caption):
            self._text(draw, x, y + number * line, text, colour, "legend", index)
        top = y + len(caption) * line
        bottom = top + LEGEND_BAR_EM * imgui.get_font_size()
        negative, positive, black = (imgui.color_convert_float4_to_u32(imgui.ImVec4(
            float(end[0]) / 255.0, float(end[1]) / 255.0, float(end[2]) / 255.0, 1.0))
            for end in (fig.NEGATIVE, fig.POSITIVE, (0.0, 0.0, 0.0)))  # the diverging map's ends and its 0
        middle = x + width / 2
        draw.add_rect_filled_multi_color(imgui.ImVec2(x, top), imgui.ImVec2(middle, bottom),
                                         negative, black, black, negative)
        draw.add_rect_filled_multi_color(imgui.ImVec2(middle, top), imgui.ImVec2(x + width, bottom),
                                         black, positive, positive, black)
        self.boxes.append(Box("bar", "", index, (x, top, x + width, bottom)))
        for number, values in enumerate(scale):
            for text, where in values:  # where: 0 the bar's left end, ½ its middle, 1 its right end
                text_width = imgui.calc_text_size(text).x
                left = min(max(x + where * width - where * text_width, x), x + width - text_width)
                self._text(draw, left, bottom + 0.1 * imgui.get_font_size() + number * line, text, colour, "scale",
                           index)


TERM_WORDS = {"emission": N_("emission"), "global_ambient": N_("global ambient"), "ambient": N_("ambient"),
              "diffuse": N_("diffuse"), "specular": N_("specular")}


def _description(state: LabState) -> str:
    """What the view shows, in words: the colour control's sums and clamps, and what per vertex changes."""
    shading = state.shading
    if state.scene.light_model.color_control == "separate_specular_color":
        text = _("GL_SEPARATE_SPECULAR_COLOR: each term drawn alone, {shading}, before the clamp; c_pri (e_cm, "
                 "a_cm*a_cs and the ambient and diffuse terms) and c_sec (the specular terms) are summed and clamped "
                 "to [0, 1] apart (GL 2.1 §2.14.6), then added and clamped again: the picture GL draws (§3.9).")
    else:
        text = _("Each term drawn alone, {shading}, before the clamp; their sum; then the picture GL draws, clamped "
                 "to [0, 1] (GL 2.1 §2.14.1, §2.14.6).")
        if shading == "per_vertex":
            text += " " + _("Per vertex GL clamps at each vertex and then interpolates: where a vertex clamps, the "
                            "picture differs from the clamp of the interpolated sum.")
    return text.format(shading=shading_word(shading))


def _legend(shown: fig.ShownTerm | None) -> float | None:
    return shown.scale if shown is not None and shown.signed else None


def _joined(parts: list[Shown], last: str) -> list[Shown]:
    """Pictures added up: "+" after each but the last, which gets `last`."""
    return [dataclasses.replace(part, operator=last if index == len(parts) - 1 else "+")
            for index, part in enumerate(parts)]


def _rows(shown: list[Shown], columns: int) -> list[list[int]]:
    """The pictures' indices row by row: `columns` a row at most, a new row where a picture starts one."""
    rows: list[list[int]] = []
    for index, each in enumerate(shown):
        if not rows or each.new_row or len(rows[-1]) == columns:
            rows.append([])
        rows[-1].append(index)
    return rows


def formula_lines(symbol: str, width: float, measure: Callable[[str], float]) -> list[str]:
    """A formula as written ("Σ att_i·spot_i·(n⊙VP_pli) d_cm*d_cli") broken into lines no wider than `width`:
    after a "·" or "^" or at a space (never right after "Σ"), inside a symbol only where it alone is wider than the
    line. A product of colours (d_cm*d_cli) stays whole where it fits."""
    lines: list[str] = []
    line = ""
    for piece in re.split(r"(?<=[·^])|(?<=[^Σ] )", symbol):
        if line and measure((line + piece).rstrip()) > width:
            lines.append(line.rstrip())
            line = ""
        line += piece
    lines.append(line.rstrip())
    return [part for each in lines for part in (wrap_lines(each, width, measure) if measure(each) > width else [each])]


def _legend_lines(scale: float, width: float, measure: Callable[[str], float]
                  ) -> tuple[list[str], list[list[tuple[str, float]]]]:
    """The legend's caption wrapped to `width`, and its values' lines: −scale, +scale and 0 under the bar's left
    end, right end and middle (0, 1, ½ of `width`), each on the first line where it keeps clear of the others."""
    caption = wrap_lines(_("negative: mean of R, G, B"), width, measure)
    spacing = imgui.get_style().item_spacing.x
    lines: list[list[tuple[str, float]]] = []
    spans: list[list[tuple[float, float]]] = []
    for text, where in ((f"−{scale:.3g}", 0.0), (f"+{scale:.3g}", 1.0), ("0", 0.5)):
        left = where * (width - measure(text))
        span = (left, left + measure(text))
        line = next((number for number, taken in enumerate(spans)
                     if all(span[1] + spacing <= start or end + spacing <= span[0] for start, end in taken)), None)
        if line is None:
            lines.append([])
            spans.append([])
            line = len(lines) - 1
        lines[line].append((text, where))
        spans[line].append(span)
    return caption, lines


def _picture_side(width: float, height: float, groups: list[int], gap: float, extra: float, smallest: float) -> int:
    """The side of the square pictures: as big as lets all the pictures (rows of `groups`, each group starting a
    row) fit the view's width and height, but never under `smallest` (then the view scrolls)."""
    best = smallest
    for columns in range(1, max(groups) + 1):
        rows = sum(math.ceil(count / columns) for count in groups)
        side = min((width - gap * columns) / columns, height / rows - extra)
        best = max(best, side)
    return int(best)
