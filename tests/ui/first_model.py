"""The user guide's tutorial, "Your first 2.5D model", as mouse and keyboard events on the window.

A head, two ears and a nose: drawn with the Pen in Front, then corrected in a Left side and a
Top view by moving their guesses and by Redraw, the far ear hidden in the side view. Used by
the acceptance test (tests/ui/test_first_model.py) and by tools/tutorial_screenshots.py, which
passes ``shot`` to capture the window after each step the guide shows.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PyQt6.QtCore import Qt

from ui_gestures import LEFT, NO_MODS, click_tool, drag, pixel

HEAD_FRONT = [(50 * np.cos(a), 50 * np.sin(a)) for a in np.radians(np.arange(0, 360, 45))]
LEFT_EAR = [(-60.0, -12.0), (-44.0, -16.0), (-44.0, 16.0), (-60.0, 12.0)]
RIGHT_EAR = [(-x, y) for x, y in LEFT_EAR][::-1]
NOSE = [(-8.0, -10.0), (8.0, -10.0), (0.0, 8.0)]
# The side view shows the head deeper than wide, drawn clockwise from its back: Redraw matches
# start points and direction, so it need not be drawn as the front was.
HEAD_SIDE = [(-5 + 55 * np.cos(a), 50 * np.sin(a)) for a in np.radians(np.arange(180, -180, -45))]
HEAD_TOP = [(52 * np.cos(a), 3 + 45 * np.sin(a)) for a in np.radians(np.arange(22.5, 360, 45))]
NAMES = ("Head", "Left ear", "Right ear", "Nose")

Shot = Callable[[str], None]


def _click_polygon(qtbot, window, points, tool: str) -> None:
    click_tool(qtbot, window, tool)
    viewport = window.viewport
    corners = [pixel(viewport, x, y) for x, y in points]
    for corner in corners:
        qtbot.mouseMove(viewport, corner)
        qtbot.mouseClick(viewport, LEFT, NO_MODS, corner)
    qtbot.mouseClick(viewport, LEFT, NO_MODS, corners[0])


def _rename(qtbot, window, name: str) -> None:
    field = window.properties_dock.name_edit
    field.selectAll()
    qtbot.keyClicks(field, name)
    qtbot.keyClick(field, Qt.Key.Key_Return)


def _select_at(qtbot, window, x: float, y: float) -> None:
    click_tool(qtbot, window, "select")
    qtbot.mouseClick(window.viewport, LEFT, NO_MODS, pixel(window.viewport, x, y))


def _select_in_parts_dock(qtbot, window, name: str) -> None:
    tree, model = window.parts_dock.tree, window.parts_dock.model
    row = next(r for r in range(model.rowCount()) if model.part_at_row(r).name == name)
    qtbot.mouseClick(tree.viewport(), LEFT, NO_MODS, tree.visualRect(model.index(row, 0)).center())


def _move(qtbot, window, start: tuple[float, float], end: tuple[float, float]) -> None:
    click_tool(qtbot, window, "move")
    viewport = window.viewport
    drag(qtbot, viewport, pixel(viewport, *start), pixel(viewport, *end), steps=4)


def _add_preset(window, view_id: str) -> None:
    from s25d.ui.docks.key_views import PRESET_VIEWS

    row = [preset[0] for preset in PRESET_VIEWS].index(view_id)
    window.key_views_dock.preset_menu.actions()[row].trigger()


def build_first_model(qtbot, window, shot: Shot = lambda name: None) -> None:
    """Build the tutorial's model in ``window`` (a new, empty model) by events only."""
    viewport = window.viewport
    viewport.camera.fit((-110.0, -110.0, 110.0, 110.0))
    for points, name in zip((HEAD_FRONT, LEFT_EAR, RIGHT_EAR, NOSE), NAMES):
        _click_polygon(qtbot, window, points, "pen")
        _rename(qtbot, window, name)
    shot("tutorial-1-front")

    _add_preset(window, "left")  # the Left side: every part is a guess here
    _select_at(qtbot, window, 0.0, -35.0)
    shot("tutorial-2-side-guesses")
    _click_polygon(qtbot, window, HEAD_SIDE, "redraw")
    _move(qtbot, window, (0.0, 12.0), (-10.0, 12.0))  # the near ear's guess, a little back
    _move(qtbot, window, (3.0, -4.0), (55.0, -4.0))  # the nose's guess, out to the front
    _select_in_parts_dock(qtbot, window, "Right ear")  # the far ear, behind the head here
    window.hide_here_action.trigger()  # Edit ▸ Hide in This Key View (H)
    _select_at(qtbot, window, 52.0, -2.0)
    shot("tutorial-3-side-done")

    _add_preset(window, "top")
    _select_at(qtbot, window, 0.0, 25.0)
    _click_polygon(qtbot, window, HEAD_TOP, "redraw")
    _move(qtbot, window, (0.0, -52.0), (0.0, -55.0))  # the nose seen from above
    _move(qtbot, window, (-52.0, 10.0), (-54.0, 10.0))  # the ears seen from above
    _move(qtbot, window, (52.0, 0.0), (54.0, 0.0))
    shot("tutorial-4-top-done")

    window.editor.set_orientation(20.0, 35.0)
    window.editor.select([])
    shot("tutorial-5-turned")
