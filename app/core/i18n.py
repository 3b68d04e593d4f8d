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
from pathlib import Path

DOMAIN = "lighting_lab"  # the app's own strings
LESSONS_DOMAIN = "lessons"  # the shipped presets' names and notes, keyed by their English text
LOCALE_DIR = Path(__file__).resolve().parent.parent / "locale"
SOURCE_LANGUAGE = "en"
LANGUAGES: dict[str, str] = {"en": "English", "ko": "한국어"}  # code → the language's own name, as menus show it

_translations: gettext.NullTranslations = gettext.NullTranslations()
_lessons: gettext.NullTranslations = gettext.NullTranslations()
_language = SOURCE_LANGUAGE


def set_language(code: str) -> None:
    """Switch every later `_` to the catalogue of `code` ("en", "ko"); ValueError for a language not shipped."""
    global _translations, _lessons, _language
    if code not in LANGUAGES:
        raise ValueError(f"no such language: {code!r} (choose one of {', '.join(LANGUAGES)})")
    if code == SOURCE_LANGUAGE:
        _translations, _lessons = gettext.NullTranslations(), gettext.NullTranslations()
    else:
        _translations = gettext.translation(DOMAIN, LOCALE_DIR, languages=[code], fallback=True)
        _lessons = gettext.translation(LESSONS_DOMAIN, LOCALE_DIR, languages=[code], fallback=True)
    _language = code


def current_language() -> str:
    return _language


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


def N_(message: str) -> str:
    """Marks `message` for extraction without translating it now (tables built at import time)."""
    return message
