"""A challenge's pictures (app/core/challenges.py), drawn by the app's renderer: the Challenges view, the worksheet
and `lighting-lab challenge --check` see the same pixels."""

from __future__ import annotations

import numpy as np

from app.core import challenges
from app.core.lighting import Equation
from app.core.model import Scene
from app.core.state import Lens
from app.gpu.figures import Figures

MARK_RADIUS = 7  # the marked point's ring, in pixels
MARK_COLOUR = (255, 64, 200)


def drawer(figures: Figures, size: tuple[int, int] = challenges.PICTURE_SIZE) -> challenges.Pictures:
    """challenges.Pictures by `figures`: (scene, equation) → (H, W, 3) uint8 at `size`."""

    def draw(scene: Scene, equation: Equation) -> np.ndarray:
        return figures.image(scene, size, Lens(show_lights=False, equation=equation))

    return draw


def marked(picture: np.ndarray, centre: tuple[float, float]) -> np.ndarray:
    """`picture` with a ring around `centre` (x, y): predict's marked point."""
    result = picture.copy()
    height, width = result.shape[:2]
    ys, xs = np.mgrid[0:height, 0:width]
    distance = np.hypot(xs + 0.5 - centre[0], ys + 0.5 - centre[1])
    ring = (distance >= MARK_RADIUS - 1.5) & (distance <= MARK_RADIUS + 1.0)
    result[ring] = MARK_COLOUR
    return result


def render(figures: Figures, challenge: challenges.Challenge, size: tuple[int, int] = challenges.PICTURE_SIZE,
           answer: dict[str, float] | None = None) -> list[tuple[str, np.ndarray]]:
    """Each picture of the challenge with its label (challenges.pictures_of), predict's with its point marked."""
    draw = drawer(figures, size)
    result = []
    for picture in challenges.pictures_of(challenge, answer):
        pixels = draw(picture.scene, picture.equation)
        if challenge.kind == "predict":
            pixels = marked(pixels, challenges.point_pixel(challenge, size))
        result.append((picture.label, pixels))
    return result
