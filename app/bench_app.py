"""The in-app frame during scripted drags, for `python -m app.bench` (which runs this in its own process,
under Xvfb where there is no display): `python -m app.bench_app OUT.json`.

The real app, driven by the ImGui Test Engine with the mouse as a user drags: the s_rm slider, then an
orbit of the 3D view, FRAMES frames each in a 1280×720 window on bench.busy_scene. Each frame is split into
its parts by the app's own FrameClock (app/ui/frame_clock.py); the scene pass alone is then timed at the
viewport's size in the same process.
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

# isort: off
from imgui_bundle import hello_imgui, imgui
from imgui_bundle.immapp import testing
# isort: on

from app.bench import busy_scene
from app.ui.host import ADD_ONS, LightingLab
from app.ui.layout import widget_label
from app.ui.views.viewport import Viewport

FRAMES = 300
WINDOW = (1280, 720)


def drag(ctx: imgui.test_engine.TestContext, start: imgui.ImVec2, step: float, frames: int) -> None:
    """Press at `start`, move `step` px right a frame (back and forth), release: a user's drag."""
    ctx.mouse_move_to_pos(start)
    ctx.mouse_down(0)
    x = start.x
    for frame in range(frames):
        x += step if (frame // 60) % 2 == 0 else -step
        ctx.mouse_move_to_pos(imgui.ImVec2(x, start.y))
    ctx.mouse_up(0)


def main(out: Path) -> int:
    results: dict[str, object] = {}
    with tempfile.TemporaryDirectory(prefix="lighting-lab-bench-") as home:
        app = LightingLab(None, Path(home))
        app.state.document.replace_scene(busy_scene())
        params = app.runner_params(WINDOW)
        params.ini_disable = True
        params.fps_idling.enable_idling = False

        def test(ctx: imgui.test_engine.TestContext) -> None:
            app.state.show_frame_time = True  # the scene pass finishes GL: its time is its own
            ctx.yield_(10)
            viewport = app.view("Viewport")
            assert isinstance(viewport, Viewport)
            slider = ctx.item_info("//###Lighting/**/" + widget_label("material.shininess", "front")).rect_full
            for name, start in (("slider", imgui.ImVec2(slider.min.x + 10, (slider.min.y + slider.max.y) / 2)),
                                ("orbit", imgui.ImVec2(viewport.image_origin[0] + viewport.size[0] * 0.5,
                                                       viewport.image_origin[1] + viewport.size[1] * 0.5))):
                app.clock.frames.clear()
                drag(ctx, start, 1.0 if name == "slider" else 2.0, FRAMES)
                results[name] = {"averages": app.clock.averages(FRAMES), "frames": len(app.clock.frames)}
            times: list[float] = []

            def scene_alone() -> None:  # the same pass, on the GUI thread, with nothing else in the frame
                scene, target = app.state.scene, viewport.target
                assert target is not None
                for step in range(60):
                    scene.material.front.shininess = 10.0 + step
                    start = time.perf_counter()
                    app.renderer.render_to_target(scene, target, app.state.lens)
                    app.renderer.ctx.finish()
                    times.append(time.perf_counter() - start)

            app.call_soon(scene_alone)
            ctx.yield_(3)
            results["scene_alone"] = statistics.median(times[5:]) if len(times) > 5 else None
            results["viewport"] = list(viewport.size)

        def register_tests() -> None:
            engine_io = imgui.test_engine.get_io(hello_imgui.get_imgui_test_engine())
            engine_io.config_watchdog_warning, engine_io.config_watchdog_kill_test = 240.0, 300.0

        params.callbacks.register_tests = register_tests
        testing.run(test_function=test, runner_params=params, add_ons_params=ADD_ONS)
    out.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(Path(sys.argv[1])))
