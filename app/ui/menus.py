"""The menu bar: File, Edit, Terms, Presets, View and Help, from the command table (app/ui/commands.py) plus
the lists that change: recent files, the preset folders (from the browser's cache), the UI scales.

UI layer.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from imgui_bundle import imgui

from app.core import actions
from app.core.files import one_line
from app.ui import commands, window
from app.ui.views.browser import PresetBrowser, group_title, preset_sources

if TYPE_CHECKING:
    from app.ui.host import LightingLab


def show_menus(app: LightingLab) -> None:
    """The menu bar: the command table's items, plus the lists that change (recent files, presets, scales)."""
    settings = app.state.document.settings
    if imgui.begin_menu("File"):
        commands.menu_items(app, "File")
        if imgui.begin_menu("Recent files", bool(settings.recent_files)):
            for index, path in enumerate(settings.recent_files):
                if imgui.menu_item(f"{one_line(path)}###recent{index}", "", False)[0]:
                    actions.open_guarded(app.state, path)
            imgui.end_menu()
        imgui.end_menu()
    for menu in ("Edit", "Terms"):
        if imgui.begin_menu(menu):
            commands.menu_items(app, menu)
            imgui.end_menu()
    if imgui.begin_menu("Presets"):
        presets_menu(app)
        imgui.end_menu()
    if imgui.begin_menu("View"):
        commands.menu_items(app, "View")
        if imgui.begin_menu("UI scale"):
            for scale in window.UI_SCALES:
                if imgui.menu_item(f"{scale:g}×", "", settings.ui_scale == scale)[0]:
                    settings.ui_scale = scale
                    app.state.document.save_session()
            imgui.end_menu()
        imgui.end_menu()
    if imgui.begin_menu("Help"):
        commands.menu_items(app, "Help")
        imgui.end_menu()


def presets_menu(app: LightingLab) -> None:
    """The browser's folders as menus, named as its thumbnails are (its cache: no rescan per frame)."""
    browser = app.views.get("Presets")
    if not isinstance(browser, PresetBrowser):
        return
    for index, source in enumerate(preset_sources(app.state)):
        if index > 0 and not imgui.begin_menu(source.title):
            continue
        for group, paths in browser.groups.get(source.folder, {}).items():
            if group and not imgui.begin_menu(group_title(group)):
                continue
            for path in paths:
                entry = browser.entries.get(path)
                label = entry.name if entry is not None else path.stem
                if imgui.menu_item(f"{label}###{path}", "", False)[0]:
                    actions.open_guarded(app.state, path, source.shipped)
            if group:
                imgui.end_menu()
        if index > 0:
            imgui.end_menu()
    imgui.separator()
    if imgui.menu_item("Add a folder of presets…", "", False)[0]:
        actions.ask_preset_folder(app.state)
