"""Tier 1: shaders/lighting.glsl and app/core/lighting.py are twins, function for function and name for name.

Every function the GLSL defines has a numpy function of the same name, and every public numpy function
is a GLSL twin unless it is listed below as numpy-only, with the reason. The GLSL state's members are
named as the scene's fields they come from.
"""

from __future__ import annotations

import dataclasses
import inspect
import re

from app.core import lighting
from app.core.model import Light, LightModel, Material
from app.core.resources import shaders_dir

# Numpy functions with no GLSL function of the same name, and why.
NUMPY_ONLY = {
    "evaluate": "the public entry: the face's material and normal (the GLSL does it in each main), then "
                "lit_colors and color_sum",
    "eye_space_lights": "the renderer runs it on the CPU and uploads the result (app/gpu/uniforms.py)",
    "dehomogenize": "part of eye_space_lights",
    "cos_cutoff": "part of eye_space_lights",
    "material_for": "the face's material; the GLSL mains pass front_material or back_material",
    "light_terms": "the body of lit_colors' loop over the lights, a function to return each light's terms",
    "rgb": "a colour's first three components; GLSL writes .rgb",
    "dot": "GLSL's built-in dot, row by row",
    "evaluate_object": "evaluate from object space: the modelview and (M⁻¹)ᵀ the vertex shaders apply",
    "used_normals": "scaled_normal with the scene's rule and f, for the probe; the GLSL mains call scaled_normal",
    "tracked_face": "whether ColorMaterial tracks the face's material; a variant's COLOR_MATERIAL_FRONT/BACK",
}

TOP_LEVEL_FUNCTION = re.compile(r"^\w+ (\w+)\(", re.MULTILINE)
STRUCT = re.compile(r"^struct (\w+) \{(.*?)^\};", re.MULTILINE | re.DOTALL)
MEMBER = re.compile(r"^\s+\w+ (\w+);", re.MULTILINE)


def glsl_source() -> str:
    return (shaders_dir() / "lighting.glsl").read_text(encoding="utf-8")


def glsl_functions() -> set[str]:
    return set(TOP_LEVEL_FUNCTION.findall(glsl_source()))


def numpy_functions() -> set[str]:
    return {name for name, function in inspect.getmembers(lighting, inspect.isfunction)
            if function.__module__ == lighting.__name__ and not name.startswith("_")}


def glsl_struct_members() -> dict[str, list[str]]:
    return {name: MEMBER.findall(body) for name, body in STRUCT.findall(glsl_source())}


def test_the_parser_finds_the_glsl_functions() -> None:
    assert {"safe_normalize", "light_vector", "spot_factor", "lit_colors", "color_sum"} <= glsl_functions()
    assert "main" not in glsl_functions() and "LightingState" not in glsl_functions()


def test_every_glsl_function_has_a_numpy_twin_of_the_same_name() -> None:
    assert glsl_functions() - numpy_functions() == set()


def test_every_numpy_function_is_a_glsl_twin_or_listed_as_numpy_only() -> None:
    assert numpy_functions() - NUMPY_ONLY.keys() == glsl_functions()
    assert NUMPY_ONLY.keys() <= numpy_functions(), "a listed numpy-only function no longer exists"


def test_the_glsl_state_is_named_as_the_scene_fields_it_holds() -> None:
    structs = glsl_struct_members()
    assert structs.keys() == {"MaterialState", "LightState", "LightModelState"}
    assert structs["MaterialState"] == [field.name for field in dataclasses.fields(Material)]
    # A light in eye space: its position and spot direction transformed, its cutoff as a cosine.
    eye_light = {field.name for field in dataclasses.fields(lighting.EyeLight)}
    assert set(structs["LightState"]) <= {field.name for field in dataclasses.fields(Light)} | eye_light
    # c_es is GL's enum color_control; the GLSL holds whether it is SEPARATE_SPECULAR_COLOR.
    light_model = {field.name for field in dataclasses.fields(LightModel)} | {"separate_specular_color"}
    assert set(structs["LightModelState"]) <= light_model


def test_one_name_means_one_quantity_in_light_terms() -> None:
    """n_dot_vp / n_dot_h are the unclamped dot products (GLSL locals and parameters); the clamped n⊙VP_pli
    and n⊙ĥ_i that LightTerms reports are n_odot_vp / n_odot_h."""
    fields = {field.name for field in dataclasses.fields(lighting.LightTerms)}
    assert {"n_odot_vp", "n_odot_h"} <= fields and not {"n_dot_vp", "n_dot_h"} & fields
    for name in ("diffuse_factor", "specular_switch", "specular_factor"):
        assert "n_dot_vp" in inspect.signature(getattr(lighting, name)).parameters
