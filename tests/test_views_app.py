"""Tier 4, issue 11 in the real app under Xvfb (tests/app_driver.py's "figures" scenario): the split's divider
drag moves the boundary and renders nothing, the student's rule and the walk from textbook Phong to GL's picture,
Keep as A then an edit, the wipe, A from a broken file, the Decomposition view with a term off, the clamp overlay."""

from __future__ import annotations

import pytest

from tests.test_app import run_scenario

pytestmark = pytest.mark.window


def test_picture_modes_divider_compare_and_decomposition_in_the_app(tmp_path) -> None:
    outcome = run_scenario("figures", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 26
