"""The offscreen framebuffer the benchmark hands the renderer, as the editor's viewport would.

A single-sampled RGBA8 + depth/stencil framebuffer (render/gl/readback.py, the one every headless
reader uses) standing in for the editor's window surface: it has a stencil buffer, so the
renderer draws straight into it (no scene target, no copy), as it does into the editor's
single-sampled QOpenGLWindow.
"""
from __future__ import annotations

from s25d.bench.machine import BenchError
from s25d.errors import S25DError
from s25d.render.gl.readback import Readback


def offscreen_target(width: int, height: int) -> Readback:
    """A width x height framebuffer for the benchmark; BenchError naming ``--size`` if incomplete."""
    try:
        return Readback(width, height, "--size: offscreen framebuffer")
    except S25DError as error:
        raise BenchError(str(error)) from error
