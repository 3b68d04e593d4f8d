"""Headless rendering through EGL (no display needed): scenes to pixel arrays and PNG files."""

from __future__ import annotations

import io
import os
from collections.abc import Iterator
from contextlib import contextmanager

import moderngl
import numpy as np

from app.core.files import atomic_write_bytes
from app.core.model import Scene
from app.gpu.renderer import GL_VERSION_REQUIRED, Renderer, RendererError


def create_headless_context() -> moderngl.Context:
    """A standalone OpenGL 3.3 core context through EGL (Mesa llvmpipe is enough)."""
    try:
        return moderngl.create_standalone_context(require=GL_VERSION_REQUIRED, backend="egl")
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


def render_image(renderer: Renderer, scene: Scene, size: tuple[int, int], shading: str | None = None) -> np.ndarray:
    """The scene rendered at size (width, height): an (height, width, 3) uint8 RGB array, top row first.

    The pixels are the clamped lit colours quantised to 8 bits, with no gamma step.
    """
    target = renderer.create_target(size)
    try:
        renderer.render(scene, target.framebuffer, shading)
        return target.read_rgb()
    finally:
        renderer.release_target(target)


def write_png(pixels: np.ndarray, path: str | os.PathLike[str]) -> None:
    """Write an (H, W, 3) uint8 array as an RGB PNG, atomically."""
    from PIL import Image

    encoded = io.BytesIO()
    Image.fromarray(pixels, mode="RGB").save(encoded, format="PNG")
    atomic_write_bytes(path, encoded.getvalue())
