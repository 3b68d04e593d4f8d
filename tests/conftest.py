"""Shared fixtures: a headless renderer on Mesa's EGL, and the repository's folders."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import settings

# CI runs the property tests on the same examples every time (a red CI must mean a change here, not a
# new random draw); elsewhere Hypothesis keeps exploring, and what it finds goes into its database.
settings.register_profile("ci", derandomize=True, database=None)
if os.environ.get("CI"):
    settings.load_profile("ci")

REPO = Path(__file__).resolve().parent.parent
PRESETS = REPO / "presets"


@pytest.fixture(scope="module")
def renderer() -> Iterator[object]:
    """A Renderer on a fresh headless EGL context, one per test module (one live context at a time)."""
    from app.gpu.offscreen import headless_renderer

    with headless_renderer() as instance:
        yield instance


def pasted_text(length: int = 500_000) -> str:
    """`length` characters without a space, as a pasted base64 image or URL brings into a preset's notes; it
    ends in "END", so a test can tell that the end was shown."""
    head = "data:image/png;base64,"
    return head + ("iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJ+/" * (length // 40))[:length - len(head) - 3] + "END"


def hostile_preset(path: Path, **fields: str) -> Path:
    """The lesson 03 preset written to `path` with its text fields replaced (notes=pasted_text(), …)."""
    import json

    data = json.loads((PRESETS / "lessons" / "03-lambert-diffuse.json").read_text(encoding="utf-8"))
    data.update(fields)
    path.write_text(json.dumps(data), encoding="utf-8")
    return path
