"""Esc cancels a drag wherever it is made: a parameter slider and the light sphere."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import QPoint, Qt
from test_material_library import SQUARE, library_item

from ui_gestures import LEFT, NO_MODS, draw_square, move_holding

pytestmark = pytest.mark.ui


def test_esc_cancels_a_parameter_slider_drag(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    window.library_action.trigger()
    library = window.material_window
    library.list.setCurrentItem(library_item(library, "lib", "Red plastic"))
    qtbot.mouseClick(library.assign_button, LEFT)
    material_id = window.editor.doc.parts[0].material
    before = dict(window.editor.doc.materials[material_id].params)
    steps = window.editor.stack.count()
    row = library.panel.rows["shininess"]
    slider = row.slider
    qtbot.waitUntil(slider.isVisible)
    handle = QPoint(round(slider.width() * slider.value() / slider.maximum()), slider.height() // 2)
    handle.setX(min(max(handle.x(), 6), slider.width() - 6))
    qtbot.mousePress(slider, LEFT, NO_MODS, handle)
    target = QPoint(slider.width() - 4 if handle.x() < slider.width() / 2 else 4, handle.y())
    for x in range(handle.x(), target.x(), 8 if target.x() > handle.x() else -8):
        move_holding(slider, QPoint(x, handle.y()))
    move_holding(slider, target)
    assert window.editor.doc.materials[material_id].params["shininess"] != before.get("shininess")  # live
    qtbot.keyClick(slider, Qt.Key.Key_Escape)
    move_holding(slider, QPoint(slider.width() // 2, handle.y()))  # the rest of the drag is ignored
    qtbot.mouseRelease(slider, LEFT, NO_MODS, QPoint(slider.width() // 2, handle.y()))
    assert window.editor.doc.materials[material_id].params == before
    assert window.editor.stack.count() == steps  # no step left to undo
    assert row.field.value() == pytest.approx(before.get("shininess", row.param.default))


def test_esc_cancels_a_light_drag(qtbot, window):
    sphere = window.lights_dock.sphere
    light = window.editor.doc.lights[0]
    direction = tuple(light.direction)
    steps = window.editor.stack.count()
    qtbot.mousePress(sphere, LEFT, NO_MODS, QPoint(30, 30))
    move_holding(sphere, QPoint(90, 80))
    assert tuple(window.editor.doc.lights[0].direction) != direction
    qtbot.keyClick(sphere, Qt.Key.Key_Escape)
    move_holding(sphere, QPoint(100, 60))
    qtbot.mouseRelease(sphere, LEFT, NO_MODS, QPoint(100, 60))
    assert tuple(window.editor.doc.lights[0].direction) == pytest.approx(direction)
    assert window.editor.stack.count() == steps
