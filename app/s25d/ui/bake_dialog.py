"""File ▸ Export ▸ Sprite sheets: the options of ``s25d bake`` as a dialog.

Directions (yaws round the circle, pitches), animation frames, cell size, which maps
(colour, unlit albedo, normal, depth) and the depth map's bits, the game engine whose
conventions to follow, and those conventions one by one where the engine's are not wanted
(normal map green, colour space, pivot), normals in view or model space, padding with
extrusion, power-of-two sheets. The values are a ``BakeOptions``; the bake itself runs in
``ExportActions.bake`` under a progress dialog with Cancel.
"""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QHBoxLayout,
    QLineEdit,
    QPushButton,
    QSpinBox,
    QWidget,
)

from s25d.errors import S25DError
from s25d.export.bake import ALL_MAPS, BakeOptions

ENGINE_CHOICES = [("generic", "Generic"), ("godot3", "Godot 3"), ("godot4", "Godot 4"), ("unity", "Unity")]
GREEN_CHOICES = [(None, "As the engine wants"), ("up", "Green up (OpenGL: Godot 4, Unity)"),
                 ("down", "Green down (DirectX, Unreal, Godot 3's 2D lights)")]
COLOR_SPACE_CHOICES = [(None, "As the engine wants"), ("srgb", "sRGB"), ("linear", "Linear")]
PIVOT_CHOICES = [(None, "As the engine wants"), ("origin", "Model origin"), ("ground", "Ground under the origin"),
                 ("centre", "Centre of the sprite")]
SPACE_CHOICES = [("view", "View space (usual for sprites)"), ("model", "Model space")]
DEPTH_BITS_CHOICES = [(16, "16-bit gray (near white)"), (8, "8-bit gray (near white)")]
MAP_LABELS = {"color": "Colour (lit)", "albedo": "Albedo (unlit)", "normal": "Normal map", "depth": "Depth map"}
MAP_TIPS = {
    "color": "The model shaded by its materials: for sprites shown as they are (pre-lit)",
    "albedo": "Each part's base colour, unlit: for an engine that lights the sprite with its normal map",
    "normal": "The normal field, for an engine's 2D lights",
    "depth": "Per-pixel depth, near white: for shadows, parallax or sorting",
}


def parse_pitches(text: str) -> tuple[float, ...]:
    """"0, 30" -> (0.0, 30.0); S25DError naming the field otherwise."""
    try:
        pitches = tuple(float(part) for part in text.replace(";", ",").split(",") if part.strip())
    except ValueError:
        raise S25DError(f"pitches '{text}': write numbers in degrees separated by commas, e.g. 0, 30") from None
    if not pitches:
        raise S25DError("pitches: give at least one, e.g. 0")
    return pitches


class BakeDialog(QDialog):
    """Asks where and how to bake; ``options()``, ``folder()`` and ``name()`` read the answers."""

    def __init__(self, name: str, folder: str = "", parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("Export sprite sheets")
        self.folder_edit = QLineEdit(folder)
        self.folder_edit.setToolTip("The folder the sheets and the JSON manifest are written to")
        browse = QPushButton("Choose…")
        browse.clicked.connect(self._browse)
        folder_row = QHBoxLayout()
        folder_row.addWidget(self.folder_edit, 1)
        folder_row.addWidget(browse)
        self.name_edit = QLineEdit(name)
        self.name_edit.setToolTip("Files are NAME_color.png, NAME_albedo.png, NAME_normal.png, NAME_depth.png and NAME.json")
        self.yaws = self._spin(1, 360, 8, "How many directions round the model (8: every 45°)")
        self.yaw_offset = self._double(-360.0, 360.0, 0.0, "The yaw of the first direction, in degrees")
        self.pitches = QLineEdit("0")
        self.pitches.setToolTip("One ring of directions per pitch, degrees separated by commas (e.g. 0, 30)")
        self.frames = self._spin(1, 1000, 1, "Frames per direction (more than 1 for animated effects)")
        self.fps = self._double(0.1, 240.0, 12.0, "Frames per second of the animation")
        self.width_spin = self._spin(8, 4096, 256, "Cell width in pixels")
        self.height_spin = self._spin(8, 4096, 256, "Cell height in pixels")
        size_row = QHBoxLayout()
        size_row.addWidget(self.width_spin)
        size_row.addWidget(self.height_spin)
        self.maps: dict[str, QCheckBox] = {}
        maps_row = QHBoxLayout()
        for kind in ALL_MAPS:
            box = QCheckBox(MAP_LABELS[kind])
            box.setChecked(True)
            box.setToolTip(MAP_TIPS[kind])
            self.maps[kind] = box
            maps_row.addWidget(box)
        self.engine = self._combo(ENGINE_CHOICES, "The engine whose normal-map green, colour space and pivot the sheets follow")
        self.green = self._combo(GREEN_CHOICES, "Engines disagree on the normal map's green channel")
        self.color_space = self._combo(COLOR_SPACE_CHOICES, "How the colour and albedo sheets store colours")
        self.pivot = self._combo(PIVOT_CHOICES, "The manifest's pivot, in whole pixels")
        self.space = self._combo(SPACE_CHOICES, "View space: lights move with the screen; model space: normals turn with the model")
        self.depth_bits = self._combo(DEPTH_BITS_CHOICES, "Precision of the depth map: 16-bit, or 8-bit for engines that read only 8")
        self.padding = self._spin(0, 64, 2, "Gutter between cells, so atlas filtering does not bleed")
        self.extrude = QCheckBox("Extrude edge pixels into the gutter")
        self.extrude.setChecked(True)
        self.power_of_two = QCheckBox("Power-of-two sheet size")
        form = QFormLayout(self)
        form.addRow("Folder", folder_row)
        form.addRow("Name", self.name_edit)
        form.addRow("Directions", self.yaws)
        form.addRow("First yaw", self.yaw_offset)
        form.addRow("Pitches", self.pitches)
        form.addRow("Frames", self.frames)
        form.addRow("Frame rate", self.fps)
        form.addRow("Cell size", size_row)
        form.addRow("Maps", maps_row)
        form.addRow("Engine", self.engine)
        form.addRow("Normal map", self.green)
        form.addRow("Colour space", self.color_space)
        form.addRow("Pivot", self.pivot)
        form.addRow("Normals in", self.space)
        form.addRow("Depth map", self.depth_bits)
        form.addRow("Padding", self.padding)
        form.addRow("", self.extrude)
        form.addRow("", self.power_of_two)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.button(QDialogButtonBox.StandardButton.Ok).setText("Bake")
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    @staticmethod
    def _spin(low: int, high: int, value: int, tip: str) -> QSpinBox:
        spin = QSpinBox()
        spin.setRange(low, high)
        spin.setValue(value)
        spin.setToolTip(tip)
        return spin

    @staticmethod
    def _double(low: float, high: float, value: float, tip: str) -> QDoubleSpinBox:
        spin = QDoubleSpinBox()
        spin.setRange(low, high)
        spin.setValue(value)
        spin.setToolTip(tip)
        return spin

    @staticmethod
    def _combo(choices: Sequence[tuple[object, str]], tip: str) -> QComboBox:
        combo = QComboBox()
        for value, label in choices:
            combo.addItem(label, value)
        combo.setToolTip(tip)
        return combo

    def _browse(self) -> None:
        folder = QFileDialog.getExistingDirectory(self, "Folder for the sprite sheets", self.folder_edit.text())
        if folder:
            self.folder_edit.setText(folder)

    def folder(self) -> Path:
        text = self.folder_edit.text().strip()
        if not text:
            raise S25DError("folder: choose where the sheets go")
        return Path(text)

    def name(self) -> str:
        name = self.name_edit.text().strip()
        if not name or any(c in name for c in "/\\:"):
            raise S25DError(f"name '{name}': a file name without folders")
        return name

    def options(self) -> BakeOptions:
        """The answers as bake options (S25DError naming the field when one is wrong)."""
        maps = tuple(kind for kind in ALL_MAPS if self.maps[kind].isChecked())
        if not maps:
            raise S25DError("maps: tick at least one of colour, albedo, normal map, depth map")
        options = BakeOptions(
            yaws=self.yaws.value(), yaw_offset=self.yaw_offset.value(), pitches=parse_pitches(self.pitches.text()),
            frames=self.frames.value(), fps=self.fps.value(), width=self.width_spin.value(),
            height=self.height_spin.value(), padding=self.padding.value(), extrude=self.extrude.isChecked(),
            power_of_two=self.power_of_two.isChecked(), normal_space=self.space.currentData(),
            normal_green=self.green.currentData(), maps=maps, engine=self.engine.currentData(),
            color_space=self.color_space.currentData(), pivot=self.pivot.currentData(),
            depth_bits=self.depth_bits.currentData(),
        )
        options.check()
        return options
