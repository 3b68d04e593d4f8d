"""Mesh files: OBJ geometry exactly as written, MTL materials as glm.c maps them, refusals in one line, the cache."""

from __future__ import annotations

import os
import pickle
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from app.core import mesh_files
from app.core.files import one_line
from app.core.mesh_files import MeshFile, MeshFileError, read_mesh_file
from app.core.model import Material

REPO = Path(__file__).resolve().parent.parent
PRESETS_DIR = REPO / "presets"
TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


@pytest.fixture(autouse=True)
def _empty_cache() -> None:
    mesh_files._CACHE.clear()


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def read(folder: Path, obj: str, mtl: str | None = None, name: str = "mesh.obj") -> MeshFile:
    write(folder, name, obj)
    if mtl is not None:
        write(folder, str(Path(name).with_suffix(".mtl")), mtl)
    return read_mesh_file(name, folder)


def refusal(folder: Path, path: str = "mesh.obj") -> str:
    with pytest.raises(MeshFileError) as caught:
        read_mesh_file(path, folder)
    message = str(caught.value)
    assert "\n" not in message and message.startswith(f"{one_line(caught.value.source)}: ")
    return message


def material_of(tmp_path: Path, mtl_lines: str) -> Material:
    mesh = read(tmp_path, f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n", f"newmtl m\n{mtl_lines}")
    assert mesh.warnings == ()
    return mesh.parts[0].material


# ---- the shipped example ----


def test_the_shipped_octahedron_has_its_two_materials_and_both_kinds_of_normal() -> None:
    mesh = read_mesh_file("meshes/octahedron.obj", PRESETS_DIR)
    assert mesh.warnings == ()
    gold, plastic = mesh.parts
    assert (gold.name, plastic.name) == ("gold", "plastic")
    assert gold.material.shininess == 128.0  # Ns 1000
    assert plastic.material.shininess == 100 / 1000 * 128  # Ns 100: 12.8
    assert gold.material.diffuse == [0.75164, 0.60648, 0.22648, 1.0]
    assert len(gold.mesh.indices) == len(plastic.mesh.indices) == 4
    assert np.array_equal(gold.mesh.normals, gold.mesh.positions)  # its vn are the positions: smooth
    for part in mesh.parts:  # every face is counter-clockwise seen from outside
        a, b, c = (part.mesh.positions[part.mesh.indices[:, k]] for k in range(3))
        assert (np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) > 0).all()
    flat = plastic.mesh.normals[plastic.mesh.indices]
    assert np.allclose(np.abs(flat), 1 / np.sqrt(3)) and (flat == flat[:, :1]).all()  # one facet normal a face


def test_the_wheel_would_carry_the_mesh_files() -> None:
    """pyproject force-includes the whole presets folder, so presets/meshes/*.obj and *.mtl go into the wheel."""
    tomllib = pytest.importorskip("tomllib", reason="tomllib is in Python ≥ 3.11")
    config = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    assert config["tool"]["hatch"]["build"]["targets"]["wheel"]["force-include"]["presets"] == "app/_data/presets"
    assert {path.name for path in (PRESETS_DIR / "meshes").iterdir()} >= {"octahedron.obj", "octahedron.mtl"}


# ---- geometry: as written ----


def test_positions_normals_and_triangles_are_exactly_the_files(tmp_path: Path) -> None:
    mesh = read(tmp_path, "v 0.1 0.2 0.3\nv 1e-3 -2.5 4\nv 7 8 9\nv 5 5 5\nvn 0 0 2\nvn 0.6 0.8 0\n"
                          "f 1//1 2//2 3//1\nf 3//1 2//2 4//2\n")
    part = mesh.parts[0]
    assert part.name == "" and mesh.warnings == ()
    assert part.mesh.positions.dtype == np.float32 and part.mesh.normals.dtype == np.float32
    assert part.mesh.indices.dtype == np.uint32
    expected = np.array([[0.1, 0.2, 0.3], [1e-3, -2.5, 4], [7, 8, 9], [5, 5, 5]], dtype=np.float32)
    assert np.array_equal(part.mesh.positions, expected)
    assert np.array_equal(part.mesh.normals, np.array([[0, 0, 2], [0.6, 0.8, 0], [0, 0, 2], [0.6, 0.8, 0]],
                                                      dtype=np.float32))  # (0, 0, 2) stays unnormalised
    assert part.mesh.indices.tolist() == [[0, 1, 2], [2, 1, 3]]


def test_a_vertex_with_two_normals_is_two_vertices_in_the_files_order(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"{TRIANGLE}vn 0 0 1\nvn 0 0 -1\nf 1//1 2//1 3//1\nf 1//2 3//2 2//2\n")
    part = mesh.parts[0].mesh
    assert part.positions.tolist() == [[0, 0, 0], [0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 0]]
    assert part.normals[:, 2].tolist() == [1, -1, 1, -1, 1, -1]
    assert part.indices.tolist() == [[0, 2, 4], [1, 5, 3]]


def test_relative_indices_count_back_from_the_face(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"{TRIANGLE}f -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n")
    part = mesh.parts[0].mesh
    assert part.positions[part.indices].tolist() == [[[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                                                     [[0, 0, 0], [1, 0, 0], [5, 5, 5]]]


def test_a_quad_and_a_pentagon_are_fanned_from_their_first_vertex(tmp_path: Path) -> None:
    vertices = "".join(f"v {x} {y} 0\n" for x, y in ((0, 0), (1, 0), (1, 1), (0, 1), (-1, 2), (-1, 1)))
    mesh = read(tmp_path, f"{vertices}vn 0 0 1\nf 1//1 2//1 3//1 4//1\nf 2//1 3//1 5//1 4//1 6//1\n")
    part = mesh.parts[0].mesh
    assert part.indices.tolist() == [[0, 1, 2], [0, 2, 3], [1, 2, 4], [1, 4, 3], [1, 3, 5]]
    flat = read(tmp_path, f"{vertices}f 1 2 3 4\n", name="flat.obj").parts[0].mesh  # one facet normal: no split
    assert flat.indices.tolist() == [[0, 1, 2], [0, 2, 3]]


def test_a_face_without_normals_gets_its_facet_normal_from_its_first_three_vertices(tmp_path: Path) -> None:
    # A bent quad: its first three vertices span the z = 0 plane, the fourth is lifted.
    mesh = read(tmp_path, "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 1\nf 1 2 3 4\nf 3 2 1\n")
    part = mesh.parts[0].mesh
    face_normals = part.normals[part.indices]
    assert face_normals[:2].tolist() == [[[0, 0, 1]] * 3] * 2  # unit length, the same on every corner
    assert face_normals[2].tolist() == [[0, 0, -1]] * 3  # clockwise: the other side
    assert len(part.positions) == 7  # the facet normals are per face: the shared corners are split


def test_a_face_whose_first_three_vertices_are_in_a_line_gets_a_zero_normal(tmp_path: Path) -> None:
    mesh = read(tmp_path, "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3 4\n")
    assert mesh.parts[0].mesh.normals.tolist() == [[0, 0, 0]] * 4


def test_the_arrays_are_read_only(tmp_path: Path) -> None:
    part = read(tmp_path, f"{TRIANGLE}f 1 2 3\n").parts[0].mesh
    for array in (part.positions, part.normals, part.indices):
        with pytest.raises(ValueError):
            array[0, 0] = 9


# ---- parts and materials ----


def test_faces_are_grouped_by_usemtl_in_the_order_of_first_use(tmp_path: Path) -> None:
    obj = (f"mtllib mesh.mtl\n{TRIANGLE}f 1 2 3\nusemtl red\nf 1 2 3\ng group\nusemtl blue\nf 3 2 1\n"
           "o object\nusemtl red\nf 2 3 1\n")
    mesh = read(tmp_path, obj, "newmtl blue\nKd 0 0 1\nnewmtl red\nKd 1 0 0\n")
    assert [part.name for part in mesh.parts] == ["", "red", "blue"]
    before, red, blue = mesh.parts
    assert before.material == Material()  # faces before any usemtl: GL's default material
    corners = red.mesh.positions[red.mesh.indices].tolist()  # both red faces, in file order
    assert corners == [[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[1, 0, 0], [0, 1, 0], [0, 0, 0]]]
    assert red.material.diffuse == [1, 0, 0, 1] and blue.material.diffuse == [0, 0, 1, 1]


@pytest.mark.parametrize(("ns", "shininess"), [(1000, 128.0), (500, 64.0), (2000, 128.0), (100, 12.8), (0, 0.0),
                                               (-5, 0.0)])
def test_ns_maps_as_glm_does_into_gls_range(tmp_path: Path, ns: float, shininess: float) -> None:
    assert material_of(tmp_path, f"Ns {ns}\n").shininess == pytest.approx(shininess, abs=1e-12)


def test_ka_kd_ks_ke_and_d_map_to_the_gl_material(tmp_path: Path) -> None:
    material = material_of(tmp_path, "Ka 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nKe 0.05 0 -0.5\nd 0.25\n"
                                     "illum 2\nNi 1.5\nmap_Kd texture.png\n")
    assert material.ambient == [0.1, 0.2, 0.3, 1.0]
    assert material.diffuse == [0.4, 0.5, 0.6, 0.25]  # d is the lit alpha, the diffuse's
    assert material.specular == [0.7, 0.8, 0.9, 1.0]
    assert material.emission == [0.05, 0.0, -0.5, 1.0]


def test_tr_is_one_minus_the_alpha_and_d_wins_over_it(tmp_path: Path) -> None:
    assert material_of(tmp_path, "Tr 0.25\n").diffuse[3] == 0.75
    mesh_files._CACHE.clear()
    assert material_of(tmp_path, "Tr 0.25\nd 0.5\n").diffuse[3] == 0.5


def test_a_colour_of_one_number_is_grey(tmp_path: Path) -> None:
    assert material_of(tmp_path, "Kd 0.5\n").diffuse == [0.5, 0.5, 0.5, 1.0]


def test_a_key_the_mtl_does_not_write_keeps_glms_default(tmp_path: Path) -> None:
    material = material_of(tmp_path, "")
    assert material == Material(emission=[0, 0, 0, 1], ambient=[0.2, 0.2, 0.2, 1], diffuse=[0.8, 0.8, 0.8, 1],
                                specular=[0, 0, 0, 1], shininess=mesh_files.GLM_DEFAULT_SHININESS)
    assert mesh_files.GLM_DEFAULT_SHININESS == 65.0  # glm.c's glmReadMTL, before any Ns line


def test_a_missing_mtl_gives_gls_default_material_and_a_warning(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"mtllib gone.mtl\n{TRIANGLE}usemtl red\nf 1 2 3\nusemtl blue\nf 3 2 1\n")
    assert [(part.name, part.material) for part in mesh.parts] == [("red", Material()), ("blue", Material())]
    (warning,) = mesh.warnings
    assert warning.startswith("gone.mtl: no such file") and "copy the MTL file next to the OBJ" in warning
    assert "\n" not in warning


def test_a_material_the_mtl_lacks_gets_gls_default_material_and_a_warning(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"mtllib mesh.mtl\n{TRIANGLE}usemtl red\nf 1 2 3\nusemtl other\nf 3 2 1\n",
                "newmtl red\nKd 1 0 0\n")
    assert mesh.parts[1].material == Material()
    assert mesh.warnings == ("mesh.obj: material other is in no MTL file its mtllib names, so its faces get GL's "
                             "default material; add newmtl other to its MTL file",)


def test_usemtl_without_mtllib_keeps_the_parts_and_warns(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"{TRIANGLE}usemtl red\nf 1 2 3\nusemtl blue\nf 3 2 1\n")
    assert [part.name for part in mesh.parts] == ["red", "blue"]
    (warning,) = mesh.warnings
    assert "add a line mtllib NAME.mtl" in warning


def test_an_mtllib_after_the_first_usemtl_still_names_the_materials(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"{TRIANGLE}usemtl red\nf 1 2 3\nmtllib mesh.mtl\n", "newmtl red\nKd 1 0 0\n")
    assert mesh.parts[0].material.diffuse == [1, 0, 0, 1] and mesh.warnings == ()


def test_an_mtl_in_a_subfolder_is_found_from_the_objs_folder(tmp_path: Path) -> None:
    write(tmp_path, "meshes/materials/m.mtl", "newmtl red\nKd 1 0 0\n")
    write(tmp_path, "meshes/thing.obj", f"mtllib materials/m.mtl\n{TRIANGLE}usemtl red\nf 1 2 3\n")
    assert read_mesh_file("meshes/thing.obj", tmp_path).parts[0].material.diffuse == [1, 0, 0, 1]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="named pipes are POSIX")
def test_no_texture_or_other_file_is_opened(tmp_path: Path) -> None:
    """A texture that is a named pipe would block whoever opened it: the read ends, so nothing opened it."""
    os.mkfifo(tmp_path / "texture.png")
    mesh = read(tmp_path, f"mtllib mesh.mtl\n{TRIANGLE}usemtl red\nf 1 2 3\n",
                "newmtl red\nmap_Kd texture.png\nmap_Ks texture.png\nbump texture.png\nKd 1 0 0\n")
    assert mesh.parts[0].material.diffuse == [1, 0, 0, 1]


# ---- refusals, each one line that says what to do ----


def test_a_path_outside_the_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "preset"
    folder.mkdir()
    write(tmp_path, "outside.obj", f"{TRIANGLE}f 1 2 3\n")
    (folder / "link.obj").symlink_to(tmp_path / "outside.obj")
    rule = "a mesh file's path must stay inside the preset's folder; copy the file next to the preset"
    for path in ("../outside.obj", str(tmp_path / "outside.obj"), "sub/../../outside.obj", "link.obj", "C:/x.obj"):
        assert refusal(folder, path) == f"{path}: {rule}"


def test_a_path_with_dotdot_that_stays_inside_is_read(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f 1 2 3\n")
    (tmp_path / "sub").mkdir()
    assert len(read_mesh_file("sub/../mesh.obj", tmp_path).parts) == 1


def test_an_mtl_outside_the_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "preset"
    write(tmp_path, "outside.mtl", "newmtl red\n")
    write(folder, "placeholder", "")
    (folder / "link.mtl").symlink_to(tmp_path / "outside.mtl")
    for name in ("../outside.mtl", str(tmp_path / "outside.mtl"), "link.mtl"):
        write(folder, "mesh.obj", f"mtllib {name}\n{TRIANGLE}usemtl red\nf 1 2 3\n")
        mesh_files._CACHE.clear()
        message = refusal(folder)
        assert "must stay inside the preset's folder; copy the file next to the preset" in message


def test_a_backslash_or_an_empty_path_is_refused(tmp_path: Path) -> None:
    assert "write / between folder names" in refusal(tmp_path, "meshes\\cube.obj")
    assert "name the mesh file" in refusal(tmp_path, "")


def test_a_missing_file_is_refused(tmp_path: Path) -> None:
    assert refusal(tmp_path, "nope.obj") == ("nope.obj: no such file; check its name (the path is relative to the "
                                             "preset's folder)")


def test_a_folder_or_a_named_pipe_is_refused(tmp_path: Path) -> None:
    (tmp_path / "folder.obj").mkdir()
    assert refusal(tmp_path, "folder.obj") == "folder.obj: is a folder, not a mesh file; name a .obj file"
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "pipe.obj")
        assert "is a named pipe (FIFO), not a mesh file" in refusal(tmp_path, "pipe.obj")


def test_a_file_larger_than_the_limit_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(mesh_files, "MAX_MESH_FILE_BYTES", 2 * 1024 * 1024)
    write(tmp_path, "mesh.obj", TRIANGLE * 200_000)
    assert refusal(tmp_path) == ("mesh.obj: is larger than 2 MiB, more than a mesh file may be; use a smaller "
                                 "mesh (fewer triangles)")


def test_more_vertices_or_triangles_than_the_limits_are_refused(tmp_path: Path,
                                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}v 1 1 0\nf 1 2 3 4\n")
    monkeypatch.setattr(mesh_files, "MAX_MESH_VERTICES", 3)
    assert refusal(tmp_path) == "mesh.obj: has 4 vertices (v lines), more than 3; use a smaller mesh"
    monkeypatch.setattr(mesh_files, "MAX_MESH_VERTICES", 10)
    monkeypatch.setattr(mesh_files, "MAX_MESH_TRIANGLES", 1)
    assert refusal(tmp_path) == "mesh.obj: has 2 triangles, more than 1; use a smaller mesh"


def test_more_vertices_than_the_limit_after_splitting_by_normal_is_refused(tmp_path: Path,
                                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f 1 2 3\nf 3 2 1\n")  # two facet normals: six vertices
    monkeypatch.setattr(mesh_files, "MAX_MESH_VERTICES", 5)
    assert "needs more than 5 vertices (one per v and vn pair a face uses); use a smaller mesh" in refusal(tmp_path)


def test_text_that_is_not_utf8_or_holds_nul_is_refused(tmp_path: Path) -> None:
    (tmp_path / "mesh.obj").write_bytes(b"v 0 0 0\n# caf\xe9\n")
    assert refusal(tmp_path) == "mesh.obj: is not valid UTF-8 (byte 0xe9 on line 2); save it as UTF-8 text"
    (tmp_path / "mesh.obj").write_bytes(b"v 0 0 0\nv 1\x00 0 0\n")
    assert refusal(tmp_path) == ("mesh.obj: holds a NUL character on line 2, so it is not a mesh text file; export "
                                 "it as text")


@pytest.mark.parametrize(("line", "what"), [
    ("v nan 0 0", "a vertex"), ("v inf 0 0", "a vertex"), ("v 1,5 2,0 0", "a vertex"), ("v 1 2", "a vertex"),
    ("v 0x10 0 0", "a vertex"), ("vn 0 0 abc", "a normal"), ("f 1 2", "a face"), ("f 1 0 2", "a face"),
    ("f 1.5 2 3", "a face"), ("f 1 2 3 # note", "a face"), ("f 1/ 2 3", "a face"),
])
def test_a_line_the_library_would_misread_is_refused(tmp_path: Path, line: str, what: str) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f 1 2 3\n{line}\n")
    message = refusal(tmp_path)
    assert message.startswith(f"mesh.obj: line 5: {line!r} cannot be read as {what}; write ")


def test_a_coordinate_beyond_float32_is_refused(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n")
    assert refusal(tmp_path) == "mesh.obj: line 3: a v value is beyond float's range (±3.4e38); write a finite number"


def test_an_index_out_of_range_is_refused(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f 1 2 3\nf 1 2 4\n")
    assert refusal(tmp_path) == ("mesh.obj: line 5: a vertex index is out of range (the file has 3 v lines); use "
                                 "numbers 1 to 3, or -1 for the last one before the face")
    write(tmp_path, "mesh.obj", f"{TRIANGLE}vn 0 0 1\nf 1//1 2//1 3//2\n")
    assert refusal(tmp_path) == ("mesh.obj: line 5: a normal index is out of range (the file has 1 vn lines); use "
                                 "numbers 1 to 1")
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f -4 -2 -1\n")
    message = refusal(tmp_path)
    assert "Line 4" in message and "fix that line" in message


def test_a_face_with_normals_on_some_vertices_only_is_refused(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}vn 0 0 1\nf 1 2 3\nf 1//1 2 3//1\n")
    assert refusal(tmp_path) == ("mesh.obj: line 6: some vertices of the face have a normal and some not; give each "
                                 "vertex of a face a normal (v//vn), or none")


def test_a_file_without_faces_is_refused(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", f"{TRIANGLE}l 1 2\n")
    assert refusal(tmp_path) == "mesh.obj: has no faces (f lines); a mesh file needs at least one triangle"
    write(tmp_path, "mesh.obj", '{"format": "lighting-lab-preset"}\n')
    assert "has no faces" in refusal(tmp_path)


@pytest.mark.parametrize(("lines", "expected"), [
    ("newmtl m\nKd a b c\n", "mesh.mtl: line 2: 'Kd a b c' is not numbers this reader takes; write Kd r g b"),
    ("newmtl m\nKd 1 0\n", "mesh.mtl: line 2: 'Kd 1 0' is not numbers this reader takes; write Kd r g b"),
    ("newmtl m\nNs nan\n", "mesh.mtl: line 2: 'Ns nan' is not numbers this reader takes; write Ns and one number"),
    ("newmtl m\nKs 1e39 0 0\n", "mesh.mtl: line 2: a Ks value is beyond float's range"),
    ("Kd 1 0 0\nnewmtl m\n", "mesh.mtl: line 1: Kd comes before any newmtl; start each material with newmtl NAME"),
    ("newmtl\n", "mesh.mtl: line 1: newmtl has no name; write newmtl NAME"),
])
def test_an_mtl_line_that_is_not_numbers_is_refused(tmp_path: Path, lines: str, expected: str) -> None:
    write(tmp_path, "mesh.obj", f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n")
    write(tmp_path, "mesh.mtl", lines)
    assert refusal(tmp_path).startswith(expected)


def test_a_material_defined_twice_keeps_the_first_and_warns(tmp_path: Path) -> None:
    mesh = read(tmp_path, f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n", "newmtl m\nKd 1 0 0\nnewmtl m\nKd 0 1 0\n")
    assert mesh.parts[0].material.diffuse == [1, 0, 0, 1]
    assert mesh.warnings == ("mesh.mtl: line 3: material m is defined again; the first definition is used, so "
                             "rename or remove this one",)


def test_without_tinyobjloader_the_message_says_how_to_install_it(tmp_path: Path,
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "tinyobjloader", None)  # import tinyobjloader now raises ImportError
    write(tmp_path, "mesh.obj", f"{TRIANGLE}f 1 2 3\n")
    assert "reading mesh files needs tinyobjloader; pip install 'tinyobjloader>=2.0.0rc13,<3'" in refusal(tmp_path)


def test_the_error_pickles(tmp_path: Path) -> None:
    error = MeshFileError("a.obj", "no such file; check its name")
    again = pickle.loads(pickle.dumps(error))
    assert (again.source, again.rule, str(again)) == ("a.obj", "no such file; check its name", str(error))


def test_a_line_break_in_a_name_stays_one_line(tmp_path: Path) -> None:
    assert "\n" not in refusal(tmp_path, "new\nline.obj")


# ---- the cache ----


def test_an_unchanged_file_gives_the_same_object_and_a_changed_one_is_read_again(tmp_path: Path) -> None:
    obj = write(tmp_path, "mesh.obj", f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n")
    mtl = write(tmp_path, "mesh.mtl", "newmtl m\nKd 1 0 0\n")
    first = read_mesh_file("mesh.obj", tmp_path)
    assert read_mesh_file("mesh.obj", tmp_path) is first
    assert read_mesh_file(Path("mesh.obj"), str(tmp_path)) is first

    obj.write_text(f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 3 2 1\n", encoding="utf-8")
    os.utime(obj, ns=(time.time_ns(), time.time_ns() + 10**9))
    second = read_mesh_file("mesh.obj", tmp_path)
    assert second is not first and second.parts[0].mesh.indices.tolist() == [[2, 1, 0]]

    mtl.write_text("newmtl m\nKd 0 1 0\n", encoding="utf-8")
    os.utime(mtl, ns=(time.time_ns(), time.time_ns() + 2 * 10**9))
    third = read_mesh_file("mesh.obj", tmp_path)
    assert third is not second and third.parts[0].material.diffuse == [0, 1, 0, 1]


def test_an_mtl_that_appears_later_is_read(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", f"mtllib mesh.mtl\n{TRIANGLE}usemtl m\nf 1 2 3\n")
    assert read_mesh_file("mesh.obj", tmp_path).warnings
    write(tmp_path, "mesh.mtl", "newmtl m\nKd 1 0 0\n")
    mesh = read_mesh_file("mesh.obj", tmp_path)
    assert mesh.warnings == () and mesh.parts[0].material.diffuse == [1, 0, 0, 1]


def test_a_link_moved_out_of_the_folder_is_refused_even_when_cached(tmp_path: Path) -> None:
    folder = tmp_path / "preset"
    write(folder, "real.obj", f"{TRIANGLE}f 1 2 3\n")
    write(tmp_path, "outside.obj", f"{TRIANGLE}f 1 2 3\n")
    (folder / "link.obj").symlink_to(folder / "real.obj")
    read_mesh_file("link.obj", folder)
    (folder / "link.obj").unlink()
    (folder / "link.obj").symlink_to(tmp_path / "outside.obj")
    assert "must stay inside the preset's folder" in refusal(folder, "link.obj")


# ---- size ----


def test_a_ten_thousand_triangle_file_reads_without_hanging(tmp_path: Path) -> None:
    """A hang guard only: the 60 s are far above what it takes; no speed is asserted."""
    n = 72  # a 72 × 72 grid of vertices: 71 × 71 quads, 10,082 triangles
    vertices = "".join(f"v {i * 0.1:.1f} {j * 0.1:.1f} 0\nvn 0 0 1\n" for i in range(n) for j in range(n))
    faces = "".join(f"f {a}//{a} {a + n}//{a + n} {a + n + 1}//{a + n + 1} {a + 1}//{a + 1}\n"
                    for a in (i * n + j + 1 for i in range(n - 1) for j in range(n - 1)))
    start = time.monotonic()
    mesh = read(tmp_path, vertices + faces)
    assert time.monotonic() - start < 60
    assert mesh.parts[0].mesh.indices.shape == (2 * (n - 1) ** 2, 3)
    assert len(mesh.parts[0].mesh.positions) == n * n


# ---- vertex colours (v x y z r g b) ----


def test_vertex_colours_are_read_per_vertex_with_alpha_1(tmp_path: Path) -> None:
    mesh = read(tmp_path, "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0.25 -0.5 2\nv 1 1 0 0 0 1\n"
                          "vn 0 0 1\nf 1//1 2//1 3//1\nf 2//1 4//1 3//1\n").parts[0].mesh
    assert mesh.colors is not None and mesh.colors.dtype == np.float32 and mesh.colors.shape == (4, 4)
    # Any real, as glColor takes it: negative and > 1 are kept; only the lit result is clamped.
    assert mesh.colors.tolist() == [[1, 0, 0, 1], [0, 1, 0, 1], [0.25, -0.5, 2, 1], [0, 0, 1, 1]]
    with pytest.raises(ValueError):
        mesh.colors[0, 0] = 9


def test_a_file_without_vertex_colours_has_none(tmp_path: Path) -> None:
    assert read(tmp_path, f"{TRIANGLE}f 1 2 3\n").parts[0].mesh.colors is None
    shipped = read_mesh_file("meshes/octahedron.obj", PRESETS_DIR)
    assert all(part.mesh.colors is None for part in shipped.parts)


def test_in_a_file_with_colours_a_v_line_without_one_is_white_and_w_is_no_colour(tmp_path: Path) -> None:
    """tinyobjloader reads `v x y z` as white, and the w of `v x y z w` as red (g = b = 1): a w is not a
    colour, so that vertex is white too."""
    mesh = read(tmp_path, "v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0.5\nf 1 2 3\n").parts[0].mesh
    assert mesh.colors is not None
    assert mesh.colors.tolist() == [[1, 0, 0, 1], [1, 1, 1, 1], [1, 1, 1, 1]]


def test_each_part_and_each_split_vertex_keeps_its_v_lines_colour(tmp_path: Path) -> None:
    obj = ("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
           "usemtl a\nf 1//1 2//1 3//1\nusemtl b\nf 2//2 4//2 3//2\nf 3//1 2//1 4//1\n")
    first, second = read(tmp_path, obj).parts
    assert first.mesh.colors is not None and second.mesh.colors is not None
    assert first.mesh.colors.tolist() == [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]]
    by_position = {tuple(p): tuple(c) for p, c in zip(second.mesh.positions.tolist(), second.mesh.colors.tolist(),
                                                      strict=True)}
    assert by_position == {(1, 0, 0): (0, 1, 0, 1), (1, 1, 0): (1, 1, 0, 1), (0, 1, 0): (0, 0, 1, 1)}
    assert len(second.mesh.positions) == 6  # two normals at each of 3 vertices: split, the colour on both


def test_a_colour_beyond_float32_or_not_a_number_is_refused(tmp_path: Path) -> None:
    write(tmp_path, "mesh.obj", "v 0 0 0 1 0 1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert "line 1: a v value is beyond float's range" in refusal(tmp_path)
    write(tmp_path, "mesh.obj", "v 0 0 0 1 0 x\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert "line 1: 'v 0 0 0 1 0 x' cannot be read as a vertex" in refusal(tmp_path)
    write(tmp_path, "mesh.obj", "v 0 0 0 1 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")  # five numbers: neither w nor rgb
    assert "cannot be read as a vertex; write v x y z (or x y z w, or x y z r g b)" in refusal(tmp_path)
