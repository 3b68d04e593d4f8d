"""The 3D view: the renderer's framebuffer shown in a dockable ImGui window, with orbit/zoom/pan and
a gizmo to drag the selected light. Redraws the scene only when the scene or the size changed."""

from __future__ import annotations

import numpy as np
from imgui_bundle import imgui
from imgui_bundle import imguizmo as imguizmo_module

from app.core import camera as camera_math
from app.core import help_text
from app.core.lighting import evaluate
from app.core.markers import ARROW_DISTANCE, ARROW_LENGTH, light_in_world_space
from app.core.model import Camera, Scene, check_position
from app.gpu.renderer import Renderer, RenderTarget

gizmo = imguizmo_module.im_guizmo

ORBIT_DEG_PER_EM = 6.0  # mouse drag → camera turn, per em of mouse travel
ZOOM_PER_WHEEL_STEP = 0.9
MIN_SIZE = 16


class Viewport:
    """Shows the scene drawn by the renderer into a target the size of the window's content region."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.size = (0, 0)
        self.target: RenderTarget | None = None
        self._drawn: Scene | None = None  # the scene as last drawn; redraw only when it changes
        self._drawn_options: tuple[object, ...] = ()
        self.show_lights = True
        self.factor_view: str | None = None  # "attenuation" or "spot": show that factor alone
        self.selected_light: int | None = None  # the light the gizmo moves
        self.gizmo_active = False
        self.hovered = False
        self.drag_button: int | None = None  # the mouse button of a camera drag under way
        self.image_origin = (0.0, 0.0)  # where the image was last drawn, in window pixels
        # read_pixels() must run on the GUI thread (the GL context's); others ask through this flag.
        self.pixels_requested = False
        self.pixels: np.ndarray | None = None

    # ---- GL ----

    def _resize(self, size: tuple[int, int]) -> None:
        if size == self.size and self.target is not None:
            return
        self.release()
        self.size = size
        self.target = self.renderer.create_target(size)

    def draw_scene(self, scene: Scene, size: tuple[int, int]) -> bool:
        """Render into the viewport texture if the scene or size changed. Returns True if it drew."""
        self._resize((max(size[0], MIN_SIZE), max(size[1], MIN_SIZE)))
        options = (self.show_lights, self.factor_view, self.size)
        if self._drawn == scene and self._drawn_options == options:
            return False
        assert self.target is not None
        self.renderer.render_to_target(scene, self.target, show_lights=self.show_lights,
                                       factor_view=self.factor_view)
        self._drawn = scene.copy()
        self._drawn_options = options
        return True

    def read_pixels(self) -> np.ndarray:
        """The viewport image as (H, W, 3) uint8, top row first (for F12 screenshots and tests)."""
        assert self.target is not None
        return self.target.read_rgb()

    def release(self) -> None:
        if self.target is not None:
            self.renderer.release_target(self.target)
        self.target = None
        self._drawn = None

    # ---- ImGui ----

    def gui(self, scene: Scene) -> None:
        """Draw the viewport window's contents: the image, the light gizmo, then mouse handling.

        A drag belongs to the camera only if it started on the image (and not on the gizmo), so a drag
        that starts on a panel slider never turns the camera. The image is a plain image, not a button:
        ImGuizmo only takes the mouse when no ImGui item is hovered.
        """
        available = imgui.get_content_region_avail()
        self.draw_scene(scene, (int(available.x), int(available.y)))
        assert self.target is not None
        if self.pixels_requested:
            self.pixels = self.read_pixels()
            self.pixels_requested = False
        origin = imgui.get_cursor_screen_pos()
        self.image_origin = (origin.x, origin.y)
        imgui.image(imgui.ImTextureRef(self.target.texture_id), imgui.ImVec2(*self.size),
                    imgui.ImVec2(0, 1), imgui.ImVec2(1, 0))  # GL rows are bottom-up
        self.hovered = imgui.is_item_hovered()
        if self.show_lights:
            self._legend(scene, origin)
        if self.factor_view is not None:
            self._factor_view_banner(origin)
        self._light_gizmo(scene, origin)
        self._track_drag()
        if not self.gizmo_active:
            self._mouse(scene.camera, self.drag_button is not None)
        if self.hovered and imgui.get_io().key_alt:
            self._probe_tooltip(scene, origin)

    def _track_drag(self) -> None:
        """A camera drag starts with a click on the image (not on the gizmo) and ends on release."""
        if self.drag_button is not None and not imgui.is_mouse_down(self.drag_button):
            self.drag_button = None
        if self.drag_button is None and self.hovered and not self.gizmo_active:
            for button in (imgui.MouseButton_.left, imgui.MouseButton_.right, imgui.MouseButton_.middle):
                if imgui.is_mouse_clicked(button):
                    self.drag_button = button

    def _legend(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """The enabled lights, each with its diffuse colour and kind, in the image's top-left corner."""
        draw_list = imgui.get_window_draw_list()
        em = imgui.get_font_size()
        y = origin.y + 0.4 * em
        for index, light in enumerate(scene.lights):
            if not light.enabled:
                continue
            kind = "directional" if light.is_directional else "point"
            if light.is_spot:
                kind += " spot"
            r, g, b = (float(np.clip(c, 0.0, 1.0)) for c in light.diffuse[:3])
            x = origin.x + 0.5 * em
            draw_list.add_rect_filled(imgui.ImVec2(x, y + 0.15 * em), imgui.ImVec2(x + 0.7 * em, y + 0.85 * em),
                                      imgui.color_convert_float4_to_u32(imgui.ImVec4(r, g, b, 1.0)))
            draw_list.add_rect(imgui.ImVec2(x, y + 0.15 * em), imgui.ImVec2(x + 0.7 * em, y + 0.85 * em),
                               imgui.color_convert_float4_to_u32(imgui.ImVec4(0.6, 0.6, 0.6, 1.0)))
            draw_list.add_text(imgui.ImVec2(x + 1.0 * em, y),
                               imgui.color_convert_float4_to_u32(imgui.ImVec4(0.85, 0.85, 0.85, 1.0)),
                               f"GL_LIGHT{index}  {kind}, {light.space} space")
            y += 1.1 * em

    def _factor_view_banner(self, origin: imgui.ImVec2) -> None:
        """Say plainly that the image is not the lit colour but one factor."""
        symbol = "att_i" if self.factor_view == "attenuation" else "spot_i"
        text = f"Showing {symbol} alone: each light's {symbol} times its colour d_cli (Show again to return)"
        em = imgui.get_font_size()
        width = imgui.calc_text_size(text).x
        x = origin.x + (self.size[0] - width) / 2
        y = origin.y + self.size[1] - 1.6 * em
        draw_list = imgui.get_window_draw_list()
        draw_list.add_rect_filled(imgui.ImVec2(x - 0.5 * em, y - 0.2 * em),
                                  imgui.ImVec2(x + width + 0.5 * em, y + 1.2 * em),
                                  imgui.color_convert_float4_to_u32(imgui.ImVec4(0.0, 0.0, 0.0, 0.7)))
        draw_list.add_text(imgui.ImVec2(x, y), imgui.color_convert_float4_to_u32(imgui.ImVec4(1.0, 0.8, 0.3, 1.0)),
                           text)

    def _mouse(self, cam: Camera, dragging: bool) -> None:
        """Left drag orbits, right or middle drag pans, the wheel zooms."""
        io = imgui.get_io()
        if self.hovered and io.mouse_wheel != 0.0:
            camera_math.dolly(cam, ZOOM_PER_WHEEL_STEP ** io.mouse_wheel)
        if not dragging:
            return
        delta = io.mouse_delta
        if delta.x == 0.0 and delta.y == 0.0:
            return
        em = imgui.get_font_size()
        if self.drag_button == imgui.MouseButton_.left:
            camera_math.orbit(cam, -delta.x / em * ORBIT_DEG_PER_EM, -delta.y / em * ORBIT_DEG_PER_EM)
        else:
            distance = float(np.linalg.norm(np.subtract(cam.eye, cam.target)))
            world_per_pixel = distance * np.tan(np.radians(cam.fov_y_deg) / 2) * 2 / max(self.size[1], 1)
            camera_math.pan(cam, -delta.x * world_per_pixel, delta.y * world_per_pixel)

    def _light_gizmo(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """A translate gizmo on the selected light; dragging it moves the light's position."""
        self.gizmo_active = False
        index = self.selected_light
        if index is None or not scene.lights[index].enabled:
            return
        light = scene.lights[index]
        view = camera_math.view_matrix(scene.camera)
        position, _ = light_in_world_space(light, view)
        directional = position[3] == 0.0
        # A directional light's gizmo sits at its arrow's tail; dragging it turns the direction.
        tail_distance = ARROW_DISTANCE + ARROW_LENGTH
        anchor = (position[:3] / np.linalg.norm(position[:3]) * tail_distance if directional
                  else position[:3] / position[3])
        projection = camera_math.projection_matrix(scene.camera, self.size[0] / max(self.size[1], 1))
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
        self.gizmo_active = gizmo.is_using() or gizmo.is_over()
        if not changed:
            return
        moved = np.array(object_matrix.values, dtype=np.float64).reshape(4, 4).T[:3, 3]
        world = np.append(moved, 0.0 if directional else 1.0)
        if directional:
            world[:3] /= np.linalg.norm(world[:3]) or 1.0
        new_position = world if light.space == "world" else view @ world
        if not directional:
            new_position *= light.position[3]  # keep the user's w; the point is still xyz/w
        position = [float(v) for v in new_position]
        if check_position(position) is None:  # the same rule as the panel and presets (no drag to a NaN)
            light.position = position

    def _probe_tooltip(self, scene: Scene, origin: imgui.ImVec2) -> None:
        """Alt + hover: the numpy equation's terms at the surface point under the mouse, from the
        renderer's probe (the position and normal per-pixel shading uses there)."""
        mouse = imgui.get_mouse_pos()
        hit = self.renderer.probe(scene, self.size, (int(mouse.x - origin.x), int(mouse.y - origin.y)))
        if hit is None:
            return
        position_eye, normal_eye, face = hit
        result = evaluate(scene, position_eye[None], normal_eye[None], face)
        imgui.begin_tooltip()
        imgui.text(f"{face} face at V = {_triple(position_eye)}, n = {_triple(normal_eye)}  (eye space)")
        imgui.text(f"c = {_triple(result.color[0])}")
        imgui.text_disabled(help_text.PROBE_NOTE[scene.view.shading])
        imgui.separator()
        imgui.text(f"e_cm            {_triple(result.emission[0])}")
        imgui.text(f"a_cm*a_cs       {_triple(result.global_ambient[0])}")
        for term in result.lights:
            imgui.text(f"GL_LIGHT{term.index}: att_i {term.att[0]:.3f}  spot_i {term.spot[0]:.3f}  "
                       f"n⊙VP {term.n_odot_vp[0]:.3f}  n⊙ĥ {term.n_odot_h[0]:.3f}  f_i {term.f[0]:.0f}")
            imgui.text(f"   ambient {_triple(term.ambient[0])}  diffuse {_triple(term.diffuse[0])}  "
                       f"specular {_triple(term.specular[0])}")
        imgui.end_tooltip()


def _triple(values: np.ndarray) -> str:
    return "(" + ", ".join(f"{float(v):.3f}" for v in values) + ")"
