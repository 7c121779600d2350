"""The view cube in the viewport's upper-right corner: click to snap, drag to orbit.

Each visible face is split 3×3: its centre snaps to that face, its border cells to the
edge, its corner cells to the corner (26 orientations). The cube turns with the model
(Rx(pitch)·Ry(yaw)), so the face toward the viewer is the side being looked at. Four small
arrows around it turn the model by 90° (looking straight at a face, the neighbouring faces
are edge-on and could not be clicked otherwise).
"""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPointF, QRectF, Qt
from PyQt6.QtGui import QColor, QFont, QPainter, QPen, QPolygonF, QTransform

from s25d.ui.geometry import view_rotation

CUBE_SIZE_PX = 96
CUBE_MARGIN_PX = 14
_EXTENT = 1.8  # the projected cube's half-size in cube units (a bit more than sqrt(3))
ARROW_PX = 7.0
# arrow name -> (direction on screen, change of (pitch, yaw) in degrees)
ARROWS = {
    "up": ((0.0, -1.0), (90.0, 0.0)),
    "down": ((0.0, 1.0), (-90.0, 0.0)),
    "left": ((-1.0, 0.0), (0.0, 90.0)),
    "right": ((1.0, 0.0), (0.0, -90.0)),
}

LABEL_UNITS = 30.0  # a face's half-size in the units its label is laid out in
LABEL_PX = 13
# normal, u axis (screen right when facing it), v axis (screen up), label. Faces are named
# from the viewer's side as docs/FORMAT.md orients the model: Front is +z (toward the viewer at
# yaw 0), Left is -x (the viewer's left in the front view; facing the viewer at yaw 90), Right
# +x (yaw -90), Top +y (pitch 90).
FACES = [
    ((0, 0, 1), (1, 0, 0), (0, 1, 0), "Front"),
    ((0, 0, -1), (-1, 0, 0), (0, 1, 0), "Back"),
    ((1, 0, 0), (0, 0, -1), (0, 1, 0), "Right"),
    ((-1, 0, 0), (0, 0, 1), (0, 1, 0), "Left"),
    ((0, 1, 0), (1, 0, 0), (0, 0, -1), "Top"),
    ((0, -1, 0), (1, 0, 0), (0, 0, 1), "Bottom"),
]


class ViewCube:
    """Geometry, picking and painting of the cube for a widget of a given width."""

    def __init__(self) -> None:
        self.hover: tuple[int, int, int] | None = None

    def rect(self, widget_width: int) -> QRectF:
        return QRectF(widget_width - CUBE_SIZE_PX - CUBE_MARGIN_PX, CUBE_MARGIN_PX, CUBE_SIZE_PX, CUBE_SIZE_PX)

    def _project(self, rect: QRectF, rotation: np.ndarray, points: np.ndarray) -> np.ndarray:
        view = points @ rotation.T
        half = rect.width() / 2.0 / _EXTENT
        return np.stack([rect.center().x() + view[:, 0] * half, rect.center().y() - view[:, 1] * half], axis=1)

    def _visible_faces(self, rotation: np.ndarray) -> list[tuple[float, tuple]]:
        faces = []
        for face in FACES:
            facing = float((rotation @ np.array(face[0], dtype=float))[2])
            if facing > 1e-6:
                faces.append((facing, face))
        return sorted(faces, key=lambda item: -item[0])

    def pick(self, x: float, y: float, widget_width: int, pitch: float, yaw: float) -> tuple[int, int, int] | None:
        """The model-space direction (integer vector) of the face, edge or corner under (x, y)."""
        rect = self.rect(widget_width)
        if not rect.contains(x, y):
            return None
        rotation = view_rotation(pitch, yaw)
        for _, (normal, u, v, _label) in self._visible_faces(rotation):
            n, uu, vv = (np.array(a, dtype=float) for a in (normal, u, v))
            origin, pu, pv = self._project(rect, rotation, np.array([n, n + uu, n + vv]))
            basis = np.stack([pu - origin, pv - origin], axis=1)
            if abs(np.linalg.det(basis)) < 1e-6:
                continue
            a, b = np.linalg.solve(basis, np.array([x, y]) - origin)
            if abs(a) <= 1.0 and abs(b) <= 1.0:
                cell = lambda t: 0 if abs(t) <= 1.0 / 3.0 else (1 if t > 0 else -1)  # noqa: E731
                direction = n + cell(a) * uu + cell(b) * vv
                i, j, k = (int(round(c)) for c in direction)
                return i, j, k
        return None

    def _arrow_tip(self, rect: QRectF, name: str) -> QPointF:
        (dx, dy), _ = ARROWS[name]
        reach = rect.width() / 2.0 - 2.0
        return QPointF(rect.center().x() + dx * reach, rect.center().y() + dy * reach)

    def pick_arrow(self, x: float, y: float, widget_width: int) -> tuple[float, float] | None:
        """The (pitch, yaw) change of the arrow under (x, y), if any."""
        rect = self.rect(widget_width)
        for name, ((dx, dy), turn) in ARROWS.items():
            tip = self._arrow_tip(rect, name)
            cx, cy = tip.x() - dx * ARROW_PX, tip.y() - dy * ARROW_PX
            if abs(x - cx) <= ARROW_PX + 2 and abs(y - cy) <= ARROW_PX + 2:
                return turn
        return None

    def _paint_arrows(self, painter: QPainter, rect: QRectF) -> None:
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(90, 96, 110, 170))
        for name, ((dx, dy), _turn) in ARROWS.items():
            tip = self._arrow_tip(rect, name)
            base = QPointF(tip.x() - dx * ARROW_PX * 1.4, tip.y() - dy * ARROW_PX * 1.4)
            side = QPointF(-dy * ARROW_PX, dx * ARROW_PX)
            painter.drawPolygon(QPolygonF([tip, base + side, base - side]))

    def paint(self, painter: QPainter, widget_width: int, pitch: float, yaw: float) -> None:
        rect = self.rect(widget_width)
        rotation = view_rotation(pitch, yaw)
        painter.save()
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        font = QFont(painter.font())
        font.setPixelSize(LABEL_PX)
        font.setBold(True)
        painter.setFont(font)
        self._paint_arrows(painter, rect)
        for facing, (normal, u, v, label) in reversed(self._visible_faces(rotation)):
            n, uu, vv = (np.array(a, dtype=float) for a in (normal, u, v))
            corners = np.array([n - uu - vv, n + uu - vv, n + uu + vv, n - uu + vv])
            screen = self._project(rect, rotation, corners)
            shade = int(205 + 45 * facing)
            painter.setPen(QPen(QColor(90, 96, 110), 1.0))
            painter.setBrush(QColor(shade - 10, shade - 5, min(255, shade + 5), 235))
            painter.drawPolygon(QPolygonF([QPointF(float(px), float(py)) for px, py in screen]))
            if self.hover is not None and np.dot(self.hover, n) > 0:
                self._paint_hover(painter, rect, rotation, n, uu, vv)
            if facing > 0.2:
                self._paint_label(painter, rect, rotation, n, uu, vv, label, facing)
        painter.restore()

    def face_label(self, pitch: float, yaw: float) -> str | None:
        """The name of the face looking straight at the viewer, if one does."""
        rotation = view_rotation(pitch, yaw)
        for normal, _u, _v, label in FACES:
            if (rotation @ np.array(normal, dtype=float))[2] > 1.0 - 1e-6:
                return label
        return None

    def _paint_label(self, painter: QPainter, rect: QRectF, rotation: np.ndarray, n, uu, vv, label: str, facing: float) -> None:
        """The label printed on the face itself: it turns and foreshortens with the cube."""
        origin, pu, pv = self._project(rect, rotation, np.array([n, n + uu, n + vv]))
        a, b = (pu - origin) / LABEL_UNITS, (origin - pv) / LABEL_UNITS  # text's x right, y down
        painter.save()
        painter.setTransform(QTransform(a[0], a[1], b[0], b[1], origin[0], origin[1]), True)
        painter.setPen(QColor(40, 44, 56, int(255 * min(1.0, facing * 1.6))))
        span = LABEL_UNITS
        painter.drawText(QRectF(-span, -span / 2, 2 * span, span), Qt.AlignmentFlag.AlignCenter, label)
        painter.restore()

    def _paint_hover(self, painter: QPainter, rect: QRectF, rotation: np.ndarray, n, uu, vv) -> None:
        hover = np.array(self.hover, dtype=float)
        ia, ib = float(np.dot(hover, uu)), float(np.dot(hover, vv))
        lo_a, hi_a = (-1 / 3, 1 / 3) if ia == 0 else ((1 / 3, 1) if ia > 0 else (-1, -1 / 3))
        lo_b, hi_b = (-1 / 3, 1 / 3) if ib == 0 else ((1 / 3, 1) if ib > 0 else (-1, -1 / 3))
        cell = np.array([n + lo_a * uu + lo_b * vv, n + hi_a * uu + lo_b * vv, n + hi_a * uu + hi_b * vv, n + lo_a * uu + hi_b * vv])
        screen = self._project(rect, rotation, cell)
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(30, 120, 230, 90))  # light enough for the label printed over it
        painter.drawPolygon(QPolygonF([QPointF(float(px), float(py)) for px, py in screen]))
