"""The renderer draws straight into a caller's framebuffer that has a stencil buffer (no scene
target, no copy) and through its own target into one without: the same pixels either way."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL

from s25d.io.archive import load_document
from s25d.model.interpolate import interpolate_view
from s25d.plugin_host.manager import load_effects
from s25d.render.gl.objects import Framebuffer, Renderbuffer
from s25d.render.gl.targets import stencil_bits
from s25d.render.renderer import Renderer, fit_camera
from s25d.resources import sample

pytestmark = pytest.mark.gl


def _framebuffer(width: int, height: int, stencil: int | None) -> Framebuffer:
    framebuffer = Framebuffer()
    framebuffer.attach_renderbuffer(GL.GL_COLOR_ATTACHMENT0, Renderbuffer(GL.GL_RGBA8, width, height))
    if stencil is not None:
        attachment = GL.GL_DEPTH_STENCIL_ATTACHMENT if stencil == GL.GL_DEPTH24_STENCIL8 else GL.GL_STENCIL_ATTACHMENT
        framebuffer.attach_renderbuffer(attachment, Renderbuffer(stencil, width, height))
    framebuffer.check("test framebuffer")
    return framebuffer


def _pixels(framebuffer: Framebuffer, width: int, height: int) -> np.ndarray:
    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, framebuffer.id)
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    raw = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, 0)
    return np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 4).copy()


def test_stencil_bits_of_framebuffers(gl):
    for stencil, bits in ((None, 0), (GL.GL_STENCIL_INDEX8, 8), (GL.GL_DEPTH24_STENCIL8, 8)):
        framebuffer = _framebuffer(16, 16, stencil)
        try:
            assert stencil_bits(framebuffer.id) == bits
        finally:
            framebuffer.release()


def test_direct_and_copied_frames_are_the_same_picture(gl):
    doc = load_document(sample("bunny.s25d"))
    effects = load_effects(disable="third-party")
    width, height = 300, 360
    renderer = Renderer(effects, samples=1)
    framebuffers = {name: _framebuffer(width, height, stencil) for name, stencil in
                    (("stencil", GL.GL_STENCIL_INDEX8), ("packed", GL.GL_DEPTH24_STENCIL8), ("none", None))}
    try:
        view = interpolate_view(doc, 0.0, 0.0)
        renderer.render(doc, view, fit_camera(view, width, height), framebuffer=framebuffers["stencil"].id)
        assert renderer._target is None, "a framebuffer with a stencil buffer is drawn into directly"
        for pitch, yaw in ((0.0, 0.0), (15.0, 40.0), (-25.0, 160.0)):
            view = interpolate_view(doc, pitch, yaw)
            camera = fit_camera(view, width, height)
            pictures = {}
            for name, framebuffer in framebuffers.items():
                renderer.render(doc, view, camera, framebuffer=framebuffer.id, time=0.25)
                pictures[name] = _pixels(framebuffer, width, height)
            assert renderer._target is not None, "the framebuffer without stencil went through the scene target"
            assert (pictures["none"][..., 3] > 0).mean() > 0.1
            assert np.array_equal(pictures["none"], pictures["stencil"])
            assert np.array_equal(pictures["none"], pictures["packed"])
    finally:
        for framebuffer in framebuffers.values():
            framebuffer.release()
        renderer.release()


def test_a_render_reports_progress_per_batch_and_stops_when_asked(gl):
    from s25d.render.renderer import RenderCancelled

    doc = load_document(sample("bunny.s25d"))
    renderer = Renderer(load_effects(disable="third-party"), samples=1)
    framebuffer = _framebuffer(200, 240, GL.GL_STENCIL_INDEX8)
    try:
        view = interpolate_view(doc, 10.0, 30.0)
        camera = fit_camera(view, 200, 240)
        steps: list[tuple[int, int]] = []
        renderer.render(doc, view, camera, framebuffer=framebuffer.id, progress=lambda d, t: steps.append((d, t)) or True)
        whole = _pixels(framebuffer, 200, 240)
        total = steps[-1][1]
        assert [d for d, _ in steps] == list(range(1, total + 1)) and total >= 4
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        with pytest.raises(RenderCancelled):
            renderer.render(doc, view, camera, framebuffer=framebuffer.id, progress=lambda d, t: d < 2)
        assert int(GL.glGetIntegerv(GL.GL_FRAMEBUFFER_BINDING)) == framebuffer.id, "state given back after a cancel"
        renderer.render(doc, view, camera, framebuffer=framebuffer.id)
        assert np.array_equal(_pixels(framebuffer, 200, 240), whole), "the next frame is whole again"
    finally:
        framebuffer.release()
        renderer.release()
