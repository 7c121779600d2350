"""What every tool is: a name, a shortcut, a tooltip, mouse and key handlers and an overlay.

A tool sees its viewport only through ``ToolHost``, so the tools never import the viewport
(which imports them all); an import-linter contract in pyproject.toml keeps it so.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np
from PyQt6.QtCore import QPointF, Qt
from PyQt6.QtGui import QKeyEvent, QMouseEvent, QPainter

from s25d.ui.editor_state import Editor
from s25d.ui.scene import Outline
from s25d.ui.view_camera import ViewCamera

HANDLE_PICK_PX = 7.0
"""How near (screen pixels) a click must come to a control point or handle to pick it."""
PART_PICK_PX = 5.0
"""How near (screen pixels) a click must come to a part's outline to pick the part."""
CLICK_SLOP_PX = 3.0
"""How far (screen pixels, either axis) the mouse may move between press and release of a click."""


class ToolHost(Protocol):
    """What a tool uses of the viewport it works in."""

    @property
    def editor(self) -> Editor: ...

    @property
    def camera(self) -> ViewCamera: ...

    def update(self) -> None:
        """Schedule a redraw."""

    def status(self, message: str) -> None:
        """Show a one-line message in the status bar."""

    def outlines(self) -> list[Outline]:
        """Every part's outline at the current orientation."""
        ...

    def part_at(self, x: float, y: float, tolerance_px: float) -> str | None:
        """The id of the part under the screen point, or None."""
        ...


class Tool:
    """A viewport tool; the viewport forwards the left-button gestures and keys to it."""

    name = ""
    label = ""
    shortcut = ""
    tooltip = ""

    def __init__(self, viewport: ToolHost) -> None:
        self.viewport = viewport

    @property
    def editor(self) -> Editor:
        return self.viewport.editor

    def model_pos(self, event: QMouseEvent) -> tuple[float, float]:
        pos = event.position()
        return self.viewport.camera.to_model(pos.x(), pos.y())

    def press(self, event: QMouseEvent) -> None: ...

    def move(self, event: QMouseEvent) -> None: ...

    def release(self, event: QMouseEvent) -> None: ...

    def double_click(self, event: QMouseEvent) -> None: ...

    def key(self, event: QKeyEvent) -> bool:
        """Handle a key; True when it was used."""
        return False

    def paint(self, painter: QPainter) -> None:
        """Draw this tool's overlay (pen preview, rubber band...) over the model."""

    def deactivate(self) -> None:
        """Called when another tool is chosen: finish or drop what is in progress."""


def screen_points(viewport: ToolHost, points: np.ndarray) -> list[QPointF]:
    return [QPointF(float(x), float(y)) for x, y in viewport.camera.to_screen(points)]


def modifiers(event: QMouseEvent | QKeyEvent) -> tuple[bool, bool]:
    """(shift, ctrl) held."""
    mods = event.modifiers()
    return bool(mods & Qt.KeyboardModifier.ShiftModifier), bool(mods & Qt.KeyboardModifier.ControlModifier)
