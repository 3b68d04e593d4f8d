"""The Code view: the scene as legacy GL C calls and as a GLSL 330 pair, syntax-coloured, live, with a Copy
button per tab. The C snippet's scene numbers are drag widgets drawn as text, as in Nate Robins' tutors: drag
one sideways (or Ctrl+click / double-click it and type) and the scene, the picture and the code follow.

UI layer. What the text is and which number sets which field is app/core/code_tokens.py's; the view draws it.
Code does not wrap: each text sits in its own child region, which scrolls sideways (the view itself never does).
"""

from __future__ import annotations

from imgui_bundle import hello_imgui, imgui

from app.core import code_tokens
from app.core.code_tokens import Binding, Code, Span, apply_edit, bound_value
from app.core.export_glsl import glsl_pair
from app.core.i18n import _, tr_id
from app.core.model import SPOT_CUTOFF_NONE, Scene
from app.core.state import LabState
from app.gpu.renderer import Renderer
from app.ui import theme, window
from app.ui.layout import wrapped
from app.ui.views.panel import _tidy

CLAMP = imgui.SliderFlags_.always_clamp  # a typed value is clamped into the legal range too
TEXT_CHILD = "code_text"  # the child regions' IDs start so (tests/app_driver.py lets them scroll sideways)
_COMPONENTS = {"colour": "RGBA", "position": "xyzw", "direction": "xyz"}


def copy_label(which: str) -> str:
    """The Copy button of a tab: "Copy###code.copy_c", "…_vertex", "…_fragment"."""
    return tr_id("Copy", f"code.copy_{which}")


def number_id(binding: Binding) -> str:
    """A live number's widget ID: "GL_FRONT.GL_SHININESS.s_rm", "GL_LIGHT0.GL_DIFFUSE.d_cl0[1]"; an object's
    number of a scene of several starts with the object: "objects[2].GL_FRONT.GL_DIFFUSE.d_cm[0]"."""
    where = "" if binding.object is None else f"objects[{binding.object}]."
    return f"{where}{binding.target}.{binding.gl_name}.{binding.symbol}"


def number_tooltip(binding: Binding) -> str:
    """What a live number sets, in the spec's symbol and GL's names, and how to change it."""
    where = f"{binding.gl_name}, {binding.target}"
    letters = _COMPONENTS.get(binding.rule)
    if letters is not None and isinstance(binding.component, int):
        where += f", {letters[binding.component]}"
    low, high = f"{binding.low:g}", f"{binding.high:g}"
    if binding.rule == "spot_cutoff":  # GL's other legal value is not on the drag's scale
        legal = _("Range: {low} to {high}, or {none}: no spot light (tick \"{switch}\" in the Lighting view)").format(
            low=low, high=high, none=f"{SPOT_CUTOFF_NONE:g}", switch=f"c_rli = {SPOT_CUTOFF_NONE:g}")
    else:
        legal = _("Range: {low} to {high}").format(low=low, high=high)
    return (f"{binding.symbol}   ({where})\n"
            + _("Drag sideways to change it; Ctrl+click or double-click to type a value.") + "\n" + legal)


class CodeView:
    """The dockable "Code" view. The code is made again only when the scene changes (a copy of the scene it
    was made for is kept and compared), and the GLSL only while its tab is shown."""

    def __init__(self, renderer: Renderer | None = None) -> None:
        self._c: tuple[Scene, Code] | None = None
        self._glsl: tuple[Scene, int, Code, Code] | None = None
        self.glsl_object = 0  # the object whose pair the GLSL tab shows (export_glsl writes one pair per object)
        self.note: str | None = None  # why the last edit was refused
        self.regenerations = 0  # how often code was made, C and GLSL together (tests check the cache)
        self._active = ""  # the live number that was active last frame: drawn with a background while typed
        self.lines_shown = 0  # how many lines of code the region last drawn had room for (tests check the layout)

    def c_code(self, scene: Scene) -> Code:
        if self._c is None or self._c[0] != scene:
            self._c = (scene.copy(), code_tokens.c_code(scene))
            self.regenerations += 1
        return self._c[1]

    def glsl_code(self, scene: Scene, index: int = 0) -> tuple[Code, Code]:
        """The pair of object `index` (of a scene of several; the one object's otherwise)."""
        if self._glsl is None or self._glsl[0] != scene or self._glsl[1] != index:
            vertex, fragment = glsl_pair(scene, index=index)
            self._glsl = (scene.copy(), index, code_tokens.glsl_code(vertex), code_tokens.glsl_code(fragment))
            self.regenerations += 1
        return self._glsl[2], self._glsl[3]

    def release(self) -> None:
        """Nothing to release: the view holds no GPU objects."""

    def gui(self, state: LabState) -> None:
        if not imgui.begin_tab_bar("code.tabs"):
            return
        if imgui.begin_tab_item_simple(tr_id("C (GL 1.x)", "code.c")):
            self._c_tab(state)
            imgui.end_tab_item()
        if imgui.begin_tab_item_simple(tr_id("GLSL 330", "code.glsl")):
            self._glsl_tab(state)
            imgui.end_tab_item()
        imgui.end_tab_bar()

    def _c_tab(self, state: LabState) -> None:
        code = self.c_code(state.scene)
        self._copy_button(state, "c", code.text, _("The C calls are on the clipboard"))
        self._about("c", _("glLight, glMaterial and glLightModel calls for what differs from GL's defaults. Drag an "
                           "underlined number sideways (or Ctrl+click it and type) to change the scene: one undo "
                           "step, and the picture and the code follow. Plain numbers are derived. The code does not "
                           "wrap: scroll it sideways."))
        if self.note is not None:
            wrapped(_("Refused: {why}").format(why=self.note), theme.vec4(theme.palette().note))
        self._code_region("c", code, state)

    def _glsl_tab(self, state: LabState) -> None:
        objects = state.scene.objects
        self.glsl_object = min(self.glsl_object, len(objects) - 1)
        if len(objects) > 1:
            self._object_choice(state)
        vertex, fragment = self.glsl_code(state.scene, self.glsl_object if len(objects) > 1 else 0)
        self._about("glsl", _("A GLSL 330 pair that computes this state's lighting per fragment, specialised to "
                              "it: every value a constant, the camera folded in (aspect 800×600, as lighting-lab "
                              "export --glsl)."))
        if not imgui.begin_tab_bar("code.shaders"):
            return
        for which, title, code in (("vertex", _("vertex shader"), vertex), ("fragment", _("fragment shader"),
                                                                              fragment)):
            if imgui.begin_tab_item_simple(f"{title}###code.{which}"):
                self._copy_button(state, which, code.text, _("The {shader} is on the clipboard").format(shader=title))
                self._code_region(which, code, state)
                imgui.end_tab_item()
        imgui.end_tab_bar()

    def _object_choice(self, state: LabState) -> None:
        """Which object's pair the tab shows: lighting-lab export --glsl writes a pair per object."""
        def label(index: int) -> str:
            item = state.scene.objects[index]
            return f"objects[{index}]" + (f" \"{item.name}\"" if item.name else "") + f": {item.shape.kind}"

        imgui.set_next_item_width(hello_imgui.em_size(20.0))
        if imgui.begin_combo(tr_id("Object", "code.glsl_object"), label(self.glsl_object)):
            for index in range(len(state.scene.objects)):
                if imgui.selectable(f"{label(index)}###object{index}", index == self.glsl_object)[0]:
                    self.glsl_object = index
            imgui.end_combo()
        imgui.set_item_tooltip(_("The scene has several objects, and export --glsl writes a pair for each "
                                 "(objectN.vert, objectN.frag): choose whose pair to show."))

    @staticmethod
    def _about(which: str, text: str) -> None:
        """What the tab shows and how to use it, under a node that starts closed, so the code keeps the height."""
        if imgui.tree_node(tr_id("About this code", f"code.about_{which}")):
            wrapped(text, disabled=True)
            imgui.tree_pop()

    def _copy_button(self, state: LabState, which: str, text: str, status: str) -> None:
        if imgui.button(copy_label(which)):
            imgui.set_clipboard_text(text)
            state.status = status
        imgui.set_item_tooltip(_("Put the whole text of this tab on the clipboard."))

    def _code_region(self, which: str, code: Code, state: LabState) -> None:
        """The code in a bordered child region filling the rest of the view, scrolling both ways."""
        imgui.begin_child(f"{TEXT_CHILD}_{which}", imgui.ImVec2(0.0, 0.0), imgui.ChildFlags_.borders,
                          imgui.WindowFlags_.horizontal_scrollbar)
        colours = theme.palette().code
        imgui.push_font(window.code_font(), 0.0)  # monospaced, at the UI's size
        imgui.push_style_var(imgui.StyleVar_.item_spacing, imgui.ImVec2(0.0, imgui.get_style().item_spacing.y))
        self.lines_shown = int(imgui.get_content_region_avail().y // imgui.get_text_line_height_with_spacing())
        clipper = imgui.ListClipper()
        clipper.begin(len(code.lines), imgui.get_text_line_height_with_spacing())
        active = ""
        while clipper.step():
            for number in range(clipper.display_start, clipper.display_end):
                line = code.lines[number]
                if not line:
                    imgui.new_line()
                for n, span in enumerate(line):
                    if n:
                        imgui.same_line()
                    if span.binding is None:
                        imgui.text_colored(theme.vec4(colours[span.kind]), span.text)
                    elif self._live_number(state, span):
                        active = self._key(span.binding)
        clipper.end()
        imgui.pop_style_var()
        imgui.pop_font()
        imgui.end_child()
        if which == "c":
            self._active = active

    @staticmethod
    def _key(binding: Binding) -> str:
        return number_id(binding)

    def _live_number(self, state: LabState, span: Span) -> bool:
        """A bound number as a drag widget that looks like its text: the number's colour, underlined, a
        background under the mouse and while it is dragged or typed. Returns whether it is active."""
        binding = span.binding
        assert binding is not None
        colours = theme.palette()
        key = self._key(binding)
        imgui.set_next_item_width(imgui.calc_text_size(span.text).x)
        imgui.push_style_var(imgui.StyleVar_.frame_padding, imgui.ImVec2(0.0, 0.0))
        imgui.push_style_var(imgui.StyleVar_.frame_border_size, 0.0)
        highlight = theme.vec4(colours.code_hover)
        imgui.push_style_color(imgui.Col_.frame_bg, highlight if key == self._active else imgui.ImVec4(0, 0, 0, 0))
        imgui.push_style_color(imgui.Col_.frame_bg_hovered, highlight)
        imgui.push_style_color(imgui.Col_.frame_bg_active, highlight)
        imgui.push_style_color(imgui.Col_.text, theme.vec4(colours.code["number"]))
        # its ID names the call and component, so it stays while the code around it changes (tests find it so)
        changed, value = imgui.drag_float(f"##{key}", bound_value(state.scene, binding), binding.speed,
                                          binding.low, binding.high, span.text.replace("%", "%%"), CLAMP)
        imgui.pop_style_color(4)
        imgui.pop_style_var(2)
        low, high = imgui.get_item_rect_min(), imgui.get_item_rect_max()
        imgui.get_window_draw_list().add_line(imgui.ImVec2(low.x, high.y - 1.0), imgui.ImVec2(high.x, high.y - 1.0),
                                              theme.u32(colours.code["number"]), 1.0)
        imgui.set_item_tooltip(number_tooltip(binding))
        active = imgui.is_item_active()
        if changed:
            self.note = apply_edit(state.scene, binding, _tidy(value))
        return active

