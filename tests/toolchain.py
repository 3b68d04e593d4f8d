"""The C toolchain and X server of the tests that build and run real C programs (tests/test_export.py,
tests/test_gl_shapes.py): one rule for a missing piece, and one Xvfb starter. A helper module, not a test file."""

from __future__ import annotations

import os
import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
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
