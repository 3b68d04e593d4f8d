"""Makes the README's Korean pictures ("Languages") from the real app: `python -m tests.korean_screenshots`.

It runs the korean scenario of tests/app_driver.py (View > Language > 한국어 live, then the panel, the Picture
view in textbook Phong mode, the Decomposition view, the Probe view with a pinned point and the Code view, at
1600×900), under its own Xvfb when there is no display, and copies its screenshots into presets/pictures/korean/.
"""

from __future__ import annotations

from tests.presenting_screenshots import REPO, copy_pictures

PICTURES = REPO / "presets" / "pictures" / "korean"
# README name -> the korean scenario's screenshot
CHOSEN = {
    "app-ko-1600x900.png": "korean-1600x900.png",
    "app-ko-phong.png": "korean-phong.png",
    "app-ko-decomposition.png": "korean-decomposition.png",
    "app-ko-probe.png": "korean-probe.png",
    "app-ko-code.png": "korean-code.png",
}


def main() -> int:
    return copy_pictures("korean", CHOSEN, PICTURES)


if __name__ == "__main__":
    raise SystemExit(main())
