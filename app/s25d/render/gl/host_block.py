"""The host uniform block (shaders/lib/host.glsl) as a GL buffer, uploaded once per frame.

Every program reads lights, time, view rotation, viewport and grid settings from this one
block at binding 0 (render/cpu/host_block.py packs it), so switching programs costs no uniform calls.
"""
from __future__ import annotations

import numpy as np
from OpenGL import GL

from s25d.render.cpu.host_block import BLOCK_BINDING
from s25d.render.gl.objects import Buffer


class HostBlock:
    """The uniform buffer behind ``S25DHost``."""

    def __init__(self) -> None:
        self.buffer = Buffer(GL.GL_UNIFORM_BUFFER, GL.GL_DYNAMIC_DRAW)

    def upload(self, data: np.ndarray) -> None:
        self.buffer.upload(data)
        GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, BLOCK_BINDING, self.buffer.id)

    def release(self) -> None:
        self.buffer.release()
