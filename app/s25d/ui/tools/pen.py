"""The pen: click to place points, drag to pull tangents, click the first point to close.

Enter or a double click ends an open curve; Esc drops the curve in progress; Backspace
removes the last point. A closed curve becomes a filled part, an open one a stroke part,
in the key view at the current orientation (created there if there is none).
"""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QColor, QKeyEvent, QMouseEvent, QPainter, QPainterPath, QPen

from s25d.commands.operations import InsertItem
from s25d.model.document import BezierPath, Part, PartView, Stroke
from s25d.model.ids import unique_id
from s25d.ui.geometry import sample_path
from s25d.ui.tools.base import HANDLE_PICK_PX, Tool, ToolHost, screen_points

FILL_PALETTE = [
    (0.91, 0.72, 0.55, 1.0),
    (0.62, 0.78, 0.90, 1.0),
    (0.75, 0.88, 0.62, 1.0),
    (0.95, 0.82, 0.45, 1.0),
    (0.85, 0.65, 0.85, 1.0),
    (0.95, 0.60, 0.55, 1.0),
]
MIN_HANDLE = 1e-9


def bezier_from_anchors(anchors: np.ndarray, handles: np.ndarray, closed: bool) -> BezierPath:
    """A cubic spline through ``anchors``; ``handles`` are each anchor's outgoing tangent vector.

    A zero handle gives a straight segment end (control point a third of the way along).
    """
    n = len(anchors)
    rows = []
    count = n if closed else n - 1
    for i in range(count):
        j = (i + 1) % n
        p, q = anchors[i], anchors[j]
        out = p + handles[i] if np.hypot(*handles[i]) > MIN_HANDLE else p + (q - p) / 3.0
        inc = q - handles[j] if np.hypot(*handles[j]) > MIN_HANDLE else q + (p - q) / 3.0
        rows.extend([p, out, inc])
    if not closed:
        rows.append(anchors[-1])
    return BezierPath(np.array(rows), closed)


class PenTool(Tool):
    name = "pen"
    label = "Pen"
    shortcut = "P"
    tooltip = "Pen (P): click to place points, drag to pull tangents, click the first point to close; Enter ends an open curve, Esc cancels"

    def __init__(self, viewport: ToolHost) -> None:
        super().__init__(viewport)
        self.anchors: list[tuple[float, float]] = []
        self.handles: list[tuple[float, float]] = []
        self.dragging = False
        self.hover: tuple[float, float] | None = None

    def press(self, event: QMouseEvent) -> None:
        pos = self.model_pos(event)
        if len(self.anchors) >= 2 and self._near_first(event):
            self.finish(closed=True)
            return
        self.anchors.append(pos)
        self.handles.append((0.0, 0.0))
        self.dragging = True
        self.viewport.update()

    def move(self, event: QMouseEvent) -> None:
        pos = self.model_pos(event)
        self.hover = pos
        if self.dragging and self.anchors:
            ax, ay = self.anchors[-1]
            self.handles[-1] = (pos[0] - ax, pos[1] - ay)
        self.viewport.update()

    def release(self, event: QMouseEvent) -> None:
        self.dragging = False

    def double_click(self, event: QMouseEvent) -> None:
        if len(self.anchors) >= 2:
            self.finish(closed=False)

    def key(self, event: QKeyEvent) -> bool:
        if event.key() == Qt.Key.Key_Escape and self.anchors:
            self.cancel()
            return True
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and len(self.anchors) >= 2:
            self.finish(closed=False)
            return True
        if event.key() == Qt.Key.Key_Backspace and self.anchors:
            self.anchors.pop()
            self.handles.pop()
            self.viewport.update()
            return True
        return False

    def deactivate(self) -> None:
        if len(self.anchors) >= 2:
            self.finish(closed=False)
        self.cancel()

    def cancel(self) -> None:
        self.anchors, self.handles, self.dragging = [], [], False
        self.viewport.update()

    def _near_first(self, event: QMouseEvent) -> bool:
        first = self.viewport.camera.to_screen(np.array([self.anchors[0]]))[0]
        return float(np.hypot(first[0] - event.position().x(), first[1] - event.position().y())) <= HANDLE_PICK_PX

    def current_path(self, closed: bool = False) -> BezierPath:
        return bezier_from_anchors(np.array(self.anchors), np.array(self.handles), closed)

    def finish(self, closed: bool) -> None:
        """Turn the curve in progress into a new part (one undo step)."""
        path = self.current_path(closed)
        doc = self.editor.doc
        part_id = unique_id(f"shape-{len(doc.parts) + 1}", (p.id for p in doc.parts))
        fill = FILL_PALETTE[len(doc.parts) % len(FILL_PALETTE)]

        def make(view_id: str) -> InsertItem:
            part = Part(
                part_id,
                name=f"Shape {len(doc.parts) + 1}",
                views={view_id: PartView([path], fill=fill)},
                kind="fill" if closed else "stroke",
                stroke=None if closed else Stroke(width=2.0),
            )
            return InsertItem(("parts",), part, label="Draw shape" if closed else "Draw curve")

        self.anchors, self.handles, self.dragging = [], [], False
        self.editor.edit_in_key_view(make)
        self.editor.select([part_id])
        self.viewport.update()

    def paint(self, painter: QPainter) -> None:
        if not self.anchors:
            return
        accent = QColor(30, 120, 230)
        if len(self.anchors) >= 2:
            curve = QPainterPath()
            points = screen_points(self.viewport, sample_path(self.current_path(False)))
            curve.moveTo(points[0])
            for point in points[1:]:
                curve.lineTo(point)
            painter.setPen(QPen(accent, 1.6))
            painter.setBrush(Qt.BrushStyle.NoBrush)
            painter.drawPath(curve)
        if self.hover is not None and not self.dragging:
            last, hover, first = screen_points(self.viewport, np.array([self.anchors[-1], self.hover, self.anchors[0]]))
            painter.setPen(QPen(accent, 1.0, Qt.PenStyle.DashLine))
            painter.drawLine(last, hover)
            closing = len(self.anchors) >= 2 and np.hypot(first.x() - hover.x(), first.y() - hover.y()) <= HANDLE_PICK_PX
            if closing:  # a click here closes the shape
                painter.setPen(QPen(accent, 2.0))
                painter.drawEllipse(first, HANDLE_PICK_PX + 2, HANDLE_PICK_PX + 2)
        painter.setPen(QPen(accent, 1.0))
        for index, ((ax, ay), (hx, hy)) in enumerate(zip(self.anchors, self.handles)):
            anchor, out, inc = screen_points(self.viewport, np.array([(ax, ay), (ax + hx, ay + hy), (ax - hx, ay - hy)]))
            if hx or hy:
                painter.drawLine(inc, out)
                painter.drawEllipse(out, 2.5, 2.5)
                painter.drawEllipse(inc, 2.5, 2.5)
            painter.setBrush(QColor(255, 255, 255) if index else accent)
            painter.drawRect(int(anchor.x()) - 3, int(anchor.y()) - 3, 7, 7)
            painter.setBrush(Qt.BrushStyle.NoBrush)



