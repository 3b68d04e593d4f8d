"""The app as `lighting-lab PRESET` starts it (immapp.run, no test engine), with a point pinned on the object and
one view brought forward in its first frame, as a click and a tab would; it appends a line per frame to a file:
its time (time.monotonic), the side view in front, the number of pins shown and whether the idle-time warm-up
still has work (1) or not (0). For the idle test of tests/test_app.py: `python -m tests.idle_app VIEW PRESET FRAMES`.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from app.cli import main as lighting_lab
from app.core import actions
from app.core.state import Pin
from app.ui.host import LightingLab


def main(view: str, preset: str, frames: Path) -> int:
    show_gui = LightingLab.show_gui
    pinned = False

    def recorded(app: LightingLab) -> None:
        nonlocal pinned
        if not pinned and app.views:
            actions.pin_point(app.state, Pin([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], "front"))
            app.state.wants_view = (view,)
            pinned = True
        show_gui(app)
        with frames.open("a") as out:
            warming = app.warmup is not None and app.warmup.pending
            out.write(f"{time.monotonic():.3f} {app.side_view_shown} {len(app.state.pins)} {int(warming)}\n")

    LightingLab.show_gui = recorded  # type: ignore[method-assign]
    return lighting_lab([preset])


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1], sys.argv[2], Path(sys.argv[3])))
