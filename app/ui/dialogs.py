"""What the app asks and tells in windows of their own: file dialogs, the error and unsaved-changes popups,
and the F1 list of keys. Each reads the LabState (`wants_path`, `error`, `question`) and answers into it.

UI layer. File dialogs are native (portable-file-dialogs: zenity or kdialog on Linux) where possible,
else a small path dialog of the app's own.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

from imgui_bundle import hello_imgui, imgui
from imgui_bundle import portable_file_dialogs as pfd

from app.core import actions
from app.core.resources import presets_dir
from app.core.state import LabState
from app.ui import commands

PRESET_FILTERS = ["Lighting Lab presets (*.json)", "*.json", "All files", "*"]
TITLES = {"open": "Open a preset", "save": "Save the preset as", "folder": "Add a folder of presets"}
QUESTION_TITLE = "Before going on"  # unsaved changes, or a file that is read-only or changed on disk
PROCEED_LABELS = {"discard": "Discard changes", "overwrite": "Overwrite"}  # Question.proceed's button


def native_dialogs_available() -> bool:
    """portable-file-dialogs needs zenity, kdialog, qarma or matedialog on Linux; elsewhere it is native."""
    if os.environ.get("LIGHTING_LAB_NATIVE_DIALOGS") == "0":
        return False
    if sys.platform.startswith("linux"):
        return any(shutil.which(tool) for tool in ("zenity", "kdialog", "qarma", "matedialog"))
    return True


class Dialogs:
    """The running file dialog (if any) and the in-app path dialog's text."""

    def __init__(self) -> None:
        self.native: object | None = None  # a running portable-file-dialogs dialog
        self.asked: str | None = None  # the request the dialog on screen answers
        self.path_text = ""

    def gui(self, state: LabState) -> None:
        """Start a dialog for a new request, collect a native dialog's answer, draw the popups."""
        if state.wants_path is not None and self.asked is None:
            self._start(state)
        self._poll_native(state)
        em = hello_imgui.em_size()
        _error_popup(state, em)
        _question_popup(state, em)
        if self.asked is not None and self.native is None:
            self._path_popup(state, em)
        if state.show_keys:
            _keys_window(state, em)

    def _start(self, state: LabState) -> None:
        kind = state.wants_path
        assert kind is not None
        self.asked = kind
        default = str(state.document.path or Path.cwd() / "scene.json")
        if not native_dialogs_available():
            self.path_text = str(Path.home()) if kind == "folder" else default
        elif kind == "open":
            self.native = pfd.open_file(TITLES[kind], str(presets_dir()), PRESET_FILTERS)
        elif kind == "save":
            self.native = pfd.save_file(TITLES[kind], default, PRESET_FILTERS)
        else:
            self.native = pfd.select_folder(TITLES[kind], str(Path.home()))

    def _poll_native(self, state: LabState) -> None:
        dialog = self.native
        if dialog is None or not dialog.ready(0):  # type: ignore[attr-defined]
            return
        result = dialog.result()  # type: ignore[attr-defined]
        self.native, self.asked = None, None
        chosen = result[0] if isinstance(result, list) and result else result
        actions.chosen_path(state, chosen or None)

    def _path_popup(self, state: LabState, em: float) -> None:
        assert self.asked is not None
        title = TITLES[self.asked]
        imgui.open_popup(title)
        imgui.set_next_window_size(imgui.ImVec2(40 * em, 0))
        if not imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
            return
        imgui.text("Folder path:" if self.asked == "folder" else "File path:")
        imgui.set_next_item_width(38 * em)
        entered, self.path_text = imgui.input_text("##path", self.path_text, imgui.InputTextFlags_.enter_returns_true)
        if imgui.button("OK", imgui.ImVec2(8 * em, 0)) or entered:
            self.asked = None
            imgui.close_current_popup()
            actions.chosen_path(state, self.path_text)
        imgui.same_line()
        if imgui.button("Cancel", imgui.ImVec2(8 * em, 0)):
            self.asked = None
            imgui.close_current_popup()
            actions.chosen_path(state, None)
        imgui.end_popup()


def _error_popup(state: LabState, em: float) -> None:
    if state.error is not None:
        imgui.open_popup("Problem")
    imgui.set_next_window_size(imgui.ImVec2(34 * em, 0))
    if imgui.begin_popup_modal("Problem", None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.push_text_wrap_pos(32 * em)
        imgui.text(state.error or "")
        imgui.pop_text_wrap_pos()
        imgui.text_disabled("The current scene was left as it was.")
        if imgui.button("OK", imgui.ImVec2(8 * em, 0)) or imgui.is_key_pressed(imgui.Key.escape):
            state.error = None
            imgui.close_current_popup()
        imgui.end_popup()


def _question_popup(state: LabState, em: float) -> None:
    question = state.question
    if question is not None:
        imgui.open_popup(QUESTION_TITLE)
    if not imgui.begin_popup_modal(QUESTION_TITLE, None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    imgui.text(question.text if question is not None else "")
    choice = None
    if question is not None and question.can_save:
        if imgui.button("Save", imgui.ImVec2(8 * em, 0)):
            choice = "save"
        imgui.same_line()
    proceed = question.proceed if question is not None else "discard"
    if imgui.button(PROCEED_LABELS[proceed], imgui.ImVec2(10 * em, 0)):
        choice = proceed
    imgui.same_line()
    if imgui.button("Cancel", imgui.ImVec2(8 * em, 0)) or imgui.is_key_pressed(imgui.Key.escape):
        choice = "cancel"
    if choice is not None or question is None:
        imgui.close_current_popup()
    imgui.end_popup()
    if choice is not None:
        actions.answer(state, choice)


def _keys_window(state: LabState, em: float) -> None:
    imgui.set_next_window_size(imgui.ImVec2(44 * em, 0), imgui.Cond_.appearing)
    visible, state.show_keys = imgui.begin("Keys", state.show_keys)
    if visible and imgui.begin_table("keys", 2, imgui.TableFlags_.row_bg | imgui.TableFlags_.borders_inner_v):
        for keys, meaning in commands.keys_help():
            imgui.table_next_row()
            imgui.table_next_column()
            imgui.text(keys)
            imgui.table_next_column()
            imgui.text_wrapped(meaning)
        imgui.end_table()
    imgui.end()
