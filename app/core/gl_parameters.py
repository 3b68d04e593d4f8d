"""The one table of GL's lighting parameters (GL 2.1 §2.14.1, Table 2.10; initial values in Tables 6.12, 6.13):
for each glMaterial, glLight and glLightModel parameter, the scene attribute that holds it, its GL name, the
spec's symbol, its legal values, the term switch it belongs to and its help text's key.

Pure core: must not import moderngl, glfw or imgui_bundle. The preset reader's keys and ranges, the C export's
calls and comments, the Code view's live numbers and the uniform block's packing all read it, so a parameter
is described once; tests/test_gl_parameters.py holds the JSON Schema to it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from app.core.model import (
    COLOR_CONTROLS,
    MAX_MAGNITUDE,
    SHININESS_RANGE,
    SPOT_CUTOFF_MAX_CONE,
    SPOT_CUTOFF_NONE,
    SPOT_EXPONENT_RANGE,
)

Owner = Literal["material", "light", "light_model"]
# What a value must be, each rule stated once in app/core/model.py's check_* functions:
#   colour       RGBA, any finite real within ±MAX_MAGNITUDE (check_numbers)
#   position     x, y, z, w within ±MAX_MAGNITUDE, not (0, 0, 0, 0), xyz/w within bounds (check_position)
#   direction    x, y, z within ±MAX_MAGNITUDE, not (0, 0, 0) (check_direction)
#   exponent     a number in [low, high] (check_range)
#   spot_cutoff  a half-angle in [low, high], or exactly `also` (check_spot_cutoff)
#   attenuation  a number ≥ 0 (check_attenuation_factor); the three of a light not all 0 (check_attenuation)
#   boolean      GL_TRUE or GL_FALSE
#   choice       one of `choices`
Rule = Literal["colour", "position", "direction", "exponent", "spot_cutoff", "attenuation", "boolean", "choice"]
OWNERS: tuple[Owner, ...] = ("material", "light", "light_model")


@dataclass(frozen=True)
class GlParameter:
    """One GL lighting parameter.

    owner: the model dataclass that holds it (model.Material of a face, model.Light, model.LightModel);
    attribute: its field there, which is also its key in a preset and its member's name in the uniform block;
    gl_name: the pname of glMaterial/glLight/glLightModel; symbol: as GL 2.1 Table 2.10 writes it, {i} standing
    for the light's number ("d_cl{i}"); meaning: a few words for the C export's comments; rule, low, high, also,
    choices: its legal values; term: the term switch (model.TERM_NAMES) it belongs to, whose "off" the C export
    writes as GL state in its place (export_c.TERM_AS_GL_STATE), or None; help_key: its entry in
    app/core/help_text.py.
    """

    owner: Owner
    attribute: str
    gl_name: str
    symbol: str
    meaning: str
    rule: Rule
    term: str | None
    help_key: str
    low: float | None = None
    high: float | None = None
    also: float | None = None  # one more legal value outside [low, high]: GL_SPOT_CUTOFF's 180
    choices: tuple[str, ...] = ()

    def symbol_of(self, light: int | str | None = None) -> str:
        """The symbol of one light's parameter ("d_cl0"), of light i in general ("d_cli") without a number."""
        return self.symbol.format(i="i" if light is None else light)

    @property
    def bounds(self) -> tuple[float, float]:
        """(low, high) of a number's rule; a ValueError for a parameter without one."""
        if self.low is None or self.high is None:
            raise ValueError(f"{self.owner}.{self.attribute} ({self.gl_name}) has no numeric range")
        return self.low, self.high


_ANY = (-MAX_MAGNITUDE, MAX_MAGNITUDE)  # GL allows any real; Lighting Lab bounds every number (model.check_finite)


def _colour(owner: Owner, attribute: str, gl_name: str, symbol: str, meaning: str, term: str | None) -> GlParameter:
    return GlParameter(owner, attribute, gl_name, symbol, meaning, "colour", term, f"{owner}.{attribute}", *_ANY)


def _attenuation(k: int, word: str) -> GlParameter:
    return GlParameter("light", f"{word}_attenuation", f"GL_{word.upper()}_ATTENUATION", f"k_{k}{{i}}",
                       f"{word} attenuation", "attenuation", "attenuation", f"light.{word}_attenuation",
                       0.0, MAX_MAGNITUDE)


# In each owner's order of a preset's keys (which presets.dumps writes).
PARAMETERS: tuple[GlParameter, ...] = (
    _colour("material", "emission", "GL_EMISSION", "e_cm", "emissive colour", "emission"),
    _colour("material", "ambient", "GL_AMBIENT", "a_cm", "ambient reflectance", None),
    _colour("material", "diffuse", "GL_DIFFUSE", "d_cm", "diffuse reflectance (its alpha is the lit alpha)", None),
    _colour("material", "specular", "GL_SPECULAR", "s_cm", "specular colour", None),
    GlParameter("material", "shininess", "GL_SHININESS", "s_rm", "specular exponent", "exponent", None,
                "material.shininess", *SHININESS_RANGE),
    GlParameter("light", "position", "GL_POSITION", "P_pl{i}", "position", "position", None, "light.position",
                *_ANY),
    _colour("light", "ambient", "GL_AMBIENT", "a_cl{i}", "ambient intensity", "ambient"),
    _colour("light", "diffuse", "GL_DIFFUSE", "d_cl{i}", "diffuse intensity", "diffuse"),
    _colour("light", "specular", "GL_SPECULAR", "s_cl{i}", "specular intensity", "specular"),
    GlParameter("light", "spot_direction", "GL_SPOT_DIRECTION", "s_dl{i}", "spot direction", "direction", "spot",
                "light.spot_direction", *_ANY),
    # s_rli appears only in spot_i (eq. 2.5): with the spot term off (c_rli = 180) it cannot change the picture
    GlParameter("light", "spot_exponent", "GL_SPOT_EXPONENT", "s_rl{i}", "spot exponent", "exponent", "spot",
                "light.spot_exponent", *SPOT_EXPONENT_RANGE),
    GlParameter("light", "spot_cutoff", "GL_SPOT_CUTOFF", "c_rl{i}", "spot cutoff, the cone's half-angle in degrees",
                "spot_cutoff", "spot", "light.spot_cutoff", 0.0, SPOT_CUTOFF_MAX_CONE, also=SPOT_CUTOFF_NONE),
    _attenuation(0, "constant"),
    _attenuation(1, "linear"),
    _attenuation(2, "quadratic"),
    _colour("light_model", "ambient", "GL_LIGHT_MODEL_AMBIENT", "a_cs", "the scene's ambient colour",
            "global_ambient"),
    GlParameter("light_model", "local_viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER", "v_bs",
                "local viewer, at (0, 0, 0) in eye coordinates", "boolean", None, "light_model.local_viewer"),
    GlParameter("light_model", "two_side", "GL_LIGHT_MODEL_TWO_SIDE", "t_bs",
                "two-sided, back faces lit with the back material and -n", "boolean", None, "light_model.two_side"),
    GlParameter("light_model", "color_control", "GL_LIGHT_MODEL_COLOR_CONTROL", "c_es",
                "specular in the secondary colour, added after interpolation", "choice", None,
                "light_model.color_control", choices=COLOR_CONTROLS),
)
# The GL names of the choices' values (GL 2.1 Table 2.10)
CHOICE_GL_NAMES = {"single_color": "GL_SINGLE_COLOR", "separate_specular_color": "GL_SEPARATE_SPECULAR_COLOR"}


def of(owner: Owner) -> tuple[GlParameter, ...]:
    """The parameters of one owner, in their preset order."""
    return tuple(row for row in PARAMETERS if row.owner == owner)


def keys(owner: Owner) -> tuple[str, ...]:
    """The attributes (preset keys) of one owner's parameters, in their preset order."""
    return tuple(row.attribute for row in of(owner))


def parameter(owner: Owner, attribute: str) -> GlParameter:
    """The row of `owner`'s attribute; a KeyError if the table has none."""
    for row in PARAMETERS:
        if row.owner == owner and row.attribute == attribute:
            return row
    raise KeyError(f"{owner}.{attribute} is not a GL lighting parameter")


def by_gl_name(owner: Owner, gl_name: str) -> GlParameter | None:
    """The row a call on `owner` with pname `gl_name` sets (glMaterialfv(face, GL_DIFFUSE, …)), or None."""
    return next((row for row in PARAMETERS if row.owner == owner and row.gl_name == gl_name), None)
