"""Tooltip texts for the control panel: symbol, GL name, meaning, range, GL default and the usual misconception.

Pure core: must not import moderngl, glfw or imgui_bundle. Sources: the GL 2.1 specification, §2.14.1 (the
symbols, Table 2.10 ranges and eqs. 2.2–2.5) and Tables 6.12–6.13 (defaults); the misconceptions are those of
a student's summary of the equation that the project answers.
"""

from __future__ import annotations

from dataclasses import dataclass

from app.core.i18n import N_, _


@dataclass(frozen=True)
class HelpEntry:
    symbol: str  # as GL 2.1 Table 2.10 writes it, e.g. "s_rm"
    gl_name: str  # e.g. "GL_SHININESS (glMaterial)"
    meaning: str
    legal_range: str = ""
    default: str = ""  # GL's initial value; names light 0 and lights 1-7 where they differ
    equation: str = ""  # where it appears in the equation, with the spec's equation number
    misconception: str = ""  # the student's summary's mistake about it, if it makes one

    @property
    def gl_token(self) -> str:
        """The GL name without the command in parentheses: "GL_SHININESS"."""
        return self.gl_name.split(" (")[0]


ENTRIES: dict[str, HelpEntry] = {  # English; tooltip() translates each field where it is drawn
    "material.emission": HelpEntry(
        symbol='e_cm',
        gl_name='GL_EMISSION (glMaterial)',
        meaning=N_('Emissive colour of the material: light the surface gives off itself. Added '
            'unconditionally; no light, normal, attenuation or spot affects it.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0, 0, 0, 1)',
        equation=N_('c = e_cm + … (first term of c_pri, GL 2.1 §2.14.1 p. 62)'),
        misconception=N_("e_cm is not the object's 'basic colour' (that is mostly d_cm): it shows even with every "
            'light off.'),
    ),
    "material.ambient": HelpEntry(
        symbol='a_cm',
        gl_name='GL_AMBIENT (glMaterial)',
        meaning=N_('Ambient reflectance of the material.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0.2, 0.2, 0.2, 1)',
        equation=N_('a_cm*a_cs (scene ambient) and att_i·spot_i·a_cm*a_cli (each light), c_pri, GL 2.1 '
            '§2.14.1 p. 62'),
        misconception=N_("a_cm is not a 'global' colour of its own: it multiplies the scene ambient a_cs and "
            "every light's a_cli."),
    ),
    "material.diffuse": HelpEntry(
        symbol='d_cm',
        gl_name='GL_DIFFUSE (glMaterial)',
        meaning=N_("Diffuse reflectance of the material: the object's main colour under white light. Its "
            'alpha is the alpha of the lit colour.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0.8, 0.8, 0.8, 1)',
        equation=N_('att_i·spot_i·max(n·VP_pli, 0)·d_cm*d_cli, VP_pli = unit vector from the vertex to light '
            'i, c_pri, GL 2.1 §2.14.1 p. 62'),
    ),
    "material.specular": HelpEntry(
        symbol='s_cm',
        gl_name='GL_SPECULAR (glMaterial)',
        meaning=N_("Specular colour of the material (a colour, Phong's k_s). The default black means no "
            'highlight.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0, 0, 0, 1)',
        equation=N_('att_i·spot_i·f_i·max(n·ĥ_i, 0)^s_rm·s_cm*s_cli; f_i = 1 only if n·VP_pli > 0 (eq. 2.2): '
            'the test is on the direction to the light, not on n·h_i. The highlight disappears when '
            'the light is behind the surface, even where n·ĥ_i > 0.'),
        misconception=N_('s_cm is the colour of the highlight, not its size: the size is set by the exponent s_rm.'),
    ),
    "material.shininess": HelpEntry(
        symbol='s_rm',
        gl_name='GL_SHININESS (glMaterial)',
        meaning=N_("Specular exponent of the material (one real number, Phong's n): larger = smaller, "
            'sharper highlight. 0 gives s_cm*s_cli wherever the light is in front of the surface '
            '(0^0 = 1).'),
        legal_range=N_('[0, 128] (GL_INVALID_VALUE outside)'),
        default='0',
        equation=N_('max(n·ĥ_i, 0)^s_rm in the specular term; ĥ_i = normalised half vector h_i (eq. 2.3)'),
        misconception=N_('s_rm is a scalar exponent, not a colour vector; the specular colour is s_cm.'),
    ),
    "light_model.ambient": HelpEntry(
        symbol='a_cs',
        gl_name='GL_LIGHT_MODEL_AMBIENT (glLightModel)',
        meaning=N_('Ambient colour of the scene: there even with every light disabled. Never attenuated.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0.2, 0.2, 0.2, 1)',
        equation='a_cm*a_cs, c_pri, GL 2.1 §2.14.1 p. 62',
    ),
    "light_model.local_viewer": HelpEntry(
        symbol='v_bs',
        gl_name='GL_LIGHT_MODEL_LOCAL_VIEWER (glLightModel)',
        meaning=N_('On: the viewer is at the eye (0, 0, 0) and the view direction changes over the object. '
            'Off: the viewer is infinitely far away along +z, view direction (0, 0, 1). Changes only '
            'the specular term.'),
        legal_range=N_('TRUE / FALSE'),
        default=N_('FALSE'),
        equation=N_('h_i = VP_pli + VP_e (on) or h_i = VP_pli + (0, 0, 1) (off), eq. 2.3'),
    ),
    "light_model.two_side": HelpEntry(
        symbol='t_bs',
        gl_name='GL_LIGHT_MODEL_TWO_SIDE (glLightModel)',
        meaning=N_('On: back faces are lit with the back material and the reversed normal −n. Off: back '
            'faces get the front material and the outward n, as if they were outside: the inside of '
            "an open object is dark when the light is on the viewer's side, and lit when the light "
            'is behind the object.'),
        legal_range=N_('TRUE / FALSE'),
        default=N_('FALSE'),
        equation=N_('GL 2.1 §2.14.1 p. 63: the back colour replaces n with −n'),
    ),
    "light_model.color_control": HelpEntry(
        symbol='c_es',
        gl_name='GL_LIGHT_MODEL_COLOR_CONTROL (glLightModel)',
        meaning=N_('SINGLE_COLOR: the specular term is part of the primary colour. SEPARATE_SPECULAR_COLOR: '
            'it goes into a secondary colour c_sec, added after texturing, so a texture does not '
            'darken the highlight. Without texture, and with no negative colour, both modes give the '
            'same colour at any one point, so per-fragment pictures are the same. Per vertex (what '
            'GL draws) they agree at every vertex too, but c_pri and c_sec are clamped at each vertex '
            '(§2.14.6), interpolated separately, and only then summed and clamped (§3.9): they differ '
            'inside a triangle where clamp(c_pri) + clamp(c_sec) is above 1 at some of its vertices '
            'and below 1 at others, and there SEPARATE_SPECULAR_COLOR is brighter.'),
        legal_range='GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR (GL 1.2+)',
        default='GL_SINGLE_COLOR',
        equation=N_('c_pri, GL 2.1 §2.14.1 p. 62; colour sum §3.9'),
    ),
    "light.enabled": HelpEntry(
        symbol='i',
        gl_name='GL_LIGHTi (glEnable)',
        meaning=N_("Only enabled lights are summed: a disabled light's whole term, its ambient included, is "
            'removed.'),
        legal_range=N_('TRUE / FALSE'),
        default=N_('FALSE for every light'),
        equation=N_('Σ over the enabled lights i'),
    ),
    "light.space": HelpEntry(
        symbol='—',
        gl_name=N_('modelview at glLight time'),
        meaning=N_('eye: position and spot direction are eye coordinates, as glLight under an identity '
            "modelview (the light moves with the camera: a headlight). world: the camera's view "
            'matrix moves them every frame, as glLight after gluLookAt (position by the 4×4 matrix, '
            'spot direction by its upper 3×3).'),
        legal_range=N_('eye / world'),
        default=N_('eye (this app)'),
        equation=N_('lighting is always computed in eye coordinates (GL 2.1 §2.14.1)'),
    ),
    "light.position": HelpEntry(
        symbol='P_pli',
        gl_name='GL_POSITION (glLight)',
        meaning=N_('Homogeneous position (x, y, z, w). w = 0: a directional light coming from direction (x, '
            'y, z), the same at every vertex. w ≠ 0: a positional light at (x/w, y/w, z/w).'),
        legal_range=N_('4 numbers within ±1e6; a directional light (w = 0) needs (x, y, z) ≠ 0; a point xyz/w '
            'stays within ±1e6'),
        default=N_('(0, 0, 1, 0): directional, shining along −z'),
        equation=N_('VP_pli = unit vector from the vertex to the light; att_i uses the distance ‖VP_pli‖ '
            '(eq. 2.4)'),
        misconception=N_('The unit vector VP_pli and the distance ‖VP_pli‖ are two different quantities.'),
    ),
    "light.directional": HelpEntry(
        symbol='w of P_pli',
        gl_name='GL_POSITION w (glLight)',
        meaning=N_('Directional sets w = 0: (x, y, z) is then the direction towards the light. Positional '
            'sets w = 1, keeping (x, y, z): the light sits at that point.'),
        legal_range='w = 0 or w ≠ 0',
        default=N_('w = 0 (directional)'),
        equation=N_('att_i = 1 exactly for a directional light (eq. 2.4); spot_i still applies if c_rli ≠ '
            '180 (eq. 2.5)'),
    ),
    "light.ambient": HelpEntry(
        symbol='a_cli',
        gl_name='GL_AMBIENT (glLight)',
        meaning=N_('Ambient intensity of light i: a property of the light, not of the material.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default=N_('(0, 0, 0, 1) for every light'),
        equation='att_i·spot_i·a_cm*a_cli, c_pri, GL 2.1 §2.14.1 p. 62',
        misconception=N_("a_cli is not a 'local ambient reflection colour': it is the light's ambient intensity, "
            "multiplied by the material's a_cm and by att_i·spot_i."),
    ),
    "light.diffuse": HelpEntry(
        symbol='d_cli',
        gl_name='GL_DIFFUSE (glLight)',
        meaning=N_('Diffuse intensity of light i.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default=N_('light 0: (1, 1, 1, 1); lights 1–7: (0, 0, 0, 1)'),
        equation='att_i·spot_i·max(n·VP_pli, 0)·d_cm*d_cli, c_pri, GL 2.1 §2.14.1 p. 62',
    ),
    "light.specular": HelpEntry(
        symbol='s_cli',
        gl_name='GL_SPECULAR (glLight)',
        meaning=N_('Specular intensity of light i.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default=N_('light 0: (1, 1, 1, 1); lights 1–7: (0, 0, 0, 1)'),
        equation='att_i·spot_i·f_i·max(n·ĥ_i, 0)^s_rm·s_cm*s_cli',
        misconception=N_('f_i = 1 only if n·VP_pli > 0 (eq. 2.2): the test is on the direction to the light, not '
            'on n·h_i. The highlight disappears when the light is behind the surface, even where '
            'n·ĥ_i > 0.'),
    ),
    "light.spot_direction": HelpEntry(
        symbol='s_dli',
        gl_name='GL_SPOT_DIRECTION (glLight)',
        meaning=N_('Axis of the spot cone, used normalised (ŝ_dli). Matters only when c_rli ≠ 180.'),
        legal_range=N_('3 numbers within ±1e6, not all 0'),
        default='(0, 0, −1)',
        equation=N_('spot_i = (P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli); 0 outside the cone; 1 if '
            'c_rli = 180 (eq. 2.5). P_pliV = unit vector from the light to the vertex. Lighting Lab, '
            'like Mesa, makes the cone test on the unclamped cosine P_pliV·ŝ_dli: a deviation from '
            'eq. 2.5 that matters only at c_rli = 90 with s_rli = 0, where eq. 2.5 would also light '
            'the half-space behind the light (spot_i = 0^0 = 1 there).'),
    ),
    "light.spot_exponent": HelpEntry(
        symbol='s_rli',
        gl_name='GL_SPOT_EXPONENT (glLight)',
        meaning=N_('Spot exponent: inside the cone the light is scaled by cos(angle to the axis)^s_rli. '
            'Larger = more concentrated on the axis; 0 = even across the cone.'),
        legal_range=N_('[0, 128] (GL_INVALID_VALUE outside)'),
        default='0',
        equation=N_('spot_i = (P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli); 0 outside the cone; 1 if '
            'c_rli = 180 (eq. 2.5). P_pliV = unit vector from the light to the vertex. Lighting Lab, '
            'like Mesa, makes the cone test on the unclamped cosine P_pliV·ŝ_dli: a deviation from '
            'eq. 2.5 that matters only at c_rli = 90 with s_rli = 0, where eq. 2.5 would also light '
            'the half-space behind the light (spot_i = 0^0 = 1 there).'),
        misconception=N_("s_rli is an exponent, not an angle; the cone's half-angle is c_rli."),
    ),
    "light.spot_cutoff": HelpEntry(
        symbol='c_rli',
        gl_name='GL_SPOT_CUTOFF (glLight)',
        meaning=N_('Half-angle of the spot cone in degrees (the full cone is 2·c_rli). Outside the cone '
            'spot_i = 0. The test compares cosines: inside when P_pliV·ŝ_dli ≥ cos(c_rli).'),
        legal_range=N_('[0, 90], or exactly 180 = no spot (anything else, e.g. 120, is GL_INVALID_VALUE)'),
        default='180 (no spot)',
        equation=N_('spot_i = (P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli); 0 outside the cone; 1 if '
            'c_rli = 180 (eq. 2.5). P_pliV = unit vector from the light to the vertex. Lighting Lab, '
            'like Mesa, makes the cone test on the unclamped cosine P_pliV·ŝ_dli: a deviation from '
            'eq. 2.5 that matters only at c_rli = 90 with s_rli = 0, where eq. 2.5 would also light '
            'the half-space behind the light (spot_i = 0^0 = 1 there).'),
        misconception=N_('spot_i = 1 only when c_rli = 180, for directional lights too: a directional light with '
            'c_rli ≠ 180 gets one constant spot factor for the whole object (possibly 0).'),
    ),
    "light.no_spot": HelpEntry(
        symbol='c_rli = 180',
        gl_name='GL_SPOT_CUTOFF 180 (glLight)',
        meaning=N_('Checked: c_rli = 180, so spot_i = 1 whatever the spot direction and exponent. '
            'Unchecked: a cone with half-angle c_rli in [0, 90]; values between 90 and 180 are '
            'illegal in GL.'),
        legal_range='180, or [0, 90]',
        default=N_('180 (checked)'),
        equation=N_('spot_i = (P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli); 0 outside the cone; 1 if '
            'c_rli = 180 (eq. 2.5). P_pliV = unit vector from the light to the vertex. Lighting Lab, '
            'like Mesa, makes the cone test on the unclamped cosine P_pliV·ŝ_dli: a deviation from '
            'eq. 2.5 that matters only at c_rli = 90 with s_rli = 0, where eq. 2.5 would also light '
            'the half-space behind the light (spot_i = 0^0 = 1 there).'),
        misconception=N_('spot_i = 1 only when c_rli = 180, for directional lights too: a directional light with '
            'c_rli ≠ 180 gets one constant spot factor for the whole object (possibly 0).'),
    ),
    "light.constant_attenuation": HelpEntry(
        symbol='k_0i',
        gl_name='GL_CONSTANT_ATTENUATION (glLight)',
        meaning=N_('Constant part of the attenuation denominator.'),
        legal_range=N_('≥ 0 (GL_INVALID_VALUE if negative, GL 2.1 Table 2.10). All three 0 is legal in GL, but '
            "att_i = 1/0 follows, so refusing it is Lighting Lab's own rule"),
        default=N_('1 (so the default att_i = 1: no fall-off)'),
        equation=N_('att_i = 1 / (k_0i + k_1i·d + k_2i·d²), d = ‖VP_pli‖ = distance from the vertex to the '
            'light, for a positional light; att_i = 1 for a directional light (eq. 2.4). It '
            'multiplies all three per-light terms.'),
        misconception=N_("att_i is not 'about 1/distance': it is 1/(k_0i + k_1i·d + k_2i·d²), which is 1/d only "
            "for k = (0, 1, 0). It scales the light's ambient term too, not only diffuse and "
            'specular, and it is exactly 1 for a directional light (w = 0).'),
    ),
    "light.linear_attenuation": HelpEntry(
        symbol='k_1i',
        gl_name='GL_LINEAR_ATTENUATION (glLight)',
        meaning=N_('Linear part of the attenuation denominator: multiplied by the distance d.'),
        legal_range=N_('≥ 0 (GL_INVALID_VALUE if negative, GL 2.1 Table 2.10). All three 0 is legal in GL, but '
            "att_i = 1/0 follows, so refusing it is Lighting Lab's own rule"),
        default='0',
        equation=N_('att_i = 1 / (k_0i + k_1i·d + k_2i·d²), d = ‖VP_pli‖ = distance from the vertex to the '
            'light, for a positional light; att_i = 1 for a directional light (eq. 2.4). It '
            'multiplies all three per-light terms.'),
        misconception=N_("att_i is not 'about 1/distance': it is 1/(k_0i + k_1i·d + k_2i·d²), which is 1/d only "
            "for k = (0, 1, 0). It scales the light's ambient term too, not only diffuse and "
            'specular, and it is exactly 1 for a directional light (w = 0).'),
    ),
    "light.quadratic_attenuation": HelpEntry(
        symbol='k_2i',
        gl_name='GL_QUADRATIC_ATTENUATION (glLight)',
        meaning=N_('Quadratic part of the attenuation denominator: multiplied by d² (physical fall-off).'),
        legal_range=N_('≥ 0 (GL_INVALID_VALUE if negative, GL 2.1 Table 2.10). All three 0 is legal in GL, but '
            "att_i = 1/0 follows, so refusing it is Lighting Lab's own rule"),
        default='0',
        equation=N_('att_i = 1 / (k_0i + k_1i·d + k_2i·d²), d = ‖VP_pli‖ = distance from the vertex to the '
            'light, for a positional light; att_i = 1 for a directional light (eq. 2.4). It '
            'multiplies all three per-light terms.'),
        misconception=N_("att_i is not 'about 1/distance': it is 1/(k_0i + k_1i·d + k_2i·d²), which is 1/d only "
            "for k = (0, 1, 0). It scales the light's ambient term too, not only diffuse and "
            'specular, and it is exactly 1 for a directional light (w = 0).'),
    ),
    "light.reset": HelpEntry(
        symbol='—',
        gl_name=N_('GL_LIGHTi initial state'),
        meaning=N_("Sets every parameter of this light to GL's initial state and keeps nothing, so the "
            'light ends up disabled. Light 0 gets white diffuse and specular, lights 1–7 black (GL '
            '2.1 Table 2.10).'),
    ),
    "term.emission": HelpEntry(
        symbol='e_cm',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_('Off: removes the emission e_cm from the sum. Solo: only e_cm, a flat colour no light '
            'changes.'),
        equation=N_('first term of c_pri, GL 2.1 §2.14.1 p. 62'),
    ),
    "term.global_ambient": HelpEntry(
        symbol='a_cm*a_cs',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_('Off: removes the scene ambient a_cm*a_cs. Solo: only a_cm*a_cs, a flat colour no light '
            'changes.'),
        equation=N_('second term of c_pri, GL 2.1 §2.14.1 p. 62, never attenuated'),
    ),
    "term.ambient": HelpEntry(
        symbol='att_i·spot_i·a_cm*a_cli',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_("Off: removes every light's ambient term. Solo: only those, still multiplied by "
            'att_i·spot_i, so a spot cone and distance fall-off show even in the ambient.'),
        equation=N_('first per-light term of c_pri, GL 2.1 §2.14.1 p. 62'),
    ),
    "term.diffuse": HelpEntry(
        symbol='att_i·spot_i·max(n·VP_pli, 0)·d_cm*d_cli',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_("Off: removes every light's diffuse term. Solo: only the Lambert shading, brightest "
            'where the surface faces the light.'),
        equation=N_('second per-light term of c_pri, GL 2.1 §2.14.1 p. 62'),
    ),
    "term.specular": HelpEntry(
        symbol='att_i·spot_i·f_i·max(n·ĥ_i, 0)^s_rm·s_cm*s_cli',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_("Off: removes every light's specular term (c_sec with SEPARATE_SPECULAR_COLOR). Solo: "
            'only the highlights (black everywhere if s_cm is black, the default).'),
        equation=N_('third per-light term of c_pri, GL 2.1 §2.14.1 p. 62; f_i: eq. 2.2, h_i: eq. 2.3'),
        misconception=N_('f_i = 1 only if n·VP_pli > 0 (eq. 2.2): the test is on the direction to the light, not '
            'on n·h_i. The highlight disappears when the light is behind the surface, even where '
            'n·ĥ_i > 0.'),
    ),
    "term.attenuation": HelpEntry(
        symbol='att_i',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_("A factor, not a term: it multiplies each light's ambient, diffuse and specular. Off: "
            'att_i = 1 for every light (no distance fall-off). Solo leaves it as it is.'),
        equation=N_('att_i = 1 / (k_0i + k_1i·d + k_2i·d²), d = ‖VP_pli‖ = distance from the vertex to the '
            'light, for a positional light; att_i = 1 for a directional light (eq. 2.4). It '
            'multiplies all three per-light terms.'),
        misconception=N_("att_i is not 'about 1/distance': it is 1/(k_0i + k_1i·d + k_2i·d²), which is 1/d only "
            "for k = (0, 1, 0). It scales the light's ambient term too, not only diffuse and "
            'specular, and it is exactly 1 for a directional light (w = 0).'),
    ),
    "term.spot": HelpEntry(
        symbol='spot_i',
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_("A factor, not a term: it multiplies each light's ambient, diffuse and specular. Off: "
            'spot_i = 1 for every light (no cones). Solo leaves it as it is.'),
        equation=N_('spot_i = (P_pliV⊙ŝ_dli)^s_rli if P_pliV⊙ŝ_dli ≥ cos(c_rli); 0 outside the cone; 1 if '
            'c_rli = 180 (eq. 2.5). P_pliV = unit vector from the light to the vertex. Lighting Lab, '
            'like Mesa, makes the cone test on the unclamped cosine P_pliV·ŝ_dli: a deviation from '
            'eq. 2.5 that matters only at c_rli = 90 with s_rli = 0, where eq. 2.5 would also light '
            'the half-space behind the light (spot_i = 0^0 = 1 there).'),
        misconception=N_('spot_i = 1 only when c_rli = 180, for directional lights too: a directional light with '
            'c_rli ≠ 180 gets one constant spot factor for the whole object (possibly 0).'),
    ),
    "term.solo": HelpEntry(
        symbol=N_('solo'),
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_('Show only this term: it goes on, the other four added terms go off. Press Solo again '
            '(or its Shift+key) to restore the switches as they were before. Soloing another term '
            'moves the solo. The factors attenuation and spot stay as they are; the sum is clamped '
            'to [0, 1] after the switches.'),
    ),
    "term.show": HelpEntry(
        symbol=N_('show'),
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_('Draws one factor alone instead of the lit colour: every enabled light adds its att_i '
            '(or spot_i) times its own colour d_cli, with no material and no n·VP, so the view shows '
            'where attenuation falls off or where the spot cone reaches (per vertex, too: see how '
            'Gouraud shading smears a cone). Press Show again (or Shift+6 / Shift+7) to return to '
            'the lit colour. Nothing of the scene changes.'),
    ),
    "term.all_on": HelpEntry(
        symbol=N_('all on'),
        gl_name=N_('Lighting Lab switch (not GL state)'),
        meaning=N_('Switches every term and factor on: the full GL equation. Forgets any solo and any '
            'factor view.'),
    ),
    "color_material.enabled": HelpEntry(
        symbol='c',
        gl_name='GL_COLOR_MATERIAL (glEnable)',
        meaning=N_('On: the material colour(s) chosen by mode, of the face(s) chosen by face, are each '
            "vertex's current colour c (glColor) instead of the glMaterial value. Off: with lighting on, "
            'the vertex colours change nothing, and Lighting Lab shows the material as glMaterial set it (a '
            'snapshot of GL\'s state). A real program keeps the last colour glColor sent in the tracked colours '
            'after glDisable, until glMaterial sets them again: the replacements are permanent (§2.14.3).'),
        legal_range=N_('on / off'),
        default=N_('off'),
        equation=N_('GL 2.1 §2.14.3: c replaces e_cm, a_cm, d_cm or s_cm in the equation of §2.14.1'),
        misconception=N_('glColor does not colour a lit object by itself: without GL_COLOR_MATERIAL only the '
            'material colours count once lighting is on (those glMaterial set, or the last glColor '
            'GL_COLOR_MATERIAL put in them before it was switched off).'),
    ),
    "color_material.face": HelpEntry(
        symbol=N_('face'),
        gl_name='glColorMaterial (face)',
        meaning=N_('Whose material tracks the vertex colour: the front material, the back material (it lights '
            'back faces only with two-sided lighting), or both.'),
        legal_range='GL_FRONT, GL_BACK, GL_FRONT_AND_BACK',
        default='GL_FRONT_AND_BACK',
        equation=N_('GL 2.1 §2.14.3'),
    ),
    "color_material.mode": HelpEntry(
        symbol=N_('mode'),
        gl_name='glColorMaterial (mode)',
        meaning=N_('Which material colour the vertex colour stands for: e_cm, a_cm, d_cm, s_cm, or a_cm and d_cm '
            'together. With d_cm tracked, the lit alpha is the vertex colour\'s alpha. s_rm cannot be '
            'tracked.'),
        legal_range='GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE',
        default='GL_AMBIENT_AND_DIFFUSE',
        equation=N_('GL 2.1 §2.14.3'),
    ),
    "vertex_color.pattern": HelpEntry(
        symbol='c',
        gl_name=N_('glColor (per vertex)'),
        meaning=N_("How each vertex's current colour is chosen: one colour everywhere, a gradient from the "
            'first colour at the smallest object x to the second at the largest, a checker of the two '
            'over object-space cubes of side 0.5, or, for a mesh file, the colour the file gives each vertex '
            '(v x y z r g b, alpha 1; white where a v line has none).'),
        legal_range=N_("one colour, gradient, checker; the mesh file's colours for a mesh file only"),
        default=N_('one colour, (1, 1, 1, 1): GL\'s initial current colour'),
        equation=N_('GL 2.1 §2.14.3: it enters the equation only through ColorMaterial'),
    ),
    "vertex_color.color": HelpEntry(
        symbol='c',
        gl_name='GL_CURRENT_COLOR (glColor)',
        meaning=N_('The first vertex colour: the only one with "one colour", the start of the gradient, one '
            'of the checker\'s two.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(1, 1, 1, 1)',
    ),
    "vertex_color.second_color": HelpEntry(
        symbol="c'",
        gl_name='GL_CURRENT_COLOR (glColor)',
        meaning=N_('The second vertex colour: the end of the gradient, the checker\'s other colour.'),
        legal_range=N_('any real per component, as in GL: negative and > 1 are legal (only the lit result is '
            'clamped to [0, 1]); Lighting Lab keeps every number within ±1e6'),
        default='(0, 0, 0, 1)',
    ),
    "transform.scale": HelpEntry(
        symbol='S',
        gl_name='glScale',
        meaning=N_('The object\'s scale per object axis, applied after the lights are placed, so it moves the '
            'object and not the lights. GL transforms normals by (M⁻¹)^T: a non-uniform or non-unit scale '
            'changes their length, and without GL_NORMALIZE every dot product with n scales with it.'),
        legal_range=N_('0.01 to 100 per axis, or −100 to −0.01 (a negative factor mirrors the object)'),
        default='(1, 1, 1)',
        equation=N_('M = View · steps · R · S; n = (M⁻¹)^T n_object, GL 2.1 §2.11.3'),
    ),
    "transform.rotation_axis": HelpEntry(
        symbol='R',
        gl_name=N_('glRotate (axis)'),
        meaning=N_('The axis the object turns about, in object space.'),
        legal_range=N_('any direction, not (0, 0, 0)'),
        default='(0, 1, 0)',
        equation=N_('GL 2.1 §2.11.2'),
    ),
    "transform.rotation_deg": HelpEntry(
        symbol='R',
        gl_name=N_('glRotate (angle)'),
        meaning=N_('The angle in degrees the object turns about the axis, counter-clockwise looking down the '
            'axis toward the origin. A rotation keeps unit normals unit.'),
        legal_range=N_('any angle in degrees'),
        default='0',
        equation=N_('GL 2.1 §2.11.2'),
    ),
    "transform.normals": HelpEntry(
        symbol='n',
        gl_name='GL_NORMALIZE / GL_RESCALE_NORMAL (glEnable)',
        meaning=N_('What GL does to the transformed normal (M⁻¹)^T n before lighting. GL_NORMALIZE: makes it '
            'unit. GL_RESCALE_NORMAL: multiplies it by f = 1/√(m31² + m32² + m33²) of M⁻¹, which makes it '
            'unit only when the scale is uniform. Neither: it is used as it is, so a scaled-up object gets '
            'darker (shorter normals) and a squashed one brighter along the squashed axis.'),
        legal_range=N_('neither, GL_RESCALE_NORMAL, GL_NORMALIZE'),
        default=N_('GL: neither. Lighting Lab: GL_NORMALIZE, as every preset before format version 3'),
        equation=N_('GL 2.1 §2.11.3'),
        misconception=N_('glScale does not only resize the object: it also scales its normals, and the lighting '
            'with them, unless GL_NORMALIZE is on.'),
    ),
    "faces.front_face": HelpEntry(
        symbol=N_('front'),
        gl_name='glFrontFace',
        meaning=N_('Which winding in the window is a front face: counter-clockwise or clockwise. It decides '
            'which faces get the back colour (two-sided lighting) and which are culled. Lighting Lab\'s '
            'meshes are counter-clockwise seen from outside; the GLUT teapot is clockwise.'),
        legal_range='GL_CCW, GL_CW',
        default='GL_CCW',
        equation=N_('GL 2.1 §2.14.1 (p. 63) and §3.5.1'),
    ),
    "faces.cull_face": HelpEntry(
        symbol=N_('cull'),
        gl_name='GL_CULL_FACE / glCullFace',
        meaning=N_('Faces that are not drawn at all: none, the back faces, or the front faces (then only the '
            'inside of a closed object shows, lit as back faces).'),
        legal_range=N_('none, GL_BACK, GL_FRONT'),
        default=N_('none (GL_CULL_FACE off; glCullFace GL_BACK)'),
        equation=N_('GL 2.1 §3.5.1'),
    ),
    "object.name": HelpEntry(
        symbol=N_('name'),
        gl_name=N_('the object\'s name'),
        meaning=N_('What the object list calls the object; GL has no names for objects, a program draws them one '
            'after another.'),
        legal_range=N_('any text'),
        default=N_('empty: the list shows the call that draws it'),
    ),
    "object.lighting": HelpEntry(
        symbol=N_('lit'),
        gl_name='GL_LIGHTING (glEnable)',
        meaning=N_('On: the lighting equation colours the object. Off: each vertex keeps its current colour '
            '(glColor, the vertex colours below), clamped to [0, 1], as GL draws helper geometry such as a wire '
            'cube at the light.'),
        legal_range=N_('on or off; glutWire* shapes are drawn unlit only'),
        default=N_('on'),
        equation=N_('GL 2.1 §2.14.1'),
    ),
    "shape.kind": HelpEntry(
        symbol=N_('shape'),
        gl_name=N_('the call that draws the object'),
        meaning=N_('One of Lighting Lab\'s shapes (fitted into the unit sphere), or a GLUT or GLU call with the '
            'numbers a program gives it, in that call\'s own object space: glutSolidSphere and gluSphere have '
            'their poles on z, glutSolidCone points along +z, glutSolidTeapot is drawn clockwise.'),
        legal_range=N_('sphere, teapot, torus, cube, plane; glutSolid*/glutWire* Sphere, Torus, Cone, Cube, Teapot; '
            'gluSphere, gluCylinder, gluDisk; a mesh file\'s part'),
        default=N_('a sphere'),
    ),
    "transform.steps": HelpEntry(
        symbol=N_('steps'),
        gl_name='glTranslate / glRotate / glScale / glMultMatrix',
        meaning=N_('The calls a program makes between glPushMatrix and the object, in the order it makes them: '
            'each multiplies the modelview on the right, so the last call acts on the object first.'),
        legal_range=N_('at most 32 calls'),
        default=N_('none'),
        equation=N_('M = View · steps · R · S; GL 2.1 §2.11.2'),
    ),
}


# The shading control's tooltips: which picture is GL's (English; translated where drawn).
SHADING: dict[str, str] = {
    "flat": N_('Flat: the equation at each vertex, as per vertex, but each triangle is filled with one '
            "vertex's colours, its provoking vertex: the last of its three (GL 2.1 §2.14.7). This is "
            'what OpenGL 1.x/2.1 draws with glShadeModel(GL_FLAT): every facet shows, and a '
            'highlight jumps from triangle to triangle.'),
    "per_vertex": N_('Per vertex (Gouraud): the equation at each vertex, its colours c_pri and c_sec '
            'interpolated across each triangle (GL 2.1 §2.14.7). This is what OpenGL 1.x/2.1 '
            'fixed-function lighting computes, and draws by default (glShadeModel(GL_SMOOTH)).'),
    "per_fragment": N_('Per fragment: the same equation at every pixel, with the interpolated eye position and '
            'the renormalised normal. Not what OpenGL 1.x/2.1 computes (it lights the vertices '
            'only): it is what a fragment shader gives, with sharper highlights and spot cones on a '
            'coarse mesh.'),
}

# The probe's (Alt + hover) line under its colour: whether the pixel is the equation at that point.
PROBE_NOTE: dict[str, str] = {
    "flat": N_('the equation at this point; the pixel, flat as GL draws it with glShadeModel(GL_FLAT), '
            "is the colour of the triangle's last vertex"),
    "per_vertex": N_('the equation at this point; the pixel, per vertex as GL 1.x/2.1 draws it, blends the '
            "vertices' colours"),
    "per_fragment": N_('the equation at this point, as per-fragment shading draws it; GL 1.x/2.1 lights the '
            'vertices only'),
}


def entry(key: str) -> HelpEntry:
    try:
        return ENTRIES[key]
    except KeyError:
        raise KeyError(f"no help text for {key!r}") from None


def label(key: str) -> str:
    """The visible widget label: symbol and GL name, e.g. "s_rm  GL_SHININESS" (no ## suffix); a symbol that is
    a word ("front", "cull") in the current language."""
    found = entry(key)
    return f"{_(found.symbol)}  {_(found.gl_token)}"  # a GL name is no msgid and stays; words are translated


def tooltip(key: str) -> str:
    """The entry as multi-line text for a help marker: header, meaning, then the lines that apply."""
    found = entry(key)
    lines = [f"{_(found.symbol)}   {_(found.gl_name)}", _(found.meaning)]
    if found.legal_range:
        lines.append(_("Range: {text}").format(text=_(found.legal_range)))
    if found.default:
        lines.append(_("GL default: {text}").format(text=_(found.default)))
    if found.equation:
        lines.append(_("Equation: {text}").format(text=_(found.equation)))
    if found.misconception:
        lines.append(_("Common mistake: {text}").format(text=_(found.misconception)))
    return "\n".join(lines)
