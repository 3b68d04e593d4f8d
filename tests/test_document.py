"""Pure: the document behind the app — undo/redo, unsaved changes, files, and the session that
survives closing or a crash."""

from __future__ import annotations

import json

import pytest

from app.core import presets
from app.core.document import MAX_RECENT, MAX_UNDO, Document
from app.core.model import opengl_defaults


def test_edits_become_undo_steps_and_redo_is_cleared_by_a_new_edit(tmp_path) -> None:
    document = Document(tmp_path)
    assert not document.commit_edit()  # nothing changed
    document.scene.material.front.shininess = 10.0
    assert document.commit_edit()
    document.scene.material.front.shininess = 20.0
    document.commit_edit()
    assert document.undo() and document.scene.material.front.shininess == 10.0
    assert document.undo() and document.scene.material.front.shininess == 0.0
    assert not document.undo()
    assert document.redo() and document.scene.material.front.shininess == 10.0
    document.scene.lights[2].enabled = True
    document.commit_edit()
    assert not document.redo()


def test_undo_history_is_bounded(tmp_path) -> None:
    document = Document(tmp_path)
    for step in range(MAX_UNDO + 20):
        document.scene.material.front.shininess = float(step % 128) + 0.5 * (step // 128)
        document.commit_edit()
    steps = 0
    while document.undo():
        steps += 1
    assert steps == MAX_UNDO


def test_a_broken_preset_changes_nothing(tmp_path) -> None:
    document = Document(tmp_path)
    document.scene.material.front.shininess = 42.0
    document.commit_edit()
    before = document.scene.copy()
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "lighting-lab-preset", "version": 1, "material": {"front": {"shinyness": 3}}}')
    with pytest.raises(presets.PresetError, match="did you mean 'shininess'"):
        document.open(bad)
    assert document.scene == before and document.path is None
    assert document.undo() and document.scene.material.front.shininess == 0.0  # the history is intact


def test_dirty_title_save_and_reopen(tmp_path) -> None:
    document = Document(tmp_path / "home")
    assert not document.dirty and document.title.startswith("OpenGL defaults")
    document.scene.shape.kind = "teapot"
    assert document.dirty and document.title.endswith("* — Lighting Lab")
    with pytest.raises(presets.PresetError, match="Save As"):
        document.save()
    target = tmp_path / "lesson.json"
    document.save(target)
    assert not document.dirty and document.path == target.resolve()
    assert presets.load(target) == document.scene
    again = Document(tmp_path / "other-home")
    again.open(target)
    assert again.scene == document.scene and not again.dirty
    assert again.settings.recent_files == [str(target.resolve())]


def test_recent_files_newest_first_without_duplicates(tmp_path) -> None:
    document = Document(tmp_path)
    paths = [tmp_path / f"p{i}.json" for i in range(MAX_RECENT + 3)]
    for path in paths:
        presets.save(opengl_defaults(), path)
        document.open(path)
    document.open(paths[0])
    recent = document.settings.recent_files
    assert recent[0] == str(paths[0].resolve()) and len(recent) == MAX_RECENT and len(set(recent)) == MAX_RECENT


def test_the_session_survives_a_restart_with_its_unsaved_changes(tmp_path) -> None:
    home = tmp_path / "home"
    target = tmp_path / "scene.json"
    first = Document(home)
    first.save(target)
    first.scene.material.front.shininess = 64.0
    first.settings.ui_scale = 2.0
    first.commit_edit()  # autosaves, as after every edit: a crash now loses nothing
    second = Document(home)
    assert second.restore_session() is None
    assert second.scene.material.front.shininess == 64.0
    assert second.path == target.resolve() and second.dirty  # still unsaved against its file
    assert second.settings.ui_scale == 2.0


def test_a_damaged_session_is_reported_and_the_defaults_are_kept(tmp_path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "session.json").write_text('{"format": "lighting-lab-preset", "version": 1, "lights": 7}')
    (home / "settings.json").write_text("{ broken")
    document = Document(home)
    note = document.restore_session()
    assert note is not None and "could not" in note and "\n" not in note
    assert document.scene == opengl_defaults()


def test_saving_the_session_never_touches_the_users_files(tmp_path) -> None:
    home = tmp_path / "home"
    document = Document(home)
    target = tmp_path / "mine.json"
    document.save(target)
    original = target.read_bytes()
    document.scene.material.front.shininess = 5.0
    document.commit_edit()
    assert target.read_bytes() == original
    assert json.loads((home / "session.json").read_text())["scene"]["material"]["front"]["shininess"] == 5.0


def test_save_as_suggests_the_files_name_or_the_scenes_name_as_a_file_name(tmp_path) -> None:
    document = Document(tmp_path / "home")
    document.scene.name = ""
    assert document.suggested_file_name == "scene.json"
    document.scene.name = "5 · Highlight size: shininess 100"
    assert document.suggested_file_name == "5-highlight-size-shininess-100.json"
    document.scene.name = "../../etc/passwd"  # never a path
    assert document.suggested_file_name == "etc-passwd.json"
    document.save(tmp_path / "mine.json")
    assert document.suggested_file_name == "mine.json"
