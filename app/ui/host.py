"""The window host: hello_imgui on GLFW with moderngl, the views docked from the registry, the menus.

`run_app(preset)` is what `lighting-lab [PRESET]` runs. `LightingLab.runner_params()` builds the runner,
so tests drive the very same app with the ImGui Test Engine, through its public `state`, `view(title)`
and `run(command_id)`. The host is the runner's wiring: it implements the shell the commands and menus use
(app/ui/shell.py) and calls the views' optional hooks (app/ui/views/__init__.py), knowing no view by its class.
"""

from __future__ import annotations

import datetime
import functools
import os
import signal
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

# isort: off
# imgui_bundle first: pyGLFW then loads imgui-bundle's own libglfw, the one the runner uses.
from imgui_bundle import hello_imgui, imgui, immapp
from imgui_bundle import imguizmo as imguizmo_module
import glfw
# isort: on

from app.core import actions, presets
from app.core.document import Document
from app.core.files import one_line, write_new_png
from app.core.i18n import LANGUAGES, _, choose_language, current_language, set_language
from app.core.state import LabState
from app.gpu.renderer import Renderer
from app.ui import commands, layout, menus, window
from app.ui.dialogs import Dialogs
from app.ui.frame_clock import FrameClock
from app.ui.importing import Importer
from app.ui.pointer import TapInput
from app.ui.views import SIDE, VIEWS, Hooks, View
from app.ui.views.browser import preset_sources
from app.ui.views.viewport import FULL_WINDOW
from app.ui.warmup import ShaderWarmup

ADD_ONS = immapp.AddOnsParams(with_implot=True)  # ImPlot, for the views that plot the equation's curves
IDLE_FPS = 1 / 600  # with no input, a frame every 10 minutes: the app waits for events and uses no CPU
# Frames at full speed after the last input, then the true idle (hello_imgui's default is 3 s): long enough for
# ImGui's hover delays (a tooltip after 0.15 to 0.4 s at rest), short enough that a tap or a click costs a laptop's
# or a board's software renderer one second of redrawn frames, not three.
ACTIVE_AFTER_INPUT_S = 1.0
SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))
SIDE_TITLES = frozenset(spec.title for spec in VIEWS if spec.dock == SIDE)  # the views docked beside the 3D view
# After a signal, a frame that has run this long is not going to end: the app is ended without it (the first
# frame on llvmpipe under load takes a few seconds; a frozen one never ends).
STUCK_FRAME_SECONDS = 10.0


class LightingLab:
    """The app: one LabState, the views of the registry, and the window around them (the Shell of
    app/ui/shell.py)."""

    def __init__(self, preset: str | None = None, home: Path | None = None, language: str | None = None) -> None:
        document = Document(home)
        # --lang (`language`), else View > Language as saved, else the system locale (LANGUAGE, LC_ALL, …);
        # set before the session is restored, so that what it has to say about a repaired file is in it
        set_language(choose_language(language, document.saved_language(), os.environ))
        self.state = LabState(document)
        unwritable = document.check_home()
        restored = document.restore_session()
        self.startup_note = " · ".join(note for note in (unwritable, restored) if note) or None
        set_language(choose_language(language, document.settings.language, os.environ))
        self.startup_preset = preset
        self.renderer: Renderer | None = None
        self.views: dict[str, View] = {}
        self.hooks = Hooks()  # the views that have each optional hook (app/ui/views/__init__.py)
        self.dialogs = Dialogs()
        self.importer = Importer(glfw.post_empty_event)  # its thread wakes the idle app with its news
        self.logged_autosave_error: str | None = None  # the autosave's failure last put in the messages
        self.windowed_geometry: tuple[int, int, int, int] | None = None
        self.last_title = ""
        self.theme_applied: tuple[float, bool, bool] | None = None  # (ui_scale, high_contrast, touch_controls)
        self.clock = FrameClock()  # where each frame's time goes (View > Frame time, python -m app.bench)
        self.params: hello_imgui.RunnerParams | None = None
        self.soon: list[Callable[[], object]] = []  # run at the start of the next frame, on the GUI thread
        # run once after this frame's ImGui draw, before the swap (what ImGui drew is still there to read)
        self.after_draw: list[Callable[[], object]] = []
        self.waker: window.Waker | None = None
        self.pointer: TapInput | None = None  # the pointer's events, taps made clicks (app/ui/pointer.py)
        self.warmup: ShaderWarmup | None = None  # the variants a toggle or a thumbnail needs, readied in idle time
        self.folders_seen: tuple[float, ...] = ()
        self.dock_labels: dict[str, str] = {}  # a view's title → the label its dockable window has now
        self.window_flags: dict[str, int] = {}  # a view's title → its window flags but the background's
        self.presenting = False  # the docked views are hidden: the full-window 3D view is the only window
        self.side_view_shown: str | None = None  # the side's view whose tab was in front last (its gui ran)
        self.leaving = False  # the runner has left its frames (before_exit)

    def call_soon(self, function: Callable[[], object]) -> None:
        """Run `function` at the start of the next frame, on the GUI thread (where GL may be used): for
        code on another thread, such as a Test Engine test or a script driving the app."""
        self.soon.append(function)

    def handle_signals(self) -> None:
        """SIGINT (Ctrl+C), SIGTERM and SIGHUP end the app as File > Quit does, with no question (nobody may
        be there to answer, and the session keeps unsaved changes): the edit in progress is committed, the
        session and the layout are saved. A second signal before that is done forces the exit, and so does
        the first one when a frame does not end (STUCK_FRAME_SECONDS): the session is saved, not the layout."""
        def on_signal(signum: int, _frame: object) -> None:
            if self.waker is None:  # once the window is up, the Waker's thread handles signals
                self.close_for_signal(signum)

        for signum in SIGNALS:
            signal.signal(signum, on_signal)

    def close_for_signal(self, signum: int) -> None:
        if self.state.exit_requested:  # asked twice
            self._exit_now(signum)
        self.state.quit_confirmed = True
        self.state.exit_requested = True
        self.state.status = f"Closing ({signal.Signals(signum).name})…"
        if self.params is not None:
            self.params.app_shall_exit = True
        threading.Thread(target=self._exit_if_stuck, args=(signum,), name="lighting-lab exit", daemon=True).start()

    def _exit_if_stuck(self, signum: int) -> None:
        """Until the runner is leaving: end the app if the frame in progress has run past STUCK_FRAME_SECONDS,
        since the runner only leaves between frames (a frozen first frame kept one Ctrl+C from ending it)."""
        while not self.leaving:
            if self.clock.running() > STUCK_FRAME_SECONDS:
                self._exit_now(signum)
            time.sleep(0.25)

    def _exit_now(self, signum: int) -> None:
        """Save what can be saved (the edit in progress, the session), then end the process at once."""
        try:
            self.state.document.commit_edit()
            self.state.document.save_session()
        finally:
            os._exit(128 + signum)

    @property
    def language(self) -> str:
        return current_language()

    def set_language(self, code: str) -> None:
        """Switch every string the app draws to `code` now (View > Language), the views' titles included;
        their IDs stay, so the docking layout and every widget's state are kept."""
        set_language(code)
        if self.params is not None:
            docking = hello_imgui.get_runner_params().docking_params
            for spec in VIEWS:
                old = self.dock_labels.get(spec.title)
                if old is not None:
                    docking.dockable_window_of_name(old).label = self.dock_labels[spec.title] = spec.label
        self.state.status = _("Language: {name}").format(name=LANGUAGES.get(code, code))
        self.last_title = ""  # the title bar too

    def view(self, title: str) -> View:
        """The view of that title (after the window started), e.g. view("Viewport")."""
        return self.views[title]

    def show_view(self, title: str) -> None:
        """View > Views (Ctrl+1…): the view of that title in front, its dock's tab selected; the panel shown if
        it was hidden (presenting), and that view in front as it returns."""
        if not self.state.show_panel:
            self.state.show_panel = True
            if title in SIDE_TITLES:
                self.side_view_shown = title
            # The docked views and the status bar come back next frame, and the status bar takes the focus as it
            # appears: the view asks for it after that frame.
            self.call_soon(lambda: self.after_draw.append(lambda: self._focus_view(title)))
            return
        self._focus_view(title)

    def _focus_view(self, title: str) -> None:
        if self.params is not None:
            docking = hello_imgui.get_runner_params().docking_params
            docking.dockable_window_of_name(self.dock_labels[title]).focus_window_at_next_frame = True

    def run(self, command_id: str) -> None:
        """Run a command of the table (app/ui/commands.py) by its id, as its menu item or key does."""
        commands.BY_ID[command_id].run(self.state, self)

    # ---- runner ----

    def runner_params(self, window_size: tuple[int, int] = (1280, 720)) -> hello_imgui.RunnerParams:
        params = hello_imgui.RunnerParams()
        params.app_window_params.window_title = window.TITLE
        params.app_window_params.window_geometry.size = window_size
        params.imgui_window_params.show_menu_bar = True
        params.imgui_window_params.show_menu_app = False
        params.imgui_window_params.show_menu_view = False  # the app's own View menu replaces it
        params.imgui_window_params.show_status_bar = True
        params.imgui_window_params.show_status_fps = False
        params.imgui_window_params.default_imgui_window_type = (
            hello_imgui.DefaultImGuiWindowType.provide_full_screen_dock_space)
        params.imgui_window_params.enable_viewports = False
        params.fps_idling.fps_idle = IDLE_FPS  # a true idle: the Waker brings the frames that are needed
        params.fps_idling.time_active_after_last_event = ACTIVE_AFTER_INPUT_S
        params.ini_folder_type = hello_imgui.IniFolderType.absolute_path
        params.ini_filename = str(self.state.document.home / "imgui-layout.ini")
        # Where nothing can be written, hello_imgui would fail making the file's folder: the layout stays in memory.
        params.ini_disable = self.state.document.unwritable_home is not None
        params.docking_params = self._docking()
        params.callbacks.load_additional_fonts = window.load_fonts
        params.callbacks.post_init = self.post_init
        params.callbacks.before_exit = self.before_exit
        params.callbacks.show_menus = lambda: menus.show_menus(self.state, self)
        params.callbacks.show_status = self.show_status
        params.callbacks.show_gui = self.show_gui
        params.callbacks.pre_new_frame = self._pre_new_frame
        params.callbacks.before_imgui_render = self._ui_built
        params.callbacks.before_swap = self._drawn
        params.callbacks.after_swap = self.clock.swapped
        params.callbacks.confirm_exit = lambda: actions.request_quit(self.state)
        # No multisampling (hello_imgui asks for 8 samples): ImGui antialiases its own text and shapes, the 3D
        # view is drawn into a texture of its own, and on llvmpipe the samples took half of each frame.
        params.renderer_backend_options.open_gl_options.anti_aliasing_samples = 0
        self.params = params
        return params

    def _docking(self) -> hello_imgui.DockingParams:
        docking = hello_imgui.DockingParams()
        docking.docking_splits = [hello_imgui.DockingSplit("MainDockSpace", "PanelSpace", imgui.Dir.right, 0.38)]
        # The 3D view alone in its node needs no tab: the height goes to the picture (40% of the window
        # at 2× on 1280×720); the side's views keep their tabs.
        # Not hello_imgui's PassthruCentralNode: with it the dock space paints the window background over the
        # whole window under the docked views, a second layer of the window to draw each frame on llvmpipe.
        # The views docked in it draw no background either (_view_gui): the window's clear colour, the
        # theme's window background (window.apply_style), is theirs.
        docking.main_dock_space_node_flags = imgui.DockNodeFlags_.auto_hide_tab_bar
        # Tab belongs to the app (hide the panel), so ImGui must not also use it to move between fields.
        no_tabbing = imgui.WindowFlags_.no_nav_inputs
        dockables = []
        for spec in VIEWS:
            self.dock_labels[spec.title] = spec.label
            dockable = hello_imgui.DockableWindow(spec.label, spec.dock, functools.partial(self._view_gui, spec.title))
            dockable.can_be_closed = False
            dockable.remember_is_visible = False  # hidden only while presenting (_follow_presenting), never saved so
            # Never a horizontal scrollbar: the views wrap and stack to their width (app/ui/layout.py).
            self.window_flags[spec.title] = dockable.imgui_window_flags = no_tabbing | (
                0 if spec.scrolls else imgui.WindowFlags_.no_scrollbar | imgui.WindowFlags_.no_scroll_with_mouse)
            dockable.focus_window_at_next_frame = spec.focus_at_start
            dockables.append(dockable)
        docking.dockable_windows = dockables
        return docking

    def _pre_new_frame(self) -> None:
        self.clock.start()
        if self.pointer is not None:
            self.pointer.new_frame()
        self._follow_presenting()

    def _follow_presenting(self) -> None:
        """While the panel is hidden (Tab) the full-window 3D view is the only window: the docked views are
        hidden (ImGui keeps the dock layout for their return), the empty dock space paints nothing
        (PassthruCentralNode: an empty central node then draws no background) and neither does the status bar
        (hidden too), so nothing of ImGui's lies under the full window and its picture goes on the framebuffer
        directly, as the docked 3D view's does. Back from presenting, the side's tab that was in front is in
        front again."""
        presenting = not self.state.show_panel
        if presenting == self.presenting:
            return
        runner = hello_imgui.get_runner_params()
        docking = runner.docking_params
        for spec in VIEWS:
            dockable = docking.dockable_window_of_name(self.dock_labels[spec.title])
            dockable.is_visible = not presenting
            if not presenting and spec.title == self.side_view_shown:
                dockable.focus_window_at_next_frame = True
        passthru = imgui.DockNodeFlags_.passthru_central_node
        docking.main_dock_space_node_flags = (docking.main_dock_space_node_flags | passthru if presenting
                                              else docking.main_dock_space_node_flags & ~passthru)
        runner.imgui_window_params.show_status_bar = not presenting
        self.presenting = presenting

    def _view_gui(self, title: str) -> None:
        if title in self.views:
            self.views[title].gui(self.state)
            if title in SIDE_TITLES:
                self.side_view_shown = title
        # Docked in the main dock space, a view needs no background: the clear colour under it is the same
        # colour. Floating, it needs one, from its next frame.
        flags = self.window_flags[title] | (imgui.WindowFlags_.no_background if layout.in_dock_space() else 0)
        dockable = hello_imgui.get_runner_params().docking_params.dockable_window_of_name(self.dock_labels[title])
        if dockable.imgui_window_flags != flags:
            dockable.imgui_window_flags = flags

    def post_init(self) -> None:
        import moderngl

        from app.gpu.renderer import RendererError

        try:
            self.renderer = Renderer(moderngl.create_context())
        except RendererError as error:
            print(f"lighting-lab: {error}", file=sys.stderr)
            os._exit(1)  # the runner cannot be left cleanly from post_init; nothing is unsaved yet
        self.views = {spec.title: spec.make(self.renderer) for spec in VIEWS}
        self.hooks = Hooks.of(self.views.values())
        self.warmup = ShaderWarmup(self.renderer, glfw.post_empty_event)  # glfw may wake the app from any thread
        for view in self.hooks.warms_up:
            view.warmup = self.warmup
        # pyGLFW calls it with the paths as one list (it unpacks GLFW's count and array); its stub has GLFW's C form
        glfw.set_drop_callback(self.glfw_window(), self.on_drop)  # type: ignore[arg-type]
        self.pointer = TapInput(self.glfw_window(), lambda: self.state.document.settings.touch_controls)
        self.waker = window.Waker(self._needs_frame, self.close_for_signal)
        if self.startup_preset:
            actions.open_preset(self.state, self.startup_preset)
        if self.startup_note:  # after the open's own line, which would hide it
            self.state.status = " · ".join(note for note in (self.state.status, self.startup_note) if note)

    def _needs_frame(self) -> bool:
        """Asked by the Waker every 2 s while the app idles: a preset folder changed (the browser shows it),
        or the autosave failed and should be tried again."""
        folders = [source.folder for source in preset_sources(self.state)]
        seen, self.folders_seen = self.folders_seen, window.folders_signature(folders)
        return self.state.document.autosave_error is not None or (bool(seen) and seen != self.folders_seen)

    def before_exit(self) -> None:
        self.leaving = True
        self.state.show_panel = True
        self._follow_presenting()  # the docked views back before the layout is saved
        if self.waker is not None:
            self.waker.stop()
        if self.pointer is not None:
            self.pointer.release()
        if self.warmup is not None:
            self.warmup.release()
        self.state.document.commit_edit()
        self.state.document.save_session()
        for view in self.views.values():
            view.release()
        if self.renderer is not None:
            self.renderer.release()

    def glfw_window(self) -> window.GlfwWindow:
        from imgui_bundle.glfw_utils import glfw_window_hello_imgui

        return glfw_window_hello_imgui()

    # ---- the frame ----

    def show_gui(self) -> None:
        state = self.state
        while self.soon:
            self.soon.pop(0)()
        imguizmo_module.im_guizmo.begin_frame()
        settings = state.document.settings
        look = (settings.ui_scale, settings.high_contrast, settings.touch_controls)
        if look != self.theme_applied:
            window.apply_style(settings)
            self.theme_applied = look
        was_shown = state.show_panel
        commands.handle_keys(state, self)
        state.digit_keys_taken = False  # the Challenges view claims them again this frame if it has the focus
        if was_shown and not state.show_panel:
            imgui.set_window_focus(FULL_WINDOW)  # keys and the mouse go to the full-window view
        self.importer.follow(state)
        self.dialogs.gui(state)
        if self.dialogs.native is not None:
            hello_imgui.request_refresh()  # poll the running file dialog until it answers
        if not state.show_panel:
            for view in self.hooks.fills_window:
                view.full_window(state, alone=self.presenting)
        if not imgui.is_any_item_active() and not self._a_view_is_busy():
            state.document.commit_edit()
        if state.exit_requested and self.params is not None:
            self.params.app_shall_exit = True
        if imgui.get_current_context().input_events_queue.size() > 0 or (self.pointer and self.pointer.pending):
            # ImGui spreads events of one instant over frames (a presenter remote's Shift+6 arrives as four at
            # once), and so does the pointer's TapInput (a tap's press a frame after its jump): draw the next frame
            # now, or the idle app would keep the rest, and Shift held, till the next input.
            hello_imgui.request_refresh()
        self.update_title()
        self._bring_forward()
        self._warm_up()

    def _a_view_is_busy(self) -> bool:
        return any(view.busy for view in self.hooks.busy)

    def _bring_forward(self) -> None:
        """state.wants_view (a pin asks for the Probe or the Plots): its first view's tab to the front, unless one
        of them is in front already, or the docked views are hidden for presenting (the full-window view keeps
        the keys)."""
        wanted, self.state.wants_view = self.state.wants_view, ()
        if wanted and self.state.show_panel and self.side_view_shown not in wanted and wanted[0] in self.dock_labels:
            self._focus_view(wanted[0])
            hello_imgui.request_refresh()

    def _warm_up(self) -> None:
        """Idle-time work, on frames with no input: ready the shader variants one toggle away from the scene
        shown (app/ui/warmup.py), a few a frame, frames coming while some are left; then idle again."""
        if self.warmup is None:
            return
        self.warmup.follow(self.state.scene, self.state.lens)
        io = imgui.get_io()
        busy = (imgui.is_any_item_active() or any(io.mouse_down) or self._a_view_is_busy()
                or imgui.get_current_context().input_events_queue.size() > 0)
        if not self.warmup.pending or busy:
            return  # input brings the next frame; the warm-up goes on at the first frame without any
        start = time.perf_counter()
        if self.warmup.step():
            hello_imgui.request_refresh()
        self.clock.idle_work += time.perf_counter() - start

    def _ui_built(self) -> None:
        self.clock.scene = sum(view.scene_seconds for view in self.hooks.draws_scene)
        self.clock.idle_work += sum(view.take_idle_seconds() for view in self.hooks.works_when_idle)
        self.clock.built()
        if self.state.show_panel == self.presenting:  # Tab (or View > Panel) this frame: the next one follows it
            hello_imgui.request_refresh()
        for view in self.hooks.presents:
            view.present()  # the 3D view's picture, under what ImGui draws next (part of the UI draw)

    def _drawn(self) -> None:
        self.clock.drawn()
        while self.after_draw:
            self.after_draw.pop(0)()

    def show_status(self) -> None:
        """The latest status line, cut with "…" where it is wider than the window; hovered it shows in full,
        and a click opens View > Messages, every status line of the session."""
        state = self.state
        error = state.document.autosave_error
        if error != self.logged_autosave_error:
            self.logged_autosave_error = error
            state.log(error or "")
        text = one_line(error or state.status
                        or _("Click the object to pin a point (Probe view); Alt + hover previews one. F1: keys"))
        clock = self.clock.text() if state.show_frame_time else ""
        spacing = hello_imgui.em_size(2.0)
        room = imgui.get_content_region_avail().x - (imgui.calc_text_size(clock).x + spacing if clock else 0.0)
        shown = fitted(text, room)
        imgui.text(shown)
        hint = _("Click: every message of this session (View > Messages)")
        layout.tooltip(hint if shown == text else f"{text}\n\n{hint}")
        if imgui.is_item_clicked():
            state.show_messages = True
        if clock:
            imgui.same_line(0.0, spacing)
            imgui.text_disabled(clock)

    def on_drop(self, _window: object, paths: list[str]) -> None:
        """A file dropped onto the window opens as a preset (the first one, if several)."""
        if paths:
            actions.open_guarded(self.state, paths[0])

    # ---- commands that need the window ----

    def screenshot(self) -> Path | None:
        """F12: the 3D view as lighting-lab-YYYYMMDD-HHMMSS.png in the screenshot folder; another one in the
        same second is …-2.png, …-3.png: a screenshot never replaces one."""
        pixels = next((shown for view in self.hooks.fills_window if (shown := view.shown_pixels()) is not None),
                      None)
        if pixels is None:
            return None
        folder = window.screenshot_folder()
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        try:
            folder.mkdir(parents=True, exist_ok=True)
            path = write_new_png(pixels, folder, f"lighting-lab-{stamp}")
        except OSError as error:
            self.state.error = one_line(_("The screenshot could not be written to {folder}: {reason}").format(
                folder=folder, reason=error.strerror or error))
            return None
        self.state.status = one_line(_("Screenshot saved to {path}").format(path=path))
        return path

    @property
    def fullscreen(self) -> bool:
        return self.windowed_geometry is not None

    def toggle_fullscreen(self) -> None:
        self.windowed_geometry = window.toggle_fullscreen(self.glfw_window(), self.windowed_geometry)

    def update_title(self) -> None:
        title = self.state.document.title
        if title != self.last_title:
            glfw.set_window_title(self.glfw_window(), title)
            self.last_title = title


def fitted(text: str, width: float) -> str:
    """`text`, or its longest start that fits in `width` pixels with "…" after it."""
    if imgui.calc_text_size(text).x <= width:
        return text
    low, high = 0, len(text)  # the longest start that fits: low fits, high does not
    while high - low > 1:
        middle = (low + high) // 2
        if imgui.calc_text_size(text[:middle].rstrip() + "…").x <= width:
            low = middle
        else:
            high = middle
    return text[:low].rstrip() + "…"


def run_app(preset: str | None = None, language: str | None = None) -> int:
    """Open the app (optionally with a preset, and in `language`, "en" or "ko": the command line's --lang;
    None follows View > Language, else the system locale). Returns the process exit status."""
    if preset is not None:  # before any window: a broken, missing or odd file (a FIFO…) gets the loader's line
        try:
            presets.load(preset)
        except presets.PresetError as error:
            print(f"lighting-lab: {error}", file=sys.stderr)
            return 2
    problem = window.check_display()
    if problem:
        print(one_line(f"lighting-lab: {problem}"), file=sys.stderr)
        return 1
    app = LightingLab(preset, language=language)
    app.handle_signals()
    return run_window(app, app.runner_params())


def run_window(app: LightingLab, params: hello_imgui.RunnerParams) -> int:
    """Run the app's window until it closes; the exit status, with a start-up failure said in one line."""
    try:
        immapp.run(params, add_ons_params=ADD_ONS)
    except RuntimeError as error:
        if app.state.exit_requested:
            # A signal before the first frame: hello_imgui's exit screenshot then fails ImGui's check (there is
            # no frame to read). The app was asked to end and has ended; the session is saved as Quit saves it.
            app.state.document.commit_edit()
            app.state.document.save_session()
            return 0
        print(one_line("lighting-lab: " + start_failure(str(error))), file=sys.stderr)
        return 1
    return 0


def start_failure(reason: str) -> str:
    """The one line for a runner that failed as it started, saying what failed: a file hello_imgui could not
    write, one of ImGui's own checks, or else the window and its OpenGL context (check_display has already
    tried for an OpenGL 3.3 context, so that is rare)."""
    if "filesystem error" in reason:
        return _("the window could not start: a file could not be written ({reason}); set LIGHTING_LAB_HOME to "
                 "a folder you can write").format(reason=reason)
    if "IM_ASSERT" in reason or "Assert" in reason:
        return _("the window could not start: an internal check of the user interface failed ({reason}); "
                 "please report it").format(reason=reason)
    return _("the window could not start ({reason}); it needs OpenGL 3.3 (update the graphics driver, or try "
             "LIBGL_ALWAYS_SOFTWARE=1)").format(reason=reason)
