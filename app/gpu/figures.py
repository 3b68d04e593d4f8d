"""The side-by-side views of issue 11, drawn with a Renderer: the terms as images, the clamp overlay, the per-vertex
| per-fragment split, A/B, the student's rule and textbook Phong. Each is an image (or a few) of a size, for the
app's views to show and for `lighting-lab render --view` to write; the *_figure functions lay them out with labels.

Every picture is drawn by the GPU from the same shaders as the 3D view (app/gpu/programs.py variants: the
figures' Equation and the unclamped sum are #defines like the rest). Numbers and masks come back as numpy.
Draw again only when (scene, lens, size, options) change: each call renders, which on llvmpipe takes tens of ms.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from app.core import figure_images as fig
from app.core.camera import fitted_size
from app.core.equations import GL_ADDITIONS, MAPPING, STUDENT_RULE, TEXTBOOK, PhongOptions, phong_equation, phong_scene
from app.core.figure_images import RGB8, FloatImage, Panel
from app.core.i18n import _
from app.core.model import Scene, Shading
from app.core.scene_diff import Difference, scene_differences
from app.core.state import FIGURE, Lens
from app.core.views_state import (
    DEFAULT_DECOMPOSITION,
    DEFAULT_SPLIT,
    SIDE_NAMES,
    CompareOptions,
    DecompositionOptions,
    SplitOptions,
)
from app.gpu.renderer import Renderer, RenderTarget

ADDITIVE = ("emission", "global_ambient", "ambient", "diffuse", "specular")
# The decomposition's terms, in the equation's order: (term switch, symbol as written).
TERM_SYMBOLS = {"emission": "e_cm", "global_ambient": "a_cm*a_cs", "ambient": "Σ att_i·spot_i·a_cm*a_cli",
                "diffuse": "Σ att_i·spot_i·(n⊙VP_pli) d_cm*d_cli",
                "specular": "Σ att_i·spot_i·f_i (n⊙ĥ_i)^s_rm s_cm*s_cli"}
PER_LIGHT = ("ambient", "diffuse", "specular")
SECONDARY = "specular"  # the term GL_SEPARATE_SPECULAR_COLOR puts in c_sec; the others make c_pri (GL 2.1 §2.14.6)


@dataclass(frozen=True)
class Term:
    """One part of the decomposition: its unclamped colour (H, W, 3) float32 and what it is."""

    name: str  # a term switch's name: emission, global_ambient, ambient, diffuse, specular
    light: int | None  # i of GL_LIGHTi for a per-light part, None for the sum over the lights (or no light)
    color: FloatImage  # (H, W, 3), top row first; 0 where the object is not drawn or the term is off
    on: bool  # the scene's switch for the term: a switched-off term is 0 and shown empty with its label

    @property
    def secondary(self) -> bool:
        """Is it part of c_sec with GL_SEPARATE_SPECULAR_COLOR (the specular term), not of c_pri?"""
        return self.name == SECONDARY

    @property
    def symbol(self) -> str:
        symbol = TERM_SYMBOLS[self.name]
        if self.light is not None:
            symbol = symbol.replace("Σ ", "").replace("_i", f"_{self.light}").replace("_pli", f"_pl{self.light}")
            symbol = symbol.replace("ĥ_i", f"ĥ_{self.light}").replace("a_cli", f"a_cl{self.light}")
            symbol = symbol.replace("d_cli", f"d_cl{self.light}").replace("s_cli", f"s_cl{self.light}")
        return symbol


@dataclass(frozen=True)
class SeparateSums:
    """GL_SEPARATE_SPECULAR_COLOR's two sums (GL 2.1 §2.14.6), each before and after its own clamp: c_pri of
    e_cm, a_cm*a_cs and the ambient and diffuse terms, c_sec of the specular terms. The colour sum (§3.9) then adds
    the two clamped colours and clamps again. Images (H, W, 3) float32, top row first, 0 off the object."""

    primary: FloatImage  # c_pri before the clamp (per vertex: the vertices' sums interpolated)
    secondary: FloatImage  # c_sec before the clamp
    primary_clamped: FloatImage  # clamp(c_pri) as GL has it: per vertex clamped at each vertex, then interpolated
    secondary_clamped: FloatImage  # clamp(c_sec), the same way

    def colour_sum(self) -> FloatImage:
        """clamp(clamp(c_pri) + clamp(c_sec)) (GL 2.1 §3.9): the picture GL draws, before its 8-bit rounding."""
        result: FloatImage = np.clip(self.primary_clamped + self.secondary_clamped, 0.0, 1.0)
        return result


@dataclass(frozen=True)
class Decomposition:
    """The equation's parts as images, the sum before the clamp, and the picture GL draws."""

    terms: list[Term]  # in the equation's order; per light (light 0's three, light 1's …) when asked
    total: FloatImage  # (H, W, 3) the sum before the clamp, as the shaders add it: Σ terms (float rounding)
    covered: np.ndarray  # (H, W) bool, where the object is drawn
    final: RGB8  # the normal render (clamped per vertex or per fragment, 8-bit)
    background: tuple[float, ...]
    shading: Shading  # as drawn: the lens's, else the scene's
    separate: SeparateSums | None = None  # with GL_SEPARATE_SPECULAR_COLOR: c_pri and c_sec, clamped apart


@dataclass(frozen=True)
class ClampOverlay:
    image: RGB8  # the normal render with the clamped pixels hatched
    above: np.ndarray  # (H, W) bool: some channel of c_pri + c_sec above 1 before the clamp
    below: np.ndarray  # (H, W) bool: some channel below 0
    share: float  # clamped pixels / pixels the object covers (0 when it covers none)


@dataclass(frozen=True)
class Comparison:
    """Two pictures of one size and their difference."""

    a: RGB8
    b: RGB8
    difference: RGB8
    largest: int  # the largest channel difference, 8-bit steps


class Figures:
    """Draws the views with `renderer` (which it does not own); keeps one target per (size, format) for redraws.
    Call release() when done.

        figures.image(scene, size, lens) -> (H, W, 3) uint8
        figures.sum_image(scene, size, lens) -> (H, W, 4) float32   # c_pri + c_sec unclamped, alpha = covered
        figures.clamped_image(scene, size, lens) -> (H, W, 3) float32   # the picture before its 8-bit rounding
        figures.decomposition(scene, size, lens, DecompositionOptions) -> Decomposition(terms, total, covered,
            final, separate)   # separate: SeparateSums (c_pri, c_sec, their clamps) with GL_SEPARATE_SPECULAR_COLOR
        figures.clamp_overlay(scene, size, lens) -> ClampOverlay(image, above, below, share)
        figures.split(scene, size, lens, SplitOptions) -> (picture, Comparison(a, b, difference, largest))
        figures.student_rule(scene, size, lens) -> Comparison      # a: GL, b: the wrong rule
        figures.phong(scene, size, lens, PhongOptions) -> Comparison  # a: GL, b: textbook with the kept additions
        figures.compare(a_scene, b_scene, size, lens) -> (Comparison, list[Difference])

    The results are numpy arrays; to show one with `imgui.image`, upload it to a texture, or draw
    `renderer.render(scene, target.framebuffer, lens)` with the figure's lens directly.
    `Renderer.render(..., clear=RGBA)` clears to any colour (the float targets clear to alpha 0: alpha marks
    the object)."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self._targets: dict[tuple[tuple[int, int], str], RenderTarget] = {}

    def _target(self, size: tuple[int, int], dtype: str) -> RenderTarget:
        for (held_size, held_dtype), target in list(self._targets.items()):
            if held_dtype == dtype and held_size != size:  # one size per format: the view was resized
                target.release()
                del self._targets[held_size, held_dtype]
        if (size, dtype) not in self._targets:
            self._targets[size, dtype] = RenderTarget(self.renderer.ctx, size, dtype=dtype)
        return self._targets[size, dtype]

    # ---- images ----

    def image(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE) -> RGB8:
        """The scene as `lens` shows it: (H, W, 3) uint8, the clamped colour in 8 bits, as the 3D view. A scene with
        a viewport of another shape is drawn at its aspect ratio, centred, the background around it (as
        offscreen.render_image and the 3D view draw it)."""
        fitted = fitted_size(size, scene.camera.viewport)
        target = self._target(fitted, "f1")
        self.renderer.render(scene, target.framebuffer, lens)
        return fig.framed(target.read_rgb(), size, fig.quantize(np.asarray(scene.view.background[:3])))

    def sum_image(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE) -> FloatImage:
        """The sum before the clamp (c_pri + c_sec, neither clamped) into a float target: (H, W, 4) float32,
        alpha 1 where an object is drawn and 0 elsewhere (also round a viewport's picture, as `image` frames it).
        Per vertex (and flat) it is the vertices' sums interpolated (or the provoking vertex's): GL clamps at each
        vertex before interpolating (GL 2.1 §2.14.6)."""
        return self._float_image(scene, size, dataclasses.replace(lens, unclamped=True))

    def clamped_image(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE) -> FloatImage:
        """The picture GL draws before its 8-bit rounding, read from a float target: (H, W, 3) float32 in [0, 1],
        0 off the objects. Per vertex GL clamps at each vertex and interpolates the clamped colours (§2.14.6)."""
        return self._float_image(scene, size, dataclasses.replace(lens, unclamped=False))[..., :3].copy()

    def _float_image(self, scene: Scene, size: tuple[int, int], lens: Lens) -> FloatImage:
        """The scene drawn into a float target cleared to 0 (alpha 0 off the objects): (H, W, 4) float32, framed
        as `image` frames it."""
        width, height = fitted = fitted_size(size, scene.camera.viewport)
        target = self._target(fitted, "f4")
        self.renderer.render(scene, target.framebuffer, lens, clear=(0.0, 0.0, 0.0, 0.0))
        data = np.frombuffer(target.framebuffer.read(components=4, dtype="f4"), dtype=np.float32)
        return fig.framed(data.reshape(height, width, 4)[::-1].copy(), size, (0.0, 0.0, 0.0, 0.0))

    # ---- the views ----

    def decomposition(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE,
                      options: DecompositionOptions = DEFAULT_DECOMPOSITION) -> Decomposition:
        """Each term of the equation drawn alone (the other additive terms off, att_i and spot_i as the scene has
        them), unclamped; their sum; and the picture GL draws. With GL_SEPARATE_SPECULAR_COLOR also c_pri and c_sec
        apart, each before and after its clamp (`separate`)."""
        whole = self.sum_image(scene, size, lens)
        covered = whole[..., 3] > 0.5
        terms = []
        for name in ADDITIVE:
            on = bool(getattr(scene.terms, name))
            lights: list[int | None] = [None]
            if options.per_light and name in PER_LIGHT:
                lights = [index for index, light in enumerate(scene.lights) if light.enabled]
            for light in lights:
                color = np.zeros_like(whole[..., :3])
                if on:
                    color = self.sum_image(_solo(scene, name, light), size, lens)[..., :3]
                terms.append(Term(name, light, color, on))
        final = self.image(scene, size, lens)
        separate = None
        if scene.light_model.color_control == "separate_specular_color":
            primary, secondary = _without(scene, SECONDARY), _solo(scene, SECONDARY, None)
            zero = np.zeros_like(whole[..., :3])
            specular_on = bool(scene.terms.specular)
            separate = SeparateSums(
                self.sum_image(primary, size, lens)[..., :3],
                self.sum_image(secondary, size, lens)[..., :3] if specular_on else zero,
                self.clamped_image(primary, size, lens),
                self.clamped_image(secondary, size, lens) if specular_on else zero)
        return Decomposition(terms, whole[..., :3], covered, final, tuple(scene.view.background),
                             lens.shading or scene.view.shading, separate)

    def clamp_overlay(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE) -> ClampOverlay:
        """The pixels where some channel of c_pri + c_sec leaves [0, 1] before the clamp, hatched over the picture,
        and their share of the object's pixels."""
        total = self.sum_image(scene, size, lens)
        covered = total[..., 3] > 0.5
        above = covered & (total[..., :3] > 1.0).any(axis=2)
        below = covered & (total[..., :3] < 0.0).any(axis=2)
        share = float((above | below).sum() / covered.sum()) if covered.any() else 0.0
        return ClampOverlay(fig.hatch(self.image(scene, size, lens), above, below), above, below, share)

    def split(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE,
              options: SplitOptions = DEFAULT_SPLIT) -> tuple[RGB8, Comparison]:
        """One picture, `options.left` shading left of the divider and `options.right` right of it (the same
        camera), and the two whole pictures with their difference."""
        left = self.image(scene, size, dataclasses.replace(lens, shading=options.left))
        right = self.image(scene, size, dataclasses.replace(lens, shading=options.right))
        return fig.wipe(left, right, options.position), _compared(left, right)

    def student_rule(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE) -> Comparison:
        """a: GL's picture (f_i keyed on n⊙VP_pli, eq. 2.2); b: the student's rule (f_i keyed on n⊙ĥ_i)."""
        gl = self.image(scene, size, lens)
        return _compared(gl, self.image(scene, size, dataclasses.replace(lens, equation=STUDENT_RULE)))

    def phong(self, scene: Scene, size: tuple[int, int], lens: Lens = FIGURE,
              options: PhongOptions = TEXTBOOK) -> Comparison:
        """a: GL's picture; b: the textbook formula with the additions `options` keeps (app/core/equations.py)."""
        gl = self.image(scene, size, lens)
        textbook = self.image(phong_scene(scene, options), size,
                              dataclasses.replace(lens, equation=phong_equation(options)))
        return _compared(gl, textbook)

    def compare(self, a: Scene, b: Scene, size: tuple[int, int], lens: Lens = FIGURE
                ) -> tuple[Comparison, list[Difference]]:
        """A and B (each with its own camera), their difference, and the parameters that differ."""
        return _compared(self.image(a, size, lens), self.image(b, size, lens)), scene_differences(a, b)

    def release(self) -> None:
        for target in self._targets.values():
            target.release()
        self._targets.clear()

    def __enter__(self) -> Figures:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def _solo(scene: Scene, name: str, light: int | None) -> Scene:
    """A copy of `scene` with only the additive term `name` on (and only light `light` enabled, if given)."""
    copy = scene.copy()
    for other in ADDITIVE:
        setattr(copy.terms, other, other == name)
    if light is not None:
        for index, each in enumerate(copy.lights):
            each.enabled = each.enabled and index == light
    return copy


def _without(scene: Scene, name: str) -> Scene:
    """A copy of `scene` with the additive term `name` off, the others as the scene has them."""
    copy = scene.copy()
    setattr(copy.terms, name, False)
    return copy


def _compared(a: RGB8, b: RGB8) -> Comparison:
    picture, largest = fig.difference(a, b)
    return Comparison(a, b, picture, largest)


# ---- figures: the views laid out with labels (every word through _) ----

def decomposition_figure(result: Decomposition) -> RGB8:
    """The equation as pictures: each term + … = the sum before the clamp, then the clamped picture. With
    GL_SEPARATE_SPECULAR_COLOR three rows: c_pri's terms = c_pri → clamp(c_pri); the specular terms = c_sec →
    clamp(c_sec); clamp(c_pri) + clamp(c_sec) → the picture (GL 2.1 §2.14.6, §3.9). A term with a negative
    channel is drawn on the diverging map (the RGB mean) with its legend."""
    terms = [_term_panel(term, result) for term in result.terms]
    final = Panel(result.final, _("clamp"), _("the picture GL draws (GL 2.1 §2.14.6, §3.9)"))
    if result.separate is None:
        total = _sum_panel(result.total, "c_pri + c_sec", result)
        return fig.row([*terms, total, final], ["+"] * (len(terms) - 1) + ["=", "→"])
    sums, clamped = result.separate, clamp_words(result.shading)
    rows = []
    for symbol, parts, before, after in (
            ("c_pri", [panel for panel, term in zip(terms, result.terms, strict=True) if not term.secondary],
             sums.primary, sums.primary_clamped),
            ("c_sec", [panel for panel, term in zip(terms, result.terms, strict=True) if term.secondary],
             sums.secondary, sums.secondary_clamped)):
        after_panel = Panel(_clamped_picture(after, result), f"clamp({symbol})", clamped)
        panels = [*parts, _sum_panel(before, symbol, result), after_panel]
        operators = [*["+"] * (len(parts) - 1), "="] if parts else []
        rows.append(fig.row(panels, [*operators, "→"]))
    rows.append(fig.row([Panel(_clamped_picture(sums.primary_clamped, result), "clamp(c_pri)", clamped),
                         Panel(_clamped_picture(sums.secondary_clamped, result), "clamp(c_sec)", clamped), final],
                        ["+", "→"]))
    return fig.stack(rows)


def clamp_words(shading: Shading) -> str:
    """How GL clamps c_pri or c_sec in `shading`, as a picture's caption: at the fragment, at each vertex and then
    interpolated, or at each vertex (GL 2.1 §2.14.6)."""
    if shading == "per_fragment":
        return _("clamped to [0, 1]")
    if shading == "per_vertex":
        return _("clamped at each vertex, then interpolated")
    return _("clamped at each vertex")


def _term_panel(term: Term, result: Decomposition) -> Panel:
    shown = fig.show_term(term.color, result.covered, result.background)
    caption = _("switched off") if not term.on else ""
    return Panel(shown.image, term.symbol, caption, _signed_legend(shown, term.color.shape[1]))


def _clamped_picture(image: FloatImage, result: Decomposition) -> RGB8:
    """A clamped colour (in [0, 1]) as 8 bits, the background where the object is not drawn."""
    return fig.show_term(image, result.covered, result.background).image


def _sum_panel(image: FloatImage, symbol: str, result: Decomposition) -> Panel:
    """A sum before the clamp (c_pri + c_sec, c_pri or c_sec)."""
    shown = fig.show_term(image, result.covered, result.background)
    return Panel(shown.image, symbol, sum_caption(shown), _signed_legend(shown, image.shape[1]))


def sum_caption(shown: fig.ShownTerm) -> str:
    """The caption of a sum before the clamp, as show_term drew it."""
    return _("before the clamp") + (" · " + _("values above 1 shown as 1") if shown.over_one else "")


def _signed_legend(shown: fig.ShownTerm, width: int) -> RGB8 | None:
    if not shown.signed:
        return None
    return fig.legend_bar(width, shown.scale, _("negative: mean of R, G, B"))


def beside_figure(comparison: Comparison, a_symbol: str, a_caption: str, b_symbol: str, b_caption: str,
                  notes: list[tuple[str, bool]] | None = None) -> RGB8:
    """A | B | difference, labelled, with lines of notes (text, is_symbols) under them."""
    width = comparison.a.shape[1]
    panels = [Panel(comparison.a, a_symbol, a_caption), Panel(comparison.b, b_symbol, b_caption),
              Panel(comparison.difference, "|A − B|", "", fig.difference_legend(comparison.largest, width))]
    parts = [fig.row(panels)]
    if notes:
        parts.append(fig.text_image(notes, parts[0].shape[1], 15))
    return fig.stack(parts)


def student_rule_figure(comparison: Comparison) -> RGB8:
    return beside_figure(
        comparison, "f_i = 1 ⇔ n⊙VP_pli ≠ 0", _("GL's rule (GL 2.1 eq. 2.2)"),
        "f_i = 1 ⇔ n⊙ĥ_i ≠ 0", _("WRONG: the student's rule"),
        [(_("The wrong rule lights a highlight where the light is behind the surface (n·VP_pli ≤ 0) "
            "but n·ĥ_i > 0."), False)])


def phong_figure(comparison: Comparison, options: PhongOptions) -> RGB8:
    vector = "(N∘H_i)^n" if options.specular_vector == "half" else "(R_i∘V)^n"
    attenuation = "min(1, f_att)" if options.clamp_attenuation else "f_att"
    formula = f"I_λ = I_aλ·k_aλ + Σ {attenuation}(d_i)·I_lλ·{{k_dλ (N∘L_i) + k_sλ {vector}}}"
    notes: list[tuple[str, bool]] = [(formula, True), (_("Mapping:"), False)]
    notes.append(("   ".join(f"{row.textbook} ↔ {row.gl}" for row in MAPPING), True))
    kept = [addition.symbol for addition in GL_ADDITIONS if addition.key in options.additions]
    left_out = [addition.symbol for addition in GL_ADDITIONS if addition.key not in options.additions]
    notes.append((_("GL's additions kept:") + " " + (", ".join(kept) or "—"), False))
    notes.append((_("GL's additions left out:") + " " + (", ".join(left_out) or "—"), False))
    return beside_figure(comparison, "c", _("GL 2.1 §2.14.1"), "I_λ", _("the textbook formula"), notes)


def split_figure(picture: RGB8, comparison: Comparison, options: SplitOptions) -> RGB8:
    panels = [Panel(fig.with_divider(picture, options.position), f"{options.left} | {options.right}",
                    _("left: {left}; right: {right}").format(left=_(SIDE_NAMES[options.left]),
                                                              right=_(SIDE_NAMES[options.right]))),
              Panel(comparison.difference, "|A − B|", "",
                    fig.difference_legend(comparison.largest, comparison.a.shape[1]))]
    return fig.row(panels)


def clamp_figure(picture: RGB8, overlay: ClampOverlay) -> RGB8:
    """The picture GL draws beside the clamp overlay, with the share of clamped pixels."""
    share = _("{percent:.1f}% of the object's pixels are clamped").format(percent=100.0 * overlay.share)
    panels = [Panel(picture, "c = clamp(c_pri + c_sec)", _("the picture GL draws")),
              Panel(overlay.image, "c_pri + c_sec ∉ [0, 1]", share)]
    notes = [(_("magenta stripes: a channel above 1 before the clamp; cyan: below 0 (GL 2.1 §2.14.6, §3.9)"), False)]
    top = fig.row(panels)
    return fig.stack([top, fig.text_image(notes, top.shape[1], 15)])


def compare_figure(comparison: Comparison, differences: list[Difference], options: CompareOptions) -> RGB8:
    if options.mode == "wipe":
        first = [Panel(fig.with_divider(fig.wipe(comparison.a, comparison.b, options.wipe), options.wipe),
                       "A | B", _("A left of the divider, B right of it"))]
    else:
        first = [Panel(comparison.a, "A", ""), Panel(comparison.b, "B", "")]
    width = comparison.a.shape[1]
    panels = [*first, Panel(comparison.difference, "|A − B|", "", fig.difference_legend(comparison.largest, width))]
    top = fig.row(panels)
    lines: list[tuple[str, bool]] = [(_("Parameters that differ:"), False)]
    lines += [(difference.text(), True) for difference in differences] or [(_("none"), False)]
    return fig.stack([top, fig.text_image(lines, top.shape[1], 15)])


__all__ = ["ClampOverlay", "Comparison", "Decomposition", "Figures", "SeparateSums", "Term", "beside_figure",
           "clamp_figure", "clamp_words", "compare_figure", "decomposition_figure", "phong_figure", "split_figure",
           "student_rule_figure", "sum_caption"]
