"""Tier 1 and 5: File > Import GL program… and Import trace… without a window: the dialog's form becomes a request,
the UI's importer (app/ui/importing.py) runs it off the calling thread and opens the result as an untitled scene
after the unsaved-changes question; a failure leaves the scene as it was. Save As of an imported scene copies its
mesh files into the folder it saves to, never over another file and all or nothing. The GL tests build a tiny
freeglut program and run it under apitrace on an Xvfb of their own (tests/toolchain.py)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from app.core import actions, presets
from app.core.document import Document
from app.core.model import MESH_FILE, Materials, Scene, SceneObject, Shape, opengl_defaults
from app.core.state import ImportRequest, LabState
from app.ui import commands
from app.ui.importing import Importer
from tests.toolchain import build_sphere_program, toolchain_unavailable, xvfb_display


@pytest.fixture(scope="module")
def sphere_program(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return build_sphere_program(tmp_path_factory.mktemp("program"))


@pytest.fixture(scope="module")
def display() -> Iterator[str]:
    with xvfb_display() as name:
        yield name


@pytest.fixture
def state(tmp_path: Path) -> LabState:
    return LabState(Document(tmp_path / "home"))


def run_import(state: LabState, seconds: float = 120.0) -> None:
    """Step the importer as the host does each frame until the import the state asks for has ended."""
    importer = Importer(lambda: None)
    importer.follow(state)
    assert importer.running and state.importing is not None
    deadline = time.monotonic() + seconds  # a hang guard: the sphere takes about 2 s
    while importer.running and time.monotonic() < deadline:
        time.sleep(0.05)
        importer.follow(state)
    assert not importer.running and state.importing is None


def import_program(state: LabState, command: str, display: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DISPLAY", display)
    actions.ask_import_program(state)
    assert state.import_form is not None
    state.import_form.command = command
    assert actions.request_import(state) and state.import_form is None
    run_import(state)


def test_an_import_opens_the_programs_frame_as_an_untitled_scene_from_the_home_folder(
        state: LabState, sphere_program: Path, display: str, monkeypatch: pytest.MonkeyPatch) -> None:
    before = state.document.number
    import_program(state, str(sphere_program), display, monkeypatch)
    assert state.status == "Imported 1 object from sphere", state.status
    assert state.document.path is None and not state.document.dirty and state.document.number != before
    assert state.document.name == "sphere, frame 1"
    [item] = state.scene.objects
    assert item.shape.kind == MESH_FILE and item.shape.path == "sphere-1.obj"
    folder = Path(state.scene.folder)
    assert folder.parent == state.document.home / "imports" and folder.name.startswith("sphere-")
    assert sorted(p.name for p in folder.iterdir()) == ["sphere-1.obj", "sphere.json"]
    assert presets.load(folder / "sphere.json") == state.scene
    assert any(m.text.startswith("Importing sphere:") for m in state.messages), "the progress was on the status line"
    actions.undo(state)
    assert state.scene == opengl_defaults(), "the scene before is one undo away"


def test_an_import_asks_before_replacing_unsaved_work(state: LabState, sphere_program: Path, display: str,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    state.scene.material.front.shininess = 77.0
    state.document.commit_edit()
    import_program(state, str(sphere_program), display, monkeypatch)
    assert state.question is not None and state.scene.material.front.shininess == 77.0
    actions.answer(state, "discard")
    assert state.scene.objects[0].shape.kind == MESH_FILE and state.status == "Imported 1 object from sphere"


def test_a_program_without_gl_leaves_the_scene_and_says_why_in_one_line(state: LabState, display: str,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    if shutil.which("apitrace") is None:
        toolchain_unavailable("apitrace is not installed (Debian: apt install apitrace)")
    state.scene.material.front.shininess = 5.0
    before = state.scene.copy()
    import_program(state, "/bin/true", display, monkeypatch)
    assert state.scene == before and state.question is None and state.document.path is None
    assert state.status.startswith("Not imported: true ended (exit code 0) without making a GL context")
    assert "\n" not in state.status
    imports = state.document.home / "imports"
    assert not imports.exists() or not any(imports.iterdir()), "a failed import leaves no folder behind"


def test_import_trace_imports_the_chosen_trace(state: LabState, sphere_program: Path, display: str,
                                               tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    trace = tmp_path / "sphere.trace"
    process = subprocess.Popen(["apitrace", "trace", "-o", str(trace), str(sphere_program)],
                               env={**os.environ, "DISPLAY": display}, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)
    time.sleep(3.0)  # its first frame is drawn within a second here
    os.killpg(process.pid, signal.SIGTERM)  # the program too, whose tracer then writes the trace
    process.wait(timeout=30)
    actions.ask_import_trace(state)
    assert state.wants_path == "trace"
    actions.chosen_path(state, str(trace))
    assert state.import_request == ImportRequest(trace=str(trace))
    monkeypatch.setenv("DISPLAY", display)  # glretrace replays on it
    run_import(state)
    assert state.status == "Imported 1 object from sphere", state.status
    assert Path(state.scene.folder).name.startswith("sphere-") and state.document.path is None


def test_the_not_carried_lines_go_to_the_messages_and_the_status_line_sums_them_up(state: LabState,
                                                                                    tmp_path: Path) -> None:
    preset = tmp_path / "teapots.json"
    presets.save(opengl_defaults(), preset)
    lines = ["glFog: fog is not drawn", "glLineWidth: lines are not drawn"]
    actions.open_imported(state, preset, "teapots", 12, lines)
    assert state.status == "Imported 12 objects from teapots; 2 things not carried (see Messages)"
    texts = [m.text for m in state.messages]
    assert texts[-3:] == [f"Not carried from teapots: {line}" for line in lines] + [state.status]


def test_the_dialog_refuses_what_it_cannot_run_and_browse_fills_the_command_line(state: LabState) -> None:
    actions.ask_import_program(state)
    form = state.import_form
    assert form is not None and (form.frame, form.timeout_s) == (1, 30.0)
    assert not actions.request_import(state) and "Browse" in form.problem
    form.command = "'./unclosed"
    assert not actions.request_import(state) and "quotes" in form.problem
    form.command, form.frame = "./teapots", 0
    assert not actions.request_import(state) and "from 1" in form.problem
    form.frame, form.timeout_s = 2, 0.0
    assert not actions.request_import(state) and "above 0" in form.problem
    assert state.import_request is None and state.import_form is form
    actions.browse_program(state)
    actions.chosen_path(state, "/opt/GL demos/teapots")
    assert form.command == "'/opt/GL demos/teapots'" and not form.problem
    form.command += " --big"
    form.timeout_s = 12.0
    assert actions.request_import(state) and state.import_form is None
    assert state.import_request == ImportRequest(argv=("/opt/GL demos/teapots", "--big"), frame=2, timeout_s=12.0)


def test_the_file_menu_has_both_imports_and_they_wait_while_one_runs(state: LabState) -> None:
    items = [c for c in commands.COMMANDS if c.menu == "File"]
    ids = [c.id for c in items]
    assert ids.index("file.open") < ids.index("file.import_program") < ids.index("file.import_trace")
    for command in (commands.BY_ID["file.import_program"], commands.BY_ID["file.import_trace"]):
        assert command.enabled is not None and command.enabled(state, None)  # type: ignore[arg-type]
        state.importing = "teapots"
        assert not command.enabled(state, None)  # type: ignore[arg-type]
        state.importing = None


# ---- Save As of a scene whose mesh files are elsewhere ----


def imported_like(tmp_path: Path) -> tuple[Path, Path]:
    """An untitled scene as an import leaves it: a preset in a folder of its own with an OBJ beside it, and one in
    a subfolder that names an MTL."""
    folder = tmp_path / "imports" / "two-20250101-000000"
    (folder / "meshes").mkdir(parents=True)
    (folder / "two-1.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n")
    (folder / "meshes" / "two-2.obj").write_text("mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                                 "usemtl red\nf 1//1 2//1 3//1\n")
    (folder / "meshes" / "two.mtl").write_text("newmtl red\nKd 1 0 0\n")
    scene = opengl_defaults()
    scene.objects = [SceneObject(name="one", shape=Shape(kind=MESH_FILE, path="two-1.obj")),
                     SceneObject(name="two", shape=Shape(kind=MESH_FILE, path="meshes/two-2.obj", part="red"),
                                 material=Materials())]
    preset = folder / "two.json"
    presets.save(scene, preset)
    return folder, preset


def opened_untitled(state: LabState, preset: Path) -> Scene:
    state.document.open_untitled(preset)
    assert state.document.path is None and state.scene.folder == str(preset.parent)
    return state.scene


def test_save_as_copies_the_mesh_files_into_the_folder_and_the_preset_loads_there(state: LabState,
                                                                                   tmp_path: Path) -> None:
    folder, preset = imported_like(tmp_path)
    opened_untitled(state, preset)
    target = tmp_path / "class" / "week 3"
    target.mkdir(parents=True)
    (target / "two-1.obj").write_bytes((folder / "two-1.obj").read_bytes())  # the same file there already: kept
    assert actions.save_to(state, target / "lesson.json"), state.status
    for name in ("two-1.obj", "meshes/two-2.obj", "meshes/two.mtl"):
        assert (target / name).read_bytes() == (folder / name).read_bytes(), name
    loaded = presets.load(target / "lesson.json")
    assert loaded == state.scene and loaded.folder == str(target)
    assert state.document.path == (target / "lesson.json").resolve() and state.scene.folder == str(target)
    assert sorted(p.name for p in target.rglob("*")) == ["lesson.json", "meshes", "two-1.obj", "two-2.obj",
                                                         "two.mtl"], "no temporary file is left"


def test_save_as_never_copies_over_another_file_and_then_writes_nothing(state: LabState, tmp_path: Path) -> None:
    _folder, preset = imported_like(tmp_path)
    opened_untitled(state, preset)
    target = tmp_path / "elsewhere"
    (target / "meshes").mkdir(parents=True)
    (target / "meshes" / "two-2.obj").write_text("# another mesh of that name\n")
    assert not actions.save_to(state, target / "lesson.json")
    assert state.error is not None and "\n" not in state.error
    assert "meshes/two-2.obj is already in" in state.error and "nothing was saved" in state.error
    assert sorted(str(p.relative_to(target)) for p in target.rglob("*")) == ["meshes", "meshes/two-2.obj"], \
        "nothing written: not two-1.obj (checked first), not the preset"
    assert (target / "meshes" / "two-2.obj").read_text() == "# another mesh of that name\n"
    assert state.document.path is None and state.scene.folder == str(preset.parent)


def test_a_save_that_fails_after_the_copies_removes_them(state: LabState, tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    _folder, preset = imported_like(tmp_path)
    opened_untitled(state, preset)
    target = tmp_path / "full disk"
    target.mkdir()

    def disk_full(scene: Scene, path: object) -> None:
        raise presets.PresetError(str(path), "", "cannot be written (No space left on device)")

    monkeypatch.setattr(presets, "save", disk_full)
    assert not actions.save_to(state, target / "lesson.json")
    assert state.error is not None and "No space left" in state.error
    assert list(target.iterdir()) == [], "the copied mesh files and their folder are gone again"


def test_an_untitled_imported_scene_finds_its_mesh_files_after_a_restart(state: LabState, tmp_path: Path) -> None:
    _folder, preset = imported_like(tmp_path)
    opened_untitled(state, preset)
    restarted = Document(state.document.home)
    assert restarted.restore_session() is None
    assert restarted.path is None and restarted.scene == state.scene
    assert restarted.scene.folder == str(preset.parent), "the session keeps an untitled scene's folder"
