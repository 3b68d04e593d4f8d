"""Pictures made from rendered images for the side-by-side figures: the 8-bit quantisation GL does, the diverging
map for negative colours, the clamp hatching, difference images, labels and layouts (numpy and Pillow).

Pure core: must not import moderngl, glfw or imgui_bundle. Every word a figure shows goes through
app.core.i18n's `_`; symbols (e_cm, n⊙VP_pli) are drawn as written. Images are (H, W, 3) top row first.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
from numpy.typing import NDArray
from PIL import Image, ImageDraw, ImageFont

from app.core.i18n import _

RGB8 = NDArray[np.uint8]
FloatImage = NDArray[np.float32]

BACKGROUND = (24, 24, 24)
TEXT = (235, 235, 235)
MUTED = (160, 160, 160)
ABOVE_ONE = np.array([255, 0, 255], dtype=np.uint8)  # magenta stripes: a channel above 1 before the clamp
BELOW_ZERO = np.array([0, 230, 255], dtype=np.uint8)  # cyan stripes: a channel below 0
NEGATIVE = np.array([60, 140, 255], dtype=np.float32)  # the diverging map's ends (0 is black)
POSITIVE = np.array([255, 150, 40], dtype=np.float32)
HATCH_PERIOD = 8  # pixels per pair of stripes
SEEN = 0.5 / 255.0  # how far outside [0, 1] a colour must be to differ in 8 bits from the end it clamps to


def quantize(color: NDArray[np.floating]) -> RGB8:
    """Colours in [0, 1] (values outside are clamped) as 8-bit, rounded to nearest, as GL converts to a fixed-point
    framebuffer (GL 2.1 §2.14.9)."""
    result: RGB8 = np.rint(np.clip(color, 0.0, 1.0) * 255.0).astype(np.uint8)
    return result


ImageT = TypeVar("ImageT", bound=NDArray[Any])


def framed(picture: ImageT, size: tuple[int, int], fill: NDArray[Any] | tuple[float, ...]) -> ImageT:
    """`picture` (h, w, C) centred in an image of `size` (width, height), `fill` (C,) around it: a scene drawn at
    its viewport's aspect ratio (camera.fitted_size) inside a picture of another shape, as GL draws a program's
    window. `picture` itself where it has that size already."""
    width, height = size
    if picture.shape[:2] == (height, width):
        return picture
    result = np.empty((height, width, *picture.shape[2:]), dtype=picture.dtype)
    result[:] = np.asarray(fill, dtype=picture.dtype)
    left, top = (width - picture.shape[1]) // 2, (height - picture.shape[0]) // 2
    result[top:top + picture.shape[0], left:left + picture.shape[1]] = picture
    return result  # type: ignore[return-value]


# ---- fonts ----

def _font_files() -> tuple[Path | None, Path | None]:
    """(words, symbols): imgui-bundle's DroidSans and Latin Modern Math (the fonts the UI uses), located without
    importing imgui_bundle."""
    spec = importlib.util.find_spec("imgui_bundle")
    if spec is None or spec.origin is None:
        return None, None
    fonts = Path(spec.origin).parent / "assets" / "fonts"
    words, symbols = fonts / "DroidSans.ttf", fonts / "latex" / "latinmodern-math.otf"
    return (words if words.is_file() else None), (symbols if symbols.is_file() else None)


HANGUL_FONT = Path(__file__).resolve().parent.parent / "fonts" / "lighting-lab-hangul.ttf"  # the shipped subset


@lru_cache(maxsize=16)
def font(size: int, symbols: bool = False) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """The figure font at `size` px: Latin Modern Math for symbols (it has ⊙, Σ, ĥ, ∘), DroidSans for words."""
    words_file, symbols_file = _font_files()
    chosen = symbols_file if symbols else words_file
    if chosen is None:
        return ImageFont.load_default(size)
    return ImageFont.truetype(str(chosen), size)


@lru_cache(maxsize=8)
def _cmap(path: Path) -> frozenset[int]:
    """The code points `path`'s font has a glyph for (fontTools' best cmap), read once."""
    from fontTools.ttLib import TTFont  # type: ignore[import-untyped]

    with TTFont(str(path), lazy=True) as face:
        return frozenset(face.getBestCmap())


@lru_cache(maxsize=16)
def _hangul_font(size: int) -> ImageFont.FreeTypeFont:
    return ImageFont.truetype(str(HANGUL_FONT), size)


def font_runs(text: str, symbols: bool = False) -> list[tuple[str, Path | None]]:
    """`text` cut into runs, each with the font file that draws it: the line's own font (DroidSans for words,
    Latin Modern Math for symbols) wherever it has the character, else the other of the two, else the shipped
    Korean subset (HANGUL_FONT: DroidSans has no Hangul, so Korean words would be tofu), in that order; a
    character none has stays with the line's font. None: Pillow's default font, when imgui-bundle's fonts are
    not found."""
    words, maths = _font_files()
    primary, other = (maths, words) if symbols else (words, maths)
    if primary is None:
        return [(text, None)] if text else []
    chain = [path for path in (primary, other, HANGUL_FONT) if path is not None and path.is_file()]
    runs: list[tuple[str, Path | None]] = []
    for character in text:
        code = ord(character)
        chosen = next((path for path in chain if code in _cmap(path)), primary) if code not in _cmap(primary) \
            else primary
        if runs and runs[-1][1] == chosen:
            runs[-1] = (runs[-1][0] + character, chosen)
        else:
            runs.append((character, chosen))
    return runs


def _face(path: Path | None, size: int, symbols: bool) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """The font of a run at `size` px (font_runs' path)."""
    words, maths = _font_files()
    if path == HANGUL_FONT:
        return _hangul_font(size)
    if path is not None and path == (words if symbols else maths):
        return font(size, not symbols)
    return font(size, symbols)


def draw_text(draw: ImageDraw.ImageDraw, xy: tuple[float, float], text: str, size: int, symbols: bool,
              fill: tuple[int, int, int]) -> None:
    """`text` with its top-left at `xy` (Pillow's "la" anchor), run by run in the fonts font_runs chooses, all
    on the line font's baseline."""
    runs = font_runs(text, symbols)
    line_font = font(size, symbols)
    if len(runs) <= 1:  # one font: drawn exactly as before there was a fallback
        draw.text(xy, text, font=line_font, fill=fill)
        return
    x, y = xy
    baseline = y + (line_font.getmetrics()[0] if isinstance(line_font, ImageFont.FreeTypeFont) else size)
    for run, path in runs:
        face = _face(path, size, symbols)
        draw.text((x, baseline), run, font=face, fill=fill, anchor="ls")
        x += draw.textlength(run, font=face)


def text_image(lines: list[tuple[str, bool]], width: int, size: int = 16, color: tuple[int, int, int] = TEXT
               ) -> RGB8:
    """Lines of text (text, is_symbols) left-aligned on the figure background, `width` pixels wide; characters
    the line's font lacks (Hangul) are drawn in the Korean subset (font_runs)."""
    height = max(1, int(len(lines) * size * 1.35) + 6)
    canvas = Image.new("RGB", (max(width, 1), height), BACKGROUND)
    draw = ImageDraw.Draw(canvas)
    for row, (line, symbols) in enumerate(lines):
        draw_text(draw, (6, 3 + row * size * 1.35), line, size, symbols, color)
    return np.asarray(canvas, dtype=np.uint8).copy()


# ---- colour maps ----

def diverging(values: NDArray[np.floating], scale: float) -> RGB8:
    """A signed value per pixel (H, W) as colour: 0 black, +scale full orange, −scale full blue."""
    t = np.clip(np.asarray(values, dtype=np.float32) / max(scale, 1e-12), -1.0, 1.0)[..., None]
    result = np.where(t >= 0.0, t * POSITIVE, -t * NEGATIVE)
    out: RGB8 = np.rint(result).astype(np.uint8)
    return out


def legend_bar(width: int, scale: float, title: str) -> RGB8:
    """The diverging map's legend: its title, then −scale, 0 and +scale over the bar's left end, middle and right
    end, then the bar from −scale to +scale."""
    size, left, length = 13, 6, max(width - 12, 2)
    bar = diverging(np.tile(np.linspace(-scale, scale, length), (10, 1)), scale)
    text = text_image([(title, False), ("", True)], width, size)
    canvas = Image.fromarray(np.vstack([text, np.full((14, width, 3), BACKGROUND, dtype=np.uint8)]))
    draw = ImageDraw.Draw(canvas)
    face = font(size, symbols=True)
    for value, where in ((f"−{scale:.3g}", 0.0), ("0", 0.5), (f"+{scale:.3g}", 1.0)):
        draw_text(draw, (left + where * (length - draw.textlength(value, font=face)), 3 + size * 1.35), value, size,
                  True, TEXT)
    result = np.asarray(canvas, dtype=np.uint8).copy()
    result[text.shape[0] + 2:text.shape[0] + 12, left:left + bar.shape[1]] = bar
    return result


@dataclass(frozen=True)
class ShownTerm:
    """A term's image as a figure shows it, and how."""

    image: RGB8
    signed: bool  # drawn with the diverging map: the RGB mean, since some channel is negative
    scale: float  # the diverging map's ±scale (0 when not signed)
    over_one: bool  # some channel is above 1: the colour image shows it as 1


def show_term(term: NDArray[np.floating], covered: NDArray[np.bool_], background: tuple[float, ...]) -> ShownTerm:
    """A term (H, W, 3), unclamped, as a picture: its colours where no channel is negative, else the mean of its
    three channels on the diverging map, so that a negative colour is seen, not clipped to black. Pixels not
    `covered` by the object show the background.

    A channel counts as below 0 (or above 1) only by more than half an 8-bit step (SEEN): closer, it rounds to
    the same 8-bit value as 0 (or 1), so the colour picture shows it truly. Per vertex the interpolation's
    rounding gives a term that is never negative values such as −1e−13 between vertices (on llvmpipe)."""
    negative = bool((term[covered] < -SEEN).any())
    over_one = bool((term[covered] > 1.0 + SEEN).any())
    if negative:
        mean = term.mean(axis=2)
        scale = float(np.abs(mean[covered]).max()) or 1.0
        image = diverging(mean, scale)
    else:
        scale = 0.0
        image = quantize(term)
    image[~covered] = quantize(np.asarray(background[:3]))
    return ShownTerm(image, negative, scale, over_one)


def hatch(image: RGB8, above: NDArray[np.bool_], below: NDArray[np.bool_]) -> RGB8:
    """`image` with diagonal stripes over the pixels whose sum left [0, 1]: magenta above 1, cyan below 0 (where
    both, cyan)."""
    height, width = above.shape
    rows, cols = np.mgrid[0:height, 0:width]
    stripe = ((rows + cols) % HATCH_PERIOD) < HATCH_PERIOD // 2
    result = image.copy()
    result[above & stripe] = ABOVE_ONE
    result[below & stripe] = BELOW_ZERO
    return result


def difference(a: RGB8, b: RGB8) -> tuple[RGB8, int]:
    """|a − b| as a picture (the largest channel difference per pixel, stretched so that the largest in the picture
    is white; black where equal) and that largest difference in 8-bit steps."""
    delta = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
    largest = int(delta.max())
    stretched = delta.astype(np.float32) / max(largest, 1)
    heat = np.stack([np.clip(stretched * 2.0, 0, 1), np.clip(stretched * 2.0 - 0.5, 0, 1),
                     np.clip(stretched * 2.0 - 1.0, 0, 1)], axis=2)  # black → red → yellow → white
    return quantize(heat), largest


def wipe(a: RGB8, b: RGB8, position: float) -> RGB8:
    """A left of the divider at `position` (0–1 of the width), B right of it: the same pixels as each alone."""
    column = int(round(np.clip(position, 0.0, 1.0) * a.shape[1]))
    result = b.copy()
    result[:, :column] = a[:, :column]
    return result


def with_divider(image: RGB8, position: float) -> RGB8:
    """`image` with a 2-pixel light divider at `position` (0–1 of the width), for a figure (not for tests)."""
    column = int(round(np.clip(position, 0.0, 1.0) * image.shape[1]))
    result = image.copy()
    result[:, max(column - 1, 0):min(column + 1, image.shape[1])] = (230, 230, 230)
    return result


# ---- layout ----

@dataclass(frozen=True)
class Panel:
    """One picture of a figure with its label: a symbol line (drawn as written) and a caption (already _()'d)."""

    image: RGB8
    symbol: str = ""
    caption: str = ""
    legend: RGB8 | None = None  # drawn under the picture


def _labelled(panel: Panel, label_size: int) -> RGB8:
    width = panel.image.shape[1]
    lines = [(panel.symbol, True), (panel.caption, False)]  # always two lines, so that the pictures line up
    parts = [text_image(lines, width, label_size), panel.image]
    if panel.legend is not None:
        legend = np.full((panel.legend.shape[0], width, 3), BACKGROUND, dtype=np.uint8)
        legend[:, :min(width, panel.legend.shape[1])] = panel.legend[:, :width]
        parts.append(legend)
    return np.vstack(parts)


def row(panels: list[Panel], operators: list[str] | None = None, label_size: int = 15, gap: int = 28) -> RGB8:
    """Panels side by side, labelled above, with `operators` ("+", "=") centred in the gaps between them (one
    fewer than the panels; "" for none)."""
    labelled = [_labelled(panel, label_size) for panel in panels]
    height = max(image.shape[0] for image in labelled)
    operators = operators or [""] * (len(panels) - 1)
    pieces: list[RGB8] = []
    for index, image in enumerate(labelled):
        padded = np.full((height, image.shape[1], 3), BACKGROUND, dtype=np.uint8)
        padded[:image.shape[0]] = image
        pieces.append(padded)
        if index < len(operators):
            pieces.append(_operator(operators[index], height, gap, panels[index].image.shape[0], label_size))
    return np.hstack(pieces)


def _operator(symbol: str, height: int, width: int, picture_height: int, label_size: int) -> RGB8:
    canvas = Image.new("RGB", (width, height), BACKGROUND)
    if symbol:
        draw = ImageDraw.Draw(canvas)
        face = font(24, symbols=True)
        box = draw.textbbox((0, 0), symbol, font=face)
        middle = int(label_size * 2.7) + picture_height // 2
        draw.text(((width - (box[2] - box[0])) / 2 - box[0], middle - (box[3] - box[1]) / 2 - box[1]), symbol,
                  font=face, fill=TEXT)
    return np.asarray(canvas, dtype=np.uint8).copy()


def stack(parts: list[RGB8]) -> RGB8:
    """Parts one under the other, left-aligned on the figure background."""
    width = max(part.shape[1] for part in parts)
    padded = []
    for part in parts:
        canvas = np.full((part.shape[0], width, 3), BACKGROUND, dtype=np.uint8)
        canvas[:, :part.shape[1]] = part
        padded.append(canvas)
    return np.vstack(padded)


def title(text: str, width: int, size: int = 18) -> RGB8:
    return text_image([(text, False)], width, size)


def difference_legend(largest: int, width: int) -> RGB8:
    return text_image([(_("black: equal; white: {steps}/255").format(steps=largest),
                        False)], width, 13, MUTED)
