"""The parts dock: a tree of the parts (front-most first) with visibility, lock, rename, order.

Order changes by Raise/Lower or by dragging a part to another place in the tree.

``PartsModel`` adapts the Qt-free document to Qt's item-model interface; every edit made
through it (rename, hide, lock) is a command on the editor's undo stack. Each part's
children are the key views it is drawn in, each with its own *Visible* box (hidden in that
key view only); double-clicking one turns the view there. A part that is not drawn in the
key view here (it shows its guess) is written in italics. The context menu holds Redraw,
Hide in this key view and Merge into part.
A clipped part is shown indented, one step per clip of its chain, with an arrow down toward
its clip part (``ClipIndentDelegate``), as image editors show clipping masks.
"""
from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PyQt6.QtCore import QAbstractItemModel, QByteArray, QItemSelectionModel, QMimeData, QModelIndex, QPoint, Qt
from PyQt6.QtGui import QFont
from PyQt6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QMenu,
    QPushButton,
    QStyledItemDelegate,
    QStyleOptionViewItem,
    QTreeView,
    QVBoxLayout,
    QWidget,
)

from s25d.commands.operations import MoveItem, SetValue
from s25d.model.clips import clip_depths
from s25d.model.document import Part
from s25d.ui.editor_state import Editor

COLUMNS = ("Name", "Visible", "Locked")
PART_MIME = "application/x-s25d-part-id"
_PART = 0  # internalId of top-level rows; a child carries its part's row + 1
CLIP_DEPTH_ROLE = Qt.ItemDataRole.UserRole + 1  # how many clips a part's chain has
CLIP_INDENT_PX = 14


class PartsModel(QAbstractItemModel):
    """Rows are parts, front-most first; column 1 and 2 are check boxes."""

    def __init__(self, editor: Editor) -> None:
        super().__init__()
        self.editor = editor
        editor.changed.connect(self._reset)
        editor.documentReplaced.connect(self._reset)
        editor.orientationChanged.connect(self._key_view_may_have_changed)
        # Looked up once per change rather than once per data() call, which a tree of
        # thousands of parts makes many times per repaint.
        self._here = self._key_view_id()
        self._clip_depths: dict[str, int] | None = None

    def _key_view_id(self) -> str | None:
        here = self.editor.key_view_here()
        return here.id if here is not None else None

    def _key_view_may_have_changed(self) -> None:
        """Italics follow the key view here: repaint the names when it changes (not while orbiting)."""
        here_id = self._key_view_id()
        if here_id != self._here:
            self._here = here_id
            if self.editor.doc.parts:
                last = self.index(len(self.editor.doc.parts) - 1, 0)
                self.dataChanged.emit(self.index(0, 0), last, [Qt.ItemDataRole.FontRole, Qt.ItemDataRole.ToolTipRole])

    def _reset(self) -> None:
        self.beginResetModel()
        self._here = self._key_view_id()
        self._clip_depths = None
        self.endResetModel()

    def _clip_depth(self, part_id: str) -> int:
        if self._clip_depths is None:
            self._clip_depths = clip_depths(self.editor.doc.parts)
        return self._clip_depths.get(part_id, 0)

    def part_at_row(self, row: int) -> Part:
        parts = self.editor.doc.parts
        return parts[len(parts) - 1 - row]

    def row_of(self, part_id: str) -> int:
        return len(self.editor.doc.parts) - 1 - self.editor.doc.part_index(part_id)

    def _views_of(self, part) -> list[str]:
        return [v.id for v in self.editor.doc.key_views if v.id in part.views]

    def index(self, row: int, column: int, parent: QModelIndex = QModelIndex()) -> QModelIndex:
        if not self.hasIndex(row, column, parent):
            return QModelIndex()
        if not parent.isValid():
            return self.createIndex(row, column, _PART)
        return self.createIndex(row, column, parent.row() + 1)

    def parent(self, index: QModelIndex) -> QModelIndex:
        if not index.isValid() or index.internalId() == _PART:
            return QModelIndex()
        return self.createIndex(index.internalId() - 1, 0, _PART)

    def rowCount(self, parent: QModelIndex = QModelIndex()) -> int:
        if not parent.isValid():
            return len(self.editor.doc.parts)
        if parent.internalId() == _PART and parent.column() == 0:
            return len(self._views_of(self.part_at_row(parent.row())))
        return 0

    def columnCount(self, parent: QModelIndex = QModelIndex()) -> int:
        return len(COLUMNS)

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if orientation == Qt.Orientation.Horizontal and role == Qt.ItemDataRole.DisplayRole:
            return COLUMNS[section]
        return None

    def data(self, index: QModelIndex, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid():
            return None
        if index.internalId() != _PART:
            part = self.part_at_row(index.internalId() - 1)
            view = self.editor.doc.key_view(self._views_of(part)[index.row()])
            if index.column() == 0 and role == Qt.ItemDataRole.DisplayRole:
                hidden = "" if part.views[view.id].visible else ", hidden there"
                return f"in {view.name or view.id} ({view.pitch:.0f}°, {view.yaw:.0f}°{hidden})"
            if index.column() == 1 and role == Qt.ItemDataRole.CheckStateRole:
                return Qt.CheckState.Checked if part.views[view.id].visible else Qt.CheckState.Unchecked
            if index.column() == 1 and role == Qt.ItemDataRole.ToolTipRole:
                return f"Visible in {view.name or view.id} (untick to hide the part in this key view only)"
            return None
        part = self.part_at_row(index.row())
        if index.column() == 0 and role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole):
            return part.name or part.id
        if index.column() == 0 and role == Qt.ItemDataRole.FontRole and self._guessed_here(part):
            font = QFont()
            font.setItalic(True)
            return font
        if index.column() == 0 and role == Qt.ItemDataRole.ToolTipRole:
            note = "; not drawn in this key view: it shows its guess (move it or Redraw to draw it here)" if self._guessed_here(part) else ""
            clipped = f"; seen only {part.clip.mode} {part.clip.part}" if part.clip is not None else ""
            return f"{part.id} ({part.kind}){clipped}; double-click to rename{note}"
        if index.column() == 0 and role == CLIP_DEPTH_ROLE:
            return self._clip_depth(part.id)
        if index.column() == 1 and role == Qt.ItemDataRole.CheckStateRole:
            return Qt.CheckState.Unchecked if part.hidden else Qt.CheckState.Checked
        if index.column() == 2 and role == Qt.ItemDataRole.CheckStateRole:
            return Qt.CheckState.Checked if part.locked else Qt.CheckState.Unchecked
        return None

    def flags(self, index: QModelIndex) -> Qt.ItemFlag:
        base = Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable
        if not index.isValid():
            return Qt.ItemFlag.ItemIsDropEnabled
        if index.internalId() != _PART:
            return base | Qt.ItemFlag.ItemIsUserCheckable if index.column() == 1 else base
        if index.column() == 0:
            return base | Qt.ItemFlag.ItemIsEditable | Qt.ItemFlag.ItemIsDragEnabled
        return base | Qt.ItemFlag.ItemIsUserCheckable

    # drag to reorder -------------------------------------------------------------------
    def supportedDropActions(self) -> Qt.DropAction:
        return Qt.DropAction.MoveAction

    def mimeTypes(self) -> list[str]:
        return [PART_MIME]

    def mimeData(self, indexes: list[QModelIndex]) -> QMimeData:
        data = QMimeData()
        parts = [i for i in indexes if i.isValid() and i.internalId() == _PART]
        if parts:
            data.setData(PART_MIME, QByteArray(self.part_at_row(parts[0].row()).id.encode("utf-8")))
        return data

    def dropMimeData(self, data: QMimeData, action: Qt.DropAction, row: int, column: int, parent: QModelIndex) -> bool:
        """Move the dragged part to tree row ``row`` (between parts; on a part: just above it)."""
        if action != Qt.DropAction.MoveAction or not data.hasFormat(PART_MIME):
            return False
        part_id = bytes(data.data(PART_MIME)).decode("utf-8")
        if parent.isValid():
            row = parent.row() if parent.internalId() == _PART else parent.internalId() - 1
        count = len(self.editor.doc.parts)
        row = count if row < 0 else row
        source = self.editor.doc.part_index(part_id)
        tree_source = count - 1 - source
        target_row = row - 1 if row > tree_source else row  # the row it lands on once removed
        target = count - 1 - min(max(target_row, 0), count - 1)
        if target != source:
            self.editor.push(MoveItem(("parts",), part_id, target, "Reorder parts"))
        return False  # the model resets itself from the document; the view must not remove rows

    def _guessed_here(self, part: Part) -> bool:
        return self._here is not None and self._here not in part.views

    def setData(self, index: QModelIndex, value: Any, role: int = Qt.ItemDataRole.EditRole) -> bool:
        if index.isValid() and index.internalId() != _PART:
            return self._set_view_visible(index, value, role)
        if not index.isValid():
            return False
        part = self.part_at_row(index.row())
        if index.column() == 0 and role == Qt.ItemDataRole.EditRole:
            name = str(value).strip()
            if not name or name == part.name:
                return False
            self.editor.push(SetValue(("parts", part.id, "name"), name, "Rename part"))
            return True
        checked = Qt.CheckState(value) == Qt.CheckState.Checked if role == Qt.ItemDataRole.CheckStateRole else None
        if index.column() == 1 and checked is not None:
            self.editor.push(SetValue(("parts", part.id, "hidden"), not checked, "Show part" if checked else "Hide part"))
            return True
        if index.column() == 2 and checked is not None:
            self.editor.push(SetValue(("parts", part.id, "locked"), checked, "Lock part" if checked else "Unlock part"))
            return True
        return False


    def _set_view_visible(self, index: QModelIndex, value: Any, role: int) -> bool:
        if index.column() != 1 or role != Qt.ItemDataRole.CheckStateRole:
            return False
        part = self.part_at_row(index.internalId() - 1)
        view_id = self._views_of(part)[index.row()]
        visible = Qt.CheckState(value) == Qt.CheckState.Checked
        label = "Show here" if visible else "Hide here"
        self.editor.push(SetValue(("parts", part.id, "views", view_id, "visible"), visible, label))
        return True


class ClipIndentDelegate(QStyledItemDelegate):
    """Draws a clipped part's name indented by its clip depth, after an arrow down toward its
    clip part (the display only: editing the name still edits the plain name)."""

    def initStyleOption(self, option: QStyleOptionViewItem, index: QModelIndex) -> None:
        super().initStyleOption(option, index)
        depth = index.data(CLIP_DEPTH_ROLE) if index.internalId() == _PART else 0
        if depth:
            option.rect.adjust(CLIP_INDENT_PX * depth, 0, 0, 0)
            option.text = "\u21b4 " + (option.text or "")


class PartsDock(QWidget):
    """The tree and the Raise/Lower buttons; selection follows the editor both ways."""

    def __init__(self, editor: Editor, turn_to_view: Callable[[str], object]) -> None:
        super().__init__()
        self.editor = editor
        self.model = PartsModel(editor)
        self.tree = QTreeView()
        self.tree.setModel(self.model)
        self.tree.setUniformRowHeights(True)  # no size hint asked of every row of a big model
        self.tree.setItemDelegateForColumn(0, ClipIndentDelegate(self.tree))
        self.tree.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.tree.setEditTriggers(QAbstractItemView.EditTrigger.DoubleClicked | QAbstractItemView.EditTrigger.EditKeyPressed)
        self.tree.setDragDropMode(QAbstractItemView.DragDropMode.InternalMove)
        self.tree.setDragEnabled(True)
        self.tree.header().resizeSection(0, 150)
        self.tree.header().resizeSection(1, 56)
        self.raise_button = QPushButton("Raise")
        self.raise_button.setToolTip("Draw the selected part in front of the next one")
        self.lower_button = QPushButton("Lower")
        self.lower_button.setToolTip("Draw the selected part behind the previous one")
        self.raise_button.clicked.connect(lambda: self.reorder(+1))
        self.lower_button.clicked.connect(lambda: self.reorder(-1))
        buttons = QHBoxLayout()
        buttons.addWidget(self.raise_button)
        buttons.addWidget(self.lower_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.tree)
        layout.addLayout(buttons)
        self._syncing = False
        self.tree.selectionModel().selectionChanged.connect(self._tree_selection_changed)
        self.tree.doubleClicked.connect(self._double_clicked)
        self._turn_to_view = turn_to_view
        self.context_actions: list = []  # QActions and QMenus for the context menu, set by the main window
        self.tree.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.tree.customContextMenuRequested.connect(self._context_menu)
        self.model.modelReset.connect(self._show_editor_selection)
        editor.selectionChanged.connect(self._show_editor_selection)

    def _tree_selection_changed(self) -> None:
        if self._syncing:
            return
        rows = {i.row() for i in self.tree.selectionModel().selectedRows() if i.internalId() == _PART}
        self.editor.select([self.model.part_at_row(row).id for row in sorted(rows)])

    def _show_editor_selection(self) -> None:
        self._syncing = True
        selection = self.tree.selectionModel()
        selection.clearSelection()
        flags = QItemSelectionModel.SelectionFlag.Select | QItemSelectionModel.SelectionFlag.Rows
        for part_id in self.editor.selection:
            selection.select(self.model.index(self.model.row_of(part_id), 0), flags)
        self._syncing = False

    def _context_menu(self, position: QPoint) -> None:
        index = self.tree.indexAt(position)
        if index.isValid() and index.internalId() == _PART:
            part_id = self.model.part_at_row(index.row()).id
            if part_id not in self.editor.selection:
                self.editor.select([part_id])
        menu = QMenu(self)
        for item in self.context_actions:
            menu.addMenu(item) if isinstance(item, QMenu) else menu.addAction(item)
        self.context_menu = menu
        menu.popup(self.tree.viewport().mapToGlobal(position))

    def _double_clicked(self, index: QModelIndex) -> None:
        if index.internalId() != _PART:
            part = self.model.part_at_row(index.internalId() - 1)
            self._turn_to_view(self.model._views_of(part)[index.row()])

    def reorder(self, step: int) -> None:
        """Move the selected part one place toward the front (+1) or the back (-1)."""
        if len(self.editor.selection) != 1:
            return
        part_id = self.editor.selection[0]
        index = self.editor.doc.part_index(part_id)
        target = index + step
        if 0 <= target < len(self.editor.doc.parts):
            self.editor.push(MoveItem(("parts",), part_id, target, "Raise part" if step > 0 else "Lower part"))
