"""A parameter panel generated from an effect's schema: one row per ``Param``.

float/int: a slider with a numeric field; bool: a check box; color: a swatch with a colour
dialog; enum: a combo box; texture: the document's images, the effect's built-in one, or a
PNG file to add. The tooltip of each row is the parameter's help text. A slider drag is one
gesture (``gestureStarted`` on press), so the editor makes it one undo step; Esc during the
drag puts the value back (``gestureCancelled``).
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QEvent, QObject, Qt
from PyQt6.QtGui import QKeyEvent
from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QSlider,
    QSpinBox,
    QWidget,
)

from s25d.effects.spec import EffectSpec, Param
from s25d.ui.signals import signal
from s25d.ui.widgets import ColorButton

SLIDER_STEPS = 1000
BUILTIN_TEXTURE = "(built-in)"
CHOOSE_TEXTURE = "Choose a PNG…"


class NumberRow(QWidget):
    """Slider + spin box for a float or int parameter, kept in step with each other."""

    valueEdited = signal(object)
    pressed = signal()
    cancelled = signal(object)  # Esc during a slider drag: the value before it

    def __init__(self, param: Param, value: float) -> None:
        super().__init__()
        self.param = param
        self.low = param.min if param.min is not None else 0.0
        self.high = param.max if param.max is not None else max(1.0, float(value) * 2 or 1.0)
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, SLIDER_STEPS)
        if param.type == "int":
            self.field: QSpinBox | QDoubleSpinBox = QSpinBox()
            self.field.setRange(int(self.low), int(self.high))
            self.field.setSingleStep(int(param.step or 1))
        else:
            self.field = QDoubleSpinBox()
            self.field.setDecimals(3)
            self.field.setRange(float(self.low), float(self.high))
            self.field.setSingleStep(float(param.step or (self.high - self.low) / 100.0))
        self.field.setKeyboardTracking(False)
        self.field.setFixedWidth(80)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.slider, 1)
        layout.addWidget(self.field)
        self.set_value(value)
        self._value_at_press: float = value
        self._cancelled = False
        self.slider.sliderPressed.connect(self._press)
        self.slider.valueChanged.connect(self._slid)
        self.field.valueChanged.connect(self._typed)
        self.slider.installEventFilter(self)  # type: ignore[arg-type]  # PyQt6 6.12's stub wants the slider's own type

    def _press(self) -> None:
        self._value_at_press = self.field.value()
        self._cancelled = False
        self.pressed.emit()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        """Esc while the slider is held cancels the drag; the rest of the drag is ignored."""
        kind = event.type()
        if kind == QEvent.Type.KeyPress and isinstance(event, QKeyEvent) and event.key() == Qt.Key.Key_Escape:
            if self.slider.isSliderDown() and not self._cancelled:
                self._cancelled = True
                self.set_value(self._value_at_press)
                self.cancelled.emit(self._value_at_press)
                return True
        if self._cancelled and kind in (QEvent.Type.MouseMove, QEvent.Type.MouseButtonRelease):
            if kind == QEvent.Type.MouseButtonRelease:
                self._cancelled = False
                self.slider.setSliderDown(False)
                self.set_value(self._value_at_press)
            return True
        return False

    def set_value(self, value: float) -> None:
        self.slider.blockSignals(True)
        self.field.blockSignals(True)
        span = max(self.high - self.low, 1e-12)
        self.slider.setValue(round((float(value) - self.low) / span * SLIDER_STEPS))
        self.field.setValue(int(value) if self.param.type == "int" else float(value))  # type: ignore[arg-type]  # an int field for int parameters
        self.slider.blockSignals(False)
        self.field.blockSignals(False)

    def _slid(self, position: int) -> None:
        if self._cancelled:
            return
        value: float = self.low + (self.high - self.low) * position / SLIDER_STEPS
        if self.param.step:
            value = self.low + round((value - self.low) / self.param.step) * self.param.step
        value = int(round(value)) if self.param.type == "int" else round(float(value), 6)
        self.field.blockSignals(True)
        self.field.setValue(value)  # type: ignore[arg-type]  # an int field for int parameters
        self.field.blockSignals(False)
        self.valueEdited.emit(value)

    def _typed(self, value: float) -> None:
        self.pressed.emit()
        self.set_value(value)
        self.valueEdited.emit(int(value) if self.param.type == "int" else float(value))


class ParamPanel(QWidget):
    """Edits the values of one material; emits ``paramEdited(name, value)``.

    ``gestureStarted`` comes before a run of edits that belong together (a slider drag);
    ``gestureCancelled`` when Esc ends that run, to be undone.
    ``textureChosen(name, asset_name, png_bytes)`` asks the owner to add an image asset.
    """

    paramEdited = signal(str, object)
    gestureStarted = signal()
    gestureCancelled = signal(str, object)  # a parameter's name and its value before the drag
    textureChosen = signal(str, str, bytes)

    def __init__(self) -> None:
        super().__init__()
        self.form = QFormLayout(self)
        self.rows: dict[str, QWidget] = {}
        self.spec: EffectSpec | None = None

    def build(self, spec: EffectSpec | None, values: dict[str, Any], assets: list[str], note: str = "") -> None:
        """Rebuild the rows for ``spec`` showing ``values`` (defaults for the rest); ``note`` when none."""
        while self.form.rowCount():
            self.form.removeRow(0)
        self.rows = {}
        self.spec = spec
        if spec is None:
            label = QLabel(note)
            label.setWordWrap(True)
            self.form.addRow(label)
            return
        for param in spec.parameters:
            value = values.get(param.name, param.default)
            widget = self._row(param, value, assets)
            tip = param.help or param.label or param.name
            widget.setToolTip(tip)
            label = QLabel(param.label or param.name)
            label.setToolTip(tip)
            self.form.addRow(label, widget)
            self.rows[param.name] = widget

    def _row(self, param: Param, value: Any, assets: list[str]) -> QWidget:
        name = param.name
        if param.type in ("float", "int"):
            row = NumberRow(param, value)
            row.pressed.connect(self.gestureStarted)
            row.cancelled.connect(lambda v, n=name: self.gestureCancelled.emit(n, v))
            row.valueEdited.connect(lambda v, n=name: self.paramEdited.emit(n, v))
            return row
        if param.type == "bool":
            box = QCheckBox()
            box.setChecked(bool(value))
            box.toggled.connect(lambda checked, n=name: self._edited(n, bool(checked)))
            return box
        if param.type == "color":
            button = ColorButton(tuple(value))
            button.colorChanged.connect(lambda rgba, n=name: self._edited(n, tuple(rgba)))
            return button
        if param.type == "enum":
            combo = QComboBox()
            combo.addItems(list(param.choices))
            combo.setCurrentText(str(value))
            combo.activated.connect(lambda i, n=name, c=combo: self._edited(n, c.itemText(i)))
            return combo
        return self._texture_row(param, str(value), assets)

    def _edited(self, name: str, value: object) -> None:
        """A one-step edit (a check box, a colour, a choice): a gesture of its own."""
        self.gestureStarted.emit()
        self.paramEdited.emit(name, value)

    def _texture_row(self, param: Param, value: str, assets: list[str]) -> QComboBox:
        combo = QComboBox()
        combo.addItem(BUILTIN_TEXTURE, "")
        for asset in assets:
            combo.addItem(asset.removeprefix("assets/"), asset)
        combo.addItem(CHOOSE_TEXTURE, None)
        combo.setCurrentIndex(max(0, combo.findData(value)))

        def chosen(index: int) -> None:
            data = combo.itemData(index)
            if data is None:
                self._choose_texture(param.name)
                return
            self.gestureStarted.emit()
            self.paramEdited.emit(param.name, data)

        combo.activated.connect(chosen)
        return combo

    def _choose_texture(self, name: str) -> None:
        path, _ = QFileDialog.getOpenFileName(self, "Choose a texture", "", "PNG images (*.png)")
        if path:
            from pathlib import Path

            file = Path(path)
            self.textureChosen.emit(name, f"assets/{file.name}", file.read_bytes())
