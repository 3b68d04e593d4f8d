"""Layout that adapts to the width it is given: text wrapped by words with room between lines, and rows of a
widget beside its label that stack (label above, widget full width) where a big UI scale leaves too little
room. Nothing is ever cut at the right edge or given zero width.

UI layer (imgui only); `wrap_lines` is plain text arithmetic, tested without a window.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Generator, Iterator

from imgui_bundle import hello_imgui, imgui

from app.core import help_text
from app.core.markers import swatch_color
from app.core.model import Light
from app.ui import theme

FLT_MIN = 1.175494e-38  # ImGui's "-FLT_MIN item width": as wide as the space left
_WRAPPED: dict[tuple[str, float, float], list[str]] = {}  # (text, width, font size) -> lines, for the frames to come
_WRAPPED_MAX = 512
LONG_TEXT = 20_000  # characters: a text this long (a shipped lesson's notes have under 2,000) scrolls in a box,
LONG_LINES = 400  # and so does one of this many lines
BOX_LINES = 16  # the box's height, in lines
NAME_GLIMPSE = 120  # characters of a preset's name on one line: a menu item, a heading, under a thumbnail


def wrap_lines(text: str, width: float, measure: Callable[[str], float]) -> list[str]:
    """`text` broken into lines no wider than `width` (as `measure` gives widths): at spaces where it can,
    inside a word only where the word alone is wider than the line, and there after an "_" that begins the
    next part of a GL name ("GL_LIGHT_MODEL_" / "LOCAL_VIEWER") where the line holds one. Newlines are kept;
    so are runs of spaces inside a line ("d_cm  GL_DIFFUSE").

    The work grows with the length of the text, not its square: a pasted URL or base64 string of 500,000
    characters is cut in a few measures a line (`measure` is only given slices about a line long)."""
    return list(iter_lines(text, width, measure))


def iter_lines(text: str, width: float, measure: Callable[[str], float]) -> Iterator[str]:
    """wrap_lines one line at a time, as far as they are read: a long text's first lines cost no more
    than a short text's."""
    for paragraph in text.split("\n"):
        line = ""
        for word in paragraph.split(" "):
            if line and measure(candidate := f"{line} {word}") <= width:
                line = candidate
                continue
            if line:
                yield line
            line = word
            if len(line) > 1 and measure(line) > width:  # one word wider than the line: cut it
                line = yield from _cut_word(line, width, measure)
        yield line


def _cut_word(word: str, width: float, measure: Callable[[str], float]) -> Generator[str, None, str]:
    """Yields pieces of `word` that each fit `width` (a piece of one character may not), cut after a GL
    name's "_" where a piece holds one; returns the last piece, for the line to go on with."""
    start, guess = 0, 8
    while True:
        fitting = _longest_fitting(word, start, width, measure, guess)
        if start + fitting >= len(word):
            return word[start:]
        guess = fitting  # the next piece is most likely as long: two measures find it
        breaks = [match.end() for match in _GL_NAME_BREAK.finditer(word, start + 1, start + fitting)]
        end = breaks[-1] if breaks else start + fitting  # (an "_" that begins the piece is no place to end it)
        yield word[start:end]
        start = end


_GL_NAME_BREAK = re.compile(r"_(?=[A-Z])")  # an "_" before the next part of a GL name, not a subscript (att_i)


def _longest_fitting(word: str, start: int, width: float, measure: Callable[[str], float], guess: int) -> int:
    """The most characters of `word` from `start` on that fit `width` (1 where not even one does), found by
    galloping out from `guess` and then bisecting: each measure is of a slice about a line long."""
    def fits(count: int) -> bool:
        return measure(word[start:start + count]) <= width

    low, high = 0, len(word) - start + 1  # fits(low) and not fits(high), as far as the search knows
    probe, step = min(max(guess, 1), high - 1), 1
    if fits(probe):
        low = probe
        while low + step < high:
            if not fits(low + step):
                high = low + step
                break
            low, step = low + step, step * 2
    else:
        high = probe
        while high - step > low:
            if fits(high - step):
                low = high - step
                break
            high, step = high - step, step * 2
    while high - low > 1:
        middle = (low + high) // 2
        if fits(middle):
            low = middle
        else:
            high = middle
    return max(low, 1)


def _lines(text: str, width: float) -> list[str]:
    """wrap_lines in the current font, remembered for the frames to come."""
    key = (text, round(width), imgui.get_font_size())
    lines = _WRAPPED.get(key)
    if lines is None:
        if len(_WRAPPED) > _WRAPPED_MAX:
            _WRAPPED.clear()
        lines = _WRAPPED[key] = wrap_lines(text, width, lambda s: imgui.calc_text_size(s).x)
    return lines


class _Reading:
    """A long text's lines at one width, wrapped only as far as they have been shown (iter_lines)."""

    def __init__(self, text: str, width: float) -> None:
        self.length = len(text)
        self.lines: list[str] = []
        self.read = 0  # characters the lines hold (not the spaces and newlines between them): at most those read
        self.rest: Iterator[str] | None = iter_lines(text, width, lambda s: imgui.calc_text_size(s).x)

    def up_to(self, count: int) -> list[str]:
        """At least `count` lines where the text has so many."""
        while self.rest is not None and len(self.lines) < count:
            line = next(self.rest, None)
            if line is None:
                self.rest = None
            else:
                self.lines.append(line)
                self.read += len(line)
        return self.lines

    def count(self) -> int:
        """How many lines the text has: exact once read to the end; until then as many as the lines so far
        would make at the same length each, and at least a box more than have been read, so that scrolling
        past the lines read reads on (the count shrinks to the truth when the end is reached)."""
        if self.rest is None:
            return len(self.lines)
        return max(len(self.lines) + BOX_LINES, round(len(self.lines) * self.length / max(self.read, 1)))


_READING: dict[tuple[str, float, float], _Reading] = {}  # the long texts in the boxes, as far as they were read
_READING_MAX = 8


def long_text(text: str, box_id: str) -> None:
    """Text wrapped as `wrapped` does; one over LONG_TEXT characters (a pasted URL or base64 string in a
    preset's notes) or LONG_LINES lines scrolls in a box BOX_LINES lines high (half the view's height at
    most), where only the lines in sight are wrapped and drawn: 500,000 characters cost a frame what a short
    note does."""
    if len(text) <= LONG_TEXT and text.count("\n") < LONG_LINES:
        wrapped(text)
        return
    line_height = imgui.get_text_line_height_with_spacing()
    lines = min(BOX_LINES, max(4, int(0.5 * imgui.get_window_height() / line_height)))  # the view's half at most
    # A scrollbar from the start: the width, and so the wrapping, does not change when it appears.
    imgui.begin_child(box_id, imgui.ImVec2(0.0, lines * line_height + 2 * imgui.get_style().window_padding.y),
                      imgui.ChildFlags_.borders, imgui.WindowFlags_.always_vertical_scrollbar)
    key = (text, round(max(imgui.get_content_region_avail().x, hello_imgui.em_size(2.0))), imgui.get_font_size())
    reading = _READING.get(key)
    if reading is None:
        if len(_READING) >= _READING_MAX:
            _READING.clear()
        reading = _READING[key] = _Reading(text, key[1])
    clipper = imgui.ListClipper()
    clipper.begin(reading.count(), line_height)
    while clipper.step():
        for line in reading.up_to(clipper.display_end)[clipper.display_start:clipper.display_end]:
            imgui.text_unformatted(line)
    imgui.end_child()


def glimpse(text: str, width: float, count: int) -> list[str]:
    """The first `count` lines of `text` wrapped to `width` in the current font, the last one ending in "…"
    where more follows: a preview (a tooltip) that costs as much for 500,000 characters as for 500."""
    def measure(line: str) -> float:
        return imgui.calc_text_size(line).x

    lines = list(itertools.islice(iter_lines(text, width, measure), count + 1))
    if len(lines) > count:
        last = lines[count - 1].rstrip()
        while last and measure(last + "…") > width:
            last = last[:-1]
        lines[count - 1:] = [last + "…"]
    return lines


def shortened(text: str, limit: int) -> str:
    """`text`, or its first `limit` characters and "…" where it is longer: a glimpse of a preset's words
    where a long text has no room to scroll (a tooltip, a menu item)."""
    return text if len(text) <= limit else text[:limit].rstrip() + "…"


def in_dock_space() -> bool:
    """Is the current window docked in a dock space (the main window's), not floating alone or in a floating
    dock node? Over such a window only floating windows and popups are drawn, and under it only the window's
    clear colour: it can go without a background of its own, and the 3D view's picture can be put on the
    framebuffer before ImGui draws (Viewport.present)."""
    node = imgui.internal.get_window_dock_node()
    while node is not None and node.parent_node is not None:
        node = node.parent_node
    return node is not None and node.is_dock_space()


def framebuffer_rect(top_left: imgui.ImVec2, bottom_right: imgui.ImVec2) -> tuple[int, int, int, int]:
    """A rectangle of the main viewport, in ImGui's coordinates, as GL's window coordinates: (x, y from the
    bottom left, width, height) in framebuffer pixels, the display's framebuffer scale applied; edges rounded
    to the pixel whose centre they pass, as the rasteriser decides which pixels an ImGui quad covers."""
    io = imgui.get_io()
    scale, origin = io.display_framebuffer_scale, imgui.get_main_viewport().pos
    left, right = (round((x - origin.x) * scale.x) for x in (top_left.x, bottom_right.x))
    top, bottom = (round((y - origin.y) * scale.y) for y in (top_left.y, bottom_right.y))
    height = round(io.display_size.y * scale.y)
    return (left, height - bottom, max(right - left, 0), max(bottom - top, 0))


def heading(text: str, detail: str = "") -> None:
    """A section heading: ImGui's separator with its text ("Faces  (glFrontFace, glCullFace)"), which cannot
    wrap: where the whole line does not fit, the separator holds `text` alone if that fits, and the rest
    wraps below it by words."""
    whole = f"{text}  {detail}" if detail else text
    room = imgui.get_content_region_avail().x - 2 * imgui.get_style().separator_text_padding.x
    if imgui.calc_text_size(whole).x <= room:
        imgui.separator_text(whole)
    elif imgui.calc_text_size(text).x <= room:
        imgui.separator_text(text)
        if detail:
            wrapped(detail)
    else:
        imgui.separator()
        wrapped(whole)


def wrapped(text: str, colour: imgui.ImVec4 | None = None, *, disabled: bool = False) -> None:
    """Text wrapped to the space left on the line, each line its own item: ImGui's item spacing between them
    keeps an accent (ĥ) clear of the line above, which ImGui's own wrapping packs too tight."""
    lines = _lines(text, max(imgui.get_content_region_avail().x, hello_imgui.em_size(2.0)))
    if disabled:
        colour = imgui.get_style().color_(imgui.Col_.text_disabled)
    if colour is not None:
        imgui.push_style_color(imgui.Col_.text, colour)
    imgui.begin_group()
    for line in lines:
        imgui.text_unformatted(line)
    imgui.end_group()
    if colour is not None:
        imgui.pop_style_color()


def help_marker(key: str) -> None:
    """A "(?)" after the last item that shows help_text.tooltip(key) when hovered, as in the Dear ImGui demo,
    and keeps it open when clicked or tapped (a finger has no hover), until a click or tap elsewhere; on the next
    line where this one has no room for it."""
    same_line_if_fits(imgui.calc_text_size("(?)").x)
    imgui.text_disabled("(?)")
    text = help_text.tooltip(key)
    popup = f"##help.{key}"
    if imgui.is_item_clicked():
        imgui.open_popup(popup)
    if imgui.begin_popup(popup):
        for line in _lines(text, hello_imgui.em_size(32)):
            imgui.text_unformatted(line)
        imgui.end_popup()
    elif not imgui.is_popup_open(popup):
        tooltip(text)


def same_line_if_fits(width: float, spacing: float = -1.0) -> bool:
    """imgui.same_line() if an item `width` wide still fits right of the last item (`spacing` apart, ImGui's
    item spacing by default); else leave the next item on a line of its own. Deciding before same_line()
    matters: a new_line() after it would count the abandoned position as content and widen the window."""
    gap = imgui.get_style().item_spacing.x if spacing < 0.0 else spacing
    right_edge = imgui.get_cursor_screen_pos().x + imgui.get_content_region_avail().x
    if imgui.get_item_rect_max().x + gap + width <= right_edge:
        imgui.same_line(0.0, gap)
        return True
    return False


def tooltip(text: str) -> None:
    """The hovered item's tooltip: opaque (the theme's popup_bg), wrapped at 32 em, a line per item."""
    if imgui.begin_item_tooltip():
        for line in _lines(text, hello_imgui.em_size(32)):
            imgui.text_unformatted(line)
        imgui.end_tooltip()


def button_width(label: str) -> float:
    """The width of imgui.button(label)."""
    return imgui.calc_text_size(label, True).x + 2 * imgui.get_style().frame_padding.x


def toggle_width(label: str) -> float:
    """The width of a checkbox or radio button with this label."""
    return imgui.get_frame_height() + imgui.get_style().item_inner_spacing.x + imgui.calc_text_size(label, True).x


def fits_columns(first: float, *columns: list[str]) -> bool:
    """True if a table with a first column `first` pixels wide and columns of these texts fits the space left
    (cell padding included)."""
    padding = imgui.get_style().cell_padding.x * 2 * (len(columns) + 1)
    widest = sum(max((imgui.calc_text_size(text).x for text in column), default=0.0) for column in columns)
    return first + widest + padding <= imgui.get_content_region_avail().x


def next_item_width(preferred_em: float, label: str = "") -> None:
    """The next widget `preferred_em` wide, or narrower so that it and its `label` fit what is left of the
    line (never under 4 em)."""
    room = imgui.get_content_region_avail().x
    if label:
        room -= imgui.calc_text_size(label, True).x + imgui.get_style().item_inner_spacing.x
    imgui.set_next_item_width(max(min(hello_imgui.em_size(preferred_em), room), hello_imgui.em_size(4.0)))


class Fields:
    """A group of parameter widgets, each with its "symbol  GL_NAME (?)" label on the right, aligned on the
    longest label of the group; where the panel is too narrow for the widget and the label side by side
    (a big UI scale), each label goes on its own line above a full-width widget.

    The widgets keep one ImGui ID ("label###scope.key") in both layouts, so a test finds them in either.
    """

    def __init__(self, *keys: str, min_width_em: float = 12.0) -> None:
        style = imgui.get_style()
        longest = max(imgui.calc_text_size(help_text.label(key)).x for key in keys)
        marker = imgui.calc_text_size("(?)").x
        self.room = longest + marker + 2 * style.item_inner_spacing.x + style.item_spacing.x + hello_imgui.em_size(0.5)
        self.stacked = imgui.get_content_region_avail().x - self.room < hello_imgui.em_size(min_width_em)

    def __enter__(self) -> Fields:
        imgui.push_item_width(-FLT_MIN if self.stacked else -self.room)
        return self

    def __exit__(self, *_: object) -> None:
        imgui.pop_item_width()

    def label(self, key: str, scope: str, text: str | None = None) -> str:
        """The ImGui label to give the widget of `key` (drawing the label line first when stacked); `text`
        is what the label says, help_text.label(key) by default."""
        text = help_text.label(key) if text is None else text
        if self.stacked:
            wrapped(text)
            help_marker(key)
            return f"###{scope}.{key}"
        return f"{text}###{scope}.{key}"

    def help(self, key: str) -> None:
        """The (?) after the widget, when its label is beside it."""
        if not self.stacked:
            help_marker(key)


def widget_label(key: str, scope: str) -> str:
    """The full ImGui label of a parameter widget, e.g. widget_label("material.shininess", "front")
    == "s_rm  GL_SHININESS###front.material.shininess". Scopes: "front", "back", "model", "light0".."light7"."""
    return f"{help_text.label(key)}###{scope}.{key}"


def checkbox(key: str, scope: str, value: bool, text: str | None = None) -> tuple[bool, bool]:
    """A checkbox for `key` with its label (`text`, help_text.label(key) by default) wrapped beside it and
    the (?) after it, so a long GL name never runs off the panel."""
    changed, value = imgui.checkbox(f"###{scope}.{key}", value)
    imgui.same_line()
    imgui.begin_group()
    imgui.align_text_to_frame_padding()
    wrapped(help_text.label(key) if text is None else text)
    help_marker(key)
    imgui.end_group()
    return changed, value


def swatch_button(label: str, light: Light, size: imgui.ImVec2) -> None:
    """A light's swatch in its marker colour (d_cli clamped to [0, 1]) with an outline, so a black or
    negative light is still a visible square; the tooltip gives d_cli as set."""
    r, g, b = swatch_color(light)
    imgui.color_button(label, imgui.ImVec4(r, g, b, 1.0), imgui.ColorEditFlags_.no_tooltip, size)
    imgui.get_window_draw_list().add_rect(imgui.get_item_rect_min(), imgui.get_item_rect_max(),
                                          theme.u32(theme.palette().marker_outline), 0.0, 1.5)
    if imgui.is_item_hovered():
        imgui.set_tooltip("d_cli = (" + ", ".join(f"{v:g}" for v in light.diffuse) + ")")
