"""Where the shipped shaders and presets live, in a source checkout and in an installed wheel.

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent.parent  # app/, the package (this file is app/core/resources.py)


def data_dir(name: str) -> Path:
    """The folder `shaders` or `presets`: inside the package when installed, else at the repo root."""
    for candidate in (_PACKAGE_DIR / "_data" / name, _PACKAGE_DIR.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"Lighting Lab's '{name}' folder is missing; reinstall the package")


def shaders_dir() -> Path:
    return data_dir("shaders")


def presets_dir() -> Path:
    return data_dir("presets")
