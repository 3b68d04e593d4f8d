"""Tier 4: the real app under Xvfb, driven by the ImGui Test Engine (tests/app_driver.py).

Each scenario runs in its own process: the app's GLFW/GLX context must not share a process with the
EGL contexts of the other tests (setup-notes.md).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from app.core.document import Document
from app.core.model import Scene
from tests.conftest import REPO

pytestmark = pytest.mark.window
XVFB_SCREEN = "-screen 0 1280x800x24 -nolisten tcp"


def session_scene(home: Path) -> Scene:
    """The scene of the autosaved session, as the next start restores it."""
    document = Document(home)
    document.restore_session()
    return document.scene


def run_scenario(scenario: str, home: Path, out: Path, native_dialogs: bool = False,
                 screen: str = XVFB_SCREEN, timeout: float = 600) -> dict:  # a hang guard: a scenario takes 10–60 s
    out.mkdir(parents=True, exist_ok=True)
    (out / "Pictures").mkdir(exist_ok=True)
    env = dict(os.environ, LIGHTING_LAB_HOME=str(home), HOME=str(out))
    env["LIGHTING_LAB_NATIVE_DIALOGS"] = "1" if native_dialogs else "0"
    command = [sys.executable, "-m", "tests.app_driver", scenario, str(home), str(out)]
    if not env.get("DISPLAY"):
        if shutil.which("xvfb-run") is None:
            pytest.skip("no display and no xvfb-run (apt install xvfb xauth)")
        command = ["xvfb-run", "-a", "-s", screen, *command]
    result = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, timeout=timeout)
    report = out / "result.json"
    assert report.exists(), f"the app did not finish the scenario:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    outcome = json.loads(report.read_text())
    assert not outcome["failures"], "\n".join(outcome["failures"]) + "\n" + result.stdout[-2000:]
    return outcome


def test_sliders_terms_and_undo_change_the_viewport_as_the_equation_predicts(tmp_path) -> None:
    outcome = run_scenario("edit", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 15
    assert (tmp_path / "app-edit.png").exists()


def test_open_save_reopen_broken_preset_and_unsaved_changes(tmp_path) -> None:
    outcome = run_scenario("files", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 14


def test_the_session_survives_closing_the_app(tmp_path) -> None:
    home = tmp_path / "home"
    run_scenario("session_write", home, tmp_path / "first")
    assert (home / "session.json").exists()
    run_scenario("session_read", home, tmp_path / "second")


def test_the_app_starts_on_odd_settings_asks_before_overwriting_and_shows_autosave_failures(tmp_path) -> None:
    home = tmp_path / "home"
    home.mkdir()
    (home / "settings.json").write_text('{"format": "lighting-lab-settings", "version": 1, "ui_scale": 0}')
    (home / "session.json").write_text("{ broken")
    outcome = run_scenario("odd_home", home, tmp_path)
    assert len(outcome["checks"]) >= 8
    assert (home / "settings.json.bad").is_file() and (home / "session.json.bad").read_text() == "{ broken"


def test_fullscreen_panel_screenshot_help_scale_and_theme(tmp_path) -> None:
    outcome = run_scenario("presentation", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 10
    for name in ("app-fullscreen.png", "app-scale-2x.png", "app-high-contrast.png"):
        assert (tmp_path / name).exists()


def test_the_status_line_follows_undo_and_reset_and_a_long_one_is_cut_and_shown_in_full(tmp_path) -> None:
    outcome = run_scenario("status_line", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 9
    assert (tmp_path / "app-messages.png").exists()


def test_the_lessons_menu_shows_translated_titles_before_the_presets_view_is_shown(tmp_path) -> None:
    outcome = run_scenario("lessons_menu", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 4


def test_the_preset_browser_opens_a_lesson_and_a_teachers_folder(tmp_path) -> None:
    outcome = run_scenario("browser", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 8


def test_orbit_zoom_pan_markers_and_the_light_gizmo(tmp_path) -> None:
    outcome = run_scenario("viewport", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 11


def test_the_picture_reaches_the_screen_exactly_with_no_layers_of_background_under_it(tmp_path) -> None:
    """Docked, and presenting (Tab), the renderer puts the 3D view's picture on the framebuffer before ImGui
    draws; floating, ImGui draws it: the same pixels either way. No multisampling, no background layers under
    the docked views (python -m app.bench: these took half of each frame on llvmpipe), the theme's colour under
    them; back from presenting, the dock layout and its tab are as they were."""
    outcome = run_scenario("picture", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 15


def test_ending_the_app_while_presenting_keeps_the_layout(tmp_path) -> None:
    home = tmp_path / "home"
    run_scenario("quit_presenting", home, tmp_path / "first")
    assert (home / "imgui-layout.ini").exists()
    outcome = run_scenario("after_presenting", home, tmp_path / "second")
    assert len(outcome["checks"]) >= 4


def test_touch_controls_zoom_pan_take_their_clicks_and_make_targets_9_mm(tmp_path) -> None:
    """View > Touch controls (issue 26), off by default: zoom and Pan buttons over the 3D view that never also
    pin or turn the camera, sliders, grabs, the divider's handle and pins at least 9 mm, a click on a pin's disc
    making it active; the setting survives a restart, and off again the mouse's sizes are back."""
    home = tmp_path / "home"
    outcome = run_scenario("touch_controls", home, tmp_path / "first")
    assert len(outcome["checks"]) >= 25
    for name in ("app-touch-controls.png", "app-touch-controls-presenting.png", "app-touch-controls-2x.png"):
        assert (tmp_path / "first" / name).exists()
    run_scenario("touch_controls_after", home, tmp_path / "second")


def test_every_resolution_scale_and_theme_fits_and_is_readable(tmp_path) -> None:
    """1280×720, 1600×900 and 1920×1080 × UI scale 1, 1.5, 2 × both themes: every view's items inside it with
    a width, the 3D view at least 40% of the window, WCAG AA contrast, and scale 1 → 2 → 1 as a fresh start."""
    outcome = run_scenario("layout", tmp_path / "home", tmp_path, screen="-screen 0 1920x1080x24 -nolisten tcp",
                           timeout=900)  # a hang guard: the engine's watchdog (app_driver) ends the test first
    from app.ui.views import SIDE, VIEWS
    from tests.app_driver import LAYOUT_SCALES, LAYOUT_SIZES, SIDE_VIEWS

    setups = len(LAYOUT_SIZES) * len(LAYOUT_SCALES) * 2 * len(SIDE_VIEWS)  # × both themes
    assert (len(LAYOUT_SIZES), len(LAYOUT_SCALES)) == (3, 3)
    assert set(SIDE_VIEWS) == {spec.title for spec in VIEWS if spec.dock == SIDE}, "a side view is not laid out"
    assert len([c for c in outcome["checks"] if "every item inside its view" in c]) == setups


def test_every_view_has_a_key_and_a_menu_item_that_bring_it_forward_and_esc_returns_to_the_lit_picture(
        tmp_path) -> None:
    from app.core.views_state import PICTURES
    from app.ui.views import VIEWS

    outcome = run_scenario("view_keys", tmp_path / "home", tmp_path)
    checks = outcome["checks"]
    assert len([c for c in checks if "in front and focused" in c]) == 2 * len(VIEWS)
    assert len([c for c in checks if "the lit picture again" in c]) == len(PICTURES) - 1


def test_every_enabled_light_is_seen_end_on_off_screen_and_when_black(tmp_path) -> None:
    outcome = run_scenario("markers", tmp_path / "home", tmp_path)
    assert any("outlined ⊗" in check for check in outcome["checks"])


def test_a_hidpi_screen_scales_the_whole_ui(tmp_path) -> None:
    if os.environ.get("DISPLAY") or not shutil.which("xrdb") or not shutil.which("xvfb-run"):
        pytest.skip("needs our own Xvfb and xrdb (apt install xvfb x11-xserver-utils)")
    out, home = tmp_path, tmp_path / "home"
    env = dict(os.environ, LIGHTING_LAB_HOME=str(home), LIGHTING_LAB_NATIVE_DIALOGS="0", HOME=str(out))
    script = ('echo "Xft.dpi: 192" | xrdb -nocpp -merge && exec "$0" -m tests.app_driver hidpi "$1" "$2"')
    command = ["xvfb-run", "-a", "-s", "-screen 0 2560x1600x24 -nolisten tcp -noreset", "sh", "-c", script,
               sys.executable, str(home), str(out)]
    subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, timeout=180)
    outcome = json.loads((out / "result.json").read_text())
    assert not outcome["failures"], outcome["failures"]
    assert (out / "app-hidpi.png").exists()


def test_showing_the_spot_factor_alone(tmp_path) -> None:
    outcome = run_scenario("factor_view", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 7


def test_pinning_a_point_reads_it_out_in_the_probe_view(tmp_path) -> None:
    outcome = run_scenario("probe", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 10


def test_native_open_and_save_dialogs(tmp_path) -> None:
    if not (shutil.which("zenity") and shutil.which("xdotool")):
        pytest.skip("needs zenity (the native dialogs on Linux) and xdotool (apt install zenity xdotool)")
    outcome = run_scenario("native_dialogs", tmp_path / "home", tmp_path, native_dialogs=True)
    assert len(outcome["checks"]) >= 4


def test_a_preset_with_500000_characters_of_notes_opens_and_scrolls(tmp_path) -> None:
    """A pasted base64 image or URL in a preset's notes, with no space to break at: it froze the app."""
    outcome = run_scenario("hostile_text", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 12
    assert (tmp_path / "app-hostile-notes.png").exists()


def test_at_2x_a_gl_name_breaks_after_an_underscore(tmp_path) -> None:
    outcome = run_scenario("gl_names", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 3
    assert (tmp_path / "app-gl-names-2x.png").exists()


def start_app(tmp_path: Path, lesson: Path) -> tuple[subprocess.Popen[bytes], Path, int]:
    """`lighting-lab LESSON` as a user starts it (immapp.run, no test engine), under Xvfb if there is no
    display, with its own config folder; returns once it is up and idle: (process, home, the app's pid)."""
    import time

    home, pid_file = tmp_path / "home", tmp_path / "app.pid"
    env = dict(os.environ, LIGHTING_LAB_HOME=str(home))
    # The app's own pid (xvfb-run is its parent): it writes it, then becomes the app with exec.
    launch = (f"import os, sys; open({str(pid_file)!r}, 'w').write(str(os.getpid())); "
              f"os.execv(sys.executable, [sys.executable, '-m', 'app', {str(lesson)!r}])")
    command = [sys.executable, "-c", launch]
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    process = subprocess.Popen(command, cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    deadline = time.monotonic() + 30
    session = home / "session.json"
    while time.monotonic() < deadline and process.poll() is None and not (session.exists() and pid_file.exists()):
        time.sleep(0.2)
    time.sleep(1.0)  # a few frames more: it must keep running
    assert process.poll() is None, process.communicate()[1].decode()[-2000:]
    return process, home, int(pid_file.read_text())


def stop(process: subprocess.Popen[bytes]) -> None:
    import signal

    if process.poll() is None:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=30)


def test_the_lighting_lab_command_opens_a_preset_in_a_window(tmp_path) -> None:
    from app.core import presets

    lesson = REPO / "presets" / "lessons" / "16-coloured-lights.json"
    process, home, _ = start_app(tmp_path, lesson)
    try:
        assert session_scene(home) == presets.load(lesson)
    finally:
        stop(process)


def test_without_opengl_3_3_the_app_says_so_in_one_line(tmp_path) -> None:
    env = dict(os.environ, LIGHTING_LAB_HOME=str(tmp_path), MESA_GL_VERSION_OVERRIDE="3.0",
               MESA_GLSL_VERSION_OVERRIDE="130")
    command = [sys.executable, "-m", "app"]
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    result = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "OpenGL 3.3" in lines[0] and "Traceback" not in result.stderr, result.stderr


def test_the_app_starts_where_nothing_can_be_written_and_ends_cleanly(tmp_path) -> None:
    """A guest or kiosk account: the config folder cannot be made (here it would be below a regular file, which
    holds for root too). The window opens, and SIGTERM ends it as Quit does, with nothing written anywhere."""
    import signal
    import time

    if not shutil.which("xdotool"):
        pytest.skip("needs xdotool (apt install xdotool)")
    (tmp_path / "file").write_text("")
    pid_file = tmp_path / "app.pid"
    env = dict(os.environ, LIGHTING_LAB_HOME=str(tmp_path / "file" / "lighting-lab"))
    launch = (f"import os, sys; open({str(pid_file)!r}, 'w').write(str(os.getpid())); "
              "os.execv(sys.executable, [sys.executable, '-m', 'app'])")
    command = [sys.executable, "-c", launch]
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    process = subprocess.Popen(command, cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    try:
        deadline, window = time.monotonic() + 120, []  # a hang guard: the window is up in about a second
        while time.monotonic() < deadline and process.poll() is None and not window:
            time.sleep(0.3)
            if pid_file.exists() and pid_file.read_text():
                environ = dict(item.split("=", 1) for item in Path(f"/proc/{pid_file.read_text()}/environ")
                               .read_bytes().decode().split("\0") if "=" in item)
                x_env = {**os.environ, **{k: environ[k] for k in ("DISPLAY", "XAUTHORITY") if k in environ}}
                window = subprocess.run(["xdotool", "search", "--name", "Lighting Lab"], env=x_env,
                                        capture_output=True, text=True, timeout=30).stdout.split()
        assert process.poll() is None and window, process.communicate()[1].decode()[-2000:]
        time.sleep(1.0)  # a few frames
        os.kill(int(pid_file.read_text()), signal.SIGTERM)
        _, stderr = process.communicate(timeout=60)
        assert process.returncode == 0, stderr.decode()[-2000:]
        assert "could not start" not in stderr.decode() and "Traceback" not in stderr.decode()
        assert sorted(path.name for path in tmp_path.iterdir()) == ["app.pid", "file"], "nothing else written"
    finally:
        stop(process)


def test_several_objects_in_the_panel_the_3d_view_and_the_probe(tmp_path) -> None:
    """Lesson 22: the Objects list selects, the Material section and a library material edit the selected object
    alone, a click in the 3D view selects and the Probe reads that object; Add, Duplicate, Remove and reorder with
    the buttons, each undone by Edit > Undo; lesson 21's 24 objects fit the panel at 1× and 2×, English and Korean."""
    outcome = run_scenario("objects", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 20
    for language in ("en", "ko"):
        for scale in ("1x", "2x"):
            assert (tmp_path / f"app-objects-24-{language}-{scale}.png").exists()


def test_the_plots_mark_the_pin_and_dragging_the_cutoff_line_is_undoable(tmp_path) -> None:
    outcome = run_scenario("plots", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 15
    for name in ("app-plots.png", "app-plots-dragged.png", "app-plots-lobes.png"):
        assert (tmp_path / name).exists()


@pytest.mark.parametrize("signal_name", ["SIGINT", "SIGTERM", "SIGHUP"])
def test_a_signal_ends_the_app_as_quit_does(tmp_path, signal_name) -> None:
    """Ctrl+C in the terminal, a logout or `kill`: the app closes without a traceback and saves the session
    and the layout."""
    import signal

    from app.core import presets

    lesson = REPO / "presets" / "lessons" / "12-directional-spot.json"
    process, home, app_pid = start_app(tmp_path, lesson)
    try:
        os.kill(app_pid, getattr(signal, signal_name))
        _, stderr = process.communicate(timeout=30)
        assert process.returncode == 0, stderr.decode()[-2000:]
        assert "Traceback" not in stderr.decode() and "KeyboardInterrupt" not in stderr.decode()
        assert session_scene(home) == presets.load(lesson)
        assert (home / "imgui-layout.ini").is_file(), "the layout was saved on the way out"
    finally:
        stop(process)


def test_a_second_signal_saves_the_session_and_forces_the_exit(tmp_path) -> None:
    home = tmp_path / "home"
    code = ("import os, signal\n"
            "from pathlib import Path\n"
            "from app.ui.host import LightingLab\n"
            f"app = LightingLab(None, Path({str(home)!r}))\n"
            "app.handle_signals()\n"
            "app.state.scene.material.front.shininess = 42.0  # an edit not yet committed\n"
            "os.kill(os.getpid(), signal.SIGTERM)\n"
            "assert app.state.exit_requested and app.state.quit_confirmed\n"
            "os.kill(os.getpid(), signal.SIGTERM)\n"
            "print('still running')\n")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert result.returncode == 128 + 15 and "still running" not in result.stdout, result.stderr
    assert session_scene(home).material.front.shininess == 42.0  # committed and saved


def test_a_session_with_500000_characters_of_notes_opens_again(tmp_path) -> None:
    """The session keeps the scene, notes and all: such a preset froze every start after it until session.json
    was deleted. Now `lighting-lab PRESET` and then a plain start draw the notes in the Lighting view, and a
    signal ends each between two frames, as quit does (a frame that does not end makes the status 128 + 15)."""
    import signal

    from tests.conftest import hostile_preset, pasted_text

    pasted = hostile_preset(tmp_path / "pasted.json", notes=pasted_text())
    for start in (pasted, None):
        process, pid, drawn = start_watched_app(tmp_path, start, "")
        try:
            assert drawn, "the Lighting view did not draw within a minute:\n" + stopped_output(process)
            os.kill(pid, signal.SIGTERM)
            _, stderr = process.communicate(timeout=60)
            assert process.returncode == 0, stderr.decode()[-2000:]
        finally:
            stop(process)
        assert session_scene(tmp_path / "home").notes == pasted_text()


def start_watched_app(tmp_path: Path, preset: Path | None, then: str) -> tuple[subprocess.Popen[bytes], int, bool]:
    """The app started as `lighting-lab [PRESET]` runs it (host.run_app), its Lighting view's gui watched: once
    it has drawn, a file says so, and `then` (Python, indented for the gui's body) runs. Returns (the process,
    the app's pid, whether the view drew within a minute)."""
    import time

    pid_file, drawn = tmp_path / "app.pid", tmp_path / "drawn"
    pid_file.unlink(missing_ok=True)
    drawn.unlink(missing_ok=True)
    launch = ("import os, sys, time\n"
              f"open({str(pid_file)!r}, 'w').write(str(os.getpid()))\n"
              "from app.ui.views import panel\n"
              "gui = panel.PanelView.gui\n"
              "def watched(self, state):\n"
              "    gui(self, state)\n"
              f"    open({str(drawn)!r}, 'w').close()\n"
              f"{then}\n"
              "panel.PanelView.gui = watched\n"
              "from app.ui.host import run_app\n"
              f"sys.exit(run_app({str(preset) if preset else None!r}))\n")
    command = [sys.executable, "-c", launch]
    env = dict(os.environ, LIGHTING_LAB_HOME=str(tmp_path / "home"))
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    process = subprocess.Popen(command, cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    deadline = time.monotonic() + 60  # a hang guard
    while time.monotonic() < deadline and process.poll() is None and not drawn.exists():
        time.sleep(0.2)
    return process, int(pid_file.read_text()) if pid_file.exists() else 0, drawn.exists()


def stopped_output(process: subprocess.Popen[bytes]) -> str:
    """What a process started by start_watched_app wrote to stderr, the process ended first (it may be frozen)."""
    stop(process)
    return process.communicate(timeout=30)[1].decode()[-2000:]


@pytest.mark.parametrize("signal_name", ["SIGINT", "SIGTERM"])
def test_one_signal_ends_the_app_while_its_first_frame_does_not_come(tmp_path, signal_name) -> None:
    """A frame that does not end (long notes froze the first one): the runner leaves only between frames, yet
    one Ctrl+C or SIGTERM ends the app, the session saved. The frozen frame is the Lighting view's gui asleep."""
    import signal

    from app.core import presets

    lesson = REPO / "presets" / "lessons" / "12-directional-spot.json"
    process, pid, drawn = start_watched_app(tmp_path, lesson, "    time.sleep(3600)")
    try:
        assert drawn, "the Lighting view did not draw within a minute:\n" + stopped_output(process)
        os.kill(pid, getattr(signal, signal_name))
        _, stderr = process.communicate(timeout=90)  # a hang guard: it ends about STUCK_FRAME_SECONDS later
        assert process.returncode == 128 + getattr(signal, signal_name), stderr.decode()[-2000:]
        assert "Traceback" not in stderr.decode()
        assert session_scene(tmp_path / "home") == presets.load(lesson)
    finally:
        stop(process)


def test_the_idle_app_draws_nothing_yet_a_key_wakes_it_at_once(tmp_path) -> None:
    """A true idle (no frame while nothing happens) must not cost responsiveness: a key pressed after the app
    went idle still acts within a moment (here: 4 switches diffuse off, which the autosave records)."""
    import time

    if not shutil.which("xdotool"):
        pytest.skip("needs xdotool (apt install xdotool)")
    lesson = REPO / "presets" / "lessons" / "03-lambert-diffuse.json"
    process, home, app_pid = start_app(tmp_path, lesson)
    try:
        environ = dict(item.split("=", 1) for item in
                       Path(f"/proc/{app_pid}/environ").read_bytes().decode().split("\0") if "=" in item)
        x_env = {**os.environ, **{k: environ[k] for k in ("DISPLAY", "XAUTHORITY") if k in environ}}
        time.sleep(2.0)  # past the app's second of full speed after the last event: idle now
        ticks = os.sysconf("SC_CLK_TCK")

        def cpu_seconds() -> float:
            fields = Path(f"/proc/{app_pid}/stat").read_text().rsplit(")", 1)[1].split()
            return (int(fields[11]) + int(fields[12])) / ticks

        # With an empty Mesa shader cache the idle-time warm-up (app/ui/warmup.py) can still be loading the
        # lesson's variants, compiled by its background process: it must end (a hang guard: 180 s, for a loaded
        # machine; it takes a few seconds here), and then nothing.
        settled = time.monotonic() + 180
        while time.monotonic() < settled:
            before = cpu_seconds()
            time.sleep(1.0)
            if cpu_seconds() - before < 0.02:
                break
        else:
            pytest.fail("the app never went idle: it kept a core busy for 180 s after its start")
        before, start = cpu_seconds(), time.monotonic()
        time.sleep(3.0)
        idle_share = (cpu_seconds() - before) / (time.monotonic() - start)
        assert idle_share < 0.02, f"the idle app used {idle_share:.1%} of a core"
        window = subprocess.run(["xdotool", "search", "--name", "Lighting Lab"], env=x_env, capture_output=True,
                                text=True, timeout=30).stdout.split()
        assert window, "the app's window is not on the display"
        subprocess.run(["xdotool", "windowactivate", "--sync", window[0]], env=x_env, timeout=30)
        subprocess.run(["xdotool", "key", "4"], env=x_env, timeout=30, check=True)
        deadline = time.monotonic() + 30  # a hang guard: it takes a frame
        while time.monotonic() < deadline and session_scene(home).terms.diffuse:
            time.sleep(0.1)
        assert not session_scene(home).terms.diffuse, "the key press did not reach the idle app"
        # A presenter remote's Shift+6: its four events at one instant, to the idle app. It shows att_i alone
        # (the view, not saved) and must not toggle the attenuation term, then or at the next key.
        # ImGui took the Shift release in with the 6 about one time in three: six chords catch that.
        time.sleep(2.0)
        for _ in range(6):
            subprocess.run(["xdotool", "key", "--delay", "0", "shift+6"], env=x_env, timeout=30, check=True)
            time.sleep(0.5)
        subprocess.run(["xdotool", "key", "4"], env=x_env, timeout=30, check=True)
        deadline = time.monotonic() + 30  # a hang guard: it takes a frame
        while time.monotonic() < deadline and not session_scene(home).terms.diffuse:
            time.sleep(0.1)
        terms = session_scene(home).terms
        assert terms.diffuse and terms.attenuation, f"after Shift+6s then 4: diffuse on, attenuation untouched: {terms}"
    finally:
        stop(process)


@pytest.mark.parametrize("view", ["Probe", "Plots"])
def test_the_idle_app_with_a_pin_in_the_probe_or_the_plots_draws_no_frame(tmp_path, view) -> None:
    """Probe or Plots in front with a pin read out in it: the app idles as truly as with the Lighting view in
    front (no frame while nothing happens). The bound is generous (a late warm-up frame or two may come): a view
    that redraws once a second fails it, a loaded machine does not (load slows frames, it does not make them)."""
    import time

    frames = tmp_path / "frames.txt"
    lesson = REPO / "presets" / "lessons" / "11-light-behind-surface.json"
    command = [sys.executable, "-m", "tests.idle_app", view, str(lesson), str(frames)]
    env = dict(os.environ, LIGHTING_LAB_HOME=str(tmp_path / "home"))
    if not env.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    process = subprocess.Popen(command, cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)

    def drawn() -> list[list[str]]:
        return [line.split() for line in frames.read_text().splitlines()] if frames.exists() else []

    try:
        # Up, then past the app's second of full speed and the idle-time warm-up (its last frame says it is
        # done; the background compiler wakes the app for each job): 2 s with no frame.
        deadline, quiet_since, count = time.monotonic() + 120, time.monotonic(), 0
        while time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.25)
            if len(drawn()) != count or count == 0 or drawn()[-1][3:] != ["0"]:  # (a line half written: wait)
                count, quiet_since = len(drawn()), time.monotonic()
            elif time.monotonic() - quiet_since > 2.0:
                break
        assert process.poll() is None, process.communicate()[1].decode()[-2000:]
        last = drawn()[-1]
        assert last[1:] == [view, "1", "0"], f"the {view} view is in front with the pin, the warm-up done: {last}"
        time.sleep(8.0)
        idle = len(drawn()) - count
        assert idle <= 3, f"the idle app drew {idle} frames in 8 s with the {view} view and a pin in front"
    finally:
        stop(process)


def test_the_code_views_live_numbers_edit_the_scene_undoably_and_copy_copies(tmp_path) -> None:
    outcome = run_scenario("code", tmp_path / "home", tmp_path, screen="-screen 0 1920x1080x24 -nolisten tcp")
    assert len(outcome["checks"]) >= 15
    assert (tmp_path / "app-code.png").exists()


def test_a_signal_before_the_first_frame_ends_the_app_quietly(tmp_path) -> None:
    """SIGTERM as the window comes up, before any frame is drawn (a logout at the wrong moment): hello_imgui's
    exit screenshot then fails an ImGui check, which was reported as an OpenGL problem. It ends as Quit does."""
    home = tmp_path / "home"
    code = ("import signal\n"
            "from pathlib import Path\n"
            "from app.ui import host\n"
            f"app = host.LightingLab(None, Path({str(home)!r}))\n"
            "app.handle_signals()\n"
            "params = app.runner_params()\n"
            "started = params.callbacks.post_init\n"
            "def post_init():\n"
            "    started()\n"
            "    app.close_for_signal(signal.SIGTERM)  # what the signal's handler does, before any frame\n"
            "params.callbacks.post_init = post_init\n"
            "raise SystemExit(host.run_window(app, params))\n")
    command = [sys.executable, "-c", code]
    if not os.environ.get("DISPLAY"):
        command = ["xvfb-run", "-a", "-s", XVFB_SCREEN, *command]
    result = subprocess.run(command, cwd=REPO, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "lighting-lab:" not in result.stderr, result.stderr[-2000:]
    assert (home / "session.json").is_file(), "the session is saved as Quit saves it"


def test_file_import_runs_a_gl_program_while_the_app_stays_usable_and_opens_its_frame_untitled(tmp_path) -> None:
    from tests.toolchain import build_sphere_program, xvfb_display

    out = tmp_path / "out"
    out.mkdir()
    program = build_sphere_program(out)
    with xvfb_display() as display:  # a trace for File > Import trace…, made as apitrace's users make one
        tracer = subprocess.Popen(["apitrace", "trace", "-o", str(out / "sphere.trace"), str(program)],
                                  env=dict(os.environ, DISPLAY=display), stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL, start_new_session=True)
        time.sleep(3.0)
        os.killpg(tracer.pid, signal.SIGTERM)  # the program too: its tracer writes the trace as it ends
        tracer.wait(timeout=30)
    outcome = run_scenario("import", tmp_path / "home", out)
    assert len(outcome["checks"]) >= 15
    assert (out / "app-import-dialog.png").exists() and (out / "app-imported.png").exists()


def test_the_challenges_view_plays_the_first_level_of_every_set(tmp_path) -> None:
    outcome = run_scenario("challenges", tmp_path / "home", tmp_path)
    assert len(outcome["checks"]) >= 40
    assert (tmp_path / "app-challenges-match.png").exists()
