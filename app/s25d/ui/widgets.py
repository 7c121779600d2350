"""Small widgets shared by the docks and the material window."""
from __future__ import annotations

from collections.abc import Sequence

from PyQt6.QtGui import QColor
from PyQt6.QtWidgets import QColorDialog, QPushButton, QWidget

from s25d.model.document import RGBA
from s25d.ui.signals import signal


def to_qcolor(rgba: Sequence[float]) -> QColor:
    """3 or 4 floats in [0, 1] (alpha 1 when left out) as a QColor, clamped."""
    values = [float(c) for c in rgba] + [1.0] * (4 - len(rgba))
    return QColor.fromRgbF(*[min(1.0, max(0.0, v)) for v in values[:4]])


def from_qcolor(color: QColor) -> RGBA:
    return (round(color.redF(), 4), round(color.greenF(), 4), round(color.blueF(), 4), round(color.alphaF(), 4))


class ColorButton(QPushButton):
    """A swatch that opens a colour dialog; emits ``colorChanged`` with RGBA floats."""

    colorChanged = signal(tuple)

    def __init__(self, rgba: RGBA = (1.0, 1.0, 1.0, 1.0), alpha: bool = True, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.alpha = alpha
        self.setFixedSize(48, 22)
        self.rgba: RGBA = rgba
        self.set_color(rgba)
        self.clicked.connect(self.choose)

    def set_color(self, rgba: Sequence[float]) -> None:
        color = to_qcolor(rgba)
        self.rgba = from_qcolor(color)
        self.setStyleSheet(f"background-color: {color.name()}; border: 1px solid #667;")

    def choose(self) -> None:
        options = QColorDialog.ColorDialogOption.ShowAlphaChannel if self.alpha else QColorDialog.ColorDialogOption(0)
        color = QColorDialog.getColor(to_qcolor(self.rgba), self, "Choose a colour", options)
        if color.isValid():
            self.set_color(from_qcolor(color))
            self.colorChanged.emit(self.rgba)
