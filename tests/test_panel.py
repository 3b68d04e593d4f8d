"""Tier 4: the control panel driven by the ImGui Test Engine under Xvfb, in a subprocess.

Run as a script (`python tests/test_panel.py OUT.json SHOTS_DIR`), this file hosts draw_panel in a tiny
test GUI, drives it by label and writes the resulting scene as JSON; the pytest test checks the values.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from app.core.model import ALL_ZERO_ATTENUATION, check_position

REPO = Path(__file__).resolve().parent.parent
XVFB = ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24 -nolisten tcp"]
WINDOW_SIZE = (1280, 800)


# ---------------------------------------------------------------- the GUI session (subprocess side)


def run_session(out_json: Path, shots: Path) -> None:
    """Host the panel in a "Lighting" window, drive it, and write the scene and checkpoints to out_json."""
    from imgui_bundle import hello_imgui, imgui
    from imgui_bundle.immapp import testing

    from app.core.model import opengl_defaults
    from app.core.state import Lens
    from app.core.term_switches import TermSwitchState
    from app.ui.views import panel

    scene = opengl_defaults()
    ui, switches, lens = panel.PanelState(), TermSwitchState(), Lens()
    checkpoints: dict[str, Any] = {}

    def gui() -> None:
        viewport = imgui.get_main_viewport()
        imgui.set_next_window_pos(viewport.work_pos)
        imgui.set_next_window_size(imgui.ImVec2(hello_imgui.em_size(36), viewport.work_size.y))
        imgui.begin("Lighting")
        panel.draw_panel(scene, ui, switches, lens)
        imgui.end()

    def terms() -> dict[str, bool]:
        return dataclasses.asdict(scene.terms)

    def drive(ctx: imgui.test_engine.TestContext) -> None:
        ctx.set_ref("//Lighting")
        ctx.yield_(3)  # a new window takes a couple of frames before it accepts input
        testing.capture(ctx, str(shots / "panel_initial.png"))

        # material: an illegal shininess typed in is clamped into [0, 128]
        ctx.item_input_value("**/" + panel.widget_label("material.shininess", "front"), 500.0)
        checkpoints["shininess_500"] = scene.material.front.shininess
        ctx.item_input_value("**/" + panel.widget_label("material.shininess", "front"), 76.8)
        checkpoints["shininess_76.8"] = scene.material.front.shininess
        # hover the slider's "(?)": right of the widget and its label
        slider = ctx.item_info("**/" + panel.widget_label("material.shininess", "front")).rect_full
        style = imgui.get_style()
        label_width = imgui.calc_text_size(panel.widget_label("material.shininess", "front"), True).x
        marker_x = (slider.max.x + style.item_inner_spacing.x + label_width + style.item_spacing.x
                    + imgui.calc_text_size("(?)").x / 2)
        ctx.mouse_move_to_pos(imgui.ImVec2(marker_x, (slider.min.y + slider.max.y) / 2))
        ctx.sleep_no_skip(0.6, 0.05)
        testing.capture(ctx, str(shots / "panel_tooltip.png"))
        # a colour above 1 is legal in GL (HDR); a value that overflows to inf is refused
        diffuse = "**/" + panel.widget_label("material.diffuse", "front")
        ctx.item_input_value(diffuse + "/##X", 1.5)
        ctx.item_input_value(diffuse + "/##Y", "1e39")
        checkpoints["diffuse_note"] = ui.notes.get("front.diffuse", "")
        ctx.item_input_value(diffuse + "/##Z", "2e6")  # finite, but beyond this app's ±1e6
        checkpoints["diffuse_note_large"] = ui.notes.get("front.diffuse", "")

        # light model
        ctx.item_click("**/" + panel.widget_label("light_model.local_viewer", "model"))

        # GL_LIGHT1: enable it from its header row, then spot and attenuation
        ctx.item_open("**/" + panel.light_header_label(1))
        ctx.item_click("**/" + panel.light_enabled_label(1))
        ctx.item_click("**/" + panel.no_spot_label(1))
        checkpoints["cutoff_after_untick"] = scene.lights[1].spot_cutoff
        ctx.item_input_value("**/" + panel.widget_label("light.spot_cutoff", "light1"), 120.0)
        checkpoints["cutoff_120"] = scene.lights[1].spot_cutoff
        ctx.item_input_value("**/" + panel.widget_label("light.spot_exponent", "light1"), 200.0)
        ctx.item_input_value("**/" + panel.widget_label("light.linear_attenuation", "light1"), 0.5)
        ctx.item_input_value("**/" + panel.widget_label("light.constant_attenuation", "light1"), 0.0)
        ctx.item_input_value("**/" + panel.widget_label("light.linear_attenuation", "light1"), 0.0)  # refused
        checkpoints["attenuation_note"] = ui.notes.get("light1.attenuation", "")
        position = "//Lighting/light1/" + panel.widget_label("light.position", "light1")
        ctx.item_input_value(position + "/$$2", 0.0)  # (0, 0, 0, 0): refused, as the preset loader does
        checkpoints["position_note"] = ui.notes.get("light1.position", "")
        checkpoints["position_after_zero"] = list(scene.lights[1].position)
        ctx.item_click("**/" + panel.positional_label(1))
        checkpoints["light1_positional"] = list(scene.lights[1].position)
        testing.capture(ctx, str(shots / "panel_light1.png"))

        # term switches: a factor off, solo, move the solo, unsolo
        ctx.item_click("**/" + panel.term_label("attenuation"))
        ctx.item_click("**/" + panel.solo_label("specular"))
        checkpoints["solo_specular"] = terms()
        ctx.item_click("**/" + panel.solo_label("diffuse"))
        checkpoints["solo_diffuse"] = terms()
        testing.capture(ctx, str(shots / "panel_solo.png"))
        ctx.item_click("**/" + panel.solo_label("diffuse"))
        checkpoints["unsolo"] = terms()

        # the rest of the light model, the back material, and light 2's space and reset
        ctx.item_click("**/" + panel.widget_label("light_model.two_side", "model"))
        # Combos are not found by "**/" wildcards: give their full ID path in the window.
        ctx.item_click("model/" + panel.widget_label("light_model.color_control", "model"))
        ctx.yield_(2)
        ctx.item_click("//$FOCUSED/$$1/GL_SEPARATE_SPECULAR_COLOR")  # imgui.combo pushes each item's index
        ctx.item_click("**/###back")
        ctx.item_input_value("**/" + panel.widget_label("material.shininess", "back"), 20.0)
        checkpoints["front_shininess_after_back_edit"] = scene.material.front.shininess
        ctx.item_open("**/" + panel.light_header_label(2))
        ctx.item_click("**/" + panel.light_enabled_label(2))
        ctx.item_click("light2/" + panel.space_label(2).replace("/", "\\/"))  # a "/" in a label is escaped
        ctx.yield_(2)
        ctx.item_click("//$FOCUSED/$$1/world")
        checkpoints["light2_space"] = scene.lights[2].space
        ctx.item_click("**/" + panel.directional_label(1))
        checkpoints["light1_directional"] = list(scene.lights[1].position)
        ctx.item_click("**/" + panel.reset_label(2))
        checkpoints["light2_after_reset"] = dataclasses.asdict(scene.lights[2])

        # the camera: gluPerspective turned into its own matrix, a row edited, a singular edit refused
        ctx.item_open("**/###camera")
        ctx.item_click("camera/" + panel.projection_label())
        ctx.yield_(2)
        ctx.item_click("//$FOCUSED/$$3/glLoadMatrix")
        checkpoints["matrix_from_perspective"] = list(scene.camera.projection_matrix or [])
        ctx.item_input_value("camera/" + panel.matrix_row_label(0) + "/$$0", 1.5)
        checkpoints["matrix_after_edit"] = list(scene.camera.projection_matrix or [])
        for column in range(4):
            ctx.item_input_value("camera/" + panel.matrix_row_label(3) + f"/$${column}", 0.0)
        checkpoints["matrix_note"] = ui.notes.get("camera.projection", "")
        testing.capture(ctx, str(shots / "panel_camera_matrix.png"))

    params = hello_imgui.SimpleRunnerParams()
    params.gui_function = gui
    params.window_title = "panel test"
    params.window_size = WINDOW_SIZE
    params.fps_idle = 0.0  # idling would throttle the engine's frames to 10 fps
    runner_params = params.to_runner_params()
    runner_params.ini_disable = True
    runner_params.renderer_backend_options.open_gl_options.anti_aliasing_samples = 0  # 2x faster on llvmpipe
    testing.run(test_function=drive, runner_params=runner_params)
    record = dataclasses.asdict(scene) | {"material": dataclasses.asdict(scene.material)}  # objects[0]'s
    out_json.write_text(json.dumps({"scene": record, "checkpoints": checkpoints}))


# ---------------------------------------------------------------- the help texts (pure, no window)

PARAMETER_KEYS = (
    "material.emission", "material.ambient", "material.diffuse", "material.specular", "material.shininess",
    "light_model.ambient", "light_model.local_viewer", "light_model.two_side", "light_model.color_control",
    "light.enabled", "light.space", "light.position", "light.directional", "light.ambient", "light.diffuse",
    "light.specular", "light.spot_direction", "light.spot_exponent", "light.spot_cutoff", "light.no_spot",
    "light.constant_attenuation", "light.linear_attenuation", "light.quadratic_attenuation",
    "color_material.enabled", "color_material.face", "color_material.mode", "vertex_color.pattern",
    "vertex_color.color", "vertex_color.second_color", "transform.scale", "transform.rotation_axis",
    "transform.rotation_deg", "transform.normals", "faces.front_face", "faces.cull_face",
    "object.name", "object.lighting", "shape.kind", "transform.steps",
)


def test_every_parameter_and_switch_has_a_full_entry() -> None:
    from app.core import help_text
    from app.core.model import TERM_NAMES

    term_keys = {f"term.{name}" for name in TERM_NAMES} | {"term.solo", "term.show", "term.all_on"}
    assert set(help_text.ENTRIES) == set(PARAMETER_KEYS) | term_keys | {"light.reset"}
    for key in PARAMETER_KEYS:
        found = help_text.entry(key)
        assert found.symbol and found.gl_name and found.meaning and found.legal_range and found.default, key
        text = help_text.tooltip(key)
        assert text.count("\n") >= 3 and found.symbol in text and found.gl_token in text, key
        assert "Range: " in text and "GL default: " in text, key
    for name in TERM_NAMES:
        assert "Off:" in help_text.entry(f"term.{name}").meaning
    assert help_text.label("material.shininess") == "s_rm  GL_SHININESS"
    with pytest.raises(KeyError, match="no help text"):
        help_text.tooltip("material.shinyness")


def test_help_texts_name_the_misconceptions_and_the_spec() -> None:
    from app.core.help_text import entry, tooltip

    for key in ("material.specular", "light.specular", "term.specular"):
        assert "n·VP_pli > 0" in tooltip(key) and "not on n·h_i" in tooltip(key) and "eq. 2.2" in tooltip(key)
    assert "scalar" in entry("material.shininess").misconception and "s_cm" in entry("material.shininess").misconception
    assert "[0, 128]" in entry("material.shininess").legal_range
    cutoff = tooltip("light.spot_cutoff")
    assert "c_rli = 180" in cutoff and "directional lights too" in cutoff and "cos(c_rli)" in cutoff
    assert "eq. 2.5" in cutoff and "[0, 90], or exactly 180" in cutoff
    assert "exponent, not an angle" in entry("light.spot_exponent").misconception
    for key in ("light.constant_attenuation", "light.linear_attenuation", "light.quadratic_attenuation"):
        text = tooltip(key)
        assert "ambient term too" in text and "exactly 1" in text and "eq. 2.4" in text
    assert "ambient intensity" in entry("light.ambient").misconception
    assert "basic colour" in entry("material.emission").misconception
    assert "a_cs" in entry("material.ambient").misconception and "a_cli" in entry("material.ambient").misconception
    assert "eq. 2.3" in tooltip("light_model.local_viewer")
    for key in ("light.diffuse", "light.specular"):
        assert entry(key).default == "light 0: (1, 1, 1, 1); lights 1–7: (0, 0, 0, 1)"
    assert "Solo leaves it" in entry("term.attenuation").meaning and "Solo leaves it" in entry("term.spot").meaning


def test_help_texts_say_which_shading_is_gl_and_what_per_vertex_changes() -> None:
    from app.core.help_text import PROBE_NOTE, SHADING, entry, tooltip
    from app.core.model import SHADINGS

    assert set(SHADING) == set(PROBE_NOTE) == set(SHADINGS)
    assert "what OpenGL 1.x/2.1 fixed-function lighting computes" in SHADING["per_vertex"]
    assert "Gouraud" in SHADING["per_vertex"] and "§2.14.7" in SHADING["per_vertex"]
    assert "Not what OpenGL 1.x/2.1 computes" in SHADING["per_fragment"]
    assert "same equation at every pixel" in SHADING["per_fragment"]
    assert "as GL 1.x/2.1 draws it" in PROBE_NOTE["per_vertex"] and "blends" in PROBE_NOTE["per_vertex"]
    assert "GL 1.x/2.1 lights the vertices only" in PROBE_NOTE["per_fragment"]
    assert "glShadeModel(GL_FLAT)" in SHADING["flat"] and "§2.14.7" in SHADING["flat"]
    assert "provoking vertex: the last" in SHADING["flat"] and "last vertex" in PROBE_NOTE["flat"]
    # Separate specular is not "the same picture without texture": per vertex the two modes differ, inside a
    # triangle only (tests/test_preset_library.py renders where).
    colour_control = entry("light_model.color_control").meaning
    assert "Per vertex (what GL draws) they agree at every vertex" in colour_control
    assert "they differ inside a triangle" in colour_control
    assert "§2.14.6" in colour_control and "§3.9" in colour_control
    # Two-sided off: back faces are dark only when the light is on the viewer's side.
    two_side = entry("light_model.two_side").meaning
    assert "stays dark" not in two_side and "lit when the light is behind the object" in two_side
    # The spot factor with its ⊙, and the unclamped cone test named as the deviation it is.
    spot = tooltip("light.spot_cutoff")
    assert "(P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli)" in spot
    assert "deviation from eq. 2.5" in spot and "like Mesa" in spot and "c_rli = 90 with s_rli = 0" in spot


def test_the_unclamped_cone_test_differs_from_eq_2_5_only_at_90_degrees_with_exponent_0() -> None:
    """What the spot tooltip says about the deviation, checked against eq. 2.5 written with its ⊙."""
    import numpy as np

    from app.core.lighting import EyeLight, cos_cutoff, spot_factor
    from app.core.model import default_light

    rng = np.random.default_rng(7)
    VP = rng.normal(size=(4000, 3))
    VP /= np.linalg.norm(VP, axis=1, keepdims=True)  # unit vectors from the vertices to the light
    axis = np.array([0.0, 0.0, -1.0])
    for cutoff in (0.0, 10.0, 45.0, 89.0, 90.0):
        for exponent in (0.0, 0.5, 2.0, 128.0):
            light = default_light(0)
            light.spot_cutoff, light.spot_exponent = cutoff, exponent
            eye_light = EyeLight(0, np.array([0.0, 0.0, 0.0, 1.0]), axis, cos_cutoff(cutoff), True, light)
            clamped = np.maximum(-VP @ axis, 0.0)  # P_pliV⊙ŝ_dli
            inside = clamped >= cos_cutoff(cutoff)
            with np.errstate(divide="ignore"):
                eq_2_5 = np.where(inside, np.power(clamped, exponent), 0.0)
            differs = np.abs(spot_factor(eye_light, VP) - eq_2_5) > 1e-12
            assert differs.any() == (cutoff == 90.0 and exponent == 0.0), (cutoff, exponent)


# ---------------------------------------------------------------- the pytest side


def _gui_command(script_args: list[str]) -> list[str]:
    command = [sys.executable, str(Path(__file__).resolve()), *script_args]
    if os.environ.get("DISPLAY"):
        return command
    if shutil.which("xvfb-run") is None:
        pytest.skip("no DISPLAY and no xvfb-run (apt-get install xvfb xauth)")
    return XVFB + command


@pytest.fixture(scope="module")
def session(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("panel")
    out_json = folder / "result.json"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    done = subprocess.run(_gui_command([str(out_json), str(folder)]), cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"GUI session failed:\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}"
    result: dict[str, Any] = json.loads(out_json.read_text())
    result["folder"] = folder
    return result


@pytest.mark.window
def test_material_and_light_model(session: dict[str, Any]) -> None:
    checks = session["checkpoints"]
    front = session["scene"]["material"]["front"]
    assert checks["shininess_500"] == 128.0
    assert checks["shininess_76.8"] == 76.8 == front["shininess"]
    assert front["diffuse"] == [1.5, 0.8, 0.8, 1.0]  # HDR colour kept; the overflow to inf refused
    assert "not a finite number" in checks["diffuse_note"]
    assert "too large; Lighting Lab takes numbers within ±1e6" in checks["diffuse_note_large"]
    assert session["scene"]["material"]["back"] == {  # only the back tab's own edit reached it
        "emission": [0.0, 0.0, 0.0, 1.0], "ambient": [0.2, 0.2, 0.2, 1.0], "diffuse": [0.8, 0.8, 0.8, 1.0],
        "specular": [0.0, 0.0, 0.0, 1.0], "shininess": 20.0,
    }
    assert session["scene"]["light_model"]["local_viewer"] is True


@pytest.mark.window
def test_light_controls(session: dict[str, Any]) -> None:
    checks = session["checkpoints"]
    light = session["scene"]["lights"][1]
    assert light["enabled"] is True
    assert checks["cutoff_after_untick"] == 30.0
    assert checks["cutoff_120"] == 90.0 == light["spot_cutoff"]
    assert light["spot_exponent"] == 128.0
    assert (light["constant_attenuation"], light["linear_attenuation"], light["quadratic_attenuation"]) == (
        0.0, 0.5, 0.0)
    assert checks["attenuation_note"] == ALL_ZERO_ATTENUATION  # the loader's words (app.model)
    assert checks["position_note"] == check_position([0.0, 0.0, 0.0, 0.0])
    assert checks["position_after_zero"] == [0.0, 0.0, 1.0, 0.0]
    assert checks["light1_positional"] == [0.0, 0.0, 1.0, 1.0]  # positional keeps xyz, sets w = 1
    assert light["diffuse"] == [0.0, 0.0, 0.0, 1.0]  # nothing else of light 1 changed
    assert session["scene"]["lights"][0]["enabled"] is True
    assert all(not other["enabled"] for other in session["scene"]["lights"][2:])


@pytest.mark.window
def test_term_switch_table(session: dict[str, Any]) -> None:
    checks = session["checkpoints"]
    factors_off = {"attenuation": False, "spot": True}
    additive = ("emission", "global_ambient", "ambient", "diffuse", "specular")
    assert checks["solo_specular"] == {**{t: t == "specular" for t in additive}, **factors_off}
    assert checks["solo_diffuse"] == {**{t: t == "diffuse" for t in additive}, **factors_off}
    assert checks["unsolo"] == {**{t: True for t in additive}, **factors_off}
    assert session["scene"]["terms"] == checks["unsolo"]


@pytest.mark.window
def test_light_model_back_material_space_and_reset(session: dict[str, Any]) -> None:
    from app.core.model import default_light

    checks = session["checkpoints"]
    scene = session["scene"]
    assert scene["light_model"]["two_side"] is True
    assert scene["light_model"]["color_control"] == "separate_specular_color"
    assert scene["material"]["back"]["shininess"] == 20.0
    assert checks["front_shininess_after_back_edit"] == 76.8  # the back tab edits only the back
    assert checks["light2_space"] == "world"
    assert checks["light1_directional"] == [0.0, 0.0, 1.0, 0.0]  # directional sets w = 0, keeps xyz
    assert checks["light2_after_reset"] == dataclasses.asdict(default_light(2))


@pytest.mark.window
def test_screenshots_written(session: dict[str, Any]) -> None:
    for name in ("panel_initial.png", "panel_tooltip.png", "panel_light1.png", "panel_solo.png"):
        shot = session["folder"] / name
        assert shot.is_file() and shot.stat().st_size > 10_000, name


if __name__ == "__main__":
    run_session(Path(sys.argv[1]), Path(sys.argv[2]))


@pytest.mark.window
def test_a_camera_turned_into_a_loaded_matrix_starts_from_its_projection_and_refuses_a_singular_one(
        session: dict[str, Any]) -> None:
    import numpy as np

    from app.core import camera as camera_math
    from app.core.model import Camera
    from app.ui.views.panel import MATRIX_ASPECT

    checks = session["checkpoints"]
    perspective = camera_math.projection_matrix(Camera(), MATRIX_ASPECT)
    assert checks["matrix_from_perspective"] == [float(v) for v in perspective.T.reshape(-1)]
    edited = list(checks["matrix_from_perspective"])
    edited[0] = 1.5
    assert checks["matrix_after_edit"] == edited
    assert "singular" in checks["matrix_note"]
    camera = session["scene"]["camera"]
    assert camera["projection"] == "matrix"
    assert camera["projection_matrix"][3::4] != [0.0, 0.0, 0.0, 0.0], "the last row kept one number"
    assert np.linalg.det(np.array(camera["projection_matrix"]).reshape(4, 4)) != 0.0
