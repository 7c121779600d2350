"""Authoring a part across key views in the real window: guesses, adopting, Redraw, hiding in
one view, merging, the onion skin and the key-view presets (issue 15)."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, Qt

from s25d.model.interpolate import interpolate_view
from ui_gestures import LEFT, NO_MODS, click_tool, drag, draw_square, pixel

pytestmark = pytest.mark.ui

SHIFT = Qt.KeyboardModifier.ShiftModifier


def model_square(viewport, cx: float, cy: float, r: float) -> list[QPoint]:
    return [pixel(viewport, cx + dx, cy + dy) for dx, dy in ((-r, -r), (r, -r), (r, r), (-r, r))]


def add_preset(window, view_id: str) -> None:
    """Key views ▸ Presets ▸ the preset whose id is ``view_id``."""
    from s25d.ui.docks.key_views import PRESET_VIEWS

    row = [preset[0] for preset in PRESET_VIEWS].index(view_id)
    window.key_views_dock.preset_menu.actions()[row].trigger()


def select_at(qtbot, window, x: float, y: float) -> None:
    click_tool(qtbot, window, "select")
    qtbot.mouseClick(window.viewport, LEFT, NO_MODS, pixel(window.viewport, x, y))


@pytest.fixture
def head(qtbot, window):
    """A window with one square part drawn in Front, turned to a new, empty Left side view."""
    draw_square(qtbot, window, model_square(window.viewport, 0.0, 0.0, 40.0))
    add_preset(window, "left")
    return window


def test_a_new_model_starts_with_front_and_presets_add_empty_views(qtbot, window):
    editor = window.editor
    assert [(v.name, v.pitch, v.yaw) for v in editor.doc.key_views] == [("Front", 0.0, 0.0)]
    add_preset(window, "top")
    here = editor.key_view_here()
    assert (here.name, here.pitch, here.yaw) == ("Top", 90.0, 0.0) and (editor.pitch, editor.yaw) == (90.0, 0.0)
    add_preset(window, "top")  # already there: only turns there
    assert len(editor.doc.key_views) == 2
    window.undo_action.trigger()
    assert len(editor.doc.key_views) == 1


def test_a_part_not_drawn_here_shows_its_guess_and_renders_keep_the_fade(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part = editor.doc.parts[0]
    assert editor.key_view_here().name == "Left side" and "left" not in part.views
    outlines = viewport.outlines()
    assert [(o.part_id, o.guess) for o in outlines] == [(part.id, True)]
    assert "1 part not drawn here" in viewport.caption()
    assert interpolate_view(editor.doc, 0.0, 90.0).shapes == []  # a render there: faded out
    image = viewport.grabFramebuffer()
    centre = pixel(viewport, 0.0, 0.0)
    shown = image.pixelColor(centre)
    backdrop = image.pixelColor(QPoint(20, image.height() - 20))
    fill = tuple(round(c * 255) for c in part.views["front"].fill[:3])
    assert (shown.red(), shown.green(), shown.blue()) != (backdrop.red(), backdrop.green(), backdrop.blue())
    assert abs(shown.red() - fill[0]) + abs(shown.green() - fill[1]) + abs(shown.blue() - fill[2]) > 20  # lighter
    select_at(qtbot, head, 0.0, 0.0)
    assert editor.selection == [part.id]  # a guess is selected like any part


def test_moving_a_guess_makes_it_the_drawing_here_in_one_step(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part_id = editor.doc.parts[0].id
    steps = editor.stack.count()
    click_tool(qtbot, head, "move")
    qtbot.mouseClick(viewport, LEFT, NO_MODS, pixel(viewport, 0.0, 0.0))
    assert "left" not in editor.doc.part(part_id).views and editor.stack.count() == steps  # a click changes nothing
    drag(qtbot, viewport, pixel(viewport, 0.0, 0.0), pixel(viewport, 30.0, 0.0), steps=4)
    part = editor.doc.part(part_id)
    assert "left" in part.views and editor.stack.count() == steps + 1
    assert not any(o.guess for o in viewport.outlines())
    xs = np.vstack([p.points for p in part.views["left"].paths])[:, 0]
    assert xs.mean() == pytest.approx(30.0, abs=3.0)
    assert len(editor.doc.parts) == 1
    head.undo_action.trigger()
    assert "left" not in editor.doc.part(part_id).views


def test_dragging_a_point_of_a_guess_adopts_it(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part_id = editor.doc.parts[0].id
    select_at(qtbot, head, 0.0, 0.0)
    click_tool(qtbot, head, "move")
    guess = editor.paths_here(part_id)[0].points.copy()
    assert len(guess) == 12  # the front drawing's own four corners, moved here
    first = guess[0]
    drag(qtbot, viewport, pixel(viewport, *first), pixel(viewport, first[0] - 20.0, first[1]), steps=3)
    moved = editor.doc.part(part_id).views["left"].paths[0].points
    assert moved[0][0] == pytest.approx(first[0] - 20.0, abs=1.0)
    np.testing.assert_allclose(moved[2:-1], guess[2:-1])  # only the point and its two handles moved


def test_redraw_replaces_the_outline_in_this_key_view_only(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part = editor.doc.parts[0]
    front = part.views["front"].paths[0].points.copy()
    select_at(qtbot, head, 0.0, 0.0)
    draw = model_square(viewport, 10.0, 5.0, 25.0)[::-1]  # the other way round from the front drawing
    click_tool(qtbot, head, "redraw")
    for point in draw:
        qtbot.mouseClick(viewport, LEFT, NO_MODS, point)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, draw[0])
    doc = editor.doc
    assert len(doc.parts) == 1
    redrawn = doc.part(part.id)
    assert (redrawn.id, redrawn.name) == (part.id, part.name)
    assert redrawn.views["left"].fill == part.views["front"].fill
    np.testing.assert_array_equal(redrawn.views["front"].paths[0].points, front)
    assert len(redrawn.views["left"].paths) == 1
    np.testing.assert_allclose(redrawn.views["left"].paths[0].points[::3],
                               [viewport.camera.to_model(p.x(), p.y()) for p in draw])
    # the blend runs between the two drawings without a twist, whatever way each was drawn
    middle = interpolate_view(doc, 0.0, 45.0).shapes[0].paths[0]
    area = 0.5 * abs(np.sum(middle[:, 0] * np.roll(middle[:, 1], -1) - np.roll(middle[:, 0], -1) * middle[:, 1]))
    assert 50.0 ** 2 * 0.9 < area < 80.0 ** 2 * 1.05
    head.undo_action.trigger()
    assert "left" not in editor.doc.part(part.id).views and len(editor.doc.parts) == 1


def test_redraw_with_shift_adds_a_subpath_and_needs_a_selection(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part_id = editor.doc.parts[0].id
    click_tool(qtbot, head, "redraw")
    editor.select([])
    qtbot.mouseClick(viewport, LEFT, NO_MODS, pixel(viewport, 0.0, 0.0))
    assert "select the part to redraw" in head.status_label.text() and len(editor.doc.parts) == 1
    editor.select([part_id])
    outer = model_square(viewport, 0.0, 0.0, 40.0)
    for point in outer:
        qtbot.mouseClick(viewport, LEFT, NO_MODS, point)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, outer[0])
    hole = model_square(viewport, 0.0, 0.0, 15.0)
    for point in hole:
        qtbot.mouseClick(viewport, LEFT, NO_MODS, point)
    qtbot.mouseClick(viewport, LEFT, SHIFT, hole[0])
    assert len(editor.doc.part(part_id).views["left"].paths) == 2
    assert len(editor.doc.parts) == 1


def test_hide_in_this_key_view_only(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part_id = editor.doc.parts[0].id
    select_at(qtbot, head, 0.0, 0.0)
    head.hide_here_action.trigger()
    part = editor.doc.part(part_id)
    assert part.views["left"].visible is False and part.views["front"].visible is True
    assert viewport.outlines() == []
    assert interpolate_view(editor.doc, 0.0, 45.0).shapes[0].opacity == pytest.approx(0.5, abs=0.01)
    model = head.parts_dock.model
    child = model.index(0, 1, model.index(0, 0))
    assert model.data(child, Qt.ItemDataRole.CheckStateRole) == Qt.CheckState.Checked  # in Front
    hidden = model.index(1, 1, model.index(0, 0))
    assert model.data(hidden, Qt.ItemDataRole.CheckStateRole) == Qt.CheckState.Unchecked  # in Left side
    assert model.setData(hidden, Qt.CheckState.Checked.value, Qt.ItemDataRole.CheckStateRole)
    assert editor.doc.part(part_id).views["left"].visible is True
    head.undo_action.trigger()
    head.undo_action.trigger()
    assert "left" not in editor.doc.part(part_id).views


def test_merge_a_part_drawn_by_mistake_into_the_right_one(qtbot, head):
    editor, viewport = head.editor, head.viewport
    head_id = editor.doc.parts[0].id
    draw_square(qtbot, head, model_square(viewport, 5.0, 0.0, 30.0))  # the Pen: a new part, by mistake
    mistake = editor.doc.parts[1].id
    assert editor.selection == [mistake]
    assert head.merge_selected_into(head_id)
    doc = editor.doc
    assert [p.id for p in doc.parts] == [head_id] and set(doc.part(head_id).views) == {"front", "left"}
    assert doc.part(head_id).views["left"].fill == doc.part(head_id).views["front"].fill
    head.undo_action.trigger()
    assert len(editor.doc.parts) == 2
    add_preset(head, "top")  # both drawn in Front now: refused with one message, nothing changed
    head.editor.set_orientation(0.0, 0.0)
    draw_square(qtbot, head, model_square(viewport, 0.0, 60.0, 10.0))
    before = [p.id for p in editor.doc.parts]
    steps = editor.stack.count()
    assert not head.merge_selected_into(head_id)
    assert "both are drawn in Front" in head.status_label.text()
    assert [p.id for p in editor.doc.parts] == before and editor.stack.count() == steps


def test_the_merge_menu_lists_the_other_parts(qtbot, head):
    editor = head.editor
    draw_square(qtbot, head, model_square(head.viewport, 5.0, 0.0, 30.0))
    head.fill_merge_menu(head.merge_menu)
    names = [action.text() for action in head.merge_menu.actions()]
    assert names == [editor.doc.parts[0].name]
    head.merge_menu.actions()[0].trigger()
    assert len(editor.doc.parts) == 1


def test_onion_skin_shows_the_drawings_of_the_nearest_other_views(qtbot, head):
    editor, viewport = head.editor, head.viewport
    part_id = editor.doc.parts[0].id
    select_at(qtbot, head, 0.0, 0.0)
    click_tool(qtbot, head, "move")
    drag(qtbot, viewport, pixel(viewport, 0.0, 0.0), pixel(viewport, 30.0, 0.0), steps=3)
    head.onion_action.trigger()
    assert viewport.onion_skin
    from s25d.ui.onion import onion_outlines

    onion = onion_outlines(editor)
    assert len(onion) == 1  # the front drawing, shown at the left side view
    front_here = onion[0].polylines[0]
    drawn = editor.doc.part(part_id).views["left"].paths[0].points
    assert front_here[:, 0].mean() == pytest.approx(drawn[:, 0].mean(), abs=3.0)  # at the part's anchor here
    width = front_here[:, 0].max() - front_here[:, 0].min()
    assert width == pytest.approx(80.0, abs=1.0)  # the front square's own size
    viewport.grabFramebuffer()  # paints without error
    head.onion_action.trigger()
    assert not viewport.onion_skin


def test_setting_a_depth_on_a_guess_draws_it_here(qtbot, head):
    editor = head.editor
    part_id = editor.doc.parts[0].id
    editor.select([part_id])
    dock = head.properties_dock
    assert dock.depth_field.isEnabled()
    dock.depth_field.setValue(12.0)
    dock._set_depth()
    view = editor.doc.part(part_id).views["left"]
    assert view.depth == 12.0 and view.paths
    head.undo_action.trigger()
    assert "left" not in editor.doc.part(part_id).views


def test_edit_takes_an_orientation(monkeypatch):
    from s25d.cli import main as cli_main

    seen = {}
    monkeypatch.setattr("s25d.ui.app.run_editor", lambda path, orientation=None: seen.update(path=path, at=orientation) or 0)
    assert cli_main.main(["edit", "model.s25d", "--pitch", "20", "--yaw", "390"]) == 0
    assert seen == {"path": "model.s25d", "at": (20.0, 30.0)}


def test_a_guess_that_is_a_drawing_moved_offers_that_drawings_points(qtbot, head):
    """The front octagon seen from the side is the front drawing moved: its eight points, not a fit."""
    editor = head.editor
    editor.set_orientation(0.0, 0.0)
    draw_square(qtbot, head, [pixel(head.viewport, 30 * np.cos(a), 30 * np.sin(a)) for a in np.radians(np.arange(0, 360, 45))])
    editor.set_orientation(0.0, 90.0)
    octagon = editor.doc.parts[1]
    assert "left" not in octagon.views
    guess = editor.guess_paths(octagon.id)
    assert len(guess) == 1 and len(guess[0].points) == len(octagon.views["front"].paths[0].points) == 24


def test_redraw_works_for_an_open_curve(qtbot, window):
    editor, viewport = window.editor, window.viewport
    click_tool(qtbot, window, "pen")
    for x in (-40.0, 0.0, 40.0):
        qtbot.mouseClick(viewport, LEFT, NO_MODS, pixel(viewport, x, 30.0))
    qtbot.keyClick(viewport, Qt.Key.Key_Return)
    brow = editor.doc.parts[0]
    assert brow.kind == "stroke"
    add_preset(window, "left")
    editor.select([brow.id])
    click_tool(qtbot, window, "redraw")
    for x in (-20.0, 20.0):
        qtbot.mouseClick(viewport, LEFT, NO_MODS, pixel(viewport, x, 35.0))
    qtbot.keyClick(viewport, Qt.Key.Key_Return)
    side = editor.doc.part(brow.id).views["left"].paths
    assert len(editor.doc.parts) == 1 and len(side) == 1 and not side[0].closed and len(side[0].points) == 4
    assert editor.doc.part(brow.id).stroke == brow.stroke


def test_a_blended_colour_is_a_file_colour_when_drawn_here():
    from s25d.ui.editor_state import unit_rgba

    assert unit_rgba((1.0000000000000002, 0.5, -1e-17, 1.0)) == (1.0, 0.5, 0.0, 1.0)
