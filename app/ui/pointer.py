"""A tap is a click: the pointer's press and release as a touch screen, an interactive whiteboard or a pen sends
them, made to work as a mouse's do.

A mouse hovers before it presses: the pointer moves over a tab in one frame and the button goes down in a later
one, and Dear ImGui's widgets count on that (a tab, for one, takes a press only where the pointer hovered in the
frame before). A finger or a pen has no hover: the pointer jumps to where it touched and the button goes down
with the jump, in the same batch of events; a touch board's driver sends them so, and so does `xdotool mousemove
X Y click 1`. ImGui then met both in one frame, and a tap on a tab did nothing; and when the finger lifted, the
pointer stayed where it was, so that tab or button stayed highlighted and its tooltip stayed open.

`TapInput` stands between GLFW and ImGui's GLFW backend (it takes over the window's cursor-position and
mouse-button callbacks and hands every event on to the backend's own):
- a button event that comes in the same batch of events as a move of the pointer is held back and handed on at
  the start of the next frame, so ImGui meets the move in one frame and the press in the next, as a mouse's
  (ImGui's own rule does so for a touch screen's press, "no initial hover", but only for events it is told came
  from one, which no GLFW on Linux can say); a release that comes with moves (a quick drag) likewise, so a
  slider or the camera follows the drag to its end;
- a press where ImGui has no pointer (after a tap lifted it) is handed on with the pointer's position first;
- a press within LANDING_S of a jump of the pointer (JUMP_PX or more at once, or from nowhere) is a finger's or a
  pen's that landed, a tap; so is one in the same batch as a move. When the last button of a tap is released,
  the pointer leaves the window, as a finger leaves the glass: nothing stays hovered and no tooltip stays open.
  With View > Touch controls on, every press is taken as a tap's (`always`), a mouse's too.
Every press keeps its frame: the host draws frames while events are held here or queued in ImGui
(host.show_gui), so an idle app loses none of them.

GLFW's pointer events carry no source (ImGui's GLFW backend reads one from the Windows message on Windows only),
which is why a tap is known here by what it does. UI layer (GLFW and ImGui).
"""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

# isort: off
from imgui_bundle import imgui
import glfw
# isort: on

if TYPE_CHECKING:
    from app.ui.window import GlfwWindow

# pyGLFW's ctypes parts (its library and callback types), which its stubs leave out
_PYGLFW: Any = glfw
POINTER_GONE = -3.4028234663852886e38  # -FLT_MAX: ImGui's "no pointer" position (the pointer left the window)
# A press this soon after the pointer jumped is a finger's or a pen's that landed: a mouse moves in small steps and
# slows down before it clicks. A jump: the pointer came from nowhere (after a tap lifted it), or this far at once.
LANDING_S = 0.25
JUMP_PX = 32.0


class TapInput:
    """The window's pointer events, with taps made clicks (see the module's docstring). `always()`: whether
    every press is a tap's (View > Touch controls)."""

    def __init__(self, window: GlfwWindow, always: Callable[[], bool] = lambda: False) -> None:
        self.window = window
        self.always = always
        self.moved = False  # a move of the pointer went to ImGui in this batch of events (since the frame began)
        self.pending: deque[tuple[Any, ...]] = deque()  # (frames when held, event…): one button event a frame
        self.frames = 0  # frames begun
        self.sent: tuple[float, float] | None = None  # the pointer's position ImGui was last given; None: none
        self.tap = False  # the buttons down belong to a tap: the pointer leaves when the last one is released
        self.jumped_at = -math.inf  # when the pointer last jumped (came from nowhere, or JUMP_PX or more at once)
        self.down: set[int] = set()
        # pyGLFW's own setters return only callbacks set from Python; GLFW's C setters return the one they
        # replace, here ImGui's backend's (the same libglfw: imgui_bundle's, see app/ui/host.py's imports).
        library = _PYGLFW._glfw  # noqa: SLF001 — GLFW's C functions, which pyGLFW wraps
        self._c_position = _PYGLFW._GLFWcursorposfun(self._position)  # noqa: SLF001
        self._c_button = _PYGLFW._GLFWmousebuttonfun(self._button)  # noqa: SLF001
        self.backend_position = library.glfwSetCursorPosCallback(window, self._c_position)
        self.backend_button = library.glfwSetMouseButtonCallback(window, self._c_button)
        # A window that opened under the pointer had no "enter" event, and ImGui's backend then reads the pointer's
        # position from GLFW at every frame (its fallback for a pointer it has not seen come in): a lifted finger
        # would be back at once. Its enter callback, called at the first event of the pointer's, tells it the
        # pointer is in (GLFW's leave and enter events keep it right after that).
        self.backend_enter = library.glfwSetCursorEnterCallback(window, _PYGLFW._GLFWcursorenterfun(0))  # noqa: SLF001
        library.glfwSetCursorEnterCallback(window, self.backend_enter)  # its own again
        self.entered = False

    def new_frame(self) -> None:
        """A frame begins (the host's pre_new_frame, after GLFW's events were polled, before ImGui reads them): the
        next button event held back goes to ImGui now, with the moves that came after it (ImGui's own queue gives
        a move after a button event the frame after it); the host draws frames while any are held (`pending`)."""
        self.moved = False
        self.frames += 1
        # Held in the batch before the last frame began: that frame has given ImGui the move before it.
        if self.pending and self.pending[0][0] < self.frames - 1:
            self._hand_on(*self.pending.popleft()[1:])
            while self.pending and self.pending[0][1] != "button":
                self._hand_on(*self.pending.popleft()[1:])

    def _came_in(self, window: object) -> None:
        if not self.entered and self.backend_enter:
            self.backend_enter(window, glfw.TRUE)
        self.entered = True

    def _position(self, window: object, x: float, y: float) -> None:
        self._came_in(window)
        if self.sent is None or math.dist(self.sent, (x, y)) >= JUMP_PX:
            self.jumped_at = time.monotonic()
        self.sent = (x, y)
        self._queue(("position", x, y))

    def _button(self, window: object, button: int, action: int, mods: int) -> None:
        self._came_in(window)
        if action == glfw.PRESS:
            x, y = glfw.get_cursor_pos(self.window)
            if self.sent != (x, y):  # ImGui has no pointer there yet (a tap lifted it, or no move came)
                self._position(window, x, y)
            landed = time.monotonic() - self.jumped_at < LANDING_S
            self.tap = self.tap or landed or self.moved or bool(self.pending) or self.always()
            self.down.add(button)
            self._queue(("button", button, action, mods))
            return
        self.down.discard(button)
        self._queue(("button", button, action, mods))
        if self.tap and not self.down:
            self.tap = False
            self.sent = None
            self._queue(("gone",))

    def _queue(self, event: tuple[object, ...]) -> None:
        """To ImGui now, or held back for a frame of its own: a button event that comes in the same batch as a
        move of the pointer (a press would meet the items before they know they are hovered, a release would
        leave a slider or the camera short of the drag's last moves), and everything after a held one."""
        if self.pending or (event[0] == "button" and self.moved):
            self.pending.append((self.frames, *event))
        else:
            self._hand_on(*event)

    def _hand_on(self, kind: object, *arguments: object) -> None:
        """One event to ImGui's backend, as GLFW gave it; "gone": the pointer left (ImGui's -FLT_MAX position)."""
        if kind == "gone":
            imgui.get_io().add_mouse_pos_event(POINTER_GONE, POINTER_GONE)
        elif kind == "position":
            self.moved = True
            if self.backend_position:
                self.backend_position(self.window, *arguments)
        elif self.backend_button:
            self.backend_button(self.window, *arguments)

    def release(self) -> None:
        """Give the window's callbacks back to ImGui's backend (before it restores its own at shutdown)."""
        library = _PYGLFW._glfw  # noqa: SLF001
        library.glfwSetCursorPosCallback(self.window, self.backend_position)
        library.glfwSetMouseButtonCallback(self.window, self.backend_button)
