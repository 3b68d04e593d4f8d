"""Makes the README's pictures of the web page: `python -m tests.web_screenshots`.

It exports two lessons as pages (in English, and in Korean with --lang ko's words), opens each in Debian's
chromium headless (SwiftShader WebGL2) at 1280×800, clicks the object, and writes the screenshot, reduced to 256
colours (dithered), into presets/pictures/web/.
"""

from __future__ import annotations

import io
import sys
import tempfile
from pathlib import Path

from PIL import Image

from app.core import presets, web_page
from app.core.i18n import set_language
from tests.test_web_page import CHROMIUM, CHROMIUM_ARGS

REPO = Path(__file__).resolve().parent.parent
PICTURES = REPO / "presets" / "pictures" / "web"
# README name -> (lesson, language, where to click as a fraction of the 3D view)
CHOSEN = {
    "page.png": ("16-coloured-lights.json", "en", (0.5, 0.42)),
    "page-ko.png": ("10-spot-per-fragment.json", "ko", (0.5, 0.5)),
}


def main() -> int:
    from playwright.sync_api import sync_playwright

    PICTURES.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        for name, (lesson, language, (fx, fy)) in CHOSEN.items():
            set_language(language)
            try:
                path = Path(folder) / f"{Path(lesson).stem}.html"
                web_page.write_page(presets.load(REPO / "presets" / "lessons" / lesson), path, (800, 600), lesson)
            finally:
                set_language("en")
            page = browser.new_page(viewport={"width": 1280, "height": 800}, device_scale_factor=1)
            page.goto(path.as_uri())
            assert page.evaluate("window.lab.ready"), page.evaluate("window.lab.error")  # ready by its load event
            box = page.locator("#view").bounding_box()
            page.mouse.click(box["x"] + box["width"] * fx, box["y"] + box["height"] * fy)
            page.wait_for_timeout(300)
            shot = Image.open(io.BytesIO(page.screenshot())).convert("RGB")
            palette = shot.quantize(256)  # then dithered with it: a smooth shading shows no bands
            shot.quantize(palette=palette, dither=Image.Dither.FLOYDSTEINBERG).save(PICTURES / name, optimize=True)
            page.close()
            print(f"wrote {PICTURES / name}")
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
