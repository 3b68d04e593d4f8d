"""The background shader compiler: a process of its own that compiles lighting variants on a headless EGL
context, so that Mesa's on-disk shader cache holds them before the app's GL thread asks for them.

`python -m app.gpu.precompile [IDLE_SECONDS]` reads one job a line on stdin (JSON: {"id", "preset", "shading",
"factor_view", "toggles"}) and writes the job's id on stdout when it is done. A job compiles and draws once the
variant that draws the preset (a thumbnail's), or, with "toggles", every variant one toggle away
(Renderer.warm). After IDLE_SECONDS (default 60) with no job it writes "idle" and goes on waiting:
the app, if it has no job out, then closes its input and the process ends, its memory (about 120 MiB, most
of it the GL context) given back; the app starts another when it next needs one. The app, not this process,
decides, so a job on its way is never lost. The app
then finds each in Mesa's cache in a few milliseconds instead of compiling it for 50–200 ms on its own
thread (app/ui/warmup.py). Its own process: a GL context on another thread of the app would share the
app's GLX state (and EGL then GLX in one process is fatal, docs/setup-notes).
"""

from __future__ import annotations

import contextlib
import json
import os
import queue
import sys
import threading

from app.core import presets
from app.core.model import SHADINGS
from app.core.state import FactorView, Lens

FACTOR_VIEWS: tuple[FactorView, ...] = ("attenuation", "spot")


def job_lens(job: dict[str, object]) -> Lens:
    """The lens a job draws with: the object alone, in the job's shading and factor view (a JSON job's strings,
    each one of the names the app writes, app/ui/warmup.py; none: the scene's shading, no factor alone)."""
    shading = next((name for name in SHADINGS if name == job.get("shading")), None)
    factor_view = next((name for name in FACTOR_VIEWS if name == job.get("factor_view")), None)
    return Lens(show_lights=False, shading=shading, factor_view=factor_view)


WARM_SLICE_SECONDS = 0.1  # a lesson's warm-up gives way to a thumbnail's job this often
IDLE_SECONDS = 60.0  # no job for this long: say "idle" (app/ui/warmup.py may then end this process)


def _read_jobs(jobs: queue.PriorityQueue[tuple[bool, int, dict[str, object]]]) -> None:
    """Queue each job line as it comes: thumbnails' jobs (one variant each) before lessons' (dozens)."""
    for line in sys.stdin:
        if line.strip():
            job = json.loads(line)
            jobs.put((bool(job.get("toggles")), int(job["id"]), job))
    jobs.put((True, sys.maxsize, {}))  # the end of the input: the last job


def main(idle_seconds: float = IDLE_SECONDS) -> int:
    from app.gpu.offscreen import headless_renderer

    with contextlib.suppress(OSError):
        os.nice(10)  # the UI's thread comes first on a 2-core laptop
    jobs: queue.PriorityQueue[tuple[bool, int, dict[str, object]]] = queue.PriorityQueue()
    threading.Thread(target=_read_jobs, args=(jobs,), daemon=True).start()
    with headless_renderer() as renderer:
        target = renderer.create_target((8, 8))  # the viewport's and the thumbnails' formats
        said_idle = False
        while True:
            try:
                toggles, job_id, job = jobs.get(timeout=None if said_idle else idle_seconds)
            except queue.Empty:
                print("idle", flush=True)
                said_idle = True
                continue
            said_idle = False
            if not job:
                return 0
            try:
                scene = presets.loads(str(job["preset"]))
                lens = job_lens(job)
                if toggles:
                    if renderer.warm(scene, lens, WARM_SLICE_SECONDS) > 0:
                        jobs.put((toggles, job_id, job))  # more later, after any thumbnail's job
                        continue
                else:
                    renderer.render_to_target(scene, target, lens)
                    renderer.ctx.finish()
            except Exception as error:  # noqa: BLE001 — a job that fails is compiled by the app itself
                print(f"{job_id} failed: {error}", file=sys.stderr, flush=True)
            print(job_id, flush=True)


if __name__ == "__main__":
    raise SystemExit(main(*(float(argument) for argument in sys.argv[1:2])))
