"""A preset folder as the browser lists it: a walk bounded in depth and count, and a cheap check that it changed.

Pure core: must not import moderngl, glfw or imgui_bundle. A folder with 100,000 files is walked once; after
that only its folders are stat'ed (a folder's mtime changes when a file in it is added, removed or renamed,
which is also how an atomic save lands), so nothing is re-read every few seconds.
"""

from __future__ import annotations

import os
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

from app.core.files import one_line
from app.core.i18n import _
from app.core.presets import CHALLENGES_FOLDER, is_preset_name

MAX_DEPTH = 4  # folder levels below a preset folder that are searched
MAX_PRESETS = 2000  # preset files listed per preset folder
MAX_FOLDERS = 4000  # folders visited per preset folder (stat-ing 4000 takes about 10 ms)
RACY_SECONDS = 2.0  # a folder modified this recently may change again within one tick of its clock


@dataclass
class FolderScan:
    """What one walk of a preset folder found.

    groups: sub-folder ('' for the top level, 'materials/gems' below it) → its presets, sorted by name;
    stamps: every folder visited → its st_mtime_ns (None if it could not be read), the tree's fingerprint.
    """

    folder: Path
    groups: dict[str, list[Path]] = field(default_factory=dict)
    stamps: dict[Path, int | None] = field(default_factory=dict)
    full: bool = False  # stopped at MAX_PRESETS presets or MAX_FOLDERS folders
    too_deep: bool = False  # it holds folders more than MAX_DEPTH levels down, which were not searched
    racy: bool = False  # a folder changed within RACY_SECONDS of the walk: look again next time

    @property
    def count(self) -> int:
        return sum(len(paths) for paths in self.groups.values())

    @property
    def note(self) -> str | None:
        """One line for the browser when the folder was cut short, else None."""
        if self.full:
            return one_line(_("Showing the first {count} presets of {folder} (the browser lists at most {presets} "
                              "presets in {folders} folders); split it into smaller folders").format(
                count=self.count, folder=self.folder, presets=MAX_PRESETS, folders=MAX_FOLDERS))
        if self.too_deep:
            return one_line(_("Folders more than {depth} levels down in {folder} are not searched; move their "
                              "presets up").format(depth=MAX_DEPTH, folder=self.folder))
        return None

    def changed(self) -> bool:
        """True if a file or folder may have been added, removed or renamed in the tree since the walk: one
        stat per folder visited, no listing."""
        return self.racy or any(_stamp(folder) != stamp for folder, stamp in self.stamps.items())


def scan(folder: Path) -> FolderScan:
    """Walk `folder` breadth-first in name order, at most MAX_DEPTH levels down, skipping dot-folders, folders
    named CHALLENGES_FOLDER (challenge sets) and symbolic links to folders (no loops), and listing regular .json
    files that are not JSON Schemas.

    A FIFO, a device or a broken link named *.json is left out without being opened. Stops after
    MAX_PRESETS presets or MAX_FOLDERS folders.
    """
    result = FolderScan(folder)
    started = time.time()
    queue: deque[tuple[Path, int]] = deque([(folder, 0)])
    while queue:
        if len(result.stamps) == MAX_FOLDERS:
            result.full = True
            break
        current, depth = queue.popleft()
        stamp = _stamp(current)  # before listing: a change during the listing shows up next time
        result.stamps[current] = stamp
        if stamp is not None and started - stamp / 1e9 < RACY_SECONDS:
            result.racy = True
        presets, folders = _list(current)
        if depth == MAX_DEPTH:
            result.too_deep = result.too_deep or bool(folders)
        else:
            queue.extend((sub, depth + 1) for sub in folders)
        room = MAX_PRESETS - result.count
        if len(presets) > room:
            presets, result.full = presets[:room], True
        if presets:
            relative = "" if current == folder else current.relative_to(folder).as_posix()
            result.groups[relative] = presets
        if result.full:
            break
    return result


def _stamp(folder: Path) -> int | None:
    try:
        return os.stat(folder).st_mtime_ns
    except OSError:
        return None


def _list(folder: Path) -> tuple[list[Path], list[Path]]:
    """The presets and the sub-folders to search in one folder, each sorted by name."""
    presets: list[Path] = []
    folders: list[Path] = []
    try:
        with os.scandir(folder) as entries:
            for entry in entries:
                try:
                    if entry.is_dir(follow_symlinks=False):
                        if not entry.name.startswith(".") and entry.name != CHALLENGES_FOLDER:
                            folders.append(Path(entry.path))
                    elif is_preset_name(entry.name) and entry.is_file():  # a stat only for a symbolic link
                        presets.append(Path(entry.path))
                except OSError:  # a symbolic link loop, or the entry vanished
                    continue
    except OSError:
        pass
    return sorted(presets), sorted(folders)
