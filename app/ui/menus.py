"""The menu bar: File, Edit, Terms, Presets, View, Picture and Help, from the command table (app/ui/commands.py) plus
the lists that change: recent files, the preset folders (from the browser's cache), the UI scales.

UI layer.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from imgui_bundle import imgui

from app.core import actions
from app.core.files import one_line
from app.core.i18n import LANGUAGES, lesson_text, tr_id
from app.ui import commands, window
from app.ui.layout import NAME_GLIMPSE, shortened
from app.ui.views import figure_modes
from app.ui.views.browser import PresetBrowser, group_title, preset_sources

if TYPE_CHECKING:
    from app.ui.host import LightingLab


def show_menus(app: LightingLab) -> None:
    """The menu bar: the command table's items, plus the lists that change (recent files, presets, scales)."""
    settings = app.state.document.settings
    if imgui.begin_menu(commands.menu_label("File")):
        commands.menu_items(app, "File")
        if imgui.begin_menu(tr_id("Recent files", "recent"), bool(settings.recent_files)):
            for index, path in enumerate(settings.recent_files):
                if imgui.menu_item(f"{one_line(path)}###recent{index}", "", False)[0]:
                    actions.open_guarded(app.state, path)
            imgui.end_menu()
        imgui.end_menu()
    for menu in ("Edit", "Terms"):
        if imgui.begin_menu(commands.menu_label(menu)):
            commands.menu_items(app, menu)
            imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("Presets")):
        presets_menu(app)
        imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("View")):
        commands.menu_items(app, "View")
        language_menu(app)
        if imgui.begin_menu(tr_id("UI scale", "UI scale")):
            for scale in window.UI_SCALES:
                if imgui.menu_item(f"{scale:g}×", "", settings.ui_scale == scale)[0]:
                    settings.ui_scale = scale
                    app.state.document.save_session()
            imgui.end_menu()
        imgui.end_menu()
    if imgui.begin_menu(tr_id("Picture", "Picture")):
        figure_modes.picture_menu(app.state)
        imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("Help")):
        commands.menu_items(app, "Help")
        imgui.end_menu()


def presets_menu(app: LightingLab) -> None:
    """The browser's folders as menus, named as its thumbnails are (its cache: no rescan per frame)."""
    browser = app.views.get("Presets")
    if not isinstance(browser, PresetBrowser):
        return
    for index, source in enumerate(preset_sources(app.state)):
        if index > 0 and not imgui.begin_menu(f"{source.text}###source{index}"):
            continue
        for group, paths in browser.groups.get(source.folder, {}).items():
            if group and not imgui.begin_menu(f"{group_title(group)}###{group.replace('/', '_')}"):
                continue
            for path in paths:
                entry = browser.entries.get(path)
                label = shortened(lesson_text(entry.name), NAME_GLIMPSE) if entry is not None else path.stem
                if imgui.menu_item(f"{label}###{path}", "", False)[0]:
                    actions.open_guarded(app.state, path, source.shipped)
            if group:
                imgui.end_menu()
        if index > 0:
            imgui.end_menu()
    imgui.separator()
    if imgui.menu_item(tr_id("Add a folder of presets…", "add folder"), "", False)[0]:
        actions.ask_preset_folder(app.state)


def language_menu(app: LightingLab) -> None:
    """View > Language: each language under its own name (never translated), remembered in settings.json."""
    settings = app.state.document.settings
    if imgui.begin_menu(tr_id("Language", "Language")):
        for code, name in LANGUAGES.items():
            if imgui.menu_item(f"{name}###lang.{code}", "", app.language == code)[0]:
                settings.language = code
                app.set_language(code)
                app.state.document.save_session()
        imgui.end_menu()
