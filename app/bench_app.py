"""The in-app frame during scripted drags, while the preset browser fills, and at the first toggle, for
`python -m app.bench` (which runs this in its own process, under Xvfb where there is no display):
`python -m app.bench_app OUT.json [drags|objects [COUNT]|thumbnails|toggle] [--before]`.

`drags`: the real app, driven by the ImGui Test Engine with the mouse as a user drags: the s_rm slider, then
an orbit of the 3D view, FRAMES mouse moves each in a 1280×720 window on bench.busy_scene. Each frame is split
into its parts by the app's own FrameClock (app/ui/frame_clock.py); the scene pass alone is timed at the
viewport's size between stretches of each drag, in the same process. `--before` draws the frames as the app
did before issue 13's frame work (draw_as_before). `objects`: the s_rm slider drags alone, on bench.many_objects'
COUNT objects (64 by default) with the middle one selected (the slider edits its material), with the lighting
blocks the renderer uploaded in the 3D view's scene passes.

`thumbnails`: the Presets view shown at start, every frame until each shipped preset has its thumbnail: the
longest frame. `toggle`: busy_scene open, idle until its warm-up is done, then key 4 (the diffuse term): the
longest of the frames that follow. `--before` does these as the app did before issue 13's idle work: two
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
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

# isort: off
from imgui_bundle import hello_imgui, imgui
from imgui_bundle.immapp import testing
# isort: on

from app.bench import busy_scene, many_objects
from app.core.model import MAX_OBJECTS
from app.core.resources import presets_dir
from app.ui.frame_clock import PARTS
from app.ui.host import ADD_ONS, LightingLab
from app.ui.layout import widget_label
from app.ui.views.browser import PresetBrowser
from app.ui.views.viewport import Viewport

FRAMES = 300  # mouse moves in each drag
STRETCHES = 5  # the drag's moves in this many stretches, the scene pass alone timed after each
SCENE_ALONE = 12
# (what, a move every frame, presenting: the panel hidden, Tab)
DRAGS = (("slider", False, False), ("orbit", False, False), ("slider", True, False), ("orbit", True, False),
         ("orbit", True, True))
OBJECT_DRAGS = (("slider", False, False), ("slider", True, False))  # the objects scenario's
WINDOW = (1280, 720)
WAIT_SECONDS = 120.0  # for the thumbnails or the warm-up to finish


def drags(ctx: imgui.test_engine.TestContext, app: LightingLab, results: dict[str, object],
          which: tuple[tuple[str, bool, bool], ...] = DRAGS) -> None:
    """Each of `which` (DRAGS): the mouse pressed, then STRETCHES stretches of moves (back and forth; a move every
    frame, or at the Test Engine's pace, every other frame), the scene pass alone timed SCENE_ALONE times between
    two stretches with the button still down, then the release. The frames of the stretches are averaged; the
    scene pass alone is the median of its runs. Over the stretches, the 3D view's scene passes and the lighting
    blocks uploaded are counted too."""
    app.state.show_frame_time = True  # the scene pass finishes GL: its time is its own
    app.clock.frames = deque(maxlen=100_000)  # every frame of a drag, not the readout's last WINDOW
    ctx.yield_(10)
    warmup = app.warmup  # its background compiler would share the cores with the drags: let it finish first
    frames_until(ctx, app, lambda: warmup is None or not warmup.pending)
    viewport = app.view("Viewport")
    assert isinstance(viewport, Viewport)
    slider = ctx.item_info("//###Lighting/**/" + widget_label("material.shininess", "front")).rect_full
    passes = [0]  # the 3D view's scene passes
    draw_scene = viewport.draw_scene

    def counted_draw_scene(*arguments: Any) -> bool:
        drew = draw_scene(*arguments)
        passes[0] += drew
        return drew

    setattr(viewport, "draw_scene", counted_draw_scene)  # noqa: B010 (the instance's own, for this run)
    def scene_alone(alone: list[float]) -> None:  # the same pass, on the GUI thread, with nothing else in its time
        scene, target = app.state.scene, viewport.target
        assert target is not None
        times = []
        for step in range(SCENE_ALONE + 2):
            scene.material.front.shininess = 10.0 + step
            start = time.perf_counter()
            app.renderer.render_to_target(scene, target, app.state.lens)
            app.renderer.ctx.finish()
            times.append(time.perf_counter() - start)
        alone.extend(times[2:])

    for name, every_frame, presenting in which:
        app.state.show_panel = not presenting
        ctx.yield_(6)
        centre = imgui.ImVec2(viewport.image_origin[0] + viewport.size[0] * 0.5,
                              viewport.image_origin[1] + viewport.size[1] * 0.5)
        start, step = (imgui.ImVec2(slider.min.x + 10, (slider.min.y + slider.max.y) / 2), 1.0) if name == "slider" \
            else (centre, 2.0)
        frames: list[dict[str, float]] = []
        alone: list[float] = []
        ctx.mouse_move_to_pos(start)
        ctx.mouse_down(0)
        x = start.x
        uploaded = scene_passes = 0
        for stretch in range(STRETCHES):
            app.clock.frames.clear()
            blocks, passes_before = app.renderer.blocks_uploaded, passes[0]
            for _move in range(FRAMES // STRETCHES):
                x += step if stretch % 2 == 0 else -step
                if every_frame:  # as a mouse sends moves while the app draws back to back: one each frame
                    ctx.mouse_teleport_to_pos(imgui.ImVec2(x, start.y), imgui.test_engine.TestOpFlags_.no_yield)
                    ctx.yield_(1)
                else:  # the Test Engine's own pace: a move every other frame
                    ctx.mouse_move_to_pos(imgui.ImVec2(x, start.y))
            frames.extend(app.clock.frames)
            uploaded += app.renderer.blocks_uploaded - blocks
            scene_passes += passes[0] - passes_before
            app.call_soon(functools.partial(scene_alone, alone))
            ctx.yield_(2)
        ctx.mouse_up(0)
        ctx.yield_(2)
        key = name + ("_every_frame" if every_frame else "") + ("_presenting" if presenting else "")
        results[key] = {
            "averages": {part: statistics.fmean(frame[part] for frame in frames) for part in (*PARTS, "frame")},
            "frames": len(frames), "scene_frames": sum(1 for frame in frames if frame["scene"] > 0),
            "scene_alone": statistics.median(alone), "viewport": list(viewport.size), "blocks_uploaded": uploaded,
            "scene_passes": scene_passes, "objects": len(app.state.scene.objects)}
    app.state.show_panel = True


def draw_as_before(app: LightingLab, params: hello_imgui.RunnerParams) -> None:
    """The frame as the app drew it before issue 13's frame work: hello_imgui's 8 samples, the dock space's
    background under the docked views and each view's own, the picture an ImGui image (blended, drawn after
    the window's background); presenting, the full window with its background over the docked views."""
    from app.ui import layout
    from app.ui.views import viewport

    params.renderer_backend_options.open_gl_options.anti_aliasing_samples = 8
    params.docking_params.main_dock_space_node_flags |= imgui.DockNodeFlags_.passthru_central_node
    setattr(layout, "in_dock_space", lambda: False)  # noqa: B010 (each module's own name for it)
    setattr(viewport, "in_dock_space", lambda: False)  # noqa: B010
    app.window_flags["Viewport"] |= imgui.WindowFlags_.no_background
    setattr(app, "_follow_presenting", lambda: None)  # noqa: B010 (presenting drew over the docked views)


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


SCENARIOS = {"drags": drags, "objects": functools.partial(drags, which=OBJECT_DRAGS), "thumbnails": thumbnails,
             "toggle": toggle}


def main(out: Path, scenario: str = "drags", before: bool = False, count: int = MAX_OBJECTS) -> int:
    """Run `scenario` in the real app and write its figures to `out`; count: the objects scenario's objects."""
    results: dict[str, object] = {}
    with tempfile.TemporaryDirectory(prefix="lighting-lab-bench-") as home:
        app = LightingLab(None, Path(home))
        app.state.document.replace_scene(many_objects(count) if scenario == "objects" else busy_scene())
        app.state.lens.selected_object = len(app.state.scene.objects) // 2
        params = app.runner_params(WINDOW)
        if before and scenario == "drags":
            draw_as_before(app, params)
        params.ini_disable = True
        params.fps_idling.enable_idling = False
        post_init = params.callbacks.post_init

        def set_up() -> None:
            post_init()
            if before and scenario != "drags":  # as before issue 13's idle work: no warm-up, two thumbnails a frame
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
    raise SystemExit(main(Path(arguments[0]), *arguments[1:2], before="--before" in sys.argv,
                          count=int(arguments[2]) if len(arguments) > 2 else MAX_OBJECTS))
