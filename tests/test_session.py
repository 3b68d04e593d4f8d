"""Pure: the autosaved session under faults — a kill between any two writes, a full disk, read-only folders
and files, odd files in the config folder, every malformed settings field — asserting what is on disk after
and that a restart never pairs a scene with the wrong file."""

from __future__ import annotations

import errno
import hashlib
import json
import os
import stat
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import pytest

from app.core import actions, presets
from app.core import document as document_module
from app.core.document import AUTOSAVE_RETRY_S, MAX_RECENT, UI_SCALE_RANGE, Document, Settings
from app.core.files import atomic_write_bytes
from app.core.model import Scene, opengl_defaults
from app.core.resources import presets_dir
from app.core.state import LabState


class Killed(BaseException):
    """kill -9 at a write: nothing after it runs (no handler catches it, as none would see a real kill)."""


def a_preset(folder: Path, name: str, shininess: float) -> Path:
    scene = opengl_defaults()
    scene.name, scene.material.front.shininess = name, shininess
    path = folder / f"{name}.json"
    presets.save(scene, path)
    return path


def edit(document: Document, shininess: float) -> None:
    document.scene.material.front.shininess = shininess
    document.commit_edit()


def restarted(home: Path) -> Document:
    document = Document(home)
    document.restore_session()
    return document


Failure = Callable[[Path, int], BaseException | None]


def writes_fail(monkeypatch: pytest.MonkeyPatch, fail: Failure) -> list[Path]:
    """Route every atomic write (the session's, the settings', the presets') through `fail`, which gets the
    target and the write's number (0, 1, …) and gives the error to raise, or None to write it. Returns the
    targets asked for, in order."""
    asked: list[Path] = []

    def write(path: str | os.PathLike[str], data: bytes) -> None:
        asked.append(Path(path))
        error = fail(Path(path), len(asked) - 1)
        if error is not None:
            raise error
        atomic_write_bytes(path, data)

    monkeypatch.setattr(document_module, "atomic_write_bytes", write)
    monkeypatch.setattr(presets, "atomic_write_bytes", write)
    return asked


# ---- a kill between any two writes ----


@dataclass
class Snapshot:
    """What a restart must bring back together: the scene, its file and that file's scene as saved."""

    path: Path | None
    scene: Scene
    saved_scene: Scene
    settings: Settings

    @classmethod
    def of(cls, document: Document) -> Snapshot:
        settings = Settings(list(document.settings.recent_files), document.settings.ui_scale,
                            document.settings.high_contrast, list(document.settings.preset_folders))
        return cls(document.path, document.scene.copy(), document.saved_scene.copy(), settings)

    def pairing(self) -> tuple[Path | None, Scene, Scene]:
        return self.path, self.scene, self.saved_scene


def session_steps(folder: Path) -> list[Callable[[Document], object]]:
    """Opening, editing, Ctrl+S, Save As, settings, undo and a shipped preset: every kind of autosave."""
    shipped = presets.preset_files(presets_dir())[0]

    def scale(document: Document) -> None:
        document.settings.ui_scale = 2.0
        document.save_session()

    return [
        lambda d: d.open(folder / "A.json"),
        lambda d: edit(d, 11.0),
        lambda d: d.save(),
        lambda d: edit(d, 12.0),
        lambda d: d.open(folder / "B.json"),
        lambda d: edit(d, 13.0),
        scale,
        lambda d: d.save(folder / "C.json"),
        lambda d: edit(d, 14.0),
        lambda d: d.undo(),
        lambda d: d.open_shipped(shipped),
        lambda d: edit(d, 15.0),
    ]


def run_session(root: Path, kill_at: int | None, monkeypatch: pytest.MonkeyPatch) -> tuple[int, list[Snapshot], int]:
    """Run the steps in a fresh home, killed at write `kill_at` (0-based; None: never). Returns the number of
    writes asked for, the snapshot before the first step and after each, and the step that was killed."""
    home, folder = root / "home", root / "presets"
    folder.mkdir(parents=True)
    a_preset(folder, "A", 1.0), a_preset(folder, "B", 2.0)

    def fail(path: Path, number: int) -> BaseException | None:
        if number != kill_at:
            return None
        (path.parent / f".{path.name}.dead.tmp").write_bytes(b'{"format": "lighting-lab-ses')  # a kill's leftover
        return Killed()

    asked = writes_fail(monkeypatch, fail)
    document = restarted(home)
    snapshots = [Snapshot.of(document)]
    killed = -1
    for index, step in enumerate(session_steps(folder)):
        try:
            step(document)
        except Killed:
            killed = index
            break
        snapshots.append(Snapshot.of(document))
    monkeypatch.undo()
    return len(asked), snapshots, killed


def relocated(snapshot: Snapshot, old: Path, new: Path) -> Snapshot:
    """The snapshot of a run in folder `old` as the same run in `new` would have it."""
    def moved(path: str) -> str:
        return str(new.resolve() / Path(path).relative_to(old.resolve()))

    settings = snapshot.settings
    return Snapshot(Path(moved(str(snapshot.path))) if snapshot.path else None, snapshot.scene, snapshot.saved_scene,
                    Settings([moved(p) for p in settings.recent_files], settings.ui_scale, settings.high_contrast,
                             list(settings.preset_folders)))


def test_a_kill_at_any_write_of_the_autosave_never_pairs_a_scene_with_the_wrong_file(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    total, unharmed, _ = run_session(tmp_path / "whole", None, monkeypatch)
    assert total >= 15 and len(unharmed) == len(session_steps(tmp_path)) + 1
    for kill_at in range(total):
        root = tmp_path / f"kill{kill_at}"
        _, _, killed = run_session(root, kill_at, monkeypatch)
        assert killed >= 0, f"write {kill_at} was not reached"
        before, after = (relocated(unharmed[i], tmp_path / "whole", root) for i in (killed, killed + 1))
        document = restarted(root / "home")
        restored = Snapshot.of(document)
        assert document.notes == [], f"kill at write {kill_at}: {document.notes}"
        # the step in progress is lost or done, never half: the scene with the file it belongs to
        assert restored.pairing() in (before.pairing(), after.pairing()), f"kill at write {kill_at}, step {killed}"
        assert restored.settings in (before.settings, after.settings), f"kill at write {kill_at}, step {killed}"
        _ctrl_s_never_overwrites_what_the_session_did_not_see(document)


def _ctrl_s_never_overwrites_what_the_session_did_not_see(document: Document) -> None:
    """Ctrl+S without a question replaces only the scene as saved there (or what it would write anyway)."""
    if document.path is None or not document.path.exists():
        return
    on_disk = presets.load(document.path)
    if document.save_question(document.path) is None:
        assert on_disk in (document.saved_scene, document.scene)


def test_a_kill_during_the_repair_at_start_loses_no_setting(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    original = json.dumps({"format": "lighting-lab-settings", "version": 1, "ui_scale": "big",
                           "high_contrast": True, "recent_files": ["/x/a.json"], "preset_folders": ["/x"]}).encode()
    kept = Settings(["/x/a.json"], 1.0, True, ["/x"])
    for kill_at in range(3):  # the copy to settings.json.bad, the session, the settings
        home = tmp_path / f"kill{kill_at}"
        home.mkdir()
        (home / "settings.json").write_bytes(original)
        writes_fail(monkeypatch, lambda _path, number, kill_at=kill_at: Killed() if number == kill_at else None)
        with pytest.raises(Killed):
            restarted(home)
        monkeypatch.undo()
        document = restarted(home)
        assert document.settings == kept
        assert any(bad.read_bytes() == original for bad in home.glob("settings.json*.bad"))
        assert restarted(home).notes == []  # repaired now


# ---- a full disk, a read-only folder ----


def full(path: Path) -> OSError:
    return OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))


def denied(path: Path) -> OSError:
    return PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(path))


@pytest.fixture
def clock(monkeypatch: pytest.MonkeyPatch) -> Iterator[list[float]]:
    """The document's time.monotonic(), set by the test: clock[0] seconds."""
    now = [1000.0]
    monkeypatch.setattr(document_module, "time", SimpleNamespace(monotonic=lambda: now[0]))
    yield now


@pytest.mark.parametrize("problem", [full, denied], ids=["ENOSPC", "EACCES"])
def test_a_failing_autosave_says_so_keeps_the_last_session_and_retries(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, clock: list[float],
        problem: Callable[[Path], OSError]) -> None:
    home = tmp_path / "home"
    lesson = a_preset(tmp_path, "lesson", 5.0)
    document = restarted(home)
    document.open(lesson)
    edit(document, 10.0)
    on_disk = (home / "session.json").read_bytes()
    broken = [True]
    writes_fail(monkeypatch, lambda path, _: problem(path) if broken[0] else None)
    edit(document, 20.0)
    assert document.autosave_error is not None and "\n" not in document.autosave_error
    assert os.strerror(problem(home).errno) in document.autosave_error and "session.json" in document.autosave_error
    assert (home / "session.json").read_bytes() == on_disk  # the last session, whole
    assert restarted(home).scene.material.front.shininess == 10.0
    broken[0] = False  # space freed, permission given
    clock[0] += AUTOSAVE_RETRY_S / 2
    assert not document.commit_edit() and document.autosave_error is not None  # not yet
    clock[0] += AUTOSAVE_RETRY_S
    document.commit_edit()  # nothing new to commit: a retry
    assert document.autosave_error is None
    again = restarted(home)
    assert again.scene.material.front.shininess == 20.0 and again.path == lesson.resolve()


def test_a_disk_full_after_the_session_write_keeps_the_pairing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    home = tmp_path / "home"
    first, second = a_preset(tmp_path, "first", 1.0), a_preset(tmp_path, "second", 2.0)
    document = restarted(home)
    document.open(first)
    writes_fail(monkeypatch, lambda path, _: full(path) if path.name == "settings.json" else None)
    document.open(second)
    assert document.autosave_error is not None and "settings" in document.autosave_error
    monkeypatch.undo()
    again = restarted(home)
    assert again.path == second.resolve() and again.scene == presets.load(second) and not again.dirty
    assert again.settings.recent_files == [str(first.resolve())]  # the settings of before, still whole


def test_a_full_disk_at_save_keeps_the_file_and_the_session(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    state = LabState(restarted(tmp_path / "home"))
    lesson = a_preset(tmp_path, "lesson", 5.0)
    actions.open_preset(state, lesson)
    edit(state.document, 50.0)
    original = lesson.read_bytes()
    writes_fail(monkeypatch, lambda path, _: full(path) if path.name == "lesson.json" else None)
    assert not actions.save(state)
    assert state.error is not None and "No space left" in state.error
    assert lesson.read_bytes() == original and state.document.dirty
    monkeypatch.undo()
    again = restarted(tmp_path / "home")
    assert again.path == lesson.resolve() and again.dirty and again.scene.material.front.shininess == 50.0


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root writes into read-only folders")
def test_a_read_only_config_folder_really_fails_and_says_so(tmp_path: Path) -> None:
    home = tmp_path / "home"
    document = restarted(home)
    edit(document, 3.0)
    home.chmod(0o555)
    try:
        edit(document, 4.0)
        assert document.autosave_error is not None and "Permission denied" in document.autosave_error
    finally:
        home.chmod(0o755)


# ---- the session record ----


def test_the_session_is_one_record_of_scene_file_and_fingerprint(tmp_path: Path) -> None:
    home = tmp_path / "home"
    document = restarted(home)
    target = tmp_path / "lesson.json"
    document.scene.material.front.shininess = 7.0
    document.save(target)
    edit(document, 8.0)
    record = json.loads((home / "session.json").read_text())
    assert record["format"] == "lighting-lab-session" and record["version"] == 1
    assert record["path"] == str(target.resolve())
    assert record["fingerprint"] == "sha256:" + hashlib.sha256(target.read_bytes()).hexdigest()
    assert record["scene"]["material"]["front"]["shininess"] == 8.0
    assert record["saved_scene"]["material"]["front"]["shininess"] == 7.0
    settings = json.loads((home / "settings.json").read_text())
    assert set(settings) == {"format", "version", "ui_scale", "high_contrast", "touch_controls", "recent_files",
                             "preset_folders"}


def test_without_a_session_file_the_defaults_are_untitled(tmp_path: Path) -> None:
    home = tmp_path / "home"
    document = restarted(home)
    document.open(a_preset(tmp_path, "lesson", 5.0))
    edit(document, 9.0)
    (home / "session.json").unlink()
    again = restarted(home)
    assert again.path is None and again.scene == opengl_defaults() and not again.dirty
    assert again.title.startswith("OpenGL defaults — ")
    assert again.settings.recent_files == [str((tmp_path / "lesson.json").resolve())]


def test_unchanged_files_are_not_rewritten(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    document = restarted(tmp_path / "home")
    edit(document, 1.0)
    asked = writes_fail(monkeypatch, lambda _path, _number: None)
    edit(document, 2.0)
    assert [path.name for path in asked] == ["session.json"]


# ---- settings, field by field ----


GOOD_SETTINGS = {"format": "lighting-lab-settings", "version": 1, "ui_scale": 2.0, "high_contrast": True,
                 "touch_controls": True, "recent_files": ["/lessons/a.json", "/lessons/b.json"],
                 "preset_folders": ["/teacher"]}

BAD_FIELDS = [
    ("ui_scale", "big", 1.0, 'ui_scale: "big" is not a number; reset to 1'),
    ("ui_scale", 0, 1.0, "ui_scale: 0 is not allowed (use 0.5–4); reset to 1"),
    ("ui_scale", -2, 1.0, "ui_scale: -2 is not allowed"),
    ("ui_scale", 1e6, 1.0, "ui_scale: 1000000 is not allowed"),
    ("ui_scale", 1e300, 1.0, "ui_scale: 1e+300 is too large"),
    ("ui_scale", float("nan"), 1.0, "ui_scale: NaN is not allowed"),
    ("ui_scale", float("inf"), 1.0, "ui_scale: Infinity is not allowed"),
    ("ui_scale", True, 1.0, "ui_scale: true is not a number"),
    ("ui_scale", None, 1.0, "ui_scale: null is not a number"),
    ("ui_scale", [2], 1.0, "ui_scale: an array is not a number"),
    ("high_contrast", "no", False, 'high_contrast: "no" is not true or false; reset to false'),
    ("high_contrast", "true", False, "high_contrast"),
    ("high_contrast", 1, False, "high_contrast: 1 is not true or false"),
    ("high_contrast", None, False, "high_contrast: null"),
    ("touch_controls", "yes", False, 'touch_controls: "yes" is not true or false; reset to false'),
    ("touch_controls", 0, False, "touch_controls: 0 is not true or false"),
    ("touch_controls", None, False, "touch_controls: null"),
    ("recent_files", "abc", [], 'recent_files: "abc" is not an array; reset to an empty list'),
    ("recent_files", {"a": 1}, [], "recent_files: an object is not an array"),
    ("recent_files", None, [], "recent_files: null is not an array"),
    ("recent_files", ["/lessons/a.json", 3], ["/lessons/a.json"], "recent_files[1]: 3 is not a string; dropped"),
    ("recent_files", ["relative.json"], [], 'recent_files[0]: "relative.json" is not an absolute path'),
    ("recent_files", [""], [], "recent_files[0]"),
    ("recent_files", ["/a\u0000b"], [], "holds a NUL character"),
    ("preset_folders", "/teacher", [], 'preset_folders: "/teacher" is not an array'),
    ("preset_folders", [["/teacher"]], [], "preset_folders[0]: an array is not a string"),
    ("preset_folders", [None, "/t"], ["/t"], "preset_folders[0]: null is not a string"),
]


@pytest.mark.parametrize(("field", "value", "default", "message"), BAD_FIELDS,
                         ids=[f"{field}={value!r}" for field, value, _, _ in BAD_FIELDS])
def test_a_bad_settings_field_is_reset_alone_and_the_file_kept(
        tmp_path: Path, field: str, value: object, default: object, message: str) -> None:
    home = tmp_path / "home"
    home.mkdir()
    original = json.dumps({**GOOD_SETTINGS, field: value}).encode()
    (home / "settings.json").write_bytes(original)
    document = Document(home)
    note = document.restore_session()
    assert note is not None and "\n" not in note and message in note
    assert note.startswith("settings.json: ") and note.endswith("(the file was kept as settings.json.bad)")
    expected = {**GOOD_SETTINGS, field: default}
    settings = document.settings
    assert (settings.ui_scale, settings.high_contrast, settings.touch_controls, settings.recent_files,
            settings.preset_folders) == (expected["ui_scale"], expected["high_contrast"], expected["touch_controls"],
                                         expected["recent_files"], expected["preset_folders"])
    assert (home / "settings.json.bad").read_bytes() == original
    assert restarted(home).notes == [] and restarted(home).settings == settings  # repaired on disk
    edit(document, 4.0)
    assert (home / "settings.json.bad").read_bytes() == original  # never overwritten


def test_unknown_and_repeated_settings_keys_are_dropped_and_named(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    text = json.dumps(GOOD_SETTINGS)[:-1] + ', "ui_scal": 3, "ui_scale": 2.5}'
    (home / "settings.json").write_text(text)
    document = Document(home)
    note = document.restore_session() or ""
    assert "ui_scale: appears twice" in note and "ui_scal: unknown key (did you mean 'ui_scale'?); dropped" in note
    assert document.settings.ui_scale == 2.5 and document.settings.recent_files == GOOD_SETTINGS["recent_files"]


def test_only_the_ten_newest_recent_files_are_kept(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    paths = [f"/p/{i}.json" for i in range(MAX_RECENT + 5)]
    (home / "settings.json").write_text(json.dumps({**GOOD_SETTINGS, "recent_files": paths}))
    document = Document(home)
    assert document.restore_session() is None and document.settings.recent_files == paths[:MAX_RECENT]


def test_the_ui_scale_range_holds_every_scale_the_menu_offers() -> None:
    pytest.importorskip("imgui_bundle")
    from app.ui.window import UI_SCALES

    assert all(UI_SCALE_RANGE[0] <= scale <= UI_SCALE_RANGE[1] for scale in UI_SCALES)


# ---- files that cannot be used at all: moved aside, never overwritten ----


UNUSABLE = [
    (b"{ broken", "is not valid JSON at line 1, column 3", ".bad"),
    (b"", "is not valid JSON", ".bad"),
    (b"\xff\xfe{}", "is not valid UTF-8", ".bad"),
    (b"[1, 2]", "holds an array, not an object", ".bad"),
    (b"[" * 100_000, "is nested too deeply", ".bad"),
    (b'{"format": "something-else", "version": 1}', 'is not a Lighting Lab', ".bad"),
    (b'{"format": "FORMAT", "version": "1"}', 'has "version" "1", not an integer', ".bad"),
    (b'{"format": "FORMAT", "version": 0}', "has version 0", ".bad"),
    (b'{"format": "FORMAT", "version": 2, "scene": {}}', "is from a newer Lighting Lab (version 2", ".newer"),
]


@pytest.mark.parametrize("name", ["session.json", "settings.json"])
@pytest.mark.parametrize(("content", "message", "suffix"), UNUSABLE, ids=[m for _, m, _ in UNUSABLE])
def test_an_unusable_file_is_moved_aside_and_never_overwritten(
        tmp_path: Path, name: str, content: bytes, message: str, suffix: str) -> None:
    home = tmp_path / "home"
    home.mkdir()
    kind = "lighting-lab-session" if name == "session.json" else "lighting-lab-settings"
    content = content.replace(b"FORMAT", kind.encode())
    (home / name).write_bytes(content)
    document = Document(home)
    note = document.restore_session()
    assert note is not None and "\n" not in note
    assert note.startswith(f"{name} could not be read: it {message}") and f"moved to {name}{suffix}" in note
    assert document.scene == opengl_defaults() and document.path is None
    edit(document, 6.0)
    document.settings.ui_scale = 1.5
    document.save_session()
    assert (home / f"{name}{suffix}").read_bytes() == content
    assert restarted(home).notes == [] and restarted(home).scene.material.front.shininess == 6.0


def test_a_second_bad_file_does_not_replace_the_first_one_kept(tmp_path: Path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    for content in (b"{ first", b"{ second"):
        (home / "session.json").write_bytes(content)
        restarted(home)
    assert (home / "session.json.bad").read_bytes() == b"{ first"
    assert (home / "session.json-2.bad").read_bytes() == b"{ second"


def test_an_unreadable_file_is_moved_aside(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    home = tmp_path / "home"
    document = restarted(home)
    edit(document, 3.0)
    content = (home / "session.json").read_bytes()
    real_read = document_module.read_regular_file

    def read(path: str | os.PathLike[str], limit: int) -> bytes:
        if Path(path).name == "session.json":
            raise denied(Path(path))  # a valid session with mode 0000, which root would read anyway
        return real_read(path, limit)

    monkeypatch.setattr(document_module, "read_regular_file", read)
    again = Document(home)
    note = again.restore_session() or ""
    assert "session.json could not be read: it cannot be opened (Permission denied)" in note
    edit(again, 4.0)
    assert (home / "session.json.bad").read_bytes() == content


def test_a_file_that_cannot_be_moved_aside_is_left_alone(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "session.json").write_bytes(b"{ broken")

    def replace(source: str | os.PathLike[str], target: str | os.PathLike[str]) -> None:
        raise denied(Path(source))

    monkeypatch.setattr(document_module.os, "replace", replace)
    document = Document(home)
    note = document.restore_session() or ""
    monkeypatch.undo()
    assert "could not be moved aside (Permission denied), so it is left as it is and not autosaved" in note
    assert not list(home.glob("session.json*.bad"))
    edit(document, 5.0)
    assert (home / "session.json").read_bytes() == b"{ broken"
    assert document.autosave_error is not None and "session.json was left as found" in document.autosave_error


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes are POSIX")
def test_the_app_starts_whatever_the_config_folder_holds(tmp_path: Path) -> None:
    odd: dict[str, Callable[[Path], object]] = {
        "a folder": lambda path: path.mkdir(),
        "a named pipe": os.mkfifo,
        "a symbolic link loop": lambda path: path.symlink_to(path.name),
        "a dangling link": lambda path: path.symlink_to(f"{path.name}.gone"),
        "a huge file": lambda path: path.write_bytes(b" " * (5 * presets.MAX_PRESET_BYTES)),
        "binary junk": lambda path: path.write_bytes(bytes(range(256))),
        "deep nesting": lambda path: path.write_text("[" * 100_000),
    }
    for kind, make in odd.items():
        home = tmp_path / kind.replace(" ", "-")
        home.mkdir()
        make(home / "session.json")
        make(home / "settings.json")
        document = Document(home)
        note = document.restore_session()
        assert document.scene == opengl_defaults() and document.settings == Settings(), kind
        assert kind == "a dangling link" or (note is not None and "\n" not in note), kind
        edit(document, 2.0)
        assert restarted(home).scene.material.front.shininess == 2.0, kind


# ---- the session file's fields ----


def a_session(tmp_path: Path) -> tuple[Path, Path, dict[str, object]]:
    home = tmp_path / "home"
    lesson = a_preset(tmp_path, "lesson", 5.0)
    document = restarted(home)
    document.open(lesson)
    edit(document, 9.0)
    return home, lesson, json.loads((home / "session.json").read_text())


@pytest.mark.parametrize(("field", "value", "message"), [
    ("path", 5, "path: 5 is not a string; the scene is kept, untitled"),
    ("path", "lesson.json", 'path: "lesson.json" is not an absolute path'),
    ("fingerprint", "md5:0", 'fingerprint: "md5:0" is not a sha256 fingerprint'),
    ("fingerprint", 7, "fingerprint: 7 is not a sha256 fingerprint"),
    ("saved_scene", {"format": "lighting-lab-preset", "version": 1, "lights": 7},
     "saved_scene.lights: 7 is not an array; the scene is kept, untitled"),
    ("saved_scene", None, "saved_scene: the top level is null, not an object"),
    ("extra", 1, "extra: unknown key; dropped"),
])
def test_a_bad_pairing_field_keeps_the_scene_untitled(tmp_path: Path, field: str, value: object,
                                                      message: str) -> None:
    home, lesson, record = a_session(tmp_path)
    original = json.dumps({**record, field: value}).encode()
    (home / "session.json").write_bytes(original)
    document = Document(home)
    note = document.restore_session() or ""
    assert message in note and note.endswith("(the file was kept as session.json.bad)")
    assert document.scene.material.front.shininess == 9.0
    assert (home / "session.json.bad").read_bytes() == original
    if field != "extra":
        assert document.path is None and document.dirty  # guarded: discarding it asks
        assert restarted(home).path is None and restarted(home).notes == []
    else:
        assert document.path == lesson.resolve()


@pytest.mark.parametrize(("change", "message"), [
    (lambda record: record.pop("scene"), "scene: missing"),
    (lambda record: record["scene"].update(lights=7), "scene.lights: 7 is not an array"),
    (lambda record: record["scene"]["material"]["front"].update(shininess=300),
     "scene.material.front.shininess: 300 is not allowed (use 0–128); the scene starts from GL's defaults"),
])
def test_a_bad_scene_starts_from_the_defaults_untitled(tmp_path: Path, change: Callable[[dict], object],
                                                       message: str) -> None:
    home, _, record = a_session(tmp_path)
    change(record)
    (home / "session.json").write_text(json.dumps(record))
    document = Document(home)
    note = document.restore_session() or ""
    assert message in note and (home / "session.json.bad").is_file()
    assert document.scene == opengl_defaults() and document.path is None and not document.dirty


# ---- the format before the session record ----


def old_format(tmp_path: Path, saved_shininess: float) -> tuple[Path, Path]:
    home = tmp_path / "home"
    home.mkdir()
    lesson = a_preset(tmp_path, "lesson", 5.0)
    scene = presets.load(lesson)
    scene.material.front.shininess = 33.0
    presets.save(scene, home / "session.json")
    saved = presets.load(lesson)
    saved.material.front.shininess = saved_shininess
    (home / "settings.json").write_text(json.dumps({
        "path": str(lesson.resolve()), "saved_scene": json.loads(presets.dumps(saved)),
        "recent_files": [str(lesson.resolve())], "ui_scale": 1.25, "high_contrast": False, "preset_folders": [],
    }))
    return home, lesson


def test_the_old_format_is_migrated_keeping_the_file_only_if_it_still_holds_the_saved_scene(tmp_path: Path) -> None:
    home, lesson = old_format(tmp_path, 5.0)
    document = Document(home)
    assert document.restore_session() is None
    assert document.path == lesson.resolve() and document.dirty and document.scene.material.front.shininess == 33.0
    assert document.settings.ui_scale == 1.25 and document.settings.recent_files == [str(lesson.resolve())]
    assert "path" not in json.loads((home / "settings.json").read_text())
    assert json.loads((home / "session.json").read_text())["path"] == str(lesson.resolve())
    assert document.save_question(lesson) is None


def test_an_old_session_whose_file_changed_is_kept_untitled(tmp_path: Path) -> None:
    home, lesson = old_format(tmp_path, 6.0)  # the file holds 5: another scene than the one paired with it
    document = Document(home)
    note = document.restore_session() or ""
    assert "the last scene is kept, untitled: lesson.json no longer holds it as saved" in note
    assert document.path is None and document.dirty and document.scene.material.front.shininess == 33.0
    assert not list(home.glob("*.bad"))


def test_old_settings_without_a_session_name_no_file(tmp_path: Path) -> None:
    home, _ = old_format(tmp_path, 5.0)
    (home / "session.json").unlink()
    document = Document(home)
    document.restore_session()
    assert document.path is None and document.scene == opengl_defaults() and document.settings.ui_scale == 1.25


# ---- Ctrl+S onto a file that changed on disk, or a read-only one ----


@pytest.fixture
def state(tmp_path: Path) -> LabState:
    return LabState(restarted(tmp_path / "home"))


def test_save_asks_before_overwriting_a_file_that_changed_on_disk(state: LabState, tmp_path: Path) -> None:
    lesson = a_preset(tmp_path, "lesson", 5.0)
    actions.open_preset(state, lesson)
    edit(state.document, 40.0)
    assert state.document.save_question(lesson) is None
    other = presets.load(lesson)
    other.notes = "written by a colleague"
    presets.save(other, lesson)
    theirs = lesson.read_bytes()
    assert not actions.save(state)
    question = state.question
    assert question is not None and "lesson.json changed on disk" in question.text
    assert question.proceed == "overwrite" and not question.can_save
    assert lesson.read_bytes() == theirs
    actions.answer(state, "cancel")
    assert lesson.read_bytes() == theirs and state.document.dirty
    actions.save(state)
    actions.answer(state, "overwrite")
    assert presets.load(lesson).material.front.shininess == 40.0 and not state.document.dirty
    assert actions.save(state) and state.question is None  # its own save: no question


def test_a_change_on_disk_found_after_a_restart_still_asks(tmp_path: Path) -> None:
    home = tmp_path / "home"
    lesson = a_preset(tmp_path, "lesson", 5.0)
    document = restarted(home)
    document.open(lesson)
    edit(document, 40.0)
    a_preset(tmp_path, "lesson", 6.0)
    state = LabState(restarted(home))
    assert not actions.save(state) and state.question is not None
    assert presets.load(lesson).material.front.shininess == 6.0


def test_saving_before_going_on_asks_then_goes_on(state: LabState, tmp_path: Path) -> None:
    first, second = a_preset(tmp_path, "first", 1.0), a_preset(tmp_path, "second", 2.0)
    actions.open_preset(state, first)
    edit(state.document, 70.0)
    a_preset(tmp_path, "first", 3.0)  # changed behind the app's back
    actions.open_guarded(state, second)
    actions.answer(state, "save")
    assert state.question is not None and state.question.proceed == "overwrite" and state.scene.name == "first"
    actions.answer(state, "overwrite")
    assert presets.load(first).material.front.shininess == 70.0 and state.scene.name == "second"


def test_a_read_only_preset_is_not_replaced_unasked(state: LabState, tmp_path: Path) -> None:
    lesson = a_preset(tmp_path, "lesson", 5.0)
    lesson.chmod(0o444)
    actions.open_preset(state, lesson)
    edit(state.document, 60.0)
    original = lesson.read_bytes()
    assert not actions.save(state)
    assert state.question is not None and "lesson.json is read-only" in state.question.text
    assert lesson.read_bytes() == original
    actions.answer(state, "cancel")
    assert lesson.read_bytes() == original
    copy = tmp_path / "copy.json"
    assert actions.save_to(state, copy) and state.question is None  # Save As elsewhere: no question
    actions.open_preset(state, lesson)
    edit(state.document, 61.0)
    actions.save(state)
    actions.answer(state, "overwrite")
    assert presets.load(lesson).material.front.shininess == 61.0
    assert stat.S_IMODE(lesson.stat().st_mode) == 0o444  # it stays read-only


def test_save_as_onto_a_read_only_file_asks_too(state: LabState, tmp_path: Path) -> None:
    target = a_preset(tmp_path, "theirs", 5.0)
    target.chmod(0o444)
    state.wants_path = "save"
    actions.chosen_path(state, str(target))
    assert state.question is not None and "theirs.json is read-only" in state.question.text
    assert presets.load(target).material.front.shininess == 5.0


# ---- a home where nothing can be written ----


def test_a_home_that_cannot_be_made_starts_with_nothing_saved_and_says_so_once(tmp_path: Path) -> None:
    """A home whose folder cannot exist (here: below a regular file, which even root cannot make a folder of;
    a guest account whose home does not exist is the same): one line says nothing will be saved and what to
    do; the restore finds no files without a note of its own; the autosave writes nothing and never retries."""
    (tmp_path / "file").write_text("a regular file")
    document = Document(tmp_path / "file" / "lighting-lab")
    note = document.check_home()
    assert note is not None and "Nothing will be saved" in note and "LIGHTING_LAB_HOME" in note, note
    assert "\n" not in note and document.unwritable_home == note
    assert document.restore_session() is None, "no second note for files that cannot be there"
    edit(document, 7.0)
    assert document.save_session() is False
    assert document.autosave_error is None, "said once at start, not as a failing autosave retried for ever"
    assert (tmp_path / "file").read_text() == "a regular file"


def test_a_read_only_home_restores_its_session_and_saves_nothing(tmp_path: Path,
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """A locked lab account: the home holds last term's session but cannot be written (a read-only file
    system: EROFS, which holds for root too). The session comes back; nothing in the folder changes."""
    home = tmp_path / "home"
    document = restarted(home)
    edit(document, 9.0)
    before = {file.name: file.read_bytes() for file in home.iterdir()}

    def read_only(*_args: object, **_kwargs: object) -> object:
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(document_module.tempfile, "NamedTemporaryFile", read_only)
    document = Document(home)
    assert "Read-only file system" in str(document.check_home())
    assert document.restore_session() is None
    assert document.scene.material.front.shininess == 9.0, "the session is restored"
    edit(document, 10.0)
    assert {file.name: file.read_bytes() for file in home.iterdir()} == before
    assert document.autosave_error is None


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes are POSIX")
@pytest.mark.parametrize(("kind", "needle"), [("fifo", "is a named pipe (FIFO), not a preset file"),
                                              ("device", "is a character device, not a preset file"),
                                              ("folder", "is a folder, not a preset file"),
                                              ("loop", "is a symbolic link loop")])
def test_a_session_whose_file_is_now_no_file_says_so_and_keeps_the_scene_untitled(tmp_path: Path, kind: str,
                                                                                   needle: str) -> None:
    home, lesson, record = a_session(tmp_path)
    target = tmp_path / f"{kind}.json"
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    elif kind == "loop":
        target.symlink_to(target.name)
    else:
        target = Path(os.devnull)
    (home / "session.json").write_text(json.dumps({**record, "path": str(target)}))
    document = Document(home)
    note = document.restore_session() or ""
    assert f"path: '{target}' {needle}" in note and "the scene is kept, untitled" in note, note
    assert "\n" not in note and document.path is None and document.scene.material.front.shininess == 9.0
    assert document.replaces_work, "an untitled scene of one's own: another open asks first"
