"""Import a real GL program's frame as a scene: run it under apitrace (`apitrace trace`), stop it once the frame
is recorded, read the trace's calls (`apitrace pickle`) and GL's state at each draw group (`glretrace -D`), and
write a version-4 preset with each captured mesh as an OBJ file beside it.

Not the pure core: this module runs programs. app/core/gl_trace.py cuts the frame into draw groups and captures
their vertices; app/core/trace_scene.py makes the scene.

apitrace's tracer writes its trace when the program ends (it flushes on a signal too), so a frame is known to be
recorded only after the program is stopped: the program runs, is stopped after a wait (SIGTERM to the traced
program, on which the tracer writes its file; SIGKILL only for what is still running after STOP_GRACE), and
runs again with twice the wait while its trace holds fewer frames than asked for, until --timeout.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import json
import os
import pickle
import re
import shutil
import signal
import subprocess
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from app.core import gl_trace, presets, trace_scene
from app.core.files import one_line
from app.core.i18n import N_, _, ngettext

DEFAULT_TIMEOUT = 30.0
FIRST_WAIT = 1.0  # seconds a program runs before it is stopped, doubled while the frame is not yet recorded
STOP_GRACE = 5.0  # seconds between SIGTERM (the tracer writes its file) and SIGKILL of what is left
DUMP_WORKERS = 2
GLX_DOUBLEBUFFER = 5
INSTALL_APITRACE = N_("apitrace is not installed; install it (Debian, Ubuntu: sudo apt install apitrace) and "
                       "import again")


class GLImportError(Exception):
    """An import that writes nothing: str(error) is one line that says what to do."""

    def __init__(self, message: str) -> None:
        super().__init__(one_line(message))


@dataclass
class ImportResult:
    preset: Path
    mesh_files: list[Path]
    not_carried: list[str]
    objects: int
    window: tuple[int, int]
    seconds: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class _Tools:
    apitrace: str
    glretrace: str


def tools() -> _Tools:
    """apitrace and glretrace on PATH, else GLImportError with how to install them."""
    apitrace, glretrace = shutil.which("apitrace"), shutil.which("glretrace")
    if apitrace is None or glretrace is None:
        raise GLImportError(_(INSTALL_APITRACE))
    return _Tools(apitrace, glretrace)


@contextlib.contextmanager
def display() -> Iterator[str]:
    """The X display to run on: $DISPLAY where set, else an Xvfb of our own for the block (-noreset: a server
    resets when its last client leaves, and would refuse glretrace while the traced program's exit resets it)."""
    current = os.environ.get("DISPLAY")
    if current:
        yield current
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise GLImportError(_("there is no display ($DISPLAY is not set) and no Xvfb to make one; run this on a "
                              "desktop, or install Xvfb (Debian, Ubuntu: sudo apt install xvfb)"))
    read, write = os.pipe()
    server = subprocess.Popen([xvfb, "-displayfd", str(write), "-screen", "0", "1920x1200x24", "-nolisten", "tcp",
                               "-noreset"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    os.close(write)
    try:
        with os.fdopen(read) as pipe:
            number = pipe.readline().strip()
        if not number:
            raise GLImportError(_("Xvfb did not start; check that it runs (Xvfb :99) or set DISPLAY to a display"))
        yield f":{number}"
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(server.pid, signal.SIGTERM)
        with contextlib.suppress(subprocess.TimeoutExpired):
            server.wait(timeout=10)


class Pointer(int):
    """An address as apitrace pickles it (unpickle.Pointer): a number here."""


class _NoClasses(pickle.Unpickler):
    """apitrace's pickles hold numbers, strings, bytes, lists, tuples and its Pointer: refuse anything else."""

    def find_class(self, module: str, name: str) -> Any:
        if (module, name) == ("unpickle", "Pointer"):
            return Pointer
        raise pickle.UnpicklingError(f"unexpected {module}.{name} in apitrace's output")


def read_calls(apitrace: str, trace: Path) -> tuple[list[gl_trace.Call], str]:
    """The trace's calls, and the traced program's name (apitrace's `process.name`)."""
    result = subprocess.run([apitrace, "pickle", str(trace)], capture_output=True, timeout=300, check=False)
    records = []
    stream = io.BytesIO(result.stdout)
    while stream.tell() < len(result.stdout):
        try:
            records.append(_NoClasses(stream).load())
        except (EOFError, pickle.UnpicklingError):
            break
    if result.returncode != 0 and not records:
        message = result.stderr.decode(errors="replace").strip().splitlines()
        raise GLImportError(_("{trace}: apitrace cannot read it ({said}); give a trace made by apitrace trace").format(
            trace=trace, said=message[-1] if message else _("no trace")))
    name = ""
    head = subprocess.run([apitrace, "dump", "--calls=0", str(trace)], capture_output=True, timeout=60,
                          check=False).stdout.decode(errors="replace")
    match = re.search(r'process\.name = "([^"]*)"', head)
    if match:
        name = Path(match.group(1)).name
    return gl_trace.calls_from_pickle(r for r in records if isinstance(r, tuple) and len(r) >= 3), name


def double_buffered(calls: Sequence[gl_trace.Call]) -> bool:
    """Whether the program asked for a double-buffered visual (GLX_DOUBLEBUFFER in glXChooseFBConfig's or
    glXChooseVisual's list); without either (EGL, a trace without them), whether it ever swaps."""
    for call in calls:
        if call.name in ("glXChooseFBConfig", "glXChooseVisual"):
            attributes = [int(v) for v in (call.args.get("attribList") or []) if isinstance(v, int)]
            if call.name == "glXChooseVisual":
                return GLX_DOUBLEBUFFER in attributes
            pairs = dict(zip(attributes[0::2], attributes[1::2], strict=False))
            return bool(pairs.get(GLX_DOUBLEBUFFER, 0))
    return any(call.name in gl_trace.FRAME_END_DOUBLE for call in calls)


def _session(sid: int) -> list[int]:
    """The processes of session `sid` (what the program started, the program and apitrace), from /proc."""
    members = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii", errors="replace") as stat:
                fields = stat.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":  # fields after the name: state, ppid, pgrp, session
            members.append(int(entry))
    return members


def _stop(process: subprocess.Popen[bytes]) -> None:
    """Stop the program and everything it started (its own session). The program gets SIGTERM, on which
    apitrace's tracer writes its file; apitrace itself is left to end when the program has (signalled with
    it, it returns at once, and SIGKILL then would cut the tracer's writing short). What is left after
    STOP_GRACE gets SIGKILL."""
    if process.poll() is None:
        others = [pid for pid in _session(process.pid) if pid != process.pid]
        for pid in others or [process.pid]:  # apitrace alone: the program is not started yet
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGTERM)
    deadline = time.monotonic() + STOP_GRACE
    while time.monotonic() < deadline:
        if process.poll() is not None and not _session(process.pid):
            return
        time.sleep(0.02)
    for pid in [*_session(process.pid), process.pid]:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    with contextlib.suppress(subprocess.TimeoutExpired):
        process.wait(timeout=5)


def trace_program(argv: Sequence[str], trace: Path, frame: int, timeout: float, on_display: str,
                  progress: Callable[[str], None] | None = None) -> list[gl_trace.Call]:
    """Run `argv` under apitrace until its trace holds frame `frame`; the trace's calls."""
    program = argv[0]
    if shutil.which(program) is None:
        raise GLImportError(_("{program}: no such program; give its path (./{program} for one in this folder)").format(
            program=program))
    found = tools()
    started = time.monotonic()
    wait = FIRST_WAIT
    environment = {**os.environ, "DISPLAY": on_display}
    made_context = drew = False  # in any run so far: what a timeout's message says
    while True:
        left = timeout - (time.monotonic() - started)
        wait = min(wait, max(0.1, left))
        with contextlib.suppress(FileNotFoundError):
            trace.unlink()
        if progress:
            progress(_("running {name} under apitrace for {seconds:.0f} s").format(name=Path(program).name,
                                                                                    seconds=wait))
        with tempfile.TemporaryFile() as output:
            process = subprocess.Popen([found.apitrace, "trace", "-o", str(trace), *argv], env=environment,
                                       stdin=subprocess.DEVNULL, stdout=output, stderr=output,
                                       start_new_session=True)
            try:
                process.wait(timeout=wait)
                exited = True
            except subprocess.TimeoutExpired:
                exited = False
            _stop(process)
            output.seek(0)
            said = output.read().decode(errors="replace")
        calls = read_calls(found.apitrace, trace)[0] if trace.exists() and trace.stat().st_size > 16 else []
        double = double_buffered(calls)
        if gl_trace.frames_in(calls, double) >= frame:
            return calls
        made_context = made_context or gl_trace.has_context(calls)
        drew = drew or gl_trace.first_draw_call(calls) is not None
        name = Path(program).name
        if exited:
            code = process.returncode
            if not gl_trace.has_context(calls):
                if code < 0 or code > 128 or "caught signal" in said:
                    raise GLImportError(_("{name} crashed ({signal}) before making a GL context; run it on its "
                                          "own to see why").format(name=name, signal=_signal_name(code)))
                raise GLImportError(_("{name} ended (exit code {code}) without making a GL context: it is not a GL "
                                      "program, or it failed to start (run it on its own to see why)").format(
                    name=name, code=code))
            if code != 0 and not (code < 0 and -code == signal.SIGTERM):
                raise GLImportError(_("{name} crashed ({signal}) before finishing frame {frame}; run it on its own "
                                      "to see why").format(name=name, signal=_signal_name(code), frame=frame))
            frames = gl_trace.frames_in(calls, double)
            raise GLImportError(ngettext("{name} ended after {count} frame, before frame {frame}; ask for an earlier "
                                         "--frame",
                                         "{name} ended after {count} frames, before frame {frame}; ask for an "
                                         "earlier --frame", frames).format(name=name, count=frames, frame=frame))
        if timeout - (time.monotonic() - started) < min(FIRST_WAIT, timeout / 4):
            hint = " " + _("(it drew but never swapped buffers or flushed)") if drew else ""
            if made_context:
                message = _("{name} ran for {seconds:g} s without finishing frame {frame}{hint}; give it more time "
                            "with --timeout, or check that it draws")
            else:
                message = _("{name} ran for {seconds:g} s without finishing making a GL context{hint}; give it "
                            "more time with --timeout, or check that it draws")
            raise GLImportError(message.format(name=name, seconds=timeout, frame=frame, hint=hint))
        wait *= 2


def _signal_name(code: int) -> str:
    number = -code if code < 0 else code - 128
    with contextlib.suppress(ValueError):
        return signal.Signals(number).name
    return _("exit code {code}").format(code=code)


def dump_state(glretrace: str, trace: Path, call: int, on_display: str) -> dict[str, Any]:
    """GL's state after call `call` as glretrace dumps it: its "parameters" (glGet's values by GL name)."""
    result = subprocess.run([glretrace, "-D", str(call), str(trace)], capture_output=True, timeout=120,
                            env={**os.environ, "DISPLAY": on_display}, check=False)
    try:
        data = json.loads(result.stdout.decode("utf-8", errors="replace"), strict=False)
    except json.JSONDecodeError:
        said = result.stderr.decode(errors="replace").strip().splitlines()
        raise GLImportError(_("glretrace cannot replay the trace up to call {call} ({said}); replay it with "
                              "glretrace to see why").format(call=call, said=said[-1] if said else _("no output"))
                            ) from None
    parameters: dict[str, Any] = data.get("parameters", {})
    framebuffer = data.get("framebuffer", {})
    image = next((v for v in framebuffer.values() if isinstance(v, dict) and "__width__" in v), None)
    if image is not None:
        parameters["_window"] = [int(image["__width__"]), int(image["__height__"])]
    return parameters


def import_calls(calls: list[gl_trace.Call], trace: Path, name: str, output: Path, frame: int, on_display: str,
                 progress: Callable[[str], None] | None = None) -> ImportResult:
    """Make the scene of frame `frame` of a trace's calls and write it to `output` (with its mesh files)."""
    timings: dict[str, float] = {}
    started = time.monotonic()
    lists, executed = gl_trace.display_lists(calls)
    double = double_buffered(calls)
    frame_calls, complete = gl_trace.frame_calls(executed, frame, double)
    if not complete:
        frames = gl_trace.frames_in(executed, double)
        raise GLImportError(ngettext("the trace holds {count} frame, not frame {frame}; ask for an earlier --frame",
                                     "the trace holds {count} frames, not frame {frame}; ask for an earlier --frame",
                                     frames).format(count=frames, frame=frame))
    if not gl_trace.has_context(calls):
        raise GLImportError(_("the trace has no GL context: the program made none"))
    first = frame_calls[0].no
    before = [c for c in executed if c.no < first]
    groups, problems = gl_trace.draw_groups(frame_calls, lists)
    if not groups and problems:
        raise GLImportError(_("{name} draws nothing in frame {frame} that import reads; {problem}").format(
            name=name or _("the program"), frame=frame, problem=problems[0]))
    if not groups:
        raise GLImportError(_("{name} draws nothing in frame {frame} (no glBegin or glDraw* call); check that it "
                              "draws, or ask for another --frame").format(name=name or _("the program"), frame=frame))
    if progress:
        progress(ngettext("reading GL's state at {count} draw group", "reading GL's state at {count} draw groups",
                          len(groups)).format(count=len(groups)))
    found = tools()
    state_calls = sorted({group.state_call for group in groups})
    with ThreadPoolExecutor(DUMP_WORKERS) as pool:
        dumped = list(pool.map(lambda call: dump_state(found.glretrace, trace, call, on_display), state_calls))
    dumps = dict(zip(state_calls, dumped, strict=True))
    timings["state"] = time.monotonic() - started
    starts = {call: (dumps[call].get("GL_CURRENT_COLOR", [1, 1, 1, 1]), dumps[call].get("GL_CURRENT_NORMAL",
                                                                                          [0, 0, 1]))
              for call in state_calls}
    gl_trace.capture(frame_calls, groups, starts, lists, before)
    try:
        imported = trace_scene.build(groups, dumps, f"{name or 'GL program'}, frame {frame}", problems)
    except ValueError:
        raise GLImportError(_("{name} draws no triangles in frame {frame} (only points or lines, which Lighting Lab "
                              "does not draw)").format(name=name or _("the program"), frame=frame)) from None
    window = next((d["_window"] for d in dumps.values() if "_window" in d), None)
    if window and imported.scene.camera.viewport and list(window) != imported.scene.camera.viewport:
        width, height = imported.scene.camera.viewport[:2]
        imported.not_carried.append(_("the viewport ({width}×{height}) is not the window ({window_width}×"
                                      "{window_height}); the scene is drawn at the viewport's size").format(
            width=width, height=height, window_width=window[0], window_height=window[1]))
    result = write(imported, output)
    timings["total"] = time.monotonic() - started
    result.seconds = timings
    return result


def write(imported: trace_scene.ImportedScene, output: Path) -> ImportResult:
    """Write the preset and its mesh files (OUT-1.obj, … beside it; equal meshes share a file) all or nothing:
    the mesh files are written to temporary names first, the preset last (presets.save checks the mesh files)."""
    folder = output.parent if str(output.parent) else Path(".")
    stem = output.stem
    files: dict[str, str] = {}  # content hash → file name
    texts: dict[str, str] = {}
    for item in imported.objects:
        digest = hashlib.sha256()
        for array in (item.mesh.positions, item.mesh.normals, item.mesh.indices, item.colors):
            digest.update(b"-" if array is None else np.ascontiguousarray(array).tobytes())
        key = digest.hexdigest()
        if key not in files:
            files[key] = f"{stem}-{len(files) + 1}.obj"
            texts[files[key]] = obj_text(item.mesh, item.colors)
        item.file_name = item.item.shape.path = files[key]
    scene = imported.scene
    count = len(imported.objects)
    # The notes are in the language the import ran in, as its not-carried lines are.
    if imported.scene.view.shading == "flat":
        first = ngettext("Imported from the program's frame by lighting-lab import: {count} object, shaded flat, as "
                         "glShadeModel(GL_FLAT) draws it.",
                         "Imported from the program's frame by lighting-lab import: {count} objects, shaded flat, "
                         "as glShadeModel(GL_FLAT) draws it.", count)
    else:
        first = ngettext("Imported from the program's frame by lighting-lab import: {count} object, lit per vertex, "
                         "as GL 1.x/2.1 draws it.",
                         "Imported from the program's frame by lighting-lab import: {count} objects, lit per "
                         "vertex, as GL 1.x/2.1 draws it.", count)
    notes = [first.format(count=count)]
    if imported.not_carried:
        notes.append(_("Not carried:"))
        notes += [f"- {line}" for line in imported.not_carried]
    scene.notes = "\n".join(notes)
    written: list[Path] = []
    temporary: list[Path] = []
    try:
        for file_name, text in texts.items():
            handle, name = tempfile.mkstemp(prefix=f".{file_name}.", dir=folder)
            with os.fdopen(handle, "w", encoding="utf-8") as stream:
                stream.write(text)
            temporary.append(Path(name))
        for path, (file_name, _text) in zip(temporary, texts.items(), strict=True):
            os.replace(path, folder / file_name)
            written.append(folder / file_name)
        temporary.clear()
        presets.save(scene, output)
    except (OSError, presets.PresetError) as error:
        for path in temporary + written:
            with contextlib.suppress(OSError):
                path.unlink()
        raise GLImportError(str(error)) from error
    return ImportResult(output, written, imported.not_carried, len(imported.objects), imported.window)


def obj_text(mesh: Any, colors: np.ndarray | None) -> str:
    """A mesh as Wavefront OBJ: v (with r g b where the vertices have their own colours), vn, and f v//vn,
    every number as the float32 GL received (9 significant digits read back to the same float32)."""
    lines = ["# captured by lighting-lab import"]
    positions = np.asarray(mesh.positions, dtype=np.float32)
    if colors is not None:
        rgb = np.asarray(colors, dtype=np.float32)[:, :3]
        lines += [f"v {x:.9g} {y:.9g} {z:.9g} {r:.9g} {g:.9g} {b:.9g}"
                  for (x, y, z), (r, g, b) in zip(positions.tolist(), rgb.tolist(), strict=True)]
    else:
        lines += [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions.tolist()]
    lines += [f"vn {x:.9g} {y:.9g} {z:.9g}" for x, y, z in np.asarray(mesh.normals, dtype=np.float32).tolist()]
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in mesh.indices.tolist()]
    return "\n".join(lines) + "\n"


def import_program(argv: Sequence[str], output: Path, frame: int = 1, timeout: float = DEFAULT_TIMEOUT,
                   progress: Callable[[str], None] | None = None) -> ImportResult:
    """Run `argv` under apitrace, take frame `frame`, write the scene to `output`."""
    if frame < 1:
        raise GLImportError(_("--frame {frame}: frames count from 1 (the first)").format(frame=frame))
    tools()
    with tempfile.TemporaryDirectory(prefix="lighting-lab-import-") as work, display() as on_display:
        trace = Path(work) / "program.trace"
        started = time.monotonic()
        calls = trace_program(list(argv), trace, frame, timeout, on_display, progress)
        traced = time.monotonic() - started
        result = import_calls(calls, trace, Path(argv[0]).name, output, frame, on_display, progress)
        result.seconds["trace"] = traced
        return result


def import_trace(trace: Path, output: Path, frame: int = 1,
                 progress: Callable[[str], None] | None = None) -> ImportResult:
    """Import frame `frame` of a trace made by `apitrace trace` elsewhere."""
    if frame < 1:
        raise GLImportError(_("--frame {frame}: frames count from 1 (the first)").format(frame=frame))
    found = tools()
    if not trace.is_file():
        raise GLImportError(_("{trace}: no such trace file; give the .trace file apitrace trace wrote").format(
            trace=trace))
    calls, name = read_calls(found.apitrace, trace)
    if not calls:
        raise GLImportError(_("{trace}: the trace holds no calls (the program was stopped before its first, or the "
                              "file is cut short); trace the program again").format(trace=trace))
    with display() as on_display:
        return import_calls(calls, trace, name, output, frame, on_display, progress)
