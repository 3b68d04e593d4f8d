"""Headless rendering through EGL (no display needed): scenes to pixel arrays and PNG files."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import moderngl
import numpy as np

from app.core.camera import fitted_size
from app.core.figure_images import framed, quantize
from app.core.model import Scene, Shading
from app.core.state import Lens
from app.gpu.renderer import GL_VERSION_REQUIRED, Renderer, RendererError


def create_headless_context() -> moderngl.Context:
    """A standalone OpenGL 3.3 core context through EGL (Mesa llvmpipe is enough)."""
    try:
        # moderngl's stub types each of **settings as a dict; backend="egl" is its documented use
        return moderngl.create_standalone_context(require=GL_VERSION_REQUIRED, backend="egl")  # type: ignore[arg-type]
    except Exception as error:  # moderngl raises bare Exceptions for a missing EGL or GL version
        reason = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
        raise RendererError(
            f"no OpenGL 3.3 context through EGL ({reason}); install Mesa's EGL and DRI drivers "
            "(Debian: apt install libegl1 libegl-mesa0 libgl1-mesa-dri)") from error


@contextmanager
def headless_renderer() -> Iterator[Renderer]:
    """A Renderer on a fresh headless context; both are released on exit."""
    ctx = create_headless_context()
    try:
        with Renderer(ctx) as renderer:
            yield renderer
    finally:
        ctx.release()


def render_image(renderer: Renderer, scene: Scene, size: tuple[int, int], shading: Shading | None = None
                 ) -> np.ndarray:
    """A figure of the scene at size (width, height), in its own shading or `shading`: an (height, width, 3)
    uint8 RGB array, top row first.

    The pixels are the clamped lit colours quantised to 8 bits, with no gamma step. A scene with a viewport (a
    program's window) of another shape is drawn at the viewport's aspect ratio, centred, with the background
    around it: its projection's numbers hold for that window's shape (camera.fitted_size).
    """
    fitted = fitted_size(size, scene.camera.viewport)
    target = renderer.create_target(fitted)
    try:
        renderer.render(scene, target.framebuffer, Lens(show_lights=False, shading=shading))
        picture = target.read_rgb()
    finally:
        renderer.release_target(target)
    return framed(picture, size, quantize(np.asarray(scene.view.background[:3])))
