"""Where the shipped shaders and presets live, in a source checkout and in an installed wheel.

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

import re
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


_INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*$')


def shader_source(path: Path) -> str:
    """GLSL source with `#include "file"` lines replaced by the file, `#line` kept right after: what the
    renderer compiles (gpu/programs.load_shader_source) and what the web page's ES sources are made from.

    The included file is numbered as source string 1, so a compiler message "1:23" points at line 23
    of the include and "0:12" at line 12 of the main file.
    """
    lines = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        match = _INCLUDE.match(line)
        if match:
            included = (path.parent / match.group(1)).read_text(encoding="utf-8")
            lines += ["#line 1 1", included, f"#line {number + 1} 0"]
        else:
            lines.append(line)
    return "\n".join(lines) + "\n"

