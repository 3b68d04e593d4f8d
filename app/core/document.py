"""The open scene as a document: its file, unsaved changes, undo/redo, and the autosaved session.

Pure core: must not import moderngl, glfw or imgui_bundle. Loading never half-applies: a preset that
fails to load leaves the current scene exactly as it was.
"""

from __future__ import annotations

import json
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path

from app.core import presets
from app.core.files import atomic_write_bytes
from app.core.model import Scene, opengl_defaults

MAX_UNDO = 200
MAX_RECENT = 10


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


@dataclass
class History:
    """Undo/redo of whole-scene snapshots. `commit` records the scene after an edit is finished."""

    undo_stack: list[Scene] = field(default_factory=list)
    redo_stack: list[Scene] = field(default_factory=list)
    current: Scene = field(default_factory=Scene)

    def reset(self, scene: Scene) -> None:
        self.undo_stack.clear()
        self.redo_stack.clear()
        self.current = scene.copy()

    def commit(self, scene: Scene) -> bool:
        """Record `scene` as a new step if it differs from the last one. Returns True if it did."""
        if scene == self.current:
            return False
        self.undo_stack.append(self.current)
        del self.undo_stack[:-MAX_UNDO]
        self.redo_stack.clear()
        self.current = scene.copy()
        return True

    def undo(self) -> Scene | None:
        if not self.undo_stack:
            return None
        self.redo_stack.append(self.current)
        self.current = self.undo_stack.pop()
        return self.current.copy()

    def redo(self) -> Scene | None:
        if not self.redo_stack:
            return None
        self.undo_stack.append(self.current)
        self.current = self.redo_stack.pop()
        return self.current.copy()


@dataclass
class Settings:
    """What the app remembers between runs besides the scene."""

    recent_files: list[str] = field(default_factory=list)
    ui_scale: float = 1.0
    high_contrast: bool = False
    preset_folders: list[str] = field(default_factory=list)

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
        self.history = History()
        self.history.reset(self.scene)
        self.settings = Settings()

    # ---- state ----

    @property
    def dirty(self) -> bool:
        """True if the scene differs from its file (or from the defaults, for a scene never saved)."""
        return self.scene != self.saved_scene

    @property
    def title(self) -> str:
        name = self.path.name if self.path else (self.scene.name or "untitled")
        return f"{name}{' *' if self.dirty else ''} — Lighting Lab"

    # ---- editing ----

    def commit_edit(self) -> bool:
        """Make the current scene an undo step if it changed; autosave the session if so."""
        if self.history.commit(self.scene):
            self.save_session()
            return True
        return False

    def replace_scene(self, scene: Scene) -> None:
        """Replace the whole scene as one undoable step (reset to defaults, a preset's material…)."""
        self.scene = scene.copy()
        self.commit_edit()

    def undo(self) -> bool:
        return self._step_to(self.history.undo())

    def redo(self) -> bool:
        return self._step_to(self.history.redo())

    def _step_to(self, scene: Scene | None) -> bool:
        """Show a scene from the history (None: there was no step to take)."""
        if scene is None:
            return False
        self.scene = scene
        self.save_session()
        return True

    # ---- files ----

    def open(self, path: str | os.PathLike[str]) -> None:
        """Load a preset as the new document. Raises presets.PresetError and changes nothing on failure."""
        target = Path(path).resolve()
        self._adopt(presets.load(path), target)
        self.settings.add_recent(target)
        self.save_session()

    def open_shipped(self, path: Path) -> None:
        """Open a shipped preset as an untitled copy, so Save never writes into the installed package."""
        self._adopt(presets.load(path), None)
        self.save_session()

    def _adopt(self, scene: Scene, path: Path | None) -> None:
        """Make a freshly loaded scene the document: nothing unsaved, a new history."""
        self.scene = scene
        self.path = path
        self.saved_scene = scene.copy()
        self.history.reset(scene)

    def save(self, path: str | os.PathLike[str] | None = None) -> None:
        """Save to `path` (or the current file). Raises presets.PresetError; the old file stays intact."""
        target = Path(path) if path is not None else self.path
        if target is None:
            raise presets.PresetError("<scene>", "", "the scene has no file yet; use Save As")
        presets.save(self.scene, target)
        self.path = target.resolve()
        self.saved_scene = self.scene.copy()
        self.settings.add_recent(self.path)
        self.save_session()

    def reset_to_defaults(self) -> None:
        self.replace_scene(opengl_defaults())

    # ---- session: the scene and settings survive closing and crashes ----

    @property
    def session_file(self) -> Path:
        return self.home / "session.json"

    @property
    def settings_file(self) -> Path:
        return self.home / "settings.json"

    def save_session(self) -> None:
        """Autosave the scene, its file name and the settings. Failures are not fatal (returns silently
        after a best effort): the session is a convenience, the user's files are never touched."""
        try:
            self.home.mkdir(parents=True, exist_ok=True)
            presets.save(self.scene, self.session_file)
            state = {
                "path": str(self.path) if self.path else None,
                "saved_scene": json.loads(presets.dumps(self.saved_scene)),
                "recent_files": self.settings.recent_files,
                "ui_scale": self.settings.ui_scale,
                "high_contrast": self.settings.high_contrast,
                "preset_folders": self.settings.preset_folders,
            }
            atomic_write_bytes(self.settings_file, (json.dumps(state, indent=2) + "\n").encode("utf-8"))
        except (OSError, presets.PresetError):
            pass

    def restore_session(self) -> str | None:
        """Restore the last session's scene and settings. Returns a one-line note if something could
        not be restored (the defaults are kept for that part), else None."""
        note = None
        try:
            state = json.loads(self.settings_file.read_text(encoding="utf-8"))
            self.settings = Settings(
                recent_files=[str(p) for p in state.get("recent_files", [])][:MAX_RECENT],
                ui_scale=float(state.get("ui_scale", 1.0)),
                high_contrast=bool(state.get("high_contrast", False)),
                preset_folders=[str(p) for p in state.get("preset_folders", [])],
            )
            path = state.get("path")
            self.path = Path(path) if path else None
            if state.get("saved_scene") is not None:
                self.saved_scene = presets.loads(json.dumps(state["saved_scene"]), "settings.json")
        except FileNotFoundError:
            pass
        except (OSError, ValueError, TypeError, AttributeError) as error:
            note = f"the saved settings could not be read ({error}); starting with defaults"
        if self.session_file.exists():
            try:
                self.scene = presets.load(self.session_file)
            except presets.PresetError as error:
                note = f"the last session could not be restored: {error}"
                self.path = None
                self.saved_scene = self.scene.copy()
        self.history.reset(self.scene)
        return note
