"""The dockable views and the registry the host docks them from: to add a view, write views/NAME.py with a
class whose `gui(state)` draws it (and `release()` frees what it holds), then add one line to VIEWS.

UI layer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

from app.core.i18n import N_, tr_id
from app.core.state import LabState
from app.gpu.renderer import Renderer
from app.ui.views.browser import PresetBrowser
from app.ui.views.code import CodeView
from app.ui.views.decomposition import DecompositionView
from app.ui.views.figure_modes import PictureView
from app.ui.views.panel import PanelView
from app.ui.views.plots import PlotsView
from app.ui.views.probe import ProbeView
from app.ui.views.viewport import Viewport

MAIN = "MainDockSpace"  # the big area on the left: the 3D view
SIDE = "PanelSpace"  # the column on the right: the panel and the presets


class View(Protocol):
    def gui(self, state: LabState) -> None: ...

    def release(self) -> None: ...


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
)
