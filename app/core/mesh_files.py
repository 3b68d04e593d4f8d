"""Mesh files: a Wavefront OBJ and its MTL materials, read into one mesh and one glMaterial state per material,
as the GL programs we import (Nate Robins' glm.c) read them. tinyobjloader parses the OBJ; ARCHITECTURE.md's
"Mesh files" (docs-mesh-files.md until merged) says why, and what this module checks and reads itself.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it).
"""

from __future__ import annotations

import os
import posixpath
import re
import threading
from collections import OrderedDict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import PurePath, PureWindowsPath

import numpy as np

from app.core.files import FileTooLarge, NotARegularFile, is_symlink_loop, one_line, read_regular_file
from app.core.geometry import Mesh
from app.core.model import SHININESS_RANGE, Material

MAX_MESH_FILE_BYTES = 64 * 1024 * 1024  # an OBJ file; a larger one is refused before it is read
MAX_MTL_FILE_BYTES = 1024 * 1024  # an MTL file holds a few lines per material
MAX_MESH_VERTICES = 1_000_000  # v lines in the file, and vertices of all parts together
MAX_MESH_TRIANGLES = 2_000_000  # after fan triangulation, all parts together
# glm.c's glmReadMTL: "wavefront shininess is from [0, 1000], so scale for OpenGL": Ns / 1000 * 128.
NS_FULL_SCALE = 1000.0
# What glm.c's glmReadMTL gives a material before reading its lines, so what a `newmtl` without that key gets.
# glm sets no emission (GL's default stays) and no alpha (1).
GLM_DEFAULT_AMBIENT = (0.2, 0.2, 0.2)
GLM_DEFAULT_DIFFUSE = (0.8, 0.8, 0.8)
GLM_DEFAULT_SPECULAR = (0.0, 0.0, 0.0)
GLM_DEFAULT_SHININESS = 65.0  # already in GL's [0, 128]: glm does not scale its default
GL_DEFAULT_EMISSION = (0.0, 0.0, 0.0)

_OUTSIDE = "a mesh file's path must stay inside the preset's folder; copy the file next to the preset"
_MTL_OUTSIDE = ("an MTL file's path (mtllib) must stay inside the preset's folder; copy the file next to the "
                "preset and name it without ..")
_MIB = 1024 * 1024
_CACHE_SIZE = 8  # meshes kept; a preset uses a few, and each holds up to ~50 MB of arrays
_SYNTHETIC_MTLLIB = "mtllib lighting-lab-materials\n"  # line 1 of the text tinyobjloader gets: see _parse


class MeshFileError(ValueError):
    """A mesh file (or its MTL) that is not read. str(error) is one line: `source: rule`.

    source: the file's path as the preset (or the OBJ's mtllib) names it; rule: what is wrong and what to do.
    """

    def __init__(self, source: str, rule: str) -> None:
        self.source = source
        self.rule = rule
        super().__init__(one_line(f"{source}: {rule}"))

    def __reduce__(self) -> tuple[type[MeshFileError], tuple[str, str]]:
        return (MeshFileError, (self.source, self.rule))


@dataclass(frozen=True, eq=False)
class MeshPart:
    """The faces of one material, in file order.

    name: the material's name as `usemtl` gives it (its first word); "" for faces before any usemtl.
    mesh: positions (N, 3) float32 and normals (N, 3) float32, object space, exactly the file's v and vn values
          (normals NOT normalised: GL normalises only under GL_NORMALIZE, and so does the lab); indices (M, 3)
          uint32, each polygon fanned from its first vertex (v0 v1 v2, v0 v2 v3, …) in the file's order and
          winding (counter-clockwise is the front by OBJ's convention). A face without vn gets its facet normal,
          unit length, from its first three vertices (glm's glmFacetNormals), (0, 0, 0) if they are in a line.
          Vertices are the (v, vn) pairs the faces use, in the order of the file's v lines, then vn lines, then
          (for facet normals) faces; a v line no face of the part uses is not in it. colors (N, 4) float32: each
          vertex's `v x y z r g b` colour, alpha 1, where the file gives any v line a colour (a v line without
          one is white); None where it gives none. Arrays are read-only.
    material: the glMaterial state (both faces), from the MTL; see read_mesh_file. Shared by the cache: copy it
          (copy.deepcopy) before changing it.
    """

    name: str
    mesh: Mesh
    material: Material


@dataclass(frozen=True, eq=False)
class MeshFile:
    """A mesh file read: one part per material, in the order the file first uses each; warnings (one line each,
    `source: rule`) for what was read but not as written, such as an MTL file that is missing."""

    parts: tuple[MeshPart, ...]
    warnings: tuple[str, ...] = ()


def read_mesh_file(path: str | os.PathLike[str], folder: str | os.PathLike[str]) -> MeshFile:
    """Read the OBJ file at `path` (as a preset writes it: relative to `folder`, the preset's folder, with /
    between folder names) and the MTL files its `mtllib` lines name (relative to the OBJ's folder).

    Faces are grouped by `usemtl`; faces before any usemtl, or with a material no MTL defines, get GL's default
    material (model.Material(): ambient 0.2, diffuse 0.8, specular 0, emission 0, shininess 0), the latter with
    a warning. A material the MTL defines maps as glm.c maps it (cook/nate_robins_opengl_examples, glm.c,
    glmReadMTL and glmDraw): ambient = Ka, diffuse = Kd, specular = Ks, shininess = Ns / 1000 * 128 clamped to
    GL's [0, 128]; a key it does not write keeps glm's default (Ka 0.2, Kd 0.8, Ks 0, shininess 65), since
    those are what a glm program draws it with. glm reads neither Ke nor d; here emission = Ke (default 0, GL's)
    and the diffuse alpha, GL's lit alpha, = d, else 1 − Tr, else 1; the other alphas are 1. A colour of one
    number is grey (MTL's rule; glm would read only red). Vertex colours (`v x y z r g b`) are read into each
    part's Mesh.colors where any v line has one (MeshPart). Nothing else is read: no textures, no other files.

    An MTL file that is missing gives a warning, not an error. Everything else raises MeshFileError (one line):
    a path outside the folder (absolute, .. past it, or a symbolic link out of it), for the OBJ or an MTL; a
    missing OBJ; what is not a regular file; an OBJ over MAX_MESH_FILE_BYTES or an MTL over MAX_MTL_FILE_BYTES;
    more than MAX_MESH_VERTICES vertices or MAX_MESH_TRIANGLES triangles; text that is not UTF-8; a v, vn or f
    line, or an MTL line of the keys above, that is not numbers as OBJ/MTL write them (tinyobjloader would read
    such a word as 0); a coordinate or colour that is not finite in float32; a face index out of range; a face
    with normals on some of its vertices only; a file with no faces.

    Results are cached by the files' resolved paths, mtime_ns and sizes (the OBJ's and each MTL's): an
    unchanged file gives the same MeshFile again without reading it.
    """
    source = path.as_posix() if isinstance(path, PurePath) else os.fspath(path)
    root = os.path.realpath(folder)
    target = _inside(root, os.fspath(folder), source, source, _OUTSIDE)
    key = (target, root)
    with _CACHE_LOCK:
        cached = _CACHE.get(key)
        if cached is not None and all(os.path.realpath(named) == resolved and _stamp(resolved) == stamp
                                      for named, resolved, stamp in cached.stamps):
            _CACHE.move_to_end(key)
            return cached.mesh_file
    named = os.path.join(os.fspath(folder), source)
    stamps: list[_Stamp] = [(named, target, _stamp(target))]
    mesh_file = _read(source, target, root, os.path.dirname(named), stamps)
    with _CACHE_LOCK:
        _CACHE[key] = _Cached(tuple(stamps), mesh_file)
        _CACHE.move_to_end(key)
        while len(_CACHE) > _CACHE_SIZE:
            _CACHE.popitem(last=False)
    return mesh_file


def material_files(path: str, folder: str | os.PathLike[str]) -> list[str]:
    """The MTL files the OBJ at `path` names (its mtllib lines), as paths relative to `folder` (the preset's) with /
    between folder names, in the order it names them: what goes with the OBJ where it is copied. Raises MeshFileError
    where the OBJ cannot be read, and for an MTL path that leaves the folder."""
    root = os.path.realpath(folder)
    target = _inside(root, os.fspath(folder), path, path, _OUTSIDE)
    try:
        text = _read_text(target, path, MAX_MESH_FILE_BYTES, "a mesh")
    except FileNotFoundError as error:
        raise MeshFileError(path, "no such file; check its name (the path is relative to the preset's folder)"
                            ) from error
    obj_folder = os.path.dirname(os.path.join(os.fspath(folder), path))
    names = [name for match in _MTLLIB.finditer(text) for name in match.group(1).split()]
    found = []
    for name in dict.fromkeys(names):
        mtl_source = posixpath.normpath(posixpath.join(posixpath.dirname(path), name))
        _inside(root, obj_folder, name, mtl_source, _MTL_OUTSIDE)
        found.append(mtl_source)
    return found


# ---- the cache ----

_Stamp = tuple[str, str, "tuple[int, int] | None"]  # (path as named, resolved path, (mtime_ns, size) or None)


@dataclass(frozen=True)
class _Cached:
    stamps: tuple[_Stamp, ...]  # the OBJ's, then each MTL's
    mesh_file: MeshFile


_CACHE: OrderedDict[tuple[str, str], _Cached] = OrderedDict()
_CACHE_LOCK = threading.Lock()


def _stamp(path: str) -> tuple[int, int] | None:
    try:
        status = os.stat(path)
    except OSError:
        return None
    return (status.st_mtime_ns, status.st_size)


# ---- paths and bytes ----


def _inside(root: str, base: str, relative: str, source: str, outside: str) -> str:
    """The resolved path of `relative` (from the folder `base`), refused unless it lies in `root` (resolved)."""
    if not relative:
        raise MeshFileError(source or '""', "is an empty path; name the mesh file, relative to the preset's folder")
    if "\x00" in relative:
        raise MeshFileError(source, "holds a NUL character; name the file without it")
    if "\\" in relative:
        raise MeshFileError(source, "has a \\ in its path; write / between folder names (meshes/cube.obj)")
    if posixpath.isabs(relative) or PureWindowsPath(relative).drive:
        raise MeshFileError(source, outside)
    resolved = os.path.realpath(os.path.join(base, relative))
    try:
        inside = os.path.commonpath([resolved, root]) == root
    except ValueError:  # Windows: another drive
        inside = False
    if not inside:
        raise MeshFileError(source, outside)
    return resolved


def _read_text(path: str, source: str, limit: int, what: str) -> str:
    """The file's text, lines ending in \\n. `what`: "a mesh" or "an MTL", for the messages."""
    try:
        data = read_regular_file(path, limit)
    except FileNotFoundError:
        raise
    except FileTooLarge as error:
        raise MeshFileError(source, f"is larger than {limit // _MIB} MiB, more than {what} file may be; use a "
                                    "smaller mesh (fewer triangles)") from error
    except PermissionError as error:
        raise MeshFileError(source, "permission denied; make the file readable or copy it elsewhere") from error
    except NotARegularFile as error:
        suffix = ".mtl" if "MTL" in what else ".obj"
        raise MeshFileError(source, f"is {error.kind}, not {what} file; name a {suffix} file") from error
    except OSError as error:
        if is_symlink_loop(error):
            rule = ("is a symbolic link loop (the link leads back to itself); fix or remove the link, or name the "
                    "file it should point to")
        else:
            rule = f"cannot be read ({error.strerror or error}); check the file"
        raise MeshFileError(source, rule) from error
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        raise MeshFileError(source, f"is not valid UTF-8 (byte 0x{data[error.start]:02x} on line {line}); save "
                                    f"it as UTF-8 text") from error
    nul = text.find("\x00")
    if nul >= 0:
        raise MeshFileError(source, f"holds a NUL character on line {text.count(chr(10), 0, nul) + 1}, so it is "
                                    f"not {what} text file; export it as text")
    return text.removeprefix("\ufeff").replace("\r\n", "\n").replace("\r", "\n")


# ---- the OBJ ----

_NUMBER = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"  # one way to match each number: no backtracking blow-up
_INDEX = r"-?[1-9]\d*"  # OBJ counts from 1; negative: back from the last one read
_COMMENT_END = r"[ \t]*(?:#[^\n]*)?$"
# A v, vn or f line that is not as tinyobjloader reads it right (it reads a word it cannot parse as 0): the keyword,
# then anything but the right words. Each number and index has one way to match, so a long line cannot make the
# search backtrack for long.
_STATEMENTS = (
    ("v", "a vertex", rf"(?:[ \t]+{_NUMBER}){{3}}(?:(?:[ \t]+{_NUMBER}){{3}}|[ \t]+{_NUMBER})?{_COMMENT_END}",
     "v x y z (or x y z w, or x y z r g b) with numbers such as -1.5e-3"),
    ("vn", "a normal", rf"(?:[ \t]+{_NUMBER}){{3}}{_COMMENT_END}", "vn x y z with numbers such as -1.5e-3"),
    ("f", "a face", rf"(?:[ \t]+{_INDEX}(?:/(?:{_INDEX})?/{_INDEX}|/{_INDEX})?){{3,}}[ \t]*$",
     "f and 3 or more vertices, each v, v/vt, v//vn or v/vt/vn, numbers counted from 1, no comment after them"),
)
_STATEMENT_LINES = {keyword: re.compile(rf"^[ \t]*{keyword}(?=[ \t])", re.M) for keyword, *_ in _STATEMENTS}
_BAD_STATEMENTS = [(what, re.compile(rf"^[ \t]*{keyword}(?=[ \t])(?!{right})[^\n]*", re.M), write)
                   for keyword, what, right, write in _STATEMENTS]
# A v line with a colour (x y z r g b), and one with w (x y z w): tinyobjloader reads that w as red (g = b = 1).
_COLORED_VERTEX = re.compile(rf"^[ \t]*v(?:[ \t]+{_NUMBER}){{6}}{_COMMENT_END}", re.M)
_W_VERTEX = re.compile(rf"^[ \t]*v(?:[ \t]+{_NUMBER}){{4}}{_COMMENT_END}", re.M)
_MTLLIB = re.compile(r"^[ \t]*mtllib[ \t]+([^\n]*)$", re.M)
_USEMTL = re.compile(r"^[ \t]*usemtl[ \t]+(\S+)", re.M)


def _read(source: str, target: str, root: str, obj_folder: str,
          stamps: list[_Stamp]) -> MeshFile:
    try:
        text = _read_text(target, source, MAX_MESH_FILE_BYTES, "a mesh")
    except FileNotFoundError as error:
        raise MeshFileError(source, "no such file; check its name (the path is relative to the preset's folder)"
                            ) from error
    _check_statements(text, source)
    warnings: list[str] = []
    materials = _read_materials(text, source, root, obj_folder, stamps, warnings)
    used = list(dict.fromkeys(_USEMTL.findall(text)))
    if materials is not None:
        for name in used:
            if name not in materials:
                warnings.append(one_line(f"{source}: material {name} is in no MTL file its mtllib names, so its "
                                         f"faces get GL's default material; add newmtl {name} to its MTL file"))
    elif used and not _MTLLIB.search(text):
        warnings.append(one_line(f"{source}: uses materials (usemtl) but names no MTL file, so its faces get GL's "
                                 "default material; add a line mtllib NAME.mtl"))
    parts = _parse(text, source, used, materials or {})
    return MeshFile(parts, tuple(warnings))


def _check_statements(text: str, source: str) -> None:
    """MeshFileError at the first v, vn or f line that tinyobjloader would misread."""
    for what, bad, write in _BAD_STATEMENTS:
        match = bad.search(text)
        if match:
            shown = match.group().strip()
            shown = shown if len(shown) <= 60 else shown[:57] + "…"
            raise MeshFileError(source, f"line {text.count(chr(10), 0, match.start()) + 1}: {shown!r} cannot be read "
                                        f"as {what}; write {write}")


def _parse(text: str, source: str, used: list[str], materials: dict[str, Material]) -> tuple[MeshPart, ...]:
    """tinyobjloader reads the checked text; the faces become one part per material.

    It gets the text, never a path, so it opens no file. Its material ids come from the MTL text it is given,
    one `newmtl NAME` per usemtl name, read where line 1 (added) names it: so faces of a material no MTL defines
    stay apart, and an mtllib after a usemtl changes nothing (glm reads every mtllib first).
    """
    try:
        import tinyobjloader  # type: ignore[import-not-found]  # compiled, no stubs; imported here: only mesh files
    except ImportError as error:
        raise MeshFileError(source, "cannot be read: reading mesh files needs tinyobjloader; pip install "
                                    "'tinyobjloader>=2.0.0rc13,<3'") from error

    reader = tinyobjloader.ObjReader()
    config = tinyobjloader.ObjReaderConfig()
    config.triangulate = False  # the fan is made here, from each polygon's first vertex
    if not reader.ParseFromString(_SYNTHETIC_MTLLIB + text, "".join(f"newmtl {n}\n" for n in used), config):
        raise MeshFileError(source, f"cannot be read as OBJ (tinyobjloader: {_library_message(reader.Error())}); "
                                    "fix that line (a negative index counts back from the last v before it)")
    attrib = reader.GetAttrib()
    shapes = reader.GetShapes()  # the list attributes: rc13's numpy_* accessors return zeros
    names = [material.name for material in reader.GetMaterials()]
    positions = np.array(attrib.vertices, dtype=np.float64).reshape(-1, 3)  # v, as written
    normals = np.array(attrib.normals, dtype=np.float64).reshape(-1, 3)  # vn, as written
    if len(positions) > MAX_MESH_VERTICES:
        raise MeshFileError(source, f"has {len(positions):,} vertices (v lines), more than {MAX_MESH_VERTICES:,}; "
                                    "use a smaller mesh")
    _check_finite(positions, "v", text, source)
    _check_finite(normals, "vn", text, source)
    colors = _vertex_colors(text, attrib.colors, len(positions), source)
    corner_counts = _joined(shape.mesh.num_face_vertices for shape in shapes)
    if not len(corner_counts):
        raise MeshFileError(source, "has no faces (f lines); a mesh file needs at least one triangle")
    triangles = int((corner_counts - 2).sum())
    if triangles > MAX_MESH_TRIANGLES:
        raise MeshFileError(source, f"has {triangles:,} triangles, more than {MAX_MESH_TRIANGLES:,}; use a smaller "
                                    "mesh")
    v_index = _joined(shape.mesh.vertex_indices() for shape in shapes)  # 0-based, relative ones resolved
    n_index = _joined(shape.mesh.normal_indices() for shape in shapes)  # -1: no vn
    material_ids = _joined(shape.mesh.material_ids for shape in shapes)  # per face; -1: before any usemtl
    face_of_corner = np.repeat(np.arange(len(corner_counts)), corner_counts)
    first_corner = np.concatenate(([0], np.cumsum(corner_counts)[:-1])).astype(np.int64)
    bad = (v_index < 0) | (v_index >= len(positions))
    if bad.any():
        face = int(face_of_corner[np.argmax(bad)])
        raise MeshFileError(source, f"line {_face_line(text, face)}: a vertex index is out of range (the file has "
                                    f"{len(positions)} v lines); use numbers 1 to {len(positions)}, or -1 for the "
                                    "last one before the face")
    bad = n_index >= len(normals)
    if bad.any():
        face = int(face_of_corner[np.argmax(bad)])
        raise MeshFileError(source, f"line {_face_line(text, face)}: a normal index is out of range (the file has "
                                    f"{len(normals)} vn lines); use numbers 1 to {len(normals)}")
    with_normal = np.add.reduceat((n_index >= 0).astype(np.int64), first_corner)
    partial = (with_normal != 0) & (with_normal != corner_counts)
    if partial.any():
        face = int(np.argmax(partial))
        raise MeshFileError(source, f"line {_face_line(text, face)}: some vertices of the face have a normal and "
                                    "some not; give each vertex of a face a normal (v//vn), or none")
    facet = _facet_normals(positions, v_index, first_corner)
    normal_table = np.concatenate([normals, facet])  # a corner's normal: its vn, else its face's facet normal
    ids, first_use = np.unique(material_ids, return_index=True)
    by_name: dict[str, list[int]] = {}  # material name: its ids (-1: no usemtl yet), in the order of first use
    for i in ids[np.argsort(first_use)]:
        by_name.setdefault(names[i] if 0 <= i < len(names) else "", []).append(int(i))
    parts = []
    total_vertices = 0
    for name, name_ids in by_name.items():
        faces = np.flatnonzero(np.isin(material_ids, name_ids))
        mesh = _part_mesh(faces, corner_counts, first_corner, v_index, n_index, positions, normal_table, colors)
        total_vertices += len(mesh.positions)
        if total_vertices > MAX_MESH_VERTICES:
            raise MeshFileError(source, f"needs more than {MAX_MESH_VERTICES:,} vertices (one per v and vn pair "
                                        "a face uses); use a smaller mesh")
        parts.append(MeshPart(name, mesh, materials.get(name, Material())))
    return tuple(parts)


def _part_mesh(faces: np.ndarray, corner_counts: np.ndarray, first_corner: np.ndarray, v_index: np.ndarray,
               n_index: np.ndarray, positions: np.ndarray, normal_table: np.ndarray, colors: np.ndarray | None
               ) -> Mesh:
    """The mesh of the file's faces `faces` (in file order). normal_table: the vn values, then one facet normal
    per face of the file. colors: (V, 4) RGBA per v line, or None (_vertex_colors)."""
    counts = corner_counts[faces]
    corners = np.repeat(first_corner[faces], counts) + _ranges(counts)  # the part's corners, in file order
    facet_rows = len(normal_table) - len(corner_counts) + np.repeat(faces, counts)
    normal_row = np.where(n_index[corners] >= 0, n_index[corners], facet_rows)
    # One vertex per (v, normal row) pair, sorted: the file's v order, then its vn order, then face order.
    rows = len(normal_table)
    pairs, vertex_of_corner = np.unique(v_index[corners] * rows + normal_row, return_inverse=True)
    vertex_of_corner = vertex_of_corner.reshape(-1)
    # Fan: corner 0, i + 1, i + 2 of each polygon, i from 0 to count - 3.
    part_first = np.concatenate(([0], np.cumsum(counts)[:-1])).astype(np.int64)
    fans = counts - 2
    start = np.repeat(part_first, fans)
    step = _ranges(fans)
    triangle_corners = np.stack([start, start + step + 1, start + step + 2], axis=1)
    mesh = Mesh(positions[pairs // rows].astype(np.float32), normal_table[pairs % rows].astype(np.float32),
                vertex_of_corner[triangle_corners].astype(np.uint32),
                None if colors is None else colors[pairs // rows].astype(np.float32))
    for array in (mesh.positions, mesh.normals, mesh.indices, mesh.colors):
        if array is not None:
            array.setflags(write=False)
    return mesh


def _vertex_colors(text: str, library_colors: Sequence[float], count: int, source: str) -> np.ndarray | None:
    """(count, 4) float64: the RGBA of each v line, in file order, where some v line has a colour (x y z r g b, the
    common extension of OBJ that tinyobjloader reads into attrib.colors); None where none has. A v line without a
    colour (x y z) is white, (1, 1, 1), as tinyobjloader reads it; so is one with w (x y z w), whose w tinyobjloader
    would read as red. Alpha is 1: OBJ has no alpha, and a program sends the colour with glColor3f."""
    if not _COLORED_VERTEX.search(text):
        return None
    rgb = np.array(library_colors, dtype=np.float64).reshape(-1, 3)
    if len(rgb) != count:
        raise MeshFileError(source, f"tinyobjloader read {len(rgb)} vertex colours for {count} v lines; write every "
                                    "v line as x y z or x y z r g b")
    with_w = [match.start() for match in _W_VERTEX.finditer(text)]
    if with_w:
        v_lines = np.fromiter((match.start() for match in _STATEMENT_LINES["v"].finditer(text)), dtype=np.int64)
        rgb[np.searchsorted(v_lines, with_w)] = 1.0
    _check_finite(rgb, "v", text, source)
    return np.hstack([rgb, np.ones((count, 1))])


def _joined(lists: Iterable[Sequence[int]]) -> np.ndarray:
    """The shapes' lists (tinyobjloader starts a shape at each g and o) as one int64 array, in file order."""
    return np.concatenate([np.asarray(values, dtype=np.int64) for values in lists] or [np.zeros(0, np.int64)])


def _ranges(counts: np.ndarray) -> np.ndarray:
    """0 … count − 1 for each count, concatenated."""
    offsets: np.ndarray = np.arange(int(counts.sum()), dtype=np.int64) - np.repeat(np.cumsum(counts) - counts, counts)
    return offsets


def _facet_normals(positions: np.ndarray, v_index: np.ndarray, first_corner: np.ndarray) -> np.ndarray:
    """(F, 3): each face's unit normal (p1 − p0) × (p2 − p0) from its first three vertices, as glmFacetNormals;
    (0, 0, 0) where they are in a line."""
    p0, p1, p2 = (positions[v_index[first_corner + k]] for k in range(3))
    cross = np.cross(p1 - p0, p2 - p0).reshape(-1, 3)
    length = np.linalg.norm(cross, axis=1, keepdims=True)
    unit: np.ndarray = np.where(length > 0.0, cross / np.where(length > 0.0, length, 1.0), 0.0)
    return unit


def _check_finite(values: np.ndarray, keyword: str, text: str, source: str) -> None:
    with np.errstate(over="ignore"):  # a value past float32's range becomes inf: that is what is looked for
        bad = ~np.isfinite(values.astype(np.float32)).all(axis=1) if values.size else np.zeros(0, dtype=bool)
    if bad.any():
        line = _nth_line(text, _STATEMENT_LINES[keyword], int(np.argmax(bad)))
        raise MeshFileError(source, f"line {line}: a {keyword} value is beyond float's range (±3.4e38); write a "
                                    "finite number")


def _face_line(text: str, face: int) -> int:
    """The line of the file's face `face` (0-based): tinyobjloader keeps every f line that passed the check."""
    return _nth_line(text, _STATEMENT_LINES["f"], face)


def _nth_line(text: str, lines: re.Pattern[str], index: int) -> int:
    for number, match in enumerate(lines.finditer(text)):
        if number == index:
            return text.count("\n", 0, match.start()) + 1
    return 0


def _library_message(message: str) -> str:
    """tinyobjloader's first line, its line numbers counted in the file (it read one line more: line 1)."""
    first = next((line.strip() for line in message.splitlines() if line.strip()), "no reason given")
    return re.sub(r"([Ll]ine )(\d+)", lambda m: f"{m[1]}{int(m[2]) - 1}", first)


# ---- the MTL ----

_COLOR_KEYS = ("Ka", "Kd", "Ks", "Ke")
_SCALAR_KEYS = ("Ns", "d", "Tr")
_NUMBER_WORD = re.compile(_NUMBER)


def _read_materials(text: str, source: str, root: str, obj_folder: str,
                    stamps: list[_Stamp], warnings: list[str]) -> dict[str, Material] | None:
    """The materials of the MTL files the OBJ's mtllib lines name (the first definition of a name wins); None if
    it names none, or one is missing (a warning says so)."""
    materials: dict[str, Material] = {}
    names = [name for match in _MTLLIB.finditer(text) for name in match.group(1).split()]
    missing = False
    for name in dict.fromkeys(names):
        mtl_source = posixpath.normpath(posixpath.join(posixpath.dirname(source), name))
        target = _inside(root, obj_folder, name, mtl_source, _MTL_OUTSIDE)
        stamps.append((os.path.join(obj_folder, name), target, _stamp(target)))
        try:
            mtl_text = _read_text(target, mtl_source, MAX_MTL_FILE_BYTES, "an MTL")
        except FileNotFoundError:
            warnings.append(one_line(f"{mtl_source}: no such file (named by {source}'s mtllib), so the faces that "
                                     "use its materials get GL's default material; copy the MTL file next to the "
                                     "OBJ"))
            missing = True
            continue
        for material_name, material in _read_mtl(mtl_text, mtl_source, warnings).items():
            materials.setdefault(material_name, material)
    return None if missing or not names else materials


def _read_mtl(text: str, source: str, warnings: list[str]) -> dict[str, Material]:
    """Each `newmtl`'s material, from its Ka, Kd, Ks, Ke, Ns, d and Tr lines (other lines are not read)."""
    written: dict[str, dict[str, list[float]]] = {}
    current: dict[str, list[float]] | None = None
    for number, line in enumerate(text.split("\n"), 1):
        words = line.split()
        comment = next((i for i, word in enumerate(words) if word.startswith("#")), len(words))
        words = words[:comment]
        if not words:
            continue
        key, values = words[0], words[1:]
        if key == "newmtl":
            if not values:
                raise MeshFileError(source, f"line {number}: newmtl has no name; write newmtl NAME")
            if values[0] in written:
                warnings.append(one_line(f"{source}: line {number}: material {values[0]} is defined again; the "
                                         "first definition is used, so rename or remove this one"))
                current = {}
            else:
                current = written[values[0]] = {}
        elif key in _COLOR_KEYS or key in _SCALAR_KEYS:
            if current is None:
                raise MeshFileError(source, f"line {number}: {key} comes before any newmtl; start each material "
                                            "with newmtl NAME")
            current[key] = _mtl_numbers(key, values, number, source)
    return {name: _material(keys) for name, keys in written.items()}


def _mtl_numbers(key: str, values: list[str], number: int, source: str) -> list[float]:
    color = key in _COLOR_KEYS
    form = f"{key} r g b (or {key} v for grey)" if color else f"{key} and one number"
    if len(values) not in ((1, 3) if color else (1,)) or not all(_NUMBER_WORD.fullmatch(v) for v in values):
        shown = " ".join([key, *values])
        raise MeshFileError(source, f"line {number}: {shown!r} is not numbers this reader takes; write {form}, "
                                    "with numbers such as 0.25")
    numbers = [float(v) for v in values]
    with np.errstate(over="ignore"):
        finite = np.isfinite(np.array(numbers, dtype=np.float32)).all()
    if not finite:
        raise MeshFileError(source, f"line {number}: a {key} value is beyond float's range (±3.4e38); write a "
                                    "finite number")
    return numbers * 3 if color and len(numbers) == 1 else numbers


def _material(keys: dict[str, list[float]]) -> Material:
    """glMaterial state from one MTL material's lines, with glm.c's defaults for the lines it lacks."""
    def rgb(key: str, default: tuple[float, float, float]) -> list[float]:
        return list(keys.get(key, default))

    alpha = keys["d"][0] if "d" in keys else 1.0 - keys["Tr"][0] if "Tr" in keys else 1.0
    low, high = SHININESS_RANGE
    shininess = (min(max(keys["Ns"][0] / NS_FULL_SCALE * high, low), high) if "Ns" in keys
                 else GLM_DEFAULT_SHININESS)
    return Material(
        emission=[*rgb("Ke", GL_DEFAULT_EMISSION), 1.0],
        ambient=[*rgb("Ka", GLM_DEFAULT_AMBIENT), 1.0],
        diffuse=[*rgb("Kd", GLM_DEFAULT_DIFFUSE), alpha],
        specular=[*rgb("Ks", GLM_DEFAULT_SPECULAR), 1.0],
        shininess=shininess,
    )
