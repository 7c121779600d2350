"""Drawing with the pen, moving, undo and redo, driven by mouse events on the real window."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, Qt

from ui_gestures import LEFT, NO_MODS, click_tool, drag, draw_square

pytestmark = pytest.mark.ui

SQUARE = [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)]


def anchors(window, part_id: str, view_id: str = "front") -> np.ndarray:
    return window.editor.doc.part(part_id).views[view_id].paths[0].points[::3]


def model_of(window, point: QPoint) -> tuple[float, float]:
    return window.viewport.camera.to_model(point.x(), point.y())


def test_pen_draws_a_closed_shape_where_the_user_clicked(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    doc = window.editor.doc
    assert len(doc.parts) == 1
    part = doc.parts[0]
    path = part.views["front"].paths[0]
    assert path.closed and part.kind == "fill"
    assert len(path.points) == 12  # four cubic segments
    expected = np.array([model_of(window, p) for p in SQUARE])
    np.testing.assert_allclose(path.points[::3], expected, atol=1e-6)
    assert window.editor.selection == [part.id]
    assert window.editor.modified and window.isWindowModified()


def test_pen_drag_pulls_tangents_and_enter_ends_an_open_curve(qtbot, window):
    click_tool(qtbot, window, "pen")
    viewport = window.viewport
    drag(qtbot, viewport, QPoint(300, 300), QPoint(340, 260))
    qtbot.mouseClick(viewport, LEFT, NO_MODS, QPoint(500, 320))
    qtbot.keyClick(viewport, Qt.Key.Key_Return)
    part = window.editor.doc.parts[0]
    path = part.views["front"].paths[0]
    assert not path.closed and part.kind == "stroke" and len(path.points) == 4
    p0, handle = path.points[0], path.points[1]
    np.testing.assert_allclose(handle - p0, np.subtract(model_of(window, QPoint(340, 260)), model_of(window, QPoint(300, 300))), atol=1e-6)


def test_escape_cancels_the_curve_in_progress(qtbot, window):
    click_tool(qtbot, window, "pen")
    for point in SQUARE[:3]:
        qtbot.mouseClick(window.viewport, LEFT, NO_MODS, point)
    qtbot.keyClick(window.viewport, Qt.Key.Key_Escape)
    assert window.editor.doc.parts == [] and not window.editor.modified


def test_move_undo_redo_is_one_step_per_drag(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    part_id = window.editor.doc.parts[0].id
    before = anchors(window, part_id).copy()
    click_tool(qtbot, window, "move")
    drag(qtbot, window.viewport, QPoint(480, 380), QPoint(540, 380), steps=6)
    scale = window.viewport.camera.scale
    moved = anchors(window, part_id)
    np.testing.assert_allclose(moved - before, np.tile([60 / scale, 0.0], (4, 1)), atol=1e-6)
    assert window.editor.stack.count() == 2  # draw + one merged move
    window.undo_action.trigger()
    np.testing.assert_allclose(anchors(window, part_id), before)
    window.redo_action.trigger()
    np.testing.assert_allclose(anchors(window, part_id), moved)
    window.undo_action.trigger()
    window.undo_action.trigger()
    assert window.editor.doc.parts == [] and not window.editor.modified


def test_shift_constrains_a_move_and_escape_reverts_it(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    part_id = window.editor.doc.parts[0].id
    before = anchors(window, part_id).copy()
    click_tool(qtbot, window, "move")
    drag(qtbot, window.viewport, QPoint(480, 380), QPoint(520, 395), modifier=Qt.KeyboardModifier.ShiftModifier)
    delta = anchors(window, part_id) - before
    assert np.allclose(delta[:, 1], 0.0) and np.all(delta[:, 0] > 0)
    viewport = window.viewport
    qtbot.mousePress(viewport, LEFT, NO_MODS, QPoint(480, 380))
    qtbot.mouseMove(viewport, QPoint(420, 330))
    qtbot.keyClick(viewport, Qt.Key.Key_Escape)
    qtbot.mouseRelease(viewport, LEFT, NO_MODS, QPoint(420, 330))
    np.testing.assert_allclose(anchors(window, part_id) - before, delta)
    assert window.editor.stack.count() == 2 and window.editor.stack.canRedo() is False


def test_moving_a_control_point_carries_its_tangents(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    part_id = window.editor.doc.parts[0].id
    before = window.editor.doc.part(part_id).views["front"].paths[0].points.copy()
    click_tool(qtbot, window, "move")
    drag(qtbot, window.viewport, SQUARE[1], QPoint(SQUARE[1].x() + 30, SQUARE[1].y() - 20))
    after = window.editor.doc.part(part_id).views["front"].paths[0].points
    changed = np.flatnonzero(np.any(np.abs(after - before) > 1e-9, axis=1))
    assert changed.tolist() == [2, 3, 4]  # the anchor p1 and its two handles


def test_select_click_rubber_band_shift_and_ctrl(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    draw_square(qtbot, window, [QPoint(p.x() + 250, p.y()) for p in SQUARE])
    first, second = (p.id for p in window.editor.doc.parts)
    click_tool(qtbot, window, "select")
    viewport = window.viewport
    qtbot.mouseClick(viewport, LEFT, NO_MODS, QPoint(480, 380))
    assert window.editor.selection == [first]
    qtbot.mouseClick(viewport, LEFT, Qt.KeyboardModifier.ShiftModifier, QPoint(730, 380))
    assert window.editor.selection == [first, second]
    qtbot.mouseClick(viewport, LEFT, Qt.KeyboardModifier.ControlModifier, QPoint(480, 380))
    assert window.editor.selection == [second]
    qtbot.mouseClick(viewport, LEFT, NO_MODS, QPoint(100, 700))
    assert window.editor.selection == []
    drag(qtbot, viewport, QPoint(380, 280), QPoint(840, 480))
    assert set(window.editor.selection) == {first, second}
    assert window.parts_dock.tree.selectionModel().selectedRows()  # the dock follows


def test_editing_between_key_views_adds_a_key_view_there(qtbot, window):
    window.editor.set_orientation(20.0, 30.0)
    assert window.editor.key_view_here() is None
    draw_square(qtbot, window, SQUARE)
    here = window.editor.key_view_here()
    assert here is not None and (here.pitch, here.yaw) == (20.0, 30.0)
    assert here.id in window.editor.doc.parts[0].views
    window.undo_action.trigger()
    assert window.editor.doc.parts == [] and len(window.editor.doc.key_views) == 1


def test_shading_constraint_stroke_inside_the_selected_part(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    click_tool(qtbot, window, "constraint")
    qtbot.keyClick(window.viewport, Qt.Key.Key_T)
    drag(qtbot, window.viewport, QPoint(420, 320), QPoint(540, 440), steps=12)
    constraints = window.editor.doc.parts[0].views["front"].constraints
    assert len(constraints) == 1 and constraints[0].kind == "ridge"
    assert not constraints[0].path.closed and len(constraints[0].path.points) >= 4


def test_moving_between_key_views_is_one_step_with_the_new_key_view(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    window.editor.set_orientation(0.0, 20.0)
    click_tool(qtbot, window, "move")
    outline = window.viewport.outlines()[0]
    cx, cy = np.mean(np.vstack(outline.polylines), axis=0)
    sx, sy = window.viewport.camera.to_screen([(cx, cy)])[0]
    start = QPoint(round(sx), round(sy))
    drag(qtbot, window.viewport, start, start + QPoint(30, 0))
    here = window.editor.key_view_here()
    assert here is not None and here.yaw == 20.0
    assert window.editor.stack.count() == 2  # draw, then (add key view + move)
    window.undo_action.trigger()
    assert len(window.editor.doc.key_views) == 1
    window.editor.set_orientation(0.0, 20.0)
    qtbot.mousePress(window.viewport, LEFT, NO_MODS, start)
    qtbot.mouseMove(window.viewport, start + QPoint(0, 30))
    qtbot.keyClick(window.viewport, Qt.Key.Key_Escape)
    qtbot.mouseRelease(window.viewport, LEFT, NO_MODS, start + QPoint(0, 30))
    assert len(window.editor.doc.key_views) == 1 and window.editor.stack.count() == 1


def test_moving_several_parts_is_one_step(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    draw_square(qtbot, window, [QPoint(p.x() + 200, p.y()) for p in SQUARE])
    first, second = (p.id for p in window.editor.doc.parts)
    before = {pid: anchors(window, pid).copy() for pid in (first, second)}
    window.editor.select([first, second])
    click_tool(qtbot, window, "move")
    drag(qtbot, window.viewport, QPoint(480, 380), QPoint(480, 420), steps=5)
    shift = 40 / window.viewport.camera.scale
    for pid in (first, second):
        np.testing.assert_allclose(anchors(window, pid) - before[pid], np.tile([0.0, -shift], (4, 1)), atol=1e-6)
    assert window.editor.stack.count() == 3  # two shapes drawn, one merged move of both
    window.undo_action.trigger()
    for pid in (first, second):
        np.testing.assert_allclose(anchors(window, pid), before[pid])


def test_a_key_view_made_from_an_in_between_holds_smooth_curves_close_to_it(qtbot, window):
    """The parts of a key view added between key views are smooth curves with few anchors
    (handles in line through every anchor), within 1% of each part's size of the outline the
    model showed there, not polygons of straight segments."""
    from pathlib import Path

    from s25d.model.geometry import flatten_path
    from s25d.model.interpolate import interpolate_view
    from s25d.ui.curves import MAX_POINTS_FROM_INTERPOLATION

    assert window.files.open(Path(__file__).resolve().parents[2] / "samples" / "bunny.s25d")
    editor = window.editor
    editor.set_orientation(12.0, 33.0)
    shapes = {shape.part_id: shape for shape in interpolate_view(editor.doc, 12.0, 33.0).shapes}
    view_id, commands = editor.key_view_commands()
    editor.push(__import__("s25d.commands.operations", fromlist=["Compound"]).Compound(commands, label="Add key view"))
    checked = 0
    for part in editor.doc.parts:
        view = part.views.get(view_id)
        if view is None or part.id not in shapes:
            continue
        for path, outline in zip(view.paths, shapes[part.id].paths):
            anchors = len(path.points) // 3
            assert 8 <= anchors <= MAX_POINTS_FROM_INTERPOLATION
            handles_in = path.points[2::3]
            handles_out = path.points[1::3]
            points = path.points[0::3]
            before = points - np.roll(handles_in, 1, axis=0)
            after = handles_out - points
            cross = before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]
            assert np.all(np.abs(cross) <= 1e-9 * (np.hypot(*before.T) * np.hypot(*after.T) + 1e-12)), "smooth joins"
            curve = flatten_path(path, 16)
            size = float(np.max(outline.max(axis=0) - outline.min(axis=0)))
            gap = np.sqrt(((outline[:, None, :] - curve[None, :, :]) ** 2).sum(axis=2)).min(axis=1).max()
            assert gap <= 0.0101 * size
            checked += 1
    assert checked >= 17
