"""The language of every string a user reads: gettext catalogues, English as the source.

Pure core: must not import moderngl, glfw or imgui_bundle.

    from app.core.i18n import _, N_

    imgui.button(_("Reset view"))          # translated when drawn: a live change of language shows at once
    TITLES = (N_("Lighting"), N_("Probe"))  # marked for extraction; translate with _(TITLES[i]) when drawn

`_` looks the message up in the current language's catalogue at every call, so a string must be translated
where it is drawn, never stored translated at import time. Symbols (e_cm, n⊙VP_pli) and GL names
(GL_SHININESS) are never translated: keep them out of the message or in a `{placeholder}`.

The catalogues are `app/locale/<language>/LC_MESSAGES/<domain>.mo`, compiled from the `.po` beside them.
"""

from __future__ import annotations

import gettext
import re
from collections.abc import Mapping
from pathlib import Path

DOMAIN = "lighting_lab"  # the app's own strings
LESSONS_DOMAIN = "lessons"  # the shipped presets' names and notes, keyed by their English text
LOCALE_DIR = Path(__file__).resolve().parent.parent / "locale"
SOURCE_LANGUAGE = "en"
LANGUAGES: dict[str, str] = {"en": "English", "ko": "한국어"}  # code → the language's own name, as menus show it
PSEUDO = "qps"  # a pseudo-locale for tests: every translated string as ⟦…⟧, so untranslated text stands out
PSEUDO_OPEN, PSEUDO_CLOSE = "⟦", "⟧"
LOCALE_VARIABLES = ("LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG")  # gettext's order of precedence

_translations: gettext.NullTranslations = gettext.NullTranslations()
_lessons: gettext.NullTranslations = gettext.NullTranslations()
_language = SOURCE_LANGUAGE


class _Pseudo(gettext.NullTranslations):
    """Every message as ⟦message⟧ (placeholders and "###id" suffixes kept outside the brackets' meaning)."""

    def gettext(self, message: str) -> str:
        return f"{PSEUDO_OPEN}{message}{PSEUDO_CLOSE}" if message else message

    def ngettext(self, msgid1: str, msgid2: str, n: int) -> str:
        return self.gettext(msgid1 if n == 1 else msgid2)


def set_language(code: str) -> None:
    """Switch every later `_` to the catalogue of `code` ("en", "ko", or the test pseudo-locale PSEUDO);
    ValueError for a language not shipped."""
    global _translations, _lessons, _language
    if code not in LANGUAGES and code != PSEUDO:
        raise ValueError(f"no such language: {code!r} (choose one of {', '.join(LANGUAGES)})")
    if code == SOURCE_LANGUAGE:
        _translations, _lessons = gettext.NullTranslations(), gettext.NullTranslations()
    elif code == PSEUDO:
        _translations, _lessons = _Pseudo(), _Pseudo()
    else:
        _translations = gettext.translation(DOMAIN, LOCALE_DIR, languages=[code], fallback=True)
        _lessons = gettext.translation(LESSONS_DOMAIN, LOCALE_DIR, languages=[code], fallback=True)
    _language = code


def current_language() -> str:
    return _language


def system_language(environ: Mapping[str, str]) -> str:
    """The shipped language the system locale asks for: the first of LANGUAGE (a colon-separated list),
    LC_ALL, LC_MESSAGES, LANG that is set decides, as gettext reads them; "ko_KR.UTF-8" → "ko".
    Anything not shipped (and "C", "POSIX") gives English."""
    for variable in LOCALE_VARIABLES:
        value = environ.get(variable, "")
        if not value:
            continue
        for entry in value.split(":"):
            code = re.split(r"[_.@-]", entry.strip(), maxsplit=1)[0].lower()
            if code in LANGUAGES:
                return code
        return SOURCE_LANGUAGE
    return SOURCE_LANGUAGE


def choose_language(requested: str | None, saved: str | None, environ: Mapping[str, str]) -> str:
    """The language to start in: `requested` (the command line's --lang) if given, else the one saved in
    the settings (View > Language), else the system locale's (system_language). ValueError for a requested
    language that is not shipped; a saved one that is not shipped (a settings file from elsewhere) is
    passed over."""
    if requested is not None:
        code = requested.strip().lower()
        if code not in LANGUAGES:
            raise ValueError(f"no such language: {requested!r} (choose one of {', '.join(LANGUAGES)})")
        return code
    if saved in LANGUAGES:
        return saved
    return system_language(environ)


def _(message: str) -> str:
    """`message` in the current language (itself where the catalogue has no translation)."""
    return _translations.gettext(message)


def ngettext(singular: str, plural: str, count: int) -> str:
    return _translations.ngettext(singular, plural, count)


def lesson_text(text: str) -> str:
    """A preset's name or notes in the current language: the shipped lessons' and materials' are in the
    lessons catalogue, keyed by their English text; any other text (a teacher's own preset) is shown as written.
    """
    return _lessons.gettext(text) if text else text


def tr_id(message: str, key: str) -> str:
    """An ImGui label shown in the current language with an ID that stays the same in every language:
    "Öffnen###file.open". Windows, menus, tabs and widgets keep their state (and tests find them) across a
    live change of language."""
    return f"{_(message)}###{key}"


def N_(message: str) -> str:
    """Marks `message` for extraction without translating it now (tables built at import time)."""
    return message
