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
