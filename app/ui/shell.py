"""The shell: what the commands and the menus may ask of the window around the views (fullscreen, a screenshot,
the language, showing a view). The host implements it; commands and menus know it only by this Protocol.

UI layer.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from app.ui.views import View


class Shell(Protocol):
    @property
    def fullscreen(self) -> bool:
        """The window fills its monitor (View > Fullscreen, F11)."""
        ...

    def toggle_fullscreen(self) -> None: ...

    def screenshot(self) -> Path | None:
        """F12: save what the 3D view shows as a new PNG; its path, or None (the status line says why)."""
        ...

    @property
    def language(self) -> str:
        """The language every string is drawn in now ("en", "ko")."""
        ...

    def set_language(self, code: str) -> None:
        """Draw every string in `code` from now on, the views' titles included."""
        ...

    def show_view(self, title: str) -> None:
        """Bring the view of that registry title to the front (the panel shown first if it was hidden)."""
        ...

    def view(self, title: str) -> View:
        """The view of that registry title (after the window started)."""
        ...
