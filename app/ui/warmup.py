"""Shader warm-up in idle time: the variants a lesson's toggles need, and those the preset thumbnails need, made
ready before they are drawn, so that no frame waits 50–200 ms for llvmpipe to compile one.

Where Mesa's on-disk shader cache is on, a background process (app/gpu/precompile.py, its own EGL context)
compiles them into that cache; the app's GL thread then loads each from the cache in a few milliseconds, a
few a frame (`step`), on frames with no input. Where the cache is off, `step` compiles here, one variant a
frame. GL calls stay on the thread that calls this class (the GL thread).
"""

from __future__ import annotations

import json
import os
import queue
import subprocess
import sys
import threading
from collections.abc import Callable
from pathlib import Path

from app.core import presets
from app.core.model import Scene
from app.core.state import FIGURE, Lens
from app.gpu.precompile import IDLE_SECONDS
from app.gpu.programs import Variant, variant_for, variants_to_warm
from app.gpu.renderer import Renderer

REPO = Path(__file__).resolve().parents[2]
WARM_SECONDS_PER_FRAME = 0.020  # shader warm-up a frame: the frame stays well under 100 ms


def disk_cache_on(environ: os._Environ[str] | dict[str, str] = os.environ) -> bool:
    """Whether Mesa keeps compiled shaders on disk (on unless MESA_SHADER_CACHE_DISABLE or the older
    MESA_GLSL_CACHE_DISABLE says true), so that another process's compile helps this one."""
    return not any(environ.get(name, "").lower() in ("1", "true", "yes")
                   for name in ("MESA_SHADER_CACHE_DISABLE", "MESA_GLSL_CACHE_DISABLE"))


def shown_as(lens: Lens) -> Lens:
    """What of `lens` decides the lighting variants: the object alone, in its shading, factor and equation."""
    return Lens(show_lights=False, shading=lens.shading, factor_view=lens.factor_view, equation=lens.equation,
                unclamped=lens.unclamped)


def toggle_key(scene: Scene, lens: Lens) -> tuple[object, ...]:
    """What the variants one toggle away from `scene` depend on: its own variant and each light's switch, kind
    and cone (a light switched off is not in the variant, yet switching it on is a toggle)."""
    shading = lens.shading or scene.view.shading
    own = variant_for(scene, shading, lens.factor_view, equation=lens.equation, unclamped=lens.unclamped)
    lights = tuple((light.enabled, light.is_directional, light.is_spot) for light in scene.lights)
    return own, lights, shading


class ShaderWarmup:
    """Readies lighting variants ahead of their first draw. `wake` is called from the background reader's
    thread when a background compile is done (the host passes glfw.post_empty_event, so the idle app wakes)."""

    def __init__(self, renderer: Renderer, wake: Callable[[], None] = lambda: None,
                 background: bool | None = None, idle_seconds: float = IDLE_SECONDS) -> None:
        self.renderer = renderer
        self.wake = wake
        self.background = disk_cache_on() if background is None else background
        self.idle_seconds = idle_seconds  # the background process says "idle" after this long with no job
        self._process: subprocess.Popen[str] | None = None
        self._outbox: queue.SimpleQueue[str | None] = queue.SimpleQueue()  # job lines its writer thread sends
        self._lock = threading.Lock()
        self._finished: set[int] = set()  # job ids the background process reported (its reader thread adds)
        self._idle = False  # the background process said "idle" (its reader thread sets it)
        self._jobs: dict[int, list[Variant]] = {}  # jobs sent, by id: the variants each readies
        self._on_disk: set[Variant] = set()  # variants the background process has put in Mesa's cache
        self._requested: set[Variant] = set()
        self._next_id = 0
        self._lesson: tuple[Scene, Lens] | None = None  # the scene whose toggles are being warmed
        self._lesson_job: int | None = None
        self._lesson_key: tuple[object, ...] | None = None

    # ---- the background process ----

    def _uses_background(self) -> bool:
        return self.background and self.renderer.specialised

    def _send(self, scene: Scene, lens: Lens, variants: list[Variant], toggles: bool) -> int | None:
        """Give the background process a job; None if it cannot run (then this thread compiles)."""
        if self._process is None:
            try:
                self._process = subprocess.Popen(
                    [sys.executable, "-m", "app.gpu.precompile", str(self.idle_seconds)], cwd=REPO,
                    stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, bufsize=1)
            except OSError:
                self.background = False
                return None
            self._outbox = queue.SimpleQueue()  # this process's own: an ended one's writer may still read its own
            threading.Thread(target=self._read, args=(self._process,), name="lighting-lab precompile reader",
                             daemon=True).start()
            threading.Thread(target=self._write, args=(self._process, self._outbox),
                             name="lighting-lab precompile writer", daemon=True).start()
        job_id, self._next_id = self._next_id, self._next_id + 1
        self._jobs[job_id] = variants
        job = {"id": job_id, "preset": presets.dumps(scene), "shading": lens.shading,
               "factor_view": lens.factor_view, "toggles": toggles}
        self._outbox.put(json.dumps(job))  # a full pipe must not block this thread
        return job_id

    def _write(self, process: subprocess.Popen[str], outbox: queue.SimpleQueue[str | None]) -> None:
        assert process.stdin is not None
        try:
            while (line := outbox.get()) is not None:
                process.stdin.write(line + "\n")
                process.stdin.flush()
            process.stdin.close()
            process.wait()  # it ends at the end of its input: reap it
        except (OSError, ValueError):
            self.background = False

    def _read(self, process: subprocess.Popen[str]) -> None:
        assert process.stdout is not None
        for line in process.stdout:
            word = line.split(maxsplit=1)[0] if line.strip() else ""
            if word.isdigit() or word == "idle":
                with self._lock:
                    if word == "idle":
                        self._idle = True
                    else:
                        self._finished.add(int(word))
                self.wake()
        if process is self._process:  # it ended by itself (or failed to start its context): this thread compiles
            self.background = False
            self.wake()

    def _collect(self) -> None:
        """Take in what the background process reported; end it if it said it was idle and no job is out."""
        with self._lock:
            finished, self._finished = self._finished, set()
            idle, self._idle = self._idle, False
        for job_id in finished:
            self._on_disk.update(self._jobs.pop(job_id, []))
        if idle and not self._jobs and self._process is not None:
            self._end_process(wait=False)  # a job sent after it said so keeps it: it says so again later

    def _end_process(self, wait: bool) -> None:
        process, self._process = self._process, None
        if process is None:
            return
        self._outbox.put(None)  # its writer closes its input: it ends at the end of its input
        if wait:
            try:
                process.wait(timeout=2.0)
            except subprocess.TimeoutExpired:
                process.kill()

    def _job_done(self, job_id: int) -> bool:
        self._collect()
        return job_id not in self._jobs

    # ---- one scene's variants (a thumbnail) ----

    def variants(self, scene: Scene, lens: Lens = FIGURE) -> list[Variant]:
        """The variants that draw `scene` as `lens` shows it: each lit object's (often one for all)."""
        shading = lens.shading or scene.view.shading
        return list(dict.fromkeys(
            variant_for(scene.solo(index), shading, lens.factor_view, equation=lens.equation,
                        unclamped=lens.unclamped) for index, item in enumerate(scene.objects) if item.lighting))

    def compiled(self, scene: Scene, lens: Lens = FIGURE) -> bool:
        """Whether drawing `scene` needs no compile at all on this thread (its variants are cached here)."""
        return not self.renderer.specialised or all(variant in self.renderer.variants
                                                    for variant in self.variants(scene, lens))

    def ready(self, scene: Scene, lens: Lens = FIGURE) -> bool:
        """Whether `scene` can be drawn now without a long compile on this thread: its variants are compiled
        here or are in Mesa's cache, or there is no background process (then the caller compiles them). Asks the
        background process for them if not; `wake` is called when it is done."""
        if not self._uses_background():
            return True
        self._collect()
        missing = [variant for variant in self.variants(scene, lens)
                   if variant not in self.renderer.variants and variant not in self._on_disk]
        if not missing:
            return True
        wanted = [variant for variant in missing if variant not in self._requested]
        if wanted:
            self._requested.update(wanted)
            if self._send(scene, shown_as(lens), wanted, toggles=False) is None:
                return True
        return not self._uses_background()

    # ---- a lesson's toggles ----

    def follow(self, scene: Scene, lens: Lens) -> None:
        """Called with the scene shown, each frame: when what its toggles reach changed (a lesson opened, a term
        or a light switched), warm the variants one toggle away from it from now on."""
        self._collect()  # also ends an idle background process (it wakes the app to have this called)
        key = toggle_key(scene, lens)
        if key != self._lesson_key:
            self._lesson_key = key
            self._lesson, self._lesson_job = (scene.copy(), shown_as(lens)), None

    @property
    def pending(self) -> bool:
        """Whether some of the lesson's variants are still to be made ready here."""
        return self._lesson is not None

    def step(self, seconds: float = WARM_SECONDS_PER_FRAME) -> bool:
        """Ready the lesson's variants on this (the GL) thread for about `seconds` (one variant at least): from
        Mesa's cache once the background process has filled it, else compiled here. Returns True if another
        frame should come for more; False when done, or while the background process works (it wakes the app)."""
        if self._lesson is None:
            return False
        scene, lens = self._lesson
        if self._uses_background():
            if self._lesson_job is None:
                variants = [v for v in variants_to_warm(scene, lens) if v not in self.renderer.variants]
                if not variants:
                    self._lesson = None
                    return False
                self._lesson_job = self._send(scene, lens, variants, toggles=True)
            if self._lesson_job is not None and self._uses_background() and not self._job_done(self._lesson_job):
                return False
        left = self.renderer.warm(scene, lens, seconds)
        if left == 0:
            self._lesson = None
        return left > 0

    @property
    def process_running(self) -> bool:
        """Whether a background process is there now (started on first need, ended when idle)."""
        return self._process is not None and self._process.poll() is None

    def release(self) -> None:
        """End the background process (it ends by itself at the end of its input)."""
        self.wake = lambda: None  # the window is about to go
        self._end_process(wait=True)
