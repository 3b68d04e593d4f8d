"""Tier 2: the numpy lighting equation against the driver's real fixed-function lighting (Mesa via EGL).

Part 1 reproduces spec.md §4.5's measured vectors through the harness (tests/ffgl.py), which shows the
harness sets GL state and reads colours back correctly. Part 2 compares app.lighting.evaluate with GL
on hundreds of seeded random scenes, with the implementation-defined corners of spec §4 excluded by
name; part 3 checks the spec's own value at each of those corners against evaluate alone.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import warnings
from collections import Counter
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from app.core import presets
from app.core.camera import model_matrix, normal_matrix, rescale_factor, view_matrix
from app.core.geometry import build_mesh, vertex_colors
from app.core.lighting import LightingResult, evaluate, evaluate_object, scaled_normal
from app.core.model import (
    MAX_LIGHTS,
    Material,
    Scene,
    SceneObject,
    Shape,
    Step,
    Terms,
    check_attenuation,
    default_light,
    opengl_defaults,
)
from tests.ffgl import (
    REQUIRE_REFERENCE,
    FixedFunctionGL,
    FixedFunctionUnavailable,
    reference_unavailable,
    scene_with_terms_as_gl_state,
)

pytestmark = pytest.mark.gl

TOLERANCE = 1e-4  # per channel, absolute: float32 rsq/pow in llvmpipe vs float64 (spec §4.3 step 9)
REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def ffgl() -> Iterator[FixedFunctionGL]:
    """One compatibility-profile EGL context for the whole module, closed at its end."""
    try:
        context = FixedFunctionGL()
    except FixedFunctionUnavailable as error:
        reference_unavailable(error)
    with context:
        yield context


# ---- part 1: spec.md §4.5 measured vectors, through the harness ----


def _defaults_with(front: dict[str, object] | None = None, light0: dict[str, object] | None = None,
                   model: dict[str, object] | None = None, back: Material | None = None) -> Scene:
    """GL's defaults with LIGHT0 on (spec §4.5's starting point), changed as given."""
    scene = opengl_defaults()
    for target, values in ((scene.material.front, front), (scene.lights[0], light0), (scene.light_model, model)):
        for name, value in (values or {}).items():
            setattr(target, name, value)
    if back is not None:
        scene.material.back = back
    return scene


EMERALD = dict(ambient=[0.0215, 0.1745, 0.0215, 1.0], diffuse=[0.07568, 0.61424, 0.07568, 1.0],
               specular=[0.633, 0.727811, 0.633, 1.0], shininess=76.8)
E5_LIGHT = dict(position=[0.0, 0.0, 0.0, 1.0], ambient=[0.1, 0.1, 0.1, 1.0], spot_direction=[0.0, 0.0, -1.0],
                spot_cutoff=30.0, spot_exponent=2.0, constant_attenuation=1.0, linear_attenuation=0.5,
                quadratic_attenuation=0.25)
E5_MATERIAL = dict(specular=[0.5, 0.5, 0.5, 1.0], shininess=10.0)
E7_SPOT = dict(spot_cutoff=30.0, spot_exponent=4.0)
E12_BACK = Material(ambient=[0.0, 0.0, 1.0, 1.0], diffuse=[1.0, 0.0, 0.0, 0.25])
SIN60, COS60 = math.sin(math.radians(60.0)), 0.5


def _grey(value: float, alpha: float = 1.0) -> tuple[float, float, float, float]:
    return (value, value, value, alpha)


@dataclass
class MeasuredVector:
    """One row of spec.md §4.5: a scene, one vertex (eye space) and Mesa's measured colour."""

    name: str
    scene: Scene
    position: tuple[float, float, float]
    normal: tuple[float, float, float]
    expected: tuple[float, float, float, float]
    face: str = "front"
    color: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)  # glColor, which ColorMaterial tracks
    space: str = "eye"  # "object": position and normal in object space, under View · R · S (lit_object)

    def through_gl(self, ffgl: FixedFunctionGL) -> np.ndarray:
        colors = np.array([self.color])
        if self.space == "object":
            return ffgl.lit_object(self.scene, np.array([self.position]), np.array([self.normal]), self.face, colors)
        return ffgl.lit_colors(self.scene, np.array([self.position]), np.array([self.normal]), self.face, colors)

    def through_evaluate(self) -> np.ndarray:
        colors = np.array([self.color])
        if self.space == "object":
            return evaluate_object(self.scene, np.array([self.position]), np.array([self.normal]), self.face,
                                   colors).color
        return evaluate(self.scene, np.array([self.position]), np.array([self.normal]), self.face,
                        colors=colors).color


def _with(scene: Scene, **changes: object) -> Scene:
    """`scene` with the new state's fields changed: color_material_enabled, normals, scale, identity_view."""
    if changes.get("color_material_enabled"):
        scene.color_material.enabled = True
    if "normals" in changes:
        scene.transform.normals = changes["normals"]  # type: ignore[assignment]
    if "scale" in changes:
        scene.transform.scale = list(changes["scale"])  # type: ignore[call-overload]
    if changes.get("identity_view"):  # the eye at the origin looking down −z: View = I, so MV = R · S
        scene.camera.eye, scene.camera.target = [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]
    return scene


MEASURED = [
    MeasuredVector("E1", _defaults_with(), (0, 0, -5), (0, 0, 1), _grey(0.84)),
    MeasuredVector("E2", _defaults_with(), (0, 0, -5), (SIN60, 0, COS60), _grey(0.44)),
    MeasuredVector("E2b", _defaults_with(), (0, 0, -5), (0, 0, -1), _grey(0.04)),
    MeasuredVector("E3", _defaults_with(front=dict(specular=[1.0, 1.0, 1.0, 1.0], shininess=0.0)),
                   (0, 0, -5), (SIN60, 0, COS60), _grey(1.0)),
    MeasuredVector("E4", _defaults_with(front=EMERALD, light0=dict(position=[0.0, 3.0, 3.0, 0.0])),
                   (0, 0, -5), (0, 0, 1), (0.059261, 0.470898, 0.059261, 1.0)),
    # §4.5 gives E4b to 4 digits (0.7072), and its rounded normal alone moves the value by up to 2e-5.
    MeasuredVector("E4b", _defaults_with(front=EMERALD, light0=dict(position=[0.0, 3.0, 3.0, 0.0])),
                   (0, 0, -5), (0, 0.382683, 0.923880), (0.7072, 1.0, 0.7072, 1.0)),
    MeasuredVector("E5", _defaults_with(front=E5_MATERIAL, light0=E5_LIGHT), (0.5, 0, -2), (0, 0, 1),
                   _grey(0.423341)),
    MeasuredVector("E5b", _defaults_with(front=E5_MATERIAL, light0=E5_LIGHT), (1.5, 0, -2), (0, 0, 1),
                   _grey(0.04)),
    MeasuredVector("E5c", _defaults_with(front=E5_MATERIAL, light0=E5_LIGHT, model=dict(local_viewer=True)),
                   (0.5, 0, -2), (0, 0, 1), _grey(0.394581)),
    # E5d: the colour sum clamp(c_pri + c_sec) is E5's value; test_e5d_parts checks c_pri and c_sec.
    MeasuredVector("E5d", _defaults_with(front=E5_MATERIAL, light0=E5_LIGHT,
                                         model=dict(color_control="separate_specular_color")),
                   (0.5, 0, -2), (0, 0, 1), _grey(0.423341)),
    MeasuredVector("E6", _defaults_with(front=dict(specular=[1.0, 1.0, 1.0, 1.0], shininess=1.0),
                                        light0=dict(position=[0.0, 1.0, -0.2, 0.0])),
                   (0, 0, -5), (0, 0, 1), _grey(0.04)),
    MeasuredVector("E7", _defaults_with(light0=dict(spot_direction=[0.0, 0.0, -1.0], **E7_SPOT)),
                   (0, 0, -5), (0, 0, 1), _grey(0.84)),
    MeasuredVector("E7b", _defaults_with(light0=dict(spot_direction=[1.0, 0.0, 0.0], **E7_SPOT)),
                   (0, 0, -5), (0, 0, 1), _grey(0.04)),
    MeasuredVector("E7c", _defaults_with(light0=dict(spot_direction=[0.5, 0.0, -1.0], **E7_SPOT)),
                   (0, 0, -5), (0, 0, 1), _grey(0.552)),
    MeasuredVector("E11", _defaults_with(front=dict(specular=[1.0, 1.0, 1.0, 1.0], shininess=0.0,
                                                    diffuse=[0.0, 0.0, 0.0, 1.0]),
                                         light0=dict(position=[0.1, -1.0, 0.0, 0.0]), model=dict(local_viewer=True)),
                   (5, 0, 0), (1, 0, 0), _grey(1.0)),
    MeasuredVector("E12 two_side=1", _defaults_with(back=E12_BACK, model=dict(two_side=True)),
                   (0, 0, -5), (0, 0, -1), (1.0, 0.0, 0.2, 0.25), face="back"),
    MeasuredVector("E12 two_side=0", _defaults_with(back=E12_BACK), (0, 0, -5), (0, 0, -1), _grey(0.04),
                   face="back"),
    # E8: ColorMaterial at its defaults (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE): a_cm = d_cm = glColor
    MeasuredVector("E8", _with(_defaults_with(), color_material_enabled=True), (0, 0, -5), (0, 0, 1),
                   (0.6, 0.3, 0.0, 0.5), color=(0.5, 0.25, 0.0, 0.5)),
    MeasuredVector("E8 off", _defaults_with(), (0, 0, -5), (0, 0, 1), _grey(0.84), color=(0.5, 0.25, 0.0, 0.5)),
    # E9: a normal of length 2; without GL_NORMALIZE every dot product doubles (unclamped 1.64)
    MeasuredVector("E9 NORMALIZE off", _with(_defaults_with(), normals="none"), (0, 0, -5), (0, 0, 2), _grey(1.0)),
    MeasuredVector("E9 NORMALIZE on", _with(_defaults_with(), normals="normalize"), (0, 0, -5), (0, 0, 2),
                   _grey(0.84)),
    # E10: MV = scale(2), a unit object normal: (M⁻¹)ᵀn has length 0.5 without GL_RESCALE_NORMAL
    MeasuredVector("E10 RESCALE off", _with(_defaults_with(), normals="none", scale=(2, 2, 2), identity_view=True),
                   (0, 0, -2.5), (0, 0, 1), _grey(0.44), space="object"),
    MeasuredVector("E10 RESCALE on", _with(_defaults_with(), normals="rescale_normal", scale=(2, 2, 2),
                                           identity_view=True),
                   (0, 0, -2.5), (0, 0, 1), _grey(0.84), space="object"),
]


@pytest.mark.parametrize("vector", MEASURED, ids=[v.name for v in MEASURED])
def test_measured_vector_through_harness(ffgl: FixedFunctionGL, vector: MeasuredVector) -> None:
    got = vector.through_gl(ffgl)
    np.testing.assert_allclose(got[0], vector.expected, rtol=0, atol=TOLERANCE,
                               err_msg=f"{vector.name} through FixedFunctionGL")


@pytest.mark.parametrize("vector", MEASURED, ids=[v.name for v in MEASURED])
def test_measured_vector_through_evaluate(vector: MeasuredVector) -> None:
    np.testing.assert_allclose(vector.through_evaluate()[0], vector.expected, rtol=0, atol=TOLERANCE,
                               err_msg=f"{vector.name} through evaluate")


def test_e5d_parts(ffgl: FixedFunctionGL) -> None:
    """E5d: feedback returns c_pri only; c_sec is measured by the specular-only single-colour draw."""
    scene = next(v.scene for v in MEASURED if v.name == "E5d")
    primary, secondary = ffgl.primary_secondary(scene, np.array([[0.5, 0, -2]]), np.array([[0, 0, 1.0]]))
    assert secondary is not None
    np.testing.assert_allclose(primary[0], _grey(0.282230), atol=TOLERANCE)
    np.testing.assert_allclose(secondary[0], _grey(0.141111), atol=TOLERANCE)


def test_e8_tracked_colour_stays_after_color_material_is_disabled(ffgl: FixedFunctionGL) -> None:
    """§2.14.3: "the replaced values remain": GL keeps d_cm = glColor after ColorMaterial is disabled, until
    glMaterial sets it again; the harness reloads glMaterial with ColorMaterial off, so each scene starts fresh."""
    e8 = next(v for v in MEASURED if v.name == "E8")
    e8.through_gl(ffgl)
    off = next(v for v in MEASURED if v.name == "E8 off")
    np.testing.assert_allclose(off.through_gl(ffgl)[0], _grey(0.84), atol=TOLERANCE)


def test_18_after_only_gldisable_gl_keeps_the_last_glcolor_where_the_app_shows_the_glmaterial_grey(
        ffgl: FixedFunctionGL) -> None:
    """Lesson 18's notes: Lighting Lab shows a snapshot (the material as glMaterial set it, ColorMaterial off),
    which is what GL draws when glMaterial follows glDisable(GL_COLOR_MATERIAL); a program that only calls
    glDisable lights the sphere in the last colour glColor sent while ColorMaterial was on (§2.14.3)."""
    scene = presets.load(REPO / "presets" / "lessons" / "18-glcolor-with-lighting.json")
    assert scene.color_material.enabled and scene.color_material.mode == "ambient_and_diffuse"
    mesh = build_mesh(scene.shape.kind, scene.shape.tessellation)
    view = view_matrix(scene.camera)
    positions = mesh.positions.astype(np.float64) @ view[:3, :3].T + view[:3, 3]  # eye space
    normals = mesh.normals.astype(np.float64) @ np.linalg.inv(view[:3, :3])  # (M⁻¹)ᵀn, eye space
    colors = vertex_colors(mesh.positions, scene.vertex_color)
    GL = ffgl._GL
    ffgl.lit_colors(scene, positions, normals, colors=colors)  # the gradient drawn with ColorMaterial on
    # a colour array leaves the current colour undefined after glDrawArrays: the program's last glColor call
    last = [float(c) for c in np.asarray(colors, dtype=np.float32)[-1]]
    GL.glColor4f(*last)
    GL.glDisable(GL.GL_COLOR_MATERIAL)  # and then nothing but glDisable
    only_disabled = ffgl._feedback_points(np.ascontiguousarray(positions, dtype=np.float32),
                                          np.ascontiguousarray(normals, dtype=np.float32),
                                          np.ascontiguousarray(colors, dtype=np.float32))
    kept = scene.copy()
    kept.color_material.enabled = False
    for material in (kept.material.front, kept.material.back):
        material.ambient, material.diffuse = list(last), list(last)
    np.testing.assert_allclose(only_disabled, ffgl.lit_colors(kept, positions, normals), atol=TOLERANCE)
    off = scene.copy()
    off.color_material.enabled = False
    snapshot = evaluate(off, positions, normals).color  # what the app draws: the glMaterial grey
    np.testing.assert_allclose(ffgl.lit_colors(off, positions, normals, colors=colors), snapshot, atol=TOLERANCE)
    assert np.ptp(snapshot[:, :3], axis=1).max() < 1e-9  # grey
    assert np.ptp(only_disabled[:, :3], axis=1).max() > 0.2  # one colour, not grey
    assert np.abs(only_disabled - snapshot).max() > 0.2


# ---- the harness itself ----


def test_harness_reports_its_driver(ffgl: FixedFunctionGL) -> None:
    assert ffgl.renderer and ffgl.version  # FixedFunctionGL refuses core-profile contexts itself


def test_colours_do_not_depend_on_projection_or_batching(ffgl: FixedFunctionGL) -> None:
    """Lighting is in eye space: a far-away extra point (other glOrtho box) or many batches change nothing."""
    rng = np.random.default_rng(7)
    scene = next(v.scene for v in MEASURED if v.name == "E5c")
    positions = rng.uniform(-3, 3, (20000, 3)) + (0, 0, -3)
    normals = rng.normal(size=(20000, 3))
    for face in ("front", "back"):
        whole = ffgl.lit_colors(scene, positions, normals, face)
        small = ffgl.lit_colors(scene, positions[:10], normals[:10], face)
        far = ffgl.lit_colors(scene, np.vstack([positions[:10], [[900, -700, 5000]]]),
                              np.vstack([normals[:10], [[0, 0, 1]]]), face)
        np.testing.assert_array_equal(whole[:10], small)
        np.testing.assert_array_equal(far[:10], small)


def test_scene_with_terms_as_gl_state() -> None:
    scene = opengl_defaults()
    scene.material.front.emission = [0.3, 0.2, 0.1, 0.7]
    scene.lights[0].ambient = [0.5, 0.5, 0.5, 0.9]
    scene.lights[0].spot_cutoff = 30.0
    scene.lights[0].linear_attenuation = 2.0
    scene.terms = Terms(emission=False, global_ambient=False, ambient=False, diffuse=False, specular=False,
                        attenuation=False, spot=False)
    gl_scene = scene_with_terms_as_gl_state(scene)
    assert gl_scene.terms == Terms()
    assert gl_scene.material.front.emission == [0.0, 0.0, 0.0, 0.7]
    assert gl_scene.light_model.ambient[:3] == [0.0, 0.0, 0.0]
    light = gl_scene.lights[0]
    assert light.ambient[:3] == light.diffuse[:3] == light.specular[:3] == [0.0, 0.0, 0.0]
    assert (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation) == (1, 0, 0)
    assert light.spot_cutoff == 180.0
    assert gl_scene.material.front.diffuse == scene.material.front.diffuse  # d_cm.a is the lit alpha
    assert scene.terms.emission is False  # the input is not modified


def test_lit_colors_refuses_term_switches(ffgl: FixedFunctionGL) -> None:
    scene = opengl_defaults()
    scene.terms.specular = False
    with pytest.raises(ValueError, match="scene_with_terms_as_gl_state"):
        ffgl.lit_colors(scene, np.zeros((1, 3)), np.array([[0, 0, 1.0]]))


def test_close_leaves_the_process_usable_for_other_contexts() -> None:
    """After close(), a moderngl EGL context (and GLX, where there is a display) still works."""
    script = "\n".join([
        "import os, sys",
        "sys.path.insert(0, sys.argv[1])",
        "import moderngl, numpy as np",
        "from app.core.model import opengl_defaults",
        "from tests.ffgl import FixedFunctionGL, FixedFunctionUnavailable",
        "try:",
        "    gl = FixedFunctionGL()",
        "except FixedFunctionUnavailable as error:",
        "    print('unavailable:', error)",
        "    sys.exit(3)",
        "with gl:",
        "    gl.lit_colors(opengl_defaults(), np.zeros((1, 3)), np.array([[0.0, 0.0, 1.0]]))",
        "moderngl.create_standalone_context(backend='egl').release()",
        "if os.environ.get('DISPLAY'):",
        "    moderngl.create_standalone_context().release()  # GLX",
        "with FixedFunctionGL():",
        "    pass",
        "print('ok')",
    ])
    result = subprocess.run([sys.executable, "-c", script, str(REPO)], capture_output=True, text=True,
                            timeout=60)
    if result.returncode == 3 and result.stdout.startswith("unavailable:"):
        reference_unavailable(result.stdout.removeprefix("unavailable:").strip())
    assert result.returncode == 0 and result.stdout.strip().endswith("ok"), result.stderr[-2000:]


HIDE_REFERENCE_PLUGIN = """
import tests.ffgl


def _hidden():
    raise tests.ffgl.FixedFunctionUnavailable("hidden by the test's plugin")


tests.ffgl._import_gl = _hidden
"""


def test_without_the_reference_ci_fails_and_says_why(tmp_path: Path) -> None:
    """Under LIGHTING_LAB_REQUIRE_REFERENCE=1 (.ci/run) a missing reference fails the tests, not skips them."""
    (tmp_path / "hide_reference.py").write_text(HIDE_REFERENCE_PLUGIN, encoding="utf-8")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), str(REPO)]), **{REQUIRE_REFERENCE: "1"})
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "hide_reference", "-p", "no:cacheprovider", "-q", "-rfEs",
         "tests/test_fixed_function.py::test_harness_reports_its_driver"],
        cwd=REPO, env=env, capture_output=True, text=True, timeout=120)
    output = result.stdout + result.stderr
    assert result.returncode == 1, output
    assert "1 error" in output and "skipped" not in output, output
    assert f"required here ({REQUIRE_REFERENCE}=1) but unavailable: hidden by the test's plugin" in output, output


def test_without_the_reference_elsewhere_the_tests_skip_and_say_why(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(REQUIRE_REFERENCE, raising=False)
    with pytest.raises(pytest.skip.Exception, match="no fixed-function GL reference .*: no libEGL"):
        reference_unavailable("no libEGL")
    monkeypatch.setenv(REQUIRE_REFERENCE, "1")
    with pytest.raises(pytest.fail.Exception, match="required here .* but unavailable: no libEGL"):
        reference_unavailable("no libEGL")


# ---- part 2: evaluate vs GL on random scenes ----

# Mesa compiles one fixed-function shader per state key (which lights are on, directional, spot or
# attenuated; local viewer; two-sided; separate specular; s_rm = 0), 0.1–0.7 s each on llvmpipe. So the
# scenes come in families that share a key and differ in every continuous value.
N_FAMILIES = 48
SCENES_PER_FAMILY = 6
VERTICES_PER_FACE = 320
SEED = 20240611
BLOCKS = 4  # test cases the families are spread over, so that a failure report stays short

# Corner cases that are implementation-defined (spec §4) or ill-conditioned in float32, EXCLUDED from
# the random data: a vertex where GL and the spec may legitimately disagree is dropped (per-vertex masks,
# counted per reason), a state Mesa gets wrong is not generated. Part 3 checks the spec's own value at
# each of them against evaluate alone, and the Mesa tests there show why each exclusion exists.
CONE_MARGIN = 1e-4  # [cone] Mesa's cone test is strict, cos > cos c_rli; the spec has ≥ (§4.3 step 3):
#   keep |P_pliV·ŝ_dli − cos c_rli| > 1e-4.
N_DOT_VP_MARGIN = 1e-4  # [f_i] f_i jumps at n·VP = 0 and float32 rounding picks either side: keep |n·VP| > 1e-4.
H_MIN = 1e-3  # [h = 0] ‖h_i‖ ≈ 0 (the light shines straight into the viewer): ĥ_i undefined (§1.5).
DISTANCE_MIN = 0.25  # [light on vertex] ‖VP_pli‖ ≈ 0: VP_pli undefined.
POW_SLOPE_MAX = 128.0  # [pow near 0] b^e with 0 < e < 1 has slope e·b^(e−1) → ∞ as b → 0+, so float32's
#   ~1e-6 error in the base b (a dot product of renormalised vectors) grows past the tolerance. Dropped
#   where the slope exceeds 128, the slope of b^128 at b = 1 which the tolerance must absorb anyway; this
#   applies to n⊙ĥ_i with a small s_rm and to the spot cosine with a small s_rli.
ZERO_POW_BASE = 1e-4  # [0⁰] s_rm = 0 and n⊙ĥ_i ≤ 0: the spec's 0⁰ = 1. Mesa agrees when every lit face
#   has s_rm = 0 (emit_degenerate_lit); otherwise its pow(0, 0) gives 0: there keep n⊙ĥ_i > 1e-4.
# [all-zero attenuation] k = (0, 0, 0) gives att = 1/0 (the model refuses it): never generated.
# [Mesa: s_rm = 0 with a spot or attenuated light] when every lit face has s_rm = 0, Mesa's shader feeds
#   n·VP as the LIT exponent (ffvertex_prog.c build_lighting: dots = replicate(n·VP), then emit_lit), so
#   the specular factor of a spot or attenuated light is (n·VP)^(n·VP), not 1: never generated.


@dataclass
class Structure:
    """What Mesa's fixed-function shader key depends on; the scenes of one family share it."""

    enabled: list[bool]
    directional: list[bool]
    spot: list[bool]
    attenuated: list[bool]
    local_viewer: bool
    two_side: bool
    color_control: str
    zero_shininess: tuple[bool, bool]  # front, back
    terms: Terms


def _f32(values: object) -> list[float]:
    """Float32-representable values, so GL and evaluate start from the same numbers."""
    return [float(v) for v in np.asarray(values, dtype=np.float32).reshape(-1)]


def _unit(rng: np.random.Generator, count: int | None = None) -> np.ndarray:
    v = rng.normal(size=(3,) if count is None else (count, 3))
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _random_structure(rng: np.random.Generator) -> Structure:
    count = int(rng.integers(1, MAX_LIGHTS + 1))
    enabled = np.zeros(MAX_LIGHTS, dtype=bool)
    enabled[rng.choice(MAX_LIGHTS, size=count, replace=False)] = True
    structure = Structure(
        enabled=enabled.tolist(),
        directional=(rng.random(MAX_LIGHTS) < 0.4).tolist(),
        spot=(rng.random(MAX_LIGHTS) < 0.6).tolist(),
        attenuated=(rng.random(MAX_LIGHTS) < 0.6).tolist(),
        local_viewer=bool(rng.random() < 0.5),
        two_side=bool(rng.random() < 0.5),
        color_control="separate_specular_color" if rng.random() < 0.4 else "single_color",
        zero_shininess=(bool(rng.random() < 0.2), bool(rng.random() < 0.2)),
        terms=Terms(**{name: bool(rng.random() < 0.8) for name in vars(Terms())}),
    )
    every_lit_face_zero = structure.zero_shininess[0] and (structure.zero_shininess[1] or not structure.two_side)
    if every_lit_face_zero and structure.terms.specular:  # [Mesa: s_rm = 0 with a spot or attenuated light]
        structure.spot = [False] * MAX_LIGHTS
        structure.attenuated = [False] * MAX_LIGHTS
    return structure


def _color(rng: np.random.Generator) -> list[float]:
    kind = rng.random()
    if kind < 0.1:
        return [0.0, 0.0, 0.0, 1.0]
    if kind < 0.35:
        return _f32(np.append(rng.uniform(0.0, 1.0, 3), 1.0))
    return _f32(np.append(rng.uniform(-0.5, 1.5, 3), rng.uniform(-0.25, 1.25)))  # negative and > 1 too


def _exponent(rng: np.random.Generator, p_zero: float) -> float:
    """s_rm or s_rli in [0, 128], with extra weight on 0, 128 and (0, 1)."""
    kind = rng.random()
    if kind < p_zero:
        return 0.0
    if kind < p_zero + 0.12:
        return 128.0
    if kind < p_zero + 0.27:
        return _f32(rng.uniform(0.0, 1.0))[0] or 0.5
    return _f32(rng.uniform(0.0, 128.0))[0] or 1.0


def _material(rng: np.random.Generator, zero_shininess: bool) -> Material:
    return Material(emission=_color(rng), ambient=_color(rng), diffuse=_color(rng), specular=_color(rng),
                    shininess=0.0 if zero_shininess else _exponent(rng, p_zero=0.0))


def _random_scene(rng: np.random.Generator, structure: Structure) -> tuple[Scene, np.ndarray]:
    """A scene of the family `structure` with random values for everything else, and the world-space
    centre of its vertex cloud."""
    scene = Scene(name="random")
    scene.material.front = _material(rng, structure.zero_shininess[0])
    scene.material.back = _material(rng, structure.zero_shininess[1])
    model = scene.light_model
    model.ambient = _color(rng)
    model.local_viewer, model.two_side = structure.local_viewer, structure.two_side
    model.color_control = structure.color_control  # type: ignore[assignment]
    scene.terms = Terms(**vars(structure.terms))
    target = rng.uniform(-1.0, 1.0, 3)
    eye = target + _unit(rng) * rng.uniform(2.0, 12.0)
    up = _unit(rng)
    while abs(up @ (target - eye)) > 0.95 * np.linalg.norm(target - eye):
        up = _unit(rng)
    scene.camera.eye, scene.camera.target, scene.camera.up = _f32(eye), _f32(target), _f32(up)
    view = view_matrix(scene.camera)
    target_eye = (view @ np.append(target, 1.0))[:3]

    for index in range(MAX_LIGHTS):  # disabled lights get random state too: it must be ignored
        light = scene.lights[index] = default_light(index)
        light.enabled = structure.enabled[index]
        light.space = "world" if rng.random() < 0.5 else "eye"
        centre = target if light.space == "world" else target_eye  # the vertex cloud, in the light's space
        if structure.directional[index]:
            direction = [0.0, 0.0, 1.0] if rng.random() < 0.1 else _unit(rng) * rng.uniform(0.2, 3.0)
            light.position = _f32(np.append(direction, 0.0))
            aim = -np.asarray(light.position[:3])
        else:
            w = float(rng.choice([1.0, 1.0, 1.0, 2.0, 0.5, -1.0]))
            point = centre + _unit(rng) * rng.uniform(1.0, 7.0)
            light.position = _f32(np.append(point * w, w))
            aim = centre - np.asarray(light.position[:3]) / light.position[3]
        light.ambient, light.diffuse, light.specular = _color(rng), _color(rng), _color(rng)
        aim = aim / np.linalg.norm(aim)
        light.spot_direction = _f32(_unit(rng) * 2.0 if rng.random() < 0.2 else aim + 0.4 * rng.normal(size=3))
        light.spot_exponent = _exponent(rng, p_zero=0.25)
        if structure.spot[index]:
            kind = rng.random()
            light.spot_cutoff = 90.0 if kind < 0.15 else 0.0 if kind < 0.2 else _f32(rng.uniform(0.0, 90.0))[0]
        if structure.attenuated[index]:
            k = [0.0 if rng.random() < 0.3 else rng.uniform(0.2, 2.0),
                 0.0 if rng.random() < 0.3 else rng.uniform(0.0, 1.0),
                 0.0 if rng.random() < 0.4 else rng.uniform(0.0, 0.3)]
            if k[0] < 0.2 and k[1] < 0.2 and k[2] < 0.05:  # att stays ≤ 1/(0.2·d); never (0, 0, 0)
                k[1] = rng.uniform(0.2, 1.0)
            if k == [1.0, 0.0, 0.0]:
                k[1] = 0.5
            light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = _f32(k)
    return scene, target


def _random_vertices(rng: np.random.Generator, scene: Scene, centre_world: np.ndarray,
                     count: int) -> tuple[np.ndarray, np.ndarray]:
    """Eye-space positions (N, 3) around the scene's target, none at the eye, and normals (N, 3);
    15% of the normals point along one light's ĥ, where high shininess matters."""
    view = view_matrix(scene.camera)
    V = (centre_world + rng.uniform(-3.0, 3.0, (count, 3))) @ view[:3, :3].T + view[:3, 3]
    V[np.linalg.norm(V, axis=1) < 0.2] += (0.0, 0.0, -1.0)
    n = _unit(rng, count)
    enabled = [light for light in scene.lights if light.enabled]
    light = enabled[int(rng.integers(len(enabled)))]
    position = np.asarray(light.position, dtype=np.float64)
    if light.space == "world":
        position = view @ position
    to_light = np.broadcast_to(position[:3], V.shape) if position[3] == 0.0 else position[:3] / position[3] - V
    toward_eye = -V / np.linalg.norm(V, axis=1, keepdims=True) if scene.light_model.local_viewer else (0, 0, 1)
    h = to_light / np.linalg.norm(to_light, axis=1, keepdims=True) + toward_eye
    aimed = rng.random(count) < 0.15
    n[aimed] = h[aimed] / np.maximum(np.linalg.norm(h[aimed], axis=1, keepdims=True), 1e-12)
    n[aimed] += 0.02 * rng.normal(size=(int(aimed.sum()), 3))
    if rng.random() < 0.3:
        n *= rng.uniform(0.3, 3.0, (count, 1))  # not unit: GL_NORMALIZE and evaluate normalise
    return np.array(_f32(V)).reshape(-1, 3), np.array(_f32(n)).reshape(-1, 3)


def _random_cases(block: int = 0, blocks: int = 1) -> Iterator[tuple[str, Scene, np.ndarray, np.ndarray]]:
    """(name, scene, positions (N, 3) eye space, normals (N, 3) eye space), deterministic."""
    for family in range(block, N_FAMILIES, blocks):
        structure = _random_structure(np.random.default_rng([SEED, family]))
        for member in range(SCENES_PER_FAMILY):
            rng = np.random.default_rng([SEED, family, member])
            scene, centre = _random_scene(rng, structure)
            V, n = _random_vertices(rng, scene, centre, VERTICES_PER_FACE)
            yield f"{family}.{member}", scene, V, n


@dataclass
class EyeGeometry:
    """Per enabled light (rows) and vertex (columns), float64, eye space, from the GL state."""

    n_dot_vp: np.ndarray  # n·VP_pli with the face's normal (−n on a two-sided back face)
    n_dot_h: np.ndarray  # n·ĥ_i
    h_length: np.ndarray  # ‖h_i‖ before normalising
    distance: np.ndarray  # ‖VP_pli‖, inf for directional lights
    spot_cos: np.ndarray  # P_pliV→·ŝ_dli


def _eye_geometry(gl_scene: Scene, V: np.ndarray, n: np.ndarray, face: str, unit: bool = True) -> EyeGeometry:
    """`unit` False: n is the normal the equation uses (scaled_normal's), lengths kept."""
    view = view_matrix(gl_scene.camera)
    unit_n = n / np.linalg.norm(n, axis=1, keepdims=True) if unit else n
    if face == "back" and gl_scene.light_model.two_side:
        unit_n = -unit_n
    toward_eye = (-V / np.linalg.norm(V, axis=1, keepdims=True) if gl_scene.light_model.local_viewer
                  else np.array([0.0, 0.0, 1.0]))
    rows: list[tuple[np.ndarray, ...]] = []
    for light in (light for light in gl_scene.lights if light.enabled):
        position = np.asarray(light.position, dtype=np.float64)
        direction = np.asarray(light.spot_direction, dtype=np.float64)
        if light.space == "world":
            position, direction = view @ position, view[:3, :3] @ direction
        if position[3] == 0.0:
            VP = np.broadcast_to(position[:3] / np.linalg.norm(position[:3]), V.shape)
            distance = np.full(len(V), np.inf)
        else:
            to_light = position[:3] / position[3] - V
            distance = np.linalg.norm(to_light, axis=1)
            VP = to_light / distance[:, None]
        h = VP + toward_eye
        h_length = np.linalg.norm(h, axis=1)
        rows.append((np.sum(unit_n * VP, axis=1), np.sum(unit_n * h, axis=1) / np.maximum(h_length, 1e-300),
                     h_length, distance, -(VP @ (direction / np.linalg.norm(direction)))))
    return EyeGeometry(*(np.array(column) for column in zip(*rows, strict=True)))


def _excluded(gl_scene: Scene, V: np.ndarray, n: np.ndarray, face: str,
              reasons: Counter[str] | None = None, unit: bool = True) -> np.ndarray:
    """(N,) bool: the vertices at one of the excluded corners listed above (counted in `reasons`)."""
    g = _eye_geometry(gl_scene, V, n, face, unit)
    lights = [light for light in gl_scene.lights if light.enabled]
    material = (gl_scene.material.back if face == "back" and gl_scene.light_model.two_side
                else gl_scene.material.front)
    lit_faces = [gl_scene.material.front, gl_scene.material.back][: 2 if gl_scene.light_model.two_side else 1]
    degenerate_lit = all(face_material.shininess == 0.0 for face_material in lit_faces)
    excluded = np.zeros(len(V), dtype=bool)

    def drop(reason: str, mask: np.ndarray) -> None:
        if reasons is not None:
            reasons[reason] += int(np.count_nonzero(mask & ~excluded))
        excluded[:] |= mask

    for i, light in enumerate(lights):
        attenuation = (light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation)
        assert attenuation != (0.0, 0.0, 0.0), "[all-zero attenuation] is never generated"
        drop("light on vertex", g.distance[i] < DISTANCE_MIN)
        drop("f_i: |n·VP| <= 1e-4", np.abs(g.n_dot_vp[i]) <= N_DOT_VP_MARGIN)
        drop("h = 0", g.h_length[i] < H_MIN)
        shininess, base = material.shininess, g.n_dot_h[i]
        tracked_specular = gl_scene.color_material.enabled and gl_scene.color_material.mode == "specular"
        specular_on = (g.n_dot_vp[i] > 0) & bool((tracked_specular or any(material.specular[:3]))
                                                  and any(light.specular[:3]))
        with np.errstate(divide="ignore", over="ignore"):
            if shininess == 0.0 and not degenerate_lit:
                drop("0^0: s_rm = 0, n.h ~ 0", specular_on & (base <= ZERO_POW_BASE))
            elif shininess < 1.0:
                slope = shininess * np.maximum(base, 1e-300) ** (shininess - 1.0)
                drop("pow near 0: n.h", specular_on & (base > 0) & (slope > POW_SLOPE_MAX))
            if light.spot_cutoff != 180.0:
                cos_cutoff = max(math.cos(math.radians(light.spot_cutoff)), 0.0)
                cosine, exponent = g.spot_cos[i], light.spot_exponent
                drop("cone boundary", np.abs(cosine - cos_cutoff) <= CONE_MARGIN)
                if 0.0 < exponent < 1.0:
                    slope = exponent * np.maximum(cosine, 1e-300) ** (exponent - 1.0)
                    drop("pow near 0: spot", (cosine > cos_cutoff) & (slope > POW_SLOPE_MAX))
    return excluded


def _describe(scene: Scene) -> str:
    lines = [f"front={scene.material.front}", f"back={scene.material.back}", f"light_model={scene.light_model}",
             f"terms={scene.terms}", f"camera={scene.camera}"]
    lines += [f"lights[{i}]={light}" for i, light in enumerate(scene.lights) if light.enabled]
    return "\n  ".join(lines)


def _compare(ffgl: FixedFunctionGL, scene: Scene, V: np.ndarray, n: np.ndarray, face: str) -> tuple[float, str]:
    """max |evaluate − GL| over the kept vertices and channels (colour, and c_pri, c_sec when separate),
    with a report of the worst vertex."""
    gl_scene = scene_with_terms_as_gl_state(scene)
    keep = np.flatnonzero(~_excluded(gl_scene, V, n, face))
    primary, secondary = ffgl.primary_secondary(gl_scene, V[keep], n[keep], face)
    ours = evaluate(scene, V[keep], n[keep], face=face)
    gl_color = primary
    diff = np.abs(ours.primary - primary)
    if secondary is not None:
        gl_color = primary.copy()
        gl_color[:, :3] = np.clip(primary[:, :3] + secondary[:, :3], 0.0, 1.0)
        diff = np.maximum(diff, np.abs(ours.secondary - secondary))
    diff = np.maximum(diff, np.abs(ours.color - gl_color))
    if not diff.size:
        return 0.0, ""
    row = int(np.argmax(diff.max(axis=1)))
    vertex = keep[row]
    report = (f"face={face}: max |evaluate − GL| = {diff.max():.3g} at vertex {vertex}: "
              f"V={V[vertex].tolist()} n={n[vertex].tolist()}\n"
              f"  GL color={gl_color[row].tolist()}  evaluate color={ours.color[row].tolist()}\n")
    if secondary is not None:
        report += (f"  GL c_pri={primary[row].tolist()} c_sec={secondary[row].tolist()}  evaluate "
                   f"c_pri={ours.primary[row].tolist()} c_sec={ours.secondary[row].tolist()}\n")
    return float(diff.max()), report + "  " + _describe(scene)


@pytest.mark.parametrize("block", range(BLOCKS))
def test_evaluate_matches_fixed_function_gl_on_random_scenes(ffgl: FixedFunctionGL, block: int) -> None:
    failures = []
    for name, scene, V, n in _random_cases(block, BLOCKS):
        for face in ("front", "back"):
            worst, report = _compare(ffgl, scene, V, n, face)
            if worst > TOLERANCE:
                failures.append(f"scene {name} {report}")
    assert not failures, f"{len(failures)} scene/face pairs differ by > {TOLERANCE}:\n" + "\n".join(failures[:3])


def test_random_scenes_cover_every_parameter() -> None:
    """The random data reach every parameter and corner they should, and the exclusions stay rare."""
    seen: Counter[str] = Counter()
    reasons: Counter[str] = Counter()
    vertices = 0
    for _, scene, V, n in _random_cases():
        gl_scene = scene_with_terms_as_gl_state(scene)
        model = scene.light_model
        lights = [light for light in scene.lights if light.enabled]
        seen[f"{len(lights)} lights"] += 1
        seen["local viewer"] += model.local_viewer
        seen["two-sided"] += model.two_side
        seen["separate specular"] += model.color_control == "separate_specular_color"
        for name in vars(Terms()):
            seen[f"{name} off"] += not getattr(scene.terms, name)
        for material in (scene.material.front, scene.material.back):
            seen["s_rm = 0"] += material.shininess == 0.0
            seen["s_rm = 128"] += material.shininess == 128.0
            seen["0 < s_rm < 1"] += 0.0 < material.shininess < 1.0
            colours = np.array([material.emission, material.ambient, material.diffuse, material.specular])
            seen["negative material colour"] += bool((colours < 0).any())
            seen["material colour > 1"] += bool((colours > 1).any())
        for light, gl_light in zip(lights, (light for light in gl_scene.lights if light.enabled), strict=True):
            seen[f"{light.space} light"] += 1
            seen["directional" if light.is_directional else "positional"] += 1
            seen["w not 0 or 1"] += light.position[3] not in (0.0, 1.0)
            seen["negative light colour"] += bool((np.array([light.ambient, light.diffuse, light.specular]) < 0).any())
            seen["spot, cutoff 90"] += gl_light.spot_cutoff == 90.0
            seen["spot, cutoff 0"] += gl_light.spot_cutoff == 0.0
            seen["spot, cutoff in (0, 90)"] += 0.0 < gl_light.spot_cutoff < 90.0
            seen["spot exponent 0"] += gl_light.is_spot and light.spot_exponent == 0.0
            seen["spot exponent 128"] += gl_light.is_spot and light.spot_exponent == 128.0
            seen["spot exponent in (0, 1)"] += gl_light.is_spot and 0.0 < light.spot_exponent < 1.0
            attenuation = (gl_light.constant_attenuation, gl_light.linear_attenuation,
                           gl_light.quadratic_attenuation)
            positional = not light.is_directional
            seen["attenuated"] += positional and attenuation != (1.0, 0.0, 0.0)
            seen["linear attenuation"] += positional and attenuation[1] > 0.0
            seen["quadratic attenuation"] += positional and attenuation[2] > 0.0
            seen["k0 = 0"] += positional and attenuation[0] == 0.0
        for face in ("front", "back"):
            _excluded(gl_scene, V, n, face, reasons)
            vertices += len(V)
    assert sum(seen[f"{k} lights"] for k in range(1, MAX_LIGHTS + 1)) == N_FAMILIES * SCENES_PER_FAMILY
    assert seen["1 lights"] and seen[f"{MAX_LIGHTS} lights"], seen
    for feature in ("local viewer", "two-sided", "separate specular", "s_rm = 0", "s_rm = 128", "0 < s_rm < 1",
                    "negative material colour", "material colour > 1", "eye light", "world light", "directional",
                    "positional", "w not 0 or 1", "negative light colour", "spot, cutoff 90", "spot, cutoff 0",
                    "spot, cutoff in (0, 90)", "spot exponent 0", "spot exponent 128", "spot exponent in (0, 1)",
                    "attenuated", "linear attenuation", "quadratic attenuation", "k0 = 0",
                    *(f"{name} off" for name in vars(Terms()))):
        assert seen[feature] >= 6, f"only {seen[feature]} scenes/lights with {feature}: {dict(seen)}"
    assert sum(reasons.values()) < 0.05 * vertices, f"{sum(reasons.values())} of {vertices} excluded: {reasons}"


# ---- part 2b: the object transform, GL_NORMALIZE / GL_RESCALE_NORMAL and ColorMaterial on random scenes ----
# The same random scenes, now drawn from object space under View · R · S (a random rotation and a non-uniform
# scale per axis, negative too), with a random normal rule and a random ColorMaterial (face, mode, and the
# vertex colours of a random pattern), against GL doing the transform, the normal rule and the tracking itself.

# [Mesa: ColorMaterial GL_BACK] glColorMaterial(GL_BACK, mode) gives a wrong back colour on Mesa 22.3.6 llvmpipe
#   (green and blue off, red right; GL_FRONT and GL_FRONT_AND_BACK are right): two-sided back faces of such a
#   scene are not compared (test_why_excluded_mesa_color_material_back measures it: "E8b").
OBJECT_FAMILIES = 24
SCALE_RANGE = (0.6, 1.6)  # |scale| per axis: the eye normal's length stays within ~[0.6, 1.7] under "none", so
#   (n·ĥ)^128 stays within float32 (1.7^128 ≈ 1e29)


def _random_object_state(rng: np.random.Generator, scene: Scene) -> None:
    transform = scene.transform
    transform.scale = _f32(rng.uniform(*SCALE_RANGE, 3) * rng.choice([1.0, 1.0, 1.0, -1.0], 3))
    if rng.random() < 0.3:
        transform.scale = [transform.scale[0]] * 3  # uniform: GL_RESCALE_NORMAL gives unit normals
    transform.rotation_axis = _f32(_unit(rng))
    transform.rotation_deg = _f32(rng.uniform(-180.0, 180.0))[0]
    transform.normals = ("none", "rescale_normal", "normalize")[int(rng.integers(3))]  # type: ignore[assignment]
    color_material = scene.color_material
    color_material.enabled = bool(rng.random() < 0.8)
    color_material.face = ("front", "back", "front_and_back")[int(rng.integers(3))]  # type: ignore[assignment]
    modes = ("emission", "ambient", "diffuse", "specular", "ambient_and_diffuse")
    color_material.mode = modes[int(rng.integers(len(modes)))]  # type: ignore[assignment]
    scene.vertex_color.pattern = ("single", "gradient", "checker")[int(rng.integers(3))]  # type: ignore[assignment]
    scene.vertex_color.color, scene.vertex_color.second_color = _color(rng), _color(rng)


def _object_cases(block: int, blocks: int) -> Iterator[tuple[str, Scene, np.ndarray, np.ndarray]]:
    """(name, scene, positions (N, 3) object space, normals (N, 3) object space), deterministic."""
    for family in range(block, OBJECT_FAMILIES, blocks):
        structure = _random_structure(np.random.default_rng([SEED, 1, family]))
        for member in range(SCENES_PER_FAMILY // 2):
            rng = np.random.default_rng([SEED, 1, family, member])
            scene, centre = _random_scene(rng, structure)
            _random_object_state(rng, scene)
            V, n = _random_vertices(rng, scene, centre, VERTICES_PER_FACE // 2)
            model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
            inverse = np.linalg.inv(model_view)
            positions = V @ inverse[:3, :3].T + inverse[:3, 3]
            normals = n @ model_view[:3, :3]  # (M⁻¹)ᵀ of these is along n again
            normals /= np.linalg.norm(normals, axis=1, keepdims=True)  # unit object normals, as a mesh has
            yield (f"{family}.{member}", scene, np.array(_f32(positions)).reshape(-1, 3),
                   np.array(_f32(normals)).reshape(-1, 3))


@pytest.mark.parametrize("block", range(2))
def test_object_transform_normals_and_color_material_match_fixed_function_gl(ffgl: FixedFunctionGL,
                                                                              block: int) -> None:
    failures, compared = [], 0
    for name, scene, positions, normals in _object_cases(block, 2):
        gl_scene = scene_with_terms_as_gl_state(scene)
        model_view = view_matrix(scene.camera) @ model_matrix(scene.transform)
        V = positions.astype(np.float64) @ model_view[:3, :3].T + model_view[:3, 3]
        rule = scene.transform.normals
        n = scaled_normal(normals.astype(np.float64) @ normal_matrix(model_view).T, rule,
                          rescale_factor(model_view))
        colors = vertex_colors(positions, gl_scene.vertex_color)
        back_tracked_alone = scene.color_material.enabled and scene.color_material.face == "back"
        for face in ("front", "back"):
            if face == "back" and scene.light_model.two_side and back_tracked_alone:
                continue  # [Mesa: ColorMaterial GL_BACK]
            keep = np.flatnonzero(~_excluded(gl_scene, V, n, face, unit=False))
            gl = ffgl.lit_object(gl_scene, positions[keep], normals[keep], face, colors[keep])
            ours = evaluate_object(scene, positions[keep], normals[keep], face,
                                   vertex_colors(positions, scene.vertex_color)[keep]).color
            compared += len(keep)
            worst = float(np.abs(ours - gl).max()) if len(keep) else 0.0
            if worst > TOLERANCE:
                row = int(np.argmax(np.abs(ours - gl).max(axis=1)))
                failures.append(f"scene {name} face={face}: max |evaluate − GL| = {worst:.3g}: GL {gl[row].tolist()} "
                                f"evaluate {ours[row].tolist()}\n  transform={scene.transform} "
                                f"color_material={scene.color_material} vertex_color={scene.vertex_color}\n  "
                                + _describe(scene))
    assert compared > 1000
    assert not failures, f"{len(failures)} scene/face pairs differ by > {TOLERANCE}:\n" + "\n".join(failures[:3])


def test_object_cases_cover_the_new_state() -> None:
    seen: Counter[str] = Counter()
    for _, scene, _, _ in (*_object_cases(0, 2), *_object_cases(1, 2)):
        seen[scene.transform.normals] += 1
        seen[f"cm {scene.color_material.mode}"] += scene.color_material.enabled
        seen[f"cm {scene.color_material.face}"] += scene.color_material.enabled
        seen[scene.vertex_color.pattern] += 1
        seen["non-uniform"] += len(set(scene.transform.scale)) > 1
        seen["mirrored"] += bool(np.prod(scene.transform.scale) < 0)
        seen["two-sided"] += scene.light_model.two_side
    for feature in ("none", "rescale_normal", "normalize", "cm emission", "cm ambient", "cm diffuse", "cm specular",
                    "cm ambient_and_diffuse", "cm front", "cm back", "cm front_and_back", "single", "gradient",
                    "checker", "non-uniform", "mirrored", "two-sided"):
        assert seen[feature] >= 2, f"only {seen[feature]} scenes with {feature}: {dict(seen)}"


# ---- part 3: the spec's own value at each excluded corner (evaluate alone), and why GL is excluded ----


def _lit_one(scene: Scene, position: tuple[float, ...], normal: tuple[float, ...]) -> LightingResult:
    return evaluate(scene, np.array([position], dtype=np.float64), np.array([normal], dtype=np.float64))


def _spot_at_origin(direction: list[float], cutoff: float, exponent: float) -> Scene:
    return _defaults_with(light0=dict(position=[0.0, 0.0, 0.0, 1.0], spot_direction=direction,
                                      spot_cutoff=cutoff, spot_exponent=exponent))


def test_spec_cone_boundary_is_inside() -> None:
    """[cone] eq. 2.5 has ≥: a vertex exactly on the cone gets (P_pliV⊙ŝ_dli)^s_rli."""
    on_axis = _lit_one(_spot_at_origin([0.0, 0.0, -1.0], cutoff=0.0, exponent=3.0), (0, 0, -3), (0, 0, 1))
    assert on_axis.lights[0].spot[0] == 1.0  # cos = 1 = cos 0°
    np.testing.assert_allclose(on_axis.color[0], _grey(0.84), atol=1e-12)
    edge = _spot_at_origin([1.0, 0.0, 0.0], cutoff=90.0, exponent=0.0)  # P_pliV ⊥ ŝ: cos = 0 = cos 90°
    assert _lit_one(edge, (0, 0, -3), (0, 0, 1)).lights[0].spot[0] == 1.0  # 0⁰ = 1
    edge.lights[0].spot_exponent = 2.0
    assert _lit_one(edge, (0, 0, -3), (0, 0, 1)).lights[0].spot[0] == 0.0  # 0² = 0


def test_spec_f_i_is_zero_unless_n_dot_vp_is_positive() -> None:
    """[f_i] eq. 2.2: no highlight when n·VP ≤ 0, even where n⊙ĥ > 0 and s_rm = 0; full one when n·VP > 0."""
    front = dict(specular=[0.5, 0.5, 0.5, 1.0], shininess=0.0, diffuse=[0.0, 0.0, 0.0, 1.0])
    for position, specular in (([1.0, 0.0, 0.0, 0.0], 0.0), ([1.0, 0.0, -0.5, 0.0], 0.0),
                               ([1.0, 0.0, 1e-6, 0.0], 0.5)):
        result = _lit_one(_defaults_with(front=front, light0=dict(position=position)), (0, 0, -5), (0, 0, 1))
        assert result.lights[0].n_odot_h[0] > 0.5
        np.testing.assert_allclose(result.color[0], _grey(0.04 + specular), atol=1e-12, err_msg=str(position))


def test_spec_zero_shininess_gives_the_full_highlight_where_the_light_is_in_front() -> None:
    """[0⁰] s_rm = 0 and n·VP > 0: the factor is 1 even where n⊙ĥ = 0 (E11), and for an attenuated or
    spot light too ([Mesa: s_rm = 0 with a spot or attenuated light])."""
    front = dict(specular=[0.5, 0.25, 0.125, 1.0], shininess=0.0, diffuse=[0.0, 0.0, 0.0, 1.0])
    e11 = _defaults_with(front=front, light0=dict(position=[0.1, -1.0, 0.0, 0.0]),
                         model=dict(local_viewer=True, ambient=[0.0, 0.0, 0.0, 1.0]))
    result = _lit_one(e11, (5, 0, 0), (1, 0, 0))
    assert result.lights[0].n_odot_h[0] == 0.0
    np.testing.assert_allclose(result.color[0], (0.5, 0.25, 0.125, 1.0), atol=1e-12)
    attenuated = _defaults_with(front=front, light0=dict(position=[0.0, 0.0, 4.0, 1.0], constant_attenuation=2.0,
                                                         spot_direction=[0.0, 0.0, -1.0], spot_cutoff=60.0),
                                model=dict(ambient=[0.0, 0.0, 0.0, 1.0]))
    result = _lit_one(attenuated, (0, 0, -1), (SIN60, 0, COS60))  # n·VP = 0.5
    np.testing.assert_allclose(result.color[0], (0.25, 0.125, 0.0625, 1.0), atol=1e-12)


def test_spec_pow_with_a_tiny_exponent_near_a_zero_base() -> None:
    """[pow near 0] b^e is continuous in b: (1e-6)^0.01 = 0.871, for the highlight and the spot factor."""
    base = 1e-6 / math.sqrt(1.0 + 1e-12)
    highlight = _defaults_with(front=dict(specular=[1.0, 1.0, 1.0, 1.0], shininess=0.01, diffuse=[0, 0, 0, 1.0]),
                               model=dict(ambient=[0.0, 0.0, 0.0, 1.0]))
    result = _lit_one(highlight, (0, 0, -5), (1, 0, 1e-6))  # ĥ = (0, 0, 1): n⊙ĥ = base
    np.testing.assert_allclose(result.color[0, :3], base ** 0.01, rtol=1e-9)
    spot = _spot_at_origin([0.0, 0.0, -1.0], cutoff=90.0, exponent=0.01)
    spot.light_model.ambient = [0.0, 0.0, 0.0, 1.0]
    result = _lit_one(spot, (1, 0, -1e-6), (-1, 0, 1e-6))  # P_pliV·ŝ = base; n faces the light
    np.testing.assert_allclose(result.color[0, :3], 0.8 * base ** 0.01, rtol=1e-9)


def test_all_zero_attenuation_is_refused_by_the_model() -> None:
    """[all-zero attenuation] att = 1/0 has no value; the scene model refuses it instead (spec §2.4)."""
    assert check_attenuation(0.0, 0.0, 0.0) is not None
    assert check_attenuation(0.0, 0.0, 1e-3) is None


def _departs_from_the_spec(ffgl: FixedFunctionGL, gl: np.ndarray, spec: np.ndarray, seen: tuple[float, ...]) -> None:
    """The driver's colour `gl` departs from the spec's `spec`: the reason a case is excluded from the random
    comparisons. `seen` is what Mesa 22.3.6 gave where this was written; another machine's Mesa may depart
    differently (the value is not asserted), and a driver that follows the spec is reported, not failed."""
    assert not np.allclose(spec, seen, atol=TOLERANCE), "the documented departure must differ from the spec"
    if np.allclose(gl, spec, atol=TOLERANCE):
        warnings.warn(f"{ffgl.renderer} follows the spec here (gave {gl}): this exclusion could be narrowed",
                      stacklevel=2)


def _driver_differs(ffgl: FixedFunctionGL, scene: Scene, position: tuple[float, ...], normal: tuple[float, ...],
                    seen: tuple[float, ...]) -> None:
    """At one vertex the driver's lit colour departs from the spec's (evaluate); `seen` as in _departs_from_the_spec."""
    spec = _lit_one(scene, position, normal).color[0]
    gl = ffgl.lit_colors(scene, np.array([position]), np.array([normal]))[0]
    _departs_from_the_spec(ffgl, gl, spec, seen)


def test_why_excluded_mesa_cone_test_is_strict(ffgl: FixedFunctionGL) -> None:
    """[cone] on the axis of a 0° cone the spec's ≥ gives 0.84; Mesa's > leaves only the scene ambient."""
    scene = _spot_at_origin([0.0, 0.0, -1.0], cutoff=0.0, exponent=3.0)
    _driver_differs(ffgl, scene, (0, 0, -3), (0, 0, 1), _grey(0.04))


def test_why_excluded_mesa_zero_shininess_with_attenuation(ffgl: FixedFunctionGL) -> None:
    """[Mesa: s_rm = 0 with a spot or attenuated light] Mesa's factor is (n·VP)^(n·VP)·att, not att."""
    scene = _defaults_with(front=dict(specular=[1.0, 1.0, 1.0, 1.0], shininess=0.0, diffuse=[0, 0, 0, 1.0]),
                           light0=dict(position=[0.0, 0.0, 4.0, 1.0], constant_attenuation=2.0),
                           model=dict(ambient=[0.0, 0.0, 0.0, 1.0]))
    _driver_differs(ffgl, scene, (0, 0, -1), (SIN60, 0, COS60), _grey(0.5 ** 0.5 / 2.0))  # spec: 0.5


def test_why_excluded_mesa_zero_to_the_zero(ffgl: FixedFunctionGL) -> None:
    """[0⁰] E11 with a two-sided back material of s_rm = 5: Mesa's pow(0, 0) = 0 drops the front highlight."""
    scene = next(v.scene for v in MEASURED if v.name == "E11").copy()
    scene.light_model.two_side = True
    scene.material.back.shininess = 5.0
    _driver_differs(ffgl, scene, (5, 0, 0), (1, 0, 0), _grey(0.04))


def test_why_excluded_mesa_color_material_back(ffgl: FixedFunctionGL) -> None:
    """[Mesa: ColorMaterial GL_BACK] E8b: two-sided, glColorMaterial(GL_BACK, GL_DIFFUSE), glColor (.5, .25, .1, .5),
    back specular (.3, .3, .3), s_rm = 0, a back face facing the light: the spec gives 0.04 + d_cm + s_cm =
    (0.84, 0.59, 0.44, 0.5); Mesa 22.3.6 gave (0.84, 1, 1, 0.5) on one machine and (0.84, 0, 0, 0.5) on another,
    so only the departure is asserted. GL_FRONT_AND_BACK gives the spec's value."""
    scene = _defaults_with(model=dict(two_side=True))
    scene.color_material.enabled, scene.color_material.face, scene.color_material.mode = True, "back", "diffuse"
    scene.material.back.specular = [0.3, 0.3, 0.3, 1.0]
    position, normal, color = np.array([[0.0, 0.0, -5.0]]), np.array([[0.0, 0.0, -1.0]]), np.array([[.5, .25, .1, .5]])
    spec = evaluate(scene, position, normal, "back", colors=color).color[0]
    np.testing.assert_allclose(spec, (0.84, 0.59, 0.44, 0.5), atol=1e-12)
    scene.color_material.face = "front_and_back"
    np.testing.assert_allclose(ffgl.lit_colors(scene, position, normal, "back", color)[0], spec, atol=TOLERANCE)
    scene.color_material.face = "back"
    gl = ffgl.lit_colors(scene, position, normal, "back", color)[0]
    _departs_from_the_spec(ffgl, gl, spec, (0.84, 1.0, 1.0, 0.5))


def test_behind_a_90_degree_spot_light_is_outside_the_cone(ffgl: FixedFunctionGL) -> None:
    """A vertex behind a spotlight (P_pliV·ŝ_dli < 0) gets no light from it, even with c_rli = 90, s_rli = 0.

    Real GL tests the unclamped cosine (Mesa ffvertex `cosCutoff < dot(−VP, ŝ)`; legacy tnl the same). Taken
    literally, eq. 2.5's ⊙ would make P⊙ŝ = 0 = cos 90° for every vertex behind the light and 0⁰ = 1 would
    light the whole half-space behind it: not what any GL does. This is not a measure-zero corner.
    """
    scene = _spot_at_origin([0.0, 0.0, 1.0], cutoff=90.0, exponent=0.0)  # shines toward +z
    position, normal = (0.0, 0.0, -3.0), (0.0, 0.0, 1.0)  # behind the light, facing it
    gl = ffgl.lit_colors(scene, np.array([position]), np.array([normal]))[0]
    np.testing.assert_allclose(gl, _grey(0.04), atol=TOLERANCE)
    ours = _lit_one(scene, position, normal)
    np.testing.assert_allclose(ours.color[0], gl, atol=TOLERANCE,
                               err_msg=f"evaluate spot_i = {ours.lights[0].spot[0]} behind a 90° spot light")


# ---- part 4: pictures: the app's flat and per-vertex shading against the driver's own drawing ----
# The same mesh in the same index order, the same view and projection matrices, drawn by the app's renderer
# and by the driver's fixed-function pipeline with glShadeModel(GL_FLAT) or GL_SMOOTH. Flat shading takes each
# triangle's colour from its provoking vertex, GL's last (GL 2.1 §2.14.7): the control below draws GL with the
# first vertex instead and shows that the comparison tells them apart.

PICTURE_SIZE = (240, 180)
PICTURE_TOLERANCE = 2  # of 255, per channel: float32 lighting on both sides, one rounding to 8 bits each
PICTURE_SHARE = 0.995  # of the object's pixels: a pixel on a shared edge may fall to either triangle


@pytest.fixture(scope="module")
def rendered_by_app() -> Iterator[Callable[[Scene], np.ndarray]]:
    """The app's picture of a scene at PICTURE_SIZE (render_image), drawn by a headless renderer on a thread of
    its own: each thread has its own current context, so the app's moderngl context and the reference's
    (this module's `ffgl`, on the main thread) never displace each other, as in app/bench.py. (A second
    FixedFunctionGL would share the first one's EGL display, and closing it would terminate that display.)"""
    from app.gpu.offscreen import headless_renderer, render_image

    with ThreadPoolExecutor(max_workers=1, thread_name_prefix="app-renderer") as worker:
        opened = headless_renderer()
        renderer = worker.submit(opened.__enter__).result()
        try:
            yield lambda scene: worker.submit(render_image, renderer, scene, PICTURE_SIZE).result()
        finally:
            worker.submit(opened.__exit__, None, None, None).result()


def picture_scenes() -> dict[str, Scene]:
    """Coarse meshes whose three vertices of a triangle are lit differently, so the provoking vertex shows."""
    scenes: dict[str, Scene] = {}

    scene = opengl_defaults()  # a positional, attenuated world light and a local viewer: no two vertices alike
    scene.shape.kind, scene.shape.tessellation = "sphere", 10
    scene.material.front = Material([0.0, 0.0, 0.0, 1.0], [0.2, 0.1, 0.1, 1.0], [0.8, 0.5, 0.3, 1.0],
                                    [0.9, 0.9, 0.9, 1.0], 20.0)
    scene.light_model.local_viewer = True
    light = scene.lights[0]
    light.space, light.position = "world", [1.5, 2.0, 2.0, 1.0]
    light.linear_attenuation = 0.1
    scenes["sphere_point_light_local_viewer"] = scene

    scene = opengl_defaults()  # the back faces seen from below, two-sided, under a spot light
    scene.shape.kind, scene.shape.tessellation = "plane", 6
    scene.camera.eye, scene.camera.target = [0.5, -3.0, 3.5], [0.0, 0.3, 0.0]
    scene.light_model.two_side = True
    scene.material.back = Material([0.0, 0.0, 0.0, 1.0], [0.3, 0.0, 0.3, 1.0], [0.1, 0.9, 0.2, 1.0],
                                   [0.0, 0.0, 0.0, 1.0], 0.0)
    light = scene.lights[0]
    light.space, light.position = "world", [0.3, -1.5, 0.2, 1.0]
    light.spot_direction, light.spot_cutoff, light.spot_exponent = [0.0, 1.0, 0.0], 50.0, 2.0
    scenes["plane_from_below_two_sided_spot"] = scene

    scene = opengl_defaults()  # separate specular: c_pri and c_sec both taken from the provoking vertex
    scene.shape.kind, scene.shape.tessellation = "teapot", 6
    scene.camera.eye = [2.0, 1.5, 3.5]
    scene.light_model.color_control = "separate_specular_color"
    scene.material.front.specular, scene.material.front.shininess = [1.0, 1.0, 1.0, 1.0], 12.0
    scene.lights[0].position = [1.0, 1.0, 1.0, 0.0]
    scene.lights[0].diffuse = [0.9, -0.3, 0.2, 1.0]  # negative: the clamps of c_pri and of the sum differ
    second = scene.lights[3]
    second.enabled, second.space, second.position = True, "world", [-2.0, 0.5, 1.0, 1.0]
    second.diffuse, second.specular = [0.1, 0.3, 0.8, 1.0], [0.2, 0.2, 1.0, 1.0]
    scenes["teapot_separate_specular_two_lights"] = scene

    scene = opengl_defaults()  # term switches become GL state; an eye-space spot on the torus
    scene.shape.kind, scene.shape.tessellation = "torus", 12
    scene.camera.eye = [0.0, 2.5, 3.5]
    scene.material.front.emission = [0.1, 0.0, 0.2, 1.0]
    scene.material.front.specular, scene.material.front.shininess = [0.6, 0.6, 0.6, 1.0], 30.0
    scene.lights[0].position = [0.0, 0.0, 2.0, 1.0]
    scene.lights[0].spot_cutoff, scene.lights[0].spot_exponent = 30.0, 4.0
    scene.terms.global_ambient = False
    scenes["torus_eye_spot_global_ambient_off"] = scene
    scenes["three_objects_ortho_one_unlit"] = three_objects()
    return scenes


def three_objects() -> Scene:
    """Several objects under glOrtho, each with its own material, steps, normal rule and faces, one of them
    unlit with vertex colours: a program's scene of glPushMatrix … glPopMatrix blocks."""
    scene = opengl_defaults()
    scene.camera.projection = "ortho"
    scene.camera.left, scene.camera.right, scene.camera.bottom, scene.camera.top = -2.5, 2.5, -1.9, 1.9
    scene.camera.near, scene.camera.far = -10.0, 10.0
    scene.camera.eye, scene.camera.target = [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]  # an identity view, as glLoadIdentity
    scene.lights[0].position = [1.0, 1.0, 1.0, 0.0]
    sphere = scene.objects[0]
    sphere.shape = Shape("sphere", 10)
    sphere.material.front = Material([0.0, 0.0, 0.0, 1.0], [0.2, 0.1, 0.1, 1.0], [0.8, 0.2, 0.2, 1.0],
                                     [1.0, 1.0, 1.0, 1.0], 30.0)
    sphere.transform.steps = [Step("rotate", [20.0, 1.0, 0.0, 0.0]), Step("translate", [-1.3, 0.0, -1.0])]
    sphere.transform.scale = [0.9, 0.9, 0.9]
    sphere.transform.normals = "rescale_normal"
    torus = SceneObject(shape=Shape("torus", 12))
    torus.material.front.diffuse = [0.2, 0.7, 0.3, 1.0]
    torus.transform.steps = [Step("rotate", [20.0, 1.0, 0.0, 0.0]), Step("translate", [1.0, 0.2, 0.0]),
                             Step("rotate", [70.0, 1.0, 0.0, 0.0])]
    torus.transform.normals = "none"
    torus.faces.cull_face = "back"
    cube = SceneObject(shape=Shape("cube", 8), lighting=False)
    cube.vertex_color.pattern, cube.vertex_color.second_color = "gradient", [1.0, 0.0, 1.0, 1.0]
    cube.transform.steps = [Step("translate", [0.0, 1.2, 0.5]), Step("scale", [0.5, 0.4, 0.5])]
    scene.objects += [torus, cube]
    return scene


def picture_difference(drawn: np.ndarray, rendered: np.ndarray, background: list[float]) -> tuple[float, int, int]:
    """(share of the object's pixels within PICTURE_TOLERANCE, the largest difference, the object's pixels);
    the object is every pixel that differs from the background in either picture."""
    clear = np.round(np.array(background) * 255.0)
    on_object = (np.abs(drawn - clear).max(axis=2) > 0) | (np.abs(rendered - clear).max(axis=2) > 0)
    difference = np.abs(drawn.astype(int) - rendered.astype(int)).max(axis=2)[on_object]
    return float((difference <= PICTURE_TOLERANCE).mean()), int(difference.max()), int(on_object.sum())


@pytest.mark.parametrize("shading", ["flat", "per_vertex"])
@pytest.mark.parametrize("name", picture_scenes())
def test_the_renderer_draws_what_fixed_function_gl_draws(ffgl: FixedFunctionGL, rendered_by_app, name: str,
                                                         shading: str) -> None:
    """glShadeModel(GL_FLAT) against the app's flat shading, GL_SMOOTH against its per-vertex shading."""
    scene = picture_scenes()[name]
    scene.view.shading = shading
    drawn = ffgl.image(scene, PICTURE_SIZE)
    rendered = rendered_by_app(scene)
    share, largest, count = picture_difference(drawn, rendered, scene.view.background)
    assert count > 0.05 * PICTURE_SIZE[0] * PICTURE_SIZE[1], "the object is in the picture"
    assert share >= PICTURE_SHARE, f"{name} {shading}: {share:.2%} of {count} pixels within " \
                                   f"{PICTURE_TOLERANCE}/255 (largest difference {largest})"


@pytest.mark.parametrize("name", picture_scenes())
def test_the_provoking_vertex_is_what_the_comparison_sees(ffgl: FixedFunctionGL, rendered_by_app, name: str) -> None:
    """The control: GL drawing flat from each triangle's first vertex (glProvokingVertex), or smooth, is far
    from the app's flat picture, so the test above would catch a wrong provoking vertex or no flat at all."""
    scene = picture_scenes()[name]
    scene.view.shading = "flat"
    rendered = rendered_by_app(scene)
    first, _, _ = picture_difference(ffgl.image(scene, PICTURE_SIZE, first_vertex=True), rendered,
                                     scene.view.background)
    scene.view.shading = "per_vertex"
    smooth, _, _ = picture_difference(ffgl.image(scene, PICTURE_SIZE), rendered, scene.view.background)
    assert first < 0.8 and smooth < 0.8, (first, smooth)


def look_at_on_the_projection_stack(ffgl: FixedFunctionGL, eye: list[float]) -> list[float]:
    """The classic mistake, made by the driver itself: glMatrixMode(GL_PROJECTION), gluPerspective(40, 4/3, 1,
    20), then gluLookAt(eye, origin, y up) on the projection stack; GL_PROJECTION_MATRIX read back, 16 numbers
    column by column, as `lighting-lab import` reads it."""
    from OpenGL import GLU

    GL = ffgl._GL
    ffgl._make_current()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, PICTURE_SIZE[0] / PICTURE_SIZE[1], 1.0, 20.0)
    GLU.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    matrix = [float(v) for v in np.asarray(GL.glGetDoublev(GL.GL_PROJECTION_MATRIX)).reshape(-1)]
    GL.glLoadIdentity()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    return matrix


def look_at_mistake_scene(projection: list[float]) -> Scene:
    """A sphere lit by a point light and a local viewer, drawn with an identity modelview and `projection`: GL
    lights in eye space, after the modelview only, so the eye of the lighting is at the sphere's centre."""
    scene = opengl_defaults()
    scene.shape.kind, scene.shape.tessellation = "sphere", 12
    scene.view.shading = "per_vertex"
    scene.material.front.specular, scene.material.front.shininess = [0.8, 0.8, 0.8, 1.0], 10.0
    scene.light_model.local_viewer = True
    scene.lights[0].position, scene.lights[0].linear_attenuation = [2.0, 3.0, 3.0, 1.0], 0.1
    scene.camera.view_matrix = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    scene.camera.projection, scene.camera.projection_matrix = "matrix", projection
    return scene


@pytest.mark.parametrize("shading", ["flat", "per_vertex"])
def test_a_gluLookAt_on_the_projection_stack_draws_what_gl_draws(ffgl: FixedFunctionGL, rendered_by_app,
                                                                 shading: str) -> None:
    """A projection matrix with gluLookAt folded in (the driver's own GLU made it): the renderer draws what GL
    draws under it; and the control: the same look-at on the modelview, where it belongs, shows the same
    sphere in the same place lit otherwise, which is why the mistake is worth a scene."""
    eye = [1.5, 2.0, 4.0]
    scene = look_at_mistake_scene(look_at_on_the_projection_stack(ffgl, eye))
    scene.view.shading = shading
    drawn = ffgl.image(scene, PICTURE_SIZE)
    share, largest, count = picture_difference(drawn, rendered_by_app(scene), scene.view.background)
    assert count > 0.05 * PICTURE_SIZE[0] * PICTURE_SIZE[1], "the sphere is in the picture"
    assert share >= PICTURE_SHARE, f"{share:.2%} of {count} pixels within {PICTURE_TOLERANCE}/255 (largest " \
                                   f"difference {largest})"
    right = scene.copy()
    right.camera.view_matrix, right.camera.eye = None, eye
    right.camera.projection, right.camera.fov_y_deg, right.camera.near, right.camera.far = "perspective", 40.0, \
        1.0, 20.0
    right.lights[0].space = "world"  # the same light in the world, the lighting's eye now at `eye`
    placed_right = ffgl.image(right, PICTURE_SIZE)
    clear = np.round(np.array(scene.view.background) * 255.0)
    silhouettes = [np.abs(picture - clear).max(axis=2) > 0 for picture in (drawn, placed_right)]
    assert (silhouettes[0] != silhouettes[1]).mean() < 0.01, "the same sphere in the same place"
    lit_otherwise, _, _ = picture_difference(drawn, placed_right, scene.view.background)
    assert lit_otherwise < 0.5, f"the look-at's place changes the lighting ({lit_otherwise:.2%} alike)"


def object_picture_scenes() -> dict[str, Scene]:
    """The object transform, the normal rules, ColorMaterial with each pattern, glFrontFace and culling, drawn."""
    scenes: dict[str, Scene] = {}

    scene = opengl_defaults()  # a squashed, turned sphere without GL_NORMALIZE, tracked ambient and diffuse
    scene.shape.kind, scene.shape.tessellation = "sphere", 16
    scene.transform.scale, scene.transform.rotation_axis, scene.transform.rotation_deg = [1.4, 0.5, 1.0], \
        [0.0, 0.0, 1.0], 30.0
    scene.transform.normals = "none"
    scene.color_material.enabled = True
    scene.vertex_color.pattern, scene.vertex_color.color = "gradient", [1.0, 0.2, 0.1, 1.0]
    scene.vertex_color.second_color = [0.1, 0.3, 1.0, 1.0]
    scene.material.front.specular, scene.material.front.shininess = [0.5, 0.5, 0.5, 1.0], 20.0
    scene.lights[0].position = [1.0, 1.0, 1.0, 0.0]
    scenes["sphere_squashed_no_normalize_gradient"] = scene

    scene = opengl_defaults()  # GL_RESCALE_NORMAL on a uniformly scaled teapot, ColorMaterial tracking emission
    scene.shape.kind, scene.shape.tessellation = "teapot", 6
    scene.transform.scale, scene.transform.rotation_deg = [0.9, 0.9, 0.9], -40.0
    scene.transform.normals = "rescale_normal"
    scene.color_material.enabled, scene.color_material.mode = True, "emission"
    scene.vertex_color.pattern, scene.vertex_color.color = "checker", [0.3, 0.0, 0.0, 1.0]
    scene.vertex_color.second_color = [0.0, 0.0, 0.3, 1.0]
    scenes["teapot_rescale_checker_emission"] = scene

    scene = opengl_defaults()  # the torus wound clockwise-front, back faces culled: GL draws its inside
    scene.shape.kind, scene.shape.tessellation = "torus", 16
    scene.camera.eye = [0.0, 2.5, 3.5]
    scene.faces.front_face, scene.faces.cull_face = "cw", "back"
    scene.light_model.two_side = True
    scene.material.back.diffuse = [0.9, 0.6, 0.1, 1.0]
    scenes["torus_cw_cull_back_two_sided"] = scene

    scene = opengl_defaults()  # front faces culled on a plane seen from above: nothing but the background
    scene.shape.kind, scene.shape.tessellation = "cube", 4
    scene.camera.eye = [2.0, 2.0, 3.0]
    scene.faces.cull_face = "front"
    scene.light_model.two_side = True
    scene.color_material.enabled, scene.color_material.mode = True, "diffuse"
    scene.vertex_color.color = [0.2, 0.9, 0.3, 1.0]
    scenes["cube_cull_front_inside_seen"] = scene
    return scenes


@pytest.mark.parametrize("shading", ["flat", "per_vertex"])
@pytest.mark.parametrize("name", object_picture_scenes())
def test_the_renderer_draws_the_object_state_as_fixed_function_gl_does(ffgl: FixedFunctionGL, rendered_by_app,
                                                                       name: str, shading: str) -> None:
    scene = object_picture_scenes()[name]
    scene.view.shading = shading
    drawn = ffgl.image(scene, PICTURE_SIZE)
    rendered = rendered_by_app(scene)
    share, largest, count = picture_difference(drawn, rendered, scene.view.background)
    assert count > 0.015 * PICTURE_SIZE[0] * PICTURE_SIZE[1], "the object is in the picture"
    assert share >= PICTURE_SHARE, f"{name} {shading}: {share:.2%} of {count} pixels within " \
                                   f"{PICTURE_TOLERANCE}/255 (largest difference {largest})"


def test_culling_and_front_face_change_the_picture(ffgl: FixedFunctionGL) -> None:
    """The control: culling the other face, or the other winding, gives GL a different picture of these scenes."""
    for name, scene in object_picture_scenes().items():
        if scene.faces.cull_face == "none":
            continue
        scene.view.shading = "per_vertex"
        drawn = ffgl.image(scene, PICTURE_SIZE)
        scene.faces.front_face = "ccw" if scene.faces.front_face == "cw" else "cw"
        other = ffgl.image(scene, PICTURE_SIZE)
        share, _, _ = picture_difference(drawn, other, scene.view.background)
        assert share < 0.8, name
