"""The editor's main window: the viewport, the tool bar, the menus and the docks.

Every action a user takes ends in a command on the editor's undo stack (see
editor_state.py); the window only wires widgets to it. Window layout, recent files and the
library folder persist with QSettings.
"""
from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from PyQt6.QtCore import QSettings, QSize, Qt
from PyQt6.QtGui import QAction, QActionGroup, QCloseEvent, QDragEnterEvent, QDropEvent, QKeySequence
from PyQt6.QtWidgets import QDockWidget, QLabel, QMainWindow, QMenu, QPushButton, QToolBar, QWidget

from s25d.commands.clips import delete_parts
from s25d.plugin_host.manager import load_effects
from s25d.ui.docks.key_views import KeyViewsDock
from s25d.ui.docks.lights import LightsDock
from s25d.ui.docks.parts import PartsDock
from s25d.ui.docks.properties import PropertiesDock
from s25d.ui.editor_state import Editor
from s25d.ui.exports import ExportActions
from s25d.ui.files import FileController
from s25d.ui.icons import icon
from s25d.ui.offscreen import OffscreenRenderer
from s25d.ui.tools.constraint import ConstraintTool
from s25d.ui.viewport import Viewport

if TYPE_CHECKING:
    from s25d.ui.material_window import MaterialWindow

DROPPABLE = (".s25d", ".svg")
TOOL_BUTTON_PX = 76


class MainWindow(QMainWindow):
    """The s25d editor: a viewport in the centre, tools and docks around it."""

    def __init__(self, settings: QSettings | None = None, recovery_dir: Path | None = None) -> None:
        super().__init__()
        self.settings = settings or QSettings()
        self.editor = Editor(parent=self)
        self.effects = load_effects()
        self.offscreen = OffscreenRenderer(self.effects)
        self.viewport = Viewport(self.editor, self.effects, self)
        self.setCentralWidget(self.viewport.widget)
        self.files = FileController(self, self.editor, self.settings, self.offscreen, recovery_dir)
        self.exports = ExportActions(self, self.editor, self.viewport)
        self.status_label = QLabel("Ready")
        self.statusBar().addWidget(self.status_label, 1)
        self.plugin_warning = QPushButton()
        self.plugin_warning.setFlat(True)
        self.plugin_warning.setStyleSheet("color: #b0281e; font-weight: bold")
        self.plugin_warning.setToolTip("Something failed to load or compile: click for Help ▸ Plugins")
        self.plugin_warning.clicked.connect(self.show_plugins)
        self.statusBar().addPermanentWidget(self.plugin_warning)
        self.viewport.effectErrorsChanged.connect(self._update_plugin_warning)
        self.viewport.statusMessage.connect(self.show_status)
        self.files.message.connect(self.show_status)
        self.docks: dict[str, QDockWidget] = {}
        self.material_window: MaterialWindow | None = None
        self._build_docks()
        self._build_actions()
        self._build_menus()
        self._build_toolbar()
        self.parts_dock.context_actions = [self.tool_actions["redraw"], self.hide_here_action, self.merge_menu]
        self.setAcceptDrops(True)
        self.editor.stack.cleanChanged.connect(self._update_title)
        self.editor.documentReplaced.connect(self._update_title)
        self.resize(1400, 880)
        self._restore_layout()
        self._update_title()
        self._update_plugin_warning()

    # construction ------------------------------------------------------------------
    def _dock(self, key: str, title: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(f"dock-{key}")
        dock.setWidget(widget)
        self.addDockWidget(area, dock)
        self.docks[key] = dock
        return dock

    def _build_docks(self) -> None:
        self.parts_dock = PartsDock(self.editor, self.turn_to_key_view)
        self.key_views_dock = KeyViewsDock(self.editor)
        self.properties_dock = PropertiesDock(self.editor)
        self.lights_dock = LightsDock(self.editor)
        left, right = Qt.DockWidgetArea.LeftDockWidgetArea, Qt.DockWidgetArea.RightDockWidgetArea
        self._dock("parts", "Parts", self.parts_dock, left)
        self._dock("key_views", "Key views", self.key_views_dock, left)
        self._dock("properties", "Properties", self.properties_dock, right)
        self._dock("lights", "Lights", self.lights_dock, right)

    def _action(
        self, text: str, slot: Callable[[], object], shortcut: QKeySequence | QKeySequence.StandardKey | str | None = None, tip: str = ""
    ) -> QAction:
        action = QAction(text, self)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        if tip:
            action.setToolTip(tip)
            action.setStatusTip(tip)
        action.triggered.connect(slot)
        return action

    def _build_actions(self) -> None:
        keys = QKeySequence.StandardKey
        self.new_action = self._action("&New", self.files.new, keys.New, "Start a new model")
        self.open_action = self._action("&Open…", self.files.open_dialog, keys.Open, "Open a .s25d model")
        self.save_action = self._action("&Save", self.files.save, keys.Save, "Save the model")
        self.save_as_action = self._action("Save &As…", self.files.save_as, keys.SaveAs, "Save the model under a new name")
        self.quit_action = self._action("&Quit", self.close, keys.Quit)
        self.undo_action = self._history_action("&Undo", "Undo", keys.Undo)
        self.redo_action = self._history_action("&Redo", "Redo", keys.Redo)
        self.delete_action = self._action("&Delete", self.delete_selection, keys.Delete, "Delete the selected parts")
        self.select_all_action = self._action("Select &All", self.select_all, keys.SelectAll)
        self.fit_action = self._action("&Fit model", self.viewport.fit_to_model, None, "Frame the whole model (F)")
        self.hide_here_action = self._action(
            "&Hide in This Key View", self.toggle_hidden_here, "H",
            "Hide the selected parts in the key view here only (a far eye in a side view); again to show them",
        )
        self.onion_action = self._action(
            "&Onion Skin", self.toggle_onion_skin, "O",
            "Show the selected part's drawings in its nearest other key views, faint, to trace against",
        )
        self.onion_action.setCheckable(True)
        self.merge_menu = QMenu("&Merge Into Part", self)
        self.merge_menu.setToolTip("Make the selected part's drawings another part's drawings in their key views")
        self.merge_menu.aboutToShow.connect(lambda: self.fill_merge_menu(self.merge_menu))
        self.library_action = self._action(
            "&Material library…", self.show_material_library, "Ctrl+L", "Materials: thumbnails, parameters, save as new"
        )
        self.plugins_action = self._action(
            "&Plugins…", self.show_plugins, None, "Installed effects and plugins, and what failed to load or compile"
        )
        self.tool_actions: dict[str, QAction] = {}
        group = QActionGroup(self)
        for name, tool in self.viewport.tools.items():
            action = QAction(tool.label, self)
            action.setCheckable(True)
            action.setShortcut(QKeySequence(tool.shortcut))
            action.setToolTip(tool.tooltip)
            action.setStatusTip(tool.tooltip)
            action.setObjectName(f"tool-{name}")
            action.triggered.connect(lambda _=False, n=name: self.viewport.set_tool(n))
            group.addAction(action)
            self.tool_actions[name] = action
            action.setIcon(icon(name))
            action.setIconText(tool.label.split()[-1].capitalize())  # "Shading constraint" -> "Constraint"
        self.tool_actions[self.viewport.tool.name].setChecked(True)
        self.viewport.toolChanged.connect(lambda name: self.tool_actions[name].setChecked(True))
        self.constraint_kind_action = self._action(
            "Crease", self.toggle_constraint_kind, None, "Switch the shading constraint tool between crease and ridge (T while drawing)")
        self.constraint_kind_action.setIcon(icon("crease"))
        self.fit_action.setIcon(icon("fit"))
        self.fit_action.setIconText("Fit")
        self.library_action.setIcon(icon("library"))
        self.library_action.setIconText("Library")

    def _history_action(self, text: str, verb: str, shortcut: QKeySequence.StandardKey) -> QAction:
        """Undo or Redo with a fixed label (the tool bar does not shift); what it undoes is in the tooltip."""
        stack = self.editor.stack
        undo = verb == "Undo"
        action = self._action(text, stack.undo if undo else stack.redo, shortcut)
        action.setIcon(icon(verb.lower()))
        enabled, label = (stack.canUndoChanged, stack.undoTextChanged) if undo else (stack.canRedoChanged, stack.redoTextChanged)

        def describe(detail: str) -> None:
            tip = f"{verb} {detail}" if detail else f"Nothing to {verb.lower()}"
            action.setToolTip(f"{tip} ({action.shortcut().toString(QKeySequence.SequenceFormat.NativeText)})")
            action.setStatusTip(tip)

        enabled.connect(action.setEnabled)
        label.connect(describe)
        action.setEnabled(stack.canUndo() if undo else stack.canRedo())
        describe(stack.undoText() if undo else stack.redoText())
        return action

    def _build_menus(self) -> None:
        bar = self.menuBar()
        file_menu = bar.addMenu("&File")
        assert file_menu is not None
        file_menu.addActions([self.new_action, self.open_action])
        self.recent_menu = QMenu("Open &Recent", self)
        file_menu.addMenu(self.recent_menu)
        self.files.recentChanged.connect(self._fill_recent_menu)
        self._fill_recent_menu()
        file_menu.addActions([self.save_action, self.save_as_action])
        file_menu.addSeparator()
        self.exports.add_to_menu(file_menu)
        file_menu.addSeparator()
        file_menu.addAction(self.quit_action)
        edit_menu = bar.addMenu("&Edit")
        edit_menu.addActions([self.undo_action, self.redo_action])
        edit_menu.addSeparator()
        edit_menu.addActions([self.delete_action, self.select_all_action])
        edit_menu.addSeparator()
        edit_menu.addAction(self.hide_here_action)
        edit_menu.addMenu(self.merge_menu)
        view_menu = bar.addMenu("&View")
        view_menu.addAction(self.fit_action)
        view_menu.addAction(self.onion_action)
        view_menu.addSeparator()
        for dock in self.docks.values():
            view_menu.addAction(dock.toggleViewAction())
        window_menu = bar.addMenu("&Window")
        window_menu.addAction(self.library_action)
        help_menu = bar.addMenu("&Help")
        help_menu.addAction(self.plugins_action)

    def _build_toolbar(self) -> None:
        tools = QToolBar("Tools", self)
        tools.setObjectName("toolbar-tools")
        tools.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextUnderIcon)
        tools.setIconSize(QSize(24, 24))
        for action in self.tool_actions.values():
            tools.addAction(action)
        tools.addAction(self.constraint_kind_action)
        tools.addSeparator()
        tools.addActions([self.undo_action, self.redo_action, self.fit_action, self.library_action])
        for action in tools.actions():
            button = tools.widgetForAction(action)
            if button is not None:
                button.setFixedWidth(TOOL_BUTTON_PX)  # labels that change (Crease/Ridge) move nothing
        self.addToolBar(Qt.ToolBarArea.TopToolBarArea, tools)
        self.tools_toolbar = tools

    def _fill_recent_menu(self) -> None:
        self.recent_menu.clear()
        for path in self.files.recent_files():
            action = self.recent_menu.addAction(Path(path).name)
            action.setToolTip(path)
            action.triggered.connect(lambda _=False, p=path: self.files.open(Path(p)))
        self.recent_menu.setEnabled(bool(self.files.recent_files()))

    def _restore_layout(self) -> None:
        geometry = self.settings.value("window/geometry")
        state = self.settings.value("window/state")
        if geometry is not None:
            self.restoreGeometry(geometry)
        if state is not None:
            self.restoreState(state)

    # behaviour ---------------------------------------------------------------------
    def show_status(self, message: str) -> None:
        self.status_label.setText(message)

    def _update_title(self) -> None:
        name = self.editor.path.name if self.editor.path else "Untitled"
        self.setWindowTitle(f"{name}[*] — s25d")
        self.setWindowModified(self.editor.modified)

    def turn_to_key_view(self, view_id: str) -> None:
        view = self.editor.doc.key_view(view_id)
        self.editor.set_orientation(view.pitch, view.yaw)

    def toggle_constraint_kind(self) -> None:
        tool = self.viewport.tools["constraint"]
        assert isinstance(tool, ConstraintTool)
        tool.toggle_kind()
        self.constraint_kind_action.setText(tool.kind.capitalize())
        self.constraint_kind_action.setIcon(icon(tool.kind))

    def toggle_hidden_here(self) -> None:
        """Hide the selected parts in the key view here, or show them if all are hidden here."""
        ids = list(self.editor.selection)
        if not ids:
            self.show_status("Hide in this key view: select a part first")
            return
        show = all(not self.editor.visible_here(pid) for pid in ids)
        if not self.editor.set_visible_here(ids, show):
            self.show_status("Hide in this key view: the selected parts are not shown here")

    def toggle_onion_skin(self) -> None:
        self.viewport.onion_skin = self.onion_action.isChecked()
        self.viewport.update()

    def fill_merge_menu(self, menu: QMenu) -> None:
        """One entry per part the selected part can be merged into."""
        menu.clear()
        selection = self.editor.selection
        if len(selection) != 1:
            menu.addAction("Select one part to merge").setEnabled(False)
            return
        source = selection[0]
        for part in reversed(self.editor.doc.parts):
            if part.id != source:
                action = menu.addAction(part.name or part.id)
                action.triggered.connect(lambda _=False, target=part.id: self.merge_selected_into(target))

    def merge_selected_into(self, target_id: str) -> bool:
        """Merge the one selected part into ``target_id``; a refusal goes to the status bar."""
        from s25d.commands.parts import MergeError, merge_part_command

        if len(self.editor.selection) != 1:
            return False
        try:
            command = merge_part_command(self.editor.doc, self.editor.selection[0], target_id)
        except MergeError as error:
            self.show_status(f"Merge: {error}")
            return False
        self.editor.push(command)
        self.editor.select([target_id])
        self.show_status(command.label)
        return True

    def delete_selection(self) -> None:
        ids = list(self.editor.selection)
        if ids:
            self.editor.push(delete_parts(self.editor.doc, ids))

    def select_all(self) -> None:
        self.editor.select([part.id for part in self.editor.doc.parts if not part.hidden])

    def show_material_library(self) -> None:
        from s25d.ui.material_window import MaterialWindow

        if self.material_window is None:
            self.material_window = MaterialWindow(self.editor, self.settings, self.effects, self, self.offscreen)
        self.material_window.show()
        self.material_window.raise_()

    def show_plugins(self) -> None:
        from s25d.ui.plugins_dialog import PluginsDialog

        dialog = PluginsDialog(self.viewport, self)
        dialog.finished.connect(lambda _result: self._update_plugin_warning())
        self.plugins_dialog = dialog
        dialog.open()

    def _update_plugin_warning(self) -> None:
        """A status-bar warning while any plugin or effect is disabled (it opens Help ▸ Plugins)."""
        from s25d.ui.plugins_dialog import problems

        lines = problems(self.viewport)
        self.plugin_warning.setVisible(bool(lines))
        if lines:
            self.plugin_warning.setText(f"⚠ {len(lines)} plugin problem{'s' if len(lines) != 1 else ''}")
            self.show_status(lines[-1])

    def open_path(self, path: str) -> bool:
        """Open a model (or import an SVG drawing); problems are reported in one line."""
        target = Path(path)
        if target.suffix.lower() == ".svg":
            return self.exports.import_svg(target)
        return self.files.open(target)

    def start(self, path: str | None = None) -> None:
        """After show(): offer crash recovery, else open ``path``."""
        if not self.files.offer_recovery() and path:
            self.open_path(path)

    # drag and drop -----------------------------------------------------------------
    def _dropped_paths(self, event: QDragEnterEvent | QDropEvent) -> list[Path]:
        urls = event.mimeData().urls() if event.mimeData().hasUrls() else []
        return [Path(url.toLocalFile()) for url in urls if url.isLocalFile() and url.toLocalFile().lower().endswith(DROPPABLE)]

    def dragEnterEvent(self, event: QDragEnterEvent) -> None:
        if self._dropped_paths(event):
            event.acceptProposedAction()

    def dropEvent(self, event: QDropEvent) -> None:
        paths = self._dropped_paths(event)
        if paths:
            event.acceptProposedAction()
            self.open_path(str(paths[0]))

    def closeEvent(self, event: QCloseEvent) -> None:
        if not self.files.maybe_save():
            event.ignore()
            return
        self.settings.setValue("window/geometry", self.saveGeometry())
        self.settings.setValue("window/state", self.saveState())
        self.files.discard_recovery()
        if self.material_window is not None:
            self.material_window.close()
        self.offscreen.release()
        event.accept()
