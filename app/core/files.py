"""Atomic file writes (presets, the session, PNG images): a crash mid-write never leaves a half-written file.

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile

import numpy as np


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write `data` to a temporary file in the target's folder, fsync it, and rename it over `path`.

    A symlinked target stays a symlink (its destination is replaced) and an existing file keeps its
    permissions. On any error the temporary file is removed, the target is left as it was, and the
    error propagates (an OSError for disk and permission problems).
    """
    target = os.path.realpath(path)
    folder = os.path.dirname(target)
    try:
        mode = os.stat(target).st_mode & 0o777
    except OSError:
        mode = 0o644
    temporary_name = ""
    try:
        with tempfile.NamedTemporaryFile(
            "wb", dir=folder, prefix=f".{os.path.basename(target)}.", suffix=".tmp", delete=False
        ) as temporary:
            temporary_name = temporary.name
            temporary.write(data)
            temporary.flush()
            os.fsync(temporary.fileno())
        os.chmod(temporary_name, mode)
        os.replace(temporary_name, target)
    except BaseException:
        if temporary_name:
            with contextlib.suppress(OSError):
                os.unlink(temporary_name)
        raise
    _sync_folder(folder)


def _sync_folder(folder: str) -> None:
    """Make the rename itself durable where the OS allows it (POSIX); a failure here loses nothing."""
    try:
        descriptor = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        with contextlib.suppress(OSError):
            os.fsync(descriptor)
    finally:
        os.close(descriptor)


def write_png(pixels: np.ndarray, path: str | os.PathLike[str]) -> None:
    """Write an (H, W, 3) uint8 array as an RGB PNG, atomically."""
    from PIL import Image  # imported here: only screenshots and figures need it

    encoded = io.BytesIO()
    Image.fromarray(pixels, mode="RGB").save(encoded, format="PNG")
    atomic_write_bytes(path, encoded.getvalue())
