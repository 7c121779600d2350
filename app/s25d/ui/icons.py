"""The tool bar's icons, drawn with QPainter (no image files to ship or to lose).

Each icon is a few strokes on a 24-unit grid, drawn at 1x and 2x so it stays crisp on
high-density screens; the disabled state is greyed by Qt itself.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

from PyQt6.QtCore import QPointF, QRectF, Qt
from PyQt6.QtGui import QColor, QIcon, QPainter, QPainterPath, QPen, QPixmap, QPolygonF

GRID = 24.0
INK = QColor(52, 58, 72)
ACCENT = QColor(30, 120, 230)

Drawing = Callable[[QPainter], None]


def _pen(painter: QPainter, color: QColor = INK, width: float = 1.8) -> None:
    painter.setPen(QPen(color, width, Qt.PenStyle.SolidLine, Qt.PenCapStyle.RoundCap, Qt.PenJoinStyle.RoundJoin))
    painter.setBrush(Qt.BrushStyle.NoBrush)


def _poly(points: Sequence[tuple[float, float]]) -> QPolygonF:
    return QPolygonF([QPointF(x, y) for x, y in points])


def _pen_tool(p: QPainter) -> None:
    _pen(p)
    p.drawPolygon(_poly([(5, 19), (7, 13), (16, 4), (20, 8), (11, 17)]))
    p.drawLine(QPointF(14, 6), QPointF(18, 10))
    p.setBrush(ACCENT)
    p.drawEllipse(QPointF(5, 19), 1.6, 1.6)


def _redraw_tool(p: QPainter) -> None:
    p.setPen(QPen(INK, 1.2, Qt.PenStyle.DashLine))
    p.drawEllipse(QRectF(2.5, 5, 12, 12))
    _pen(p, ACCENT, 1.8)
    p.drawEllipse(QRectF(7, 3, 13, 13))
    _pen(p)
    p.drawPolygon(_poly([(9, 22), (10.5, 18), (17, 11.5), (19.5, 14), (13, 20.5)]))


def _move_tool(p: QPainter) -> None:
    _pen(p)
    p.drawLine(QPointF(12, 3), QPointF(12, 21))
    p.drawLine(QPointF(3, 12), QPointF(21, 12))
    p.setBrush(INK)
    for tip, a, b in (((12, 2), (9, 6), (15, 6)), ((12, 22), (9, 18), (15, 18)),
                      ((2, 12), (6, 9), (6, 15)), ((22, 12), (18, 9), (18, 15))):
        p.drawPolygon(_poly([tip, a, b]))


def _select_tool(p: QPainter) -> None:
    _pen(p, ACCENT, 1.3)
    p.setPen(QPen(ACCENT, 1.3, Qt.PenStyle.DashLine))
    p.drawRect(QRectF(3, 3, 13, 11))
    _pen(p)
    p.setBrush(QColor(255, 255, 255))
    p.drawPolygon(_poly([(10, 8), (10, 21), (13, 18), (15.5, 22.5), (17.5, 21.5), (15, 17), (19, 17)]))


def _constraint_tool(p: QPainter) -> None:
    _pen(p)
    p.drawEllipse(QRectF(3, 4, 18, 16))
    path = QPainterPath(QPointF(6, 15))
    path.cubicTo(QPointF(9, 8), QPointF(14, 16), QPointF(18, 9))
    _pen(p, ACCENT, 2.2)
    p.drawPath(path)


def _stroke_kind(p: QPainter, ridge: bool) -> None:
    """A crease (a valley, V) or a ridge (a crest, Λ), as the surface's profile across the stroke."""
    profile = [(3, 18), (12, 7), (21, 18)] if ridge else [(3, 7), (12, 17), (21, 7)]
    p.setPen(Qt.PenStyle.NoPen)
    p.setBrush(QColor(205, 212, 228))
    p.drawPolygon(_poly([*profile, (21, 21), (3, 21)]))
    _pen(p, ACCENT, 2.2)
    p.drawPolyline(_poly(profile))


def _arrow_turn(p: QPainter, mirrored: bool) -> None:
    if mirrored:
        p.translate(GRID, 0)
        p.scale(-1, 1)
    _pen(p, INK, 2.0)
    path = QPainterPath(QPointF(19, 18))
    path.cubicTo(QPointF(19, 9), QPointF(13, 8), QPointF(7, 9))
    p.drawPath(path)
    p.setBrush(INK)
    p.drawPolygon(_poly([(3, 9), (8.5, 4.5), (8.5, 13.5)]))


def _fit(p: QPainter) -> None:
    _pen(p)
    for (x, y), (dx, dy) in (((3, 3), (1, 1)), ((21, 3), (-1, 1)), ((3, 21), (1, -1)), ((21, 21), (-1, -1))):
        p.drawLine(QPointF(x, y), QPointF(x + 5 * dx, y))
        p.drawLine(QPointF(x, y), QPointF(x, y + 5 * dy))
    p.setBrush(QColor(205, 212, 228))
    p.drawEllipse(QPointF(12, 12), 5, 5)


def _library(p: QPainter) -> None:
    for (x, y), color in (((7, 7), QColor(215, 70, 60)), ((17, 7), QColor(60, 150, 220)),
                          ((7, 17), QColor(240, 190, 60)), ((17, 17), QColor(110, 180, 90))):
        p.setPen(QPen(INK, 1.0))
        p.setBrush(color)
        p.drawEllipse(QPointF(x, y), 4.5, 4.5)
        p.setPen(Qt.PenStyle.NoPen)
        p.setBrush(QColor(255, 255, 255, 190))
        p.drawEllipse(QPointF(x - 1.5, y - 1.5), 1.3, 1.3)


DRAWINGS: dict[str, Drawing] = {
    "pen": _pen_tool,
    "redraw": _redraw_tool,
    "move": _move_tool,
    "select": _select_tool,
    "constraint": _constraint_tool,
    "crease": lambda p: _stroke_kind(p, False),
    "ridge": lambda p: _stroke_kind(p, True),
    "undo": lambda p: _arrow_turn(p, False),
    "redo": lambda p: _arrow_turn(p, True),
    "fit": _fit,
    "library": _library,
}


def icon(name: str) -> QIcon:
    """The named tool bar icon (see ``DRAWINGS``), at 24 and 48 pixels."""
    result = QIcon()
    for size in (24, 48):
        pixmap = QPixmap(size, size)
        pixmap.fill(Qt.GlobalColor.transparent)
        painter = QPainter(pixmap)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.scale(size / GRID, size / GRID)
        DRAWINGS[name](painter)
        painter.end()
        result.addPixmap(pixmap)
    return result
