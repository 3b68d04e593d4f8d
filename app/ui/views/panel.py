"""The "Lighting" control panel: term switches, material, light model and lights 0-7, editing a Scene in place.

UI layer: imgui_bundle widgets only, no GL. PanelView.gui(state) draws the docked "Lighting" view each frame.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

import numpy as np
from imgui_bundle import hello_imgui, imgui

from app.core import actions, help_text, term_switches
from app.core import camera as camera_math
from app.core.i18n import N_, _, lesson_text, tr_id
from app.core.model import (
    COLOR_CONTROLS,
    COLOR_MATERIAL_FACES,
    COLOR_MATERIAL_MODES,
    CULL_FACES,
    FRONT_FACES,
    MAX_MAGNITUDE,
    MAX_OBJECTS,
    MAX_STEPS,
    MESH_COLORS,
    MESH_FILE,
    NORMAL_RULES,
    OBJECT_NAMES,
    OBJECTS,
    PROJECTIONS,
    SHAPE_CALLS,
    SHAPE_KINDS,
    SHININESS_RANGE,
    SPACES,
    SPOT_CUTOFF_MAX_CONE,
    SPOT_CUTOFF_NONE,
    SPOT_EXPONENT_RANGE,
    STEP_CALL_NAMES,
    TERM_NAMES,
    TESSELLATION_RANGE,
    Camera,
    Light,
    LightModel,
    Material,
    ProjectionKind,
    Scene,
    SceneObject,
    Shape,
    Step,
    Terms,
    Transform,
    VertexColor,
    check_attenuation,
    check_direction,
    check_finite,
    check_numbers,
    check_position,
    check_projection_matrix,
    check_range,
    check_scale,
    check_shape_parameter,
    check_spot_cutoff,
    check_step,
    default_light,
    object_title,
    projection_checks,
    set_shape,
    shape_call,
    shape_problem,
    shape_text,
    vertex_color_patterns,
)
from app.core.state import LabState, Lens
from app.core.term_switches import TermSwitchState
from app.ui import theme
from app.ui.layout import (
    FLT_MIN,
    NAME_GLIMPSE,
    Fields,
    checkbox,
    heading,
    help_marker,
    long_text,
    same_line_if_fits,
    shortened,
    swatch_button,
    widget_label,
    wrapped,
)
from app.ui.views.browser import SHIPPED_GROUPS
from app.ui.views.viewport import SPACE_NAMES

__all__ = ["PanelView", "draw_panel", "widget_label"]

# Colours may be any finite real in GL: Float shows 0.000 values, HDR lifts ImGui's 0..1 limits (also for
# typed values). NoOptions hides the RGB/HSV/Hex menu, whose Hex and 0..255 modes would clamp to [0, 1].
COLOR_FLAGS = (
    imgui.ColorEditFlags_.float
    | imgui.ColorEditFlags_.hdr
    | imgui.ColorEditFlags_.display_rgb
    | imgui.ColorEditFlags_.input_rgb
    | imgui.ColorEditFlags_.alpha_preview_half
    | imgui.ColorEditFlags_.no_options
)
CLAMP = imgui.SliderFlags_.always_clamp  # Ctrl+click typed values are clamped into the legal range too
DEFAULT_CONE_DEG = 30.0  # c_rli given to a light when "c_rli = 180  no spot" is first unticked

TERM_DISPLAY: dict[str, tuple[str, str]] = {  # term -> (name shown, symbol shown); translated where drawn
    "emission": (N_("emission"), "e_cm"),
    "global_ambient": (N_("global ambient"), "a_cm*a_cs"),
    "ambient": (N_("ambient"), "a_cm*a_cli"),
    "diffuse": (N_("diffuse"), "(n⊙VP_pli) d_cm*d_cli"),
    "specular": (N_("specular"), "f_i (n⊙ĥ_i)^s_rm s_cm*s_cli"),
    "attenuation": (N_("attenuation"), "× att_i   " + N_("factor")),
    "spot": (N_("spot"), "× spot_i   " + N_("factor")),
}
EQUATION = ("c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ a_cm*a_cli + (n⊙VP_pli) d_cm*d_cli "
            "+ f_i (n⊙ĥ_i)^s_rm s_cm*s_cli ]")
EQUATION_NOTE = N_("(⊙: the dot product clamped at 0)")


def term_symbol(name: str) -> str:
    """The symbol column of a term's row, "× att_i   factor" with the word translated."""
    symbol = TERM_DISPLAY[name][1]
    return symbol.replace("factor", _("factor")) if symbol.endswith("factor") else symbol


@dataclass
class PanelState:
    """UI-only state of the panel; nothing here is part of the scene."""

    # One-line notes saying why an edit was refused, keyed by the widget's scope and field
    # ("light3.attenuation", "front.emission"); cleared by that widget's next accepted edit.
    notes: dict[str, str] = field(default_factory=dict)
    # c_rli to go back to when "180 = no spot" is unticked, per light index.
    cone_cutoff: dict[int, float] = field(default_factory=dict)
    # A library material chosen this frame (its preset's path), for the selected object: PanelView applies it.
    apply_material: Path | None = None
    selected_before: int = 0  # Lens.selected_object when the panel last drew: its notes were said of it
    listed: int = 0  # the selected object when the object list last drew it (scrolled into sight if it was not)


# ---- labels: the host's tests drive the panel by these ----


def term_label(name: str) -> str:
    """The on/off checkbox of a term, e.g. "global ambient###term.global_ambient" (its ID the same in every
    language)."""
    return tr_id(TERM_DISPLAY[name][0], f"term.{name}")


def solo_label(name: str) -> str:
    return tr_id("Solo", f"solo.{name}")


def show_label(name: str) -> str:
    """The "Show" button of a factor, e.g. "Show###show.spot"."""
    return tr_id("Show", f"show.{name}")


def light_header_label(index: int) -> str:
    return f"GL_LIGHT{index}"


def light_enabled_label(index: int, text: str | None = None) -> str:
    return (_("enabled") if text is None else text) + f"###light{index}.enabled"


def no_spot_text() -> str:
    return "c_rli = 180  " + _("no spot")


def space_text() -> str:
    return _("space  eye / world")


def no_spot_label(index: int) -> str:
    return f"{no_spot_text()}###light{index}.light.no_spot"


def directional_label(index: int) -> str:
    return _("directional") + f" (w = 0)###light{index}.directional"


def positional_label(index: int) -> str:
    return _("positional") + f" (w = 1)###light{index}.positional"


def space_label(index: int) -> str:
    return f"{space_text()}###light{index}.light.space"


def reset_label(index: int) -> str:
    return _("Reset to GL defaults") + f"###reset light{index}"


def all_on_label() -> str:
    return tr_id("All on", "terms.all_on")


# ---- small helpers ----


def _term_table_width() -> float:
    """The width the term table needs to show every cell in full, in the current font."""
    style = imgui.get_style()
    text = imgui.calc_text_size
    checkbox = imgui.get_frame_height() + style.item_inner_spacing.x
    symbol = max(text(term_symbol(name)).x for name in TERM_NAMES) + text("  (?)").x
    solo = max(text(_("Solo")).x, text(_("Show")).x, hello_imgui.em_size(3.5) - 2 * style.frame_padding.x) \
        + 2 * style.frame_padding.x
    keys = text("5   Shift+5").x
    name = max(text(_(TERM_DISPLAY[term][0])).x for term in TERM_NAMES)
    return checkbox + name + symbol + solo + keys + 8 * style.cell_padding.x + 4 * style.item_spacing.x


def _tidy(value: float) -> float:
    """ImGui edits float32: keep the shortest decimal of the edited value (76.8, not 76.80000305175781)."""
    return float(str(np.float32(value)))


def _refuse(ui: PanelState, note_key: str, why: str | None) -> bool:
    """Record why an edit was refused (why is not None) or clear the note; True if the edit is accepted."""
    if why is None:
        ui.notes.pop(note_key, None)
        return True
    ui.notes[note_key] = why
    return False


def _show_note(ui: PanelState, note_key: str) -> None:
    note = ui.notes.get(note_key)
    if note is not None:
        wrapped(_("Refused: {why}").format(why=note), theme.vec4(theme.palette().note))


def _color(ui: PanelState, fields: Fields, owner: Material | LightModel | Light | VertexColor, attr: str, key: str,
           scope: str) -> None:
    """An RGBA colour parameter: any finite real per component; a non-finite edit is refused."""
    values: list[float] = getattr(owner, attr)
    changed, new = imgui.color_edit4(fields.label(key, scope), values, COLOR_FLAGS)
    fields.help(key)
    note_key = f"{scope}.{attr}"
    if changed and _refuse(ui, note_key, check_numbers(new)):
        setattr(owner, attr, [_tidy(v) for v in new])
    _show_note(ui, note_key)


def _exponent(ui: PanelState, fields: Fields, owner: Material | Light, attr: str, key: str, scope: str) -> None:
    """s_rm or s_rli: a slider in [0, 128]."""
    low, high = SHININESS_RANGE if attr == "shininess" else SPOT_EXPONENT_RANGE
    changed, value = imgui.slider_float(fields.label(key, scope), getattr(owner, attr), low, high, "%.3f", CLAMP)
    fields.help(key)
    note_key = f"{scope}.{attr}"
    if changed and _refuse(ui, note_key, check_range(value, low, high)):
        setattr(owner, attr, _tidy(value))
    _show_note(ui, note_key)


# ---- sections ----


def draw_term_switches(terms: Terms, switches: TermSwitchState, lens: Lens) -> None:
    """The seven switches: a table with name, symbol, on/off, Solo and the keyboard shortcut, in four columns
    where the panel is wide enough, else in two (the symbol under the name, the key under the button)."""
    heading(_("Terms of the equation"))
    wrapped(f"{EQUATION}   {_(EQUATION_NOTE)}", disabled=True)

    solo_now = term_switches.active_solo(terms, switches)
    wide = imgui.get_content_region_avail().x >= _term_table_width()
    flags = imgui.TableFlags_.row_bg | imgui.TableFlags_.borders_inner_h | imgui.TableFlags_.sizing_fixed_fit
    if imgui.begin_table("terms", 4 if wide else 2, flags):
        imgui.table_setup_column(tr_id("term (on)", "term"), imgui.TableColumnFlags_.width_stretch if not wide else 0)
        if wide:
            imgui.table_setup_column(tr_id("symbol", "symbol"), imgui.TableColumnFlags_.width_stretch)
        imgui.table_setup_column(tr_id("solo / show", "solo"))
        if wide:
            imgui.table_setup_column(tr_id("key", "key"))
        imgui.table_headers_row()
        for name in TERM_NAMES:
            imgui.table_next_row()
            imgui.table_next_column()
            changed, on = imgui.checkbox(term_label(name), term_switches.get(terms, name))
            if changed:
                term_switches.set_term(terms, name, on)
            if wide:
                imgui.table_next_column()
                imgui.align_text_to_frame_padding()
            wrapped(term_symbol(name))
            help_marker(f"term.{name}")
            imgui.table_next_column()
            keys = _term_button(terms, switches, lens, name, solo_now)
            if wide:  # the table is as wide as its widest keys: no wrapping (a fit column would shrink to it)
                imgui.table_next_column()
                imgui.align_text_to_frame_padding()
                imgui.text_disabled(keys)
            else:
                wrapped(keys, disabled=True)
        imgui.end_table()

    if imgui.button(all_on_label()):
        term_switches.all_on(terms, switches, lens)
    imgui.same_line()
    imgui.begin_group()
    wrapped(_("key {key}").format(key=term_switches.shortcut_label("all_on", None)), disabled=True)
    imgui.end_group()
    help_marker("term.all_on")
    how = _("how Solo works")
    same_line_if_fits(imgui.calc_text_size(how).x, hello_imgui.em_size(2.0))
    imgui.text_disabled(how)
    help_marker("term.solo")
    if solo_now is not None:
        key = term_switches.shortcut_label("solo", solo_now)
        wrapped(_("Solo: {term}. Press Solo again ({key}) to restore.").format(term=_(TERM_DISPLAY[solo_now][0]),
                                                                                key=key))
    if lens.factor_view is not None:
        name = lens.factor_view
        key = term_switches.shortcut_label("show", name)
        if term_switches.get(terms, name):
            wrapped(_("The view shows {term} alone. Press Show again ({key}) to return.").format(
                term=_(TERM_DISPLAY[name][0]), key=key))
        else:
            wrapped(_("The view shows {term} alone, but it is switched off, so the equation uses 1 for it "
                      "everywhere: press {toggle} to switch it on, or Show again ({key}) to return.").format(
                term=_(TERM_DISPLAY[name][0]), toggle=term_switches.shortcut_label("toggle", name), key=key))
    wrapped(_("att_i and spot_i are factors of each light's ambient, diffuse and specular; Solo leaves them as they "
              "are, and Show draws one of them alone."), disabled=True)


def _term_button(terms: Terms, switches: TermSwitchState, lens: Lens, name: str, solo_now: str | None) -> str:
    """A term's Solo button (additive terms) or Show button (the factors att_i and spot_i); returns its keys."""
    keys = term_switches.shortcut_label("toggle", name)
    if name in term_switches.ADDITIVE_TERMS:
        if _pressed_button(solo_label(name), active=solo_now == name):
            term_switches.solo(terms, switches, name, lens)
        return keys + "   " + term_switches.shortcut_label("solo", name)
    if _pressed_button(show_label(name), active=lens.factor_view == name):
        term_switches.show_factor(lens, name)
    imgui.set_item_tooltip(help_text.tooltip("term.show"))
    return keys + "   " + term_switches.shortcut_label("show", name)


def _pressed_button(label: str, *, active: bool) -> bool:
    """A button drawn pressed (and its table row tinted) while `active`; returns True when clicked."""
    colours = theme.palette()
    if active:
        imgui.table_set_bg_color(imgui.TableBgTarget_.row_bg1, theme.u32(colours.active_row))
        imgui.push_style_color(imgui.Col_.button, theme.vec4(colours.active))
        imgui.push_style_color(imgui.Col_.button_hovered, theme.vec4(colours.active))
        imgui.push_style_color(imgui.Col_.text, theme.vec4(colours.active_text))
    clicked = imgui.button(label, imgui.ImVec2(hello_imgui.em_size(3.5), 0.0))
    if active:
        imgui.pop_style_color(3)
    return clicked


def draw_material(material: Material, face: str, ui: PanelState) -> None:
    """One face's glMaterial state (face is "front" or "back")."""
    imgui.push_id(face)
    with Fields("material.emission", "material.ambient", "material.diffuse", "material.specular",
                "material.shininess") as fields:
        for attr in ("emission", "ambient", "diffuse", "specular"):
            _color(ui, fields, material, attr, f"material.{attr}", face)
        _exponent(ui, fields, material, "shininess", "material.shininess", face)
    imgui.pop_id()


def draw_materials(scene: Scene, ui: PanelState, title: str = "") -> None:
    """Front and back material as two tabs, of the object `title` names (the selected one, in a scene of several),
    and the library's materials to give it."""
    heading(_("Material"), "(glMaterial)")
    if title:
        wrapped(_("of object {title}").format(title=title), disabled=True)
    _material_library(ui)
    if imgui.begin_tab_bar("faces"):
        if imgui.begin_tab_item_simple(_("front") + "  GL_FRONT###front"):
            draw_material(scene.material.front, "front", ui)
            imgui.end_tab_item()
        if imgui.begin_tab_item_simple(_("back") + "  GL_BACK###back"):
            if not scene.light_model.two_side:
                wrapped(_("Used only with t_bs GL_LIGHT_MODEL_TWO_SIDE on; otherwise back faces use the front "
                          "material."), disabled=True)
            draw_material(scene.material.back, "back", ui)
            imgui.end_tab_item()
        imgui.end_tab_bar()


def material_library_label() -> str:
    return tr_id("From the library…", "material library")


def _material_library(ui: PanelState) -> None:
    """A button whose menu lists the library's materials by group; the one chosen goes into `ui.apply_material`
    (PanelView gives it to the object the section edits: actions.apply_material)."""
    if imgui.button(material_library_label()):
        imgui.open_popup("material library")
    imgui.set_item_tooltip(_("Give this object one of the library's materials (teapots.c's 24): its front and back "
                             "glMaterial state. The lights and the other objects stay as they are."))
    if not imgui.begin_popup("material library"):
        return
    for group, paths in actions.material_presets().items():
        if imgui.begin_menu(f"{_(SHIPPED_GROUPS[group]) if group in SHIPPED_GROUPS else group}###{group}"):
            for path in paths:
                if imgui.menu_item(f"{actions.material_name(path)}###{path.stem}", "", False)[0]:
                    ui.apply_material = path
            imgui.end_menu()
    imgui.end_popup()


def draw_light_model(model: LightModel, ui: PanelState) -> None:
    """glLightModel state: a_cs, local viewer, two-sided, colour control."""
    heading(_("Light model"), "(glLightModel)")
    imgui.push_id("model")
    with Fields("light_model.ambient", "light_model.color_control") as fields:
        _color(ui, fields, model, "ambient", "light_model.ambient", "model")
        _changed, model.local_viewer = checkbox("light_model.local_viewer", "model", model.local_viewer)
        _changed, model.two_side = checkbox("light_model.two_side", "model", model.two_side)
        names = ["GL_SINGLE_COLOR", "GL_SEPARATE_SPECULAR_COLOR"]
        changed, index = imgui.combo(fields.label("light_model.color_control", "model"),
                                     COLOR_CONTROLS.index(model.color_control), names)
        if changed:
            model.color_control = COLOR_CONTROLS[index]
        fields.help("light_model.color_control")
    imgui.pop_id()


def _light_summary(light: Light) -> str:
    from app.ui.views.viewport import light_kind

    return f"{light_kind(light)} {light.spot_cutoff:g}°" if light.is_spot else light_kind(light)


def draw_light_header(scene: Scene, index: int) -> bool:
    """The collapsing header "GL_LIGHTi" with its enabled checkbox, a swatch of d_cli and the light's kind on
    the same row, as many of them as the row has room for (the checkbox always)."""
    light = scene.lights[index]
    imgui.set_next_item_allow_overlap()
    opened = imgui.collapsing_header(light_header_label(index))
    style = imgui.get_style()
    imgui.same_line(imgui.calc_text_size(light_header_label(index)).x + imgui.get_frame_height()
                    + 2 * style.frame_padding.x + hello_imgui.em_size(0.5))
    box = imgui.get_frame_height() + style.item_inner_spacing.x
    enabled = _("enabled")
    text = enabled if imgui.get_content_region_avail().x >= box + imgui.calc_text_size(enabled).x else ""
    _changed, light.enabled = imgui.checkbox(light_enabled_label(index, text), light.enabled)
    swatch = imgui.ImVec2(hello_imgui.em_size(1.6), imgui.get_frame_height())
    if same_line_if_fits(swatch.x):
        swatch_button(f"d_cli##swatch{index}", light, swatch)
        summary = _light_summary(light)
        if same_line_if_fits(imgui.calc_text_size(summary).x):
            imgui.text_disabled(summary)
    return opened


def draw_light(scene: Scene, index: int, ui: PanelState) -> None:
    """The body of light `index`: every glLight parameter, spot and attenuation, and a reset button."""
    light = scene.lights[index]
    scope = f"light{index}"
    with Fields("light.position", "light.spot_direction", "light.constant_attenuation", "light.linear_attenuation",
                "light.quadratic_attenuation", "light.ambient", "light.spot_cutoff") as fields:
        changed, space = imgui.combo(fields.label("light.space", scope, space_text()), SPACES.index(light.space),
                                     [_(SPACE_NAMES[name]) for name in SPACES])
        if changed:
            light.space = SPACES[space]
        fields.help("light.space")

        _position(ui, fields, light, index)
        for attr in ("ambient", "diffuse", "specular"):
            _color(ui, fields, light, attr, f"light.{attr}", scope)

        imgui.separator_text(_("spot") + "  spot_i, " + _("eq. {number}").format(number="2.5"))
        _spot(ui, fields, light, index)

        imgui.separator_text(_("attenuation") + "  att_i, " + _("eq. {number}").format(number="2.4"))
        _attenuation(ui, fields, light, index)

    imgui.spacing()
    if imgui.button(reset_label(index)):
        scene.lights[index] = default_light(index)
        ui.cone_cutoff.pop(index, None)
        for note_key in [k for k in ui.notes if k.startswith(f"{scope}.")]:
            del ui.notes[note_key]
    help_marker("light.reset")


def _position(ui: PanelState, fields: Fields, light: Light, index: int) -> None:
    scope = f"light{index}"
    note_key = f"{scope}.position"
    xyz = light.position[:3]
    clicked = imgui.radio_button(directional_label(index), light.is_directional)
    if clicked and not light.is_directional and _refuse(ui, note_key, check_position([*xyz, 0.0])):
        light.position = [*xyz, 0.0]
    positional = positional_label(index)
    same_line_if_fits(imgui.calc_text_size(positional, True).x + 2 * imgui.get_frame_height())
    if imgui.radio_button(positional, not light.is_directional) and light.is_directional:
        _refuse(ui, note_key, None)
        light.position = [*xyz, 1.0]
    help_marker("light.directional")

    changed, new = imgui.drag_float4(fields.label("light.position", scope), light.position, 0.02)
    fields.help("light.position")
    if changed and _refuse(ui, note_key, check_position(new)):
        light.position = [_tidy(v) for v in new]
    _show_note(ui, note_key)


def _spot(ui: PanelState, fields: Fields, light: Light, index: int) -> None:
    scope = f"light{index}"
    changed, new = imgui.drag_float3(fields.label("light.spot_direction", scope), light.spot_direction, 0.02)
    fields.help("light.spot_direction")
    note_key = f"{scope}.spot_direction"
    if changed and _refuse(ui, note_key, check_direction(new)):
        light.spot_direction = [_tidy(v) for v in new]
    _show_note(ui, note_key)

    _exponent(ui, fields, light, "spot_exponent", "light.spot_exponent", scope)

    changed, no_spot = checkbox("light.no_spot", scope, not light.is_spot, no_spot_text())
    if changed:
        if no_spot:
            ui.cone_cutoff[index] = light.spot_cutoff
            light.spot_cutoff = SPOT_CUTOFF_NONE
        else:
            light.spot_cutoff = ui.cone_cutoff.get(index, DEFAULT_CONE_DEG)

    imgui.begin_disabled(not light.is_spot)
    changed, cutoff = imgui.slider_float(fields.label("light.spot_cutoff", scope), light.spot_cutoff,
                                         0.0, SPOT_CUTOFF_MAX_CONE, "%.2f°", CLAMP)
    imgui.end_disabled()
    fields.help("light.spot_cutoff")
    note_key = f"{scope}.spot_cutoff"
    if changed and light.is_spot and _refuse(ui, note_key, check_spot_cutoff(cutoff)):
        light.spot_cutoff = _tidy(cutoff)
    _show_note(ui, note_key)


def _attenuation(ui: PanelState, fields: Fields, light: Light, index: int) -> None:
    scope = f"light{index}"
    note_key = f"{scope}.attenuation"
    names = ("constant_attenuation", "linear_attenuation", "quadratic_attenuation")
    for attr in names:
        key = f"light.{attr}"
        changed, value = imgui.drag_float(fields.label(key, scope), getattr(light, attr), 0.01, 0.0, MAX_MAGNITUDE,
                                          "%.4f", CLAMP)
        fields.help(key)
        if changed:
            k = [_tidy(value) if other == attr else getattr(light, other) for other in names]
            if _refuse(ui, note_key, check_attenuation(*k)):
                setattr(light, attr, k[names.index(attr)])
    if light.is_directional:
        wrapped(_("Directional light: att_i = 1 whatever k (eq. 2.4)."), disabled=True)
    _show_note(ui, note_key)


def draw_lights(scene: Scene, ui: PanelState) -> None:
    """Lights 0-7, each under its own collapsing header."""
    heading(_("Lights"), "(glLight)")
    for index in range(len(scene.lights)):
        imgui.push_id(f"light{index}")
        if draw_light_header(scene, index):
            imgui.indent()
            draw_light(scene, index, ui)
            imgui.unindent()
        imgui.pop_id()


# The object state's choices as the panel shows them: GL's names, or a word where GL has none.
NORMAL_RULE_NAMES = {"none": N_("neither"), "rescale_normal": "GL_RESCALE_NORMAL", "normalize": "GL_NORMALIZE"}
PATTERN_NAMES = {"single": N_("one colour"), "gradient": N_("gradient"), "checker": N_("checker"),
                 "mesh": N_("The mesh file's colours")}
FACE_NAMES = {"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
MODE_NAMES: dict[str, str] = {mode: f"GL_{mode.upper()}" for mode in COLOR_MATERIAL_MODES}
FRONT_FACE_NAMES = {"ccw": "GL_CCW", "cw": "GL_CW"}
CULL_NAMES = {"none": N_("none"), "back": "GL_BACK", "front": "GL_FRONT"}


Choice = TypeVar("Choice", bound=str)  # one of a field's values: a Literal of the model


def _choice(fields: Fields, key: str, scope: str, value: Choice, choices: tuple[Choice, ...],
            names: Mapping[str, str]) -> Choice:
    """A combo of `choices` shown by `names` (translated where a name is a word); returns the chosen value."""
    changed, index = imgui.combo(fields.label(key, scope), choices.index(value), [_(names[c]) for c in choices])
    fields.help(key)
    return choices[index] if changed else value


def _vector3(ui: PanelState, fields: Fields, owner: object, attr: str, key: str, scope: str, speed: float,
             check: Callable[[list[float]], str | None]) -> None:
    """Three numbers (the scale, the rotation axis); an edit the rule refuses is not taken and says why."""
    changed, new = imgui.drag_float3(fields.label(key, scope), list(getattr(owner, attr)), speed)
    fields.help(key)
    note_key = f"{scope}.{attr}"
    if changed and _refuse(ui, note_key, check(list(new))):
        setattr(owner, attr, [_tidy(v) for v in new])
    _show_note(ui, note_key)


def draw_object(scene: Scene, ui: PanelState) -> None:
    """The object: its transform and normal rule (GL 2.1 §2.11.3), its vertex colours and ColorMaterial
    (§2.14.3), and which faces are front and drawn (glFrontFace, culling)."""
    heading(_("Object"), "(glScale, glRotate, glColor)")
    imgui.push_id("object")
    transform, vertex_color, color_material, faces = scene.transform, scene.vertex_color, scene.color_material, \
        scene.faces
    draw_steps(transform, ui)
    with Fields("transform.scale", "transform.rotation_axis", "transform.rotation_deg", "transform.normals") as fields:
        _vector3(ui, fields, transform, "scale", "transform.scale", "object", 0.01, check_scale)
        _vector3(ui, fields, transform, "rotation_axis", "transform.rotation_axis", "object", 0.01, check_direction)
        changed, angle = imgui.slider_float(fields.label("transform.rotation_deg", "object"), transform.rotation_deg,
                                            -180.0, 180.0, "%.1f°")
        fields.help("transform.rotation_deg")
        if changed and check_finite(angle) is None:
            transform.rotation_deg = _tidy(angle)
        transform.normals = _choice(fields, "transform.normals", "object", transform.normals, NORMAL_RULES,
                                    NORMAL_RULE_NAMES)
    if transform.normals == "none" and transform.scale != [1.0, 1.0, 1.0]:
        wrapped(_("Neither GL_NORMALIZE nor GL_RESCALE_NORMAL: the scaled normals keep their new length, and the "
                  "lighting scales with it."), disabled=True)
    heading(_("Vertex colour / ColorMaterial"), "(glColor, glColorMaterial)")
    with Fields("color_material.enabled", "color_material.face", "color_material.mode", "vertex_color.pattern",
                "vertex_color.color", "vertex_color.second_color") as fields:
        _changed, color_material.enabled = checkbox("color_material.enabled", "object", color_material.enabled)
        if not color_material.enabled:
            wrapped(_("Off: with lighting on, the vertex colours change nothing."), disabled=True)
        color_material.face = _choice(fields, "color_material.face", "object", color_material.face,
                                      COLOR_MATERIAL_FACES, FACE_NAMES)
        color_material.mode = _choice(fields, "color_material.mode", "object", color_material.mode,
                                      COLOR_MATERIAL_MODES, MODE_NAMES)
        # "mesh" only where the shape is a mesh file's: no other shape has colours of its own
        vertex_color.pattern = _choice(fields, "vertex_color.pattern", "object", vertex_color.pattern,
                                       vertex_color_patterns(scene.shape), PATTERN_NAMES)
        if vertex_color.pattern != MESH_COLORS:  # the mesh's colours need neither of the two
            _color(ui, fields, vertex_color, "color", "vertex_color.color", "object")
        if vertex_color.pattern not in ("single", MESH_COLORS):
            _color(ui, fields, vertex_color, "second_color", "vertex_color.second_color", "object")
    heading(_("Faces"), "(glFrontFace, glCullFace)")
    with Fields("faces.front_face", "faces.cull_face") as fields:
        faces.front_face = _choice(fields, "faces.front_face", "object", faces.front_face, FRONT_FACES,
                                   FRONT_FACE_NAMES)
        faces.cull_face = _choice(fields, "faces.cull_face", "object", faces.cull_face, CULL_FACES,
                                  CULL_NAMES)
    imgui.pop_id()


def draw_objects(scene: Scene, ui: PanelState, lens: Lens, ask_mesh_file: Callable[[], None] | None = None
                 ) -> Scene:
    """The scene's objects: the list (a click selects one), add, duplicate, remove, reorder, and the selected
    one's name, lighting switch, shape and modelview steps. Returns the scene the material and object sections
    edit: the selected object's (scene.solo)."""
    count = len(scene.objects)
    index = actions.selected_object(scene, lens)
    if index != ui.selected_before:  # the material and object sections' refusals were said of another object
        for note_key in [key for key in ui.notes if key.split(".")[0] in ("front", "back", "object")]:
            del ui.notes[note_key]
        ui.selected_before = index
    flags = imgui.TreeNodeFlags_.default_open if count > 1 else 0
    title = _("Objects ({count})").format(count=count) + "###objects"
    if imgui.collapsing_header(title, flags):
        imgui.push_id("objects")
        list_height = imgui.get_text_line_height_with_spacing() * min(count, 8) + imgui.get_style().frame_padding.y * 2
        if imgui.begin_child("object list", imgui.ImVec2(0.0, list_height), imgui.ChildFlags_.borders):
            for number, item in enumerate(scene.objects):
                imgui.push_id(number)
                if imgui.selectable(f"{object_title(item, number)}###object{number}", number == index)[0]:
                    lens.selected_object = number
                if number == index and index != ui.listed:  # selected elsewhere too (the 3D view)
                    if not imgui.is_item_visible():
                        imgui.set_scroll_here_y()  # the list shows it
                    ui.listed = index
                imgui.pop_id()
        imgui.end_child()
        index = _object_buttons(scene, ui, lens)
        if ask_mesh_file is not None:
            if imgui.button(_("Add mesh file…") + "###add mesh"):
                ask_mesh_file()
            imgui.set_item_tooltip(_("A Wavefront OBJ in the preset's folder: one object per MTL material"))
        _draw_selected_object(scene.objects[index], ui)
        imgui.pop_id()
    return scene.solo(index) if count > 1 else scene


def _object_buttons(scene: Scene, ui: PanelState, lens: Lens) -> int:
    """Add, duplicate, remove, earlier, later; the index selected afterwards."""
    full = len(scene.objects) >= MAX_OBJECTS
    imgui.begin_disabled(full)
    if imgui.button(_("Add") + "###add"):
        actions.add_object(scene, lens)
    same_line_if_fits(_button_width(_("Duplicate")))
    if imgui.button(_("Duplicate") + "###duplicate"):
        actions.duplicate_object(scene, lens)
    imgui.end_disabled()
    if full:
        imgui.set_item_tooltip(_("A scene holds at most {most} objects").format(most=MAX_OBJECTS))
    same_line_if_fits(_button_width(_("Remove")))
    imgui.begin_disabled(len(scene.objects) == 1)
    if imgui.button(_("Remove") + "###remove"):
        actions.remove_object(scene, lens)
    imgui.end_disabled()
    same_line_if_fits(2 * imgui.get_frame_height() + imgui.get_style().item_spacing.x)
    if imgui.arrow_button("earlier", imgui.Dir.up):
        actions.move_object(scene, lens, -1)
    imgui.set_item_tooltip(_("Draw it earlier"))
    imgui.same_line()
    if imgui.arrow_button("later", imgui.Dir.down):
        actions.move_object(scene, lens, +1)
    imgui.set_item_tooltip(_("Draw it later"))
    return actions.selected_object(scene, lens)


def _draw_selected_object(item: SceneObject, ui: PanelState) -> None:
    """The selected object's name, lighting switch, shape and its call's numbers."""
    with Fields("object.name", "object.lighting", "shape.kind") as fields:
        _changed, item.name = imgui.input_text(fields.label("object.name", "object"), item.name)
        fields.help("object.name")
        imgui.begin_disabled(item.shape.is_wire)
        _changed, item.lighting = checkbox("object.lighting", "object", item.lighting)
        imgui.end_disabled()
        if not item.lighting:
            wrapped(_("GL_LIGHTING off: the object has its vertex colours (glColor), not the equation's."),
                    disabled=True)
        _draw_shape(item, fields)


def _draw_shape(item: SceneObject, fields: Fields) -> None:
    shape = item.shape
    shown = (_(OBJECT_NAMES[shape.kind]) if shape.kind in OBJECT_NAMES else shape_text(shape)
             if shape.kind == MESH_FILE else shape.kind)  # a mesh file by its path, not the kind "mesh_file"
    if imgui.begin_combo(fields.label("shape.kind", "object"), shown):
        for kind in SHAPE_KINDS:
            if kind == MESH_FILE and shape.kind != MESH_FILE:
                continue  # a mesh file comes in with a preset; its path is not typed here
            name = tr_id(OBJECT_NAMES[kind], kind) if kind in OBJECT_NAMES else kind
            if imgui.selectable(name, kind == shape.kind)[0] and kind != shape.kind:
                set_shape(item, Shape(kind=kind) if kind in OBJECTS else shape_call(kind))
                if item.shape.is_wire:
                    item.lighting = False
        imgui.end_combo()
    fields.help("shape.kind")
    shape = item.shape

    def label(text: str, key: str) -> str:  # as fields.label: on a line of its own above the widget when stacked
        if fields.stacked:
            wrapped(text)
            return f"###{key}"
        return f"{text}###{key}"

    if shape.kind in OBJECTS:
        _changed, shape.tessellation = imgui.slider_int(label(_("tessellation"), "object.tessellation"),
                                                        shape.tessellation, *TESSELLATION_RANGE, flags=CLAMP)
    for parameter in SHAPE_CALLS.get(shape.kind, ()):
        label_id = label(parameter.name, f"object.shape.{parameter.name}")
        value = shape.parameters[parameter.name]
        if parameter.integer:
            changed, whole = imgui.slider_int(label_id, int(value), int(parameter.low), int(parameter.high),
                                              flags=CLAMP)
            new = float(whole)
        else:
            changed, new = imgui.drag_float(label_id, value, 0.01, parameter.low, parameter.high, "%.3f", CLAMP)
        if changed and check_shape_parameter(parameter, new) is None:
            shape.parameters[parameter.name] = _tidy(new)
        if changed and shape_problem(shape) is not None:
            shape.parameters[parameter.name] = value  # gluDisk's inner < outer, gluCylinder's radii
    if shape.call:
        imgui.text_disabled(shape.call + ";")


def _button_width(text: str) -> float:
    return imgui.calc_text_size(text).x + 2 * imgui.get_style().frame_padding.x


def draw_steps(transform: Transform, ui: PanelState) -> None:
    """The object's modelview steps, in program order: each call's numbers, remove, and add a call."""
    heading(_("Steps"), "(glTranslate, glRotate, glScale)")
    help_marker("transform.steps")
    remove = None
    for number, step in enumerate(transform.steps):
        imgui.push_id(f"step{number}")
        imgui.align_text_to_frame_padding()
        imgui.text(STEP_CALL_NAMES[step.call])
        imgui.same_line()
        if imgui.small_button("×"):
            remove = number
        imgui.set_item_tooltip(_("Remove this call"))
        if step.call == "matrix":
            for row in range(4):
                imgui.text_disabled("  ".join(f"{step.values[row + 4 * column]:g}" for column in range(4)))
        else:
            imgui.set_next_item_width(-FLT_MIN)
            width = len(step.values)
            values = [float(v) for v in step.values]
            changed, values = (imgui.drag_float4 if width == 4 else imgui.drag_float3)(
                "###values", values, 0.01 if step.call != "rotate" else 0.5, 0.0, 0.0, "%.3f")
            new = [_tidy(v) for v in values]
            if changed and check_step(Step(step.call, new)) is None:
                step.values = new
        imgui.pop_id()
    if remove is not None:
        del transform.steps[remove]
    imgui.begin_disabled(len(transform.steps) >= MAX_STEPS)
    for call, values in (("translate", [0.0, 0.0, 0.0]), ("rotate", [0.0, 0.0, 1.0, 0.0]),
                         ("scale", [1.0, 1.0, 1.0])):
        if call != "translate":
            same_line_if_fits(_button_width("+ " + STEP_CALL_NAMES[call]))
        if imgui.button(f"+ {STEP_CALL_NAMES[call]}###add {call}"):
            transform.steps.append(Step(call, list(values)))  # type: ignore[arg-type]
    imgui.end_disabled()


PROJECTION_NAMES: dict[str, str] = {"perspective": "gluPerspective", "frustum": "glFrustum", "ortho": "glOrtho",
                                    "matrix": "glLoadMatrix"}  # the call each kind is; not translated
PROJECTION_NUMBERS: dict[str, tuple[str, ...]] = {
    "perspective": ("fov_y_deg", "near", "far"),
    "frustum": ("left", "right", "bottom", "top", "near", "far"),
    "ortho": ("left", "right", "bottom", "top", "near", "far"),
    "matrix": (),
}
MATRIX_ASPECT = 800 / 600  # a perspective turned into a matrix without a viewport: render's default picture


def projection_label() -> str:
    return tr_id(N_("Projection"), "camera.projection")


def matrix_row_label(row: int) -> str:
    """The ID of row `row` (0–3) of a loaded projection matrix's four inputs."""
    return f"###camera.projection_matrix.row{row}"


def switch_projection(camera: Camera, kind: ProjectionKind) -> None:
    """Give the camera the projection `kind`; a camera turned into "matrix" starts from the matrix its kind made
    (gluPerspective's with the scene's viewport's aspect, else MATRIX_ASPECT), so the picture does not jump."""
    if kind == camera.projection:
        return
    if kind == "matrix":
        aspect = camera.viewport[0] / camera.viewport[1] if camera.viewport is not None else MATRIX_ASPECT
        camera.projection_matrix = [float(v) for v in camera_math.projection_matrix(camera, aspect).T.reshape(-1)]
    camera.projection = kind


def draw_camera(scene: Scene, ui: PanelState) -> None:
    """The camera's projection: which GL call, and its numbers; a loaded matrix (glLoadMatrix) as its four rows.
    An edit GL would refuse (projection_checks) is not taken and says why."""
    camera = scene.camera
    if not imgui.collapsing_header(_("Camera") + "###camera"):
        return
    imgui.push_id("camera")
    imgui.set_next_item_width(hello_imgui.em_size(12))
    changed, index = imgui.combo(projection_label(), PROJECTIONS.index(camera.projection),
                                 [PROJECTION_NAMES[kind] for kind in PROJECTIONS])
    if changed:
        switch_projection(camera, PROJECTIONS[index])
        ui.notes.pop("camera.projection", None)
    for key in PROJECTION_NUMBERS[camera.projection]:
        imgui.set_next_item_width(hello_imgui.em_size(12))
        changed, value = imgui.input_float(f"{key}###camera.{key}", getattr(camera, key), 0.0, 0.0, "%.6g")
        if changed:
            before = getattr(camera, key)
            setattr(camera, key, _tidy(value))
            if not _refuse(ui, "camera.projection", _projection_problem(camera)):
                setattr(camera, key, before)
    if camera.projection == "matrix" and camera.projection_matrix is not None:
        wrapped(_("glLoadMatrixf: GL's projection matrix, as the program loaded it"), disabled=True)
        matrix = camera.projection_matrix
        for row in range(4):
            imgui.set_next_item_width(-FLT_MIN)
            values = [float(matrix[row + 4 * column]) for column in range(4)]
            changed, new = imgui.input_float4(matrix_row_label(row), values, "%.6g")
            if changed:
                edited = list(matrix)
                for column in range(4):
                    edited[row + 4 * column] = _tidy(new[column])
                if _refuse(ui, "camera.projection", check_projection_matrix(edited)):
                    camera.projection_matrix = edited
        wrapped(_("Rows as written on paper; glLoadMatrix takes the 16 numbers column by column. GL lights in eye "
                  "space, after the modelview only: a gluLookAt put here moves the picture, not the lighting."),
                disabled=True)
    _show_note(ui, "camera.projection")
    imgui.pop_id()


def _projection_problem(camera: Camera) -> str | None:
    """The first problem projection_checks finds, as "key: problem"."""
    found = next(((key, problem) for key, problem in projection_checks(camera) if problem is not None), None)
    return None if found is None else f"{found[0]}: {found[1]}"


def draw_panel(scene: Scene, ui: PanelState, switches: TermSwitchState, lens: Lens,
               ask_mesh_file: Callable[[], None] | None = None) -> None:
    """Draw the contents of the already-begun "Lighting" window and edit `scene` (and `lens`) in place. The
    material and object sections edit the object selected in the object list (Lens.selected_object)."""
    draw_term_switches(scene.terms, switches, lens)
    selected = draw_objects(scene, ui, lens, ask_mesh_file)
    index = lens.selected_object
    draw_materials(selected, ui, object_title(scene.objects[index], index) if len(scene.objects) > 1 else "")
    draw_light_model(scene.light_model, ui)
    draw_lights(scene, ui)
    draw_object(selected, ui)
    draw_camera(scene, ui)


class PanelView:
    """The "Lighting" view: the lesson's notes, then every term and parameter of the equation."""

    def __init__(self) -> None:
        self.ui = PanelState()

    def gui(self, state: LabState) -> None:
        if not state.show_panel:
            return
        scene = state.scene
        if scene.notes:  # the lesson's notes, in full contrast for a projector; folds away when known
            title = (shortened(lesson_text(scene.name), NAME_GLIMPSE) or _("Notes")) + "###scene notes"
            if imgui.collapsing_header(title, imgui.TreeNodeFlags_.default_open):
                long_text(lesson_text(scene.notes), "scene notes")
        elif scene.name:
            long_text(lesson_text(scene.name), "scene name")
        draw_panel(scene, self.ui, state.switches, state.lens, lambda: setattr(state, "wants_path", "mesh"))
        if self.ui.apply_material is not None:
            actions.apply_material(state, self.ui.apply_material)
            self.ui.apply_material = None

    def release(self) -> None:
        """Nothing to release: the panel holds no GPU objects."""
