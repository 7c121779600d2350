"""Thin owners of GL objects: buffers, vertex arrays, textures, renderbuffers, framebuffers, programs.

Every object is created by an owner that calls ``release()`` when it goes; ``LIVE`` counts the
objects alive per kind so a test can check that 1000 renders leave nothing behind. Nothing
here deletes in ``__del__``: GL calls need the right context current, and only the owner knows.
"""
from __future__ import annotations

import ctypes
from collections import Counter

import numpy as np
from OpenGL import GL

from s25d.errors import S25DError
from s25d.render.gl import fast

LIVE: Counter[str] = Counter()


def live_objects() -> int:
    """How many GL objects created through this module are alive now."""
    return sum(LIVE.values())


def check_gl(where: str) -> None:
    """Raise if the GL error flag is set (called after each pass when S25D_GL_DEBUG is on)."""
    error = GL.glGetError()
    if error != GL.GL_NO_ERROR:
        raise S25DError(f"OpenGL error 0x{int(error):04x} after {where}")


class Buffer:
    """A buffer object that grows as needed; ``upload`` replaces its content in one call."""

    def __init__(self, target: int = GL.GL_ARRAY_BUFFER, usage: int = GL.GL_STREAM_DRAW) -> None:
        self.target = target
        self.usage = usage
        self.id = int(GL.glGenBuffers(1))
        self.capacity = 0
        LIVE["buffer"] += 1

    def upload(self, data: np.ndarray) -> None:
        data = np.ascontiguousarray(data)
        GL.glBindBuffer(self.target, self.id)
        if data.nbytes > self.capacity:
            self.capacity = max(data.nbytes, 2 * self.capacity, 256)
            GL.glBufferData(self.target, self.capacity, None, self.usage)
        if data.nbytes:
            fast.glBufferSubData(self.target, 0, data.nbytes, data)

    def release(self) -> None:
        if self.id:
            GL.glDeleteBuffers(1, [self.id])
            self.id = 0
            LIVE["buffer"] -= 1


class VertexArray:
    """A vertex array object; ``attribute`` describes float or int attributes of a bound buffer."""

    def __init__(self) -> None:
        self.id = int(GL.glGenVertexArrays(1))
        LIVE["vertex_array"] += 1

    def bind(self) -> None:
        GL.glBindVertexArray(self.id)

    def attribute(self, buffer: Buffer, index: int, size: int, stride: int, offset: int, integer: bool = False) -> None:
        GL.glBindVertexArray(self.id)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer.id)
        GL.glEnableVertexAttribArray(index)
        if integer:
            GL.glVertexAttribIPointer(index, size, GL.GL_INT, stride, ctypes.c_void_p(offset))
        else:
            GL.glVertexAttribPointer(index, size, GL.GL_FLOAT, GL.GL_FALSE, stride, ctypes.c_void_p(offset))

    def release(self) -> None:
        if self.id:
            GL.glDeleteVertexArrays(1, [self.id])
            self.id = 0
            LIVE["vertex_array"] -= 1


class Texture:
    """A texture name of some target (2D, 2D multisample, buffer)."""

    def __init__(self, target: int = GL.GL_TEXTURE_2D) -> None:
        self.target = target
        self.id = int(GL.glGenTextures(1))
        LIVE["texture"] += 1

    def bind(self, unit: int) -> None:
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        GL.glBindTexture(self.target, self.id)

    def release(self) -> None:
        if self.id:
            GL.glDeleteTextures(1, [self.id])
            self.id = 0
            LIVE["texture"] -= 1


class TextureBuffer:
    """A buffer texture (TBO) of RGBA32F texels: the per-frame contour samples of every part."""

    def __init__(self) -> None:
        self.buffer = Buffer(GL.GL_TEXTURE_BUFFER, GL.GL_STREAM_DRAW)
        self.texture = Texture(GL.GL_TEXTURE_BUFFER)
        self._attached_capacity = -1

    def upload(self, texels: np.ndarray) -> None:
        """Replace the content with ``texels`` (K, 4) float32, in one buffer update."""
        data = np.ascontiguousarray(texels, dtype=np.float32)
        if data.size == 0:
            data = np.zeros((1, 4), np.float32)
        self.buffer.upload(data)
        if self._attached_capacity != self.buffer.capacity:
            GL.glBindTexture(GL.GL_TEXTURE_BUFFER, self.texture.id)
            GL.glTexBuffer(GL.GL_TEXTURE_BUFFER, GL.GL_RGBA32F, self.buffer.id)
            self._attached_capacity = self.buffer.capacity

    def bind(self, unit: int) -> None:
        self.texture.bind(unit)

    def release(self) -> None:
        self.texture.release()
        self.buffer.release()


class Renderbuffer:
    """Renderbuffer storage, multisampled when ``samples`` > 0."""

    def __init__(self, internal_format: int, width: int, height: int, samples: int = 0) -> None:
        self.id = int(GL.glGenRenderbuffers(1))
        LIVE["renderbuffer"] += 1
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, self.id)
        if samples > 0:
            GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, samples, internal_format, width, height)
        else:
            GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, internal_format, width, height)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, 0)

    def release(self) -> None:
        if self.id:
            GL.glDeleteRenderbuffers(1, [self.id])
            self.id = 0
            LIVE["renderbuffer"] -= 1


class Framebuffer:
    """A framebuffer object; attachments are owned (and released) with it."""

    def __init__(self) -> None:
        self.id = int(GL.glGenFramebuffers(1))
        LIVE["framebuffer"] += 1
        self.owned: list[Renderbuffer | Texture] = []

    def attach_renderbuffer(self, attachment: int, renderbuffer: Renderbuffer) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, attachment, GL.GL_RENDERBUFFER, renderbuffer.id)
        self.owned.append(renderbuffer)

    def attach_texture(self, attachment: int, texture: Texture) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        GL.glFramebufferTexture2D(GL.GL_FRAMEBUFFER, attachment, texture.target, texture.id, 0)
        self.owned.append(texture)

    def check(self, what: str) -> None:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, self.id)
        status = GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER)
        if status != GL.GL_FRAMEBUFFER_COMPLETE:
            raise S25DError(f"{what}: framebuffer incomplete (0x{int(status):04x})")

    def release(self) -> None:
        for item in self.owned:
            item.release()
        self.owned = []
        if self.id:
            GL.glDeleteFramebuffers(1, [self.id])
            self.id = 0
            LIVE["framebuffer"] -= 1


class Program:
    """A linked program with cached uniform locations."""

    def __init__(self, program_id: int, label: str) -> None:
        self.id = program_id
        self.label = label
        self._locations: dict[str, int] = {}
        LIVE["program"] += 1

    def use(self) -> None:
        GL.glUseProgram(self.id)

    def location(self, name: str) -> int:
        """The uniform's location (-1 when the driver optimised it away), looked up once."""
        loc = self._locations.get(name)
        if loc is None:
            loc = int(GL.glGetUniformLocation(self.id, name))
            self._locations[name] = loc
        return loc

    def release(self) -> None:
        if self.id:
            GL.glDeleteProgram(self.id)
            self.id = 0
            LIVE["program"] -= 1
