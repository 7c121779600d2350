"""s25d.render.gl.fast: the array-taking GL calls without PyOpenGL's conversion, seen by the benchmark."""
from __future__ import annotations

import numpy as np
import pytest

pytestmark = pytest.mark.gl


def test_buffer_sub_data_writes_the_array(gl):
    from OpenGL import GL

    from s25d.render.gl import fast
    from s25d.render.gl.objects import Buffer

    buffer = Buffer()
    try:
        data = np.arange(1000, dtype=np.float32) * 0.5
        buffer.upload(data)  # through fast.glBufferSubData
        back = np.empty_like(data)
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, buffer.id)
        read = fast._entry("glGetBufferSubData", fast._BUFFER_SUB_DATA)  # the same C signature
        read(GL.GL_ARRAY_BUFFER, 0, back.nbytes, back.ctypes.data)
        np.testing.assert_array_equal(back, data)
        with pytest.raises(ValueError, match="contiguous"):
            fast.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, 8, data[::2])
        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, 0)
    finally:
        buffer.release()


def test_the_call_profile_times_the_fast_calls_by_name(gl):
    from OpenGL import GL

    from s25d.bench.callprofile import gl_calls_timed
    from s25d.render.gl import fast
    from s25d.render.gl.objects import Buffer

    buffer = Buffer()
    try:
        with gl_calls_timed() as tally:
            buffer.upload(np.ones(16, dtype=np.float32))
        assert tally.calls["upload"] >= 1  # glBufferSubData counted as an upload
        with pytest.raises(ValueError, match="drawcount"):
            fast.glMultiDrawArrays(GL.GL_TRIANGLES, np.zeros(1), np.zeros(1), 2)
    finally:
        buffer.release()


def test_multi_draw_takes_c_int_arrays_as_numpy_arrays(gl):
    """The same stencil counts through C int arrays and through int32 arrays: one picture."""
    from OpenGL import GL

    from s25d.render.gl import fast
    from s25d.render.gl.objects import Buffer, Program, VertexArray
    from s25d.render.gl.program import StageSource, link_program

    program = Program(link_program({
        "vert": StageSource("fans.vert", "#version 420 core\nlayout(location = 0) in vec2 a_px;\n"
                                         "void main() { gl_Position = vec4(a_px / 16.0 - 1.0, 0.0, 1.0); }\n"),
        "frag": StageSource("fans.frag", "#version 420 core\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n"),
    }, "test: fans"), "test: fans")
    buffer, vao = Buffer(), VertexArray()
    fbo, rb = GL.glGenFramebuffers(1), GL.glGenRenderbuffers(1)
    try:
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH24_STENCIL8, 32, 32)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_STENCIL_ATTACHMENT, GL.GL_RENDERBUFFER, rb)
        quad = [[2, 2], [14, 2], [14, 14], [2, 14]]
        buffer.upload(np.array(quad + [[p[0] + 16, p[1] + 16] for p in quad], dtype=np.float32))
        vao.attribute(buffer, 0, 2, 8, 0)
        program.use()
        vao.bind()
        GL.glViewport(0, 0, 32, 32)
        GL.glEnable(GL.GL_STENCIL_TEST)
        GL.glStencilFunc(GL.GL_ALWAYS, 0, 0xFF)
        GL.glStencilOp(GL.GL_KEEP, GL.GL_KEEP, GL.GL_INCR)
        pictures = []
        for first, count in ((fast.int_array([0, 4]), fast.int_array([4, 4])),
                             (np.array([0, 4], np.int32), np.array([4, 4], np.int32))):
            GL.glClearStencil(0)
            GL.glClear(GL.GL_STENCIL_BUFFER_BIT)
            fast.glMultiDrawArrays(GL.GL_TRIANGLE_FAN, first, count, 2)
            data = GL.glReadPixels(0, 0, 32, 32, GL.GL_STENCIL_INDEX, GL.GL_UNSIGNED_BYTE)
            pictures.append(np.frombuffer(data, np.uint8).copy())
        assert pictures[0].sum() > 0, "the fans marked the stencil"
        np.testing.assert_array_equal(pictures[0], pictures[1])
        with pytest.raises(ValueError, match="drawcount"):
            fast.glMultiDrawArrays(GL.GL_TRIANGLE_FAN, fast.int_array([0]), fast.int_array([4]), 2)
    finally:
        GL.glDisable(GL.GL_STENCIL_TEST)
        GL.glBindVertexArray(0)
        GL.glUseProgram(0)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(1, [rb])
        vao.release()
        buffer.release()
        program.release()
