"""The `lighting-lab` command: open the app, `render` a preset to PNG headless, `probe` one pixel of it, `export`
it as C, GLSL or a web page, `import` a GL program's frame as a preset, or print a `challenge` round as a worksheet
and score answers to it.

    lighting-lab [PRESET.json] [--lang en|ko]
    lighting-lab render PRESET.json -o OUT.png [--size WxH] [--shading flat|per_vertex|per_fragment]
        [--view decomposition|clamp|split|compare|student-rule|phong] [--against B.json] [--split 0.5]
        [--phong-variant half|reflection|half-clamped|reflection-clamped|gl] [--beside] [--per-light] [--wipe]
    lighting-lab probe PRESET.json --pixel X,Y [--size WxH] [--shading flat|per_vertex|per_fragment] [--json]
    lighting-lab export PRESET.json (--c OUT.c [--size WxH] | --c-snippet [OUT] | --glsl DIR [--size WxH]
        | --html OUT.html [--size WxH] [--lang en|ko])
    lighting-lab export FOLDER --html-pack DIR [--size WxH] [--lang en|ko]
    lighting-lab import [-o OUT.json] [--frame N] [--timeout S] -- PROGRAM [ARGS…]   (or: import TRACE.trace)
    lighting-lab challenge --list
    lighting-lab challenge SET [--level L] [--seed S] --sheet OUT.pdf --key KEY.json
    lighting-lab challenge SET [--level L] --seed S --check ANSWERS.json [--json]

Bad input gets one line on stderr and exit status 2; a missing GL or display gets one line and 1, and so
does a probed pixel that shows the background. Every message is one line, with line breaks in file names
escaped; a preset or an output that is not a regular file (a FIFO, a device, a folder) is refused.
"""

from __future__ import annotations

import argparse
import contextlib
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

    from app.core.challenges import ChallengeSet, Pictures
    from app.core.lighting import Equation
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


def _output_problem(output: Path, not_a_file: str | None = None) -> str | None:
    """Why `render -o OUTPUT` cannot write there, or None: the PNG replaces only a regular file, never a
    FIFO, device or folder (nor a symbolic link loop). `not_a_file`: the message (with {path} and {kind}) for a
    file of another kind than a PNG."""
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
        return (not_a_file or _("'{path}' is {kind}, not a file that a PNG can replace; give a file name such as "
                                "out.png")).format(path=output, kind=kind)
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
            f"  {name:<9} {summary} (lighting-lab {name} --help)" for name, (summary, _) in COMMANDS.items()),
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
    except (presets.PresetError, web_page.WebPageError) as error:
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


def _challenge_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab challenge",
        description="Practice without the window: list the challenge sets, write a round of one as a printable "
                    "worksheet (PDF) with its answer key (JSON), or score a file of answers in the key's shape. "
                    "The same set, level and seed always give the same round.",
        usage="lighting-lab challenge --list\n"
              "       lighting-lab challenge SET [--level L] [--seed S] --sheet OUT.pdf --key KEY.json\n"
              "       lighting-lab challenge SET [--level L] --seed S --check ANSWERS.json [--json]")
    parser.add_argument("set", nargs="?", metavar="SET",
                        help="a challenge set's id (see --list) or the path of a challenge set file (.json)")
    parser.add_argument("--list", action="store_true", help="print the shipped sets' ids, one a line")
    parser.add_argument("--level", type=_whole_number, default=1, metavar="L", help="the level, from 1 (default 1)")
    parser.add_argument("--seed", type=_whole_number, default=None, metavar="S",
                        help="which round: the same seed gives the same challenges (default 1 for --sheet; "
                             "--check needs the sheet's)")
    parser.add_argument("--sheet", metavar="OUT.pdf", help="write the round as an A4 worksheet (needs GL)")
    parser.add_argument("--key", metavar="KEY.json", help="write the round's answer key, with --sheet")
    parser.add_argument("--check", metavar="ANSWERS.json",
                        help="score answers in the key's shape (match challenges are drawn, so they need GL)")
    parser.add_argument("--json", action="store_true", help="with --check, print the score as JSON")
    _add_language(parser, "the worksheet and the messages")
    return parser


def _whole_number(text: str) -> int:
    number = _integer(text)
    if number is None or number < 0:
        raise argparse.ArgumentTypeError(_("'{text}' is not a whole number of 0 or more").format(text=text))
    return number


MAX_ANSWERS_BYTES = 1_000_000  # an answers file: a key is a few kilobytes


def challenge_command(argv: Sequence[str]) -> int:
    from app.core import challenges

    args = _challenge_parser().parse_args(argv)
    _use_language(args.lang)
    problem = _challenge_usage_problem(args)
    if problem is not None:
        _say("challenge", problem)
        return EXIT_BAD_INPUT
    try:
        if args.list:
            print("\n".join(challenge_set.id for challenge_set in challenges.shipped_sets()))
            return 0
        challenge_set = challenges.find_set(args.set)
        if args.check is not None:
            return _check_answers(challenge_set, args.level, args.seed, Path(args.check), args.json)
        return _write_sheet(challenge_set, args.level, 1 if args.seed is None else args.seed, Path(args.sheet),
                            Path(args.key))
    except challenges.ChallengeError as error:
        _say("challenge", str(error))
        return EXIT_BAD_INPUT


def _challenge_usage_problem(args: argparse.Namespace) -> str | None:
    """Which of the three forms the options do not make, or None."""
    writes = args.sheet is not None or args.key is not None
    if args.list:
        if args.set is not None or writes or args.check is not None or args.json:
            return _("--list takes nothing else; give it alone")
        return None
    if args.set is None:
        return _("give a challenge set (its id, see --list), or --list")
    if args.check is not None:
        if writes:
            return _("--check scores answers and writes nothing; leave --sheet and --key out")
        if args.seed is None:
            return _("--check needs --seed S, the seed the sheet was made with")
        return None
    if args.json:
        return _("--json goes with --check")
    if args.sheet is None or args.key is None:
        return _("give --sheet OUT.pdf and --key KEY.json together, or --check ANSWERS.json")
    for name, suffix, example in ((args.sheet, ".pdf", "sheet.pdf"), (args.key, ".json", "key.json")):
        path = Path(name)
        if path.suffix.lower() != suffix:
            return _("'{name}' does not end in {suffix}; give a name such as {example}").format(
                name=path.name, suffix=suffix, example=example)
        problem = _output_problem(path, _("'{path}' is {kind}, not a file that can be replaced; give a file name "
                                          "such as {example}").format(path="{path}", kind="{kind}", example=example))
        if problem is not None:
            return problem
    return None


def _write_sheet(challenge_set: ChallengeSet, level: int, seed: int, sheet: Path, key: Path) -> int:
    """The worksheet and its key, both or neither: the PDF is made in memory first, the key written after it."""
    from app.core import challenges, worksheet
    from app.core.files import atomic_write_bytes
    from app.gpu import challenge_pictures
    from app.gpu.figures import Figures
    from app.gpu.offscreen import headless_renderer
    from app.gpu.renderer import RendererError

    round_ = challenges.draw_round(challenge_set, level, seed)
    try:
        with headless_renderer() as renderer, Figures(renderer) as figures:
            pictures = [challenge_pictures.render(figures, challenge) for challenge in round_]
    except RendererError as error:
        _say("challenge", str(error))
        return EXIT_NO_GL
    try:
        made = worksheet.worksheet(challenge_set, level, seed, round_, pictures)
    except worksheet.WorksheetError as error:
        _say("challenge", str(error))
        return EXIT_NO_GL
    if made.missing:
        _say("challenge", _("the worksheet's fonts lack {characters}; they show as gaps").format(
            characters=" ".join(f"{c} (U+{ord(c):04X})" for c in sorted(made.missing))))
    key_text = json.dumps(challenges.key_json(challenge_set, level, seed, round_), indent=2, ensure_ascii=False)
    written: Path | None = None
    for path, data in ((sheet, made.data), (key, (key_text + "\n").encode("utf-8"))):
        try:
            atomic_write_bytes(path, data)
        except OSError as error:
            if written is not None:
                written.unlink(missing_ok=True)  # no sheet without its key
            _say("challenge", _("cannot write {path}: {reason}").format(path=path, reason=error.strerror or error))
            return EXIT_BAD_INPUT
        written = path
    return 0


def _check_answers(challenge_set: ChallengeSet, level: int, seed: int, answers: Path, as_json: bool) -> int:
    """Score ANSWERS.json against the round; GL only where a match challenge compares pictures."""
    from app.core import challenges
    from app.core.files import read_regular_file
    from app.gpu.renderer import RendererError

    try:
        data = json.loads(read_regular_file(answers, MAX_ANSWERS_BYTES).decode("utf-8"))
    except OSError as error:
        _say("challenge", _("cannot read {path}: {reason}").format(path=answers, reason=error.strerror or error))
        return EXIT_BAD_INPUT
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        _say("challenge", _("{path} is not JSON ({reason}); give the answers in the key's shape").format(
            path=answers, reason=error))
        return EXIT_BAD_INPUT
    problem = _other_round(data, challenge_set.id, level, seed)
    if problem is not None:
        _say("challenge", _("{path} holds answers to {theirs}, not to {ours}; give the set, --level and --seed "
                            "of its sheet").format(path=answers, theirs=problem[0], ours=problem[1]))
        return EXIT_BAD_INPUT
    try:
        with contextlib.ExitStack() as held:
            result = challenges.check_answers(challenge_set, level, seed, data, _pictures_on_demand(held))
    except RendererError as error:
        _say("challenge", str(error))
        return EXIT_NO_GL
    if as_json:
        print(json.dumps(result, indent=2, ensure_ascii=False))
        return 0
    rows = result["challenges"]
    assert isinstance(rows, list)
    for row in rows:
        verdict = _("correct") if row["correct"] else _("wrong")  # not "right": that msgid is the direction
        line = f"{row['id']}  {verdict}  " + _("expected: {answer}").format(answer=_answer_text(row["expected"]))
        if "delta_e" in row:
            line += "  " + _("ΔE00 {value}").format(value=row["delta_e"])
        print(line)
    print(_("score {score}/{max_score}").format(score=result["score"], max_score=result["max_score"]))
    return 0


def _pictures_on_demand(held: contextlib.ExitStack) -> Pictures:
    """challenges.Pictures that starts GL at its first picture, held open by `held`: a file of the wrong shape
    is refused, and a round without match challenges (or with no answer in range) scored, without GL."""
    draw: Pictures | None = None

    def pictures(scene: Scene, equation: Equation) -> np.ndarray:
        nonlocal draw
        if draw is None:
            from app.gpu import challenge_pictures
            from app.gpu.figures import Figures
            from app.gpu.offscreen import headless_renderer

            draw = challenge_pictures.drawer(held.enter_context(Figures(held.enter_context(headless_renderer()))))
        return draw(scene, equation)

    return pictures


def _other_round(data: object, set_id: str, level: int, seed: int) -> tuple[str, str] | None:
    """(the file's round, the command's) where ANSWERS.json names its set, level or seed (as a key does) and
    they are not the command's: every id would miss, and the score would say 0 for the wrong reason."""
    if not isinstance(data, dict):
        return None
    ours = {"set": set_id, "level": level, "seed": seed}
    theirs = {name: data[name] for name in ours if name in data}
    if all(value == ours[name] for name, value in theirs.items()):
        return None

    def text(values: dict[str, object]) -> str:
        return _("{set} level {level} seed {seed}").format(**{name: values.get(name, "?") for name in ours})

    return text(theirs), text(ours)


def _answer_text(answer: object) -> str:
    """An expected answer as a line shows it: match's as symbol = value, a number without trailing zeros."""
    from app.core import challenges

    if isinstance(answer, dict):
        return ", ".join(f"{challenges.symbol(path)} = {challenges.number_text(value)}"
                         for path, value in answer.items())
    if isinstance(answer, float):
        return challenges.number_text(answer)
    return str(answer)


# The commands without a window, as --help lists them: name -> (summary, what runs it).
COMMANDS: dict[str, tuple[str, Callable[[Sequence[str]], int]]] = {
    "render": ("render a preset to PNG", render_command),
    "probe": ("the equation at one pixel of a preset's picture", probe_command),
    "export": ("write a preset as OpenGL 1.x/2.1 C code or a GLSL 330 shader pair", export_command),
    "import": ("a GL program's frame (run under apitrace) or a trace as a preset", import_command),
    "challenge": ("challenge sets: a printable worksheet and its key, or score answers", challenge_command),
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
