"""`python -m app.bench`: how fast the numpy equation and the renderer are on this machine.

Benchmarks report speed; the tests assert behaviour. Numbers are medians of several runs; each ratio is
measured in the same run, its two sides alternating.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from app.core import analysis, curves, lighting
from app.core.model import SHADINGS, Scene, opengl_defaults
from app.core.state import Pin
from app.gpu.programs import PROGRAM_BINARY_NOTE

if TYPE_CHECKING:
    import moderngl

    from app.gpu.renderer import Renderer
    from tests.ffgl import FixedFunctionGL


def busy_scene(object_kind: str = "sphere", tessellation: int = 64) -> Scene:
    """Eight enabled positional spot lights with attenuation and a shiny material: the slowest case."""
    scene = opengl_defaults()
    scene.shape.kind = object_kind  # type: ignore[assignment]
    scene.shape.tessellation = tessellation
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


def paired_medians(runs: dict[str, Callable[[], float | None]], repeats: int) -> dict[str, float]:
    """The median seconds of each run, measured in rounds that run each once, in an order that rotates from
    round to round (so neither side always runs first, after the other has warmed or heated the caches).

    A run that returns a number has timed itself (the fixed-function draw, on its own thread); that is used.
    """
    for run in runs.values():
        run()  # warm up
    names = list(runs)
    times: dict[str, list[float]] = {name: [] for name in names}
    for round_number in range(repeats):
        shift = round_number % len(names)
        for name in names[shift:] + names[:shift]:
            start = time.perf_counter()
            measured = runs[name]()
            times[name].append(time.perf_counter() - start if measured is None else measured)
    return {name: statistics.median(values) for name, values in times.items()}


@dataclass
class Figure:
    """One measured figure, with the baseline it is compared with in the same run."""

    name: str
    seconds: float
    baseline: str | None = None
    baseline_seconds: float | None = None

    @property
    def ratio(self) -> float | None:
        return None if self.baseline_seconds is None else self.seconds / self.baseline_seconds


@dataclass
class Report:
    """What a run measured: printed as it goes, and written with --json."""

    figures: list[Figure] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def add(self, figure: Figure, unit: str = "ms") -> None:
        self.figures.append(figure)
        value = f"{figure.seconds * 1000:7.1f} ms" if unit == "ms" else f"{figure.seconds:6.2f} s"
        versus = "" if figure.ratio is None else f"  = {figure.ratio:4.2f}× {figure.baseline}"
        print(f"  {figure.name:58} {value}{versus}")

    def note(self, text: str) -> None:
        self.notes.append(text)
        print(f"  note: {text}")

    def write_json(self, path: Path) -> None:
        figures = [{"name": f.name, "seconds": f.seconds, "baseline": f.baseline,
                    "baseline_seconds": f.baseline_seconds, "ratio": f.ratio} for f in self.figures]
        path.write_text(json.dumps({"figures": figures, "notes": self.notes}, indent=2) + "\n", encoding="utf-8")


SIZES = ((1280, 720), (1920, 1080))
MESHES = (("sphere", 64), ("sphere", 256), ("teapot", 64))
FRAME_REPEATS = 15


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m app.bench", description=__doc__)
    parser.add_argument("--json", type=Path, metavar="FILE", help="also write every figure to FILE")
    parser.add_argument("--no-idle", action="store_true", help="skip the 26 s measurement of the idle app")
    args = parser.parse_args(argv)
    report = Report()

    rng = np.random.default_rng(0)
    count = 1_000_000
    positions, normals = rng.normal(size=(count, 3)), rng.normal(size=(count, 3))
    scene = busy_scene()
    seconds = median_seconds(lambda: lighting.evaluate(scene, positions, normals), 3)
    print(f"numpy equation: {count:,} vertices × 8 lights in {seconds:.2f} s ({count / seconds / 1e6:.2f} M/s)")
    report.figures.append(Figure(f"numpy equation, {count:,} vertices × 8 lights", seconds))

    from app.gpu.offscreen import headless_renderer

    print("time to first frame (a new process: start, import, EGL context, renderer, first image read back):")
    first_frame(report)
    with headless_renderer() as renderer:
        print(f"renderer: {renderer.ctx.info['GL_RENDERER']}; frames of busy_scene (8 positional spot lights, "
              "attenuated, shiny), each drawn and finished (glFinish), median of "
              f"{FRAME_REPEATS} rounds that alternate their order:")
        report.note(PROGRAM_BINARY_NOTE)
        with fixed_function_gl(report) as fixed_function:
            frame_figures(renderer, fixed_function, report)
        teaching_views(renderer)
        picture_modes(renderer, report)
    print("Renderer.warm when a lesson opens (a new process; compile, and draw once, every variant a toggle needs):")
    warm_figures(report)
    print("the in-app frame during scripted drags (the real app, its Test Engine dragging the mouse, "
          "1280×720 window, busy_scene), its parts averaged by the app's own frame clock:")
    drag_figures(report)
    print("idle work (issue 13): the longest frame while the Presets view fills its thumbnails, and the first "
          "toggle's frame, before (two thumbnails a frame, no warm-up) and after, with Mesa's shader cache empty "
          "and then filled by that run:")
    idle_work_figures(report)
    if not args.no_idle:
        idle_cpu()
    if args.json:
        report.write_json(args.json)
        print(f"wrote {args.json}")


def frame_figures(renderer: Renderer, fixed_function: FixedFunctionDraw | None, report: Report) -> None:
    """Specialised against uniform-driven frames, and per vertex against the driver's fixed-function lighting
    (whose image must be ours: a like-for-like comparison, checked in the same run)."""
    from app.core.state import Lens

    for size in SIZES:
        target = renderer.create_target(size)
        try:
            for kind, tessellation in MESHES:
                scene = busy_scene(kind, tessellation)
                for shading in SHADINGS:
                    lens = Lens(show_lights=False, shading=shading)

                    def frame(specialised: bool, scene: Scene = scene, lens: Lens = lens,
                              framebuffer: moderngl.Framebuffer = target.framebuffer) -> None:
                        renderer.specialised = specialised
                        renderer.render(scene, framebuffer, lens)
                        renderer.ctx.finish()

                    runs: dict[str, Callable[[], float | None]] = {"specialised": lambda: frame(True),
                                                                   "uniform": lambda: frame(False)}
                    if fixed_function is not None and shading == "per_vertex":
                        fixed_function.prepare(scene, size)
                        runs["fixed-function"] = fixed_function.draw
                    medians = paired_medians(runs, FRAME_REPEATS)
                    renderer.specialised = True
                    name = f"{kind} {tessellation} {shading} {size[0]}×{size[1]}"
                    report.add(Figure(f"{name}, specialised", medians["specialised"], "uniform-driven",
                                      medians["uniform"]))
                    if fixed_function is not None and "fixed-function" in medians:
                        report.add(Figure(f"{name}, specialised", medians["specialised"],
                                          "Mesa fixed-function", medians["fixed-function"]))
                        frame(True)
                        differ = np.abs(target.read_rgb().astype(int) - fixed_function.read_rgb(size)).max()
                        if differ > 2:
                            report.note(f"{name}: the fixed-function image differs by {differ}/255")
        finally:
            renderer.release_target(target)


WARM_SCRIPT = """
import time
from app.bench import busy_scene
from app.core.state import Lens
from app.gpu.offscreen import headless_renderer
with headless_renderer() as renderer:
    start = time.perf_counter()
    renderer.warm(busy_scene(), Lens(show_lights=False))
    print(time.perf_counter() - start, renderer.variants.compiled)
"""


def warm_figures(report: Report) -> None:
    """What Renderer.warm costs when a lesson opens (the variants one toggle away from busy_scene), in a new
    process each time: with Mesa's on-disk shader cache off (a machine's first run: each variant compiled),
    with the cache as it is, and once more (now each variant is found in the cache)."""
    import subprocess
    import sys

    root = Path(__file__).resolve().parent.parent
    for label, extra in (("Mesa shader cache off", {"MESA_SHADER_CACHE_DISABLE": "true"}),
                         ("Mesa shader cache as it was", {}), ("again, from Mesa's shader cache", {})):
        result = subprocess.run([sys.executable, "-c", WARM_SCRIPT], cwd=root, env=dict(os.environ, **extra),
                                capture_output=True, text=True, timeout=300)
        if result.returncode != 0:
            report.note(f"warm ({label}): the subprocess failed (exit {result.returncode})")
            continue
        seconds, count = result.stdout.split()
        report.add(Figure(f"warm(busy_scene), {count} variants ({label})", float(seconds)), unit="s")


FIRST_FRAME_SCRIPT = """
import sys, time
from app.core.model import opengl_defaults
from app.gpu.offscreen import headless_renderer, render_image
with headless_renderer() as renderer:
    render_image(renderer, opengl_defaults(), (1280, 720))
    sys.stdout.write("frame\\n")
    sys.stdout.flush()
"""


def first_frame(report: Report, repeats: int = 5) -> None:
    """Process start to the first image of the headless renderer (the defaults scene, 1280×720, read back),
    in a subprocess, with Mesa's on-disk shader cache as it is and with it disabled (a machine's first run)."""
    import subprocess
    import sys

    root = Path(__file__).resolve().parent.parent
    for label, extra in (("Mesa shader cache as it is", {}),
                         ("Mesa shader cache off", {"MESA_SHADER_CACHE_DISABLE": "true"})):
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            process = subprocess.Popen([sys.executable, "-c", FIRST_FRAME_SCRIPT], cwd=root, stdout=subprocess.PIPE,
                                       env=dict(os.environ, **extra), text=True)
            assert process.stdout is not None
            line = process.stdout.readline()
            times.append(time.perf_counter() - start)
            process.wait(timeout=60)
            if line.strip() != "frame" or process.returncode != 0:
                report.note(f"time to first frame ({label}): the subprocess failed (exit {process.returncode})")
                break
        else:
            report.add(Figure(f"time to first frame ({label}), goal ≤ 0.8 s", statistics.median(times)), unit="s")


class FixedFunctionDraw:
    """The driver's own fixed-function lighting drawing busy_scene's mesh into a framebuffer of its own, on the
    compatibility-profile EGL context of tests/ffgl.py (PyOpenGL): the per-vertex shader's reference.

    Its context lives on a thread of its own (each thread has its own current context, so neither side ever
    switches contexts), and that thread times each draw itself. The lighting state is loaded once per scene
    (glLight, glMaterial) and not timed: the driver's best case.
    """

    def __init__(self, reference: FixedFunctionGL, worker: ThreadPoolExecutor) -> None:
        self.reference = reference
        self.GL = reference._GL
        self._worker = worker
        self._objects: list[tuple[str, int]] = []
        self._count = 0
        self._index_type = 0

    def prepare(self, scene: Scene, size: tuple[int, int]) -> None:
        """Load `scene`'s mesh and lighting state and a framebuffer of `size` (width, height)."""
        self._worker.submit(self._prepare, scene, size).result()

    def draw(self) -> float:
        """Clear, draw and glFinish; returns the seconds that took on the reference's thread."""
        return self._worker.submit(self._draw).result()

    def read_rgb(self, size: tuple[int, int]) -> np.ndarray:
        """The last frame as (H, W, 3) uint8, top row first."""
        return self._worker.submit(self._read_rgb, size).result()

    def _prepare(self, scene: Scene, size: tuple[int, int]) -> None:
        import ctypes

        from app.core import geometry
        from app.core.camera import projection_matrix, view_matrix

        GL = self.GL
        self._release()
        width, height = size
        framebuffer = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        colour, depth = GL.glGenRenderbuffers(2)
        for renderbuffer, storage, attachment in ((colour, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                                  (depth, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, storage, width, height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, renderbuffer)
        mesh = geometry.build_mesh(scene.shape.kind, scene.shape.tessellation)
        vertices = np.ascontiguousarray(np.hstack([mesh.positions, mesh.normals]), dtype=np.float32)
        index_type = np.uint16 if len(mesh.positions) <= 1 << 16 else np.uint32  # as the renderer's meshes
        indices = np.ascontiguousarray(mesh.indices, dtype=index_type)
        vertex_buffer, index_buffer = GL.glGenBuffers(2)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vertex_buffer)
        GL.glBufferData(GL.GL_ARRAY_BUFFER, vertices.nbytes, vertices, GL.GL_STATIC_DRAW)
        GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, index_buffer)
        GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, indices.nbytes, indices, GL.GL_STATIC_DRAW)
        self._objects = [("framebuffer", framebuffer), ("renderbuffer", colour), ("renderbuffer", depth),
                         ("buffer", vertex_buffer), ("buffer", index_buffer)]
        self._count = indices.size
        self._index_type = GL.GL_UNSIGNED_SHORT if index_type is np.uint16 else GL.GL_UNSIGNED_INT
        self.reference._load_lighting_state(scene)
        GL.glViewport(0, 0, width, height)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(projection_matrix(scene.camera, width / height).T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadMatrixd(np.ascontiguousarray(view_matrix(scene.camera).T))
        GL.glVertexPointer(3, GL.GL_FLOAT, 24, ctypes.c_void_p(0))
        GL.glNormalPointer(GL.GL_FLOAT, 24, ctypes.c_void_p(12))
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(*scene.view.background, 1.0)

    def _draw(self) -> float:
        import ctypes

        GL = self.GL
        start = time.perf_counter()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        GL.glDrawElements(GL.GL_TRIANGLES, self._count, self._index_type, ctypes.c_void_p(0))
        GL.glFinish()
        return time.perf_counter() - start

    def _read_rgb(self, size: tuple[int, int]) -> np.ndarray:
        data = self.GL.glReadPixels(0, 0, *size, self.GL.GL_RGB, self.GL.GL_UNSIGNED_BYTE)
        return np.frombuffer(data, dtype=np.uint8).reshape(size[1], size[0], 3)[::-1]

    def _release(self) -> None:
        GL = self.GL
        delete = {"framebuffer": GL.glDeleteFramebuffers, "renderbuffer": GL.glDeleteRenderbuffers,
                  "buffer": GL.glDeleteBuffers}
        for kind, name in self._objects:
            delete[kind](1, [name])
        self._objects = []

    def close(self) -> None:
        """Release the GL objects and the reference's context (on its thread)."""
        self._worker.submit(self._close).result()

    def _close(self) -> None:
        self._release()
        self.reference.close()


@contextmanager
def fixed_function_gl(report: Report) -> Iterator[FixedFunctionDraw | None]:
    """The fixed-function reference, or None (with the reason in the report) where PyOpenGL, EGL or a
    compatibility-profile context is missing; the app itself never needs PyOpenGL."""
    try:
        from tests.ffgl import FixedFunctionGL, FixedFunctionUnavailable
    except ImportError as error:  # an installed app without its tests/ folder, or no PyOpenGL
        report.note(f"fixed-function comparison skipped: tests/ffgl.py cannot be imported ({error})")
        yield None
        return
    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="fixed-function") as worker:
        try:
            reference = worker.submit(FixedFunctionGL).result()
        except FixedFunctionUnavailable as error:
            report.note(f"fixed-function comparison skipped: {error}")
            yield None
            return
        draw = FixedFunctionDraw(reference, worker)
        try:
            yield draw
        finally:
            draw.close()


def drag_figures(report: Report) -> None:
    """app/bench_app.py's drags in their own processes (the app's runner owns its GL context), as the app draws
    now and as it drew before (bench_app.draw_as_before): each drag's whole frame against the scene pass alone at
    the same size, timed between stretches of that drag, its parts, and the frame against the one before."""
    import os
    import tempfile

    # Mesa's shader cache as the user's app has it: the drags are not about first compiles (idle_work_figures is)
    user_cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    with tempfile.TemporaryDirectory() as scratch:
        runs = {}
        for before in (False, True):
            home = Path(scratch) / f"drags-{before}"
            home.mkdir()
            runs[before] = _bench_app("drags", home, user_cache, before)
            if runs[before] is None:
                report.note("in-app drags: skipped (no display and no xvfb-run, or the app did not finish)")
                return
    after: dict[str, Any] = runs[False]  # type: ignore[assignment]
    old: dict[str, Any] = runs[True]  # type: ignore[assignment]
    for name in ("slider", "orbit", "slider_every_frame", "orbit_every_frame", "orbit_every_frame_presenting"):
        drag, old_drag = after[name], old[name]
        parts, old_frame = drag["averages"], float(old_drag["averages"]["frame"])
        what = "s_rm slider drag" if name.startswith("slider") else "orbit drag"
        pace = "a move every frame" if "every_frame" in name else "a move every other frame"
        width, height = drag["viewport"]
        report.add(Figure(f"in-app frame, {what}, {pace}{', presenting' if name.endswith('presenting') else ''}",
                          parts["frame"], f"the scene pass alone at {width}×{height}", float(drag["scene_alone"])))
        report.add(Figure("  against the frame as drawn before", parts["frame"], "before", old_frame))
        for part in ("scene", "ui_build", "ui_draw", "swap"):
            report.add(Figure(f"  of which {part.replace('_', ' ')}", parts[part]))
        report.note(f"{name}: {drag['frames']} frames, {drag['scene_frames']} of them with a scene pass; before: "
                    f"{1000 * old_frame:.1f} ms, {old_frame / float(old_drag['scene_alone']):.2f}× its own scene "
                    "pass alone")


def _bench_app(scenario: str, home: Path, cache: Path, before: bool) -> dict[str, dict[str, object]] | None:
    """One app/bench_app.py scenario in its own process, with `cache` as Mesa's shader cache folder."""
    import os
    import shutil
    import subprocess
    import sys

    out = home / f"{scenario}-{'before' if before else 'after'}.json"
    command = [sys.executable, "-m", "app.bench_app", str(out), scenario, *(["--before"] if before else [])]
    if not os.environ.get("DISPLAY"):
        if not shutil.which("xvfb-run"):
            return None
        command = ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24 -nolisten tcp", *command]
    subprocess.run(command, env=dict(os.environ, HOME=str(home), XDG_CACHE_HOME=str(cache)), capture_output=True,
                   timeout=600, check=False)
    return json.loads(out.read_text(encoding="utf-8")) if out.exists() else None


def idle_work_figures(report: Report) -> None:
    """The longest frame while the browser fills (every shipped preset's thumbnail) and the first toggle's frame
    (key 4 on busy_scene, after its warm-up), after issue 13 against before it, each pair in the same run: with
    an empty Mesa shader cache (a new one for each), then with the cache the cold run filled."""
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        for scenario, what in (("thumbnails", "longest frame while the thumbnails fill"),
                               ("toggle", "first toggle's frame (diffuse off, busy_scene)")):
            warm_cache = Path(scratch) / f"{scenario}-cache"
            for cache_state in ("empty", "filled"):
                runs = {}
                for before in (True, False):
                    home = Path(scratch) / f"{scenario}-{cache_state}-{before}"
                    home.mkdir()
                    cache = home / "cache" if cache_state == "empty" and before else warm_cache
                    runs[before] = _bench_app(scenario, home, cache, before)
                if runs[True] is None or runs[False] is None:
                    report.note(f"{what}: skipped (no display, or the app did not finish)")
                    return
                after, old = runs[False][scenario], runs[True][scenario]
                report.add(Figure(f"{what}, Mesa cache {cache_state}", float(after["longest"]),  # type: ignore[arg-type]
                                  "before", float(old["longest"])))  # type: ignore[arg-type]
                if scenario == "toggle":
                    report.note(f"toggle, Mesa cache {cache_state}: variants compiled at the toggle "
                                f"{old['compiled_at_toggle']} before, {after['compiled_at_toggle']} after (its warm-up "
                                f"took {after['warm_seconds']:.1f} s, {after['warm_frames']} frames, longest "
                                f"{1000 * float(after['warm_longest']):.0f} ms)")  # type: ignore[arg-type]
                else:
                    report.note(f"thumbnails, Mesa cache {cache_state}: {after['presets']} presets in "
                                f"{after['frames']} frames ({after['seconds']:.1f} s) after, {old['frames']} frames "
                                f"({old['seconds']:.1f} s) before")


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


def picture_modes(renderer: Renderer, report: Report, size: tuple[int, int] = (990, 640)) -> None:
    """What each of the 3D view's picture modes (issue 11) costs when its inputs change, against the normal render
    of the same scene and size in this run: the view's size in a 1280×720 window with the panel docked beside it
    (the beside modes draw three pictures of a third of its width, square), and the Decomposition view's seven
    pictures. A divider or wipe drag renders nothing: it costs a wipe and a texture write, also measured here."""
    import dataclasses

    from app.core import figure_images
    from app.core.equations import TEXTBOOK
    from app.core.state import Lens
    from app.core.views_state import DecompositionOptions, SplitOptions
    from app.gpu.figures import Figures
    from app.ui.views.figure_modes import beside_size

    scene = busy_scene()
    scene.material.front.shininess = 12.0
    lens = Lens(show_lights=False)
    beside = beside_size(size, 3, 60.0, 9.0)[1]
    strip = (130, 130)
    with Figures(renderer) as figures:
        a_scene = scene.copy()
        a_scene.material.front.shininess = 60.0
        left, right = figures.image(scene, size, dataclasses.replace(lens, shading="per_vertex")), \
            figures.image(scene, size, dataclasses.replace(lens, shading="per_fragment"))
        texture = renderer.ctx.texture(size, 3, alignment=1)
        runs: dict[str, Callable[[], float | None]] = {
            "normal": lambda: (figures.image(scene, size, lens), None)[1],
            "clamp overlay": lambda: (figures.clamp_overlay(scene, size, lens), None)[1],
            "split (per vertex | per fragment)": lambda: (figures.split(scene, size, lens, SplitOptions()), None)[1],
            f"student's rule (3 pictures of {beside[0]}×{beside[1]})": lambda: (
                figures.student_rule(scene, beside, lens), None)[1],
            f"textbook Phong (3 pictures of {beside[0]}×{beside[1]})": lambda: (
                figures.phong(scene, beside, lens, TEXTBOOK), None)[1],
            f"A/B compare (3 pictures of {beside[0]}×{beside[1]})": lambda: (
                figures.compare(a_scene, scene, beside, lens), None)[1],
            "Decomposition view (5 terms, 130×130)": lambda: (
                figures.decomposition(scene, strip, lens, DecompositionOptions()), None)[1],
            "divider drag: wipe + texture write, no render": lambda: (
                texture.write(figure_images.wipe(left, right, 0.3).tobytes(), alignment=1), None)[1],
        }
        print(f"picture modes of the 3D view at {size[0]}×{size[1]}, when their inputs change (each includes reading "
              "its pictures back), against the normal picture drawn and read back in the same rounds:")
        medians = paired_medians(runs, 9)
        texture.release()
    for name, seconds in medians.items():
        if name != "normal":
            report.add(Figure(f"picture mode: {name}", seconds, "normal picture", medians["normal"]))


def _curves(scene: Scene, readout: analysis.Readout) -> object:
    eye_light = lighting.eye_space_lights(scene)[0]
    plane = curves.sweep_plane(readout, readout.lights[0])
    return (curves.attenuation_curve(eye_light.light), curves.spot_curve(eye_light),
            curves.angle_curves(plane, scene.material.front.shininess), curves.marked(readout, 0))


if __name__ == "__main__":
    main()
