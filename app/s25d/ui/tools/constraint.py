"""The shading-constraint tool: draw crease or ridge strokes inside the selected part.

A freehand stroke (kept only where it lies inside the part) becomes an open path in the
part's constraints at the key view here; T (or the toolbar toggle) switches between crease
and ridge.
"""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPointF, Qt
from PyQt6.QtGui import QColor, QKeyEvent, QMouseEvent, QPainter, QPen

from s25d.commands.operations import InsertItem
from s25d.model.document import BezierPath, ConstraintKind, ShadingConstraint
from s25d.model.ids import unique_id
from s25d.ui.tools.base import Tool, ToolHost

MIN_STEP_PX = 3.0
MAX_STROKE_POINTS = 24
KIND_COLORS = {"crease": QColor(220, 60, 40), "ridge": QColor(40, 150, 70)}


class ConstraintTool(Tool):
    name = "constraint"
    label = "Shading constraint"
    shortcut = "C"
    tooltip = "Shading constraint (C): draw a crease or ridge stroke inside the selected part; T toggles crease/ridge"

    def __init__(self, viewport: ToolHost) -> None:
        super().__init__(viewport)
        self.kind: ConstraintKind = "crease"
        self.stroke: list[tuple[float, float]] = []
        self.screen: list[tuple[float, float]] = []
        self.part_id: str | None = None

    def toggle_kind(self) -> None:
        self.kind = "ridge" if self.kind == "crease" else "crease"
        self.viewport.status(f"Shading constraint: {self.kind}")

    def press(self, event: QMouseEvent) -> None:
        if len(self.editor.selection) != 1:
            self.viewport.status("Select one part to draw a shading constraint in it")
            return
        self.part_id = self.editor.selection[0]
        self.stroke, self.screen = [], []
        self._add(event)

    def _inside(self, point: tuple[float, float]) -> bool:
        return any(o.part_id == self.part_id and o.contains(point) for o in self.viewport.outlines())

    def _add(self, event: QMouseEvent) -> None:
        pos = event.position()
        if self.screen and np.hypot(pos.x() - self.screen[-1][0], pos.y() - self.screen[-1][1]) < MIN_STEP_PX:
            return
        point = self.model_pos(event)
        if self._inside(point):
            self.stroke.append(point)
            self.screen.append((pos.x(), pos.y()))
            self.viewport.update()

    def move(self, event: QMouseEvent) -> None:
        if self.part_id is not None:
            self._add(event)

    def release(self, event: QMouseEvent) -> None:
        part_id, stroke = self.part_id, self.stroke
        self.part_id, self.stroke, self.screen = None, [], []
        self.viewport.update()
        if part_id is None or len(stroke) < 2:
            return
        step = max(1, len(stroke) // MAX_STROKE_POINTS)
        points = np.array(stroke[::step] + ([stroke[-1]] if (len(stroke) - 1) % step else []))
        kind = self.kind

        def make(view_id: str) -> InsertItem:
            taken = (c.id for v in self.editor.doc.part(part_id).views.values() for c in v.constraints)
            constraint = ShadingConstraint(unique_id(f"{kind}-1", taken), BezierPath.from_polyline(points, closed=False), kind)
            return InsertItem(("parts", part_id, "views", view_id, "constraints"), constraint, label=f"Draw {kind}")

        self.editor.edit_in_key_view(make, adopt=[part_id])

    def key(self, event: QKeyEvent) -> bool:
        if event.key() == Qt.Key.Key_T:
            self.toggle_kind()
            return True
        if event.key() == Qt.Key.Key_Escape and self.part_id is not None:
            self.part_id, self.stroke, self.screen = None, [], []
            self.viewport.update()
            return True
        return False

    def paint(self, painter: QPainter) -> None:
        if len(self.screen) < 2:
            return
        painter.setPen(QPen(KIND_COLORS[self.kind], 2.0))
        painter.drawPolyline([QPointF(x, y) for x, y in self.screen])
