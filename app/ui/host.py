"""The window host: hello_imgui on GLFW with moderngl; menus, shortcuts, dialogs, the session.

`run_app(preset)` is what `lighting-lab [PRESET]` runs. `LightingLab.runner_params()` builds the
runner, so tests drive the very same app with the ImGui Test Engine.
"""

from __future__ import annotations

import datetime
import os
import shutil
import sys
from collections.abc import Callable
from pathlib import Path

# isort: off
# imgui_bundle first: pyGLFW then loads imgui-bundle's own libglfw, the one the runner uses.
from imgui_bundle import hello_imgui, imgui, immapp
from imgui_bundle import imguizmo as imguizmo_module
from imgui_bundle import portable_file_dialogs as pfd
import glfw
# isort: on

from app.core import help_text, presets
from app.core.document import Document
from app.core.model import OBJECTS, SHADINGS, TESSELLATION_RANGE, Camera
from app.core.resources import presets_dir
from app.gpu.offscreen import write_png
from app.ui.views.browser import PresetBrowser, Source, group_title, scan
from app.ui.views.panel import PanelState, draw_panel

TITLE = "Lighting Lab"
PRESET_FILTERS = ["Lighting Lab presets (*.json)", "*.json", "All files", "*"]
DEFAULT_FONT_SIZE = 14.5  # hello_imgui's default font size; the merged symbols match it
UI_SCALES = (0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0)
KEYS_HELP = [
    ("1 … 7", "switch a term on/off: emission, global ambient, ambient, diffuse, specular, attenuation, spot"),
    ("Shift+1 … Shift+5", "solo a term (show it alone); again to restore"),
    ("Shift+6, Shift+7", "show the factor att_i or spot_i alone; again to return"),
    ("0", "all terms on"),
    ("Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y", "undo / redo"),
    ("Ctrl+O / Ctrl+S / Ctrl+Shift+S", "open / save / save as"),
    ("F11", "fullscreen"),
    ("Tab", "hide or show the panel"),
    ("F12", "screenshot of the 3D view to PNG"),
    ("F1", "this help"),
    ("Left drag / right drag / wheel", "orbit / pan / zoom the 3D view"),
    ("Alt + hover the object", "the equation's terms at that point"),
]


def native_dialogs_available() -> bool:
    """portable-file-dialogs needs zenity, kdialog, qarma or matedialog on Linux; elsewhere it is native."""
    if os.environ.get("LIGHTING_LAB_NATIVE_DIALOGS") == "0":
        return False
    if sys.platform.startswith("linux"):
        return any(shutil.which(tool) for tool in ("zenity", "kdialog", "qarma", "matedialog"))
    return True


class LightingLab:
    """The app: one document, its viewport and panel, and the window around them."""

    def __init__(self, preset: str | None = None, home: Path | None = None) -> None:
        self.document = Document(home)
        self.startup_note = self.document.restore_session()
        self.startup_preset = preset
        self.panel_state = PanelState()
        self.renderer = None
        self.viewport = None
        self.browser: PresetBrowser | None = None
        self.show_panel = True
        self.show_help = False
        self.status = ""
        self.error_message: str | None = None  # shown in a popup until dismissed
        self.pending_action: Callable[[], object] | None = None  # waits for "discard unsaved changes?"
        self.pending_question = ""
        self.quit_requested = False
        self.path_dialog: tuple[str, Callable[[str], object]] | None = None  # in-app open/save fallback
        self.path_text = ""
        self.open_dialog: object | None = None  # a running portable-file-dialogs dialog
        self.open_dialog_kind = ""
        self.windowed_geometry: tuple[int, int, int, int] | None = None
        self.last_title = ""
        self.theme_applied: tuple[float, bool] | None = None
        self.params: hello_imgui.RunnerParams | None = None

    # ---- runner ----

    def runner_params(self, window_size: tuple[int, int] = (1280, 720)) -> hello_imgui.RunnerParams:
        params = hello_imgui.RunnerParams()
        params.app_window_params.window_title = TITLE
        params.app_window_params.window_geometry.size = window_size
        params.imgui_window_params.show_menu_bar = True
        params.imgui_window_params.show_menu_app = False
        params.imgui_window_params.show_menu_view = False  # the app's own View menu replaces it
        params.imgui_window_params.show_status_bar = True
        params.imgui_window_params.show_status_fps = False
        params.imgui_window_params.default_imgui_window_type = (
            hello_imgui.DefaultImGuiWindowType.provide_full_screen_dock_space)
        params.imgui_window_params.enable_viewports = False
        params.fps_idling.fps_idle = 0.5  # idle: a frame every 2 s (a clock-free UI); input wakes it at once
        params.ini_folder_type = hello_imgui.IniFolderType.absolute_path
        params.ini_filename = str(self.document.home / "imgui-layout.ini")
        params.docking_params = self._docking()
        params.callbacks.load_additional_fonts = load_fonts
        params.callbacks.post_init = self.post_init
        params.callbacks.before_exit = self.before_exit
        params.callbacks.show_menus = self.show_menus
        params.callbacks.show_status = self.show_status
        params.callbacks.show_gui = self.show_gui
        params.callbacks.confirm_exit = self.confirm_exit
        self.params = params
        return params

    def _docking(self) -> hello_imgui.DockingParams:
        split = hello_imgui.DockingSplit("MainDockSpace", "PanelSpace", imgui.Dir.right, 0.38)
        viewport = hello_imgui.DockableWindow("Viewport", "MainDockSpace", self.viewport_window)
        viewport.can_be_closed = False
        # Tab belongs to the app (hide the panel), so ImGui must not also use it to move between fields.
        no_tabbing = imgui.WindowFlags_.no_nav_inputs
        viewport.imgui_window_flags = (imgui.WindowFlags_.no_scrollbar | imgui.WindowFlags_.no_scroll_with_mouse
                                       | no_tabbing)
        panel = hello_imgui.DockableWindow("Lighting", "PanelSpace", self.panel_window)
        panel.can_be_closed = False
        panel.imgui_window_flags = imgui.WindowFlags_.horizontal_scrollbar | no_tabbing
        panel.focus_window_at_next_frame = True  # the panel's tab is in front at start
        browser = hello_imgui.DockableWindow("Presets", "PanelSpace", self.browser_window)
        browser.can_be_closed = False
        browser.imgui_window_flags = no_tabbing
        docking = hello_imgui.DockingParams()
        docking.docking_splits = [split]
        docking.dockable_windows = [viewport, browser, panel]
        return docking

    def post_init(self) -> None:
        import moderngl

        from app.gpu.renderer import Renderer, RendererError
        from app.ui.views.viewport import Viewport

        try:
            self.renderer = Renderer(moderngl.create_context())
        except RendererError as error:
            print(f"lighting-lab: {error}", file=sys.stderr)
            os._exit(1)  # the runner cannot be left cleanly from post_init; nothing is unsaved yet
        self.viewport = Viewport(self.renderer)
        self.browser = PresetBrowser(self.renderer)
        glfw.set_drop_callback(self.glfw_window(), self.on_drop)
        if self.startup_preset:
            self.open_preset(self.startup_preset)
        elif self.startup_note:
            self.status = self.startup_note

    def before_exit(self) -> None:
        self.document.commit_edit()
        self.document.save_session()
        if self.viewport is not None:
            self.viewport.release()
        if self.browser is not None:
            self.browser.release()
        if self.renderer is not None:
            self.renderer.release()

    def glfw_window(self):  # type: ignore[no-untyped-def]
        from imgui_bundle.glfw_utils import glfw_window_hello_imgui

        return glfw_window_hello_imgui()

    # ---- the frame ----

    def show_gui(self) -> None:
        imguizmo_module.im_guizmo.begin_frame()
        self.apply_style()
        self.handle_shortcuts()
        self.poll_native_dialog()
        self.modals()
        if not self.show_panel:
            self.full_window_view()
        if self.show_help:
            self.help_window()
        if not imgui.is_any_item_active() and not (self.viewport and self.viewport.gizmo_active):
            self.document.commit_edit()
        self.update_title()

    def viewport_window(self) -> None:
        if self.viewport is None:
            return
        self.viewport.factor_view = self.panel_state.terms.factor_view
        if not self.show_panel:
            imgui.text_disabled("The 3D view fills the window; Tab brings the panel back.")
            return
        scene = self.document.scene
        self.viewport_toolbar()
        if self.renderer is not None and self.renderer.shader_error:
            imgui.text_colored(imgui.ImVec4(1, 0.4, 0.4, 1), "Shader error (showing the last good shaders):")
            imgui.text_wrapped(self.renderer.shader_error)
        self.viewport.gui(scene)

    def full_window_view(self) -> None:
        """With the panel hidden (Tab), the 3D view alone fills the window: for presenting."""
        if self.viewport is None:
            return
        self.viewport.factor_view = self.panel_state.terms.factor_view
        work = imgui.get_main_viewport()
        imgui.set_next_window_pos(work.work_pos)
        imgui.set_next_window_size(work.work_size)
        flags = (imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_saved_settings
                 | imgui.WindowFlags_.no_nav_inputs | imgui.WindowFlags_.no_docking
                 | imgui.WindowFlags_.no_scroll_with_mouse)
        imgui.push_style_var(imgui.StyleVar_.window_padding, imgui.ImVec2(0, 0))
        if imgui.begin("##full window view", None, flags)[0]:
            self.viewport.gui(self.document.scene)
        imgui.end()
        imgui.pop_style_var()

    def viewport_toolbar(self) -> None:
        """Object, tessellation, shading, view and light controls; they wrap onto more lines when narrow."""
        view = self.document.scene.view
        viewport = self.viewport
        assert viewport is not None
        em = hello_imgui.em_size()
        text_width = imgui.calc_text_size
        right_edge = imgui.get_cursor_screen_pos().x + imgui.get_content_region_avail().x

        def next_item(width: float, first: bool = False) -> None:
            """Stay on this line if an item `width` wide still fits, else start a new line."""
            if first:
                return
            if imgui.get_item_rect_max().x + imgui.get_style().item_spacing.x + width < right_edge:
                imgui.same_line()

        label_gap = imgui.get_style().item_inner_spacing.x
        next_item(7 * em + label_gap + text_width("Object").x, first=True)
        imgui.set_next_item_width(7 * em)
        if imgui.begin_combo("Object", view.object):
            for kind in OBJECTS:
                if imgui.selectable(kind, kind == view.object)[0]:
                    view.object = kind
            imgui.end_combo()
        next_item(7 * em + label_gap + text_width("Tessellation").x)
        imgui.set_next_item_width(7 * em)
        _, view.tessellation = imgui.slider_int("Tessellation", view.tessellation, *TESSELLATION_RANGE,
                                                flags=imgui.SliderFlags_.always_clamp)
        for shading in SHADINGS:
            label = shading.replace("_", "-")
            next_item(imgui.get_frame_height() + label_gap + text_width(label).x)
            if imgui.radio_button(label, view.shading == shading):
                view.shading = shading
            imgui.set_item_tooltip(help_text.SHADING[shading])
        next_item(text_width("Reset view").x + 2 * imgui.get_style().frame_padding.x)
        if imgui.button("Reset view"):
            self.document.scene.camera = Camera()
        next_item(imgui.get_frame_height() + label_gap + text_width("Show lights").x)
        _, viewport.show_lights = imgui.checkbox("Show lights", viewport.show_lights)
        next_item(8 * em + label_gap + text_width("Move light").x)
        imgui.set_next_item_width(8 * em)
        selected = viewport.selected_light
        label = "none" if selected is None else f"GL_LIGHT{selected}"
        if imgui.begin_combo("Move light", label):
            if imgui.selectable("none", selected is None)[0]:
                viewport.selected_light = None
            for index, light in enumerate(self.document.scene.lights):
                if light.enabled and imgui.selectable(f"GL_LIGHT{index}", selected == index)[0]:
                    viewport.selected_light = index
            imgui.end_combo()
        imgui.set_item_tooltip("Drag the gizmo in the view to move this light's position.")

    def panel_window(self) -> None:
        scene = self.document.scene
        if not self.show_panel:
            return
        if scene.notes:  # the lesson's notes, in full contrast for a projector; folds away when known
            title = f"{scene.name or 'Notes'}###scene notes"
            if imgui.collapsing_header(title, imgui.TreeNodeFlags_.default_open):
                imgui.push_text_wrap_pos(0.0)
                imgui.text_unformatted(scene.notes)
                imgui.pop_text_wrap_pos()
        elif scene.name:
            imgui.text(scene.name)
        draw_panel(scene, self.panel_state)

    def preset_sources(self) -> list[Source]:
        return [Source("Shipped presets", presets_dir(), True)] + [
            Source(f"Your folder: {Path(folder).name or folder}", Path(folder), False)
            for folder in self.document.settings.preset_folders]

    def browser_window(self) -> None:
        if self.browser is None:
            return
        self.browser.gui(
            self.preset_sources(),
            open_preset=lambda path, shipped: self.guard_unsaved(lambda: self.open_preset(path, shipped)),
            add_folder=self.ask_preset_folder,
            remove_folder=self.remove_preset_folder,
        )

    def ask_preset_folder(self) -> None:
        if native_dialogs_available():
            self.open_dialog = pfd.select_folder("Add a folder of presets", str(Path.home()))
            self.open_dialog_kind = "folder"
        else:
            self.ask_path("Add a folder of presets", self.add_preset_folder)
            self.path_text = str(Path.home())

    def add_preset_folder(self, folder: str) -> None:
        path = Path(folder).expanduser().resolve()
        if not path.is_dir():
            self.error_message = f"{folder} is not a folder; choose a folder that holds preset (.json) files"
            return
        folders = self.document.settings.preset_folders
        if str(path) not in folders:
            folders.append(str(path))
            self.document.save_session()
        self.status = f"Added the preset folder {path}"

    def remove_preset_folder(self, folder: Path) -> None:
        folders = self.document.settings.preset_folders
        if str(folder) in folders:
            folders.remove(str(folder))
            self.document.save_session()

    def show_status(self) -> None:
        imgui.text(self.status or "Alt + hover the object: the equation's terms at that point.  F1: keys")

    # ---- menus ----

    def show_menus(self) -> None:
        if imgui.begin_menu("File"):
            if imgui.menu_item("Open…", "Ctrl+O", False)[0]:
                self.ask_open()
            if imgui.menu_item("Save", "Ctrl+S", False)[0]:
                self.save()
            if imgui.menu_item("Save As…", "Ctrl+Shift+S", False)[0]:
                self.ask_save_as()
            if imgui.begin_menu("Recent files", bool(self.document.settings.recent_files)):
                for index, path in enumerate(self.document.settings.recent_files):
                    if imgui.menu_item(f"{path}###recent{index}", "", False)[0]:
                        self.guard_unsaved(lambda p=path: self.open_preset(p))
                imgui.end_menu()
            imgui.separator()
            if imgui.menu_item("Reset to OpenGL defaults", "", False)[0]:
                self.document.reset_to_defaults()  # one undo step: nothing is lost, so no question
            imgui.separator()
            if imgui.menu_item("Quit", "Alt+F4", False)[0]:
                self.request_quit()
            imgui.end_menu()
        if imgui.begin_menu("Edit"):
            if imgui.menu_item("Undo", "Ctrl+Z", False, bool(self.document.history.undo_stack))[0]:
                self.document.undo()
            if imgui.menu_item("Redo", "Ctrl+Shift+Z", False, bool(self.document.history.redo_stack))[0]:
                self.document.redo()
            imgui.end_menu()
        if imgui.begin_menu("Presets"):
            for index, source in enumerate(self.preset_sources()):
                if index == 0:
                    self.preset_menu(scan(source.folder))
                elif imgui.begin_menu(source.title):
                    self.preset_menu(scan(source.folder), shipped=False)
                    imgui.end_menu()
            imgui.separator()
            if imgui.menu_item("Add a folder of presets…", "", False)[0]:
                self.ask_preset_folder()
            imgui.end_menu()
        if imgui.begin_menu("View"):
            settings = self.document.settings
            if imgui.menu_item("Fullscreen", "F11", self.windowed_geometry is not None)[0]:
                self.toggle_fullscreen()
            if imgui.menu_item("Show panel", "Tab", self.show_panel)[0]:
                self.show_panel = not self.show_panel
            if imgui.menu_item("Screenshot of the 3D view", "F12", False)[0]:
                self.screenshot()
            if imgui.begin_menu("UI scale"):
                for scale in UI_SCALES:
                    if imgui.menu_item(f"{scale:g}×", "", settings.ui_scale == scale)[0]:
                        settings.ui_scale = scale
                        self.document.save_session()
                imgui.end_menu()
            if imgui.menu_item("High-contrast theme", "", settings.high_contrast)[0]:
                settings.high_contrast = not settings.high_contrast
                self.document.save_session()
            imgui.end_menu()
        if imgui.begin_menu("Help"):
            if imgui.menu_item("Keys", "F1", self.show_help)[0]:
                self.show_help = not self.show_help
            imgui.end_menu()

    def preset_menu(self, groups: dict[str, list[Path]], shipped: bool = True) -> None:
        for group, paths in groups.items():
            if group and not imgui.begin_menu(group_title(group)):
                continue
            for path in paths:
                if imgui.menu_item(path.stem.replace("-", " "), "", False)[0]:
                    self.guard_unsaved(lambda p=path: self.open_preset(p, shipped))
            if group:
                imgui.end_menu()

    # ---- actions ----

    def open_preset(self, path: str | os.PathLike[str], shipped: bool = False) -> bool:
        """Open a preset; on failure show the loader's message and leave the scene untouched."""
        opener = self.document.open_shipped if shipped else self.document.open
        return self._file_action(lambda: opener(Path(path)), f"Opened {Path(path).name}", "Not opened")

    def save(self) -> None:
        if self.document.path is None:
            self.ask_save_as()
            return
        self.save_to(str(self.document.path))

    def save_to(self, path: str) -> bool:
        return self._file_action(lambda: self.document.save(path), f"Saved {path}", "Not saved")

    def _file_action(self, action: Callable[[], None], done: str, failed: str) -> bool:
        """Run a document file action; a PresetError is shown in the UI (one line) instead of raised."""
        try:
            action()
        except presets.PresetError as error:
            self.error_message = str(error)
            self.status = f"{failed}: {error}"
            return False
        self.status = done
        return True

    def ask_open(self) -> None:
        def choose() -> None:
            if native_dialogs_available():
                self.open_dialog = pfd.open_file("Open a preset", str(presets_dir()), PRESET_FILTERS)
                self.open_dialog_kind = "open"
            else:
                self.ask_path("Open preset", self.open_preset)
        self.guard_unsaved(choose)

    def ask_save_as(self) -> None:
        if native_dialogs_available():
            default = str(self.document.path or Path.cwd() / "scene.json")
            self.open_dialog = pfd.save_file("Save the preset as", default, PRESET_FILTERS)
            self.open_dialog_kind = "save"
        else:
            self.ask_path("Save preset as", self.save_to)

    def ask_path(self, title: str, action: Callable[[str], object]) -> None:
        self.path_dialog = (title, action)
        self.path_text = str(self.document.path or Path.cwd() / "scene.json")

    def poll_native_dialog(self) -> None:
        dialog = self.open_dialog
        if dialog is None or not dialog.ready(0):  # type: ignore[attr-defined]
            return
        result = dialog.result()  # type: ignore[attr-defined]
        self.open_dialog = None
        if self.open_dialog_kind == "open" and result:
            self.open_preset(result[0])
        elif self.open_dialog_kind == "save" and result:
            self.save_to(result if result.endswith(".json") else result + ".json")
        elif self.open_dialog_kind == "folder" and result:
            self.add_preset_folder(result)

    def on_drop(self, _window: object, paths: list[str]) -> None:
        """A file dropped onto the window opens as a preset (the first one, if several)."""
        if paths:
            self.guard_unsaved(lambda: self.open_preset(paths[0]))

    def guard_unsaved(self, action: Callable[[], object]) -> None:
        """Run `action` (which replaces the scene) now, or after the user agrees to discard unsaved changes."""
        if not self.document.dirty:
            action()
            return
        self.pending_action = action
        if self.document.path is not None:
            self.pending_question = f"{self.document.path.name} has unsaved changes. Discard them?"
        else:
            self.pending_question = "This scene has changes that are not saved in any file. Discard them?"

    def request_quit(self) -> None:
        if self.confirm_exit():
            assert self.params is not None
            self.params.app_shall_exit = True

    def confirm_exit(self) -> bool:
        """Closing asks first only if a named file has unsaved changes (the session keeps the rest)."""
        if self.document.dirty and self.document.path is not None and not self.quit_requested:
            self.pending_question = f"Save the changes to {self.document.path.name} before closing?"
            self.pending_action = self._quit_without_saving
            return False
        return True

    def _quit_without_saving(self) -> None:
        self.quit_requested = True
        assert self.params is not None
        self.params.app_shall_exit = True

    def screenshot(self) -> Path | None:
        if self.viewport is None or self.viewport.target is None:
            return None
        folder = screenshot_folder()
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
        path = folder / f"lighting-lab-{stamp}.png"
        try:
            folder.mkdir(parents=True, exist_ok=True)
            write_png(self.viewport.read_pixels(), path)
        except OSError as error:
            self.error_message = f"The screenshot could not be written to {path}: {error.strerror or error}"
            return None
        self.status = f"Screenshot saved to {path}"
        return path

    def toggle_fullscreen(self) -> None:
        window = self.glfw_window()
        if self.windowed_geometry is None:
            x, y = glfw.get_window_pos(window)
            width, height = glfw.get_window_size(window)
            monitor = glfw.get_primary_monitor()
            mode = glfw.get_video_mode(monitor)
            self.windowed_geometry = (x, y, width, height)
            glfw.set_window_monitor(window, monitor, 0, 0, mode.size.width, mode.size.height, mode.refresh_rate)
        else:
            x, y, width, height = self.windowed_geometry
            self.windowed_geometry = None
            glfw.set_window_monitor(window, None, x, y, width, height, 0)

    # ---- keys ----

    def handle_shortcuts(self) -> None:
        from app.core import term_switches

        io = imgui.get_io()
        if io.want_text_input:
            return  # typing into a field: the keys belong to it
        ctrl, shift = io.key_ctrl, io.key_shift

        def pressed(key: imgui.Key) -> bool:
            return imgui.is_key_pressed(key, False)

        if ctrl:
            if pressed(imgui.Key.z):
                self.document.redo() if shift else self.document.undo()
            elif pressed(imgui.Key.y):
                self.document.redo()
            elif pressed(imgui.Key.o):
                self.ask_open()
            elif pressed(imgui.Key.s):
                self.ask_save_as() if shift else self.save()
            return
        if pressed(imgui.Key.f11):
            self.toggle_fullscreen()
        if pressed(imgui.Key.f12):
            self.screenshot()
        if pressed(imgui.Key.f1):
            self.show_help = not self.show_help
        if pressed(imgui.Key.tab) and not imgui.is_any_item_active():
            self.show_panel = not self.show_panel
            if not self.show_panel:
                imgui.set_window_focus("##full window view")
        for shortcut in term_switches.SHORTCUTS:
            if shortcut.key.shift == shift and pressed(getattr(imgui.Key, f"_{shortcut.key.name}")):
                term_switches.apply_shortcut(self.document.scene.terms, self.panel_state.terms, shortcut)

    # ---- popups ----

    def modals(self) -> None:
        em = hello_imgui.em_size()
        if self.error_message is not None:
            imgui.open_popup("Problem")
        imgui.set_next_window_size(imgui.ImVec2(34 * em, 0))
        if imgui.begin_popup_modal("Problem", None, imgui.WindowFlags_.always_auto_resize)[0]:
            imgui.push_text_wrap_pos(32 * em)
            imgui.text(self.error_message or "")
            imgui.pop_text_wrap_pos()
            imgui.text_disabled("The current scene was left as it was.")
            if imgui.button("OK", imgui.ImVec2(8 * em, 0)) or imgui.is_key_pressed(imgui.Key.escape):
                self.error_message = None
                imgui.close_current_popup()
            imgui.end_popup()

        if self.pending_action is not None:
            imgui.open_popup("Unsaved changes")
        if imgui.begin_popup_modal("Unsaved changes", None, imgui.WindowFlags_.always_auto_resize)[0]:
            imgui.text(self.pending_question)
            if self.document.path is not None:
                if imgui.button("Save", imgui.ImVec2(8 * em, 0)):
                    if self.save_to(str(self.document.path)):
                        self._run_pending()
                    else:
                        self.pending_action = None  # the save failed: its message shows; nothing else happens
                    imgui.close_current_popup()
                imgui.same_line()
            if imgui.button("Discard changes", imgui.ImVec2(10 * em, 0)):
                self._run_pending()
                imgui.close_current_popup()
            imgui.same_line()
            if imgui.button("Cancel", imgui.ImVec2(8 * em, 0)) or imgui.is_key_pressed(imgui.Key.escape):
                self.pending_action = None
                imgui.close_current_popup()
            imgui.end_popup()

        if self.path_dialog is not None:
            imgui.open_popup(self.path_dialog[0])
            title, action = self.path_dialog
            imgui.set_next_window_size(imgui.ImVec2(40 * em, 0))
            if imgui.begin_popup_modal(title, None, imgui.WindowFlags_.always_auto_resize)[0]:
                imgui.text("File path:")
                imgui.set_next_item_width(38 * em)
                entered, self.path_text = imgui.input_text("##path", self.path_text,
                                                           imgui.InputTextFlags_.enter_returns_true)
                if imgui.button("OK", imgui.ImVec2(8 * em, 0)) or entered:
                    self.path_dialog = None
                    imgui.close_current_popup()
                    action(self.path_text)
                imgui.same_line()
                if imgui.button("Cancel", imgui.ImVec2(8 * em, 0)):
                    self.path_dialog = None
                    imgui.close_current_popup()
                imgui.end_popup()

    def _run_pending(self) -> None:
        action, self.pending_action = self.pending_action, None
        if action is not None:
            action()

    def help_window(self) -> None:
        em = hello_imgui.em_size()
        imgui.set_next_window_size(imgui.ImVec2(44 * em, 0), imgui.Cond_.appearing)
        visible, self.show_help = imgui.begin("Keys", self.show_help)
        if visible and imgui.begin_table("keys", 2, imgui.TableFlags_.row_bg | imgui.TableFlags_.borders_inner_v):
            for key, meaning in KEYS_HELP:
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text(key)
                imgui.table_next_column()
                imgui.text_wrapped(meaning)
            imgui.end_table()
        imgui.end()

    # ---- look ----

    def apply_style(self) -> None:
        """Theme and UI scale (a projector multiplier on top of the monitor's DPI scale)."""
        settings = self.document.settings
        wanted = (settings.ui_scale, settings.high_contrast)
        if wanted == self.theme_applied:
            return
        theme = (hello_imgui.ImGuiTheme_.white_is_white if settings.high_contrast
                 else hello_imgui.ImGuiTheme_.darcula_darker)
        hello_imgui.apply_theme(theme)
        style = imgui.get_style()
        style.scale_all_sizes(settings.ui_scale)
        style.font_scale_main = settings.ui_scale
        self.theme_applied = wanted

    def update_title(self) -> None:
        title = self.document.title
        if title != self.last_title:
            glfw.set_window_title(self.glfw_window(), title)
            self.last_title = title


def load_fonts() -> None:
    """hello_imgui's default font, with the math symbols it lacks (⊙, ∈, →, ≠ …) merged in from the Latin
    Modern Math font that imgui-bundle ships, so the spec's notation shows as written."""
    hello_imgui.imgui_default_settings.load_default_font_with_font_awesome_icons()
    hello_imgui.load_font("fonts/latex/latinmodern-math.otf", DEFAULT_FONT_SIZE,
                          hello_imgui.FontLoadingParams(merge_to_last_font=True))


def screenshot_folder() -> Path:
    pictures = Path.home() / "Pictures"
    return (pictures if pictures.is_dir() else Path.cwd()) / "Lighting Lab"


def check_display() -> str | None:
    """None if a window with OpenGL 3.3 can be opened, else a one-line reason with what to do."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        return ("no display found (DISPLAY is not set): start it from a desktop session, or under a virtual "
                "screen with `xvfb-run -a lighting-lab`; `lighting-lab render` makes PNGs without one")
    reporting, glfw.ERROR_REPORTING = glfw.ERROR_REPORTING, "ignore"  # the reason is reported here instead
    try:
        if not glfw.init():
            return "GLFW could not open the display; check DISPLAY, or run under `xvfb-run -a lighting-lab`"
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
            return ("this display offers no OpenGL 3.3 core context; update the graphics driver, or use Mesa's "
                    "software renderer (LIBGL_ALWAYS_SOFTWARE=1)")
        glfw.destroy_window(probe)
        return None
    finally:
        glfw.terminate()
        glfw.ERROR_REPORTING = reporting


def run_app(preset: str | None = None) -> int:
    """Open the app (optionally with a preset). Returns the process exit status."""
    problem = check_display()
    if problem:
        print(f"lighting-lab: {problem}", file=sys.stderr)
        return 1
    if preset is not None and not Path(preset).is_file():
        print(f"lighting-lab: {preset}: no such file; give the path of a preset (.json)", file=sys.stderr)
        return 2
    app = LightingLab(preset)
    try:
        immapp.run(app.runner_params())
    except RuntimeError as error:
        print(f"lighting-lab: the window could not start ({error}); it needs OpenGL 3.3 "
              "(update the graphics driver, or try LIBGL_ALWAYS_SOFTWARE=1)", file=sys.stderr)
        return 1
    return 0
