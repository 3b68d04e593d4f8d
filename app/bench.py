"""`python -m app.bench`: how fast the numpy equation and the renderer are on this machine.

Benchmarks report speed; the tests assert behaviour. Numbers are medians of several runs.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from app.core import analysis, curves, lighting
from app.core.model import SHADINGS, Scene, opengl_defaults
from app.core.state import Pin

if TYPE_CHECKING:
    from app.gpu.renderer import Renderer


def busy_scene(object_kind: str = "sphere", tessellation: int = 64) -> Scene:
    """Eight enabled positional spot lights with attenuation and a shiny material: the slowest case."""
    scene = opengl_defaults()
    scene.view.object = object_kind  # type: ignore[assignment]
    scene.view.tessellation = tessellation
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 40.0
    for index, light in enumerate(scene.lights):
        light.enabled = True
        light.position = [np.cos(index), 1.5, np.sin(index) + 2.0, 1.0]
        light.diffuse = [0.3, 0.3, 0.3, 1.0]
        light.spot_cutoff, light.spot_exponent, light.linear_attenuation = 50.0, 4.0, 0.2
    return scene


def median_seconds(run: Callable[[], object], repeats: int) -> float:
    run()  # warm up: caches, shader compilation, first allocation
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    rng = np.random.default_rng(0)
    count = 1_000_000
    positions, normals = rng.normal(size=(count, 3)), rng.normal(size=(count, 3))
    scene = busy_scene()
    seconds = median_seconds(lambda: lighting.evaluate(scene, positions, normals), 3)
    print(f"numpy equation: {count:,} vertices × 8 lights in {seconds:.2f} s ({count / seconds / 1e6:.2f} M/s)")

    from app.gpu.offscreen import headless_renderer, render_image

    with headless_renderer() as renderer:
        print(f"renderer: {renderer.ctx.info['GL_RENDERER']}")
        for kind in ("sphere", "teapot"):
            for shading in SHADINGS:
                scene = busy_scene(kind)
                seconds = median_seconds(lambda s=scene, sh=shading: render_image(renderer, s, (1280, 720), sh), 5)
                print(f"  {kind:7} {shading:12} 1280×720, 8 lights: {seconds * 1000:6.1f} ms a frame "
                      f"(incl. read-back)")
        teaching_views(renderer)
    idle_cpu()


def idle_cpu(seconds: float = 20.0) -> None:
    """The real app, started as `lighting-lab` is, left alone: its CPU use over `seconds` once idle."""
    import os
    import shutil
    import subprocess
    import sys
    import tempfile
    from pathlib import Path

    command = [sys.executable, "-c", "import os, sys; print(os.getpid(), flush=True); "
               "os.execv(sys.executable, [sys.executable, '-m', 'app'])"]
    if not os.environ.get("DISPLAY"):
        if not shutil.which("xvfb-run"):
            print("idle app: skipped (no display and no xvfb-run)")
            return
        command = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24 -nolisten tcp", *command]
    with tempfile.TemporaryDirectory() as home:
        process = subprocess.Popen(command, env=dict(os.environ, LIGHTING_LAB_HOME=home), stdout=subprocess.PIPE,
                                   stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            assert process.stdout is not None
            pid = int(process.stdout.readline())
            time.sleep(6.0)  # started, then past the 3 s of full speed after the last event

            def cpu_seconds() -> float:
                fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
                return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

            before, start = cpu_seconds(), time.monotonic()
            time.sleep(seconds)
            share = (cpu_seconds() - before) / (time.monotonic() - start)
            print(f"idle app: {share:.2%} of one core over {seconds:.0f} s (no frame while nothing happens)")
        finally:
            os.killpg(process.pid, 15)
            process.wait(timeout=30)


def teaching_views(renderer: Renderer) -> None:
    """What the Probe and Plots views and the pin cost each time their inputs change (they do nothing on other
    frames), against one scene pass of the same scene and size, measured in this run."""
    scene = busy_scene()
    size = (1280, 720)
    target = renderer.create_target(size)
    try:
        scene_pass = median_seconds(lambda: (renderer.render_to_target(scene, target), renderer.ctx.finish()), 9)
        pin = Pin([0.0, 0.6, 0.8], [0.0, 0.6, 0.8], "front")
        readout = analysis.pinned_readout(scene, pin)
        assert readout is not None
        costs = {
            "Probe view: the readout at the pin, 8 lights": lambda: analysis.pinned_readout(scene, pin),
            "the vectors at the pin": lambda: analysis.vector_segments(scene, readout),
            "the pin's pixel and triangle (probe pass + 1-pixel read)": lambda: (
                renderer.probe_hit(scene, size, (640, 200)), target.read_rgb_pixel(640, 200)),
            "Plots view: the four curves of one light": lambda: _curves(scene, readout),
        }
        print(f"teaching views, when their inputs change (scene pass at 1280×720: {scene_pass * 1000:.1f} ms):")
        for name, run in costs.items():
            seconds = median_seconds(run, 9)
            print(f"  {name:58} {seconds * 1000:6.2f} ms = {seconds / scene_pass:5.2f}× the scene pass")
    finally:
        renderer.release_target(target)


def _curves(scene: Scene, readout: analysis.Readout) -> object:
    eye_light = lighting.eye_space_lights(scene)[0]
    plane = curves.sweep_plane(readout, readout.lights[0])
    return (curves.attenuation_curve(eye_light.light), curves.spot_curve(eye_light),
            curves.angle_curves(plane, scene.material.front.shininess), curves.marked(readout, 0))


if __name__ == "__main__":
    main()
