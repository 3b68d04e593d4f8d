"""The dockable views and the registry the host docks them from: to add a view, write views/NAME.py with a
class whose `gui(state)` draws it (and `release()` frees what it holds), then add one line to VIEWS.

What only some views do are optional hooks (`Presents`, `DrawsScene`, `Busy`, `WorksWhenIdle`, `WarmsUp`,
`FillsWindow`): the host calls each hook of every view that has it, and knows no view by its class.

UI layer.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from app.core.i18n import N_, tr_id
from app.core.state import LabState
from app.gpu.renderer import Renderer
from app.ui.views.browser import PresetBrowser
from app.ui.views.challenges import ChallengesView
from app.ui.views.code import CodeView
from app.ui.views.decomposition import DecompositionView
from app.ui.views.figure_modes import PictureView
from app.ui.views.panel import PanelView
from app.ui.views.plots import PlotsView
from app.ui.views.probe import ProbeView
from app.ui.views.viewport import Viewport
from app.ui.warmup import ShaderWarmup

MAIN = "MainDockSpace"  # the big area on the left: the 3D view
SIDE = "PanelSpace"  # the column on the right: the panel and the presets


class View(Protocol):
    """What every view does: draw itself into its dockable window, and free what it holds at the end."""

    def gui(self, state: LabState) -> None: ...

    def release(self) -> None: ...


@runtime_checkable
class Presents(Protocol):
    """Puts its picture on the window's framebuffer, where its gui placed it: the host calls `present()` after
    every view's gui and before ImGui draws its windows, so they are drawn over it."""

    def present(self) -> None: ...


@runtime_checkable
class DrawsScene(Protocol):
    """Draws the scene: `scene_seconds` is this frame's scene pass (0 if it did not draw), for the frame clock."""

    scene_seconds: float


@runtime_checkable
class Busy(Protocol):
    """Can hold an edit open beyond ImGui's active item (a light's gizmo being dragged): while `busy`, the
    host commits no undo step and does no idle-time work."""

    @property
    def busy(self) -> bool: ...


@runtime_checkable
class WorksWhenIdle(Protocol):
    """Does work of its own in idle time (thumbnails): `take_idle_seconds()` is how long that took since the
    host last asked, for the frame clock's idle work."""

    def take_idle_seconds(self) -> float: ...


@runtime_checkable
class WarmsUp(Protocol):
    """Needs the shader warm-up (app/ui/warmup.py): the host sets `warmup` once GL is up."""

    warmup: ShaderWarmup | None


@runtime_checkable
class FillsWindow(Protocol):
    """Fills the whole window while the panel is hidden (Tab; `alone`: no docked view is drawn under it), and
    is what F12 saves: `shown_pixels()`, (H, W, 3) uint8, top row first; None before it drew."""

    def full_window(self, state: LabState, alone: bool = False) -> None: ...

    def shown_pixels(self) -> np.ndarray | None: ...


@dataclass
class Hooks:
    """The views that have each optional hook, in registry order: what the host calls."""

    presents: list[Presents] = field(default_factory=list)
    draws_scene: list[DrawsScene] = field(default_factory=list)
    busy: list[Busy] = field(default_factory=list)
    works_when_idle: list[WorksWhenIdle] = field(default_factory=list)
    warms_up: list[WarmsUp] = field(default_factory=list)
    fills_window: list[FillsWindow] = field(default_factory=list)

    @classmethod
    def of(cls, views: Iterable[View]) -> Hooks:
        views = list(views)
        return cls([view for view in views if isinstance(view, Presents)],
                   [view for view in views if isinstance(view, DrawsScene)],
                   [view for view in views if isinstance(view, Busy)],
                   [view for view in views if isinstance(view, WorksWhenIdle)],
                   [view for view in views if isinstance(view, WarmsUp)],
                   [view for view in views if isinstance(view, FillsWindow)])


@dataclass(frozen=True)
class ViewSpec:
    """One dockable view: its window title (English, and its ImGui ID "###title" in every language), where it
    docks, and how to make it once GL is up."""

    title: str
    dock: str
    make: Callable[[Renderer], View]
    scrolls: bool = True  # False for the 3D view: the mouse wheel zooms it
    focus_at_start: bool = False  # its tab is in front when the app opens

    @property
    def label(self) -> str:
        """The window's label: its title translated, its ID the English title ("조명###Lighting")."""
        return tr_id(self.title, self.title)


VIEWS: tuple[ViewSpec, ...] = (
    ViewSpec(N_("Viewport"), MAIN, Viewport, scrolls=False),
    ViewSpec(N_("Presets"), SIDE, PresetBrowser),
    ViewSpec(N_("Lighting"), SIDE, lambda renderer: PanelView(), focus_at_start=True),
    ViewSpec(N_("Probe"), SIDE, ProbeView),
    ViewSpec(N_("Plots"), SIDE, PlotsView),
    ViewSpec(N_("Code"), SIDE, CodeView),
    ViewSpec(N_("Picture"), SIDE, PictureView),
    ViewSpec(N_("Decomposition"), SIDE, DecompositionView),
    ViewSpec(N_("Challenges"), SIDE, ChallengesView),
)
