"""Languages: the Korean catalogue is complete and current, keeps every symbol, compiles as committed; the
Korean font holds every character the catalogues use and ships in the wheel; the language is chosen from
--lang, the settings and the system locale, and remembered; the real app switches live (Test Engine, in a
subprocess: tests/app_driver.py's pseudo_locale and korean scenarios)."""

from __future__ import annotations

import ast
import gettext
import io
import json
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from babel.messages.pofile import read_po

from app.core import i18n
from app.core.document import Document
from tools import catalogues, subset_korean_font

REPO = Path(__file__).resolve().parent.parent
KO = REPO / "app" / "locale" / "ko" / "LC_MESSAGES"
APP_PO = KO / "lighting_lab.po"
SYMBOL = re.compile(r"[A-Za-zĥŝ][A-Za-z0-9ĥŝ]*_[A-Za-z0-9]+|\{[^{}]*\}")  # e_cm, VP_pli, GL_SHININESS, {name}


def read(path: Path):  # type: ignore[no-untyped-def]
    with path.open("rb") as file:
        return read_po(file, locale="ko")


@pytest.fixture(autouse=True)
def english_after():  # type: ignore[no-untyped-def]
    yield
    i18n.set_language("en")


def test_the_korean_catalogue_is_complete_and_not_fuzzy() -> None:
    catalogue = read(APP_PO)
    untranslated = [m.id for m in catalogue if m.id and not m.string]
    fuzzy = [m.id for m in catalogue if m.id and m.fuzzy]
    assert not untranslated and not fuzzy, f"untranslated: {untranslated[:5]}, fuzzy: {fuzzy[:5]}"


def test_the_template_is_what_extraction_finds_now_and_the_catalogue_follows_it() -> None:
    """A new or changed _()/N_()/tr_id() string fails here until `python -m tools.catalogues extract` and a
    translation of it."""
    now = {str(m.id) for m in catalogues.extracted() if m.id}
    template = {str(m.id) for m in catalogues.read_template() if m.id}
    assert now == template, f"not in the .pot: {sorted(now - template)[:5]}; gone: {sorted(template - now)[:5]}"
    assert {str(m.id) for m in read(APP_PO) if m.id} == template


@pytest.mark.skipif(shutil.which("msgfmt") is None, reason="msgfmt (apt install gettext) is not installed")
@pytest.mark.parametrize("po", sorted(KO.glob("*.po")), ids=lambda p: p.name)
def test_msgfmt_check_is_clean(po: Path) -> None:
    result = subprocess.run(["msgfmt", "--check", "-o", "/dev/null", str(po)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_the_committed_mo_is_the_po_compiled() -> None:
    def messages(data: bytes) -> dict[object, object]:
        return dict(gettext.GNUTranslations(io.BytesIO(data))._catalog)  # type: ignore[attr-defined]

    assert messages(APP_PO.with_suffix(".mo").read_bytes()) == messages(catalogues.mo_bytes(APP_PO)), \
        "run `python -m tools.catalogues compile`"


def test_every_translation_keeps_the_symbols_gl_names_and_placeholders() -> None:
    for message in read(APP_PO):
        if message.id:
            missing = set(SYMBOL.findall(str(message.id))) - set(SYMBOL.findall(str(message.string)))
            assert not missing, f"{message.id!r}: the translation drops {missing}"


def test_the_glossary_terms_are_used() -> None:
    text = " ".join(str(m.string) for m in read(APP_PO))
    for term in ("난반사", "확산 반사", "정반사", "주변광", "방사", "감쇠", "스포트라이트", "반사 지수", "하프 벡터",
                 "법선 벡터", "광원", "재질", "정점 단위", "프래그먼트 단위", "클램프", "차단각", "지수", "찻주전자",
                 "실행 취소", "다시 실행", "양면 조명", "로컬 뷰어", "분리 정반사 색", "눈 좌표계"):
        assert term in text, term


def test_the_misconception_notes_quote_the_summary_where_it_errs() -> None:
    summary_words = ["의 내적 결과가 0보다 크면 1, 그렇지 않으면 0의 값을 취하는 요소",  # f_i on n⊙h_i
                     "정반사에 관하여 물체의 물질이 띠는 성질에 대응되는 색",  # s_rm described as s_cm
                     "s_rli가 c_rli보다 클 경우 아예 보이지 않도록 0으로 처리"]  # s_rli as the angle
    text = " ".join(str(m.string) for m in read(APP_PO))
    for words in summary_words:
        assert words in text, words


# A particle written for the reader to choose ("점 1을(를)", "{name}(으)로"), and one after a placeholder whose
# form hangs on the placeholder's last sound: 을/를, 이/가, 은/는, 과/와, 으로/로 (the copula 이다, 이므로, 인 fits
# any noun). A message names a fixed noun after the placeholder instead ("{name} 파일을", "{value} 값은").
CHOSEN_PARTICLE = re.compile(r"\((?:으|이|을|를|은|는|가|과|와)\)")
PARTICLE_AFTER_PLACEHOLDER = re.compile(r"\}['\"\]]?(?:을|를|은|는|과|와|으로|로|이|가)(?![다라므니어며])")


def korean_messages() -> list[tuple[str, str]]:
    """(msgid, msgstr) of both Korean catalogues, plural forms joined."""
    pairs = []
    for po in sorted(KO.glob("*.po")):
        for message in read(po):
            if message.id:
                msgid = message.id if isinstance(message.id, str) else message.id[0]
                msgstr = message.string if isinstance(message.string, str) else " ".join(message.string)
                pairs.append((msgid, msgstr))
    return pairs


def test_no_translation_leaves_a_particle_to_choose_or_hangs_one_on_a_placeholder() -> None:
    for msgid, msgstr in korean_messages():
        assert not CHOSEN_PARTICLE.search(msgstr), f"{msgid[:60]!r}: {msgstr!r} leaves the particle to choose"
        assert not PARTICLE_AFTER_PLACEHOLDER.search(msgstr), f"{msgid[:60]!r}: {msgstr!r} hangs a particle on {{…}}"
    i18n.set_language("ko")
    assert i18n._("Pinned point {number}: the Probe view reads it out").format(number=1).startswith("1번 점을")
    assert i18n._("Opened {name}").format(name="05-specular-high-shininess.json") == \
        "05-specular-high-shininess.json 파일을 열었다"


def test_the_infinite_viewer_is_one_korean_term() -> None:
    """무한 뷰어 (GLOSSARY.md) wherever the UI names the infinite viewer; the summary's 무한 관찰자 only quoted."""
    term = "무한 뷰어"
    glossary = (KO.parent / "GLOSSARY.md").read_text(encoding="utf-8")
    assert f"| infinite viewer | {term} |" in glossary
    named = [(i, s) for i, s in korean_messages() if re.search("infinite viewer|viewer at infinity", i, re.I)]
    assert len(named) >= 3
    for msgid, msgstr in named:
        assert term in msgstr, f"{msgid[:60]!r}: {msgstr!r}"
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    for where, text in [*korean_messages(), ("README.md", readme)]:
        assert "무한히 먼 관찰자" not in text, where
        assert "무한 관찰자" not in text.replace("'무한 관찰자'", ""), where


def test_an_abbreviated_label_is_a_korean_word_not_a_cut_one() -> None:
    """English abbreviates "tess. 64"; Korean writes a whole word ("분할 64"), never "테셀. 64"."""
    for msgid, msgstr in korean_messages():
        if re.match(r"\w+\. %", msgid):
            assert not re.search(r"[가-힣]\.", msgstr), f"{msgid!r}: {msgstr!r}"


def test_a_settings_file_nested_too_deeply_is_named_in_korean(tmp_path: Path) -> None:
    i18n.set_language("ko")
    (tmp_path / "settings.json").write_text("[" * 100_000)
    note = Document(tmp_path).restore_session()
    assert note is not None and "nested" not in note and "너무 깊이 중첩되어 있다" in note, note


@pytest.mark.gl
def test_every_label_over_the_decomposition_pictures_is_translated(renderer: object, tmp_path: Path) -> None:
    """Each picture's label, the "clamp" over the final picture too: marked in the pseudo-locale (or a symbol,
    tests/drawn_strings.py's rule), and the final one Korean in Korean."""
    from app.core.state import LabState
    from app.ui.views.decomposition import DecompositionView
    from tests import drawn_strings

    for language in (i18n.PSEUDO, "ko"):
        i18n.set_language(language)
        view = DecompositionView(renderer)  # type: ignore[arg-type]
        try:
            view._compute(LabState(Document(tmp_path)), (32, 32))
            labels = [shown.lines for shown in view.shown]
        finally:
            view.release()
        assert len(labels) >= 3
        if language == i18n.PSEUDO:
            for lines in labels:
                assert not drawn_strings.untranslated_text(" ".join(lines)), lines
        else:
            assert labels[-1][0] == "클램프", labels[-1]


def test_no_message_is_translated_inside_an_f_string() -> None:
    """Babel does not look into f-strings: f"{_('front')}" would be shown untranslated in every language."""
    for path in (REPO / "app").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text("utf-8"))):
            if isinstance(node, ast.JoinedStr):
                calls = [n for n in ast.walk(node) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)
                         and n.func.id in ("_", "N_", "tr_id") and n.args and isinstance(n.args[0], ast.Constant)]
                assert not calls, f"{path.relative_to(REPO)}:{node.lineno}: a literal translated inside an f-string"


def test_the_korean_font_holds_every_character_of_the_korean_catalogues() -> None:
    from fontTools.ttLib import TTFont

    from app.ui.window import KOREAN_FONT

    assets = Path(sys.modules["imgui_bundle"].__file__ if "imgui_bundle" in sys.modules else
                  __import__("imgui_bundle").__file__).parent / "assets" / "fonts"
    covered: set[int] = set()
    for font in (assets / "DroidSans.ttf", assets / "latex" / "latinmodern-math.otf", KOREAN_FONT):
        covered |= set(TTFont(font).getBestCmap())
    text = subset_korean_font.catalogue_text()
    missing = sorted({c for c in text if c.isprintable() and ord(c) > 0x7E and ord(c) not in covered})
    assert not missing, f"no glyph for {''.join(missing)}: run `python -m tools.subset_korean_font`"
    assert KOREAN_FONT.stat().st_size < 1.5 * 1024 * 1024
    hangul = set(TTFont(KOREAN_FONT).getBestCmap())
    assert all(ord(c) in hangul for c in subset_korean_font.ks_x_1001_hangul())  # a teacher's own notes too


@pytest.mark.slow
def test_the_wheel_carries_the_font_its_licence_and_the_catalogues(tmp_path: Path) -> None:
    subprocess.run([sys.executable, "-m", "hatchling", "build", "-t", "wheel", "-d", str(tmp_path)], cwd=REPO,
                   check=True, capture_output=True)
    names = set(zipfile.ZipFile(next(tmp_path.glob("*.whl"))).namelist())
    for name in ("app/fonts/lighting-lab-hangul.ttf", "app/fonts/OFL.txt", "app/locale/ko/LC_MESSAGES/lighting_lab.mo",
                 "app/locale/ko/LC_MESSAGES/lessons.mo"):
        assert name in names, name


@pytest.mark.parametrize(("requested", "saved", "environ", "expected"), [
    ("ko", "en", {"LANG": "en_US.UTF-8"}, "ko"),  # --lang wins
    (None, "ko", {"LANG": "en_US.UTF-8"}, "ko"),  # then View > Language as saved
    (None, None, {"LANG": "ko_KR.UTF-8"}, "ko"),  # then the system locale
    (None, None, {"LANG": "ko_KR.UTF-8", "LC_ALL": "C"}, "en"),  # LC_ALL over LANG
    (None, None, {"LANGUAGE": "fr:ko", "LANG": "en_US"}, "ko"),  # LANGUAGE's first shipped language
    (None, None, {"LC_MESSAGES": "ko"}, "ko"),
    (None, None, {}, "en"),
    (None, "xx", {"LANG": "de_DE"}, "en"),  # a saved language not shipped is passed over
])
def test_choose_language(requested: str | None, saved: str | None, environ: dict[str, str], expected: str) -> None:
    assert i18n.choose_language(requested, saved, environ) == expected


def test_choose_language_refuses_a_language_not_shipped() -> None:
    with pytest.raises(ValueError, match="choose one of en, ko"):
        i18n.choose_language("fr", None, {})


def test_switching_changes_every_later_lookup_and_the_lessons() -> None:
    from app.core import help_text

    english = help_text.tooltip("material.shininess")
    i18n.set_language("ko")
    assert i18n._("Undo") == "실행 취소" and "반사 지수" in help_text.tooltip("material.shininess")
    assert i18n.lesson_text("A teacher's own note") == "A teacher's own note"
    i18n.set_language(i18n.PSEUDO)
    assert i18n._("Undo") == "⟦Undo⟧"
    i18n.set_language("en")
    assert help_text.tooltip("material.shininess") == english


def test_the_language_is_remembered_and_old_settings_files_load(tmp_path: Path) -> None:
    document = Document(tmp_path)
    document.settings.language = "ko"
    document.save_session()
    assert json.loads((tmp_path / "settings.json").read_text())["language"] == "ko"
    again = Document(tmp_path)
    assert again.restore_session() is None and again.settings.language == "ko"

    old = json.loads((tmp_path / "settings.json").read_text())
    del old["language"]
    (tmp_path / "settings.json").write_text(json.dumps(old))
    older = Document(tmp_path)
    assert older.restore_session() is None and older.settings.language is None  # follows the system locale

    old["language"] = "klingon"
    (tmp_path / "settings.json").write_text(json.dumps(old))
    odd = Document(tmp_path)
    note = odd.restore_session()
    assert odd.settings.language is None and note is not None and "language" in note


@pytest.mark.window
@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["pseudo_locale", "korean"])
def test_the_real_app_switches_language_live(scenario: str, tmp_path: Path) -> None:
    from tests.test_app import run_scenario

    outcome = run_scenario(scenario, tmp_path / "home", tmp_path)
    assert outcome["checks"]
