"""Every command of the app as data: one table drives the menus, the keyboard and the F1 list of keys.

UI layer. A command's `run` gets the host (LightingLab); most only call a UI-free action on its state.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from imgui_bundle import imgui

from app.core import actions, term_switches
from app.core.i18n import N_, _, tr_id

if TYPE_CHECKING:
    from app.ui.host import LightingLab


@dataclass(frozen=True)
class Keys:
    """A key with its modifiers; `key` names an imgui.Key member ("z", "f11", "_4", "tab")."""

    key: str
    ctrl: bool = False
    shift: bool = False

    @property
    def label(self) -> str:
        name = self.key.removeprefix("_").upper() if len(self.key.removeprefix("_")) == 1 else self.key.upper()
        name = {"TAB": "Tab"}.get(name, name)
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
    run: Callable[[LightingLab], object]
    menu: str | None = None  # "File", "Edit", "Terms", "View", "Help"; None: keys only
    keys: tuple[Keys, ...] = ()
    enabled: Callable[[LightingLab], bool] | None = None
    checked: Callable[[LightingLab], bool] | None = None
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


TERM_NAMES_SHOWN = {  # a term's name as menus and the panel show it (translated where drawn)
    "emission": N_("emission"), "global_ambient": N_("global ambient"), "ambient": N_("ambient"),
    "diffuse": N_("diffuse"), "specular": N_("specular"), "attenuation": N_("attenuation"), "spot": N_("spot"),
}
MENUS = {"File": N_("File"), "Edit": N_("Edit"), "Terms": N_("Terms"), "Presets": N_("Presets"), "View": N_("View"),
         "Help": N_("Help")}


def menu_label(menu: str) -> str:
    """A top-level menu's label: translated, with the English name as its ID ("파일###File")."""
    return tr_id(MENUS[menu], menu)


def _term_command(shortcut: term_switches.Shortcut) -> Command:
    names = {"toggle": N_("Switch {term} on/off"), "solo": N_("Solo {term} (again: restore)"),
             "show": N_("Show {term} alone (again: return)")}
    label = N_("All terms on") if shortcut.term is None else names[shortcut.action]
    return Command(
        id=f"terms.{shortcut.action}.{shortcut.term or 'all'}", label=label, menu="Terms",
        keys=(Keys(f"_{shortcut.key.name}", shift=shortcut.key.shift),),
        run=lambda app: actions.apply_term_shortcut(app.state, shortcut), term=shortcut.term,
    )


def _toggle_panel(app: LightingLab) -> None:
    if imgui.is_any_item_active():
        return  # Tab inside a field belongs to the field
    app.state.show_panel = not app.state.show_panel


COMMANDS: tuple[Command, ...] = (
    Command("file.open", N_("Open…"), lambda app: actions.ask_open(app.state), "File", (Keys("o", ctrl=True),)),
    Command("file.save", N_("Save"), lambda app: actions.save(app.state), "File", (Keys("s", ctrl=True),)),
    Command("file.save_as", N_("Save As…"), lambda app: actions.ask_save_as(app.state), "File",
            (Keys("s", ctrl=True, shift=True),)),
    Command("file.reset", N_("Reset to OpenGL defaults"), lambda app: actions.reset_to_defaults(app.state), "File"),
    Command("file.quit", N_("Quit"), lambda app: actions.request_quit(app.state), "File"),
    Command("edit.undo", N_("Undo"), lambda app: actions.undo(app.state), "Edit", (Keys("z", ctrl=True),),
            enabled=lambda app: bool(app.state.document.history.undo_stack)),
    Command("edit.redo", N_("Redo"), lambda app: actions.redo(app.state), "Edit",
            (Keys("z", ctrl=True, shift=True), Keys("y", ctrl=True)),
            enabled=lambda app: bool(app.state.document.history.redo_stack)),
    *(_term_command(shortcut) for shortcut in term_switches.SHORTCUTS),
    Command("view.fullscreen", N_("Fullscreen"), lambda app: app.toggle_fullscreen(), "View", (Keys("f11"),),
            checked=lambda app: app.windowed_geometry is not None),
    Command("view.panel", N_("Show panel"), _toggle_panel, "View", (Keys("tab"),),
            checked=lambda app: app.state.show_panel),
    Command("view.screenshot", N_("Screenshot of the 3D view"), lambda app: app.screenshot(), "View", (Keys("f12"),)),
    Command("view.high_contrast", N_("High-contrast theme"), lambda app: app.toggle_high_contrast(), "View",
            checked=lambda app: app.state.document.settings.high_contrast),
    Command("view.frame_time", N_("Frame time"), lambda app: setattr(app.state, "show_frame_time",
                                                               not app.state.show_frame_time), "View",
            checked=lambda app: app.state.show_frame_time),
    Command("view.messages", N_("Messages"), lambda app: setattr(app.state, "show_messages",
                                                                not app.state.show_messages), "View",
            checked=lambda app: app.state.show_messages),
    Command("help.keys", N_("Keys"), lambda app: setattr(app.state, "show_keys", not app.state.show_keys), "Help",
            (Keys("f1"),), checked=lambda app: app.state.show_keys),
)
BY_ID = {command.id: command for command in COMMANDS}

# What F1 lists besides the commands: the mouse, which no table of keys can hold.
MOUSE_HELP = (
    (N_("Left drag / right drag / wheel"), N_("orbit / pan / zoom the 3D view")),
    (N_("Click the object"), N_("pin that point: the Probe view reads it out, the vectors are drawn there")),
    (N_("Alt + hover the object"), N_("the equation's terms at that point")),
)


def handle_keys(app: LightingLab) -> None:
    """Run every command whose key was pressed this frame (not while typing into a field)."""
    if imgui.get_io().want_text_input:
        return
    for command in COMMANDS:
        if any(keys.pressed() for keys in command.keys) and (command.enabled is None or command.enabled(app)):
            command.run(app)


def menu_items(app: LightingLab, menu: str) -> None:
    """The table's items of one menu, in table order."""
    for command in COMMANDS:
        if command.menu != menu:
            continue
        enabled = command.enabled is None or command.enabled(app)
        checked = command.checked is not None and command.checked(app)
        shortcut = command.keys[0].label if command.keys else ""
        if imgui.menu_item(f"{command.text}###{command.id}", shortcut, checked, enabled)[0]:
            command.run(app)


def keys_help() -> list[tuple[str, str]]:
    """(keys, meaning) for F1: every command that has a key, then the mouse."""
    return ([(command.key_label, command.text) for command in COMMANDS if command.keys]
            + [(_(mouse), _(meaning)) for mouse, meaning in MOUSE_HELP])
