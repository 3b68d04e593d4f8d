"""Tier 1: what is not a regular file (a FIFO, a folder, a device, a symbolic link loop, a socket, a huge file)
is refused before it is read, in one line, by every way in: presets.load, File > Open, a drop or a Recent
file, the preset browser, `lighting-lab render` in and out and `probe`; F12 never overwrites; the display
error carries GLFW's reason. A route that blocked would hang, so each runs under a deadline."""

from __future__ import annotations

import math
import os
import re
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import pytest
from PIL import Image

from app.core import actions, files, preset_folders, presets
from app.core.document import Document
from app.core.model import opengl_defaults
from app.core.state import LabState
from tests.conftest import REPO

_T = TypeVar("_T")
DEADLINE_S = 10.0  # a route that waits on a FIFO never returns; anything else takes milliseconds


def within_deadline(action: Callable[[], _T]) -> _T:
    """Run `action` on a daemon thread and fail (instead of hanging the suite) if it does not return."""
    outcome: list[Any] = []

    def run() -> None:
        try:
            outcome.append(("value", action()))
        except BaseException as error:  # handed to the test's thread
            outcome.append(("error", error))

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(DEADLINE_S)
    assert outcome, f"still blocked after {DEADLINE_S} s (waiting on a FIFO?)"
    kind, value = outcome[0]
    if kind == "error":
        raise value
    return value  # type: ignore[no-any-return]


def make_fifo(folder: Path) -> Path:
    path = folder / "pipe.json"
    os.mkfifo(path)
    return path


def make_folder(folder: Path) -> Path:
    path = folder / "folder.json"
    path.mkdir()
    return path


def make_loop(folder: Path) -> Path:
    (folder / "loop-b.json").symlink_to(folder / "loop.json")
    (folder / "loop.json").symlink_to(folder / "loop-b.json")
    return folder / "loop.json"


def make_device_link(folder: Path) -> Path:
    path = folder / "device.json"
    path.symlink_to("/dev/null")  # a character device, through a link as a teacher's folder might hold it
    return path


def make_huge(folder: Path) -> Path:
    path = folder / "huge.json"
    path.write_bytes(b" " * (presets.MAX_PRESET_BYTES + 1))
    return path


def make_socket(folder: Path) -> Path:
    path = folder / "socket.json"
    if len(os.fsencode(path)) >= 100:  # AF_UNIX paths are short
        pytest.skip("the temporary folder's path is too long for a Unix socket")
    server = socket.socket(socket.AF_UNIX)
    server.bind(os.fspath(path))
    server.close()
    return path


KINDS = {  # name → (make it in a folder, what the one-line message says)
    "fifo": (make_fifo, "is a named pipe (FIFO), not a preset file"),
    "folder": (make_folder, "is a folder, not a preset file"),
    "symlink loop": (make_loop, "is a symbolic link loop"),
    "device": (make_device_link, "is a character device, not a preset file"),
    "socket": (make_socket, "is a socket, not a preset file"),
    "over 1 MiB": (make_huge, "is larger than 1 MiB"),
}


@pytest.fixture(params=list(KINDS))
def special(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[tuple[str, Path, str]]:
    make, needle = KINDS[request.param]
    yield request.param, make(tmp_path), needle


def assert_one_line(message: str | None, *needles: str) -> None:
    assert message is not None
    assert "\n" not in message and "\r" not in message, message
    for needle in needles:
        assert needle in message, message


# ---- presets.load and files.read_regular_file ----


def test_load_refuses_what_is_not_a_regular_file_in_one_line(special: tuple[str, Path, str]) -> None:
    _, path, needle = special
    with pytest.raises(presets.PresetError) as raised:
        within_deadline(lambda: presets.load(path))
    assert_one_line(str(raised.value), path.name, needle)


def test_a_fifo_swapped_in_after_the_check_is_refused_not_waited_on(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    """Between os.stat and open the file may be replaced; the descriptor is opened non-blocking and checked."""
    regular = tmp_path / "regular.json"
    regular.write_text("{}")
    fifo = make_fifo(tmp_path)
    real_stat = os.stat
    monkeypatch.setattr(files.os, "stat",
                        lambda path, *a, **k: real_stat(regular if path == fifo else path, *a, **k))
    with pytest.raises(files.NotARegularFile) as raised:
        within_deadline(lambda: files.read_regular_file(fifo, 1024))
    assert raised.value.kind == "a named pipe (FIFO)"


def test_saving_over_a_fifo_or_a_loop_is_refused_and_leaves_it(tmp_path: Path) -> None:
    for path, needle in ((make_fifo(tmp_path), "is a named pipe (FIFO), not a file to save into"),
                         (make_loop(tmp_path), "is a symbolic link loop")):
        with pytest.raises(presets.PresetError) as raised:
            presets.save(opengl_defaults(), path)
        assert_one_line(str(raised.value), needle)
    assert (tmp_path / "pipe.json").is_fifo() and (tmp_path / "loop.json").is_symlink()


# ---- the app's ways in: File > Open, a drop, a Recent file (all through actions) ----


@pytest.fixture
def state(tmp_path: Path) -> LabState:
    lab = LabState(Document(tmp_path / "home"))
    good = tmp_path / "good.json"
    scene = opengl_defaults()
    scene.name = "good"
    presets.save(scene, good)
    assert actions.open_preset(lab, good)
    return lab


def file_open(state: LabState, path: Path) -> None:
    actions.ask_open(state)
    actions.chosen_path(state, str(path))


def drop_or_recent(state: LabState, path: Path) -> None:
    actions.open_guarded(state, str(path))  # what the drop callback and a Recent menu item call


def browser_click(state: LabState, path: Path) -> None:
    actions.open_guarded(state, path, shipped=False)


ROUTES = {"File > Open": file_open, "drop or Recent": drop_or_recent, "browser click": browser_click}


@pytest.mark.parametrize("route", list(ROUTES))
def test_every_open_route_refuses_in_one_line_and_keeps_the_scene(
        route: str, state: LabState, special: tuple[str, Path, str]) -> None:
    _, path, needle = special
    before = state.scene.copy()
    within_deadline(lambda: ROUTES[route](state, path))
    assert_one_line(state.error, path.name, needle)
    assert state.scene == before and state.document.path == (state.document.home.parent / "good.json").resolve()
    assert state.document.settings.recent_files[0].endswith("good.json")


# ---- the preset browser ----


def write_preset(path: Path, name: str = "") -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    scene = opengl_defaults()
    scene.name = name or path.stem
    presets.save(scene, path)
    return path


def settle_mtimes(root: Path) -> None:
    """Date every folder a minute back: the walk then has no recently changed folder to look at again."""
    past = time.time() - 60
    for folder, _, _ in os.walk(root):
        os.utime(folder, (past, past))


class NoGL:
    def release_target(self, _target: object) -> None:
        pass


def test_the_browser_skips_what_is_not_a_regular_file_without_opening_it(tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    good = write_preset(folder / "good.json")
    for make, _ in KINDS.values():
        if make is not make_socket:
            make(folder)
    write_preset(folder / ".hidden" / "secret.json")
    write_preset(folder / "schemas" / "x.schema.json")
    found = within_deadline(lambda: preset_folders.scan(folder))
    listed = [path for paths in found.groups.values() for path in paths]
    assert listed == [good, folder / "huge.json"]  # huge.json is a regular file: listed, and refused on load
    assert found.note is None

    from app.ui.views.browser import PresetBrowser, Source

    browser = PresetBrowser(NoGL())  # type: ignore[arg-type]
    within_deadline(lambda: browser.rescan([Source("mine", folder, False)]))
    within_deadline(lambda: browser.read_unread(math.inf))
    assert browser.entries[good].scene is not None
    assert_one_line(browser.entries[folder / "huge.json"].error, "is larger than 1 MiB")


def test_the_walk_is_bounded_in_depth_and_count_and_says_so(tmp_path: Path) -> None:
    deep = tmp_path / "deep"
    nested = deep
    for level in range(preset_folders.MAX_DEPTH + 2):
        write_preset(nested / f"level{level}.json")
        nested = nested / f"d{level}"
    found = preset_folders.scan(deep)
    assert sorted(path.stem for paths in found.groups.values() for path in paths) == [
        f"level{level}" for level in range(preset_folders.MAX_DEPTH + 1)]
    assert found.too_deep and not found.full
    assert_one_line(found.note, f"more than {preset_folders.MAX_DEPTH} levels down")

    many = tmp_path / "many"
    many.mkdir()
    for index in range(preset_folders.MAX_PRESETS + 5):
        (many / f"p{index:05}.json").write_text("{}")
    found = preset_folders.scan(many)
    assert found.count == preset_folders.MAX_PRESETS and found.full
    assert found.groups[""][-1].name == f"p{preset_folders.MAX_PRESETS - 1:05}.json"  # the first ones, by name
    assert_one_line(found.note, f"Showing the first {preset_folders.MAX_PRESETS} presets of {many}")


@pytest.fixture(scope="module")
def big_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """20,000 small files in 200 nested folders, 2,200 of them .json: more than the browser lists."""
    root = tmp_path_factory.mktemp("big")
    for top in range(20):
        for sub in range(10):
            folder = root / f"t{top:02}" / f"s{sub}"
            folder.mkdir(parents=True)
            for index in range(100):
                suffix = ".json" if index < 11 else ".txt"
                (folder / f"f{index:03}{suffix}").write_text("{}")
    settle_mtimes(root)
    return root


def test_a_rescan_of_an_unchanged_huge_folder_stats_folders_only_and_is_quick(
        big_folder: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from app.ui.views import browser as browser_module

    browser = browser_module.PresetBrowser(NoGL())  # type: ignore[arg-type]
    sources = [browser_module.Source("big", big_folder, False)]
    browser.rescan(sources)
    assert len(browser.listed) == preset_folders.MAX_PRESETS and not browser.entries
    assert browser.read_unread(0.0) and len(browser.entries) == 1, "new presets are read a few per frame"
    assert not browser.read_unread(math.inf) and len(browser.entries) == preset_folders.MAX_PRESETS
    assert browser.scans[big_folder].full and "Showing the first 2000 presets" in str(browser.scans[big_folder].note)

    listings: list[object] = []
    loads: list[object] = []
    real_scandir, real_load = os.scandir, presets.load
    monkeypatch.setattr(preset_folders.os, "scandir", lambda path: listings.append(path) or real_scandir(path))
    monkeypatch.setattr(browser_module.presets, "load", lambda path: loads.append(path) or real_load(path))
    browser.rescan(sources)
    assert listings == [] and loads == [], "an unchanged folder is neither listed nor re-read"
    assert len(browser.scans[big_folder].stamps) <= preset_folders.MAX_FOLDERS


def test_the_browser_sees_a_new_file_and_an_edit_in_place(tmp_path: Path) -> None:
    from app.ui.views import browser as browser_module

    folder = tmp_path / "mine"
    first = write_preset(folder / "lessons" / "a.json", "first")
    settle_mtimes(folder)
    browser = browser_module.PresetBrowser(NoGL())  # type: ignore[arg-type]
    sources = [browser_module.Source("mine", folder, False)]
    browser.rescan(sources)
    browser.read_unread(math.inf)
    assert list(browser.entries) == [first]

    second = write_preset(folder / "lessons" / "b.json", "second")  # the folder's mtime changes
    browser.rescan(sources)
    browser.read_unread(math.inf)
    assert browser.entries[second].name == "second"

    settle_mtimes(folder)
    browser.rescan(sources)
    walked = browser.scans[folder]
    edited = opengl_defaults()
    edited.name = "edited in place"
    with open(first, "w", encoding="utf-8") as file:  # as an editor that rewrites the file itself does:
        file.write(presets.dumps(edited))  # its folder's mtime stays
    later = time.time() + 5
    os.utime(first, (later, later))
    browser.rescan(sources)
    assert browser.scans[folder] is walked, "the folders did not change: no walk"
    assert browser.entries[first].name == "edited in place", "the round of mtime checks found the edit"


# ---- the command line, in and out (subprocesses with a timeout: a hang fails the test) ----


def lighting_lab(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=60)


def assert_refused(result: subprocess.CompletedProcess[str], *needles: str) -> None:
    assert result.returncode == 2, result.stderr
    assert result.stdout == "" and "Traceback" not in result.stderr
    assert len(result.stderr.splitlines()) == 1, result.stderr
    assert_one_line(result.stderr.strip(), *needles)


@pytest.mark.parametrize("command", ["render", "probe"])
def test_render_and_probe_refuse_a_special_input(command: str, tmp_path: Path,
                                                  special: tuple[str, Path, str]) -> None:
    _, path, needle = special
    out = tmp_path / "out.png"
    args = ["-o", str(out)] if command == "render" else ["--pixel", "1,1"]
    assert_refused(lighting_lab(command, str(path), *args), f"lighting-lab {command}: ", needle)
    assert not out.exists()


OUTPUTS = {  # never replaced by the PNG (a device is left out: a failure would replace /dev/null)
    "fifo": (make_fifo, "is a named pipe (FIFO), not a file that a PNG can replace", Path.is_fifo),
    "folder": (make_folder, "is a folder", Path.is_dir),
    "symlink loop": (make_loop, "is a symbolic link loop", Path.is_symlink),
}


@pytest.mark.parametrize("kind", list(OUTPUTS))
def test_render_never_replaces_an_output_that_is_not_a_regular_file(tmp_path: Path, kind: str) -> None:
    make, needle, still = OUTPUTS[kind]
    good = write_preset(tmp_path / "good.json")
    out = make(tmp_path)
    assert_refused(lighting_lab("render", str(good), "-o", str(out)), needle)
    assert still(out)


def test_a_newline_in_a_path_or_argument_stays_on_one_line(tmp_path: Path) -> None:
    good = write_preset(tmp_path / "good.json")
    assert_refused(lighting_lab("render", str(tmp_path / "two\nlines.json"), "-o", str(tmp_path / "out.png")),
                   "two\\nlines.json: no such file")
    assert_refused(lighting_lab("render", str(good), "-o", str(tmp_path / "no\nfolder" / "out.png")),
                   "no\\nfolder", "does not exist")
    assert_refused(lighting_lab("probe", str(tmp_path / "a\rb.json"), "--pixel", "1,1"), "a\\rb.json")
    assert_refused(lighting_lab("render", str(good), "-o", str(tmp_path / "o.png"), "--size", "8\nx8"), "8\\nx8")


# ---- F12 and the display ----


def test_two_screenshots_in_one_second_are_two_files(tmp_path: Path) -> None:
    first, second = (np.full((4, 6, 3), value, np.uint8) for value in (10, 200))
    stem = "lighting-lab-20261215-213808"  # both in the same second
    paths = [files.write_new_png(pixels, tmp_path, stem) for pixels in (first, second, first)]
    assert [path.name for path in paths] == [f"{stem}.png", f"{stem}-2.png", f"{stem}-3.png"]
    assert np.array_equal(np.array(Image.open(paths[0])), first)
    assert np.array_equal(np.array(Image.open(paths[1])), second)


def test_the_display_error_carries_glfws_reason() -> None:
    env = {key: value for key, value in os.environ.items() if key != "WAYLAND_DISPLAY"}
    env["DISPLAY"] = ":4999"  # no such X server
    code = "from app.ui import window; print(window.check_display())"
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.strip().splitlines()
    assert len(lines) == 1, result.stdout
    assert lines[0].startswith("GLFW could not open the display (") and ":4999" in lines[0], lines[0]


def test_the_presets_menu_names_each_lesson_by_its_translated_title_before_the_browser_read_it() -> None:
    from app.core import i18n
    from app.core.resources import presets_dir
    from app.ui.views.browser import PresetBrowser, Source

    browser = PresetBrowser(NoGL())  # type: ignore[arg-type]
    browser.rescan([Source("Shipped presets", presets_dir(), True)])  # listed, none read yet
    lessons = browser.groups[presets_dir()]["lessons"]
    assert not browser.read_now(lessons, math.inf)
    i18n.set_language("ko")
    try:
        titles = [browser.title(path) for path in lessons]
    finally:
        i18n.set_language("en")
    assert titles[5] == "6 · 로컬 뷰어 꺼짐" and lessons[5].stem == "06-infinite-viewer"
    assert all(re.search("[가-힣]", title) for title in titles), titles  # every one translated, no file name
    assert not browser.unread or not set(browser.unread) & set(lessons), "read once, not again frame by frame"
