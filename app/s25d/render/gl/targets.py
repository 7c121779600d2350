"""Offscreen render targets and anti-aliasing by ordered-grid supersampling.

Anti-aliasing: the scene is drawn at k times the resolution in each direction (k*k samples
per pixel, ``samples`` = 4 gives k = 2) into a single-sample RGBA8 + depth24/stencil8
target, then box-filtered down into the caller's framebuffer by one full-screen pass.
Stencil-then-cover is exact per sample, so edges get k*k + 1 coverage levels. We measured
Mesa llvmpipe's MSAA at 10-30 times the cost of a single-sample frame (its rasteriser
takes a slow path per sample), while 2x2 supersampling costs about 4 times the fragment
work, which llvmpipe spreads over every core; on a real GPU either is cheap.
"""
from __future__ import annotations

import ctypes
import math

from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_3_0 as _raw30  # noqa: N811 - PyOpenGL's raw module

from s25d.render.gl.objects import Framebuffer, Program, Renderbuffer, Texture, VertexArray
from s25d.render.gl.programs import build_program
from s25d.render.gl.state import get_integer

SCENE_UNIT = 0


def supersampling_factor(samples: int) -> int:
    """Samples per pixel to the factor per axis: 0 or 1 -> 1, 4 -> 2, 9 -> 3, 16 -> 4 (at most 4)."""
    if samples <= 1:
        return 1
    return max(1, min(4, int(math.ceil(math.sqrt(samples) - 1e-9))))


class _SizedFramebuffer:
    """What both targets share: a framebuffer of a fixed size that owns its attachments."""

    width: int
    height: int
    framebuffer: Framebuffer

    @property
    def id(self) -> int:
        return self.framebuffer.id

    def matches(self, width: int, height: int) -> bool:
        return (self.width, self.height) == (width, height)

    def release(self) -> None:
        self.framebuffer.release()


class MultisampleTarget(_SizedFramebuffer):
    """A multisampled colour + depth/stencil framebuffer, resolved by a blit."""

    def __init__(self, width: int, height: int, samples: int) -> None:
        self.width = width
        self.height = height
        self.samples = samples
        self.framebuffer = Framebuffer()
        self.framebuffer.attach_renderbuffer(GL.GL_COLOR_ATTACHMENT0, Renderbuffer(GL.GL_RGBA8, width, height, samples))
        self.framebuffer.attach_renderbuffer(
            GL.GL_DEPTH_STENCIL_ATTACHMENT, Renderbuffer(GL.GL_DEPTH24_STENCIL8, width, height, samples)
        )
        self.framebuffer.check(f"multisampled target {width}x{height}x{samples}")



class RenderTarget(_SizedFramebuffer):
    """A colour texture + depth/stencil framebuffer of a given size."""

    def __init__(self, width: int, height: int) -> None:
        self.width = width
        self.height = height
        self.color = Texture(GL.GL_TEXTURE_2D)
        self.color.bind(SCENE_UNIT)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        self.framebuffer = Framebuffer()
        self.framebuffer.attach_texture(GL.GL_COLOR_ATTACHMENT0, self.color)
        # Stencil only: the passes use no depth test, and a byte a pixel where a packed depth and
        # stencil buffer takes four is less memory for the rasteriser to touch every frame.
        self.framebuffer.attach_renderbuffer(GL.GL_STENCIL_ATTACHMENT, Renderbuffer(GL.GL_STENCIL_INDEX8, width, height))
        self.framebuffer.check(f"render target {width}x{height}")



class Downsampler:
    """Box-filters a (supersampled) target into a framebuffer, k x k texels per pixel.

    A drawing pass rather than a blit, also at k = 1: a blit may not write into a
    multisampled framebuffer, and Qt's widget framebuffer may be one.
    """

    def __init__(self) -> None:
        self.program: Program = build_program("downsample", {"vert": "core/sphere.vert", "frag": "core/downsample.frag"})
        self.vao = VertexArray()
        self.program.use()
        GL.glUniform1i(self.program.location("u_scene"), SCENE_UNIT)

    def resolve(self, source: RenderTarget, factor: int, framebuffer: int) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        GL.glViewport(0, 0, source.width // factor, source.height // factor)
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_STENCIL_TEST)
        self.program.use()
        GL.glUniform1i(self.program.location("u_factor"), factor)
        source.color.bind(SCENE_UNIT)
        self.vao.bind()
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)

    def release(self) -> None:
        self.program.release()
        self.vao.release()


_ATTACHMENT_PARAMETER = (ctypes.c_int * 1)()


def stencil_bits(framebuffer: int) -> int:
    """The stencil bits of ``framebuffer`` (0 or an FBO id; it is bound to GL_DRAW_FRAMEBUFFER),
    0 when it has no stencil buffer; asked without raising a GL error either way."""
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, framebuffer)
    attachment = GL.GL_STENCIL if framebuffer == 0 else GL.GL_STENCIL_ATTACHMENT
    query = _raw30.glGetFramebufferAttachmentParameteriv
    query(GL.GL_DRAW_FRAMEBUFFER, attachment, GL.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, _ATTACHMENT_PARAMETER)
    if _ATTACHMENT_PARAMETER[0] == GL.GL_NONE:
        return 0
    query(GL.GL_DRAW_FRAMEBUFFER, attachment, GL.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, _ATTACHMENT_PARAMETER)
    return int(_ATTACHMENT_PARAMETER[0])


def is_multisampled(framebuffer: int) -> bool:
    """Whether ``framebuffer`` (0 or an FBO id) has sample buffers, which a blit may not write."""
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, framebuffer)
    return get_integer(GL.GL_SAMPLE_BUFFERS) != 0


def blit_into(source: RenderTarget | MultisampleTarget, framebuffer: int) -> None:
    """Copy (and resolve) the colour of ``source`` into a single-sample ``framebuffer`` of its size."""
    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, source.id)
    GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, framebuffer)
    GL.glBlitFramebuffer(
        0, 0, source.width, source.height, 0, 0, source.width, source.height, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST
    )
