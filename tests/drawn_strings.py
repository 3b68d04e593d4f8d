"""Every string the UI draws, recorded by wrapping the imgui, implot and draw-list functions that draw text, and the
pseudo-locale's rule for what may be drawn outside ⟦…⟧ (tests/app_driver.py's pseudo_locale scenario).

The app's modules call these functions as attributes of the `imgui` and `implot` module objects (and `add_text`
as a method of `ImDrawList`), so replacing the attribute sees every call; `Recorder.probe()` checks that it does.
Text drawn by hello_imgui's C++ (the dockable windows' titles) is not seen here: the scenario checks those from
the views' table.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from imgui_bundle import imgui, implot

from app.ui.views.code import TEXT_CHILD

# (module, function name, which arguments are drawn text, whether "##id" hides the end of a label)
# The arguments: positions, or keyword names; "items" is a list of strings (a combo's).
_IMGUI: dict[str, tuple[tuple[int | str, ...], bool]] = {
    "text": ((0, "fmt"), False), "text_unformatted": ((0, "text"), False), "text_disabled": ((0, "fmt"), False),
    "text_wrapped": ((0, "fmt"), False), "text_colored": ((1, "fmt"), False), "bullet_text": ((0, "fmt"), False),
    "label_text": ((0, 1, "label", "fmt"), True), "separator_text": ((0, "label"), False),
    "button": ((0, "label"), True), "small_button": ((0, "label"), True), "checkbox": ((0, "label"), True),
    "radio_button": ((0, "label"), True), "selectable": ((0, "label"), True),
    "menu_item": ((0, 1, "label", "shortcut"), True), "begin_menu": ((0, "label"), True),
    "begin_tab_item": ((0, "label"), True), "begin_tab_item_simple": ((0, "label"), True),
    "begin_combo": ((0, 1, "label", "preview_value"), True), "combo": ((0, 2, "label", "items"), True),
    "collapsing_header": ((0, "label"), True), "tree_node": ((0, "label"), True),
    "set_item_tooltip": ((0, "fmt"), False), "set_tooltip": ((0, "fmt"), False),
    "table_header": ((0, "label"), True),
    "slider_float": ((0, "label"), True), "slider_int": ((0, "label"), True), "drag_float": ((0, "label"), True),
    "drag_int": ((0, "label"), True), "input_text": ((0, "label"), True), "input_float": ((0, "label"), True),
    "color_edit3": ((0, "label"), True), "color_edit4": ((0, "label"), True),
    "begin": ((0, "name"), True), "begin_popup_modal": ((0, "name"), True),
}
_IMPLOT: dict[str, tuple[tuple[int | str, ...], bool]] = {
    "begin_plot": ((0, "title_id"), True), "setup_axes": ((0, 1, "x_label", "y_label"), True),
    "setup_axis": ((1, "label"), True), "plot_line": ((0, "label_id"), True), "plot_scatter": ((0, "label_id"), True),
    "plot_inf_lines": ((0, "label_id"), True), "plot_shaded": ((0, "label_id"), True),
    "plot_text": ((0, "text"), False), "annotation": ((5, "fmt"), False), "tag_x": ((2, "fmt"), False),
    "tag_y": ((2, "fmt"), False),
}


@dataclass
class Drawn:
    """One string as drawn: the frame, the function that drew it, and the text the user sees."""

    frame: int
    function: str
    text: str
    window: str  # the ImGui window it was drawn in ("Code###Code/code_text_c_…" for a child region)


@dataclass
class Recorder:
    """Records what the wrapped functions draw while `recording` is true (installed for a scenario only)."""

    recording: bool = False
    drawn: list[Drawn] = field(default_factory=list)
    _saved: list[tuple[object, str, object]] = field(default_factory=list)

    def _wrap(self, owner: object, name: str, arguments: tuple[int | str, ...], hides_id: bool) -> None:
        original: Any = getattr(owner, name, None)
        if original is None:
            return
        positions = [a for a in arguments if isinstance(a, int)]
        keywords = [a for a in arguments if isinstance(a, str)]
        method = owner is imgui.ImDrawList

        @functools.wraps(original)
        def wrapper(*args: object, **kwargs: object) -> object:
            if self.recording:
                shown = list(args[1:] if method else args)
                values = [shown[p] for p in positions if p < len(shown)] + [kwargs[k] for k in keywords if k in kwargs]
                for value in values:
                    for text in (value if isinstance(value, (list, tuple)) else [value]):
                        if isinstance(text, str):
                            self.add(name, text.split("##")[0] if hides_id else text)
            return original(*args, **kwargs)

        self._saved.append((owner, name, original))
        setattr(owner, name, wrapper)

    def add(self, function: str, text: str) -> None:
        if text.strip():
            window = imgui.internal.get_current_window()
            self.drawn.append(Drawn(imgui.get_frame_count(), function, text, window.name if window else ""))

    def _wrap_table_headers(self) -> None:
        """A table's column labels are drawn only by table_headers_row(): kept from table_setup_column until then."""
        columns: list[str] = []
        setup: Any = imgui.table_setup_column
        headers: Any = imgui.table_headers_row
        begin: Any = imgui.begin_table

        def table_setup_column(label: str, *args: object, **kwargs: object) -> object:
            columns.append(label.split("##")[0])
            return setup(label, *args, **kwargs)

        def table_headers_row() -> object:
            for label in columns if self.recording else ():
                self.add("table_headers_row", label)
            return headers()

        def begin_table(*args: object, **kwargs: object) -> object:
            columns.clear()
            return begin(*args, **kwargs)

        for name, function, original in (("table_setup_column", table_setup_column, setup),
                                         ("table_headers_row", table_headers_row, headers),
                                         ("begin_table", begin_table, begin)):
            self._saved.append((imgui, name, original))
            setattr(imgui, name, function)

    def install(self) -> None:
        for name, (arguments, hides_id) in _IMGUI.items():
            self._wrap(imgui, name, arguments, hides_id)
        for name, (arguments, hides_id) in _IMPLOT.items():
            self._wrap(implot, name, arguments, hides_id)
        self._wrap(imgui.ImDrawList, "add_text", (2, 4, "text_begin"), False)
        self._wrap_table_headers()

    def uninstall(self) -> None:
        for owner, name, original in reversed(self._saved):
            setattr(owner, name, original)
        self._saved.clear()

    def probe(self) -> bool:
        """True if a call made the way app/ui makes it (`imgui.text_unformatted(...)` on the module object) is
        recorded: the wrapping works."""
        from app.ui import layout

        before, self.recording = len(self.drawn), True
        try:
            vars(layout)["imgui"].text_unformatted("⟦probe⟧")  # the very module object app/ui/layout.py calls
        finally:
            self.recording = False
        found = any(d.text == "⟦probe⟧" for d in self.drawn[before:])
        del self.drawn[before:]
        return found

    def strings(self) -> set[str]:
        return {d.text for d in self.drawn}


@contextmanager
def installed() -> Iterator[Recorder]:
    """A Recorder wrapping imgui's functions for the block (it records only inside `recording`)."""
    recorder = Recorder()
    recorder.install()
    try:
        yield recorder
    finally:
        recorder.uninstall()


@contextmanager
def recording(recorder: Recorder) -> Iterator[Recorder]:
    recorder.recording = True
    try:
        yield recorder
    finally:
        recorder.recording = False


# What may be drawn outside the pseudo-locale's ⟦…⟧. Each alternative is one kind, and nothing else is allowed:
# a word of English prose outside ⟦…⟧ is an untranslated string.
UNTRANSLATED_OK = re.compile(r"""
    [^\W\d_]\w*_\w+            # a symbol or GL name: e_cm, VP_pli, GL_LIGHT0, GL_SHININESS, spot_i
  | glu?[A-Z]\w*               # a GL command: glMaterialfv, gluLookAt
  | [A-Z]\d                    # a light's marker: L0
  | [^\W\d_]                   # one letter: the spec's single-letter symbols (n, V, ĥ, θ, Σ), A and B
  | VP                         # the spec's VP (VP_pli, VP_e) where a callout drops the subscript
  | (?:Ctrl|Shift|Alt|Tab|Esc|Enter|F\d{1,2})  # a key name (Ctrl+Z, Shift+5, F1)
  | English|한국어            # the languages' own names (View > Language)
  | Lighting\ Lab|OpenGL|GL|GLSL|RGB|RGBA  # proper names
  | att|spot|cos|max|min     # the functions of a formula: max(n·VP_pli, 0), cos(c_rli)
""", re.VERBOSE)
# A file name or a path (drawn as the user's data: a recent file, a preset's file): taken out before the words.
# A scene field's path as the preset format names it (material.front.shininess, lights[1].diffuse): the same in
# every language, as the symbols are.
PATH = re.compile(r"(?:[\w.~-]*/[\w./~-]+)|(?:[\w-]+\.(?:json|png|c|glsl|frag|vert|txt|csv))\b"
                  r"|\b[a-z_]+(?:\[\d+\])?(?:\.[a-z_]+(?:\[\d+\])?)+\b")
# The Code view's code (C and GLSL, their comments the spec's words): code, not the UI's prose, and English as a
# compiler reads it (app/ui/views/code.py's child regions).
CODE_WINDOW = f"/{TEXT_CHILD}_"
WORD = re.compile(r"[^\W\d_][\w'’]*(?:[-_]\w+)*")


def outside_markers(texts: Iterable[str]) -> list[str]:
    """Each text with what is inside ⟦…⟧ blanked out, reading the texts as one stream: a translated paragraph
    that the UI wraps into lines (one draw call each) opens ⟦ on one line and closes ⟧ on another."""
    depth, result = 0, []
    for text in texts:
        kept = []
        for char in text:
            if char == "⟦":
                depth += 1
            elif char == "⟧":
                depth = max(0, depth - 1)
            kept.append(char if depth == 0 and char != "⟧" else " ")
        result.append("".join(kept))
    return result


def untranslated_words(outside: str) -> list[str]:
    """The words of `outside` (text outside every ⟦…⟧) that are English prose: not UNTRANSLATED_OK."""
    return [word for word in WORD.findall(PATH.sub(" ", outside)) if not UNTRANSLATED_OK.fullmatch(word)]


def untranslated_text(text: str) -> list[str]:
    """The words of one whole text outside every ⟦…⟧ that are English prose."""
    return untranslated_words(outside_markers([text])[0])


def untranslated(drawn: list[Drawn]) -> dict[str, tuple[str, list[str]]]:
    """text → (the function that drew it, its untranslated words), for every recorded text with any: each
    frame's texts read as one stream in the order they were drawn."""
    found: dict[str, tuple[str, list[str]]] = {}
    frames: dict[int, list[Drawn]] = {}
    for item in drawn:
        frames.setdefault(item.frame, []).append(item)
    for items in frames.values():
        items = [item for item in items if CODE_WINDOW not in item.window]
        for item, outside in zip(items, outside_markers(d.text for d in items), strict=True):
            words = untranslated_words(outside)
            if words:
                found.setdefault(item.text, (item.function, words))
    return found

