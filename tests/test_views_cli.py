"""Tier 5: `lighting-lab render --view …` as a subprocess: what each view writes at --size (issue 11)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from app.core import presets
from app.core.state import Lens
from app.gpu.figures import Figures
from tests.conftest import PRESETS

pytestmark = pytest.mark.gl
LESSON = PRESETS / "lessons" / "05-specular-high-shininess.json"
OTHER = PRESETS / "lessons" / "04-specular-low-shininess.json"


def render(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", "render", *args], capture_output=True, text=True,
                          timeout=120)


def test_student_rule_alone_is_the_same_camera_pixel_for_pixel(tmp_path, renderer) -> None:
    out = tmp_path / "rule.png"
    assert render(str(LESSON), "-o", str(out), "--view", "student-rule", "--size", "160x120").returncode == 0
    written = np.asarray(Image.open(out).convert("RGB"))
    with Figures(renderer) as figures:
        expected = figures.student_rule(presets.load(LESSON), (160, 120), Lens(show_lights=False)).b
    assert written.shape == (120, 160, 3) and np.abs(written.astype(int) - expected).max() <= 1


@pytest.mark.parametrize("view", ["decomposition", "compare", "phong"])
def test_layouts_are_bigger_than_the_picture(tmp_path, view) -> None:
    out = tmp_path / "figure.png"
    extra = ["--against", str(OTHER)] if view == "compare" else ["--beside"] if view == "phong" else []
    result = render(str(LESSON), "-o", str(out), "--view", view, "--size", "120x90", *extra)
    assert result.returncode == 0, result.stderr
    width, height = Image.open(out).size
    assert width > 2 * 120 and height > 90


def test_compare_needs_against_and_only_compare_takes_it(tmp_path) -> None:
    out = tmp_path / "x.png"
    for args in (["--view", "compare"], ["--view", "clamp", "--against", str(OTHER)]):
        result = render(str(LESSON), "-o", str(out), *args)
        assert result.returncode == 2 and "--against" in result.stderr and len(result.stderr.splitlines()) == 1
    assert render(str(LESSON), "-o", str(out), "--view", "split", "--split", "1.5").returncode == 2
