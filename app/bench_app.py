"""The in-app frame during scripted drags, while the preset browser fills, and at the first toggle, for
`python -m app.bench` (which runs this in its own process, under Xvfb where there is no display):
`python -m app.bench_app OUT.json [drags|thumbnails|toggle] [--before]`.

The real app, driven by the ImGui Test Engine with the mouse as a user drags: the s_rm slider, then an
orbit of the 3D view, FRAMES frames each in a 1280×720 window on bench.busy_scene. Each frame is split into
its parts by the app's own FrameClock (app/ui/frame_clock.py); the scene pass alone is then timed at the
viewport's size in the same process.

`thumbnails`: the Presets view shown at start, every frame until each shipped preset has its thumbnail: the
longest frame. `toggle`: busy_scene open, idle until its warm-up is done, then key 4 (the diffuse term): the
longest of the frames that follow. `--before` does both as the app did before issue 13's idle work: two
thumbnails a frame whatever they cost, and no warm-up. Mesa's shader cache is whatever XDG_CACHE_HOME and
MESA_SHADER_CACHE_DISABLE give this process (app.bench runs it cold and warm).
"""

from __future__ import annotations

import functools
import json
import math
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

# isort: off
from imgui_bundle import hello_imgui, imgui
from imgui_bundle.immapp import testing
# isort: on

from app.bench import busy_scene
from app.core.resources import presets_dir
from app.ui.host import ADD_ONS, LightingLab
from app.ui.layout import widget_label
from app.ui.views.browser import PresetBrowser
from app.ui.views.viewport import Viewport

FRAMES = 300
WINDOW = (1280, 720)
WAIT_SECONDS = 120.0  # for the thumbnails or the warm-up to finish


def drag(ctx: imgui.test_engine.TestContext, start: imgui.ImVec2, step: float, frames: int) -> None:
    """Press at `start`, move `step` px right a frame (back and forth), release: a user's drag."""
    ctx.mouse_move_to_pos(start)
    ctx.mouse_down(0)
    x = start.x
    for frame in range(frames):
        x += step if (frame // 60) % 2 == 0 else -step
        ctx.mouse_move_to_pos(imgui.ImVec2(x, start.y))
    ctx.mouse_up(0)


def drags(ctx: imgui.test_engine.TestContext, app: LightingLab, results: dict[str, object]) -> None:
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


def frames_until(ctx: imgui.test_engine.TestContext, app: LightingLab, done: Callable[[], bool]) -> list[float]:
    """Step frames until `done()` (or WAIT_SECONDS): each frame's time, in seconds."""
    times: list[float] = []
    deadline = time.monotonic() + WAIT_SECONDS
    while not done() and time.monotonic() < deadline:
        before = len(app.clock.frames)
        ctx.yield_(1)
        if len(app.clock.frames) > before:
            times.append(app.clock.frames[-1]["frame"])
    return times


def thumbnails(ctx: imgui.test_engine.TestContext, app: LightingLab, results: dict[str, object]) -> None:
    browser = app.view("Presets")
    assert isinstance(browser, PresetBrowser)
    ctx.window_focus("//###Presets")
    shipped = [p for p in presets_dir().rglob("*.json") if p.name != "preset.schema.json"]

    def filled() -> bool:
        entries = [browser.entries.get(path) for path in shipped]
        return all(entry is not None and (entry.thumbnail is not None or entry.scene is None) for entry in entries)

    start = time.monotonic()
    times = frames_until(ctx, app, filled)
    results["thumbnails"] = {"longest": max(times, default=0.0), "frames": len(times), "filled": filled(),
                             "seconds": time.monotonic() - start, "presets": len(shipped),
                             "median": statistics.median(times) if times else None,
                             "slowest": sorted((frame for frame in app.clock.frames), key=lambda f: -f["frame"])[:3]}


def toggle(ctx: imgui.test_engine.TestContext, app: LightingLab, results: dict[str, object]) -> None:
    ctx.yield_(10)
    start = time.monotonic()
    warmup = app.warmup
    waited = frames_until(ctx, app, lambda: warmup is None or (warmup.follow(app.state.scene, app.state.lens)
                                                                or not warmup.pending))
    warm_seconds = time.monotonic() - start
    ctx.yield_(10)
    app.clock.frames.clear()
    compiled = app.renderer.variants.compiled
    ctx.key_press(int(imgui.Key._4))
    ctx.yield_(6)
    after = list(app.clock.frames)
    results["toggle"] = {"longest": max(frame["frame"] for frame in after), "frames": len(after),
                         "compiled_at_toggle": app.renderer.variants.compiled - compiled,
                         "diffuse_now": app.state.scene.terms.diffuse, "warm_seconds": warm_seconds,
                         "warm_frames": len(waited), "warm_longest": max(waited, default=0.0)}


SCENARIOS = {"drags": drags, "thumbnails": thumbnails, "toggle": toggle}


def main(out: Path, scenario: str = "drags", before: bool = False) -> int:
    results: dict[str, object] = {}
    with tempfile.TemporaryDirectory(prefix="lighting-lab-bench-") as home:
        app = LightingLab(None, Path(home))
        app.state.document.replace_scene(busy_scene())
        params = app.runner_params(WINDOW)
        params.ini_disable = True
        params.fps_idling.enable_idling = False
        post_init = params.callbacks.post_init

        def set_up() -> None:
            post_init()
            if before:  # as before issue 13's idle work: no warm-up, two thumbnails a frame
                assert app.warmup is not None
                app.warmup.release()
                app.warmup = None
                browser = app.view("Presets")
                assert isinstance(browser, PresetBrowser)
                browser.warmup = None
                browser.render_pending = functools.partial(browser.render_pending, seconds=math.inf, most=2)

        params.callbacks.post_init = set_up

        def test(ctx: imgui.test_engine.TestContext) -> None:
            SCENARIOS[scenario](ctx, app, results)

        def register_tests() -> None:
            engine_io = imgui.test_engine.get_io(hello_imgui.get_imgui_test_engine())
            engine_io.config_watchdog_warning, engine_io.config_watchdog_kill_test = 240.0, 300.0

        params.callbacks.register_tests = register_tests
        testing.run(test_function=test, runner_params=params, add_ons_params=ADD_ONS)
    out.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    arguments = [argument for argument in sys.argv[1:] if argument != "--before"]
    raise SystemExit(main(Path(arguments[0]), *arguments[1:2], before="--before" in sys.argv))
