"""The GL state a frame changes, saved before it and given back after it.

The editor paints QPainter overlays into the same context right after ``Renderer.render``;
Qt's GL paint engine assumes the bindings it did not make are zero and keeps its own
capabilities only when they are as it left them (a bound array buffer made its overlays
vanish). So a frame ends with every binding it touched back at zero (vertex array, array,
element, uniform, texture and transform-feedback buffers, program, the textures of the
units it used, active unit 0) and the capabilities, blend function, masks, clear colour,
framebuffer and viewport as the caller had them. Capturing costs a few ``glGet`` calls.
"""
from __future__ import annotations

import ctypes
from dataclasses import dataclass

from OpenGL import GL
from OpenGL.raw.GL.VERSION import GL_1_0 as _raw  # noqa: N811 - PyOpenGL's raw module

CAPABILITIES = (GL.GL_BLEND, GL.GL_STENCIL_TEST, GL.GL_DEPTH_TEST, GL.GL_SCISSOR_TEST, GL.GL_CULL_FACE)
BLEND_FUNC = (GL.GL_BLEND_SRC_RGB, GL.GL_BLEND_DST_RGB, GL.GL_BLEND_SRC_ALPHA, GL.GL_BLEND_DST_ALPHA)
ZEROED_BUFFERS = (
    GL.GL_ARRAY_BUFFER, GL.GL_ELEMENT_ARRAY_BUFFER, GL.GL_UNIFORM_BUFFER, GL.GL_TEXTURE_BUFFER,
    GL.GL_TRANSFORM_FEEDBACK_BUFFER, GL.GL_PIXEL_UNPACK_BUFFER, GL.GL_PIXEL_PACK_BUFFER,
)


_INTS = (ctypes.c_int * 4)()
_FLOATS = (ctypes.c_float * 4)()
_BOOLS = (ctypes.c_ubyte * 4)()


def get_integers(name: int, count: int = 1) -> tuple[int, ...]:
    """``glGetIntegerv`` through PyOpenGL's raw entry point into a reused buffer: about 0.7 us
    where the wrapped call, which allocates its result array, costs about 11 (a frame reads a
    dozen of these)."""
    _raw.glGetIntegerv(name, _INTS)
    return tuple(_INTS[:count])


def get_integer(name: int) -> int:
    _raw.glGetIntegerv(name, _INTS)
    return int(_INTS[0])


def get_floats(name: int, count: int = 4) -> tuple[float, ...]:
    _raw.glGetFloatv(name, _FLOATS)
    return tuple(float(v) for v in _FLOATS[:count])


def get_booleans(name: int, count: int = 1) -> tuple[bool, ...]:
    _raw.glGetBooleanv(name, _BOOLS)
    return tuple(bool(v) for v in _BOOLS[:count])


@dataclass
class SavedState:
    """What ``restore`` gives back (bindings are zeroed, not saved: Qt expects zero)."""

    viewport: tuple[int, int, int, int]
    enabled: tuple[bool, ...]
    blend_func: tuple[int, ...]
    color_mask: tuple[bool, ...]
    depth_mask: bool
    stencil_mask: int
    clear_color: tuple[float, ...]
    unpack_alignment: int

    @classmethod
    def capture(cls) -> SavedState:
        return cls(
            viewport=get_integers(GL.GL_VIEWPORT, 4),  # type: ignore[arg-type]
            enabled=tuple(bool(_raw.glIsEnabled(cap)) for cap in CAPABILITIES),
            blend_func=tuple(get_integer(name) for name in BLEND_FUNC),
            color_mask=get_booleans(GL.GL_COLOR_WRITEMASK, 4),
            depth_mask=get_booleans(GL.GL_DEPTH_WRITEMASK)[0],
            stencil_mask=get_integer(GL.GL_STENCIL_WRITEMASK) & 0xFF,
            clear_color=get_floats(GL.GL_COLOR_CLEAR_VALUE),
            unpack_alignment=get_integer(GL.GL_UNPACK_ALIGNMENT),
        )

    def restore(self, framebuffer: int, texture_units: int) -> None:
        """Bind ``framebuffer`` and give back everything else; ``texture_units`` units (from 0)
        get their 2D and buffer textures unbound."""
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
        GL.glViewport(*self.viewport)
        GL.glUseProgram(0)
        GL.glBindVertexArray(0)
        GL.glBindTransformFeedback(GL.GL_TRANSFORM_FEEDBACK, 0)
        for target in ZEROED_BUFFERS:
            GL.glBindBuffer(target, 0)
        for unit in reversed(range(texture_units)):
            GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
            GL.glBindTexture(GL.GL_TEXTURE_2D, 0)
            GL.glBindTexture(GL.GL_TEXTURE_BUFFER, 0)
        GL.glActiveTexture(GL.GL_TEXTURE0)
        for cap, on in zip(CAPABILITIES, self.enabled):
            (GL.glEnable if on else GL.glDisable)(cap)
        GL.glBlendFuncSeparate(*self.blend_func)
        GL.glColorMask(*self.color_mask)
        GL.glDepthMask(self.depth_mask)
        GL.glStencilMask(self.stencil_mask)
        GL.glStencilFunc(GL.GL_ALWAYS, 0, 0xFF)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_KEEP)
        GL.glClearColor(*self.clear_color)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, self.unpack_alignment)
        GL.glPatchParameteri(GL.GL_PATCH_VERTICES, 3)
