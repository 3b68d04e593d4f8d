"""Files: atomic writes (presets, the session, PNG images), so a crash mid-write never leaves a half-written
file; reads that refuse what is not a regular file (a FIFO, a device, a folder) before they could block; new
file names that never overwrite; one-line messages.

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

import contextlib
import errno
import io
import os
import stat
import tempfile
import unicodedata
from pathlib import Path
from typing import TYPE_CHECKING

from app.core.i18n import N_, _

if TYPE_CHECKING:
    import numpy as np

_KINDS = (  # (test, what it is in a message); anything else that is not a regular file is "a special file"
    (stat.S_ISDIR, N_("a folder")),
    (stat.S_ISFIFO, N_("a named pipe (FIFO)")),
    (stat.S_ISSOCK, N_("a socket")),
    (stat.S_ISCHR, N_("a character device")),
    (stat.S_ISBLK, N_("a block device")),
)
_NON_BLOCKING = getattr(os, "O_NONBLOCK", 0)  # POSIX; on Windows a FIFO cannot be opened this way at all
_MAX_NEW_NAMES = 10_000  # stem-2 … stem-10000, then give up (a folder that full is a mistake)


class NotARegularFile(OSError):
    """The path leads to a folder, a named pipe, a socket or a device: nothing to read as a file, nor to replace.

    kind: what it is, for a message ("a named pipe (FIFO)").
    """

    def __init__(self, path: str | os.PathLike[str], kind: str) -> None:
        super().__init__(errno.EINVAL, _("{kind}, not a regular file").format(kind=kind), os.fsdecode(path))
        self.kind = kind


class FileTooLarge(OSError):
    """The file holds more bytes than the reader accepts. size: its size in bytes, as far as it was read."""

    def __init__(self, path: str | os.PathLike[str], size: int) -> None:
        super().__init__(errno.EFBIG, _("{size} bytes, more than expected").format(size=size), os.fsdecode(path))
        self.size = size


def kind_of(mode: int) -> str | None:
    """What a stat mode names, for a message ("a folder", "a named pipe (FIFO)"…); None for a regular file."""
    if stat.S_ISREG(mode):
        return None
    return _(next((kind for test, kind in _KINDS if test(mode)), N_("a special file")))  # in the current language


def is_symlink_loop(error: OSError) -> bool:
    """True if the error is the OS's "too many levels of symbolic links" (a link that leads back to itself)."""
    return error.errno == errno.ELOOP


def read_regular_file(path: str | os.PathLike[str], limit: int) -> bytes:
    """The bytes of the regular file at `path` (symbolic links followed), never blocking on what is not one.

    Raises NotARegularFile for a folder, FIFO, socket or device, checked before it is opened (opening a
    device can have effects) and again on the open descriptor, which is opened non-blocking: a FIFO
    swapped in between is refused, not waited on. Raises FileTooLarge past `limit` bytes, before reading
    when the size says so; any other OSError (missing, permission, a symbolic link loop) propagates.
    """
    _check_regular(path, os.stat(path), limit)
    descriptor = os.open(path, os.O_RDONLY | _NON_BLOCKING | getattr(os, "O_BINARY", 0))
    with open(descriptor, "rb") as file:
        _check_regular(path, os.fstat(descriptor), limit)
        data = file.read(limit + 1)
    if len(data) > limit:
        raise FileTooLarge(path, len(data))
    return data


def _check_regular(path: str | os.PathLike[str], status: os.stat_result, limit: int) -> None:
    kind = kind_of(status.st_mode)
    if kind is not None:
        raise NotARegularFile(path, kind)
    if status.st_size > limit:
        raise FileTooLarge(path, status.st_size)


def new_file(folder: str | os.PathLike[str], stem: str, suffix: str) -> Path:
    """Create an empty file `folder/stem+suffix` that did not exist, else `stem-2+suffix`, `stem-3`…, and return
    its path: created exclusively, so two callers in the same second (two F12 presses) never get one name.

    The caller writes the file (atomic_write_bytes replaces the empty one) or removes it. Raises OSError.
    """
    for number in range(1, _MAX_NEW_NAMES + 1):
        path = Path(folder, f"{stem}{suffix}" if number == 1 else f"{stem}-{number}{suffix}")
        try:
            os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644))
        except FileExistsError:
            continue
        return path
    raise FileExistsError(errno.EEXIST, _("{first} to {last} all exist").format(
        first=f"{stem}{suffix}", last=f"{stem}-{_MAX_NEW_NAMES}{suffix}"), os.fsdecode(folder))


def atomic_write_bytes(path: str | os.PathLike[str], data: bytes) -> None:
    """Write `data` to a temporary file in the target's folder, fsync it, and rename it over `path`.

    A symlinked target stays a symlink (its destination is replaced) and an existing file keeps its
    permissions. A target that is not a regular file (a FIFO, a device, a folder) is never replaced:
    NotARegularFile; nor is a symbolic link loop (OSError ELOOP). On any error the temporary file is
    removed, the target is left as it was, and the error propagates (an OSError for disk and permission
    problems).
    """
    target = os.path.realpath(path)
    folder = os.path.dirname(target)
    try:
        status = os.stat(target)
    except FileNotFoundError:
        mode = 0o644
    else:
        kind = kind_of(status.st_mode)
        if kind is not None:
            raise NotARegularFile(path, kind)
        mode = status.st_mode & 0o777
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
    atomic_write_bytes(path, _png(pixels))


def write_new_png(pixels: np.ndarray, folder: str | os.PathLike[str], stem: str) -> Path:
    """Write an (H, W, 3) uint8 array as a new RGB PNG `folder/stem.png` (or stem-2.png, stem-3.png … if that
    exists: never over another file) and return its path. Raises OSError, leaving no file behind."""
    data = _png(pixels)
    path = new_file(folder, stem, ".png")
    try:
        atomic_write_bytes(path, data)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(path)
        raise
    return path


def png_bytes(pixels: np.ndarray) -> bytes:
    """An (H, W, 3) uint8 array as the bytes of an RGB PNG file (a web page inlines them)."""
    return _png(pixels)


def _png(pixels: np.ndarray) -> bytes:
    from PIL import Image  # imported here: only screenshots and figures need it

    encoded = io.BytesIO()
    Image.fromarray(pixels, mode="RGB").save(encoded, format="PNG")
    return encoded.getvalue()


_LINE_BREAKS = frozenset("\n\r\v\f\x1c\x1d\x1e\x85\u2028\u2029")


def one_line(text: str) -> str:
    """Escape line breaks, control characters and lone surrogates (a file name may hold any of them): a
    message is always one printable line. "a\\nb.json" for a name with a newline."""
    return "".join(
        ch.encode("unicode_escape").decode("ascii")
        if ch in _LINE_BREAKS or unicodedata.category(ch) in ("Cc", "Cs") else ch
        for ch in text
    )
