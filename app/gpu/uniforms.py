"""The `LightingState` uniform block of shaders/lighting.glsl as bytes, packed by member name.

Each GLSL struct is mirrored by a numpy structured dtype whose field offsets follow std140's rules (GL 3.3
core spec §2.11.4, "Standard Uniform Block Layout"); the block is filled field by field, by the names the
GLSL gives its members. tests/test_uniforms.py checks every offset against what the driver reports.
"""

from __future__ import annotations

import struct

import numpy as np

from app.core import gl_parameters
from app.core.lighting import EyeLight, eye_space_lights
from app.core.model import MAX_LIGHTS, Material, Materials, Scene

# std140 base alignment and size in bytes of the GLSL types the block uses, and their numpy layout.
# A bool is stored as a 4-byte integer, any non-zero value meaning true.
_BASIC_TYPES: dict[str, tuple[int, int, np.dtype]] = {
    "float": (4, 4, np.dtype("<f4")),
    "int": (4, 4, np.dtype("<i4")),
    "bool": (4, 4, np.dtype("<u4")),
    "vec3": (16, 12, np.dtype(("<f4", (3,)))),
    "vec4": (16, 16, np.dtype(("<f4", (4,)))),
}
_STRUCT_ALIGNMENT = 16  # a struct, and an array of structs, is aligned as a vec4


def _round_up(offset: int, alignment: int) -> int:
    return -(-offset // alignment) * alignment


def std140_struct(members: list[tuple[str, str | np.dtype] | tuple[str, np.dtype, int]]) -> np.dtype:
    """A structured dtype laid out as std140 lays out a GLSL struct (or block) with these members.

    members: (name, type), or (name, struct, length) for an array of structs; a type is a name in
    _BASIC_TYPES or a dtype from this function (a nested struct). The size is rounded up to a vec4, as a
    struct's is, so an array of these dtypes has std140's stride.
    """
    names, formats, offsets = [], [], []
    offset = 0
    for name, kind, *length in members:
        if isinstance(kind, str):
            alignment, size, layout = _BASIC_TYPES[kind]
        else:
            alignment, size, layout = _STRUCT_ALIGNMENT, kind.itemsize, kind
        if length:
            layout = np.dtype((kind, tuple(length)))
            size *= length[0]
        offset = _round_up(offset, alignment)
        names.append(name)
        formats.append(layout)
        offsets.append(offset)
        offset += size
    return np.dtype({"names": names, "formats": formats, "offsets": offsets,
                     "itemsize": _round_up(offset, _STRUCT_ALIGNMENT)})


MATERIAL_STATE = std140_struct([
    ("emission", "vec4"),  # e_cm
    ("ambient", "vec4"),  # a_cm
    ("diffuse", "vec4"),  # d_cm
    ("specular", "vec4"),  # s_cm
    ("shininess", "float"),  # s_rm
])
LIGHT_STATE = std140_struct([
    ("ambient", "vec4"),  # a_cli
    ("diffuse", "vec4"),  # d_cli
    ("specular", "vec4"),  # s_cli
    ("position", "vec4"),  # P_pli, eye space, dehomogenised
    ("spot_direction", "vec3"),  # ŝ_dli, unit, eye space
    ("spot_exponent", "float"),  # s_rli
    ("constant_attenuation", "float"),  # k_0i
    ("linear_attenuation", "float"),  # k_1i
    ("quadratic_attenuation", "float"),  # k_2i
    ("spot_cos_cutoff", "float"),  # cos(c_rli), NO_SPOT for c_rli = 180
])
LIGHT_MODEL_STATE = std140_struct([
    ("ambient", "vec4"),  # a_cs
    ("local_viewer", "bool"),  # v_bs
    ("two_side", "bool"),  # t_bs
    ("separate_specular_color", "bool"),  # c_es = SEPARATE_SPECULAR_COLOR
])
LIGHTING_STATE = std140_struct([
    ("front_material", MATERIAL_STATE),
    ("back_material", MATERIAL_STATE),
    ("light_model", LIGHT_MODEL_STATE),
    ("light_count", "int"),
    ("lights", LIGHT_STATE, MAX_LIGHTS),
])


def block_members(layout: np.dtype = LIGHTING_STATE, prefix: str = "") -> dict[str, tuple[int, np.dtype]]:
    """Every basic-typed member, by the name GL gives it (`lights[2].spot_exponent`), with its byte
    offset (what glGetActiveUniformsiv(GL_UNIFORM_OFFSET) reports) and its dtype."""
    members = {}
    for name, (field, offset, *_) in (layout.fields or {}).items():  # (dtype, offset[, title])
        if field.fields is not None:  # a struct
            for inner, (inner_offset, kind) in block_members(field, f"{prefix}{name}.").items():
                members[inner] = (offset + inner_offset, kind)
        elif field.base.fields is not None:  # an array of structs
            for index in range(field.shape[0]):
                element = offset + index * field.base.itemsize
                for inner, (inner_offset, kind) in block_members(field.base, f"{prefix}{name}[{index}].").items():
                    members[inner] = (element + inner_offset, kind)
        else:  # a scalar, or a vector (a subarray of floats)
            members[prefix + name] = (offset, field)
    return members


def _packer(layout: np.dtype) -> struct.Struct:
    """A `struct` packer of one std140 struct of basic members laid out as `layout`: its members' values in
    declaration order, the padding between them skipped ("<4f4f4f4f3ffffff" for a LightState)."""
    parts, end = ["<"], 0
    assert layout.fields is not None, "a struct's dtype"
    for name in layout.names or ():
        kind, offset = layout.fields[name][:2]
        padding = f"{offset - end}x" if offset > end else ""
        parts.append(f"{padding}{kind.shape[0] if kind.shape else ''}{kind.base.char}")
        end = offset + kind.itemsize
    return struct.Struct("".join(parts))


_MEMBERS = block_members()  # "lights[2].spot_exponent" → (byte offset, dtype)
_MATERIAL = _packer(MATERIAL_STATE)
_LIGHT_MODEL = _packer(LIGHT_MODEL_STATE)
_LIGHT = _packer(LIGHT_STATE)


def _put(block: bytearray, packer: struct.Struct, name: str, layout: np.dtype, values: dict[str, object]) -> None:
    """Write the struct `name` (`lights[2]`) of the block from its members' values by name (layout's names)."""
    flat: list[object] = []
    for member in layout.names or ():
        value = values[member]
        if isinstance(value, (list, tuple, np.ndarray)):  # a vector
            flat.extend(value)
        else:
            flat.append(value)
    assert layout.names, "a struct's dtype"
    offset = _MEMBERS[f"{name}.{layout.names[0]}"][0]
    packer.pack_into(block, offset, *flat)


def _table_members(owner: gl_parameters.Owner, layout: np.dtype) -> tuple[str, ...]:
    """The members of struct `layout` that are GL parameters of gl_parameters' table: a member is named as the
    parameter's scene attribute, and takes the scene's value as it is."""
    return tuple(key for key in gl_parameters.keys(owner) if key in (layout.names or ()))


_MATERIAL_MEMBERS = _table_members("material", MATERIAL_STATE)  # all five
_LIGHT_MEMBERS = _table_members("light", LIGHT_STATE)  # a_cli … k_2i; c_rli goes in as its cosine
_LIGHT_MODEL_MEMBERS = _table_members("light_model", LIGHT_MODEL_STATE)  # a_cs, v_bs, t_bs; c_es as a bool


def _by_table(members: tuple[str, ...], source: object) -> dict[str, object]:
    return {key: getattr(source, key) for key in members}


def _fill_material(block: bytearray, name: str, material: Material) -> None:
    _put(block, _MATERIAL, name, MATERIAL_STATE, _by_table(_MATERIAL_MEMBERS, material))


def lighting_block(scene: Scene, view: np.ndarray, eye_lights: list[EyeLight] | None = None) -> bytes:
    """The std140 bytes of the `LightingState` uniform block for `scene` seen through `view` (4, 4); the slots
    of lights that are not enabled stay 0.

    eye_lights: eye_space_lights(scene, view), where the caller has them already. Written struct by struct with
    `struct` (the renderer calls this every frame: a tenth of the time of filling the structured array).
    """
    block = bytearray(LIGHTING_STATE.itemsize)
    _fill_material(block, "front_material", scene.material.front)
    _fill_material(block, "back_material", scene.material.back)
    model = scene.light_model
    _put(block, _LIGHT_MODEL, "light_model", LIGHT_MODEL_STATE, {
        **_by_table(_LIGHT_MODEL_MEMBERS, model),
        "separate_specular_color": model.color_control == "separate_specular_color"})
    if eye_lights is None:
        eye_lights = eye_space_lights(scene, view)
    struct.pack_into("<i", block, _MEMBERS["light_count"][0], len(eye_lights))
    for slot, eye_light in enumerate(eye_lights):
        light = eye_light.light
        _put(block, _LIGHT, f"lights[{slot}]", LIGHT_STATE, {
            **_by_table(_LIGHT_MEMBERS, light),
            # placed in eye space (position dehomogenised, direction unit) and the cutoff as its cosine
            "position": eye_light.position, "spot_direction": eye_light.spot_direction,
            "spot_cos_cutoff": eye_light.spot_cos_cutoff})
    return bytes(block)


def with_materials(block: bytes, materials: Materials) -> bytes:
    """`block` (a lighting_block) with `materials`' front and back in place of its own: the block of another
    object of the same scene, whose light model and lights are the same: about 5 µs, where lighting_block takes
    20 µs with one light and 70 µs with eight."""
    edited = bytearray(block)
    _fill_material(edited, "front_material", materials.front)
    _fill_material(edited, "back_material", materials.back)
    return bytes(edited)
