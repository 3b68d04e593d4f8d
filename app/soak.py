"""`python -m app.soak [--minutes N]`: random edits for N minutes, reporting memory and GPU objects.

A soak, not a test: it runs what a long lesson does (edits through the UI-free actions and the undo
history, renders at changing sizes and shadings, probes, readouts, opening presets, the session
autosave) headless on EGL, and prints the process's resident memory and the renderer's GPU objects every
few seconds. Both should stay flat after the warm-up; a line that keeps growing is a leak.
"""

from __future__ import annotations

import argparse
import random
import tempfile
import time
from pathlib import Path

import numpy as np

from app.core import actions, analysis, presets
from app.core.document import Document
from app.core.model import OBJECTS, SHADINGS, TESSELLATION_RANGE
from app.core.resources import presets_dir
from app.core.state import LabState, Lens, Pin


def resident_mib() -> float:
    """This process's resident memory (Linux /proc; 0 elsewhere)."""
    try:
        pages = int(Path("/proc/self/statm").read_text().split()[1])
    except (OSError, IndexError, ValueError):
        return 0.0
    import resource

    return pages * resource.getpagesize() / 2**20


def random_edit(state: LabState, rng: random.Random, lessons: list[Path]) -> str:
    """One edit a teacher could make, through the same code paths as the panel and the menus."""
    scene = state.scene
    choice = rng.randrange(8)
    if choice == 0:
        scene.material.front.shininess = rng.uniform(0.0, 128.0)
    elif choice == 1:
        light = scene.lights[rng.randrange(8)]
        light.enabled = not light.enabled
        light.diffuse = [rng.uniform(-0.5, 1.5) for _ in range(3)] + [1.0]
    elif choice == 2:
        scene.shape.kind = rng.choice(OBJECTS)
        scene.shape.tessellation = rng.randint(*TESSELLATION_RANGE)
    elif choice == 3:
        scene.view.shading = rng.choice(SHADINGS)
    elif choice == 4:
        actions.undo(state) if rng.random() < 0.5 else actions.redo(state)
        return "undo/redo"
    elif choice == 5:
        actions.open_preset(state, rng.choice(lessons), shipped=True)
        return "open"
    elif choice == 6:
        scene.lights[0].spot_cutoff = rng.choice([180.0, rng.uniform(0.0, 90.0)])
    else:
        scene.camera.eye = [rng.uniform(-6, 6), rng.uniform(-6, 6), rng.uniform(2, 6)]
    state.document.commit_edit()
    return "edit"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m app.soak", description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=2.0, help="how long to run (default 2)")
    parser.add_argument("--report-seconds", type=float, default=10.0, help="time between reports (default 10)")
    args = parser.parse_args(argv)

    from app.gpu.offscreen import headless_renderer

    rng = random.Random(1)
    lessons = presets.preset_files(presets_dir() / "lessons")
    with tempfile.TemporaryDirectory() as home, headless_renderer() as renderer:
        state = LabState(Document(Path(home)))
        sizes = [(320, 240), (640, 360), (800, 600), (1280, 720)]
        target = renderer.create_target(sizes[0])
        edits = frames = 0
        start = next_report = time.monotonic()
        print("seconds  edits  frames  resident MiB  meshes  targets")
        while time.monotonic() - start < args.minutes * 60:
            random_edit(state, rng, lessons)
            edits += 1
            if rng.random() < 0.1:  # the window was resized
                renderer.release_target(target)
                target = renderer.create_target(rng.choice(sizes))
            renderer.render_to_target(state.scene, target, Lens())
            frames += 1
            hit = renderer.probe_hit(state.scene, target.size, (target.size[0] // 2, target.size[1] // 2))
            if hit is not None:
                analysis.readout(state.scene, hit.position, hit.normal, hit.face)
                analysis.pinned_readout(state.scene, Pin(list(np.zeros(3)), [0.0, 0.0, 1.0], "front"))
            now = time.monotonic()
            if now >= next_report:
                print(f"{now - start:7.0f}  {edits:5}  {frames:6}  {resident_mib():12.1f}  "
                      f"{renderer.cached_mesh_count:6}  {renderer.target_count:7}", flush=True)
                next_report = now + args.report_seconds
        renderer.release_target(target)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
