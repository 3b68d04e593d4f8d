"""`lighting-lab import` against real GL programs: each program of tests/import_programs is imported as a user
types it (`python -m app import -o OUT.json -- PROGRAM`, under apitrace, on the module's Xvfb), the preset
rendered per vertex at the program's own window size, and the picture compared with the frame the program
draws itself (tests/gl_programs.py). The refusals (a crash, no GL, nothing drawn, a frame that never ends, no
apitrace) give exit 2, one line on stderr, no files and no process left behind.
Needs cc, freeglut3-dev, libglu1-mesa-dev, xvfb and apitrace; missing, they fail the tests where
LIGHTING_LAB_REQUIRE_REFERENCE=1 (CI), and skip them elsewhere.
"""

from __future__ import annotations

import functools
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from app.core.files import write_png
from tests.conftest import REPO
from tests.gl_programs import compile_programs, display_environment, own_frame, processes_of, read_picture
from tests.toolchain import toolchain_unavailable, xvfb_display

pytestmark = pytest.mark.gl

SHARE_WITHIN = 0.99  # of all the frame's pixels
TOLERANCE = 2  # of 255, per channel


@dataclass(frozen=True)
class Compared:
    """A program whose frame the import must draw: its window size and its lit and unlit draw groups."""

    size: tuple[int, int]
    lit: int
    unlit: int = 0


COMPARED = {
    "glut_shapes": Compared((400, 300), lit=5),
    "glu_quadrics": Compared((320, 240), lit=4),
    "immediate": Compared((400, 300), lit=6, unlit=1),
    "arrays": Compared((400, 300), lit=5),
    "buffers": Compared((320, 240), lit=3),
    "two_sided": Compared((400, 300), lit=3),
    "teapots": Compared((400, 450), lit=24),
    "look_at_on_projection": Compared((320, 240), lit=1),  # carried as the projection matrix ("matrix")
}
# program → the import's extra arguments; each is refused
REFUSED = {"crashes": [], "no_gl": [], "clears_only": [], "never_finishes": ["--timeout", "3"]}
# what unsupported.c draws that the scene cannot carry: a word each of its stderr lines may use for it
UNSUPPORTED = {"texture": ("textur",), "fog": ("fog",), "blending": ("blend",), "lit lines": ("line",)}


@pytest.fixture(scope="module")
def programs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    if shutil.which("apitrace") is None:
        toolchain_unavailable("apitrace is not installed (Debian: apt install apitrace)")
    return compile_programs(tmp_path_factory.mktemp("import_programs"))


@pytest.fixture(scope="module")
def display(programs: dict[str, Path]) -> Iterator[str]:
    with xvfb_display() as number:
        yield number


def lighting_lab(args: list[str], cwd: Path, env: dict[str, str], timeout: float = 120
                 ) -> subprocess.CompletedProcess[str]:
    """`python -m app ARGS` from this checkout, started in `cwd`."""
    env = dict(env, PYTHONPATH=os.pathsep.join([str(REPO), *filter(None, [env.get("PYTHONPATH")])]))
    return subprocess.run([sys.executable, "-m", "app", *args], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)


def import_into(folder: Path, program: Path, env: dict[str, str], *options: str
                ) -> tuple[Path, subprocess.CompletedProcess[str]]:
    """`import -o folder/scene.json [options] -- program`, run from an empty folder beside it: (OUT, result)."""
    folder.mkdir()
    (folder.parent / "cwd").mkdir(exist_ok=True)
    out = folder / "scene.json"
    return out, lighting_lab(["import", "-o", str(out), *options, "--", str(program)], folder.parent / "cwd", env)


@pytest.fixture(scope="module")
def imports(programs: dict[str, Path], display: str, tmp_path_factory: pytest.TempPathFactory
            ) -> Callable[[str], tuple[Path, subprocess.CompletedProcess[str]]]:
    """Each compared program imported once, when a test first asks: name → (OUT.json, the import's result)."""

    @functools.cache
    def imported(name: str) -> tuple[Path, subprocess.CompletedProcess[str]]:
        return import_into(tmp_path_factory.mktemp(name) / "out", programs[name], display_environment(display))

    return imported


def lines(text: str) -> list[str]:
    return [line for line in text.splitlines() if line.strip()]


def compare(own: np.ndarray, rendered: np.ndarray) -> tuple[float, str]:
    """(share of all pixels within TOLERANCE on every channel, a report of the worst pixels)."""
    assert own.shape == rendered.shape, f"the render is {rendered.shape}, the program's frame {own.shape}"
    difference = np.abs(own.astype(int) - rendered.astype(int)).max(axis=2)
    share = float((difference <= TOLERANCE).mean())
    worst = np.argsort(difference, axis=None)[::-1][:8]
    rows, columns = np.unravel_index(worst, difference.shape)
    report = "; ".join(f"(x {x}, y {y}): program {tuple(own[y, x])} import {tuple(rendered[y, x])}"
                       for y, x in zip(rows.tolist(), columns.tolist(), strict=True))
    off = difference > TOLERANCE
    if off.any():
        ys, xs = np.nonzero(off)
        report += f"; pixels off lie in x {xs.min()}–{xs.max()}, y {ys.min()}–{ys.max()}"
    return share, report


def render(preset: Path, size: tuple[int, int], png: Path, env: dict[str, str]) -> np.ndarray:
    """`render PRESET --shading per_vertex --size WxH -o PNG`, read back."""
    result = lighting_lab(["render", str(preset), "--shading", "per_vertex", "--size", f"{size[0]}x{size[1]}",
                           "-o", str(png)], preset.parent, env)
    assert result.returncode == 0, result.stderr
    return read_picture(png)


def assert_draws_the_programs_frame(name: str, preset: Path, programs: dict[str, Path], display: str,
                                    tmp_path: Path) -> None:
    size = COMPARED[name].size
    own = own_frame(programs[name], display, tmp_path / f"{name}-program.ppm")
    assert own.shape == (size[1], size[0], 3), f"{name} draws {own.shape[1]}×{own.shape[0]}, not {size}"
    rendered = render(preset, size, tmp_path / f"{name}-import.png", display_environment(display))
    write_png(own, tmp_path / f"{name}-program.png")
    share, worst = compare(own, rendered)
    print(f"{name}: {share:.4%} of the pixels within {TOLERANCE}/255")
    assert share >= SHARE_WITHIN, (f"{name}: only {share:.3%} of the pixels within {TOLERANCE}/255 of the "
                                   f"program's own frame (pictures in {tmp_path}); worst: {worst}")


@pytest.mark.parametrize("name", COMPARED)
def test_the_import_draws_the_programs_own_frame(name: str, programs: dict[str, Path], display: str, imports,
                                                 tmp_path: Path) -> None:
    out, result = imports(name)
    assert result.returncode == 0, f"{name}: exit {result.returncode}: {result.stderr}"
    assert_draws_the_programs_frame(name, out, programs, display, tmp_path)


@pytest.mark.parametrize("name", COMPARED)
def test_the_preset_has_an_object_per_draw_group_its_meshes_beside_it_and_no_notice(name: str, imports) -> None:
    out, result = imports(name)
    assert result.returncode == 0, f"{name}: exit {result.returncode}: {result.stderr}"
    assert not lines(result.stderr), f"{name} draws only what the scene carries, yet: {result.stderr}"
    preset = json.loads(out.read_text(encoding="utf-8"))
    assert preset["format"] == "lighting-lab-preset" and preset["version"] == 4
    objects = preset["objects"]
    lit = [obj.get("lighting", True) for obj in objects]
    expected = COMPARED[name]
    assert (lit.count(True), lit.count(False)) == (expected.lit, expected.unlit), \
        f"{name}: {lit.count(True)} lit and {lit.count(False)} unlit objects: {[obj.get('name') for obj in objects]}"
    meshes = [obj["shape"]["path"] for obj in objects if obj["shape"]["kind"] == "mesh_file"]
    for mesh in meshes:
        path = out.parent / mesh
        assert path.is_file() and path.parent == out.parent and path.name.startswith(out.stem), \
            f"{name}: the mesh file {mesh!r} is not a file named after {out.name} beside it"
    written = {path.name for path in out.parent.iterdir()}
    assert written <= {out.name, *(Path(mesh).name for mesh in meshes),
                       *(Path(mesh).with_suffix(".mtl").name for mesh in meshes)}, written


def test_a_gluLookAt_on_the_projection_stack_is_carried_as_the_projection_matrix(imports) -> None:
    out, result = imports("look_at_on_projection")
    assert result.returncode == 0, result.stderr
    projection = json.loads(out.read_text(encoding="utf-8"))["camera"]["projection"]
    assert projection["kind"] == "matrix" and len(projection["matrix"]) == 16


def test_a_trace_made_earlier_imports_the_same(programs: dict[str, Path], display: str, tmp_path: Path) -> None:
    """apitrace trace PROGRAM, stopped with SIGINT once its first frame is drawn (apitrace writes the trace out
    then), then `import TRACE.trace -o OUT.json`."""
    trace = tmp_path / "glut_shapes.trace"
    tracing = subprocess.Popen(["apitrace", "trace", "-o", str(trace), str(programs["glut_shapes"])],
                               env=display_environment(display), stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    try:
        time.sleep(2.0)
        for pid in processes_of(programs["glut_shapes"], grace_s=0):
            os.kill(pid, signal.SIGINT)
        tracing.wait(timeout=30)
    finally:
        if tracing.poll() is None:
            tracing.kill()
            tracing.wait()
    out = tmp_path / "out" / "scene.json"
    out.parent.mkdir()
    result = lighting_lab(["import", str(trace), "-o", str(out)], tmp_path, display_environment(display))
    assert result.returncode == 0, result.stderr
    assert_draws_the_programs_frame("glut_shapes", out, programs, display, tmp_path)


def test_what_the_scene_cannot_carry_is_named_on_stderr_and_in_the_notes(programs: dict[str, Path],
                                                                          tmp_path: Path) -> None:
    """unsupported.c, imported with no DISPLAY (the importer starts its own Xvfb): its lit sphere is carried,
    and its texture, fog, blending and lit lines are each one line on stderr and named in the notes."""
    env = {key: value for key, value in display_environment("").items() if key != "DISPLAY"}
    out, result = import_into(tmp_path / "out", programs["unsupported"], env)
    assert result.returncode == 0, result.stderr
    preset = json.loads(out.read_text(encoding="utf-8"))
    assert preset["version"] == 4
    assert any(obj.get("lighting", True) for obj in preset["objects"]), "the lit sphere is carried"
    said = [line.lower() for line in lines(result.stderr)]
    notes = preset.get("notes", "").lower()
    for feature, words in UNSUPPORTED.items():
        assert sum(any(word in line for word in words) for line in said) >= 1, f"no stderr line names {feature}"
        assert any(word in notes for word in words), f"the notes do not name {feature}: {notes!r}"
    assert not processes_of(programs["unsupported"])


@pytest.mark.parametrize("name", REFUSED)
def test_a_refused_program_leaves_one_line_and_nothing_behind(name: str, programs: dict[str, Path], display: str,
                                                              tmp_path: Path) -> None:
    started = time.monotonic()
    out, result = import_into(tmp_path / "out", programs[name], display_environment(display), *REFUSED[name])
    print(f"{name}: {time.monotonic() - started:.1f} s: {result.stderr.strip()}")
    assert result.returncode == 2, f"{name}: exit {result.returncode}: {result.stderr}"
    assert len(lines(result.stderr)) == 1, f"{name}: stderr is not one line: {result.stderr!r}"
    for folder in (out.parent, tmp_path / "cwd"):
        assert not any(folder.iterdir()), f"{name} leaves {sorted(path.name for path in folder.iterdir())}"
    assert not processes_of(programs[name]), f"{name} is still running"


def test_no_apitrace_is_refused_saying_how_to_install_it(programs: dict[str, Path], display: str,
                                                        tmp_path: Path) -> None:
    """PATH is an empty folder: no apitrace there."""
    (tmp_path / "bin").mkdir()
    env = dict(display_environment(display), PATH=str(tmp_path / "bin"))
    out, result = import_into(tmp_path / "out", programs["glut_shapes"], env)
    assert result.returncode == 2, result.stderr
    said = lines(result.stderr)
    assert len(said) == 1 and "apitrace" in said[0] and "apt install apitrace" in said[0], result.stderr
    assert not any(out.parent.iterdir()) and not any((tmp_path / "cwd").iterdir())
    assert not processes_of(programs["glut_shapes"])


def test_every_view_works_on_an_imported_scene_and_its_c_export_draws_the_frame_again(
        programs: dict[str, Path], display: str, imports, tmp_path: Path) -> None:
    """The student's own program, imported, in every view: the Probe at a pixel of one of its objects names that
    object and agrees with the picture; Decomposition, the student's rule, textbook Phong and A/B against an
    edited copy draw; and `export --c` gives a program that draws the program's frame again."""
    from tests.test_export import compile_program

    preset, result = imports("glut_shapes")
    assert result.returncode == 0, result.stderr
    size = COMPARED["glut_shapes"].size
    env = display_environment(display)
    plain = render(preset, size, tmp_path / "plain.png", env)
    lit = np.argwhere(np.abs(plain.astype(int) - plain[0, 0].astype(int)).sum(axis=2) > 30)
    y, x = (int(v) for v in lit[len(lit) // 2])
    probed = lighting_lab(["probe", str(preset), "--pixel", f"{x},{y}", "--shading", "per_vertex", "--json"],
                          tmp_path, env)
    assert probed.returncode == 0, probed.stderr
    report = json.loads(probed.stdout)
    assert report["object"] in range(COMPARED["glut_shapes"].lit) and len(report["M (rows)"]) == 4
    shown = np.round(np.array(report["shown"]) * 255).astype(int)
    assert np.abs(shown - plain[y, x].astype(int)).max() <= TOLERANCE, (shown, plain[y, x])

    scene = json.loads(preset.read_text(encoding="utf-8"))
    scene["objects"][0]["material"]["front"]["diffuse"] = [0.1, 0.9, 0.1, 1.0]
    edited = preset.parent / "edited.json"
    edited.write_text(json.dumps(scene), encoding="utf-8")
    pictures = {}
    for view in ("decomposition", "student-rule", "phong", "compare"):
        png = tmp_path / f"{view}.png"
        extra = ["--against", str(edited)] if view == "compare" else []
        drawn = lighting_lab(["render", str(preset), "--view", view, *extra, "--size", f"{size[0]}x{size[1]}",
                              "-o", str(png)], tmp_path, env)
        assert drawn.returncode == 0, (view, drawn.stderr)
        pictures[view] = read_picture(png)
        assert pictures[view].std() > 1.0, f"{view} drew a blank picture"
    for view in ("decomposition", "compare"):  # pictures of their own, not the plain frame again
        assert pictures[view].shape != plain.shape or (pictures[view] != plain).any(), view

    source, binary, frame = tmp_path / "again.c", tmp_path / "again", tmp_path / "again.ppm"
    exported = lighting_lab(["export", str(preset), "--c", str(source)], tmp_path, env)
    assert exported.returncode == 0, exported.stderr
    compile_program(source, binary)
    subprocess.run([str(binary), "--ppm", str(frame)], env=env, check=True, timeout=120, capture_output=True)
    share, report_text = compare(own_frame(programs["glut_shapes"], display, tmp_path / "own.ppm"),
                                 read_picture(frame))
    assert share >= SHARE_WITHIN, f"export --c draws {share:.2%} of the frame within 2/255: {report_text}"


def test_a_program_shaded_flat_imports_flat_and_draws_its_frame(programs: dict[str, Path], display: str,
                                                                 imports, tmp_path: Path) -> None:
    """glShadeModel(GL_FLAT) becomes the scene's flat shading, and the render (the scene's own shading, no
    --shading) gives each triangle its provoking vertex's colour as GL does: the polygon's first vertex, the
    quads' last."""
    preset, result = imports("flat")
    assert result.returncode == 0 and not lines(result.stderr), result.stderr
    scene = json.loads(preset.read_text(encoding="utf-8"))
    assert scene["view"]["shading"] == "flat" and "shaded flat" in scene["notes"]
    png = tmp_path / "flat.png"
    drawn = lighting_lab(["render", str(preset), "--size", "360x270", "-o", str(png)], tmp_path,
                         display_environment(display))
    assert drawn.returncode == 0, drawn.stderr
    share, report = compare(own_frame(programs["flat"], display, tmp_path / "own.ppm"), read_picture(png))
    assert share >= SHARE_WITHIN, f"{share:.2%} within 2/255: {report}"
    per_vertex = render(preset, (360, 270), tmp_path / "smooth.png", display_environment(display))
    assert compare(read_picture(png), per_vertex)[0] < SHARE_WITHIN  # smooth shading would draw another frame


def test_the_imported_camera_turns_around_the_programs_objects(imports) -> None:
    """The view stays the identity (a look-at from the origin down −z), and its target, which the app's
    camera turns around, lies among the objects, between the near and far planes."""
    preset, result = imports("glut_shapes")
    assert result.returncode == 0, result.stderr
    camera = json.loads(preset.read_text(encoding="utf-8"))["camera"]
    assert camera["eye"] == [0, 0, 0] and camera["up"] == [0, 1, 0] and "view_matrix" not in camera
    x, y, z = camera["target"]
    assert x == 0 and y == 0 and camera["projection"]["near"] < -z < camera["projection"]["far"]
def test_a_refusal_is_said_in_korean_with_lang_ko(programs: dict[str, Path], display: str, tmp_path: Path) -> None:
    """/bin/true makes no GL context: with --lang ko the one line on stderr is the Korean catalogue's (the
    program's name and the exit code kept), exit 2."""
    out, result = import_into(tmp_path / "out", Path("/bin/true"), display_environment(display), "--lang", "ko")
    assert result.returncode == 2, result.stderr
    said = lines(result.stderr)
    assert len(said) == 1, f"stderr is not one line: {result.stderr!r}"
    assert any("\uac00" <= c <= "\ud7a3" for c in said[0]) and "GL 컨텍스트" in said[0], said[0]
    assert "true" in said[0] and "0" in said[0] and "without making" not in said[0], said[0]
    assert not any(out.parent.iterdir())


@pytest.mark.parametrize(("args", "words"), [
    (["-o", "scene.txt", "--", "/bin/true"], ".json"),
    (["--frame", "0", "-o", "scene.json", "--", "/bin/true"], "--frame"),
    (["--timeout", "0", "-o", "scene.json", "--", "/bin/true"], "--timeout"),
    (["-o", "scene.json"], "give a program"),
    (["missing.trace", "-o", "scene.json"], "no such trace"),
    (["empty.trace", "-o", "scene.json"], "holds no calls"),
    (["-o", "no-folder/scene.json", "--", "/bin/true"], "does not exist"),
])
def test_bad_arguments_and_traces_are_refused_in_one_line(args: list[str], words: str, programs: dict[str, Path],
                                                          display: str, tmp_path: Path) -> None:
    (tmp_path / "empty.trace").write_bytes(b"")
    result = lighting_lab(["import", *args], tmp_path, display_environment(display))
    assert result.returncode == 2 and len(lines(result.stderr)) == 1 and words in result.stderr, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty.trace"]  # nothing written
