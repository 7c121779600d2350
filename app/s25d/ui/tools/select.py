"""The select tool: click a part, or drag a rubber band; Shift adds, Ctrl toggles.

A rubber band over the selected parts at a key view also selects their control points
(the move tool then drags them together).
"""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QRectF, Qt
from PyQt6.QtGui import QColor, QMouseEvent, QPainter, QPen

from s25d.ui.tools.base import CLICK_SLOP_PX, PART_PICK_PX, Tool, ToolHost, modifiers


def combine(current: list[str], hits: list[str], shift: bool, ctrl: bool) -> list[str]:
    """The new selection: replace, add (Shift) or toggle (Ctrl)."""
    if ctrl:
        toggled = [pid for pid in current if pid not in hits]
        return toggled + [pid for pid in hits if pid not in current]
    if shift:
        return current + [pid for pid in hits if pid not in current]
    return hits


class SelectTool(Tool):
    name = "select"
    label = "Select"
    shortcut = "S"
    tooltip = "Select (S): click a part or drag a rubber band; Shift adds to the selection, Ctrl toggles"

    def __init__(self, viewport: ToolHost) -> None:
        super().__init__(viewport)
        self.origin: tuple[float, float] | None = None
        self.corner: tuple[float, float] | None = None

    def press(self, event: QMouseEvent) -> None:
        pos = event.position()
        self.origin = self.corner = (pos.x(), pos.y())

    def move(self, event: QMouseEvent) -> None:
        if self.origin is not None:
            pos = event.position()
            self.corner = (pos.x(), pos.y())
            self.viewport.update()

    def release(self, event: QMouseEvent) -> None:
        if self.origin is None:
            return
        shift, ctrl = modifiers(event)
        (x0, y0), (x1, y1) = self.origin, (event.position().x(), event.position().y())
        self.origin = self.corner = None
        if abs(x1 - x0) <= CLICK_SLOP_PX and abs(y1 - y0) <= CLICK_SLOP_PX:
            hit = self.viewport.part_at(x1, y1, PART_PICK_PX)
            self.editor.select(combine(self.editor.selection, [hit] if hit else [], shift, ctrl))
        else:
            self._band_select(QRectF(min(x0, x1), min(y0, y1), abs(x1 - x0), abs(y1 - y0)), shift, ctrl)
        self.viewport.update()

    def _band_select(self, rect: QRectF, shift: bool, ctrl: bool) -> None:
        camera = self.viewport.camera
        hits = []
        for outline in self.viewport.outlines():
            screen = camera.to_screen(np.vstack(outline.polylines))
            inside = (
                (screen[:, 0] >= rect.left()) & (screen[:, 0] <= rect.right())
                & (screen[:, 1] >= rect.top()) & (screen[:, 1] <= rect.bottom())
            )
            if inside.all():
                hits.append(outline.part_id)
        points = self._points_in(rect)
        if points and not hits:
            self.editor.select_points(points)
            return
        self.editor.select(combine(self.editor.selection, hits, shift, ctrl))

    def _points_in(self, rect: QRectF) -> set[tuple[str, int, int]]:
        here = self.editor.key_view_here()
        if here is None:
            return set()
        found = set()
        for part_id in self.editor.selection:
            part_view = self.editor.doc.part(part_id).views.get(here.id)
            for path_index, path in enumerate(part_view.paths if part_view else []):
                screen = self.viewport.camera.to_screen(path.points)
                for index, (x, y) in enumerate(screen):
                    if rect.contains(float(x), float(y)) and index % 3 == 0:
                        found.add((part_id, path_index, index))
        return found

    def paint(self, painter: QPainter) -> None:
        if self.origin is None or self.corner is None or self.origin == self.corner:
            return
        (x0, y0), (x1, y1) = self.origin, self.corner
        painter.setPen(QPen(QColor(30, 120, 230), 1.0, Qt.PenStyle.DashLine))
        painter.setBrush(QColor(30, 120, 230, 40))
        painter.drawRect(QRectF(min(x0, x1), min(y0, y1), abs(x1 - x0), abs(y1 - y0)))
