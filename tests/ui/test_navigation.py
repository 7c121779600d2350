"""The view cube, the trackball, zoom, and redrawing only when something changed."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, Qt

from s25d.ui.docks.key_views import add_preset_view
from s25d.ui.geometry import orientation_facing, view_rotation
from ui_gestures import LEFT, NO_MODS, drag

pytestmark = pytest.mark.ui


def cube_point(viewport, direction, along=(0.0, 0.0)) -> QPoint:
    """The pixel of the cube where model-space ``direction`` (a face centre, edge or corner) shows."""
    rect = viewport.cube.rect(viewport.width())
    rotation = view_rotation(viewport.editor.pitch, viewport.editor.yaw)
    view = rotation @ np.asarray(direction, dtype=float)
    half = rect.width() / 2.0 / 1.8
    return QPoint(round(rect.center().x() + view[0] * half), round(rect.center().y() - view[1] * half))


def test_orientation_facing_inverts_the_view_rotation():
    for pitch, yaw in [(0, 0), (90, 0), (-90, 0), (0, 90), (0, -90), (35.26, 45), (-45, 135)]:
        direction = view_rotation(pitch, yaw).T @ np.array([0.0, 0.0, 1.0])
        got = orientation_facing(direction)
        assert np.allclose(view_rotation(*got) @ direction, [0, 0, 1], atol=1e-9)


def test_view_cube_clicks_snap_to_faces_edges_and_corners(qtbot, window):
    viewport = window.viewport
    qtbot.mouseClick(viewport, LEFT, NO_MODS, cube_point(viewport, (0, 0, 1), ) + QPoint(0, -24))
    assert (window.editor.pitch, window.editor.yaw) == pytest.approx((45.0, 0.0))  # the top edge of Front
    qtbot.mouseClick(viewport, LEFT, NO_MODS, cube_point(viewport, (0, 1, 0)))
    assert window.editor.pitch == pytest.approx(90.0)  # the Top face, now facing the viewer
    window.editor.set_orientation(30.0, -40.0)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, cube_point(viewport, (1, 1, 1)))
    assert (window.editor.pitch, window.editor.yaw) == pytest.approx((35.2644, -45.0), abs=1e-3)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, cube_point(viewport, (1, 0, 0)))
    assert (window.editor.pitch, window.editor.yaw) == pytest.approx((0.0, -90.0))


def test_dragging_the_cube_or_middle_button_orbits(qtbot, window):
    viewport = window.viewport
    start = cube_point(viewport, (0, 0, 1))
    drag(qtbot, viewport, start, start + QPoint(50, 0))
    assert window.editor.yaw == pytest.approx(20.0) and window.editor.pitch == 0.0
    drag(qtbot, viewport, QPoint(400, 400), QPoint(400, 450), button=Qt.MouseButton.MiddleButton)
    assert window.editor.pitch == pytest.approx(20.0)
    drag(qtbot, viewport, QPoint(400, 400), QPoint(300, 400), modifier=Qt.KeyboardModifier.AltModifier)
    assert window.editor.yaw == pytest.approx(-20.0)


def test_wheel_zooms_at_the_cursor_and_right_drag_pans(qtbot, window):
    viewport = window.viewport
    under = viewport.camera.to_model(300, 200)
    scale = viewport.camera.scale
    from PyQt6.QtCore import QPointF
    from PyQt6.QtGui import QWheelEvent
    from PyQt6.QtWidgets import QApplication

    event = QWheelEvent(QPointF(300, 200), QPointF(viewport.mapToGlobal(QPoint(300, 200))), QPoint(), QPoint(0, 240),
                        Qt.MouseButton.NoButton, NO_MODS, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(viewport, event)
    assert viewport.camera.scale == pytest.approx(scale * 1.15**2)
    assert viewport.camera.to_model(300, 200) == pytest.approx(under)
    drag(qtbot, viewport, QPoint(300, 300), QPoint(340, 300), button=Qt.MouseButton.RightButton)
    assert viewport.camera.to_model(340, 200) == pytest.approx(under)


def test_the_viewport_redraws_only_on_change(qtbot, window):
    viewport = window.viewport

    def settled() -> bool:  # the window's first exposes and resizes are painted
        before = viewport.frames_drawn
        qtbot.wait(250)
        return viewport.frames_drawn == before

    qtbot.waitUntil(settled, timeout=5000)
    frames = viewport.frames_drawn
    qtbot.wait(600)
    assert viewport.frames_drawn == frames  # idle: no redraws
    window.editor.set_orientation(10.0, 10.0)
    qtbot.waitUntil(lambda: viewport.frames_drawn > frames, timeout=3000)


def test_the_viewport_hands_the_frame_to_the_driver_before_painting_the_overlays(qtbot, window, monkeypatch):
    """A glFlush between the renderer's passes and the overlays: llvmpipe rasterises the frame
    while the overlays are painted on the CPU (the swap alone would start it after them)."""
    import s25d.ui.viewport as viewport_module

    viewport = window.viewport
    events = []
    real_flush, real_overlays = viewport_module.GL.glFlush, viewport._paint_overlays_antialiased
    monkeypatch.setattr(viewport_module.GL, "glFlush", lambda: (events.append("flush"), real_flush())[1])
    monkeypatch.setattr(viewport, "_paint_overlays_antialiased", lambda: (events.append("overlays"), real_overlays())[1])
    frames = viewport.frames_drawn
    window.editor.set_orientation(12.0, 20.0)
    qtbot.waitUntil(lambda: viewport.frames_drawn > frames, timeout=3000)
    assert events[:2] == ["flush", "overlays"]


def test_the_viewport_is_multisampled_on_a_gpu_only(qtbot, window):
    from OpenGL import GL
    from PyQt6.QtOpenGL import QOpenGLWindow

    from s25d.ui.viewport import surface_samples

    viewport = window.viewport
    assert isinstance(viewport, QOpenGLWindow) and window.centralWidget() is viewport.widget
    viewport.makeCurrent()
    try:
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, viewport.defaultFramebufferObject())
        samples = int(GL.glGetIntegerv(GL.GL_SAMPLES))
    finally:
        viewport.doneCurrent()
    software = any(name in viewport.gl_renderer_string.lower() for name in ("llvmpipe", "softpipe", "swrast"))
    assert samples == (0 if software else 4)  # single-sampled on a software renderer: the fringes suffice
    assert surface_samples("llvmpipe (LLVM 15.0.6, 256 bits)") == 0
    assert surface_samples("NVIDIA GeForce RTX 3060/PCIe/SSE2") == 4


def test_an_animated_material_keeps_the_viewport_redrawing(qtbot, window):
    from s25d.commands.operations import Compound, PutEntry, SetValue
    from s25d.model.document import Material
    from ui_gestures import draw_square

    draw_square(qtbot, window, [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)])
    part_id = window.editor.doc.parts[0].id
    viewport = window.viewport
    assert not viewport.animation.isActive()
    window.editor.push(Compound([
        PutEntry(("materials",), "waves", Material("waves", "s25d.animated")),
        SetValue(("parts", part_id, "material"), "waves"),
    ]))
    qtbot.waitUntil(viewport.animation.isActive, timeout=3000)
    frames = viewport.frames_drawn
    qtbot.waitUntil(lambda: viewport.frames_drawn >= frames + 3, timeout=5000)
    window.undo_action.trigger()
    qtbot.waitUntil(lambda: not viewport.animation.isActive(), timeout=3000)


def test_view_cube_arrows_turn_by_a_quarter(qtbot, window):
    viewport = window.viewport
    rect = viewport.cube.rect(viewport.width())
    right_arrow = QPoint(round(rect.right() - 8), round(rect.center().y()))
    up_arrow = QPoint(round(rect.center().x()), round(rect.top() + 8))
    qtbot.mouseClick(viewport, LEFT, NO_MODS, right_arrow)
    assert (window.editor.pitch, window.editor.yaw) == (0.0, -90.0)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, up_arrow)
    assert window.editor.pitch == 90.0


def test_cube_faces_are_named_from_the_viewer_side(qtbot, window):
    viewport, editor = window.viewport, window.editor
    assert viewport.cube.face_label(0.0, 0.0) == "Front"
    assert viewport.cube.face_label(0.0, 90.0) == "Left"  # docs/FORMAT.md: yaw 90 shows the model's -x side
    assert viewport.cube.face_label(0.0, -90.0) == "Right"
    assert viewport.cube.face_label(90.0, 45.0) == "Top"
    assert viewport.cube.face_label(30.0, 10.0) is None
    editor.set_orientation(20.0, -30.0)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, cube_point(viewport, (1, 0, 0)))  # the face to the viewer's right
    assert "Right face" in viewport.caption()
    add_preset_view(editor, "left", "Left side", 0.0, 90.0)
    assert "Left face" in viewport.caption() and editor.key_view_here().name == "Left side"


def test_hovering_a_face_keeps_its_label_readable(qtbot, window):
    from PyQt6.QtGui import QColor, QImage, QPainter

    viewport = window.viewport
    centre = cube_point(viewport, (0, 0, 1))
    from ui_gestures import move_holding

    move_holding(viewport, centre, Qt.MouseButton.NoButton)
    assert viewport.cube.hover == (0, 0, 1)
    image = QImage(viewport.width(), viewport.height(), QImage.Format.Format_ARGB32)
    image.fill(QColor(237, 237, 242))
    painter = QPainter(image)
    viewport.cube.paint(painter, viewport.width(), 0.0, 0.0)
    painter.end()
    dark = [image.pixelColor(centre.x() + dx, centre.y() + dy) for dx in range(-12, 13) for dy in range(-5, 6)]
    assert min(c.lightness() for c in dark) < 90  # the label's ink shows through the hover tint
    tint = image.pixelColor(centre.x(), centre.y() + 7)
    assert tint.blue() > tint.red() + 20  # the hovered cell is tinted


def test_the_overlays_are_antialiased_on_any_surface(qtbot, window):
    """Qt's GL paint engine antialiases only with samples: the view cube's arrows keep soft edges."""
    viewport = window.viewport
    rect = viewport.cube.rect(viewport.width())
    image = viewport.grabFramebuffer()
    top = round(rect.top())
    shades = {image.pixelColor(x, y).rgb() for x in range(round(rect.center().x()) - 12, round(rect.center().x()) + 13)
              for y in range(top, top + 16)}
    assert len(shades) >= 4  # backdrop, arrow and the blends between them


def test_painted_rects_cover_every_painted_pixel_once():
    from PyQt6.QtGui import QColor, QImage, QPainter

    from s25d.ui.viewport import painted_rects

    image = QImage(203, 150, QImage.Format.Format_ARGB32_Premultiplied)
    image.fill(Qt.GlobalColor.transparent)
    assert painted_rects(image) == []
    painter = QPainter(image)
    painter.setRenderHint(QPainter.RenderHint.Antialiasing)
    painter.setPen(QColor(30, 120, 230))
    painter.drawEllipse(20, 30, 90, 80)
    painter.drawLine(150, 0, 202, 149)  # into the partial tiles at the right and bottom edges
    painter.end()
    covered = np.zeros((150, 203), int)
    for rect in painted_rects(image, tile=32):
        covered[rect.top():rect.bottom() + 1, rect.left():rect.right() + 1] += 1
    painted = np.array([[image.pixelColor(x, y).alpha() > 0 for x in range(203)] for y in range(150)])
    assert covered.max() == 1 and not (painted & (covered == 0)).any()
    assert covered.sum() < 0.6 * covered.size  # the ellipse's empty middle is left out


def test_a_model_opened_before_the_window_is_shown_is_framed_once_it_is(qtbot, tmp_path, monkeypatch):
    """Replacing the document of a window not shown yet (no size) must neither divide by its
    zero size nor leave the model framed for it: once shown, the model fills the view."""
    from PyQt6.QtCore import QSettings

    from s25d.io.archive import load_document
    from s25d.resources import sample
    from s25d.ui.main_window import MainWindow

    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path / "data"))
    window = MainWindow(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat), tmp_path / "recovery")
    qtbot.addWidget(window)
    window.editor.replace_document(load_document(sample("bunny.s25d")), None)
    window.resize(1000, 700)
    window.show()
    qtbot.waitExposed(window)
    qtbot.waitUntil(lambda: window.viewport.frames_drawn > 0, timeout=10000)
    shown = np.vstack([np.vstack(o.polylines) for o in window.viewport.outlines()])
    pixels = window.viewport.camera.to_screen(shown)
    span = pixels.max(axis=0) - pixels.min(axis=0)
    assert span.max() > 0.5 * min(window.viewport.width(), window.viewport.height()), span
    window.editor.stack.setClean()
