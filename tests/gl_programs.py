"""The GL 1.x programs of tests/import_programs for tests/test_import.py: compiled once into a folder, run under an
Xvfb for the frame each draws itself, its processes found by path, and PPM/PNG pictures read as arrays. A helper
module, not a test file.

Each program, where LIGHTING_LAB_FRAME names a file, writes its finished frame there as a PPM and exits 0; without
it, it runs as any GLUT program does, until it is stopped. Needs cc, freeglut3-dev, libglu1-mesa-dev and xvfb;
missing, they fail the tests where LIGHTING_LAB_REQUIRE_REFERENCE=1 (CI), and skip them elsewhere.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from tests.conftest import REPO
from tests.toolchain import toolchain_unavailable

SOURCES = REPO / "tests" / "import_programs"
FRAME_VARIABLE = "LIGHTING_LAB_FRAME"
# The command a user types (cc prog.c -o prog -lglut -lGLU -lGL -lm), with warnings as errors
WARNINGS = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror"]
LIBRARIES = ["-lglut", "-lGLU", "-lGL", "-lm"]


def program_names() -> list[str]:
    """Every program's name (its .c file's stem), sorted."""
    return sorted(path.stem for path in SOURCES.glob("*.c"))


def compile_programs(folder: Path) -> dict[str, Path]:
    """Every program of tests/import_programs compiled into `folder` (in parallel): name → binary."""
    if shutil.which("cc") is None:
        toolchain_unavailable("cc is not installed (Debian: apt install build-essential)")
    if shutil.which("Xvfb") is None:
        toolchain_unavailable("Xvfb is not installed (Debian: apt install xvfb)")
    probe = subprocess.run(["cc", "-x", "c", "-", "-o", str(folder / "probe"), *LIBRARIES],
                           input="#include <GL/freeglut.h>\n#include <GL/glu.h>\nint main(void) { return 0; }\n",
                           capture_output=True, text=True, timeout=120)
    if probe.returncode != 0:
        toolchain_unavailable(f"cc cannot build against freeglut, GLU and GL: {probe.stderr.strip()[-300:]} "
                              "(Debian: apt install freeglut3-dev libglu1-mesa-dev)")

    def build(name: str) -> tuple[str, Path]:
        binary = folder / name
        built = subprocess.run(["cc", *WARNINGS, str(SOURCES / f"{name}.c"), "-o", str(binary), *LIBRARIES],
                               capture_output=True, text=True, timeout=300)
        assert built.returncode == 0, f"{name}.c does not compile:\n{built.stderr[-3000:]}"
        return name, binary

    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        return dict(pool.map(build, program_names()))


def display_environment(display: str) -> dict[str, str]:
    """This process's environment with DISPLAY set to `display`, and no Wayland, X authority or frame file."""
    env = {key: value for key, value in os.environ.items()
           if key not in ("WAYLAND_DISPLAY", "XAUTHORITY", FRAME_VARIABLE)}
    env["DISPLAY"] = display
    return env


def own_frame(binary: Path, display: str, out: Path) -> np.ndarray:
    """The frame the program draws itself, written to `out` (a PPM): (H, W, 3) uint8, top row first."""
    env = display_environment(display)
    env[FRAME_VARIABLE] = str(out)
    result = subprocess.run([str(binary)], env=env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, f"{binary.name} exits {result.returncode}: {result.stderr[-2000:]}"
    return read_picture(out)


def read_picture(path: Path) -> np.ndarray:
    """A PPM or PNG file as an (H, W, 3) uint8 array, top row first."""
    from PIL import Image

    with Image.open(path) as image:
        return np.array(image.convert("RGB"))


def processes_of(binary: Path, grace_s: float = 2.0) -> list[int]:
    """The ids of the processes still running `binary` (its path in their /proc/PID/cmdline) after waiting up
    to `grace_s` for them to end; [] where none is left."""
    wanted = os.fsencode(binary)
    deadline = time.monotonic() + grace_s
    while True:
        running = []
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit() or int(entry.name) == os.getpid():
                continue
            try:
                arguments = (entry / "cmdline").read_bytes().split(b"\0")
            except OSError:
                continue
            if wanted in arguments:
                running.append(int(entry.name))
        if not running or time.monotonic() >= deadline:
            return running
        time.sleep(0.1)
