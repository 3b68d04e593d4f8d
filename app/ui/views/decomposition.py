"""The "Decomposition" view: the equation's terms as pictures, laid out as the equation is written,
e_cm + a_cm*a_cs + Σ ambient + Σ diffuse + Σ specular = the sum before the clamp → the picture GL draws (issue 11).

UI layer. The pictures come from app/gpu/figures.py (Figures.decomposition), drawn again only when the scene, the
lens, the size or "each light apart" change. A switched-off term is an empty picture with its label; a term with a
negative channel is drawn on the diverging colour map with its legend, not clipped to black.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from imgui_bundle import imgui

from app.core import figure_images as fig
from app.core.i18n import N_, _
from app.core.state import LabState
from app.core.views_state import DecompositionOptions
from app.gpu.figures import Decomposition, Figures
from app.gpu.renderer import Renderer
from app.ui import theme
from app.ui.layout import wrap_lines, wrapped
from app.ui.views.figure_modes import Textures, figure_lens, shading_word, use_window_framebuffer

TITLE = N_("Decomposition")
MIN_PICTURE_EM = 5.0


@dataclasses.dataclass(frozen=True)
class Shown:
    """One picture of the strip: its texture's name, its label lines, the operator after it, its legend."""

    texture: str
    lines: list[str]
    operator: str
    legend: str | None = None  # the name of the legend's texture


class DecompositionView:
    """Public for tests: `renders` (how many times the terms were drawn), `result` (the last Decomposition),
    `textures.images` ("term0", "term1", …, "sum", "final": what each picture shows), `shown` (their labels)."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.figures = Figures(renderer)
        self.textures = Textures(renderer)
        self._inputs: tuple[object, ...] | None = None
        self.result: Decomposition | None = None
        self.shown: list[Shown] = []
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
        wrapped(_("Each term drawn alone, {shading}, before the clamp; their sum; then the picture GL draws, clamped "
                  "to [0, 1] (GL 2.1 §2.14.1, §2.14.6).").format(shading=shading_word(state.shading)),
                disabled=True)
        count = self._count(state)
        em = imgui.get_font_size()
        gap = 1.6 * em  # room for the + and = between the pictures
        line = imgui.get_text_line_height_with_spacing()
        label_height, legend_height = 4 * line, 3.2 * em
        available = imgui.get_content_region_avail()
        side = _picture_side(available.x, available.y, count, gap, label_height + legend_height,
                             MIN_PICTURE_EM * em)
        self._compute(state, (side, side))
        self._draw(side, gap, label_height, legend_height)

    def _count(self, state: LabState) -> int:
        lights = sum(light.enabled for light in state.scene.lights)
        return 2 + (2 + 3 * lights if state.views.decomposition.per_light else 5)

    def _compute(self, state: LabState, size: tuple[int, int]) -> None:
        lens = figure_lens(state)
        inputs = (state.scene, lens, size, state.views.decomposition)
        if inputs == self._inputs:
            return
        result = self.figures.decomposition(state.scene, size, lens, state.views.decomposition)
        use_window_framebuffer(self.renderer)
        self.renders += 1
        self._inputs = (state.scene.copy(), dataclasses.replace(lens), size, state.views.decomposition)
        self.result = result
        background = fig.quantize(np.asarray(result.background[:3]))
        shown: list[Shown] = []
        for index, term in enumerate(result.terms):
            name = f"term{index}"
            legend = None
            if term.on:
                picture = fig.show_term(term.color, result.covered, result.background)
                self.textures.put(name, picture.image)
                if picture.signed:
                    legend = self._legend(name, picture.scale, size[0])
                lines = [term.symbol, _(TERM_WORDS[term.name])]
            else:
                self.textures.put(name, np.broadcast_to(background, term.color.shape).copy())
                lines = [term.symbol, _("switched off")]
            if term.light is not None:
                lines[1] += f" · GL_LIGHT{term.light}"
            last = index == len(result.terms) - 1
            shown.append(Shown(name, lines, "=" if last else "+", legend))
        total = fig.show_term(result.total, result.covered, result.background)
        self.textures.put("sum", total.image)
        caption = _("before the clamp") + (" · " + _("values above 1 shown as 1") if total.over_one else "")
        legend = self._legend("sum", total.scale, size[0]) if total.signed else None
        shown.append(Shown("sum", ["c_pri + c_sec", caption], "→", legend))
        self.textures.put("final", result.final)
        shown.append(Shown("final", [_("clamp"), _("the picture GL draws (GL 2.1 §2.14.6, §3.9)")], ""))
        self.shown = shown

    def _legend(self, name: str, scale: float, width: int) -> str:
        self.textures.put(f"{name}.legend", fig.legend_bar(width, scale, _("negative: mean of R, G, B")))
        return f"{name}.legend"

    def _draw(self, side: int, gap: float, label_height: float, legend_height: float) -> None:
        """The pictures in rows, each with its label above and its operator after it."""
        origin = imgui.get_cursor_screen_pos()
        width = imgui.get_content_region_avail().x
        columns = max(1, int((width + gap) // (side + gap)))
        draw = imgui.get_window_draw_list()
        colours = theme.palette()
        text = imgui.get_style().color_(imgui.Col_.text)
        colour = imgui.color_convert_float4_to_u32(text)
        muted = imgui.color_convert_float4_to_u32(imgui.get_style().color_(imgui.Col_.text_disabled))
        line = imgui.get_text_line_height_with_spacing()
        cell = label_height + side + legend_height
        for index, shown in enumerate(self.shown):
            row, column = divmod(index, columns)
            x, y = origin.x + column * (side + gap), origin.y + row * cell
            symbol = wrap_lines(shown.lines[0], side, lambda s: imgui.calc_text_size(s).x)[:2]
            symbol_lines = len(symbol)
            lines = symbol + [part for words in shown.lines[1:]
                              for part in wrap_lines(words, side, lambda s: imgui.calc_text_size(s).x)]
            for number, words in enumerate(lines[:4]):
                draw.add_text(imgui.ImVec2(x, y + number * line), colour if number < symbol_lines else muted, words)
            imgui.set_cursor_screen_pos(imgui.ImVec2(x, y + label_height))
            self.textures.show(shown.texture, (side, side))
            draw.add_rect(imgui.get_item_rect_min(), imgui.get_item_rect_max(), theme.u32(colours.marker_outline))
            if shown.legend is not None:
                imgui.set_cursor_screen_pos(imgui.ImVec2(x, y + label_height + side + 0.2 * imgui.get_font_size()))
                self.textures.show(shown.legend)
            if shown.operator:
                size = imgui.calc_text_size(shown.operator)
                draw.add_text(imgui.ImVec2(x + side + (gap - size.x) / 2, y + label_height + (side - size.y) / 2),
                              colour, shown.operator)
        rows = math.ceil(len(self.shown) / columns)
        imgui.set_cursor_screen_pos(origin)
        imgui.dummy(imgui.ImVec2(min(width, columns * (side + gap)), rows * cell))


TERM_WORDS = {"emission": N_("emission"), "global_ambient": N_("global ambient"), "ambient": N_("ambient"),
              "diffuse": N_("diffuse"), "specular": N_("specular")}


def _picture_side(width: float, height: float, count: int, gap: float, extra: float, smallest: float) -> int:
    """The side of the square pictures: as big as lets all `count` fit the view's width and height in rows, but
    never under `smallest` (then the view scrolls)."""
    best = smallest
    for columns in range(1, count + 1):
        rows = math.ceil(count / columns)
        side = min((width - gap * columns) / columns, height / rows - extra)
        best = max(best, side)
    return int(best)
