"""What differs between two scenes, parameter by parameter, named by the preset's field paths (lights[0].diffuse):
the list beside the A/B compare figure.

Pure core: must not import moderngl, glfw or imgui_bundle.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from app.core.model import Scene, SceneObject

NOT_COMPARED = ("name", "notes")  # words about the scene, not what is drawn


@dataclass(frozen=True)
class Difference:
    """One parameter that differs: its path as a preset names it, and its value in A and in B."""

    path: str  # e.g. "lights[0].diffuse", "material.front.shininess", "light_model.local_viewer"
    a: object
    b: object

    def text(self) -> str:
        """`path: A → B`, numbers as short as they are exact to 4 places."""
        return f"{self.path}: {_short(self.a)} → {_short(self.b)}"


def scene_differences(a: Scene, b: Scene, skip: tuple[str, ...] = NOT_COMPARED) -> list[Difference]:
    """Every leaf parameter (a number, flag, word or colour) whose value differs between `a` and `b`, in the
    scenes' field order; a colour or vector counts as one parameter. Top-level fields in `skip` are left out."""
    found: list[Difference] = []
    alone = len(a.objects) == 1 == len(b.objects)
    if alone:  # a scene of one object, named as a version 1–3 preset names its fields
        _compare(a.material, b.material, "material", found)
    for item in dataclasses.fields(a):
        if item.name not in skip and item.name != "folder" and not (alone and item.name == "objects"):
            _compare(getattr(a, item.name), getattr(b, item.name), item.name, found)
    if alone:
        for item in dataclasses.fields(a.objects[0]):
            if item.name != "material":
                _compare(getattr(a.objects[0], item.name), getattr(b.objects[0], item.name), item.name, found)
        found = [dataclasses.replace(difference, path=_ONE_OBJECT_PATHS.get(difference.path, difference.path))
                 for difference in found]
    return found


_ONE_OBJECT_PATHS = {"shape.kind": "view.object", "shape.tessellation": "view.tessellation"}


def _compare(a: object, b: object, path: str, found: list[Difference]) -> None:
    if dataclasses.is_dataclass(a) and dataclasses.is_dataclass(b) and not isinstance(a, type):
        for item in dataclasses.fields(a):
            _compare(getattr(a, item.name), getattr(b, item.name), f"{path}.{item.name}", found)
    elif isinstance(a, list) and isinstance(b, list) and a and dataclasses.is_dataclass(a[0]):
        for index in range(max(len(a), len(b))):
            if index >= len(a) or index >= len(b):
                found.append(Difference(f"{path}[{index}]", a[index] if index < len(a) else None,
                                        b[index] if index < len(b) else None))
            else:
                _compare(a[index], b[index], f"{path}[{index}]", found)
    elif a != b:
        found.append(Difference(path, a, b))


def _short(value: object) -> str:
    if isinstance(value, bool) or value is None:
        return str(value).lower() if isinstance(value, bool) else "—"
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return "(" + ", ".join(_short(item) for item in value) + ")"
    if isinstance(value, SceneObject):  # an object one scene has and the other not: named, not spelled out
        return value.name or value.shape.call or value.shape.kind
    return str(value)
