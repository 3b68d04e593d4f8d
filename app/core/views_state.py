"""What the side-by-side views (issue 11) are set to: plain options the UI holds and app/gpu/figures.py draws from.

Pure core: must not import moderngl, glfw or imgui_bundle. Nothing here is GL state; presets do not keep it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from app.core.equations import PhongOptions
from app.core.i18n import N_
from app.core.model import Shading

FigureView = Literal["decomposition", "clamp", "split", "compare", "student-rule", "phong"]
FIGURE_VIEWS: tuple[FigureView, ...] = ("decomposition", "clamp", "split", "compare", "student-rule", "phong")
CompareMode = Literal["beside", "wipe"]
# What the 3D view shows: the lit picture, or one of the side-by-side views drawn in its place.
Picture = Literal["normal", "clamp", "split", "student-rule", "phong", "compare"]
PICTURES: tuple[Picture, ...] = ("normal", "clamp", "split", "student-rule", "phong", "compare")
SIDE_NAMES: dict[Shading, str] = {  # a side of the split, as its label over the picture says (translate when drawn)
    "per_vertex": N_("per vertex (GL 1.x/2.1, Gouraud)"),
    "per_fragment": N_("per fragment (the equation per pixel)"),
    "flat": N_("flat (GL_FLAT: one vertex's colour per triangle)"),
}


@dataclass(frozen=True)
class DecompositionOptions:
    per_light: bool = False  # each light's three terms apart (Σ over one light i), not summed over the lights


@dataclass(frozen=True)
class SplitOptions:
    position: float = 0.5  # the divider, 0 (left edge) – 1 (right edge) of the picture
    left: Shading = "per_vertex"  # GL 1.x's Gouraud shading on the left
    right: Shading = "per_fragment"  # the equation per pixel on the right


@dataclass(frozen=True)
class CompareOptions:
    mode: CompareMode = "beside"  # A and B side by side, or one picture wiped from A (left) to B (right)
    wipe: float = 0.5  # where the wipe is, 0–1 of the picture's width


DEFAULT_DECOMPOSITION = DecompositionOptions()
DEFAULT_SPLIT = SplitOptions()


@dataclass
class ViewsState:
    """The views' settings, one object the UI keeps beside the Lens."""

    decomposition: DecompositionOptions = field(default_factory=DecompositionOptions)
    split: SplitOptions = field(default_factory=SplitOptions)
    compare: CompareOptions = field(default_factory=CompareOptions)
    phong: PhongOptions = field(default_factory=PhongOptions)
    picture: Picture = "normal"  # what the 3D view shows
    split_difference: bool = False  # the split view shows |per vertex − per fragment| instead of the two sides
