"""Tier 2 (pure): the lessons catalogue. lessons.pot is what the shipped presets hold now, the Korean catalogue
translates every message, keeps every symbol, GL name and number, and its .mo is the compiled .po."""

from __future__ import annotations

import gettext
import json
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest

from app import presets
from app.core import i18n, lesson_catalogue
from app.core.resources import presets_dir

pytest.importorskip("babel", reason="the catalogue tests read .po files with Babel (pip install -e '.[test]')")

KO_DIR = i18n.LOCALE_DIR / "ko" / "LC_MESSAGES"
KO_PO = KO_DIR / f"{i18n.LESSONS_DOMAIN}.po"
KO_MO = KO_DIR / f"{i18n.LESSONS_DOMAIN}.mo"

# What must reach the translation unchanged: ⊙ expressions (n⊙VP_pli), GL names (GL_SHININESS, glLight, gluLookAt,
# LIGHT0), symbols with an underscore (e_cm, a_cm, ĥ_i, P_pliV), file names (teapots.c) and numbers (0.55, 128, and
# section numbers such as 2.14.6 whole).
SYMBOL = re.compile(
    r"[A-Za-z][A-Za-z0-9]*⊙[A-Za-z0-9_ĥ]+"
    r"|GL_[A-Z0-9_]+|glu?[A-Z][A-Za-z0-9]*|LIGHT[0-9]"
    r"|[A-Za-z0-9ĥ]+(?:_[A-Za-z0-9]+)+"
    r"|[A-Za-z]+\.c(?![A-Za-z])"
    r"|[0-9]+(?:\.[0-9]+)*"
)


def symbols(text: str) -> set[str]:
    return set(SYMBOL.findall(text))


def contains_symbol(text: str, symbol: str) -> bool:
    """`symbol` stands alone in `text`: not inside a longer ASCII name or number (Korean particles may follow)."""
    return re.search(rf"(?<![A-Za-z0-9_]){re.escape(symbol)}(?![A-Za-z0-9_]|\.[0-9])", text) is not None


@pytest.fixture
def korean() -> Iterator[None]:
    i18n.set_language("ko")
    yield
    i18n.set_language(i18n.SOURCE_LANGUAGE)


def korean_catalogue() -> dict[str, tuple[str, bool]]:
    """msgid → (msgstr, fuzzy) of the Korean .po, without the header."""
    catalog = lesson_catalogue.read(KO_PO)
    return {str(m.id): (str(m.string), m.fuzzy) for m in catalog if m.id}


def test_the_extractor_finds_every_shipped_name_and_note() -> None:
    files = sorted(p for p in presets_dir().rglob("*.json") if not p.name.endswith(".schema.json")
                   and "challenges" not in p.parts)  # challenge sets: test_the_template_has_every_challenge_text
    expected = []
    for path in files:
        data = json.loads(path.read_text(encoding="utf-8"))
        where = path.relative_to(presets_dir().parent).as_posix()
        expected += [(data[field], where) for field in lesson_catalogue.TEXT_FIELDS if data.get(field)]
        expected += [(item[field], where) for item in data.get("objects", ())
                     for field in lesson_catalogue.OBJECT_TEXT_FIELDS if item.get(field)]
    found = list(lesson_catalogue.shipped_texts())
    assert found == expected
    assert len({where for _, where in found}) == len(files) >= 17 + 24  # the lessons and the classic materials


def test_the_text_fields_are_every_string_the_preset_format_has() -> None:
    """A new text field in the format (a caption, a title) must be added to TEXT_FIELDS and the catalogue."""
    schema = json.loads((presets_dir() / "preset.schema.json").read_text(encoding="utf-8"))

    def strings(node: object) -> Iterator[str]:
        if isinstance(node, dict):
            for key, value in node.get("properties", {}).items():
                if isinstance(value, dict) and value.get("type") == "string":
                    yield key
            for value in node.values():
                yield from strings(value)
        elif isinstance(node, list):
            for value in node:
                yield from strings(value)

    assert set(strings(schema)) - {"$schema"} == {*lesson_catalogue.TEXT_FIELDS, *lesson_catalogue.OBJECT_TEXT_FIELDS,
                                                  *lesson_catalogue.FILE_FIELDS}


def test_the_template_is_what_the_presets_hold_now() -> None:
    """Fails on a new or changed name or note until `python -m app.core.lesson_catalogue` has been run (then msgmerge
    each language)."""
    written = lesson_catalogue.messages(lesson_catalogue.read(lesson_catalogue.POT_PATH))
    assert written == lesson_catalogue.messages(lesson_catalogue.template()), (
        "app/locale/lessons.pot is out of date; run python -m app.core.lesson_catalogue, then msgmerge each language")
    assert lesson_catalogue.is_current()
    object_fields = {f"objects[{index}].{field}" for index in range(64)
                     for field in lesson_catalogue.OBJECT_TEXT_FIELDS}
    challenge_fields = {"title", "description", *(f"levels[{index}].{field}" for index in range(20)
                                                  for field in ("title", "question"))}
    for msgid, references, comments in written:
        assert references and set(comments) <= {*lesson_catalogue.TEXT_FIELDS, *object_fields, *challenge_fields}, \
            msgid


def test_the_korean_catalogue_translates_every_message_and_only_those() -> None:
    template = {msgid for msgid, _, _ in lesson_catalogue.messages(lesson_catalogue.read(lesson_catalogue.POT_PATH))}
    korean = korean_catalogue()
    assert set(korean) == template, "lessons.po is not merged with lessons.pot (msgmerge --update)"
    for msgid, (msgstr, fuzzy) in korean.items():
        assert msgstr.strip(), f"untranslated: {msgid[:60]!r}"
        assert not fuzzy, f"fuzzy: {msgid[:60]!r}"
        assert msgstr != msgid, f"left in English: {msgid[:60]!r}"
        assert re.search("[가-힣]", msgstr), f"no Korean in the translation of {msgid[:60]!r}"


def test_each_translation_keeps_every_symbol_gl_name_and_number() -> None:
    for msgid, (msgstr, _) in korean_catalogue().items():
        missing = sorted(s for s in symbols(msgid) if not contains_symbol(msgstr, s))
        assert not missing, f"{msgid[:60]!r}: the translation lacks {missing}"


def test_the_symbol_check_sees_what_it_should() -> None:
    text = "the cosine n⊙VP_pli, s_cm*s_cli = (0.8, 0.8, 0.8), GL_SHININESS via glLightfv, LIGHT0 of teapots.c"
    assert symbols("§2.14.6 and GL 1.x/2.1") == {"2.14.6", "1", "2.1"}
    assert symbols(text) == {"n⊙VP_pli", "s_cm", "s_cli", "0.8", "GL_SHININESS", "glLightfv", "LIGHT0", "teapots.c"}
    assert contains_symbol("코사인 n⊙VP_pli와", "n⊙VP_pli") and not contains_symbol("0.25", "0.2")
    assert not contains_symbol("s_cm_x", "s_cm")


def msgfmt() -> str:
    found = shutil.which("msgfmt")
    if found is None:
        pytest.skip("msgfmt (GNU gettext) is not installed")
    return found


def test_msgfmt_check_is_clean() -> None:
    result = subprocess.run([msgfmt(), "--check", "--statistics", "-o", "/dev/null", str(KO_PO)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert "fuzzy" not in result.stderr and "untranslated" not in result.stderr, result.stderr


def parsed_mo(path: Path) -> dict[str, str]:
    with path.open("rb") as file:
        catalogue: dict[str, str] = gettext.GNUTranslations(file)._catalog  # type: ignore[attr-defined]
    return {key: value for key, value in catalogue.items() if key != ""}  # the header: dates differ by compiler


def test_the_committed_mo_is_the_compiled_po(tmp_path: Path) -> None:
    compiled = tmp_path / "lessons.mo"
    if shutil.which("msgfmt"):
        subprocess.run([msgfmt(), "-o", str(compiled), str(KO_PO)], check=True, timeout=60)
    else:
        from babel.messages.mofile import write_mo

        with compiled.open("wb") as file:
            write_mo(file, lesson_catalogue.read(KO_PO))
    assert parsed_mo(KO_MO) == parsed_mo(compiled), (
        "lessons.mo is stale; run msgfmt --check -o app/locale/ko/LC_MESSAGES/lessons.mo …/lessons.po")
    assert len(parsed_mo(KO_MO)) == len(korean_catalogue())


@pytest.mark.usefixtures("korean")
def test_a_shipped_preset_reads_in_korean() -> None:
    scene = presets.load(presets_dir() / "lessons" / "11-light-behind-surface.json")
    name, notes = i18n.lesson_text(scene.name), i18n.lesson_text(scene.notes)
    assert name == "11 · f_i: 광원이 표면 뒤에 있으면 하이라이트가 없다"
    assert "n⊙h_i 의 내적 결과가 0보다 크면 1" in notes  # the summary's own wording, quoted where the note corrects it
    gold = presets.load(presets_dir() / "materials" / "metals" / "gold.json")
    assert i18n.lesson_text(gold.name) == "금"
    assert i18n.lesson_text("A teacher's own preset") == "A teacher's own preset"


def test_english_shows_the_presets_as_written() -> None:
    i18n.set_language(i18n.SOURCE_LANGUAGE)
    scene = presets.load(presets_dir() / "lessons" / "01-emission-alone.json")
    assert i18n.lesson_text(scene.name) == scene.name == "1 · Emission alone"


@pytest.mark.usefixtures("korean")
def test_every_shipped_text_has_its_korean_at_run_time() -> None:
    for text, where in lesson_catalogue.shipped_texts():
        assert i18n.lesson_text(text) != text, f"{where}: {text[:60]!r} is not translated in lessons.mo"


def test_the_korean_notes_quote_the_summary_where_they_correct_it() -> None:
    """spec.md §5: the summary's f_i (item 1), its s_cm/s_rm table (item 2), its spot_i for directional lights
    (item 5a) and its e_cm as the 'basic colour' (item 7), quoted in the summary's Korean."""
    korean = {where: msgstr for (msgid, (msgstr, _)) in korean_catalogue().items()
              for text, where in lesson_catalogue.shipped_texts() if text == msgid and len(msgid) > 100}
    quotes = {
        "presets/lessons/01-emission-alone.json": "물체의 기본적인 색",
        "presets/lessons/04-specular-low-shininess.json": "물체의 물질이 띠는 성질에 대응되는 색 (k_sλ)",
        "presets/lessons/05-specular-high-shininess.json": "highlight 크기를 생성하는 데 끼치는 영향",
        "presets/lessons/11-light-behind-surface.json": "n⊙h_i 의 내적 결과가 0보다 크면 1, 그렇지 않으면 0",
        "presets/lessons/12-directional-spot.json": "spot 광원이 아닌 평행 광원이면 spot_i 의 값은 1.0이 된다",
    }
    for where, quote in quotes.items():
        assert quote in korean[where], where


def test_the_template_command_checks(tmp_path: Path) -> None:
    stale = tmp_path / "lessons.pot"
    assert lesson_catalogue.main(["--check", "--output", str(stale)]) == 1
    assert lesson_catalogue.main(["--output", str(stale)]) == 0
    assert lesson_catalogue.main(["--check", "--output", str(stale)]) == 0
    assert lesson_catalogue.messages(lesson_catalogue.read(stale)) == lesson_catalogue.messages(
        lesson_catalogue.read(lesson_catalogue.POT_PATH))


def test_the_template_has_every_challenge_text() -> None:
    """The shipped challenge sets' titles, descriptions, level titles and questions are in the lessons catalogue,
    so lesson_text shows them in Korean."""
    from app.core import challenges

    template = {message for message, _where, _comments in lesson_catalogue.messages(lesson_catalogue.template())}
    texts = [text for challenge_set in challenges.shipped_sets() for text in challenge_set.texts]
    assert len(texts) == 4 * 2 + 2 * sum(len(s.levels) for s in challenges.shipped_sets())
    assert set(texts) <= template
