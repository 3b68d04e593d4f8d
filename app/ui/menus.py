"""The menu bar: File, Edit, Terms, Presets, View, Picture and Help, from the command table (app/ui/commands.py) plus
the lists that change: recent files, the preset folders (from the browser's cache), the UI scales. It gets the
state and the shell (app/ui/shell.py), as the commands do.

UI layer.
"""

from __future__ import annotations

from imgui_bundle import hello_imgui, imgui

from app.core import actions
from app.core.files import one_line
from app.core.i18n import LANGUAGES, tr_id
from app.core.state import LabState
from app.ui import commands, window
from app.ui.layout import NAME_GLIMPSE, shortened
from app.ui.shell import Shell
from app.ui.views import figure_modes
from app.ui.views.browser import PresetBrowser, group_title, preset_sources

# What an open menu reads in a frame: MENU_READS presets at least (a lessons folder at once, whatever the
# first reads cost), then for MENU_READ_SECONDS (a folder of 2000 in turns, never a long stall)
MENU_READS = 64
MENU_READ_SECONDS = 0.05


def show_menus(state: LabState, shell: Shell) -> None:
    """The menu bar: the command table's items, plus the lists that change (recent files, presets, scales)."""
    settings = state.document.settings
    if imgui.begin_menu(commands.menu_label("File")):
        commands.menu_items(state, shell, "File")
        if imgui.begin_menu(tr_id("Recent files", "recent"), bool(settings.recent_files)):
            for index, path in enumerate(settings.recent_files):
                if imgui.menu_item(f"{one_line(path)}###recent{index}", "", False)[0]:
                    actions.open_guarded(state, path)
            imgui.end_menu()
        imgui.end_menu()
    for menu in ("Edit", "Terms"):
        if imgui.begin_menu(commands.menu_label(menu)):
            commands.menu_items(state, shell, menu)
            imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("Presets")):
        presets_menu(state, shell)
        imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("View")):
        commands.menu_items(state, shell, "View")
        if imgui.begin_menu(commands.menu_label("Views")):
            commands.menu_items(state, shell, "Views")
            imgui.end_menu()
        language_menu(state, shell)
        if imgui.begin_menu(tr_id("UI scale", "UI scale")):
            for scale in window.UI_SCALES:
                if imgui.menu_item(f"{scale:g}×", "", settings.ui_scale == scale)[0]:
                    settings.ui_scale = scale
                    state.document.save_session()
            imgui.end_menu()
        imgui.end_menu()
    if imgui.begin_menu(tr_id("Picture", "Picture")):
        figure_modes.picture_menu(state, commands.BY_ID["picture.lit"].key_label)
        imgui.end_menu()
    if imgui.begin_menu(commands.menu_label("Help")):
        commands.menu_items(state, shell, "Help")
        imgui.end_menu()


def presets_menu(state: LabState, shell: Shell) -> None:
    """The browser's folders as menus, named as its thumbnails are (its cache: no rescan per frame)."""
    browser = shell.view("Presets")
    if not isinstance(browser, PresetBrowser):
        return
    sources = preset_sources(state)
    if set(browser.groups) != {source.folder for source in sources}:
        browser.rescan(sources)  # the Presets view has not been shown yet
    for index, source in enumerate(sources):
        if index > 0 and not imgui.begin_menu(f"{source.text}###source{index}"):
            continue
        for group, paths in browser.groups.get(source.folder, {}).items():
            if group and not imgui.begin_menu(f"{group_title(group)}###{group.replace('/', '_')}"):
                continue
            if browser.read_now(paths, MENU_READ_SECONDS, MENU_READS):  # the open menu's presets, named at once
                hello_imgui.request_refresh()
            for path in paths:
                if imgui.menu_item(f"{shortened(browser.title(path), NAME_GLIMPSE)}###{path}", "", False)[0]:
                    actions.open_guarded(state, path, source.shipped)
            if group:
                imgui.end_menu()
        if index > 0:
            imgui.end_menu()
    imgui.separator()
    if imgui.menu_item(tr_id("Add a folder of presets…", "add folder"), "", False)[0]:
        actions.ask_preset_folder(state)


def language_menu(state: LabState, shell: Shell) -> None:
    """View > Language: each language under its own name (never translated), remembered in settings.json."""
    settings = state.document.settings
    if imgui.begin_menu(tr_id("Language", "Language")):
        for code, name in LANGUAGES.items():
            if imgui.menu_item(f"{name}###lang.{code}", "", shell.language == code)[0]:
                settings.language = code
                shell.set_language(code)
                state.document.save_session()
        imgui.end_menu()
