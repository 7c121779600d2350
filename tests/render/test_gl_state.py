"""Renderer.render gives the GL state back as Qt's paint engine expects it (QPainter overlays
are painted into the same context right after a frame)."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL

from render_shapes import circle, document, rect, shape, view
from s25d.model.document import Material, Stroke
from s25d.render.cpu.camera import Camera
from s25d.render.renderer import Renderer

pytestmark = pytest.mark.gl

CAM = Camera((0.0, 0.0), 1.0, 160, 120)
BINDINGS = {
    "vertex array": GL.GL_VERTEX_ARRAY_BINDING, "array buffer": GL.GL_ARRAY_BUFFER_BINDING,
    "element buffer": GL.GL_ELEMENT_ARRAY_BUFFER_BINDING, "uniform buffer": GL.GL_UNIFORM_BUFFER_BINDING,
    "texture buffer": GL.GL_TEXTURE_BUFFER_BINDING, "program": GL.GL_CURRENT_PROGRAM,
    "transform feedback buffer": GL.GL_TRANSFORM_FEEDBACK_BUFFER_BINDING,
    "pixel unpack buffer": GL.GL_PIXEL_UNPACK_BUFFER_BINDING,
}
KEPT = {
    "viewport": GL.GL_VIEWPORT, "framebuffer": GL.GL_FRAMEBUFFER_BINDING, "blend src": GL.GL_BLEND_SRC_RGB,
    "blend dst": GL.GL_BLEND_DST_RGB, "blend src alpha": GL.GL_BLEND_SRC_ALPHA, "blend dst alpha": GL.GL_BLEND_DST_ALPHA,
    "stencil mask": GL.GL_STENCIL_WRITEMASK, "scissor box": GL.GL_SCISSOR_BOX, "unpack alignment": GL.GL_UNPACK_ALIGNMENT,
}
CAPABILITIES = {"blend": GL.GL_BLEND, "stencil": GL.GL_STENCIL_TEST, "depth": GL.GL_DEPTH_TEST,
                "scissor": GL.GL_SCISSOR_TEST, "cull": GL.GL_CULL_FACE}


def snapshot() -> dict[str, object]:
    state: dict[str, object] = {name: tuple(np.ravel(GL.glGetIntegerv(e))) for name, e in KEPT.items()}
    state.update({name: bool(GL.glIsEnabled(e)) for name, e in CAPABILITIES.items()})
    state["color mask"] = tuple(bool(v) for v in np.ravel(GL.glGetBooleanv(GL.GL_COLOR_WRITEMASK)))
    state["depth mask"] = bool(GL.glGetBooleanv(GL.GL_DEPTH_WRITEMASK))
    state["clear colour"] = tuple(np.round(np.ravel(GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)), 4))
    return state


def bindings() -> dict[str, int]:
    found = {name: int(np.ravel(GL.glGetIntegerv(e))[0]) for name, e in BINDINGS.items()}
    found["active texture"] = int(np.ravel(GL.glGetIntegerv(GL.GL_ACTIVE_TEXTURE))[0]) - GL.GL_TEXTURE0
    for unit in range(8):
        GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
        found[f"texture 2D unit {unit}"] = int(np.ravel(GL.glGetIntegerv(GL.GL_TEXTURE_BINDING_2D))[0])
        found[f"texture buffer unit {unit}"] = int(np.ravel(GL.glGetIntegerv(GL.GL_TEXTURE_BINDING_BUFFER))[0])
    GL.glActiveTexture(GL.GL_TEXTURE0)
    return found


def read(camera: Camera) -> np.ndarray:
    """The bound framebuffer's pixels (glReadPixels ignores the scissor test)."""
    raw = GL.glReadPixels(0, 0, camera.width, camera.height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(raw, np.uint8).reshape(camera.height, camera.width, 4).copy()


def scene() -> tuple[object, object]:
    """A solid fill, a shaded fill with a texture (environment map), fur and a stroke."""
    doc = document()
    doc.materials["env"] = Material("env", "s25d.envmap")
    doc.materials["fur"] = Material("fur", "s25d.fur")
    v = view(
        shape("solid", rect(-70, -50, -20, 0), fill=(0, 0, 1, 1)),
        shape("env", circle(10, 10, 30), material="env"),
        shape("fur", circle(-30, 20, 20), material="fur"),
        shape("line", np.array([[-60.0, -40.0], [60.0, 40.0]]), kind="stroke", stroke=Stroke(width=3.0)),
    )
    v.shapes[-1].closed[0] = False
    return doc, v


@pytest.mark.parametrize("samples", [1, 4])
def test_render_gives_the_gl_state_back(gl, samples):
    renderer = Renderer(samples=samples)
    fbo, rbo = int(GL.glGenFramebuffers(1)), int(GL.glGenRenderbuffers(1))
    try:
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rbo)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, CAM.width, CAM.height)
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, 0)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rbo)
        doc, v = scene()
        GL.glViewport(0, 0, CAM.width, CAM.height)
        reference = Renderer(samples=samples)  # its own proxy spheres, drawn under the default state
        reference.render(doc, v, CAM, framebuffer=fbo)
        reference.release()
        clean = read(CAM)
        # A caller's state unlike the renderer's own: as a QPainter may leave it.
        GL.glViewport(2, 3, 150, 110)
        GL.glEnable(GL.GL_BLEND)
        GL.glBlendFuncSeparate(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA, GL.GL_ONE, GL.GL_ZERO)
        GL.glEnable(GL.GL_SCISSOR_TEST)
        GL.glScissor(1, 1, 100, 100)
        GL.glEnable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_FALSE)
        GL.glStencilMask(0x0F)
        GL.glClearColor(0.25, 0.5, 0.75, 1.0)
        before = snapshot()
        renderer.render(doc, v, CAM, framebuffer=fbo)
        assert np.array_equal(read(CAM), clean), "the caller's scissor, blending and depth test do not leak into the frame"
        renderer.render(doc, v, CAM, framebuffer=fbo, mode="normals")
        assert not renderer.effect_errors
        after = snapshot()
        assert {k: (before[k], after[k]) for k in before if before[k] != after[k]} == {}
        left = {name: value for name, value in bindings().items() if value}
        assert left == {}, "bindings left behind"
        assert clean[CAM.height // 2 + 10, CAM.width // 2 + 10, 3] == 255, "the frame was drawn into the given framebuffer"
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(1, [rbo])
        GL.glDisable(GL.GL_BLEND)
        GL.glDisable(GL.GL_SCISSOR_TEST)
        GL.glDisable(GL.GL_DEPTH_TEST)
        GL.glDepthMask(GL.GL_TRUE)
        GL.glStencilMask(0xFF)
        GL.glClearColor(0.0, 0.0, 0.0, 0.0)
        renderer.release()
