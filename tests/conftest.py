"""Shared fixtures: a headless renderer on Mesa's EGL, and the repository's folders."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PRESETS = REPO / "presets"


@pytest.fixture(scope="module")
def renderer() -> Iterator[object]:
    """A Renderer on a fresh headless EGL context, one per test module (one live context at a time)."""
    from app.gpu.offscreen import headless_renderer

    with headless_renderer() as instance:
        yield instance
