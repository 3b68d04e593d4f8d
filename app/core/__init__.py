"""The pure core: the scene and its rules, the equation in numpy, cameras, meshes, presets, the lab's state.

Nothing here imports moderngl, glfw or imgui_bundle (tests/test_project.py checks it).
"""
