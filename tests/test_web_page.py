"""The lesson as one web page (lighting-lab export --html): tested in a real browser, Debian's chromium, headless,
with SwiftShader's WebGL2, driven by Playwright (the system browser as its executable: nothing is downloaded).

The page's picture is compared with `lighting-lab render`'s (the app's renderer on Mesa), its probe with
`lighting-lab probe --json`, its downloads with the app's preset reader.
"""

from __future__ import annotations

import copy
import io
import json
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.core import presets, web_page
from app.core.i18n import _, lesson_text, set_language
from app.core.model import SHADINGS, Scene

REPO = Path(__file__).resolve().parent.parent
LESSONS = sorted((REPO / "presets" / "lessons").glob("*.json"))
CHROMIUM = Path("/usr/bin/chromium")
# The flags a closed machine needs (no background connections), and SwiftShader's WebGL in a browser without a GPU.
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--no-first-run", "--disable-default-apps"]
FIGURE_SIZE = (320, 240)
TOLERANCE = 3  # of 255, on at least 99% of the pixels (issue 25)

pytestmark = [pytest.mark.gl, pytest.mark.slow]


@pytest.fixture(scope="module")
def playwright() -> Iterator[object]:
    if not CHROMIUM.exists():
        pytest.fail("Debian's chromium is not installed: apt-get install chromium (the web page's tests drive it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as instance:
        yield instance


@pytest.fixture(scope="module")
def browser(playwright) -> Iterator[object]:
    instance = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
    yield instance
    instance.close()


@pytest.fixture
def page(browser) -> Iterator[object]:
    context = browser.new_context(viewport={"width": 1280, "height": 800}, device_scale_factor=1,
                                  accept_downloads=True)
    instance = context.new_page()
    instance.requests = []  # every request the page makes, its own file included
    instance.errors = []
    instance.on("request", lambda request: instance.requests.append(request.url))
    instance.on("pageerror", lambda error: instance.errors.append(str(error)))
    yield instance
    context.close()


def wait_until(page, expression: str, seconds: float = 60.0) -> None:
    """Poll `expression` in the page until it is true: a hang guard far above normal. Not Playwright's
    wait_for_function, whose polling evaluates a string in the page, which the page's Content-Security-Policy
    (no 'unsafe-eval') refuses."""
    deadline = time.monotonic() + seconds
    while not page.evaluate(expression):
        assert time.monotonic() < deadline, f"the page never got to {expression}"
        page.wait_for_timeout(20)


def write_page(scene: Scene, folder: Path, size: tuple[int, int] = FIGURE_SIZE, name: str = "lesson") -> Path:
    path = folder / f"{name}.html"
    web_page.write_page(scene, path, size, f"{name}.json")
    return path


def open_page(page, path: Path, figure: bool = False) -> None:
    page.goto(path.as_uri() + ("#figure" if figure else ""))
    wait_until(page, "window.lab && (window.lab.ready || window.lab.error)")
    assert page.evaluate("window.lab.error") is None
    assert page.errors == []


def canvas_pixels(page) -> np.ndarray:
    """The canvas as the browser shows it: a screenshot of the element, (H, W, 3) uint8."""
    page.evaluate("window.lab.draw()")
    shot = page.locator("#view").screenshot()
    return np.asarray(Image.open(io.BytesIO(shot)).convert("RGB"))


def assert_same_picture(shown: np.ndarray, expected: np.ndarray, what: str) -> None:
    assert shown.shape == expected.shape, what
    difference = np.abs(shown.astype(int) - expected.astype(int)).max(axis=2)
    within = float((difference <= TOLERANCE).mean())
    assert within >= 0.99, f"{what}: only {within:.2%} of the pixels within {TOLERANCE}/255 of render's"


def rendered(renderer, scene: Scene, size: tuple[int, int], shading: str | None = None) -> np.ndarray:
    from app.gpu.offscreen import render_image

    return render_image(renderer, scene, size, shading)  # type: ignore[arg-type]


@pytest.mark.parametrize("path", LESSONS, ids=[p.stem[:2] for p in LESSONS])
def test_every_lesson_page_draws_what_render_draws_in_every_shading(page, renderer, tmp_path, path) -> None:
    scene = presets.load(path)
    open_page(page, write_page(scene, tmp_path), figure=True)
    for shading in SHADINGS:
        page.evaluate(f"window.lab.preset.view.shading = {json.dumps(shading)}")
        assert_same_picture(canvas_pixels(page), rendered(renderer, scene, FIGURE_SIZE, shading),
                            f"{path.name}, {shading}")


def lil_number(page, label: str):
    """The number box of the panel's controller named `label` (lil-gui)."""
    return page.locator(".lil-controller", has=page.locator(".lil-name", has_text=label)).locator("input")


def test_a_slider_and_a_key_on_the_page_draw_what_render_draws_for_the_same_edit(page, renderer, tmp_path) -> None:
    path = REPO / "presets" / "lessons" / "05-specular-high-shininess.json"
    scene = presets.load(path)
    open_page(page, write_page(scene, tmp_path))
    box = lil_number(page, "s_rm").first
    box.fill("12")
    box.press("Enter")
    assert page.evaluate("window.lab.preset.material.front.shininess") == 12
    page.locator("#view").press("4")  # the diffuse term off, as the app's key 4
    page.evaluate("location.hash = 'figure'")
    wait_until(page, "document.body.classList.contains('figure')")
    edited = scene.copy()
    edited.material.front.shininess = 12.0
    edited.terms.diffuse = False
    shown = canvas_pixels(page)
    assert_same_picture(shown, rendered(renderer, edited, FIGURE_SIZE), "s_rm 12, diffuse off")
    before = rendered(renderer, scene, FIGURE_SIZE)
    assert np.abs(shown.astype(int) - before.astype(int)).max() > 40, "the edit changed the picture"


def test_a_drag_turns_the_camera_as_the_apps_orbit(page, tmp_path) -> None:
    from app.core.camera import orbit

    path = REPO / "presets" / "lessons" / "03-lambert-diffuse.json"
    scene = presets.load(path)
    open_page(page, write_page(scene, tmp_path))
    box = page.locator("#view").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    for step in range(1, 9):
        page.mouse.move(x + 10 * step, y + 5 * step)
    page.mouse.up()
    expected = scene.copy()
    for _move in range(8):  # each move turns by its own travel, once the pointer is 4 px from where it pressed
        orbit(expected.camera, -10 / 16 * 6.0, -5 / 16 * 6.0)  # ORBIT_DEG_PER_EM per em (16 px) of travel
    assert page.evaluate("window.lab.preset.camera.eye") == pytest.approx(expected.camera.eye, abs=1e-12)
    assert expected.camera.eye != scene.camera.eye


def probe_json(path: Path, size: tuple[int, int], pixel: tuple[int, int]) -> dict[str, object]:
    output = subprocess.run([sys.executable, "-m", "app", "probe", str(path), "--pixel", f"{pixel[0]},{pixel[1]}",
                             "--size", f"{size[0]}x{size[1]}", "--json"], capture_output=True, text=True, check=True,
                            cwd=REPO, timeout=120)
    result: dict[str, object] = json.loads(output.stdout)
    return result


@pytest.mark.parametrize("name, fraction", [("08-attenuation.json", (0.45, 0.55)),
                                            ("12-directional-spot.json", (0.5, 0.5)),
                                            ("14-separate-specular.json", (0.42, 0.4)),
                                            ("22-three-objects-one-light.json", (0.62, 0.4))])
def test_a_click_shows_the_equation_with_probes_numbers(page, tmp_path, name, fraction) -> None:
    path = REPO / "presets" / "lessons" / name
    open_page(page, write_page(presets.load(path), tmp_path))
    box = page.locator("#view").bounding_box()
    size = page.evaluate("[document.getElementById('view').width, document.getElementById('view').height]")
    pixel = (int(size[0] * fraction[0]), int(size[1] * fraction[1]))
    page.mouse.click(box["x"] + pixel[0] + 0.5, box["y"] + pixel[1] + 0.5)
    probe = page.evaluate("window.lab.probe")
    assert probe["x"] == pixel[0] and probe["y"] == pixel[1]
    read = probe["read"]
    expected = probe_json(path, tuple(size), pixel)
    close = {"abs": 2e-4, "rel": 2e-4}
    assert read["V"] == pytest.approx(expected["V"], **close)
    assert read["n"] == pytest.approx(expected["n"], **close)
    assert read["face"] == expected["face"]
    terms = {(term["term"], term["light"]): term["value"] for term in expected["terms"]}
    assert read["emission"] == pytest.approx(terms["emission", None], **close)
    assert read["global_ambient"] == pytest.approx(terms["global_ambient", None], **close)
    assert [light["i"] for light in read["lights"]] == [light["i"] for light in expected["lights"]]
    for mine, theirs in zip(read["lights"], expected["lights"], strict=True):
        i = theirs["i"]
        assert mine["att"] == pytest.approx(theirs["att_i"], **close)
        assert mine["spot"] == pytest.approx(theirs["spot_i"], **close)
        assert mine["n_dot_vp"] == pytest.approx(theirs["n⊙VP_pli"], **close)
        assert mine["specular_factor"] == pytest.approx(theirs["f_i"] * theirs["(n⊙ĥ_i)^s_rm"], **close)
        for term in ("ambient", "diffuse", "specular"):
            assert mine[term] == pytest.approx(terms[term, i], **close), (term, i)
    assert read["c"] == pytest.approx(expected["c"][:3], **close)
    assert read["shown"] == pytest.approx(expected["shown"], abs=TOLERANCE / 255 + 1e-9)
    text = page.locator("#probe-body").inner_text()
    assert "att_" in text and "n⊙VP_pl" in text and "c\t" in text.replace("  ", "\t")


def test_the_page_makes_no_request_and_every_lesson_fits_in_3_mb(page, tmp_path) -> None:
    sizes = {}
    for path in LESSONS:
        scene = presets.load(path)
        for language in ("en", "ko"):
            set_language(language)
            try:
                sizes[path.name, language] = len(web_page.page_html(scene, FIGURE_SIZE).encode("utf-8"))
            finally:
                set_language("en")
    assert max(sizes.values()) <= web_page.MAX_PAGE_BYTES, max(sizes.items(), key=lambda item: item[1])
    path = write_page(presets.load(LESSONS[-1]), tmp_path)
    open_page(page, path)
    box = page.locator("#view").bounding_box()
    page.mouse.click(box["x"] + box["width"] * 0.62, box["y"] + box["height"] * 0.4)
    page.mouse.wheel(0, -200)
    page.keyboard.press("Shift+Digit5")
    with page.expect_download():
        page.get_by_text("Download preset").click()
    page.evaluate("window.lab.draw()")
    assert page.requests == [path.as_uri()], "the page asked for nothing but itself"


def test_a_downloaded_preset_opens_in_the_app_and_on_the_page(page, tmp_path) -> None:
    path = REPO / "presets" / "lessons" / "16-coloured-lights.json"
    scene = presets.load(path)
    open_page(page, write_page(scene, tmp_path, name="16-coloured-lights"))
    box = lil_number(page, "P_pl0.x").first
    box.fill("0.5")
    box.press("Enter")
    page.keyboard.press("Digit5")
    with page.expect_download() as download_info:
        page.get_by_text("Download preset").click()
    download = download_info.value
    assert download.suggested_filename == "16-coloured-lights-edited.json"
    saved = tmp_path / download.suggested_filename
    download.save_as(saved)
    opened = presets.load(saved)  # the desktop app opens it
    assert opened.terms.specular is False
    assert opened.lights[0].position[0] == 0.5
    edited_page = page.evaluate("window.lab.preset")
    assert presets.loads(json.dumps(edited_page)) == opened

    page.get_by_text("Reset to the lesson").click()
    assert page.evaluate("window.lab.preset.terms.specular") is True
    page.locator("#open-file").set_input_files(str(saved))
    wait_until(page, "window.lab.preset.terms.specular === false")
    assert "Opened" in page.locator("#status").inner_text()

    other = tmp_path / "other.json"  # another lesson: other objects than the page draws
    other.write_text((REPO / "presets" / "lessons" / "22-three-objects-one-light.json").read_text())
    before = page.evaluate("JSON.stringify(window.lab.preset)")
    page.locator("#open-file").set_input_files(str(other))
    wait_until(page, "document.getElementById('status').textContent.includes('other.json')")
    assert "other objects" in page.locator("#status").inner_text()
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "lighting-lab-preset", "version": 1, "material": ')
    page.locator("#open-file").set_input_files(str(broken))
    wait_until(page, "document.getElementById('status').textContent.includes('broken.json')")
    assert "Not opened" in page.locator("#status").inner_text()
    assert page.evaluate("JSON.stringify(window.lab.preset)") == before, "the scene is unchanged"


def test_html_pack_writes_every_lesson_and_an_index_in_korean(page, tmp_path) -> None:
    out = tmp_path / "pack"
    result = subprocess.run([sys.executable, "-m", "app", "export", str(REPO / "presets" / "lessons"),
                             "--html-pack", str(out), "--size", "320x240", "--lang", "ko"], capture_output=True,
                            text=True, cwd=REPO, timeout=600)
    assert result.returncode == 0, result.stderr
    pages = sorted(p.name for p in out.glob("*.html"))
    assert pages == sorted([*(p.with_suffix(".html").name for p in LESSONS), "index.html"])
    page.goto((out / "index.html").as_uri())
    cards = page.locator("a.card")
    assert cards.count() == len(LESSONS)
    assert page.locator("a.card img").first.evaluate("image => image.naturalWidth") == 240
    assert page.evaluate("document.documentElement.lang") == "ko"
    cards.first.click()
    wait_until(page, "window.lab && (window.lab.ready || window.lab.error)")
    assert page.evaluate("window.lab.error") is None
    assert page.locator("#lesson-title").inner_text().startswith("1 ·")
    set_language("ko")
    try:
        reset, notes = _("Reset to the lesson"), lesson_text(presets.load(LESSONS[0]).notes)
    finally:
        set_language("en")
    assert reset != "Reset to the lesson" and reset in page.locator("#panel").inner_text()
    assert page.locator("#lesson-notes").inner_text() == notes != presets.load(LESSONS[0]).notes


def test_a_browser_without_webgl2_gets_one_line_that_says_what_to_do(playwright, tmp_path) -> None:
    path = write_page(presets.load(LESSONS[0]), tmp_path)
    instance = playwright.chromium.launch(executable_path=str(CHROMIUM), args=[*CHROMIUM_ARGS, "--disable-3d-apis"])
    try:
        page = instance.new_page()
        page.goto(path.as_uri())
        wait_until(page, "window.lab && window.lab.error")
        status = page.locator("#status").inner_text()
        assert "WebGL2" in status and len(status.splitlines()) == 1
    finally:
        instance.close()


def test_export_html_refuses_a_missing_folder_and_a_name_without_html(tmp_path) -> None:
    lesson = str(LESSONS[0])
    for target, needle in ((tmp_path / "no" / "page.html", "does not exist"), (tmp_path / "page.txt", ".html")):
        result = subprocess.run([sys.executable, "-m", "app", "export", lesson, "--html", str(target)],
                                capture_output=True, text=True, cwd=REPO, timeout=120)
        assert result.returncode == 2 and needle in result.stderr and len(result.stderr.strip().splitlines()) == 1
        assert not target.exists()


def _column_major(matrix: np.ndarray) -> list[float]:
    return [float(v) for v in matrix.T.reshape(16)]


def projections_and_object_states() -> dict[str, Scene]:
    """Lesson 22's three objects under every projection but its own glOrtho, and with each object state the page
    draws from its data: GL_LIGHTING off, culling and winding, ColorMaterial with a checker, GL_RESCALE_NORMAL."""
    from app.core.camera import look_at, perspective
    from app.core.model import ColorMaterial, Faces, VertexColor

    base = presets.load(REPO / "presets" / "lessons" / "22-three-objects-one-light.json")
    frustum = base.copy()
    camera = frustum.camera
    camera.projection, camera.viewport = "frustum", None
    camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far = -0.6, 0.5, -0.4, 0.45, 1.0, 20.0
    camera.eye, camera.target = [0.5, 1.0, 4.0], [0.0, 0.0, 0.0]
    matrix = base.copy()
    camera = matrix.camera
    camera.projection, camera.viewport = "matrix", None
    camera.projection_matrix = _column_major(perspective(40.0, 4 / 3, 1.0, 20.0))
    camera.view_matrix = _column_major(look_at(np.array([1.0, 2.0, 6.0]), np.zeros(3), np.array([0.0, 1.0, 0.0])))
    states = base.copy()
    torus, cone, sphere = states.objects
    torus.lighting = False
    torus.vertex_color = VertexColor("gradient", [1.0, 0.2, 0.1, 1.0], [0.1, 0.3, 1.0, 1.0])
    cone.faces = Faces("cw", "back")
    sphere.color_material = ColorMaterial(True, "front", "diffuse")
    sphere.vertex_color = VertexColor("checker", [1.0, 0.1, 0.1, 1.0], [0.1, 0.2, 1.0, 1.0])
    sphere.transform.normals, sphere.transform.scale = "rescale_normal", [1.3, 1.3, 1.3]
    states.light_model.two_side = True
    return {"frustum": frustum, "matrix": matrix, "states": states}


@pytest.mark.parametrize("name", ["frustum", "matrix", "states"])
def test_every_projection_and_object_state_draws_what_render_draws(page, renderer, tmp_path, name) -> None:
    scene = projections_and_object_states()[name]
    open_page(page, write_page(scene, tmp_path), figure=True)
    for shading in SHADINGS:
        page.evaluate(f"window.lab.preset.view.shading = {json.dumps(shading)}")
        shown = canvas_pixels(page)
        assert_same_picture(shown, rendered(renderer, scene, FIGURE_SIZE, shading), f"{name}, {shading}")
    background = np.rint(np.asarray(scene.view.background) * 255)
    assert (np.abs(shown.astype(int) - background).max(axis=2) > 10).mean() > 0.05, "the objects are in sight"


def test_a_page_over_3_mb_is_refused_and_nothing_is_written(tmp_path) -> None:
    scene = presets.load(REPO / "presets" / "opengl-defaults.json")
    scene.objects[0].shape.kind, scene.objects[0].shape.tessellation = "teapot", 64
    for offset in (-1.5, 1.5, 3.0):  # four teapots: their meshes differ by nothing but the transform, so share one
        item = copy.deepcopy(scene.objects[0])
        item.shape.tessellation = 63 + int(offset * 2)  # … unless their tessellations differ
        scene.objects.append(item)
    path = tmp_path / "big.html"
    with pytest.raises(web_page.WebPageError, match="MB"):
        web_page.write_page(scene, path, FIGURE_SIZE)
    assert not path.exists()


@pytest.mark.parametrize("name", ["09-spot-per-vertex-coarse.json", "13-two-sided.json", "14-separate-specular.json",
                                  "18-glcolor-with-lighting.json", "22-three-objects-one-light.json"])
def test_the_pages_specialised_variants_draw_what_its_uniform_driven_programs_draw(page, tmp_path, name) -> None:
    """The page draws with variants (the switches as #define constants, as the app's programs.Variant) and falls
    back to nothing else; the uniform-driven programs, which its probe uses, must give the same picture."""
    open_page(page, write_page(presets.load(REPO / "presets" / "lessons" / name), tmp_path), figure=True)
    for shading in SHADINGS:
        page.evaluate(f"window.lab.preset.view.shading = {json.dumps(shading)}")
        page.keyboard.press("Digit2")  # a switch off too: a variant of its own
        page.evaluate("window.lab.specialised = true")
        specialised = canvas_pixels(page)
        page.evaluate("window.lab.specialised = false")
        uniform = canvas_pixels(page)
        assert int(np.abs(specialised.astype(int) - uniform.astype(int)).max()) <= 1, f"{name}, {shading}"
    page.evaluate("window.lab.specialised = true")
