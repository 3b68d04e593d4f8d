"""Idle-time work (issue 13): the preset browser draws its thumbnails a budget a frame and finishes; the shader
warm-up readies a lesson's toggle variants a few a call, here or through the background compiler, and stops.
Behaviour only: the one timing (a zero budget) asks for the least work, never for a speed."""

from __future__ import annotations

import shutil
import time
from pathlib import Path

import pytest

from app.core import presets
from app.core.model import opengl_defaults
from app.core.state import FIGURE, Lens
from app.gpu.programs import variants_to_warm

LESSONS = Path(__file__).resolve().parents[1] / "presets" / "lessons"
SIZE = (64, 48)


def browser_of(renderer, folder: Path, count: int):
    pytest.importorskip("imgui_bundle")
    from app.ui.views.browser import PresetBrowser, Source

    for lesson in sorted(LESSONS.glob("*.json"))[:count]:
        shutil.copy(lesson, folder / lesson.name)
    browser = PresetBrowser(renderer)
    browser.rescan([Source("mine", folder, False)])
    while browser.read_unread(1.0):
        pass
    return browser


def missing(browser) -> int:
    return sum(entry.scene is not None and entry.thumbnail is None for entry in browser.entries.values())


def test_a_frame_with_no_budget_left_draws_one_thumbnail_and_the_next_frames_finish(renderer, tmp_path) -> None:
    browser = browser_of(renderer, tmp_path, 5)
    assert missing(browser) == 5
    frames = 0
    while browser.render_pending(SIZE, seconds=0.0):
        assert browser.drawn_last_frame == 1  # the budget is spent after the first: the rest wait a frame
        frames += 1
    assert browser.drawn_last_frame == 1 and frames == 4 and missing(browser) == 0
    browser.release()


def test_a_frame_draws_at_most_most_thumbnails_and_a_generous_budget_draws_them_all(renderer, tmp_path) -> None:
    browser = browser_of(renderer, tmp_path, 5)
    assert browser.render_pending(SIZE, seconds=60.0, most=2) and browser.drawn_last_frame == 2
    assert not browser.render_pending(SIZE, seconds=60.0) and missing(browser) == 0
    browser.release()


class WaitingWarmup:
    """A warm-up whose background compiler has not finished any variant yet."""

    def __init__(self) -> None:
        self.asked: list[str] = []
        self.done = False

    def ready(self, scene, lens=FIGURE) -> bool:
        self.asked.append(scene.name)
        return self.done

    def compiled(self, scene, lens=FIGURE) -> bool:
        return True


def test_thumbnails_wait_for_their_background_compile_without_asking_for_frames(renderer, tmp_path) -> None:
    browser = browser_of(renderer, tmp_path, 3)
    browser.warmup = WaitingWarmup()
    assert not browser.render_pending(SIZE)  # nothing to draw now: no frame is asked for, the compiler wakes it
    assert browser.drawn_last_frame == 0 and len(browser.warmup.asked) == 3 and missing(browser) == 3
    browser.warmup.done = True
    assert not browser.render_pending(SIZE, seconds=60.0) and missing(browser) == 0
    browser.release()


def test_the_warm_up_readies_a_lessons_toggles_a_variant_a_call_and_then_stops(renderer) -> None:
    from app.ui.warmup import ShaderWarmup

    warmup = ShaderWarmup(renderer, background=False)
    scene, lens = presets.load(LESSONS / "03-lambert-diffuse.json"), Lens()
    renderer.variants.clear()
    warmup.follow(scene, lens)
    wanted = variants_to_warm(scene, lens)
    calls = 0
    while warmup.step(seconds=0.0):
        calls += 1
        assert len(renderer.variants) == calls  # one variant a call with no budget
    assert not warmup.pending and all(variant in renderer.variants for variant in wanted)
    assert calls == len(wanted) - 1
    warmup.follow(scene, lens)  # the same toggles: nothing more to do
    assert not warmup.pending and not warmup.step()
    scene.terms.diffuse = False  # a toggle: its neighbours are warmed in turn
    warmup.follow(scene, lens)
    assert warmup.pending
    while warmup.step(seconds=60.0):
        pass
    assert all(variant in renderer.variants for variant in variants_to_warm(scene, lens))


def test_the_background_compiler_readies_a_thumbnails_variant_and_wakes_the_app(renderer, tmp_path,
                                                                                 monkeypatch) -> None:
    from app.ui.warmup import ShaderWarmup

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))  # the compiler's Mesa cache, new and empty
    woken: list[float] = []
    warmup = ShaderWarmup(renderer, wake=lambda: woken.append(time.monotonic()), background=True)
    scene = opengl_defaults()
    scene.terms.specular = False
    renderer.variants.clear()
    try:
        assert not warmup.ready(scene)  # asked for in the background
        deadline = time.monotonic() + 120
        while not woken and time.monotonic() < deadline:
            time.sleep(0.05)
        assert woken, "the background compiler never reported"
        assert warmup.ready(scene) and not warmup.compiled(scene)  # in Mesa's cache, not compiled here yet
        assert any((tmp_path / "cache").rglob("*")), "the compiler's variant is in Mesa's on-disk cache"
    finally:
        warmup.release()


def test_an_idle_background_compiler_ends_and_a_new_one_starts_when_needed(renderer, tmp_path, monkeypatch) -> None:
    """The background process says "idle" after its idle time with no job; the app then ends it (its memory
    back) and starts another for the next job, which is done as the first was."""
    from app.ui.warmup import ShaderWarmup

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    woken: list[float] = []
    warmup = ShaderWarmup(renderer, wake=lambda: woken.append(time.monotonic()), background=True, idle_seconds=0.5)
    first, second = opengl_defaults(), opengl_defaults()
    first.terms.specular, second.terms.diffuse = False, False
    renderer.variants.clear()

    def wait_until(condition, seconds: float = 120.0) -> bool:
        deadline = time.monotonic() + seconds
        while not condition() and time.monotonic() < deadline:
            time.sleep(0.05)
        return condition()

    try:
        assert not warmup.ready(first) and warmup.process_running
        assert wait_until(lambda: warmup.ready(first)), "the first job was never done"
        process = warmup._process
        assert process is not None
        woken.clear()
        assert wait_until(lambda: bool(woken), 10.0), "the idle compiler did not wake the app to say so"
        warmup.follow(first, FIGURE)  # the frame it woke: the app ends it
        assert not warmup.process_running and process.wait(timeout=10) == 0
        assert warmup.background, "an idle end is not a failure: the next job goes to a new process"
        assert not warmup.ready(second) and warmup.process_running and warmup._process is not process
        assert wait_until(lambda: warmup.ready(second)), "the new process never did the second job"
    finally:
        warmup.release()
    assert not warmup.process_running
