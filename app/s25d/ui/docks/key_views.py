"""The key-views dock: the orientations the artist drew, to add, delete and jump to.

**Add here** makes the current orientation a key view holding the model as it looks now;
the **Presets** menu adds a named view (Left side, Top, a three-quarter view...) with no
drawing yet, and turns there: every part shows its guess, which the artist corrects.
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QAbstractListModel, QModelIndex, Qt
from PyQt6.QtWidgets import QHBoxLayout, QListView, QMenu, QPushButton, QVBoxLayout, QWidget

from s25d.commands.operations import Command, Compound, InsertItem, PutEntry, RemoveItem, SetValue
from s25d.model.document import KeyView
from s25d.model.ids import unique_id
from s25d.ui.editor_state import Editor


class KeyViewsModel(QAbstractListModel):
    """One row per key view: "Front (0°, 0°)"; the name is editable."""

    def __init__(self, editor: Editor) -> None:
        super().__init__()
        self.editor = editor
        editor.changed.connect(self._reset)
        editor.documentReplaced.connect(self._reset)
        editor.orientationChanged.connect(self._reset)

    def _reset(self) -> None:
        self.beginResetModel()
        self.endResetModel()

    def rowCount(self, parent: QModelIndex = QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.editor.doc.key_views)

    def data(self, index: QModelIndex, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid():
            return None
        view = self.editor.doc.key_views[index.row()]
        if role == Qt.ItemDataRole.DisplayRole:
            here = self.editor.key_view_here()
            mark = "▸ " if here is not None and here.id == view.id else ""
            return f"{mark}{view.name or view.id}   ({view.pitch:.0f}°, {view.yaw:.0f}°)"
        if role == Qt.ItemDataRole.EditRole:
            return view.name or view.id
        if role == Qt.ItemDataRole.ToolTipRole:
            count = sum(1 for part in self.editor.doc.parts if view.id in part.views)
            return f"pitch {view.pitch:g}°, yaw {view.yaw:g}°; {count} parts drawn here. Double-click to turn there."
        return None

    def flags(self, index: QModelIndex) -> Qt.ItemFlag:
        return Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable | Qt.ItemFlag.ItemIsEditable

    def setData(self, index: QModelIndex, value: Any, role: int = Qt.ItemDataRole.EditRole) -> bool:
        view = self.editor.doc.key_views[index.row()]
        name = str(value).strip()
        if role != Qt.ItemDataRole.EditRole or not name or name == view.name:
            return False
        self.editor.push(SetValue(("key_views", view.id, "name"), name, "Rename key view"))
        return True


def delete_key_view_command(editor: Editor, view_id: str) -> Command:
    """Remove a key view and every part's drawing in it, as one step."""
    commands: list[Command] = [
        PutEntry(("parts", part.id, "views"), view_id, None, "Delete key view")
        for part in editor.doc.parts
        if view_id in part.views
    ]
    commands.append(RemoveItem(("key_views",), view_id, "Delete key view"))
    return Compound(commands, label="Delete key view")


PRESET_VIEWS: tuple[tuple[str, str, float, float], ...] = (
    ("left", "Left side", 0.0, 90.0),
    ("right", "Right side", 0.0, -90.0),
    ("back", "Back", 0.0, 180.0),
    ("top", "Top", 90.0, 0.0),
    ("bottom", "Bottom", -90.0, 0.0),
    ("front-left", "Front-left 3/4", 0.0, 45.0),
    ("front-right", "Front-right 3/4", 0.0, -45.0),
    ("back-left", "Back-left 3/4", 0.0, 135.0),
    ("back-right", "Back-right 3/4", 0.0, -135.0),
)
"""(id, name, pitch, yaw) of the views the Presets menu adds; sides as the view cube names them
(Left is the model's -x side, facing the viewer at yaw 90)."""


def add_preset_view(editor: Editor, view_id: str, name: str, pitch: float, yaw: float) -> bool:
    """Add an empty key view at (pitch, yaw) and turn there; if one is there already, only turn
    there. True when a key view was added (one undo step)."""
    editor.set_orientation(pitch, yaw)
    if editor.key_view_here() is not None:
        return False
    taken = (v.id for v in editor.doc.key_views)
    editor.push(InsertItem(("key_views",), KeyView(unique_id(view_id, taken), pitch, yaw, name), label=f"Add key view {name}"))
    return True


class KeyViewsDock(QWidget):
    def __init__(self, editor: Editor) -> None:
        super().__init__()
        self.editor = editor
        self.model = KeyViewsModel(editor)
        self.list = QListView()
        self.list.setModel(self.model)
        self.list.setEditTriggers(QListView.EditTrigger.EditKeyPressed | QListView.EditTrigger.SelectedClicked)
        self.list.doubleClicked.connect(lambda index: self.jump_to(index.row()))
        self.add_button = QPushButton("Add here")
        self.add_button.setToolTip("Make the current orientation a key view, holding the model as it looks now")
        self.preset_button = QPushButton("Presets")
        self.preset_button.setToolTip("Add a key view at a usual orientation, with nothing drawn yet: the parts show their guesses there")
        self.preset_menu = QMenu(self)
        for view_id, name, pitch, yaw in PRESET_VIEWS:
            action = self.preset_menu.addAction(f"{name}   ({pitch:.0f}°, {yaw:.0f}°)")
            action.triggered.connect(lambda _=False, v=(view_id, name, pitch, yaw): self.add_preset(*v))
        self.preset_button.setMenu(self.preset_menu)
        self.delete_button = QPushButton("Delete")
        self.delete_button.setToolTip("Delete the selected key view and the drawings in it")
        self.add_button.clicked.connect(self.add_here)
        self.delete_button.clicked.connect(self.delete_selected)
        buttons = QHBoxLayout()
        buttons.addWidget(self.add_button)
        buttons.addWidget(self.preset_button)
        buttons.addWidget(self.delete_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.list)
        layout.addLayout(buttons)

    def jump_to(self, row: int) -> None:
        view = self.editor.doc.key_views[row]
        self.editor.set_orientation(view.pitch, view.yaw)

    def add_here(self) -> None:
        _, commands = self.editor.key_view_commands()
        if commands:
            self.editor.push(Compound(commands, label="Add key view"))

    def add_preset(self, view_id: str, name: str, pitch: float, yaw: float) -> None:
        add_preset_view(self.editor, view_id, name, pitch, yaw)

    def delete_selected(self) -> None:
        rows = self.list.selectionModel().selectedRows()
        if not rows or len(self.editor.doc.key_views) <= 1:
            return
        self.editor.push(delete_key_view_command(self.editor, self.editor.doc.key_views[rows[0].row()].id))
