"""What the views show in numbers: the equation taken apart at one surface point, as lines of text.

Pure core: must not import moderngl, glfw or imgui_bundle. Every number comes from app.core.lighting;
the views only draw these lines (the Alt+hover probe today; the probe panel and plots build on it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.core import help_text
from app.core.lighting import Face, LightingResult, evaluate
from app.core.model import Scene, Shading


@dataclass(frozen=True)
class Readout:
    """The equation at one point: V and n (eye space), its face, every term, and the text to show."""

    position: np.ndarray  # V (3,), eye space
    normal: np.ndarray  # n (3,), unit, eye space
    face: Face
    result: LightingResult  # evaluate() at that one point
    heading: list[str]  # where, the colour, and which shading the pixel is
    terms: list[str]  # one line per term, then two per light


def triple(values: np.ndarray) -> str:
    return "(" + ", ".join(f"{float(v):.3f}" for v in values) + ")"


def probe_readout(scene: Scene, position: np.ndarray, normal: np.ndarray, face: Face, shading: Shading) -> Readout:
    """The numpy equation at eye-space point `position` with normal `normal`, written out line by line."""
    result = evaluate(scene, position[None], normal[None], face)
    heading = [
        f"{face} face at V = {triple(position)}, n = {triple(normal)}  (eye space)",
        f"c = {triple(result.color[0])}",
        help_text.PROBE_NOTE[shading],
    ]
    terms = [f"e_cm            {triple(result.emission[0])}", f"a_cm*a_cs       {triple(result.global_ambient[0])}"]
    for term in result.lights:
        terms.append(f"GL_LIGHT{term.index}: att_i {term.att[0]:.3f}  spot_i {term.spot[0]:.3f}  "
                     f"n⊙VP {term.n_odot_vp[0]:.3f}  n⊙ĥ {term.n_odot_h[0]:.3f}  f_i {term.f[0]:.0f}")
        terms.append(f"   ambient {triple(term.ambient[0])}  diffuse {triple(term.diffuse[0])}  "
                     f"specular {triple(term.specular[0])}")
    return Readout(position, normal, face, result, heading, terms)
