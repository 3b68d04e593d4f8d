"""Where the viewport draws each enabled light: a sphere, an arrow or a cone, placed in world space.

Pure core: must not import moderngl, glfw or imgui_bundle. Matrices are (4, 4) float64, column vectors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from app.core.camera import cross, light_in_world_space
from app.core.model import Light, Scene

FloatArray = NDArray[np.float64]
MarkerKind = Literal["point", "directional", "spot"]

POINT_RADIUS = 0.08  # world units; the objects fit the unit sphere
ARROW_LENGTH = 0.6
ARROW_DISTANCE = 1.3  # a directional light's arrow ends this far from the origin, pointing at it
CONE_HEIGHT = 0.4
MAX_CONE_HALF_ANGLE_DEG = 80.0
# An arrow seen nearly end-on (within END_ON_DEG of the line of sight) is a disc in the middle of the object
# that looks like a highlight: light_markers draws none, and the viewport draws the light as ⊙ or ⊗ instead.
END_ON_DEG = 15.0
END_ON_COSINE = math.cos(math.radians(END_ON_DEG))


@dataclass(frozen=True)
class Marker:
    index: int  # i of GL_LIGHTi
    kind: MarkerKind
    model: FloatArray  # (4, 4) marker mesh → world
    color: tuple[float, float, float]  # the light's diffuse colour, clamped to [0, 1]
    position_world: FloatArray  # (3,) where the gizmo sits: the light, or the arrow's tail


def frame_pointing_along(direction: FloatArray) -> FloatArray:
    """(3, 3) rotation that maps −z onto the unit vector along `direction`."""
    z_axis = -direction / np.linalg.norm(direction)
    helper = np.array([0.0, 1.0, 0.0]) if abs(z_axis[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    x_axis = cross(helper, z_axis)
    x_axis /= np.linalg.norm(x_axis)
    y_axis = cross(z_axis, x_axis)
    return np.column_stack([x_axis, y_axis, z_axis])


def _transform(rotation: FloatArray, scale: FloatArray, origin: FloatArray) -> FloatArray:
    model = np.identity(4)
    model[:3, :3] = rotation * scale  # rotation @ diag(scale): column j times scale[j]
    model[:3, 3] = origin
    return model


def swatch_color(light: Light) -> tuple[float, float, float]:
    """The colour a light's marker and legend swatch are drawn in: its d_cli, clamped to [0, 1]."""
    r, g, b = (min(max(float(c), 0.0), 1.0) for c in light.diffuse[:3])
    return r, g, b


@dataclass(frozen=True)
class Anchor:
    """Where a light is shown, for the viewport's labels and its off-screen and end-on markers."""

    index: int  # i of GL_LIGHTi
    kind: MarkerKind
    position_world: FloatArray  # (3,) the light's point, or a directional light's arrow tail
    end_on: bool  # a directional light whose arrow is seen end-on (light_markers leaves it out)
    toward_viewer: bool  # a directional light whose light travels towards the viewer (⊙), not away (⊗)


def _travel(position_world: FloatArray) -> FloatArray:
    """(3,) unit: the way a directional light's light travels, −P.xyz (world space)."""
    return -position_world[:3] / np.linalg.norm(position_world[:3])


def light_anchors(scene: Scene, view: FloatArray) -> list[Anchor]:
    """An anchor per enabled light, end-on arrows included: what the viewport labels and keeps in sight."""
    anchors = []
    inverse = np.linalg.inv(view)
    for index, light in enumerate(scene.lights):
        if not light.enabled:
            continue
        position, _ = light_in_world_space(light, view, inverse)
        if position[3] == 0.0:
            travel = _travel(position)
            along_sight = float(view[2, :3] @ travel)  # the eye looks along −z: > 0 means towards the eye
            anchors.append(Anchor(index, "directional", -travel * (ARROW_DISTANCE + ARROW_LENGTH),
                                  abs(along_sight) > END_ON_COSINE, along_sight > 0.0))
        else:
            anchors.append(Anchor(index, "spot" if light.is_spot else "point", position[:3] / position[3], False,
                                  False))
    return anchors


def light_numbers(indices: list[int] | tuple[int, ...]) -> str:
    """The label of lights drawn at one place: "L3", "L0,1", "L0–L7" (one run of three or more), "L0–2,5"."""
    numbers = sorted(set(indices))
    runs: list[list[int]] = []
    for number in numbers:
        if runs and number == runs[-1][-1] + 1:
            runs[-1].append(number)
        else:
            runs.append([number])
    if len(runs) == 1 and len(runs[0]) >= 3:
        return f"L{runs[0][0]}–L{runs[0][-1]}"
    pieces = [f"{run[0]}–{run[-1]}" if len(run) >= 3 else ",".join(map(str, run)) for run in runs]
    return "L" + ",".join(pieces)


def brightness(light: Light) -> float:
    """How bright a light's marker colour is (its clamped d_cli's mean): of lights drawn at one place, the brightest
    is drawn, so GL's white headlight is not hidden under the black GL_LIGHT1–7 at the same default place."""
    return sum(swatch_color(light)) / 3.0


@dataclass(frozen=True)
class Place:
    """Lights shown at one place (GL's defaults put all eight directional lights at (0, 0, 1, 0)): one sign, all
    their numbers."""

    anchor: Anchor  # the brightest light's, which is drawn
    indices: tuple[int, ...]  # every light there, in order

    @property
    def label(self) -> str:
        return light_numbers(self.indices)


def light_places(scene: Scene, view: FloatArray) -> list[Place]:
    """light_anchors, with the lights that are shown at the same place (and in the same way) as one Place."""
    places: dict[tuple[object, ...], list[Anchor]] = {}
    for anchor in light_anchors(scene, view):
        key = (anchor.kind == "directional", anchor.end_on, anchor.toward_viewer,
               *np.round(anchor.position_world, 6).tolist())
        places.setdefault(key, []).append(anchor)
    return [Place(max(anchors, key=lambda a: (brightness(scene.lights[a.index]), -a.index)),
                  tuple(a.index for a in anchors)) for anchors in places.values()]


def light_markers(scene: Scene, view: FloatArray) -> list[Marker]:
    """A marker per enabled light: point light → sphere, spot light → cone at the light along its spot
    direction opening by its cutoff, directional light → arrow along the direction light travels (none
    when the arrow would be seen end-on). Lights whose markers would be the same shape at the same place are
    one marker, in the brightest one's colour (the depth test would keep the first drawn, whatever its colour)."""
    markers: list[Marker] = []
    inverse = np.linalg.inv(view)
    for index, light in enumerate(scene.lights):
        if not light.enabled:
            continue
        color = swatch_color(light)
        position, spot_direction = light_in_world_space(light, view, inverse)
        if position[3] == 0.0:
            travel = _travel(position)
            if abs(float(view[2, :3] @ travel)) > END_ON_COSINE:
                continue
            tail = -travel * (ARROW_DISTANCE + ARROW_LENGTH)
            model = _transform(frame_pointing_along(travel), np.full(3, ARROW_LENGTH), tail)
            markers.append(Marker(index, "directional", model, color, tail))
            continue
        point = position[:3] / position[3]
        if light.is_spot:
            half_angle = math.radians(min(light.spot_cutoff, MAX_CONE_HALF_ANGLE_DEG))
            radius = CONE_HEIGHT * math.tan(half_angle)
            scale = np.array([radius, radius, CONE_HEIGHT])
            model = _transform(frame_pointing_along(spot_direction), scale, point)
            markers.append(Marker(index, "spot", model, color, point))
        else:
            model = _transform(np.identity(3), np.full(3, POINT_RADIUS), point)
            markers.append(Marker(index, "point", model, color, point))
    return _one_per_place(scene, markers)


def _one_per_place(scene: Scene, markers: list[Marker]) -> list[Marker]:
    kept: dict[tuple[object, ...], Marker] = {}
    for marker in markers:
        key = (marker.kind, *np.round(marker.model, 9).ravel().tolist())
        other = kept.get(key)
        if other is None or brightness(scene.lights[marker.index]) > brightness(scene.lights[other.index]):
            kept[key] = marker
    return list(kept.values())
