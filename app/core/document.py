"""The open scene as a document: its file, unsaved changes, undo/redo, and the autosaved session.

Pure core: must not import moderngl, glfw or imgui_bundle. Loading never half-applies: a preset that
fails to load leaves the current scene exactly as it was. The session record (the scene, its file and
that file's fingerprint) is one file written at once, so no crash pairs a scene with the wrong file.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import re
import stat
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from app.core import presets
from app.core.files import (
    FileTooLarge,
    NotARegularFile,
    atomic_write_bytes,
    is_symlink_loop,
    kind_of,
    new_file,
    one_line,
    read_regular_file,
)
from app.core.i18n import LANGUAGES, N_, _, lesson_text
from app.core.model import MESH_FILE, OBJECTS, Scene, check_range, opengl_defaults

MAX_UNDO = 200
MAX_SLUG = 64  # characters of a name made into a file name
MAX_RECENT = 10
UI_SCALE_RANGE = (0.5, 4.0)  # settings.json's ui_scale; the View > UI scale menu offers steps inside it
AUTOSAVE_RETRY_S = 5.0  # while the autosave fails, commit_edit tries again this often


def home_dir() -> Path:
    """Where Lighting Lab keeps the session and settings: $LIGHTING_LAB_HOME, else the platform's
    per-user configuration folder."""
    override = os.environ.get("LIGHTING_LAB_HOME")
    if override:
        return Path(override)
    if sys.platform == "win32":
        return Path(os.environ.get("APPDATA", Path.home())) / "Lighting Lab"
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Application Support" / "Lighting Lab"
    return Path(os.environ.get("XDG_CONFIG_HOME", Path.home() / ".config")) / "lighting-lab"


@dataclass(frozen=True)
class Step:
    """One entry of the history: a scene, and which document it belongs to (a number; opening a preset
    starts a new one, so undo can step back across the open to the scene and file before it)."""

    scene: Scene
    document: int


@dataclass(frozen=True)
class Origin:
    """Where a document's scene came from: its file (or none), as last loaded or saved there, and whether it
    is an untitled copy of a shipped lesson."""

    path: Path | None
    fingerprint: str | None
    saved_scene: Scene
    lesson: bool


@dataclass
class History:
    """Undo/redo of whole-scene snapshots. `commit` records the scene after an edit is finished."""

    undo_stack: list[Step] = field(default_factory=list)
    redo_stack: list[Step] = field(default_factory=list)
    current: Step = field(default_factory=lambda: Step(Scene(), 0))

    def reset(self, scene: Scene, document: int = 0) -> None:
        self.undo_stack.clear()
        self.redo_stack.clear()
        self.current = Step(scene.copy(), document)

    def commit(self, scene: Scene, document: int | None = None) -> bool:
        """Record `scene` as a new step if it differs from the last one, or belongs to another document
        (the default: the current one). Returns True if it did."""
        document = self.current.document if document is None else document
        if scene == self.current.scene and document == self.current.document:
            return False
        self.undo_stack.append(self.current)
        del self.undo_stack[:-MAX_UNDO]
        self.redo_stack.clear()
        self.current = Step(scene.copy(), document)
        return True

    def undo(self) -> Step | None:
        if not self.undo_stack:
            return None
        self.redo_stack.append(self.current)
        self.current = self.undo_stack.pop()
        return self.current

    def redo(self) -> Step | None:
        if not self.redo_stack:
            return None
        self.undo_stack.append(self.current)
        self.current = self.redo_stack.pop()
        return self.current

    def documents(self) -> set[int]:
        """The documents the history still holds steps of."""
        return {step.document for step in (*self.undo_stack, self.current, *self.redo_stack)}


@dataclass
class Settings:
    """What the app remembers between runs besides the scene."""

    recent_files: list[str] = field(default_factory=list)
    ui_scale: float = 1.0
    high_contrast: bool = False
    preset_folders: list[str] = field(default_factory=list)
    language: str | None = None  # "en", "ko" as chosen in View > Language; None: the system locale's
    touch_controls: bool = False  # View > Touch controls: buttons over the 3D view, targets a finger can hit

    def add_recent(self, path: Path) -> None:
        text = str(path.resolve())
        self.recent_files = [text] + [p for p in self.recent_files if p != text]
        del self.recent_files[MAX_RECENT:]


class Document:
    """The one scene being edited. The panel edits `scene` in place; call `commit_edit` once an edit
    is finished (e.g. when no widget is active) so it becomes one undo step and is autosaved."""

    def __init__(self, home: Path | None = None) -> None:
        self.home = home or home_dir()
        self.scene = opengl_defaults()
        self.path: Path | None = None  # the preset file the scene came from or was saved to
        self.saved_scene = self.scene.copy()  # the scene as it is on disk at `path`
        self.fingerprint: str | None = None  # "sha256:…" of the bytes at `path` as last loaded or saved here
        self.lesson = False  # the scene is an untitled copy of a shipped lesson (open_shipped)
        self.history = History()
        self._origins: dict[int, Origin] = {}  # the documents left by an open, that undo can step back to
        self._document = 0  # the number of the current one in the history
        self.history.reset(self.scene)
        self.settings = Settings()
        self.notes: list[str] = []  # one line per session or settings file that restore_session had to repair
        self.autosave_error: str | None = None  # one line while the autosave fails; None once it works again
        self._written: dict[Path, bytes] = {}  # what the last autosave put in each file (unchanged: not rewritten)
        self._held: set[Path] = set()  # files found unusable that could not be moved aside: never overwritten
        self._retry_at = 0.0  # time.monotonic() after which a failed autosave is tried again
        self._repair = False  # restore_session found something to rewrite in the current format
        self.unwritable_home: str | None = None  # why nothing can be saved in `home` (check_home); None: it can

    # ---- state ----

    @property
    def dirty(self) -> bool:
        """True if the scene differs from its file (or from the defaults, for a scene never saved)."""
        return self.scene != self.saved_scene

    @property
    def only_view_changed(self) -> bool:
        """True if the scene differs from its file only in the camera and the view (the app's shape and
        tessellation, the shading): what orbiting, zooming and the toolbar change, not the lighting. A GLUT, GLU
        or mesh file shape is the scene's own, as a program's call is."""
        scene, saved = self.scene.copy(), self.saved_scene
        scene.camera, scene.view = saved.camera, saved.view
        if len(scene.objects) == len(saved.objects):
            for item, before in zip(scene.objects, saved.objects, strict=True):
                if item.shape.kind in OBJECTS and before.shape.kind in OBJECTS:
                    item.shape = before.shape
        return scene == saved

    @property
    def replaces_work(self) -> bool:
        """True if replacing the scene (opening another preset) should ask first: the scene has changes
        beyond the camera and the view, in the teacher's own file or in an untitled scene of their own.
        Either way the scene before an open stays one undo away; a lesson's copy can be opened again."""
        return self.dirty and not self.lesson and not self.only_view_changed

    @property
    def name(self) -> str:
        """The scene's file name, else its preset name (a lesson's translated), else "untitled"."""
        return self.path.name if self.path else (lesson_text(self.scene.name) if self.scene.name else _("untitled"))

    @property
    def suggested_file_name(self) -> str:
        """What Save As offers: the scene's file name, else its name as a file name ("5 · Highlight size:
        shininess 100" → "5-highlight-size-shininess-100.json"), else "scene.json"."""
        if self.path is not None:
            return self.path.name
        slug = re.sub(r"[\W_]+", "-", lesson_text(self.scene.name).casefold()).strip("-")[:MAX_SLUG]
        return f"{slug.rstrip('-') or 'scene'}.json"

    @property
    def number(self) -> int:
        """Which document of the history is shown: opening a preset starts a new one, undo across the open
        goes back to the one before (state.Surface keeps it, so pins stay with their scene)."""
        return self._document

    @property
    def title(self) -> str:
        return f"{self.name}{' *' if self.dirty else ''} — Lighting Lab"

    # ---- editing ----

    def commit_edit(self) -> bool:
        """Make the current scene an undo step if it changed; autosave the session if so. While the autosave
        fails, this also tries it again every AUTOSAVE_RETRY_S seconds (the host calls it every frame)."""
        if self.history.commit(self.scene):
            self.save_session()
            return True
        if self.autosave_error is not None and time.monotonic() >= self._retry_at:
            self.save_session()
        return False

    def replace_scene(self, scene: Scene) -> None:
        """Replace the whole scene as one undoable step (reset to defaults, a preset's material…)."""
        self.scene = scene.copy()
        self.commit_edit()

    def undo(self) -> bool:
        return self._step_to(self.history.undo())

    def redo(self) -> bool:
        return self._step_to(self.history.redo())

    def _step_to(self, step: Step | None) -> bool:
        """Show a scene from the history (None: there was no step to take), with its file if the step
        crosses an open."""
        if step is None:
            return False
        if step.document != self._document:
            self._origins[self._document] = self._origin()
            self._restore_origin(self._origins.pop(step.document))
            self._document = step.document
        self.scene = step.scene.copy()
        self.save_session()
        return True

    def _origin(self) -> Origin:
        return Origin(self.path, self.fingerprint, self.saved_scene.copy(), self.lesson)

    def _restore_origin(self, origin: Origin) -> None:
        self.path, self.fingerprint, self.lesson = origin.path, origin.fingerprint, origin.lesson
        self.saved_scene = origin.saved_scene.copy()

    # ---- files ----

    def open(self, path: str | os.PathLike[str]) -> None:
        """Load a preset as the new document. Raises presets.PresetError and changes nothing on failure."""
        fingerprint = _fingerprint_of(Path(path))  # before loading: if the file changes meanwhile, Save asks
        scene = presets.load(path)
        target = Path(path).resolve()  # after loading, which refuses a symbolic link loop in one line
        self._adopt(scene, target, fingerprint, lesson=False)
        self.settings.add_recent(target)
        self.save_session()

    def open_shipped(self, path: Path) -> None:
        """Open a shipped preset as an untitled copy, so Save never writes into the installed package."""
        self._adopt(presets.load(path), None, None, lesson=True)
        self.save_session()

    def open_untitled(self, path: str | os.PathLike[str]) -> None:
        """Load a preset as a new untitled scene of the user's own (an import's, kept in the home folder): Save asks
        where to save it, and the unsaved-changes question guards what is built on it. Its mesh files resolve from
        the preset's folder (scene.folder) until it is saved elsewhere. Raises presets.PresetError, changing
        nothing."""
        self._adopt(presets.load(path), None, None, lesson=False)
        self.save_session()

    def _adopt(self, scene: Scene, path: Path | None, fingerprint: str | None, lesson: bool) -> None:
        """Make a freshly loaded scene the document, with nothing unsaved; one undo step brings back the
        scene before it, as it was, with its file."""
        self.history.commit(self.scene)  # the last edit, if it was not committed yet
        self._origins[self._document] = self._origin()
        self._document = max(self.history.documents() | set(self._origins)) + 1
        self.scene = scene
        self.path, self.fingerprint, self.lesson = path, fingerprint, lesson
        self.saved_scene = scene.copy()
        self.history.commit(scene, self._document)
        kept = self.history.documents()
        self._origins = {number: origin for number, origin in self._origins.items() if number in kept}

    def save(self, path: str | os.PathLike[str] | None = None) -> None:
        """Save to `path` (or the current file). Raises presets.PresetError; the old file stays intact.

        Writes whatever is there: ask `save_question` first, as actions.save does."""
        target = Path(path) if path is not None else self.path
        if target is None:
            raise presets.PresetError("<scene>", "", "the scene has no file yet; use Save As")
        brought = bring_mesh_files(self.scene, target)
        try:
            presets.save(self.scene, target)
        except BaseException:
            brought.undo()
            raise
        self.path = target.resolve()
        self.scene.folder = str(self.path.parent)  # where its mesh files' paths start from now on
        self.lesson = False
        self.fingerprint = _fingerprint(_preset_bytes(self.scene, target))  # what was written, not re-read
        self.saved_scene = self.scene.copy()
        self.settings.add_recent(self.path)
        self.save_session()

    def save_question(self, path: str | os.PathLike[str]) -> str | None:
        """What to ask, in one line, before saving onto `path`; None when nothing of anyone's would be lost.

        It asks when the file is read-only (its mode bits say so, or this user may not write it), or when it
        is the scene's own file and changed on disk since it was opened or last saved here (another program
        or another Lighting Lab wrote it, or the session's fingerprint is unknown).
        """
        target = Path(path)
        read_only, changed = _read_only(target), self._changed_on_disk(target)
        if read_only and changed:
            text = _("{name} is read-only (it stays read-only) and changed on disk since it was opened or last "
                     "saved here. Overwrite it with this scene?")
        elif read_only:
            text = _("{name} is read-only (it stays read-only). Overwrite it with this scene?")
        elif changed:
            text = _("{name} changed on disk since it was opened or last saved here. Overwrite it with this scene?")
        else:
            return None
        return one_line(text.format(name=target.name))

    def _changed_on_disk(self, target: Path) -> bool:
        try:
            if self.path is None or target.resolve() != self.path:
                return False
            data = read_regular_file(target, presets.MAX_PRESET_BYTES)
        except FileNotFoundError:
            return False  # gone: saving writes it again and replaces nothing
        except (OSError, RuntimeError):
            return True  # it cannot be checked (unreadable, a folder, a link loop): ask
        if _fingerprint(data) == self.fingerprint:
            return False
        try:
            return data != _preset_bytes(self.scene, target)  # equal: it already holds what Save would write
        except presets.PresetError:
            return True

    def reset_to_defaults(self) -> None:
        """GL's initial state as a new untitled scene of the user's own (not a lesson's copy, not the file it
        came from), so the unsaved-changes question guards what is built on it; one undo step brings back the
        scene before, with its file."""
        self._adopt(opengl_defaults(), None, None, lesson=False)
        self.save_session()

    # ---- session: the scene and settings survive closing and crashes ----

    @property
    def session_file(self) -> Path:
        return self.home / "session.json"

    @property
    def settings_file(self) -> Path:
        return self.home / "settings.json"

    def check_home(self) -> str | None:
        """Whether the session and settings can be saved: the home folder is made if missing, and a file is
        written in it and removed. Returns None if they can, else one line saying why not and what to do, kept
        in `unwritable_home`; the app then runs with nothing saved (a read-only home of a locked lab or kiosk
        account, a home that does not exist) and save_session neither writes nor retries."""
        try:
            self.home.mkdir(parents=True, exist_ok=True)
            with tempfile.NamedTemporaryFile(dir=self.home, prefix=".write-test-"):
                pass
        except OSError as error:
            self.unwritable_home = one_line(_(
                "Nothing will be saved this session: {folder} cannot be written ({reason}); to keep sessions, "
                "set LIGHTING_LAB_HOME to a folder you can write").format(
                folder=self.home, reason=error.strerror or error))
        else:
            self.unwritable_home = None
        return self.unwritable_home

    def save_session(self) -> bool:
        """Autosave the session record (scene, file, fingerprint) and the settings: each file in one atomic
        write, and only when its content changed. The user's preset files are never touched.

        Returns True when both are on disk. A failure is not fatal: `autosave_error` says so in one line
        until an autosave succeeds, and commit_edit tries again every AUTOSAVE_RETRY_S seconds. Where
        check_home found that nothing can be written, nothing is tried (it said so once) and this is False.
        """
        if self.unwritable_home is not None:
            return False
        try:
            writes = ((self.session_file, self._session_bytes()), (self.settings_file, self._settings_bytes()))
        except presets.PresetError as error:
            return self._autosaved([_("nothing saved: the scene holds an illegal value ({error})")
                                    .format(error=error)])
        failures = []
        for (file, data), what in zip(writes, (_("the scene is not saved"), _("the settings are not saved")),
                                      strict=True):
            if file in self._held:
                failures.append(_("{what}: {name} was left as found, since it could not be moved aside; move it "
                                  "away and restart").format(what=what, name=file.name))
                continue
            if self._written.get(file) == data:
                continue
            try:
                self.home.mkdir(parents=True, exist_ok=True)
                atomic_write_bytes(file, data)
            except OSError as error:
                failures.append(_("{what}: {name} could not be written in {folder} ({reason})").format(
                    what=what, name=file.name, folder=self.home, reason=error.strerror or error))
            else:
                self._written[file] = data
        return self._autosaved(failures)

    def _autosaved(self, failures: list[str]) -> bool:
        if not failures:
            self.autosave_error = None
            return True
        self.autosave_error = one_line(_("Autosave failed, {failures} (retrying every {seconds} s)").format(
            failures="; ".join(failures), seconds=f"{AUTOSAVE_RETRY_S:g}"))
        self._retry_at = time.monotonic() + AUTOSAVE_RETRY_S
        return False

    def _session_bytes(self) -> bytes:
        record = {
            "format": SESSION_FORMAT,
            "version": RECORD_VERSION,
            "path": str(self.path) if self.path else None,
            "fingerprint": self.fingerprint,
            "saved_scene": _preset_json(self.saved_scene),
            "scene": _preset_json(self.scene),
            "lesson": self.lesson,
        }
        if self.path is None and self.scene.folder:
            # An untitled scene's mesh files (an import's, a mesh added to it) resolve from its folder, which no
            # preset file gives it at the next start.
            record["folder"] = os.path.abspath(self.scene.folder)
        return (json.dumps(record, indent=2) + "\n").encode("ascii")

    def _settings_bytes(self) -> bytes:
        settings = self.settings
        record = {
            "format": SETTINGS_FORMAT,
            "version": RECORD_VERSION,
            "ui_scale": settings.ui_scale,
            "high_contrast": settings.high_contrast,
            "touch_controls": settings.touch_controls,
            "recent_files": settings.recent_files,
            "preset_folders": settings.preset_folders,
        }
        if settings.language is not None:  # absent: follow the system locale (files from before it load too)
            record["language"] = settings.language
        return (json.dumps(record, indent=2) + "\n").encode("ascii")

    def saved_language(self) -> str | None:
        """settings.json's "language" as View > Language saved it, read before restore_session so that the
        notes it writes are in that language; None if there is none, or the file cannot be read (then
        restore_session says why)."""
        try:
            found = _read_record(self.settings_file, MAX_SETTINGS_BYTES)
        except _Unusable:
            return None
        language = None if found is None else found[1].get("language")
        return language if isinstance(language, str) and language in LANGUAGES else None

    def restore_session(self) -> str | None:
        """Restore the last session's scene, its file and the settings, from whatever the home folder holds.

        A bad settings field takes its default and the other fields are kept; a bad field of the session
        record leaves the scene untitled (or, for the scene itself, GL's defaults). Such a file is kept
        beside as NAME.bad and rewritten. A file that cannot be read at all, or one from a newer Lighting
        Lab, is moved aside (NAME.bad, NAME.newer) and never overwritten. `notes` gets one line per file;
        returns them as one line, or None if everything was restored.
        """
        self.notes = []
        self._repair = False
        legacy = self._restore_settings()
        self._restore_scene(legacy)
        self.history.reset(self.scene)
        if self._repair:
            self.save_session()
        return " · ".join(self.notes) or None

    def _restore_settings(self) -> dict[str, object] | None:
        """Read settings.json. Returns it if it is in the format from before the session record (it paired
        the scene with its file: "path" and "saved_scene"), for _restore_scene to migrate."""
        file = self.settings_file
        try:
            found = _read_record(file, MAX_SETTINGS_BYTES)
            if found is None:
                return None
            data, record = found
            legacy = "format" not in record and "version" not in record
            if not legacy:
                _check_format(record, SETTINGS_FORMAT, N_("a Lighting Lab settings file"))
        except _Unusable as problem:
            self._set_aside(file, problem, N_("using the default settings"))
            return None
        fields = _Fields(file.name, record, _SETTINGS_KEYS + (_LEGACY_KEYS if legacy else ()))
        self.settings = Settings(
            recent_files=fields.paths("recent_files", MAX_RECENT),
            ui_scale=fields.number("ui_scale", 1.0, _check_ui_scale, N_("reset to 1")),
            high_contrast=fields.boolean("high_contrast", False, N_("reset to false")),
            preset_folders=fields.paths("preset_folders", None),
            language=fields.choice("language", tuple(LANGUAGES), N_("the system's language is used")),
            touch_controls=fields.boolean("touch_controls", False, N_("reset to false")),
        )
        if fields.problems:
            self._keep_beside(file, data, fields.problems)
        self._repair = self._repair or legacy
        return record if legacy else None

    def _restore_scene(self, legacy: dict[str, object] | None) -> None:
        """Read session.json: the scene paired with its file (path, fingerprint, the scene as saved there)."""
        file = self.session_file
        try:
            found = _read_record(file, MAX_SESSION_BYTES)
            if found is None:
                return
            data, record = found
            if record.get("format") == presets.FORMAT:
                self._migrate(_read_scene(file.name, record), legacy)
                return
            _check_format(record, SESSION_FORMAT, N_("a Lighting Lab session"))
        except _Unusable as problem:
            self._set_aside(file, problem, N_("starting with GL's defaults"))
            return
        fields = _Fields(file.name, record, (*_SESSION_KEYS, "lesson", "folder"), required=_SESSION_KEYS)
        scene = fields.scene("scene", N_("the scene starts from GL's defaults"))
        problems = len(fields.problems)
        path = fields.path("path", _UNTITLED)
        fingerprint = fields.fingerprint("fingerprint", _UNTITLED)
        saved_scene = fields.scene("saved_scene", _UNTITLED)
        if scene is not None:
            paired = len(fields.problems) == problems and saved_scene is not None
            if paired and path is not None:
                scene.folder = saved_scene.folder = str(Path(path).parent)  # type: ignore[union-attr]
            self.scene = scene
            self.path = Path(path) if paired and path is not None else None
            self.fingerprint = fingerprint if self.path is not None else None
            self.saved_scene = saved_scene if paired and saved_scene is not None else opengl_defaults()
            self.lesson = self.path is None and fields.boolean("lesson", False, N_("reset to false"))
            folder = record.get("folder")
            if self.path is None and isinstance(folder, str) and _path_problem(folder) is None:
                scene.folder = folder  # where an untitled scene's mesh files are (an import's folder)
        if fields.problems:
            self._keep_beside(file, data, fields.problems)

    def _migrate(self, scene: Scene, legacy: dict[str, object] | None) -> None:
        """The session from before the session record: the scene alone in session.json, its file named in
        settings.json. The two were written apart, so the file is kept only if it still holds the scene
        as saved (else the scene stays, untitled)."""
        self.scene = scene
        self.saved_scene = opengl_defaults()
        self._repair = True
        path = legacy.get("path") if legacy is not None else None
        if legacy is None or not isinstance(path, str) or _path_problem(path) is not None:
            return
        fingerprint = _fingerprint_of(Path(path))
        try:
            saved_scene = _read_scene(self.settings_file.name, legacy.get("saved_scene"))
            confirmed = fingerprint is not None and presets.load(path) == saved_scene
        except (_Unusable, presets.PresetError):
            confirmed = False
        if confirmed:
            self.path, self.fingerprint, self.saved_scene = Path(path), fingerprint, saved_scene
        else:
            self.notes.append(one_line(_("{session}: the last scene is kept, untitled: {file} no longer holds it "
                                         "as saved (use Save As)").format(session=self.session_file.name,
                                                                          file=Path(path).name)))

    def _keep_beside(self, file: Path, data: bytes, problems: list[str]) -> None:
        """A file with bad fields: a copy of it is kept as NAME.bad (NAME-2.bad…), then it is rewritten
        from what was restored. If no copy can be made, it is never overwritten."""
        aside, kept = self._aside(file, ".bad", lambda copy: atomic_write_bytes(copy, data),
                                  N_("it could not be copied aside ({reason}), so it is left as it is and not "
                                     "autosaved"))
        if aside is not None:
            self._repair = True
            kept = _("the file was kept as {name}").format(name=aside.name)
        self.notes.append(one_line(_("{file}: {problems} ({kept})").format(file=file.name, problems="; ".join(problems),
                                                                         kept=kept)))

    def _set_aside(self, file: Path, problem: _Unusable, consequence: str) -> None:
        """A file that cannot be used at all: moved aside as NAME.bad or NAME.newer, never overwritten."""
        def move(aside: Path) -> None:
            if file.is_dir() and not file.is_symlink():
                aside.unlink()  # a folder cannot be renamed over the file that holds its new name
            os.replace(file, aside)

        aside, kept = self._aside(file, ".newer" if problem.newer else ".bad", move,
                                  N_("it could not be moved aside ({reason}), so it is left as it is and not "
                                     "autosaved"))
        if aside is not None:
            kept = _("the file was moved to {name}").format(name=aside.name)
        self.notes.append(one_line(_("{file} could not be read: {reason}; {consequence} ({kept})").format(
            file=file.name, reason=problem.rule, consequence=_(consequence), kept=kept)))

    def _aside(self, file: Path, suffix: str, put: Callable[[Path], None], failed: str) -> tuple[Path | None, str]:
        """Put `file` aside under a new NAME<suffix> with `put`: (that path, ""). On failure the half-made
        name is removed and `file` held (never autosaved over): (None, why, in words for the note)."""
        aside: Path | None = None
        try:
            aside = new_file(self.home, file.name, suffix)
            put(aside)
        except OSError as error:
            if aside is not None:
                with contextlib.suppress(OSError):
                    aside.unlink()
            self._held.add(file)
            return None, _(failed).format(reason=error.strerror or error)
        return aside, ""


# ---- the session and settings files, read as presets are (the same parser and rules) ----


SESSION_FORMAT = "lighting-lab-session"
SETTINGS_FORMAT = "lighting-lab-settings"
RECORD_VERSION = 1  # of both files
MAX_SESSION_BYTES = 4 * presets.MAX_PRESET_BYTES  # two scenes, with room to spare
MAX_SETTINGS_BYTES = presets.MAX_PRESET_BYTES
_UNTITLED = N_("the scene is kept, untitled (use Save As)")
_SESSION_KEYS = ("format", "version", "path", "fingerprint", "saved_scene", "scene")
_SETTINGS_KEYS = ("format", "version", "ui_scale", "high_contrast", "touch_controls", "recent_files", "preset_folders",
                  "language")
_LEGACY_KEYS = ("path", "saved_scene")  # settings.json before the session record
_FINGERPRINT = re.compile(r"sha256:[0-9a-f]{64}")
_T = TypeVar("_T")


@dataclass
class _Brought:
    """What bring_mesh_files wrote: the files, and the folders it made for them (undo removes them all)."""

    files: list[Path] = field(default_factory=list)
    folders: list[Path] = field(default_factory=list)

    def undo(self) -> None:
        for file in self.files:
            with contextlib.suppress(OSError):
                file.unlink()
        for folder in reversed(self.folders):
            with contextlib.suppress(OSError):
                folder.rmdir()


def bring_mesh_files(scene: Scene, target: Path) -> _Brought:
    """Copy the mesh files the scene draws (each object's OBJ, relative to scene.folder, and the MTL files it names)
    into the folder of the preset file `target`, at the same relative paths, where they are not there already, so
    that the preset saved there finds them. A file of that name that is there with other bytes is never replaced:
    PresetError, naming it, and nothing is written. All or nothing: every file is written to a temporary name
    first; on a failure what was written is removed. A mesh file that cannot be read is left to presets.save,
    which refuses the scene in one line."""
    source = Path(scene.folder or os.getcwd())
    there = Path(os.path.abspath(target)).parent
    brought = _Brought()
    if not there.is_dir() or os.path.realpath(source) == os.path.realpath(there):
        return brought
    from app.core import mesh_files  # noqa: PLC0415 (tinyobjloader loads only where a scene has a mesh file)

    wanted: dict[str, str] = {}  # relative path → the field that names it
    for index, item in enumerate(scene.objects):
        if item.shape.kind != MESH_FILE or presets.check_mesh_path(item.shape.path) is not None:
            continue
        name = f"objects[{index}].shape.path" if len(scene.objects) > 1 or presets.needs_version_4(scene) \
            else "shape.path"
        wanted.setdefault(item.shape.path, name)
        with contextlib.suppress(mesh_files.MeshFileError):
            for mtl in mesh_files.material_files(item.shape.path, source):
                wanted.setdefault(mtl, name)
    copies: list[tuple[Path, bytes]] = []
    for relative, name in wanted.items():
        try:
            data = read_regular_file(source / relative, mesh_files.MAX_MESH_FILE_BYTES)
        except OSError:
            continue  # missing or unreadable: presets.save says so (an MTL that is missing is only a warning)
        destination = there / relative
        try:
            if read_regular_file(destination, mesh_files.MAX_MESH_FILE_BYTES) == data:
                continue  # already there, the same file
        except FileNotFoundError:
            copies.append((destination, data))
            continue
        except OSError:
            pass
        raise presets.PresetError(os.fspath(target), name, one_line(_(
            "{file} is already in {folder} and is another file; a mesh file is never copied over another, so "
            "nothing was saved: save the preset in another folder, or move that file away").format(
            file=relative, folder=there)))
    written: list[tuple[Path, Path]] = []  # (temporary, destination)
    try:
        for destination, data in copies:
            missing = [folder for folder in (destination.parent, *destination.parent.parents)
                       if folder != there and there in folder.parents and not folder.exists()]
            for folder in reversed(missing):
                folder.mkdir()
                brought.folders.append(folder)
            handle, name = tempfile.mkstemp(prefix=f".{destination.name}.", dir=destination.parent)
            written.append((Path(name), destination))
            with os.fdopen(handle, "wb") as stream:
                stream.write(data)
        for temporary, destination in written:
            if destination.exists():  # it appeared meanwhile: never replaced
                raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST), os.fspath(destination))
            os.replace(temporary, destination)
            brought.files.append(destination)
    except OSError as error:
        for temporary, _destination in written:
            with contextlib.suppress(OSError):
                temporary.unlink()
        brought.undo()
        raise presets.PresetError(os.fspath(target), "", one_line(_(
            "the mesh files could not be copied into {folder} ({reason}), so nothing was saved; check that the "
            "folder is writable and the disk is not full, or choose another place").format(
            folder=there, reason=error.strerror or error))) from error
    return brought


class _Unusable(Exception):
    """A session or settings file that cannot be used at all. rule: what it is, a clause of its own ("it is not
    valid JSON…"), in the current language."""

    def __init__(self, rule: str, newer: bool = False) -> None:
        super().__init__(rule)
        self.rule = rule
        self.newer = newer  # from a newer Lighting Lab: moved aside as NAME.newer


def _read_record(file: Path, limit: int) -> tuple[bytes, dict[str, object]] | None:
    """The file's bytes and its JSON object, parsed as presets are (keys written twice remembered, NaN and
    Infinity kept apart from numbers); None if there is no file. Raises _Unusable."""
    try:
        data = read_regular_file(file, limit)
    except (FileNotFoundError, NotADirectoryError):  # no file; or its folder is a file (check_home says so)
        return None
    except NotARegularFile as error:
        raise _Unusable(_("it is {kind}, not a file").format(kind=error.kind)) from error
    except FileTooLarge as error:
        raise _Unusable(_("it is larger than {size} MiB").format(size=limit // presets.MAX_PRESET_BYTES)) from error
    except OSError as error:
        raise _Unusable(_("it cannot be opened ({reason})").format(reason=error.strerror or error)) from error
    try:
        text = data.decode("utf-8").removeprefix("\ufeff")
        record = presets.parse_json(text)
    except UnicodeDecodeError as error:
        raise _Unusable(_("it is not valid UTF-8 (byte {byte} at offset {offset})").format(
            byte=f"0x{data[error.start]:02x}", offset=error.start)) from error
    except json.JSONDecodeError as error:
        raise _Unusable(_("it is not valid JSON at line {line}, column {column} ({reason})").format(
            line=error.lineno, column=error.colno, reason=error.msg)) from error
    except RecursionError as error:
        raise _Unusable(_("it is nested too deeply")) from error
    if not isinstance(record, dict):
        raise _Unusable(_("it holds {value}, not an object").format(value=presets.describe(record)))
    return data, record


def _check_format(record: dict[str, object], name: str, what: str) -> None:
    """Checked before any field: a newer file may hold fields this version does not know."""
    if record.get("format") != name:
        raise _Unusable(_('it is not {what} (its "format" is {value}, not "{name}")').format(
            what=_(what), value=presets.describe(record.get("format")), name=name))
    version = record.get("version")
    if isinstance(version, bool) or not isinstance(version, int):
        raise _Unusable(_('it has "version" {value}, not an integer').format(value=presets.describe(version)))
    if version > RECORD_VERSION:
        raise _Unusable(_("it is from a newer Lighting Lab (version {version}; this one reads version {ours})").format(
            version=version, ours=RECORD_VERSION), newer=True)
    if version < RECORD_VERSION:
        raise _Unusable(_("it has version {version}, which no Lighting Lab wrote").format(version=version))


def _read_scene(source: str, value: object) -> Scene:
    """A scene written into a session or settings file as a preset's JSON object. Raises _Unusable."""
    try:
        return presets.read_scene(source, value)
    except presets.PresetError as error:
        raise _Unusable(_("it holds a scene that is not valid ({problem})").format(
            problem=f"{error.path}: {error.rule}" if error.path else error.rule)) from error


class _Fields:
    """A settings or session object read field by field with the presets' rules: a bad field gives its
    default and one problem naming it ('ui_scale: "big" is not a number; reset to 1'); the others are read."""

    def __init__(self, source: str, record: dict[str, object], keys: tuple[str, ...],
                 required: tuple[str, ...] = ()) -> None:
        self.source = source
        self.record = record
        duplicates: list[str] = getattr(record, "duplicates", [])
        self.problems = [_("{key}: appears twice; the last one was read").format(key=key) for key in duplicates]
        self.problems += [_unknown_key(key, keys) for key in record if key not in keys]
        self.problems += [_("{key}: missing").format(key=key) for key in required if key not in record]

    def _read(self, key: str, default: _T, consequence: str, read: Callable[[presets.Section], _T]) -> _T:
        if key not in self.record:
            return default
        try:
            return read(presets.Section(self.source, "", {key: self.record[key]}, (key,)))
        except presets.PresetError as error:
            self.problems.append(_("{key}: {problem}; {consequence}").format(key=error.path, problem=_gist(error.rule),
                                                                             consequence=_(consequence)))
            return default

    def number(self, key: str, default: float, check: Callable[[float], str | None], consequence: str) -> float:
        return self._read(key, default, consequence, lambda section: section.number(key, default, check))

    def boolean(self, key: str, default: bool, consequence: str) -> bool:
        return self._read(key, default, consequence, lambda section: section.boolean(key, default))

    def choice(self, key: str, choices: tuple[str, ...], consequence: str) -> str | None:
        """One of `choices`, or None if absent or not one of them (a problem naming the field)."""
        value = self.record.get(key)
        if value is None or value in choices:
            return value if isinstance(value, str) else None
        self.problems.append(_("{key}: {value} is not one of {choices}; {consequence}").format(
            key=key, value=presets.describe(value), choices=", ".join(choices), consequence=_(consequence)))
        return None

    def paths(self, key: str, limit: int | None) -> list[str]:
        """A list of absolute paths; a bad entry is dropped, the others kept (at most `limit`)."""
        value = self.record.get(key, [])
        if not isinstance(value, list):
            self.problems.append(_("{key}: {value} is not an array; reset to an empty list").format(
                key=key, value=presets.describe(value)))
            return []
        paths: list[str] = []
        for index, entry in enumerate(value):
            problem = _path_problem(entry)
            if problem is not None:
                self.problems.append(_("{key}: {problem}; dropped").format(key=f"{key}[{index}]", problem=problem))
            elif entry not in paths:
                paths.append(entry)
        return paths[:limit]

    def path(self, key: str, consequence: str) -> str | None:
        """The scene's file: an absolute path to a regular file, or to nothing (Save writes it again)."""
        value = self.record.get(key)
        problem = None if value is None else _path_problem(value)
        if problem is None and isinstance(value, str):
            problem = _special_file_problem(value)
        if problem is not None:
            self.problems.append(_("{key}: {problem}; {consequence}").format(key=key, problem=problem,
                                                                             consequence=_(consequence)))
        return value if isinstance(value, str) and problem is None else None

    def fingerprint(self, key: str, consequence: str) -> str | None:
        value = self.record.get(key)
        if value is None or (isinstance(value, str) and _FINGERPRINT.fullmatch(value)):
            return value
        self.problems.append(_("{key}: {value} is not a sha256 fingerprint; {consequence}").format(
            key=key, value=presets.describe(value), consequence=_(consequence)))
        return None

    def scene(self, key: str, consequence: str) -> Scene | None:
        if key not in self.record:
            return None
        try:
            return presets.read_scene(self.source, self.record[key])
        except presets.PresetError as error:
            where = f"{key}.{error.path}" if error.path else key
            self.problems.append(_("{key}: {problem}; {consequence}").format(key=where, problem=_gist(error.rule),
                                                                             consequence=_(consequence)))
            return None


_RANGE = re.compile(r"-?\d[\d.]*–-?\d")  # "0.5–4": numbers and the en dash stay as they are in every language


def _gist(rule: str) -> str:
    """A rule without the loader's advice on writing the file ("…; write a number such as 0.5"), which does
    not fit a file the app repairs itself; a range to use ("use 0.5–4") is kept, in brackets. The advice is
    told apart by its range, not by its words, so the rule may be in any language (each catalogue keeps the
    "; " between a rule and its advice, and the numbers)."""
    what, _sep, advice = rule.partition("; ")
    return f"{what} ({advice})" if _RANGE.search(advice) else what


def _unknown_key(key: str, keys: tuple[str, ...]) -> str:
    """The problem of a key the file should not have, with the loader's guess at the key meant if it has one
    ("ui_scal: unknown key (did you mean 'ui_scale'?); dropped")."""
    guess = presets.close_key(key, keys)
    if guess is None:
        return _("{key}: unknown key; dropped").format(key=key)
    return _("{key}: unknown key (did you mean '{guess}'?); dropped").format(key=key, guess=guess)


def _path_problem(value: object) -> str | None:
    """Why `value` is not a file or folder path as the app writes them (absolute), or None."""
    if not isinstance(value, str):
        return _("{value} is not a string").format(value=presets.describe(value))
    if "\0" in value:
        return _("{value} holds a NUL character, which no path can").format(value=presets.describe(value))
    if not os.path.isabs(value):
        return _("{value} is not an absolute path").format(value=presets.describe(value))
    return None


def _special_file_problem(path: str) -> str | None:
    """Why the scene's file at `path` (absolute) is no preset file: a folder, a FIFO, a device, a symbolic link
    loop; None for a regular file or nothing there. Only stat'ed: a FIFO is never opened."""
    try:
        kind = kind_of(os.stat(path).st_mode)
    except OSError as error:
        if is_symlink_loop(error):
            return _("'{path}' is a symbolic link loop, not a preset file").format(path=one_line(path))
        return None
    if kind is None:
        return None
    return _("'{path}' is {kind}, not a preset file").format(path=one_line(path), kind=kind)


def _check_ui_scale(scale: float) -> str | None:
    return check_range(scale, *UI_SCALE_RANGE)


def _preset_json(scene: Scene) -> dict[str, object]:
    """The scene as a preset's JSON object (without "$schema"). Raises PresetError for an illegal value."""
    record: dict[str, object] = json.loads(presets.dumps(scene, schema=""))
    del record["$schema"]
    return record


def _preset_bytes(scene: Scene, path: Path) -> bytes:
    """The bytes presets.save writes for `scene` at `path`."""
    return presets.dumps(scene, presets.schema_reference(path)).encode("utf-8")


def _fingerprint(data: bytes) -> str:
    return "sha256:" + hashlib.sha256(data).hexdigest()


def _fingerprint_of(path: Path) -> str | None:
    """The fingerprint of the file's bytes, or None if it cannot be read."""
    try:
        return _fingerprint(read_regular_file(path, presets.MAX_PRESET_BYTES))
    except OSError:
        return None


def _read_only(path: Path) -> bool:
    """True if `path` is a file that its mode bits (read even as root, whom they do not stop) or this
    user's rights keep from being written."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return stat.S_ISREG(mode) and (mode & 0o222 == 0 or not os.access(path, os.W_OK))
