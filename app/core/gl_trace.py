"""A GL program's first frame as apitrace recorded it: the calls of one frame cut into draw groups, and the
vertices each group sent to GL, assembled into triangles as Mesa assembles them.

What apitrace gives (`apitrace pickle`): every call with its arguments, blobs (client arrays, buffer data and
index lists) as bytes. For a client array apitrace writes a fake gl*Pointer call with the array's bytes right
before the draw that reads it, the blob starting at the pointer itself. GL's state at a call (lights, materials,
matrices) is not worked out here: `glretrace -D CALL` dumps it as GL holds it (app/gl_import.py asks for it at
each group's `state_call`), and that dump gives the current colour and normal a group starts from.

A draw group is a run of draw calls with no state-changing call between them (only vertex data: pointers,
buffers, glColor/glNormal, client-state enables), so one state dump describes all of them; its vertices are one
mesh. Calls this module does not know are state changes, so an unknown call never merges two groups wrongly.

Pure core: must not import moderngl, glfw or imgui_bundle (a test checks it).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from app.core.i18n import _

# GL enums (GL 2.1, gl.h)
GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP = 0x0000, 0x0001, 0x0002, 0x0003
GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x0004, 0x0005, 0x0006
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON = 0x0007, 0x0008, 0x0009
GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT = 0x1400, 0x1401, 0x1402, 0x1403
GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE = 0x1404, 0x1405, 0x1406, 0x140A
GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY = 0x8074, 0x8075, 0x8076
GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER = 0x8892, 0x8893
GL_COMPILE_AND_EXECUTE = 0x1301

MODE_NAMES = {GL_POINTS: "GL_POINTS", GL_LINES: "GL_LINES", GL_LINE_LOOP: "GL_LINE_LOOP",
              GL_LINE_STRIP: "GL_LINE_STRIP", GL_TRIANGLES: "GL_TRIANGLES", GL_TRIANGLE_STRIP: "GL_TRIANGLE_STRIP",
              GL_TRIANGLE_FAN: "GL_TRIANGLE_FAN", GL_QUADS: "GL_QUADS", GL_QUAD_STRIP: "GL_QUAD_STRIP",
              GL_POLYGON: "GL_POLYGON"}
POINT_AND_LINE_MODES = frozenset({GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP})

_TYPES: dict[int, tuple[str, int]] = {  # GL type: (struct/numpy code, bytes)
    GL_BYTE: ("i1", 1), GL_UNSIGNED_BYTE: ("u1", 1), GL_SHORT: ("<i2", 2), GL_UNSIGNED_SHORT: ("<u2", 2),
    GL_INT: ("<i4", 4), GL_UNSIGNED_INT: ("<u4", 4), GL_FLOAT: ("<f4", 4), GL_DOUBLE: ("<f8", 8),
}
_SUFFIX_TYPES = {"b": GL_BYTE, "ub": GL_UNSIGNED_BYTE, "s": GL_SHORT, "us": GL_UNSIGNED_SHORT, "i": GL_INT,
                 "ui": GL_UNSIGNED_INT, "f": GL_FLOAT, "d": GL_DOUBLE}

FRAME_END_DOUBLE = frozenset({"glXSwapBuffers", "eglSwapBuffers", "wglSwapBuffers", "CGLFlushDrawable",
                              "glFrameTerminatorGREMEDY"})
FRAME_END_SINGLE = FRAME_END_DOUBLE | {"glFlush", "glFinish"}
CONTEXT_CALLS = frozenset({"glXMakeCurrent", "glXMakeContextCurrent", "eglMakeCurrent", "wglMakeCurrent"})

# Calls that change no state a draw group's dump describes: vertex data and its plumbing. glColor and glNormal
# change the current colour and normal, which the capture follows itself; under GL_COLOR_MATERIAL glColor also
# changes the material, which the captured vertex colours carry (the lab applies ColorMaterial per vertex too).
_VERTEX_DATA_CALLS = frozenset({
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glTexCoordPointer", "glSecondaryColorPointer",
    "glFogCoordPointer", "glEdgeFlagPointer", "glIndexPointer", "glEnableClientState", "glDisableClientState",
    "glClientActiveTexture", "glBindBuffer", "glBufferData", "glBufferSubData", "glGenBuffers", "glDeleteBuffers",
    "glIsBuffer", "glEdgeFlag", "glEdgeFlagv",
})
_IGNORED = frozenset({"glGetError", "glGetString", "glGetIntegerv", "glGetFloatv", "glGetDoublev",
                      "glGetBooleanv", "glXGetProcAddress", "glXGetProcAddressARB", "glXQueryExtensionsString",
                      "glXGetClientString", "glXQueryVersion", "glXGetCurrentContext", "glXGetCurrentDisplay",
                      "glXGetCurrentDrawable", "glXQueryDrawable", "glXGetFBConfigAttrib", "glXGetConfig",
                      "glXChooseFBConfig", "glXChooseVisual", "glXGetVisualFromFBConfig", "glXQueryContext"})


@dataclass(frozen=True)
class Call:
    """One recorded call: its number in the trace, its name (ARB/EXT suffixes of the buffer calls dropped) and
    its arguments by name."""

    no: int
    name: str
    args: dict[str, Any]


def calls_from_pickle(records: Iterable[tuple[Any, ...]]) -> list[Call]:
    """Calls from `apitrace pickle`'s records: (no, name, [(arg name, value), …], ret, flags)."""
    calls = []
    for record in records:
        no, name, args = int(record[0]), str(record[1]), record[2]
        for suffix in ("ARB", "EXT"):
            base = name[: -len(suffix)]
            if name.endswith(suffix) and base in _ARB_ALIASES:
                name = base
        calls.append(Call(no, name, {str(key): value for key, value in args}))
    return calls


_ARB_ALIASES = frozenset({"glBindBuffer", "glBufferData", "glBufferSubData", "glGenBuffers", "glDeleteBuffers",
                          "glMapBuffer", "glUnmapBuffer", "glMapBufferRange", "glClientActiveTexture",
                          "glDrawRangeElements", "glMultiDrawArrays", "glMultiDrawElements",
                          "glVertexAttribPointer", "glEnableVertexAttribArray", "glUseProgram",
                          "glUseProgramObject", "glDrawArraysInstanced", "glDrawElementsInstanced"})


def has_context(calls: Sequence[Call]) -> bool:
    """Whether the program made a GL context current: no draw call means anything without one."""
    return any(call.name in CONTEXT_CALLS for call in calls)


def frame_calls(calls: Sequence[Call], frame: int, double_buffered: bool) -> tuple[list[Call], bool]:
    """The calls of frame `frame` (1 = the first): from the call after the previous frame's end up to and with
    its own end (SwapBuffers; for a single-buffered program also glFlush or glFinish). Returns (calls, complete):
    complete is False where the trace ends before the frame's end (the calls up to there are returned)."""
    ends = FRAME_END_DOUBLE if double_buffered else FRAME_END_SINGLE
    current: list[Call] = []
    number = 1
    for call in calls:
        current.append(call)
        if call.name in ends:
            if number == frame:
                return current, True
            number += 1
            current = []
    return (current if number == frame else []), False


def frames_in(calls: Sequence[Call], double_buffered: bool) -> int:
    """How many frames the trace finishes."""
    ends = FRAME_END_DOUBLE if double_buffered else FRAME_END_SINGLE
    return sum(1 for call in calls if call.name in ends)


def first_draw_call(calls: Sequence[Call]) -> Call | None:
    return next((call for call in calls if call.name in _DRAW_CALLS or call.name == "glBegin"), None)


_DRAW_CALLS = frozenset({"glDrawArrays", "glDrawElements", "glDrawRangeElements", "glMultiDrawArrays",
                         "glMultiDrawElements", "glDrawArraysInstanced", "glDrawElementsInstanced"})
# Calls that draw without glBegin or a glDraw*: evaluators (the Red Book's bezsurf.c), glRect, pixel images.
UNREAD_DRAWS = ("glEvalMesh", "glEvalCoord", "glEvalPoint", "glRect", "glDrawPixels", "glBitmap", "glCopyPixels")


@dataclass
class Primitive:
    """The vertices of one draw call or glBegin/glEnd as GL received them (object space), in order: positions
    (N, 3), normals (N, 3) and colours (N, 4), float64, and the primitive mode."""

    call: int  # the draw call's (or glBegin's) number
    mode: int
    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    source: str = "glBegin"  # the call that drew it: glBegin, glDrawArrays, glDrawElements, …


@dataclass
class DrawGroup:
    """Draw calls with one GL state: `state_call` is the call to dump that state after (the call before the
    group's first draw), `primitives` what they drew, `problems` what the capture could not carry (one line
    each)."""

    state_call: int
    first_call: int
    first_index: int = 0  # the group's first draw in the frame's calls with display lists played (_expanded)
    listed_changes: list[Call] = field(default_factory=list)  # state changes inside a display list, before it
    primitives: list[Primitive] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)


@dataclass
class _Array:
    enabled: bool = False
    size: int = 4
    type: int = GL_FLOAT
    stride: int = 0
    data: bytes | None = None  # a blob (client memory, starting at the pointer) …
    buffer: int = 0  # … or an offset into this buffer object
    offset: int = 0
    normalized: bool = False


class _Capture:
    """The vertex-data state a trace sets up: current colour and normal, client arrays, buffer objects, display
    lists. Current values start from a group's state dump (start_group)."""

    def __init__(self) -> None:
        self.color = np.array([1.0, 1.0, 1.0, 1.0])
        self.normal = np.array([0.0, 0.0, 1.0])
        self.arrays = {GL_VERTEX_ARRAY: _Array(), GL_NORMAL_ARRAY: _Array(size=3), GL_COLOR_ARRAY: _Array()}
        self.buffers: dict[int, bytearray] = {}
        self.bound = {GL_ARRAY_BUFFER: 0, GL_ELEMENT_ARRAY_BUFFER: 0}
        self.begin: tuple[int, int] | None = None  # (call no, mode) inside glBegin/glEnd
        self.vertices: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        self.problems: list[str] = []

    # ---- state that is not vertex data, but that vertex data reads ----
    def array_state(self, call: Call) -> bool:
        """Follow client arrays and buffer objects; True if `call` was one of theirs."""
        name, a = call.name, call.args
        pointers = {"glVertexPointer": GL_VERTEX_ARRAY, "glNormalPointer": GL_NORMAL_ARRAY,
                    "glColorPointer": GL_COLOR_ARRAY}
        if name in pointers:
            array = self.arrays[pointers[name]]
            array.size = int(a.get("size", 3))
            array.type, array.stride = int(a["type"]), int(a["stride"])
            pointer = a["pointer"]
            if isinstance(pointer, (bytes, bytearray)):
                array.data, array.buffer, array.offset = bytes(pointer), 0, 0
            else:
                array.data, array.buffer, array.offset = None, self.bound[GL_ARRAY_BUFFER], int(pointer or 0)
            return True
        if name in ("glEnableClientState", "glDisableClientState"):
            which = int(a["array"])
            if which in self.arrays:
                self.arrays[which].enabled = name == "glEnableClientState"
            return True
        if name == "glBindBuffer":
            self.bound[int(a["target"])] = int(a["buffer"])
            return True
        if name == "glBufferData":
            target = int(a["target"])
            data = a.get("data")
            size = int(a["size"])
            self.buffers[self.bound.get(target, 0)] = bytearray(data if isinstance(data, (bytes, bytearray))
                                                                else bytes(size))
            return True
        if name == "glBufferSubData":
            buffer = self.buffers.setdefault(self.bound.get(int(a["target"]), 0), bytearray())
            offset, data = int(a["offset"]), bytes(a["data"])
            if len(buffer) < offset + len(data):
                buffer.extend(bytes(offset + len(data) - len(buffer)))
            buffer[offset:offset + len(data)] = data
            return True
        return False

    def start_group(self, color: Sequence[float], normal: Sequence[float]) -> None:
        self.color = np.array(color, dtype=np.float64)
        self.normal = np.array(normal, dtype=np.float64)

    # ---- immediate mode ----
    def immediate(self, call: Call) -> bool:
        """glColor, glNormal, glVertex, glBegin/glEnd; True if `call` was one of them."""
        name = call.name
        values = _vector_arguments(call)
        if name.startswith("glColor") and name[7:8] in "34" and values is not None:
            kind = _SUFFIX_TYPES.get(name[8:].rstrip("v"), GL_FLOAT)
            rgba = _normalized(values, kind)
            self.color = np.array([*rgba[:3], rgba[3] if len(rgba) > 3 else 1.0])
            return True
        if name.startswith("glNormal3") and values is not None:
            self.normal = np.array(_normalized(values, _SUFFIX_TYPES.get(name[9:].rstrip("v"), GL_FLOAT))[:3])
            return True
        if name.startswith("glVertex") and name[8:9] in "234" and values is not None:
            if len(values) == 2:
                position = [values[0], values[1], 0.0, 1.0]
            elif len(values) == 3:
                position = [*values, 1.0]
            else:
                position = list(values[:4])
            self._vertex(position)
            return True
        if name == "glArrayElement":
            self._array_vertices(np.array([int(call.args["i"])]))
            return True
        return False

    def _vertex(self, position: Sequence[float]) -> None:
        w = float(position[3])
        if w == 0.0:
            self.problems.append(_("a vertex with w = 0 (a point at infinity) was left out"))
            return
        xyz = np.array(position[:3], dtype=np.float64) / w
        if self.begin is None:
            return  # glVertex outside glBegin/glEnd: GL ignores it (GL_INVALID_OPERATION only for some calls)
        self.vertices.append((xyz, self.normal.copy(), self.color.copy()))

    def _array_vertices(self, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        vertex = self.arrays[GL_VERTEX_ARRAY]
        if not vertex.enabled:
            return None
        positions4 = self._read(vertex, indices, vertex.size)
        if positions4 is None:
            return None
        positions = np.zeros((len(indices), 4))
        positions[:, 3] = 1.0
        positions[:, : vertex.size] = positions4
        w = positions[:, 3]
        if np.any(w == 0.0):
            self.problems.append(_("vertices with w = 0 (points at infinity) were left out"))
            w = np.where(w == 0.0, 1.0, w)
        xyz = positions[:, :3] / w[:, None]
        normal_array = self.arrays[GL_NORMAL_ARRAY]
        normals = (self._read(normal_array, indices, 3, normalize=True) if normal_array.enabled else None)
        if normals is None:
            normals = np.broadcast_to(self.normal, (len(indices), 3)).copy()
        color_array = self.arrays[GL_COLOR_ARRAY]
        colors = self._read(color_array, indices, color_array.size, normalize=True) if color_array.enabled else None
        if colors is None:
            colors = np.broadcast_to(self.color, (len(indices), 4)).copy()
        elif colors.shape[1] == 3:
            colors = np.concatenate([colors, np.ones((len(indices), 1))], axis=1)
        if self.begin is not None:
            for k in range(len(indices)):
                self.vertices.append((xyz[k], normals[k], colors[k]))
            if color_array.enabled:
                self.color = colors[-1].copy()
            if normal_array.enabled:
                self.normal = normals[-1].copy()
        return xyz, normals, colors

    def _read(self, array: _Array, indices: np.ndarray, size: int, normalize: bool = False) -> np.ndarray | None:
        if array.type not in _TYPES:
            self.problems.append(_("an array of GL type 0x{type:04X} was left out").format(type=array.type))
            return None
        code, width = _TYPES[array.type]
        stride = array.stride or width * size
        if array.data is not None:
            data, base = array.data, 0
        else:
            buffer = self.buffers.get(array.buffer)
            if buffer is None:
                self.problems.append(_("an array in a buffer object with no data (glMapBuffer writes are not read) "
                                       "was left out"))
                return None
            data, base = bytes(buffer), array.offset
        needed = base + (int(indices.max()) if len(indices) else 0) * stride + width * size
        if len(indices) and needed > len(data):
            self.problems.append(_("an array shorter than its draw call reads was left out"))
            return None
        starts = base + indices.astype(np.int64) * stride
        offsets = starts[:, None] + np.arange(size)[None, :] * width
        raw = np.frombuffer(data, dtype=np.uint8)
        picked = raw[(offsets[..., None] + np.arange(width)).reshape(-1)].view(np.dtype(code))
        values = picked.astype(np.float64).reshape(len(indices), size)
        return _normalized_array(values, array.type) if normalize else values

    def draw_indices(self, call: Call) -> np.ndarray | None:
        """The vertex indices a glDrawArrays/glDrawElements/glDrawRangeElements reads, in order."""
        a = call.args
        if call.name == "glDrawArrays":
            return np.arange(int(a["first"]), int(a["first"]) + int(a["count"]))
        count, kind, indices = int(a["count"]), int(a["type"]), a["indices"]
        if kind not in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
            self.problems.append(_("{name} with index type 0x{type:04X} was left out").format(name=call.name,
                                                                                             type=kind))
            return None
        code, width = _TYPES[kind]
        if isinstance(indices, (bytes, bytearray)):
            data = bytes(indices)
        else:
            buffer = self.buffers.get(self.bound[GL_ELEMENT_ARRAY_BUFFER])
            if buffer is None:
                self.problems.append(_("{name} reading indices from an empty buffer object was left out").format(
                    name=call.name))
                return None
            data = bytes(buffer)[int(indices or 0):]
        if len(data) < count * width:
            self.problems.append(_("{name} with fewer indices than its count was left out").format(name=call.name))
            return None
        return np.frombuffer(data[: count * width], dtype=np.dtype(code)).astype(np.int64)


def _vector_arguments(call: Call) -> list[float] | None:
    values: list[float] = []
    for value in call.args.values():
        if isinstance(value, (list, tuple)):
            values.extend(float(v) for v in value)
        elif isinstance(value, (int, float)):
            values.append(float(value))
        else:
            return None
    return values


def _normalized(values: Sequence[float], kind: int) -> list[float]:
    return list(_normalized_array(np.asarray(values, dtype=np.float64)[None, :], kind)[0])


def _normalized_array(values: np.ndarray, kind: int) -> np.ndarray:
    """GL 2.1 Table 2.9: an integer colour or normal component as a float (unsigned c / (2^b − 1), signed
    (2c + 1) / (2^b − 1)); floats as they are."""
    bits = {GL_BYTE: 8, GL_UNSIGNED_BYTE: 8, GL_SHORT: 16, GL_UNSIGNED_SHORT: 16, GL_INT: 32, GL_UNSIGNED_INT: 32}
    if kind not in bits:
        return values
    full = float(2 ** bits[kind] - 1)
    if kind in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        return values / full
    return (2.0 * values + 1.0) / full


def triangles(mode: int, count: int) -> np.ndarray:
    """The triangles (T, 3) int64 that GL assembles from `count` vertices 0 … count − 1 of a primitive `mode`,
    as Mesa splits them: each keeps the primitive's winding and has its provoking vertex last (GL 2.1 Table
    2.12, the last vertex except GL_POLYGON's first; app/core/gl_shapes.py lists the splits). Points and lines
    give none."""
    from app.core import gl_shapes  # noqa: PLC0415 (the splits of GLUT's and GLU's primitives are the same)

    empty = np.zeros((0, 3), dtype=np.int64)
    if mode == GL_TRIANGLES:
        return np.arange(count - count % 3, dtype=np.int64).reshape(-1, 3)
    if mode == GL_TRIANGLE_STRIP:
        return gl_shapes.strip_triangles([range(count)]) if count >= 3 else empty
    if mode == GL_TRIANGLE_FAN:
        return gl_shapes.fan_triangles(count) if count >= 3 else empty
    if mode == GL_QUAD_STRIP:
        return gl_shapes.quad_strip_triangles(count - count % 2) if count >= 4 else empty
    if mode == GL_QUADS:
        quads = np.arange(count - count % 4, dtype=np.int64).reshape(-1, 4)
        return np.stack([quads[:, [0, 1, 3]], quads[:, [1, 2, 3]]], axis=1).reshape(-1, 3)
    if mode == GL_POLYGON and count >= 3:
        i = np.arange(count - 2)
        return np.stack([i + 1, i + 2, np.zeros_like(i)], axis=-1)  # Mesa's split: the first vertex provokes
    return empty


# Calls that draw nothing and change nothing a group's state describes, besides the vertex-data calls.
_NEUTRAL = _IGNORED | {"glFlush", "glFinish"}


def draw_groups(calls: Sequence[Call], lists: dict[int, list[Call]] | None = None) -> tuple[list[DrawGroup],
                                                                                           list[str]]:
    """Cut a frame's calls into draw groups (their vertices are captured afterwards, by `capture`, once the
    state dumps give each group's current colour and normal). Returns (groups, problems): problems are the
    frame's lines of what is not carried that belong to no one group.

    Display lists compiled before the frame are in `lists` (list name → its calls); glCallList plays them here.
    GL's state cannot be dumped inside a list, so a group that starts inside one is dumped at the glCallList and
    carries the list's state changes before it (`listed_changes`, applied by apply_listed_changes).
    """
    groups: list[DrawGroup] = []
    problems: list[str] = []
    previous_no = calls[0].no if calls else 0
    current: DrawGroup | None = None
    inside = False
    listed_changes: list[Call] = []
    list_call: int | None = None
    for index, call in enumerate(_expanded(calls, lists or {}, problems)):
        name, listed = call.name, bool(call.args.get("_listed"))
        if listed and list_call != call.no:
            list_call, listed_changes = call.no, []
        if name == "glBegin":
            inside = True
        if inside or name in _DRAW_CALLS:
            if current is None:
                current = DrawGroup(state_call=previous_no, first_call=call.no, first_index=index,
                                    listed_changes=list(listed_changes) if listed else [])
                groups.append(current)
            if name == "glEnd":
                inside = False
        elif name in _VERTEX_DATA_CALLS or name in _NEUTRAL or name.startswith(("glColor", "glNormal3")):
            if listed and name.startswith(("glColor", "glNormal3")):
                listed_changes.append(call)
        else:
            current = None  # a state change: the next draw starts a new group
            if listed:
                listed_changes.append(call)
            if name.startswith(UNREAD_DRAWS):
                line = _("{call} draws what import does not read (evaluators, rectangles, pixel images): left "
                         "out").format(call=name)
                if line not in problems:
                    problems.append(line)
        if not listed:
            previous_no, list_call = call.no, None
    return groups, problems


def _expanded(calls: Sequence[Call], lists: dict[int, list[Call]], problems: list[str]) -> Iterable[Call]:
    """The frame's calls with each glCallList replaced by its list's calls (marked _listed: no state can be
    dumped inside a list, so its calls keep the glCallList's number for that)."""
    for call in calls:
        if call.name == "glCallList" and int(call.args["list"]) in lists:
            for listed in lists[int(call.args["list"])]:
                yield Call(call.no, listed.name, {**listed.args, "_listed": True})
        elif call.name == "glCallLists":
            problems.append(_("glCallLists (several display lists by one call) is not read; its draws are left out"))
        else:
            yield call


def display_lists(calls: Sequence[Call]) -> tuple[dict[int, list[Call]], list[Call]]:
    """Display lists compiled in `calls` (glNewList … glEndList) and the calls outside them (what GL executed;
    a GL_COMPILE_AND_EXECUTE list's calls are both)."""
    lists: dict[int, list[Call]] = {}
    executed: list[Call] = []
    compiling: list[Call] | None = None
    execute = False
    for call in calls:
        if call.name == "glNewList":
            compiling = lists.setdefault(int(call.args["list"]), [])
            compiling.clear()
            execute = int(call.args["mode"]) == GL_COMPILE_AND_EXECUTE
            continue
        if call.name == "glEndList":
            compiling = None
            continue
        if compiling is not None:
            compiling.append(call)
            if not execute:
                continue
        executed.append(call)
    return lists, executed


def capture(calls: Sequence[Call], groups: list[DrawGroup], starts: dict[int, tuple[Sequence[float],
                                                                                     Sequence[float]]],
            lists: dict[int, list[Call]] | None = None, before: Sequence[Call] = ()) -> None:
    """Fill each group's primitives with the vertices it drew. `starts`: each group's state_call → (current
    colour, current normal) from its state dump. `before`: the calls before the frame (for buffers and arrays
    set up there)."""
    state = _Capture()
    for call in before:
        state.array_state(call)
    by_index = {group.first_index: group for group in groups}
    group: DrawGroup | None = None
    listed_problems: list[str] = []
    for index, call in enumerate(_expanded(calls, lists or {}, listed_problems)):
        if index in by_index:
            group = by_index[index]
            group.primitives.clear()
            color, normal = starts.get(group.state_call, ((1.0, 1.0, 1.0, 1.0), (0.0, 0.0, 1.0)))
            state.start_group(color, normal)
            for change in group.listed_changes:  # a glColor or glNormal in the list before the group
                state.immediate(change)
        if state.array_state(call):
            continue
        name = call.name
        if name == "glBegin":
            state.begin = (call.no, int(call.args["mode"]))
            state.vertices = []
            continue
        if name == "glEnd" and state.begin is not None:
            no, mode = state.begin
            state.begin = None
            if group is not None:
                group.primitives.append(_primitive(no, mode, state.vertices))
            continue
        if state.begin is not None and name.startswith(("glMaterial", "glLight", "glColorMaterial")):
            if group is not None:
                _note(group, _("{name} inside glBegin/glEnd (call {call}) is not carried: the object has the state "
                               "at its glBegin").format(name=name, call=call.no))
            continue
        if state.immediate(call):
            continue
        if name in _DRAW_CALLS:
            if group is None:
                continue
            if name in ("glMultiDrawArrays", "glMultiDrawElements") or name.endswith("Instanced"):
                _note(group, _("{name} is not read: its draws are left out").format(name=name))
                continue
            indices = state.draw_indices(call)
            if indices is None:
                continue
            got = state._array_vertices(indices)
            if got is None:
                _note(group, _("{name} (call {call}) with no vertex array enabled draws nothing").format(name=name,
                                                                                              call=call.no))
                continue
            group.primitives.append(Primitive(call.no, int(call.args["mode"]), *got, source=name))
    for problem in state.problems:
        if groups:
            _note(groups[0], problem)


def _primitive(no: int, mode: int, vertices: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> Primitive:
    if not vertices:
        return Primitive(no, mode, np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 4)))
    positions, normals, colors = (np.array([v[k] for v in vertices]) for k in range(3))
    return Primitive(no, mode, positions, normals, colors)


def group_title(group: DrawGroup) -> str:
    """How an object imported from `group` is named: its draw calls as the program made them, and where,
    "glDrawElements(GL_TRIANGLE_STRIP) ×12, call 43"."""
    kinds: list[str] = []
    for primitive in group.primitives:
        text = f"{primitive.source}({MODE_NAMES.get(primitive.mode, hex(primitive.mode))})"
        if text not in kinds:
            kinds.append(text)
    count = len(group.primitives)
    shown = " + ".join(kinds[:2]) + (" + …" if len(kinds) > 2 else "")
    return f"{shown}{f' ×{count}' if count > 1 else ''}, call {group.first_call}"


def _note(group: DrawGroup, line: str) -> None:
    if line not in group.problems:
        group.problems.append(line)
