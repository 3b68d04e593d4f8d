"""The "Plots" view: att_i(d), spot_i over the angle off the spot axis, n⊙VP_pli and f_i·(n⊙ĥ_i)^s_rm over
θ, and their polar lobes, for one light, with the pinned point marked on each; dragging the cutoff line
edits c_rli.

UI layer: ImPlot only, no GL. The curves come from app.core.curves and are recomputed only when the numbers
they depend on change (ImPlot redraws every frame from the state; the numpy work is cached by its inputs).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any

import numpy as np
from imgui_bundle import hello_imgui, imgui, implot

from app.core import actions, analysis, curves
from app.core.analysis import Readout
from app.core.i18n import N_, _, tr_id
from app.core.lighting import eye_space_lights, material_for
from app.core.model import SPOT_CUTOFF_MAX_CONE, Light, Scene
from app.core.state import LabState
from app.gpu.renderer import Renderer
from app.ui import theme
from app.ui.layout import help_marker, next_item_width, wrapped
from app.ui.views.viewport import light_kind

NO_PIN = N_("Pin a point on the object (click it) to mark it here.")
PLOT_HEIGHT_EM = 11.0
LEGEND_ROOM_EM = 1.5  # added to a plot per entry of its legend, which sits above it, an entry a line
LOBE_ASPECT = 0.6  # the polar view's height / width: it shows x ∈ [−1.25, 1.25], y ∈ [−0.25, 1.25]
DASH_SAMPLES = 10  # a dashed curve: this many samples drawn, this many left out
ATT_SHOWN_MAX = 4.0  # the att_i axis stops here (att_i → 1/k_0i, up to 10⁶, as d → 0)
CUTOFF_DECIMALS = 1  # a dragged c_rli is rounded to 0.1°, clamped to GL's 0–90



def ink(name: str) -> imgui.ImVec4:
    """A plot line's colour in the current theme (attenuation, spot, cutoff, diffuse, specular, grey, eye)."""
    return theme.vec4(theme.palette().plot[name])


PLOT_FLAGS = implot.Flags_.no_inputs | implot.Flags_.no_menus  # fixed axes; the mouse wheel scrolls the view
LEGEND_ABOVE = implot.LegendFlags_.outside  # off the curves and their labels; an entry a line, never cut


def axis_label(*choices: str) -> str:
    """The longest of `choices` (longest first) that fits across the plot about to begin, else the last."""
    room = imgui.get_content_region_avail().x - hello_imgui.em_size(4.0)  # less the other axis and its ticks
    return next((label for label in choices if imgui.calc_text_size(label).x <= room), choices[-1])


def dashed(xs: np.ndarray, ys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A curve (N,) as the end points of every other run of DASH_SAMPLES segments, for LineFlags_.segments."""
    starts = np.arange(len(xs) - 1)
    starts = starts[(starts // DASH_SAMPLES) % 2 == 0]
    pairs = np.column_stack([starts, starts + 1]).ravel()
    return np.ascontiguousarray(xs[pairs]), np.ascontiguousarray(ys[pairs])


def line_spec(colour: imgui.ImVec4, weight: float = 2.0, dash: bool = False, legend: bool = True) -> implot.Spec:
    flags = (implot.LineFlags_.segments if dash else 0) | (0 if legend else implot.ItemFlags_.no_legend)
    return implot.Spec(line_color=colour, line_weight=weight, flags=flags)


def mark_point(x: float, y: float, colour: imgui.ImVec4, label: str, left: bool = False, below: bool = False
               ) -> None:
    """The pinned point: a ring on the curve and a callout with its value, up and to the right of it (or
    `left`, `below`)."""
    em = hello_imgui.em_size()
    spec = implot.Spec(marker=implot.Marker_.circle, marker_size=0.4 * em, marker_fill_color=colour,
                       marker_line_color=imgui.get_style_color_vec4(imgui.Col_.text), line_weight=2.0,
                       flags=implot.ItemFlags_.no_legend)
    implot.plot_scatter(f"##pin {label}", np.array([x]), np.array([y]), spec=spec)
    implot.annotation(x, y, colour, imgui.ImVec2((-1.0 if left else 1.0) * em, (1.0 if below else -1.0) * em), True,
                      label)


@dataclass(frozen=True)
class AttenuationPlot:
    curve: curves.AttenuationCurve
    textbook_dashes: tuple[np.ndarray, np.ndarray]
    y_max: float


@dataclass(frozen=True)
class AnglePlot:
    theta: np.ndarray  # θ ≥ 0 half of the sweep, for the line plot
    n_odot_vp: np.ndarray
    specular: np.ndarray
    misread_dashes: tuple[np.ndarray, np.ndarray]
    diffuse_lobe: tuple[np.ndarray, np.ndarray]  # the whole sweep, −180..180°, as (x, y)
    specular_lobe: tuple[np.ndarray, np.ndarray]


def attenuation_plot(light: Light, d_max: float) -> AttenuationPlot:
    curve = curves.attenuation_curve(light, d_max)
    y_max = max(1.1, min(float(curve.att.max()) * 1.05, ATT_SHOWN_MAX))
    return AttenuationPlot(curve, dashed(curve.distance, curve.textbook), y_max)


def angle_plot(plane: curves.SweepPlane, shininess: float) -> AnglePlot:
    sweep = curves.angle_curves(plane, shininess)
    half = sweep.theta_deg >= 0.0
    theta = np.ascontiguousarray(sweep.theta_deg[half])
    return AnglePlot(
        theta=theta,
        n_odot_vp=np.ascontiguousarray(sweep.n_odot_vp[half]),
        specular=np.ascontiguousarray(sweep.specular[half]),
        misread_dashes=dashed(theta, sweep.if_f_tested_h[half]),
        diffuse_lobe=sweep.lobe(sweep.n_odot_vp),
        specular_lobe=sweep.lobe(sweep.specular),
    )


class PlotsView:
    """The "Plots" view. Public, for tests: `marked` (the pinned point as last drawn, or None),
    `cutoff_line` (where the draggable c_rli line was last drawn, window pixels, or None) and
    `dragging_cutoff`."""

    def __init__(self, renderer: Renderer) -> None:
        self.light_index: int | None = None  # the light plotted (the first enabled one if None or off)
        self.marked: curves.Marked | None = None
        self.cutoff_line: tuple[float, float] | None = None
        self.dragging_cutoff = False
        self._cache: dict[str, tuple[Hashable, Any]] = {}
        self._readout_key: tuple[Scene, object] | None = None
        self._readout: Readout | None = None

    def release(self) -> None:
        """Nothing to release: the plots hold no GPU objects."""

    def _cached(self, name: str, key: Hashable, make: Callable[[], Any]) -> Any:
        """make(), computed again only when `key` differs from the last one for `name`."""
        entry = self._cache.get(name)
        if entry is None or entry[0] != key:
            entry = (key, make())
            self._cache[name] = entry
        return entry[1]

    def _pinned_readout(self, state: LabState) -> Readout | None:
        pin = state.pin
        pin_key = None if pin is None else (tuple(pin.position), tuple(pin.normal), pin.face, pin.object)
        if self._readout_key is None or self._readout_key[1] != pin_key or self._readout_key[0] != state.scene:
            self._readout = analysis.pinned_readout(state.scene, pin)
            self._readout_key = (state.scene.copy(), pin_key)
        return self._readout

    def gui(self, state: LabState) -> None:
        scene = state.scene
        enabled = [index for index, light in enumerate(scene.lights) if light.enabled]
        self.cutoff_line, self.marked = None, None
        if not enabled:
            wrapped(_("No light is enabled: switch one on in the Lighting view to plot its factors."))
            return
        if self.light_index not in enabled:
            self.light_index = enabled[0]
        index = self.light_index
        light_label = tr_id("Light", "plots.light")
        next_item_width(14, light_label)
        if imgui.begin_combo(light_label, f"GL_LIGHT{index} ({light_kind(scene.lights[index])})"):
            for i in enabled:
                if imgui.selectable(f"GL_LIGHT{i} ({light_kind(scene.lights[i])})###light{i}", i == index)[0]:
                    self.light_index = index = i
            imgui.end_combo()
        light = scene.lights[index]

        readout = self._pinned_readout(state)
        mark = self.marked = curves.marked(readout, index) if readout is not None else None
        if readout is None or mark is None or state.lens.active_pin is None:
            wrapped(_(NO_PIN))
            pin = ""
        else:
            pin = _("pin {number}").format(number=state.lens.active_pin + 1)
            face = _("front face") if readout.face == "front" else _("back face")
            wrapped(_("Marked on each plot: {pin} ({face}), with the Probe view's numbers.").format(pin=pin, face=face))

        self._attenuation(scene, light, index, mark, pin)
        self._spot(scene, light, index, mark, pin)
        factors = curves.factors_of(readout, index) if readout is not None else None
        plane = curves.sweep_plane(readout, factors) if readout is not None and factors is not None \
            else curves.FACING_VIEWER
        # s_rm of the object under the pin (without a pin, of the object the panel edits)
        lit = analysis.object_scene(scene, state.pin.object if readout is not None and state.pin is not None
                                    else actions.selected_object(scene, state.lens))
        shininess = material_for(lit, readout.face if readout is not None else "front").shininess
        data: AnglePlot = self._cached("angle", (plane.key, shininess), lambda: angle_plot(plane, shininess))
        self._angle(data, index, mark, pin, shininess, plane is curves.FACING_VIEWER)
        self._lobe(data, plane, index, mark, pin)

    # ---- att_i(d) ----

    def _attenuation(self, scene: Scene, light: Light, i: int, mark: curves.Marked | None, pin: str) -> None:
        title(f"att_{i}(d)   " + _("attenuation, eq. 2.4"), "light.constant_attenuation")
        marked = mark.attenuation if mark is not None else None
        d_max = curves.distance_range(marked[0] if marked is not None else None)
        k = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
        data: AttenuationPlot = self._cached("att", (light.is_directional, k, d_max),
                                             lambda: attenuation_plot(light, d_max))
        y_max = max(data.y_max, marked[1] * 1.15) if marked is not None else data.y_max
        size = imgui.ImVec2(-1, hello_imgui.em_size(PLOT_HEIGHT_EM + 2 * LEGEND_ROOM_EM))
        if implot.begin_plot("##attenuation", size, PLOT_FLAGS):
            implot.setup_axes(axis_label("d = ‖VP_pli‖ " + _("(distance to the light)"), "d = ‖VP_pli‖"), f"att_{i}")
            implot.setup_axes_limits(0.0, d_max, 0.0, y_max, imgui.Cond_.always)
            implot.setup_legend(implot.Location_.north, LEGEND_ABOVE)
            implot.plot_line("min(att_i, 1), " + _("textbook") + "###textbook", *data.textbook_dashes,
                             spec=line_spec(ink("grey"), dash=True))
            implot.plot_line("att_i, GL###att", data.curve.distance, data.curve.att,
                             spec=line_spec(ink("attenuation"), 2.5))
            if marked is not None:
                mark_point(*marked, ink("attenuation"), _("{pin}: {symbol} = {value} at d = {distance}").format(
                    pin=pin, symbol=f"att_{i}", value=f"{marked[1]:.4g}", distance=f"{marked[0]:.3g}"),
                           left=marked[0] > 0.5 * d_max)
            implot.end_plot()
        if light.is_directional:
            caption(_("Directional light (w = 0): att_i = 1 at every distance (eq. 2.4); k does not matter."))
        else:
            caption(f"att_i = 1/(k_0i + k_1i·d + k_2i·d²), k = ({k[0]:g}, {k[1]:g}, {k[2]:g}). "
                    + _("GL does not clamp it: it exceeds 1 where the denominator is below 1; dashed, the textbook "
                        "min(att_i, 1)."))
        if not scene.terms.attenuation:
            caption(_("The attenuation switch is off: the equation uses att_i = 1 now."))

    # ---- spot_i(angle) ----

    def _spot(self, scene: Scene, light: Light, i: int, mark: curves.Marked | None, pin: str) -> None:
        title(_("{symbol}(angle)   spot factor, eq. 2.5").format(symbol=f"spot_{i}"), "light.spot_cutoff")
        marked = mark.spot if mark is not None else None

        def make() -> curves.SpotCurve:
            (eye_light,) = [e for e in eye_space_lights(scene) if e.index == i]
            return curves.spot_curve(eye_light)

        curve: curves.SpotCurve = self._cached("spot", (light.spot_cutoff, light.spot_exponent), make)
        wide = not light.is_spot or (marked is not None and marked[0] > SPOT_CUTOFF_MAX_CONE)
        self.dragging_cutoff = False
        if implot.begin_plot("##spot", imgui.ImVec2(-1, hello_imgui.em_size(PLOT_HEIGHT_EM)), PLOT_FLAGS):
            implot.setup_axes(axis_label(_("angle between ŝ_dli and the ray from the light to V (degrees)"),
                                         _("angle of ŝ_dli to the ray to V (°)"), _("angle (°)")), f"spot_{i}")
            implot.setup_axes_limits(0.0, 180.0 if wide else SPOT_CUTOFF_MAX_CONE, 0.0, 1.15, imgui.Cond_.always)
            implot.setup_legend(implot.Location_.north_east)
            implot.plot_line(f"spot_i, s_rli = {light.spot_exponent:g}###spot", curve.angle_deg, curve.spot,
                             spec=line_spec(ink("spot"), 2.5))
            if light.is_spot:
                thickness = 0.2 * hello_imgui.em_size()
                changed, cutoff, _c, _h, held = implot.drag_line_x(0, light.spot_cutoff, ink("cutoff"), thickness,
                                                                    out_held=False)
                if changed:
                    light.spot_cutoff = round(min(max(cutoff, 0.0), SPOT_CUTOFF_MAX_CONE), CUTOFF_DECIMALS)
                implot.tag_x(light.spot_cutoff, ink("cutoff"), f"c_rli {light.spot_cutoff:g}°")
                at = implot.plot_to_pixels(light.spot_cutoff, 0.5)
                self.cutoff_line = (at.x, at.y)
                self.dragging_cutoff = bool(held)
            if marked is not None:
                mark_point(*marked, ink("spot"), _("{pin}: {symbol} = {value} at {angle}°").format(
                    pin=pin, symbol=f"spot_{i}", value=f"{marked[1]:.4g}", angle=f"{marked[0]:.1f}"),
                           left=marked[0] > 0.6 * (180.0 if wide else SPOT_CUTOFF_MAX_CONE))
            implot.end_plot()
        if light.is_spot:
            caption(_("(cos angle)^s_rli inside the cone, 0 outside: the cutoff c_rli = {cutoff}° is the red line: "
                      "drag it to set c_rli (0–90°); Ctrl+Z undoes a drag.").format(cutoff=f"{light.spot_cutoff:g}"))
        else:
            caption(_("c_rli = 180: not a spot light, spot_i = 1 at every angle (eq. 2.5). Untick \"c_rli = 180\" "
                      "in the Lighting view to give it a cone."))
        if not scene.terms.spot:
            caption(_("The spot switch is off: the equation uses spot_i = 1 now."))

    # ---- n⊙VP_pli and f_i·(n⊙ĥ_i)^s_rm over θ ----

    def _angle(self, data: AnglePlot, i: int, mark: curves.Marked | None, pin: str, shininess: float,
               facing: bool) -> None:
        title(_("n⊙VP_pli and f_i·(n⊙ĥ_i)^s_rm over θ   eqs. 2.2, 2.3"), "material.shininess")
        size = imgui.ImVec2(-1, hello_imgui.em_size(PLOT_HEIGHT_EM + 4 * LEGEND_ROOM_EM))
        if implot.begin_plot("##angle", size, PLOT_FLAGS):
            implot.setup_axes(axis_label(_("θ = angle from n to {symbol} (degrees)").format(symbol=f"VP_pl{i}"),
                                         "θ (°)"), _("factor"))
            implot.setup_axes_limits(0.0, 180.0, 0.0, 1.15, imgui.Cond_.always)
            implot.setup_legend(implot.Location_.north, LEGEND_ABOVE)
            implot.plot_line(_("if f_i tested n·ĥ_i (wrong)") + "###misread", *data.misread_dashes,
                             spec=line_spec(ink("grey"), dash=True))
            implot.plot_line("n⊙VP_pli, " + _("diffuse") + "###diffuse", data.theta, data.n_odot_vp,
                             spec=line_spec(ink("diffuse"), 2.5))
            implot.plot_line(f"f_i·(n⊙ĥ_i)^s_rm, s_rm = {shininess:g}###specular", data.theta, data.specular,
                             spec=line_spec(ink("specular"), 2.5))
            implot.plot_inf_lines(_("θ > 90°: light behind the surface, f_i = 0") + "###behind",
                                  np.array([curves.F_CUT_DEG]),
                                  spec=line_spec(ink("cutoff"), 1.5))
            if mark is not None:  # the diffuse value up and left, the specular one right: apart where they meet
                # each labelled with the curve it is on: past θ = 90° the specular curve is 0 by f_i, not (n⊙ĥ_i)^s_rm
                mark_point(*mark.diffuse, ink("diffuse"), f"n⊙VP_pl{i} = {mark.diffuse[1]:.3g}", left=True)
                mark_point(*mark.specular, ink("specular"), f"f_{i}·(n⊙ĥ_{i})^s_rm = {mark.specular[1]:.3g}",
                           below=mark.specular[1] > 0.3)
            implot.end_plot()
        if facing:
            caption(_("No pin: the surface faces the viewer (n = VP_e = (0, 0, 1)) and the light is swept in a plane "
                      "through n. The factors alone, before att_i·spot_i and the colours."))
        else:
            caption(_("The light swept in the plane of n and {symbol} at {pin}, the viewer fixed at its VP_e (so the "
                      "curves pass through the pin). The factors alone, before att_i·spot_i and the colours.").format(
                symbol=f"VP_pl{i}", pin=pin))
        caption(_("Past θ = 90° the light is behind the surface: f_i = 0 (eq. 2.2) removes the highlight although "
                  "n·ĥ_i may still be > 0 (dashed: what a test on n·ĥ_i would keep)."))

    # ---- the polar lobes ----

    def _lobe(self, data: AnglePlot, plane: curves.SweepPlane, i: int, mark: curves.Marked | None, pin: str) -> None:
        title(_("polar lobes: the same factors around n"), "material.shininess")
        width = imgui.get_content_region_avail().x
        legend = hello_imgui.em_size(2 * LEGEND_ROOM_EM)
        size = imgui.ImVec2(-1, max(width * LOBE_ASPECT, hello_imgui.em_size(8)) + legend)
        if implot.begin_plot("##lobes", size, PLOT_FLAGS | implot.Flags_.equal):
            implot.setup_axes(_("along t (in the surface)"), _("along n"))
            implot.setup_axes_limits(-1.25, 1.25, -0.25, 1.25, imgui.Cond_.always)
            implot.setup_legend(implot.Location_.north, LEGEND_ABOVE)
            implot.plot_line("##surface", np.array([-1.25, 1.25]), np.array([0.0, 0.0]),
                             spec=line_spec(ink("grey"), 1.5, legend=False))
            implot.plot_line("n⊙VP_pli", *data.diffuse_lobe, spec=line_spec(ink("diffuse"), 2.5))
            implot.plot_line("f_i·(n⊙ĥ_i)^s_rm", *data.specular_lobe, spec=line_spec(ink("specular"), 2.5))
            ray("n", (0.0, 1.0), imgui.get_style_color_vec4(imgui.Col_.text))
            ray("VP_e", plane.in_plane(plane.toward_eye), ink("eye"), label_aside=True)
            if mark is not None:
                theta = np.radians(mark.diffuse[0])
                ray(f"VP_pl{i}", (float(np.sin(theta)), float(np.cos(theta))), ink("cutoff"))
                mark_point(*mark.diffuse_lobe, ink("diffuse"), f"{mark.diffuse[1]:.3g}", left=True)
                mark_point(*mark.specular_lobe, ink("specular"), f"{mark.specular[1]:.3g}")
            implot.end_plot()
        eye_note = "" if abs(float(plane.toward_eye @ np.cross(plane.normal, plane.tangent))) < 1e-6 else \
            " " + _("(VP_e leaves the plane: drawn projected onto it)")
        caption(_("Each curve's distance from the point is the factor for a light in that direction; n points up, "
                  "the surface is the grey line. Below it f_i = 0 and n⊙VP_pli = 0.") + eye_note)


def title(text: str, help_key: str) -> None:
    imgui.spacing()
    imgui.separator()
    wrapped(text)
    help_marker(help_key)


def caption(text: str) -> None:
    wrapped(text)


def ray(label: str, direction: tuple[float, float], colour: imgui.ImVec4, label_aside: bool = False) -> None:
    """A labelled ray from the point, 1.15 long, in the polar view; its label past its end, or `label_aside`
    (right of its middle, clear of n's label when the two rays meet)."""
    em = hello_imgui.em_size()
    x, y = 1.15 * direction[0], 1.15 * direction[1]
    implot.plot_line(f"##{label}", np.array([0.0, x]), np.array([0.0, y]), spec=line_spec(colour, 1.5, legend=False))
    implot.push_style_color(implot.Col_.inlay_text, colour)
    if label_aside:
        implot.plot_text(label, 0.6 * x, 0.6 * y, imgui.ImVec2(1.6 * em, 0))
    else:
        implot.plot_text(label, x, y, imgui.ImVec2(0, -0.6 * em))
    implot.pop_style_color()
