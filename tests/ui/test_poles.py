"""At the poles yaw turns the picture in its plane: the editor turns its overlays and tools with it."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import BUNNY
from PyQt6.QtCore import QPoint

from s25d.io.archive import load_document
from s25d.ui.scene import interpolated_outlines
from ui_gestures import click_tool, drag

pytestmark = pytest.mark.ui


def open_bunny(window) -> None:
    window.editor.replace_document(load_document(BUNNY), BUNNY)


def test_the_top_view_is_the_key_view_at_every_yaw_of_the_pole(window):
    open_bunny(window)
    top = next(view for view in window.editor.doc.key_views if view.pitch == 90)
    for yaw in (0.0, 90.0, -135.0):
        window.editor.set_orientation(90.0, yaw)
        assert window.editor.key_view_here().id == top.id
    window.editor.set_orientation(60.0, 90.0)
    assert window.editor.key_view_here() is None


def test_control_points_at_the_pole_lie_on_the_rendered_outline(qtbot, window):
    open_bunny(window)
    editor, viewport = window.editor, window.viewport
    editor.set_orientation(90.0, 90.0)
    here = editor.key_view_here()
    part = max((p for p in editor.doc.parts if here.id in p.views and p.views[here.id].paths),
               key=lambda p: np.ptp(p.views[here.id].paths[0].points[:, 0]))
    editor.select([part.id])
    anchors = viewport.camera.to_screen(part.views[here.id].paths[0].points[::3])
    rendered = next(o for o in interpolated_outlines(editor.doc, 90.0, 90.0) if o.part_id == part.id)
    shown = viewport.camera.render_camera().to_pixels(np.vstack(rendered.polylines))
    shown[:, 1] = viewport.camera.height - shown[:, 1]
    gaps = [np.hypot(*(shown - anchor).T).min() for anchor in anchors]
    assert max(gaps) < 3.0  # unturned, the anchors were ~25 px off the picture
    unturned = viewport.camera.render_camera().to_pixels(part.views[here.id].paths[0].points[::3])
    unturned[:, 1] = viewport.camera.height - unturned[:, 1]
    assert np.abs(unturned - anchors).max() > 10.0


def test_moving_at_the_pole_moves_the_part_the_way_the_mouse_goes(qtbot, window):
    open_bunny(window)
    editor, viewport = window.editor, window.viewport
    editor.set_orientation(90.0, 90.0)
    here = editor.key_view_here()
    views_before = len(editor.doc.key_views)
    part = next(p for p in reversed(editor.doc.parts) if here.id in p.views and p.views[here.id].paths)
    before = part.views[here.id].paths[0].points.copy()
    start = viewport.camera.to_screen(before[:1])[0]
    inside = QPoint(round(start[0]), round(start[1]))
    click_tool(qtbot, window, "move")
    editor.select([part.id])
    drag(qtbot, viewport, inside, inside + QPoint(30, 0))
    after = editor.doc.part(part.id).views[here.id].paths[0].points
    assert len(editor.doc.key_views) == views_before  # no second top view
    moved_on_screen = viewport.camera.to_screen(after[:1])[0] - start
    assert moved_on_screen == pytest.approx((30.0, 0.0), abs=1.0)
    assert not np.allclose(after - before, (30.0 / viewport.camera.scale, 0.0), atol=1e-3)  # the drawing moved turned
