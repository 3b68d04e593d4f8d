"""Makes the README's "Presenting" pictures from the real app: `python -m tests.presenting_screenshots`.

It runs the layout scenario of tests/app_driver.py (every resolution, scale and theme, the same setups the
layout test checks) with its screenshots on, under its own Xvfb when there is no display, and copies the
ones the README shows into presets/pictures/presenting/, and the touch_controls scenario's picture of View > Touch
controls.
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
PICTURES = REPO / "presets" / "pictures" / "presenting"
SCREEN = "-screen 0 1920x1080x24 -nolisten tcp"
# README name -> the layout scenario's screenshot (layout-WxH-SCALEx-VIEW-THEME.png)
CHOSEN = {
    "1280x720-2x-dark.png": "layout-1280x720-2x-Lighting-dark.png",
    "1600x900-1.5x-contrast.png": "layout-1600x900-1.5x-Lighting-contrast.png",
    "1920x1080-1x-contrast-plots.png": "layout-1920x1080-1x-Plots-contrast.png",
    "1280x720-2x-contrast-probe.png": "layout-1280x720-2x-Probe-contrast.png",
}
TOUCH_CHOSEN = {"touch-controls.png": "app-touch-controls.png"}  # the touch_controls scenario's, View > Touch controls


def copy_pictures(scenario: str, chosen: dict[str, str], pictures: Path, **env_extra: str) -> int:
    """Run `scenario` of tests/app_driver.py in the real app (under its own Xvfb when there is no display) and
    copy its screenshots `chosen` (README name -> the scenario's file) into `pictures`; 1 if it failed."""
    with tempfile.TemporaryDirectory(prefix=f"lighting-lab-{scenario}-") as scratch:
        home, out = Path(scratch) / "home", Path(scratch) / "out"
        out.mkdir()
        env = dict(os.environ, LIGHTING_LAB_HOME=str(home), HOME=str(out), LIGHTING_LAB_NATIVE_DIALOGS="0",
                   **env_extra)
        command = [sys.executable, "-m", "tests.app_driver", scenario, str(home), str(out)]
        if not env.get("DISPLAY"):
            command = ["xvfb-run", "-a", "-s", SCREEN, *command]
        subprocess.run(command, cwd=REPO, env=env, check=False, capture_output=True)
        report = out / "result.json"
        failures = json.loads(report.read_text())["failures"] if report.exists() else ["the app did not finish"]
        if failures:
            print(f"the {scenario} scenario failed, no pictures copied:\n" + "\n".join(failures), file=sys.stderr)
            return 1
        pictures.mkdir(parents=True, exist_ok=True)
        for name, shot in chosen.items():  # a UI has few colours: a palette keeps each picture small
            with Image.open(out / shot) as image:
                image.convert("RGB").quantize(256).save(pictures / name, optimize=True)
            print(pictures / name)
    return 0


def main() -> int:
    return (copy_pictures("layout", CHOSEN, PICTURES, LIGHTING_LAB_LAYOUT_SHOTS="1")
            | copy_pictures("touch_controls", TOUCH_CHOSEN, PICTURES))


if __name__ == "__main__":
    raise SystemExit(main())
