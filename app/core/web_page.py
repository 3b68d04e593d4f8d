"""A lesson as one self-contained web page: `lighting-lab export PRESET --html OUT.html` and File > Export web page.

The page is one HTML file that makes no network request: the scene (the preset as `presets.dumps` writes it), its
meshes and vertex colours, the shaders, the page's code (app/web/page.js, page.css), the panel library (lil-gui,
app/web/vendor, MIT, its licence inlined) and the words in the export's language are all inside it. It draws with
WebGL2, whose GLSL ES 3.00 shaders are made here from the app's own sources (shaders/lighting.glsl and the shading
pairs), only their first line changed: `#version 300 es`, the precisions ES asks for and the defines a shading
adds (programs.SHADING_DEFINES). The page specialises them with the #defines of programs.Variant, as the app
does, and otherwise drives them as the renderer drives its uniform-driven fallback: the same uniforms and the
same std140 block, packed by the names the driver reports. At a clicked point it reads the equation's terms back
from the same per-fragment shader, uniform-driven, each drawn to a float target (page.js, "the probe").

Pure core: must not import moderngl, glfw or imgui_bundle. Its pictures for `--html-pack` come from the caller.
"""

from __future__ import annotations

import base64
import html
import json
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from app.core import geometry, presets
from app.core.camera import model_matrix
from app.core.files import atomic_write_bytes
from app.core.i18n import N_, _, current_language, lesson_text
from app.core.model import (
    COLOR_MATERIAL_MODES,
    MAX_LIGHTS,
    NORMAL_RULES,
    SHININESS_RANGE,
    SPOT_CUTOFF_MAX_CONE,
    SPOT_CUTOFF_NONE,
    SPOT_EXPONENT_RANGE,
    Scene,
)
from app.core.resources import shader_source, shaders_dir

WEB_DIR = Path(__file__).resolve().parent.parent / "web"  # app/web: the page's code, style and vendored library
FONT_PATH = Path(__file__).resolve().parent.parent / "fonts" / "lighting-lab-hangul.ttf"
MAX_PAGE_BYTES = 3_000_000  # 3 MB: a page a teacher can mail
DEFAULT_SIZE = (800, 600)  # render's and probe's picture, and a page's #figure, where the scene has no viewport

# The page's programs: (vertex file, fragment file, the #defines a shading adds), as the renderer's PROGRAMS.
PROGRAMS: dict[str, tuple[str, str, dict[str, str]]] = {
    "per_vertex": ("per_vertex.vert", "per_vertex.frag", {}),
    "flat": ("per_vertex.vert", "per_vertex.frag", {"FLAT_SHADING": ""}),
    "per_fragment": ("per_fragment.vert", "per_fragment.frag", {}),
    "unlit": ("unlit.vert", "unlit.frag", {}),
    "unlit_flat": ("unlit.vert", "unlit.frag", {"FLAT_SHADING": "1"}),
    "probe": ("per_fragment.vert", "probe.frag", {}),
}
_VERSION = "#version 330 core"

# What the page shows, in the export's language (each through _() when the page is made).
TEXT: dict[str, str] = {
    "terms": N_("Terms"),
    "shading": N_("Shading"),
    "per_vertex": N_("per vertex (Gouraud), as GL 1.x/2.1"),
    "flat": N_("flat (glShadeModel(GL_FLAT))"),
    "per_fragment": N_("per fragment (the equation per pixel)"),
    "material": N_("Material"),
    "object": N_("Object"),
    "front": N_("front"),
    "back": N_("back"),
    "light_model": N_("Light model"),
    "light": N_("Light {i}"),
    "enabled": N_("enabled"),
    "directional": N_("directional (w = 0)"),
    "no_cone": N_("no cone (c_rli = 180)"),
    "reset": N_("Reset to the lesson"),
    "reset_view": N_("Reset view"),
    "zoom_in": N_("Zoom in"),
    "zoom_out": N_("Zoom out"),
    "download": N_("Download preset"),
    "open": N_("Open preset…"),
    "keys": N_("Keys: 1–7 toggle emission, global ambient, ambient, diffuse, specular, attenuation, spot; Shift+1–5 "
               "solo one of the first five (again: back); Shift+6, Shift+7 show att_i or spot_i alone; 0 turns all "
               "on. Drag to turn the camera, scroll to zoom, click the object to see the equation there."),
    "probe_title": N_("The equation at the clicked point"),
    "probe_hint": N_("Click the object to see the equation with that point's numbers."),
    "probe_background": N_("That pixel shows the background: click the object."),
    "probe_per_fragment": N_("Computed by the page's per-fragment shader at this pixel: V and n interpolated, each "
                             "term drawn alone into a float target and read back."),
    "probe_blended": N_("The picture is drawn {shading}: its colour here blends the lit colours of the triangle's "
                        "vertices, so it can differ from c."),
    "shown": N_("shown"),
    "probe_no_float": N_("This browser cannot draw into float targets (WebGL2's EXT_color_buffer_float), which the "
                         "equation's numbers are read from; the picture, the keys and the panel work."),
    "no_webgl": N_("This page needs WebGL2, which this browser does not offer: use a current Chromium, Firefox or "
                   "Safari with hardware acceleration on, or open the lesson in Lighting Lab."),
    "not_preset": N_("Not opened: {name} is not a Lighting Lab preset ({reason}); the scene is unchanged."),
    "other_objects": N_("Not opened: {name} has other objects than this page draws; open it in Lighting Lab, or "
                        "export it as a page of its own. The scene is unchanged."),
    "opened": N_("Opened {name}."),
    "downloaded": N_("Saved as {name}: Lighting Lab opens it."),
    "off": N_("off: {terms}"),
    "solo": N_("solo: {term}"),
    "showing": N_("showing {factor} alone"),
    "local_viewer": N_("v_bs (local viewer)"),
    "two_side": N_("t_bs (two-sided)"),
    "back_suffix": N_(" (back)"),
}
# The names of the terms, as the app's panel writes them.
TERM_LABELS: dict[str, str] = {
    "emission": N_("emission e_cm"),
    "global_ambient": N_("global ambient a_cm*a_cs"),
    "ambient": N_("ambient"),
    "diffuse": N_("diffuse"),
    "specular": N_("specular"),
    "attenuation": N_("attenuation att_i"),
    "spot": N_("spot spot_i"),
}


class WebPageError(Exception):
    """The page cannot be made (a mesh file gone, a page over MAX_PAGE_BYTES): one line that says what to do."""


def es_source(file_name: str, defines: dict[str, str], folder: Path | None = None) -> str:
    """The GLSL ES 3.00 source of one of shaders/' files: its includes inlined, `#version 300 es` with high
    precision in place of `#version 330 core`, then the defines; everything else as the app compiles it.
    ES has no gl_PrimitiveID: the probe's triangle number (which the page does not read) is 0 there."""
    folder = shaders_dir() if folder is None else folder
    first, rest = shader_source(folder / file_name).rstrip("\n").split("\n", 1)
    if first.strip() != _VERSION:
        raise ValueError(f"{file_name} starts with {first!r}, not {_VERSION!r}")
    rest = rest.replace("float(gl_PrimitiveID)", "0.0")
    head = ["#version 300 es", "precision highp float;", "precision highp int;",
            *(f"#define {name} {value}".rstrip() for name, value in defines.items()), "#line 2 0"]
    return "\n".join(head) + "\n" + rest + "\n"


def es_programs() -> dict[str, dict[str, str]]:
    """Every program of the page as {"vertex": …, "fragment": …} GLSL ES 3.00 sources."""
    return {name: {"vertex": es_source(vertex, defines), "fragment": es_source(fragment, defines)}
            for name, (vertex, fragment, defines) in PROGRAMS.items()}


def _b64(array: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(array, dtype=dtype).tobytes()).decode("ascii")


def _column_major(matrix: np.ndarray) -> list[float]:
    return [float(v) for v in np.asarray(matrix, dtype=np.float64).T.reshape(16)]


def scene_data(scene: Scene) -> dict[str, object]:
    """What the page draws the scene from: its objects (mesh, vertex colours, model matrix and the object state a
    preset edited on the page cannot change) and their meshes, each mesh once. Raises WebPageError where an
    object's mesh file cannot be read."""
    meshes: list[dict[str, object]] = []
    mesh_index: dict[tuple[object, ...], int] = {}
    objects = []
    for item in scene.objects:
        key = geometry.shape_key(item.shape, scene.folder)
        try:
            mesh = geometry.object_mesh(item.shape, scene.folder)
        except (OSError, ValueError) as error:
            raise WebPageError(_("cannot read the mesh of {name}: {reason}").format(name=item.name or item.shape.kind,
                                                                                   reason=error)) from error
        if key not in mesh_index:
            mesh_index[key] = len(meshes)
            normals = mesh.normals if mesh.normals is not None else np.zeros_like(mesh.positions)
            meshes.append({"positions": _b64(mesh.positions, "<f4"), "normals": _b64(normals, "<f4"),
                           "indices": _b64(mesh.indices.reshape(-1), "<u4"),
                           "lines": isinstance(mesh, geometry.Lines)})
        colors = geometry.mesh_vertex_colors(mesh, item.vertex_color)
        objects.append({
            "name": item.name, "mesh": mesh_index[key], "colors": _b64(colors, "<f4"),
            "model": _column_major(model_matrix(item.transform)), "lighting": item.lighting,
            "normal_rule": NORMAL_RULES.index(item.transform.normals),
            "color_material": {"enabled": item.color_material.enabled, "face": item.color_material.face,
                               "mode": COLOR_MATERIAL_MODES.index(item.color_material.mode)},
            "faces": {"front_face": item.faces.front_face, "cull_face": item.faces.cull_face}})
    return {"objects": objects, "meshes": meshes}


def picture_size(scene: Scene) -> tuple[int, int]:
    """The picture's size without --size: the scene's viewport (a program's window), else 800x600."""
    viewport = scene.camera.viewport
    return (viewport[0], viewport[1]) if viewport is not None else DEFAULT_SIZE


def _font_face() -> str:
    """The app's Hangul font, inlined, first in the page's fonts: a Korean page reads on a machine without Korean
    fonts. First, not last: Chromium takes a Hangul syllable after a digit or a Latin letter from the system's
    fallback font before the page's later fonts, and draws it as a box where the system has no Korean."""
    data = base64.b64encode(FONT_PATH.read_bytes()).decode("ascii")
    family = "'Lighting Lab Hangul', system-ui, sans-serif"
    return ("@font-face{font-family:'Lighting Lab Hangul';src:url(data:font/ttf;base64," + data
            + ") format('truetype');}\n"
            + f"html, body, button, input, select {{font-family: {family};}}\n"
            + f"#panel .lil-gui {{--font-family: {family};}}\n")


def _script_json(value: object) -> str:
    """JSON safe inside a <script> element: no "</" can end it early."""
    return json.dumps(value, ensure_ascii=False, separators=(",", ":")).replace("</", "<\\/")


def page_html(scene: Scene, size: tuple[int, int], source_name: str = "lesson.json") -> str:
    """The page of `scene` (its canvas `size` in #figure, and the interactive page's first canvas), in the current
    language (app.core.i18n.set_language first). source_name: the preset's file name, for the download's name."""
    language = current_language()
    preset = json.loads(presets.dumps(scene, schema=""))
    preset.pop("$schema", None)
    data = {
        "preset": preset, "size": list(size), "lang": language,
        "source": Path(source_name).stem,
        "title": lesson_text(scene.name), "notes": lesson_text(scene.notes),
        "text": {key: _(message) for key, message in TEXT.items()},
        "terms": {key: _(message) for key, message in TERM_LABELS.items()},
        "ranges": {"shininess": SHININESS_RANGE, "spot_exponent": SPOT_EXPONENT_RANGE,
                   "spot_cutoff": [0.0, SPOT_CUTOFF_MAX_CONE], "no_cone": SPOT_CUTOFF_NONE, "lights": MAX_LIGHTS},
        "programs": es_programs(),
        **scene_data(scene),
    }
    style = (WEB_DIR / "vendor" / "lil-gui.min.css").read_text(encoding="utf-8") + "\n" + \
        (WEB_DIR / "page.css").read_text(encoding="utf-8")
    if language == "ko":
        style += _font_face()
    template = (WEB_DIR / "page.html").read_text(encoding="utf-8")
    parts = {
        "{{lang}}": html.escape(language),
        "{{title}}": html.escape(" · ".join((lesson_text(scene.name) or _("Untitled"), _("Lighting Lab")))),
        "{{style}}": style.replace("</", "<\\/"),
        "{{licence}}": (WEB_DIR / "vendor" / "lil-gui-LICENSE.md").read_text(encoding="utf-8").replace("--", "- -"),
        "{{library}}": (WEB_DIR / "vendor" / "lil-gui.umd.min.js").read_text(encoding="utf-8").replace("</", "<\\/"),
        "{{data}}": _script_json(data),
        "{{script}}": (WEB_DIR / "page.js").read_text(encoding="utf-8"),
    }
    return re.sub(r"\{\{[a-z]+\}\}", lambda match: parts[match.group(0)], template)


def write_page(scene: Scene, path: str | Path, size: tuple[int, int], source_name: str = "lesson.json") -> int:
    """Write the page of `scene` to `path` atomically (never half-written); its size in bytes. Raises
    WebPageError (the page would be over MAX_PAGE_BYTES, or a mesh cannot be read) and OSError."""
    data = page_html(scene, size, source_name).encode("utf-8")
    if len(data) > MAX_PAGE_BYTES:
        raise WebPageError(_("the page would be {size:.1f} MB, over the {limit} MB a page may be; lower the "
                             "objects' tessellation or use fewer mesh files").format(
                                 size=len(data) / 1e6, limit=MAX_PAGE_BYTES // 1_000_000))
    atomic_write_bytes(Path(path), data)
    return len(data)


@dataclass(frozen=True)
class PackEntry:
    """One lesson of a pack: its preset file, its scene and its page's file name."""

    path: Path
    scene: Scene
    page: str


def pack_entries(folder: Path) -> list[PackEntry]:
    """The presets of `folder` in name order, each with its page's name (the preset's, .html). Raises
    presets.PresetError for the first broken one, and WebPageError for a folder without presets."""
    files = presets.preset_files(folder)
    if not files:
        raise WebPageError(_("{folder} holds no preset (.json) to export").format(folder=folder))
    return [PackEntry(path, presets.load(path), path.with_suffix(".html").name) for path in files]


def index_html(entries: Sequence[PackEntry], thumbnails: Sequence[bytes]) -> str:
    """The pack's index page: each lesson's picture (PNG bytes, inlined) and title, linking to its page."""
    language = current_language()
    cards = []
    for entry, png in zip(entries, thumbnails, strict=True):
        title = html.escape(lesson_text(entry.scene.name) or entry.path.stem)
        picture = base64.b64encode(png).decode("ascii")
        cards.append(f'<a class="card" href="{html.escape(entry.page)}"><img alt="" src="data:image/png;base64,'
                     f'{picture}"><span>{title}</span></a>')
    style = (WEB_DIR / "index.css").read_text(encoding="utf-8")
    if language == "ko":
        style += _font_face()
    heading = html.escape(_("Lighting Lab: the lessons"))
    return (f'<!DOCTYPE html>\n<html lang="{html.escape(language)}"><head><meta charset="utf-8">'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"><title>{heading}</title>'
            f"<style>{style}</style></head><body><h1>{heading}</h1><p>"
            + html.escape(_("Each lesson is one page that works offline: open it, drag to turn the camera, move the "
                            "sliders, click the object to see the equation there."))
            + '</p><div class="cards">' + "".join(cards) + "</div></body></html>\n")


def write_pack(folder: Path, output: Path, size: tuple[int, int] | None,
               picture: Callable[[Scene, tuple[int, int]], bytes]) -> list[Path]:
    """Every preset of `folder` as a page in `output` (made if missing), and index.html with their pictures
    (`picture(scene, size)`: PNG bytes); the pages written, index last. Nothing is written if a preset is broken."""
    entries = pack_entries(folder)
    pages = [(entry, page_html(entry.scene, size or picture_size(entry.scene), entry.path.name).encode("utf-8"))
             for entry in entries]
    for entry, data in pages:
        if len(data) > MAX_PAGE_BYTES:
            raise WebPageError(_("the page of {name} would be {size:.1f} MB, over the {limit} MB a page may be"
                                 ).format(name=entry.path.name, size=len(data) / 1e6,
                                          limit=MAX_PAGE_BYTES // 1_000_000))
    thumbnails = [picture(entry.scene, (240, 180)) for entry in entries]
    output.mkdir(parents=True, exist_ok=True)
    written = []
    for entry, data in pages:
        atomic_write_bytes(output / entry.page, data)
        written.append(output / entry.page)
    atomic_write_bytes(output / "index.html", index_html(entries, thumbnails).encode("utf-8"))
    return [*written, output / "index.html"]
