"""The lab's state: the document (the scene, its file, undo) and the Lens (how the scene is shown).

Pure core: must not import moderngl, glfw or imgui_bundle. Every view draws from a LabState and writes
into it; the renderer draws a Scene as a Lens asks; nothing here is GL state that a preset would keep.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Hashable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from app.core.document import Document
from app.core.geometry import shape_key
from app.core.lighting import GL_EQUATION, Equation, Face
from app.core.model import ObjectKind, Scene, Shading
from app.core.term_switches import TermSwitchState
from app.core.views_state import ViewsState

FactorView = Literal["attenuation", "spot"]
# compare: a preset to show as A; mesh: an OBJ; program: the import dialog's program; trace: a trace to import
PathRequest = Literal["open", "save", "folder", "compare", "mesh", "program", "trace", "web", "results",
                      "results_folder"]
Proceed = Literal["discard", "overwrite"]
VectorName = Literal["n", "VP", "VP_e", "h", "spot"]
VECTOR_NAMES: tuple[VectorName, ...] = ("n", "VP", "VP_e", "h", "spot")


@dataclass
class Pin:
    """A point pinned on the object's surface, in world space (objects sit at the origin with the identity
    model matrix), so it stays on its surface point while the teacher orbits, edits or switches terms."""

    position: list[float]  # (3,) world space
    normal: list[float]  # (3,) unit, world space, the outward normal of the front face
    face: Face  # the side of the surface that was clicked
    object: int = 0  # the object it is on, by its index in Scene.objects: its material and state light it


@dataclass(frozen=True)
class Surface:
    """The surface pins were put on: the document (opening a preset starts another), its object and its mesh.
    A pin is a point of this surface only; on any other it would float or sink, so it is not shown there."""

    document: int  # Document.number
    object: ObjectKind | str  # the first object's shape and tessellation
    tessellation: int
    others: tuple[Hashable, ...] = ()  # every other object's shape (geometry.shape_key)


@dataclass
class Lens:
    """What is shown of the scene and how (a view's choice, not GL state: presets do not keep it)."""

    factor_view: FactorView | None = None  # show att_i or spot_i alone (the factors' "solo")
    show_lights: bool = True  # a marker for every enabled light
    selected_light: int | None = None  # the light the gizmo moves
    selected_object: int = 0  # the object the panel edits (Scene.objects' index; a click on it selects it)
    shading: Shading | None = None  # overrides scene.view.shading (the command line's --shading)
    pins: list[Pin] = field(default_factory=list)  # numbered 1, 2, … in the view; LabState.pins: those shown
    pins_surface: Surface | None = None  # the surface the pins are on (shown only while it is the one shown)
    active_pin: int | None = None  # the pin the probe view reads out and the vectors are drawn at
    vectors: set[VectorName] = field(default_factory=lambda: set(VECTOR_NAMES))  # drawn at the active pin
    # The figures' (app/gpu/figures.py): a variant of the equation (the student's rule, textbook Phong), and the
    # sum before the clamp into a float target; GL's clamped equation by default.
    equation: Equation = GL_EQUATION
    unclamped: bool = False

    @property
    def pin(self) -> Pin | None:
        """The active pin, if any."""
        if self.active_pin is None or not 0 <= self.active_pin < len(self.pins):
            return None
        return self.pins[self.active_pin]


FIGURE = Lens(show_lights=False)  # a figure for slides: the object alone, in the scene's own shading


@dataclass(frozen=True)
class PinPixel:
    """What the 3D view shows where the active pin is: the 8-bit colour and the triangle drawn there."""

    rgb: tuple[int, int, int]  # the image's pixel, 0–255
    triangle: int  # the row of the object's Mesh.indices under the pixel (its vertices blend per vertex)


MAX_MESSAGES = 500  # status lines a session keeps


@dataclass(frozen=True)
class Message:
    """A status line as View > Messages lists it."""

    time: str  # "14:05:09", local time
    text: str


@dataclass
class Question:
    """A yes/no question the UI must ask before `action` runs (it replaces or closes the scene, or overwrites
    a file)."""

    text: str
    action: Callable[[], object]
    can_save: bool  # offer "Save" (the scene has a file to save into) besides `proceed` and "Cancel"
    proceed: Proceed = "discard"  # the button that runs `action`: "Discard changes" or "Overwrite"


@dataclass
class ImportForm:
    """File > Import GL program…'s dialog as the user fills it: the program's command line (split as a shell
    splits it), the frame to take (1: the first) and how long the program may take, in seconds."""

    command: str = ""
    frame: int = 1
    timeout_s: float = 30.0
    problem: str = ""  # why Import did not start (one line), shown in the dialog


@dataclass(frozen=True)
class ImportRequest:
    """An import for the UI to run off its thread (app/ui/importing.py): a program's command line, or a trace."""

    argv: tuple[str, ...] = ()  # the program and its arguments; empty for a trace
    trace: str | None = None  # a .trace file made by apitrace trace
    frame: int = 1
    timeout_s: float = 30.0

    @property
    def name(self) -> str:
        """What the import is called: the program's (or the trace's) file name without its folder and suffix."""
        return Path(self.trace if self.trace is not None else self.argv[0]).stem


@dataclass
class LabState:
    """Everything the views read and write. The host draws `question`, `error` and `wants_path`."""

    document: Document
    lens: Lens = field(default_factory=Lens)
    switches: TermSwitchState = field(default_factory=TermSwitchState)  # what a solo restores
    show_panel: bool = True
    show_keys: bool = False  # the F1 list of commands
    show_frame_time: bool = False  # View > Frame time: where a frame's time goes, in the status line
    _status: str = ""  # the status line's text: `status`
    messages: list[Message] = field(default_factory=list)  # every status line of the session, oldest first
    show_messages: bool = False  # View > Messages: the session's status lines, in full
    error: str | None = None  # one line, shown until dismissed; the scene is left as it was
    question: Question | None = None
    pin_pixel: PinPixel | None = None  # set by the 3D view each time it draws; None while the pin is hidden
    wants_path: PathRequest | None = None  # an action that needs a file or folder chosen
    import_form: ImportForm | None = None  # File > Import GL program…'s dialog, while it is open
    import_request: ImportRequest | None = None  # an import the UI should start (app/ui/importing.py takes it)
    importing: str | None = None  # the name of the program or trace being imported, while an import runs
    # views (VIEWS titles) that show what an action made: the first is brought in front unless one is in front
    wants_view: tuple[str, ...] = ()
    quit_confirmed: bool = False  # the user agreed to close without saving
    exit_requested: bool = False  # the host should close the window now
    views: ViewsState = field(default_factory=ViewsState)  # what the side-by-side views are set to (issue 11)
    # A of the A/B compare: a copy of the scene as it was kept ("Keep as A") or read from a preset file, and
    # what it is called there. B is the scene itself; A is never edited.
    compare_a: Scene | None = None
    compare_a_name: str = ""
    # The Challenges view (issue 24): it answers with the keys 1–7 while it has the focus and asks "which term?",
    # so they do not switch the scene's terms then (it claims them in each frame it draws; the host lets go of the
    # claim after the frame's keys); the folder of a class's results CSV files it shows.
    digit_keys_taken: bool = False
    results_folder: str | None = None

    @property
    def status(self) -> str:
        """One line in the status bar: what the last action did, or why it did not. Each new one is also kept in
        `messages` (the status bar shows one line; View > Messages shows them all)."""
        return self._status

    @status.setter
    def status(self, text: str) -> None:
        self._status = text
        self.log(text)

    def log(self, text: str) -> None:
        """Keep `text` in `messages`, unless it is empty or the last one already."""
        if text and (not self.messages or self.messages[-1].text != text):
            self.messages.append(Message(time.strftime("%H:%M:%S"), text))
            del self.messages[:-MAX_MESSAGES]

    @property
    def scene(self) -> Scene:
        return self.document.scene

    @property
    def shading(self) -> Shading:
        return self.lens.shading or self.document.scene.view.shading

    @property
    def surface(self) -> Surface:
        """The surface shown now: the document's object at its tessellation."""
        scene = self.document.scene
        others = tuple(shape_key(item.shape) for item in scene.objects[1:])
        return Surface(self.document.number, scene.shape.kind, scene.shape.tessellation, others)

    @property
    def pins(self) -> list[Pin]:
        """The pins on the surface shown: every view draws and reads out these only. Another preset, object or
        mesh hides the pins of the one before (an undo back to it shows them again); a new pin there clears
        them (actions.pin_point)."""
        return self.lens.pins if self.lens.pins_surface == self.surface else []

    @property
    def pin(self) -> Pin | None:
        """The active pin, if it is on the surface shown."""
        return self.lens.pin if self.pins else None

    def preset_folders(self) -> list[Path]:
        return [Path(folder) for folder in self.document.settings.preset_folders]
