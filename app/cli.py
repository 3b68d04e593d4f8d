"""The `lighting-lab` command: open the app, or `render` a preset to PNG headless.

    lighting-lab [PRESET.json]
    lighting-lab render PRESET.json -o OUT.png [--size WxH] [--shading per_vertex|per_fragment]

Bad input gets one line on stderr and exit status 2; a missing GL or display gets one line and 1.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from app import __version__
from app.core.model import SHADINGS

EXIT_BAD_INPUT = 2
EXIT_NO_GL = 1
MAX_IMAGE_SIDE = 16384


class _OneLineParser(argparse.ArgumentParser):
    """argparse, but an error is one line (no usage dump) and exits with status 2."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: {message} (see {self.prog} --help)\n")


def _image_size(text: str) -> tuple[int, int]:
    width, sep, height = text.lower().partition("x")
    if not sep or not width.isdigit() or not height.isdigit():
        raise argparse.ArgumentTypeError(f"size '{text}' is not WIDTHxHEIGHT, e.g. 800x600")
    size = int(width), int(height)
    if not all(1 <= side <= MAX_IMAGE_SIDE for side in size):
        raise argparse.ArgumentTypeError(f"size '{text}': each side must be 1–{MAX_IMAGE_SIDE} pixels")
    return size


def _render_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab render",
        description="Render a preset to an RGB PNG without opening a window (headless, through EGL). "
                    "Pixels are the clamped lit colours, with no gamma step.")
    parser.add_argument("preset", help="the preset file (.json) to render")
    parser.add_argument("-o", "--output", required=True, help="the PNG file to write")
    parser.add_argument("--size", type=_image_size, default=(800, 600), metavar="WxH",
                        help="image size in pixels (default 800x600)")
    parser.add_argument("--shading", choices=SHADINGS,
                        help="override the preset's shading mode")
    return parser


def _main_parser() -> argparse.ArgumentParser:
    parser = _OneLineParser(
        prog="lighting-lab",
        description="Lighting Lab: the OpenGL 1.x/2.1 lighting equation, term by term. "
                    "`lighting-lab render --help` renders presets to PNG.")
    parser.add_argument("preset", nargs="?", help="a preset to open (default: the last session)")
    parser.add_argument("--version", action="version", version=f"lighting-lab {__version__}")
    return parser


def render_command(argv: Sequence[str]) -> int:
    from app.core import presets

    args = _render_parser().parse_args(argv)
    output = Path(args.output)
    if not output.parent.is_dir():
        print(f"lighting-lab render: the folder '{output.parent}' for {output.name} does not exist; "
              "create it first", file=sys.stderr)
        return EXIT_BAD_INPUT
    if output.is_dir():
        print(f"lighting-lab render: '{output}' is a folder; give a file name such as out.png", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        scene = presets.load(args.preset)
    except presets.PresetError as error:
        print(f"lighting-lab render: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT

    from app.core.files import write_png
    from app.gpu.offscreen import headless_renderer, render_image
    from app.gpu.renderer import RendererError

    try:
        with headless_renderer() as renderer:
            pixels = render_image(renderer, scene, args.size, args.shading)
    except RendererError as error:
        print(f"lighting-lab render: {error}", file=sys.stderr)
        return EXIT_NO_GL
    try:
        write_png(pixels, output)
    except OSError as error:
        print(f"lighting-lab render: cannot write {output}: {error.strerror or error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "render":
        return render_command(argv[1:])
    args = _main_parser().parse_args(argv)
    from app.ui.host import run_app

    return run_app(args.preset)
