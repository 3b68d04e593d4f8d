"""The 3D view's pictures besides the lit one (issue 11): the clamp overlay, the per-vertex | per-fragment split
with its draggable divider, the student's rule and textbook Phong beside GL's picture, and the A/B compare.

UI layer. The pictures come from app/gpu/figures.py, drawn again only when what they show changed (scene, lens,
size, the mode's options); a divider or wipe drag only puts the two pictures it already has together again
(figure_images.wipe) and renders nothing. `PictureModes` draws in the 3D view's place; `PictureView` is the
dockable view with each mode's settings and what it shows, in words.
"""

from __future__ import annotations

import dataclasses
import math
import time

import moderngl
import numpy as np
from imgui_bundle import hello_imgui, imgui

from app.core import actions
from app.core import figure_images as fig
from app.core.equations import ALL_ADDITIONS, GL_ADDITIONS, MAPPING, TEXTBOOK
from app.core.figure_images import RGB8
from app.core.i18n import N_, _, tr_id
from app.core.model import SHADINGS, Scene, Shading
from app.core.scene_diff import Difference
from app.core.state import LabState, Lens
from app.core.views_state import PICTURES, SIDE_NAMES, CompareMode, Picture, ViewsState
from app.gpu import figures as layouts
from app.gpu.figures import Comparison, Figures
from app.gpu.renderer import Renderer
from app.ui import theme, window
from app.ui.layout import heading, same_line_if_fits, wrap_lines, wrapped

PICTURE_NAMES: dict[Picture, str] = {
    "normal": N_("the lit picture"), "clamp": N_("clamp overlay"), "split": N_("per vertex | per fragment"),
    "student-rule": N_("the student's rule"), "phong": N_("textbook Phong"), "compare": N_("A/B compare"),
}
PICTURE_TITLE = N_("Picture")  # the dockable view with the modes' settings (its ID "###Picture")
DIVIDER_GRIP_EM = 0.8  # the width of the divider's handle


def shading_word(shading: Shading) -> str:
    """"per-vertex", "per-fragment" or "flat", in the current language."""
    from app.ui.views.viewport import SHADING_NAMES

    return _(SHADING_NAMES[shading])


class Textures:
    """numpy images (H, W, 3) uint8, top row first, shown with imgui.image: one texture per name, written only
    when given a new image."""

    def __init__(self, renderer: Renderer) -> None:
        self.ctx = renderer.ctx
        self._held: dict[str, moderngl.Texture] = {}
        self.images: dict[str, RGB8] = {}  # what each texture holds now (tests read it)

    def put(self, name: str, image: RGB8) -> None:
        height, width = image.shape[:2]
        texture = self._held.get(name)
        if texture is None or texture.size != (width, height):
            if texture is not None:
                texture.release()
            texture = self.ctx.texture((width, height), 3, alignment=1)
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._held[name] = texture
        data = np.ascontiguousarray(image, dtype=np.uint8)
        texture.write(data.tobytes(), alignment=1)
        self.images[name] = data

    def show(self, name: str, size: tuple[float, float] | None = None) -> None:
        """imgui.image of the texture `name` at `size` (its own size by default)."""
        texture = self._held[name]
        width, height = texture.size if size is None else size
        imgui.image(imgui.ImTextureRef(int(texture.glo)), imgui.ImVec2(width, height))

    def release(self) -> None:
        for texture in self._held.values():
            texture.release()
        self._held.clear()
        self.images.clear()


def use_window_framebuffer(renderer: Renderer) -> None:
    """Figures draw into their own targets; ImGui draws into the window's framebuffer next."""
    if renderer.ctx.screen is not None:
        renderer.ctx.screen.use()


def figure_lens(state: LabState) -> Lens:
    """The lens the pictures are drawn with: the 3D view's, without the light markers (the object alone)."""
    return dataclasses.replace(state.lens, show_lights=False, factor_view=None, pins=[], active_pin=None)


def beside_size(available: tuple[float, float], count: int, label_height: float, gap: float
                ) -> tuple[int, tuple[int, int]]:
    """How `count` labelled pictures fill `available` (w, h) pixels: (columns, (width, height) of each picture).
    One row, or two columns if that gives bigger pictures; a picture is never taller than wide, so an object that
    fits a square view fits it."""
    best = (count, (1, 1))
    for columns in sorted({count, 2}):
        rows = math.ceil(count / columns)
        width = (available[0] - gap * (columns - 1)) / columns
        height = min(width, (available[1] - rows * label_height - gap * (rows - 1)) / rows)
        if height > best[1][1]:
            best = (columns, (max(int(width), 16), max(int(height), 16)))
    return best


@dataclasses.dataclass
class Panel:
    """A picture of a side-by-side mode and its label lines (already translated)."""

    texture: str
    lines: list[str]


class PictureModes:
    """Draws the 3D view's current picture mode in its place; computes its pictures only when their inputs change.

    Public for tests and the bench: `renders` (how many times the pictures were drawn), `textures.images` (what is
    shown: "main" for one picture; "a", "b", "difference" beside), `split_sides` / `compare_sides` (the two whole
    pictures a divider moves over), `divider` (the divider's x and the picture's left and width, window pixels),
    `share` (the clamp overlay's), `largest` (the difference's largest step), `differences` (A/B's parameters).
    """

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.figures = Figures(renderer)
        self.textures = Textures(renderer)
        self._inputs: tuple[object, ...] | None = None
        self.renders = 0
        self.seconds = 0.0  # the last frame's drawing (0 if nothing was drawn), for the frame clock
        self.split_sides: tuple[RGB8, RGB8] | None = None
        self.compare_sides: tuple[RGB8, RGB8] | None = None
        self.comparison: Comparison | None = None
        self.divider: tuple[float, float, float] | None = None
        self.share = 0.0
        self.largest = 0
        self.differences: list[Difference] = []
        self._composed: tuple[object, ...] | None = None
        self.dragging = False
        self.active = False  # the 3D view shows a mode, not the lit picture (set by the Viewport each frame)
        self._views: ViewsState | None = None

    def release(self) -> None:
        self.figures.release()
        self.textures.release()
        self._inputs = None
        self._composed = None

    # ---- computing ----

    def _compute(self, state: LabState, mode: Picture, size: tuple[int, int]) -> None:
        """Draw the mode's pictures if (scene, lens, size, the mode's options) changed since they were drawn."""
        views, scene, lens = state.views, state.scene, figure_lens(state)
        options: object = None
        if mode == "split":
            options = (views.split.left, views.split.right)
        elif mode == "phong":
            options = views.phong
        elif mode == "compare":
            options = (state.compare_a, views.compare.mode)
        inputs = (mode, scene, lens, size, options)
        if inputs == self._inputs:
            return
        start = time.perf_counter()
        if mode == "clamp":
            overlay = self.figures.clamp_overlay(scene, size, lens)
            self.share = overlay.share
            self.textures.put("main", overlay.image)
        elif mode == "split":
            left = self.figures.image(scene, size, dataclasses.replace(lens, shading=views.split.left))
            right = self.figures.image(scene, size, dataclasses.replace(lens, shading=views.split.right))
            self.split_sides = (left, right)
            picture, self.largest = fig.difference(left, right)
            self.textures.put("difference", picture)
        elif mode in ("student-rule", "phong"):
            if mode == "student-rule":
                self.comparison = self.figures.student_rule(scene, size, lens)
            else:
                self.comparison = self.figures.phong(scene, size, lens, views.phong)
            self._put_comparison(self.comparison)
        elif mode == "compare" and state.compare_a is not None:
            comparison, self.differences = self.figures.compare(state.compare_a, scene, size, lens)
            self.comparison = comparison
            self.compare_sides = (comparison.a, comparison.b)
            self._put_comparison(comparison)
        use_window_framebuffer(self.renderer)
        self.renders += 1
        self._inputs = (mode, scene.copy(), dataclasses.replace(lens), size, options)
        self._composed = None
        self.seconds = time.perf_counter() - start

    def _put_comparison(self, comparison: Comparison) -> None:
        self.largest = comparison.largest
        for name in ("a", "b", "difference"):
            self.textures.put(name, getattr(comparison, name))

    def _compose(self, key: tuple[object, ...], sides: tuple[RGB8, RGB8], position: float) -> None:
        """The two pictures put together at the divider: no rendering, one texture write."""
        if key != self._composed:
            self.textures.put("main", fig.wipe(sides[0], sides[1], position))
            self._composed = key

    def figure(self) -> RGB8 | None:
        """The shown mode as a labelled figure, as `lighting-lab render --view … --beside` writes it (F12)."""
        if self._inputs is None or self._views is None:
            return None
        mode, scene, lens, size, _options = self._inputs
        assert isinstance(scene, Scene) and isinstance(lens, Lens) and isinstance(size, tuple)
        views = self._views
        result: RGB8 | None = None
        if mode == "clamp":
            result = layouts.clamp_figure(self.figures.image(scene, size, lens),
                                          self.figures.clamp_overlay(scene, size, lens))
        elif mode == "split":
            picture, comparison = self.figures.split(scene, size, lens, views.split)
            result = layouts.split_figure(picture, comparison, views.split)
        elif self.comparison is not None and mode == "student-rule":
            result = layouts.student_rule_figure(self.comparison)
        elif self.comparison is not None and mode == "phong":
            result = layouts.phong_figure(self.comparison, views.phong)
        elif self.comparison is not None and mode == "compare":
            result = layouts.compare_figure(self.comparison, self.differences, views.compare)
        use_window_framebuffer(self.renderer)
        return result

    # ---- drawing ----

    def gui(self, state: LabState, viewport: object) -> None:
        """The mode's row of settings, then its pictures, filling what is left of the 3D view's window."""
        self.seconds = 0.0
        self.divider = None
        self._views = state.views
        mode = state.views.picture
        mode_row(state)
        available = imgui.get_content_region_avail()
        width, height = max(int(available.x), 16), max(int(available.y), 16)
        if mode == "compare" and state.compare_a is None:
            wrapped(_("Nothing to compare with yet: press Keep as A to keep the scene as it is now, then edit it "
                      "(B); or read A from a preset file."))
            return
        if mode in ("clamp", "split") or (mode == "compare" and state.views.compare.mode == "wipe"):
            self._compute(state, mode, (width, height))
            self._one_picture(state, mode, (width, height), viewport)
        else:
            em = imgui.get_font_size()
            gap = 0.6 * em
            lines = self._labels(state, mode)
            label_height = max(len(each) for each in lines) * imgui.get_text_line_height_with_spacing() + 0.3 * em
            columns, size = beside_size((available.x, available.y), 3, label_height, gap)
            self._compute(state, mode, size)
            self._beside([Panel(name, text) for name, text in zip(("a", "b", "difference"), lines, strict=True)],
                         columns, size, gap, label_height)

    def _labels(self, state: LabState, mode: Picture) -> list[list[str]]:
        shading = shading_word(state.shading)
        difference = [_("|A − B|: where they differ"),
                      _("black: equal; white: {steps}/255").format(steps=self.largest)]
        if mode == "student-rule":
            return [[_("GL's rule (GL 2.1 eq. 2.2)"), "f_i = 1 ⇔ n⊙VP_pli ≠ 0", shading],
                    [_("WRONG: the student's rule"), "f_i = 1 ⇔ n⊙ĥ_i ≠ 0", shading], difference]
        if mode == "phong":
            return [[_("GL's equation (GL 2.1 §2.14.1)"), "c", shading],
                    [_("the textbook formula"), "I_λ", shading], difference]
        name = state.compare_a_name
        kept = state.compare_a
        a_shading = shading if kept is None else shading_word(state.lens.shading or kept.view.shading)
        return [["A: " + name, _("a copy, not edited"), a_shading],
                ["B: " + _("the scene"), _("as it is now"), shading], difference]

    def _beside(self, panels: list[Panel], columns: int, size: tuple[int, int], gap: float, label_height: float
                ) -> None:
        origin = imgui.get_cursor_screen_pos()
        draw = imgui.get_window_draw_list()
        colour = theme.u32(theme.palette().legend_text)
        line = imgui.get_text_line_height_with_spacing()
        for index, panel in enumerate(panels):
            row, column = divmod(index, columns)
            x = origin.x + column * (size[0] + gap)
            y = origin.y + row * (size[1] + label_height + gap)
            for number, text in enumerate(panel.lines):
                shown = wrap_lines(text, size[0], lambda s: imgui.calc_text_size(s).x)[0]  # one line each
                draw.add_text(imgui.ImVec2(x, y + number * line), colour, shown)
            imgui.set_cursor_screen_pos(imgui.ImVec2(x, y + label_height))
            self.textures.show(panel.texture, size)

    def _one_picture(self, state: LabState, mode: Picture, size: tuple[int, int], viewport: object) -> None:
        """One picture the size of the view, with the same camera as the lit one; a divider where it has one."""
        views = state.views
        origin = imgui.get_cursor_screen_pos()
        labels: tuple[str, str] | None = None
        position = 0.0
        if mode == "split":
            assert self.split_sides is not None
            if views.split_difference:
                self._composed = None
                self.textures.put("main", self.textures.images["difference"])
                _caption(origin, [_("|per vertex − per fragment|: where they differ"),
                                  _("black: equal; white: {steps}/255").format(steps=self.largest)], size)
            else:
                position = views.split.position
                self._compose(("split", position), self.split_sides, position)
                labels = (_(SIDE_NAMES[views.split.left]), _(SIDE_NAMES[views.split.right]))
        elif mode == "compare":
            assert self.compare_sides is not None
            position = views.compare.wipe
            self._compose(("compare", position), self.compare_sides, position)
            labels = ("A: " + state.compare_a_name, "B: " + _("the scene"))
        self.textures.show("main", size)
        hovered = imgui.is_item_hovered()
        if mode == "clamp":
            _caption(origin, [_("{percent:.1f}% of the object's pixels are clamped").format(percent=100 * self.share),
                              _("magenta stripes: a channel above 1 before the clamp; cyan: below 0 "
                                "(GL 2.1 §2.14.6, §3.9)"), shading_word(state.shading)], size)
        if labels is not None:
            moved = self._divider(mode, origin, size, position, labels, window.touch_target(state.document.settings))
            if moved is not None:
                if mode == "split":
                    views.split = dataclasses.replace(views.split, position=moved)
                else:
                    views.compare = dataclasses.replace(views.compare, wipe=moved)
        _orbit(state, viewport, hovered and not self.dragging)

    def _divider(self, mode: str, origin: imgui.ImVec2, size: tuple[int, int], position: float,
                 labels: tuple[str, str], touch_target: float = 0.0) -> float | None:
        """The vertical divider over the picture and its handle; dragging it gives the new position (0–1). Its
        handle takes the mouse DIVIDER_GRIP_EM wide, or `touch_target` pixels (touch controls) where that is wider;
        it is drawn thinner."""
        em = imgui.get_font_size()
        x = origin.x + position * size[0]
        self.divider = (x, origin.x, float(size[0]))
        grip = max(DIVIDER_GRIP_EM * em, touch_target)
        imgui.set_cursor_screen_pos(imgui.ImVec2(x - grip / 2, origin.y))
        imgui.invisible_button(f"###{mode}.divider", imgui.ImVec2(grip, size[1]))
        active = imgui.is_item_active()
        if imgui.is_item_hovered() or active:
            imgui.set_mouse_cursor(imgui.MouseCursor_.resize_ew)
        imgui.set_item_tooltip(_("Drag the divider"))
        self.dragging = active
        draw = imgui.get_window_draw_list()
        light, dark = theme.u32((0.92, 0.92, 0.92, 1.0)), theme.u32((0.0, 0.0, 0.0, 0.8))
        draw.add_line(imgui.ImVec2(x, origin.y), imgui.ImVec2(x, origin.y + size[1]), dark, 4.0)
        draw.add_line(imgui.ImVec2(x, origin.y), imgui.ImVec2(x, origin.y + size[1]), light, 2.0)
        middle = imgui.ImVec2(x, origin.y + size[1] / 2)
        draw.add_circle_filled(middle, 0.6 * em, dark)
        draw.add_circle(middle, 0.6 * em, light, 0, 2.0)
        colours = theme.palette()
        for text, right in ((labels[0], False), (labels[1], True)):
            width = imgui.calc_text_size(text).x
            left = x - width - 0.8 * em if right is False else x + 0.8 * em
            left = min(max(left, origin.x + 0.3 * em), origin.x + size[0] - width - 0.3 * em)
            top = origin.y + 0.3 * em
            draw.add_rect_filled(imgui.ImVec2(left - 0.2 * em, top), imgui.ImVec2(left + width + 0.2 * em, top + em),
                                 theme.u32(colours.legend_bg))
            draw.add_text(imgui.ImVec2(left, top), theme.u32(colours.legend_text), text)
        if not active:
            return None
        mouse = imgui.get_mouse_pos().x
        return float(min(max((mouse - origin.x) / max(size[0], 1), 0.0), 1.0))


def _caption(origin: imgui.ImVec2, lines: list[str], size: tuple[int, int]) -> None:
    """Lines on a dark box in the picture's top-left corner, wrapped to its width."""
    em = imgui.get_font_size()
    colours = theme.palette()
    shown = [part for line in lines
             for part in wrap_lines(line, max(size[0] - 1.4 * em, em), lambda s: imgui.calc_text_size(s).x)]
    width = max(imgui.calc_text_size(line).x for line in shown)
    draw = imgui.get_window_draw_list()
    x, y = origin.x + 0.3 * em, origin.y + 0.3 * em
    draw.add_rect_filled(imgui.ImVec2(x, y), imgui.ImVec2(x + width + 0.8 * em, y + (1.2 * len(shown) + 0.3) * em),
                         theme.u32(colours.legend_bg))
    for number, line in enumerate(shown):
        draw.add_text(imgui.ImVec2(x + 0.4 * em, y + (0.15 + 1.2 * number) * em), theme.u32(colours.legend_text), line)


def _orbit(state: LabState, viewport: object, hovered: bool) -> None:
    """Drag and wheel turn and zoom the camera over a one-picture mode as over the lit picture."""
    from app.ui.views.viewport import Viewport

    if not isinstance(viewport, Viewport):
        return
    viewport.hovered = hovered
    if viewport.drag_button is not None and not imgui.is_mouse_down(viewport.drag_button):
        viewport.end_drag()
    if viewport.drag_button is None and hovered:
        viewport.start_drag()
    viewport._mouse(state.scene.camera, viewport.drag_button is not None)


def picture_menu(state: LabState, back_key: str = "") -> None:
    """The menu bar's Picture menu: what the 3D view shows, the lit picture (`back_key` beside it: the key that
    returns to it) or one of the side-by-side views."""
    for mode in PICTURES:
        shortcut = back_key if mode == "normal" else ""
        if imgui.menu_item(f"{_(PICTURE_NAMES[mode])}###picture.{mode}", shortcut, state.views.picture == mode)[0]:
            choose(state, mode)


def choose(state: LabState, mode: Picture) -> None:
    """Show `mode` in the 3D view; its settings' view comes to the front."""
    state.views.picture = mode
    if mode != "normal":
        try:
            docking = hello_imgui.get_runner_params().docking_params
            docking.dockable_window_of_name(tr_id(PICTURE_TITLE, PICTURE_TITLE)).focus_window_at_next_frame = True
        except (RuntimeError, AttributeError):  # no runner (a test of the state alone)
            pass


def mode_row(state: LabState) -> None:
    """The settings a teacher reaches for while showing a mode, in a row over its pictures."""
    views = state.views
    mode = views.picture
    back = _("Back to the lit picture")
    if imgui.button(f"{back}###picture.back"):
        views.picture = "normal"
    imgui.set_item_tooltip(_("{mode} is shown; the Picture menu and the Picture view choose another.").format(
        mode=_(PICTURE_NAMES[mode])))
    if mode == "split":
        same_line_if_fits(11 * imgui.get_font_size())
        _side_combo(state, "left", _("left"))
        same_line_if_fits(10 * imgui.get_font_size())
        _side_combo(state, "right", _("right"))
        text = _("|A − B|")
        same_line_if_fits(imgui.get_frame_height() + imgui.calc_text_size(text).x + imgui.get_style().item_spacing.x)
        _changed, views.split_difference = imgui.checkbox(f"{text}###split.difference", views.split_difference)
        imgui.set_item_tooltip(_("Show where and by how much the two sides differ, instead of the two sides."))
    elif mode == "compare":
        same_line_if_fits(imgui.calc_text_size(_("Keep as A")).x + 2 * imgui.get_style().frame_padding.x)
        compare_buttons(state)


def _side_combo(state: LabState, side: str, word: str) -> None:
    split = state.views.split
    chosen: Shading = getattr(split, side)
    imgui.set_next_item_width(11 * imgui.get_font_size())
    if imgui.begin_combo(f"###split.{side}", f"{word}: {shading_word(chosen)}"):
        for shading in SHADINGS:
            if imgui.selectable(f"{shading_word(shading)}###{shading}", shading == chosen)[0]:
                state.views.split = (dataclasses.replace(split, left=shading) if side == "left"
                                     else dataclasses.replace(split, right=shading))
        imgui.end_combo()


def compare_buttons(state: LabState) -> None:
    """Keep as A, A from file…, and side by side or wipe."""
    views = state.views
    keep, from_file = _("Keep as A"), _("A from file…")
    if imgui.button(f"{keep}###compare.keep"):
        actions.keep_as_a(state)
    imgui.set_item_tooltip(_("A becomes a copy of the scene as it is now; B is the scene as you go on editing it."))
    same_line_if_fits(imgui.calc_text_size(from_file).x + 2 * imgui.get_style().frame_padding.x)
    if imgui.button(f"{from_file}###compare.file"):
        actions.ask_compare_file(state)
    imgui.set_item_tooltip(_("A is read from a preset file; the scene is not touched."))
    modes: tuple[tuple[CompareMode, str], ...] = (("beside", _("side by side")), ("wipe", _("wipe")))
    for mode, word in modes:
        same_line_if_fits(imgui.get_frame_height() + imgui.calc_text_size(word).x + imgui.get_style().item_spacing.x)
        if imgui.radio_button(f"{word}###compare.{mode}", views.compare.mode == mode):
            views.compare = dataclasses.replace(views.compare, mode=mode)


class PictureView:
    """The dockable "Picture" view: which picture the 3D view shows, what it shows in words (GL 2.1 cited), and its
    settings: the sides of the split, the textbook formula's variant and GL's additions, A and what differs."""

    def __init__(self, renderer: Renderer | None = None) -> None:
        self.renderer = renderer

    def release(self) -> None:
        pass

    def gui(self, state: LabState) -> None:
        views = state.views
        for index, mode in enumerate(PICTURES):
            name = _(PICTURE_NAMES[mode])
            if index > 0:
                same_line_if_fits(imgui.get_frame_height() + imgui.calc_text_size(name).x)
            if imgui.radio_button(f"{name}###picture.{mode}", views.picture == mode):
                views.picture = mode
        imgui.separator()
        shading = shading_word(state.shading)
        mode = views.picture
        if mode == "normal":
            wrapped(_("The 3D view shows the lit picture, {shading}. Choose another picture here or in the Picture "
                      "menu.").format(shading=shading))
        elif mode == "clamp":
            wrapped(_("Drawn {shading}: the stripes mark the pixels where some channel of c_pri + c_sec lies outside "
                      "[0, 1] before GL clamps it: magenta above 1, cyan below 0 (GL 2.1 §2.14.6, §3.9). Per "
                      "vertex, the sum marked is the vertices' sums interpolated across each triangle.").format(
                shading=shading))
        elif mode == "split":
            self._split(state)
        elif mode == "student-rule":
            wrapped(_("First picture, GL's rule: f_i = 1 where n⊙VP_pli ≠ 0, else 0 (GL 2.1 eq. 2.2). Second, the "
                      "student's rule, which is wrong: f_i keyed on n⊙ĥ_i. Both drawn {shading}; the third is their "
                      "difference.").format(shading=shading))
            wrapped(_("The wrong rule lights a highlight where the light is behind the surface (n·VP_pli ≤ 0) "
                      "but n·ĥ_i > 0."))
        elif mode == "phong":
            self._phong(state)
        elif mode == "compare":
            self._compare(state)

    def _split(self, state: LabState) -> None:
        split = state.views.split
        wrapped(_("One camera, two shadings, a divider between them: drag it in the 3D view."))
        for side in (split.left, split.right):
            wrapped("• " + _(SIDE_NAMES[side]))
        wrapped(_("Per vertex, GL evaluates the equation at the vertices and interpolates the colours across each "
                  "triangle (GL 2.1 §2.14, §3.5.1); per fragment, the equation is evaluated at each pixel with the "
                  "interpolated, renormalised normal."))
        imgui.set_next_item_width(12 * imgui.get_font_size())
        changed, position = imgui.slider_float("###split.position", split.position, 0.0, 1.0, _("divider %.2f"))
        if changed:
            state.views.split = dataclasses.replace(split, position=position)

    def _phong(self, state: LabState) -> None:
        views = state.views
        options = views.phong
        vector = "(N∘H_i)^n" if options.specular_vector == "half" else "(R_i∘V)^n"
        attenuation = "min(1, f_att)" if options.clamp_attenuation else "f_att"
        wrapped(_("The textbook formula, drawn {shading} beside GL's equation:").format(
            shading=shading_word(state.shading)))
        wrapped(f"I_λ = I_aλ·k_aλ + Σ {attenuation}(d_i)·I_lλ·{{k_dλ (N∘L_i) + k_sλ {vector}}}")
        imgui.separator_text(_("Mapping:"))
        if imgui.begin_table("##mapping", 3, imgui.TableFlags_.borders_inner_h):
            imgui.table_setup_column(_("textbook"), imgui.TableColumnFlags_.width_fixed)
            imgui.table_setup_column("GL", imgui.TableColumnFlags_.width_fixed)
            imgui.table_setup_column(_("note"), imgui.TableColumnFlags_.width_stretch)
            for row in MAPPING:
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text_unformatted(row.textbook)
                imgui.table_next_column()
                imgui.text_unformatted("↔ " + row.gl)
                imgui.table_next_column()
                if row.note:
                    wrapped(_(row.note), disabled=True)
            imgui.end_table()
        heading(_("The textbook's variant"))
        if imgui.radio_button(_("half vector: (N∘H_i)^n") + "###phong.half", options.specular_vector == "half"):
            options = dataclasses.replace(options, specular_vector="half")
        same_line_if_fits(12 * imgui.get_font_size())
        if imgui.radio_button(_("reflection vector: (R_i∘V)^n") + "###phong.reflection",
                              options.specular_vector == "reflection"):
            options = dataclasses.replace(options, specular_vector="reflection")
        changed, clamped = imgui.checkbox(_("f_att clamped to 1: min(1, f_att)") + "###phong.clamp_attenuation",
                                          options.clamp_attenuation)
        if changed:
            options = dataclasses.replace(options, clamp_attenuation=clamped)
        heading(_("What GL adds (switch each on to walk to GL's equation)"))
        for addition in GL_ADDITIONS:
            changed, on = imgui.checkbox(f"###phong.{addition.key}", addition.key in options.additions)
            imgui.same_line()
            wrapped(f"{addition.symbol}: {_(addition.what)} ({_(addition.source)})")
            if changed:
                options = options.with_addition(addition.key, on)
        if imgui.button(_("None: the textbook formula") + "###phong.none"):
            options = dataclasses.replace(options, additions=TEXTBOOK.additions)
        same_line_if_fits(14 * imgui.get_font_size())
        if imgui.button(_("All: GL's equation") + "###phong.all"):
            options = ALL_ADDITIONS  # every addition, the half vector, f_att not clamped
        wrapped(_("With every addition on, the half vector and f_att not clamped, the second picture is GL's and "
                  "the difference is black."), disabled=True)
        views.phong = options

    def _compare(self, state: LabState) -> None:
        compare_buttons(state)
        if state.compare_a is None:
            wrapped(_("Nothing to compare with yet: press Keep as A to keep the scene as it is now, then edit it "
                      "(B); or read A from a preset file."))
            return
        wrapped(_("A: {name}, drawn {a_shading}; B: the scene, drawn {b_shading}; each with its own camera.").format(
            name=state.compare_a_name, a_shading=shading_word(state.lens.shading or state.compare_a.view.shading),
            b_shading=shading_word(state.shading)))
        imgui.set_next_item_width(12 * imgui.get_font_size())
        compare = state.views.compare
        if compare.mode == "wipe":
            changed, wipe = imgui.slider_float("###compare.position", compare.wipe, 0.0, 1.0, _("wipe %.2f"))
            if changed:
                state.views.compare = dataclasses.replace(compare, wipe=wipe)
        heading(_("Parameters that differ:"))
        from app.core.scene_diff import scene_differences

        differences = scene_differences(state.compare_a, state.scene)
        if not differences:
            wrapped(_("none"), disabled=True)
        for difference in differences:
            wrapped(difference.text())

