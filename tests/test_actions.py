"""Tier 1: the UI-free actions on a LabState (open, save, the unsaved-changes question, quit, folders),
and the command table that drives the menus, the keys and F1."""

from __future__ import annotations

from pathlib import Path

import pytest

from app.core import actions, analysis, presets
from app.core.document import Document
from app.core.model import opengl_defaults
from app.core.state import LabState, Pin
from tests.conftest import PRESETS


@pytest.fixture
def state(tmp_path: Path) -> LabState:
    return LabState(Document(tmp_path / "home"))


def a_preset(tmp_path: Path, name: str, shininess: float = 10.0) -> Path:
    scene = opengl_defaults()
    scene.name, scene.material.front.shininess = name, shininess
    path = tmp_path / f"{name}.json"
    presets.save(scene, path)
    return path


def edit(state: LabState) -> None:
    state.scene.material.front.shininess = 77.0
    state.document.commit_edit()


def test_open_sets_the_scene_and_a_broken_file_leaves_it_with_one_line(state: LabState, tmp_path: Path) -> None:
    good = a_preset(tmp_path, "good")
    assert actions.open_preset(state, good) and state.scene.name == "good"
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "lighting-lab-preset", "version": 1, "material": {"front": {"shininess": 300}}}')
    assert not actions.open_preset(state, broken)
    assert state.scene.name == "good" and state.error is not None and "\n" not in state.error
    assert "material.front.shininess" in state.error


def test_guard_asks_only_when_something_is_unsaved(state: LabState, tmp_path: Path) -> None:
    first, second = a_preset(tmp_path, "first"), a_preset(tmp_path, "second")
    actions.open_guarded(state, first)
    assert state.question is None and state.scene.name == "first"
    edit(state)
    actions.open_guarded(state, second)
    assert state.question is not None and state.question.can_save and state.scene.name == "first"
    actions.answer(state, "cancel")
    assert state.question is None and state.scene.material.front.shininess == 77.0
    actions.open_guarded(state, second)
    actions.answer(state, "discard")
    assert state.scene.name == "second"


def test_answer_save_saves_then_goes_on(state: LabState, tmp_path: Path) -> None:
    first, second = a_preset(tmp_path, "first"), a_preset(tmp_path, "second")
    actions.open_preset(state, first)
    edit(state)
    actions.open_guarded(state, second)
    actions.answer(state, "save")
    assert presets.load(first).material.front.shininess == 77.0 and state.scene.name == "second"


def test_save_without_a_file_asks_for_a_path_and_the_answer_saves(state: LabState, tmp_path: Path) -> None:
    assert not actions.save(state) and state.wants_path == "save"
    actions.chosen_path(state, str(tmp_path / "new"))
    assert state.wants_path is None and (tmp_path / "new.json").is_file()
    assert state.document.path == (tmp_path / "new.json").resolve()


def test_cancelling_a_path_changes_nothing(state: LabState) -> None:
    actions.ask_open(state)
    assert state.wants_path == "open"
    actions.chosen_path(state, None)
    assert state.wants_path is None and state.error is None and state.scene == opengl_defaults()


def test_quit_asks_only_for_a_named_file_with_unsaved_changes(state: LabState, tmp_path: Path) -> None:
    assert actions.request_quit(state) and state.exit_requested
    state.exit_requested = False
    actions.open_preset(state, a_preset(tmp_path, "named"))
    edit(state)
    assert not actions.request_quit(state) and state.question is not None and not state.exit_requested
    actions.answer(state, "discard")
    assert state.exit_requested and actions.request_quit(state)


def test_preset_folders_are_added_once_remembered_and_removed(state: LabState, tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    folder.mkdir()
    assert actions.add_preset_folder(state, folder) and actions.add_preset_folder(state, folder)
    assert state.preset_folders() == [folder.resolve()]
    assert not actions.add_preset_folder(state, tmp_path / "missing") and "is not a folder" in (state.error or "")
    actions.remove_preset_folder(state, folder.resolve())
    assert state.preset_folders() == []


def test_the_command_table_has_unique_ids_and_keys_and_f1_lists_every_key() -> None:
    pytest.importorskip("imgui_bundle")
    from app.ui import commands

    ids = [command.id for command in commands.COMMANDS]
    assert len(ids) == len(set(ids))
    keys = [keys for command in commands.COMMANDS for keys in command.keys]
    assert len(keys) == len(set(keys)), "two commands share a key"
    listed = dict(commands.keys_help())
    for command in commands.COMMANDS:
        if command.keys:
            assert listed[command.key_label] == command.meaning and command.text in command.meaning
    assert {command.menu for command in commands.COMMANDS} <= {"File", "Edit", "Terms", "View", "Views", "Help", None}
    labels = {keys.label for keys in keys}
    assert {"Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+Y", "F11", "F12", "F1", "Tab", "1", "Shift+7", "0"} <= labels


def test_every_view_of_the_registry_has_a_command_with_a_key_and_a_menu_item_and_esc_returns_to_the_lit_picture(
        state: LabState) -> None:
    """Derived from VIEWS: a view added to the registry gets its View > Views item and its key (F1 lists it)."""
    pytest.importorskip("imgui_bundle")
    from app.ui import commands
    from app.ui.views import VIEWS

    listed = dict(commands.keys_help())
    for spec in VIEWS:
        shows = [c for c in commands.COMMANDS if c.id == f"view.show.{spec.title}"]
        assert len(shows) == 1, f"{spec.title} has no command of its own"
        command = shows[0]
        assert command.menu == "Views" and command.label == spec.title
        assert command.keys, f"{spec.title} has no key (Ctrl+1…Ctrl+9 are taken): give the views another row of keys"
        assert listed[command.key_label] == f"Show view: {spec.title}"
        shown: list[str] = []
        command.run(state, _Shell(shown))
        assert shown == [spec.title]
    back = commands.BY_ID["picture.lit"]
    assert back.key_label == "Esc" and listed["Esc"] == "Back to the lit picture"
    assert back.enabled is not None and not back.enabled(state, _Shell([]))
    state.views.picture = "split"
    assert back.enabled(state, _Shell([]))
    back.run(state, _Shell([]))
    assert state.views.picture == "normal"


class _Shell:
    """The shell with only show_view: what a view's command needs."""

    def __init__(self, shown: list[str]) -> None:
        self.shown = shown

    def show_view(self, title: str) -> None:
        self.shown.append(title)


def test_adding_a_symbolic_link_loop_as_a_folder_says_so_in_one_line(state: LabState, tmp_path: Path) -> None:
    loop = tmp_path / "loop"
    loop.symlink_to(tmp_path / "loop")
    assert not actions.add_preset_folder(state, f"{loop}\nsecond line")
    assert state.error is not None and "\n" not in state.error and "is not a folder" in state.error
    assert state.preset_folders() == []


def lesson(name: str) -> Path:
    from app.core.presets import preset_files
    from app.core.resources import presets_dir

    return next(path for path in preset_files(presets_dir()) if path.stem.startswith(name))


def test_orbiting_or_a_new_view_never_asks_and_undo_brings_the_scene_back(state: LabState, tmp_path: Path) -> None:
    first, second = a_preset(tmp_path, "first"), a_preset(tmp_path, "second")
    actions.open_preset(state, first)
    state.scene.camera.eye = [3.0, 1.0, 2.0]  # an orbit
    state.scene.shape.kind, state.scene.view.shading = "teapot", "per_vertex"
    state.document.commit_edit()
    turned = state.scene.copy()
    actions.open_guarded(state, second)
    assert state.question is None and state.scene.name == "second"
    assert state.document.undo()
    assert state.scene == turned and state.document.path == first.resolve() and state.document.dirty
    assert state.document.redo() and state.scene.name == "second" and state.document.path == second.resolve()


def test_a_lessons_copy_never_asks_its_edits_stay_one_undo_away(state: LabState) -> None:
    actions.open_guarded(state, lesson("03"), shipped=True)
    state.scene.lights[0].position = [0.5, 0.5, 1.0, 0.0]  # a dragged light: more than the view
    state.document.commit_edit()
    dragged = state.scene.copy()
    assert state.document.lesson and not state.document.only_view_changed
    actions.open_guarded(state, lesson("04"), shipped=True)
    assert state.question is None and state.scene.name.startswith("4")
    assert state.document.undo() and state.scene == dragged and state.document.lesson
    assert state.document.path is None


def test_the_teachers_own_file_still_asks_before_its_lighting_edits_are_replaced(state: LabState,
                                                                                  tmp_path: Path) -> None:
    first = a_preset(tmp_path, "first")
    actions.open_preset(state, first)
    edit(state)
    actions.open_guarded(state, lesson("04"), shipped=True)
    assert state.question is not None and state.scene.name == "first"
    actions.answer(state, "discard")
    assert state.scene.name.startswith("4") and state.document.undo()
    assert state.scene.material.front.shininess == 77.0 and state.document.path == first.resolve()


def test_an_untitled_scene_of_ones_own_asks_a_saved_one_stops_being_a_lesson(state: LabState, tmp_path: Path) -> None:
    edit(state)  # GL's defaults, edited: kept nowhere else
    actions.open_guarded(state, lesson("04"), shipped=True)
    assert state.question is not None
    actions.answer(state, "cancel")
    actions.open_preset(state, lesson("04"), shipped=True)
    edit(state)
    assert not state.document.replaces_work
    state.document.save(tmp_path / "mine.json")
    edit(state)
    state.scene.material.front.shininess = 5.0
    assert not state.document.lesson and state.document.replaces_work


def test_the_session_remembers_that_the_scene_is_a_lessons_copy(tmp_path: Path) -> None:
    state = LabState(Document(tmp_path / "home"))
    actions.open_preset(state, lesson("04"), shipped=True)
    edit(state)
    restored = Document(tmp_path / "home")
    restored.restore_session()
    assert restored.lesson and restored.dirty and not restored.replaces_work and restored.notes == []


def test_reset_to_defaults_from_a_lesson_makes_an_untitled_scene_that_asks(state: LabState, tmp_path: Path) -> None:
    actions.open_preset(state, lesson("05"), shipped=True)
    actions.reset_to_defaults(state)
    assert state.document.path is None and not state.document.lesson and not state.document.dirty
    for light in state.scene.lights:  # eight lights configured on the defaults: the user's own work
        light.enabled, light.diffuse = True, [0.2, 0.4, 0.6, 1.0]
    state.document.commit_edit()
    actions.open_guarded(state, lesson("06"), shipped=True)
    assert state.question is not None and state.scene.lights[7].enabled
    actions.answer(state, "cancel")
    restored = Document(tmp_path / "home")  # the session keeps it the user's own: still asks after a restart
    restored.restore_session()
    assert not restored.lesson and restored.replaces_work


def test_reset_from_a_file_leaves_the_file_alone_and_undo_brings_it_back(state: LabState, tmp_path: Path) -> None:
    first = a_preset(tmp_path, "first")
    actions.open_preset(state, first)
    edit(state)
    actions.reset_to_defaults(state)
    assert state.document.path is None and state.scene == opengl_defaults()
    actions.save(state)
    assert state.wants_path == "save" and presets.load(first).name == "first"  # Save asks for a new file
    actions.undo(state)
    assert state.document.path == first.resolve() and state.scene.material.front.shininess == 77.0


def test_the_status_line_follows_undo_redo_and_reset(state: LabState, tmp_path: Path) -> None:
    actions.open_preset(state, a_preset(tmp_path, "first"))
    assert state.status.startswith("Opened first.json")
    edit(state)
    actions.undo(state)
    assert "Opened" not in state.status and state.status.startswith("Undone: first.json")
    actions.redo(state)
    assert state.status.startswith("Redone: first.json")
    actions.reset_to_defaults(state)
    assert state.status.startswith("Reset to OpenGL defaults")
    actions.redo(state)
    assert state.status == "Nothing to redo"


@pytest.mark.parametrize("bad", ["broken", "missing", "folder"])
def test_a_drop_or_recent_that_cannot_be_read_says_why_and_asks_nothing(state: LabState, tmp_path: Path,
                                                                      bad: str) -> None:
    path = tmp_path / f"{bad}.json"
    if bad == "broken":
        path.write_text('{"format": "lighting-lab-preset", "version": 1, "material": {"front": {"shininess": 300}}}')
    elif bad == "folder":
        path.mkdir()
    edit(state)  # unsaved work: a readable file would ask first
    actions.open_guarded(state, path)
    assert state.question is None and state.error is not None and "\n" not in state.error
    assert state.status.startswith("Not opened") and state.scene.material.front.shininess == 77.0
    actions.open_guarded(state, a_preset(tmp_path, "good"))
    assert state.question is not None, "a file that can be read still asks"


def a_pin(z: float = 1.0) -> Pin:
    return Pin([0.0, 0.0, z], [0.0, 0.0, 1.0], "front")


def test_pins_belong_to_the_surface_they_were_put_on(state: LabState) -> None:
    """Pins on lesson 11's sphere, then lesson 10's plane: no old pin is shown or read out there (no vectors, no
    "outside the cone"); undo back to the sphere shows them again."""
    lessons = PRESETS / "lessons"
    actions.open_preset(state, lessons / "11-light-behind-surface.json", shipped=True)
    actions.pin_point(state, a_pin())
    actions.pin_point(state, Pin([0.6, 0.0, 0.8], [0.6, 0.0, 0.8], "front"))
    assert len(state.pins) == 2 and state.pin is state.lens.pins[1]
    actions.open_preset(state, lessons / "10-spot-per-fragment.json", shipped=True)
    assert state.pins == [] and state.pin is None
    readout = analysis.pinned_readout(state.scene, state.pin)
    assert readout is None
    actions.undo(state)
    assert state.scene.shape.kind == "sphere" and len(state.pins) == 2
    actions.redo(state)
    assert state.pins == []
    actions.pin_point(state, a_pin(0.0))  # a pin on the plane: the sphere's go
    assert len(state.pins) == 1 and len(state.lens.pins) == 1
    actions.undo(state)
    assert state.pins == []


def test_another_object_or_mesh_hides_the_pins_and_undo_shows_them(state: LabState) -> None:
    actions.pin_point(state, a_pin())
    for change in ("object", "tessellation"):
        if change == "object":
            state.scene.shape.kind = "torus"
        else:
            state.scene.shape.tessellation += 8
        assert state.pins == [] and state.pin is None, change
        state.document.commit_edit()
        actions.undo(state)
        assert len(state.pins) == 1 and state.pin is not None, change


def test_pins_stay_through_edits_of_the_same_surface_and_at_most_nine(state: LabState) -> None:
    for k in range(actions.MAX_PINS + 1):
        actions.pin_point(state, a_pin(1.0 - 0.01 * k))
    edit(state)
    state.scene.camera.eye = [1.0, 2.0, 3.0]
    assert len(state.pins) == actions.MAX_PINS and state.lens.active_pin == actions.MAX_PINS - 1
    assert state.pins[0].position[2] == pytest.approx(0.99)  # the first went
    assert state.wants_view == ("Probe", "Plots")
    actions.clear_pins(state)
    assert state.pins == [] and state.pin is None
