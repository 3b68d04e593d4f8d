"""File > Import GL program… and Import trace…, run off the UI thread: the importer (app/gl_import.py) runs the
program and glretrace for 1–30 s, so it works in a thread of its own while the app stays interactive, and its
progress and outcome reach the LabState on the GUI thread, in `follow`.

UI layer (it imports no UI package, so tests drive it without a window). The host calls `follow(state)` each frame;
`wake` (glfw.post_empty_event in the app) brings a frame to the idle app when there is news.
"""

from __future__ import annotations

import contextlib
import shutil
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from app import gl_import
from app.core import actions
from app.core.files import one_line
from app.core.i18n import _
from app.core.state import ImportRequest, LabState


@dataclass
class _Outcome:
    result: gl_import.ImportResult | None = None
    error: str | None = None


class Importer:
    """At most one import at a time: the request the state holds, run in a thread."""

    def __init__(self, wake: Callable[[], None]) -> None:
        self.wake = wake
        self.thread: threading.Thread | None = None
        self.request: ImportRequest | None = None
        self.progress = ""  # the importer's latest words, written by its thread
        self.shown = ""  # the progress the status line shows
        self.outcome: _Outcome | None = None  # set by the thread as it ends

    @property
    def running(self) -> bool:
        return self.request is not None

    def follow(self, state: LabState) -> None:
        """Start the import the state asks for, show its progress, and apply its outcome once it has ended."""
        if self.request is None and state.import_request is not None:
            self._start(state)
        if self.request is None:
            return
        outcome = self.outcome
        if outcome is not None:
            self.thread = None
            request, self.request, self.outcome = self.request, None, None
            state.importing = None
            if outcome.result is not None:
                result = outcome.result
                actions.open_imported(state, result.preset, request.name, result.objects, result.not_carried)
            else:
                actions.import_failed(state, outcome.error or "")
            return
        progress = self.progress
        if progress != self.shown:
            self.shown = progress
            state.status = one_line(_("Importing {name}: {progress}").format(name=self.request.name,
                                                                               progress=progress))

    def _start(self, state: LabState) -> None:
        request, state.import_request = state.import_request, None
        assert request is not None
        self.request, self.progress, self.shown, self.outcome = request, "", "", None
        state.importing = request.name
        state.status = one_line(_("Importing {name}… (the app stays usable meanwhile)").format(name=request.name))
        home = state.document.home
        self.thread = threading.Thread(target=self._run, args=(request, home), name="lighting-lab import")
        self.thread.start()

    def _run(self, request: ImportRequest, home: Path) -> None:
        outcome = _Outcome()
        folder: Path | None = None
        try:
            folder = actions.new_import_folder(home, request.name)
            output = folder / f"{request.name}.json"
            if request.trace is not None:
                outcome.result = gl_import.import_trace(Path(request.trace), output, request.frame, self._said)
            else:
                outcome.result = gl_import.import_program(request.argv, output, request.frame, request.timeout_s,
                                                          self._said)
        except gl_import.GLImportError as error:
            outcome.error = str(error)
        except OSError as error:
            outcome.error = one_line(_("the imported files could not be written in {folder} ({reason}); set "
                                       "LIGHTING_LAB_HOME to a folder you can write").format(
                folder=folder or home / "imports", reason=error.strerror or error))
        except Exception as error:  # noqa: BLE001 — any failure of the importer is one line, never a dead thread
            outcome.error = one_line(f"the import failed ({type(error).__name__}: {error}); please report it")
        if outcome.result is None and folder is not None:
            with contextlib.suppress(OSError):
                shutil.rmtree(folder)  # the importer wrote nothing there; the folder goes too
        self.outcome = outcome
        self.wake()

    def _said(self, text: str) -> None:
        self.progress = text
        self.wake()
