"""Tier 3: app/gpu/uniforms.py packs the LightingState block where the driver reads it.

The driver is asked, for each linked lighting program, which members the block has and at which byte
offset and of which type each lies (glGetActiveUniformsiv); the numpy layout must agree member by
member, and the bytes for a scene must hold that scene's values at the driver's offsets.
"""

from __future__ import annotations

import ctypes
import ctypes.util

import numpy as np
import pytest

from app.core.lighting import NO_SPOT, eye_space_lights
from app.core.model import Scene, opengl_defaults
from app.gpu.renderer import Renderer
from app.gpu.uniforms import LIGHTING_STATE, block_members, lighting_block

pytestmark = pytest.mark.gl

GL_ACTIVE_UNIFORMS = 0x8B86
GL_UNIFORM_TYPE = 0x8A37
GL_UNIFORM_BLOCK_INDEX = 0x8A3A
GL_UNIFORM_OFFSET = 0x8A3B
GL_TYPES = {0x1406: ("<f4", ()), 0x8B51: ("<f4", (3,)), 0x8B52: ("<f4", (4,)), 0x1404: ("<i4", ()),
            0x8B56: ("<u4", ())}  # GL_FLOAT, GL_FLOAT_VEC3, GL_FLOAT_VEC4, GL_INT, GL_BOOL


def gl_library() -> ctypes.CDLL:
    """The GL entry points; glvnd's libOpenGL sends each call to the thread's current context (moderngl's)."""
    name = ctypes.util.find_library("OpenGL") or ctypes.util.find_library("GL")
    if name is None:
        pytest.skip("no libOpenGL or libGL to ask the driver for the block's layout")
    return ctypes.CDLL(name)


def driver_members(program_glo: int, block_index: int) -> dict[str, tuple[int, np.dtype]]:
    """The block's members as the driver reports them for the linked program: name → (offset, dtype)."""
    gl = gl_library()
    count = ctypes.c_int()
    gl.glGetProgramiv(program_glo, GL_ACTIVE_UNIFORMS, ctypes.byref(count))
    indices = (ctypes.c_uint * count.value)(*range(count.value))
    values = {}
    for parameter in (GL_UNIFORM_BLOCK_INDEX, GL_UNIFORM_OFFSET, GL_UNIFORM_TYPE):
        out = (ctypes.c_int * count.value)()
        gl.glGetActiveUniformsiv(program_glo, count.value, indices, parameter, out)
        values[parameter] = list(out)
    members = {}
    name = ctypes.create_string_buffer(256)
    for index in range(count.value):
        if values[GL_UNIFORM_BLOCK_INDEX][index] != block_index:
            continue
        gl.glGetActiveUniformName(program_glo, index, len(name), None, name)
        members[name.value.decode()] = (values[GL_UNIFORM_OFFSET][index],
                                        np.dtype(GL_TYPES[values[GL_UNIFORM_TYPE][index]]))
    return members


@pytest.mark.parametrize("shading", ["per_vertex", "per_fragment"])
def test_every_member_lies_at_the_offset_and_type_the_driver_reports(renderer: Renderer, shading: str) -> None:
    program = renderer.programs[shading]
    block = program["LightingState"]
    reported = driver_members(program.glo, block.index)
    assert len(reported) == 5 * 2 + 4 + 1 + 10 * 8  # two materials, the light model, the count, 8 lights
    assert block_members() == reported
    assert LIGHTING_STATE.itemsize == block.size  # GL_UNIFORM_BLOCK_DATA_SIZE


def a_scene() -> Scene:
    """Every member a different value, so that a member written into its neighbour's bytes shows."""
    scene = opengl_defaults()
    scene.material.front.shininess = 17.0
    scene.material.back.emission = [0.1, 0.2, 0.3, 0.4]
    scene.light_model.ambient = [0.5, 0.6, 0.7, 0.8]
    scene.light_model.two_side = True
    scene.light_model.color_control = "separate_specular_color"
    for index in (3, 6):
        light = scene.lights[index]
        light.enabled = True
        light.position = [1.0, 2.0, 4.0, 2.0]
        light.spot_direction = [0.0, 0.0, -2.0]
        light.spot_cutoff = 60.0 if index == 6 else 180.0
        light.spot_exponent = float(index)
        light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation = 0.25, 0.5, float(index)
    return scene


def test_the_block_holds_the_scene_at_the_driver_offsets(renderer: Renderer) -> None:
    program = renderer.programs["per_fragment"]
    reported = driver_members(program.glo, program["LightingState"].index)
    scene = a_scene()
    data = lighting_block(scene, np.identity(4))

    def at(name: str) -> np.ndarray:
        offset, kind = reported[name]
        return np.frombuffer(data, dtype=kind, count=1, offset=offset)[0]

    assert at("front_material.shininess") == 17.0
    assert np.allclose(at("back_material.emission"), [0.1, 0.2, 0.3, 0.4])
    assert np.allclose(at("light_model.ambient"), [0.5, 0.6, 0.7, 0.8])
    assert (at("light_model.local_viewer"), at("light_model.two_side"),
            at("light_model.separate_specular_color")) == (0, 1, 1)
    assert at("light_count") == 3  # GL_LIGHT0, 3 and 6, packed into slots 0, 1, 2
    eye_lights = eye_space_lights(scene, np.identity(4))
    for slot, index in ((1, 3), (2, 6)):
        assert np.allclose(at(f"lights[{slot}].position"), [0.5, 1.0, 2.0, 1.0])
        assert np.allclose(at(f"lights[{slot}].spot_direction"), [0.0, 0.0, -1.0])
        assert at(f"lights[{slot}].spot_exponent") == float(index)
        assert (at(f"lights[{slot}].constant_attenuation"), at(f"lights[{slot}].linear_attenuation"),
                at(f"lights[{slot}].quadratic_attenuation")) == (0.25, 0.5, float(index))
    assert at("lights[1].spot_cos_cutoff") == NO_SPOT
    assert at("lights[2].spot_cos_cutoff") == pytest.approx(eye_lights[2].spot_cos_cutoff) == pytest.approx(0.5)
    assert not np.frombuffer(data, np.uint8, offset=reported["lights[3].ambient"][0]).any()  # unused slots: 0
