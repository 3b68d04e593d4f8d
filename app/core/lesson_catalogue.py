"""The lessons catalogue's source: every shipped preset's name and notes, the English msgids of the gettext
domain "lessons" (app.core.i18n.lesson_text), and the template app/locale/lessons.pot made from them.

Pure core: must not import moderngl, glfw or imgui_bundle. Writing or checking the template needs Babel
(the test extras); reading the presets does not.

    python -m app.core.lesson_catalogue          # rewrite app/locale/lessons.pot if the presets changed
    python -m app.core.lesson_catalogue --check  # exit 1 if lessons.pot is not what the presets hold now

Then bring a language up to date and compile it (GNU gettext):

    msgmerge --update --no-fuzzy-matching app/locale/ko/LC_MESSAGES/lessons.po app/locale/lessons.pot
    msgfmt --check -o app/locale/ko/LC_MESSAGES/lessons.mo app/locale/ko/LC_MESSAGES/lessons.po
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple, cast

from app.core import presets
from app.core.i18n import LESSONS_DOMAIN, LOCALE_DIR
from app.core.resources import presets_dir

if TYPE_CHECKING:
    from babel.messages.catalog import Catalog

TEXT_FIELDS = ("name", "notes")  # the preset format's text shown to the user (presets/preset.schema.json)
OBJECT_TEXT_FIELDS = ("name",)  # an object's text shown to the user (the object list)
# Text that names a file and a material in it, as the files write them: never translated
FILE_FIELDS = ("path", "part")
POT_PATH = LOCALE_DIR / f"{LESSONS_DOMAIN}.pot"
PROJECT = "Lighting Lab"
HEADER = """\
# The names and notes of Lighting Lab's shipped presets and the texts of its challenge sets (gettext domain
# "lessons"), keyed by their English text.
# Made by `python -m app.core.lesson_catalogue` from presets/**/*.json; do not edit by hand."""


class Entry(NamedTuple):
    text: str  # the English text, the msgid
    where: str  # the preset file, relative to the presets folder's parent: "presets/lessons/01-emission-alone.json"
    field: str  # "name" or "notes"


def shipped_entries(folder: Path | None = None) -> Iterator[Entry]:
    """Each non-empty name and notes of the presets under `folder` (default: the shipped presets), file by file
    in sorted order, read through the preset loader (so a preset the app would refuse fails here too)."""
    root = presets_dir() if folder is None else folder
    for path in presets.preset_files(root):
        scene = presets.load(path)
        where = path.relative_to(root.parent).as_posix()
        for field in TEXT_FIELDS:
            text: str = getattr(scene, field)
            if text:
                yield Entry(text, where, field)
        for index, item in enumerate(scene.objects):
            for field in OBJECT_TEXT_FIELDS:
                text = getattr(item, field)
                if text:
                    yield Entry(text, where, f"objects[{index}].{field}")


def challenge_entries(folder: Path | None = None) -> Iterator[Entry]:
    """Each text a student reads of the challenge sets in `folder`'s challenges folder (default: the shipped
    ones): title, description, and each level's title and question, read through the set loader."""
    from app.core import challenges

    root = presets_dir() if folder is None else folder
    for path in sorted((root / presets.CHALLENGES_FOLDER).glob("*.json")):
        if path.name.endswith(".schema.json"):
            continue
        challenge_set = challenges.load_set(path)
        where = path.relative_to(root.parent).as_posix()
        yield Entry(challenge_set.title, where, "title")
        yield Entry(challenge_set.description, where, "description")
        for number, level in enumerate(challenge_set.levels):
            yield Entry(level.title, where, f"levels[{number}].title")
            yield Entry(level.question, where, f"levels[{number}].question")


def shipped_texts(folder: Path | None = None) -> Iterator[tuple[str, str]]:
    """(text, where) for each shipped preset's name and notes; see shipped_entries."""
    for entry in shipped_entries(folder):
        yield entry.text, entry.where


def template(folder: Path | None = None) -> Catalog:
    """The lessons.pot catalogue: one message per distinct text, with a `#:` reference to each preset that
    carries it and a `#.` comment naming the field."""
    from babel.messages.catalog import Catalog

    catalog = Catalog(project=PROJECT, domain=LESSONS_DOMAIN, header_comment=HEADER, charset="utf-8", fuzzy=False)
    for entry in [*shipped_entries(folder), *challenge_entries(folder)]:
        # The file alone, no line number: moving a key within a preset is not a change of the catalogue.
        location = cast("tuple[str, int]", (entry.where, None))  # Babel's types say int; its code takes None
        message = catalog.get(entry.text)
        if message is None:
            catalog.add(entry.text, locations=[location], auto_comments=[entry.field])
        else:
            message.locations.append(location)
            if entry.field not in message.auto_comments:
                message.auto_comments.append(entry.field)
    return catalog


def messages(catalog: Catalog) -> list[tuple[str, tuple[str, ...], tuple[str, ...]]]:
    """What a template says, for comparing two of them: (msgid, references, comments) in catalogue order,
    without the header (its dates change at every write)."""
    return [(str(m.id), tuple(f for f, _ in m.locations), tuple(m.auto_comments)) for m in catalog if m.id]


def read(path: Path) -> Catalog:
    from babel.messages.pofile import read_po

    with path.open("rb") as file:
        return read_po(file, charset="utf-8")


def write(catalog: Catalog, path: Path) -> None:
    from babel.messages.pofile import write_po

    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as file:
        write_po(file, catalog, width=100, include_lineno=False)


def is_current(path: Path = POT_PATH, folder: Path | None = None) -> bool:
    """True if the template at `path` lists exactly the texts the presets hold now."""
    return path.is_file() and messages(read(path)) == messages(template(folder))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m app.core.lesson_catalogue",
                                     description="Write app/locale/lessons.pot from the shipped presets.")
    parser.add_argument("--check", action="store_true", help="only check that lessons.pot is up to date")
    parser.add_argument("--output", type=Path, default=POT_PATH, help="the template to write or check")
    args = parser.parse_args(argv)
    if is_current(args.output):
        print(f"{args.output}: up to date")
        return 0
    if args.check:
        print(f"{args.output}: out of date; run python -m app.core.lesson_catalogue, then msgmerge each language")
        return 1
    write(template(), args.output)
    print(f"{args.output}: written, {len(messages(template()))} messages")
    return 0


if __name__ == "__main__":
    sys.exit(main())
