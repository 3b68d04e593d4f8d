"""The C toolchain and X server of the tests that build and run real C programs (tests/test_export.py,
tests/test_gl_shapes.py, the import tests): one rule for a missing piece, one Xvfb starter, and the import tests'
sphere program. A helper module, not a test file."""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import NoReturn

import pytest

from tests.ffgl import REQUIRE_REFERENCE, reference_required


def toolchain_unavailable(reason: str) -> NoReturn:
    """A missing compiler, library or Xvfb: a failure where the reference is required (CI), else a skip."""
    if reference_required():
        pytest.fail(f"the C toolchain is required here ({REQUIRE_REFERENCE}=1) but unavailable: {reason}",
                    pytrace=False)
    pytest.skip(f"no C toolchain ({REQUIRE_REFERENCE}=1 would make this a failure): {reason}")


@contextmanager
def xvfb_display() -> Iterator[str]:
    """An Xvfb server (1280×800×24, no TCP) for the block: its DISPLAY, e.g. ":99". It picks a free display number
    itself (-displayfd) and is stopped at the end of the block. -noreset: as a desktop's server, it stays up when its
    last client leaves (without it, Xvfb resets then and refuses the next program that connects meanwhile)."""
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-noreset", "-screen", "0", "1280x800x24", "-nolisten",
                               "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(write)
    try:
        with os.fdopen(read) as pipe:
            number = pipe.readline().strip()
        if not number:
            server.kill()
            toolchain_unavailable(f"Xvfb did not start: {server.communicate(timeout=10)[1].decode()[-500:]}")
        yield f":{number}"
    finally:
        if server.poll() is None:
            server.terminate()
            server.wait(timeout=10)


# One lit glutSolidSphere, double-buffered: the importer's simplest real program.
SPHERE_C = r"""
#include <GL/glut.h>
static void display(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glutSolidSphere(1.0, 16, 16);
    glutSwapBuffers();
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("sphere");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45.0, 1.0, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
"""


def build_sphere_program(folder: Path) -> Path:
    """SPHERE_C compiled in `folder` (cc … -lglut -lGLU -lGL -lm); a skip, or a failure where the C toolchain is
    required, if cc, freeglut, apitrace or Xvfb is missing."""
    for tool in ("cc", "apitrace", "glretrace", "Xvfb"):
        if shutil.which(tool) is None:
            toolchain_unavailable(f"{tool} is not installed (Debian: apt install build-essential freeglut3-dev "
                                  "libglu1-mesa-dev apitrace xvfb)")
    source, program = folder / "sphere.c", folder / "sphere"
    source.write_text(SPHERE_C)
    built = subprocess.run(["cc", str(source), "-o", str(program), "-lglut", "-lGLU", "-lGL", "-lm"],
                           capture_output=True, text=True, timeout=120)
    if built.returncode != 0:
        toolchain_unavailable(f"the sphere program does not build: {built.stderr.strip()[-500:]}")
    return program
