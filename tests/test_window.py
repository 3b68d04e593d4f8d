"""The window's waker: what brings a frame to the truly idle app (a signal, a changed preset folder, an
autosave to retry), without a window: glfw.post_empty_event is replaced by a recorder. And the screen's pixels
per millimetre, which size touch controls' targets."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

pytest.importorskip("imgui_bundle")

from app.core.document import Settings  # noqa: E402
from app.ui import window  # noqa: E402  (after the skip: it needs imgui_bundle and glfw)


def wait_for(condition, seconds: float = 3.0) -> bool:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.02)
    return False


def test_the_waker_wakes_for_a_signal_at_once_and_for_what_should_wake_asks(monkeypatch) -> None:
    posted: list[float] = []
    monkeypatch.setattr(window.glfw, "post_empty_event", lambda: posted.append(time.monotonic()))
    signals: list[int] = []
    asked = {"wake": False}
    previous = signal.signal(signal.SIGUSR1, lambda *_: None)  # Python must handle it to write the fd
    waker = window.Waker(lambda: asked["wake"], signals.append, period=0.2)
    try:
        time.sleep(0.5)
        assert posted == [], "nothing to do: no frame"
        os.kill(os.getpid(), signal.SIGUSR1)
        assert wait_for(lambda: signals == [signal.SIGUSR1] and len(posted) == 1), (signals, posted)
        asked["wake"] = True
        assert wait_for(lambda: len(posted) >= 2), "should_wake asked for a frame"
    finally:
        waker.stop()
        signal.signal(signal.SIGUSR1, previous)
    assert not waker.thread.is_alive()


def past_the_file_clock(scratch: Path) -> None:
    """Wait until a file written now gets a later modification time than one written just before: the
    file system's clock moves in ticks (a few ms, more under load), so a fixed short sleep may not pass one."""
    probe = scratch / "clock-probe"
    probe.write_text("")
    first = probe.stat().st_mtime
    assert wait_for(lambda: (probe.write_text(""), probe.stat().st_mtime)[1] != first, seconds=30.0)
    probe.unlink()


def test_a_new_preset_in_a_folder_changes_the_signature(tmp_path: Path) -> None:
    (tmp_path / "lessons" / "deep").mkdir(parents=True)
    before = window.folders_signature([tmp_path / "lessons"])
    past_the_file_clock(tmp_path)
    (tmp_path / "lessons" / "deep" / "new.json").write_text("{}")
    assert window.folders_signature([tmp_path / "lessons"]) != before
    assert window.folders_signature([tmp_path / "missing"]) == (-1.0,)


def test_the_idle_app_asks_for_a_frame_when_a_preset_folder_changes_or_the_autosave_failed(tmp_path: Path) -> None:
    from app.core import actions
    from app.ui.host import LightingLab

    own = tmp_path / "mine"
    own.mkdir()
    app = LightingLab(None, tmp_path / "home")
    actions.add_preset_folder(app.state, own)
    assert not app._needs_frame() and not app._needs_frame()  # the first look only learns the folders
    past_the_file_clock(tmp_path)
    (own / "new.json").write_text("{}")
    assert app._needs_frame(), "a preset added to the teacher's folder brings a frame (the browser shows it)"
    assert not app._needs_frame()
    app.state.document.autosave_error = "Autosave failed: the disk is full"
    assert app._needs_frame(), "a failed autosave brings frames to retry it"


def test_where_nothing_can_be_written_the_app_keeps_its_layout_in_memory_and_says_so(tmp_path: Path) -> None:
    from app.ui.host import LightingLab

    (tmp_path / "file").write_text("")
    app = LightingLab(None, tmp_path / "file" / "lighting-lab")
    assert app.startup_note is not None and "Nothing will be saved" in app.startup_note
    assert app.runner_params().ini_disable, "hello_imgui would fail making the layout file's folder"
    assert not LightingLab(None, tmp_path / "home").runner_params().ini_disable


def test_each_start_up_failure_is_reported_as_what_it_is() -> None:
    from app.ui.host import start_failure

    files = start_failure("filesystem error: cannot create directories: Not a directory [/x/.config]")
    assert "could not be written" in files and "LIGHTING_LAB_HOME" in files and "OpenGL" not in files
    check = start_failure("IM_ASSERT( g.WithinFrameScope ) --- imgui.cpp:1234")
    assert "internal check" in check and "OpenGL" not in check
    assert "OpenGL 3.3" in start_failure("Could not create a window")


FALLBACK_PER_MM = 96 / 25.4


@pytest.mark.parametrize(("width_px", "width_mm", "per_mm"), [
    (1920, 527, 1920 / 527),  # a 24-inch monitor, 92.5 dpi
    (3840, 294, 3840 / 294),  # a 13-inch 4K laptop, 332 dpi
    (1280, 338, 1280 / 338),  # Xvfb's 96 dpi
    (800, 155, 800 / 155),  # a 7-inch touch screen, 131 dpi
])
def test_a_believable_monitor_size_gives_its_own_pixels_per_mm(width_px: int, width_mm: int, per_mm: float) -> None:
    assert window.pixels_per_mm(width_px, width_mm) == pytest.approx(per_mm)


@pytest.mark.parametrize(("width_px", "width_mm"), [
    (1920, 0),  # the monitor does not know its size
    (1920, -5),
    (0, 300),  # no video mode
    (1920, 16),  # an EDID giving its aspect ratio (16×9) as its size: 3048 dpi
    (1920, 10),
    (1024, 1600),  # a projector's EDID claiming 1.6 m at 1024 px: 16 dpi
    (3840, 100_000),
])
def test_a_monitor_of_no_size_or_an_absurd_one_falls_back_to_96_dpi(width_px: int, width_mm: int) -> None:
    assert window.pixels_per_mm(width_px, width_mm) == pytest.approx(FALLBACK_PER_MM)


def test_the_touch_target_is_9_mm_while_touch_controls_are_on_and_nothing_while_off() -> None:
    # no screen measured in this process (no window): 96 dpi
    assert window.touch_target(Settings(touch_controls=True)) == pytest.approx(9.0 * FALLBACK_PER_MM)
    assert window.touch_target(Settings()) == 0.0
