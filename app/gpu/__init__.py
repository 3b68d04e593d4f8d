"""The GPU layer: the renderer and its passes, the uniform packing, the headless context.

It owns every GL object; it imports the core, never the UI (tests/test_project.py checks it).
"""
