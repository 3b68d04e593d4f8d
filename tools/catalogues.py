"""The app's gettext catalogues (domain "lighting_lab"): extract the messages into app/locale/lighting_lab.pot,
merge them into each language's .po, and compile the .mo files the app reads.

    python -m tools.catalogues extract   # the .pot from app/**.py (babel.cfg), then each .po updated from it
    python -m tools.catalogues compile   # every app/locale/*/LC_MESSAGES/lighting_lab.po → .mo

tests/test_i18n.py fails when the committed .pot, .po or .mo is not what these would make now.
"""

from __future__ import annotations

import io
import sys
from pathlib import Path

from babel.messages import Catalog
from babel.messages.extract import extract_from_dir
from babel.messages.mofile import write_mo
from babel.messages.pofile import read_po, write_po

REPO = Path(__file__).resolve().parent.parent
LOCALE = REPO / "app" / "locale"
DOMAIN = "lighting_lab"
POT = LOCALE / f"{DOMAIN}.pot"
KEYWORDS = {"_": None, "N_": None, "tr_id": (1,), "ngettext": (1, 2)}
COMMENT_TAGS = ("Translators:",)


def extracted() -> Catalog:
    """The messages app/**.py marks now (babel.cfg's method map), each with the files it is in."""
    catalog = Catalog(project="Lighting Lab", domain=DOMAIN, charset="utf-8", fuzzy=False)
    method_map = [("app/**.py", "python")]
    for filename, lineno, message, comments, context in extract_from_dir(
            str(REPO), method_map, keywords=KEYWORDS, comment_tags=COMMENT_TAGS, strip_comment_tags=True):
        if filename.startswith("app/"):
            catalog.add(message, None, [(filename, lineno)], auto_comments=comments, context=context)
    for entry in catalog:
        # The app formats with str.format ("{name}"), never with %: Babel's guess of python-format from a
        # "% o" in "{percent:.1f}% of …" would make msgfmt --check refuse a translation that moves the %.
        if "%d" not in str(entry.id):
            entry.flags.discard("python-format")
    return catalog


def pot_bytes(catalog: Catalog) -> bytes:
    """The .pot as written: files but no line numbers (a moved line is no change), no creation date."""
    catalog.creation_date = catalog.revision_date = None  # type: ignore[assignment]
    buffer = io.BytesIO()
    write_po(buffer, catalog, width=100, include_lineno=False, omit_header=False, sort_output=True)
    return b"".join(line for line in buffer.getvalue().splitlines(keepends=True)
                    if not line.startswith((b'"POT-Creation-Date', b'"PO-Revision-Date')))


def extract() -> None:
    template = extracted()
    POT.write_bytes(pot_bytes(template))
    for po in sorted(LOCALE.glob(f"*/LC_MESSAGES/{DOMAIN}.po")):
        with po.open("rb") as file:
            catalog = read_po(file, locale=po.parent.parent.name)
        catalog.update(read_template(), no_fuzzy_matching=True)
        for entry in catalog:
            if "%d" not in str(entry.id):
                entry.flags.discard("python-format")
        buffer = io.BytesIO()
        write_po(buffer, catalog, width=100, include_lineno=False, sort_output=True, ignore_obsolete=True)
        po.write_bytes(buffer.getvalue())
        print(f"{po.relative_to(REPO)}: {sum(1 for m in catalog if m.id and not m.string)} untranslated")


def read_template() -> Catalog:
    with POT.open("rb") as file:
        return read_po(file)


def mo_bytes(po: Path) -> bytes:
    with po.open("rb") as file:
        catalog = read_po(file, locale=po.parent.parent.name)
    buffer = io.BytesIO()
    write_mo(buffer, catalog, use_fuzzy=False)
    return buffer.getvalue()


def compile_all() -> None:
    for po in sorted(LOCALE.glob(f"*/LC_MESSAGES/{DOMAIN}.po")):  # the lessons domain has its own tool
        po.with_suffix(".mo").write_bytes(mo_bytes(po))
        print(po.with_suffix(".mo").relative_to(REPO))


if __name__ == "__main__":
    {"extract": extract, "compile": compile_all}[sys.argv[1]]()
