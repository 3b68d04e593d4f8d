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
from app.core.i18n import N_, _, tr_id
from app.core.resources import presets_dir
from app.core.state import LabState
from app.ui import commands
from app.ui.layout import wrapped

TITLES = {"open": N_("Open a preset"), "save": N_("Save the preset as"), "folder": N_("Add a folder of presets"),
          "compare": N_("A preset to compare with (A)"), "mesh": N_("Add a mesh file (Wavefront OBJ)"),
          "program": N_("The GL program to import"), "trace": N_("A trace to import (apitrace)"),
          "web": N_("Export the lesson as a web page"), "results": N_("Export the challenges' results as"),
          "results_folder": N_("A folder of results files (.csv), one per student")}
IMPORT_TITLE = N_("Import a GL program")
QUESTION_TITLE = N_("Before going on")  # unsaved changes, or a file that is read-only or changed on disk
PROCEED_LABELS = {"discard": N_("Discard changes"), "overwrite": N_("Overwrite")}  # Question.proceed's button
PROBLEM_TITLE = N_("Problem")
# Popups and buttons are shown translated, with their English text as the ID in every language ("###OK"):
# tests/app_driver.py finds them as "//###Problem/###OK".


def preset_filters() -> list[str]:
    """The file dialogs' filters, in the current language."""
    return [_("Lighting Lab presets (*.json)"), "*.json", _("All files"), "*"]


def _button(text: str, width_em: float, em: float) -> bool:
    return imgui.button(tr_id(text, text), imgui.ImVec2(width_em * em, 0))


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
        self.native: pfd.open_file | pfd.save_file | pfd.select_folder | None = None  # a running native dialog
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
        if state.import_form is not None and self.asked is None:  # hidden while Browse… asks for the program
            _import_popup(state, em)
        if self.asked is not None and self.native is None:
            self._path_popup(state, em)
        if state.show_keys:
            _keys_window(state, em)
        if state.show_messages:
            _messages_window(state, em)

    def _start(self, state: LabState) -> None:
        kind = state.wants_path
        assert kind is not None
        self.asked = kind
        document = state.document
        default = str(document.path or Path.cwd() / document.suggested_file_name)
        if not native_dialogs_available():
            self.path_text = {"folder": str(Path.home()), "program": str(Path.cwd()) + os.sep,
                              "trace": str(Path.cwd()) + os.sep,
                              "web": str(Path(default).with_suffix(".html")),
                              "results": str(Path.cwd() / "results.csv"),
                              "results_folder": str(Path.cwd())}.get(kind, default)
        elif kind == "program":
            self.native = pfd.open_file(_(TITLES[kind]), str(Path.cwd()), [_("All files"), "*"])
        elif kind == "trace":
            self.native = pfd.open_file(_(TITLES[kind]), str(Path.cwd()), [_("apitrace traces (*.trace)"), "*.trace",
                                                                          _("All files"), "*"])
        elif kind in ("open", "compare"):
            self.native = pfd.open_file(_(TITLES[kind]), str(presets_dir()), preset_filters())
        elif kind == "mesh":
            start = state.scene.folder or str(Path.cwd())
            self.native = pfd.open_file(_(TITLES[kind]), start, [_("Wavefront OBJ (*.obj)"), "*.obj", _("All files"),
                                                                 "*"])
        elif kind == "save":
            self.native = pfd.save_file(_(TITLES[kind]), default, preset_filters())
        elif kind == "results":
            self.native = pfd.save_file(_(TITLES[kind]), str(Path.cwd() / "results.csv"),
                                        [_("CSV files (*.csv)"), "*.csv"])
        elif kind == "web":
            self.native = pfd.save_file(_(TITLES[kind]), str(Path(default).with_suffix(".html")),
                                        [_("Web pages (*.html)"), "*.html"])
        else:
            self.native = pfd.select_folder(_(TITLES[kind]), str(Path.home()))

    def _poll_native(self, state: LabState) -> None:
        dialog = self.native
        if dialog is None or not dialog.ready(0):
            return
        result = dialog.result()
        self.native, self.asked = None, None
        chosen = (result[0] if result else None) if isinstance(result, list) else result  # open_file: a list
        actions.chosen_path(state, chosen or None)

    def _path_popup(self, state: LabState, em: float) -> None:
        assert self.asked is not None
        title = tr_id(TITLES[self.asked], TITLES[self.asked])
        imgui.open_popup(title)
        imgui.set_next_window_size(imgui.ImVec2(40 * em, 0))
        if not imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
            return
        imgui.text(_("Folder path:") if self.asked == "folder" else _("File path:"))
        imgui.set_next_item_width(38 * em)
        entered, self.path_text = imgui.input_text("##path", self.path_text, imgui.InputTextFlags_.enter_returns_true)
        if _button(N_("OK"), 8, em) or entered:
            self.asked = None
            imgui.close_current_popup()
            actions.chosen_path(state, self.path_text)
        imgui.same_line()
        if _button(N_("Cancel"), 8, em):
            self.asked = None
            imgui.close_current_popup()
            actions.chosen_path(state, None)
        imgui.end_popup()


def _error_popup(state: LabState, em: float) -> None:
    title = tr_id(PROBLEM_TITLE, PROBLEM_TITLE)
    if state.error is not None:
        imgui.open_popup(title)
    imgui.set_next_window_size(imgui.ImVec2(34 * em, 0))
    if imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
        imgui.push_text_wrap_pos(32 * em)
        imgui.text(state.error or "")
        imgui.pop_text_wrap_pos()
        imgui.text_disabled(_("The current scene was left as it was."))
        if _button(N_("OK"), 8, em) or imgui.is_key_pressed(imgui.Key.escape):
            state.error = None
            imgui.close_current_popup()
        imgui.end_popup()


def _import_popup(state: LabState, em: float) -> None:
    """File > Import GL program…: the program's command line (Browse… picks the program), the frame, the timeout;
    Import hands it to the importer (app/ui/importing.py), which runs it off this thread."""
    form = state.import_form
    assert form is not None
    title = tr_id(IMPORT_TITLE, IMPORT_TITLE)
    imgui.open_popup(title)
    imgui.set_next_window_size(imgui.ImVec2(40 * em, 0))
    if not imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    imgui.push_text_wrap_pos(38 * em)
    imgui.text_wrapped(_("The program runs under apitrace until it has drawn the frame; what GL drew then opens as an "
                         "untitled scene, each mesh as an OBJ file."))
    imgui.text(_("Command line (the program and its arguments):"))
    imgui.set_next_item_width(29 * em)
    if imgui.is_window_appearing():
        imgui.set_keyboard_focus_here()
    entered, form.command = imgui.input_text("##command", form.command, imgui.InputTextFlags_.enter_returns_true)
    imgui.same_line()
    if _button(N_("Browse…"), 8, em):
        actions.browse_program(state)
    imgui.set_next_item_width(8 * em)
    changed, frame = imgui.input_int(tr_id("Frame (1: the first)", "frame"), form.frame)
    if changed:
        form.frame = frame
    imgui.set_next_item_width(8 * em)
    changed, timeout = imgui.input_float(tr_id("Timeout (s)", "timeout"), form.timeout_s, 1.0, 10.0, "%.0f")
    if changed:
        form.timeout_s = timeout
    if form.problem:
        imgui.text_wrapped(form.problem)
    imgui.pop_text_wrap_pos()
    if _button(N_("Import"), 8, em) or entered:
        actions.request_import(state)
    imgui.same_line()
    if _button(N_("Cancel"), 8, em) or imgui.is_key_pressed(imgui.Key.escape):
        state.import_form = None
    if state.import_form is None:
        imgui.close_current_popup()
    imgui.end_popup()


def _question_popup(state: LabState, em: float) -> None:
    question = state.question
    title = tr_id(QUESTION_TITLE, QUESTION_TITLE)
    if question is not None:
        imgui.open_popup(title)
    if not imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
        return
    imgui.text(question.text if question is not None else "")
    choice = None
    if question is not None and question.can_save:
        if _button(N_("Save"), 8, em):
            choice = "save"
        imgui.same_line()
    proceed = question.proceed if question is not None else "discard"
    if _button(PROCEED_LABELS[proceed], 10, em):
        choice = proceed
    imgui.same_line()
    if _button(N_("Cancel"), 8, em) or imgui.is_key_pressed(imgui.Key.escape):
        choice = "cancel"
    if choice is not None or question is None:
        imgui.close_current_popup()
    imgui.end_popup()
    if choice is not None:
        actions.answer(state, choice)


def _keys_window(state: LabState, em: float) -> None:
    imgui.set_next_window_size(imgui.ImVec2(44 * em, 0), imgui.Cond_.appearing)
    visible, still_open = imgui.begin(tr_id("Keys", "Keys"), state.show_keys)
    state.show_keys = bool(still_open)  # its close button
    if visible and imgui.begin_table("keys", 2, imgui.TableFlags_.row_bg | imgui.TableFlags_.borders_inner_v):
        for keys, meaning in commands.keys_help():
            imgui.table_next_row()
            imgui.table_next_column()
            imgui.text(keys)
            imgui.table_next_column()
            imgui.text_wrapped(meaning)
        imgui.end_table()
    imgui.end()


def _messages_window(state: LabState, em: float) -> None:
    """View > Messages: every status line of the session, oldest first, each in full and wrapped."""
    display = imgui.get_io().display_size
    imgui.set_next_window_size(imgui.ImVec2(min(44 * em, display.x - 2 * em), min(20 * em, display.y - 4 * em)),
                               imgui.Cond_.appearing)
    imgui.set_next_window_pos(imgui.ImVec2(display.x / 2, display.y / 2), imgui.Cond_.appearing,
                              imgui.ImVec2(0.5, 0.5))
    visible, still_open = imgui.begin(tr_id("Messages", "Messages"), state.show_messages)
    state.show_messages = bool(still_open)  # its close button
    if imgui.is_window_appearing():
        imgui.set_window_focus()  # over the docked views, whatever was clicked to open it
    if visible:
        if not state.messages:
            imgui.text_disabled(_("No messages yet in this session."))
        for message in state.messages:
            imgui.text_disabled(message.time)
            imgui.same_line()
            wrapped(message.text)
        if imgui.get_scroll_y() >= imgui.get_scroll_max_y():
            imgui.set_scroll_here_y(1.0)  # the newest stays in sight, unless the user scrolled up
    imgui.end()
