"""Term switches of the lighting equation: toggle, solo/unsolo, all on, and the keyboard shortcuts as data.

Pure core: must not import moderngl, glfw or imgui_bundle. The app host detects key presses and calls
apply_shortcut(); the panel calls toggle(), solo() and all_on().
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

from app.core.i18n import N_
from app.core.model import TERM_NAMES, Terms

if TYPE_CHECKING:
    from app.core.state import Lens

# The five terms that are added up (they can be soloed), then the two factors that multiply every
# per-light term (att_i, spot_i: solo leaves them as they are). Order as in the equation.
ADDITIVE_TERMS: tuple[str, ...] = ("emission", "global_ambient", "ambient", "diffuse", "specular")
FACTOR_TERMS: tuple[str, ...] = ("attenuation", "spot")

Action = Literal["toggle", "solo", "show", "all_on"]
TERM_NAMES_SHOWN = {  # a term's name as menus, the panel and the 3D view's caption show it (translated where drawn)
    "emission": N_("emission"), "global_ambient": N_("global ambient"), "ambient": N_("ambient"),
    "diffuse": N_("diffuse"), "specular": N_("specular"), "attenuation": N_("attenuation"), "spot": N_("spot"),
}


def _check_name(name: str, allowed: tuple[str, ...]) -> None:
    if name not in allowed:
        raise ValueError(f"unknown term {name!r}; use one of {', '.join(allowed)}")


@dataclass
class TermSwitchState:
    """What a solo must restore: the five additive switches as they were before the first solo.

    `solo_term` is the term last soloed. The solo counts as active only while the switches still show
    exactly that term on and the other additive terms off (see active_solo), so a later toggle, undo
    or file load ends it without this object having to be told.
    """

    solo_term: str | None = None
    saved: dict[str, bool] = field(default_factory=dict)

    def forget(self) -> None:
        """Drop the remembered solo (e.g. after the host replaced the whole scene)."""
        self.solo_term = None
        self.saved = {}


def get(terms: Terms, name: str) -> bool:
    _check_name(name, TERM_NAMES)
    value: bool = getattr(terms, name)
    return value


def set_term(terms: Terms, name: str, on: bool) -> None:
    _check_name(name, TERM_NAMES)
    setattr(terms, name, on)


def toggle(terms: Terms, name: str) -> None:
    """Switch one term (additive or factor) on if it is off, off if it is on."""
    set_term(terms, name, not get(terms, name))


def _shows_only(terms: Terms, name: str) -> bool:
    return all(get(terms, other) == (other == name) for other in ADDITIVE_TERMS)


def active_solo(terms: Terms, state: TermSwitchState) -> str | None:
    """The soloed term, or None if no solo is active (never soloed, or switched since)."""
    if state.solo_term is not None and _shows_only(terms, state.solo_term):
        return state.solo_term
    return None


def solo(terms: Terms, state: TermSwitchState, name: str, lens: Lens | None = None) -> None:
    """Show only the additive term `name`; if it is already the solo, restore the switches from before.

    Soloing another term while a solo is active switches the solo and keeps the original switches to
    restore. The factors attenuation and spot are never changed by solo or unsolo.
    """
    _check_name(name, ADDITIVE_TERMS)
    current = active_solo(terms, state)
    if current == name:
        for term, on in state.saved.items():
            set_term(terms, term, on)
        state.forget()
        return
    if lens is not None:
        lens.factor_view = None  # a solo shows the lit colour again
    if current is None:
        state.saved = {term: get(terms, term) for term in ADDITIVE_TERMS}
    for term in ADDITIVE_TERMS:
        set_term(terms, term, term == name)
    state.solo_term = name


def show_factor(lens: Lens, name: str) -> None:
    """Show the factor `name` alone: each light's att_i (or spot_i) times its colour d_cli, so the image
    shows where that factor reaches. Showing the same factor again returns to the lit colour."""
    _check_name(name, FACTOR_TERMS)
    lens.factor_view = None if lens.factor_view == name else name  # type: ignore[assignment]


def all_on(terms: Terms, state: TermSwitchState | None = None, lens: Lens | None = None) -> None:
    """Every term and factor on (GL's equation as written); forgets any solo and factor view."""
    for term in TERM_NAMES:
        set_term(terms, term, True)
    if state is not None:
        state.forget()
    if lens is not None:
        lens.factor_view = None


# ---- keyboard shortcuts, as data: the host maps Key to its key codes and calls apply_shortcut ----


@dataclass(frozen=True)
class Key:
    """A key on the main row of the keyboard, e.g. Key("3", shift=True)."""

    name: str  # "0".."9"
    shift: bool = False

    @property
    def label(self) -> str:
        return f"Shift+{self.name}" if self.shift else self.name


@dataclass(frozen=True)
class Shortcut:
    key: Key
    action: Action
    term: str | None  # None for "all_on"


SHORTCUTS: tuple[Shortcut, ...] = (
    *(Shortcut(Key(str(n)), "toggle", term) for n, term in enumerate(TERM_NAMES, start=1)),
    *(Shortcut(Key(str(n), shift=True), "solo", term) for n, term in enumerate(ADDITIVE_TERMS, start=1)),
    *(Shortcut(Key(str(n), shift=True), "show", term)
      for n, term in enumerate(FACTOR_TERMS, start=len(ADDITIVE_TERMS) + 1)),
    Shortcut(Key("0"), "all_on", None),
)


def find_shortcut(key_name: str, shift: bool) -> Shortcut | None:
    """The shortcut bound to this key press, or None."""
    wanted = Key(key_name, shift)
    return next((s for s in SHORTCUTS if s.key == wanted), None)


def shortcut_label(action: Action, term: str | None) -> str:
    """The key label for an action, e.g. shortcut_label("solo", "specular") == "Shift+5"; "" if none."""
    found = next((s for s in SHORTCUTS if s.action == action and s.term == term), None)
    return found.key.label if found is not None else ""


def apply_shortcut(terms: Terms, state: TermSwitchState, lens: Lens, shortcut: Shortcut) -> None:
    """Do what the shortcut says to the scene's term switches (and to the lens, for Show)."""
    if shortcut.action == "all_on":
        all_on(terms, state, lens)
    elif shortcut.term is None:
        raise ValueError(f"shortcut {shortcut.key.label} ({shortcut.action}) has no term")
    elif shortcut.action == "toggle":
        toggle(terms, shortcut.term)
    elif shortcut.action == "show":
        show_factor(lens, shortcut.term)
    else:
        solo(terms, state, shortcut.term, lens)


def caption(terms: Terms, state: TermSwitchState, factor_view: str | None) -> str:
    """One line saying what the picture leaves out or shows alone ("" when every term is on and nothing is
    shown alone), for the 3D view while the panel, and with it the term table, is hidden."""
    if factor_view is not None:
        return f"showing {'att_i' if factor_view == 'attenuation' else 'spot_i'} alone"
    solo_term = active_solo(terms, state)
    parts = [f"solo: {solo_term.replace('_', ' ')}"] if solo_term is not None else []
    off = [name.replace("_", " ") for name in TERM_NAMES if not get(terms, name)
           and (solo_term is None or name in FACTOR_TERMS)]
    if off:
        parts.append("off: " + ", ".join(off))
    return "; ".join(parts)
