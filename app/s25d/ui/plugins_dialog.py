"""Help ▸ Plugins: every installed effect and every plugin, with what failed and why.

Two sources of trouble are shown: the plugin host's load report (a plugin that could not be
imported, a hook that raised, an invalid schema: ``EffectRegistry.report``) and the
renderer's compile errors (an effect whose GLSL did not compile when first drawn:
``Renderer.effect_errors``). Effects are compiled when a part first uses them; "Compile all
now" compiles the rest in the viewport's GL context so every error shows up at once.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QColor
from PyQt6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QHeaderView,
    QLabel,
    QPushButton,
    QTreeWidget,
    QTreeWidgetItem,
    QVBoxLayout,
    QWidget,
)

if TYPE_CHECKING:
    from s25d.ui.viewport import Viewport

PROBLEM = QColor(190, 40, 30)


def problems(viewport: Viewport) -> list[str]:
    """One line per disabled plugin or effect, load report first, then compile errors."""
    lines = list(viewport.effects.report) if viewport.effects is not None else []
    errors = viewport.renderer.effect_errors if viewport.renderer is not None else {}
    lines += [f"effect {effect_id!r} does not compile: {reason}" for effect_id, reason in sorted(errors.items())]
    return lines


def compile_all(viewport: Viewport) -> None:
    """Build every effect's programs now (in the viewport's context); failures land in effect_errors."""
    renderer = viewport.renderer
    if renderer is None or viewport.effects is None:
        return
    viewport.makeCurrent()
    try:
        for spec in viewport.effects.all():
            renderer.effect_compiles(spec)  # the renderer's own first-use build; errors kept in effect_errors
    finally:
        viewport.doneCurrent()
    viewport.update()


class PluginsDialog(QDialog):
    """A tree: effects (id, version, package, state) and plugins (package, version, state)."""

    def __init__(self, viewport: Viewport, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle("Plugins and effects")
        self.viewport = viewport
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        self.tree = QTreeWidget()
        self.tree.setHeaderLabels(["Name", "Id", "Version", "Package", "State"])
        self.tree.setRootIsDecorated(True)
        self.tree.header().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.compile_button = QPushButton("Compile all now")
        self.compile_button.setToolTip("Compile every effect's shaders now, so every GLSL error is listed")
        self.compile_button.clicked.connect(self.compile_all)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.addButton(self.compile_button, QDialogButtonBox.ButtonRole.ActionRole)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.summary)
        layout.addWidget(self.tree, 1)
        layout.addWidget(buttons)
        self.resize(820, 480)
        self.refresh()

    def compile_all(self) -> None:
        compile_all(self.viewport)
        self.refresh()

    def refresh(self) -> None:
        """Fill the tree from the registry and the renderer as they are now."""
        self.tree.clear()
        registry = self.viewport.effects
        renderer = self.viewport.renderer
        errors = renderer.effect_errors if renderer is not None else {}
        effects = QTreeWidgetItem(self.tree, ["Effects"])
        packages = {effect_id: record.label for record in registry.plugins for effect_id in record.effects}
        for spec in registry.all():
            state = f"disabled: {errors[spec.id]}" if spec.id in errors else "ok"
            self._row(effects, [spec.name, spec.id, spec.version, packages.get(spec.id, ""), state], spec.id in errors)
        plugins = QTreeWidgetItem(self.tree, ["Plugins"])
        for record in registry.plugins:
            lines = [line for line in registry.report if line.startswith(record.label)]
            state = "; ".join(line.removeprefix(record.label + ": ") for line in lines) or "ok"
            self._row(plugins, [record.name, ", ".join(record.effects), record.version, record.package, state], bool(lines))
        self.tree.expandAll()
        lines = problems(self.viewport)
        self.summary.setText(
            f"{len(registry)} effects from {len(registry.plugins)} plugins. "
            + (f"<b>{len(lines)} problem{'s' if len(lines) != 1 else ''}</b> (in red below)." if lines else "Everything loaded.")
            + " An effect's shaders are compiled when a part first uses it; Compile all now checks them all."
        )

    @staticmethod
    def _row(parent: QTreeWidgetItem, columns: list[str], bad: bool) -> QTreeWidgetItem:
        item = QTreeWidgetItem(parent, columns)
        item.setToolTip(4, columns[4])
        if bad:
            for column in range(len(columns)):
                item.setForeground(column, PROBLEM)
        item.setData(0, Qt.ItemDataRole.UserRole, "problem" if bad else "ok")
        return item
