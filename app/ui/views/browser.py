"""The preset browser: a thumbnail, name and notes for every shipped preset and every preset in the
teacher's own folders, grouped by folder; one click opens one. Folders are walked with bounds and looked
at again only when their tree changed (core/preset_folders)."""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path

from imgui_bundle import hello_imgui, imgui

from app.core import actions, preset_folders, presets
from app.core.camera import fitted_size
from app.core.files import one_line
from app.core.i18n import N_, _, lesson_text, tr_id
from app.core.model import Scene
from app.core.resources import presets_dir
from app.core.state import LabState
from app.gpu.renderer import Renderer, RenderTarget
from app.ui.layout import NAME_GLIMPSE, glimpse, shortened
from app.ui.warmup import ShaderWarmup

THUMBNAIL_EM = (8.0, 6.0)  # width, height of a thumbnail, in em
# Thumbnails are drawn for about this long a frame (one at least), then the next frame goes on: a frame stays
# under 100 ms while the browser fills, on a cold start as when a folder changes.
THUMBNAIL_SECONDS_PER_FRAME = 0.030
RESCAN_SECONDS = 2.0  # how often the folders are stat'ed for changes
CHECKS_PER_RESCAN = 200  # preset files whose mtime is checked each time, in turn: an edit in place shows up
READ_SECONDS_PER_FRAME = 0.008  # new presets are read a few ms a frame: a folder of 2000 never stalls one


@dataclass
class Entry:
    """One preset file as the browser shows it."""

    path: Path
    mtime: float
    scene: Scene | None  # None if the file does not load
    error: str | None  # the loader's one-line message
    thumbnail: RenderTarget | None = None

    @property
    def name(self) -> str:
        if self.scene is not None and self.scene.name:
            return self.scene.name
        return one_line(self.path.stem.replace("-", " "))

    @property
    def notes(self) -> str:
        return self.scene.notes if self.scene is not None else ""


@dataclass
class Source:
    """A folder of presets: the shipped one, or one the teacher added."""

    title: str  # in English; `text` is what the browser and the menus show
    folder: Path
    shipped: bool

    @property
    def text(self) -> str:
        """Its title, in the current language."""
        if self.shipped:
            return _("Shipped presets")
        return one_line(_("Your folder: {name}").format(name=self.folder.name or self.folder))


def preset_sources(state: LabState) -> list[Source]:
    """The shipped presets, then each folder the teacher added."""
    return [Source("Shipped presets", presets_dir(), True)] + [
        Source(one_line(f"Your folder: {folder.name or folder}"), folder, False)
        for folder in state.preset_folders()]


# the shipped folders' names; a teacher's are shown as named
SHIPPED_GROUPS = {"lessons": N_("Lessons"), "materials": N_("Materials"), "gems": N_("gems"), "metals": N_("metals"),
                  "plastics": N_("plastics"), "rubbers": N_("rubbers")}


def group_title(relative: str) -> str:
    """'lessons' → 'Lessons', 'materials/gems' → 'Materials · gems', '' → 'General' (translated)."""
    if not relative:
        return _("General")
    parts = relative.split("/")
    shown = [_(SHIPPED_GROUPS[part]) if part in SHIPPED_GROUPS else part for part in parts]
    if parts[0] not in SHIPPED_GROUPS:
        shown[0] = parts[0].capitalize()
    return one_line(" · ".join(shown))


def ordered(groups: dict[str, list[Path]]) -> dict[str, list[Path]]:
    """The groups in the order the browser shows them: the lessons first, then by sub-folder."""
    return dict(sorted(groups.items(), key=lambda item: (item[0] != "lessons", item[0])))


def tooltip_lines() -> int:
    """How many lines of a preset's notes its tooltip shows: what fills three quarters of the window's
    height, so that no tooltip is taller than the screen (a long note ends in "…" there)."""
    return max(3, int(0.75 * imgui.get_io().display_size.y / imgui.get_text_line_height_with_spacing()) - 3)


class PresetBrowser:
    """Keeps the entries and their thumbnails; the renderer owns the thumbnails' GL objects."""

    def __init__(self, renderer: Renderer) -> None:
        self.renderer = renderer
        self.entries: dict[Path, Entry] = {}
        self.scans: dict[Path, preset_folders.FolderScan] = {}
        self.groups: dict[Path, dict[str, list[Path]]] = {}
        self.listed: list[Path] = []  # every preset shown, in the order the round of mtime checks takes
        self.next_check = 0  # where that round goes on
        self.unread: deque[Path] = deque()  # listed presets not read yet (read_unread reads them, frame by frame)
        self.last_scan = -RESCAN_SECONDS
        self.thumbnail_size = (0, 0)
        # Set by the host: thumbnails whose shader variant is not compiled yet wait for its background compile
        # (none: each is compiled here when drawn, one such a frame).
        self.warmup: ShaderWarmup | None = None
        self.drawn_last_frame = 0  # thumbnails drawn by the last render_pending, for tests and the bench
        self.thumbnail_seconds = 0.0  # the time that took

    def _refresh(self, path: Path) -> None:
        """Load (or reload, if the file changed) one preset's entry."""
        try:
            mtime = path.stat().st_mtime
        except OSError:
            mtime = 0.0
        entry = self.entries.get(path)
        if entry is not None and entry.mtime == mtime:
            return
        if entry is not None and entry.thumbnail is not None:
            self.renderer.release_target(entry.thumbnail)
        try:
            self.entries[path] = Entry(path, mtime, presets.load(path), None)
        except presets.PresetError as error:
            self.entries[path] = Entry(path, mtime, None, str(error))

    def rescan(self, sources: list[Source]) -> None:
        """Look at the folders again (every RESCAN_SECONDS, not every frame). A folder whose tree changed is
        walked again and its new, changed and gone files are seen; otherwise only its folders are stat'ed,
        and CHECKS_PER_RESCAN presets in turn, for a file edited in place."""
        folders = [source.folder for source in sources]
        walked = False
        for folder in folders:
            known = self.scans.get(folder)
            if known is None or known.changed():
                self.scans[folder] = preset_folders.scan(folder)
                walked = True
        for folder in set(self.scans) - set(folders):
            del self.scans[folder]
            walked = True
        if not walked:
            self._check_in_turn()
            return
        self.groups = {folder: ordered(self.scans[folder].groups) for folder in folders}
        self.listed = [path for groups in self.groups.values() for paths in groups.values() for path in paths]
        for path in self.listed:
            if path in self.entries:
                self._refresh(path)
        self.unread = deque(path for path in self.listed if path not in self.entries)
        for path in set(self.entries) - set(self.listed):
            gone = self.entries.pop(path)
            if gone.thumbnail is not None:
                self.renderer.release_target(gone.thumbnail)

    def _check_in_turn(self) -> None:
        if not self.listed:
            return
        count = min(CHECKS_PER_RESCAN, len(self.listed))
        for step in range(count):
            path = self.listed[(self.next_check + step) % len(self.listed)]
            if path in self.entries:
                self._refresh(path)
        self.next_check = (self.next_check + count) % len(self.listed)

    def read_unread(self, seconds: float = READ_SECONDS_PER_FRAME) -> bool:
        """Read new presets for about `seconds` (one at least). Returns True if some are still unread."""
        deadline = time.perf_counter() + seconds
        while self.unread:
            self._refresh(self.unread.popleft())
            if time.perf_counter() >= deadline:
                break
        return bool(self.unread)

    def read_now(self, paths: list[Path], seconds: float = READ_SECONDS_PER_FRAME, least: int = 1) -> bool:
        """Read the presets of `paths` not read yet, `least` of them at least and then for about `seconds`,
        before the rest: what a menu shows. Returns True if some of them are still unread."""
        deadline = time.perf_counter() + seconds
        wanted = [path for path in paths if path not in self.entries]
        for count, path in enumerate(wanted, 1):
            self._refresh(path)
            if count >= least and time.perf_counter() >= deadline:
                break
        if wanted:
            self.unread = deque(path for path in self.unread if path not in self.entries)
        return any(path not in self.entries for path in paths)

    def title(self, path: Path) -> str:
        """What a preset is called in the browser and the menus: its name (a shipped lesson's translated), else
        its file's name while it is not read yet."""
        entry = self.entries.get(path)
        return lesson_text(entry.name) if entry is not None else path.stem

    def render_pending(self, size: tuple[int, int], seconds: float = THUMBNAIL_SECONDS_PER_FRAME,
                       most: int | None = None) -> bool:
        """Draw missing thumbnails for about `seconds` (one at least, `most` at most), in the order shown. A thumbnail
        whose shader variant is not compiled on this thread is drawn only as a frame's first (its compile
        takes 50–80 ms on llvmpipe), or, with a warm-up, once the background process has compiled it.
        Returns True if some can be drawn on the next frame (False also while the rest wait for the
        background process, which wakes the app when it is done)."""
        if size != self.thumbnail_size:  # the UI scale changed: draw them all again at the new size
            for drawn_entry in self.entries.values():
                if drawn_entry.thumbnail is not None:
                    self.renderer.release_target(drawn_entry.thumbnail)
                    drawn_entry.thumbnail = None
            self.thumbnail_size = size
        start = time.perf_counter()
        drawn = 0
        more = False
        for paths in (p for groups in self.groups.values() for p in groups.values()):
            for path in paths:
                entry = self.entries.get(path)
                if entry is None or entry.scene is None or entry.thumbnail is not None:
                    continue
                if self.warmup is not None and not self.warmup.ready(entry.scene):
                    continue  # asked for in the background
                out_of_time = time.perf_counter() - start >= seconds
                compiles = self.warmup is not None and not self.warmup.compiled(entry.scene)
                if drawn and (out_of_time or compiles or drawn == most):
                    more = True
                    break
                # a program's window keeps its shape (its projection's numbers hold for it): centred in the cell
                entry.thumbnail = self.renderer.create_target(fitted_size(size, entry.scene.camera.viewport))
                self.renderer.render_to_target(entry.scene, entry.thumbnail)
                drawn += 1
            if more:
                break
        if drawn:
            self.renderer.ctx.finish()  # its time is this frame's, not the swap's
        self.drawn_last_frame, self.thumbnail_seconds = drawn, time.perf_counter() - start
        return more

    def gui(self, state: LabState) -> None:
        """Draw the browser window's contents; a click opens a preset (asking first about unsaved changes)."""
        sources = preset_sources(state)
        em = hello_imgui.em_size()
        now = imgui.get_time()
        if now - self.last_scan > RESCAN_SECONDS or set(self.groups) != {s.folder for s in sources}:
            self.rescan(sources)
            self.last_scan = now
        size = (int(THUMBNAIL_EM[0] * em), int(THUMBNAIL_EM[1] * em))
        unread = self.read_unread()
        if self.render_pending(size) or unread:
            hello_imgui.request_refresh()  # keep frames coming until every preset is read and drawn

        if imgui.button(tr_id("Add a folder of presets…", "add folder")):
            actions.ask_preset_folder(state)
        imgui.set_item_tooltip(_("Your own presets appear here with the shipped ones, and are remembered."))
        for source_index, source in enumerate(sources):
            imgui.separator_text(source.text)
            if not source.shipped:
                imgui.push_id(f"folder_{source_index}")
                imgui.text_disabled(one_line(str(source.folder)))
                imgui.same_line()
                if imgui.small_button(tr_id("Remove from the list", "remove")):
                    actions.remove_preset_folder(state, source.folder)
                imgui.pop_id()
            folder_scan = self.scans.get(source.folder)
            if folder_scan is not None and folder_scan.note:
                imgui.push_text_wrap_pos(0.0)
                imgui.text_disabled(folder_scan.note)
                imgui.pop_text_wrap_pos()
            groups = self.groups.get(source.folder, {})
            if not groups:
                imgui.text_disabled(_("No presets (.json files) in this folder."))
            for relative, paths in groups.items():
                flags = imgui.TreeNodeFlags_.default_open if relative in ("lessons", "") else 0
                # IDs without "/": the test engine reads "/" in a reference as a path separator.
                group_id = f"{source_index}_{relative.replace('/', '_')}"
                if imgui.collapsing_header(f"{group_title(relative)}  ({len(paths)})###{group_id}", flags):
                    self._grid(state, paths, group_id, source, em)

    def _grid(self, state: LabState, paths: list[Path], group_id: str, source: Source, em: float) -> None:
        cell = THUMBNAIL_EM[0] * em + imgui.get_style().item_spacing.x * 2
        columns = max(1, int(imgui.get_content_region_avail().x // cell))
        if not imgui.begin_table(f"grid_{group_id}", columns):
            return
        for path in paths:
            entry = self.entries.get(path) or Entry(path, 0.0, None, None)  # not read yet: "…"
            imgui.table_next_column()
            size = imgui.ImVec2(THUMBNAIL_EM[0] * em, THUMBNAIL_EM[1] * em)
            # A plain button (its ID "##<stem>" lets tests find it) with the thumbnail drawn on it.
            label = _("(cannot open)") if entry.error else ("" if entry.thumbnail else "…")
            clicked = imgui.button(f"{label}##{path.stem}", size)
            if entry.thumbnail is not None:
                inset = imgui.get_style().frame_padding.y
                low, high = imgui.get_item_rect_min(), imgui.get_item_rect_max()
                room = (int(high.x - low.x - 2 * inset), int(high.y - low.y - 2 * inset))
                width, height = fitted_size(room, list(entry.thumbnail.size))
                corner = imgui.ImVec2(low.x + inset + (room[0] - width) // 2, low.y + inset + (room[1] - height) // 2)
                imgui.get_window_draw_list().add_image(
                    imgui.ImTextureRef(entry.thumbnail.texture_id), corner,
                    imgui.ImVec2(corner.x + width, corner.y + height), imgui.ImVec2(0, 1), imgui.ImVec2(1, 0))
            if entry.scene is not None and len(entry.scene.objects) == 1 and imgui.begin_popup_context_item(
                    f"apply##{path.stem}"):  # a right click: the preset's material, on the object the panel edits
                if imgui.menu_item(tr_id("Apply its material to the selected object", "apply material"), "",
                                   False)[0]:
                    actions.apply_material(state, path)
                imgui.end_popup()
            if imgui.begin_item_tooltip():
                for line in glimpse(lesson_text(entry.name), 28 * em, 3):
                    imgui.text_unformatted(line)
                for line in glimpse(entry.error or lesson_text(entry.notes) or path.name, 28 * em, tooltip_lines()):
                    imgui.text_disabled(line)
                imgui.end_tooltip()
            imgui.push_text_wrap_pos(imgui.get_cursor_pos_x() + THUMBNAIL_EM[0] * em)
            imgui.text_wrapped(shortened(lesson_text(entry.name), NAME_GLIMPSE))
            imgui.pop_text_wrap_pos()
            if clicked:
                actions.open_guarded(state, path, source.shipped)
        imgui.end_table()

    def take_idle_seconds(self) -> float:
        """The time thumbnails took since the host last asked (its WorksWhenIdle hook, for the frame clock)."""
        seconds, self.thumbnail_seconds = self.thumbnail_seconds, 0.0
        return seconds

    def release(self) -> None:
        for entry in self.entries.values():
            if entry.thumbnail is not None:
                self.renderer.release_target(entry.thumbnail)
                entry.thumbnail = None
