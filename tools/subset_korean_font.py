"""Make app/fonts/lighting-lab-hangul.ttf, the Korean font the UI merges into its own (app/ui/window.py):
NanumGothic (SIL Open Font License 1.1, app/fonts/OFL.txt) cut down with fontTools to the characters of every
Korean catalogue (app/locale/ko/LC_MESSAGES/*.po: the app's strings and the lessons) plus all 2,350 Hangul
syllables of KS X 1001, so a teacher's own Korean preset notes show too, not only the shipped text.

    apt-get install fonts-nanum   # Debian/Ubuntu: /usr/share/fonts/truetype/nanum/NanumGothic.ttf
    python -m tools.subset_korean_font [PATH/TO/NanumGothic.ttf]

The subset is a modified version under the OFL, so it may not carry the Reserved Font Names (Nanum,
NanumGothic…): it is renamed "Lighting Lab Hangul", keeping NAVER's copyright record.

Run it again after a catalogue gains a character outside that set (tests/test_i18n.py says which).
"""

from __future__ import annotations

import sys
from pathlib import Path

from fontTools import subset
from fontTools.ttLib import TTFont

REPO = Path(__file__).resolve().parent.parent
SOURCE = Path("/usr/share/fonts/truetype/nanum/NanumGothic.ttf")
TARGET = REPO / "app" / "fonts" / "lighting-lab-hangul.ttf"
FAMILY = "Lighting Lab Hangul"
CATALOGUES = REPO / "app" / "locale" / "ko" / "LC_MESSAGES"


def ks_x_1001_hangul() -> set[str]:
    """The 2,350 precomposed syllables of KS X 1001 (EUC-KR rows 0xB0–0xC8, cells 0xA1–0xFE)."""
    return {bytes([row, cell]).decode("euc-kr") for row in range(0xB0, 0xC9) for cell in range(0xA1, 0xFF)}


def catalogue_text() -> str:
    """Every msgstr of the Korean catalogues (read as text: the characters are all that matter here)."""
    return "".join(path.read_text("utf-8") for path in sorted(CATALOGUES.glob("*.po")))


def wanted(font: TTFont) -> set[str]:
    """The characters to keep: those of the catalogues and KS X 1001's Hangul that NanumGothic has, except
    ASCII, which the UI's own font draws (the merged font only fills in what the first one lacks)."""
    cmap = font.getBestCmap()
    chars = set(catalogue_text()) | ks_x_1001_hangul() | set("·…–—‖⊙→≠≤≥∞×²⁰")
    return {c for c in chars if ord(c) > 0x7E and ord(c) in cmap}


def rename(font: TTFont) -> None:
    """Family, full, PostScript and unique names to FAMILY (OFL §3: no Reserved Font Name on a modified
    version); the copyright, licence and trademark records stay as NAVER wrote them."""
    names = {1: FAMILY, 3: f"{FAMILY} Regular (subset of NanumGothic)", 4: FAMILY, 6: FAMILY.replace(" ", ""),
             16: FAMILY, 17: "Regular"}
    table = font["name"]
    for record in list(table.names):
        if record.nameID in names:
            table.removeNames(nameID=record.nameID)
    for name_id, text in names.items():
        table.setName(text, name_id, 3, 1, 0x409)
        table.setName(text, name_id, 1, 0, 0)


def main(source: Path = SOURCE) -> None:
    font = TTFont(source, recalcTimestamp=False)  # the same input gives the same bytes
    chars = wanted(font)
    options = subset.Options()
    options.layout_features = ["*"]
    options.name_IDs = ["*"]  # keep the copyright and licence records the OFL asks to keep
    options.hinting = False  # ImGui rasterises without hinting
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[ord(c) for c in chars])
    subsetter.subset(font)
    rename(font)
    TARGET.parent.mkdir(parents=True, exist_ok=True)
    font.save(TARGET)
    print(f"{TARGET.relative_to(REPO)}: {len(chars)} characters, {TARGET.stat().st_size / 1024:.0f} KiB")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else SOURCE)
