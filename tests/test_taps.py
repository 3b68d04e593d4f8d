"""A tap is a click (issue 26): the real app, as `lighting-lab PRESET` starts it, tapped with xdotool as a touch
screen or an interactive whiteboard sends a tap: the pointer jumps and the button goes down in one go, with no
hover first; a finger's drag is such a press, moves, then the lift. Before every tap the app is idle (no frame
for a while: hello_imgui waits for events). Where to tap is found first by the Test Engine in the same app, lesson
and window size, doing the same steps (tests/app_driver.py's tap_targets scenario); the taps themselves are X
events, through GLFW, as a board's driver sends them.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from tests.test_app import REPO, run_scenario

SCREEN = ("-screen", "0", "1280x800x24", "-nolisten", "tcp", "-noreset")  # tests/test_app.py's XVFB_SCREEN
IDLE_S = 0.6  # no frame for this long: the app is idle (its second of full speed after an event is over)
HANG_S = 60.0  # hang guards, far above normal (an idle wait takes about 2 s, a tap's result a frame)
ORBIT_DEG_PER_EM = 6.0  # app/ui/views/viewport.py: a drag turns the camera this much per em of travel


class TappedApp:
    """The app under an Xvfb of its own, its frames read from tests/tap_app.py's log, tapped with xdotool."""

    def __init__(self, tmp_path: Path, preset: Path) -> None:
        self.frames = tmp_path / "frames.jsonl"
        read, write = os.pipe()
        self.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), *SCREEN], pass_fds=(write,),
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        os.close(write)
        with os.fdopen(read) as display:
            number = display.readline().strip()
        assert number, "Xvfb did not start"
        self.env = dict(os.environ, DISPLAY=f":{number}", LIGHTING_LAB_HOME=str(tmp_path / "home"),
                        HOME=str(tmp_path), LIGHTING_LAB_NATIVE_DIALOGS="0", LANGUAGE="en")
        self.env.pop("XAUTHORITY", None)
        self.log = tmp_path / "app.log"
        with self.log.open("wb") as log:
            self.app = subprocess.Popen([sys.executable, "-m", "tests.tap_app", str(preset), str(self.frames)],
                                        cwd=REPO, env=self.env, stdout=log, stderr=log, start_new_session=True)

    def lines(self) -> list[dict]:
        if not self.frames.exists():
            return []
        return [json.loads(line) for line in self.frames.read_text().splitlines() if line.endswith("}")]

    def last(self) -> dict:
        lines = self.lines()
        assert lines, "the app drew no frame"
        return lines[-1]

    def wait_idle(self) -> dict:
        """Until the app has drawn no frame for IDLE_S: it waits for input. Returns its last frame."""
        deadline = time.monotonic() + HANG_S
        while time.monotonic() < deadline:
            assert self.app.poll() is None, self.log.read_text()[-2000:]
            lines = self.lines()
            if lines and time.monotonic() - lines[-1]["t"] >= IDLE_S:
                return lines[-1]
            time.sleep(0.2)
        pytest.fail(f"the app never went idle in {HANG_S:.0f} s")

    def wait_for(self, condition: Callable[[dict], bool], what: str) -> dict:
        """Until a frame drawn shows `condition` (a hang guard: it takes a frame or two)."""
        deadline = time.monotonic() + HANG_S
        while time.monotonic() < deadline:
            lines = self.lines()
            if lines and condition(lines[-1]):
                return lines[-1]
            time.sleep(0.05)
        pytest.fail(f"{what}: not drawn in {HANG_S:.0f} s; the last frame: {self.last()}")

    def xdotool(self, *arguments: object) -> None:
        subprocess.run(["xdotool", *map(str, arguments)], env=self.env, timeout=30, check=True)

    def tap(self, at: list[float]) -> None:
        """A finger's tap: the pointer jumps there and presses and lifts, in one go."""
        self.xdotool("mousemove", at[0], at[1], "click", 1)

    def click(self, at: list[float]) -> dict:
        """A mouse's click on the idle app: the pointer moves there, rests (a frame draws its hover), then clicks.
        Returns the frame drawn once the app is idle again."""
        self.wait_idle()
        self.xdotool("mousemove", at[0], at[1])
        time.sleep(IDLE_S)
        self.xdotool("click", 1)
        time.sleep(IDLE_S)
        return self.wait_idle()

    def drag(self, at: list[float], to: list[float], steps: int = 8) -> None:
        """A finger's drag: it lands at `at` (the jump and the press in one go), slides to `to` and lifts."""
        self.xdotool("mousemove", at[0], at[1], "mousedown", 1)
        for step in range(1, steps + 1):
            time.sleep(0.05)
            self.xdotool("mousemove", round(at[0] + (to[0] - at[0]) * step / steps),
                         round(at[1] + (to[1] - at[1]) * step / steps))
        time.sleep(0.05)
        self.xdotool("mouseup", 1)

    def stop(self) -> None:
        for process in (self.app, self.xvfb):
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait(timeout=30)


def azimuth(frame: dict) -> float:
    """The camera's turn about the up axis (y), in degrees."""
    offset = np.subtract(frame["eye"], frame["target"])
    return math.degrees(math.atan2(offset[0], offset[2]))


def test_taps_work_as_clicks_on_the_idle_app(tmp_path, monkeypatch) -> None:
    """Every side view's tab, Solo (and Solo again), a term's switch, a (?) help, a slider dragged, a point pinned
    (the camera stays put), the camera orbited by a drag (from where the finger landed: no jump), a menu and its
    item, a combo and its item: each by a tap on the idle app, each drawn at once; after each lift the pointer is
    gone (nothing hovered). A mouse's click keeps its pointer; with View > Touch controls on, it does not."""
    if not (shutil.which("xdotool") and shutil.which("Xvfb")):
        pytest.skip("needs xdotool and Xvfb (apt install xdotool xvfb)")
    monkeypatch.delenv("DISPLAY", raising=False)  # both runs on an Xvfb of their own: the window at (0, 0)
    run_scenario("tap_targets", tmp_path / "located" / "home", tmp_path / "located")
    located = json.loads((tmp_path / "located" / "targets.json").read_text())
    steps = {step["name"]: step for step in located["steps"]}
    lesson = REPO / "presets" / "lessons" / "10-spot-per-fragment.json"
    app = TappedApp(tmp_path, lesson)
    try:
        start = app.wait_idle()
        assert start["side"] == "Lighting" and start["pins"] == 0 and all(start["terms"].values())

        def tap(name: str, condition: Callable[[dict], bool], what: str,
                changed: str | None = None) -> tuple[dict, dict]:
            """Tap (or drag) the step `name` on the idle app; wait for a frame that shows `condition`, the pointer
            gone, and (if named) the field `changed` other than before the tap."""
            before = app.wait_idle()
            step = steps[name]
            if "to" in step:
                app.drag(step["at"], step["to"])
            else:
                app.tap(step["at"])
            after = app.wait_for(lambda frame: condition(frame) and not frame["pointer"]
                                 and (changed is None or frame[changed] != before[changed]), f"{name}: {what}")
            return before, after

        for title in ("Probe", "Plots", "Code", "Picture", "Decomposition", "Presets", "Lighting"):
            tap(f"tab {title}", lambda frame, title=title: frame["side"] == title, f"the {title} view in front")
        additive = ("emission", "global_ambient", "ambient", "diffuse", "specular")
        tap("solo diffuse", lambda frame: [frame["terms"][name] for name in additive] == [0, 0, 0, 1, 0],
            "diffuse alone")
        tap("solo diffuse again", lambda frame: all(frame["terms"].values()), "every term on again")
        tap("specular off", lambda frame: not frame["terms"]["specular"]
            and sum(frame["terms"].values()) == len(frame["terms"]) - 1, "specular switched off, nothing else")
        tap("help", lambda frame: frame["popup"], "the (?)'s help open (and staying open)")
        before, after = tap("toolbar's empty end", lambda frame: not frame["popup"], "the help closed")
        assert after["pins"] == 0 and after["eye"] == before["eye"], "a tap on the toolbar pins nothing, turns nothing"
        before, after = tap("tessellation", lambda frame: frame["tessellation"] != start["tessellation"],
                            "the tessellation slider moved")
        assert after["tessellation"] > before["tessellation"], "dragged right, the slider's value went up"
        before, after = tap("pin", lambda frame: frame["pins"] == 1 and frame["side"] == "Probe",
                            "a point pinned, and the Probe brought forward")
        assert (after["eye"], after["target"]) == (before["eye"], before["target"]), "the tap did not turn the camera"
        assert np.allclose(after["pinned"], steps["pin"]["pinned"], atol=1e-6), (
            f"the tap pinned the point under it, where a click there pins: {after['pinned']} vs "
            f"{steps['pin']['pinned']}")
        before, after = tap("orbit", lambda frame: True, "the camera orbited", changed="eye")
        turned = (azimuth(after) - azimuth(before) + 180.0) % 360.0 - 180.0
        travel = (steps["orbit"]["at"][0] - steps["orbit"]["to"][0]) / located["em"]
        assert turned == pytest.approx(travel * ORBIT_DEG_PER_EM, abs=2.0), (
            f"the drag turned the camera by its own travel ({travel * ORBIT_DEG_PER_EM:.0f}°), not by a jump from "
            f"the last tap: {turned:.1f}°")
        assert after["pins"] == 1, "a drag pins nothing"
        tap("View menu", lambda frame: frame["popup"], "the View menu open")
        tap("Frame time", lambda frame: frame["frame_time"] and not frame["popup"], "View > Frame time on, menu closed")
        tap("shading combo", lambda frame: frame["popup"], "the shading combo open")
        tap("per vertex", lambda frame: frame["shading"] == "per_vertex" and not frame["popup"],
            "per vertex picked, the combo closed")
        # A mouse's click, the pointer resting there first, keeps its pointer (and hover): it is no tap
        assert app.click(steps["background"]["at"])["pointer"], "after a mouse's click the pointer is still there"
        tap("View menu again", lambda frame: frame["popup"], "the View menu open")
        tap("Touch controls", lambda frame: frame["touch_controls"], "View > Touch controls on")
        # With View > Touch controls on, every press is a finger's: after it, nothing stays hovered
        assert not app.click(steps["background"]["at"])["pointer"], "with touch controls the pointer leaves"
    finally:
        app.stop()
    assert "Traceback" not in app.log.read_text()
