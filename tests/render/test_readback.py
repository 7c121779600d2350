"""The one readback (render/gl/readback.py) and the one un-premultiply (render/cpu/pixels.py)."""
from __future__ import annotations

import numpy as np
import pytest

from s25d.render.cpu.pixels import unpremultiply


def test_unpremultiply_is_round_of_channel_times_255_over_alpha_for_every_pair():
    alpha, channel = np.meshgrid(np.arange(256), np.arange(256), indexing="ij")
    valid = channel <= alpha  # every premultiplied (alpha, channel) pair
    image = np.stack([channel, channel // 2, channel, alpha], axis=-1)[valid].astype(np.uint8)
    a = image[:, 3:4].astype(np.float64)
    expected = np.where(a > 0, np.round(image[:, :3] * 255.0 / np.maximum(a, 1)), 0).astype(np.uint8)
    out = unpremultiply(image)
    assert np.array_equal(out[:, :3], expected)
    assert np.array_equal(out[:, 3], image[:, 3]), "alpha is kept"
    assert out[np.argmax(image[:, 3] == 128)].tolist()[:3] == [0, 0, 0]


@pytest.mark.gl
def test_readback_reads_straight_alpha_top_row_first(gl):
    from s25d.render.gl import GL
    from s25d.render.gl.objects import live_objects
    from s25d.render.gl.readback import Readback

    before = live_objects()
    readback = Readback(5, 3)
    try:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, readback.framebuffer)
        GL.glViewport(0, 0, 5, 3)
        GL.glClearColor(0.4, 0.2, 0.0, 0.5)  # premultiplied: straight (0.8, 0.4, 0, 0.5)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(0, 0, 5, 1)  # the bottom row
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        raw, image = readback.pixels(), readback.read()
        assert raw.shape == image.shape == (3, 5, 4)
        assert raw[0, 0].tolist() == [0, 0, 0, 0] and image[2, 0].tolist() == [0, 0, 0, 0], "row 0 of the file is the top"
        assert raw[2, 0, 3] in (127, 128)
        assert np.abs(image[0, 0].astype(int) - [204, 102, 0, raw[2, 0, 3]]).max() <= 2
    finally:
        readback.release()
    assert live_objects() == before
