"""Drives the real Lighting Lab app with the ImGui Test Engine, as a user would (mouse, keys, menus).

Run by tests/test_app.py in a subprocess under Xvfb (the app's runner owns its process's GL/GLX state):
    python -m tests.app_driver SCENARIO HOME OUT
It writes OUT/result.json ({"checks": [...], "failures": [...]}) and screenshots into OUT.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import os
import re
import sys
import time
import traceback
from collections.abc import Callable
from pathlib import Path

# isort: off
from imgui_bundle import hello_imgui, imgui
from imgui_bundle.immapp import testing
# isort: on

import numpy as np

from app.core import actions, presets
from app.core.camera import projection_matrix, to_eye_space, view_matrix
from app.core.lighting import evaluate
from app.core.model import MESH_FILE, opengl_defaults
from app.ui.dialogs import IMPORT_TITLE, TITLES
from app.ui.host import ADD_ONS, LightingLab
from app.ui.layout import widget_label
from app.ui.views import SIDE, VIEWS
from app.ui.views.browser import PresetBrowser
from app.ui.views.code import TEXT_CHILD, CodeView
from app.ui.views.viewport import Viewport

Context = imgui.test_engine.TestContext
TOLERANCE = 3 / 255  # per-fragment pixels vs the numpy equation at the analytic sphere point


class Checks:
    def __init__(self) -> None:
        self.passed: list[str] = []
        self.failures: list[str] = []

    def check(self, ok: bool, what: str) -> None:
        (self.passed if ok else self.failures).append(what)


def chord(key: imgui.Key, *mods: imgui.Key) -> int:
    value = int(key)
    for mod in mods:
        value |= int(mod)
    return value


def menu_path(path: str) -> str:
    """A menu path as the user reads it in English ("File/Open…") as the Test Engine reference that finds it
    in any language: every menu and item is "shown text###stable ID" (the top menus' and submenus' ID their
    English name, a command's item its id in app/ui/commands.py); parts that are IDs already stay."""
    from app.ui import commands

    top, *items = path.split("/")
    parts, menu = [f"###{top}"], top
    for item in items:
        command = next((c for c in commands.COMMANDS if c.menu == menu and c.label == item), None)
        if command is not None:
            parts.append(f"###{command.id}")
        elif item.startswith("###") or item.endswith("×"):  # an ID already, or a UI scale ("1.5×", not translated)
            parts.append(item)
        else:
            parts.append({"Recent files": "###recent"}.get(item, f"###{item}"))
            menu = item  # a submenu: View/Views/Probe
    return "//##MainMenuBar/" + "/".join(parts)


def settle(ctx: Context, frames: int = 4) -> None:
    ctx.yield_(frames)


def choose_shading(ctx: Context, label: str) -> None:
    """Pick a shading ("flat", "per-vertex", "per-fragment") in the 3D view's toolbar combo (its items' IDs are
    the scene's names, "###per_vertex", in every language)."""
    ctx.set_ref("//###Viewport")
    ctx.combo_click(f"##shading/###{label.replace('-', '_')}")
    ctx.set_ref("")


def sphere_pixel(app: LightingLab, normal_world: np.ndarray) -> tuple[tuple[int, int], np.ndarray]:
    """Where the unit sphere's point with this outward normal lands in the viewport image, and what
    the numpy equation says its colour is there (eye space from the scene camera)."""
    scene = app.state.scene
    view = view_matrix(scene.camera)
    point = normal_world / np.linalg.norm(normal_world)
    x, y = image_position(app, point)
    expected = evaluate(scene, *to_eye_space(view, point, point)).color[0, :3]  # the unit sphere: n = V
    return (int(x), int(y)), expected


def image_position(app: LightingLab, point_world: np.ndarray) -> tuple[float, float]:
    """Where a world point appears in the viewport's image, in pixels from its top-left corner."""
    scene = app.state.scene
    width, height = viewport(app).size
    clip = projection_matrix(scene.camera, width / height) @ view_matrix(scene.camera) @ np.append(point_world, 1.0)
    ndc = clip[:3] / clip[3]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def viewport(app: LightingLab) -> Viewport:
    view = app.view("Viewport")
    assert isinstance(view, Viewport)
    return view


def code_view(app: LightingLab) -> CodeView:
    view = app.view("Code")
    assert isinstance(view, CodeView)
    return view


def browser(app: LightingLab) -> PresetBrowser:
    view = app.view("Presets")
    assert isinstance(view, PresetBrowser)
    return view


def viewport_image(ctx: Context, app: LightingLab) -> np.ndarray:
    """The 3D view's pixels (its texture, without the legend drawn over it), read on the GUI thread:
    the test function runs on another one, and GL belongs to the GUI thread."""
    read: list[np.ndarray] = []
    app.call_soon(lambda: read.append(viewport(app).read_pixels()))
    settle(ctx, 2)
    assert read, "the GUI thread did not run the read"
    return read[0]


def viewport_rgb(ctx: Context, app: LightingLab, pixel: tuple[int, int]) -> np.ndarray:
    return viewport_image(ctx, app)[pixel[1], pixel[0]].astype(float) / 255.0


SHININESS = "//###Lighting/**/" + widget_label("material.shininess", "front")


def scenario_edit(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Move the shininess slider, switch and solo terms with keys and checkboxes, undo and redo."""
    scene = app.state.scene
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]  # so shininess shows (the default s_cm is 0)
    settle(ctx)
    app.state.document.commit_edit()
    probe = np.array([0.25, 0.2, 1.0])  # a point near the highlight of the headlight
    colours = {}
    for shininess in (5.0, 60.0):
        ctx.item_input_value(SHININESS, shininess)
        settle(ctx)
        checks.check(scene.material.front.shininess == shininess, f"the slider set s_rm = {shininess}")
        pixel, expected = sphere_pixel(app, probe)
        got = viewport_rgb(ctx, app, pixel)
        colours[shininess] = got
        checks.check(float(np.abs(got - expected).max()) <= TOLERANCE,
                     f"s_rm {shininess}: viewport pixel {got.round(3)} = evaluate {expected.round(3)}")
    checks.check(float(np.abs(colours[5.0] - colours[60.0]).max()) > 0.1, "the slider visibly changed the pixel")

    # The window on screen shows that colour where the viewport's image is drawn.
    from PIL import Image

    testing.capture(ctx, str(out / "app-shininess.png"))
    screen = np.array(Image.open(out / "app-shininess.png").convert("RGB")).astype(float) / 255.0
    x0, y0 = viewport(app).image_origin
    on_screen = screen[int(y0) + pixel[1], int(x0) + pixel[0]]
    checks.check(float(np.abs(on_screen - colours[60.0]).max()) <= 1 / 255,
                 f"the window shows the viewport's colour: {on_screen.round(3)}")

    ctx.key_press(chord(imgui.Key._4))  # diffuse off
    settle(ctx)
    checks.check(not scene.terms.diffuse, "key 4 switched diffuse off")
    pixel, expected = sphere_pixel(app, probe)
    checks.check(float(np.abs(viewport_rgb(ctx, app, pixel) - expected).max()) <= TOLERANCE,
                 "with diffuse off the viewport matches evaluate")
    ctx.key_press(chord(imgui.Key._5, imgui.Key.mod_shift))  # solo specular
    settle(ctx)
    terms = scene.terms
    checks.check(terms.specular and not (terms.emission or terms.global_ambient or terms.ambient or terms.diffuse),
                 "Shift+5 soloed specular")
    pixel, expected = sphere_pixel(app, np.array([-0.8, -0.5, 0.4]))  # far from the highlight: black
    checks.check(float(viewport_rgb(ctx, app, pixel).max()) <= 2 / 255 and float(expected.max()) < 1e-3,
                 "solo specular leaves the unlit part black")
    ctx.key_press(chord(imgui.Key._5, imgui.Key.mod_shift))  # unsolo: back to diffuse off, others on
    settle(ctx)
    checks.check(terms.emission and terms.global_ambient and terms.ambient and not terms.diffuse
                 and terms.specular, "Shift+5 again restored the switches")
    ctx.item_click("//**/###term.diffuse")
    settle(ctx)
    checks.check(terms.diffuse, "the diffuse checkbox switched it back on")
    testing.capture(ctx, str(out / "app-edit.png"))

    before_undo = scene.material.front.shininess
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx)
    checks.check(not app.state.scene.terms.diffuse, "Ctrl+Z undid the checkbox")
    for _ in range(4):  # the solo's restore, the solo, key 4, then s_rm = 60
        ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
        settle(ctx)
    checks.check(app.state.scene.material.front.shininess == 5.0, "Ctrl+Z went back to s_rm = 5")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl, imgui.Key.mod_shift))
    settle(ctx)
    checks.check(app.state.scene.material.front.shininess == before_undo, "Ctrl+Shift+Z redid s_rm = 60")
    ctx.item_input_value(SHININESS, 500.0)
    settle(ctx)
    checks.check(app.state.scene.material.front.shininess == 128.0, "typing 500 into s_rm gives 128")


def scenario_factor_view(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Show a factor alone (Shift+7: spot_i) on the spot lesson, per fragment and per vertex."""
    from app.core.resources import presets_dir

    lesson = presets_dir() / "lessons" / "10-spot-per-fragment.json"
    checks.check(actions.open_preset(app.state, lesson, shipped=True), "the spot lesson opened")
    settle(ctx)
    scene = app.state.scene
    before = scene.copy()
    ctx.item_click("//**/###Show lights")  # the white cone marker would count as lit pixels
    ctx.key_press(chord(imgui.Key._7, imgui.Key.mod_shift))
    settle(ctx, 3)
    checks.check(app.state.lens.factor_view == "spot", "Shift+7 shows spot_i alone")
    checks.check(app.state.scene == before, "showing a factor changes nothing in the scene")
    image = viewport_image(ctx, app).astype(int)
    # spot_i · d_cli with a white light: white inside the cone, black (0, not the ambient) outside it.
    lit = image.max(axis=2)
    checks.check(lit.max() >= 250 and (lit > 200).sum() > 500, "the cone shows as white")
    background = np.round(np.array(scene.view.background) * 255).astype(int)
    surface = np.abs(image - background).max(axis=2) > 1
    checks.check(int(((lit < 2) & surface).sum()) > 5000, "the plane outside the cone is black: no ambient")
    testing.capture(ctx, str(out / "app-factor-view.png"))
    choose_shading(ctx, "per-vertex")
    settle(ctx, 3)
    checks.check(int((viewport_image(ctx, app).max(axis=2) > 200).sum()) == 0,
                 "per vertex the cone falls between the vertices: spot_i is 0 at all of them")
    ctx.item_click("//**/###show.spot")
    settle(ctx, 3)
    checks.check(app.state.lens.factor_view is None, "Show again returns to the lit colour")
    switched_off_factor(ctx, app, out, checks)


def switched_off_factor(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Key 6, then Shift+6, on lesson 8: att_i is switched off, so the picture is the light's colour wherever it
    reaches, one flat colour, and the banner says that the factor is off instead of showing it."""
    from app.core.resources import presets_dir

    lesson = presets_dir() / "lessons" / "08-attenuation.json"
    checks.check(actions.open_preset(app.state, lesson, shipped=True), "the attenuation lesson opened")
    settle(ctx)
    ctx.key_press(imgui.Key._6)
    settle(ctx, 2)
    ctx.key_press(chord(imgui.Key._6, imgui.Key.mod_shift))
    recorder = drawn_while_settling(ctx, 3)
    scene = app.state.scene
    checks.check(not scene.terms.attenuation and app.state.lens.factor_view == "attenuation",
                 "6 switched att_i off and Shift+6 shows it alone")
    drawn = " ".join(d.text for d in recorder.drawn)
    checks.check("att_i is switched off (key 6)" in drawn and "Showing att_i alone" not in drawn,
                 f"the banner says that att_i is switched off: {drawn[-300:]}")
    checks.check("alone, but it is switched off, so the equation uses 1" in drawn,
                 "the Lighting view says so under its terms too")
    image = viewport_image(ctx, app).astype(int)
    background = np.round(np.array(scene.view.background) * 255).astype(int)
    surface = image[np.abs(image - background).max(axis=2) > 1]
    colour = np.round(np.array(scene.lights[0].diffuse[:3]) * 255)
    checks.check(len(surface) > 5000 and float(np.abs(surface - colour).max()) <= 1,
                 f"the plane is the light's colour d_cl0 {colour} everywhere: {len(surface)} px, "
                 f"{np.unique(surface, axis=0)[:3]}")
    testing.capture(ctx, str(out / "app-factor-view-switched-off.png"))


def open_by_path(ctx: Context, title: str, path: Path) -> None:
    """File > Open… / Save As… with the in-app path dialog (no native dialog tool on this machine)."""
    ctx.menu_click(menu_path(f"File/{title}"))
    settle(ctx, 3)
    answer_path(ctx, "open" if title.startswith("Open") else "save", path)


def answer_path(ctx: Context, kind: str, path: Path) -> None:
    """Type `path` into the in-app path dialog of the request `kind` (dialogs.TITLES) and press OK."""
    popup = TITLES[kind]
    ctx.item_click(f"//###{popup}/##path")
    ctx.key_chars_replace(str(path))
    ctx.item_click(f"//###{popup}/###OK")
    settle(ctx, 3)


def scenario_files(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Open a good preset and a broken one, save as, reopen, and the unsaved-changes question."""
    good = out / "good.json"
    scene = opengl_defaults()
    scene.name = "good scene"
    scene.material.front.diffuse = [0.9, 0.2, 0.1, 1.0]
    scene.shape.kind = "torus"
    presets.save(scene, good)
    broken = out / "broken.json"
    broken.write_text(good.read_text().replace('"shininess": 0', '"shininess": 300', 1))
    settle(ctx)

    open_by_path(ctx, "Open…", good)
    checks.check(app.state.scene == presets.load(good), "File > Open loaded the preset")
    checks.check(app.state.document.path == good.resolve(), "the document now has the file's path")
    before = app.state.scene.copy()
    open_by_path(ctx, "Open…", broken)
    checks.check(app.state.error is not None and "material.front.shininess" in app.state.error,
                 f"the loader's message is shown: {app.state.error}")
    checks.check(app.state.scene == before, "a broken preset leaves the scene untouched")
    testing.capture(ctx, str(out / "app-broken-preset.png"))
    ctx.item_click("//###Problem/###OK")
    settle(ctx)
    checks.check(app.state.error is None, "OK dismissed the message")

    ctx.item_input_value(SHININESS, 33.0)
    settle(ctx)
    checks.check(app.state.document.dirty, "an edit makes the document dirty")
    checks.check("*" in app.state.document.title, "the title shows unsaved changes")
    saved = out / "saved.json"
    open_by_path(ctx, "Save As…", saved)
    checks.check(saved.exists() and presets.load(saved) == app.state.scene, "Save As wrote the scene")
    checks.check(not app.state.document.dirty and "*" not in app.state.document.title,
                 "after saving nothing is unsaved")
    page = out / "saved.html"  # File > Export web page…: the scene as one page, in the in-app path dialog
    ctx.menu_click(menu_path("File/Export web page…"))
    settle(ctx, 3)
    answer_path(ctx, "web", page)
    data = page.read_text(encoding="utf-8").split('<script type="application/json" id="lab-data">', 1)[-1]
    exported = presets.loads(json.dumps(json.loads(data.split("</script>", 1)[0])["preset"]))
    checks.check(page.exists() and exported == app.state.scene, "Export web page wrote the scene into the page")
    checks.check("saved.html" in app.state.status and app.state.error is None,
                 f"the status bar says where the page went: {app.state.status}")

    ctx.item_input_value(SHININESS, 99.0)
    settle(ctx)
    ctx.menu_click(menu_path("File/Open…"))
    settle(ctx, 3)
    checks.check(ctx.item_exists("//###Before going on/###Cancel"), "opening asks before discarding changes")
    ctx.item_click("//###Before going on/###Cancel")
    settle(ctx)
    checks.check(app.state.scene.material.front.shininess == 99.0, "Cancel kept the edit")
    ctx.menu_click(menu_path("File/Open…"))
    settle(ctx, 3)
    ctx.item_click("//###Before going on/###Discard changes")
    settle(ctx, 3)
    ctx.item_click(f"//###{TITLES['open']}/##path")
    ctx.key_chars_replace(str(saved))
    ctx.item_click(f"//###{TITLES['open']}/###OK")
    settle(ctx, 3)
    reopened = app.state.scene
    checks.check(reopened.material.front.shininess == 33.0 and reopened.shape.kind == "torus",
                 "reopening the saved file gives the saved scene")

    ctx.menu_click(menu_path("File/Reset to OpenGL defaults"))
    settle(ctx, 3)
    checks.check(app.state.scene == opengl_defaults(), "Reset gives GL's defaults (no question: undoable)")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx)
    checks.check(app.state.scene == presets.load(saved), "Ctrl+Z undid the reset")
    recent = app.state.document.settings.recent_files
    checks.check(recent[:2] == [str(saved.resolve()), str(good.resolve())], f"recent files, newest first: {recent}")
    ctx.menu_click(menu_path("File/Recent files/###recent1"))
    settle(ctx, 3)
    checks.check(app.state.document.path == good.resolve(), "File > Recent files reopened good.json")
    app.on_drop(None, [str(saved)])  # what GLFW's drop callback receives for a file dropped on the window
    settle(ctx)
    checks.check(app.state.scene == presets.load(saved), "a dropped preset opens")
    app.on_drop(None, [str(good)])
    settle(ctx)
    checks.check(not ctx.item_exists("//###Before going on/###Cancel"), "no question: nothing was unsaved")
    checks.check(app.state.scene == presets.load(good), "a dropped preset opens")


def scenario_session_write(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    ctx.item_input_value(SHININESS, 42.0)
    app.state.scene.lights[3].enabled = True
    settle(ctx)
    checks.check(app.state.scene.material.front.shininess == 42.0, "edited before closing")


def scenario_session_read(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    settle(ctx)
    scene = app.state.scene
    checks.check(scene.material.front.shininess == 42.0 and scene.lights[3].enabled,
                 "the next start restored the last session")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx)
    checks.check(app.state.scene.material.front.shininess == 42.0, "a restored session starts a fresh history")


def scenario_odd_home(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Started on a settings.json with ui_scale 0 and a broken session.json (test_app writes them): the window
    opens, says what it repaired; Ctrl+S onto a read-only file asks; a failing autosave shows in the status."""
    import errno

    from app.core import document as document_module

    settle(ctx)
    checks.check("ui_scale: 0 is not allowed" in app.state.status and "session.json could not be read"
                 in app.state.status, f"the status line says what was repaired: {app.state.status}")
    checks.check(app.state.document.settings.ui_scale == 1.0, "ui_scale reset to 1")
    lesson = out / "read-only.json"
    presets.save(opengl_defaults(), lesson)
    lesson.chmod(0o444)
    actions.open_preset(app.state, lesson)
    ctx.item_input_value(SHININESS, 21.0)
    settle(ctx)
    ctx.key_press(chord(imgui.Key.s, imgui.Key.mod_ctrl))
    settle(ctx, 3)
    checks.check(ctx.item_exists("//###Before going on/###Overwrite"), "Ctrl+S onto a read-only file asks")
    testing.capture(ctx, str(out / "app-read-only.png"))
    checks.check(presets.load(lesson).material.front.shininess == 0.0, "nothing written before the answer")
    ctx.item_click("//###Before going on/###Overwrite")
    settle(ctx, 3)
    checks.check(presets.load(lesson).material.front.shininess == 21.0, "Overwrite saved it")

    def full(path: object, data: bytes) -> None:
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    real_write = document_module.atomic_write_bytes
    document_module.atomic_write_bytes = full  # type: ignore[assignment]
    ctx.item_input_value(SHININESS, 22.0)
    settle(ctx)
    error = app.state.document.autosave_error or ""
    checks.check("No space left on device" in error, f"a failing autosave is reported: {error}")
    testing.capture(ctx, str(out / "app-autosave-failed.png"))
    document_module.atomic_write_bytes = real_write
    app.state.document.save_session()
    checks.check(app.state.document.autosave_error is None, "the next autosave that works clears it")


def scenario_presentation(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """F11 fullscreen, Tab hides the panel, F12 screenshot, F1 help, UI scale and the high-contrast theme."""
    import glfw

    settle(ctx)
    window = app.glfw_window()
    windowed = glfw.get_window_size(window)
    ctx.key_press(chord(imgui.Key.f11))
    settle(ctx, 6)
    mode = glfw.get_video_mode(glfw.get_primary_monitor())
    checks.check(glfw.get_window_size(window) == (mode.size.width, mode.size.height),
                 f"F11: fullscreen {glfw.get_window_size(window)}")
    testing.capture(ctx, str(out / "app-fullscreen.png"))
    ctx.key_press(chord(imgui.Key.f11))
    settle(ctx, 6)
    checks.check(glfw.get_window_size(window) == windowed, "F11 again: back to the window")

    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx)
    checks.check(not app.state.show_panel and not ctx.item_exists(SHININESS), "Tab hid the panel")
    checks.check(viewport(app).size[0] >= 1260, f"the 3D view fills the window: {viewport(app).size}")
    testing.capture(ctx, str(out / "app-panel-hidden.png"))
    ctx.key_press(chord(imgui.Key._4))  # diffuse off with the panel hidden: the view says so
    settle(ctx)
    testing.capture(ctx, str(out / "app-panel-hidden-diffuse-off.png"))
    ctx.key_press(chord(imgui.Key._4))
    settle(ctx)
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx)
    checks.check(app.state.show_panel, "Tab showed it again")

    ctx.key_press(chord(imgui.Key.f12))
    settle(ctx)
    shots = sorted((out / "Pictures" / "Lighting Lab").glob("lighting-lab-*.png"))
    checks.check(len(shots) == 1, f"F12 wrote a screenshot: {shots} ({app.state.status})")
    if shots:
        from PIL import Image

        checks.check(np.array_equal(np.array(Image.open(shots[0])), viewport_image(ctx, app)),
                     "the screenshot holds the viewport's pixels")
    taken: list[Path | None] = []
    app.call_soon(lambda: taken.extend([app.screenshot(), app.screenshot()]))  # within one second, mostly
    settle(ctx, 2)
    shots = sorted((out / "Pictures" / "Lighting Lab").glob("lighting-lab-*.png"))
    checks.check(len(taken) == 2 and None not in taken and len(set(taken)) == 2 and len(shots) == 3,
                 f"two screenshots at once are two more files (-2, -3 … in the same second): {shots}")

    ctx.menu_click(menu_path("View/Frame time"))
    settle(ctx, 8)
    parts = app.clock.averages()
    checks.check(app.state.show_frame_time and parts.get("frame", 0.0) > 0.0 and set(parts) - {"idle_work"} == {
        "scene", "ui_build", "ui_draw", "swap", "frame"},  # idle_work: thumbnails and shader warm-up, while any
                 f"View > Frame time: the status line reads out {parts}")
    ctx.menu_click(menu_path("View/Frame time"))

    ctx.key_press(chord(imgui.Key.f1))
    settle(ctx)
    checks.check(app.state.show_keys and ctx.item_exists("//###Keys"), "F1 opened the keys help")
    testing.capture(ctx, str(out / "app-help.png"))
    ctx.key_press(chord(imgui.Key.f1))

    from app.ui import window

    font_before, sizes_before = imgui.get_font_size(), window.style_sizes()
    ctx.menu_click(menu_path("View/UI scale/2×"))
    settle(ctx, 4)
    checks.check(app.state.document.settings.ui_scale == 2.0, "View > UI scale > 2× set the scale")
    checks.check(imgui.get_font_size() >= 1.9 * font_before, f"fonts doubled: {font_before} → {imgui.get_font_size()}")
    testing.capture(ctx, str(out / "app-scale-2x.png"))
    ctx.menu_click(menu_path("View/High-contrast theme"))
    ctx.menu_click(menu_path("View/UI scale/1.5×"))
    ctx.menu_click(menu_path("View/UI scale/1×"))
    ctx.menu_click(menu_path("View/High-contrast theme"))
    settle(ctx, 4)
    changed = {name: (value, sizes_before[name]) for name, value in window.style_sizes().items()
               if name in sizes_before and value != sizes_before[name]}
    checks.check(not changed, f"2× → high contrast → 1.5× → 1× → default theme: every style size as at the start "
                              f"({changed})")
    ctx.menu_click(menu_path("View/High-contrast theme"))
    settle(ctx, 4)
    checks.check(app.state.document.settings.high_contrast, "the high-contrast theme is on")
    testing.capture(ctx, str(out / "app-high-contrast.png"))


def scenario_browser(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The preset browser: thumbnails render, one click opens a shipped lesson; a teacher's folder."""
    from app.core.resources import presets_dir

    ctx.window_focus("//###Presets")
    lessons = sorted((presets_dir() / "lessons").glob("*.json"))
    checks.check(len(lessons) >= 10, f"{len(lessons)} lessons are shipped")

    def all_drawn() -> bool:  # ~30 ms of thumbnails a frame, each variant compiled in the background first
        entries = browser(app).entries
        return all(p in entries and entries[p].thumbnail is not None for p in lessons)

    wait_for(ctx, all_drawn, 120.0)  # on an empty Mesa shader cache the compiles take a while
    drawn = [browser(app).entries[p].thumbnail is not None for p in lessons if p in browser(app).entries]
    checks.check(len(drawn) == len(lessons) and all(drawn), "every lesson has a thumbnail")
    testing.capture(ctx, str(out / "app-browser.png"))
    lesson = lessons[0]
    ctx.item_click(f"//**/##{lesson.stem}")
    settle(ctx)
    checks.check(app.state.scene == presets.load(lesson), f"one click opened {lesson.name}")
    checks.check(app.state.document.path is None,
                 "a shipped preset opens as an untitled copy (Save never writes into it)")
    app.state.scene.material.front.shininess = 7.0  # an edit to the untitled copy, and an orbit
    app.state.scene.camera.eye = [2.0, 2.0, 3.0]
    edited = app.state.scene.copy()
    settle(ctx)
    ctx.item_click(f"//**/##{lessons[1].stem}")
    settle(ctx, 3)
    checks.check(not ctx.item_exists("//###Before going on") and app.state.scene == presets.load(lessons[1]),
                 "an edited and orbited lesson: one click opens the next one, no question")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx, 3)
    checks.check(app.state.scene == edited, "Ctrl+Z brings back the edited lesson, as it was")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl, imgui.Key.mod_shift))
    settle(ctx, 3)
    checks.check(app.state.scene == presets.load(lessons[1]), "Ctrl+Shift+Z goes to the next lesson again")

    own = out / "my-presets"
    own.mkdir()
    mine = opengl_defaults()
    mine.name = "my own scene"
    mine.shape.kind = "cube"
    presets.save(mine, own / "mine.json")
    (own / "broken.json").write_text("{ not json")
    ctx.item_click("//**/###add folder")
    settle(ctx, 3)
    ctx.item_click("//###Add a folder of presets/##path")
    ctx.key_chars_replace(str(own))
    ctx.item_click("//###Add a folder of presets/###OK")
    settle(ctx, 30)
    checks.check(str(own.resolve()) in app.state.document.settings.preset_folders,
                 "the folder was added and is remembered")
    broken_entry = browser(app).entries.get(own.resolve() / "broken.json")
    checks.check(broken_entry is not None and broken_entry.error is not None and "broken.json" in broken_entry.error,
                 "a broken preset in the folder shows the loader's message")
    ctx.scroll_to_bottom("//###Presets")  # the teacher's folder is listed after the shipped presets
    settle(ctx, 3)
    ctx.item_click("//**/##mine")
    settle(ctx)
    checks.check(app.state.scene == mine and app.state.document.path == (own / "mine.json").resolve(),
                 "one click opened the teacher's own preset as that file")
    testing.capture(ctx, str(out / "app-browser-own-folder.png"))


def screen_position(app: LightingLab, point_world: np.ndarray) -> tuple[float, float]:
    """Where a world point appears in the window, in pixels (through the viewport's image)."""
    x, y = image_position(app, point_world)
    x0, y0 = viewport(app).image_origin
    return x0 + x, y0 + y


def viewport_centre(app: LightingLab) -> imgui.ImVec2:
    x0, y0 = viewport(app).image_origin
    return imgui.ImVec2(x0 + viewport(app).size[0] * 0.3, y0 + viewport(app).size[1] * 0.5)


def scenario_viewport(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Orbit, zoom and pan with the mouse; a slider drag never turns the camera; light markers; the gizmo."""
    scene = app.state.scene
    settle(ctx)
    eye = np.array(scene.camera.eye)
    ctx.mouse_move_to_pos(viewport_centre(app))
    ctx.mouse_drag_with_delta(imgui.ImVec2(120, 0))
    settle(ctx)
    moved = np.array(scene.camera.eye)
    checks.check(not np.allclose(moved, eye), f"a left drag orbited the camera: {eye} → {moved.round(3)}")
    checks.check(abs(np.linalg.norm(moved) - np.linalg.norm(eye)) < 1e-6, "orbiting keeps the distance")
    ctx.mouse_move_to_pos(viewport_centre(app))
    ctx.mouse_wheel_y(-2.0)
    settle(ctx)
    checks.check(np.linalg.norm(scene.camera.eye) > np.linalg.norm(moved) * 1.1, "the wheel zoomed out")
    target = np.array(scene.camera.target)
    ctx.mouse_move_to_pos(viewport_centre(app))
    ctx.mouse_drag_with_delta(imgui.ImVec2(0, 60), imgui.MouseButton_.right)
    settle(ctx)
    checks.check(not np.allclose(scene.camera.target, target), "a right drag panned the view")
    ctx.item_click("//**/###Reset view")
    settle(ctx)
    x0, y0 = viewport(app).image_origin
    ctx.mouse_move_to_pos(imgui.ImVec2(x0 + viewport(app).size[0] / 2, y0 + viewport(app).size[1] / 2))
    ctx.key_down(chord(imgui.Key.left_alt))
    settle(ctx, 3)
    checks.check(ctx.item_exists("//##Tooltip_00"), "Alt + hover shows the probe's tooltip")
    testing.capture(ctx, str(out / "app-probe.png"))
    ctx.key_up(chord(imgui.Key.left_alt))
    settle(ctx)
    checks.check(scene.camera.eye == [0.0, 0.0, 5.0] and scene.camera.target == [0.0, 0.0, 0.0],
                 "Reset view restored the camera")

    camera_before = scene.camera.eye[:]
    ctx.item_drag_with_delta(SHININESS, imgui.ImVec2(80, 0))
    settle(ctx)
    checks.check(scene.material.front.shininess > 0.0, "dragging the s_rm slider changed it")
    checks.check(scene.camera.eye == camera_before, "a slider drag did not turn the camera")

    light = scene.lights[1]
    light.enabled = True
    light.space = "world"
    light.position = [1.2, 0.9, 1.0, 1.0]
    light.diffuse = [1.0, 0.1, 0.1, 1.0]
    settle(ctx)
    x, y = screen_position(app, np.array(light.position[:3]))
    image = viewport_image(ctx, app)
    x0, y0 = viewport(app).image_origin
    marker = image[int(y - y0), int(x - x0)].astype(int)
    checks.check(marker[0] > 150 and marker[1] < 80 and marker[2] < 80,
                 f"the point light is drawn as a red marker where it is: {marker}")

    ctx.set_ref("//###Viewport")
    ctx.combo_click("Move light/GL_LIGHT1")
    ctx.set_ref("")
    settle(ctx, 3)
    checks.check(app.state.lens.selected_light == 1, "GL_LIGHT1 picked for the gizmo")
    before = light.position[:]
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    settle(ctx, 2)
    ctx.mouse_down(0)
    for step in range(1, 9):
        ctx.mouse_move_to_pos(imgui.ImVec2(x + 6 * step, y))
        settle(ctx, 1)
    ctx.mouse_up(0)
    settle(ctx, 3)
    checks.check(light.position != before and light.position[3] == 1.0,
                 f"dragging the gizmo moved the light: {before} → {[round(v, 3) for v in light.position]}")
    checks.check(scene.camera.eye == [0.0, 0.0, 5.0], "the gizmo drag did not turn the camera")
    testing.capture(ctx, str(out / "app-gizmo.png"))


def scenario_hidpi(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """On a 192-dpi screen everything is twice as big, the UI scale multiplies on top."""

    settle(ctx)
    factor = hello_imgui.dpi_window_size_factor()
    checks.check(abs(factor - 2.0) < 0.05, f"the DPI factor is 2: {factor}")
    em = hello_imgui.em_size()
    checks.check(em >= 26.0, f"fonts follow the DPI: 1 em = {em} px")
    checks.check(viewport(app).size[0] >= 1000, f"the 3D view uses the bigger window: {viewport(app).size}")
    testing.capture(ctx, str(out / "app-hidpi.png"))
    app.state.lens.show_lights = False  # nothing drawn over the picture
    ctx.mouse_move_to_pos(imgui.ImVec2(5, imgui.get_io().display_size.y - 5))
    settle(ctx, 4)
    shown, texture = picture_on_screen(ctx, app, out, "app-hidpi-picture")
    checks.check(shown.shape == texture.shape and np.array_equal(shown, texture),
                 f"the screen shows the 3D view's picture exactly, {texture.shape[1]}×{texture.shape[0]}")


def picture_on_screen(ctx: Context, app: LightingLab, out: Path, name: str) -> tuple[np.ndarray, np.ndarray]:
    """The 3D view's rectangle of the window as shown, and its texture: (H, W, 3) uint8 each."""
    pixels = window_pixels(ctx, out, name)
    x0, y0 = (round(value) for value in viewport(app).image_origin)
    width, height = viewport(app).size
    return pixels[y0:y0 + height, x0:x0 + width], viewport_image(ctx, app)


def drawn_area(app: LightingLab) -> dict[str, float]:
    """What ImGui drew in the frame just drawn (run after its draw, app.after_draw): each draw list's triangles'
    area inside their clip rectangles, in px², by the list's owner window."""
    import ctypes

    areas: dict[str, float] = {}
    for draw_list in imgui.get_draw_data().cmd_lists:
        vertices, indices = draw_list.vtx_buffer.size(), draw_list.idx_buffer.size()
        if not vertices or not indices:
            continue
        # ImDrawVert: pos (2 floats), uv (2 floats), colour (4 bytes); imgui-bundle's ImDrawIdx is 32-bit
        vertex = np.ctypeslib.as_array((ctypes.c_float * (vertices * 5)).from_address(
            draw_list.vtx_buffer.data_address())).reshape(vertices, 5)[:, :2].astype(float)
        index = np.ctypeslib.as_array((ctypes.c_uint32 * indices).from_address(
            draw_list.idx_buffer.data_address())).astype(np.int64)
        area = 0.0
        for command in draw_list.cmd_buffer:
            chosen = index[command.idx_offset:command.idx_offset + command.elem_count] + command.vtx_offset
            assert chosen.size == 0 or chosen.max() < vertices, "ImDrawIdx is not 32-bit here"
            clip = command.clip_rect
            for triangle in vertex[chosen].reshape(-1, 3, 2):
                area += clipped_area(triangle, (clip.x, clip.y, clip.z, clip.w))
        areas[draw_list._owner_name] = areas.get(draw_list._owner_name, 0.0) + area
    return areas


def clipped_area(triangle: np.ndarray, rect: tuple[float, float, float, float]) -> float:
    """The area of a triangle (3, 2) inside rect (x0, y0, x1, y1): Sutherland–Hodgman, then the shoelace."""
    polygon = [tuple(point) for point in triangle]
    for axis, bound, keep_above in ((0, rect[0], True), (0, rect[2], False), (1, rect[1], True), (1, rect[3], False)):
        clipped = []
        for a, b in zip(polygon, polygon[1:] + polygon[:1], strict=True):
            a_in, b_in = ((p[axis] >= bound) == keep_above or p[axis] == bound for p in (a, b))
            if a_in:
                clipped.append(a)
            if a_in != b_in:
                t = (bound - a[axis]) / (b[axis] - a[axis])
                clipped.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
        polygon = clipped
        if not polygon:
            return 0.0
    edges = zip(polygon, polygon[1:] + polygon[:1], strict=True)
    return abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in edges)) / 2


def scenario_picture(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The 3D view's picture reaches the screen exactly, docked (put on the framebuffer by the renderer before
    ImGui draws) and floating (an ImGui image); ImGui paints each pixel of the window less than once a frame;
    the window is not multisampled."""
    app.state.lens.show_lights = False  # nothing drawn over the picture
    ctx.mouse_move_to_pos(imgui.ImVec2(1270, 710))  # no hover, no tooltip
    settle(ctx, 6)
    samples = on_gui_thread(ctx, app, lambda: app.renderer.ctx.screen.samples)
    checks.check(samples == 0, f"the window's framebuffer has no multisampling: {samples} samples")
    shown, texture = picture_on_screen(ctx, app, out, "app-picture-docked")
    checks.check(shown.shape == texture.shape and np.array_equal(shown, texture),
                 f"docked, the screen shows the 3D view's picture exactly: {shown.shape}, largest difference "
                 f"{np.abs(shown.astype(int) - texture).max() if shown.shape == texture.shape else 'n/a'}")
    areas: list[dict[str, float]] = []
    app.after_draw.append(lambda: areas.append(drawn_area(app)))
    settle(ctx, 2)
    width, height = (imgui.get_io().display_size.x, imgui.get_io().display_size.y)
    painted = sum(areas[0].values()) / (width * height) if areas else float("nan")
    checks.check(painted < 0.6, f"ImGui paints {painted:.2f}× the window's area a frame (< 0.6×: no layer of "
                 f"background under the views, the picture not among them): {areas[0] if areas else None}")
    flags = hello_imgui.get_runner_params().docking_params.dockable_window_of_name(
        app.dock_labels["Lighting"]).imgui_window_flags
    checks.check(bool(flags & imgui.WindowFlags_.no_background), "a docked view draws no background")

    checks.check(viewport(app).presented, "docked, the renderer put the picture on the framebuffer")
    ctx.key_press(chord(imgui.Key.tab))  # presenting: the full-window view alone, its picture put directly
    ctx.mouse_move_to_pos(imgui.ImVec2(1279, 0))  # the cursor is drawn: on the menu bar, clear of the picture
    settle(ctx, 6)
    checks.check(viewport(app).presented and app.presenting, "presenting, the picture goes on the framebuffer")
    shown, texture = picture_on_screen(ctx, app, out, "app-picture-presenting")
    # ImGui clips a window's content one pixel inside its border, the picture included, as ImGui's image did
    checks.check(shown.shape == texture.shape and np.array_equal(shown[1:-1, 1:-1], texture[1:-1, 1:-1])
                 and texture.shape[1] == 1280, f"presenting, the screen shows the whole-window picture exactly "
                 f"inside the window's clip rectangle: {texture.shape}")
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx, 6)
    checks.check(app.state.show_panel and not app.presenting and ctx.item_exists(SHININESS)
                 and app.side_view_shown == "Lighting", "back from presenting, the Lighting tab is in front")
    checks.check(viewport(app).presented, "docked again, the picture goes on the framebuffer")
    ctx.mouse_move_to_pos(imgui.ImVec2(1270, 710))
    settings = app.state.document.settings
    for high_contrast in (True, False):  # under the docked views is the window's clear colour: the theme's
        settings.high_contrast = high_contrast
        settle(ctx, 4)
        pixels = window_pixels(ctx, out, f"app-picture-theme-{int(high_contrast)}")
        x0, y0 = viewport(app).image_origin
        margin = pixels[round(y0) + 20, round(x0) - 3].astype(int)  # the 3D view's padding, left of the picture
        colour = imgui.get_style().color_(imgui.Col_.window_bg)
        expected = np.round(np.array([colour.x, colour.y, colour.z]) * 255)
        checks.check(np.abs(margin - expected).max() <= 1, f"{'high-contrast' if high_contrast else 'dark'} theme: "
                     f"the docked views' background is the theme's window background: {margin} vs {expected}")
    ctx.dock_clear(app.dock_labels["Viewport"])  # no tab to drag it out by: its tab bar is hidden
    settle(ctx, 6)
    checks.check(not viewport(app).presented, "floating, the 3D view is an ImGui image")
    shown, texture = picture_on_screen(ctx, app, out, "app-picture-floating")
    checks.check(shown.shape == texture.shape and np.array_equal(shown, texture),
                 "floating, the screen shows the 3D view's picture exactly")
    flags = hello_imgui.get_runner_params().docking_params.dockable_window_of_name(
        app.dock_labels["Viewport"]).imgui_window_flags
    checks.check(not flags & imgui.WindowFlags_.no_background, "floating, the 3D view has a background")


def type_into_dialog(title: str, path: Path, location_shortcut: bool) -> None:
    """Type a path into a zenity (GTK) file dialog with xdotool, as a user would, and press Enter."""
    import subprocess

    deadline = time.monotonic() + 30
    while True:  # the dialog process may take a while to map its window on a busy machine
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", title, "windowfocus", "--sync"],
                               timeout=30, capture_output=True)
        if found.returncode == 0:
            break
        if time.monotonic() > deadline:
            raise RuntimeError(f"no visible window {title!r}: {found.stderr.decode().strip()}")
        time.sleep(0.3)
    time.sleep(0.5)  # GTK needs a moment before it takes keys
    if location_shortcut:
        subprocess.run(["xdotool", "key", "ctrl+l"], timeout=10, check=True)  # the open dialog's location field
        time.sleep(0.3)
    else:
        subprocess.run(["xdotool", "key", "ctrl+a"], timeout=10, check=True)  # replace the suggested name
    subprocess.run(["xdotool", "type", "--delay", "5", str(path)], timeout=30, check=True)
    subprocess.run(["xdotool", "key", "Return"], timeout=10, check=True)


def drawn_while_settling(ctx: Context, frames: int):  # type: ignore[no-untyped-def]
    """The strings drawn over the next `frames` frames (a tests/drawn_strings.py Recorder)."""
    from tests import drawn_strings

    with drawn_strings.installed() as recorder, drawn_strings.recording(recorder):
        settle(ctx, frames)
    return recorder


def wait_for(ctx: Context, condition: Callable[[], bool], seconds: float = 60.0) -> bool:
    """Step frames until `condition` holds; False after `seconds`, a hang guard far above normal."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        ctx.yield_(1)
        if condition():
            return True
        time.sleep(0.05)
    return False


def scenario_native_dialogs(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """File > Open… and Save As… through the native dialogs (portable-file-dialogs → zenity)."""
    good = out / "native.json"
    scene = opengl_defaults()
    scene.name = "opened through zenity"
    presets.save(scene, good)
    settle(ctx)
    ctx.menu_click(menu_path("File/Open…"))
    settle(ctx, 2)
    type_into_dialog("Open a preset", good, location_shortcut=True)
    checks.check(wait_for(ctx, lambda: app.state.scene.name == "opened through zenity"),
                 "the native Open dialog opened the preset")
    app.state.scene.material.front.shininess = 12.0
    settle(ctx)
    saved = out / "saved-natively.json"
    ctx.menu_click(menu_path("File/Save As…"))
    settle(ctx, 2)
    type_into_dialog("Save the preset as", saved, location_shortcut=False)
    checks.check(wait_for(ctx, saved.exists), "the native Save As dialog wrote the file")
    if saved.exists():
        checks.check(presets.load(saved).material.front.shininess == 12.0, "with the edited scene")


def scenario_probe(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Pin points by clicking the object; the Probe view reads them out live; Copy; the vectors are drawn."""
    from app.core import analysis
    from app.core.resources import presets_dir

    lesson = presets_dir() / "lessons" / "11-light-behind-surface.json"
    checks.check(actions.open_preset(app.state, lesson, shipped=True), "lesson 11 opened")
    settle(ctx, 3)
    scene = app.state.scene
    centre = np.array([0.0, 0.0, 1.0])  # faces the viewer; the light is behind the surface there
    x, y = screen_position(app, centre)
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    ctx.mouse_click(0)
    settle(ctx, 3)
    lens = app.state.lens
    checks.check(len(lens.pins) == 1 and lens.active_pin == 0, f"a click pinned one point: {lens.pins}")
    if lens.pin is not None:
        checks.check(float(np.abs(np.array(lens.pin.position) - centre).max()) < 0.02,
                     f"the pin sits where the click was: {np.round(lens.pin.position, 3)}")
    readout = analysis.pinned_readout(scene, lens.pin)
    checks.check(readout is not None and readout.lights[0].f == 0 and readout.lights[0].n_dot_h > 0.3,
                 "on the dark side f_i = 0 although n·ĥ_i > 0")
    checks.check(scene.camera.eye == [0.0, 0.0, 3.6], "the click did not turn the camera")
    checks.check(app.side_view_shown == "Probe", f"pinning brought the Probe forward: {app.side_view_shown} in front")
    ctx.window_focus("//###Probe")
    settle(ctx, 3)
    checks.check(ctx.item_exists("//###Probe/###Copy"), "the Probe view shows the readout")
    ctx.item_click("//###Probe/###Copy")
    settle(ctx)
    checks.check("f_i = 0" in imgui.get_clipboard_text() and "n·ĥ_i" in imgui.get_clipboard_text(),
                 "Copy put the readout on the clipboard")
    testing.capture(ctx, str(out / "app-probe-dark-side.png"))

    # A second pin near the highlight: the pixel and (n⊙ĥ)^s_rm change together with the shininess.
    h = readout.lights[0].h if readout is not None else np.array([0.7, 0.3, 0.6])
    near_highlight = (h + 0.6 * centre) / np.linalg.norm(h + 0.6 * centre)
    x, y = screen_position(app, near_highlight)
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    ctx.mouse_click(0)
    settle(ctx, 3)
    checks.check(len(lens.pins) == 2 and lens.active_pin == 1, "a second click added pin 2")
    powers, pixels = [], []
    ctx.window_focus("//###Lighting")
    settle(ctx, 3)
    ctx.item_click("//###Lighting/###scene notes")  # fold the lesson's notes: the material comes into view
    settle(ctx, 3)
    for shininess in (3.0, 30.0):
        ctx.item_input_value(SHININESS, shininess)
        settle(ctx, 3)
        pinned = analysis.pinned_readout(app.state.scene, lens.pin)
        assert pinned is not None
        powers.append(pinned.lights[0].specular_power)
        px, py = image_position(app, np.array(lens.pins[1].position))
        shown = viewport_image(ctx, app)[int(py), int(px)].astype(float) / 255.0
        pixels.append(shown)
        checks.check(float(np.abs(shown - pinned.color[:3]).max()) <= TOLERANCE,
                     f"s_rm {shininess}: the pixel {shown.round(3)} is the readout's c {pinned.color[:3].round(3)}")
    checks.check(powers[1] < powers[0] - 0.1 and pixels[1].sum() < pixels[0].sum() - 0.1,
                 f"raising s_rm lowers (n⊙ĥ)^s_rm {np.round(powers, 3)} and darkens the pixel")
    shown = app.state.pin_pixel
    checks.check(shown is not None and np.allclose(np.array(shown.rgb) / 255.0, pixels[1], atol=0.5 / 255),
                 f"the Probe view's shown colour is the image's pixel at the pin: {shown}")
    choose_shading(ctx, "per-vertex")
    settle(ctx, 4)
    shown = app.state.pin_pixel
    pinned = analysis.pinned_readout(app.state.scene, lens.pin)
    if shown is not None and pinned is not None:
        blend = analysis.triangle_blend(app.state.scene, shown.triangle, pinned.position, pinned.face)
        checks.check(float(np.abs(blend.color[:3] - np.array(shown.rgb) / 255.0).max()) <= 2 / 255,
                     f"per vertex the three vertices' blend {blend.color[:3].round(3)} is the pixel {shown.rgb}")
    else:
        checks.check(False, "per vertex the pin's pixel and readout are there")
    choose_shading(ctx, "flat")
    settle(ctx, 4)
    shown = app.state.pin_pixel
    pinned = analysis.pinned_readout(app.state.scene, lens.pin)
    checks.check(app.state.scene.view.shading == "flat", "the toolbar's shading combo picked flat")
    if shown is not None and pinned is not None:
        flat = analysis.pixel_blend(app.state.scene, "flat", shown.triangle, pinned.position, pinned.face)
        checks.check(flat is not None and float(np.abs(flat.color[:3] - np.array(shown.rgb) / 255.0).max())
                     <= 2 / 255, f"flat the triangle's last vertex's colour is the pixel {shown.rgb}")
    else:
        checks.check(False, "flat the pin's pixel and readout are there")
    choose_shading(ctx, "per-vertex")
    settle(ctx, 4)
    ctx.window_focus("//###Probe")
    settle(ctx, 3)
    testing.capture(ctx, str(out / "app-probe-vectors.png"))
    ctx.mouse_move_to_pos(viewport_centre(app))
    ctx.mouse_drag_with_delta(imgui.ImVec2(90, 0))
    settle(ctx)
    checks.check(app.state.scene.camera.eye != [0.0, 0.0, 3.6], "orbited")
    ctx.item_click("//**/###Reset view")
    settle(ctx)
    checks.check(app.state.scene.camera.eye == [0.0, 0.0, 3.6], "Reset view returns to the lesson's own camera")
    pins_belong_to_their_surface(ctx, app, out, checks)


def pins_belong_to_their_surface(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Lesson 11's pins, then lesson 10 (a plane): no old pin, vector or readout is drawn over the new scene; undo
    brings the sphere and its pins back."""
    from app.core.resources import presets_dir
    from tests import drawn_strings

    pinned = len(app.state.lens.pins)
    checks.check(app.state.pin is not None, "lesson 11 has its pins before the next lesson opens")
    checks.check(actions.open_preset(app.state, presets_dir() / "lessons" / "10-spot-per-fragment.json",
                                     shipped=True), "lesson 10 opened")
    settle(ctx, 3)
    with drawn_strings.installed() as recorder, drawn_strings.recording(recorder):
        for title in ("Probe", "Plots", "Viewport"):
            ctx.window_focus(f"//###{title}")
            settle(ctx, 3)
    drawn = recorder.strings()
    pin_words = re.compile(r"outside the cone|Marked on each plot|^VP_pl\d  θ = |^ĥ_\d  n·ĥ = |^n$")
    stale = sorted(text for text in drawn if pin_words.search(text))
    checks.check(not stale, f"on lesson 10's plane nothing of lesson 11's pins is drawn: {stale[:4]}")
    checks.check("Click the object in the 3D view" in " ".join(d.text for d in recorder.drawn),
                 "the Probe view asks for a pin on the plane")
    checks.check(app.state.pin is None and app.state.pin_pixel is None, "no pin is read out on the plane")
    testing.capture(ctx, str(out / "app-probe-next-lesson.png"))
    actions.undo(app.state)
    settle(ctx, 3)
    checks.check(app.state.scene.shape.kind == "sphere" and len(app.state.pins) == pinned
                 and app.state.pin_pixel is not None, "undo brings lesson 11's sphere back with its pins")


def scenario_plots(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The Plots view marks a pin on its four plots; dragging the cutoff line sets c_rli, clamped, undoably."""
    from app.core import analysis, curves
    from app.core.state import Pin
    from app.ui.views.plots import PlotsView

    scene = opengl_defaults()
    light = scene.lights[0]
    light.space = "world"
    light.position = [0.6, 1.6, 1.8, 1.0]
    light.spot_direction = [-0.6, -1.6, -1.8]  # at the sphere's centre
    light.spot_cutoff, light.spot_exponent = 30.0, 4.0
    light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 0.5, 0.2, 0.1
    scene.material.front.specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.shininess = 30.0
    app.state.document.replace_scene(scene)
    point = np.array([0.3, 0.5, 0.8]) / np.linalg.norm([0.3, 0.5, 0.8])  # on the unit sphere, inside the cone
    actions.pin_point(app.state, Pin(position=point.tolist(), normal=point.tolist(), face="front"))
    settle(ctx, 3)
    checks.check(app.side_view_shown == "Probe", "pinning brought the Probe forward")
    ctx.window_focus("//###Plots")
    settle(ctx, 4)
    view = app.view("Plots")
    assert isinstance(view, PlotsView)
    for plot in ("##attenuation", "##spot", "##angle", "##lobes"):
        checks.check(ctx.item_exists(f"//###Plots/{plot}"), f"the Plots view shows {plot[2:]}")
    readout = analysis.pinned_readout(app.state.scene, app.state.lens.pin)
    mark = curves.marked(readout, 0) if readout is not None else None
    checks.check(view.marked == mark, "the view marks the pin's readout on its plots")
    checks.check(mark is not None and mark.attenuation is not None and mark.attenuation[1] < 1.0
                 and mark.spot is not None and 0.0 < mark.spot[1] < 1.0 and mark.specular[1] > 0.0,
                 f"the pin is lit, inside the cone and attenuated: {mark}")
    testing.capture(ctx, str(out / "app-plots.png"))

    checks.check(view.cutoff_line is not None, "the spot plot draws the cutoff line")
    if view.cutoff_line is None:
        return
    app.state.document.commit_edit()
    before = app.state.scene.lights[0].spot_cutoff
    x, y = view.cutoff_line
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    settle(ctx, 2)
    ctx.mouse_down(0)
    active = []
    for step in range(1, 9):
        ctx.mouse_move_to_pos(imgui.ImVec2(x + 5 * step, y))
        settle(ctx, 1)
        active.append(view.dragging_cutoff and imgui.is_any_item_active())
    ctx.mouse_up(0)
    settle(ctx, 3)
    dragged = app.state.scene.lights[0].spot_cutoff
    checks.check(all(active), f"while dragged the line is ImGui's active item, so no undo step is cut: {active}")
    checks.check(before < dragged <= 90.0, f"dragging the cutoff line right widened the cone: {before} → {dragged}")
    testing.capture(ctx, str(out / "app-plots-dragged.png"))
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx)
    checks.check(app.state.scene.lights[0].spot_cutoff == before, "one Ctrl+Z undid the whole drag")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl, imgui.Key.mod_shift))
    settle(ctx)
    checks.check(app.state.scene.lights[0].spot_cutoff == dragged, "Ctrl+Shift+Z redid it")

    settle(ctx, 2)
    x, y = view.cutoff_line
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    settle(ctx, 2)
    ctx.mouse_down(0)
    for step in range(1, 6):
        ctx.mouse_move_to_pos(imgui.ImVec2(x + 80 * step, y))  # far past the right end of the plot
        settle(ctx, 1)
    ctx.mouse_up(0)
    settle(ctx, 3)
    checks.check(app.state.scene.lights[0].spot_cutoff == 90.0,
                 f"c_rli stops at GL's 90: {app.state.scene.lights[0].spot_cutoff}")

    app.state.scene.lights[0].spot_exponent = 40.0  # as the s_rli slider would: the plot follows the scene
    settle(ctx, 3)
    ctx.scroll_to_bottom("//###Plots")
    settle(ctx, 3)
    testing.capture(ctx, str(out / "app-plots-lobes.png"))
    readout = analysis.pinned_readout(app.state.scene, app.state.lens.pin)
    checks.check(readout is not None and view.marked == curves.marked(readout, 0) and view.marked.spot is not None
                 and view.marked.spot[1] == readout.lights[0].spot_formula,
                 "after the edits the marks are the new readout's")
    actions.clear_pins(app.state)
    settle(ctx, 3)
    checks.check(view.marked is None, "without a pin nothing is marked")
    plot_marks_past_the_terminator(ctx, app, out, checks)


def plot_marks_past_the_terminator(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Lesson 11, a pin past the terminator: the mark on the f_i·(n⊙ĥ_i)^s_rm curve is labelled with that
    product, 0, not with (n⊙ĥ_i)^s_rm, which the Probe shows > 0 there."""
    from app.core import analysis
    from app.core.resources import presets_dir
    from app.core.state import Pin

    lesson = presets_dir() / "lessons" / "11-light-behind-surface.json"
    checks.check(actions.open_preset(app.state, lesson, shipped=True), "lesson 11 opened")
    point = (np.array([0.3, 0.0, 0.95]) / np.linalg.norm([0.3, 0.0, 0.95])).tolist()  # past it, near ĥ_0
    actions.pin_point(app.state, Pin(point, point, "front"))
    readout = analysis.pinned_readout(app.state.scene, app.state.pin)
    checks.check(readout is not None and readout.lights[0].f == 0 and readout.lights[0].specular_power > 0.3,
                 "the pin is past the terminator, with (n⊙ĥ_0)^s_rm > 0")
    settle(ctx, 3)
    checks.check(app.side_view_shown == "Plots", "a pin while the Plots are in front leaves them in front")
    ctx.scroll_to_item_y("//###Plots/##angle")
    recorder = drawn_while_settling(ctx, 3)
    drawn = recorder.strings()
    checks.check("f_0·(n⊙ĥ_0)^s_rm = 0" in drawn and not any(text.startswith("(n⊙ĥ") for text in drawn),
                 f"the specular mark is labelled with what is plotted: {sorted(t for t in drawn if 's_rm =' in t)}")
    testing.capture(ctx, str(out / "app-plots-past-the-terminator.png"))


def window_pixels(ctx: Context, out: Path, name: str) -> np.ndarray:
    """The whole window as shown (ImGui's drawing over the 3D image included), (H, W, 3) uint8."""
    from PIL import Image

    path = out / f"{name}.png"
    testing.capture(ctx, str(path))
    return np.array(Image.open(path).convert("RGB"))


def ring(pixels: np.ndarray, centre: tuple[float, float], inner: float, outer: float) -> np.ndarray:
    """The pixels (N, 3) between radius `inner` and `outer` around `centre` (x, y)."""
    ys, xs = np.mgrid[:pixels.shape[0], :pixels.shape[1]]
    distance = np.hypot(xs - centre[0], ys - centre[1])
    return pixels[(distance >= inner) & (distance <= outer)]


def scenario_markers(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Every enabled light is seen: GL's headlight end-on as ⊗ even when black, a light off the image as an
    arrow on the image's edge, and black or negative lights outlined."""
    scene = app.state.scene
    em = imgui.get_font_size()
    settle(ctx, 6)
    x0, y0 = viewport(app).image_origin
    width, height = viewport(app).size
    centre = screen_position(app, np.array([0.0, 0.0, 1.9]))  # the headlight's arrow tail, on the line of sight
    white = window_pixels(ctx, out, "markers-white-headlight")
    dark = int((ring(white, centre, 0.35 * em, 1.1 * em).max(axis=1) < 110).sum())
    checks.check(dark > 20, f"GL's white headlight over its bright highlight: the ⊗'s dark outline shows ({dark} px)")
    scene.lights[0].diffuse = [-1.0, -1.0, -1.0, 1.0]  # a negative headlight: dark sphere, black marker colour
    settle(ctx, 6)
    shown = window_pixels(ctx, out, "markers-headlight")
    bright = int((ring(shown, centre, 0.7 * em, 1.1 * em).min(axis=1) > 200).sum())
    checks.check(bright > 20, f"the black headlight, seen end-on, is drawn as an outlined ⊗: {bright} light pixels")
    ctx.item_click("//**/###Show lights")
    settle(ctx, 4)
    hidden = window_pixels(ctx, out, "markers-hidden")
    dark = int((ring(hidden, centre, 0.7 * em, 1.1 * em).min(axis=1) > 200).sum())
    checks.check(dark == 0, f"with Show lights off the ⊗ is gone: {dark} light pixels")
    ctx.item_click("//**/###Show lights")

    scene.lights[1].enabled = True
    scene.lights[1].diffuse = [1.0, 0.0, 0.0, 1.0]
    scene.lights[1].position = [40.0, 0.0, 0.0, 1.0]  # far right of the view, in eye space
    settle(ctx, 6)
    edge = window_pixels(ctx, out, "markers-off-screen")
    band = edge[int(y0 + 0.3 * height):int(y0 + 0.7 * height), int(x0 + width - 2.5 * em):int(x0 + width)]
    red = int(((band[..., 0] > 180) & (band[..., 1] < 60) & (band[..., 2] < 60)).sum())
    checks.check(red > 30, f"a light off the image's right edge: a red arrow on that edge ({red} red pixels)")
    scene.lights[1].position = [0.0, 0.0, 40.0, 1.0]  # behind the eye
    settle(ctx, 6)
    behind = window_pixels(ctx, out, "markers-behind")
    bottom = behind[int(y0 + height - 2.5 * em):int(y0 + height), int(x0):int(x0 + width)]
    red = int(((bottom[..., 0] > 180) & (bottom[..., 1] < 60) & (bottom[..., 2] < 60)).sum())
    checks.check(red > 30, f"a light behind the eye: a red arrow on the bottom edge ({red} red pixels)")
    markers_kept_apart(ctx, app, out, checks)


def markers_kept_apart(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Eight lights at GL's defaults are one sign with all their numbers, the white headlight's; a black point light
    over the dark background is ringed; a light's label stays inside the image; the legend leaves an arrow's tail
    in sight."""
    from app.core.state import Pin

    em = imgui.get_font_size()
    scene = opengl_defaults()
    for light in scene.lights:
        light.enabled = True  # all at GL's default place, (0, 0, 1, 0): L1–7 black, L0 white
    app.state.document.replace_scene(scene)
    recorder = drawn_while_settling(ctx, 4)
    labels = sorted(text for text in recorder.strings() if re.fullmatch(r"L[\d,–L]+", text))
    checks.check(labels == ["L0–L7"], f"eight lights at one place: one sign labelled L0–L7: {labels}")
    centre = screen_position(app, np.array([0.0, 0.0, 1.9]))
    shown = window_pixels(ctx, out, "markers-eight-defaults")
    # the ⊗'s middle ring is the drawn light's colour: white (GL_LIGHT0), not a black one's
    white = int((ring(shown, centre, 0.8 * em, 0.95 * em).min(axis=1) > 235).sum())
    checks.check(white > 10, f"the shared sign is the white headlight's: {white} white pixels on its ring")

    scene = opengl_defaults()
    black = scene.lights[1]
    black.enabled, black.space, black.diffuse = True, "world", [0.0, 0.0, 0.0, 1.0]
    black.position = [1.5, -0.9, 0.0, 1.0]  # beside the sphere, over the dark background
    top = scene.lights[2]
    top.enabled, top.space, top.position = True, "world", [0.0, 1.55, 0.0, 1.0]  # at the image's top edge
    app.state.document.replace_scene(scene)
    settle(ctx, 4)
    x, y = screen_position(app, np.array(black.position[:3]))
    shown = window_pixels(ctx, out, "markers-black-point-light")
    bright = int((ring(shown, (x, y), 0.3 * em, 1.0 * em).min(axis=1) > 180).sum())
    checks.check(bright > 10, f"a black point light over the dark background is ringed: {bright} light pixels")
    view = viewport(app)
    x0, y0 = view.image_origin
    width, height = view.size
    outside = [rect for rect in view.sign_rects if rect[0] < x0 - 0.5 or rect[1] < y0 - 0.5
               or rect[0] + rect[2] > x0 + width + 0.5 or rect[1] + rect[3] > y0 + height + 0.5]
    checks.check(not outside, f"every light's sign and label is inside the image: {outside}")

    scene = opengl_defaults()
    light = scene.lights[0]
    light.space = "world"
    scene.camera.eye = [0.0, 0.0, 2.6]  # closer: an arrow's tail (1.9 from the centre) reaches the corner
    # the tail where the legend's first line is: the ray through that pixel, where it is 1.9 from the centre
    ndc = np.array([(1.6 * em) / width * 2 - 1, 1 - (0.9 * em) / height * 2, 1.0, 1.0])
    inverse = np.linalg.inv(projection_matrix(scene.camera, width / height) @ view_matrix(scene.camera))
    far = inverse @ ndc
    eye, ray = np.array(scene.camera.eye), far[:3] / far[3] - np.array(scene.camera.eye)
    ray /= np.linalg.norm(ray)
    t = -(eye @ ray) - np.sqrt((eye @ ray) ** 2 - (eye @ eye - 1.9 ** 2))  # the nearer crossing
    tail = eye + t * ray
    light.position = [*map(float, tail / 1.9), 0.0]
    app.state.document.replace_scene(scene)
    settle(ctx, 4)
    tx, ty = screen_position(app, tail)
    legend = view.legend_rect
    covered = legend is not None and (legend[0] < tx < legend[0] + legend[2] and legend[1] < ty < legend[1] + legend[3])
    checks.check(legend is not None and not covered, f"the legend {legend} moved off the arrow's tail at {tx, ty}")
    window_pixels(ctx, out, "markers-legend-moved")

    scene = opengl_defaults()
    scene.lights[0].diffuse = [-1.0, -1.0, -1.0, 1.0]  # a negative light: its VP_pl0 drawn in black
    scene.lights[0].position = [0.6, 0.5, 1.0, 0.0]
    app.state.document.replace_scene(scene)
    actions.pin_point(app.state, Pin([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], "front"))
    settle(ctx, 4)
    shown = window_pixels(ctx, out, "markers-negative-light-vectors")
    labels = dict(view.vector_labels)
    rect = next((r for label, r in labels.items() if label.startswith("VP_pl0")), None)
    if rect is None:
        checks.check(False, f"the negative light's VP_pl0 is labelled: {list(labels)}")
        return
    x, y, w, h = (int(round(v)) for v in rect)
    bright = int((shown[y:y + h, x:x + w].min(axis=2) > 180).sum())
    checks.check(bright > 15, f"the black VP_pl0 label is readable on its dark box: {bright} light pixels")


LAYOUT_SIZES = ((1280, 720), (1600, 900), (1920, 1080))
LAYOUT_SCALES = (1.0, 1.5, 2.0)
SIDE_VIEWS = tuple(spec.title for spec in VIEWS if spec.dock == SIDE)  # every view of the side, from the registry
MIN_CODE_LINES = 6  # the Code view shows at least this many lines of code at every size and scale
MIN_VIEWPORT_SHARE = 0.40


def overflowing_items(ctx: Context, title: str) -> list[str]:
    """The items of window `title`, on screen, that stick out of its visible region left or right or have no
    width, and the window itself if its contents are wider than it (text included); [] when all fit."""
    from imgui_bundle.imgui import internal

    window = internal.find_window_by_name(f"###{title}")  # "Lighting###Lighting", "조명###Lighting"
    if window is None or window.hidden or not window.active:
        return [f"{title}: not shown"]
    name = window.name
    problems = []
    items = imgui.test_engine.TestItemList()
    ctx.gather_items(items, f"//###{title}", -1)
    room = window.inner_rect.max.x - window.inner_rect.min.x - 2 * window.window_padding.x  # as ImGui's ScrollMax.x
    if window.content_size.x > room + 0.5:
        widest = sorted((items.get_by_index(n) for n in range(items.get_size())), key=lambda i: -i.rect_full.max.x)[:3]
        problems.append(f"{title}: contents {window.content_size.x:.0f} px wide in {room:.0f} px (widest: " + ", ".join(
            f"{imgui.test_engine.find_item_debug_label(imgui.get_current_context(), i.id_) or i.id_!r} at "
            f"({i.rect_full.min.x:.0f}, {i.rect_full.min.y:.0f}), "
            f"{i.rect_full.max.x - i.rect_full.min.x:.0f} px wide, to "
            f"{i.rect_full.max.x - window.inner_rect.max.x + window.window_padding.x:+.0f} px" for i in widest) + ")")
    for n in range(items.get_size()):
        item = items.get_by_index(n)
        rect, clip = item.rect_full, item.window.inner_clip_rect
        if item.window.name != name and not item.window.name.startswith(f"{name}/"):
            continue  # a popup or the dock host
        if item.window.name.startswith(f"{name}/{TEXT_CHILD}"):
            continue  # the Code view's code: it does not wrap, its own child region scrolls sideways
        if rect.max.y <= clip.min.y or rect.min.y >= clip.max.y or rect.max.y <= rect.min.y:
            continue  # scrolled out of sight, or nothing drawn
        label = imgui.test_engine.find_item_debug_label(imgui.get_current_context(), item.id_) or str(item.id_)
        if rect.max.x - rect.min.x < 1.0:
            problems.append(f"{title}: {label!r} has no width")
        elif rect.min.x < clip.min.x - 1.0 or rect.max.x > clip.max.x + 1.0:
            problems.append(f"{title}: {label!r} spans x {rect.min.x:.0f}..{rect.max.x:.0f}, "
                            f"the window shows {clip.min.x:.0f}..{clip.max.x:.0f}")
    return problems


def set_look(ctx: Context, app: LightingLab, scale: float, high_contrast: bool) -> None:
    """The UI scale and theme, set as View > UI scale and View > High-contrast theme set them (the menus
    themselves are driven in scenario_presentation; here the matrix of setups must stay quick)."""
    def change() -> None:
        settings = app.state.document.settings
        settings.ui_scale, settings.high_contrast = scale, high_contrast

    app.call_soon(change)
    settle(ctx, 3)


def scenario_layout(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Every resolution, UI scale and theme of a lecture: nothing cut or zero-wide in any view, the 3D view
    keeps its share of the window, and the text meets WCAG AA contrast. Writes a screenshot of each."""
    import glfw

    from app.ui import theme, window

    window_handle = app.glfw_window()
    shots = bool(os.environ.get("LIGHTING_LAB_LAYOUT_SHOTS"))  # tests/presenting_screenshots.py sets it
    scene = app.state.scene
    scene.lights[1].enabled = True  # a light header opened, with its every field, and a spot light's cone
    scene.lights[1].position = [1.0, 1.0, 2.0, 1.0]
    scene.lights[1].spot_cutoff = 30.0
    app.state.document.commit_edit()
    settle(ctx)
    scene.lights[1].diffuse = [1.0, 0.6, 0.2, 1.0]
    scene.lights[1].specular = [1.0, 1.0, 1.0, 1.0]
    scene.material.front.specular, scene.material.front.shininess = [0.6, 0.6, 0.6, 1.0], 30.0
    app.state.document.commit_edit()
    upper_left = (viewport(app).size[0] // 2 - viewport(app).size[1] // 8, viewport(app).size[1] * 3 // 8)
    app.call_soon(lambda: viewport(app).pin_at(app.state, upper_left))  # a pin: the Probe and Plots in full
    settle(ctx)
    ctx.window_focus("//###Lighting")  # the pin brought the Probe forward
    settle(ctx)
    header = ctx.item_info("//###Lighting/**/GL_LIGHT1").rect_full  # its middle is the enabled checkbox: click left
    ctx.mouse_move_to_pos(imgui.ImVec2(header.min.x + 0.5 * imgui.get_font_size(), (header.min.y + header.max.y) / 2))
    ctx.mouse_click(0)
    fresh = {}
    for high_contrast in (False, True):
        set_look(ctx, app, 1.0, high_contrast)
        fresh[high_contrast] = window.style_sizes()
        checks.check(theme.low_contrast_pairs() == [], f"{'high contrast' if high_contrast else 'dark'} theme: every "
                     f"text at least 4.5:1, lines 3:1 {theme.low_contrast_pairs()}")
    for width, height in LAYOUT_SIZES:
        glfw.set_window_size(window_handle, width, height)
        settle(ctx, 6)
        for high_contrast in (False, True):
            for scale in LAYOUT_SCALES:
                set_look(ctx, app, scale, high_contrast)
                setup = f"{width}×{height} at {scale:g}× {'high contrast' if high_contrast else 'dark'}"
                share = viewport(app).size[0] * viewport(app).size[1] / (width * height)
                checks.check(share >= MIN_VIEWPORT_SHARE, f"{setup}: the 3D view has {share:.0%} of the window")
                for title in SIDE_VIEWS:
                    ctx.window_focus(f"//###{title}")
                    settle(ctx, 3)
                    problems = overflowing_items(ctx, title) + overflowing_items(ctx, "Viewport")
                    checks.check(not problems, f"{setup}, {title} in front: every item inside its view " + "; ".join(
                        dict.fromkeys(problems)))
                    if title == "Code":
                        shown = code_view(app).lines_shown
                        checks.check(shown >= MIN_CODE_LINES, f"{setup}: the Code view shows {shown} lines of code")
                    if shots:
                        testing.capture(ctx, str(out / f"layout-{width}x{height}-{scale:g}x-{title}-"
                                                 f"{'contrast' if high_contrast else 'dark'}.png"))
                ctx.window_focus("//###Lighting")
    for high_contrast in (False, True):
        set_look(ctx, app, 2.0, high_contrast)
        set_look(ctx, app, 1.0, high_contrast)
        changed = {name: (value, fresh[high_contrast][name]) for name, value in window.style_sizes().items()
                   if value != fresh[high_contrast].get(name)}
        checks.check(not changed, f"scale 1 → 2 → 1: every style size as at 1 ({changed})")


def drawn_text(ctx: Context, title: str) -> list[str]:
    """Every label of an item on screen in window `title` (the text before "##"/"###", as ImGui shows it)."""
    items = imgui.test_engine.TestItemList()
    ctx.gather_items(items, f"//###{title}", -1)
    texts = []
    for n in range(items.get_size()):
        label = imgui.test_engine.find_item_debug_label(imgui.get_current_context(), items.get_by_index(n).id_)
        if label:
            texts.append(label.split("##")[0])
    return texts


def visible_strings(ctx: Context) -> dict[str, list[str]]:
    """What the views, the menu bar and the status line draw now: the items' labels of every view, the
    window titles and the menus' labels."""
    from app.ui import commands
    from app.ui.views import VIEWS

    strings = {spec.title: drawn_text(ctx, spec.title) for spec in VIEWS}
    strings["windows"] = [spec.label.split("##")[0] for spec in VIEWS]
    strings["menus"] = [commands.menu_label(menu).split("##")[0] for menu in commands.MENUS]
    strings["menu items"] = [command.text for command in commands.COMMANDS if command.menu]
    return strings


def hover(ctx: Context, position: imgui.ImVec2, frames: int = 40) -> None:
    """Rest the mouse at `position` until the tooltip shows (ImGui waits for the mouse to stay still)."""
    ctx.mouse_move_to_pos(position)
    settle(ctx, frames)


def right_of(ctx: Context, ref: str, em: float = 1.0) -> imgui.ImVec2:
    """A point `em` to the right of item `ref`, at its middle height: where its "(?)" help marker is."""
    rect = ctx.item_info(ref).rect_full
    return imgui.ImVec2(rect.max.x + imgui.get_style().item_spacing.x + hello_imgui.em_size(em) / 2,
                        (rect.min.y + rect.max.y) / 2)


def visit_every_view_and_mode(ctx: Context, app: LightingLab, out: Path) -> list[str]:
    """Bring every side view to the front, every picture mode into the 3D view, open each menu, F1's window, a
    tooltip of each kind and an error message, letting each draw a few frames; returns what was visited."""
    from app.core.resources import presets_dir
    from app.ui import commands
    from app.ui.views import VIEWS

    visited = []
    actions.open_preset(app.state, presets_dir() / "lessons" / "11-light-behind-surface.json", shipped=True)
    app.state.scene.lights[1].enabled = True
    app.state.scene.lights[1].spot_cutoff = 30.0
    settle(ctx, 4)
    x, y = screen_position(app, np.array([0.0, 0.0, 1.0]))
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    ctx.mouse_click(0)  # a pinned point: the Probe view reads it out, the vectors are labelled in the 3D view
    settle(ctx, 4)
    visited.append("3D view with a pinned point")
    ctx.window_focus("//###Lighting")  # the pin brought the Probe forward
    settle(ctx, 3)
    ctx.item_open("//###Lighting/**/GL_LIGHT1")
    for spec in VIEWS:
        if spec.title != "Viewport":
            ctx.window_focus(f"//###{spec.title}")
            settle(ctx, 4)
            visited.append(spec.title)
    if ctx.item_exists("//###Probe/**/###vertices"):
        ctx.item_open("//###Probe/**/###vertices")
    ctx.set_ref("//###Viewport")
    ctx.combo_click("##shading/###per_vertex")  # the combo's list, and the Probe view's three vertices
    ctx.set_ref("")
    ctx.window_focus("//###Probe")
    settle(ctx, 4)
    app.state.scene.view.shading = "per_fragment"
    ctx.window_focus("//###Lighting")
    settle(ctx, 3)
    ctx.scroll_to_item_y(SHININESS)
    settle(ctx, 2)
    hover(ctx, right_of(ctx, SHININESS))  # a help marker's tooltip
    visited.append("a help marker's tooltip")
    ctx.window_focus("//###Code")
    settle(ctx, 3)
    spot = "GL_LIGHT1.GL_SPOT_CUTOFF.c_rl1"
    if ctx.item_exists(f"//###Code/**/##{spot}"):
        hover(ctx, live_number(ctx, spot))  # a live number's tooltip
        visited.append("a live number's tooltip")
    for mode in ("clamp", "split", "student-rule", "phong", "compare"):
        ctx.menu_click(f"//##MainMenuBar/###Picture/###picture.{mode}")
        settle(ctx, 5)
        if mode == "split":
            ctx.item_click("//###Viewport/###split.difference")
            settle(ctx, 3)
            ctx.item_click("//###Viewport/###split.difference")
        if mode == "compare":
            ctx.item_click("//###Viewport/###compare.keep")
            settle(ctx, 3)
            app.state.scene.material.front.shininess = 60.0  # A kept, B edited: the list of differences
            settle(ctx, 5)
            ctx.item_click("//###Viewport/###compare.wipe")
            settle(ctx, 4)
        hover(ctx, right_of(ctx, "//###Viewport/###picture.back", -0.5) if ctx.item_exists(
            "//###Viewport/###picture.back") else imgui.ImVec2(5, 5), 20)  # a button's set_item_tooltip
        visited.append(f"Picture: {mode}")
    app.state.views.picture = "normal"
    ctx.window_focus("//###Decomposition")
    settle(ctx, 5)
    visited.append("Decomposition")
    hover_items = {menu: next((f"###{c.id}" for c in commands.COMMANDS if c.menu == menu), "###add folder")
                   for menu in commands.MENUS}
    hover_items["View"] = "###Language"  # opens View > Language
    for menu, item in [*hover_items.items(), ("View", "###UI scale"), ("Picture", "###picture.normal")]:
        ctx.menu_action(imgui.test_engine.TestAction.hover, f"//##MainMenuBar/###{menu}/{item}")
        settle(ctx, 3)
        visited.append(f"menu {menu}")
        ctx.key_press(chord(imgui.Key.escape))
        settle(ctx, 2)
    ctx.key_press(chord(imgui.Key.f1))  # the keys' help
    settle(ctx, 4)
    visited.append("F1 help")
    ctx.key_press(chord(imgui.Key.f1))
    broken = out / "broken.json"
    broken.write_text('{"format": "lighting-lab-preset", "version": 1, "material": {"front": {"shininess": 300}}}')
    ctx.menu_click(menu_path("File/Open…"))
    settle(ctx, 3)
    ctx.item_click(f"//###{TITLES['open']}/##path")
    ctx.key_chars_replace(str(broken))
    settle(ctx, 2)
    ctx.item_click(f"//###{TITLES['open']}/###OK")
    settle(ctx, 4)
    visited.append("the path dialog and an error message")
    testing.capture(ctx, str(out / "pseudo-locale-error.png"))
    ctx.item_click("//###Problem/###OK")
    settle(ctx, 3)
    return visited


def scenario_pseudo_locale(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Switch live to the pseudo-locale (every translated string as ⟦…⟧), then visit every view, picture mode,
    menu, F1's window, tooltips and an error message with every text-drawing function recorded
    (tests/drawn_strings.py): each string drawn is marked, or is what drawn_strings.UNTRANSLATED_OK allows."""
    from app.core import i18n
    from tests import drawn_strings

    with drawn_strings.installed() as recorder:
        checks.check(recorder.probe(), "wrapping imgui's functions sees the app's calls")
        app.call_soon(lambda: app.set_language(i18n.PSEUDO))
        settle(ctx, 4)
        with drawn_strings.recording(recorder):
            visited = visit_every_view_and_mode(ctx, app, out)
            testing.capture(ctx, str(out / "pseudo-locale.png"))
    strings = recorder.strings()
    functions = sorted({d.function for d in recorder.drawn})
    found = drawn_strings.untranslated(recorder.drawn)
    for text, (function, words) in sorted(found.items()):
        checks.check(False, f"{function} drew {text!r}: untranslated {words}")
    checks.check(len(strings) > 300, f"{len(strings)} strings recorded by {functions} in {visited}")
    (out / "drawn.json").write_text(json.dumps({"visited": visited, "functions": functions,
                                                "strings": sorted(strings)}, ensure_ascii=False, indent=0))
    for where, texts in visible_strings(ctx).items():
        for text in texts if where in ("windows", "menus", "menu items") else ():
            bad = drawn_strings.untranslated_text(text)
            checks.check(not bad, f"{where}: {text!r} is marked as translated {bad}")
    status = app.state.status
    checks.check(not drawn_strings.untranslated_text(status), f"the status line is translated: {status!r}")
    app.call_soon(lambda: app.set_language("en"))
    settle(ctx, 3)


def scenario_status_line(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The status line after undo and reset, a line too long for the window cut with "…" and shown in full on a
    click (View > Messages, every message of the session, wrapped), as at 1280×720 and 2×."""
    from app.core.resources import presets_dir
    from tests import drawn_strings

    lesson = presets_dir() / "lessons" / "05-specular-high-shininess.json"
    app.call_soon(lambda: actions.open_preset(app.state, lesson, shipped=True))
    settle(ctx)
    checks.check(app.state.status.startswith("Opened 05-"), f"the open says so: {app.state.status!r}")
    app.state.scene.material.front.shininess = 7.0
    app.state.document.commit_edit()
    app.call_soon(lambda: app.run("edit.undo"))
    settle(ctx)
    checks.check(app.state.status.startswith("Undone") and "Opened" not in app.state.status,
                 f"undo replaces it: {app.state.status!r}")
    app.call_soon(lambda: app.run("file.reset"))
    settle(ctx)
    checks.check(app.state.status.startswith("Reset to OpenGL defaults"), f"so does reset: {app.state.status!r}")
    set_look(ctx, app, 2.0, False)
    long = ("settings.json: " + "; ".join(f"preset_folders[{i}]: 5 is not a string; dropped" for i in range(12))
            + " (the file was kept as settings.json.bad) END-OF-NOTE")
    app.call_soon(lambda: setattr(app.state, "status", long))
    with drawn_strings.installed() as recorder:
        with drawn_strings.recording(recorder):
            settle(ctx, 3)
        shown = [text for text in recorder.strings() if text.startswith("settings.json: preset_folders[0]")]
        checks.check(bool(shown) and all(text.endswith("…") and "END-OF-NOTE" not in text for text in shown),
                     f"a line wider than the window is cut with an ellipsis: {shown}")
        testing.capture(ctx, str(out / "app-status-cut.png"))
        size = imgui.get_io().display_size
        ctx.mouse_move_to_pos(imgui.ImVec2(hello_imgui.em_size(6.0), size.y - 0.6 * imgui.get_frame_height()))
        ctx.mouse_click(0)
        recorder.drawn.clear()
        with drawn_strings.recording(recorder):
            settle(ctx, 4)
        checks.check(app.state.show_messages and ctx.item_exists("//###Messages"), "a click opens View > Messages")
        strings = recorder.strings()
        checks.check(any("END-OF-NOTE" in text for text in strings), "its whole text is there, wrapped")
        checks.check(any(text.startswith("Opened 05-") for text in strings), "with the session's earlier lines")
        testing.capture(ctx, str(out / "app-messages.png"))
    ctx.menu_click(menu_path("View/Messages"))
    settle(ctx)
    checks.check(not app.state.show_messages, "View > Messages closes it again")
    set_look(ctx, app, 1.0, False)


def scenario_lessons_menu(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Presets > Lessons in Korean at start, before the Presets view was ever shown: every lesson under its
    translated title, none under its file name."""
    import re as regex

    from app.core.resources import presets_dir
    from tests import drawn_strings

    app.call_soon(lambda: app.set_language("ko"))
    settle(ctx)
    stems = {path.stem for path in (presets_dir() / "lessons").glob("*.json")}
    with drawn_strings.installed() as recorder, drawn_strings.recording(recorder):
        ctx.menu_action(imgui.test_engine.TestAction.hover, "//##MainMenuBar/###Presets/###lessons")
        settle(ctx, 3)
        testing.capture(ctx, str(out / "app-lessons-menu-ko.png"))
    items = [d.text for d in recorder.drawn if d.function == "menu_item" and regex.match(r"\d+ · ", d.text)]
    checks.check(len(set(items)) == len(stems), f"{len(set(items))} lessons in the menu of {len(stems)}")
    checks.check(all(regex.search("[가-힣]", text) for text in items), f"each under its Korean title: {items}")
    named = sorted({f"{d.function}: {d.text}" for d in recorder.drawn if d.text in stems})
    checks.check(not named, f"no lesson under its file name {named}")
    ctx.key_press(imgui.Key.escape)
    app.call_soon(lambda: app.set_language("en"))
    settle(ctx)


def scenario_korean(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """View > Language > 한국어, live: the menus, window titles and panel labels change to the catalogue's,
    widgets keep their IDs (the same references find them), the choice is saved; the Korean screenshot."""
    import glfw

    from app.core import i18n
    from app.ui.views import panel

    before = visible_strings(ctx)
    ctx.menu_click("//##MainMenuBar/###View/###Language/###lang.ko")
    settle(ctx, 4)
    checks.check(i18n.current_language() == "ko", "View > Language > 한국어 switched the language")
    checks.check(app.state.document.settings.language == "ko", "the choice is in the settings")
    saved = json.loads((app.state.document.home / "settings.json").read_text("utf-8"))
    checks.check(saved.get("language") == "ko", f"settings.json remembers it: {saved.get('language')!r}")
    after = visible_strings(ctx)
    for where in ("menus", "windows", "menu items", "Lighting"):
        changed = set(after[where]) - set(before[where])
        checks.check(len(changed) >= min(3, len(after[where])), f"{where}: the labels changed ({sorted(changed)[:5]})")
    hangul = re.compile("[가-힣]")
    checks.check(all(hangul.search(text) for text in after["menus"]), f"every menu is Korean: {after['menus']}")
    checks.check(ctx.item_exists("//###Lighting/**/" + panel.term_label("diffuse")), "a term's checkbox keeps its ID")
    ctx.item_click("//###Lighting/**/" + panel.term_label("diffuse"))
    settle(ctx)
    checks.check(not app.state.scene.terms.diffuse, "and works in Korean")
    ctx.item_click("//###Lighting/**/" + panel.term_label("diffuse"))
    glfw.set_window_size(app.glfw_window(), 1600, 900)
    app.state.scene.lights[1].enabled = True
    app.state.scene.lights[1].spot_cutoff = 30.0
    settle(ctx, 8)
    ctx.item_open("//###Lighting/**/GL_LIGHT1")
    settle(ctx, 6)
    testing.capture(ctx, str(out / "korean-1600x900.png"))
    korean_views(ctx, app, out, checks)
    ctx.menu_click("//##MainMenuBar/###View/###Language/###lang.en")
    settle(ctx, 3)
    checks.check(visible_strings(ctx)["menus"] == before["menus"], "back to English live")


def korean_views(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The README's Korean pictures at 1600×900 (tests/korean_screenshots.py copies them): the Picture view in
    textbook Phong mode, the Decomposition view, the Probe view with a pinned point and the Code view."""
    app.state.document.replace_scene(figures_scene())
    ctx.menu_click("//##MainMenuBar/###Picture/###picture.phong")
    ctx.window_focus("//###Picture")
    settle(ctx, 8)
    checks.check(app.state.views.picture == "phong", "Picture > textbook Phong in Korean")
    testing.capture(ctx, str(out / "korean-phong.png"))
    app.state.views.picture = "normal"
    ctx.window_focus("//###Decomposition")
    settle(ctx, 8)
    testing.capture(ctx, str(out / "korean-decomposition.png"))
    x, y = screen_position(app, np.array([0.0, 0.0, 1.0]))  # the dark side: f_i = 0 although n·ĥ_i > 0
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    ctx.mouse_click(0)
    ctx.mouse_move_to_pos(imgui.ImVec2(60, 800))  # out of the pictures (the viewport's empty corner)
    settle(ctx, 3)
    checks.check(len(app.state.lens.pins) == 1, f"a click pinned a point in Korean: {app.state.lens.pins}")
    ctx.window_focus("//###Probe")
    settle(ctx, 8)
    testing.capture(ctx, str(out / "korean-probe.png"))
    ctx.window_focus("//###Code")
    settle(ctx, 4)
    from imgui_bundle.imgui import internal

    edge = internal.find_window_by_name("###Viewport").rect().max  # a wider column, as the Code scenario's
    ctx.mouse_move_to_pos(imgui.ImVec2(edge.x + 2, edge.y / 2))
    ctx.mouse_down(0)
    ctx.mouse_move_to_pos(imgui.ImVec2(edge.x - 330, edge.y / 2))
    ctx.mouse_up(0)
    ctx.mouse_move_to_pos(imgui.ImVec2(60, 800))
    settle(ctx, 8)
    testing.capture(ctx, str(out / "korean-code.png"))


def figures_scene():
    """A shiny sphere cut coarsely, lit from the side and a little behind (where n·VP_pli ≤ 0 < n·ĥ_i the
    student's rule lights a highlight), with a second, positional light: every picture mode shows something."""
    from tests.test_views_figures import grazing_scene

    scene = grazing_scene(shininess=12.0, tessellation=10)
    scene.name = "figures"
    return scene


def on_gui_thread(ctx: Context, app: LightingLab, function: Callable[[], object]) -> object:
    """`function()` run on the GUI thread (GL lives there), its result returned."""
    done: list[object] = []
    app.call_soon(lambda: done.append(function()))
    settle(ctx, 2)
    assert done, "the GUI thread did not run it"
    return done[0]


def drag_divider(ctx: Context, app: LightingLab, to: float) -> list[int]:
    """Drag the shown divider to `to` (0–1 of the picture) in eight steps; the renders counted at each step."""
    modes = viewport(app).modes
    assert modes.divider is not None
    x, left, width = modes.divider
    y = viewport(app).image_origin[1] + 0.6 * viewport(app).size[1]
    ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
    settle(ctx, 2)
    ctx.mouse_down(0)
    renders = []
    for step in range(1, 9):
        ctx.mouse_move_to_pos(imgui.ImVec2(x + (left + to * width - x) * step / 8, y))
        settle(ctx, 1)
        renders.append(modes.renders)
    ctx.mouse_up(0)
    settle(ctx, 2)
    return renders


def shown_texture(ctx: Context, app: LightingLab, name: str = "main") -> np.ndarray:
    """The texture of the picture mode as the GPU holds it, (H, W, 3), top row first."""
    modes = viewport(app).modes

    def read() -> np.ndarray:
        texture = modes.textures._held[name]
        width, height = texture.size
        return np.frombuffer(texture.read(alignment=1), dtype=np.uint8).reshape(height, width, 3).copy()

    return on_gui_thread(ctx, app, read)  # type: ignore[return-value]


def scenario_figures(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Issue 11 in the app: the split's divider drag, the student's rule, the walk from textbook Phong to GL, Keep as
    A and an edit, the wipe, A from a broken file, the decomposition with a term off, and the clamp overlay."""
    import dataclasses

    shots = bool(os.environ.get("LIGHTING_LAB_FIGURE_SHOTS"))  # the README's pictures, at 1600×900
    if shots:
        import glfw

        glfw.set_window_size(app.glfw_window(), 1600, 900)
        settle(ctx, 6)
        testing.capture(ctx, str(out / "resized.png"))  # the first capture after a resize shows the old frame
    app.state.document.replace_scene(figures_scene())
    settle(ctx)
    modes = viewport(app).modes

    ctx.menu_click("//##MainMenuBar/###Picture/###picture.split")
    settle(ctx, 4)
    checks.check(app.state.views.picture == "split", "Picture > per vertex | per fragment shows the split")
    checks.check(modes.split_sides is not None and modes.largest > 0,
                 f"per vertex and per fragment differ on a coarse sphere: {modes.largest}/255")
    size = viewport(app).size if modes.split_sides is None else modes.split_sides[0].shape[1::-1]
    scene = app.state.scene
    lens = dataclasses.replace(app.state.lens, show_lights=False)
    per_vertex, per_fragment = on_gui_thread(ctx, app, lambda: (
        modes.figures.image(scene, size, dataclasses.replace(lens, shading="per_vertex")),
        modes.figures.image(scene, size, dataclasses.replace(lens, shading="per_fragment"))))

    def sides_are(picture: np.ndarray, position: float) -> bool:
        column = int(round(position * picture.shape[1]))
        return (np.array_equal(picture[:, :column], per_vertex[:, :column])
                and np.array_equal(picture[:, column:], per_fragment[:, column:]))

    shown = shown_texture(ctx, app)
    checks.check(sides_are(shown, 0.5), "left of the divider is the per-vertex render, right of it the per-fragment")
    before = modes.renders
    renders = drag_divider(ctx, app, 0.25)
    position = app.state.views.split.position
    checks.check(abs(position - 0.25) < 0.02, f"dragging the divider moved it to a quarter: {position:.3f}")
    checks.check(renders == [before] * len(renders) and modes.renders == before,
                 f"the drag rendered nothing: {before} → {renders}")
    shown = shown_texture(ctx, app)
    checks.check(sides_are(shown, position) and not sides_are(shown, 0.5),
                 "the boundary moved with the divider; the columns are still the two renders")
    x, left, width = modes.divider or (0.0, 0.0, 1.0)
    checks.check(abs((x - left) / width - position) < 1e-6, "the divider is drawn where the boundary is")
    ctx.item_click("//###Viewport/###split.difference")
    settle(ctx, 3)
    difference = shown_texture(ctx, app)
    checks.check(app.state.views.split_difference and difference.max() > 0
                 and not np.array_equal(difference, shown), "the difference toggle shows |per vertex − per fragment|")
    ctx.item_click("//###Viewport/###split.difference")

    ctx.menu_click("//##MainMenuBar/###Picture/###picture.student-rule")
    settle(ctx, 4)
    comparison = modes.comparison
    checks.check(comparison is not None and comparison.largest > 20,
                 f"the student's rule draws a highlight GL does not: {getattr(comparison, 'largest', None)}/255")
    taken: list[Path | None] = []
    app.call_soon(lambda: taken.append(app.screenshot()))  # F12 in a picture mode: that mode's labelled figure
    settle(ctx)
    if comparison is not None and taken and taken[0] is not None:
        from PIL import Image

        from app.gpu.figures import student_rule_figure

        saved = np.array(Image.open(taken[0]))
        checks.check(np.array_equal(saved, student_rule_figure(comparison)),
                     "F12 in the student's-rule mode saves its labelled figure (as render --view student-rule "
                     "--beside draws it)")
    else:
        checks.check(False, f"F12 in the student's-rule mode wrote no file ({app.state.status}, {app.state.error})")
    if shots:
        testing.capture(ctx, str(out / "app-student-rule.png"))

    ctx.item_click("//###Picture/###picture.phong")
    settle(ctx, 4)
    checks.check(modes.comparison is not None and modes.largest > 0, "the textbook formula differs from GL's")
    if shots:
        testing.capture(ctx, str(out / "app-phong.png"))
    ctx.item_click("//###Picture/**/###phong.all")
    settle(ctx, 4)
    checks.check(modes.largest == 0, f"with every GL addition the textbook picture is GL's: {modes.largest}/255")
    ctx.item_click("//###Picture/**/###phong.none")
    ctx.item_click("//###Picture/**/###phong.specular_switch")
    settle(ctx, 4)
    checks.check(app.state.views.phong.additions == {"specular_switch"}, "one addition switched on by its checkbox")

    ctx.item_click("//###Picture/###picture.compare")
    settle(ctx, 3)
    ctx.item_click("//###Viewport/###compare.keep")
    settle(ctx, 3)
    checks.check(app.state.compare_a == app.state.scene, "Keep as A keeps the scene as it is")
    checks.check(modes.differences == [] and modes.largest == 0, "before an edit A and B are the same")
    ctx.window_focus("//###Lighting")
    settle(ctx, 2)
    ctx.item_input_value(SHININESS, 60.0)
    settle(ctx, 4)
    paths = [difference.path for difference in modes.differences]
    checks.check(paths == ["material.front.shininess"], f"the edit is the parameter listed: {paths}")
    difference = shown_texture(ctx, app, "difference").max(axis=2)
    corners = np.concatenate([difference[:4, :4].ravel(), difference[-4:, -4:].ravel()])
    checks.check(difference.max() > 20 and corners.max() == 0,
                 "the difference image is bright on the object (the highlight changed) and black on the background")
    if shots:
        ctx.window_focus("//###Picture")
        settle(ctx, 3)
        testing.capture(ctx, str(out / "app-compare.png"))
    ctx.item_click("//###Viewport/###compare.wipe")
    settle(ctx, 4)
    before = modes.renders
    renders = drag_divider(ctx, app, 0.7)
    checks.check(abs(app.state.views.compare.wipe - 0.7) < 0.02 and renders == [before] * len(renders),
                 f"the wipe's divider moves with the drag and renders nothing: {app.state.views.compare.wipe:.3f}")
    a_side, b_side = modes.compare_sides or (None, None)
    shown = shown_texture(ctx, app)
    column = int(round(app.state.views.compare.wipe * shown.shape[1]))
    checks.check(a_side is not None and np.array_equal(shown[:, :column], a_side[:, :column])
                 and np.array_equal(shown[:, column:], b_side[:, column:]), "A left of the wipe, B right of it")
    if shots:
        testing.capture(ctx, str(out / "app-wipe.png"))
    kept = app.state.compare_a
    broken = out / "broken-a.json"
    broken.write_text('{"format": "lighting-lab-preset", "version": 1, "material": {"front": {"shininess": 300}}}')
    ctx.item_click("//###Viewport/###compare.file")
    settle(ctx, 3)
    ctx.item_click(f"//###{TITLES['compare']}/##path")
    ctx.key_chars_replace(str(broken))
    ctx.item_click(f"//###{TITLES['compare']}/###OK")
    settle(ctx, 3)
    error = app.state.error or ""
    checks.check("material.front.shininess" in error and "\n" not in error, f"a broken A gives one line: {error}")
    checks.check(app.state.compare_a is kept and app.state.scene.material.front.shininess == 60.0,
                 "a broken A loses nothing: A and the scene stay")
    ctx.item_click("//###Problem/###OK")
    settle(ctx)

    app.state.views.picture = "normal"
    app.state.scene.lights[0].position = [0.5, 0.6, 1.0, 0.0]  # from the front: every term shows
    app.state.scene.lights[0].ambient = [0.15, 0.15, 0.3, 1.0]
    app.state.scene.material.front.emission = [0.12, 0.04, 0.0, 1.0]
    ctx.window_focus("//###Decomposition")
    settle(ctx, 4)
    view = app.view("Decomposition")
    result = getattr(view, "result", None)
    checks.check(result is not None and [term.name for term in result.terms]
                 == ["emission", "global_ambient", "ambient", "diffuse", "specular"], "the five terms are drawn")
    if result is not None:
        total = sum(term.color for term in result.terms)
        checks.check(float(np.abs(total - result.total).max()) < 1e-4, "the terms add up to the sum before the clamp")
    app.state.scene.terms.diffuse = False
    settle(ctx, 4)
    images = view.textures.images  # type: ignore[attr-defined]
    labels = [shown.lines for shown in view.shown]  # type: ignore[attr-defined]
    diffuse = images["term3"]
    background = np.round(np.array(app.state.scene.view.background) * 255).astype(int)
    checks.check(labels[3][1] == "switched off" and np.abs(diffuse.astype(int) - background).max() <= 1,
                 f"the switched-off diffuse term is an empty picture with its label: {labels[3]}")
    checks.check(images["term4"].max() > 100, "the specular term still shows its highlight")
    if shots:
        testing.capture(ctx, str(out / "app-decomposition.png"))
    app.state.scene.terms.diffuse = True

    app.state.scene.lights[1].diffuse = [2.0, 2.0, 2.0, 1.0]
    ctx.menu_click("//##MainMenuBar/###Picture/###picture.clamp")
    settle(ctx, 4)
    checks.check(0.0 < modes.share < 1.0, f"the clamp overlay's share of clamped pixels: {modes.share:.1%}")
    if shots:
        testing.capture(ctx, str(out / "app-clamp.png"))
        app.state.document.replace_scene(figures_scene())
        app.state.views.split = dataclasses.replace(app.state.views.split, position=0.5)
        ctx.menu_click("//##MainMenuBar/###Picture/###picture.split")
        settle(ctx, 6)
        testing.capture(ctx, str(out / "app-split.png"))


def live_number(ctx: Context, key: str) -> imgui.ImVec2:
    """The middle of the Code view's live number `key` ("GL_FRONT.GL_SHININESS.s_rm") on screen."""
    rect = ctx.item_info(f"//###Code/**/##{key}").rect_full
    return imgui.ImVec2((rect.min.x + rect.max.x) / 2, (rect.min.y + rect.max.y) / 2)


def decomposition_layout_problems(view: object, picture_side: float, clip: tuple[float, float]) -> list[str]:
    """What the Decomposition view drew last frame (its `boxes`) that is cut or overlaps: a label, legend or
    operator outside its picture's column or the view's visible width (clip: x0, x1), two things drawn over each
    other, a formula or caption not drawn whole."""
    from app.ui.views.decomposition import DecompositionView

    assert isinstance(view, DecompositionView)
    boxes, problems = view.boxes, []
    pictures = {box.picture: box.rect for box in boxes if box.kind == "picture"}
    for box in boxes:
        x0, _y0, x1, _y1 = box.rect
        left = pictures[box.picture][0]
        right = left + picture_side + (2.0 * imgui.get_font_size() if box.kind == "operator" else 0.0)
        if x0 < left - 0.5 or x1 > right + 0.5 or x0 < clip[0] - 0.5 or x1 > clip[1] + 0.5:
            problems.append(f"{box.kind} {box.text!r} spans x {x0:.0f}..{x1:.0f}, its column {left:.0f}..{right:.0f}, "
                            f"the view shows {clip[0]:.0f}..{clip[1]:.0f}")
    for number, box in enumerate(boxes):
        for other in boxes[number + 1:]:
            a, b = box.rect, other.rect
            if a[0] < b[2] - 0.5 and b[0] < a[2] - 0.5 and a[1] < b[3] - 0.5 and b[1] < a[3] - 0.5:
                problems.append(f"{box.kind} {box.text!r} overlaps {other.kind} {other.text!r}")
    for index, shown in enumerate(view.shown):
        drawn = {kind: "".join(box.text for box in boxes if box.picture == index and box.kind == kind).replace(" ", "")
                 for kind in ("symbol", "words", "legend", "scale")}
        if drawn["symbol"] != shown.lines[0].replace(" ", ""):
            problems.append(f"the formula {shown.lines[0]!r} is drawn as {drawn['symbol']!r}")
        if drawn["words"] != "".join(shown.lines[1:]).replace(" ", ""):
            problems.append(f"the caption {shown.lines[1:]!r} is drawn as {drawn['words']!r}")
        ends = (f"−{shown.legend:.3g}", f"+{shown.legend:.3g}") if shown.legend is not None else ("", "")
        if shown.legend is not None and (drawn["legend"] != "negative:meanofR,G,B"
                                         or not drawn["scale"].startswith(ends[0]) or ends[1] not in drawn["scale"]):
            problems.append(f"{shown.lines[0]!r}: the legend reads {drawn['legend']!r} {drawn['scale']!r}")
    return problems


def scenario_decomposition(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Issue 21 in the Decomposition view, on lesson 14 (GL_SEPARATE_SPECULAR_COLOR, per vertex): c_pri and c_sec
    summed and clamped apart, their colour sum the picture, per vertex and per fragment (where the clamp of the one
    sum is not); the specular term never drawn as negative; every formula, caption and legend whole and clear of
    the others at 1280×720 and 1600×900 at UI scales 1, 1.5 and 2; the single-colour mode as it was."""
    import glfw
    from imgui_bundle.imgui import internal

    from app.core import figure_images as fig
    from app.core.resources import presets_dir
    from app.ui.views.decomposition import DecompositionView

    actions.open_preset(app.state, presets_dir() / "lessons" / "14-separate-specular.json", shipped=True)
    ctx.window_focus("//###Decomposition")
    settle(ctx, 4)
    view = app.view("Decomposition")
    assert isinstance(view, DecompositionView)
    separate_labels = ["e_cm", "a_cm*a_cs", "Σ att_i·spot_i·a_cm*a_cli", "Σ att_i·spot_i·(n⊙VP_pli) d_cm*d_cli",
                       "c_pri", "clamp(c_pri)", "Σ att_i·spot_i·f_i (n⊙ĥ_i)^s_rm s_cm*s_cli", "c_sec", "clamp(c_sec)",
                       "clamp(c_pri)", "clamp(c_sec)", "clamp"]
    for width, height in ((1280, 720), (1600, 900)):
        glfw.set_window_size(app.glfw_window(), width, height)
        settle(ctx, 6)
        for scale in (1.0, 1.5, 2.0):
            set_look(ctx, app, scale, False)
            ctx.window_focus("//###Decomposition")
            settle(ctx, 4)
            setup = f"{width}×{height} at {scale:g}×"
            result = view.result
            assert result is not None and result.separate is not None
            checks.check([shown.lines[0] for shown in view.shown] == separate_labels,
                         f"{setup}: c_pri's terms = c_pri → clamp(c_pri); Σ specular = c_sec → clamp(c_sec); "
                         f"clamp(c_pri) + clamp(c_sec) → clamp: {[shown.lines[0] for shown in view.shown]}")
            final = np.abs(fig.quantize(result.separate.colour_sum()).astype(int) - result.final)[result.covered]
            checks.check(final.max() <= 1, f"{setup}, per vertex: clamp(clamp(c_pri) + clamp(c_sec)) is the picture "
                         f"within 1/255 ({final.max()}/255)")
            specular = next(shown for shown in view.shown if shown.texture == f"term{len(result.terms) - 1}")
            colours = fig.quantize(result.terms[-1].color)[result.covered]
            checks.check(specular.legend is None and np.array_equal(
                view.textures.images[specular.texture][result.covered], colours),
                f"{setup}: the specular term (never negative) is drawn in its colours, no diverging map "
                f"(legend {specular.legend}, smallest value {result.terms[-1].color[result.covered].min():.3g})")
            window = internal.find_window_by_name("###Decomposition")
            side = next(box.rect[2] - box.rect[0] for box in view.boxes if box.kind == "picture")
            problems = decomposition_layout_problems(view, side, (window.inner_clip_rect.min.x,
                                                                  window.inner_clip_rect.max.x))
            checks.check(not problems, f"{setup}: every formula, caption and legend whole, in its column and clear "
                         "of the rest: " + "; ".join(problems[:6]))
            name = f"decomposition-{width}x{height}-{scale:g}x"
            testing.capture(ctx, str(out / f"{name}.png"))
            ctx.scroll_to_bottom("//###Decomposition")
            settle(ctx, 3)
            testing.capture(ctx, str(out / f"{name}-bottom.png"))
            ctx.scroll_to_top("//###Decomposition")
    set_look(ctx, app, 1.0, False)
    app.state.scene.lights[1].enabled = True  # each light apart: c_pri and c_sec over the lights' parts
    app.state.scene.lights[1].diffuse, app.state.scene.lights[1].specular = [0.3, 0.2, 0.1, 1.0], [0.5, 0.5, 0.5, 1.0]
    ctx.item_click("//###Decomposition/###decomposition.per_light")
    settle(ctx, 4)
    labels = [shown.lines[0] for shown in view.shown]
    checks.check(labels == ["e_cm", "a_cm*a_cs", "att_0·spot_0·a_cm*a_cl0", "att_1·spot_1·a_cm*a_cl1",
                            "att_0·spot_0·(n⊙VP_pl0) d_cm*d_cl0", "att_1·spot_1·(n⊙VP_pl1) d_cm*d_cl1", "c_pri",
                            "clamp(c_pri)", "att_0·spot_0·f_0 (n⊙ĥ_0)^s_rm s_cm*s_cl0",
                            "att_1·spot_1·f_1 (n⊙ĥ_1)^s_rm s_cm*s_cl1", "c_sec", "clamp(c_sec)", "clamp(c_pri)",
                            "clamp(c_sec)", "clamp"],
                 f"each light apart: each light's parts in c_pri's and c_sec's rows {labels}")
    result = view.result
    assert result is not None and result.separate is not None
    final = np.abs(fig.quantize(result.separate.colour_sum()).astype(int) - result.final)[result.covered]
    checks.check(final.max() <= 1, f"each light apart, two lights: the colour sum is the picture ({final.max()}/255)")
    window = internal.find_window_by_name("###Decomposition")
    side = next(box.rect[2] - box.rect[0] for box in view.boxes if box.kind == "picture")
    problems = decomposition_layout_problems(view, side, (window.inner_clip_rect.min.x, window.inner_clip_rect.max.x))
    checks.check(not problems, "each light apart: nothing cut or overlapping: " + "; ".join(problems[:6]))
    testing.capture(ctx, str(out / "decomposition-per-light.png"))
    ctx.item_click("//###Decomposition/###decomposition.per_light")
    app.state.scene.lights[1].enabled = False
    app.state.scene.view.shading = "per_fragment"
    settle(ctx, 4)
    result = view.result
    assert result is not None and result.separate is not None
    colour_sum = np.abs(fig.quantize(result.separate.colour_sum()).astype(int) - result.final)[result.covered]
    single_sum = np.abs(fig.quantize(result.total).astype(int) - result.final)[result.covered]
    checks.check(colour_sum.max() <= 1 and single_sum.max() > 40,
                 f"per fragment: clamp(clamp(c_pri) + clamp(c_sec)) is the picture within 1/255 ({colour_sum.max()}), "
                 f"the clamp of the one sum c_pri + c_sec is not ({single_sum.max()}/255 off)")
    testing.capture(ctx, str(out / "decomposition-separate-per-fragment.png"))
    app.state.scene.light_model.color_control = "single_color"
    settle(ctx, 4)
    result = view.result
    labels = [shown.lines[0] for shown in view.shown]
    checks.check(result is not None and result.separate is None and labels == [
        *separate_labels[:4], separate_labels[6], "c_pri + c_sec", "clamp"], f"single colour: the five terms, their "
        f"sum and the clamp, as before: {labels}")
    if result is not None:
        single = np.abs(fig.quantize(result.total).astype(int) - result.final)[result.covered]
        checks.check(single.max() <= 1, f"single colour, per fragment: the clamp of the sum is the picture within "
                     f"1/255 ({single.max()})")
    testing.capture(ctx, str(out / "decomposition-single.png"))
    renders = view.renders
    ctx.menu_click("//##MainMenuBar/###View/###Language/###lang.ko")
    settle(ctx, 4)
    words = [shown.lines[1] for shown in view.shown[:2]]
    checks.check(words == ["방사", "전역 주변광"] and view.renders == renders + 1,
                 f"View > Language > 한국어 relabels the pictures at once: {words}")
    ctx.menu_click("//##MainMenuBar/###View/###Language/###lang.en")
    settle(ctx, 3)


def scenario_code(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The Code view: drag a live number of the C calls sideways, the scene and the text follow, Ctrl+Z undoes
    the whole drag; Ctrl+click types one; Copy puts each tab's text on the clipboard; the code is made again only
    when the scene changes. At 1600×900 it writes the README's picture (app-code.png)."""
    import glfw

    from app.core import export_c, export_glsl

    scene = opengl_defaults()
    scene.material.front.specular, scene.material.front.shininess = [0.6, 0.6, 0.6, 1.0], 20.0
    scene.lights[0].diffuse = [0.9, 0.8, 0.7, 1.0]
    app.state.document.replace_scene(scene)
    ctx.window_focus("//###Code")
    settle(ctx, 4)
    view = app.view("Code")
    assert isinstance(view, CodeView)
    shininess, red = "GL_FRONT.GL_SHININESS.s_rm", "GL_LIGHT0.GL_DIFFUSE.d_cl0[0]"
    checks.check(ctx.item_exists(f"//###Code/**/##{shininess}") and ctx.item_exists(f"//###Code/**/##{red}"),
                 "the C tab shows s_rm and d_cl0's red as live numbers")
    made = view.regenerations
    settle(ctx, 6)
    checks.check(view.regenerations == made, f"idle frames make no code: {made} → {view.regenerations}")

    before = app.state.scene.material.front.shininess
    start = live_number(ctx, shininess)
    ctx.mouse_move_to_pos(start)
    settle(ctx, 2)
    ctx.mouse_down(0)
    active = []
    for step in range(1, 9):
        ctx.mouse_move_to_pos(imgui.ImVec2(start.x + 6 * step, start.y))
        settle(ctx, 1)
        active.append(imgui.is_any_item_active())
    ctx.mouse_up(0)
    settle(ctx, 3)
    dragged = app.state.scene.material.front.shininess
    text = view.c_code(app.state.scene).text
    checks.check(all(active), f"while dragged the number is ImGui's active item, so no undo step is cut: {active}")
    checks.check(before < dragged <= 128.0, f"dragging s_rm right raised it: {before} → {dragged}")
    checks.check(f"GL_SHININESS, {export_c.c_float(dragged)});" in text and text == export_c.c_snippet(
        app.state.scene), f"the C text shows the new s_rm {export_c.c_float(dragged)}")
    ctx.key_press(chord(imgui.Key.z, imgui.Key.mod_ctrl))
    settle(ctx, 3)
    checks.check(app.state.scene.material.front.shininess == before, "one Ctrl+Z undid the whole drag")
    checks.check(f"GL_SHININESS, {export_c.c_float(before)});" in view.c_code(app.state.scene).text,
                 "and the C text shows s_rm as before")

    ctx.item_input_value(f"//###Code/**/##{red}", 0.25)
    settle(ctx, 3)
    checks.check(app.state.scene.lights[0].diffuse == [0.25, 0.8, 0.7, 1.0],
                 f"Ctrl+click and typing set d_cl0's red: {app.state.scene.lights[0].diffuse}")
    checks.check("{0.25f, 0.8f, 0.7f, 1.0f}" in view.c_code(app.state.scene).text, "the C text shows it")
    green = "GL_LIGHT0.GL_DIFFUSE.d_cl0[1]"
    ctx.item_double_click(f"//###Code/**/##{green}")
    ctx.key_chars_replace_enter("0.5")
    settle(ctx, 3)
    checks.check(app.state.scene.lights[0].diffuse == [0.25, 0.5, 0.7, 1.0],
                 f"a double-click and typing set d_cl0's green: {app.state.scene.lights[0].diffuse}")

    ctx.item_click("//###Code/**/###code.copy_c")
    settle(ctx)
    checks.check(imgui.get_clipboard_text() == export_c.c_snippet(app.state.scene),
                 "Copy put the whole C text on the clipboard")
    ctx.item_click("//###Code/**/###code.glsl")
    settle(ctx, 3)
    ctx.item_click("//###Code/**/###code.fragment")
    settle(ctx, 3)
    ctx.item_click("//###Code/**/###code.copy_fragment")
    settle(ctx)
    vertex, fragment = export_glsl.glsl_pair(app.state.scene)
    checks.check(imgui.get_clipboard_text() == fragment, "Copy put the whole fragment shader on the clipboard")
    ctx.item_click("//###Code/**/###code.vertex")
    settle(ctx, 3)
    ctx.item_click("//###Code/**/###code.copy_vertex")
    settle(ctx)
    checks.check(imgui.get_clipboard_text() == vertex, "Copy put the whole vertex shader on the clipboard")
    made = view.regenerations
    settle(ctx, 6)
    checks.check(view.regenerations == made, "idle frames make no GLSL either")

    from app.core.resources import presets_dir

    # several objects: a number in an object's block is that object's; the GLSL tab shows the chosen object's pair
    checks.check(actions.open_preset(app.state, presets_dir() / "lessons" / "22-three-objects-one-light.json",
                                     shipped=True), "lesson 22 (scene.c's three objects) opened")
    ctx.item_click("//###Code/**/###code.c")
    settle(ctx, 4)
    app.call_soon(scroll_code_to_end)  # the last object's block: only the lines in sight are drawn
    settle(ctx, 4)
    sphere_z = "objects[2].z.glTranslatef.steps[1]"  # the sphere's glTranslatef(0.75, 0, -1)
    checks.check(ctx.item_exists(f"//###Code/**/##{sphere_z}"), "the sphere's glTranslatef z is a live number")
    ctx.item_input_value(f"//###Code/**/##{sphere_z}", -0.5)
    settle(ctx, 3)
    steps = [item.transform.steps[1].values for item in app.state.scene.objects]
    checks.check(steps == [[-0.75, 0.5, 0.0], [-0.75, -0.5, 0.0], [0.75, 0.0, -0.5]],
                 f"typing it moved the sphere alone: {steps}")
    ctx.item_click("//###Code/**/###code.glsl")
    settle(ctx, 3)
    # the combo opens its list as the focused popup ("**" does not find a combo: its path is written out)
    ctx.item_click("//###Code/###code.tabs/###code.glsl/###code.glsl_object")
    settle(ctx, 2)
    ctx.item_click("//$FOCUSED/###object2")
    settle(ctx, 3)
    ctx.item_click("//###Code/**/###code.fragment")
    settle(ctx, 3)
    ctx.item_click("//###Code/**/###code.copy_fragment")
    settle(ctx)
    checks.check(imgui.get_clipboard_text() == export_glsl.glsl_pair(app.state.scene, index=2)[1],
                 "with objects[2] chosen, Copy put the sphere's fragment shader on the clipboard")

    glfw.set_window_size(app.glfw_window(), 1600, 900)
    checks.check(actions.open_preset(app.state, presets_dir() / "lessons" / "10-spot-per-fragment.json",
                                     shipped=True), "lesson 10 opened")
    ctx.item_click("//###Code/**/###code.c")
    settle(ctx, 8)
    from imgui_bundle.imgui import internal

    edge = internal.find_window_by_name("###Viewport").rect().max  # drag the dock's splitter: a wider column
    ctx.mouse_move_to_pos(imgui.ImVec2(edge.x + 2, edge.y / 2))
    ctx.mouse_down(0)
    ctx.mouse_move_to_pos(imgui.ImVec2(edge.x - 330, edge.y / 2))
    ctx.mouse_up(0)
    settle(ctx, 4)
    spot = "GL_LIGHT0.GL_SPOT_CUTOFF.c_rl0"
    if ctx.item_exists(f"//###Code/**/##{spot}"):
        ctx.mouse_move_to_pos(live_number(ctx, spot))
        settle(ctx, 40)  # the tooltip waits for the mouse to rest
    testing.capture(ctx, str(out / "app-code.png"))


def scenario_quit_presenting(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Tab (presenting: the docked views hidden), then the app ends with it still on: the layout is saved."""
    settle(ctx)
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx, 6)
    checks.check(app.presenting, "presenting when the app ends")


def scenario_after_presenting(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The next start, after the app ended while presenting: every view is back, docked where it was."""
    settle(ctx, 8)
    checks.check(app.state.show_panel and not app.presenting, "the panel is shown")
    checks.check(viewport(app).presented and 700 < viewport(app).size[0] < 900,
                 f"the 3D view is docked where it was: {viewport(app).size}")
    checks.check(ctx.item_exists(SHININESS), "the Lighting view is there with its sliders")
    testing.capture(ctx, str(out / "app-after-presenting.png"))


def shown_in_front(title: str) -> tuple[bool, str]:
    """Whether view `title`'s window is drawn (its tab selected, not hidden) and has the keyboard focus; and the
    name of the window that has it."""
    from imgui_bundle.imgui import internal

    window = internal.find_window_by_name(f"###{title}")
    focused = imgui.get_current_context().nav_window
    name = focused.name if focused is not None else ""
    return window is not None and window.active and not window.hidden and name.endswith(f"###{title}"), name


def scenario_view_keys(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Every view of the registry has a key (Ctrl+1…) and a View > Views item that bring it to the front, also
    from presenting and at 2× where the side's tabs overflow; Esc returns to the lit picture from every Picture
    mode, but closes an open menu first."""
    from app.core.views_state import PICTURES
    from app.ui import commands
    from app.ui.views import SIDE, VIEWS

    settle(ctx)
    set_look(ctx, app, 2.0, False)
    settle(ctx, 4)
    testing.capture(ctx, str(out / "views-2x.png"))
    for spec in VIEWS:
        keys = commands.BY_ID[f"view.show.{spec.title}"].keys[0]
        ctx.key_press(chord(getattr(imgui.Key, keys.key), imgui.Key.mod_ctrl))
        settle(ctx, 4)
        shown, focused = shown_in_front(spec.title)
        checks.check(shown and (spec.dock != SIDE or app.side_view_shown == spec.title),
                     f"{keys.label}: {spec.title} in front and focused (focus: {focused!r})")
    testing.capture(ctx, str(out / "views-2x-last-key.png"))
    from imgui_bundle.imgui import internal

    node = internal.find_window_by_name("###Lighting").dock_node  # the side's dock node: its tabs overflow at 2×
    corner, half = node.rect().min, 0.5 * imgui.get_frame_height()
    ctx.mouse_move_to_pos(imgui.ImVec2(corner.x + half, corner.y + half))  # the dock node's list of its tabs
    ctx.mouse_click(0)
    settle(ctx, 3)
    testing.capture(ctx, str(out / "views-2x-tab-list.png"))
    checks.check(imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id), "at 2× the button left of the side's "
                 "tabs opens the list of every side view (ImGui's dock node menu)")
    ctx.mouse_click(0)
    settle(ctx, 3)
    for spec in reversed(VIEWS):
        ctx.menu_click(menu_path(f"View/Views/{spec.title}"))
        settle(ctx, 4)
        shown, focused = shown_in_front(spec.title)
        checks.check(shown, f"View > Views > {spec.title}: in front and focused (focus: {focused!r})")
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx)
    probe = commands.BY_ID["view.show.Probe"].keys[0]
    ctx.key_press(chord(getattr(imgui.Key, probe.key), imgui.Key.mod_ctrl))
    settle(ctx, 6)
    shown, focused = shown_in_front("Probe")
    checks.check(app.state.show_panel and shown and app.side_view_shown == "Probe",
                 f"presenting, {probe.label}: the panel is back with the Probe in front (focus: {focused!r}, "
                 f"panel {app.state.show_panel}, shown {shown}, side {app.side_view_shown})")
    set_look(ctx, app, 1.0, False)
    for mode in PICTURES[1:]:
        ctx.menu_click(f"//##MainMenuBar/###Picture/###picture.{mode}")
        settle(ctx, 4)
        chosen = app.state.views.picture
        ctx.key_press(chord(imgui.Key.escape))
        settle(ctx, 4)
        checks.check(chosen == mode and app.state.views.picture == "normal",
                     f"Esc in the {mode} picture: the lit picture again ({chosen} → {app.state.views.picture})")
    ctx.menu_click("//##MainMenuBar/###Picture/###picture.clamp")
    settle(ctx, 4)
    ctx.menu_click("//##MainMenuBar/###View")  # a menu open: Esc closes it, the picture stays
    settle(ctx, 2)
    ctx.key_press(chord(imgui.Key.escape))
    settle(ctx, 4)
    checks.check(app.state.views.picture == "clamp", f"Esc with a menu open closes the menu only "
                 f"({app.state.views.picture})")
    checks.check(not imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id), "that Esc closed the menu")
    ctx.key_press(chord(imgui.Key.escape))
    settle(ctx, 4)
    checks.check(app.state.views.picture == "normal", "then Esc again: the lit picture")


def notes_box_lines(recorder, frame: int) -> list[str]:
    """The lines the Lighting view's box of long notes drew in frame `frame` (tests/drawn_strings.py)."""
    return [d.text for d in recorder.drawn if d.frame == frame and d.function == "text_unformatted"
            and "/scene notes_" in d.window]


def scroll_code_to_end() -> None:
    """Scroll the Code view's C text (its child region) to its last line (on the GUI thread)."""
    context = imgui.get_current_context()
    for n in range(context.windows.size()):
        window = context.windows[n]
        if f"/{TEXT_CHILD}_c" in window.name:
            imgui.internal.set_scroll_y(window, 1e9)


def scroll_notes_box_to_end() -> None:
    """Scroll the box of long notes (a child window of the Lighting view) to its end (on the GUI thread)."""
    context = imgui.get_current_context()
    for n in range(context.windows.size()):
        window = context.windows[n]
        if "/scene notes_" in window.name:
            imgui.internal.set_scroll_y(window, 1e9)


def scenario_hostile_text(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """A preset whose notes are 500,000 characters without a space (a pasted base64 image): it opens, frames
    keep coming, the notes scroll in a box of their own from their first line to their last, and the panel's
    sliders stay in reach; the same for such a name, and for the note in the preset browser's tooltip."""
    from app.ui.layout import BOX_LINES
    from app.ui.views.browser import tooltip_lines
    from tests import drawn_strings
    from tests.conftest import hostile_preset, pasted_text

    note = pasted_text()
    folder = out / "pasted"
    folder.mkdir()
    pasted = hostile_preset(folder / "pasted.json", name="pasted", notes=note)
    with drawn_strings.installed() as recorder:
        checks.check(recorder.probe(), "wrapping imgui's functions sees the app's calls")
        ctx.window_focus("//###Lighting")
        start = time.perf_counter()
        checks.check(bool(on_gui_thread(ctx, app, lambda: actions.open_preset(app.state, pasted))),
                     "the preset with 500,000 characters of notes opens")
        with drawn_strings.recording(recorder):
            settle(ctx, 6)
        seconds = time.perf_counter() - start
        checks.check(seconds < 60.0, f"its first frames came ({seconds:.2f} s; a hang guard)")
        checks.check(app.state.scene.notes == note, "the notes are the file's, whole")
        shown = notes_box_lines(recorder, max(d.frame for d in recorder.drawn))
        checks.check(0 < len(shown) <= BOX_LINES + 2 and note.startswith("".join(shown)),
                     f"the box draws the notes' first lines only: {len(shown)} lines")
        lighting = imgui.internal.find_window_by_name("###Lighting")
        em = hello_imgui.em_size()
        checks.check(lighting.content_size.y < 200 * em,  # (8,000 lines of notes would make it over 10,000 em)
                     f"the panel holds the notes in a box: it is {lighting.content_size.y / em:.0f} em tall")
        testing.capture(ctx, str(out / "app-hostile-notes.png"))

        recorder.drawn.clear()
        for _scroll in range(2):  # the count of lines is an estimate until the end has been wrapped
            app.call_soon(scroll_notes_box_to_end)
            with drawn_strings.recording(recorder):
                settle(ctx, 4)
        shown = notes_box_lines(recorder, max(d.frame for d in recorder.drawn))
        checks.check(bool(shown) and shown[-1].endswith("END") and note.endswith("".join(shown)),
                     f"scrolled to its end, the box draws the notes' last lines: {shown[-1:]}")
        testing.capture(ctx, str(out / "app-hostile-notes-end.png"))
        checks.check(ctx.item_exists(SHININESS), "the sliders are still in the panel")  # (this scrolls to them)

        lined = hostile_preset(folder / "lined.json", name="lined", notes="x\n" * 5000)  # 10,000 characters
        checks.check(bool(on_gui_thread(ctx, app, lambda: actions.open_preset(app.state, lined))),
                     "a preset whose notes are 5,000 short lines opens")
        ctx.scroll_to_top("//###Lighting")
        recorder.drawn.clear()
        with drawn_strings.recording(recorder):
            settle(ctx, 4)
        shown = notes_box_lines(recorder, max(d.frame for d in recorder.drawn))
        checks.check(0 < len(shown) <= BOX_LINES + 2, f"they scroll in the box too: {len(shown)} lines drawn")

        named = hostile_preset(folder / "named.json", name=note, notes="")
        checks.check(bool(on_gui_thread(ctx, app, lambda: actions.open_preset(app.state, named))),
                     "a preset with a name of 500,000 characters opens")
        settle(ctx, 6)
        checks.check(ctx.item_exists(SHININESS) and app.state.scene.name == note,
                     "its frames come, with the sliders in the panel")
        ctx.window_focus("//###Code")  # the name in the C code's comment: the code does not wrap, it scrolls
        settle(ctx, 6)
        checks.check(app.side_view_shown == "Code", "the Code view draws it")

        checks.check(bool(on_gui_thread(ctx, app, lambda: actions.add_preset_folder(app.state, folder))),
                     "the folder of such presets is added to the browser")
        ctx.window_focus("//###Presets")
        wait_for(ctx, lambda: folder.resolve() / "pasted.json" in browser(app).entries, 30.0)
        ctx.scroll_to_bottom("//###Presets")
        settle(ctx, 3)
        recorder.drawn.clear()
        with drawn_strings.recording(recorder):
            hover(ctx, ctx.item_info("//**/##pasted").rect_full.get_center())
        last_frame = max(d.frame for d in recorder.drawn)
        tooltip = [d.text for d in recorder.drawn
                   if d.function == "text_disabled" and d.frame == last_frame and "Tooltip" in d.window]
        lines = on_gui_thread(ctx, app, tooltip_lines)
        checks.check(len(tooltip) == lines and tooltip[-1].endswith("…") and note.startswith("".join(tooltip)[:-1]),
                     f"the browser's tooltip shows the notes' first {lines} lines and …: {len(tooltip)}")
        testing.capture(ctx, str(out / "app-hostile-browser.png"))


def split_gl_names(recorder) -> list[tuple[str, str]]:
    """Lines drawn one after the other in a window (text_unformatted: the layout's wrapped lines) where a GL
    name goes on from one to the next: (the end of the first, the start of the second)."""
    splits = []
    for first, second in itertools.pairwise(recorder.drawn):
        if first.function != "text_unformatted" or second.function != "text_unformatted":
            continue
        if (first.frame, first.window) != (second.frame, second.window):
            continue
        tail, head = re.search(r"[A-Z0-9_]*$", first.text).group(), re.match(r"[A-Z0-9_]*", second.text).group()
        if tail and head and (tail + head).startswith("GL_"):
            splits.append((tail, head))
    return splits


def scenario_gl_names(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """At 2× on 1280×720 the Lighting view's labels wrap: a GL name that has to break does so after an "_"
    ("GL_LIGHT_MODEL_LOCAL_" / "VIEWER"), never inside a part of it ("…_VIE" / "WER")."""
    from tests import drawn_strings

    with drawn_strings.installed() as recorder:
        checks.check(recorder.probe(), "wrapping imgui's functions sees the app's calls")
        ctx.window_focus("//###Lighting")
        set_look(ctx, app, 2.0, False)
        with drawn_strings.recording(recorder):
            settle(ctx, 3)
    splits = split_gl_names(recorder)
    checks.check(any(tail == "GL_LIGHT_MODEL_LOCAL_" for tail, _head in splits),
                 f"at 2× GL_LIGHT_MODEL_LOCAL_VIEWER breaks after its last \"_\": {sorted(set(splits))}")
    inside = sorted({(tail, head) for tail, head in splits if not tail.endswith("_")})
    checks.check(not inside, f"no GL name breaks inside a part of it: {inside}")
    ctx.scroll_to_item_y("//###Lighting/**/" + widget_label("light_model.local_viewer", "model"))
    settle(ctx, 3)
    testing.capture(ctx, str(out / "app-gl-names-2x.png"))

def object_position(app: LightingLab, index: int, point: tuple[float, float, float]) -> imgui.ImVec2:
    """Where object `index`'s object-space `point` is seen in the window (through its modelview)."""
    from app.core.camera import model_matrix

    world = model_matrix(app.state.scene.objects[index].transform) @ np.array([*point, 1.0])
    return imgui.ImVec2(*screen_position(app, world[:3]))


def undone(ctx: Context, app: LightingLab, what: Callable[[], bool], checks: Checks, step: str) -> None:
    """Edit > Undo (the menu item), then check `what` holds: the step before is back."""
    ctx.menu_click(menu_path("Edit/Undo"))
    settle(ctx, 3)
    checks.check(what(), f"Edit > Undo brought back the scene before {step}")


def scenario_objects(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Lesson 22's three objects: the panel's list selects one and its Material section edits that one alone; a
    click in the 3D view selects the object under it and the Probe reads that object's material and modelview; Add,
    Duplicate, Remove and the order arrows; a library material goes onto the selected object only; Edit > Undo takes
    back each step. Then lesson 21's 24 objects in the panel at UI scale 1 and 2, in English and Korean."""
    from app.core import analysis
    from app.core.resources import presets_dir
    from app.ui.views.panel import material_library_label

    lesson = presets_dir() / "lessons" / "22-three-objects-one-light.json"
    checks.check(actions.open_preset(app.state, lesson, shipped=True), "lesson 22 opened")
    settle(ctx, 3)
    state, lens = app.state, app.state.lens
    ctx.item_click("//###Lighting/###scene notes")  # fold the notes: the Objects section comes into view
    settle(ctx, 3)
    ctx.item_click("//###Lighting/**/###object1")
    settle(ctx, 3)
    checks.check(lens.selected_object == 1, f"a click in the Objects list selected the cone: {lens.selected_object}")
    before = [item.material.front.shininess for item in state.scene.objects]
    ctx.scroll_to_item_y(SHININESS)
    ctx.item_input_value(SHININESS, 25.0)
    settle(ctx, 3)
    shininess = [item.material.front.shininess for item in state.scene.objects]
    checks.check(shininess == [before[0], 25.0, before[2]],
                 f"the Material section's s_rm edited the cone alone: {before} → {shininess}")
    undone(ctx, app, lambda: [item.material.front.shininess for item in state.scene.objects] == before, checks,
           "the s_rm edit")
    ctx.menu_click(menu_path("Edit/Redo"))
    settle(ctx, 3)
    checks.check(state.scene.objects[1].material.front.shininess == 25.0, "Edit > Redo gave the cone s_rm 25 again")

    # A click on the sphere, then on the cone: each becomes the selected object, and the Probe reads its material.
    readouts = {}
    for index, point in ((2, (0.3, 0.3, 0.9)), (1, (0.0, 0.0, 0.2))):  # below the torus
        ctx.mouse_move_to_pos(object_position(app, index, point))
        ctx.mouse_click(0)
        settle(ctx, 3)
        pin = app.state.pin
        checks.check(pin is not None and pin.object == index and lens.selected_object == index,
                     f"a click on object {index} pinned it and selected it: pin on {pin and pin.object}, "
                     f"selected {lens.selected_object}")
        readouts[index] = analysis.pinned_readout(app.state.scene, pin)
        ctx.window_focus("//###Probe")
        recorder = drawn_while_settling(ctx, 3)
        probe_text = " ".join(d.text for d in recorder.drawn if "Probe" in d.window)
        checks.check(f"on object {index}" in probe_text and "its modelview M" in probe_text,
                     f"the Probe names object {index} and folds its modelview under it")
        ctx.window_focus("//###Plots")
        settle(ctx, 3)
        plots = app.view("Plots")
        shown = getattr(plots, "_cache", {}).get("angle", ((None, None), None))[0][1]
        checks.check(shown == app.state.scene.objects[index].material.front.shininess,
                     f"the Plots' (n⊙ĥ_i)^s_rm curve has object {index}'s s_rm: {shown}")
    sphere, cone = readouts[2], readouts[1]
    if sphere is not None and cone is not None:
        power = max(cone.lights[0].n_dot_h, 0.0) ** 25.0
        checks.check(sphere.lights[0].specular_power == 1.0 and abs(cone.lights[0].specular_power - power) < 1e-9,
                     f"the Probe's (n⊙ĥ_i)^s_rm is the pinned object's: sphere (s_rm 0) "
                     f"{sphere.lights[0].specular_power}, cone (s_rm 25) {cone.lights[0].specular_power:.4g}")
    ctx.window_focus("//###Probe")
    settle(ctx, 3)
    ctx.item_open("//###Probe/**/###modelview")
    ctx.mouse_move_to_pos(imgui.ImVec2(20, 700))
    settle(ctx, 4)
    testing.capture(ctx, str(out / "app-objects-probe.png"))

    # Add, Duplicate, Remove, later, earlier: each with the buttons, each undone.
    ctx.window_focus("//###Lighting")
    settle(ctx, 3)
    names = [item.name for item in state.scene.objects]

    def as_before() -> bool:
        return [item.name for item in app.state.scene.objects] == names

    ctx.item_click("//###Lighting/**/###add")
    settle(ctx, 3)
    checks.check(len(state.scene.objects) == 4 and lens.selected_object == 3,
                 f"Add put a fourth object after the others and selected it: {len(state.scene.objects)}")
    undone(ctx, app, as_before, checks, "Add")
    ctx.item_click("//###Lighting/**/###object1")
    ctx.item_click("//###Lighting/**/###duplicate")
    settle(ctx, 3)
    copied = state.scene.objects[-1]
    checks.check(len(state.scene.objects) == 4 and copied.shape == state.scene.objects[1].shape
                 and copied.transform.steps[1:] == state.scene.objects[1].transform.steps
                 and lens.selected_object == 3, "Duplicate copied the cone, moved by a glTranslate, and selected it")
    undone(ctx, app, as_before, checks, "Duplicate")
    ctx.item_click("//###Lighting/**/###object1")
    ctx.item_click("//###Lighting/**/###remove")
    settle(ctx, 3)
    checks.check([item.name for item in state.scene.objects] == [names[0], names[2]], "Remove took the cone out")
    undone(ctx, app, as_before, checks, "Remove")
    ctx.item_click("//###Lighting/**/###object1")
    ctx.item_click("//###Lighting/**/later")
    settle(ctx, 3)
    checks.check([item.name for item in state.scene.objects] == [names[0], names[2], names[1]]
                 and lens.selected_object == 2, "the down arrow drew the cone later, still selected")
    ctx.item_click("//###Lighting/**/earlier")
    ctx.item_click("//###Lighting/**/earlier")
    settle(ctx, 3)
    checks.check([item.name for item in state.scene.objects] == [names[1], names[0], names[2]]
                 and lens.selected_object == 0, "the up arrow twice drew it first")
    undone(ctx, app, as_before, checks, "the second move up")

    # A library material onto the selected object only.
    ctx.item_click("//###Lighting/**/###object0")
    settle(ctx, 3)
    materials = [presets.dumps(app.state.scene)]
    others = [item.material for item in state.scene.objects[1:]]
    ctx.item_click("//###Lighting/**/" + material_library_label())
    ctx.menu_click("//$FOCUSED/###metals/###brass")
    settle(ctx, 3)
    brass = presets.load(presets_dir() / "materials" / "metals" / "brass.json").material
    scene = app.state.scene
    checks.check(scene.objects[0].material == brass and [item.material for item in scene.objects[1:]] == others,
                 "From the library… > metals > brass gave the torus brass, and the others kept theirs")
    testing.capture(ctx, str(out / "app-objects-brass.png"))
    undone(ctx, app, lambda: presets.dumps(app.state.scene) == materials[0], checks, "the library material")

    # Lesson 21's 24 objects in the panel: scale 1 and 2, English and Korean; nothing sticks out of the view.
    checks.check(actions.open_preset(app.state, presets_dir() / "lessons" / "21-24-materials-at-once.json",
                                     shipped=True), "lesson 21 opened")
    settle(ctx, 3)
    lens = app.state.lens
    for language in ("en", "ko"):
        ctx.menu_click(f"//##MainMenuBar/###View/###Language/###lang.{language}")
        for scale in (1.0, 2.0):
            set_look(ctx, app, scale, False)
            ctx.window_focus("//###Lighting")
            settle(ctx, 4)
            ctx.scroll_to_item_y("//###Lighting/**/###add")  # the list above it, the selected object below
            for index in (0, 20):  # as a click in the 3D view selects: the list scrolls to it
                lens.selected_object = index
                settle(ctx, 3)
            name = f"app-objects-24-{language}-{scale:g}x.png"
            testing.capture(ctx, str(out / name))
            problems = overflowing_items(ctx, "Lighting")
            checks.check(not problems, f"{name}: the Objects section fits the Lighting view: {problems[:3]}")
    set_look(ctx, app, 1.0, False)
    ctx.menu_click("//##MainMenuBar/###View/###Language/###lang.en")
    settle(ctx, 3)


def import_dialog(ctx: Context, command: str) -> None:
    """File > Import GL program…, the command line typed in, Import."""
    ctx.menu_click(menu_path("File/Import GL program…"))
    settle(ctx, 3)
    ctx.item_click(f"//###{IMPORT_TITLE}/##command")
    ctx.key_chars_replace(command)
    ctx.item_click(f"//###{IMPORT_TITLE}/###Import")
    settle(ctx, 2)


def scenario_import(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """File > Import GL program… (Browse… included) and Import trace…: the import runs while the app stays usable,
    opens untitled from the home folder's imports; a program without GL leaves the scene; Save As elsewhere copies
    the OBJ files. out/sphere and out/sphere.trace are made by tests/test_app.py."""
    from app.ui import commands

    program, dialog = out / "sphere", f"//###{IMPORT_TITLE}"
    settle(ctx)
    ctx.menu_click(menu_path("File/Import GL program…"))
    settle(ctx, 3)
    checks.check(ctx.item_exists(f"{dialog}/##command") and ctx.item_exists(f"{dialog}/###frame"),
                 "the import dialog is open, with the command line and the frame")
    ctx.item_click(f"{dialog}/###Browse…")
    settle(ctx, 3)
    ctx.item_click(f"//###{TITLES['program']}/##path")
    ctx.key_chars_replace(str(program))
    ctx.item_click(f"//###{TITLES['program']}/###OK")
    settle(ctx, 3)
    form = app.state.import_form
    checks.check(form is not None and form.command == str(program), f"Browse… filled the command line: {form}")
    checks.check(ctx.item_exists(f"{dialog}/##command"), "the dialog is back after Browse…")
    testing.capture(ctx, str(out / "app-import-dialog.png"))
    ctx.item_click(f"{dialog}/###Import")
    settle(ctx, 2)
    checks.check(app.state.importing == "sphere" and app.state.status.startswith("Importing sphere"),
                 f"the status line says it is importing: {app.state.status}")
    item = commands.BY_ID["file.import_program"]
    checks.check(item.enabled is not None and not item.enabled(app.state, app), "no second import while one runs")
    ctx.menu_click(menu_path("Help/Keys"))
    settle(ctx, 2)
    checks.check(app.state.show_keys and app.state.importing is not None, "the menus work while the import runs")
    ctx.menu_click(menu_path("Help/Keys"))
    checks.check(wait_for(ctx, lambda: app.state.importing is None), "the import ended")
    settle(ctx, 4)
    scene = app.state.scene
    checks.check(app.state.status == "Imported 1 object from sphere", f"the status line: {app.state.status}")
    checks.check(app.state.document.path is None and "sphere, frame 1" in app.state.document.title,
                 f"the imported scene is untitled: {app.state.document.title}")
    folder = Path(scene.folder)
    checks.check(len(scene.objects) == 1 and scene.objects[0].shape.kind == MESH_FILE
                 and folder.parent == app.state.document.home / "imports" and (folder / "sphere.json").is_file(),
                 f"the program's sphere, from the home folder's imports: {folder}")
    picture = viewport_image(ctx, app)
    height, width = picture.shape[:2]
    background = np.asarray(scene.view.background[:3]) * 255
    centre = picture[height // 2, width // 2, :3].astype(float)
    checks.check(float(np.abs(centre - background).max()) > 20, f"the sphere is drawn at the centre: {centre}")
    ctx.mouse_move_to_pos(imgui.ImVec2(40, 600))  # off the toolbar, whose tooltip would cover the panel
    settle(ctx, 2)
    testing.capture(ctx, str(out / "app-imported.png"))

    before = scene.copy()
    import_dialog(ctx, "/bin/true")
    checks.check(wait_for(ctx, lambda: app.state.importing is None), "the failing import ended")
    settle(ctx, 2)
    checks.check(app.state.status.startswith("Not imported: true ended (exit code 0) without making a GL context"),
                 f"a program without GL: one line: {app.state.status}")
    checks.check(app.state.scene == before and app.state.document.path is None, "and the scene is as it was")

    ctx.menu_click(menu_path("File/Import trace…"))
    settle(ctx, 3)
    ctx.item_click(f"//###{TITLES['trace']}/##path")
    ctx.key_chars_replace(str(out / "sphere.trace"))
    ctx.item_click(f"//###{TITLES['trace']}/###OK")
    settle(ctx, 2)
    checks.check(wait_for(ctx, lambda: app.state.importing is None), "the trace's import ended")
    settle(ctx, 2)
    checks.check(app.state.status == "Imported 1 object from sphere" and Path(app.state.scene.folder) != folder,
                 f"File > Import trace… imported it, in a folder of its own: {app.state.status}")

    saved = out / "class" / "lesson.json"
    saved.parent.mkdir()
    open_by_path(ctx, "Save As…", saved)
    checks.check(saved.is_file() and (saved.parent / "sphere-1.obj").is_file()
                 and presets.load(saved) == app.state.scene, "Save As copied the OBJ file beside the preset")
    checks.check(app.state.document.path == saved.resolve() and app.state.scene.folder == str(saved.parent),
                 "the scene is now that file's")


TAP_LESSON = "10-spot-per-fragment.json"  # the issue's own: a plane under a spot, per fragment
TAP_TABS = ("Probe", "Plots", "Code", "Picture", "Decomposition", "Presets", "Lighting")


def scenario_tap_targets(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """Where tests/test_taps.py taps, found by the Test Engine: the same app, lesson and window size, the same
    steps done in the same order (each layout the same as the one the taps meet). Writes OUT/targets.json, a list of
    {"name", "at": [x, y], "to": [x, y] (a drag's end)} in window pixels, and the font size ("em")."""
    from imgui_bundle.imgui import internal

    from app.core.resources import presets_dir

    checks.check(actions.open_preset(app.state, presets_dir() / "lessons" / TAP_LESSON), "the lesson opened")
    settle(ctx, 6)
    steps: list[dict[str, object]] = []

    def centre(rect: imgui.internal.ImRect) -> list[float]:
        return [round((rect.min.x + rect.max.x) / 2), round((rect.min.y + rect.max.y) / 2)]

    def tap(name: str, at: list[float], to: list[float] | None = None) -> None:
        steps.append({"name": name, "at": at} | ({"to": to} if to else {}))
        ctx.mouse_move_to_pos(imgui.ImVec2(*at))
        if to is None:
            ctx.mouse_click(0)
        else:
            ctx.mouse_down(0)
            ctx.mouse_move_to_pos(imgui.ImVec2(*to))
            ctx.mouse_up(0)
        settle(ctx, 4)

    for title in TAP_TABS:
        tap(f"tab {title}", centre(internal.find_window_by_name(app.dock_labels[title]).dc.dock_tab_item_rect))
        checks.check(app.side_view_shown == title, f"the {title} tab came to the front")
    solo = centre(ctx.item_info("//**/###solo.diffuse").rect_full)
    tap("solo diffuse", solo)
    tap("solo diffuse again", solo)
    term = ctx.item_info("//**/###term.specular").rect_full
    tap("specular off", [round(term.min.x + imgui.get_frame_height() / 2), centre(term)[1]])
    # The (?) after "how Solo works", the last one on the "All on" row: placed as the panel places it.
    all_on = ctx.item_info("//**/###terms.all_on").rect_full
    style = imgui.get_style()
    x = (all_on.max.x + style.item_spacing.x + imgui.calc_text_size("key 0").x + style.item_spacing.x
         + imgui.calc_text_size("(?)").x + hello_imgui.em_size(2.0) + imgui.calc_text_size("how Solo works").x
         + style.item_spacing.x + imgui.calc_text_size("(?)").x / 2)
    tap("help", [round(x), centre(all_on)[1]])
    checks.check(imgui.is_popup_open("", imgui.PopupFlags_.any_popup_id | imgui.PopupFlags_.any_popup_level),
                 "a click on the (?) opened its help")
    toolbar = ctx.item_info("//###Viewport/###Reset view").rect_full
    tap("toolbar's empty end", [round(viewport(app).image_origin[0] + viewport(app).size[0] - 10), centre(toolbar)[1]])
    slider = ctx.item_info("//###Viewport/##tessellation").rect_full
    tap("tessellation", centre(slider), [round(slider.max.x - 4), centre(slider)[1]])
    x0, y0 = viewport(app).image_origin
    width, height = viewport(app).size
    tap("pin", [round(x0 + 0.3 * width), round(y0 + 0.85 * height)])
    checks.check(len(app.state.lens.pins) == 1, "the plane was pinned there")
    steps[-1]["pinned"] = list(app.state.lens.pins[0].position) if app.state.lens.pins else None
    tap("orbit", [round(x0 + 0.8 * width), round(y0 + 0.15 * height)],
        [round(x0 + 0.8 * width - 6 * imgui.get_font_size()), round(y0 + 0.15 * height)])
    view_menu = ctx.item_info("//##MainMenuBar/##MenuBar/###View").rect_full
    tap("View menu", centre(view_menu))
    item = ctx.item_info("//###Menu_00/###view.frame_time").rect_full
    tap("Frame time", centre(item))
    checks.check(app.state.show_frame_time, "View > Frame time was picked")
    tap("shading combo", centre(ctx.item_info("//###Viewport/##shading").rect_full))
    tap("per vertex", centre(ctx.item_info("//##Combo_00/###per_vertex").rect_full))
    checks.check(app.state.scene.view.shading == "per_vertex", "per vertex was picked in the shading combo")
    steps.append({"name": "background", "at": [round(x0 + 0.97 * width), round(y0 + 0.5 * height)]})
    tap("View menu again", centre(view_menu))
    item = ctx.item_info("//###Menu_00/###view.touch_controls").rect_full
    tap("Touch controls", centre(item))
    checks.check(app.state.document.settings.touch_controls, "View > Touch controls was picked")
    (out / "targets.json").write_text(json.dumps({"em": imgui.get_font_size(), "steps": steps}, indent=1))


TOUCH_BUTTONS = ("touch.zoom_in", "touch.zoom_out", "touch.pan")


def touch_button(ctx: Context, item_id: str, window: str = "###Viewport") -> imgui.test_engine.TestItemInfo:
    """A touch control of the 3D view, docked (window "###Viewport") or filling the window (FULL_WINDOW)."""
    return ctx.item_info(f"//{window}/###{item_id}", imgui.test_engine.TestOpFlags_.no_error)


def camera_pose(app: LightingLab) -> tuple[np.ndarray, np.ndarray, float]:
    """The camera's target, its unit view direction (target − eye) and its distance eye–target."""
    camera = app.state.scene.camera
    offset = np.subtract(camera.target, camera.eye)
    distance = float(np.linalg.norm(offset))
    return np.array(camera.target, dtype=float), offset / distance, distance


def click_two_pins(ctx: Context, app: LightingLab) -> None:
    """Click the sphere at two points apart: pins 1 and 2, the second one active."""
    for point in ((-0.4, 0.2, 0.9), (0.4, -0.2, 0.9)):
        x, y = screen_position(app, np.array(point) / np.linalg.norm(point))
        ctx.mouse_move_to_pos(imgui.ImVec2(x, y))
        ctx.mouse_click(0)
        settle(ctx, 3)


def scenario_touch_controls(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """View > Touch controls (issue 26): off by default; on through the menu, the 3D view has zoom and Pan
    buttons that zoom, pan instead of orbiting, and take their clicks from the picture; sliders, grabs, the
    divider's handle and pins are at least 9 mm at the screen's DPI; a click on a pin's disc makes it active."""
    from app.ui import window
    from app.ui.views.viewport import FULL_WINDOW

    settings = app.state.document.settings
    settle(ctx)
    checks.check(not settings.touch_controls, "touch controls are off by default")
    checks.check(not any(ctx.item_exists(f"//###Viewport/###{item}") for item in TOUCH_BUTTONS),
                 "no touch control over the 3D view while they are off")
    steps = len(app.state.document.history.undo_stack)
    ctx.menu_click(menu_path("View/Touch controls"))
    settle(ctx, 4)
    checks.check(settings.touch_controls, "View > Touch controls turned them on")
    checks.check(len(app.state.document.history.undo_stack) == steps, "turning them on is no undo step")
    saved = json.loads((app.state.document.home / "settings.json").read_text("utf-8"))
    checks.check(saved.get("touch_controls") is True, f"settings.json keeps it: {saved.get('touch_controls')!r}")
    target = window.touch_target(settings)
    per_mm = target / window.TOUCH_TARGET_MM
    checks.check(target > 0, f"9 mm is {target:.1f} px here ({per_mm:.3f} px/mm, {per_mm * 25.4:.1f} dpi)")
    for item in TOUCH_BUTTONS:
        rect = touch_button(ctx, item).rect_full
        width, height = rect.max.x - rect.min.x, rect.max.y - rect.min.y
        checks.check(min(width, height) >= target - 0.5, f"{item}: {width:.0f}×{height:.0f} px, 9 mm at least")
    slider = ctx.item_info(SHININESS).rect_full
    height = slider.max.y - slider.min.y
    checks.check(height >= target - 0.5, f"a slider's frame is {height:.1f} px high, 9 mm = {target:.1f} px")
    grab = imgui.get_style().grab_min_size
    checks.check(grab >= target - 0.5, f"a slider's grab is {grab:.1f} px, 9 mm at least")

    # The sphere fills the picture, so that any click that reached the picture would pin a point.
    app.state.scene.camera.eye = [0.0, 0.0, 1.6]
    settle(ctx)
    lens = app.state.lens
    for item, closer in (("touch.zoom_in", True), ("touch.zoom_out", False)):
        before_target, before_direction, before_distance = camera_pose(app)
        ctx.item_click(f"//###Viewport/###{item}")
        settle(ctx)
        after_target, after_direction, after_distance = camera_pose(app)
        expected = before_distance * 0.9 ** (2 if closer else -2)
        checks.check(abs(after_distance - expected) < 1e-6,
                     f"{item}: eye–target {before_distance:.3f} → {after_distance:.3f} (two wheel steps)")
        checks.check(np.allclose(after_target, before_target) and np.allclose(after_direction, before_direction),
                     f"{item}: the camera did not turn or pan")
        checks.check(not lens.pins, f"{item}: the click pinned nothing: {lens.pins}")

    def drag(pan: bool) -> None:
        before_target, before_direction, _distance = camera_pose(app)
        ctx.mouse_move_to_pos(viewport_centre(app))
        ctx.mouse_drag_with_delta(imgui.ImVec2(100, 40))
        settle(ctx)
        after_target, after_direction, _distance = camera_pose(app)
        moved = float(np.linalg.norm(after_target - before_target))
        turned = float(np.degrees(np.arccos(np.clip(np.dot(before_direction, after_direction), -1.0, 1.0))))
        if pan:
            checks.check(moved > 0.05 and turned < 1e-4,
                         f"Pan on: a left drag panned (target moved {moved:.3f}, view turned {turned:.2g}°)")
        else:
            checks.check(moved < 1e-9 and turned > 5.0,
                         f"Pan off: a left drag orbited (target moved {moved:.2g}, view turned {turned:.1f}°)")
        checks.check(not lens.pins, "the drag pinned nothing")

    ctx.item_click("//###Viewport/###touch.pan")
    settle(ctx)
    checks.check(viewport(app).touch_pan, "the Pan button turned Pan on")
    checks.check(not lens.pins, "the Pan button's click pinned nothing")
    drag(pan=True)
    testing.capture(ctx, str(out / "app-touch-controls-pan.png"))
    ctx.item_click("//###Viewport/###touch.pan")
    settle(ctx)
    checks.check(not viewport(app).touch_pan, "the Pan button again turned Pan off")
    drag(pan=False)

    # Pins: drawn 9 mm across; a click on a pin's disc, off its centre, makes it active and adds none.
    ctx.item_click("//**/###Reset view")
    settle(ctx)
    click_two_pins(ctx, app)
    checks.check(len(lens.pins) == 2 and lens.active_pin == 1, f"two clicks pinned two points: {len(lens.pins)}")
    if len(lens.pins) == 2:
        x, y = screen_position(app, np.array(lens.pins[0].position))
        ctx.mouse_move_to_pos(imgui.ImVec2(x + 0.4 * target, y))  # on the 9 mm disc, beyond the mouse's
        ctx.mouse_click(0)
        settle(ctx, 3)
        checks.check(len(lens.pins) == 2 and lens.active_pin == 0,
                     f"a click on pin 1's disc, {0.4 * target:.0f} px off its centre, made it active "
                     f"({len(lens.pins)} pins, active {lens.active_pin})")
    testing.capture(ctx, str(out / "app-touch-controls.png"))

    # The divider's handle.
    ctx.menu_click("//##MainMenuBar/###Picture/###picture.split")
    settle(ctx, 4)
    handle = ctx.item_info("//###Viewport/###split.divider").rect_full
    width = handle.max.x - handle.min.x
    checks.check(width >= target - 0.5, f"the split's divider takes the mouse {width:.1f} px wide, 9 mm at least")
    testing.capture(ctx, str(out / "app-touch-controls-split.png"))
    app.state.views.picture = "normal"
    settle(ctx)

    # The light gizmo: its arrows TOUCH_GIZMO_TARGETS touch targets long. ImGuizmo takes the mouse within a fixed
    # 12 px of an arrow and 10 px of its centre, whatever its size: measured here, for the record.
    from app.core.markers import ARROW_DISTANCE, ARROW_LENGTH

    app.state.scene.lights[0].space = "world"  # at (0, 0, 1, 0): the gizmo at its arrow's tail, seen from the front
    app.state.lens.selected_light = 0
    settle(ctx)
    cx, cy = screen_position(app, np.array([0.0, 0.0, ARROW_DISTANCE + ARROW_LENGTH]))

    def over(dx: float, dy: float) -> bool:
        ctx.mouse_move_to_pos(imgui.ImVec2(cx + dx, cy + dy))
        settle(ctx, 2)
        return viewport(app).gizmo_active

    along = max((d for d in range(0, int(5 * target), 4) if over(d, 0)), default=0)
    across = max((d for d in range(0, 30, 2) if over(0.6 * along, d) and over(0.6 * along, -d)), default=0)
    checks.check(along >= 3 * target, f"the gizmo's arrow takes the mouse {along} px from its centre "
                 f"({along / per_mm:.0f} mm), and ±{across} px across it ({2 * across / per_mm:.1f} mm, ImGuizmo's)")
    testing.capture(ctx, str(out / "app-touch-controls-gizmo.png"))
    # Over the gizmo's centre a handle a touch target across, where ImGuizmo takes the mouse within 10 px only: a
    # drag from 0.35 of a target off the centre (between the arrows) moves the light under the finger, across the
    # picture at its depth; the camera stays.
    light = app.state.scene.lights[0]
    before, eye = list(light.position), list(app.state.scene.camera.eye)
    start = imgui.ImVec2(cx + 0.35 * target, cy - 0.35 * target)
    ctx.mouse_move_to_pos(start)
    settle(ctx, 2)
    checks.check(viewport(app).gizmo_active, "the touch handle over the gizmo's centre takes the pointer 0.35 off")
    ctx.mouse_down(0)
    for step in range(1, 7):
        ctx.mouse_move_to_pos(imgui.ImVec2(start.x + 5 * step, start.y))
        settle(ctx, 1)
    ctx.mouse_up(0)
    settle(ctx, 3)
    tail = np.array(light.position[:3]) / np.linalg.norm(light.position[:3]) * (ARROW_DISTANCE + ARROW_LENGTH)
    moved_x, moved_y = screen_position(app, tail)
    checks.check(light.position != before and abs(moved_x - (cx + 30)) < 2.0 and abs(moved_y - cy) < 2.0,
                 f"dragging the touch handle 30 px right moved the light's gizmo 30 px right: from ({cx:.0f}, "
                 f"{cy:.0f}) to ({moved_x:.1f}, {moved_y:.1f})")
    checks.check(app.state.scene.camera.eye == eye and len(lens.pins) == 2, "and turned no camera, pinned nothing")

    # Presenting (Tab): the full-window view has them too; then 2× and Korean, for the pictures.
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx, 4)
    checks.check(all(touch_button(ctx, item, FULL_WINDOW).id_ != 0 for item in TOUCH_BUTTONS),
                 "presenting, the full-window view has the touch controls")
    testing.capture(ctx, str(out / "app-touch-controls-presenting.png"))
    ctx.key_press(chord(imgui.Key.tab))
    settle(ctx, 4)
    app.call_soon(lambda: setattr(settings, "ui_scale", 2.0))
    settle(ctx, 4)
    rect = touch_button(ctx, "touch.pan").rect_full
    checks.check(rect.max.x - rect.min.x >= window.touch_target(settings) - 0.5, "at 2× the buttons are 9 mm at least")
    testing.capture(ctx, str(out / "app-touch-controls-2x.png"))
    app.call_soon(lambda: setattr(settings, "ui_scale", 1.0))
    app.call_soon(lambda: app.set_language("ko"))
    settle(ctx, 4)
    testing.capture(ctx, str(out / "app-touch-controls-ko.png"))
    app.call_soon(lambda: app.set_language("en"))
    settle(ctx, 2)


def scenario_touch_controls_after(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The next start: touch controls are still on; off through the menu, the buttons go and a slider is its
    mouse size again, and a click on a pin's drawn disc still makes it active."""
    settings = app.state.document.settings
    settle(ctx)
    checks.check(settings.touch_controls, "touch controls are still on at the next start")
    checks.check(all(ctx.item_exists(f"//###Viewport/###{item}") for item in TOUCH_BUTTONS),
                 "the touch controls are over the 3D view")
    ctx.menu_click(menu_path("View/Touch controls"))
    settle(ctx, 4)
    checks.check(not settings.touch_controls and not any(ctx.item_exists(f"//###Viewport/###{item}")
                                                         for item in TOUCH_BUTTONS),
                 "View > Touch controls again turned them off: the buttons are gone")
    slider = ctx.item_info(SHININESS).rect_full
    checks.check(slider.max.y - slider.min.y < 1.5 * hello_imgui.em_size(),
                 f"a slider is its mouse size again: {slider.max.y - slider.min.y:.1f} px high")
    lens = app.state.lens
    click_two_pins(ctx, app)
    if len(lens.pins) == 2:
        x, y = screen_position(app, np.array(lens.pins[0].position))
        ctx.mouse_move_to_pos(imgui.ImVec2(x + 0.3 * hello_imgui.em_size(), y))  # on the drawn disc (0.55 em)
        ctx.mouse_click(0)
        settle(ctx, 3)
    checks.check(len(lens.pins) == 2 and lens.active_pin == 0,
                 f"a click on pin 1's drawn disc made it active ({len(lens.pins)} pins, active {lens.active_pin})")

def scenario_challenges(ctx: Context, app: LightingLab, out: Path, checks: Checks) -> None:
    """The Challenges view (issue 24) plays the first level of every set: the right answers, given through the
    view's own buttons, keys, answer box and sliders, give full stars; in the first set a wrong answer shows the
    hint, a second wrong one the answer with why. The keys 1–7 answer "which term?" and leave the scene's terms;
    the results go into results.jsonl, File > Export results writes them as CSV, and Results of a class… shows a
    folder of CSV files as one table."""
    from app.core import challenges
    from app.ui.views.challenges import ChallengesView, results_path

    ctx.window_focus("//###Challenges")
    settle(ctx, 4)
    view = app.view("Challenges")
    assert isinstance(view, ChallengesView)
    checks.check(view.round is not None and view.round.current is not None, "the view opens on a round")
    ids = [s.id for s in view.sets]
    checks.check(ids == ["which-term", "match", "predict", "gl-or-not"], f"the four shipped sets: {ids}")
    base = "//###Challenges"
    terms_before = dataclasses.asdict(app.state.scene.terms)
    for set_id in ids:
        ctx.item_click(f"{base}/###challenges.set")
        settle(ctx, 2)
        ctx.item_click(f"//##Combo_00/###set.{set_id}")
        settle(ctx, 3)
        ctx.item_input_value(f"{base}/###challenges.seed", 7)
        settle(ctx, 3)
        run = view.round
        checks.check(run is not None and run.challenge_set.id == set_id and run.level == 1 and run.seed == 7,
                     f"{set_id}: level 1, seed 7 chosen in the view")
        if run is None:
            continue
        expected = [c.id for c in challenges.draw_round(run.challenge_set, 1, 7)]
        checks.check([c.id for c in run.challenges] == expected, f"{set_id}: the seed's challenges")
        wrong_first = set_id == "which-term"
        for number in range(len(run.challenges)):
            challenge = run.current
            assert challenge is not None
            if number == 0 and wrong_first:
                wrong = next(t for t in challenge.choices if t != challenge.answer)
                ctx.item_click(f"{base}/###answer.{wrong}")
                settle(ctx, 3)
                checks.check(run.feedback == "hint" and run.message != "",
                             f"a wrong answer shows the hint: {run.message}")
                testing.capture(ctx, str(out / "app-challenges-hint.png"))
                ctx.item_click(f"{base}/###answer.{wrong}")
                settle(ctx, 3)
                named = challenges.term_name(str(challenge.answer))
                checks.check(run.feedback == "answer" and named in run.message,
                             f"a second wrong answer shows the answer ({named}) with why: {run.message}")
                testing.capture(ctx, str(out / "app-challenges-answer.png"))
            elif challenge.kind == "which_term":
                key = list(challenge.choices).index(str(challenge.answer)) + 1
                ctx.key_press(getattr(imgui.Key, f"_{key}"))  # the key answers: the scene's terms stay
                settle(ctx, 3)
            elif challenge.kind == "which_equation":
                ctx.item_click(f"{base}/###answer.{challenge.answer}")
                settle(ctx, 3)
            elif challenge.kind == "predict":
                assert isinstance(challenge.answer, float)
                ctx.item_input_value(f"{base}/###challenges.typed", challenge.answer)
                ctx.item_click(f"{base}/###challenges.check")
                settle(ctx, 3)
                if number == 0:
                    testing.capture(ctx, str(out / "app-challenges-predict.png"))
            else:
                assert isinstance(challenge.answer, dict)
                if number == 0:
                    testing.capture(ctx, str(out / "app-challenges-match.png"))
                for path, value in challenge.answer.items():
                    ctx.item_input_value(f"{base}/###free.{path}", float(value))
                settle(ctx, 3)
                ctx.item_click(f"{base}/###challenges.check")
                settle(ctx, 3)
            meant = "answer" if number == 0 and wrong_first else "correct"
            checks.check(run.feedback == meant, f"{challenge.id}: {run.feedback} as meant ({meant}) {run.message}")
            if number == 0 and set_id == "gl-or-not":
                testing.capture(ctx, str(out / "app-challenges-gl-or-not.png"))
            ctx.item_click(f"{base}/###challenges.next")
            settle(ctx, 3)
        checks.check(run.done, f"{set_id}: the round is over")
        most = challenges.MAX_STARS
        wanted = (challenges.stars(run.max_score - challenges.POINTS_FIRST_TRY, run.max_score) if wrong_first
                  else most)
        checks.check(run.stars == wanted, f"{set_id}: {run.stars} of {most} stars ({run.score}/{run.max_score})")
        if set_id == "match":
            testing.capture(ctx, str(out / "app-challenges-round-over.png"))
    checks.check(dataclasses.asdict(app.state.scene.terms) == terms_before, "the keys 1–7 left the scene's terms")
    rows = challenges.read_results(results_path().read_text(encoding="utf-8"))
    checks.check(len(rows) == sum(s.levels[0].count for s in view.sets),
                 f"every answered challenge is a line of results.jsonl: {len(rows)}")
    checks.check(view.best.get(("match", 1)) == challenges.MAX_STARS, "the level's best stars are kept")

    exported = out / "class" / "ana.csv"
    exported.parent.mkdir()
    ctx.menu_click(menu_path("File/Export results…"))
    settle(ctx, 3)
    answer_path(ctx, "results", exported)
    checks.check(exported.exists() and len(exported.read_text().splitlines()) == len(rows) + 1,
                 "File > Export results wrote a CSV line per answered challenge")
    (exported.parent / "ben.csv").write_text(exported.read_text())
    ctx.item_click(f"{base}/###challenges.class")
    settle(ctx, 3)
    answer_path(ctx, "results_folder", exported.parent)
    settle(ctx)
    students = sorted({str(row["student"]) for row in view.table})
    checks.check(students == ["ana", "ben"] and len(view.table) == 2 * len(rows),
                 f"Results of a class shows both students' files as one table: {students}, {len(view.table)} rows")
    testing.capture(ctx, str(out / "app-challenges-class.png"))

    own = out / "teacher" / "challenges"  # a preset folder added in the Presets view: its challenges/ sets
    own.mkdir(parents=True)
    from app.core.resources import presets_dir

    shipped = presets_dir() / "challenges"
    data = json.loads((shipped / "3-predict.json").read_text(encoding="utf-8"))
    data.update(id="my-predict", title="My predictions", base=str(shipped / data["base"]))  # absolute: kept
    for level in data["levels"]:
        if "base" in level:
            level["base"] = str(shipped / level["base"])
    (own / "mine.json").write_text(json.dumps(data), encoding="utf-8")
    (own / "broken.json").write_text('{"format": "lighting-lab-challenges", "version": 1', encoding="utf-8")
    actions.add_preset_folder(app.state, own.parent)
    settle(ctx, 4)
    checks.check([s.id for s in view.sets][-1:] == ["my-predict"], f"an added folder's set is listed: "
                 f"{[s.id for s in view.sets]}")
    checks.check("broken.json" in view.set_problem and "\n" not in view.set_problem,
                 f"a broken set gets one line: {view.set_problem}")


KEEPS_LAYOUT = {"quit_presenting", "after_presenting"}  # scenarios with the layout file (imgui-layout.ini) on
SCENARIOS: dict[str, Callable[[Context, LightingLab, Path, Checks], None]] = {
    "pseudo_locale": scenario_pseudo_locale,
    "korean": scenario_korean,
    "status_line": scenario_status_line,
    "lessons_menu": scenario_lessons_menu,
    "edit": scenario_edit,
    "files": scenario_files,
    "session_write": scenario_session_write,
    "session_read": scenario_session_read,
    "odd_home": scenario_odd_home,
    "presentation": scenario_presentation,
    "browser": scenario_browser,
    "viewport": scenario_viewport,
    "hidpi": scenario_hidpi,
    "native_dialogs": scenario_native_dialogs,
    "factor_view": scenario_factor_view,
    "probe": scenario_probe,
    "plots": scenario_plots,
    "layout": scenario_layout,
    "markers": scenario_markers,
    "figures": scenario_figures,
    "code": scenario_code,
    "decomposition": scenario_decomposition,
    "picture": scenario_picture,
    "quit_presenting": scenario_quit_presenting,
    "after_presenting": scenario_after_presenting,
    "view_keys": scenario_view_keys,
    "hostile_text": scenario_hostile_text,
    "gl_names": scenario_gl_names,
    "objects": scenario_objects,
    "import": scenario_import,
    "tap_targets": scenario_tap_targets,
    "touch_controls": scenario_touch_controls,
    "touch_controls_after": scenario_touch_controls_after,
    "challenges": scenario_challenges,
}


FIRST_FRAME_HANG_S = 120.0


def main(scenario: str, home: Path, out: Path) -> int:
    started = time.perf_counter()
    checks = Checks()
    app = LightingLab(None, home, language="en")  # the scenarios read English labels; i18n ones switch
    params = app.runner_params((1280, 720))
    params.ini_disable = scenario not in KEEPS_LAYOUT
    # The Test Engine steps frames itself; the app's true idle (tested on the real start-up path in
    # tests/test_app.py) would make it wait for input between its steps.
    params.fps_idling.enable_idling = False

    def test(ctx: Context) -> None:
        # A hang guard, far above normal (about 0.3 s here, more on a loaded machine): speed is app.bench's.
        first_frame = time.perf_counter() - started
        checks.check(first_frame < FIRST_FRAME_HANG_S,
                     f"the first frame came ({first_frame:.1f} s after start; hang guard: {FIRST_FRAME_HANG_S:.0f} s)")
        try:
            SCENARIOS[scenario](ctx, app, out, checks)
        except Exception:  # noqa: BLE001 — reported as a failure with its traceback
            checks.failures.append(traceback.format_exc())
        if ctx.is_error():
            checks.failures.append("the test engine reported an error (an item was not found?)")

    def register_tests() -> None:  # the layout matrix runs longer than the engine's default minute
        # a hang guard only: the layout matrix (every side view of the registry, 7 now) takes about 4.5 min on 2
        # busy cores, and grows with each view
        io = imgui.test_engine.get_io(hello_imgui.get_imgui_test_engine())
        io.config_watchdog_warning, io.config_watchdog_kill_test = 600.0, 840.0

    params.callbacks.register_tests = register_tests
    try:
        testing.run(test_function=test, runner_params=params, add_ons_params=ADD_ONS)
    except RuntimeError as error:
        checks.failures.append(f"test engine: {error}")
    (out / "result.json").write_text(json.dumps({"checks": checks.passed, "failures": checks.failures}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])))
