"""The Probe view: the equation at a pinned point, written out with its live numbers, term by term and
light by light, each term in its colour; switched-off terms greyed, not hidden. Copy and Export.

UI layer: it lays out app.core.analysis's numbers and computes none of its own.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from imgui_bundle import hello_imgui, imgui

from app.core import actions, analysis
from app.core.files import atomic_write_bytes
from app.core.i18n import _, tr_id
from app.core.state import VECTOR_NAMES, LabState
from app.gpu.renderer import Renderer
from app.ui import theme
from app.ui.layout import button_width, fits_columns, same_line_if_fits, toggle_width, wrapped
from app.ui.views.viewport import KIND_NAMES

VECTOR_LABELS = {"n": "n", "VP": "VP_pli", "VP_e": "VP_e", "h": "ĥ_i", "spot": "ŝ_dli"}


def _swatch(rgb: np.ndarray, size: float) -> None:
    """A small square of the colour (clamped, as a pixel would show it)."""
    r, g, b = (float(np.clip(v, 0.0, 1.0)) for v in rgb[:3])
    imgui.color_button("##swatch", imgui.ImVec4(r, g, b, 1.0), imgui.ColorEditFlags_.no_tooltip,
                       imgui.ImVec2(size, size))


class ProbeView:
    """The dockable "Probe" view."""

    def __init__(self, renderer: Renderer | None = None) -> None:
        self.export_note = ""
        self._inputs: tuple[object, ...] | None = None  # (scene, pin, shading) the readout was made for
        self._readout: analysis.Readout | None = None
        self._lines: list[str] = []
        self._object_lines: list[str] = []  # the pinned object and its modelview (analysis.object_lines)

    def readout(self, state: LabState) -> tuple[analysis.Readout | None, list[str]]:
        """The readout at the active pin and its text, computed again only when the scene, pin or shading
        changed (not on frames where only the mouse moved)."""
        pin = state.pin
        inputs = (state.scene, None if pin is None else (tuple(pin.position), pin.face, pin.object), state.shading)
        if inputs != self._inputs:
            self._readout = analysis.pinned_readout(state.scene, pin)
            self._lines = [] if self._readout is None else analysis.text_lines(self._readout, state.shading)
            self._object_lines = [] if self._readout is None or pin is None else \
                analysis.object_lines(state.scene, pin.object)
            self._inputs = (state.scene.copy(), *inputs[1:])
        return self._readout, self._lines

    def release(self) -> None:
        """Nothing to release: the view holds no GPU objects."""

    def gui(self, state: LabState) -> None:
        em = hello_imgui.em_size()
        if not state.pins:
            wrapped(_("Click the object in the 3D view to pin a point: its numbers appear here and its vectors are "
                      "drawn there. Alt + hover previews any point."))
            return
        self._pins(state)
        readout, lines = self.readout(state)
        if readout is None:
            wrapped(_("Choose a pin above."))
            return
        if imgui.button(tr_id("Copy", "Copy")):
            imgui.set_clipboard_text("\n".join(lines[:1] + self._object_lines + lines[1:]))
            state.status = _("The readout is on the clipboard")
        imgui.set_item_tooltip(_("Put the whole readout on the clipboard as text, for slides."))
        same_line_if_fits(button_width(_("Export JSON")))
        if imgui.button(tr_id("Export JSON", "Export JSON")):
            self.export_note = export(analysis.as_json(readout), Path.cwd() / "lighting-lab-probe.json")
        imgui.set_item_tooltip(_("Write every number with its symbol as the key to lighting-lab-probe.json here."))
        same_line_if_fits(button_width(_("Export CSV")))
        if imgui.button(tr_id("Export CSV", "Export CSV")):
            self.export_note = export(analysis.as_csv(readout), Path.cwd() / "lighting-lab-probe.csv")
        imgui.set_item_tooltip(_("Write every number, one row per symbol, to lighting-lab-probe.csv here."))
        if self.export_note:
            wrapped(self.export_note, disabled=True)
        for line in lines[:3]:
            wrapped(line)
        self._object()
        self._shown(state, readout)
        imgui.separator()
        wrapped("c = e_cm + a_cm*a_cs + Σ_i att_i·spot_i·[ … ]")
        self._terms(readout, em)
        for factors in readout.lights:
            self._light(factors)
        imgui.separator()
        for line in lines[-2:]:
            wrapped(line)

    def _object(self) -> None:
        """The object under the pin, and under a fold its modelview M, which takes its V and n to eye space: the
        calls, the matrix (4 rows), the normal rule, and where the lights are."""
        title, calls, *rows, normals, lights = self._object_lines
        wrapped(title)
        if not imgui.tree_node(tr_id("its modelview M", "modelview")):
            return
        wrapped(calls)
        values = [row.strip(" []").split() for row in rows]
        widest = max(imgui.calc_text_size(value).x for row in values for value in row)
        if imgui.begin_table("modelview", 4, imgui.TableFlags_.borders_outer_v):
            for column in range(4):
                imgui.table_setup_column(f"m{column}", imgui.TableColumnFlags_.width_fixed, widest)
            for row in values:
                imgui.table_next_row()
                for value in row:
                    imgui.table_next_column()  # right-aligned: the signs and decimal points line up
                    imgui.set_cursor_pos_x(imgui.get_cursor_pos_x() + widest - imgui.calc_text_size(value).x)
                    imgui.text_unformatted(value)
            imgui.end_table()
        wrapped(normals)
        wrapped(lights, disabled=True)
        imgui.tree_pop()

    def _shown(self, state: LabState, readout: analysis.Readout) -> None:
        """The colour the 3D view shows at the pin beside the equation's; per vertex the vertices' blend, flat
        the provoking vertex's colour."""
        shown = state.pin_pixel
        if shown is None:
            imgui.text_disabled(_("The pin is hidden from this view (behind the object or off the image)."))
            return
        pin = state.pin
        scene = state.scene if pin is None else analysis.object_scene(state.scene, pin.object)
        blend = analysis.pixel_blend(scene, state.shading, shown.triangle, readout.position, readout.face)
        _swatch(np.array(shown.rgb) / 255.0, hello_imgui.em_size())
        imgui.same_line()
        imgui.begin_group()
        for line in analysis.shown_lines(readout, np.array(shown.rgb), blend):
            wrapped(line)
        imgui.end_group()
        if blend is not None and imgui.tree_node(tr_id("The three vertices", "vertices")):
            for line in analysis.blend_lines(blend):
                wrapped(line)
            imgui.tree_pop()

    def _pins(self, state: LabState) -> None:
        lens = state.lens
        imgui.text(_("Pins:"))
        for index, pin in enumerate(state.pins):
            same_line_if_fits(toggle_width(f"{index + 1}"))
            if imgui.radio_button(f"{index + 1}##pin", lens.active_pin == index):
                lens.active_pin = index
            face = _("front face") if pin.face == "front" else _("back face")
            imgui.set_item_tooltip(_("{face} at {position} (world space)").format(
                face=face, position=analysis.triple(np.array(pin.position))))
        clear = _("Clear pins")
        same_line_if_fits(imgui.calc_text_size(clear).x + 2 * imgui.get_style().frame_padding.x)
        if imgui.small_button(f"{clear}###Clear pins"):
            actions.clear_pins(state)
        imgui.text(_("Vectors:"))
        for name in VECTOR_NAMES:
            same_line_if_fits(toggle_width(VECTOR_LABELS[name]))
            changed, shown = imgui.checkbox(f"{VECTOR_LABELS[name]}##vector", name in lens.vectors)
            if changed:
                lens.vectors.symmetric_difference_update({name})

    def _terms(self, readout: analysis.Readout, em: float) -> None:
        """The terms, a row each: swatch, symbol and value side by side, or the value under the symbol where
        the view is too narrow for both."""
        def colour(term: analysis.Term) -> imgui.ImVec4:
            return (theme.vec4(theme.palette().terms[term.kind]) if term.on
                    else imgui.get_style().color_(imgui.Col_.text_disabled))

        symbols = [("+ " if index else "  ") + term.symbol for index, term in enumerate(readout.terms)]
        off = "  " + _("off: adds nothing")
        values = [analysis.triple(term.value) + ("" if term.on else off) for term in readout.terms]
        side_by_side = fits_columns(em, symbols, values)
        flags = imgui.TableFlags_.row_bg | imgui.TableFlags_.sizing_fixed_fit
        if not imgui.begin_table("terms", 3 if side_by_side else 2, flags):
            return
        if not side_by_side:
            imgui.table_setup_column("swatch")
            imgui.table_setup_column("term", imgui.TableColumnFlags_.width_stretch)
        for index, term in enumerate(readout.terms):
            imgui.push_id(index)
            imgui.table_next_row()
            imgui.table_next_column()
            _swatch(term.value, em)
            imgui.table_next_column()
            if side_by_side:  # checked to fit: unwrapped (a fit column would shrink to wrapped text)
                imgui.text_colored(colour(term), symbols[index])
                imgui.table_next_column()
                imgui.text_colored(colour(term), values[index])
            else:
                wrapped(symbols[index], colour(term))
                wrapped(values[index], colour(term))
            imgui.pop_id()
        imgui.end_table()

    def _light(self, f: analysis.LightFactors) -> None:
        if not imgui.collapsing_header(f"GL_LIGHT{f.index}  {_(KIND_NAMES.get(f.kind, f.kind))}###light{f.index}",
                                       imgui.TreeNodeFlags_.default_open):
            return
        switched_off = "  " + _("(switched off: the equation uses 1)")
        att_note = "" if f.att == f.att_formula else switched_off
        spot_note = "" if f.spot == f.spot_formula else switched_off
        rows = [("VP_pli " + _("(unit, toward the light)"), analysis.triple(f.VP))]
        if f.distance is not None and f.denominator is not None:
            rows += [("‖VP_pli‖ " + _("(distance)"), f"{f.distance:.4f}"),
                     ("k_0i + k_1i·d + k_2i·d²", f"{f.denominator:.4f}"),
                     ("att_i " + _("(eq. {number})").format(number="2.4"), f"{f.att_formula:.4f}{att_note}")]
        else:
            rows.append(("att_i " + _("(eq. {number})").format(number="2.4"), _("1: directional")))
        if f.spot_cos is not None and f.spot_cos_cutoff is not None:
            rows += [(_("{cosine} vs {cutoff}").format(cosine="P_pliV·ŝ_dli", cutoff="cos(c_rli)"),
                      _("{cosine} vs {cutoff}").format(cosine=f"{f.spot_cos:.4f}",
                                                                              cutoff=f"{f.spot_cos_cutoff:.4f}"))]
        rows += [("spot_i " + _("(eq. {number})").format(number="2.5"), f"{f.spot_formula:.4f}{spot_note}"),
                 ("n·VP_pli → n⊙VP_pli", f"{f.n_dot_vp:.4f} → {f.n_odot_vp:.4f}   θ = {f.angle_to_light_deg:.1f}°"),
                 ("ĥ_i " + _("(eq. {number})").format(number="2.3"), analysis.triple(f.h)),
                 ("n·ĥ_i → n⊙ĥ_i", f"{f.n_dot_h:.4f} → {f.n_odot_h:.4f}"),
                 ("(n⊙ĥ_i)^s_rm", f"{f.specular_power:.4f}")]
        if not fits_columns(0.0, [name for name, _value in rows], [value for _name, value in rows]):
            for name, value in rows:  # too narrow for two columns: each value under its name
                wrapped(name, disabled=True)
                imgui.indent()
                wrapped(value)
                imgui.unindent()
        elif imgui.begin_table(f"factors{f.index}", 2, imgui.TableFlags_.sizing_fixed_fit):
            for name, value in rows:
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text_disabled(name)
                imgui.table_next_column()
                imgui.text_unformatted(value)
            imgui.end_table()
        wrapped(f.spot_reason)
        wrapped(f.f_reason)


def export(numbers: dict[str, object] | str, path: Path) -> str:
    """Write the readout's numbers (JSON data, or CSV text) atomically; returns a one-line note of it."""
    text = numbers if isinstance(numbers, str) else json.dumps(numbers, ensure_ascii=False, indent=1) + "\n"
    try:
        atomic_write_bytes(path, text.encode("utf-8"))
    except OSError as error:
        return f"Not written: {path}: {error.strerror or error}"
    return f"Written: {path}"
