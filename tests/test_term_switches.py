"""Tier 1: the term switches (toggle, solo/unsolo, all on) and the keyboard shortcut table."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from app.core import model, term_switches
from app.core.model import Terms
from app.core.state import Lens
from app.core.term_switches import (
    ADDITIVE_TERMS,
    FACTOR_TERMS,
    SHORTCUTS,
    Key,
    TermSwitchState,
    active_solo,
    all_on,
    apply_shortcut,
    find_shortcut,
    shortcut_label,
    solo,
    toggle,
)

REPO = Path(__file__).resolve().parent.parent


def switches(terms: Terms) -> dict[str, bool]:
    return dataclasses.asdict(terms)


def only(name: str, **factors: bool) -> dict[str, bool]:
    return {**{t: t == name for t in ADDITIVE_TERMS}, "attenuation": True, "spot": True, **factors}


def test_names_match_the_model() -> None:
    assert ADDITIVE_TERMS + FACTOR_TERMS == model.TERM_NAMES == tuple(f.name for f in dataclasses.fields(Terms))


def test_toggle_flips_one_term_only() -> None:
    terms = Terms()
    toggle(terms, "diffuse")
    assert switches(terms) == {**switches(Terms()), "diffuse": False}
    toggle(terms, "spot")
    toggle(terms, "diffuse")
    assert switches(terms) == {**switches(Terms()), "spot": False}


def test_unknown_term_is_an_error() -> None:
    with pytest.raises(ValueError, match="unknown term"):
        toggle(Terms(), "shininess")
    with pytest.raises(ValueError, match="unknown term"):
        solo(Terms(), TermSwitchState(), "attenuation")  # a factor cannot be soloed


def test_solo_then_unsolo_restores_the_switches() -> None:
    terms = Terms(emission=False, ambient=False)  # a mixed state before the solo
    before = switches(terms)
    state = TermSwitchState()
    solo(terms, state, "specular")
    assert switches(terms) == only("specular")
    assert active_solo(terms, state) == "specular"
    solo(terms, state, "specular")
    assert switches(terms) == before
    assert active_solo(terms, state) is None


def test_solo_a_term_that_was_off_turns_it_on() -> None:
    terms = Terms(diffuse=False)
    state = TermSwitchState()
    solo(terms, state, "diffuse")
    assert switches(terms) == only("diffuse")


def test_solo_moves_from_one_term_to_another_and_restores_the_original() -> None:
    terms = Terms(global_ambient=False)
    before = switches(terms)
    state = TermSwitchState()
    solo(terms, state, "specular")
    solo(terms, state, "diffuse")
    assert switches(terms) == only("diffuse")
    assert active_solo(terms, state) == "diffuse"
    solo(terms, state, "diffuse")
    assert switches(terms) == before


def test_solo_leaves_the_factors_alone() -> None:
    terms = Terms(attenuation=False)
    state = TermSwitchState()
    solo(terms, state, "ambient")
    assert switches(terms) == only("ambient", attenuation=False)
    toggle(terms, "spot")  # a factor switched during the solo stays switched after it
    solo(terms, state, "ambient")
    assert switches(terms) == {**switches(Terms()), "attenuation": False, "spot": False}


def test_a_toggle_during_solo_ends_it() -> None:
    terms = Terms()
    state = TermSwitchState()
    solo(terms, state, "specular")
    toggle(terms, "diffuse")
    assert active_solo(terms, state) is None
    solo(terms, state, "specular")  # a fresh solo, not an unsolo
    assert switches(terms) == only("specular")
    solo(terms, state, "specular")
    assert switches(terms) == {**only("specular"), "diffuse": True}  # the state just before this solo


def test_all_on_switches_everything_on_and_forgets_the_solo() -> None:
    terms = Terms(attenuation=False, spot=False)
    state = TermSwitchState()
    solo(terms, state, "emission")
    all_on(terms, state)
    assert switches(terms) == switches(Terms())
    assert state.solo_term is None and state.saved == {}


def test_shortcut_table() -> None:
    table = {s.key.label: (s.action, s.term) for s in SHORTCUTS}
    assert table == {
        "1": ("toggle", "emission"), "2": ("toggle", "global_ambient"), "3": ("toggle", "ambient"),
        "4": ("toggle", "diffuse"), "5": ("toggle", "specular"), "6": ("toggle", "attenuation"),
        "7": ("toggle", "spot"),
        "Shift+1": ("solo", "emission"), "Shift+2": ("solo", "global_ambient"), "Shift+3": ("solo", "ambient"),
        "Shift+4": ("solo", "diffuse"), "Shift+5": ("solo", "specular"),
        "Shift+6": ("show", "attenuation"), "Shift+7": ("show", "spot"),
        "0": ("all_on", None),
    }
    assert len({s.key for s in SHORTCUTS}) == len(SHORTCUTS)
    assert Key("3", shift=True).label == "Shift+3"
    assert shortcut_label("solo", "specular") == "Shift+5"
    assert shortcut_label("toggle", "spot") == "7"
    assert shortcut_label("solo", "spot") == ""
    assert find_shortcut("8", shift=True) is None
    assert shortcut_label("show", "spot") == "Shift+7"
    assert find_shortcut("0", shift=False) == SHORTCUTS[-1]


def test_show_factor_toggles_the_view_and_a_solo_or_all_on_ends_it() -> None:
    from app.core.term_switches import show_factor

    terms = Terms()
    state, lens = TermSwitchState(), Lens()
    show_factor(lens, "spot")
    assert lens.factor_view == "spot" and terms == Terms()  # a view: the switches stay as they are
    show_factor(lens, "attenuation")
    assert lens.factor_view == "attenuation"
    show_factor(lens, "attenuation")
    assert lens.factor_view is None
    show_factor(lens, "spot")
    solo(terms, state, "diffuse", lens)
    assert lens.factor_view is None
    show_factor(lens, "spot")
    all_on(terms, state, lens)
    assert lens.factor_view is None
    with pytest.raises(ValueError):
        show_factor(lens, "diffuse")


def test_apply_shortcut_drives_the_switches() -> None:
    terms = Terms()
    state = TermSwitchState()

    def press(name: str, shift: bool = False) -> None:
        shortcut = find_shortcut(name, shift)
        assert shortcut is not None
        apply_shortcut(terms, state, Lens(), shortcut)

    press("6")
    assert terms.attenuation is False
    press("5", shift=True)
    assert switches(terms) == only("specular", attenuation=False)
    press("5", shift=True)
    assert switches(terms) == {**switches(Terms()), "attenuation": False}
    press("1")
    press("0")
    assert switches(terms) == switches(Terms())


def test_module_is_pure_by_its_docstring() -> None:
    assert "must not import" in (term_switches.__doc__ or "")


def test_the_caption_says_what_the_picture_leaves_out() -> None:
    from app.core.term_switches import caption

    terms, state = Terms(), TermSwitchState()
    assert caption(terms, state, None) == ""
    toggle(terms, "diffuse")
    toggle(terms, "spot")
    assert caption(terms, state, None) == "off: diffuse, spot"
    solo(terms, state, "specular")
    assert caption(terms, state, None) == "solo: specular; off: spot"  # the solo's others are not listed
    assert caption(terms, state, "attenuation") == "showing att_i alone"
