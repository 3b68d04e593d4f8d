"""Scripting API: presets to and from scenes, as `app.presets.load/loads/save/dumps` and `PresetError`.

The code lives in app/core/presets.py; this name stays for scripts and notebooks.
"""

from app.core.presets import PresetError, dumps, load, loads, save

__all__ = ["PresetError", "dumps", "load", "loads", "save"]
