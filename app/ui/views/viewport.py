"""The 3D view: the renderer's framebuffer in a dockable window, with its toolbar, orbit/zoom/pan and a
gizmo to drag the selected light. Redraws the scene only when the scene, the lens or the size changed."""

from __future__ import annotations

import copy
import time

import numpy as np
from imgui_bundle import hello_imgui, imgui
from imgui_bundle import imguizmo as imguizmo_module

from app.core import actions, analysis, help_text, term_switches
from app.core import camera as camera_math
from app.core.camera import light_in_world_space
from app.core.i18n import N_, _, tr_id
from app.core.markers import ARROW_DISTANCE, ARROW_LENGTH, POINT_RADIUS, light_places, swatch_color
from app.core.model import (
    MESH_FILE,
    OBJECT_NAMES,
    OBJECTS,
    SHADINGS,
    TERM_NAMES,
    TESSELLATION_RANGE,
    Camera,
    Light,
    Scene,
    Shape,
    check_position,
    set_shape,
    shape_text,
)
from app.core.state import LabState, Lens, Pin, PinPixel
from app.gpu.renderer import Renderer, RenderTarget
from app.ui import theme, window
from app.ui.layout import framebuffer_rect, in_dock_space, wrap_lines

gizmo = imguizmo_module.im_guizmo
FULL_WINDOW = "##full window view"  # the window the 3D view fills while the panel is hidden
CLICK_SLOP = 4.0  # a left press and release closer than this (px) is a click: it pins the point
PIN_SEEN_DISTANCE = 0.02  # the surface under the pin's pixel is the pin's own if this close (world units)
DARK_LUMINANCE = 0.2  # a vector's colour darker than this gets a light outline (a black light's VP_pli)
VECTOR_COLOURS = {"n": (1.0, 1.0, 1.0), "VP_e": (0.3, 0.9, 1.0), "h": (1.0, 0.55, 0.9)}  # VP, ŝ: the light's

ORBIT_DEG_PER_EM = 6.0  # mouse drag → camera turn, per em of mouse travel
ZOOM_PER_WHEEL_STEP = 0.9
TOUCH_ZOOM_STEPS = 2  # a touch control's zoom button zooms as this many wheel steps do
PIN_RADIUS_EM = 0.55  # a pin's disc as drawn (touch controls: at least half a touch target)
GIZMO_SIZE = 0.1  # ImGuizmo's own size (set_gizmo_size_clip_space), with touch controls off
# With touch controls, the gizmo's arrows are this many touch targets long, so that its plane handles (from 0.5 to
# 0.8 of an arrow's length) are one target across.
TOUCH_GIZMO_TARGETS = 10 / 3
MIN_SIZE = 16


class Viewport:
    """Shows the scene drawn by the renderer into a target the size of the window's content region.

    Public, for the host and tests: `size` (the image in pixels), `image_origin` (its top-left corner in
    window pixels), `gizmo_active` (a light is being dragged), `read_pixels()`, `touch_pan` (View > Touch controls'
    Pan is on), `pin_under(state, mouse)`.
    """

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.size = (0, 0)
        self.target: RenderTarget | None = None
        self._drawn: tuple[Scene, Lens, tuple[int, int]] | None = None  # what was last drawn
        self.gizmo_active = False
        self.scene_seconds = 0.0  # the last frame's scene pass (0 if it did not draw), for the frame clock
        self.measure = False  # finish GL after the scene pass, so that its time is its own (frame time shown)
        self.hovered = False
        self.drag_button: int | None = None  # the mouse button of a camera drag under way
        self.image_origin = (0.0, 0.0)  # where the image was last drawn, in window pixels
        # where present() puts the picture this frame: its rectangle and the window's clip rectangle, each
        # (x, y from the bottom left, width, height) in framebuffer pixels; None: ImGui draws it, or nothing
        self.present_at: tuple[tuple[int, int, int, int], tuple[int, int, int, int]] | None = None
        self.presented = False  # whether the last frame's picture was put on the framebuffer by present()
        self.press: tuple[float, float] | None = None  # where a left press on the image began (a click pins)
        self.dragged_to: tuple[float, float] | None = None  # where the camera drag under way last moved the camera
        self._pin_seen: tuple[object, int] = (None, 0)  # the pins when the pin's pixel was last read
        self._segments_for: tuple[Scene, object, list[analysis.Segment]] | None = None
        self.sign_rects: list[tuple[float, float, float, float]] = []  # the lights' signs and labels last drawn
        self.legend_rect: tuple[float, float, float, float] | None = None  # the lights' legend last drawn
        self.vector_labels: list[tuple[str, tuple[float, float, float, float]]] = []  # (label, rect) last drawn
        self.banner_rect: tuple[float, float, float, float] | None = None  # the caption at the bottom last drawn
        self.touch_pan = False  # touch controls' Pan: a left drag pans instead of orbiting
        self.touch_rects: dict[str, tuple[float, float, float, float]] = {}  # the touch controls last drawn, by ID
        self._gizmo_style: dict[str, float] = {}  # ImGuizmo's own style, before touch controls changed it
        self.touch_handle_active = False  # touch controls' handle over the gizmo's centre is being dragged
        from app.ui.views.figure_modes import PictureModes

        self.modes = PictureModes(renderer)  # the other pictures it can show (issue 11): Picture in its toolbar

    # ---- GL ----

    def _resize(self, size: tuple[int, int]) -> None:
        if size == self.size and self.target is not None:
            return
        self.release()
        self.size = size
        self.target = self.renderer.create_target(size)

    def draw_scene(self, scene: Scene, lens: Lens, size: tuple[int, int]) -> bool:
        """Render into the viewport texture if the scene, the lens or the size changed. True if it drew."""
        self._resize((max(size[0], MIN_SIZE), max(size[1], MIN_SIZE)))
        self.scene_seconds = 0.0
        if self._drawn == (scene, lens, self.size):
            return False
        assert self.target is not None
        start = time.perf_counter()
        self.renderer.render_to_target(scene, self.target, lens)
        if self.measure:
            self.renderer.ctx.finish()  # the scene's own time, not left for the UI draw to wait for
        self.scene_seconds = time.perf_counter() - start
        self._drawn = (scene.copy(), copy.copy(lens), self.size)
        return True

    def read_pixels(self) -> np.ndarray:
        """The viewport image as (H, W, 3) uint8, top row first (for F12 screenshots and tests)."""
        assert self.target is not None
        return self.target.read_rgb()

    def shown_pixels(self) -> np.ndarray | None:
        """What the view shows, (H, W, 3) uint8, for F12: the lit picture, or the current picture mode's figure;
        None before it drew."""
        figure = self.modes.figure() if self.modes.active else None
        if figure is not None:
            return figure
        return None if self.target is None else self.read_pixels()

    @property
    def busy(self) -> bool:
        """A light's gizmo is being dragged: the edit is still open (the host's Busy hook)."""
        return self.gizmo_active

    def release(self) -> None:
        if self.target is not None:
            self.renderer.release_target(self.target)
        self.target = None
        self._drawn = None
        self.modes.release()

    # ---- ImGui ----

    def gui(self, state: LabState) -> None:
        """The docked window: the toolbar, then the image (or a note while the image fills the window)."""
        if not state.show_panel:
            imgui.text_disabled(_("The 3D view fills the window; Tab brings the panel back."))
            return
        toolbar(state)
        if self.renderer.shader_error:
            imgui.text_colored(theme.vec4(theme.palette().error), _("Shader error (showing the last good shaders):"))
            imgui.text_wrapped(self.renderer.shader_error)
        self.image(state)

    def full_window(self, state: LabState, alone: bool = False) -> None:
        """With the panel hidden (Tab), the 3D view alone fills the window: for presenting. `alone`: no other
        window is drawn under it (the host hid the docked views), so it needs no background of its own (the
        clear colour is the same) and its picture goes on the framebuffer directly (present)."""
        work = imgui.get_main_viewport()
        imgui.set_next_window_pos(work.work_pos)
        imgui.set_next_window_size(work.work_size)
        flags = (imgui.WindowFlags_.no_decoration | imgui.WindowFlags_.no_saved_settings
                 | imgui.WindowFlags_.no_nav_inputs | imgui.WindowFlags_.no_docking
                 | imgui.WindowFlags_.no_scroll_with_mouse | (imgui.WindowFlags_.no_background if alone else 0))
        imgui.push_style_var(imgui.StyleVar_.window_padding, imgui.ImVec2(0, 0))
        if imgui.begin(FULL_WINDOW, None, flags)[0]:
            self.image(state, direct=alone)
        imgui.end()
        imgui.pop_style_var()

    def image(self, state: LabState, direct: bool | None = None) -> None:
        """The image, the light gizmo, then mouse handling. direct: whether the picture may go on the
        framebuffer directly (_place_picture); default: where the window is docked in the dock space.

        A drag belongs to the camera only if it started on the image (and not on the gizmo), so a drag
        that starts on a panel slider never turns the camera. The image is a plain image, not a button:
        ImGuizmo only takes the mouse when no ImGui item is hovered.
        """
        scene, lens = state.scene, state.lens
        self.measure = state.show_frame_time
        self.modes.active = state.views.picture != "normal"
        if self.modes.active:
            state.pin_pixel = None
            self.modes.gui(state, self)
            self.scene_seconds = self.modes.seconds
            return
        available = imgui.get_content_region_avail()
        room = (int(available.x), int(available.y))
        size = camera_math.fitted_size(room, scene.camera.viewport)  # a program's window keeps its shape
        drew = self.draw_scene(scene, lens, size)
        assert self.target is not None
        if self.renderer.mesh_error is not None:  # said once, in the status line and View > Messages
            state.status = self.renderer.mesh_error
            self.renderer.mesh_error = None
        if drew or self._pin_seen != self._pins_key(state):
            self._read_pin_pixel(state)
        if size != room:  # centred in the view, the view's background around it
            corner = imgui.get_cursor_screen_pos()
            imgui.set_cursor_screen_pos(imgui.ImVec2(corner.x + (room[0] - size[0]) // 2,
                                                     corner.y + (room[1] - size[1]) // 2))
        origin = imgui.get_cursor_screen_pos()
        self.image_origin = (origin.x, origin.y)
        self._place_picture(origin, in_dock_space() if direct is None else direct)
        self.hovered = imgui.is_item_hovered()
        if lens.show_lights:
            self._light_signs(scene, origin)
            self._legend(scene, origin)
        self.banner_rect = None
        if lens.factor_view is not None:
            self._banner(factor_view_banner(state), origin)
        elif not state.show_panel:
            self._term_caption(state, origin)
        self._touch_controls(state, origin)
        touch_target = window.touch_target(state.document.settings)
        self._size_gizmo(touch_target)
        self._light_gizmo(scene, lens.selected_light, origin, touch_target)
        self._overlay(state, origin)
        self._track_drag(state, origin)
        if not self.gizmo_active:
            self._mouse(scene.camera, self.drag_button is not None, left_pans=self.touch_pan)
        if self.hovered and imgui.get_io().key_alt:
            self._probe_tooltip(scene, origin)

    def _place_picture(self, origin: imgui.ImVec2, direct: bool) -> None:
        """The picture as an item at `origin`. `direct` (docked in the dock space, or the full window with no
        window under it): a placeholder, and present() puts the picture on the framebuffer there before ImGui
        draws (nothing of ImGui's is under it there); else an ImGui image, drawn in the window's turn among
        the other windows."""
        assert self.target is not None
        size = imgui.ImVec2(*self.size)
        self.present_at = None
        if not direct:
            imgui.image(imgui.ImTextureRef(self.target.texture_id), size,
                        imgui.ImVec2(0, 1), imgui.ImVec2(1, 0))  # GL rows are bottom-up
            return
        imgui.dummy(size)
        if imgui.is_item_visible():
            draw_list = imgui.get_window_draw_list()
            self.present_at = (framebuffer_rect(origin, imgui.ImVec2(origin.x + size.x, origin.y + size.y)),
                               framebuffer_rect(draw_list.get_clip_rect_min(), draw_list.get_clip_rect_max()))

    def present(self) -> None:
        """Put the picture where this frame's gui placed it (the host calls this after every view's gui and
        before ImGui draws); nothing if it was not placed for present() this frame."""
        self.presented = self.present_at is not None and self.target is not None
        if self.present_at is not None and self.target is not None:
            self.renderer.present(self.target, *self.present_at)
        self.present_at = None

    def _track_drag(self, state: LabState, origin: imgui.ImVec2) -> None:
        """A camera drag starts with a click on the image (not on the gizmo) and ends on release; a left
        click that does not move (less than CLICK_SLOP px) pins the surface point under it instead."""
        if self.drag_button is not None and not imgui.is_mouse_down(self.drag_button):
            if self.drag_button == imgui.MouseButton_.left and self.press is not None:
                mouse = imgui.get_mouse_pos()
                if abs(mouse.x - self.press[0]) + abs(mouse.y - self.press[1]) < CLICK_SLOP:
                    if (pin := self.pin_under(state, mouse)) is not None:
                        actions.activate_pin(state, pin)
                    else:
                        self.pin_at(state, (int(mouse.x - origin.x), int(mouse.y - origin.y)))
            self.end_drag()
        if self.drag_button is None and self.hovered and not self.gizmo_active:
            self.start_drag()

    def start_drag(self) -> None:
        """A camera drag begins with the first button pressed this frame (left, right, middle), where it was
        pressed; none if no button was."""
        for button in (imgui.MouseButton_.left, imgui.MouseButton_.right, imgui.MouseButton_.middle):
            if imgui.is_mouse_clicked(button):
                mouse = imgui.get_mouse_pos()
                self.drag_button, self.press, self.dragged_to = button, (mouse.x, mouse.y), (mouse.x, mouse.y)
                return

    def end_drag(self) -> None:
        self.drag_button, self.press, self.dragged_to = None, None, None

    def pin_at(self, state: LabState, pixel: tuple[int, int]) -> bool:
        """Pin the surface point under `pixel` of the image (x right, y down) and select the object it is on;
        False off every object."""
        scene = state.scene
        hit = self.renderer.probe_hit(scene, self.size, pixel)
        if hit is None:
            return False
        inverse = np.linalg.inv(camera_math.view_matrix(scene.camera))
        world = inverse @ np.append(hit.position, 1.0)
        normal = inverse[:3, :3] @ hit.normal
        actions.pin_point(state, Pin([float(v) for v in world[:3]],
                                     [float(v) for v in normal / np.linalg.norm(normal)], hit.face, hit.object))
        return True

    def pin_under(self, state: LabState, mouse: imgui.ImVec2) -> int | None:
        """The index of the pin whose disc, as _overlay draws it, is under `mouse` (window pixels), the last drawn
        (the one on top) where discs overlap; None if no disc is there: a click there pins a new point."""
        scene = state.scene
        view = camera_math.view_matrix(scene.camera)
        radius = self._pin_radius(state)
        origin = imgui.ImVec2(*self.image_origin)
        for index in reversed(range(len(state.pins))):
            where = self._screen(scene, origin, (view @ np.append(state.pins[index].position, 1.0))[:3])
            if where is not None and (where.x - mouse.x) ** 2 + (where.y - mouse.y) ** 2 <= radius ** 2:
                return index
        return None

    @staticmethod
    def _pin_radius(state: LabState) -> float:
        """A pin's disc's radius in pixels: PIN_RADIUS_EM, with touch controls at least half a touch target."""
        return max(PIN_RADIUS_EM * imgui.get_font_size(), window.touch_target(state.document.settings) / 2)

    @staticmethod
    def _pins_key(state: LabState) -> tuple[object, int]:
        """What the pin's pixel depends on besides the picture: the active pin shown, and how many are shown."""
        pin = state.pin
        return (None if pin is None else (tuple(pin.position), pin.face)), len(state.pins)

    def _read_pin_pixel(self, state: LabState) -> None:
        """Read what the image shows at the active pin, and the triangle there, into state.pin_pixel (None if
        the pin is off the image or hidden behind other surface)."""
        scene = state.scene
        self._pin_seen = self._pins_key(state)
        state.pin_pixel = None
        pin = state.pin
        if pin is None or self.target is None:
            return
        view = camera_math.view_matrix(scene.camera)
        eye = (view @ np.append(pin.position, 1.0))[:3]
        where = self._screen(scene, imgui.ImVec2(0.0, 0.0), eye)
        if where is None or not (0 <= where.x < self.size[0] and 0 <= where.y < self.size[1]):
            return
        pixel = (int(where.x), int(where.y))
        hit = self.renderer.probe_hit(scene, self.size, pixel)
        if hit is None or float(np.linalg.norm(hit.position - eye)) > PIN_SEEN_DISTANCE:
            return  # another surface is in front of the pin
        state.pin_pixel = PinPixel(self.target.read_rgb_pixel(*pixel), hit.triangle)

    def _screen(self, scene: Scene, origin: imgui.ImVec2, point_eye: np.ndarray) -> imgui.ImVec2 | None:
        """Where an eye-space point lands on screen, or None behind the eye."""
        clip = camera_math.projection_matrix(scene.camera, self.size[0] / max(self.size[1], 1)) @ np.append(
            point_eye, 1.0)
        if clip[3] <= 1e-6:
            return None
        x, y = clip[0] / clip[3], clip[1] / clip[3]
        return imgui.ImVec2(origin.x + (x + 1) / 2 * self.size[0], origin.y + (1 - y) / 2 * self.size[1])

    def _overlay(self, state: LabState, origin: imgui.ImVec2) -> None:
        """The pins, numbered, and the equation's vectors at the active pin, labelled, over the image."""
        scene, lens = state.scene, state.lens
        self.vector_labels = []
        if not state.pins:
            return
        draw = imgui.get_window_draw_list()
        em = imgui.get_font_size()
        view = camera_math.view_matrix(scene.camera)
        radius = self._pin_radius(state)
        imgui.push_clip_rect(origin, imgui.ImVec2(origin.x + self.size[0], origin.y + self.size[1]), True)
        for number, pin in enumerate(state.pins, start=1):
            eye = view @ np.append(pin.position, 1.0)
            where = self._screen(scene, origin, eye[:3])
            if where is None:
                continue
            facing = float(np.dot(view[:3, :3] @ pin.normal, -eye[:3])) > 0.0  # seen, or round the back
            active = lens.active_pin == number - 1
            fill = imgui.ImVec4(1.0, 0.85, 0.2, 1.0) if active else imgui.ImVec4(0.95, 0.95, 0.95, 1.0)
            if not facing:
                fill.w = 0.45
            draw.add_circle_filled(where, radius, imgui.color_convert_float4_to_u32(fill))
            draw.add_circle(where, radius, imgui.color_convert_float4_to_u32(imgui.ImVec4(0, 0, 0, 1)), 0, 2.0)
            label = str(number)
            size = imgui.calc_text_size(label)
            draw.add_text(imgui.ImVec2(where.x - size.x / 2, where.y - size.y / 2),
                          imgui.color_convert_float4_to_u32(imgui.ImVec4(0, 0, 0, 1)), label)
        self._vectors(state, origin, draw, em)
        imgui.pop_clip_rect()

    def _segments(self, state: LabState) -> list[analysis.Segment]:
        """The vectors at the active pin, computed again only when the scene or the pin changed."""
        pin = state.pin
        key = None if pin is None else (tuple(pin.position), pin.face, pin.object)
        if self._segments_for is None or self._segments_for[0] != state.scene or self._segments_for[1] != key:
            readout = analysis.pinned_readout(state.scene, pin)
            segments = [] if readout is None else analysis.vector_segments(state.scene, readout)
            self._segments_for = (state.scene.copy(), key, segments)
        return self._segments_for[2]

    def _vectors(self, state: LabState, origin: imgui.ImVec2, draw: imgui.ImDrawList, em: float) -> None:
        """The vectors at the active pin, each outlined so a dark one shows, labelled past its end, the labels
        spread so that none covers another or an arrow."""
        scene = state.scene
        colours = theme.palette()
        drawn: list[tuple[analysis.Segment, imgui.ImVec2, imgui.ImVec2, theme.Rgba]] = []
        for segment in self._segments(state):
            if segment.name not in state.lens.vectors:
                continue
            start, end = self._screen(scene, origin, segment.start), self._screen(scene, origin, segment.end)
            if start is None or end is None:
                continue
            rgb = VECTOR_COLOURS.get(segment.name, (1.0, 1.0, 1.0))
            if segment.light is not None and segment.name in ("VP", "spot"):
                rgb = swatch_color(scene.lights[segment.light])
            drawn.append((segment, start, end, (*rgb, 1.0)))
        for segment, start, end, ink in drawn:
            dark = theme.relative_luminance(ink) < DARK_LUMINANCE  # a black light's: a light outline
            outline = colours.marker_outline if dark else (0.0, 0.0, 0.0, 0.8)
            _arrow(draw, start, end, theme.u32(outline), 5.0, em, segment.dashed)
            _arrow(draw, start, end, theme.u32(ink), 2.5, em, segment.dashed)
        sizes = [imgui.calc_text_size(segment.label) for segment, *_rest in drawn]
        arrows = [((start.x, start.y), (end.x, end.y), (size.x, size.y))
                  for (_segment, start, end, _colour), size in zip(drawn, sizes, strict=True)]
        # clear of the lights' signs and of their legend (drawn before, in a corner of the image), and of the touch
        # controls
        signs = [*self.sign_rects, *([self.legend_rect] if self.legend_rect else [])] if state.lens.show_lights else []
        signs += self.touch_rects.values()
        corners = place_labels(arrows, 0.3 * em, (origin.x, origin.y, float(self.size[0]), float(self.size[1])), signs)
        self.vector_labels = [(segment.label, (x, y, *size)) for (segment, _s, _e, _c), (x, y), (_a, _b, size)
                              in zip(drawn, corners, arrows, strict=True)]
        for (segment, _start, _end, ink), (x, y) in zip(drawn, corners, strict=True):
            # in the vector's colour where that reads on the label's box, else in the box's own text colour
            _label(draw, imgui.ImVec2(x, y), segment.label, colours, theme.u32(theme.label_ink(ink)))

    def _light_signs(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """Every enabled light visible from every direction: its number beside its marker (lights at one place
        share one sign, with all their numbers); a point light ringed; a directional light seen end-on (no arrow
        can show it) as ⊙ (its light comes towards you) or ⊗ (goes away from you); a light off the image or
        behind the eye as an arrow on the image's edge pointing where it is. Each is outlined, so a black or
        negative light shows too. Labels stay inside the image; self.sign_rects keeps where each sign went."""
        view = camera_math.view_matrix(scene.camera)
        projection = camera_math.projection_matrix(scene.camera, self.size[0] / max(self.size[1], 1))
        draw = imgui.get_window_draw_list()
        colours = theme.palette()
        em = imgui.get_font_size()
        lo, hi = imgui.ImVec2(origin.x, origin.y), imgui.ImVec2(origin.x + self.size[0], origin.y + self.size[1])
        self.sign_rects = []
        draw.push_clip_rect(lo, hi, True)
        for place in light_places(scene, view):
            anchor = place.anchor
            fill = theme.u32((*swatch_color(scene.lights[anchor.index]), 1.0))
            outline = theme.u32(colours.marker_outline)
            clip = projection @ view @ np.append(anchor.position_world, 1.0)
            where = edge_position(clip, self.size, 1.2 * em)
            if where is None:  # on the image
                x = origin.x + (clip[0] / clip[3] + 1) / 2 * self.size[0]
                y = origin.y + (1 - clip[1] / clip[3]) / 2 * self.size[1]
                if anchor.end_on:
                    _end_on_sign(draw, imgui.ImVec2(x, y), 0.9 * em, fill, outline, anchor.toward_viewer)
                elif anchor.kind == "point":
                    radius = max(self._screen_radius(scene, anchor.position_world, POINT_RADIUS), 0.3 * em)
                    draw.add_circle(imgui.ImVec2(x, y), radius + 1.5, theme.u32((0.0, 0.0, 0.0, 0.8)), 0, 3.0)
                    draw.add_circle(imgui.ImVec2(x, y), radius + 1.5, outline, 0, 1.5)
                self.sign_rects.append((x - em, y - em, 2 * em, 2 * em))
                above = y - 1.4 * em >= origin.y  # up and to the right of the sign, or below it at the top edge
                self._sign_label(draw, imgui.ImVec2(x + 0.9 * em, y - 1.4 * em if above else y + 0.5 * em),
                                 place.label, colours, origin)
                continue
            x, y, dx, dy = where
            tip = imgui.ImVec2(origin.x + x, origin.y + y)
            _edge_arrow(draw, tip, dx, dy, em, fill, outline)
            self.sign_rects.append((tip.x - 1.2 * em, tip.y - 1.2 * em, 2.4 * em, 2.4 * em))
            self._sign_label(draw, imgui.ImVec2(tip.x - dx * 1.6 * em - 0.6 * em, tip.y - dy * 1.6 * em - 0.5 * em),
                             place.label, colours, origin)
        draw.pop_clip_rect()

    def _sign_label(self, draw: imgui.ImDrawList, where: imgui.ImVec2, text: str, colours: theme.Palette,
                    origin: imgui.ImVec2) -> None:
        """A light's label at `where`, moved inside the image where it would be cut by its edge."""
        size = imgui.calc_text_size(text)
        pad = 0.15 * imgui.get_font_size()
        x = min(max(where.x, origin.x + pad), origin.x + self.size[0] - size.x - pad)
        y = min(max(where.y, origin.y), origin.y + self.size[1] - size.y)
        self.sign_rects.append((x - pad, y, size.x + 2 * pad, size.y))
        _label(draw, imgui.ImVec2(x, y), text, colours)

    def _screen_radius(self, scene: Scene, point_world: np.ndarray, radius: float) -> float:
        """How many pixels `radius` (world units) at `point_world` spans on the image (0 behind the eye)."""
        eye = (camera_math.view_matrix(scene.camera) @ np.append(point_world, 1.0))[:3]
        centre, side = self._screen(scene, imgui.ImVec2(0, 0), eye), self._screen(
            scene, imgui.ImVec2(0, 0), eye + np.array([radius, 0.0, 0.0]))
        return 0.0 if centre is None or side is None else abs(side.x - centre.x)

    def _legend(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """The enabled lights, each with its diffuse colour and kind, on a dark box in a corner of the image (over
        the markers, never under them): the top-left one, or the first that covers no light's sign or label;
        each swatch outlined, so a black light still shows."""
        lines = [(light, f"GL_LIGHT{index}  " + _("{kind}, {space} space").format(kind=light_kind(light),
                                                                                  space=_(SPACE_NAMES[light.space])))
                 for index, light in enumerate(scene.lights) if light.enabled]
        if not lines:
            return
        draw_list = imgui.get_window_draw_list()
        colours = theme.palette()
        em = imgui.get_font_size()
        width = min(max(imgui.calc_text_size(text).x for _, text in lines) + 1.6 * em, self.size[0] - 0.6 * em)
        height = (1.1 * len(lines) + 0.3) * em
        x, y = legend_corner((origin.x, origin.y, *self.size), (width, height), 0.3 * em, self.sign_rects)
        self.legend_rect = (x, y, width, height)
        draw_list.push_clip_rect(origin, imgui.ImVec2(origin.x + self.size[0], origin.y + self.size[1]), True)
        draw_list.add_rect_filled(imgui.ImVec2(x, y), imgui.ImVec2(x + width, y + height), theme.u32(colours.legend_bg))
        y += 0.2 * em
        for light, text in lines:
            swatch_min = imgui.ImVec2(x + 0.3 * em, y + 0.15 * em)
            swatch_max = imgui.ImVec2(x + 1.0 * em, y + 0.85 * em)
            draw_list.add_rect_filled(swatch_min, swatch_max, theme.u32((*swatch_color(light), 1.0)))
            draw_list.add_rect(swatch_min, swatch_max, theme.u32(colours.marker_outline), 0.0, 1.5)
            draw_list.add_text(imgui.ImVec2(x + 1.3 * em, y), theme.u32(colours.legend_text), text)
            y += 1.1 * em
        draw_list.pop_clip_rect()

    def _term_caption(self, state: LabState, origin: imgui.ImVec2) -> None:
        """With the panel hidden, say which terms are off or soloed, so a key press is never a silent change."""
        text = term_caption(state)
        if text:
            self._banner(_("Terms {what}  (Tab shows the panel)").format(what=text), origin)

    def _banner(self, text: str, origin: imgui.ImVec2) -> None:
        """Text on a dark band at the bottom of the image, wrapped to the image's width."""
        em = imgui.get_font_size()
        lines = wrap_lines(text, max(self.size[0] - 2 * em, em), lambda line: imgui.calc_text_size(line).x)
        width = max(imgui.calc_text_size(line).x for line in lines)
        x = origin.x + (self.size[0] - width) / 2
        y = origin.y + self.size[1] - (1.2 * len(lines) + 0.4) * em
        self.banner_rect = (x - 0.5 * em, y - 0.2 * em, width + em, (1.2 * len(lines) + 0.3) * em)
        draw_list = imgui.get_window_draw_list()
        colours = theme.palette()
        draw_list.add_rect_filled(imgui.ImVec2(x - 0.5 * em, y - 0.2 * em),
                                  imgui.ImVec2(x + width + 0.5 * em, y + (1.2 * len(lines) + 0.1) * em),
                                  theme.u32(colours.banner_bg))
        for line in lines:
            draw_list.add_text(imgui.ImVec2(x, y), theme.u32(colours.banner_text), line)
            y += 1.2 * em

    def _mouse(self, cam: Camera, dragging: bool, left_pans: bool = False) -> None:
        """Left drag orbits, right or middle drag pans, the wheel zooms; `left_pans` (touch controls' Pan): a left
        drag pans too, as a right drag does, since a finger has no right button. A drag moves the camera by the
        pointer's travel from where it pressed, not by ImGui's mouse delta: a finger that lands far from where the
        pointer last was (a tap, a touch board) jumps there with its press, and that jump is no drag."""
        io = imgui.get_io()
        if self.hovered and io.mouse_wheel != 0.0:
            camera_math.dolly(cam, ZOOM_PER_WHEEL_STEP ** io.mouse_wheel)
        if not dragging or self.dragged_to is None:
            return
        mouse = imgui.get_mouse_pos()
        if not imgui.is_mouse_pos_valid(mouse):
            return
        delta = imgui.ImVec2(mouse.x - self.dragged_to[0], mouse.y - self.dragged_to[1])
        self.dragged_to = (mouse.x, mouse.y)
        if delta.x == 0.0 and delta.y == 0.0:
            return
        em = imgui.get_font_size()
        if self.drag_button == imgui.MouseButton_.left and not left_pans:
            camera_math.orbit(cam, -delta.x / em * ORBIT_DEG_PER_EM, -delta.y / em * ORBIT_DEG_PER_EM)
        else:
            distance = float(np.linalg.norm(np.subtract(cam.eye, cam.target)))
            world_per_pixel = distance * np.tan(np.radians(cam.fov_y_deg) / 2) * 2 / max(self.size[1], 1)
            camera_math.pan(cam, -delta.x * world_per_pixel, delta.y * world_per_pixel)

    def _touch_controls(self, state: LabState, origin: imgui.ImVec2) -> None:
        """View > Touch controls: what a finger cannot do with a wheel or a right button, as buttons in a corner of
        the picture clear of the lights' legend, their signs and the caption: zoom in, zoom out (TOUCH_ZOOM_STEPS
        wheel steps each) and Pan (while it is on, a left drag pans: _mouse's left_pans). Each is a touch target
        square or larger. Over them the picture counts as not hovered, so a press there starts no camera drag and pins
        nothing; they are ImGui items, drawn in the frames that come anyway."""
        self.touch_rects = {}
        settings = state.document.settings
        if not settings.touch_controls:
            self.touch_pan = False
            return
        style = imgui.get_style()
        em = imgui.get_font_size()
        buttons = (("+", "touch.zoom_in", _("Zoom in: the camera moves closer to the point it looks at, as two steps "
                                             "of the mouse wheel do")),
                   ("−", "touch.zoom_out", _("Zoom out: the camera moves away from the point it looks at, as two "
                                             "steps of the mouse wheel do")),
                   (_("Pan"), "touch.pan", _("Pan: while this is on, a one-finger drag on the picture moves the camera "
                                             "sideways, as a right drag does, instead of orbiting it; a tap still "
                                             "pins a point. Press it again to orbit")))
        side = max(window.touch_target(settings), imgui.get_frame_height(),
                   max(imgui.calc_text_size(label).x for label, _id, _tip in buttons) + 2 * style.frame_padding.x)
        gap = style.item_spacing.y
        size = (side, len(buttons) * side + (len(buttons) - 1) * gap)
        avoid = [*self.sign_rects, *([self.legend_rect] if self.legend_rect else [])] if state.lens.show_lights else []
        x, y = legend_corner((origin.x, origin.y, *self.size), size, 0.3 * em, avoid + [
            *([self.banner_rect] if self.banner_rect else [])])
        for label, item_id, tip in buttons:
            imgui.set_cursor_screen_pos(imgui.ImVec2(x, y))
            pan = item_id == "touch.pan"
            pressed = pan and self.touch_pan  # a toggle: drawn pressed while it is on
            if pressed:
                imgui.push_style_color(imgui.Col_.button, style.color_(imgui.Col_.button_active))
            if imgui.button(f"{label}###{item_id}", imgui.ImVec2(side, side)):
                if pan:
                    self.touch_pan = not self.touch_pan
                else:
                    steps = TOUCH_ZOOM_STEPS if item_id == "touch.zoom_in" else -TOUCH_ZOOM_STEPS
                    camera_math.dolly(state.scene.camera, ZOOM_PER_WHEEL_STEP ** steps)
            if pressed:
                imgui.pop_style_color()
            imgui.set_item_tooltip(tip)
            if imgui.is_item_hovered() or imgui.is_item_active():
                self.hovered = False
            self.touch_rects[item_id] = (x, y, side, side)
            y += side + gap

    def _size_gizmo(self, target: float) -> None:
        """ImGuizmo's size and lines: its own, or with touch controls (`target`, a touch target in pixels, > 0)
        arrows TOUCH_GIZMO_TARGETS targets long, so its plane handles are a target across, and thicker lines. Across
        an arrow and at its centre ImGuizmo takes the mouse a fixed 12 and 10 px away, whatever its size: across an
        arrow the target stays ImGuizmo's (the lines are drawn no wider than that), and at its centre
        _touch_handle gives one a touch target across."""
        style = gizmo.get_style()
        names = ("translation_line_thickness", "translation_line_arrow_size", "center_circle_size")
        if not self._gizmo_style:
            self._gizmo_style = {name: getattr(style, name) for name in names}
        if not target:
            gizmo.set_gizmo_size_clip_space(GIZMO_SIZE)
            for name, value in self._gizmo_style.items():
                setattr(style, name, value)
            return
        # ImGuizmo's arrow is its size × half the picture's longer side long (GetSegmentLengthClipSpace)
        gizmo.set_gizmo_size_clip_space(min(max(GIZMO_SIZE, TOUCH_GIZMO_TARGETS * target * 2 / max(self.size)), 0.5))
        style.translation_line_thickness = max(self._gizmo_style["translation_line_thickness"], 0.2 * target)
        style.translation_line_arrow_size = max(self._gizmo_style["translation_line_arrow_size"], 0.3 * target)

    def _light_gizmo(self, scene: Scene, index: int | None, origin: imgui.ImVec2, touch_target: float = 0.0) -> None:
        """A translate gizmo on the selected light; dragging it moves the light's position. With touch controls
        (`touch_target` > 0, in pixels) a handle that wide over its centre too (_touch_handle)."""
        self.gizmo_active = self.touch_handle_active = False
        if index is None or not scene.lights[index].enabled:
            return
        light = scene.lights[index]
        view = camera_math.view_matrix(scene.camera)
        position, _direction = light_in_world_space(light, view)
        directional = position[3] == 0.0
        # A directional light's gizmo sits at its arrow's tail; dragging it turns the direction.
        tail_distance = ARROW_DISTANCE + ARROW_LENGTH
        anchor = (position[:3] / np.linalg.norm(position[:3]) * tail_distance if directional
                  else position[:3] / position[3])
        projection = camera_math.projection_matrix(scene.camera, self.size[0] / max(self.size[1], 1))
        handled = self._touch_handle(index, projection @ view, anchor, origin, touch_target)
        model = np.identity(4)
        model[:3, 3] = anchor
        object_matrix = gizmo.Matrix16(list(model.T.reshape(-1)))
        gizmo.set_drawlist()
        gizmo.set_rect(origin.x, origin.y, float(self.size[0]), float(self.size[1]))
        gizmo.set_orthographic(False)
        gizmo.push_id(index)
        changed = gizmo.manipulate(gizmo.Matrix16(list(view.T.reshape(-1))),
                                   gizmo.Matrix16(list(projection.T.reshape(-1))),
                                   gizmo.OPERATION.translate, gizmo.MODE.world, object_matrix)
        gizmo.pop_id()
        self.gizmo_active = gizmo.is_using() or gizmo.is_over() or self.touch_handle_active
        if handled is not None:
            moved = handled
        elif changed:
            moved = np.array(object_matrix.values, dtype=np.float64).reshape(4, 4).T[:3, 3]
        else:
            return
        world = np.append(moved, 0.0 if directional else 1.0)
        if directional:
            world[:3] /= np.linalg.norm(world[:3]) or 1.0
        new_position = world if light.space == "world" else view @ world
        if not directional:
            new_position *= light.position[3]  # keep the user's w; the point is still xyz/w
        dragged_to = [float(v) for v in new_position]
        if check_position(dragged_to) is None:  # the same rule as the panel and presets (no drag to a NaN)
            light.position = dragged_to

    def _touch_handle(self, index: int, clip_from_world: np.ndarray, anchor: np.ndarray, origin: imgui.ImVec2,
                      target: float) -> np.ndarray | None:
        """With touch controls (`target` > 0, a touch target in pixels): a round handle that wide over the gizmo's
        centre, where ImGuizmo itself takes the pointer only within 10 px. Dragging it moves the light's anchor in
        the plane facing the camera through it, under the finger; returns the anchor's new world position while
        it moves, else None. Over it the picture counts as not hovered (no camera drag, no pin) and ImGuizmo, which
        takes the mouse only where no item is hovered, leaves it alone."""
        if not target:
            return None
        clip = clip_from_world @ np.append(anchor, 1.0)
        if clip[3] <= 1e-6:
            return None  # behind the eye: no handle
        ndc = clip[:3] / clip[3]
        width, height = float(self.size[0]), float(max(self.size[1], 1))
        centre = imgui.ImVec2(origin.x + (ndc[0] + 1) / 2 * width, origin.y + (1 - ndc[1]) / 2 * height)
        imgui.set_cursor_screen_pos(imgui.ImVec2(centre.x - target / 2, centre.y - target / 2))
        imgui.invisible_button(f"###light{index}.touch handle", imgui.ImVec2(target, target))
        active = imgui.is_item_active()
        if active or imgui.is_item_hovered():
            self.hovered = False
        self.touch_handle_active = active
        imgui.set_item_tooltip(_("Drag: the light moves across the picture, at the same depth"))
        imgui.get_window_draw_list().add_circle(centre, target / 2, theme.u32((0.92, 0.92, 0.92, 0.6)), 0, 1.5)
        delta = imgui.get_io().mouse_delta
        if not active or (delta.x == 0.0 and delta.y == 0.0):
            return None
        moved = np.array([ndc[0] + 2 * delta.x / width, ndc[1] - 2 * delta.y / height, ndc[2], 1.0])
        world = np.linalg.inv(clip_from_world) @ moved
        return world[:3] / world[3] if abs(world[3]) > 1e-12 else None

    def _probe_tooltip(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """Alt + hover: the numpy equation's terms at the surface point under the mouse, from the
        renderer's probe (the position and normal per-pixel shading uses there), lit with the state of the object
        there."""
        mouse = imgui.get_mouse_pos()
        hit = self.renderer.probe_hit(scene, self.size, (int(mouse.x - origin.x), int(mouse.y - origin.y)))
        if hit is None:
            return
        lit = analysis.object_scene(scene, hit.object)
        lines = analysis.text_lines(analysis.readout(lit, hit.position, hit.normal, hit.face), scene.view.shading)
        lines.insert(1, analysis.object_lines(scene, hit.object)[0])
        imgui.begin_tooltip()
        for line in lines:
            imgui.text(line)
        imgui.end_tooltip()


def _arrow(draw: imgui.ImDrawList, start: imgui.ImVec2, end: imgui.ImVec2, colour: int, thickness: float,
           em: float, dashed: bool) -> None:
    """A line from start to end with an arrow head at the end; dashed in eight pieces if asked."""
    dx, dy = end.x - start.x, end.y - start.y
    length = max((dx * dx + dy * dy) ** 0.5, 1e-6)
    pieces = 8 if dashed else 1
    for k in range(pieces):
        if dashed and k % 2:
            continue
        a, b = k / pieces, (k + 1) / pieces
        draw.add_line(imgui.ImVec2(start.x + a * dx, start.y + a * dy),
                      imgui.ImVec2(start.x + b * dx, start.y + b * dy), colour, thickness)
    ux, uy = dx / length * 0.6 * em, dy / length * 0.6 * em  # the head: 0.6 em long, 0.48 em wide
    draw.add_triangle_filled(end, imgui.ImVec2(end.x - ux + 0.4 * uy, end.y - uy - 0.4 * ux),
                             imgui.ImVec2(end.x - ux - 0.4 * uy, end.y - uy + 0.4 * ux), colour)


Point = tuple[float, float]


def _crosses(rect: tuple[float, float, float, float], start: Point, end: Point, samples: int = 16) -> bool:
    """Whether the segment start → end passes through `rect` (x, y, width, height), sampled along its length."""
    x, y, width, height = rect
    for k in range(samples + 1):
        t = k / samples
        px, py = start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1])
        if x <= px <= x + width and y <= py <= y + height:
            return True
    return False


def place_labels(arrows: list[tuple[Point, Point, Point]], gap: float, bounds: tuple[float, float, float, float],
                 avoid: list[tuple[float, float, float, float]] | None = None) -> list[Point]:
    """Where each arrow's label goes: arrows are (start, end, label size (width, height)) on screen, the vectors
    at a pin, which all start there and may end close together (seen end-on). Each label goes past its arrow's
    end along the arrow, `gap` away, or, where that covers a label already placed or any arrow (its own
    included), at the nearest spot further out or to either side that covers none, inside `bounds` (x, y,
    width, height) where it can be, and clear of the rectangles `avoid` (the lights' signs). Returns each label's
    top-left corner, in order."""
    placed: list[tuple[float, float, float, float]] = list(avoid or [])
    corners: list[Point] = []
    bx, by, bw, bh = bounds
    for start, end, (width, height) in arrows:
        dx, dy = end[0] - start[0], end[1] - start[1]
        length = (dx * dx + dy * dy) ** 0.5
        ux, uy = (dx / length, dy / length) if length > 1e-6 else (1.0, 0.0)
        vx, vy = -uy, ux
        reach = gap + abs(ux) * width / 2 + abs(uy) * height / 2  # centre past the end: the box clear of it
        step = 1.1 * height
        best: tuple[float, tuple[float, float, float, float]] | None = None
        candidates: list[tuple[float, tuple[float, float, float, float]]] = []  # (how far, rect)
        for out in range(6):  # past the end along the arrow, then a step to either side
            for side in (0, 1, -1, 2, -2):
                cx = end[0] + ux * (reach + out * step) + vx * side * step
                cy = end[1] + uy * (reach + out * step) + vy * side * step
                far = out + abs(side)
                candidates.append((far, (cx - width / 2, cy - height / 2, width, height)))
                candidates.append((far + 1, (end[0] - gap - width, cy - height / 2, width, height)))  # left of it
        # Then beside the end, a line up or down at a time: where every spot along the arrow covers something or
        # leaves the image (a small view at 2×, the legend in its corner, labels far wider than the arrows).
        for lines in range(9):
            for sign in ((1,) if lines == 0 else (1, -1)):
                top = end[1] - height / 2 + sign * lines * step
                for shift, x in enumerate((end[0] + gap, end[0] - gap - width, end[0] + gap + width / 2,
                                           end[0] - gap - 1.5 * width)):
                    candidates.append((12 + lines + shift, (x, top, width, height)))
        for distance, rect in sorted(candidates, key=lambda candidate: candidate[0]):
            if best is not None and best[0] <= distance:
                break  # the nearest spot that covers nothing inside the image: none further out is better
            inside = bx <= rect[0] and rect[0] + width <= bx + bw and by <= rect[1] and rect[1] + height <= by + bh
            conflicts = (sum(_overlap(rect, other) for other in placed)
                         + sum(_crosses(rect, a, b) for a, b, _size in arrows))
            cost = 100 * conflicts + (0 if inside else 150) + distance
            if best is None or cost < best[0]:
                best = (cost, rect)
        assert best is not None
        placed.append(best[1])
        corners.append((best[1][0], best[1][1]))
    return corners


def edge_position(clip: np.ndarray, size: tuple[int, int], inset: float
                  ) -> tuple[float, float, float, float] | None:
    """For a clip-space point (4,) off the image (or behind the eye): where on the image's edge, `inset`
    pixels in, an arrow towards it sits, and the arrow's unit direction on screen (x right, y down):
    (x, y, dx, dy) in image pixels. None for a point on the image."""
    width, height = size
    if clip[3] > 1e-6:
        ndc = clip[:2] / clip[3]
        if abs(ndc[0]) <= 1.0 and abs(ndc[1]) <= 1.0:
            return None
        direction = np.array([ndc[0], -ndc[1]]) * [width / 2, height / 2]
    else:  # behind the eye: the direction the eye would have to turn to, from the centre
        direction = np.array([clip[0], -clip[1]], dtype=float) * [width / 2, height / 2]
        if not np.any(direction):
            direction = np.array([0.0, 1.0])  # straight behind: point down, towards the viewer's back
    half = np.array([width / 2 - inset, height / 2 - inset])
    scale = float(np.min(half / np.maximum(np.abs(direction), 1e-9)))
    x, y = np.array([width / 2, height / 2]) + direction * scale
    dx, dy = direction / np.linalg.norm(direction)
    return float(x), float(y), float(dx), float(dy)


def _edge_arrow(draw: imgui.ImDrawList, tip: imgui.ImVec2, dx: float, dy: float, em: float, fill: int,
                outline: int) -> None:
    """A filled triangle 1.1 em long pointing along (dx, dy), its tip at `tip`, outlined."""
    base = imgui.ImVec2(tip.x - dx * 1.1 * em, tip.y - dy * 1.1 * em)
    side = (-dy * 0.55 * em, dx * 0.55 * em)
    left, right = imgui.ImVec2(base.x + side[0], base.y + side[1]), imgui.ImVec2(base.x - side[0], base.y - side[1])
    draw.add_triangle(tip, left, right, theme.u32((0.0, 0.0, 0.0, 1.0)), 4.0)
    draw.add_triangle_filled(tip, left, right, fill)
    draw.add_triangle(tip, left, right, outline, 2.0)


Rect = tuple[float, float, float, float]  # x, y, width, height (screen pixels)


def _overlap(a: Rect, b: Rect) -> bool:
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def legend_corner(image: Rect, size: tuple[float, float], inset: float, signs: list[Rect]) -> tuple[float, float]:
    """Where the legend box (`size`) goes in the image: its top-left corner `inset` in, unless that covers one of
    the light `signs` (a marker or its label, an arrow's tail); then the first corner clockwise that covers none
    (the bottom ones last: the captions are there); the top left if every corner covers one."""
    x0, y0, width, height = image
    left, right = x0 + inset, x0 + width - inset - size[0]
    top, bottom = y0 + inset, y0 + height - inset - size[1]
    for corner in ((left, top), (right, top), (right, bottom), (left, bottom)):
        if not any(_overlap((*corner, *size), sign) for sign in signs):
            return corner
    return left, top


def _end_on_sign(draw: imgui.ImDrawList, centre: imgui.ImVec2, radius: float, fill: int, outline: int,
                 toward_viewer: bool) -> None:
    """A directional light's arrow seen end-on, as a physics figure draws it: ⊙ for light coming towards the
    viewer (the arrow's point), ⊗ for light going away (its tail feathers). On a half-dark disc with a light
    outline, so it shows on a white highlight and on a black surface alike."""
    draw.add_circle_filled(centre, 1.25 * radius, theme.u32((0.0, 0.0, 0.0, 0.6)))
    for colour, thickness in ((outline, 0.36 * radius), (fill, 0.14 * radius)):
        draw.add_circle(centre, radius, colour, 0, thickness)
        if toward_viewer:
            draw.add_circle_filled(centre, 0.25 * radius, colour)
        else:
            r = 0.7 * radius
            draw.add_line(imgui.ImVec2(centre.x - r, centre.y - r), imgui.ImVec2(centre.x + r, centre.y + r), colour,
                          thickness)
            draw.add_line(imgui.ImVec2(centre.x - r, centre.y + r), imgui.ImVec2(centre.x + r, centre.y - r), colour,
                          thickness)


def _label(draw: imgui.ImDrawList, where: imgui.ImVec2, text: str, colours: theme.Palette,
           text_colour: int | None = None) -> None:
    """A label over the 3D picture (a light's number, a vector's name) on the legend's dark box, in the
    legend's text colour unless `text_colour` is given."""
    size = imgui.calc_text_size(text)
    pad = 0.15 * imgui.get_font_size()
    draw.add_rect_filled(imgui.ImVec2(where.x - pad, where.y), imgui.ImVec2(where.x + size.x + pad, where.y + size.y),
                         theme.u32(colours.legend_bg))
    draw.add_text(where, theme.u32(colours.legend_text) if text_colour is None else text_colour, text)


def toolbar(state: LabState) -> None:
    """Object, tessellation, shading, view and light controls; they wrap onto more lines when narrow."""
    view, lens = state.scene.view, state.lens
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
    next_item(5 * em, first=True)  # no label beside it: the value says what it is, a tooltip the rest
    imgui.set_next_item_width(5 * em)
    item = state.scene.objects[actions.selected_object(state.scene, state.lens)]
    shape = item.shape
    own = shape.kind in OBJECT_NAMES
    shown = _(OBJECT_NAMES[shape.kind]) if own else shape_text(shape) if shape.kind == MESH_FILE else shape.kind
    if not own:  # a GL call's name, whole: "glutSolidTorus"; a mesh file's path: "scene-1.obj"
        imgui.set_next_item_width(text_width(shown).x + imgui.get_frame_height()
                                  + 2 * imgui.get_style().frame_padding.x)
    if imgui.begin_combo("##object", shown):
        for kind in OBJECTS:
            if imgui.selectable(tr_id(OBJECT_NAMES[kind], kind), kind == shape.kind)[0] and kind != shape.kind:
                set_shape(item, Shape(kind=kind, tessellation=shape.tessellation if own else 64))
                shape = item.shape
        imgui.end_combo()
    imgui.set_item_tooltip(_("The object lit by the equation (the one selected in the panel's object list)."))
    next_item(5 * em)
    imgui.set_next_item_width(5 * em)
    imgui.begin_disabled(shape.kind not in OBJECT_NAMES)
    _changed, shape.tessellation = imgui.slider_int("##tessellation", shape.tessellation, *TESSELLATION_RANGE,
                                                    _("tess. %d"), imgui.SliderFlags_.always_clamp)
    imgui.end_disabled()
    imgui.set_item_tooltip(_("Tessellation: how finely the object is cut into triangles. Per vertex, GL lights only "
                             "the vertices, so a coarse mesh shows it."))
    # One combo, not a radio button a shading: three radios would push the toolbar onto a third line at 2×.
    labels = {shading: _(SHADING_NAMES[shading]) for shading in SHADINGS}
    shading_width = (max(text_width(_("shading: {name}").format(name=label)).x for label in labels.values())
                     + imgui.get_frame_height() + 2 * imgui.get_style().frame_padding.x)
    next_item(shading_width)
    imgui.set_next_item_width(shading_width)
    if imgui.begin_combo("##shading", _("shading: {name}").format(name=labels[view.shading])):
        for shading, label in labels.items():
            if imgui.selectable(f"{label}###{shading}", view.shading == shading)[0]:
                view.shading = shading
            imgui.set_item_tooltip(_(help_text.SHADING[shading]))
        imgui.end_combo()
    imgui.set_item_tooltip(_(help_text.SHADING[view.shading]))
    reset, show, move = _("Reset view"), _("Show lights"), _("Move light")
    next_item(text_width(reset).x + 2 * imgui.get_style().frame_padding.x)
    if imgui.button(f"{reset}###Reset view"):  # the camera the scene was opened or saved with (GL's default)
        state.scene.camera = copy.deepcopy(state.document.saved_scene.camera)
    next_item(imgui.get_frame_height() + label_gap + text_width(show).x)
    _changed, lens.show_lights = imgui.checkbox(f"{show}###Show lights", lens.show_lights)
    next_item(7 * em + label_gap + text_width(move).x)
    imgui.set_next_item_width(7 * em)
    selected = lens.selected_light
    label = _("none") if selected is None else f"GL_LIGHT{selected}"
    if imgui.begin_combo(f"{move}###Move light", label):
        if imgui.selectable(tr_id("none", "none"), selected is None)[0]:
            lens.selected_light = None
        for index, light in enumerate(state.scene.lights):
            if light.enabled and imgui.selectable(f"GL_LIGHT{index}", selected == index)[0]:
                lens.selected_light = index
        imgui.end_combo()
    imgui.set_item_tooltip(_("Drag the gizmo in the view to move this light's position."))


SHADING_NAMES = {"flat": N_("flat"), "per_vertex": N_("per-vertex"), "per_fragment": N_("per-fragment")}
SPACE_NAMES = {"eye": N_("eye"), "world": N_("world")}
KIND_NAMES = {"directional": N_("directional"), "positional": N_("positional"),
              "directional spot": N_("directional spot"), "positional spot": N_("positional spot")}


def light_kind(light: Light) -> str:
    """The light's kind ("positional spot"…) in the current language."""
    return _(KIND_NAMES[light.kind])


def term_caption(state: LabState) -> str:
    """One line saying what the picture leaves out or shows alone ("" when every term is on and nothing is
    shown alone), for the 3D view while the panel, and with it the term table, is hidden."""
    terms, factor_view = state.scene.terms, state.lens.factor_view
    if factor_view is not None:
        symbol = FACTOR_SYMBOLS[factor_view]
        if not term_switches.get(terms, factor_view):
            return _("showing {symbol} alone, but it is switched off: {symbol} = 1 everywhere").format(symbol=symbol)
        return _("showing {symbol} alone").format(symbol=symbol)
    solo_term = term_switches.active_solo(terms, state.switches)
    shown = term_switches.TERM_NAMES_SHOWN
    parts = [_("solo: {term}").format(term=_(shown[solo_term]))] if solo_term is not None else []
    off = [_(shown[name]) for name in TERM_NAMES if not term_switches.get(terms, name)
           and (solo_term is None or name in term_switches.FACTOR_TERMS)]
    if off:
        parts.append(_("off: {terms}").format(terms=", ".join(off)))
    return "; ".join(parts)


FACTOR_SYMBOLS = {"attenuation": "att_i", "spot": "spot_i"}


def factor_view_banner(state: LabState) -> str:
    """What the picture is while a factor is shown alone (Show): that factor in each light's colour, or, with the
    factor's switch off, the equation's 1 in each light's colour, which shows nothing of the factor."""
    factor_view = state.lens.factor_view
    assert factor_view is not None
    symbol = FACTOR_SYMBOLS[factor_view]
    if not term_switches.get(state.scene.terms, factor_view):
        return _("{symbol} is switched off (key {key}): the equation uses {symbol} = 1, so this picture is each "
                 "light's colour d_cli wherever it reaches, not {symbol}. Press {key} to switch it on, or Show again "
                 "to return").format(symbol=symbol, key=term_switches.shortcut_label("toggle", factor_view))
    return _("Showing {symbol} alone: each light's {symbol} times its colour d_cli (Show again to return)").format(
        symbol=symbol)
