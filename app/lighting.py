"""Scripting API: the lighting equation in numpy, as `app.lighting.evaluate(scene, positions, normals)`.

The code lives in app/core/lighting.py; this name stays for scripts and notebooks.
"""

from app.core.lighting import LightingResult, LightTerms, color_sum, evaluate, eye_space_lights, lit_colors

__all__ = ["LightTerms", "LightingResult", "color_sum", "evaluate", "eye_space_lights", "lit_colors"]
