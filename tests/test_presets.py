"""Presets: defaults filled in, exact round trip, atomic save, shipped presets, malformed files refused."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pickle
import tempfile
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings

from app.core import presets
from app.core.model import (
    MAX_LIGHTS,
    SHADINGS,
    TERM_NAMES,
    Camera,
    Light,
    LightModel,
    Material,
    Scene,
    Shape,
    Terms,
    View,
    default_light,
    opengl_defaults,
)
from app.core.presets import PresetError, dumps, load, loads, save
from tests.strategies import scenes

REPO = Path(__file__).resolve().parent.parent
PRESETS_DIR = REPO / "presets"
HEADER = {"format": "lighting-lab-preset", "version": 1}


def preset(**sections: Any) -> str:
    return json.dumps({**HEADER, **sections})


def float_fields(obj: Any, path: str = "") -> list[tuple[str, Any]]:
    """Every (path, value) of a scene's number and colour fields, to check their Python types."""
    found: list[tuple[str, Any]] = []
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        where = f"{path}.{f.name}"
        if dataclasses.is_dataclass(value):
            found += float_fields(value, where)
        elif isinstance(value, list) and value and dataclasses.is_dataclass(value[0]):
            for i, item in enumerate(value):
                found += float_fields(item, f"{where}[{i}]")
        elif isinstance(value, list):
            found += [(f"{where}[{i}]", v) for i, v in enumerate(value)]
        elif isinstance(value, float | int) and not isinstance(value, bool) and f.name != "tessellation":
            found.append((where, value))
    return found


# ---- defaults filled in ----


def test_minimal_preset_is_the_default_scene_with_all_lights_off() -> None:
    scene = loads(preset())
    assert scene == Scene()
    assert not any(light.enabled for light in scene.lights)
    assert len(scene.lights) == MAX_LIGHTS


# GL's initial state of what a preset holds (GL 2.1 Tables 6.12–6.13 and the current colour, glFrontFace,
# culling, the normal rules), written out from the spec rather than from app/core/model.py.
GL_INITIAL: dict[str, Any] = {
    **{f"material.{face}.{key}": value for face in ("front", "back") for key, value in (
        ("emission", [0, 0, 0, 1]), ("ambient", [0.2, 0.2, 0.2, 1]), ("diffuse", [0.8, 0.8, 0.8, 1]),
        ("specular", [0, 0, 0, 1]), ("shininess", 0))},
    "light_model.ambient": [0.2, 0.2, 0.2, 1], "light_model.local_viewer": False, "light_model.two_side": False,
    "light_model.color_control": "single_color",
    **{f"lights[{i}].{key}": value for i in range(MAX_LIGHTS) for key, value in (
        ("enabled", False), ("position", [0, 0, 1, 0]), ("ambient", [0, 0, 0, 1]),
        ("diffuse", [1, 1, 1, 1] if i == 0 else [0, 0, 0, 1]), ("specular", [1, 1, 1, 1] if i == 0 else [0, 0, 0, 1]),
        ("spot_direction", [0, 0, -1]), ("spot_exponent", 0), ("spot_cutoff", 180), ("constant_attenuation", 1),
        ("linear_attenuation", 0), ("quadratic_attenuation", 0))},
    "color_material.enabled": False, "color_material.face": "front_and_back",
    "color_material.mode": "ambient_and_diffuse",
    "vertex_color.pattern": "single", "vertex_color.color": [1, 1, 1, 1], "vertex_color.second_color": [0, 0, 0, 1],
    "transform.scale": [1, 1, 1], "transform.rotation_axis": [0, 1, 0], "transform.rotation_deg": 0,
    "transform.normals": "none", "faces.front_face": "ccw", "faces.cull_face": "none",
    "view.shading": "per_vertex",
}
# Where a minimal preset with one listed light is not GL's initial state, and what is not GL state at all: the
# README's list ("These defaults are Lighting Lab's own"), each as the words it says it in.
NOT_GL = {
    "lights[0].enabled": "a light listed in `lights` is `enabled`",
    "transform.normals": "`normals` is `normalize`",
    "view.shading": "`shading` is `per_fragment`",
}
OWN = {
    **{f"lights[{i}].space": "`space` is `eye`" for i in range(MAX_LIGHTS)},
    "view.object": "`object` is `sphere`", "view.tessellation": "`tessellation` is 64",
    "view.background": "`background` is [0.1, 0.1, 0.1]",
    "camera.eye": "`eye` is [0, 0, 5]", "camera.target": "`target` is [0, 0, 0]", "camera.up": "`up` is [0, 1, 0]",
    "camera.fov_y_deg": "`fov_y_deg` is 45", "camera.near": "`near` is 0.1", "camera.far": "`far` is 100",
    **{f"terms.{name}": "every switch in `terms` is on" for name in TERM_NAMES},
    "name": "`name` and `notes` are empty", "notes": "`name` and `notes` are empty",
}


def flat_fields(obj: Any, path: str = "") -> dict[str, Any]:
    """Every leaf of a scene by its preset path: "lights[0].enabled", "view.shading", "name"."""
    found: dict[str, Any] = {}
    for f in dataclasses.fields(obj):
        value, where = getattr(obj, f.name), f"{path}.{f.name}" if path else f.name
        if dataclasses.is_dataclass(value):
            found |= flat_fields(value, where)
        elif isinstance(value, list) and value and dataclasses.is_dataclass(value[0]):
            for i, item in enumerate(value):
                found |= flat_fields(item, f"{where}[{i}]")
        else:
            found[where] = value
    return found


# Fields a version 1–3 file does not hold (version 4 brought them), and where the others are in such a file.
_VERSION_4_ONLY = ("camera.projection", "camera.left", "camera.right", "camera.bottom", "camera.top",
                   "camera.view_matrix", "camera.viewport", "camera.projection_matrix", "name", "lighting",
                   "shape.parameters", "shape.path", "shape.part", "transform.steps", "folder")


def version_3_fields(scene: Scene) -> dict[str, Any]:
    """flat_fields of a scene of one object, by the paths a version 1–3 file gives them."""
    found: dict[str, Any] = {}
    for path, value in flat_fields(scene).items():
        if path.startswith("objects[0]."):
            path = path.removeprefix("objects[0].")
            if path in _VERSION_4_ONLY:
                continue
        path = {"shape.kind": "view.object", "shape.tessellation": "view.tessellation"}.get(path, path)
        if path not in _VERSION_4_ONLY or path == "name":
            found[path] = value
    return found


def test_the_readme_lists_every_default_that_is_not_gls() -> None:
    """A minimal preset with one listed light is GL's initial state except where the README's preset format
    says it is not, and the README gives each of those keys the value the loader gives it."""
    loaded = version_3_fields(loads(preset(lights=[{}])))
    assert set(loaded) == set(GL_INITIAL) | set(OWN), "a key is neither GL state nor in the README's list"
    assert {path for path, value in GL_INITIAL.items() if loaded[path] != value} == set(NOT_GL)
    expected = {"lights[0].enabled": True, "transform.normals": "normalize", "view.shading": "per_fragment",
                **{f"lights[{i}].space": "eye" for i in range(MAX_LIGHTS)}, "view.object": "sphere",
                "view.tessellation": 64, "view.background": [0.1, 0.1, 0.1], "camera.eye": [0, 0, 5],
                "camera.target": [0, 0, 0], "camera.up": [0, 1, 0], "camera.fov_y_deg": 45, "camera.near": 0.1,
                "camera.far": 100, **{f"terms.{name}": True for name in TERM_NAMES}, "name": "", "notes": ""}
    assert {path: loaded[path] for path in expected} == expected
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    section = " ".join(readme.split("## The preset format", 1)[1].split("\n## ", 1)[0].split())
    for path, words in {**NOT_GL, **OWN}.items():
        assert words in section, f"README's preset format does not say {words!r} ({path})"


def test_listed_light_zero_is_enabled_with_white_diffuse_and_specular() -> None:
    scene = loads(preset(lights=[{}]))
    assert scene.lights[0].enabled
    assert scene.lights[0].diffuse == [1.0, 1.0, 1.0, 1.0]
    assert scene.lights[0].specular == [1.0, 1.0, 1.0, 1.0]
    assert scene.lights[1:] == [default_light(i) for i in range(1, MAX_LIGHTS)]
    assert not any(light.enabled for light in scene.lights[1:])


def test_listed_light_three_is_enabled_with_gl_black_diffuse() -> None:
    scene = loads(preset(lights=[{"enabled": False}, {}, {}, {"position": [1, 2, 3, 1]}]))
    light = scene.lights[3]
    assert light.enabled
    assert light.diffuse == [0.0, 0.0, 0.0, 1.0]
    assert light.specular == [0.0, 0.0, 0.0, 1.0]
    assert light.position == [1.0, 2.0, 3.0, 1.0]
    assert not scene.lights[0].enabled
    assert scene.lights[0].diffuse == [1.0, 1.0, 1.0, 1.0]
    assert not scene.lights[4].enabled


def test_missing_back_material_takes_gl_defaults_not_the_front() -> None:
    front = {"emission": [0.1, 0, 0], "ambient": [1, 0, 0, 1], "diffuse": [0, 1, 0, 1],
             "specular": [1, 1, 1, 1], "shininess": 50}
    scene = loads(preset(material={"front": front}))
    assert scene.material.front.shininess == 50.0
    assert scene.material.front.diffuse == [0.0, 1.0, 0.0, 1.0]
    assert scene.material.back == Material()


def test_missing_front_material_takes_gl_defaults() -> None:
    scene = loads(preset(material={"back": {"shininess": 3}}))
    assert scene.material.front == Material()
    assert scene.material.back.shininess == 3.0


def test_three_component_colours_get_alpha_one() -> None:
    scene = loads(preset(
        material={"front": {"diffuse": [0.5, 0.25, 1]}},
        light_model={"ambient": [-0.5, 2, 0]},
        lights=[{"ambient": [0.1, 0.2, 0.3]}],
    ))
    assert scene.material.front.diffuse == [0.5, 0.25, 1.0, 1.0]
    assert scene.light_model.ambient == [-0.5, 2.0, 0.0, 1.0]
    assert scene.lights[0].ambient == [0.1, 0.2, 0.3, 1.0]


def test_numbers_written_as_integers_load_as_floats() -> None:
    scene = loads(preset(
        material={"front": {"shininess": 10, "diffuse": [1, 0, 0, 1]}},
        lights=[{"spot_cutoff": 45, "spot_exponent": 2, "position": [0, 1, 0, 0]}],
        camera={"eye": [0, 0, 9], "fov_y_deg": 60, "near": 1, "far": 20},
    ))
    for where, value in float_fields(scene):
        assert type(value) is float, where
    assert type(scene.shape.tessellation) is int
    assert type(scene.material.front.diffuse) is list


def test_every_key_given_is_read() -> None:
    text = dumps(opengl_defaults())
    data = json.loads(text)
    data["lights"][5].update(enabled=True, space="world", spot_cutoff=30, linear_attenuation=0.5)
    data["terms"]["specular"] = False
    data["view"].update(object="teapot", shading="per_vertex", tessellation=16, background=[1, 0, 0])
    data["camera"].update(eye=[1, 2, 3], target=[0, 1, 0], up=[0, 0, 1], fov_y_deg=30, near=0.5, far=50)
    data["light_model"].update(local_viewer=True, two_side=True, color_control="separate_specular_color")
    scene = loads(json.dumps(data))
    light = scene.lights[5]
    assert (light.enabled, light.space, light.spot_cutoff, light.linear_attenuation) == (True, "world", 30.0, 0.5)
    assert not scene.terms.specular
    assert scene.view == View("per_vertex", [1.0, 0.0, 0.0])
    assert scene.shape == Shape("teapot", 16)
    assert scene.camera == Camera([1.0, 2.0, 3.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], 30.0, 0.5, 50.0)
    assert scene.light_model == LightModel([0.2, 0.2, 0.2, 1.0], True, True, "separate_specular_color")


def test_byte_order_mark_is_accepted(tmp_path: Path) -> None:
    path = tmp_path / "bom.json"
    path.write_bytes(b"\xef\xbb\xbf" + preset(name="x").encode())
    assert load(path).name == "x"


# ---- writing ----


def test_dumps_writes_every_key_in_design_order_with_all_lights() -> None:
    text = dumps(Scene())
    data = json.loads(text)
    assert list(data) == ["$schema", "format", "version", "name", "notes", "material", "light_model", "lights",
                          "terms", "view", "camera"]
    assert data["$schema"] == presets.schema_path().resolve().as_uri()
    assert data["format"] == "lighting-lab-preset" and data["version"] == 1
    assert list(data["material"]) == ["front", "back"]
    assert list(data["material"]["back"]) == [f.name for f in dataclasses.fields(Material)]
    assert list(data["light_model"]) == [f.name for f in dataclasses.fields(LightModel)]
    assert len(data["lights"]) == MAX_LIGHTS
    for light in data["lights"]:
        assert list(light) == [f.name for f in dataclasses.fields(Light)]
        assert light["enabled"] is False
    assert list(data["terms"]) == list(TERM_NAMES) == [f.name for f in dataclasses.fields(Terms)]
    assert list(data["view"]) == ["object", "shading", "tessellation", "background"]  # version 1–3's
    assert list(data["camera"]) == ["eye", "target", "up", "fov_y_deg", "near", "far"]


def test_a_flat_scene_is_written_as_version_2_every_other_as_version_1() -> None:
    """The lowest version that holds the scene: an older Lighting Lab (version 1 only) still opens every preset
    that does not shade flat, and refuses a flat one as "from a newer Lighting Lab"."""
    for shading in SHADINGS:
        scene = opengl_defaults()
        scene.view.shading = shading
        data = json.loads(dumps(scene))
        assert data["version"] == (2 if shading == "flat" else 1), shading
        assert loads(dumps(scene)) == scene
    flat = opengl_defaults()
    flat.view.shading = "flat"
    assert loads(preset(version=2, view={"shading": "flat"})).view.shading == "flat"
    assert loads(preset(version=2)) == loads(preset())  # version 2 without flat reads as version 1 does
    with pytest.raises(PresetError, match='needs "version": 2'):
        loads(dumps(flat).replace('"version": 2', '"version": 1'))


def test_the_object_state_is_written_as_version_3_and_read_back() -> None:
    """Each piece of the object state that differs from what versions 1 and 2 drew with makes a version 3 file,
    which reads back as the same scene; the same scene at defaults stays version 1 (or 2 when flat)."""
    edits = {
        "color_material": lambda s: setattr(s.color_material, "enabled", True),
        "color_material.mode": lambda s: setattr(s.color_material, "mode", "emission"),
        "vertex_color": lambda s: setattr(s.vertex_color, "pattern", "checker"),
        "transform.scale": lambda s: setattr(s.transform, "scale", [2.0, 0.5, -1.0]),
        "transform.rotation": lambda s: setattr(s.transform, "rotation_deg", 30.0),
        "transform.normals": lambda s: setattr(s.transform, "normals", "rescale_normal"),
        "faces.front_face": lambda s: setattr(s.faces, "front_face", "cw"),
        "faces.cull_face": lambda s: setattr(s.faces, "cull_face", "back"),
    }
    for name, edit in edits.items():
        for shading in ("per_vertex", "flat"):
            scene = opengl_defaults()
            scene.view.shading = shading
            edit(scene)
            data = json.loads(dumps(scene))
            assert data["version"] == 3, name
            assert list(data)[-4:] == ["color_material", "vertex_color", "transform", "faces"], name
            assert loads(dumps(scene)) == scene, name
    assert "transform" not in json.loads(dumps(opengl_defaults()))


def test_version_1_and_2_files_migrate_to_what_they_were_drawn_with() -> None:
    """No ColorMaterial, no transform, GL_NORMALIZE on (what the app did to every normal), CCW, no culling."""
    for version, view in ((1, {}), (2, {"shading": "flat"})):
        scene = loads(preset(version=version, view=view))
        assert not scene.color_material.enabled
        assert scene.transform.scale == [1.0, 1.0, 1.0] and scene.transform.rotation_deg == 0.0
        assert scene.transform.normals == "normalize"
        assert (scene.faces.front_face, scene.faces.cull_face) == ("ccw", "none")
        assert json.loads(dumps(scene))["version"] == version  # saved again, it stays at its version
    # a version 3 file that leaves the sections out takes the same values
    assert loads(preset(version=3)) == loads(preset(version=1))


def test_dumps_layout_two_space_indent_utf8_trailing_newline() -> None:
    scene = Scene(name="Ünïcode — 光", notes="line one\nline two")
    text = dumps(scene)
    assert text.endswith("}\n") and not text.endswith("\n\n")
    assert '\n  "format": "lighting-lab-preset",\n' in text
    assert '"name": "Ünïcode — 光"' in text
    assert '"notes": "line one\\nline two"' in text
    assert '"diffuse": [0.8, 0.8, 0.8, 1]' in text  # colours on one line, 1.0 written as 1
    assert loads(text) == scene


def test_negative_zero_and_extreme_floats_round_trip_exactly() -> None:
    scene = Scene()
    scene.material.front.emission = [-0.0, 1e6, 5e-324, 2.0**-60]
    scene.light_model.ambient = [0.1 + 0.2, -1 / 3, 123456.125, -7.0]
    back = loads(dumps(scene))
    assert repr(back) == repr(scene)
    assert math.copysign(1.0, back.material.front.emission[0]) == -1.0


def test_dumps_refuses_an_illegal_scene_naming_the_field() -> None:
    scene = Scene()
    scene.lights[2].spot_cutoff = 120.0
    with pytest.raises(PresetError) as caught:
        dumps(scene)
    assert caught.value.path == "lights[2].spot_cutoff"
    assert str(caught.value) == "<scene>: lights[2].spot_cutoff: 120 is not allowed; use 0–90, or 180 for no spot"


@pytest.mark.parametrize(("change", "path"), [
    (lambda s: setattr(s.material.back, "diffuse", [0.0, math.nan, 0.0, 1.0]), "material.back.diffuse[1]"),
    (lambda s: setattr(s.lights[7], "enabled", 1), "lights[7].enabled"),
    (lambda s: setattr(s.shape, "tessellation", 2), "view.tessellation"),
    (lambda s: setattr(s.camera, "far", 0.05), "camera.far"),
    (lambda s: setattr(s.terms, "spot", None), "terms.spot"),
    (lambda s: s.lights.pop(), "lights"),
    (lambda s: setattr(s, "name", 3), "name"),
], ids=["nan-colour", "int-bool", "tessellation", "far", "null-term", "seven-lights", "name-int"])
def test_dumps_refuses_illegal_values(change: Any, path: str) -> None:
    scene = Scene()
    change(scene)
    with pytest.raises(PresetError) as caught:
        dumps(scene)
    assert caught.value.path == path


# ---- exact round trip of any valid scene ----

@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_round_trip_is_exact(scene: Scene) -> None:
    text = dumps(scene)
    back = loads(text)
    assert back == scene
    assert repr(back) == repr(scene)  # also tells -0.0 from 0.0 and float from int
    assert dumps(back) == text


@settings(max_examples=25, deadline=None)
@given(scenes())
def test_save_then_load_is_equal(scene: Scene) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "scene.json"
        save(scene, path)
        assert load(path) == scene
        assert path.read_bytes() == dumps(scene, presets.schema_reference(path)).encode("utf-8")
        assert os.listdir(folder) == ["scene.json"]


# ---- atomic save ----


def saved_file(tmp_path: Path) -> tuple[Path, bytes]:
    path = tmp_path / "lesson.json"
    save(opengl_defaults(), path)
    return path, path.read_bytes()


def changed_scene() -> Scene:
    scene = opengl_defaults()
    scene.name = "changed"
    scene.material.front.shininess = 99.0
    return scene


def test_save_overwrites_an_existing_preset(tmp_path: Path) -> None:
    path, _ = saved_file(tmp_path)
    save(changed_scene(), path)
    assert load(path) == changed_scene()
    assert os.listdir(tmp_path) == ["lesson.json"]


@pytest.mark.parametrize("failing", ["os.replace", "os.fsync"])
def test_failed_save_leaves_the_old_file_and_no_temporary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, failing: str
) -> None:
    path, before = saved_file(tmp_path)

    def fail(*args: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, failing.removeprefix("os."), fail)
    with pytest.raises(PresetError) as caught:
        save(changed_scene(), path)
    assert "No space left on device" in str(caught.value)
    assert "\n" not in str(caught.value)
    assert caught.value.source == str(path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["lesson.json"]


def test_save_interrupted_mid_write_leaves_the_old_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path, before = saved_file(tmp_path)
    real_named_temporary_file = tempfile.NamedTemporaryFile

    class Interrupted(Exception):
        pass

    def half_writing_file(*args: Any, **kwargs: Any) -> Any:
        file = real_named_temporary_file(*args, **kwargs)
        real_write = file.write

        def write(data: bytes) -> int:
            real_write(data[: len(data) // 2])
            file.flush()
            raise Interrupted

        file.write = write
        return file

    monkeypatch.setattr(tempfile, "NamedTemporaryFile", half_writing_file)
    with pytest.raises(Interrupted):
        save(changed_scene(), path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["lesson.json"]


def test_save_refuses_an_illegal_scene_and_writes_nothing(tmp_path: Path) -> None:
    scene = Scene()
    scene.material.front.shininess = 200.0
    path = tmp_path / "bad.json"
    with pytest.raises(PresetError) as caught:
        save(scene, path)
    assert caught.value.path == "material.front.shininess"
    assert str(caught.value).startswith(f"{path}: material.front.shininess: 200")
    assert os.listdir(tmp_path) == []


def test_save_into_a_missing_folder_is_a_preset_error(tmp_path: Path) -> None:
    path = tmp_path / "no such folder" / "lesson.json"
    with pytest.raises(PresetError) as caught:
        save(Scene(), path)
    message = str(caught.value)
    assert message.startswith(f"{path}: ") and "does not exist" in message and "\n" not in message
    assert not (tmp_path / "no such folder").exists()


def test_save_onto_a_folder_is_a_preset_error(tmp_path: Path) -> None:
    (tmp_path / "folder.json").mkdir()
    with pytest.raises(PresetError):
        save(Scene(), tmp_path / "folder.json")
    assert os.listdir(tmp_path) == ["folder.json"]
    assert os.listdir(tmp_path / "folder.json") == []


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() == 0, reason="root ignores permissions")
def test_save_into_a_read_only_folder_is_a_preset_error(tmp_path: Path) -> None:
    folder = tmp_path / "read-only"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        with pytest.raises(PresetError) as caught:
            save(Scene(), folder / "lesson.json")
        assert "\n" not in str(caught.value)
    finally:
        folder.chmod(0o700)


# ---- shipped presets ----


@pytest.mark.parametrize("path", [p for p in presets.preset_files(PRESETS_DIR) if p.parent == PRESETS_DIR],
                         ids=lambda p: p.name)
def test_every_shipped_preset_loads(path: Path) -> None:
    scene = load(path)
    assert scene.name, "a shipped preset should have a name"
    assert loads(dumps(scene)) == scene


def test_opengl_defaults_preset_is_gl_state_written_in_full() -> None:
    path = PRESETS_DIR / "opengl-defaults.json"
    scene = load(path)
    expected = opengl_defaults()
    expected.notes = scene.notes
    assert scene == expected
    assert scene.name == "OpenGL defaults" and "GL_LIGHT0" in scene.notes
    assert path.read_text(encoding="utf-8") == dumps(scene, "./preset.schema.json")  # every key, as save writes it


# ---- malformed presets, each refused with its field path, in one line ----

OVERSIZED = '{"format": "lighting-lab-preset", "version": 1}' + " " * (1024 * 1024)
LIGHT0 = '{"format": "lighting-lab-preset", "version": 1, "lights": [{%s}]}'
CAMERA = '{"format": "lighting-lab-preset", "version": 1, "camera": {%s}}'
MISSING = object()

BAD: list[tuple[str, Any, str, str]] = [
    # (id, file content: str, bytes, or MISSING for no file, expected field path, text the message contains)
    ("string-for-number", preset(material={"front": {"shininess": "10"}}), "material.front.shininess",
     '"10" is not a number'),
    ("string-in-colour", preset(lights=[{"diffuse": ["1", 1, 1, 1]}]), "lights[0].diffuse[0]", "not a number"),
    ("one-for-true", preset(light_model={"local_viewer": 1}), "light_model.local_viewer", "write true or false"),
    ("true-for-number", preset(camera={"near": True}), "camera.near", "true is not a number"),
    ("string-for-bool", preset(terms={"spot": "false"}), "terms.spot", "not true or false"),
    ("null-for-colour", preset(view={"background": None}), "view.background", "null is not an array"),
    ("list-for-object", preset(material=[]), "material", "an array is not an object"),
    ("list-for-light", preset(lights=[[]]), "lights[0]", "not an object"),
    ("object-for-lights", preset(lights={}), "lights", "not an array"),
    ("number-for-name", preset(name=5), "name", "not a string"),
    ("lone-surrogate-name", '{"format": "lighting-lab-preset", "version": 1, "name": "\\ud800"}', "name",
     "surrogate"),
    ("nan", '{"format": "lighting-lab-preset", "version": 1, "light_model": {"ambient": [NaN, 0, 0, 1]}}',
     "light_model.ambient[0]", "NaN is not allowed"),
    ("infinity", CAMERA % '"fov_y_deg": Infinity', "camera.fov_y_deg", "Infinity is not allowed"),
    ("minus-infinity", LIGHT0 % '"position": [0, 0, -Infinity, 1]', "lights[0].position[2]",
     "-Infinity is not allowed"),
    ("overflowing-float", CAMERA % '"far": 1e999', "camera.far", "not a finite number"),
    ("overflowing-int", CAMERA % ('"far": ' + "9" * 500), "camera.far", "not a finite number"),
    ("shininess-129", preset(material={"front": {"shininess": 129}}), "material.front.shininess",
     "129 is not allowed; use 0–128"),
    ("shininess-minus-1", preset(material={"back": {"shininess": -1}}), "material.back.shininess",
     "-1 is not allowed; use 0–128"),
    ("spot-exponent-128.5", LIGHT0 % '"spot_exponent": 128.5', "lights[0].spot_exponent", "128.5 is not allowed"),
    ("spot-cutoff-91", LIGHT0 % '"spot_cutoff": 91', "lights[0].spot_cutoff", "use 0–90, or 180 for no spot"),
    ("spot-cutoff-179", preset(lights=[{}, {}, {"spot_cutoff": 179}]), "lights[2].spot_cutoff",
     "179 is not allowed; use 0–90, or 180 for no spot"),
    ("spot-cutoff-minus-1", LIGHT0 % '"spot_cutoff": -1', "lights[0].spot_cutoff", "or 180 for no spot"),
    ("negative-attenuation", preset(lights=[{}, {"linear_attenuation": -0.5}]), "lights[1].linear_attenuation",
     "≥ 0"),
    ("all-zero-attenuation", LIGHT0 % '"constant_attenuation": 0', "lights[0]",
     "GL allows that (Table 2.10 asks only for ≥ 0), but att_i = 1/0 follows, so Lighting Lab refuses it"),
    ("zero-position", LIGHT0 % '"position": [0, 0, 0, 0]', "lights[0].position", "(0, 0, 0, 0) is no light"),
    ("point-beyond-limit", LIGHT0 % '"position": [1, 0, 0, 1e-9]', "lights[0].position",
     "the light's point xyz/w lies beyond ±1e6"),
    ("colour-beyond-limit", preset(material={"front": {"diffuse": [2e6, 0, 0]}}), "material.front.diffuse[0]",
     "2000000 is too large; Lighting Lab takes numbers within ±1e6"),
    ("attenuation-beyond-limit", LIGHT0 % '"quadratic_attenuation": 1e7', "lights[0].quadratic_attenuation",
     "too large"),
    ("far-beyond-limit", CAMERA % '"far": 1e12', "camera.far", "too large"),
    ("unknown-top-key", preset(nmae="x"), "nmae", "unknown key; did you mean 'name'?"),
    ("unknown-top-key-no-match", preset(zzz=1), "zzz", "unknown key; the keys here are '$schema', 'format'"),
    ("unknown-material-face", preset(material={"frnt": {}}), "material.frnt", "did you mean 'front'?"),
    ("unknown-material-key", preset(material={"front": {"shinyness": 10}}), "material.front.shinyness",
     "unknown key; did you mean 'shininess'?"),
    ("unknown-light-key", LIGHT0 % '"spot_cuttoff": 10', "lights[0].spot_cuttoff", "did you mean 'spot_cutoff'?"),
    ("unknown-light-key-case", LIGHT0 % '"Diffuse": [1, 1, 1]', "lights[0].Diffuse", "did you mean 'diffuse'?"),
    ("unknown-terms-key", preset(terms={"specualr": False}), "terms.specualr", "did you mean 'specular'?"),
    ("unknown-camera-key", CAMERA % '"fov": 45', "camera.fov", "did you mean 'fov_y_deg'?"),
    ("unknown-key-with-space", preset(**{"light model": {}}), '["light model"]', "did you mean 'light_model'?"),
    ("duplicate-key", '{"format": "lighting-lab-preset", "version": 1, "name": "a", "name": "b"}', "name",
     "appears twice"),
    ("colour-length-2", preset(material={"front": {"ambient": [1, 1]}}), "material.front.ambient",
     "has 2 entries"),
    ("colour-length-5", LIGHT0 % '"specular": [1, 1, 1, 1, 1]', "lights[0].specular", "has 5 entries"),
    ("position-length-3", LIGHT0 % '"position": [0, 0, 1]', "lights[0].position", "has 3 entries; write 4"),
    ("spot-direction-zero", LIGHT0 % '"spot_direction": [0, 0, 0]', "lights[0].spot_direction",
     "give a non-zero vector"),
    ("spot-direction-length-4", LIGHT0 % '"spot_direction": [0, 0, -1, 0]', "lights[0].spot_direction",
     "has 4 entries"),
    ("background-rgba", preset(view={"background": [0, 0, 0, 1]}), "view.background", "write 3 numbers"),
    ("nine-lights", preset(lights=[{}] * 9), "lights", "has 9 entries; GL has 8 lights"),
    ("bad-color-control", preset(light_model={"color_control": "separate"}), "light_model.color_control",
     'use one of "single_color", "separate_specular_color"'),
    ("bad-space", LIGHT0 % '"space": "object"', "lights[0].space", 'use one of "eye", "world"'),
    ("bad-object", preset(view={"object": "cylinder"}), "view.object", '"cylinder" is not allowed; use one of'),
    ("bad-shading", preset(view={"shading": "phong"}), "view.shading", '"flat", "per_vertex", "per_fragment"'),
    ("flat-in-version-1", preset(view={"shading": "flat"}), "view.shading",
     '"flat" needs "version": 2 (version 1 has "per_vertex", "per_fragment" only); write "version": 2'),
    ("enum-not-string", preset(view={"shading": 1}), "view.shading", "1 is not allowed"),
    ("tessellation-3", preset(view={"tessellation": 3}), "view.tessellation", "3 is not allowed; use 4–256"),
    ("tessellation-257", preset(view={"tessellation": 257}), "view.tessellation", "use 4–256"),
    ("tessellation-64.5", preset(view={"tessellation": 64.5}), "view.tessellation", "not an integer"),
    ("tessellation-64.0", preset(view={"tessellation": 64.0}), "view.tessellation", "not an integer"),
    ("fov-0", CAMERA % '"fov_y_deg": 0', "camera.fov_y_deg", "at least 0.01° and less than 180°"),
    ("fov-tiny", CAMERA % '"fov_y_deg": 1e-9', "camera.fov_y_deg", "at least 0.01° and less than 180°"),
    ("fov-180", CAMERA % '"fov_y_deg": 180', "camera.fov_y_deg", "at least 0.01° and less than 180°"),
    ("near-0", CAMERA % '"near": 0', "camera.near", "near must be > 0"),
    ("near-equals-far", CAMERA % '"near": 10, "far": 10', "camera.far", "greater than near (10)"),
    ("near-beyond-far", CAMERA % '"near": 5, "far": 1', "camera.far", "greater than near (5)"),
    ("near-beyond-default-far", CAMERA % '"near": 500', "camera.near", "less than far (100, the default)"),
    ("far-below-default-near", CAMERA % '"far": 0.05', "camera.far", "greater than near (0.1)"),
    ("eye-equals-target", CAMERA % '"eye": [1, 2, 3], "target": [1, 2, 3]', "camera.target",
     "equals the eye"),
    ("up-parallel", CAMERA % '"up": [0, 0, 2]', "camera.up", "parallel to the view direction"),
    ("up-antiparallel", CAMERA % '"eye": [0, 3, 0], "up": [0, -1, 0]', "camera.up", "such as [1, 0, 0]"),
    ("up-zero", CAMERA % '"up": [0, 0, 0]', "camera.up", "non-zero"),
    ("truncated-json", '{\n  "format": "lighting-lab-preset",\n  "version": 1,\n  "name": "x"', "",
     "not valid JSON at line 4"),
    ("missing-comma", '{\n  "format": "lighting-lab-preset"\n  "version": 1}', "", "at line 3, column 3"),
    ("trailing-comma", '{"format": "lighting-lab-preset", "version": 1,}', "", "line 1"),
    ("empty-file", "", "", "is empty"),
    ("deeply-nested", "[" * 100_000, "", "nested too deeply"),
    ("not-utf8", b'{"format": "lighting-lab-preset", "version": 1,\n "name": "caf\xe9"}', "",
     "not valid UTF-8 (byte 0xe9 on line 2)"),
    ("utf16", preset().encode("utf-16"), "", "not valid UTF-8"),
    ("larger-than-1-mib", OVERSIZED, "", "larger than 1 MiB"),
    ("top-level-list", "[]", "", "the top level is an array, not an object"),
    ("top-level-string", '"lighting-lab-preset"', "", "not an object"),
    ("missing-format", '{"version": 1}', "format", "missing"),
    ("wrong-format", '{"format": "blender-scene", "version": 1}', "format", "not a Lighting Lab preset"),
    ("missing-version", '{"format": "lighting-lab-preset"}', "version", 'add "version": 1'),
    ("version-5", '{"format": "lighting-lab-preset", "version": 5, "new_key": {}}', "version",
     "from a newer Lighting Lab (this one reads versions 1–4); upgrade Lighting Lab"),
    ("transform-in-version-2", preset(version=2, transform={"scale": [2, 1, 1]}), "transform",
     'needs "version": 3 (version 2 has no transform); write "version": 3'),
    ("scale-zero", preset(version=3, transform={"scale": [1, 0, 1]}), "transform.scale",
     "0 is not allowed; scale each axis by 0.01–100"),
    ("scale-huge", preset(version=3, transform={"scale": [1, 1, 1000]}), "transform.scale",
     "1000 is not allowed; scale each axis by 0.01–100"),
    ("rotation-axis-zero", preset(version=3, transform={"rotation_axis": [0, 0, 0]}), "transform.rotation_axis",
     "has no direction"),
    ("normals-typo", preset(version=3, transform={"normals": "normalise"}), "transform.normals", "normalize"),
    ("color-material-shininess", preset(version=3, color_material={"mode": "shininess"}), "color_material.mode",
     "emission"),
    ("color-material-face", preset(version=3, color_material={"face": "front_left"}), "color_material.face",
     "front_and_back"),
    ("vertex-color-pattern", preset(version=3, vertex_color={"pattern": "stripes"}), "vertex_color.pattern",
     "checker"),
    ("front-face", preset(version=3, faces={"front_face": "clockwise"}), "faces.front_face", "cw"),
    ("cull-face", preset(version=3, faces={"cull_face": "both"}), "faces.cull_face", "front"),
    ("version-string", '{"format": "lighting-lab-preset", "version": "1"}', "version", '"1" is not an integer'),
    ("version-float", '{"format": "lighting-lab-preset", "version": 1.0}', "version", "not an integer"),
    ("version-true", '{"format": "lighting-lab-preset", "version": true}', "version", "not an integer"),
    ("version-0", '{"format": "lighting-lab-preset", "version": 0}', "version", "the first version is 1"),
    ("missing-file", MISSING, "", "no such file"),
]


@pytest.mark.parametrize(("content", "path", "fragment"), [case[1:] for case in BAD], ids=[case[0] for case in BAD])
def test_malformed_preset_is_refused(tmp_path: Path, content: Any, path: str, fragment: str) -> None:
    file = tmp_path / "lesson.json"
    if isinstance(content, str):
        file.write_text(content, encoding="utf-8")
    elif isinstance(content, bytes):
        file.write_bytes(content)
    with pytest.raises(PresetError) as caught:
        load(file)
    error = caught.value
    message = str(error)
    assert "\n" not in message and len(message.splitlines()) == 1, message
    assert error.path == path, message
    assert error.source == str(file)
    expected_start = f"{file}: {path}: " if path else f"{file}: "
    assert message.startswith(expected_start), message
    assert fragment in message, message
    assert error.rule in message


def test_loads_names_text_without_a_file() -> None:
    with pytest.raises(PresetError) as caught:
        loads(preset(view={"tessellation": 3}))
    assert str(caught.value) == "<text>: view.tessellation: 3 is not allowed; use 4–256"
    assert (caught.value.source, caught.value.path) == ("<text>", "view.tessellation")


def test_loads_refuses_text_over_one_mib() -> None:
    with pytest.raises(PresetError, match="larger than 1 MiB"):
        loads(OVERSIZED, "big.json")


def test_line_breaks_in_names_and_keys_stay_on_one_line() -> None:
    for key in ["bad\nkey", "bad\u2028key", "bad\rkey"]:
        with pytest.raises(PresetError) as caught:
            loads(json.dumps({**HEADER, key: 1}), "odd\nname.json")
        assert len(str(caught.value).splitlines()) == 1
        assert "\n" not in str(caught.value)


def test_loading_a_folder_is_a_preset_error(tmp_path: Path) -> None:
    with pytest.raises(PresetError) as caught:
        load(tmp_path)
    assert caught.value.path == "" and "\n" not in str(caught.value)


def test_preset_error_is_a_value_error_and_survives_pickling() -> None:
    error = PresetError("a.json", "lights[2].spot_cutoff", "120 is not allowed; use 0–90, or 180 for no spot")
    assert isinstance(error, ValueError)
    copy = pickle.loads(pickle.dumps(error))
    assert (copy.source, copy.path, copy.rule, str(copy)) == (error.source, error.path, error.rule, str(error))
    assert str(PresetError("a.json", "", "is empty")) == "a.json: is empty"


# ---- pure core ----
