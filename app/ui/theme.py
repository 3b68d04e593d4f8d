"""The two themes' colours (the default dark one and high contrast for a projector), and the contrast rule
they keep: text at least 4.5:1 against what it is drawn on (WCAG 2.x AA), markers and lines at least 3:1.

UI layer; `contrast_ratio` and `over` are plain arithmetic, tested without a window.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from imgui_bundle import hello_imgui, imgui

Rgba = tuple[float, float, float, float]
TEXT_CONTRAST = 4.5  # WCAG 2.x success criterion 1.4.3 (AA), normal-size text
GRAPHIC_CONTRAST = 3.0  # WCAG 2.x success criterion 1.4.11: markers, lines and outlines
WINDOW_BEHIND = (0.0, 0.0, 0.0, 1.0)  # what an opaque window is composited over (it covers it anyway)


def relative_luminance(rgb: tuple[float, ...]) -> float:
    """WCAG's relative luminance of an sRGB colour with channels in [0, 1] (values outside are clamped)."""
    def linear(value: float) -> float:
        value = min(max(value, 0.0), 1.0)
        return value / 12.92 if value <= 0.04045 else ((value + 0.055) / 1.055) ** 2.4

    r, g, b = (linear(v) for v in rgb[:3])
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast_ratio(foreground: tuple[float, ...], background: tuple[float, ...]) -> float:
    """WCAG's contrast ratio (L1 + 0.05) / (L2 + 0.05), from 1 (none) to 21 (black on white)."""
    lighter, darker = sorted((relative_luminance(foreground), relative_luminance(background)), reverse=True)
    return (lighter + 0.05) / (darker + 0.05)


def over(colour: Rgba, under: Rgba) -> Rgba:
    """`colour` alpha-blended over an opaque `under`, as ImGui draws it (channels clamped to [0, 1])."""
    alpha = min(max(colour[3], 0.0), 1.0)
    red, green, blue = (min(max(c, 0.0), 1.0) * alpha + u * (1.0 - alpha)
                        for c, u in zip(colour[:3], under[:3], strict=True))
    return (red, green, blue, 1.0)


@dataclass(frozen=True)
class Palette:
    """The app's own colours in one theme (ImGui's style holds the rest)."""

    note: Rgba  # why an edit was refused
    error: Rgba  # a shader error's heading
    active: Rgba  # the pressed Solo / Show button
    active_text: Rgba  # its label
    active_row: Rgba  # the tint of its table row
    banner_text: Rgba  # text on the dark band at the bottom of the 3D view
    banner_bg: Rgba
    legend_text: Rgba  # the lights' legend over the 3D view (on legend_bg)
    legend_bg: Rgba
    marker_outline: Rgba  # around every light marker and swatch, so a black light is still seen
    terms: dict[str, Rgba] = field(default_factory=dict)  # the probe's colour per kind of term
    plot: dict[str, Rgba] = field(default_factory=dict)  # the plots' lines
    code: dict[str, Rgba] = field(default_factory=dict)  # the Code view's text, per kind of span (code_tokens)
    code_hover: Rgba = (0.5, 0.5, 0.5, 1.0)  # behind a live number of the Code view under the mouse


DARK = Palette(
    note=(1.0, 0.7, 0.3, 1.0),
    error=(1.0, 0.45, 0.45, 1.0),
    active=(0.66, 0.3, 0.03, 1.0),
    active_text=(1.0, 1.0, 1.0, 1.0),
    active_row=(0.36, 0.19, 0.05, 1.0),
    banner_text=(1.0, 0.8, 0.3, 1.0),
    banner_bg=(0.0, 0.0, 0.0, 0.78),
    legend_text=(0.92, 0.92, 0.92, 1.0),
    legend_bg=(0.0, 0.0, 0.0, 0.72),
    marker_outline=(0.92, 0.92, 0.92, 1.0),
    terms={"emission": (1.0, 0.62, 0.25, 1.0), "global_ambient": (0.65, 0.75, 1.0, 1.0),
           "ambient": (0.55, 0.85, 0.95, 1.0), "diffuse": (0.55, 1.0, 0.55, 1.0), "specular": (1.0, 0.55, 0.9, 1.0)},
    plot={"attenuation": (0.25, 0.75, 0.35, 1.0), "spot": (0.9, 0.65, 0.0, 1.0), "cutoff": (1.0, 0.35, 0.3, 1.0),
          "diffuse": (0.95, 0.55, 0.15, 1.0), "specular": (0.35, 0.6, 1.0, 1.0), "grey": (0.6, 0.6, 0.6, 1.0),
          "eye": (0.3, 0.85, 0.95, 1.0)},
    code={"keyword": (0.55, 0.72, 1.0, 1.0), "gl_name": (0.45, 0.85, 0.8, 1.0), "number": (1.0, 0.74, 0.42, 1.0),
          "comment": (0.6, 0.78, 0.52, 1.0), "punctuation": (0.8, 0.8, 0.8, 1.0),
          "identifier": (0.92, 0.92, 0.92, 1.0), "string": (1.0, 0.62, 0.62, 1.0), "space": (0.92, 0.92, 0.92, 1.0)},
    code_hover=(0.22, 0.28, 0.41, 1.0),
)
HIGH_CONTRAST = Palette(
    note=(0.6, 0.2, 0.0, 1.0),
    error=(0.7, 0.0, 0.0, 1.0),
    active=(0.55, 0.22, 0.0, 1.0),
    active_text=(1.0, 1.0, 1.0, 1.0),
    active_row=(1.0, 0.75, 0.45, 1.0),
    banner_text=(1.0, 1.0, 1.0, 1.0),
    banner_bg=(0.0, 0.0, 0.0, 0.9),
    legend_text=(1.0, 1.0, 1.0, 1.0),
    legend_bg=(0.0, 0.0, 0.0, 0.85),
    marker_outline=(1.0, 1.0, 1.0, 1.0),
    terms={"emission": (0.6, 0.25, 0.0, 1.0), "global_ambient": (0.1, 0.2, 0.65, 1.0),
           "ambient": (0.0, 0.38, 0.45, 1.0), "diffuse": (0.0, 0.42, 0.0, 1.0), "specular": (0.6, 0.0, 0.5, 1.0)},
    plot={"attenuation": (0.0, 0.45, 0.1, 1.0), "spot": (0.55, 0.35, 0.0, 1.0), "cutoff": (0.75, 0.0, 0.0, 1.0),
          "diffuse": (0.7, 0.3, 0.0, 1.0), "specular": (0.0, 0.25, 0.8, 1.0), "grey": (0.35, 0.35, 0.35, 1.0),
          "eye": (0.0, 0.4, 0.5, 1.0)},
    code={"keyword": (0.0, 0.2, 0.7, 1.0), "gl_name": (0.0, 0.38, 0.38, 1.0), "number": (0.62, 0.24, 0.0, 1.0),
          "comment": (0.18, 0.38, 0.1, 1.0), "punctuation": (0.2, 0.2, 0.2, 1.0), "identifier": (0.0, 0.0, 0.0, 1.0),
          "string": (0.6, 0.0, 0.2, 1.0), "space": (0.0, 0.0, 0.0, 1.0)},
    code_hover=(0.82, 0.9, 1.0, 1.0),
)

# ImGui style colours set over each hello_imgui base theme: every window opaque (so what is under a text is
# known and the contrast rule can be checked), dim text dark enough (or light enough) to be read.
_DARK_STYLE: dict[str, Rgba] = {
    "text": (1.0, 1.0, 1.0, 1.0),  # white, so a slider's value reads over its handle as over its frame
    "window_bg": (0.14, 0.14, 0.15, 1.0),
    "popup_bg": (0.11, 0.11, 0.12, 1.0),
    "text_disabled": (0.66, 0.66, 0.68, 1.0),
    "header": (0.30, 0.31, 0.34, 1.0),
    "header_hovered": (0.22, 0.28, 0.41, 1.0),
    "header_active": (0.20, 0.25, 0.37, 1.0),
    "button": (0.26, 0.27, 0.29, 1.0),
    "frame_bg": (0.10, 0.10, 0.11, 1.0),  # frames darker than the window, the handle lighter than both
    "frame_bg_hovered": (0.12, 0.16, 0.26, 1.0),
    "frame_bg_active": (0.12, 0.15, 0.25, 1.0),
    "slider_grab": (0.45, 0.45, 0.45, 1.0),
    "slider_grab_active": (0.27, 0.44, 0.78, 1.0),
    "tab_selected": (0.16, 0.29, 0.54, 1.0),
    "tab_hovered": (0.2, 0.33, 0.6, 1.0),
    "title_bg": (0.10, 0.10, 0.11, 1.0),  # opaque: a floating window's title bar hides the view under it
    "title_bg_active": (0.16, 0.29, 0.54, 1.0),
    "title_bg_collapsed": (0.10, 0.10, 0.11, 1.0),
    "table_row_bg_alt": (0.18, 0.18, 0.19, 1.0),
}
_HIGH_CONTRAST_STYLE: dict[str, Rgba] = {
    "text": (0.0, 0.0, 0.0, 1.0),
    "text_disabled": (0.28, 0.28, 0.28, 1.0),
    "window_bg": (1.0, 1.0, 1.0, 1.0),
    "child_bg": (1.0, 1.0, 1.0, 1.0),
    "popup_bg": (1.0, 1.0, 0.94, 1.0),
    "border": (0.0, 0.0, 0.0, 1.0),
    "frame_bg": (0.96, 0.96, 0.96, 1.0),
    "frame_bg_hovered": (0.82, 0.9, 1.0, 1.0),
    "frame_bg_active": (0.78, 0.88, 1.0, 1.0),
    "button": (0.85, 0.85, 0.85, 1.0),
    "button_hovered": (0.75, 0.86, 1.0, 1.0),
    "button_active": (0.65, 0.8, 1.0, 1.0),
    "header": (0.85, 0.85, 0.85, 1.0),
    "header_hovered": (0.75, 0.86, 1.0, 1.0),
    "header_active": (0.65, 0.8, 1.0, 1.0),
    "check_mark": (0.0, 0.0, 0.0, 1.0),
    "slider_grab": (0.5, 0.5, 0.5, 1.0),  # mid grey: black text over it 4.5:1, and 3:1 against its frame
    "slider_grab_active": (0.2, 0.45, 0.9, 1.0),
    "separator": (0.3, 0.3, 0.3, 1.0),
    "table_row_bg_alt": (0.94, 0.94, 0.94, 1.0),
    "table_header_bg": (0.82, 0.82, 0.84, 1.0),
    "table_border_strong": (0.3, 0.3, 0.3, 1.0),
    "table_border_light": (0.55, 0.55, 0.55, 1.0),
    "menu_bar_bg": (0.88, 0.88, 0.88, 1.0),
    "title_bg": (0.85, 0.85, 0.85, 1.0),
    "title_bg_active": (0.78, 0.85, 0.95, 1.0),
    "tab": (0.85, 0.85, 0.85, 1.0),
    "tab_hovered": (0.75, 0.86, 1.0, 1.0),
    "tab_selected": (0.7, 0.84, 0.99, 1.0),
    "tab_dimmed": (0.85, 0.85, 0.85, 1.0),
    "tab_dimmed_selected": (0.75, 0.83, 0.92, 1.0),
    "scrollbar_bg": (0.9, 0.9, 0.9, 1.0),
    "scrollbar_grab": (0.45, 0.45, 0.45, 1.0),
    "text_selected_bg": (0.7, 0.84, 1.0, 1.0),
    "plot_lines": (0.0, 0.0, 0.0, 1.0),
}
BASE_THEMES = {False: hello_imgui.ImGuiTheme_.darcula_darker, True: hello_imgui.ImGuiTheme_.white_is_white}

# A slider's handle against the frame it slides in, in each state (WCAG 1.4.11: a component's parts 3:1).
HANDLE_ON = (("slider_grab", "frame_bg"), ("slider_grab", "frame_bg_hovered"),
             ("slider_grab_active", "frame_bg_active"))

# The backgrounds each kind of text is drawn on in this app: the contrast test checks every pair.
TEXT_ON = {
    "text": ("window_bg", "popup_bg", "menu_bar_bg", "frame_bg", "frame_bg_hovered", "frame_bg_active", "button",
             "button_hovered", "button_active", "header", "header_hovered", "header_active", "table_row_bg_alt",
             "table_header_bg", "tab", "tab_selected", "tab_dimmed", "tab_dimmed_selected", "tab_hovered", "title_bg",
             "title_bg_active", "text_selected_bg",
             "slider_grab", "slider_grab_active"),  # a slider's value is drawn over its handle, dragged or not
    "text_disabled": ("window_bg", "popup_bg", "menu_bar_bg", "table_row_bg_alt", "frame_bg"),
}

_current: dict[str, Palette] = {"palette": DARK}


def palette() -> Palette:
    """The palette of the theme applied last."""
    return _current["palette"]


def apply_colours(high_contrast: bool) -> None:
    """hello_imgui's base theme, then this app's colours on top of it."""
    hello_imgui.apply_theme(BASE_THEMES[high_contrast])
    style = imgui.get_style()
    for name, rgba in (_HIGH_CONTRAST_STYLE if high_contrast else _DARK_STYLE).items():
        style.set_color_(getattr(imgui.Col_, name), imgui.ImVec4(*rgba))
    _current["palette"] = HIGH_CONTRAST if high_contrast else DARK


def style_colour(name: str) -> Rgba:
    """An ImGui style colour by its Col_ name, e.g. style_colour("text_disabled")."""
    colour = imgui.get_style().color_(getattr(imgui.Col_, name))
    return (colour.x, colour.y, colour.z, colour.w)


def label_ink(colour: Rgba) -> Rgba:
    """The text colour of a label on the legend's dark box over the 3D view: `colour` (a vector's, a light's) where
    it has TEXT_CONTRAST on that box (over the dark background), else the legend's own text colour: a black or
    negative light's VP_pli would be black on black, a pure blue one 2.4:1."""
    colours = palette()
    if contrast_ratio(colour, over(colours.legend_bg, (0.0, 0.0, 0.0, 1.0))) >= TEXT_CONTRAST:
        return colour
    return colours.legend_text


def u32(rgba: Rgba) -> int:
    """A colour as ImGui's draw lists take it."""
    return imgui.color_convert_float4_to_u32(imgui.ImVec4(*rgba))


def vec4(rgba: Rgba) -> imgui.ImVec4:
    return imgui.ImVec4(*rgba)


def low_contrast_pairs() -> list[str]:
    """Every (text, background) pair of the current theme below its WCAG minimum, as readable lines; [] when
    the theme meets it. Backgrounds are composited over the window's background, as ImGui draws them."""
    window = over(style_colour("window_bg"), WINDOW_BEHIND)
    failures = []

    def check(what: str, foreground: Rgba, background: Rgba, minimum: float) -> None:
        ratio = contrast_ratio(over(foreground, background), background)
        if ratio < minimum:
            failures.append(f"{what}: {ratio:.2f}:1 < {minimum}:1")

    for text, backgrounds in TEXT_ON.items():
        for background in backgrounds:
            check(f"{text} on {background}", style_colour(text), over(style_colour(background), window),
                  TEXT_CONTRAST)
    for handle, frame in HANDLE_ON:
        check(f"{handle} on {frame}", style_colour(handle), over(style_colour(frame), window), GRAPHIC_CONTRAST)
    colours = palette()
    check("note on window_bg", colours.note, window, TEXT_CONTRAST)
    check("error on window_bg", colours.error, window, TEXT_CONTRAST)
    check("the active button's label", colours.active_text, over(colours.active, window), TEXT_CONTRAST)
    row = over(colours.active_row, window)
    check("text on the active row", style_colour("text"), row, TEXT_CONTRAST)
    check("text_disabled on the active row", style_colour("text_disabled"), row, TEXT_CONTRAST)
    for name, colour in colours.terms.items():
        check(f"probe term {name} on window_bg", colour, window, TEXT_CONTRAST)
    code_bg = over(style_colour("child_bg"), window)  # the Code view draws its code in a child region
    for name, colour in colours.code.items():
        check(f"code {name} on child_bg", colour, code_bg, TEXT_CONTRAST)
    check("a live number under the mouse, dragged or typed", colours.code["number"], over(colours.code_hover, code_bg),
          TEXT_CONTRAST)
    plot_bg = over(style_colour("frame_bg"), window)
    for name, colour in colours.plot.items():
        check(f"plot line {name} on its frame", colour, plot_bg, GRAPHIC_CONTRAST)
    for image in ((0.0, 0.0, 0.0, 1.0), (1.0, 1.0, 1.0, 1.0)):  # whatever the 3D image is under the band
        shade = "black" if image[0] == 0.0 else "white"
        check(f"banner text over a {shade} image", colours.banner_text, over(colours.banner_bg, image), TEXT_CONTRAST)
        check(f"legend text over a {shade} image", colours.legend_text, over(colours.legend_bg, image), TEXT_CONTRAST)
    return failures
