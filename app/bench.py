"""`python -m app.bench`: how fast the numpy equation and the renderer are on this machine.

Benchmarks report speed; the tests assert behaviour. Numbers are medians of several runs; each ratio is
measured in the same run, its two sides alternating.
"""

from __future__ import annotations

import argparse
import copy
import functools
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

from app.core import analysis, curves, geometry, lighting
from app.core.model import (
    MAX_OBJECTS,
    SHADINGS,
    Material,
    Scene,
    SceneObject,
    Shading,
    Step,
    opengl_defaults,
    shape_call,
)
from app.core.state import Pin
from app.gpu.programs import PROGRAM_BINARY_NOTE

if TYPE_CHECKING:

    from app.gpu.renderer import Renderer, RenderTarget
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


TEAPOTS_LESSON = "lessons/21-24-materials-at-once.json"
GRID_COLUMNS, GRID_ROWS = 8, 8  # many_objects' places: 64 cells of a glOrtho box 16 wide and 9 tall


def teapots_scene() -> Scene:
    """Lesson 21, Mark Kilgard's teapots.c: 24 glutSolidTeapot(1.0), each after its own glTranslate and
    glMaterial(GL_FRONT, …), under glOrtho(0, 16, 0, 18, −10, 10), per vertex, one directional light. Its
    600×600 viewport is dropped, so that the glOrtho box fills the whole picture on both sides of a comparison
    (the 3D view would draw it 720×720 inside a 1280×720 view)."""
    from app.core.presets import load
    from app.core.resources import presets_dir

    scene = load(presets_dir() / TEAPOTS_LESSON)
    scene.camera.viewport = None
    return scene


def many_objects(count: int = MAX_OBJECTS) -> Scene:
    """`count` objects (1 to 64) in the first cells of an 8 × 8 grid under glOrtho(0, 16, 0, 9, −10, 10) (the
    1280×720 picture's shape, 80 pixels a unit there), lit as lesson 21 lights its teapots: glutSolidSphere,
    glutSolidTorus, glutSolidCone, glutSolidCube and glutSolidTeapot in turn, each after its own glTranslate,
    with lesson 21's 24 materials in turn, the shininess one higher each time round, so that no two objects
    have the same material. The objects are the same size whatever `count` is: only their number changes."""
    lesson = teapots_scene()
    scene = lesson.copy()
    camera = scene.camera
    camera.left, camera.right, camera.bottom, camera.top = 0.0, 2.0 * GRID_COLUMNS, 0.0, 9.0
    shapes = (("glutSolidSphere", {"radius": 0.45}), ("glutSolidTorus", {"inner_radius": 0.12, "outer_radius": 0.36}),
              ("glutSolidCone", {"base": 0.4, "height": 0.8}), ("glutSolidCube", {"size": 0.7}),
              ("glutSolidTeapot", {"size": 0.4}))
    cell_height = 9.0 / GRID_ROWS
    scene.objects = []
    for index in range(count):
        kind, arguments = shapes[index % len(shapes)]
        source = lesson.objects[index % len(lesson.objects)]
        item = SceneObject(name=f"{source.name} {kind}", shape=shape_call(kind, **arguments),
                           material=copy.deepcopy(source.material), faces=copy.deepcopy(source.faces))
        item.material.front.shininess = min(128.0, item.material.front.shininess + index // len(lesson.objects))
        row, column = divmod(index, GRID_COLUMNS)
        item.transform.steps = [Step("translate", [2.0 * column + 1.0, 9.0 - (row + 0.5) * cell_height, 0.0])]
        scene.objects.append(item)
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
PICTURE_TOLERANCE = 2  # of 255, per channel: float32 lighting on both sides, each rounded to 8 bits once


# The parts of a run, in order, for --only
SECTIONS = ("equation", "first-frame", "frames", "objects", "views", "warm", "drags", "objects-app", "idle-work",
            "idle", "import", "web")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m app.bench", description=__doc__)
    parser.add_argument("--json", type=Path, metavar="FILE", help="also write every figure to FILE")
    parser.add_argument("--no-idle", action="store_true", help="skip the 26 s measurement of the idle app")
    parser.add_argument("--only", nargs="+", choices=SECTIONS, metavar="PART",
                        help=f"run only these parts of the bench ({', '.join(SECTIONS)}); 'objects' is the "
                             "scenes of several objects in the renderer and against Mesa, 'objects-app' the "
                             "in-app frame with 64 objects")
    args = parser.parse_args(argv)
    wanted = set(args.only or SECTIONS) - ({"idle"} if args.no_idle else set())
    report = Report()

    if "equation" in wanted:
        rng = np.random.default_rng(0)
        count = 1_000_000
        positions, normals = rng.normal(size=(count, 3)), rng.normal(size=(count, 3))
        scene = busy_scene()
        seconds = median_seconds(lambda: lighting.evaluate(scene, positions, normals), 3)
        print(f"numpy equation: {count:,} vertices × 8 lights in {seconds:.2f} s ({count / seconds / 1e6:.2f} M/s)")
        report.figures.append(Figure(f"numpy equation, {count:,} vertices × 8 lights", seconds))

    from app.gpu.offscreen import headless_renderer

    if "first-frame" in wanted:
        print("time to first frame (a new process: start, import, EGL context, renderer, first image read back):")
        first_frame(report)
    if wanted & {"frames", "objects", "views"}:
        with headless_renderer() as renderer:
            print(f"renderer: {renderer.ctx.info['GL_RENDERER']}")
            report.note(PROGRAM_BINARY_NOTE)
            with fixed_function_gl(report) as fixed_function:
                if "frames" in wanted:
                    print("frames of busy_scene (8 positional spot lights, attenuated, shiny), each drawn and finished "
                          f"(glFinish), median of {FRAME_REPEATS} rounds that alternate their order:")
                    frame_figures(renderer, fixed_function, report)
                if "objects" in wanted:
                    print("scenes of several objects, each with its own material and modelview, drawn and finished, "
                          f"median of {FRAME_REPEATS} rounds that alternate their order:")
                    object_figures(renderer, fixed_function, report)
            if "views" in wanted:
                teaching_views(renderer)
                picture_modes(renderer, report)
    if "warm" in wanted:
        print("Renderer.warm when a lesson opens (a new process; compile, and draw once, every variant a toggle "
              "needs):")
        warm_figures(report)
    if "drags" in wanted:
        print("the in-app frame during scripted drags (the real app, its Test Engine dragging the mouse, "
              "1280×720 window, busy_scene), its parts averaged by the app's own frame clock:")
        drag_figures(report)
    if "objects-app" in wanted:
        print(f"the in-app frame with {MAX_OBJECTS} objects (many_objects) while the s_rm slider of one is dragged "
              "(the real app, 1280×720 window), its parts averaged by the app's own frame clock, against the same "
              "with 1 object:")
        objects_drag_figures(report)
    if "idle-work" in wanted:
        print("idle work (issue 13): the longest frame while the Presets view fills its thumbnails, and the first "
              "toggle's frame, before (two thumbnails a frame, no warm-up) and after, with Mesa's shader cache "
              "empty and then filled by that run:")
        idle_work_figures(report)
    if "idle" in wanted:
        idle_cpu()
    if "import" in wanted:
        print("lighting-lab import of a 24-object program (tests/import_programs/bench_teapots.c: teapots.c's 24 "
              "teapots from a display list), median of 3, against the program alone to its first frame:")
        import_figures(report)
    if "web" in wanted:
        print(f"the lesson's web page (export --html) in headless Chromium, SwiftShader WebGL2, {WEB_SIZE[0]}×"
              f"{WEB_SIZE[1]}: a frame while the camera turns, drawn and finished, median of {WEB_FRAMES}, against "
              "render's scene pass of the same scene and size (Mesa llvmpipe), median of 15:")
        web_figures(report)
    if args.json:
        report.write_json(args.json)
        print(f"wrote {args.json}")


def frame_figures(renderer: Renderer, fixed_function: FixedFunctionDraw | None, report: Report) -> None:
    """Specialised against uniform-driven frames, and per vertex against the driver's fixed-function lighting
    (whose image must be ours: a like-for-like comparison, checked in the same run)."""

    for size in SIZES:
        target = renderer.create_target(size)
        try:
            for kind, tessellation in MESHES:
                scene = busy_scene(kind, tessellation)
                for shading in SHADINGS:
                    name = f"{kind} {tessellation} {shading} {size[0]}×{size[1]}"
                    drawn = shading_figures(renderer, fixed_function, report, scene, target, shading, name)
                    if drawn is not None:
                        differ = np.abs(drawn[0].astype(int) - drawn[1]).max()
                        if differ > 2:
                            report.note(f"{name}: the fixed-function image differs by {differ}/255")
        finally:
            renderer.release_target(target)


def shading_figures(renderer: Renderer, fixed_function: FixedFunctionDraw | None, report: Report, scene: Scene,
                    target: RenderTarget, shading: Shading, name: str) -> tuple[np.ndarray, np.ndarray] | None:
    """The scene's frame in `shading` into `target`, specialised against uniform-driven, and per vertex against
    the driver's fixed-function drawing of it, in paired rounds; the figures go into `report` under `name`.
    Returns (ours, the fixed-function picture) where the driver drew it, for the caller to compare, else None."""
    from app.core.state import Lens

    lens = Lens(show_lights=False, shading=shading)

    def frame(specialised: bool) -> None:
        renderer.specialised = specialised
        renderer.render(scene, target.framebuffer, lens)
        renderer.ctx.finish()

    runs: dict[str, Callable[[], float | None]] = {"specialised": lambda: frame(True), "uniform": lambda: frame(False)}
    if fixed_function is not None and shading == "per_vertex":
        fixed_function.prepare(scene, target.size)
        runs["fixed-function"] = fixed_function.draw
    medians = paired_medians(runs, FRAME_REPEATS)
    renderer.specialised = True
    report.add(Figure(f"{name}, specialised", medians["specialised"], "uniform-driven", medians["uniform"]))
    if fixed_function is None or "fixed-function" not in medians:
        return None
    report.add(Figure(f"{name}, specialised", medians["specialised"], "Mesa fixed-function",
                      medians["fixed-function"]))
    frame(True)
    return target.read_rgb(), fixed_function.read_rgb(target.size)


OBJECTS_SIZE = (1280, 720)
EDIT_COUNTS = (1, 24, MAX_OBJECTS)  # the scenes whose one-object edit is timed: the others' number grows


def object_figures(renderer: Renderer, fixed_function: FixedFunctionDraw | None, report: Report) -> None:
    """Scenes of several objects at 1280×720, each object with its own lighting block: lesson 21's 24 teapots
    and many_objects' 64, specialised against uniform-driven, and per vertex against the driver's fixed-function
    pipeline drawing the same objects with the same state (FixedFunctionDraw: each object's glMaterial and
    modelview every frame, as teapots.c does), whose picture must be ours. Then what editing one object costs:
    its s_rm changed every frame, as a slider drag changes it, or another object selected, against a frame with
    no edit, in scenes of 1, 24 and 64 objects, and the lighting blocks each frame uploads."""

    width, height = OBJECTS_SIZE
    target = renderer.create_target(OBJECTS_SIZE)
    try:
        for label, scene in (("24 teapots (lesson 21)", teapots_scene()), (f"{MAX_OBJECTS} objects", many_objects())):
            for shading in ("per_vertex", "per_fragment"):
                name = f"{label} {shading} {width}×{height}"
                drawn = shading_figures(renderer, fixed_function, report, scene, target, shading, name)
                if drawn is not None:
                    share, largest, count = picture_agreement(*drawn, scene.view.background)
                    report.note(f"{name}: the fixed-function picture: {share:.2%} of the objects' {count:,} pixels "
                                f"within {PICTURE_TOLERANCE}/255 of ours, largest difference {largest}/255")
        edit_figures(renderer, target, report)
    finally:
        renderer.release_target(target)


def edit_figures(renderer: Renderer, target: RenderTarget, report: Report) -> None:
    """A frame in which one object's material changed (its s_rm, a new value each frame, as a slider drag
    changes it), and one in which another object was selected, against a frame with no edit, per vertex at
    1280×720, in scenes of EDIT_COUNTS objects; with the lighting blocks each kind of frame uploaded
    (Renderer.blocks_uploaded before and after it)."""
    from app.core.state import Lens

    width, height = target.size
    for count in EDIT_COUNTS:
        scene = many_objects(count)
        lens = Lens(show_lights=False, shading="per_vertex")
        edited = scene.objects[count // 2].material.front
        uploads: dict[str, set[int]] = {"no edit": set(), "edit": set(), "select": set()}

        def frame(kind: str, scene: Scene = scene, lens: Lens = lens, edited: Material = edited,
                  uploads: dict[str, set[int]] = uploads) -> None:
            if kind == "edit":
                edited.shininess = 10.0 + (edited.shininess - 9.0) % 100.0
            elif kind == "select":
                lens.selected_object = (lens.selected_object + 1) % len(scene.objects)
            before = renderer.blocks_uploaded
            renderer.render(scene, target.framebuffer, lens)
            renderer.ctx.finish()
            uploads[kind].add(renderer.blocks_uploaded - before)

        renderer.render(scene, target.framebuffer, lens)  # this scene's blocks in their buffers: the others' gone
        medians = paired_medians({kind: functools.partial(frame, kind) for kind in uploads}, FRAME_REPEATS)
        name = f"{count} object{'s' if count > 1 else ''} per_vertex {width}×{height}"
        report.add(Figure(f"{name}, no edit", medians["no edit"]))
        report.add(Figure(f"{name}, one object's s_rm changed", medians["edit"], "no edit", medians["no edit"]))
        report.add(Figure(f"{name}, another object selected", medians["select"], "no edit", medians["no edit"]))
        report.note(f"{name}: lighting blocks uploaded a frame: "
                    + ", ".join(f"{kind} {'/'.join(map(str, sorted(seen)))}" for kind, seen in uploads.items()))


def picture_agreement(ours: np.ndarray, theirs: np.ndarray, background: list[float]) -> tuple[float, int, int]:
    """(the share of the objects' pixels within PICTURE_TOLERANCE, the largest difference, the objects' pixels)
    of two (H, W, 3) uint8 pictures; the objects are every pixel that differs from the background in either,
    as tests/test_fixed_function.py compares the app's picture with GL's."""
    clear = np.round(np.array(background[:3]) * 255.0)
    on_objects = (np.abs(ours - clear).max(axis=2) > 0) | (np.abs(theirs - clear).max(axis=2) > 0)
    difference = np.abs(ours.astype(int) - theirs.astype(int)).max(axis=2)[on_objects]
    if difference.size == 0:
        return 1.0, 0, 0
    return float((difference <= PICTURE_TOLERANCE).mean()), int(difference.max()), int(on_objects.sum())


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
    """The driver's own fixed-function lighting drawing a scene's objects into a framebuffer of its own, on the
    compatibility-profile EGL context of tests/ffgl.py (PyOpenGL): the per-vertex shader's reference.

    Its context lives on a thread of its own (each thread has its own current context, so neither side ever
    switches contexts), and that thread times each draw itself. Each mesh is in buffer objects, as the
    renderer's are; they, the lights and the light model (glLight, glLightModel) are loaded once per scene and
    not timed. A scene of one object has its glMaterial and modelview loaded once too, as light.c does: the
    driver's best case. With several, each frame does for each object what teapots.c does: its glMaterial (the
    front, and the back where two-sided lighting reads it), its modelview (glLoadMatrixd of View · its model
    matrix), then glDrawElements; and its mesh's arrays, normal rule, faces, GL_LIGHTING and vertex colours
    where they differ from the object's before. The calls go through PyOpenGL's raw bindings with their
    arguments made beforehand (no glGetError after each), so that Python adds as little as it can.
    """

    def __init__(self, reference: FixedFunctionGL, worker: ThreadPoolExecutor) -> None:
        self.reference = reference
        self.GL = reference._GL
        self._worker = worker
        self._objects: list[tuple[str, int]] = []
        self._frame_calls: list[tuple[Callable[..., object], tuple[object, ...]]] = []

    def prepare(self, scene: Scene, size: tuple[int, int]) -> None:
        """Load `scene`'s meshes and lighting state and a framebuffer of `size` (width, height)."""
        self._worker.submit(self._prepare, scene, size).result()

    def draw(self) -> float:
        """Clear, draw and glFinish; returns the seconds that took on the reference's thread."""
        return self._worker.submit(self._draw).result()

    def read_rgb(self, size: tuple[int, int]) -> np.ndarray:
        """The last frame as (H, W, 3) uint8, top row first."""
        return self._worker.submit(self._read_rgb, size).result()

    def _prepare(self, scene: Scene, size: tuple[int, int]) -> None:
        from app.core.camera import projection_matrix
        from app.core.export_c import scene_as_gl_state

        GL = self.GL
        self._release()
        scene = scene_as_gl_state(scene)  # switched-off terms as GL state, as ffgl.image draws them
        width, height = size
        framebuffer = GL.glGenFramebuffers(1)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        colour, depth = GL.glGenRenderbuffers(2)
        for renderbuffer, storage, attachment in ((colour, GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                                                  (depth, GL.GL_DEPTH_COMPONENT24, GL.GL_DEPTH_ATTACHMENT)):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, storage, width, height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, renderbuffer)
        self._objects = [("framebuffer", framebuffer), ("renderbuffer", colour), ("renderbuffer", depth)]
        self.reference._load_lighting_state(scene)  # the lights are placed under the view, once
        GL.glViewport(0, 0, width, height)
        GL.glMatrixMode(GL.GL_PROJECTION)
        GL.glLoadMatrixd(np.ascontiguousarray(projection_matrix(scene.camera, width / height).T))
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glClearColor(*scene.view.background, 1.0)
        per_object = self._object_calls(scene)
        if len(per_object) == 1:  # one object: its state is loaded once, as light.c loads it in init()
            *state, draw = per_object[0]
            for call, arguments in state:
                call(*arguments)
            self._frame_calls = [draw]
        else:
            self._frame_calls = [call for calls in per_object for call in calls]
        error = GL.glGetError()
        if error != GL.GL_NO_ERROR:
            raise RuntimeError(f"loading the fixed-function scene raised GL error 0x{error:04x}")

    def _object_calls(self, scene: Scene) -> list[list[tuple[Callable[..., object], tuple[object, ...]]]]:
        """The GL calls that draw each object, its draw call last: its state where it differs from the object's
        before (the first object sets all of it, since it follows the last one of the frame before)."""
        import ctypes

        from OpenGL.raw.GL.VERSION import GL_1_0, GL_1_1, GL_1_5  # type: ignore[attr-defined]

        from app.core.camera import model_matrix, view_matrix

        GL = self.GL
        view = view_matrix(scene.camera)
        meshes: dict[tuple[object, ...], tuple[int, int, int, int, int]] = {}
        colours: dict[tuple[object, ...], int] = {}
        tracked = any(item.lighting and item.color_material.enabled for item in scene.objects)
        faces = ((GL.GL_FRONT, "front"), (GL.GL_BACK, "back")) if scene.light_model.two_side else ((GL.GL_FRONT,
                                                                                                     "front"),)
        last: dict[str, object] = {}  # the value each piece of state was last set to
        per_object = []
        for item in scene.objects:
            calls: list[tuple[Callable[..., object], tuple[object, ...]]] = []

            def state(name: str, value: object, *set_calls: tuple[Callable[..., object], tuple[object, ...]],
                      calls: list[tuple[Callable[..., object], tuple[object, ...]]] = calls) -> None:
                if name not in last or last[name] != value:
                    calls.extend(set_calls)
                    last[name] = value

            key = geometry.shape_key(item.shape, scene.folder)
            mesh = geometry.keyed_mesh(key)
            if key not in meshes:
                meshes[key] = self._mesh_buffers(mesh)
            vertex_buffer, index_buffer, count, index_type, mode = meshes[key]
            state("mesh", key, (GL_1_5.glBindBuffer, (GL.GL_ARRAY_BUFFER, vertex_buffer)),
                  (GL_1_1.glVertexPointer, (3, GL.GL_FLOAT, 24, ctypes.c_void_p(0))),
                  (GL_1_1.glNormalPointer, (GL.GL_FLOAT, 24, ctypes.c_void_p(12))),
                  (GL_1_5.glBindBuffer, (GL.GL_ELEMENT_ARRAY_BUFFER, index_buffer)))
            if not item.lighting or item.color_material.enabled:  # glColor reaches the picture
                vertex_color = item.vertex_color
                colours_key = (*key, vertex_color.pattern, *vertex_color.color, *vertex_color.second_color)
                if colours_key not in colours:
                    colours[colours_key] = self._buffer(GL.GL_ARRAY_BUFFER, geometry.mesh_vertex_colors(
                        mesh, vertex_color).astype(np.float32))
                state("colours", colours_key, (GL_1_5.glBindBuffer, (GL.GL_ARRAY_BUFFER, colours[colours_key])),
                      (GL_1_1.glColorPointer, (4, GL.GL_FLOAT, 0, ctypes.c_void_p(0))),
                      (GL_1_1.glEnableClientState, (GL.GL_COLOR_ARRAY,)))
            else:
                state("colours", None, (GL_1_1.glDisableClientState, (GL.GL_COLOR_ARRAY,)))
            state("lighting", item.lighting, ((GL_1_0.glEnable if item.lighting else GL_1_0.glDisable),
                                              (GL.GL_LIGHTING,)))
            rule = item.transform.normals
            state("normals", rule, ((GL_1_0.glEnable if rule == "normalize" else GL_1_0.glDisable), (GL.GL_NORMALIZE,)),
                  ((GL_1_0.glEnable if rule == "rescale_normal" else GL_1_0.glDisable), (GL.GL_RESCALE_NORMAL,)))
            state("front_face", item.faces.front_face,
                  (GL_1_0.glFrontFace, (GL.GL_CW if item.faces.front_face == "cw" else GL.GL_CCW,)))
            cull = item.faces.cull_face
            state("cull_face", cull, *(((GL_1_0.glDisable, (GL.GL_CULL_FACE,)),) if cull == "none" else (
                (GL_1_0.glCullFace, (GL.GL_BACK if cull == "back" else GL.GL_FRONT,)),
                (GL_1_0.glEnable, (GL.GL_CULL_FACE,)))))
            if item.lighting:
                if tracked:  # glMaterial sets a tracked colour only while ColorMaterial is off (GL 2.1 §2.14.3)
                    calls.append((GL_1_0.glDisable, (GL.GL_COLOR_MATERIAL,)))
                for gl_face, side in faces:
                    material = getattr(item.material, side)
                    for name in ("emission", "ambient", "diffuse", "specular"):
                        calls.append((GL_1_0.glMaterialfv, (gl_face, getattr(GL, f"GL_{name.upper()}"),
                                                            (ctypes.c_float * 4)(*getattr(material, name)))))
                    calls.append((GL_1_0.glMaterialf, (gl_face, GL.GL_SHININESS, float(material.shininess))))
                if tracked and item.color_material.enabled:
                    color_material = item.color_material
                    calls += [(GL_1_0.glColorMaterial, (getattr(GL, f"GL_{color_material.face.upper()}"),
                                                        getattr(GL, f"GL_{color_material.mode.upper()}"))),
                              (GL_1_0.glEnable, (GL.GL_COLOR_MATERIAL,))]
            model_view = np.ascontiguousarray((view @ model_matrix(item.transform)).T).reshape(-1)
            calls.append((GL_1_0.glLoadMatrixd, ((ctypes.c_double * 16)(*model_view),)))
            calls.append((GL_1_1.glDrawElements, (mode, count, index_type, ctypes.c_void_p(0))))
            per_object.append(calls)
        return per_object

    def _mesh_buffers(self, mesh: geometry.Mesh | geometry.Lines) -> tuple[int, int, int, int, int]:
        """A mesh's interleaved positions and normals and its indices in two buffer objects, as the renderer
        keeps them: (vertex buffer, index buffer, index count, GL index type, GL_TRIANGLES or GL_LINES)."""
        GL = self.GL
        normals = mesh.normals if mesh.normals is not None else np.zeros_like(mesh.positions)
        vertices = np.hstack([mesh.positions, normals]).astype(np.float32)
        index_type = np.uint16 if len(mesh.positions) <= 1 << 16 else np.uint32  # as the renderer's meshes
        indices = np.asarray(mesh.indices, dtype=index_type)
        return (self._buffer(GL.GL_ARRAY_BUFFER, vertices), self._buffer(GL.GL_ELEMENT_ARRAY_BUFFER, indices),
                indices.size, GL.GL_UNSIGNED_SHORT if index_type is np.uint16 else GL.GL_UNSIGNED_INT,
                GL.GL_LINES if isinstance(mesh, geometry.Lines) else GL.GL_TRIANGLES)

    def _buffer(self, target: int, data: np.ndarray) -> int:
        GL = self.GL
        data = np.ascontiguousarray(data)
        name = GL.glGenBuffers(1)
        GL.glBindBuffer(target, name)
        GL.glBufferData(target, data.nbytes, data, GL.GL_STATIC_DRAW)
        self._objects.append(("buffer", name))
        return int(name)

    def _draw(self) -> float:
        GL = self.GL
        start = time.perf_counter()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
        for call, arguments in self._frame_calls:
            call(*arguments)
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


def objects_drag_figures(report: Report) -> None:
    """app/bench_app.py's `objects` scenario, in a process of its own for each count: the s_rm slider of the middle
    one of many_objects' 64 objects dragged at the Test Engine's pace and with a move every frame, the whole frame
    against the scene pass alone at the view's size, its parts, its frames a second and the lighting blocks
    uploaded; then the same with one object of that grid, as what the other 63 add to the frame."""
    import os
    import tempfile

    user_cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    runs: dict[int, dict[str, Any]] = {}
    with tempfile.TemporaryDirectory() as scratch:
        for count in (MAX_OBJECTS, 1):
            home = Path(scratch) / f"objects-{count}"
            home.mkdir()
            run = _bench_app("objects", home, user_cache, False, [str(count)])
            if run is None:
                report.note("in-app frame with many objects: skipped (no display and no xvfb-run, or the app did "
                            "not finish)")
                return
            runs[count] = run
    for name in ("slider", "slider_every_frame"):
        drag, alone = runs[MAX_OBJECTS][name], runs[1][name]
        parts = drag["averages"]
        pace = "a move every frame" if name.endswith("every_frame") else "a move every other frame"
        width, height = drag["viewport"]
        report.add(Figure(f"in-app frame, {MAX_OBJECTS} objects, s_rm slider drag, {pace}", parts["frame"],
                          f"the scene pass alone at {width}×{height}", float(drag["scene_alone"])))
        report.add(Figure("  against the frame with 1 object", parts["frame"], "1 object",
                          float(alone["averages"]["frame"])))
        for part in ("scene", "ui_build", "ui_draw", "swap"):
            report.add(Figure(f"  of which {part.replace('_', ' ')}", parts[part], "1 object",
                              float(alone["averages"][part])))
        for count, run in runs.items():
            figures = run[name]
            report.note(f"objects {name}, {count} object{'s' if count > 1 else ''}: "
                        f"{1 / figures['averages']['frame']:.0f} frames a second; {figures['frames']} frames, "
                        f"{figures['scene_frames']} of them with a scene pass; {figures['blocks_uploaded']} lighting "
                        f"blocks uploaded in the 3D view's {figures['scene_passes']} scene passes")


def _bench_app(scenario: str, home: Path, cache: Path, before: bool, extra: list[str] | None = None
               ) -> dict[str, dict[str, object]] | None:
    """One app/bench_app.py scenario in its own process, with `cache` as Mesa's shader cache folder; extra: the
    scenario's own arguments."""
    import os
    import shutil
    import subprocess
    import sys

    out = home / f"{scenario}-{'before' if before else 'after'}.json"
    command = [sys.executable, "-m", "app.bench_app", str(out), scenario, *(extra or []),
               *(["--before"] if before else [])]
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
            time.sleep(6.0)  # started, then well past the second of full speed after the last event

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



IMPORT_GOAL_SECONDS = 10.0


def import_figures(report: Report, repeats: int = 3) -> None:
    """`lighting-lab import` of bench_teapots.c (24 objects): the whole import, its parts, and the program
    alone from its start to its first frame read back (LIGHTING_LAB_FRAME), under one Xvfb."""
    import shutil  # noqa: PLC0415
    import subprocess  # noqa: PLC0415
    import tempfile  # noqa: PLC0415

    from app import gl_import  # noqa: PLC0415

    source = Path(__file__).resolve().parent.parent / "tests" / "import_programs" / "bench_teapots.c"
    missing = [tool for tool in ("cc", "apitrace", "glretrace", "Xvfb") if shutil.which(tool) is None]
    if missing or not source.is_file():
        print(f"  skipped: needs {', '.join(missing) or source}")
        return
    with tempfile.TemporaryDirectory(prefix="lighting-lab-bench-") as work:
        program = Path(work) / "bench_teapots"
        built = subprocess.run(["cc", str(source), "-o", str(program), "-lglut", "-lGLU", "-lGL", "-lm"],
                               capture_output=True, text=True, check=False)
        if built.returncode != 0:
            print(f"  skipped: bench_teapots.c does not build (freeglut3-dev, libglu1-mesa-dev?): "
                  f"{built.stderr.strip().splitlines()[-1:]}")
            return
        saved = os.environ.pop("DISPLAY", None)
        try:
            with gl_import.display() as on_display:
                os.environ["DISPLAY"] = on_display

                def alone() -> None:
                    subprocess.run([str(program)], env={**os.environ, "LIGHTING_LAB_FRAME": f"{work}/own.ppm"},
                                   check=True, timeout=60, capture_output=True)

                parts: list[dict[str, float]] = []

                def whole() -> None:
                    result = gl_import.import_program([str(program)], Path(work) / "teapots.json")
                    parts.append(result.seconds)

                seconds = median_seconds(whole, repeats)
                baseline = median_seconds(alone, repeats)
        finally:
            os.environ.pop("DISPLAY", None)
            if saved is not None:
                os.environ["DISPLAY"] = saved
        report.add(Figure(f"import, 24 objects, goal ≤ {IMPORT_GOAL_SECONDS:g} s", seconds,
                          "the program alone to its first frame", baseline), unit="s")
        trace = statistics.median(p.get("trace", 0.0) for p in parts)
        state = statistics.median(p.get("state", 0.0) for p in parts)
        rest = statistics.median(p.get("total", 0.0) - p.get("state", 0.0) for p in parts)
        report.add(Figure("  of which: the program under apitrace (run, stopped)", trace), unit="s")
        report.add(Figure("  of which: glretrace's state dumps (24 groups, 2 at a time)", state), unit="s")
        report.add(Figure("  of which: capture, scene and files", rest), unit="s")



WEB_SIZE = (800, 600)
WEB_FRAMES = 30
WEB_LESSONS = ("16-coloured-lights.json", "05-specular-high-shininess.json")
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"]


def web_figures(report: Report) -> None:
    """The page's frame while orbiting (page.js timeFrames), per vertex and per fragment, beside the renderer's."""
    import tempfile

    from app.core import presets, web_page
    from app.core.resources import presets_dir
    from app.core.state import Lens
    from app.gpu.offscreen import headless_renderer

    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        report.note("web: Playwright is not installed (the test extras have it): no web page figures")
        return
    if not CHROMIUM.exists():
        report.note("web: Debian's chromium is not installed (apt install chromium): no web page figures")
        return
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as playwright, \
            headless_renderer() as renderer:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        target = renderer.create_target(WEB_SIZE)
        try:
            for name in WEB_LESSONS:
                scene = presets.load(presets_dir() / "lessons" / name)
                path = Path(folder) / "lesson.html"
                web_page.write_page(scene, path, WEB_SIZE)
                page = browser.new_page(viewport={"width": 1280, "height": 800}, device_scale_factor=1)
                page.goto(path.as_uri() + "#figure")
                if not page.evaluate("window.lab.ready"):  # the page's script has run by its load event
                    report.note(f"web: the page did not start: {page.evaluate('window.lab.error')}")
                    return
                for shading in ("per_vertex", "per_fragment"):
                    page.evaluate(f"window.lab.preset.view.shading = '{shading}'")
                    page.evaluate("window.lab.timeFrames(5)")  # warm up: compile, first upload
                    seconds = float(page.evaluate(f"window.lab.timeFrames({WEB_FRAMES})"))
                    lens = Lens(show_lights=False, shading=shading)  # type: ignore[arg-type]

                    def scene_pass(lens: Lens = lens, scene: Scene = scene) -> None:
                        renderer.render(scene, target.framebuffer, lens)
                        renderer.ctx.finish()

                    baseline = median_seconds(scene_pass, 15)
                    report.add(Figure(f"web page, {name[:2]} ({len(scene.objects)} object), {shading}, "
                                      f"{1 / seconds:.0f} fps", seconds, "render's scene pass", baseline))
                page.close()
        finally:
            renderer.release_target(target)
            browser.close()


if __name__ == "__main__":
    main()
