"""The `LightingState` uniform block of shaders/lighting.glsl as bytes, packed by member name.

Each GLSL struct is mirrored by a numpy structured dtype whose field offsets follow std140's rules (GL 3.3
core spec §2.11.4, "Standard Uniform Block Layout"); the block is filled field by field, by the names the
GLSL gives its members. tests/test_uniforms.py checks every offset against what the driver reports.
"""

from __future__ import annotations

import struct

import numpy as np

from app.core.lighting import EyeLight, eye_space_lights
from app.core.model import MAX_LIGHTS, Material, Scene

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


def _struct_format(kind: np.dtype) -> str:
    """The `struct` format of a basic member: "<4f" for a vec4, "<I" for a bool."""
    return f"<{kind.shape[0] if kind.shape else ''}{kind.base.char}"


# name → (byte offset, struct format) of every basic member: lighting_block writes them by name.
_PACKING = {name: (offset, _struct_format(kind)) for name, (offset, kind) in block_members().items()}


def _put(block: bytearray, name: str, *values: float) -> None:
    """Write member `name` (`lights[2].spot_exponent`) of the block: its float32, int or bool value(s)."""
    offset, layout = _PACKING[name]
    struct.pack_into(layout, block, offset, *values)


def _fill_material(block: bytearray, name: str, material: Material) -> None:
    _put(block, f"{name}.emission", *material.emission)
    _put(block, f"{name}.ambient", *material.ambient)
    _put(block, f"{name}.diffuse", *material.diffuse)
    _put(block, f"{name}.specular", *material.specular)
    _put(block, f"{name}.shininess", material.shininess)


def lighting_block(scene: Scene, view: np.ndarray, eye_lights: list[EyeLight] | None = None) -> bytes:
    """The std140 bytes of the `LightingState` uniform block for `scene` seen through `view` (4, 4); the slots
    of lights that are not enabled stay 0.

    eye_lights: eye_space_lights(scene, view), where the caller has them already. Written member by member with
    `struct` (the renderer calls this every frame: a tenth of the time of filling the structured array).
    """
    block = bytearray(LIGHTING_STATE.itemsize)
    _fill_material(block, "front_material", scene.material.front)
    _fill_material(block, "back_material", scene.material.back)
    model = scene.light_model
    _put(block, "light_model.ambient", *model.ambient)
    _put(block, "light_model.local_viewer", model.local_viewer)
    _put(block, "light_model.two_side", model.two_side)
    _put(block, "light_model.separate_specular_color", model.color_control == "separate_specular_color")
    if eye_lights is None:
        eye_lights = eye_space_lights(scene, view)
    _put(block, "light_count", len(eye_lights))
    for slot, eye_light in enumerate(eye_lights):
        light, state = eye_light.light, f"lights[{slot}]"
        _put(block, f"{state}.ambient", *light.ambient)
        _put(block, f"{state}.diffuse", *light.diffuse)
        _put(block, f"{state}.specular", *light.specular)
        _put(block, f"{state}.position", *eye_light.position)
        _put(block, f"{state}.spot_direction", *eye_light.spot_direction)
        _put(block, f"{state}.spot_exponent", light.spot_exponent)
        _put(block, f"{state}.constant_attenuation", light.constant_attenuation)
        _put(block, f"{state}.linear_attenuation", light.linear_attenuation)
        _put(block, f"{state}.quadratic_attenuation", light.quadratic_attenuation)
        _put(block, f"{state}.spot_cos_cutoff", eye_light.spot_cos_cutoff)
    return bytes(block)
