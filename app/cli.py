"""The `lighting-lab` command: open the app, `render` a preset to PNG headless, `probe` one pixel of it, `export`
it as C or GLSL, or `import` a GL program's frame as a preset.

    lighting-lab [PRESET.json] [--lang en|ko]
    lighting-lab render PRESET.json -o OUT.png [--size WxH] [--shading flat|per_vertex|per_fragment]
        [--view decomposition|clamp|split|compare|student-rule|phong] [--against B.json] [--split 0.5]
        [--phong-variant half|reflection|half-clamped|reflection-clamped|gl] [--beside] [--per-light] [--wipe]
    lighting-lab probe PRESET.json --pixel X,Y [--size WxH] [--shading flat|per_vertex|per_fragment] [--json]
    lighting-lab export PRESET.json (--c OUT.c [--size WxH] | --c-snippet [OUT] | --glsl DIR [--size WxH])
    lighting-lab import [-o OUT.json] [--frame N] [--timeout S] -- PROGRAM [ARGS…]   (or: import TRACE.trace)

Bad input gets one line on stderr and exit status 2; a missing GL or display gets one line and 1, and so
does a probed pixel that shows the background. Every message is one line, with line breaks in file names
escaped; a preset or an output that is not a regular file (a FIFO, a device, a folder) is refused.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from app import __version__
from app.core.equations import PHONG_VARIANTS
from app.core.files import is_symlink_loop, kind_of, one_line
from app.core.i18n import LANGUAGES, _, choose_language, set_language
from app.core.model import SHADINGS
from app.core.views_state import FIGURE_VIEWS

if TYPE_CHECKING:
    import numpy as np

    from app.core.model import Scene
    from app.gpu.renderer import Renderer

EXIT_BAD_INPUT = 2
EXIT_NO_GL = 1
EXIT_OFF_THE_OBJECT = 1
MAX_IMAGE_SIDE = 16384


class _OneLineParser(argparse.ArgumentParser):
    """argparse, but an error is one line (no usage dump) and exits with status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, one_line(f"{self.prog}: {message} (see {self.prog} --help)") + "\n")


def _say(command: str, message: str) -> None:
    """One line on stderr: `lighting-lab render: message`, line breaks in file names escaped."""
    print(one_line(f"lighting-lab {command}: {message}"), file=sys.stderr)


def _output_problem(output: Path) -> str | None:
    """Why `render -o OUTPUT` cannot write there, or None: the PNG replaces only a regular file, never a
    FIFO, device or folder (nor a symbolic link loop)."""
    if not output.parent.is_dir():
        return _("the folder '{folder}' for {name} does not exist; create it first").format(
            folder=output.parent, name=output.name)
    try:
        kind = kind_of(os.stat(output).st_mode)
    except FileNotFoundError:
        return None
    except OSError as error:
        if is_symlink_loop(error):
            return _("'{path}' is a symbolic link loop (the link leads back to itself); remove it or give another "
                     "name").format(path=output)
        return _("cannot check '{path}' ({reason}); give another file name").format(
            path=output, reason=error.strerror or error)
    if kind is not None:
        return _("'{path}' is {kind}, not a file that a PNG can replace; give a file name such as out.png").format(
            path=output, kind=kind)
    return None


def _png_name_problem(output: Path) -> str | None:
    """Why `render -o OUTPUT` refuses the name: the picture is a PNG, so the name ends in .png."""
    if output.suffix.lower() == ".png":
        return None
    return _("'{name}' does not end in .png, but the picture is written as a PNG; give a name such as "
             "{stem}.png").format(name=output.name, stem=output.stem or "out")


def _integer(text: str) -> int | None:
    """A whole number with an optional minus sign ("-5"), else None."""
    return int(text) if text.removeprefix("-").isdigit() else None


def _image_size(text: str) -> tuple[int, int]:
    width_text, sep, height_text = text.lower().partition("x")
    width, height = _integer(width_text), _integer(height_text)
    if not sep or width is None or height is None:
        raise argparse.ArgumentTypeError(_("size '{text}' is not WIDTHxHEIGHT, e.g. 800x600").format(text=text))
    size = width, height
    if not all(1 <= side <= MAX_IMAGE_SIDE for side in size):
        raise argparse.ArgumentTypeError(_("size '{text}': each side must be 1–{largest} pixels").format(
            text=text, largest=MAX_IMAGE_SIDE))
    return size


def _pixel(text: str) -> tuple[int, int]:
    x_text, sep, y_text = text.replace(" ", "").partition(",")
    x, y = _integer(x_text), _integer(y_text)
    if not sep or x is None or y is None:
        raise argparse.ArgumentTypeError(
            _("pixel '{text}' is not X,Y (X right, Y down from the top-left), e.g. 400,300").format(text=text))
    if x < 0 or y < 0:
        raise argparse.ArgumentTypeError(_("pixel '{text}': X and Y count from 0 at the top-left pixel, so neither "
                                           "is negative; e.g. 0,0 or 400,300").format(text=text))
    return x, y


DASHED_VALUES = ("--size", "--pixel")  # options whose value may start with "-" ("-1,5"), which argparse would
# take for an option ("expected one argument"): the value is kept, and its check says what is wrong with it


def _dashed_values(argv: Sequence[str]) -> list[str]:
    """argv with `--pixel -1,5` as `--pixel=-1,5`, so that the value reaches its own check."""
    joined: list[str] = []
    for arg in argv:
        if joined and joined[-1] in DASHED_VALUES and arg[:1] == "-" and arg[1:2].isdigit():
            joined[-1] = f"{joined[-1]}={arg}"
        else:
            joined.append(arg)
    return joined


def _add_language(parser: argparse.ArgumentParser, what: str) -> None:
    parser.add_argument("--lang", choices=LANGUAGES, metavar="|".join(LANGUAGES),
                        help=f"the language of {what}: " + ", ".join(f"{code} ({name})" for code, name in
                                                                     LANGUAGES.items())
                        + "; default: the system locale (LANGUAGE, LC_ALL, LC_MESSAGES, LANG), else English")


def _use_language(requested: str | None) -> None:
    """--lang, else the system locale: the headless commands keep no settings of their own."""
    set_language(choose_language(requested, None, os.environ))


def _language_before_parsing(argv: Sequence[str]) -> None:
    """The language of the messages argparse gives while it parses (a bad --size or --pixel), from
    `--lang X` or `--lang=X` wherever it stands, else the system locale; a language not shipped is left for
    argparse to refuse."""
    requested = None
    for index, arg in enumerate(argv):
        if arg == "--lang" and index + 1 < len(argv):
            requested = argv[index + 1]
        elif arg.startswith("--lang="):
            requested = arg.partition("=")[2]
    if requested is not None and requested.strip().lower() not in LANGUAGES:
        requested = None
    _use_language(requested)


def _render_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab render",
        description="Render a preset to an RGB PNG without opening a window (headless, through EGL). "
                    "Pixels are the clamped lit colours, with no gamma step.")
    parser.add_argument("preset", help="the preset file (.json) to render")
    parser.add_argument("-o", "--output", required=True, help="the PNG file to write")
    parser.add_argument("--size", type=_image_size, metavar="WxH",
                        help="image size in pixels (default: the scene's viewport, else 800x600)")
    parser.add_argument("--shading", choices=SHADINGS,
                        help="override the preset's shading mode (flat and per_vertex are what GL 1.x/2.1 "
                             "draws, with glShadeModel(GL_FLAT) and GL_SMOOTH)")
    parser.add_argument("--view", choices=FIGURE_VIEWS,
                        help="a figure instead of the plain picture: decomposition (the terms adding up), clamp "
                             "(the pixels the clamp changes), split (per vertex | per fragment), compare (PRESET "
                             "as A against --against B), student-rule (f_i keyed on n⊙ĥ_i, wrong), phong (the "
                             "textbook formula). student-rule, phong and clamp write one picture at --size, "
                             "over the same camera as the plain render, unless --beside")
    parser.add_argument("--against", metavar="B.json", help="compare: the preset drawn as B")
    parser.add_argument("--split", type=_fraction, default=0.5, metavar="0.5",
                        help="split (and compare --wipe): the divider, 0–1 of the width (default 0.5)")
    parser.add_argument("--phong-variant", choices=PHONG_VARIANTS, default="half",
                        help="phong: the half vector H or the reflection vector R·V, f_att clamped to 1 or not; "
                             "gl keeps every GL addition (default half: the textbook formula)")
    parser.add_argument("--beside", action="store_true",
                        help="student-rule, phong, clamp, split: the labelled figure beside GL's picture (or with "
                             "the difference) instead of the picture alone")
    parser.add_argument("--per-light", action="store_true", help="decomposition: each light's terms apart")
    parser.add_argument("--wipe", action="store_true", help="compare: one picture wiped from A to B at --split")
    _add_language(parser, "the figures' words")
    return parser


def _fraction(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        message = _("'{text}' is not a number from 0 to 1, e.g. 0.5").format(text=text)
        raise argparse.ArgumentTypeError(message) from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(_("{text} is outside 0–1; 0 is the left edge, 1 the right").format(text=text))
    return value


def _probe_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab probe",
        description="The lighting equation taken apart at one pixel of a preset's picture (headless, through "
                    "EGL): every term, every light's factors raw and clamped, the sums before and after the "
                    "clamp, and the colour the picture shows there. Per vertex it also shows the three "
                    "vertices' colours and weights the pixel is interpolated from; flat, the three vertices' "
                    "colours and which one (the last) the whole triangle takes.")
    parser.add_argument("preset", help="the preset file (.json) to probe")
    parser.add_argument("--pixel", type=_pixel, required=True, metavar="X,Y",
                        help="the pixel: X right, Y down from the top-left, as in the PNG that render writes "
                             "at the same --size")
    parser.add_argument("--size", type=_image_size, metavar="WxH",
                        help="picture size in pixels (default: the scene's viewport, else 800x600, as render's)")
    parser.add_argument("--shading", choices=SHADINGS,
                        help="override the preset's shading mode (flat and per_vertex are what GL 1.x/2.1 "
                             "draws, with glShadeModel(GL_FLAT) and GL_SMOOTH)")
    parser.add_argument("--json", action="store_true",
                        help="print every number as JSON, keyed by its symbol")
    _add_language(parser, "the text output (the JSON keys are symbols and stay as they are)")
    return parser


def _export_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab export",
        description="Write a preset as OpenGL 1.x/2.1 C code: the glLight/glMaterial/glLightModel calls that set "
                    "what differs from GL's defaults, each commented with its spec symbol (--c-snippet), or a "
                    "complete GLFW 3 program that draws the preset's per-vertex picture with fixed-function "
                    "lighting (--c), or a GLSL 330 vertex/fragment pair that computes its lighting per fragment, "
                    "specialised to it (--glsl), or the lesson as one self-contained web page (--html), or a "
                    "folder of lessons as pages with an index (--html-pack). Only --html-pack's pictures need GL.")
    parser.add_argument("preset", help="the preset file (.json) to export; with --html-pack, a folder of presets")
    what = parser.add_mutually_exclusive_group(required=True)
    what.add_argument("--c", metavar="OUT.c", help="write a complete C program (build and run: see its first lines)")
    what.add_argument("--c-snippet", nargs="?", const="-", metavar="OUT",
                      help="write the lighting calls as one C function (to standard output without OUT)")
    what.add_argument("--glsl", metavar="DIR",
                      help="write the preset's per-fragment lighting as a GLSL 330 pair specialised to it: "
                           "DIR/lighting.vert and DIR/lighting.frag, or a pair per object (DIR/object0.vert …) for "
                           "several objects (DIR is made if missing); it draws what render --shading per_fragment "
                           "draws at --size")
    what.add_argument("--html", metavar="OUT.html",
                      help="write the lesson as one web page that works offline in any browser with WebGL2: the 3D "
                           "view, the notes, the term switches and keys, the panel, and the equation at a clicked "
                           "point; OUT.html#figure shows the picture alone at --size")
    what.add_argument("--html-pack", metavar="DIR",
                      help="write every preset of the folder as a page in DIR (made if missing) and DIR/index.html "
                           "with their pictures and titles")
    parser.add_argument("--size", type=_image_size, metavar="WxH",
                        help="with --c, the program's window size (default: the scene's viewport, else 800x600, as "
                             "render's; the program also takes --size WxH); with --glsl, the exported shaders' "
                             "aspect ratio; with --html and --html-pack, the picture's size in #figure")
    _add_language(parser, "its messages (the code it writes is commented in English, with the spec's symbols)")
    return parser


def _main_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab",
        description="Lighting Lab: the OpenGL 1.x/2.1 lighting equation, term by term.",
        epilog="commands without a window:\n" + "\n".join(
            f"  {name:<8} {summary} (lighting-lab {name} --help)" for name, (summary, _) in COMMANDS.items()),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("preset", nargs="?", help="a preset to open (default: the last session)")
    parser.add_argument("--version", action="version", version=f"lighting-lab {__version__}")
    _add_language(parser, "the app (View > Language changes it, and remembers it)")
    return parser


def render_command(argv: Sequence[str]) -> int:
    from app.core import presets

    args = _render_parser().parse_args(_dashed_values(argv))
    _use_language(args.lang)
    output = Path(args.output)
    problem = _output_problem(output) or _png_name_problem(output)
    if problem is not None:
        _say("render", problem)
        return EXIT_BAD_INPUT
    if (args.view == "compare") != (args.against is not None):
        _say("render", _("--against B.json goes with --view compare, and --view compare needs it"))
        return EXIT_BAD_INPUT
    try:
        scene = presets.load(args.preset)
        against = presets.load(args.against) if args.against is not None else None
    except presets.PresetError as error:
        _say("render", str(error))
        return EXIT_BAD_INPUT
    args.size = args.size or picture_size(scene)

    from app.core.files import write_png
    from app.gpu.offscreen import headless_renderer, render_image
    from app.gpu.renderer import RendererError

    try:
        with headless_renderer() as renderer:
            if args.view is None:
                pixels = render_image(renderer, scene, args.size, args.shading)
            else:
                pixels = _figure(renderer, args, scene, against)
    except RendererError as error:
        _say("render", str(error))
        return EXIT_NO_GL
    try:
        write_png(pixels, output)  # refuses a FIFO or device swapped in while it rendered, too
    except OSError as error:
        _say("render", _("cannot write {path}: {reason}").format(path=output, reason=error.strerror or error))
        return EXIT_BAD_INPUT
    return 0


def picture_size(scene: Scene) -> tuple[int, int]:
    """The picture's size without --size: the scene's viewport (a program's window), else 800x600."""
    from app.core.web_page import picture_size as scene_picture_size

    return scene_picture_size(scene)


def _figure(renderer: Renderer, args: argparse.Namespace, scene: Scene, against: Scene | None) -> np.ndarray:
    """The --view figure as an (H, W, 3) uint8 array."""
    from app.core.state import Lens
    from app.core.views_state import CompareOptions, DecompositionOptions, SplitOptions
    from app.gpu import figures

    lens = Lens(show_lights=False, shading=args.shading)
    size = args.size
    with figures.Figures(renderer) as draw:
        if args.view == "decomposition":
            options = DecompositionOptions(per_light=args.per_light)
            return figures.decomposition_figure(draw.decomposition(scene, size, lens, options))
        if args.view == "clamp":
            overlay = draw.clamp_overlay(scene, size, lens)
            if not args.beside:
                return overlay.image
            return figures.clamp_figure(draw.image(scene, size, lens), overlay)
        if args.view == "split":
            split = SplitOptions(position=args.split)
            picture, comparison = draw.split(scene, size, lens, split)
            return figures.split_figure(picture, comparison, split) if args.beside else picture
        if args.view == "compare":
            assert against is not None
            comparison, differences = draw.compare(scene, against, size, lens)
            mode = CompareOptions(mode="wipe" if args.wipe else "beside", wipe=args.split)
            return figures.compare_figure(comparison, differences, mode)
        if args.view == "student-rule":
            comparison = draw.student_rule(scene, size, lens)
            return figures.student_rule_figure(comparison) if args.beside else comparison.b
        phong = PHONG_VARIANTS[args.phong_variant]
        comparison = draw.phong(scene, size, lens, phong)
        return figures.phong_figure(comparison, phong) if args.beside else comparison.b


def probe_command(argv: Sequence[str]) -> int:
    from app.core import analysis, presets

    args = _probe_parser().parse_args(_dashed_values(argv))
    _use_language(args.lang)
    try:
        scene = presets.load(args.preset)
    except presets.PresetError as error:
        _say("probe", str(error))
        return EXIT_BAD_INPUT
    args.size = args.size or picture_size(scene)
    (width, height), (x, y) = args.size, args.pixel
    if not (x < width and y < height):
        _say("probe", _("pixel {x},{y} is outside the {width}x{height} picture; use X 0–{last_x} and Y 0–{last_y}"
                        ).format(x=x, y=y, width=width, height=height, last_x=width - 1, last_y=height - 1))
        return EXIT_BAD_INPUT
    shading = args.shading or scene.view.shading

    from app.core.camera import fitted_size
    from app.gpu.offscreen import headless_renderer, render_image
    from app.gpu.renderer import RendererError

    try:
        with headless_renderer() as renderer:
            shown = render_image(renderer, scene, args.size, shading)[y, x]
            fitted = fitted_size(args.size, scene.camera.viewport)  # where render_image drew the scene
            left, top = (width - fitted[0]) // 2, (height - fitted[1]) // 2
            hit = renderer.probe_hit(scene, fitted, (x - left, y - top))
    except RendererError as error:
        _say("probe", str(error))
        return EXIT_NO_GL
    if hit is None:
        _say("probe", _("pixel {x},{y} of the {width}x{height} picture shows the background, not the object; "
                        "pick a pixel on the object").format(x=x, y=y, width=width, height=height))
        return EXIT_OFF_THE_OBJECT
    several = len(scene.objects) > 1
    lit = analysis.object_scene(scene, hit.object)  # the state of the object at the pixel
    readout = analysis.readout(lit, hit.position, hit.normal, hit.face)
    blend = analysis.pixel_blend(lit, shading, hit.triangle, hit.position, hit.face)
    if args.json:
        modelview = analysis.object_modelview(scene, hit.object)
        report = {"preset": args.preset, "size": [width, height], "pixel": [x, y], "shading": shading,
                  **({"object": hit.object, "M (rows)": modelview.tolist()} if several else {}),
                  **analysis.as_json(readout), "shown": [int(v) / 255.0 for v in shown]}
        if blend is not None:
            report["blend"] = analysis.blend_json(blend)
        print(json.dumps(report, ensure_ascii=False, indent=2))
    else:
        lines = analysis.text_lines(readout, shading)
        if several:  # which object, and its modelview, after the point's line
            lines[1:1] = analysis.object_lines(scene, hit.object)
        if blend is not None:
            lines += analysis.blend_lines(blend)
        print("\n".join(lines + analysis.shown_lines(readout, shown, blend)))
    return 0


def export_command(argv: Sequence[str]) -> int:
    from app.core import export_c, presets
    from app.core.files import NotARegularFile, atomic_write_bytes

    args = _export_parser().parse_args(_dashed_values(argv))
    _use_language(args.lang)
    if args.size is not None and args.c_snippet is not None:
        _say("export", _("--size goes with --c or --glsl: the calls of --c-snippet have no window or aspect; "
                         "leave --size out"))
        return EXIT_BAD_INPUT
    if args.html_pack is not None:
        return _export_pack(args)
    try:
        scene = presets.load(args.preset)
    except presets.PresetError as error:
        _say("export", str(error))
        return EXIT_BAD_INPUT
    size = args.size or picture_size(scene)
    if args.html is not None:
        return _export_page(scene, Path(args.html), size, Path(args.preset).name)
    if args.glsl is not None:
        from app.core import export_glsl

        try:
            export_glsl.write_glsl(scene, args.glsl, size)
        except export_glsl.GlslExportError as error:
            _say("export", str(error))
            return EXIT_BAD_INPUT
        return 0
    if args.c is not None:
        output, text = args.c, export_c.c_program(scene, size)
    else:
        output, text = args.c_snippet, export_c.c_snippet(scene)
    if output == "-":
        sys.stdout.flush()
        sys.stdout.buffer.write(text.encode("utf-8"))  # UTF-8 whatever the locale, as in the file
        sys.stdout.buffer.flush()
        return 0
    path = Path(output)
    if not path.parent.is_dir():
        _say("export", _("the folder '{folder}' for {name} does not exist; create it first").format(
            folder=path.parent, name=path.name))
        return EXIT_BAD_INPUT
    try:
        atomic_write_bytes(path, text.encode("utf-8"))
    except NotARegularFile as error:
        _say("export", _("'{path}' is {kind}, not a file that C code can replace; give a file name such as "
                         "scene.c").format(path=path, kind=error.kind))
        return EXIT_BAD_INPUT
    except OSError as error:
        _say("export", _("cannot write {path}: {reason}").format(path=path, reason=error.strerror or error))
        return EXIT_BAD_INPUT
    return 0


def _export_page(scene: Scene, output: Path, size: tuple[int, int], source_name: str) -> int:
    from app.core import web_page

    problem = _output_problem(output)
    if problem is None and output.suffix.lower() not in (".html", ".htm"):
        problem = _("{name} does not end in .html; give a page's name such as lesson.html").format(name=output.name)
    if problem is not None:
        _say("export", problem)
        return EXIT_BAD_INPUT
    try:
        web_page.write_page(scene, output, size, source_name)
    except web_page.WebPageError as error:
        _say("export", str(error))
        return EXIT_BAD_INPUT
    except OSError as error:
        _say("export", _("cannot write {path}: {reason}").format(path=output, reason=error.strerror or error))
        return EXIT_BAD_INPUT
    return 0


def _export_pack(args: argparse.Namespace) -> int:
    from app.core import presets, web_page

    folder, output = Path(args.preset), Path(args.html_pack)
    if not folder.is_dir():
        _say("export", _("{folder} is not a folder; --html-pack takes a folder of presets, such as "
                         "presets/lessons").format(folder=folder))
        return EXIT_BAD_INPUT
    if output.exists() and not output.is_dir():
        _say("export", _("{path} is not a folder; give a folder for the pages (it is made if missing)").format(
            path=output))
        return EXIT_BAD_INPUT

    from app.core.files import png_bytes
    from app.gpu.offscreen import headless_renderer, render_image
    from app.gpu.renderer import RendererError

    try:
        with headless_renderer() as renderer:
            web_page.write_pack(folder, output, args.size,
                                lambda scene, size: png_bytes(render_image(renderer, scene, size)))
    except presets.PresetError as error:
        _say("export", str(error))
        return EXIT_BAD_INPUT
    except web_page.WebPageError as error:
        _say("export", str(error))
        return EXIT_BAD_INPUT
    except RendererError as error:
        _say("export", str(error))
        return EXIT_NO_GL
    except OSError as error:
        _say("export", _("cannot write in {path}: {reason}").format(path=output, reason=error.strerror or error))
        return EXIT_BAD_INPUT
    return 0


def _import_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab import",
        description=_("Run a GL 1.x program under apitrace, take one frame (default the first: its drawing up to "
                      "the first SwapBuffers, or glFlush/glFinish where it is single-buffered), stop the program "
                      "and write the frame as a preset, each captured mesh an OBJ file beside it. Or import a "
                      "trace made by apitrace trace. What the scene cannot carry is named on stderr, one line "
                      "each, and in the preset's notes."),
        usage="lighting-lab import [-o OUT.json] [--frame N] [--timeout S] -- PROGRAM [ARGS…]\n"
              "       lighting-lab import TRACE.trace [-o OUT.json] [--frame N]")
    parser.add_argument("-o", "--output", default=None,
                        help=_("the preset to write (default: the program's or trace's name, .json, here)"))
    parser.add_argument("--frame", type=int, default=1, help=_("which frame, from 1 (default 1)"))
    parser.add_argument("--timeout", type=float, default=30.0,
                        help=_("seconds the program may take to finish the frame (default 30)"))
    parser.add_argument("trace", nargs="?", default=None,
                        help=_("a .trace file made by apitrace trace (instead of a program after --)"))
    parser.add_argument("--lang", choices=LANGUAGES, default=None, help=argparse.SUPPRESS)
    return parser


def import_command(argv: Sequence[str]) -> int:
    from app import gl_import

    argv = list(argv)
    split = argv.index("--") if "--" in argv else len(argv)
    command = argv[split + 1:]
    args = _import_parser().parse_args(argv[:split])
    _use_language(args.lang)
    if bool(command) == (args.trace is not None):
        _say("import", _("give a program after -- (lighting-lab import -o scene.json -- ./program) or a .trace "
                         "file (lighting-lab import program.trace -o scene.json), one of the two"))
        return EXIT_BAD_INPUT
    if args.timeout <= 0:
        _say("import", _("--timeout {value}: give a number of seconds above 0").format(value=args.timeout))
        return EXIT_BAD_INPUT
    is_trace = args.trace is not None
    source = args.trace if is_trace else command[0]
    output = Path(args.output or f"{Path(source).stem}.json")
    if output.suffix != ".json":
        _say("import", _("-o {name}: the preset's name must end in .json").format(name=output))
        return EXIT_BAD_INPUT
    if not (output.parent if str(output.parent) else Path(".")).is_dir():
        _say("import", _("the folder '{folder}' for {name} does not exist; create it first").format(
            folder=output.parent, name=output.name))
        return EXIT_BAD_INPUT
    try:
        if is_trace:
            result = gl_import.import_trace(Path(args.trace), output, args.frame)
        else:
            result = gl_import.import_program(command, output, args.frame, args.timeout)
    except gl_import.GLImportError as error:
        _say("import", str(error))
        return EXIT_BAD_INPUT
    for line in result.not_carried:
        _say("import", _("not carried: {what}").format(what=line))
    return 0


# The commands without a window, as --help lists them: name -> (summary, what runs it).
COMMANDS: dict[str, tuple[str, Callable[[Sequence[str]], int]]] = {
    "render": ("render a preset to PNG", render_command),
    "probe": ("the equation at one pixel of a preset's picture", probe_command),
    "export": ("write a preset as OpenGL 1.x/2.1 C code or a GLSL 330 shader pair", export_command),
    "import": ("a GL program's frame (run under apitrace) or a trace as a preset", import_command),
}


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    _language_before_parsing(argv)
    if argv and argv[0] in COMMANDS:
        try:
            return COMMANDS[argv[0]][1](argv[1:])
        except BrokenPipeError:
            # The reader went away (`lighting-lab probe … | head`): what it wanted it had; no traceback, and no
            # second one from Python flushing stdout at exit.
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 0
    args = _main_parser().parse_args(argv)
    from app.ui.host import run_app

    return run_app(args.preset, language=args.lang)
