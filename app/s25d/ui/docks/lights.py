"""The lights dock: pick a light, set its direction by dragging on a small sphere.

The dot on the sphere is where the light hits it head-on (the direction toward the light,
seen from the viewer); dragging it is one undo step, and Esc during the drag cancels it. Colour, intensity, whether
the light casts shadows (and how soft and how dark they are; each change one undo step) and whether lights
stay with the camera or turn with the model are set below.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from PyQt6.QtCore import QPointF, Qt
from PyQt6.QtGui import QColor, QKeyEvent, QMouseEvent, QPainter, QPaintEvent, QPen, QRadialGradient
from PyQt6.QtWidgets import QCheckBox, QComboBox, QDoubleSpinBox, QFormLayout, QHBoxLayout, QPushButton, QWidget

from s25d.commands.operations import InsertItem, RemoveItem, SetValue
from s25d.model.document import Light
from s25d.model.ids import unique_id
from s25d.ui.editor_state import Editor
from s25d.ui.signals import signal
from s25d.ui.widgets import ColorButton

SPHERE_PX = 120


def direction_from_disk(x: float, y: float) -> tuple[float, float, float]:
    """A unit direction from a point of the unit disk (x right, y up); outside it, on the rim."""
    r = math.hypot(x, y)
    if r >= 1.0:
        return (x / r, y / r, 0.0)
    return (x, y, math.sqrt(max(0.0, 1.0 - r * r)))


class LightSphere(QWidget):
    """A shaded sphere with a draggable highlight; emits the new direction while dragging."""

    dragStarted = signal()
    directionDragged = signal(tuple)
    dragCancelled = signal()

    def __init__(self) -> None:
        super().__init__()
        self.direction = (0.4, 0.5, 0.77)
        self.setFixedSize(SPHERE_PX, SPHERE_PX)
        self.setToolTip("Drag to set where the light comes from (Esc cancels the drag)")
        self.setFocusPolicy(Qt.FocusPolicy.ClickFocus)
        self._dragging = False

    def set_direction(self, direction: Sequence[float]) -> None:
        x, y, z = (float(c) for c in direction)
        self.direction = (x, y, z)
        self.update()

    def _disk(self, pos: QPointF) -> tuple[float, float]:
        radius = SPHERE_PX / 2.0 - 4
        return ((pos.x() - SPHERE_PX / 2.0) / radius, (SPHERE_PX / 2.0 - pos.y()) / radius)

    def mousePressEvent(self, event: QMouseEvent) -> None:
        if event.button() != Qt.MouseButton.LeftButton:
            return
        self.setFocus()
        self._dragging = True
        self.dragStarted.emit()
        self.mouseMoveEvent(event)

    def mouseMoveEvent(self, event: QMouseEvent) -> None:
        if self._dragging and event.buttons() & Qt.MouseButton.LeftButton:
            self.directionDragged.emit(direction_from_disk(*self._disk(event.position())))

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:
        self._dragging = False

    def keyPressEvent(self, event: QKeyEvent) -> None:
        if event.key() == Qt.Key.Key_Escape and self._dragging:
            self._dragging = False
            self.dragCancelled.emit()
            return
        super().keyPressEvent(event)

    def paintEvent(self, event: QPaintEvent) -> None:
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        radius = SPHERE_PX / 2.0 - 4
        center = QPointF(SPHERE_PX / 2.0, SPHERE_PX / 2.0)
        x, y, z = self.direction
        spot = QPointF(center.x() + x * radius, center.y() - y * radius)
        gradient = QRadialGradient(spot, radius * 1.9)
        gradient.setColorAt(0.0, QColor(255, 250, 235))
        gradient.setColorAt(0.5, QColor(150, 150, 165))
        gradient.setColorAt(1.0, QColor(35, 35, 45))
        painter.setPen(QPen(QColor(60, 60, 70), 1.0))
        painter.setBrush(gradient)
        painter.drawEllipse(center, radius, radius)
        painter.setPen(QPen(QColor(30, 120, 230), 2.0))
        painter.setBrush(QColor(255, 255, 255) if z >= 0 else QColor(120, 120, 120))
        painter.drawEllipse(spot, 5, 5)
        painter.end()


class LightsDock(QWidget):
    def __init__(self, editor: Editor) -> None:
        super().__init__()
        self.editor = editor
        self.light_combo = QComboBox()
        self.light_combo.setToolTip("The light to edit")
        self.light_combo.currentIndexChanged.connect(self.refresh)
        self.add_button = QPushButton("Add")
        self.add_button.setToolTip("Add a light (up to 8)")
        self.remove_button = QPushButton("Remove")
        self.add_button.clicked.connect(self.add_light)
        self.remove_button.clicked.connect(self.remove_light)
        self.sphere = LightSphere()
        self.sphere.dragStarted.connect(self._begin_drag)
        self.sphere.directionDragged.connect(self._drag_direction)
        self.sphere.dragCancelled.connect(self._cancel_drag)
        self.color_button = ColorButton(alpha=False)
        self.color_button.setToolTip("The light's colour")
        self.color_button.colorChanged.connect(self._set_color)
        self.intensity = QDoubleSpinBox()
        self.intensity.setRange(0.0, 10.0)
        self.intensity.setSingleStep(0.1)
        self.intensity.setToolTip("How bright the light is")
        self.intensity.editingFinished.connect(self._set_intensity)
        self.shadows = QCheckBox("Casts shadows")
        self.shadows.setToolTip("The light casts shadows between parts and the parts shadow themselves")
        self.shadows.clicked.connect(self._set_shadows)
        self.softness = self._unit_spin("How soft the shadow's edge is: 0 hard, 1 soft")
        self.softness.editingFinished.connect(lambda: self._set_shadow_value("shadow_softness", self.softness, "Shadow softness"))
        self.strength = self._unit_spin("How much of this light a shadow takes away: 1 all of it")
        self.strength.editingFinished.connect(lambda: self._set_shadow_value("shadow_strength", self.strength, "Shadow strength"))
        self.space_combo = QComboBox()
        self.space_combo.addItems(["view", "model"])
        self.space_combo.setToolTip("view: lights stay with the camera; model: they turn with the model")
        self.space_combo.activated.connect(self._set_space)
        row = QHBoxLayout()
        row.addWidget(self.light_combo, 1)
        row.addWidget(self.add_button)
        row.addWidget(self.remove_button)
        layout = QFormLayout(self)
        layout.addRow(row)
        layout.addRow(self.sphere)
        layout.addRow("Colour", self.color_button)
        layout.addRow("Intensity", self.intensity)
        layout.addRow(self.shadows)
        layout.addRow("Shadow softness", self.softness)
        layout.addRow("Shadow strength", self.strength)
        layout.addRow("Lights turn with", self.space_combo)
        self._merge_key: tuple | None = None
        editor.changed.connect(self._reload)
        editor.documentReplaced.connect(self._reload)
        self._reload()

    @staticmethod
    def _unit_spin(tip: str) -> QDoubleSpinBox:
        spin = QDoubleSpinBox()
        spin.setRange(0.0, 1.0)
        spin.setSingleStep(0.05)
        spin.setToolTip(tip)
        return spin

    def light(self) -> Light | None:
        lights = self.editor.doc.lights
        index = self.light_combo.currentIndex()
        return lights[index] if 0 <= index < len(lights) else None

    def _reload(self) -> None:
        current = self.light_combo.currentIndex()
        self.light_combo.blockSignals(True)
        self.light_combo.clear()
        self.light_combo.addItems([light.id for light in self.editor.doc.lights])
        self.light_combo.setCurrentIndex(min(max(current, 0), len(self.editor.doc.lights) - 1))
        self.light_combo.blockSignals(False)
        self.refresh()

    def refresh(self) -> None:
        light = self.light()
        for widget in (self.sphere, self.color_button, self.intensity, self.remove_button, self.shadows):
            widget.setEnabled(light is not None)
        for widget in (self.softness, self.strength):
            widget.setEnabled(light is not None and light.cast_shadows)
        self.space_combo.setCurrentText(self.editor.doc.light_space)
        if light is None:
            return
        self.sphere.set_direction(light.direction)
        self.color_button.set_color(light.color)
        self.intensity.setValue(light.intensity)
        self.shadows.setChecked(light.cast_shadows)
        self.softness.setValue(light.shadow_softness)
        self.strength.setValue(light.shadow_strength)

    def _begin_drag(self) -> None:
        self._merge_key = ("light", self.editor.begin_gesture())

    def _cancel_drag(self) -> None:
        if self._merge_key is not None:
            self.editor.cancel_gesture(self._merge_key)
            self._merge_key = None
        self.refresh()

    def _drag_direction(self, direction: tuple) -> None:
        light = self.light()
        if light is not None:
            self.editor.push(SetValue(("lights", light.id, "direction"), tuple(direction), "Light direction", self._merge_key))

    def _set_color(self, rgba: tuple) -> None:
        light = self.light()
        if light is not None:
            self.editor.push(SetValue(("lights", light.id, "color"), tuple(rgba[:3]), "Light colour"))

    def _set_intensity(self) -> None:
        light = self.light()
        if light is not None and light.intensity != self.intensity.value():
            self.editor.push(SetValue(("lights", light.id, "intensity"), self.intensity.value(), "Light intensity"))

    def _set_shadows(self, checked: bool) -> None:
        light = self.light()
        if light is not None and light.cast_shadows != checked:
            self.editor.push(SetValue(("lights", light.id, "cast_shadows"), bool(checked), "Light shadows"))

    def _set_shadow_value(self, name: str, spin: QDoubleSpinBox, label: str) -> None:
        light = self.light()
        if light is not None and getattr(light, name) != spin.value():
            self.editor.push(SetValue(("lights", light.id, name), spin.value(), label))

    def _set_space(self, index: int) -> None:
        space = self.space_combo.itemText(index)
        if space != self.editor.doc.light_space:
            self.editor.push(SetValue(("light_space",), space, "Light space"))

    def add_light(self) -> None:
        if len(self.editor.doc.lights) >= 8:
            return
        light_id = unique_id("light", (light.id for light in self.editor.doc.lights))
        self.editor.push(InsertItem(("lights",), Light(light_id, (-0.5, 0.3, 0.81), intensity=0.5), label="Add light"))
        self.light_combo.setCurrentIndex(len(self.editor.doc.lights) - 1)

    def remove_light(self) -> None:
        light = self.light()
        if light is not None:
            self.editor.push(RemoveItem(("lights",), light.id, "Remove light"))
