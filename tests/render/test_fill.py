"""Solid fills by stencil-then-cover: coverage, holes, fill rules, depth order, GL state."""
from __future__ import annotations

import numpy as np
import pytest
from OpenGL import GL

from render_shapes import circle, document, rect, shape, view
from s25d.render.cpu.camera import Camera, fit_camera
from s25d.render.renderer import Renderer, render_view_image

pytestmark = pytest.mark.gl

CAM = Camera((0.0, 0.0), 1.0, 320, 240)


def pixel(image: np.ndarray, x: float, y: float) -> np.ndarray:
    """The pixel at view point (x, y) for CAM (image rows run top to bottom)."""
    col = int(x + CAM.width / 2)
    row = int(CAM.height / 2 - y) - 1
    return image[row, col]


@pytest.mark.parametrize("samples", [1, 4])
def test_circle_coverage_is_exact_except_one_pixel_band(gl, samples):
    radius = 80.0
    image = render_view_image(
        document(), view(shape("c", circle(0, 0, radius), fill=(1, 0, 0, 1))), CAM, effects=[], samples=samples
    )
    ys, xs = np.mgrid[0 : CAM.height, 0 : CAM.width]
    dist = np.hypot(xs + 0.5 - CAM.width / 2, CAM.height / 2 - (ys + 0.5))
    alpha = image[..., 3]
    assert np.all(alpha[dist < radius - 1.0] == 255)
    assert np.all(alpha[dist > radius + 1.0] == 0)
    band = alpha[(dist > radius - 0.3) & (dist < radius + 0.3)]
    assert 0 < band.mean() < 255 and np.unique(band).size > 2, "edges are anti-aliased"
    assert np.all(image[alpha == 255][:, :3] == (255, 0, 0))


@pytest.mark.parametrize("name", ["circle", "square", "star"])
def test_fringes_do_not_fatten_shapes(gl, name):
    """Coverage summed over the image equals the shape's area within 0.03 px along its contour
    (the stencil is inset by half a pixel, the fringe shades that half pixel; sharp corners
    blend once)."""
    t = np.deg2rad(90 + 36 * np.arange(10))
    star = np.column_stack([100 * np.cos(t), 100 * np.sin(t)]) * np.where(np.arange(10) % 2 == 0, 1.0, 0.4)[:, None]
    outline = {"circle": circle(0.3, 0.2, 80), "square": rect(-75.3, -75.2, 75, 75), "star": star}[name]
    closed = np.vstack([outline, outline[:1]])
    area = 0.5 * abs(np.sum(closed[:-1, 0] * closed[1:, 1] - closed[1:, 0] * closed[:-1, 1]))
    perimeter = np.hypot(*np.diff(closed, axis=0).T).sum()
    image = render_view_image(document(), view(shape("a", outline)), Camera((0.0, 0.0), 1.0, 320, 240), effects=[], samples=1)
    assert abs(image[..., 3].sum() / 255.0 - area) / perimeter < 0.03


@pytest.mark.parametrize("clockwise", [False, True])
def test_hole_nonzero_needs_opposite_winding(gl, clockwise):
    outer = rect(-60, -60, 60, 60)
    inner = rect(-20, -20, 20, 20, clockwise=clockwise)
    image = render_view_image(document(), view(shape("s", outer, inner)), CAM, effects=[])
    hole = pixel(image, 0, 0)[3]
    assert pixel(image, -40, 0)[3] == 255
    assert hole == (0 if clockwise else 255)


def test_evenodd_makes_a_hole_whatever_the_winding(gl):
    outer = rect(-60, -60, 60, 60)
    inner = rect(-20, -20, 20, 20)
    image = render_view_image(document(), view(shape("s", outer, inner, fill_rule="evenodd")), CAM, effects=[])
    assert pixel(image, 0, 0)[3] == 0
    assert pixel(image, -40, 0)[3] == 255


def test_self_intersecting_star_follows_the_fill_rule(gl):
    angles = np.deg2rad(90 + 144 * np.arange(5))
    star = np.column_stack([70 * np.cos(angles), 70 * np.sin(angles)])
    nonzero = render_view_image(document(), view(shape("s", star)), CAM, effects=[])
    evenodd = render_view_image(document(), view(shape("s", star, fill_rule="evenodd")), CAM, effects=[])
    assert pixel(nonzero, 0, 0)[3] == 255
    assert pixel(evenodd, 0, 0)[3] == 0
    assert pixel(evenodd, 0, 50)[3] == 255


def test_later_shapes_are_in_front_and_opacity_blends(gl):
    back = shape("back", rect(-80, -80, 20, 20), fill=(0, 0, 1, 1))
    front = shape("front", rect(-20, -20, 80, 80), fill=(1, 0, 0, 1), opacity=0.5)
    image = render_view_image(document(), view(back, front), CAM, effects=[])
    overlap = pixel(image, 0, 0).astype(int)
    assert overlap[3] == 255
    assert abs(overlap[0] - 128) <= 2 and abs(overlap[2] - 127) <= 2
    alone = pixel(image, 60, 60)
    assert alone[3] in (127, 128) and alone[0] == 255, "straight alpha out"


def test_background_colour_of_the_document(gl):
    image = render_view_image(document(background=(0.0, 1.0, 0.0, 1.0)), view(), CAM, effects=[])
    assert np.all(image[..., :] == (0, 255, 0, 255))


def test_rendering_is_deterministic(gl):
    v = view(shape("a", circle(-20, 10, 70), fill=(0.3, 0.6, 0.1, 0.9)), shape("b", circle(30, -10, 50)))
    first = render_view_image(document(), v, CAM, effects=[])
    second = render_view_image(document(), v, CAM, effects=[])
    assert np.array_equal(first, second)


def test_render_restores_the_callers_framebuffer_and_viewport(gl):
    renderer = Renderer([], samples=4)
    fbo = GL.glGenFramebuffers(1)
    rbo = GL.glGenRenderbuffers(1)
    try:
        GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rbo)
        GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, CAM.width, CAM.height)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
        GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, rbo)
        GL.glViewport(3, 4, 50, 60)
        renderer.render(document(), view(shape("a", circle(0, 0, 50))), CAM, framebuffer=int(fbo))
        assert GL.glGetIntegerv(GL.GL_FRAMEBUFFER_BINDING) == fbo
        assert list(GL.glGetIntegerv(GL.GL_VIEWPORT)) == [3, 4, 50, 60]
        raw = GL.glReadPixels(CAM.width // 2, CAM.height // 2, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        assert np.frombuffer(raw, np.uint8)[3] == 255, "drawn into the given framebuffer"
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glDeleteFramebuffers(1, [fbo])
        GL.glDeleteRenderbuffers(1, [rbo])
        GL.glViewport(0, 0, CAM.width, CAM.height)
        renderer.release()


def test_fit_camera_frames_the_view_with_a_margin():
    v = view(shape("a", rect(10, 20, 110, 70)))
    camera = fit_camera(v, 400, 300)
    corners = camera.to_pixels(np.array([[10.0, 20.0], [110.0, 70.0]]))
    assert np.all(corners >= 0) and corners[:, 0].max() <= 400 and corners[:, 1].max() <= 300
    assert np.isclose(corners[1, 0] - corners[0, 0], 400 * 0.88)
    assert np.allclose(camera.to_view(corners), [[10, 20], [110, 70]])


def test_render_into_a_multisampled_framebuffer_as_qt_may_give(gl):
    from s25d.render.gl.targets import MultisampleTarget, RenderTarget, blit_into

    renderer = Renderer([])
    widget_fbo = MultisampleTarget(CAM.width, CAM.height, 4)
    readable = RenderTarget(CAM.width, CAM.height)
    try:
        renderer.render(document(), view(shape("a", circle(0, 0, 50), fill=(0, 1, 0, 1))), CAM, framebuffer=widget_fbo.id)
        assert GL.glGetIntegerv(GL.GL_FRAMEBUFFER_BINDING) == widget_fbo.id
        blit_into(widget_fbo, readable.id)
        GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, readable.id)
        raw = GL.glReadPixels(CAM.width // 2, CAM.height // 2, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        assert tuple(np.frombuffer(raw, np.uint8)) == (0, 255, 0, 255)
    finally:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        readable.release()
        widget_fbo.release()
        renderer.release()


def test_supersampling_shrinks_to_the_drivers_largest_target_and_too_large_is_one_error(gl):
    from s25d.errors import S25DError

    renderer = Renderer([], samples=4)
    try:
        limit = renderer.max_size
        assert renderer.factor_for(Camera((0, 0), 1.0, 320, 240)) == 2
        assert renderer.factor_for(Camera((0, 0), 1.0, limit, 8)) == 1
        with pytest.raises(S25DError, match=f"larger than this driver's limit of {limit} pixels"):
            renderer.factor_for(Camera((0, 0), 1.0, limit + 1, 8))
        wide = Camera((0.0, 0.0), 1.0, limit // 2 + 8, 8)
        image = render_view_image(document(), view(shape("r", rect(-40, -40, 40, 40))), wide, renderer=renderer)
        assert image.shape == (8, limit // 2 + 8, 4) and image[4, wide.width // 2, 3] == 255
    finally:
        renderer.release()
