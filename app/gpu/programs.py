"""The lighting programs: one GLSL source, specialised by #defines into variants compiled on first use and cached.

A variant fixes what a lesson toggles (shaders/lighting.glsl, "what a program variant fixes"); the
uniform-driven programs, compiled from the same source without the defines, are the fallback.
"""

from __future__ import annotations

import os
import time
from collections import OrderedDict
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import moderngl

from app.core.lighting import GL_EQUATION, Equation, tracked_face
from app.core.model import COLOR_MATERIAL_MODES, NORMAL_RULES, SHADINGS, SPOT_CUTOFF_NONE, TERM_NAMES, Scene, Shading
from app.core.resources import shader_source
from app.core.state import FactorView, Lens
from app.core.term_switches import ADDITIVE_TERMS

#: Set (to anything but "" or "0") to draw with the uniform-driven programs only, never a variant.
UNIFORM_SHADERS = "LIGHTING_LAB_UNIFORM_SHADERS"
FACTOR_VIEWS: dict[FactorView | None, int] = {None: 0, "attenuation": 1, "spot": 2}  # lighting.glsl's factor_view
F_KEYS = {"n_dot_vp": 0, "n_dot_h": 1, "none": 2}  # lighting.glsl's f_key
SPECULAR_VECTORS = {"half": 0, "reflection": 1}  # lighting.glsl's specular_vector
NORMAL_RULE_CODES = {rule: code for code, rule in enumerate(NORMAL_RULES)}  # lighting.glsl's normal_rule
COLOR_MATERIAL_CODES = {mode: code for code, mode in enumerate(COLOR_MATERIAL_MODES)}  # color_material_mode
MAX_CACHED_VARIANTS = 96  # random edits (app/soak.py) must not fill the GPU with programs
# The #defines a shading adds to its shaders' source, in a variant and in the uniform-driven fallback alike:
# flat is the per-vertex pair with flat vertex colours (shaders/lighting.glsl, FLAT_SHADING).
SHADING_DEFINES: dict[str, dict[str, str]] = {"flat": {"FLAT_SHADING": ""}}
# Why compiled variants are not kept on disk by this module (bench prints it): say so rather than fake it.
PROGRAM_BINARY_NOTE = (
    "variants are not stored with glProgramBinary: moderngl 5.13 exposes neither glGetProgramBinary nor "
    "glProgramBinary and cannot wrap a program object it did not link itself, so a binary could not be "
    "turned back into a moderngl.Program; Mesa's own on-disk shader cache (~/.cache/mesa_shader_cache, "
    "on unless MESA_SHADER_CACHE_DISABLE is set) keeps the compiled code of each variant between runs")


def uniform_shaders_forced() -> bool:
    """Whether LIGHTING_LAB_UNIFORM_SHADERS asks for the uniform-driven fallback."""
    return os.environ.get(UNIFORM_SHADERS, "") not in ("", "0")


def load_shader_source(path: Path) -> str:
    """GLSL source with its includes inlined (core/resources.shader_source)."""
    return shader_source(path)


def with_defines(source: str, defines: dict[str, str]) -> str:
    """`source` with `#define NAME value` lines right after its `#version` line, and `#line 2 0` after them
    so that compiler messages still give the file's own line numbers."""
    version, rest = source.split("\n", 1)
    lines = [f"#define {name} {value}".rstrip() for name, value in defines.items()]
    return "\n".join([version, *lines, "#line 2 0", rest])


@dataclass(frozen=True)
class Variant:
    """What one specialised lighting program fixes. Two scenes with equal variants draw with one program.

    Fields that cannot change the colour are normalised (for instance the spot bits when the spot term is
    off), so that fewer variants are compiled; tests/test_specialised.py checks every variant against the
    uniform-driven program, which reads all of it from uniforms.
    """

    shading: Shading
    light_count: int  # enabled lights, packed into lights[0 .. light_count-1] in index order
    positional: int  # bit i: lights[i] is at a point (w ≠ 0), else a direction
    spot: int  # bit i: lights[i] has a cone (c_rli ≠ 180)
    terms: tuple[bool, ...]  # the term switches, in TERM_NAMES order
    factor_view: int  # FACTOR_VIEWS' value: 0 the lit colour, 1 att_i, 2 spot_i
    local_viewer: bool  # v_bs
    two_side: bool  # t_bs
    separate_specular_color: bool  # c_es = SEPARATE_SPECULAR_COLOR
    equation: Equation = GL_EQUATION  # GL's equation, or a figure's variant of it (the student's rule, textbook Phong)
    unclamped: bool = False  # the sum before the clamp, for a float target (the decomposition, the clamp overlay)
    normal_rule: int = NORMAL_RULE_CODES["normalize"]  # NORMAL_RULE_CODES' value of transform.normals
    color_material_front: bool = False  # ColorMaterial tracks the material that lights front faces
    color_material_back: bool = False  # … the back material (two-sided only)
    color_material_mode: int = 0  # COLOR_MATERIAL_CODES' value; 0 where nothing is tracked

    def defines(self) -> dict[str, str]:
        """The #defines of this variant, named as shaders/lighting.glsl reads them."""
        glsl = {True: "true", False: "false"}
        slots = range(max(self.light_count, 1))  # GLSL has no empty arrays: one unread entry for no light
        defines = {**SHADING_DEFINES.get(self.shading, {}), "SPECIALISED": "", "LIGHT_COUNT": str(self.light_count),
                   "POSITIONAL_LIGHTS": ", ".join(glsl[bool(self.positional >> slot & 1)] for slot in slots),
                   "SPOT_LIGHTS": ", ".join(glsl[bool(self.spot >> slot & 1)] for slot in slots)}
        defines |= {f"TERM_{name.upper()}": glsl[on] for name, on in zip(TERM_NAMES, self.terms, strict=True)}
        defines |= {"FACTOR_VIEW": str(self.factor_view), "LOCAL_VIEWER": glsl[self.local_viewer],
                    "TWO_SIDE": glsl[self.two_side], "SEPARATE_SPECULAR_COLOR": glsl[self.separate_specular_color]}
        defines |= {"F_KEY": str(F_KEYS[self.equation.f_key]),
                    "SPECULAR_VECTOR": str(SPECULAR_VECTORS[self.equation.specular_vector]),
                    "CLAMP_ATTENUATION": glsl[self.equation.clamp_attenuation], "UNCLAMPED": glsl[self.unclamped]}
        defines |= {"NORMAL_RULE": str(self.normal_rule), "COLOR_MATERIAL_FRONT": glsl[self.color_material_front],
                    "COLOR_MATERIAL_BACK": glsl[self.color_material_back],
                    "COLOR_MATERIAL_MODE": str(self.color_material_mode)}
        return defines


def variant_for(scene: Scene, shading: Shading, factor_view: FactorView | None = None,
                equation: Equation = GL_EQUATION, unclamped: bool = False) -> Variant:
    """The variant that draws `scene` in `shading`, showing the lit colour or the factor `factor_view`, by GL's
    equation or a figure's `equation`, clamped or (`unclamped`) the sum before the clamp.

    The lights' slots are the enabled lights in order, as eye_space_lights gives them; a light's kind does not
    depend on the camera (the view matrix keeps w), so the variant is found without one.
    """
    terms = {name: bool(getattr(scene.terms, name)) for name in TERM_NAMES}
    model = scene.light_model
    local_viewer, two_side = model.local_viewer, model.two_side
    separate_specular_color = model.color_control == "separate_specular_color"
    shown = FACTOR_VIEWS[factor_view]
    if shown:  # the factor view shows Σ att_i·d_cli or Σ spot_i·d_cli: no material, no n, no other term
        terms |= {name: True for name in ("emission", "global_ambient", "ambient", "diffuse", "specular")}
        local_viewer = two_side = separate_specular_color = False
        equation, unclamped = GL_EQUATION, False
    if not terms["specular"]:  # VP_e, c_sec, f_i and the highlight's vector only serve the specular term
        local_viewer = separate_specular_color = False
        equation = Equation(clamp_attenuation=equation.clamp_attenuation)
    if unclamped:  # c_sec is not split off: the figure shows c_pri + c_sec before either clamp
        separate_specular_color = False
    lit_by_lights = shown or terms["ambient"] or terms["diffuse"] or terms["specular"]
    lights = [light for light in scene.lights if light.enabled] if lit_by_lights else []
    positional = sum(1 << slot for slot, light in enumerate(lights) if light.position[3] != 0.0)
    if not (terms["attenuation"] and positional):  # att_i = 1 everywhere: min(att_i, 1) changes nothing
        equation = Equation(equation.f_key, equation.specular_vector)
    spot = sum(1 << slot for slot, light in enumerate(lights) if light.is_spot) if terms["spot"] else 0
    tracks = (False, False) if shown else (tracked_face(scene, "front"), two_side and tracked_face(scene, "back"))
    mode = COLOR_MATERIAL_CODES[scene.color_material.mode] if any(tracks) else 0
    normal_rule = NORMAL_RULE_CODES["normalize" if shown else scene.transform.normals]  # the factor view reads no n
    return Variant(shading, len(lights), positional, spot, tuple(terms.values()), shown, local_viewer, two_side,
                   separate_specular_color, equation, unclamped, normal_rule, *tracks, mode)


def variants_to_warm(scene: Scene, lens: Lens) -> list[Variant]:
    """The variants that draw `scene` as `lens` shows it and one toggle away from it, nearest first, each once:
    the scene itself (each lit object's variant); in each other shading; each term switched; each additive term
    soloed; all terms on; each factor shown (or no longer shown); each light-model flag switched; then for each
    light: switched on or off, directional or positional, with a cone or without. The toggles are warmed for the
    first lit object: objects of other ColorMaterial or normal rules wait for their compile on the toggle."""
    shading: Shading = lens.shading or scene.view.shading
    lit = [scene.solo(index) for index, item in enumerate(scene.objects) if item.lighting]
    variants = [variant_for(solo, shading, lens.factor_view, equation=lens.equation, unclamped=lens.unclamped)
                for solo in lit]  # what draws the scene, every object's, first
    for solo in lit[:1]:
        variants += [variant_for(solo, other, lens.factor_view) for other in SHADINGS if other != shading]
        variants += [variant_for(toggled, shading, shown) for toggled, shown in _one_toggle_away(solo,
                                                                                               lens.factor_view)]
    return list(dict.fromkeys(variants))


def _one_toggle_away(scene: Scene, factor_view: FactorView | None) -> Iterator[tuple[Scene, FactorView | None]]:
    """Copies of `scene` with one switch changed, and the factor view they are shown with."""
    for name in TERM_NAMES:
        toggled = scene.copy()
        setattr(toggled.terms, name, not getattr(toggled.terms, name))
        yield toggled, factor_view
    for solo in (*ADDITIVE_TERMS, None):  # each solo, then all on: both show the lit colour (term_switches)
        toggled = scene.copy()
        for term in TERM_NAMES:
            if solo is None or term in ADDITIVE_TERMS:
                setattr(toggled.terms, term, solo is None or term == solo)
        yield toggled, None
    for shown in FACTOR_VIEWS:
        if shown is not None:  # show the factor, or stop showing it
            yield scene, None if factor_view == shown else shown
    for flag in ("local_viewer", "two_side", "color_control"):
        toggled = scene.copy()
        model = toggled.light_model
        if flag == "color_control":
            separate = model.color_control == "separate_specular_color"
            model.color_control = "single_color" if separate else "separate_specular_color"
        else:
            setattr(model, flag, not getattr(model, flag))
        yield toggled, factor_view
    for index in range(len(scene.lights)):
        for edit in ("enabled", "directional", "cone"):
            toggled = scene.copy()
            light = toggled.lights[index]
            if edit == "enabled":
                light.enabled = not light.enabled
            elif edit == "directional":
                xyz = light.position[:3] if any(light.position[:3]) else [0.0, 0.0, 1.0]
                light.position = [*xyz, 1.0 if light.is_directional else 0.0]
            else:
                light.spot_cutoff = SPOT_CUTOFF_NONE if light.is_spot else 45.0
            yield toggled, factor_view


class VariantCache:
    """Specialised lighting programs by Variant, compiled on first use; the least recently used beyond
    MAX_CACHED_VARIANTS are released (`on_release` is told first, to drop what uses the program)."""

    def __init__(self, ctx: moderngl.Context, on_release: Callable[[Variant], None]) -> None:
        self.ctx = ctx
        self._on_release = on_release
        self._programs: OrderedDict[Variant, moderngl.Program] = OrderedDict()  # least recently used first
        self._sources: dict[Shading, tuple[str, str]] = {}
        self.compiled = 0  # variants compiled since the cache was made, for the bench and tests
        self.compile_seconds = 0.0  # the time those compiles took (link only; the driver may JIT at first draw)

    def __len__(self) -> int:
        return len(self._programs)

    def __contains__(self, variant: Variant) -> bool:
        return variant in self._programs

    def set_sources(self, sources: dict[Shading, tuple[str, str]]) -> None:
        """The (vertex, fragment) sources of each shading, as load_shader_source gives them; drops every
        variant compiled from older sources."""
        self.clear()
        self._sources = dict(sources)

    def program(self, variant: Variant) -> moderngl.Program:
        """The variant's program, compiled now if it is not cached (raises moderngl.Error if it fails)."""
        program = self._programs.get(variant)
        if program is None:
            vertex, fragment = self._sources[variant.shading]
            defines = variant.defines()
            start = time.perf_counter()
            program = self.ctx.program(vertex_shader=with_defines(vertex, defines),
                                       fragment_shader=with_defines(fragment, defines))
            self.compile_seconds += time.perf_counter() - start
            self.compiled += 1
            self._programs[variant] = program
            while len(self._programs) > MAX_CACHED_VARIANTS:
                self._release(next(iter(self._programs)))
        self._programs.move_to_end(variant)
        return program

    def _release(self, variant: Variant) -> None:
        self._on_release(variant)
        self._programs.pop(variant).release()

    def clear(self) -> None:
        for variant in list(self._programs):
            self._release(variant)
