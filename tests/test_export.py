"""`lighting-lab export`: the C snippet sets exactly the scene's non-default GL state (for a scene of several
objects, GL holds each object's own state at its draw call), and the C program, built with the system's C
compiler and run under Xvfb, draws what `lighting-lab render --shading per_vertex` draws (`--shading flat` for a
flat preset, which the program draws with glShadeModel(GL_FLAT)), for several objects too (scene.c, teapots.c).

The compiled tests need cc, pkg-config, GLFW 3, freeglut, GLU and libGL development files and Xvfb (Debian: apt
install build-essential pkg-config libglfw3-dev freeglut3-dev libglu1-mesa-dev libgl-dev xvfb). Where
LIGHTING_LAB_REQUIRE_REFERENCE=1 (CI) a missing one fails the tests with the reason; elsewhere they skip, saying
why.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings

from app.core import camera as camera_math
from app.core import presets
from app.core.camera import light_in_eye_space, step_matrix, view_matrix
from app.core.export_c import c_program, c_snippet, gl_shading, scene_as_gl_state
from app.core.model import MAX_LIGHTS, SHADINGS, LightModel, Material, Scene, Step, default_light, opengl_defaults
from tests.conftest import PRESETS, REPO
from tests.strategies import scenes, scenes_4
from tests.toolchain import toolchain_unavailable, xvfb_display

SIZE = (320, 240)  # the pictures compared: small enough to be quick, large enough that edges are < 1%
TOLERANCE = 3  # of 255, per channel
SHARE_WITHIN = 0.99  # of the object's pixels
SHIPPED = presets.preset_files(PRESETS)


# ---- a reader of the snippet: GL's state after its calls, starting from GL's defaults ----

_ARRAY = re.compile(r"const GLfloat (\w+)\[\] = \{([^}]*)\};")
_CALL = re.compile(r"^\s*(gl\w+)\((.*)\);\s*(?:/\*(.*)\*/)?\s*$")
_BOOLEANS = {"GL_TRUE": True, "GL_FALSE": False}
_MATERIAL_NAMES = {"GL_EMISSION": "emission", "GL_AMBIENT": "ambient", "GL_DIFFUSE": "diffuse",
                   "GL_SPECULAR": "specular", "GL_SHININESS": "shininess"}
_LIGHT_NAMES = {"GL_AMBIENT": "ambient", "GL_DIFFUSE": "diffuse", "GL_SPECULAR": "specular",
                "GL_POSITION": "position", "GL_SPOT_DIRECTION": "spot_direction",
                "GL_SPOT_EXPONENT": "spot_exponent", "GL_SPOT_CUTOFF": "spot_cutoff",
                "GL_CONSTANT_ATTENUATION": "constant_attenuation", "GL_LINEAR_ATTENUATION": "linear_attenuation",
                "GL_QUADRATIC_ATTENUATION": "quadratic_attenuation"}


def _number(text: str) -> float:
    return float(text.strip().removesuffix("f"))


def calls(snippet: str) -> list[tuple[str, list[str], str]]:
    """The GL calls of the snippet's function, in order: (name, arguments, comment)."""
    found = []
    for line in snippet.splitlines():
        match = _CALL.match(line)
        if match:
            arguments = [argument.strip() for argument in match.group(2).split(",")]
            found.append((match.group(1), arguments, (match.group(3) or "").strip()))
    return found


class GLState:
    """The lighting state GL would hold after the snippet's calls: GL's defaults, then each call applied."""

    def __init__(self, view: np.ndarray) -> None:
        self.lighting = False
        self.shade_model = "GL_SMOOTH"
        self.front, self.back = Material(), Material()
        self.model = LightModel()
        self.lights = [default_light(i) for i in range(MAX_LIGHTS)]
        self.eye_positions = [np.array([0.0, 0.0, 1.0, 0.0]) for _ in range(MAX_LIGHTS)]
        self.eye_directions = [np.array([0.0, 0.0, -1.0]) for _ in range(MAX_LIGHTS)]
        self.view = view
        self.modelview: np.ndarray | None = None  # None: the caller's, unknown
        self.enabled: set[str] = set()  # GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL, GL_CULL_FACE
        self.color_material = ("GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE")
        self.front_face, self.cull_face = "GL_CCW", "GL_BACK"
        self.object_transform: list[tuple[str, list[float]]] = []  # glRotatef / glScalef, in order

    def run(self, snippet: str) -> None:
        arrays = {name: [_number(v) for v in values.split(",")] for name, values in _ARRAY.findall(snippet)}
        stack: list[np.ndarray | None] = []
        for name, args, _ in calls(snippet):
            if name == "glEnable" and args[0] == "GL_LIGHTING":
                self.lighting = True
            elif name == "glEnable" and args[0] in ("GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_COLOR_MATERIAL",
                                                   "GL_CULL_FACE"):
                self.enabled.add(args[0])
            elif name == "glColorMaterial":
                self.color_material = (args[0], args[1])
            elif name == "glFrontFace":
                self.front_face = args[0]
            elif name == "glCullFace":
                self.cull_face = args[0]
            elif name in ("glRotatef", "glScalef"):
                self.object_transform.append((name, [_number(arg) for arg in args]))
            elif name == "glEnable":
                self.lights[int(args[0].removeprefix("GL_LIGHT"))].enabled = True
            elif name == "glShadeModel":
                self.shade_model = args[0]
            elif name in ("glMaterialfv", "glMaterialf"):
                value = arrays[args[2]] if name == "glMaterialfv" else _number(args[2])
                faces = {"GL_FRONT": [self.front], "GL_BACK": [self.back],
                         "GL_FRONT_AND_BACK": [self.front, self.back]}[args[0]]
                for material in faces:
                    setattr(material, _MATERIAL_NAMES[args[1]], value)
            elif name == "glLightModelfv":
                self.model.ambient = arrays[args[1]]
            elif name == "glLightModeli":
                if args[0] == "GL_LIGHT_MODEL_COLOR_CONTROL":
                    self.model.color_control = ("separate_specular_color" if args[1] == "GL_SEPARATE_SPECULAR_COLOR"
                                                else "single_color")
                else:
                    key = {"GL_LIGHT_MODEL_LOCAL_VIEWER": "local_viewer", "GL_LIGHT_MODEL_TWO_SIDE": "two_side"}
                    setattr(self.model, key[args[0]], _BOOLEANS[args[1]])
            elif name in ("glLightfv", "glLightf"):
                self._light(int(args[0].removeprefix("GL_LIGHT")), _LIGHT_NAMES[args[1]],
                            arrays[args[2]] if name == "glLightfv" else _number(args[2]))
            elif name == "glMatrixMode":
                assert args == ["GL_MODELVIEW"]
            elif name == "glPushMatrix":
                stack.append(self.modelview)
            elif name == "glPopMatrix":
                self.modelview = stack.pop()
            elif name == "glLoadIdentity":
                self.modelview = np.identity(4)
            elif name == "glLoadMatrixf":
                assert args == ["view"]
                self.modelview = self.view
            else:
                raise AssertionError(f"the snippet calls {name}, which this reader does not know")
        assert not stack, "every glPushMatrix has its glPopMatrix"

    def _light(self, index: int, key: str, value: float | list[float]) -> None:
        if key in ("position", "spot_direction"):
            assert self.modelview is not None, f"light {index}'s {key} is given under the caller's modelview"
            assert isinstance(value, list)
            if key == "position":
                self.eye_positions[index] = self.modelview @ np.array(value)
            else:
                self.eye_directions[index] = self.modelview[:3, :3] @ np.array(value)
        setattr(self.lights[index], key, value)


def assert_gives_the_scene(snippet: str, scene: Scene) -> None:
    """After the snippet GL holds the scene's state (term switches as GL state), wherever it can change the
    picture: the enabled lights, the front material, the back one if two-sided, the light model."""
    gl_scene = scene_as_gl_state(scene)
    view = view_matrix(scene.camera)
    state = GLState(view)
    state.run(snippet)
    assert state.lighting
    assert state.shade_model == ("GL_FLAT" if scene.view.shading == "flat" else "GL_SMOOTH")
    transform = scene.transform
    if transform.scale != [1.0, 1.0, 1.0]:  # else the rule cannot change the picture: unit normals stay unit
        wanted_rule = {"normalize": {"GL_NORMALIZE"}, "rescale_normal": {"GL_RESCALE_NORMAL"}, "none": set()}
        assert state.enabled & {"GL_NORMALIZE", "GL_RESCALE_NORMAL"} == wanted_rule[transform.normals]
    cm = scene.color_material
    assert ("GL_COLOR_MATERIAL" in state.enabled) == cm.enabled
    if cm.enabled:
        assert state.color_material == ({"front": "GL_FRONT", "back": "GL_BACK", "front_and_back": "GL_FRONT_AND_BACK"}
                                        [cm.face], "GL_" + cm.mode.upper())
    assert state.front_face == ("GL_CW" if scene.faces.front_face == "cw" else "GL_CCW")
    assert ("GL_CULL_FACE" in state.enabled) == (scene.faces.cull_face != "none")
    if scene.faces.cull_face != "none":
        assert state.cull_face == "GL_" + scene.faces.cull_face.upper()
    expected_transform = ([("glRotatef", [transform.rotation_deg, *transform.rotation_axis])]
                          if transform.rotation_deg != 0.0 else [])
    expected_transform += [("glScalef", transform.scale)] if transform.scale != [1.0, 1.0, 1.0] else []
    assert len(state.object_transform) == len(expected_transform)
    for (name, values), (wanted_name, wanted) in zip(state.object_transform, expected_transform, strict=True):
        assert name == wanted_name
        np.testing.assert_allclose(np.float32(values), np.float32(wanted), rtol=1e-6)  # glRotatef takes floats
    assert state.model == gl_scene.light_model
    assert state.front == gl_scene.material.front
    if gl_scene.light_model.two_side:
        assert state.back == gl_scene.material.back
    for index, (light, wanted) in enumerate(zip(state.lights, gl_scene.lights, strict=True)):
        assert light.enabled == wanted.enabled, f"light {index}"
        if not wanted.enabled:
            continue
        for key in ("ambient", "diffuse", "specular", "spot_cutoff", "constant_attenuation", "linear_attenuation",
                    "quadratic_attenuation"):
            assert getattr(light, key) == getattr(wanted, key), f"light {index}'s {key}"
        position, direction = light_in_eye_space(wanted, view)
        assert np.array_equal(state.eye_positions[index], position), f"light {index}'s eye-space position"
        if wanted.is_spot:
            assert light.spot_exponent == wanted.spot_exponent, f"light {index}'s spot exponent"
            assert np.array_equal(state.eye_directions[index], direction), f"light {index}'s spot direction"


# ---- the snippet, without a compiler ----


def test_the_default_scene_needs_only_lighting_and_light_0_on() -> None:
    snippet = c_snippet(opengl_defaults())
    assert [(name, args) for name, args, _ in calls(snippet)] == [("glEnable", ["GL_LIGHTING"]),
                                                                  ("glEnable", ["GL_LIGHT0"])]
    assert "static void set_up_lighting(void)" in snippet


def test_a_flat_scene_calls_gl_shade_model_flat_and_no_other_does() -> None:
    for shading in SHADINGS:
        scene = opengl_defaults()
        scene.view.shading = shading
        snippet = c_snippet(scene)
        shade_calls = [args for name, args, _ in calls(snippet) if name == "glShadeModel"]
        assert shade_calls == ([["GL_FLAT"]] if shading == "flat" else []), shading
        assert_gives_the_scene(snippet, scene)
        assert f"--shading {'flat' if shading == 'flat' else 'per_vertex'}` draws." in c_program(scene, (8, 8))


def test_a_changed_value_is_set_once_with_its_symbol() -> None:
    scene = opengl_defaults()
    scene.material.front.shininess = 40.0
    scene.lights[3].enabled = True
    scene.lights[3].diffuse = [0.5, 0.25, 0.0, 1.0]
    scene.lights[3].linear_attenuation = 0.5
    scene.light_model.local_viewer = True
    snippet = c_snippet(scene)
    assert "glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);  /* s_rm: specular exponent */" in snippet
    assert "const GLfloat d_cl3[] = {0.5f, 0.25f, 0.0f, 1.0f};" in snippet
    assert "glLightfv(GL_LIGHT3, GL_DIFFUSE, d_cl3);  /* d_cl3: diffuse intensity of light 3 */" in snippet
    assert "glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.5f);  /* k_13: linear attenuation */" in snippet
    assert "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);  /* v_bs:" in snippet
    names = [(name, *args[:2]) for name, args, _ in calls(snippet)]
    assert len(names) == len(set(names)), "each piece of state is set once"
    assert "GL_LIGHT1" not in snippet and "GL_SPECULAR" not in snippet and "GL_POSITION" not in snippet
    for name, _, comment in calls(snippet):
        if name not in ("glMatrixMode", "glPushMatrix", "glPopMatrix"):
            assert re.match(r"[a-z]_\w+: |light \d on|lighting on", comment), f"{name} has no symbol: {comment!r}"
    assert_gives_the_scene(snippet, scene)


def test_switched_off_terms_become_zero_colours_and_say_so() -> None:
    scene = presets.load(PRESETS / "lessons" / "01-emission-alone.json")
    snippet = c_snippet(scene)
    assert " *   diffuse off: d_cli = 0" in snippet
    assert "const GLfloat d_cl0[] = {0.0f, 0.0f, 0.0f, 1.0f};" in snippet
    assert "/* d_cl0: diffuse intensity of light 0; 0 here: the app's diffuse term is off */" in snippet
    scene.terms.spot = False
    scene.lights[0].spot_cutoff = 30.0
    assert "GL_SPOT_CUTOFF" not in c_snippet(scene), "spot off is c_rli = 180, GL's default"
    assert_gives_the_scene(c_snippet(scene), scene)


def test_eye_lights_come_under_the_identity_and_world_lights_after_the_view() -> None:
    scene = presets.load(PRESETS / "lessons" / "15-eye-vs-world-light.json")
    snippet = c_snippet(scene)
    assert "static void set_up_lighting(const GLfloat view[16])" in snippet
    order = [name if name != "glLightfv" else f"{args[0]} {args[1]}" for name, args, _ in calls(snippet)
             if name in ("glLoadIdentity", "glLoadMatrixf") or args[1:2] == ["GL_POSITION"]]
    assert order == ["glLoadIdentity", "GL_LIGHT0 GL_POSITION", "glLoadMatrixf", "GL_LIGHT1 GL_POSITION"]
    assert_gives_the_scene(snippet, scene)


def test_what_cannot_change_the_picture_is_left_out() -> None:
    scene = opengl_defaults()
    scene.material.back.diffuse = [1.0, 0.0, 0.0, 1.0]  # one-sided: the back material is unused
    scene.lights[5].diffuse = [1.0, 1.0, 1.0, 1.0]  # light 5 is off
    scene.lights[0].spot_direction = [1.0, 0.0, 0.0]  # not a spot (c_rl0 = 180)
    scene.lights[0].spot_exponent = 10.0
    scene.name = "a */ name\nwith a line break"
    snippet = c_snippet(scene)
    assert [name for name, _, _ in calls(snippet)] == ["glEnable", "glEnable"]
    assert " * GL_LIGHT5: off in this scene; its settings are left out." in snippet
    assert "*/ name" not in snippet and "\nwith" not in snippet


@settings(max_examples=150, deadline=None)
@given(scenes())
def test_the_snippet_gives_gl_the_scenes_state(scene: Scene) -> None:
    assert_gives_the_scene(c_snippet(scene), scene)


# ---- the command ----


def lighting_lab(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=120)


def test_export_writes_the_snippet_or_the_program(tmp_path: Path) -> None:
    preset = PRESETS / "lessons" / "16-coloured-lights.json"
    scene = presets.load(preset)
    shown = subprocess.run([sys.executable, "-m", "app", "export", str(preset), "--c-snippet"], cwd=REPO,
                           capture_output=True, timeout=120)
    assert shown.returncode == 0, shown.stderr
    assert shown.stdout.decode("utf-8") == c_snippet(scene)
    result = lighting_lab("export", str(preset), "--c-snippet", str(tmp_path / "lights.c"))
    assert result.returncode == 0 and result.stdout == "", result.stderr
    assert (tmp_path / "lights.c").read_text(encoding="utf-8") == c_snippet(scene)
    result = lighting_lab("export", str(preset), "--c", str(tmp_path / "scene.c"), "--size", "320x200")
    assert result.returncode == 0 and result.stdout == "", result.stderr
    assert (tmp_path / "scene.c").read_text(encoding="utf-8") == c_program(scene, (320, 200))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lights.c", "scene.c"], "no temporary file is left"


@pytest.mark.parametrize(("args", "needle"), [
    (["{tmp}/missing.json", "--c-snippet"], "missing.json"),
    (["{tmp}/broken.json", "--c", "{tmp}/out.c"], "lights[0].spot_cutoff"),
    (["{good}"], "--c --c-snippet"),
    (["{good}", "--c", "{tmp}/out.c", "--c-snippet"], "not allowed with"),
    (["{good}", "--c", "{tmp}/no-such-folder/out.c"], "does not exist"),
    (["{good}", "--c", "{tmp}"], "is a folder"),
    (["{good}", "--c", "{tmp}/out.c", "--size", "0x10"], "1–16384"),
])
def test_export_bad_input_gets_one_line_exit_2_and_no_file(tmp_path: Path, args: list[str], needle: str) -> None:
    broken = presets.dumps(opengl_defaults()).replace('"spot_cutoff": 180', '"spot_cutoff": 120', 1)
    (tmp_path / "broken.json").write_text(broken)
    good = PRESETS / "opengl-defaults.json"
    result = lighting_lab("export", *[arg.format(tmp=tmp_path, good=good) for arg in args])
    assert result.returncode == 2, result.stderr
    assert result.stdout == "" and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and needle in result.stderr, result.stderr
    assert not (tmp_path / "out.c").exists()


# ---- the program, compiled and run ----


def every_kind_of_state() -> Scene:
    """A scene that sets every kind of state the export writes, with a name a C comment or string must escape."""
    scene = opengl_defaults()
    scene.name = 'Odd "name" */ with ?? trigraphs, a line\nbreak and ümlauts'
    scene.material.front = Material([0.05, 0.0, 0.1, 1.0], [0.3, 0.2, 0.1, 1.0], [0.7, 0.5, 0.3, 0.8],
                                    [0.9, 0.9, 0.6, 1.0], 24.0)
    scene.material.back = Material([0.0, 0.0, 0.0, 1.0], [0.0, 0.1, 0.3, 1.0], [0.2, 0.4, 0.9, 1.0],
                                   [0.9, 0.9, 0.6, 1.0], 24.0)
    scene.light_model = LightModel([0.15, 0.1, 0.2, 1.0], True, True, "separate_specular_color")
    for index, light in enumerate(scene.lights):
        light.enabled = index != 6
        light.space = "world" if index % 2 else "eye"
        light.diffuse = [0.12 * (index % 3), 0.1, 0.05 * index, 1.0]
        light.specular = [0.2, 0.1 * (index % 4), 0.15, 1.0]
        light.ambient = [0.02 * index, 0.0, 0.03, 1.0]
        light.position = [float(np.cos(index)), 1.0 - 0.3 * index, 2.0, float(index % 3 != 0)]
    spot = scene.lights[1]  # a positional world-space spot light, attenuated
    spot.position, spot.spot_direction = [0.0, 2.5, 1.0, 1.0], [0.0, -1.0, -0.4]
    spot.spot_cutoff, spot.spot_exponent = 35.0, 8.0
    spot.constant_attenuation, spot.linear_attenuation, spot.quadratic_attenuation = 0.5, 0.2, 0.1
    spot.diffuse = [1.0, 0.8, 0.6, 1.0]
    scene.lights[4].spot_cutoff = 60.0  # an eye-space spot, with the ambient term switched off below
    scene.terms.ambient = False
    scene.shape.kind, scene.shape.tessellation, scene.view.background = "torus", 37, [0.2, 0.05, 0.1]
    scene.camera.eye, scene.camera.up, scene.camera.fov_y_deg = [2.0, 1.5, 3.5], [0.2, 1.0, 0.0], 38.0
    return scene


@pytest.mark.gl
@pytest.mark.parametrize("shading", ["per_vertex", "flat"])
def test_a_scene_with_every_kind_of_state_draws_the_same(build_flags: list[str], display: str, renderer,
                                                         tmp_path: Path, shading: str) -> None:
    from app.gpu.offscreen import render_image

    scene = every_kind_of_state()
    scene.view.shading = shading
    source = tmp_path / "every.c"
    source.write_text(c_program(scene, SIZE), encoding="utf-8")
    result = subprocess.run(["cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", str(source), *build_flags,
                             "-lm", "-o", str(tmp_path / "every")], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    drawn = run_program(tmp_path / "every", display, SIZE, tmp_path / "frame.ppm")
    rendered = render_image(renderer, scene, SIZE, gl_shading(scene))
    share, largest, count = compare(drawn, rendered, scene.view.background)
    assert count > 0.02 * SIZE[0] * SIZE[1] and share >= SHARE_WITHIN, (share, largest, count)


def object_state_scenes() -> dict[str, Scene]:
    """The object state through the C export: a turned, non-uniformly scaled object without GL_NORMALIZE, a
    tracked gradient, glFrontFace(GL_CW) with back faces culled; and GL_RESCALE_NORMAL with a tracked checker."""
    squashed = every_kind_of_state()
    squashed.transform.scale, squashed.transform.rotation_axis = [1.3, 0.6, 1.0], [0.3, 1.0, 0.2]
    squashed.transform.rotation_deg, squashed.transform.normals = 35.0, "none"
    squashed.color_material.enabled, squashed.color_material.face = True, "front"
    squashed.vertex_color.pattern = "gradient"
    squashed.vertex_color.color, squashed.vertex_color.second_color = [1.0, 0.3, 0.1, 1.0], [0.1, 0.4, 1.0, 1.0]
    squashed.faces.front_face, squashed.faces.cull_face = "cw", "back"
    rescaled = every_kind_of_state()
    rescaled.shape.kind, rescaled.shape.tessellation = "teapot", 8
    rescaled.transform.scale, rescaled.transform.normals = [0.8, 0.8, 0.8], "rescale_normal"
    rescaled.color_material.enabled, rescaled.color_material.mode = True, "emission"
    rescaled.vertex_color.pattern, rescaled.vertex_color.color = "checker", [0.3, 0.0, 0.1, 1.0]
    rescaled.terms.ambient = True
    return {"squashed_cw_cull_gradient": squashed, "rescaled_checker_emission": rescaled}


@pytest.mark.gl
@pytest.mark.parametrize("name", object_state_scenes())
def test_the_object_state_draws_the_same(build_flags: list[str], display: str, renderer, tmp_path: Path,
                                         name: str) -> None:
    from app.gpu.offscreen import render_image

    scene = object_state_scenes()[name]
    scene.view.shading = "per_vertex"
    source = tmp_path / "object.c"
    source.write_text(c_program(scene, SIZE), encoding="utf-8")
    result = subprocess.run(["cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", str(source), *build_flags,
                             "-lm", "-o", str(tmp_path / "object")], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    drawn = run_program(tmp_path / "object", display, SIZE, tmp_path / "frame.ppm")
    rendered = render_image(renderer, scene, SIZE, gl_shading(scene))
    share, largest, count = compare(drawn, rendered, scene.view.background)
    assert count > 0.02 * SIZE[0] * SIZE[1] and share >= SHARE_WITHIN, (share, largest, count)


@pytest.fixture(scope="module")
def build_flags() -> list[str]:
    """cc and the flags to build against GLFW 3 and libGL, from pkg-config."""
    for tool in ("cc", "pkg-config", "Xvfb"):
        if shutil.which(tool) is None:
            toolchain_unavailable(f"{tool} is not installed (Debian: apt install build-essential pkg-config "
                                  "libglfw3-dev libgl-dev xvfb)")
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", "glfw3", "gl"], capture_output=True, text=True)
    if flags.returncode != 0:
        toolchain_unavailable(f"pkg-config finds no glfw3 or gl: {flags.stderr.strip()} "
                              "(Debian: apt install libglfw3-dev libgl-dev)")
    return shlex.split(flags.stdout)


@pytest.fixture(scope="module")
def display(build_flags: list[str]) -> Iterator[str]:
    """One Xvfb server for the module's programs: its DISPLAY, e.g. ":99"."""
    with xvfb_display() as number:
        yield number


_BUILD_LINE = re.compile(r"^ \* Build: cc FILE\.c \$\(pkg-config --cflags --libs ([\w ]+)\) -lm -o scene$", re.M)


def program_flags(source: str) -> list[str]:
    """The flags of the libraries the program's own "Build:" line names (GLFW or freeglut, GLU, GL), from
    pkg-config: so the line is checked too."""
    line = _BUILD_LINE.search(source)
    assert line is not None, "the program says how to build it"
    packages = line[1].split()
    flags = subprocess.run(["pkg-config", "--cflags", "--libs", *packages], capture_output=True, text=True)
    if flags.returncode != 0:
        toolchain_unavailable(f"pkg-config finds no {' or '.join(packages)}: {flags.stderr.strip()} (Debian: apt "
                              "install libglfw3-dev freeglut3-dev libglu1-mesa-dev libgl-dev)")
    return shlex.split(flags.stdout)


def compile_program(source: Path, binary: Path) -> None:
    """cc with warnings as errors, C99 and pedantic, against what the program's Build: line names."""
    flags = program_flags(source.read_text(encoding="utf-8"))
    result = subprocess.run(["cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", str(source), *flags,
                             "-lm", "-o", str(binary)], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, f"{source.name} does not compile:\n{result.stderr[-3000:]}"


@pytest.fixture(scope="module")
def programs(build_flags: list[str], tmp_path_factory: pytest.TempPathFactory) -> dict[Path, Path]:
    """Every shipped preset's exported program, compiled (in parallel) with warnings as errors: preset → binary."""
    folder = tmp_path_factory.mktemp("programs")

    def build(preset: Path) -> tuple[Path, Path]:
        source = folder / f"{preset.stem}.c"
        source.write_text(c_program(presets.load(preset), SIZE), encoding="utf-8")
        binary = folder / preset.stem
        compile_program(source, binary)
        return preset, binary

    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        return dict(pool.map(build, SHIPPED))


def run_program(binary: Path, display: str, size: tuple[int, int], out: Path) -> np.ndarray:
    """The program's first frame at `size`, as an (H, W, 3) uint8 array, top row first."""
    from PIL import Image

    env = {key: value for key, value in os.environ.items() if key not in ("WAYLAND_DISPLAY", "XAUTHORITY")}
    env["DISPLAY"] = display
    result = subprocess.run([str(binary), "--size", f"{size[0]}x{size[1]}", "--ppm", str(out)], env=env,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "scene:" not in result.stderr, f"{binary.name}: {result.stderr}"
    with Image.open(out) as image:
        return np.array(image.convert("RGB"))


def compare(program: np.ndarray, rendered: np.ndarray, background: list[float]) -> tuple[float, int, int]:
    """(share of object pixels within TOLERANCE, the largest difference, object pixels); the object is every
    pixel that differs from the background in either picture."""
    assert program.shape == rendered.shape
    clear = np.round(np.array(background) * 255.0)
    on_object = ((np.abs(program - clear).max(axis=2) > 0) | (np.abs(rendered - clear).max(axis=2) > 0))
    difference = np.abs(program.astype(int) - rendered.astype(int)).max(axis=2)[on_object]
    return float((difference <= TOLERANCE).mean()), int(difference.max()), int(on_object.sum())


@pytest.mark.gl
@pytest.mark.parametrize("preset", SHIPPED, ids=lambda path: path.stem)
def test_the_exported_program_draws_what_render_draws(preset: Path, programs: dict[Path, Path], display: str,
                                                      renderer, tmp_path: Path) -> None:
    from app.gpu.offscreen import render_image

    scene = presets.load(preset)
    drawn = run_program(programs[preset], display, SIZE, tmp_path / "frame.ppm")
    rendered = render_image(renderer, scene, SIZE, gl_shading(scene))
    share, largest, count = compare(drawn, rendered, scene.view.background)
    assert count > 0.02 * SIZE[0] * SIZE[1], "the object is visible"
    assert share >= SHARE_WITHIN, f"{preset.stem}: only {share:.2%} of {count} pixels within {TOLERANCE}/255 " \
                                  f"(largest difference {largest})"


@pytest.mark.gl
def test_the_program_takes_its_window_size_from_the_export(programs: dict[Path, Path], display: str,
                                                           tmp_path: Path) -> None:
    env = dict(os.environ, DISPLAY=display)
    binary = programs[PRESETS / "opengl-defaults.json"]
    result = subprocess.run([str(binary), "--ppm", str(tmp_path / "frame.ppm")], env=env, capture_output=True,
                            timeout=60)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "frame.ppm").read_bytes().startswith(f"P6\n{SIZE[0]} {SIZE[1]}\n255\n".encode())
    bad = subprocess.run([str(binary), "--size", "12"], env=env, capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "WIDTHxHEIGHT" in bad.stderr


# ---- several objects: draw_objects, object by object ----

MANY_TOLERANCE = 2  # of 255, per channel: float32 lighting on both sides, one rounding to 8 bits each
_SNIPPET_CALL = re.compile(r"^\s*(\w+)\((.*)\);")
_GL_FACE = {"GL_FRONT": ("front",), "GL_BACK": ("back",), "GL_FRONT_AND_BACK": ("front", "back")}
_COLOUR_MODES = {"GL_EMISSION": ("emission",), "GL_AMBIENT": ("ambient",), "GL_DIFFUSE": ("diffuse",),
                 "GL_SPECULAR": ("specular",), "GL_AMBIENT_AND_DIFFUSE": ("ambient", "diffuse")}
UNKNOWN = "unknown"  # a material colour ColorMaterial tracked: the last vertex colour GL drew


def many_object_scenes() -> dict[str, Scene]:
    from tests.many_objects import many_kinds, red_book_scene, red_book_teapots
    from tests.test_fixed_function import three_objects

    three = three_objects()
    three.view.shading = "per_vertex"
    looked_at = three_objects()  # gluLookAt on the projection stack: glLoadMatrixf of the product
    looked_at.view.shading = "per_vertex"
    projection = camera_math.perspective(40.0, SIZE[0] / SIZE[1], 1.0, 20.0) @ camera_math.look_at(
        np.array([1.0, 1.5, 6.0]), np.zeros(3), np.array([0.0, 1.0, 0.0]))
    looked_at.camera.projection = "matrix"
    looked_at.camera.projection_matrix = [float(v) for v in projection.T.reshape(-1)]
    return {"three_objects_ortho_one_unlit": three, "three_objects_look_at_on_the_projection": looked_at,
            "scene_c": red_book_scene(SIZE), "teapots_c": red_book_teapots(SIZE), "many_kinds": many_kinds(SIZE)}


class DrawState:
    """GL's state through draw_objects, call by call from set_up_lighting's (GL's initial state, lighting on),
    and what it is at each draw call: the modelview, the enables, each face's material (UNKNOWN where
    ColorMaterial tracked it), glColorMaterial, the faces, the current colour, and what was drawn."""

    def __init__(self, view: np.ndarray) -> None:
        self.modelview, self.matrices = view.copy(), [view.copy()]
        self.enabled = {"GL_LIGHTING"}
        self.material: dict[str, dict[str, object]] = {
            face: {key: getattr(Material(), key) for key in ("emission", "ambient", "diffuse", "specular",
                                                             "shininess")} for face in ("front", "back")}
        self.color_material = ("GL_FRONT_AND_BACK", "GL_AMBIENT_AND_DIFFUSE")
        self.front_face, self.cull_face, self.colour = "GL_CCW", "GL_BACK", [1.0, 1.0, 1.0, 1.0]
        self.attributes: list[tuple[object, ...]] = []
        self.draws: list[dict[str, object]] = []

    def _track(self) -> None:
        """With GL_COLOR_MATERIAL on, the current colour (or a colour array's) sets the tracked colours."""
        if "GL_COLOR_MATERIAL" in self.enabled:
            for face in _GL_FACE[self.color_material[0]]:
                for key in _COLOUR_MODES[self.color_material[1]]:
                    self.material[face][key] = UNKNOWN

    def run(self, snippet: str) -> None:
        body = snippet[snippet.index("static void draw_objects(void)"):]
        arrays = {name: [_number(v) for v in values.split(",")] for name, values in _ARRAY.findall(body)}
        for line in body.splitlines():
            match = _SNIPPET_CALL.match(line)
            if match is None or match[1] in ("if", "return", "glMatrixMode", "gluNewQuadric"):
                continue
            name, args = match[1], [argument.strip() for argument in match[2].split(",")]
            if name in ("glEnable", "glDisable"):
                (self.enabled.add if name == "glEnable" else self.enabled.discard)(args[0])
                if name == "glEnable" and args[0] == "GL_COLOR_MATERIAL":
                    self._track()
            elif name == "glPushMatrix":
                self.matrices.append(self.modelview.copy())
            elif name == "glPopMatrix":
                self.modelview = self.matrices.pop()
            elif name in ("glTranslatef", "glRotatef", "glScalef", "glMultMatrixf"):
                values = arrays[args[0]] if name == "glMultMatrixf" else [_number(arg) for arg in args]
                call = {"glTranslatef": "translate", "glRotatef": "rotate", "glScalef": "scale"}.get(name, "matrix")
                self.modelview = self.modelview @ step_matrix(Step(call, values))  # type: ignore[arg-type]
            elif name in ("glMaterialfv", "glMaterialf"):
                value = arrays[args[2]] if name == "glMaterialfv" else _number(args[2])
                for face in _GL_FACE[args[0]]:
                    self.material[face][_MATERIAL_NAMES[args[1]]] = value
            elif name == "glColorMaterial":
                self.color_material = (args[0], args[1])
            elif name == "glFrontFace":
                self.front_face = args[0]
            elif name == "glCullFace":
                self.cull_face = args[0]
            elif name == "glColor4f":
                self.colour = [_number(arg) for arg in args]
                self._track()
            elif name == "glPushAttrib":
                self.attributes.append((set(self.enabled), {f: dict(m) for f, m in self.material.items()},
                                        self.color_material, self.front_face, self.cull_face))
            elif name == "glPopAttrib":
                enabled, material, self.color_material, self.front_face, self.cull_face = self.attributes.pop()
                self.enabled, self.material = set(enabled), material  # type: ignore[arg-type]
            elif name == "draw_mesh" or name.startswith("glu"):
                colours = args[3] if name == "draw_mesh" else "NULL"
                self.draws.append({"call": name, "arguments": args, "modelview": self.modelview.copy(),
                                   "enabled": set(self.enabled), "colour_array": colours,
                                   "material": {f: dict(m) for f, m in self.material.items()},
                                   "color_material": self.color_material, "front_face": self.front_face,
                                   "cull_face": self.cull_face, "colour": list(self.colour)})
                if colours != "NULL":
                    self._track()
                self._track()
            else:
                raise AssertionError(f"draw_objects calls {name}, which this reader does not know")
        assert not self.attributes and len(self.matrices) == 1, "every push has its pop"


def _same(value: object, wanted: object) -> bool:
    """A snippet's number (parsed from its float literal) is the scene's value as a GLfloat."""
    if isinstance(wanted, list):
        return isinstance(value, list) and np.array_equal(np.float32(value), np.float32(wanted))
    return value != UNKNOWN and np.float32(value) == np.float32(wanted)  # type: ignore[arg-type]


def assert_draws_the_objects(scene: Scene) -> None:
    """At each object's draw call GL holds that object's state (its lighting switch, material where it lights,
    normal rule, ColorMaterial, faces, colours and modelview), whatever the objects before it set."""
    from app.core.camera import model_matrix

    gl_scene = scene_as_gl_state(scene)
    state = DrawState(view_matrix(scene.camera))
    state.run(c_snippet(scene))
    assert len(state.draws) == len(scene.objects)
    faces = ("front", "back") if gl_scene.light_model.two_side else ("front",)
    for index, (item, drawn) in enumerate(zip(gl_scene.objects, state.draws, strict=True)):
        where = f"objects[{index}]"
        enabled = drawn["enabled"]
        assert isinstance(enabled, set)
        wanted = view_matrix(scene.camera) @ model_matrix(item.transform)
        np.testing.assert_allclose(drawn["modelview"], wanted, rtol=1e-5, atol=1e-5 * float(np.abs(wanted).max()),
                                   err_msg=where)
        arrays = drawn["call"] == "draw_mesh"
        assert arrays or drawn["arguments"][0] != "" and str(drawn["call"]) == item.shape.kind, where
        assert ("GL_LIGHTING" in enabled) == item.lighting, where
        seen = not item.lighting or item.color_material.enabled
        if seen and item.vertex_color.pattern != "single":
            assert arrays and drawn["colour_array"] == f"object{index}_colors", where
        elif seen:
            assert drawn["colour_array"] == "NULL" and _same(drawn["colour"], item.vertex_color.color), where
        if not item.shape.is_wire:
            assert drawn["front_face"] == f"GL_{item.faces.front_face.upper()}", where
            assert ("GL_CULL_FACE" in enabled) == (item.faces.cull_face != "none"), where
            if item.faces.cull_face != "none":
                assert drawn["cull_face"] == f"GL_{item.faces.cull_face.upper()}", where
        if not item.lighting:
            continue
        cm = item.color_material
        assert ("GL_COLOR_MATERIAL" in enabled) == cm.enabled, where
        tracked: dict[str, tuple[str, ...]] = {face: () for face in faces}
        if cm.enabled:
            assert drawn["color_material"] == ({"front": "GL_FRONT", "back": "GL_BACK",
                                                "front_and_back": "GL_FRONT_AND_BACK"}[cm.face],
                                               "GL_" + cm.mode.upper()), where
            tracked = {face: _COLOUR_MODES["GL_" + cm.mode.upper()] if cm.face in (face, "front_and_back") else ()
                       for face in faces}
        material = drawn["material"]
        assert isinstance(material, dict)
        for face in faces:
            for key, value in material[face].items():
                if key not in tracked[face]:
                    assert _same(value, getattr(getattr(item.material, face), key)), (where, face, key, value)
        rule = {"normalize": "GL_NORMALIZE" in enabled,
                "rescale_normal": "GL_NORMALIZE" not in enabled and "GL_RESCALE_NORMAL" in enabled,
                "none": not enabled & {"GL_NORMALIZE", "GL_RESCALE_NORMAL"}}
        assert rule[item.transform.normals], (where, item.transform.normals, enabled)


@pytest.mark.parametrize("name", many_object_scenes())
def test_each_object_is_drawn_with_its_own_state(name: str) -> None:
    assert_draws_the_objects(many_object_scenes()[name])


@settings(max_examples=100, deadline=None)
@given(scenes_4())
def test_draw_objects_gives_gl_each_objects_state(scene: Scene) -> None:
    from app.core.export_c import one_object_layout

    if one_object_layout(scene):  # one lit object of the app's shapes, as before: set_up_lighting sets it all
        assert_gives_the_scene(c_snippet(scene), scene)
        return
    assert_draws_the_objects(scene)
    assert_gives_the_lights(c_snippet(scene), scene)


def assert_gives_the_lights(snippet: str, scene: Scene) -> None:
    """set_up_lighting of a scene written object by object: the lights and the light model (GLState reads them;
    the objects' state is draw_objects')."""
    gl_scene = scene_as_gl_state(scene)
    state = GLState(view_matrix(scene.camera))
    state.run(snippet[:snippet.index("static void draw_objects(void)")])
    assert state.lighting and state.model == gl_scene.light_model
    for index, (light, wanted) in enumerate(zip(state.lights, gl_scene.lights, strict=True)):
        assert light.enabled == wanted.enabled, f"light {index}"
        if wanted.enabled:
            position, _ = light_in_eye_space(wanted, view_matrix(scene.camera))
            assert np.array_equal(state.eye_positions[index], position), f"light {index}'s eye-space position"


def test_what_is_written_object_by_object() -> None:
    """One lit object of the app's shapes under a perspective look-at camera is written as before; steps, a GLUT
    shape, another projection, a view matrix, a viewport, an unlit object or a second object are not."""
    from app.core.export_c import one_object_layout
    from app.core.model import SceneObject, Step, shape_call

    assert all(one_object_layout(presets.load(path)) for path in SHIPPED if len(presets.load(path).objects) == 1
               and presets.load(path).camera.projection == "perspective")
    for change in (lambda s: s.transform.steps.append(Step("translate", [1.0, 0.0, 0.0])),
                   lambda s: setattr(s, "shape", shape_call("glutSolidTeapot")),
                   lambda s: setattr(s.camera, "projection", "ortho"),
                   lambda s: (setattr(s.camera, "projection", "matrix"),
                              setattr(s.camera, "projection_matrix", [float(v % 5 == 0) for v in range(16)])),
                   lambda s: setattr(s.camera, "view_matrix", [float(v == 0 or v % 5 == 0) for v in range(16)]),
                   lambda s: setattr(s.camera, "viewport", [400, 300]),
                   lambda s: setattr(s.objects[0], "lighting", False),
                   lambda s: s.objects.append(SceneObject())):
        scene = opengl_defaults()
        assert one_object_layout(scene)
        change(scene)
        assert not one_object_layout(scene)
        snippet = c_snippet(scene)
        assert "static void draw_objects(void)" in snippet and "objects[0]" in snippet


def test_a_loaded_projection_is_written_as_gl_load_matrixf_of_its_16_numbers() -> None:
    scene = many_object_scenes()["three_objects_look_at_on_the_projection"]
    source = c_program(scene, SIZE)
    body = source.split("static void load_projection(int width, int height)", 1)[1].split("\n}\n", 1)[0]
    assert "glLoadMatrixf(projection);" in body and "gluPerspective" not in body and "glFrustum" not in body
    numbers = np.float32([float(v) for v in re.findall(r"-?\d[\d.e+-]*", body.split("{", 2)[2].split("}", 1)[0])])
    assert numbers.tolist() == np.float32(scene.camera.projection_matrix).tolist()  # 9 digits: the same float32
    assert "#include <GL/glu.h>" not in source  # no GLU call: neither gluPerspective nor a quadric


def test_the_material_rule_writes_what_differs_from_the_material_gl_holds() -> None:
    """teapots.c's second teapot sets its four colours; a copy of it after it sets none; an object after a
    ColorMaterial one sets the colours that tracked, even where they are GL's defaults."""
    from app.core.model import SceneObject

    scene = many_object_scenes()["teapots_c"]
    scene.objects = [scene.objects[0], scene.objects[1], SceneObject(), SceneObject()]
    scene.objects[2].material = scene.objects[1].material
    scene.objects[3].color_material.enabled = True
    scene.objects.append(SceneObject())
    blocks = c_snippet(scene).split("/* objects[")[1:]
    materials = [re.findall(r"glMaterialf?v?\((GL_\w+), (GL_\w+)", block) for block in blocks]
    every = [("GL_FRONT", pname) for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_SHININESS")]
    assert materials[0] == every and materials[1] == every
    assert materials[2] == [], "the same material as the object before: nothing to set"
    assert materials[3] == [("GL_FRONT", "GL_SPECULAR"), ("GL_FRONT", "GL_SHININESS")], "GL's defaults again, " \
        "but for a_cm and d_cm, which its ColorMaterial tracks"
    assert materials[4] == [("GL_FRONT", "GL_AMBIENT"), ("GL_FRONT", "GL_DIFFUSE")], "tracked: set again"
    assert "glDisable(GL_COLOR_MATERIAL)" in blocks[4]


@pytest.fixture(scope="module")
def many_programs(build_flags: list[str], tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The several-object scenes' programs, compiled in parallel: name → binary."""
    folder = tmp_path_factory.mktemp("many")

    def build(name: str) -> tuple[str, Path]:
        source = folder / f"{name}.c"
        source.write_text(c_program(many_object_scenes()[name], SIZE), encoding="utf-8")
        compile_program(source, folder / name)
        return name, folder / name

    with ThreadPoolExecutor(max_workers=max(2, os.cpu_count() or 2)) as pool:
        return dict(pool.map(build, many_object_scenes()))


@pytest.mark.gl
@pytest.mark.parametrize("name", many_object_scenes())
def test_a_program_of_several_objects_draws_what_render_draws(name: str, many_programs: dict[str, Path],
                                                              display: str, renderer, tmp_path: Path) -> None:
    from app.gpu.offscreen import render_image

    scene = many_object_scenes()[name]
    drawn = run_program(many_programs[name], display, SIZE, tmp_path / "frame.ppm")
    rendered = render_image(renderer, scene, SIZE, "per_vertex")
    clear = np.round(np.array(scene.view.background) * 255.0)
    on_objects = (np.abs(drawn - clear).max(axis=2) > 0) | (np.abs(rendered - clear).max(axis=2) > 0)
    difference = np.abs(drawn.astype(int) - rendered.astype(int)).max(axis=2)[on_objects]
    share = float((difference <= MANY_TOLERANCE).mean())
    assert on_objects.sum() > 0.1 * SIZE[0] * SIZE[1], "the objects are in the picture"
    assert share >= SHARE_WITHIN, f"{name}: only {share:.2%} of {on_objects.sum()} pixels within " \
                                  f"{MANY_TOLERANCE}/255 (largest difference {difference.max()})"


@pytest.mark.gl
def test_a_glut_program_takes_the_scenes_window_and_the_same_command_line(many_programs: dict[str, Path],
                                                                          display: str, tmp_path: Path) -> None:
    source = (many_programs["scene_c"].parent / "scene_c.c").read_text(encoding="utf-8")
    assert "#include <GL/glut.h>" in source and "--libs glut glu gl)" in source and "glfw" not in source.lower()
    env = dict(os.environ, DISPLAY=display)
    result = subprocess.run([str(many_programs["scene_c"]), "--ppm", str(tmp_path / "frame.ppm")], env=env,
                            capture_output=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "frame.ppm").read_bytes().startswith(f"P6\n{SIZE[0]} {SIZE[1]}\n255\n".encode())
    for arguments, needle in ((["--size", "12"], "WIDTHxHEIGHT"), (["--frames"], "unknown argument")):
        bad = subprocess.run([str(many_programs["scene_c"]), *arguments], env=env, capture_output=True, text=True,
                             timeout=60)
        assert bad.returncode == 2 and needle in bad.stderr, bad.stderr


@pytest.mark.gl
def test_a_mesh_files_own_colours_draw_the_same(build_flags: list[str], display: str, renderer,
                                               tmp_path: Path) -> None:
    """The mesh file's colours (pattern "mesh") as glColorPointer arrays: unlit, and lit through ColorMaterial."""
    from app.gpu.offscreen import render_image
    from tests.test_mesh_colors import colours_scene, write_mesh

    write_mesh(tmp_path)
    scene = colours_scene(tmp_path)
    source = tmp_path / "colours.c"
    source.write_text(c_program(scene, SIZE), encoding="utf-8")
    compile_program(source, tmp_path / "colours")
    drawn = run_program(tmp_path / "colours", display, SIZE, tmp_path / "frame.ppm")
    rendered = render_image(renderer, scene, SIZE, gl_shading(scene))
    share, largest, count = compare(drawn, rendered, scene.view.background)
    assert count > 0.05 * SIZE[0] * SIZE[1] and share >= SHARE_WITHIN, (share, largest, count)
    assert len(np.unique(drawn.reshape(-1, 3), axis=0)) > 50, "the colours are mixed across the triangles"
