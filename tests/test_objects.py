"""Scenes of several objects (preset format version 4): the model's rules, the preset file, the JSON Schema, mesh
files, and the panel's actions on the object list."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings

from app.core import actions, gl_shapes, presets
from app.core import camera as camera_math
from app.core.document import Document
from app.core.model import (
    MAX_OBJECTS,
    SHAPE_CALLS,
    Scene,
    SceneObject,
    Shape,
    Step,
    opengl_defaults,
    scene_problem,
    shape_call,
)
from app.core.presets import PresetError, dumps, loads
from app.core.state import LabState
from tests.conftest import PRESETS
from tests.strategies import scenes_4
from tests.test_schema import schema_accepts

MESHES = PRESETS / "meshes"


@pytest.fixture
def lab(tmp_path: Path) -> LabState:
    """The lab's state with a home of its own (its session and settings go there)."""
    return LabState(Document(tmp_path / "home"))


def two_objects() -> Scene:
    scene = opengl_defaults()
    torus = SceneObject(name="torus", shape=shape_call("glutSolidTorus"))
    torus.transform.steps = [Step("translate", [1.0, 0.0, 0.0]), Step("rotate", [90.0, 1.0, 0.0, 0.0])]
    scene.objects.append(torus)
    return scene


def version_4(**change: Any) -> dict[str, Any]:
    """A version 4 file's data: two objects, then `change` merged in at the top level."""
    data: dict[str, Any] = json.loads(dumps(two_objects()))
    data.update(change)
    return data


# ---- the shapes' numbers ----


def test_each_shape_call_takes_what_the_library_takes_with_its_defaults() -> None:
    """The model's legal values of each GLUT/GLU call lie inside what gl_shapes (the libraries) accept, with the
    same defaults, and every call the model names has a mesh."""
    assert set(SHAPE_CALLS) == set(gl_shapes.SHAPE_PARAMETERS) == set(gl_shapes.SOLIDS) | set(gl_shapes.WIRES)
    for call, parameters in SHAPE_CALLS.items():
        library = gl_shapes.SHAPE_PARAMETERS[call]
        assert [p.name for p in parameters] == [row[0] for row in library], call
        for parameter, (_name, kind, default, low, high) in zip(parameters, library, strict=True):
            assert parameter.integer == (kind == "int") and parameter.default == default, (call, parameter)
            assert low <= parameter.low and parameter.high <= high, (call, parameter)
        mesh = gl_shapes.shape_mesh(call, *(p.default for p in parameters))
        assert len(mesh.positions) > 0


def test_shape_call_text_is_the_c_call() -> None:
    assert shape_call("glutSolidTorus").call == "glutSolidTorus(0.275, 0.85, 15, 15)"
    assert shape_call("gluDisk", inner=0.0).call == "gluDisk(quadric, 0, 1, 20, 4)"
    assert Shape("sphere").call == ""


# ---- the preset file ----


@settings(max_examples=60, deadline=None)
@given(scenes_4())
def test_a_version_4_scene_round_trips_exactly(scene: Scene) -> None:
    assert loads(dumps(scene)) == scene


def test_one_object_of_the_apps_own_is_still_written_in_its_old_version() -> None:
    """Versions 1–3 keep being written where they hold the scene: an older Lighting Lab still opens them."""
    assert json.loads(dumps(opengl_defaults()))["version"] == 1
    scene = two_objects()
    assert json.loads(dumps(scene))["version"] == 4
    del scene.objects[1]
    assert json.loads(dumps(scene))["version"] == 1
    scene.objects[0].transform.steps = [Step("translate", [0.0, 1.0, 0.0])]
    assert json.loads(dumps(scene))["version"] == 4
    scene.objects[0].transform.steps = []
    scene.camera.projection = "ortho"
    assert json.loads(dumps(scene))["version"] == 4


def test_version_4_writes_objects_and_the_projection_with_its_gl_calls_numbers() -> None:
    scene = two_objects()
    scene.camera.projection = "frustum"
    scene.camera.left, scene.camera.right, scene.camera.near, scene.camera.far = -0.5, 0.5, 1.0, 20.0
    scene.camera.viewport = [640, 480]
    data = json.loads(dumps(scene))
    assert list(data) == ["$schema", "format", "version", "name", "notes", "light_model", "lights", "terms", "view",
                          "camera", "objects"]
    assert data["camera"]["projection"] == {"kind": "frustum", "left": -0.5, "right": 0.5, "bottom": -1, "top": 1,
                                            "near": 1, "far": 20}
    assert data["camera"]["viewport"] == [640, 480]
    torus = data["objects"][1]
    assert torus["shape"] == {"kind": "glutSolidTorus", "inner_radius": 0.275, "outer_radius": 0.85, "sides": 15,
                              "rings": 15}
    assert torus["transform"]["steps"] == [{"translate": [1, 0, 0]}, {"rotate": [90, 1, 0, 0]}]
    assert '{"rotate": [90, 1, 0, 0]}' in dumps(scene)  # one call on one line, as a program writes it
    assert schema_accepts(dumps(scene)) is True


def test_a_loaded_projection_matrix_is_written_as_its_16_numbers_and_read_back() -> None:
    scene = opengl_defaults()
    projection = camera_math.perspective(40.0, 1.0, 1.0, 20.0) @ camera_math.look_at(
        np.array([1.0, 2.0, 5.0]), np.zeros(3), np.array([0.0, 1.0, 0.0]))  # a gluLookAt on GL_PROJECTION
    scene.camera.projection = "matrix"
    scene.camera.projection_matrix = [float(v) for v in projection.T.reshape(-1)]
    data = json.loads(dumps(scene))
    assert data["version"] == 4
    assert data["camera"]["projection"] == {"kind": "matrix", "matrix": scene.camera.projection_matrix}
    assert schema_accepts(dumps(scene)) is True
    assert loads(dumps(scene)) == scene


REFUSED: list[tuple[str, dict[str, Any], str, str]] = [
    ("too-many-objects", version_4(objects=[{}] * (MAX_OBJECTS + 1)), "objects",
     f"holds {MAX_OBJECTS + 1} objects; a scene holds 1 to {MAX_OBJECTS}"),
    ("no-objects", version_4(objects=[]), "objects", "holds 0 objects"),
    ("material-at-the-top", version_4(material={}), "material", "move it into objects[i].material"),
    ("wire-lit", version_4(objects=[{"shape": {"kind": "glutWireCube", "size": 1}}]), "objects[0].lighting",
     'set "lighting": false'),
    ("mesh-leaves-the-folder", version_4(objects=[{"shape": {"kind": "mesh_file", "path": "../teapot.obj"}}]),
     "objects[0].shape.path", "leaves the preset's folder"),
    ("mesh-absolute", version_4(objects=[{"shape": {"kind": "mesh_file", "path": "/tmp/teapot.obj"}}]),
     "objects[0].shape.path", "leaves the preset's folder"),
    ("slices-too-many", version_4(objects=[{"shape": {"kind": "glutSolidSphere", "slices": 251}}]),
     "objects[0].shape.slices", "use 1–250"),
    ("slices-not-whole", version_4(objects=[{"shape": {"kind": "glutSolidSphere", "slices": 15.5}}]),
     "objects[0].shape.slices", "not a whole number"),
    ("radius-zero", version_4(objects=[{"shape": {"kind": "gluSphere", "radius": 0}}]), "objects[0].shape.radius",
     "must be > 0"),
    ("disk-inside-out", version_4(objects=[{"shape": {"kind": "gluDisk", "inner": 2, "outer": 1}}]),
     "objects[0].shape.inner", "inner must be less than outer"),
    ("shape-unknown", version_4(objects=[{"shape": {"kind": "glutSolidIcosahedron"}}]), "objects[0].shape.kind",
     "is not allowed; use one of"),
    ("call-key-of-another-call", version_4(objects=[{"shape": {"kind": "glutSolidCube", "radius": 1}}]),
     "objects[0].shape.radius", "unknown key"),
    ("rotate-three-numbers", version_4(objects=[{"transform": {"steps": [{"rotate": [90, 1, 0]}]}}]),
     "objects[0].transform.steps[0].rotate", "has 3 entries"),
    ("rotate-no-axis", version_4(objects=[{"transform": {"steps": [{"rotate": [90, 0, 0, 0]}]}}]),
     "objects[0].transform.steps[0].rotate", "has no direction"),
    ("two-calls-in-one-step", version_4(objects=[{"transform": {"steps": [{"translate": [0, 0, 0],
                                                                             "scale": [1, 1, 1]}]}}]),
     "objects[0].transform.steps[0]", "is not one call"),
    ("matrix-projective", version_4(objects=[{"transform": {"steps": [{"matrix": [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1,
                                                                                  0, 0, 0, 0, 1]}]}}]),
     "objects[0].transform.steps[0].matrix", "Lighting Lab takes affine matrices"),
    ("frustum-near-0", version_4(camera={"projection": {"kind": "frustum", "near": 0}}), "camera.projection.near",
     "near must be > 0"),
    ("ortho-flat", version_4(camera={"projection": {"kind": "ortho", "near": 1, "far": 1}}),
     "camera.projection.far", "equals near"),
    ("ortho-no-width", version_4(camera={"projection": {"kind": "ortho", "left": 2, "right": 2}}),
     "camera.projection.right", "equals left"),
    ("ortho-fov", version_4(camera={"projection": {"kind": "ortho", "fov_y_deg": 30}}),
     "camera.projection.fov_y_deg", "unknown key"),
    ("matrix-missing", version_4(camera={"projection": {"kind": "matrix"}}), "camera.projection.matrix",
     "is missing"),
    ("matrix-fifteen-numbers", version_4(camera={"projection": {"kind": "matrix", "matrix": [1] * 15}}),
     "camera.projection.matrix", "has 15 entries"),
    ("matrix-singular", version_4(camera={"projection": {"kind": "matrix", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0,
                                                                                      1, 0, 0, 0, 0, 0]}}),
     "camera.projection.matrix", "singular"),
    ("matrix-with-near", version_4(camera={"projection": {"kind": "matrix", "near": 1,
                                                          "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}),
     "camera.projection.near", "unknown key"),
    ("view-matrix-scaled", version_4(camera={"view_matrix": [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}),
     "camera.view_matrix", "not a rotation and a translation"),
    ("viewport-zero", version_4(camera={"viewport": [0, 480]}), "camera.viewport", "each 1 to 8192"),
    ("objects-in-version-3", {**json.loads(dumps(opengl_defaults())), "version": 3, "objects": []}, "objects",
     "unknown key"),
]


# What the loader refuses and no JSON Schema can say: case id → why.
LOADER_ONLY = {
    "disk-inside-out": "inner < outer relates two numbers, which a schema cannot compare",
    "ortho-flat": "near ≠ far relates two numbers",
    "ortho-no-width": "left ≠ right relates two numbers",
    "view-matrix-scaled": "orthonormal columns need products of the numbers",
    "matrix-singular": "a determinant needs products of the numbers",
}


@pytest.mark.parametrize(("case", "data", "path", "words"), REFUSED, ids=[case[0] for case in REFUSED])
def test_a_broken_version_4_file_is_refused_in_one_line_and_by_the_schema(case: str, data: dict[str, Any],
                                                                          path: str, words: str) -> None:
    text = json.dumps(data)
    with pytest.raises(PresetError) as caught:
        loads(text, "scene.json")
    message = str(caught.value)
    assert "\n" not in message and caught.value.path == path and words in message, message
    assert schema_accepts(text) is (case in LOADER_ONLY), f"the schema and the loader disagree: {message}"


def test_the_schemas_shapes_are_the_models_table() -> None:
    """presets/preset.schema.json's $defs.shape is what tools/preset_schema.py makes of model.SHAPE_CALLS (run
    `python -m tools.preset_schema` after changing the table)."""
    from tools.preset_schema import mesh_colors_rule, pattern_definition, shape_definition

    schema = json.loads(presets.schema_path().read_text(encoding="utf-8"))
    assert schema["$defs"]["shape"] == json.loads(json.dumps(shape_definition()))
    defs = schema["$defs"]
    assert defs["versions_1_to_3"]["properties"]["vertex_color"]["properties"]["pattern"] == pattern_definition(False)
    assert defs["object"]["properties"]["vertex_color"]["properties"]["pattern"] == pattern_definition(True)
    assert defs["object"]["allOf"] == [json.loads(json.dumps(mesh_colors_rule()))]


def test_every_shipped_version_4_preset_validates() -> None:
    shipped = [path for path in presets.preset_files(PRESETS) if json.loads(path.read_text())["version"] == 4]
    assert len(shipped) >= 3
    for path in shipped:
        assert schema_accepts(path.read_text(encoding="utf-8")) is True, path


def test_scene_problem_names_an_objects_field_by_its_index() -> None:
    scene = two_objects()
    scene.objects[1].material.front.shininess = 200.0
    assert scene_problem(scene) == ("objects[1].material.front.shininess", "200 is not allowed; use 0–128")
    scene.objects[1].material.front.shininess = 10.0
    scene.objects[1].shape.parameters["sides"] = 1.0
    assert scene_problem(scene) is not None and scene_problem(scene)[0] == "objects[1].shape.sides"  # type: ignore[index]


# ---- mesh files ----


def mesh_preset(folder: Path) -> Path:
    """A preset in `folder` that draws the shipped octahedron's two parts, with the file copied beside it."""
    for name in ("octahedron.obj", "octahedron.mtl"):
        shutil.copy(MESHES / name, folder / name)
    scene = opengl_defaults()
    scene.objects = [SceneObject(name=part, shape=Shape("mesh_file", path="octahedron.obj", part=part))
                     for part in ("gold", "plastic")]
    path = folder / "octahedron.json"
    presets.save(scene, path)
    return path


def test_a_mesh_file_loads_draws_and_is_refused_in_one_line_when_it_is_gone(tmp_path: Path, renderer: Any) -> None:
    from app.gpu.offscreen import render_image

    path = mesh_preset(tmp_path)
    scene = presets.load(path)
    assert scene.folder == str(tmp_path)
    pixels = render_image(renderer, scene, (160, 120)).astype(int)
    assert (np.abs(pixels - 26).max(axis=2) > 2).sum() > 1000  # both parts drawn
    (tmp_path / "octahedron.obj").unlink()
    with pytest.raises(PresetError) as caught:
        presets.load(path)
    assert caught.value.path == "objects[0].shape.path" and "octahedron.obj" in str(caught.value)
    assert "\n" not in str(caught.value)


def test_a_preset_with_a_mesh_file_is_not_saved_where_the_file_is_not(tmp_path: Path) -> None:
    scene = presets.load(mesh_preset(tmp_path))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    with pytest.raises(PresetError) as caught:
        presets.save(scene, elsewhere / "copy.json")
    assert "copy the mesh file there first" in str(caught.value)
    assert not (elsewhere / "copy.json").exists()


def test_adding_a_mesh_file_makes_one_object_per_material_with_the_mtls_material(tmp_path: Path, lab: LabState
                                                                                  ) -> None:
    for name in ("octahedron.obj", "octahedron.mtl"):
        shutil.copy(MESHES / name, tmp_path / name)
    assert actions.add_mesh_file(lab, tmp_path / "octahedron.obj")
    added = lab.scene.objects[1:]
    assert [(item.shape.path, item.shape.part) for item in added] == [("octahedron.obj", "gold"),
                                                                      ("octahedron.obj", "plastic")]
    gold = added[0].material.front
    assert gold.diffuse[:3] == [0.75164, 0.60648, 0.22648] and gold.shininess == 128.0  # Ns 1000 × 128 / 1000
    assert added[0].material.back == gold and lab.lens.selected_object == 1
    assert lab.scene.folder == str(tmp_path)
    actions.undo(lab)
    assert len(lab.scene.objects) == 1  # one undo step


# ---- the object list's actions ----


def test_add_duplicate_move_and_remove_keep_the_selection_on_the_object(lab: LabState) -> None:
    scene, lens = lab.scene, lab.lens
    assert actions.add_object(scene, lens) is None and lens.selected_object == 1
    scene.objects[1].material.front.shininess = 40.0
    assert actions.duplicate_object(scene, lens) is None and lens.selected_object == 2
    copied = scene.objects[2]
    assert copied.material.front.shininess == 40.0 and copied is not scene.objects[1]
    assert copied.transform.steps[0] == Step("translate", [2.5, 0.0, 0.0])  # beside the original
    assert actions.move_object(scene, lens, -1) and lens.selected_object == 1 and scene.objects[1] is copied
    assert not actions.move_object(scene, lens, -5)
    assert actions.remove_object(scene, lens) is None and copied not in scene.objects
    lens.selected_object = 99
    assert actions.selected_object(scene, lens) == len(scene.objects) - 1
    while len(scene.objects) > 1:
        assert actions.remove_object(scene, lens) is None
    assert "one object at least" in (actions.remove_object(scene, lens) or "")
    scene.objects = [SceneObject() for _ in range(MAX_OBJECTS)]
    assert "1 to 64" in (actions.add_object(scene, lens) or "")


def test_a_pin_selects_its_object_and_reads_that_objects_material(lab: LabState) -> None:
    from app.core import analysis
    from app.core.state import Pin

    lab.document.replace_scene(two_objects())
    lab.scene.objects[1].material.front.emission = [0.5, 0.0, 0.0, 1.0]
    actions.pin_point(lab, Pin([1.0, 0.0, 0.275], [0.0, 0.0, 1.0], "front", 1))
    assert lab.lens.selected_object == 1
    readout = analysis.pinned_readout(lab.scene, lab.pin)
    assert readout is not None and readout.color[0] > readout.color[1] + 0.1  # the torus's own red emission
    on_the_sphere = analysis.pinned_readout(lab.scene, Pin([0.0, 0.0, 1.0], [0.0, 0.0, 1.0], "front", 0))
    assert on_the_sphere is not None and on_the_sphere.color[0] == on_the_sphere.color[1]  # grey: no emission
    assert analysis.pinned_readout(lab.scene, Pin([0.0] * 3, [0.0, 0.0, 1.0], "front", 7)) is None


def test_pins_hide_when_another_objects_shape_changes(lab: LabState) -> None:
    from app.core.state import Pin

    lab.document.replace_scene(two_objects())
    actions.pin_point(lab, Pin([1.0, 0.0, 0.275], [0.0, 0.0, 1.0], "front", 1))
    assert lab.pins
    lab.scene.objects[1].shape.parameters["rings"] = 30.0
    assert not lab.pins


def test_only_the_camera_and_the_apps_shapes_are_view_changes(lab: LabState, tmp_path: Path) -> None:
    path = tmp_path / "two.json"
    presets.save(two_objects(), path)
    actions.open_preset(lab, path)
    lab.scene.shape.kind = "teapot"  # the toolbar's shape: a view, as before
    assert lab.document.only_view_changed
    lab.scene.objects[1].shape.parameters["sides"] = 20.0  # a program's call: the scene's own
    assert not lab.document.only_view_changed


def test_a_scene_of_more_than_four_million_vertices_is_refused_in_one_line(tmp_path: Path) -> None:
    scene = opengl_defaults()
    scene.objects = [SceneObject(shape=shape_call("gluCylinder", slices=239, stacks=1000)) for _ in range(9)]
    path = tmp_path / "big.json"  # 9 × 480,000 vertices
    with pytest.raises(PresetError) as caught:
        presets.save(scene, path)
    assert caught.value.path == "objects" and "at most 4,000,000" in str(caught.value)
    assert not path.exists()
    scene.objects = scene.objects[:8]  # 3,840,000
    presets.save(scene, path)
    assert presets.load(path) == scene


@pytest.mark.parametrize("path", sorted((PRESETS / "lessons").glob("*.json")), ids=lambda p: p.stem)
def test_every_lesson_still_draws_its_picture(path: Path, renderer: Any) -> None:
    """The pictures in presets/pictures were drawn before scenes had several objects (lessons 1–19, preset versions
    1–3) or with them (20–22): `render --size 400x300` draws each again, within 2/255 on 99.5% of its pixels (the
    pictures' margin for another Mesa's rounding)."""
    from PIL import Image

    from app.gpu.offscreen import render_image

    with Image.open(PRESETS / "pictures" / f"{path.stem}.png") as image:
        picture = np.asarray(image.convert("RGB")).astype(int)
    drawn = render_image(renderer, presets.load(path), (picture.shape[1], picture.shape[0])).astype(int)
    assert (np.abs(drawn - picture).max(axis=2) <= 2).mean() >= 0.995
