"""Makes the README's pictures of the Challenges: `python -m tests.challenge_screenshots`.

It runs the challenges scenario of tests/app_driver.py in the real app (under its own Xvfb when there is no
display) and copies the screenshots the README shows into presets/pictures/challenges/, then writes a worksheet
(`lighting-lab challenge match --level 2 --seed 42 --sheet …`) and rasterises its first page with poppler's
pdftoppm into the same folder.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

from tests.presenting_screenshots import copy_pictures

REPO = Path(__file__).resolve().parent.parent
PICTURES = REPO / "presets" / "pictures" / "challenges"
CHOSEN = {  # README name -> the scenario's screenshot
    "which-term-hint.png": "app-challenges-hint.png",
    "match.png": "app-challenges-match.png",
    "predict.png": "app-challenges-predict.png",
    "gl-or-not.png": "app-challenges-gl-or-not.png",
}
SHEET = ("match", "2", "42")  # set, level, seed of the README's sheet page


def sheet_page() -> int:
    with tempfile.TemporaryDirectory() as folder:
        pdf, key = Path(folder) / "sheet.pdf", Path(folder) / "key.json"
        set_id, level, seed = SHEET
        subprocess.run([sys.executable, "-m", "app", "challenge", set_id, "--level", level, "--seed", seed,
                        "--sheet", str(pdf), "--key", str(key)], cwd=REPO, check=True)
        subprocess.run(["pdftoppm", "-r", "60", "-png", "-f", "1", "-l", "1", str(pdf), str(Path(folder) / "page")],
                       check=True)
        page = next(Path(folder).glob("page*.png"))
        with Image.open(page) as image:
            image.convert("RGB").quantize(256).save(PICTURES / "sheet-page-1.png", optimize=True)
    print(PICTURES / "sheet-page-1.png")
    return 0


def main() -> int:
    return copy_pictures("challenges", CHOSEN, PICTURES) | sheet_page()


if __name__ == "__main__":
    raise SystemExit(main())
