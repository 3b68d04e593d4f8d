"""Lighting Lab: the OpenGL 1.x/2.1 fixed-function lighting equation, term by term."""

__version__ = "0.1.0"
