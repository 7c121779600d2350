"""The offscreen framebuffer the benchmark hands the renderer, as the editor's viewport would.

A single-sampled RGBA8 + depth/stencil framebuffer standing in for the editor's window surface:
it has a stencil buffer, so the renderer draws straight into it (no scene target, no copy), as it
does into the editor's single-sampled QOpenGLWindow.
"""
from __future__ import annotations

import numpy as np

from s25d.render.gl import platform as _platform  # noqa: F401
from OpenGL import GL

from s25d.bench.machine import BenchError


class OffscreenTarget:
    """A width x height framebuffer object with colour and depth/stencil renderbuffers."""

    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self._renderbuffers = [int(rb) for rb in GL.glGenRenderbuffers(2)]
        self.fbo = int(GL.glGenFramebuffers(1))
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.fbo)
        for renderbuffer, fmt, point in zip(
            self._renderbuffers,
            (GL.GL_RGBA8, GL.GL_DEPTH24_STENCIL8),
            (GL.GL_COLOR_ATTACHMENT0, GL.GL_DEPTH_STENCIL_ATTACHMENT),
        ):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, fmt, width, height)
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, point, GL.GL_RENDERBUFFER, renderbuffer)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            self.release()
            raise BenchError(f"--size: offscreen framebuffer {width}x{height} incomplete (0x{int(status):x})")

    def pixels(self) -> np.ndarray:
        """The framebuffer's RGBA8 pixels, row 0 at the bottom (for checks, not for timing)."""
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self.fbo)
        data = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, 0)
        return np.frombuffer(data, dtype=np.uint8).reshape(self.height, self.width, 4)

    def release(self) -> None:
        if self.fbo:
            GL.glDeleteFramebuffers(1, [self.fbo])
            GL.glDeleteRenderbuffers(len(self._renderbuffers), self._renderbuffers)
            self.fbo, self._renderbuffers = 0, []
