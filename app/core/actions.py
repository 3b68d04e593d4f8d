"""What the user can do to the lab, without any UI: open, save, guard unsaved changes, quit, preset folders.

Pure core: must not import moderngl, glfw or imgui_bundle. An action that needs the user says so in the
LabState (`question`, `wants_path`, `error`, `status`) and the UI asks; no action opens a dialog itself.
"""

from __future__ import annotations

import copy
import functools
import os
import shlex
import time
from collections.abc import Callable
from pathlib import Path

from app.core import presets, term_switches
from app.core.files import one_line
from app.core.i18n import _, lesson_text, ngettext
from app.core.model import (
    MESH_COLORS,
    MESH_FILE,
    Materials,
    Scene,
    SceneObject,
    Shape,
    Step,
    VertexColor,
    check_object_count,
    object_title,
)
from app.core.resources import presets_dir
from app.core.state import ImportForm, ImportRequest, LabState, Lens, Pin, Question

MAX_PINS = 9  # a tenth pin replaces the first


def open_preset(state: LabState, path: str | os.PathLike[str], shipped: bool = False) -> bool:
    """Open a preset now; on failure the loader's one-line message is the error and the scene stays."""
    document = state.document
    opener = document.open_shipped if shipped else document.open
    done = _("Opened {name}").format(name=Path(path).name)
    ok = _file_action(state, lambda: opener(Path(path)), done, _("Not opened"))
    if ok:
        state.switches.forget()
    return ok


def open_guarded(state: LabState, path: str | os.PathLike[str], shipped: bool = False) -> None:
    """Open a preset, after asking if unsaved changes would be lost (a click in the browser, a drop, Recent).
    The file is read first: one that cannot be opened gives its one-line error and no question."""
    if state.document.replaces_work:
        try:
            presets.load(path)
        except presets.PresetError as error:
            failed = _("Not opened")
            state.error = str(error)
            state.status = f"{failed}: {error}"
            return
    guard(state, lambda: open_preset(state, path, shipped))


def ask_open(state: LabState) -> None:
    """File > Open: ask for a file (after the unsaved-changes question, if any)."""
    guard(state, lambda: setattr(state, "wants_path", "open"))


def save(state: LabState, then: Callable[[], object] | None = None) -> bool:
    """Save into the scene's file; with no file yet, ask for one (Save As). `then` runs after a save that
    had to ask first (the file is read-only or changed on disk) and was agreed to."""
    if state.document.path is None:
        state.wants_path = "save"
        return False
    return save_to(state, state.document.path, then=then)


def save_to(state: LabState, path: str | os.PathLike[str], overwrite: bool = False,
            then: Callable[[], object] | None = None) -> bool:
    """Save into `path`. Onto a read-only file, or onto the scene's file after it changed on disk since it
    was opened or saved, nothing is written yet: the question asks, and Overwrite saves (then runs `then`)."""
    target = os.fsdecode(path)
    question = None if overwrite else state.document.save_question(target)
    if question is not None:
        def overwrite_then() -> None:
            if save_to(state, target, overwrite=True) and then is not None:
                then()

        state.question = Question(question, overwrite_then, can_save=False, proceed="overwrite")
        state.status = _("Not saved yet: {question}").format(question=question)
        return False
    done = _("Saved {path}").format(path=target)
    return _file_action(state, lambda: state.document.save(target), done, _("Not saved"))


def ask_save_as(state: LabState) -> None:
    state.wants_path = "save"


def ask_export_web(state: LabState) -> None:
    """File > Export web page…: ask for the .html file; the answer writes it."""
    state.wants_path = "web"


def export_web(state: LabState, path: str | os.PathLike[str]) -> bool:
    """Write the scene as one self-contained web page (app.core.web_page) in the app's language, its #figure the
    size `render` draws; a problem is the one-line error, and no file is half-written."""
    from app.core import web_page

    target = os.fsdecode(path)
    document = state.document
    source = document.path.name if document.path is not None else document.suggested_file_name
    try:
        web_page.write_page(state.scene, target, web_page.picture_size(state.scene), source)
    except (web_page.WebPageError, OSError) as error:
        reason = error.strerror if isinstance(error, OSError) and error.strerror else str(error)
        state.error = one_line(_("Not exported: {reason}").format(reason=reason))
        state.status = state.error
        return False
    state.status = one_line(_("Exported the web page {path}: it works offline in any browser with WebGL2").format(
        path=target))
    return True


def ask_export_results(state: LabState) -> None:
    """File > Export results…: ask for the .csv file; the answer writes it."""
    state.wants_path = "results"


def export_results(state: LabState, path: str | os.PathLike[str]) -> bool:
    """Write every answered challenge of the results file (the config folder's results.jsonl) as CSV."""
    from app.core import challenges, practice
    from app.core.document import home_dir
    from app.core.files import atomic_write_bytes

    target = os.fsdecode(path)
    try:
        text = (home_dir() / practice.RESULTS_FILE).read_text(encoding="utf-8")
    except FileNotFoundError:
        text = ""
    except OSError as error:
        state.error = one_line(_("Not exported: {reason}").format(reason=error.strerror or error))
        return False
    rows = challenges.read_results(text)
    try:
        atomic_write_bytes(target, challenges.results_csv(rows).encode("utf-8"))
    except OSError as error:
        state.error = one_line(_("Not exported: {reason}").format(reason=error.strerror or error))
        state.status = state.error
        return False
    state.status = one_line(ngettext("Exported {count} answered challenge to {path}",
                                     "Exported {count} answered challenges to {path}", len(rows)).format(
        count=len(rows), path=target))
    return True


def chosen_path(state: LabState, path: str | None) -> None:
    """The answer to `wants_path`: a file or folder, or None if the user cancelled."""
    kind, state.wants_path = state.wants_path, None
    if not path:
        return
    if kind == "open":
        open_preset(state, path)
    elif kind == "save":
        save_to(state, path if path.endswith(".json") else path + ".json")
    elif kind == "folder":
        add_preset_folder(state, path)
    elif kind == "compare":
        compare_with_file(state, path)
    elif kind == "mesh":
        add_mesh_file(state, path)
    elif kind == "program" and state.import_form is not None:
        state.import_form.command = shlex.quote(path)
        state.import_form.problem = ""
    elif kind == "trace":
        state.import_request = ImportRequest(trace=path)
    elif kind == "results":
        export_results(state, path if path.lower().endswith(".csv") else path + ".csv")
    elif kind == "results_folder":
        state.results_folder = path
    elif kind == "web":
        export_web(state, path if path.lower().endswith((".html", ".htm")) else path + ".html")


# ---- importing a GL program's frame (app/gl_import.py, run off the UI thread by app/ui/importing.py) ----


def ask_import_program(state: LabState) -> None:
    """File > Import GL program…: open its dialog (the command line, the frame, the timeout)."""
    if state.import_form is None:
        state.import_form = ImportForm()


def ask_import_trace(state: LabState) -> None:
    """File > Import trace…: ask for a .trace file; the answer starts its import."""
    state.wants_path = "trace"


def browse_program(state: LabState) -> None:
    """The import dialog's Browse…: ask for the program; the answer becomes the command line."""
    state.wants_path = "program"


def request_import(state: LabState) -> bool:
    """The import dialog's Import: the form as an ImportRequest for the UI to run, and the dialog closes. False,
    with the problem in the form (one line), where the command line or a number cannot be used."""
    form = state.import_form
    if form is None:
        return False
    try:
        argv = tuple(shlex.split(form.command))
    except ValueError as error:
        form.problem = _("The command line cannot be read ({reason}); close the quotes it opens").format(
            reason=error)
        return False
    if not argv:
        form.problem = _("Give the program to run, with its arguments (Browse… finds it)")
    elif form.frame < 1:
        form.problem = _("Frame {frame}: frames count from 1 (the first)").format(frame=form.frame)
    elif not form.timeout_s > 0:
        form.problem = _("Timeout {value} s: give a number of seconds above 0").format(value=f"{form.timeout_s:g}")
    else:
        state.import_request = ImportRequest(argv=argv, frame=form.frame, timeout_s=form.timeout_s)
        state.import_form = None
        return True
    return False


def new_import_folder(home: Path, name: str) -> Path:
    """A new, empty folder for an import's files: HOME/imports/NAME-YYYYmmdd-HHMMSS (…-2, …-3 in the same
    second). Raises OSError."""
    stem = name.strip(". ") or "program"
    base = home / "imports" / f"{stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    base.parent.mkdir(parents=True, exist_ok=True)
    for number in range(1, 1000):
        folder = base if number == 1 else base.with_name(f"{base.name}-{number}")
        try:
            folder.mkdir()
        except FileExistsError:
            continue
        return folder
    raise FileExistsError(f"{base}: too many imports in one second")


def open_imported(state: LabState, preset: Path, name: str, objects: int, not_carried: list[str]) -> None:
    """An import that succeeded: its preset opens as an untitled scene (after the unsaved-changes question, if
    any), each thing it did not carry goes into the messages, and the status line sums it up."""
    def go() -> None:
        try:
            state.document.open_untitled(preset)
        except presets.PresetError as error:
            state.status = _("Not imported: {error}").format(error=error)
            return
        state.switches.forget()
        for line in not_carried:
            state.log(one_line(_("Not carried from {name}: {what}").format(name=name, what=line)))
        summary = ngettext("Imported {count} object from {name}", "Imported {count} objects from {name}",
                           objects).format(count=objects, name=name)
        if not_carried:
            summary += "; " + ngettext("{count} thing not carried (see Messages)",
                                       "{count} things not carried (see Messages)",
                                       len(not_carried)).format(count=len(not_carried))
        state.status = one_line(summary)

    guard(state, go)


def import_failed(state: LabState, error: str) -> None:
    """An import that wrote nothing: its one line on the status line; the scene stays as it was."""
    state.status = one_line(_("Not imported: {error}").format(error=error))


def keep_as_a(state: LabState) -> None:
    """The A/B compare's "Keep as A": A is a copy of the scene as it is now; B goes on being the scene."""
    state.compare_a = state.scene.copy()
    state.compare_a_name = _("the scene as kept")
    state.status = _("Kept as A: edit the scene (B) to compare")


def ask_compare_file(state: LabState) -> None:
    """The A/B compare's "A from file…": ask for a preset to show as A (the scene is not touched)."""
    state.wants_path = "compare"


def compare_with_file(state: LabState, path: str | os.PathLike[str]) -> bool:
    """Read the preset at `path` as A. A file that is not a preset gives the loader's one-line error, and A and
    the scene stay as they were."""
    try:
        scene = presets.load(path)
    except presets.PresetError as error:
        state.error = str(error)
        state.status = _("Not read as A: {error}").format(error=error)
        return False
    state.compare_a, state.compare_a_name = scene, Path(path).name
    state.status = one_line(_("A is {name}").format(name=Path(path).name))
    return True


def guard(state: LabState, action: Callable[[], object]) -> None:
    """Run `action` (which replaces the scene) now, or after the user agrees to lose unsaved changes. It asks
    only where work would be replaced (document.replaces_work): never for a turned camera or a changed view,
    nor for a lesson's copy; the scene before stays one undo away in every case."""
    document = state.document
    if not document.replaces_work:
        action()
        return
    if document.path is not None:
        text = _("{name} has unsaved changes. Discard them?").format(name=document.path.name)
    else:
        text = _("This scene has changes that are not saved in any file. Discard them?")
    text += " " + _("Until you quit, Edit > Undo brings them back.")
    state.question = Question(text, action, can_save=document.path is not None)


def answer(state: LabState, choice: str) -> None:
    """The user's answer to `question`: "save" (then go on, unless the save failed or must ask first),
    the question's `proceed` ("discard" or "overwrite": go on) or "cancel"."""
    question, state.question = state.question, None
    if question is None or choice == "cancel":
        return
    if choice == "save" and not save(state, then=question.action):
        return  # the save failed and says why, or asks first and goes on if agreed to
    question.action()


def request_quit(state: LabState) -> bool:
    """File > Quit or closing the window: True to close now. A named file with unsaved changes asks first
    (everything else survives in the session)."""
    document = state.document
    if document.dirty and document.path is not None and not state.quit_confirmed:
        state.question = Question(_("Save the changes to {name} before closing?").format(name=document.path.name),
                                  lambda: _confirm_quit(state), can_save=True)
        return False
    state.exit_requested = True
    return True


def _confirm_quit(state: LabState) -> None:
    state.quit_confirmed = True
    state.exit_requested = True


def ask_preset_folder(state: LabState) -> None:
    state.wants_path = "folder"


def add_preset_folder(state: LabState, folder: str | os.PathLike[str]) -> bool:
    path = Path(os.path.realpath(os.path.expanduser(folder)))  # a symbolic link loop is no folder: no raise
    if not path.is_dir():
        state.error = one_line(_("{folder} is not a folder; choose a folder that holds preset (.json) files")
                               .format(folder=os.fsdecode(folder)))
        return False
    folders = state.document.settings.preset_folders
    if str(path) not in folders:
        folders.append(str(path))
        state.document.save_session()
    state.status = one_line(_("Added the preset folder {path}").format(path=path))
    return True


def remove_preset_folder(state: LabState, folder: Path) -> None:
    folders = state.document.settings.preset_folders
    if str(folder) in folders:
        folders.remove(str(folder))
        state.document.save_session()


def undo(state: LabState) -> None:
    """Edit > Undo; the status line says what happened, so a message about the scene before does not stay."""
    if state.document.undo():
        state.status = one_line(_("Undone: {name} (Edit > Redo does it again)").format(name=state.document.name))
    else:
        state.status = _("Nothing to undo")


def redo(state: LabState) -> None:
    if state.document.redo():
        state.status = one_line(_("Redone: {name}").format(name=state.document.name))
    else:
        state.status = _("Nothing to redo")


def reset_to_defaults(state: LabState) -> None:
    """GL's initial state with GL_LIGHT0 on, as a new untitled scene; one undo step, so nothing is lost and
    nothing is asked."""
    state.document.reset_to_defaults()
    state.switches.forget()
    state.status = _("Reset to OpenGL defaults, untitled (Edit > Undo brings back the scene before)")


def apply_term_shortcut(state: LabState, shortcut: term_switches.Shortcut) -> None:
    term_switches.apply_shortcut(state.scene.terms, state.switches, state.lens, shortcut)


def pin_point(state: LabState, pin: Pin) -> None:
    """Pin a point of the surface shown and make it the active pin. Pins left on another surface (a preset,
    object or mesh before) go: a pin belongs to the surface it was put on."""
    lens = state.lens
    if lens.pins_surface != state.surface:
        lens.pins.clear()
        lens.pins_surface = state.surface
    if len(lens.pins) >= MAX_PINS:
        lens.pins.pop(0)
    lens.pins.append(pin)
    _make_active(state, len(lens.pins) - 1)
    state.status = _("Pinned point {number}: the Probe view reads it out").format(number=len(lens.pins))


def activate_pin(state: LabState, index: int) -> None:
    """Make pin `index` (of those shown) the active pin, as a click on its disc in the 3D view does, and select
    the object it is on, as pinning it did."""
    _make_active(state, index)
    state.status = _("Pin {number} is active: the Probe view reads it out").format(number=index + 1)


def _make_active(state: LabState, index: int) -> None:
    """Pin `index` the active pin, its object selected, and its readout forward unless a view that shows it is
    in front."""
    lens = state.lens
    lens.active_pin = index
    lens.selected_object = lens.pins[index].object
    state.wants_view = ("Probe", "Plots")


# ---- the scene's objects ----
# The panel calls these while it draws; the host makes each change one undo step, as it does every edit.


def selected_object(scene: Scene, lens: Lens) -> int:
    """The index of the object the panel edits: the lens's choice, kept inside the scene's objects."""
    lens.selected_object = min(max(lens.selected_object, 0), len(scene.objects) - 1)
    return lens.selected_object


def add_object(scene: Scene, lens: Lens, item: SceneObject | None = None) -> str | None:
    """Add an object after the others (a copy of `item`, or a default sphere beside the others) and select
    it. Returns None, or the rule it would break (the scene holds MAX_OBJECTS already)."""
    objects = scene.objects
    problem = check_object_count(len(objects) + 1)
    if problem is not None:
        return problem
    if item is None:
        item = SceneObject(name=_("object {number}").format(number=len(objects) + 1))
        item.transform.steps = [Step("translate", [2.5 * len(objects), 0.0, 0.0])]
    else:
        item = copy.deepcopy(item)
    objects.append(item)
    lens.selected_object = len(objects) - 1
    return None


def duplicate_object(scene: Scene, lens: Lens) -> str | None:
    """A copy of the selected object after the others, moved along +x by a glTranslate(2.5, 0, 0) before its
    own steps, so it is seen beside the original; selected."""
    copied = copy.deepcopy(scene.objects[selected_object(scene, lens)])
    copied.transform.steps = [Step("translate", [2.5, 0.0, 0.0]), *copied.transform.steps]
    return add_object(scene, lens, copied)


def remove_object(scene: Scene, lens: Lens) -> str | None:
    """Remove the selected object (undo brings it back). Returns None, or why not: a scene keeps one object."""
    if len(scene.objects) == 1:
        return _("a scene holds one object at least; change this one's shape instead")
    del scene.objects[selected_object(scene, lens)]
    selected_object(scene, lens)
    _forget_pins(lens)  # pins name objects by index: those after the removed one would move to another
    return None


def move_object(scene: Scene, lens: Lens, offset: int) -> bool:
    """Move the selected object `offset` places in the drawing order (−1 earlier, +1 later); it stays
    selected. False where it is already first (last). With the depth test on, the order changes only pixels
    where two objects lie at the same depth: the first drawn keeps them (GL_LESS)."""
    objects = scene.objects
    index = selected_object(scene, lens)
    target = index + offset
    if not 0 <= target < len(objects):
        return False
    objects[index], objects[target] = objects[target], objects[index]
    lens.selected_object = target
    _forget_pins(lens)
    return True


def add_mesh_file(state: LabState, path: str | os.PathLike[str]) -> bool:
    """Add a Wavefront OBJ file's parts as objects, one per MTL material, each with that material (front and
    back) and selected the first: one undo step. The file must lie in the scene's folder (the preset's; an
    untitled scene takes the file's own folder), since a preset keeps the path relative to itself. False, with
    the reason in the status line, where it does not or cannot be read."""
    from app.core import mesh_files  # noqa: PLC0415 (tinyobjloader loads only where a scene has a mesh file)

    scene = state.scene
    absolute = os.path.abspath(path)
    folder = scene.folder or os.path.dirname(absolute)
    relative = os.path.relpath(absolute, folder).replace(os.sep, "/")
    problem = presets.check_mesh_path(relative)
    if problem is not None:
        state.status = _("{file} is not in the scene's folder {folder}: copy it there (or save the preset next to "
                         "it) first, since a preset keeps a mesh file's path relative to itself").format(
            file=absolute, folder=folder)
        return False
    try:
        read = mesh_files.read_mesh_file(relative, folder)
    except mesh_files.MeshFileError as error:
        state.status = str(error)
        return False
    problem = check_object_count(len(scene.objects) + len(read.parts))
    if problem is not None:
        state.status = problem
        return False
    first = len(scene.objects)
    for part in read.parts:
        material = Materials(front=copy.deepcopy(part.material), back=copy.deepcopy(part.material))
        scene.objects.append(SceneObject(name=part.name or os.path.basename(relative),
                                         shape=Shape(kind=MESH_FILE, path=relative, part=part.name),
                                         material=material,
                                         # a file with colours is drawn in them where they show (unlit, or
                                         # ColorMaterial): as the program that wrote it sends them
                                         vertex_color=VertexColor(pattern=MESH_COLORS if part.mesh.colors is not None
                                                                  else "single")))
    scene.folder = folder
    state.lens.selected_object = first
    state.document.commit_edit()
    state.status = " ".join(read.warnings) or ngettext(
        "Added {file}: {count} object, one per material", "Added {file}: {count} objects, one per material",
        len(read.parts)).format(file=relative, count=len(read.parts))
    return True


@functools.cache
def material_presets() -> dict[str, tuple[Path, ...]]:
    """The library of materials: the shipped presets of presets/materials/<group>/ (teapots.c's 24) by
    group ("gems", "metals", …), each in name order. Read once: the shipped folder does not change."""
    folder = presets_dir() / "materials"
    groups = sorted(sub for sub in folder.iterdir() if sub.is_dir()) if folder.is_dir() else []
    return {group.name: tuple(sorted(group.glob("*.json"))) for group in groups}


def material_name(path: Path) -> str:
    """A library material as the panel lists it before it is read: its file's name ("black-plastic.json" → "black
    plastic", the shipped presets' own names), translated as a shipped lesson's name is."""
    return lesson_text(path.stem.replace("-", " "))


def apply_material(state: LabState, path: str | os.PathLike[str]) -> bool:
    """Give the object the panel edits the material of the preset at `path` (its front and back glMaterial state):
    a library material goes onto one object, the lights and the other objects stay as they are. The host makes it
    one undo step. False, with the loader's one-line message, where the preset does not load."""
    try:
        source = presets.load(path)
    except presets.PresetError as error:
        state.error = str(error)
        state.status = _("Material not applied: {error}").format(error=error)
        return False
    scene = state.scene
    index = selected_object(scene, state.lens)
    scene.objects[index].material = copy.deepcopy(source.material)
    name = lesson_text(source.name) if source.name else Path(path).stem
    state.status = one_line(_("Material {material} applied to object {title} (Edit > Undo takes it back)").format(
        material=name, title=object_title(scene.objects[index], index)))
    return True


def _forget_pins(lens: Lens) -> None:
    lens.pins.clear()
    lens.active_pin = None


def clear_pins(state: LabState) -> None:
    state.lens.pins.clear()
    state.lens.active_pin = None


def _file_action(state: LabState, action: Callable[[], None], done: str, failed: str) -> bool:
    """Run a document file action; a PresetError becomes the one-line error instead of an exception."""
    try:
        action()
    except presets.PresetError as error:
        state.error = str(error)
        state.status = f"{failed}: {error}"
        return False
    state.status = one_line(done)
    return True
