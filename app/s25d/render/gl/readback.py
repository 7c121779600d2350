"""Frames read back from the GPU: one offscreen framebuffer kind for every headless reader.

A single-sample RGBA8 colour and a depth/stencil renderbuffer (``objects.Framebuffer``), the
size of the final image: the renderer draws straight into it (it has a stencil) or resolves its
supersampled or multisampled scene into it. ``render_image``, the exports and the benchmark
all read their pixels through it, whatever context is current (the headless EGL one, an
editor thread's own).
"""
from __future__ import annotations

import numpy as np

from s25d.render.cpu.pixels import unpremultiply
from s25d.render.gl import GL
from s25d.render.gl.objects import Framebuffer, Renderbuffer


class Readback:
    """A width x height framebuffer to draw a frame into and read it from; released by its owner."""

    def __init__(self, width: int, height: int, what: str = "readback") -> None:
        self.width, self.height = width, height
        self.target = Framebuffer()
        try:
            self.target.attach_renderbuffer(GL.GL_COLOR_ATTACHMENT0, Renderbuffer(GL.GL_RGBA8, width, height))
            self.target.attach_renderbuffer(GL.GL_DEPTH_STENCIL_ATTACHMENT,
                                            Renderbuffer(GL.GL_DEPTH24_STENCIL8, width, height))
            self.target.check(f"{what} {width}x{height}")
        except BaseException:
            self.release()
            raise
        finally:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)

    @property
    def framebuffer(self) -> int:
        """The framebuffer object's id, what ``Renderer.draw`` is given."""
        return self.target.id

    def pixels(self) -> np.ndarray:
        """The pixels as drawn: (H, W, 4) uint8, premultiplied, row 0 at the bottom."""
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self.target.id)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        raw = GL.glReadPixels(0, 0, self.width, self.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, 0)
        return np.frombuffer(raw, dtype=np.uint8).reshape(self.height, self.width, 4)

    def read(self) -> np.ndarray:
        """The image: (H, W, 4) uint8, straight alpha, top row first (as PNG files hold it)."""
        return unpremultiply(self.pixels()[::-1])

    def release(self) -> None:
        self.target.release()
