"""The OS window around the app: the display check before it opens, fonts, theme and scale, fullscreen.

UI layer (GLFW and hello_imgui).
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import socket
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

# isort: off
from imgui_bundle import hello_imgui, imgui
import glfw
# isort: on

from app.core.document import Settings
from app.core.files import one_line
from app.core.i18n import _
from app.ui import theme

if TYPE_CHECKING:
    import ctypes

    GlfwWindow = ctypes._Pointer[glfw._GLFWwindow]  # what hello_imgui's window is to pyGLFW

TITLE = "Lighting Lab"
DEFAULT_FONT_SIZE = 14.5  # hello_imgui's default font size; the merged symbols match it
UI_SCALES = (0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0)
TOUCH_TARGET_MM = 9.0  # the smallest target a fingertip hits reliably (View > Touch controls)
FALLBACK_DPI = 96.0  # where the monitor gives no believable size
PLAUSIBLE_DPI = (50.0, 600.0)  # no screen has a density outside this: a size giving one is wrong
MM_PER_INCH = 25.4


_PRISTINE: dict[str, object] = {}  # the style's sizes before the app first scaled it (after the DPI scale)
_NOT_RESTORED = {"font_scale_dpi", "font_size_base"}  # the runner's own, from the monitor


def style_sizes() -> dict[str, object]:
    """Every size of the current ImGui style (floats and (x, y) pairs), by name, as plain values."""
    style = imgui.get_style()
    sizes: dict[str, object] = {}
    for name in dir(style):
        value = getattr(style, name, None) if not name.startswith("_") else None
        if isinstance(value, float):
            sizes[name] = value
        elif isinstance(value, imgui.ImVec2):
            sizes[name] = (value.x, value.y)
    return sizes


def pixels_per_mm(width_px: int, width_mm: int) -> float:
    """Pixels per millimetre of a monitor `width_px` wide in its video mode (screen coordinates, ImGui's units)
    and `width_mm` wide as it reports itself; FALLBACK_DPI's where it reports 0 mm (unknown) or a size that
    makes a density outside PLAUSIBLE_DPI (an EDID giving the aspect ratio, 16×9 mm, as its size)."""
    if width_px > 0 and width_mm > 0:
        dpi = width_px / width_mm * MM_PER_INCH
        if PLAUSIBLE_DPI[0] <= dpi <= PLAUSIBLE_DPI[1]:
            return width_px / width_mm
    return FALLBACK_DPI / MM_PER_INCH


_screen_pixels_per_mm = FALLBACK_DPI / MM_PER_INCH  # measure_screen's, kept between style changes


def measure_screen(window: GlfwWindow) -> float:
    """Pixels per mm of the monitor the window's centre is on (or the one it is fullscreen on, else the primary),
    kept for touch_target: measured when the style is applied, not every frame."""
    global _screen_pixels_per_mm
    monitor = glfw.get_window_monitor(window)
    if not monitor:
        x, y = glfw.get_window_pos(window)
        width, height = glfw.get_window_size(window)
        centre = (x + width / 2, y + height / 2)
        for candidate in glfw.get_monitors():
            left, top = glfw.get_monitor_pos(candidate)
            mode = glfw.get_video_mode(candidate)
            if left <= centre[0] < left + mode.size.width and top <= centre[1] < top + mode.size.height:
                monitor = candidate
                break
        else:
            monitor = glfw.get_primary_monitor()
    if monitor:
        width_mm, _height_mm = glfw.get_monitor_physical_size(monitor)
        _screen_pixels_per_mm = pixels_per_mm(glfw.get_video_mode(monitor).size.width, width_mm)
    return _screen_pixels_per_mm


def touch_target(settings: Settings) -> float:
    """TOUCH_TARGET_MM in window pixels at the screen's density while View > Touch controls is on, else 0: the
    size a view makes each target at least."""
    return TOUCH_TARGET_MM * _screen_pixels_per_mm if settings.touch_controls else 0.0


def apply_style(settings: Settings) -> None:
    """Theme and UI scale (a projector multiplier on top of the monitor's DPI scale), rebuilt from the
    style as it was before the first change: any order of changes gives what a fresh start with these
    settings gives (scaling the current style again would pile each scale on the last). With touch controls
    on, every framed widget is at least touch_target() high, and a slider's grab and a scrollbar that wide."""
    style = imgui.get_style()
    if not _PRISTINE:
        _PRISTINE.update(style_sizes())
    for name, value in _PRISTINE.items():
        if name not in _NOT_RESTORED:
            setattr(style, name, imgui.ImVec2(*value) if isinstance(value, tuple) else value)
    theme.apply_colours(settings.high_contrast)
    style = imgui.get_style()
    style.scale_all_sizes(settings.ui_scale)
    style.font_scale_main = settings.ui_scale
    if hello_imgui.is_using_hello_imgui():
        from imgui_bundle.glfw_utils import glfw_window_hello_imgui

        measure_screen(glfw_window_hello_imgui())
    target = touch_target(settings)
    if target:
        font_size = style.font_size_base * style.font_scale_main * style.font_scale_dpi  # what ImGui draws at
        style.frame_padding = imgui.ImVec2(style.frame_padding.x, max(style.frame_padding.y, (target - font_size) / 2))
        style.grab_min_size = max(style.grab_min_size, target)
        style.scrollbar_size = max(style.scrollbar_size, target)
    if hello_imgui.is_using_hello_imgui():  # the window's clear colour: what the docked views draw on
        hello_imgui.get_runner_params().imgui_window_params.background_color = style.color_(imgui.Col_.window_bg)


def toggle_fullscreen(window: GlfwWindow,
                      windowed: tuple[int, int, int, int] | None) -> tuple[int, int, int, int] | None:
    """Fullscreen on the primary monitor, or back to `windowed` (x, y, width, height); returns the new
    windowed geometry to remember (None while windowed)."""
    if windowed is None:
        x, y = glfw.get_window_pos(window)
        width, height = glfw.get_window_size(window)
        monitor = glfw.get_primary_monitor()
        mode = glfw.get_video_mode(monitor)
        glfw.set_window_monitor(window, monitor, 0, 0, mode.size.width, mode.size.height, mode.refresh_rate)
        return (x, y, width, height)
    x, y, width, height = windowed
    # monitor None: windowed again (glfwSetWindowMonitor's NULL); pyGLFW's stub has no None for it
    glfw.set_window_monitor(window, None, x, y, width, height, 0)  # type: ignore[arg-type]
    return None


KOREAN_FONT = Path(__file__).resolve().parent.parent / "fonts" / "lighting-lab-hangul.ttf"  # tools/subset_korean_font


CODE_FONT = "fonts/Inconsolata-Medium.ttf"  # in imgui-bundle's assets, with its OFL licence
_code_font: imgui.ImFont | None = None


def load_fonts() -> None:
    """hello_imgui's default font, with the math symbols it lacks (⊙, ∈, →, ≠ …) merged in from the Latin
    Modern Math font that imgui-bundle ships, so the spec's notation shows as written, and the Korean
    subset of NanumGothic shipped in the package (app/fonts), so 한국어 shows on a machine without Korean
    fonts. Merged fonts are one ImGui font: ImGui ≥ 1.92 draws its glyphs at whatever size a UI scale asks."""
    hello_imgui.imgui_default_settings.load_default_font_with_font_awesome_icons()
    hello_imgui.load_font("fonts/latex/latinmodern-math.otf", DEFAULT_FONT_SIZE,
                          hello_imgui.FontLoadingParams(merge_to_last_font=True))
    hello_imgui.load_font(str(KOREAN_FONT), DEFAULT_FONT_SIZE,
                          hello_imgui.FontLoadingParams(merge_to_last_font=True, inside_assets=False))
    global _code_font
    _code_font = hello_imgui.load_font(CODE_FONT, DEFAULT_FONT_SIZE)  # a font of its own, the same merged in
    hello_imgui.load_font("fonts/latex/latinmodern-math.otf", DEFAULT_FONT_SIZE,
                          hello_imgui.FontLoadingParams(merge_to_last_font=True))
    hello_imgui.load_font(str(KOREAN_FONT), DEFAULT_FONT_SIZE,
                          hello_imgui.FontLoadingParams(merge_to_last_font=True, inside_assets=False))


def code_font() -> imgui.ImFont | None:
    """Inconsolata (OFL, shipped with imgui-bundle), the monospaced font of the Code view, with the same math
    symbols and Hangul merged in as the UI font (its tooltips are translated); None before the fonts are
    loaded, which imgui.push_font takes as "keep the current font"."""
    return _code_font


def screenshot_folder() -> Path:
    """~/Pictures/Lighting Lab (made if missing), never the folder the app happened to start in."""
    return Path.home() / "Pictures" / "Lighting Lab"


def check_display() -> str | None:
    """None if a window with OpenGL 3.3 can be opened, else a one-line reason with what to do, carrying
    GLFW's own words (e.g. "X11: Failed to open display :1")."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return _("no display found (DISPLAY is not set): start it from a desktop session, or under a virtual "
                 "screen with `xvfb-run -a lighting-lab`; `lighting-lab render` makes PNGs without one")
    reasons: list[str] = []

    def keep_reason(_code: int, description: bytes | None) -> None:  # reported in the message instead
        reasons.append((description or b"").decode("utf-8", "replace"))

    # pyGLFW hands the description over as bytes (or None), which its stub calls str
    previous = glfw.set_error_callback(keep_reason)  # type: ignore[arg-type]
    try:
        if not glfw.init():
            return one_line(_("GLFW could not open the display ({reason}); check DISPLAY, or run under "
                              "`xvfb-run -a lighting-lab`").format(reason=_said(reasons)))
        # The runner's window needs an OpenGL 3.3 core context: try for one in a hidden window first, so
        # a driver without it gets this message rather than a failed assertion.
        glfw.default_window_hints()
        glfw.window_hint(glfw.VISIBLE, glfw.FALSE)
        glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
        glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
        glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
        glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, glfw.TRUE)
        probe = glfw.create_window(32, 32, TITLE, None, None)
        if not probe:
            return one_line(_("this display offers no OpenGL 3.3 core context ({reason}); update the graphics "
                              "driver, or use Mesa's software renderer (LIBGL_ALWAYS_SOFTWARE=1)").format(
                reason=_said(reasons)))
        glfw.destroy_window(probe)
        return None
    finally:
        glfw.terminate()
        glfw.set_error_callback(previous)  # type: ignore[arg-type]  # None (there was none) is glfw's own default


def _said(reasons: list[str]) -> str:
    """GLFW's error descriptions, as it gave them ("GLFW gave no reason" if it gave none)."""
    return "; ".join(dict.fromkeys(reason for reason in reasons if reason)) or _("GLFW gave no reason")


class Waker:
    """Wakes the idle app, which waits for input with no frame at all (a true idle): at once for a signal
    (SIGINT, SIGTERM, SIGHUP reach it through Python's wakeup fd, and `on_signal` handles them on this
    thread, since the waiting main thread runs no Python), and every `period` seconds for whatever
    `should_wake()` says needs a frame (a changed preset folder, an autosave to retry). It wakes the main
    thread with glfw.post_empty_event(), which GLFW allows from any thread."""

    def __init__(self, should_wake: Callable[[], bool], on_signal: Callable[[int], None], period: float = 2.0) -> None:
        self.should_wake = should_wake
        self.on_signal = on_signal
        self.period = period
        self.stopped = threading.Event()
        self.reader, self.writer = socket.socketpair()
        self.reader.setblocking(False)
        self.writer.setblocking(False)
        signal.set_wakeup_fd(self.writer.fileno(), warn_on_full_buffer=False)
        self.thread = threading.Thread(target=self._run, name="lighting-lab waker", daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while not self.stopped.is_set():
            readable, _, _ = select.select([self.reader], [], [], self.period)
            if self.stopped.is_set():
                return
            if readable:
                with contextlib.suppress(OSError):
                    for signum in self.reader.recv(64):  # the idle main thread runs no Python: act here
                        if signum:
                            self.on_signal(signum)
            if readable or self._asks():
                glfw.post_empty_event()

    def _asks(self) -> bool:
        try:
            return self.should_wake()
        except Exception:  # noqa: BLE001 — a question that fails must not stop the waking
            return False

    def stop(self) -> None:
        self.stopped.set()
        signal.set_wakeup_fd(-1)
        self.writer.send(b"\0")  # out of select at once
        self.thread.join(timeout=2.0)
        self.reader.close()
        self.writer.close()


def folders_signature(folders: list[Path]) -> tuple[float, ...]:
    """The modification times of each folder and the folders in it, two levels down: a preset added,
    removed or renamed there changes it. Only stats folders; cheap enough for every 2 s."""
    times: list[float] = []
    for folder in folders:
        level = [folder]
        for _depth in range(3):
            next_level = []
            for path in level:
                try:
                    times.append(path.stat().st_mtime)
                    next_level += [child for child in path.iterdir()
                                   if child.is_dir() and not child.name.startswith(".")]
                except OSError:
                    times.append(-1.0)
            level = next_level
    return tuple(times)
