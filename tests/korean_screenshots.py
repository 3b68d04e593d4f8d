"""Makes the README's Korean pictures ("Languages") from the real app: `python -m tests.korean_screenshots`.

It runs the korean scenario of tests/app_driver.py (View > Language > 한국어 live, then the panel, the Picture
view in textbook Phong mode, the Decomposition view, the Probe view with a pinned point and the Code view, at
1600×900), under its own Xvfb when there is no display, and copies its screenshots into presets/pictures/korean/.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image

REPO = Path(__file__).resolve().parent.parent
PICTURES = REPO / "presets" / "pictures" / "korean"
SCREEN = "-screen 0 1920x1080x24 -nolisten tcp"
# README name -> the korean scenario's screenshot
CHOSEN = {
    "app-ko-1600x900.png": "korean-1600x900.png",
    "app-ko-phong.png": "korean-phong.png",
    "app-ko-decomposition.png": "korean-decomposition.png",
    "app-ko-probe.png": "korean-probe.png",
    "app-ko-code.png": "korean-code.png",
}


def main() -> int:
    with tempfile.TemporaryDirectory(prefix="lighting-lab-korean-") as scratch:
        home, out = Path(scratch) / "home", Path(scratch) / "out"
        out.mkdir()
        env = dict(os.environ, LIGHTING_LAB_HOME=str(home), HOME=str(out), LIGHTING_LAB_NATIVE_DIALOGS="0")
        command = [sys.executable, "-m", "tests.app_driver", "korean", str(home), str(out)]
        if not env.get("DISPLAY"):
            command = ["xvfb-run", "-a", "-s", SCREEN, *command]
        subprocess.run(command, cwd=REPO, env=env, check=False, capture_output=True)
        report = out / "result.json"
        failures = json.loads(report.read_text())["failures"] if report.exists() else ["the app did not finish"]
        if failures:
            print("the korean scenario failed, no pictures copied:\n" + "\n".join(failures), file=sys.stderr)
            return 1
        PICTURES.mkdir(parents=True, exist_ok=True)
        for name, shot in CHOSEN.items():  # a UI has few colours: a palette keeps each picture small
            with Image.open(out / shot) as image:
                image.convert("RGB").quantize(256).save(PICTURES / name, optimize=True)
            print(PICTURES / name)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
