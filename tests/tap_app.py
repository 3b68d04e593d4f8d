"""The app as `lighting-lab PRESET` starts it (immapp.run, no test engine), writing one JSON line per frame of what
a tap can change: the side view in front, the pins (and where the last one is), the camera, the term switches, the
tessellation, the shading, View > Frame time and View > Touch controls, whether a popup is open and whether ImGui
has a pointer at all. For tests/test_taps.py, which taps it with xdotool as a touch screen does:
`python -m tests.tap_app PRESET FRAMES`.
"""

from __future__ import annotations

import dataclasses
import json
import sys
import time
from pathlib import Path

from imgui_bundle import imgui

from app.cli import main as lighting_lab
from app.ui.host import LightingLab


def main(preset: str, frames: Path) -> int:
    show_gui = LightingLab.show_gui

    def recorded(app: LightingLab) -> None:
        show_gui(app)
        state = app.state
        scene = state.scene
        line = {"t": time.monotonic(), "side": app.side_view_shown, "pins": len(state.lens.pins),
                "pinned": list(state.lens.pins[-1].position) if state.lens.pins else None,
                "eye": list(scene.camera.eye), "target": list(scene.camera.target),
                "terms": dataclasses.asdict(scene.terms), "tessellation": scene.objects[0].shape.tessellation,
                "shading": scene.view.shading, "frame_time": state.show_frame_time,
                "touch_controls": state.document.settings.touch_controls,
                "popup": imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id | imgui.PopupFlags_.any_popup_level),
                "pointer": imgui.is_mouse_pos_valid()}
        with frames.open("a") as out:
            out.write(json.dumps(line) + "\n")

    LightingLab.show_gui = recorded  # type: ignore[method-assign]
    return lighting_lab([preset])


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1], Path(sys.argv[2])))
