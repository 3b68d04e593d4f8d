"""Tier 4, issue 11 in the real app under Xvfb (tests/app_driver.py's "figures" scenario): the split's divider
drag moves the boundary and renders nothing, the student's rule and the walk from textbook Phong to GL's picture,
Keep as A then an edit, the wipe, A from a broken file, the Decomposition view with a term off, the clamp overlay;
and issue 21's Decomposition view on lesson 14 (the "decomposition" scenario)."""

from __future__ import annotations

import pytest

from tests.test_app import run_scenario

pytestmark = pytest.mark.window


def test_picture_modes_divider_compare_and_decomposition_in_the_app(tmp_path) -> None:
    outcome = run_scenario("figures", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 26


def test_decomposition_with_separate_specular_sums_and_clamps_apart_and_cuts_nothing(tmp_path) -> None:
    """Issue 21: lesson 14 in the Decomposition view: c_pri and c_sec summed and clamped apart, their colour sum the
    picture; the specular term not drawn as negative; every formula, caption and legend whole and clear of the rest
    at 1280×720 and 1600×900 at UI scales 1, 1.5 and 2; the single-colour mode as before."""
    outcome = run_scenario("decomposition", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 32
