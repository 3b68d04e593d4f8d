"""Every command of the app as data: one table drives the menus, the keyboard and the F1 list of keys.

UI layer. A command's `run` gets the state and the shell (app/ui/shell.py: what the window around the views
does); most only call a UI-free action on the state. Each view of the registry has a command of its own.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from imgui_bundle import imgui
from imgui_bundle.imgui import internal

from app.core import actions, term_switches
from app.core.i18n import N_, _, tr_id
from app.core.state import LabState
from app.core.term_switches import TERM_NAMES_SHOWN
from app.ui.shell import Shell
from app.ui.views import VIEWS


@dataclass(frozen=True)
class Keys:
    """A key with its modifiers; `key` names an imgui.Key member ("z", "f11", "_4", "tab", "escape")."""

    key: str
    ctrl: bool = False
    shift: bool = False

    @property
    def label(self) -> str:
        name = self.key.removeprefix("_").upper() if len(self.key.removeprefix("_")) == 1 else self.key.upper()
        name = {"TAB": "Tab", "ESCAPE": "Esc"}.get(name, name)
        return "+".join([*(["Ctrl"] if self.ctrl else []), *(["Shift"] if self.shift else []), name])

    def pressed(self) -> bool:
        """The key went down this frame with exactly these modifiers held. A modifier let go in the same
        frame still counts as held: a presenter remote sends Shift+6 as four events at one instant, and
        ImGui may take Shift's release in with the 6 (it spreads an instant's events over frames)."""
        return (_held("ctrl") == self.ctrl and _held("shift") == self.shift
                and imgui.is_key_pressed(getattr(imgui.Key, self.key), False))


def _held(modifier: str) -> bool:
    """Ctrl (Cmd on a Mac, as ImGui maps it) or Shift is down, or was let go this frame."""
    key = getattr(imgui.Key, f"mod_{modifier}")
    return imgui.is_key_down(key) or imgui.is_key_released(key)


@dataclass(frozen=True)
class Command:
    """One thing the user can do: `menu` places it ("File/…"), `keys` bind it, F1 lists it. `label` is the
    English text (marked with N_), translated where it is drawn: `text`; `id` is its ImGui ID in every language."""

    id: str
    label: str
    run: Callable[[LabState, Shell], object]
    menu: str | None = None  # "File", "Edit", "Terms", "View", "Help", or the submenu "Views"; None: keys only
    keys: tuple[Keys, ...] = ()
    enabled: Callable[[LabState, Shell], bool] | None = None
    checked: Callable[[LabState, Shell], bool] | None = None
    term: str | None = None  # the term a term command's label names ({term})

    @property
    def key_label(self) -> str:
        return " / ".join(keys.label for keys in self.keys)

    @property
    def text(self) -> str:
        """The label in the current language (a term's name filled in, itself translated)."""
        if self.term is None:
            return _(self.label)
        return _(self.label).format(term=_(TERM_NAMES_SHOWN[self.term]))

    @property
    def meaning(self) -> str:
        """What F1 says the command does: its text, or for a view's command (its text the view's title) which
        view it shows."""
        return _("Show view: {view}").format(view=self.text) if self.menu == "Views" else self.text


MENUS = {"File": N_("File"), "Edit": N_("Edit"), "Terms": N_("Terms"), "Presets": N_("Presets"), "View": N_("View"),
         "Help": N_("Help")}
SUBMENUS = {"Views": N_("Views")}  # View > Views: one item per view of the registry


def menu_label(menu: str) -> str:
    """A menu's label: translated, with the English name as its ID ("파일###File")."""
    return tr_id({**MENUS, **SUBMENUS}[menu], menu)


def _term_command(shortcut: term_switches.Shortcut) -> Command:
    names = {"toggle": N_("Switch {term} on/off"), "solo": N_("Solo {term} (again: restore)"),
             "show": N_("Show {term} alone (again: return)")}
    label = N_("All terms on") if shortcut.term is None else names[shortcut.action]
    return Command(
        id=f"terms.{shortcut.action}.{shortcut.term or 'all'}", label=label, menu="Terms",
        keys=(Keys(f"_{shortcut.key.name}", shift=shortcut.key.shift),),
        run=lambda state, shell: actions.apply_term_shortcut(state, shortcut), term=shortcut.term,
    )


def _view_command(number: int, title: str) -> Command:
    """Show view `title` (a registry title, itself the label) and bring it to the front: Ctrl+number, for the
    first nine views (a tenth has no digit left: tests/test_actions.py says so)."""
    return Command(f"view.show.{title}", title, lambda state, shell: shell.show_view(title), "Views",
                   (Keys(f"_{number}", ctrl=True),) if number <= 9 else ())


def _toggle_panel(state: LabState, shell: Shell) -> None:
    if imgui.is_any_item_active():
        return  # Tab inside a field belongs to the field
    state.show_panel = not state.show_panel


def _toggle_high_contrast(state: LabState, shell: Shell) -> None:
    settings = state.document.settings
    settings.high_contrast = not settings.high_contrast
    state.document.save_session()


def _toggle_touch_controls(state: LabState, shell: Shell) -> None:
    settings = state.document.settings
    settings.touch_controls = not settings.touch_controls
    state.document.save_session()


def _back_to_the_lit_picture(state: LabState, shell: Shell) -> None:
    state.views.picture = "normal"


COMMANDS: tuple[Command, ...] = (
    Command("file.open", N_("Open…"), lambda state, shell: actions.ask_open(state), "File", (Keys("o", ctrl=True),)),
    Command("file.import_program", N_("Import GL program…"), lambda state, shell: actions.ask_import_program(state),
            "File", enabled=lambda state, shell: state.importing is None),
    Command("file.import_trace", N_("Import trace…"), lambda state, shell: actions.ask_import_trace(state), "File",
            enabled=lambda state, shell: state.importing is None),
    Command("file.save", N_("Save"), lambda state, shell: actions.save(state), "File", (Keys("s", ctrl=True),)),
    Command("file.save_as", N_("Save As…"), lambda state, shell: actions.ask_save_as(state), "File",
            (Keys("s", ctrl=True, shift=True),)),
    Command("file.export_web", N_("Export web page…"), lambda state, shell: actions.ask_export_web(state), "File"),
    Command("file.export_results", N_("Export results…"), lambda state, shell: actions.ask_export_results(state),
            "File"),
    Command("file.reset", N_("Reset to OpenGL defaults"), lambda state, shell: actions.reset_to_defaults(state),
            "File"),
    Command("file.quit", N_("Quit"), lambda state, shell: actions.request_quit(state), "File"),
    Command("edit.undo", N_("Undo"), lambda state, shell: actions.undo(state), "Edit", (Keys("z", ctrl=True),),
            enabled=lambda state, shell: bool(state.document.history.undo_stack)),
    Command("edit.redo", N_("Redo"), lambda state, shell: actions.redo(state), "Edit",
            (Keys("z", ctrl=True, shift=True), Keys("y", ctrl=True)),
            enabled=lambda state, shell: bool(state.document.history.redo_stack)),
    *(_term_command(shortcut) for shortcut in term_switches.SHORTCUTS),
    Command("view.fullscreen", N_("Fullscreen"), lambda state, shell: shell.toggle_fullscreen(), "View",
            (Keys("f11"),), checked=lambda state, shell: shell.fullscreen),
    Command("view.panel", N_("Show panel"), _toggle_panel, "View", (Keys("tab"),),
            checked=lambda state, shell: state.show_panel),
    Command("view.screenshot", N_("Screenshot of the 3D view"), lambda state, shell: shell.screenshot(), "View",
            (Keys("f12"),)),
    Command("view.high_contrast", N_("High-contrast theme"), _toggle_high_contrast, "View",
            checked=lambda state, shell: state.document.settings.high_contrast),
    Command("view.touch_controls", N_("Touch controls"), _toggle_touch_controls, "View",
            checked=lambda state, shell: state.document.settings.touch_controls),
    Command("view.frame_time", N_("Frame time"),
            lambda state, shell: setattr(state, "show_frame_time", not state.show_frame_time), "View",
            checked=lambda state, shell: state.show_frame_time),
    Command("view.messages", N_("Messages"),
            lambda state, shell: setattr(state, "show_messages", not state.show_messages), "View",
            checked=lambda state, shell: state.show_messages),
    *(_view_command(number, spec.title) for number, spec in enumerate(VIEWS, start=1)),
    # Esc: the lit picture again from any Picture mode (the Picture menu shows the key by its lit picture)
    Command("picture.lit", N_("Back to the lit picture"), _back_to_the_lit_picture, None, (Keys("escape"),),
            enabled=lambda state, shell: state.views.picture != "normal"),
    Command("help.keys", N_("Keys"), lambda state, shell: setattr(state, "show_keys", not state.show_keys), "Help",
            (Keys("f1"),), checked=lambda state, shell: state.show_keys),
)
BY_ID = {command.id: command for command in COMMANDS}

# What F1 lists besides the commands: the mouse, which no table of keys can hold.
MOUSE_HELP = (
    (N_("Left drag / right drag / wheel"), N_("orbit / pan / zoom the 3D view")),
    (N_("Click the object"), N_("pin that point: the Probe view reads it out, the vectors are drawn there")),
    (N_("Click a pin"), N_("make it the active pin, the one the Probe view reads out")),
    (N_("View > Touch controls"), N_("for a finger or a pen: zoom buttons and Pan (then a one-finger drag pans) in a "
                                     "corner of the 3D view; sliders, buttons, pins and the divider at least 9 mm")),
    (N_("Alt + hover the object"), N_("the equation's terms at that point")),
)


def handle_keys(state: LabState, shell: Shell) -> None:
    """Run every command whose key was pressed this frame (not while typing into a field). Esc with a popup open
    is that popup's: it closes a menu or a combo (ImGui's keyboard navigation, which would, is off) and is left
    to a question (app/ui/dialogs.py answers it), and it runs no command."""
    if imgui.get_io().want_text_input:
        return
    popup = imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id)
    if popup and imgui.is_key_pressed(imgui.Key.escape, False) and internal.get_top_most_popup_modal() is None:
        internal.close_popups_except_modals()
    for command in COMMANDS:
        if state.digit_keys_taken and command.id.startswith("terms."):
            continue  # the Challenges view answers "which term?" with them
        if (any(keys.pressed() and not (popup and keys.key == "escape") for keys in command.keys)
                and (command.enabled is None or command.enabled(state, shell))):
            command.run(state, shell)


def menu_items(state: LabState, shell: Shell, menu: str) -> None:
    """The table's items of one menu, in table order."""
    for command in COMMANDS:
        if command.menu != menu:
            continue
        enabled = command.enabled is None or command.enabled(state, shell)
        checked = command.checked is not None and command.checked(state, shell)
        shortcut = command.keys[0].label if command.keys else ""
        if imgui.menu_item(f"{command.text}###{command.id}", shortcut, checked, enabled)[0]:
            command.run(state, shell)


def keys_help() -> list[tuple[str, str]]:
    """(keys, meaning) for F1: every command that has a key, then the mouse."""
    return ([(command.key_label, command.meaning) for command in COMMANDS if command.keys]
            + [(_(mouse), _(meaning)) for mouse, meaning in MOUSE_HELP])
