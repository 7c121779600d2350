"""The shading and material library window (paper Fig. 4, front).

Left: the model's own materials and the library (every effect's presets and the user's
materials in the library folder) as thumbnails rendered by the renderer on a circle, which
its normal field turns into the proxy sphere. Right: the chosen material's parameters, a
panel generated from its effect's schema. Editing a material of the model is live on the
model and undoable (a slider drag is one step); a library material is a template: changing
its parameters edits a copy (the draft, labelled as such), which Assign copies into the model
for the selected parts and Save as new stores in the library folder. A preset never changes;
the user's own materials are saved with Save. The library operations (rename, duplicate,
delete, import, export) are buttons under the list.
"""
from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

import numpy as np
from PyQt6.QtCore import QSettings, QSize, Qt, QTimer
from PyQt6.QtGui import QIcon, QImage, QPixmap
from PyQt6.QtWidgets import (
    QFileDialog,
    QGridLayout,
    QHBoxLayout,
    QInputDialog,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QMessageBox,
    QPushButton,
    QScrollArea,
    QVBoxLayout,
    QWidget,
)

from s25d.commands.operations import Command, Compound, PutEntry, SetValue
from s25d.effects.library import LibraryEntry, MaterialLibrary
from s25d.errors import S25DError
from s25d.model.document import BezierPath, Document, KeyView, Material, Part, PartView
from s25d.model.geometry import CIRCLE_K
from s25d.model.ids import unique_id
from s25d.plugin_host.manager import EffectRegistry
from s25d.ui.editor_state import Editor
from s25d.ui.offscreen import OffscreenRenderer
from s25d.ui.param_panel import ParamPanel

T = TypeVar("T")

THUMB_PX = 72
THUMB_RADIUS = 48.0  # model units: the size of a typical part, so lengths in model units (fur, hatching) read right
THUMB_FILL = 0.8  # the sphere's share of the thumbnail's width; fur strands grow into the rest
ROLE = Qt.ItemDataRole.UserRole
GRID = QSize(THUMB_PX + 40, THUMB_PX + 40)  # every cell the same size: the rows line up


def circle_path(radius: float = 1.0) -> BezierPath:
    """A closed cubic Bézier circle (four arcs), counter-clockwise."""
    r, k = radius, radius * CIRCLE_K
    points = [
        (r, 0), (r, k), (k, r), (0, r), (-k, r), (-r, k), (-r, 0), (-r, -k), (-k, -r), (0, -r), (k, -r), (r, -k),
    ]
    return BezierPath(np.array(points, dtype=float), closed=True)


def sphere_document(material: Material, doc: Document) -> Document:
    """A one-circle model shaded by ``material`` under ``doc``'s lights: the thumbnail scene."""
    part = Part("sphere", views={"front": PartView([circle_path(THUMB_RADIUS)], fill=material.fallback)}, material=material.id)
    return Document(
        key_views=[KeyView("front")],
        parts=[part],
        materials={material.id: material},
        lights=copy.deepcopy(doc.lights),
        light_space="view",
        assets=doc.assets,
        background=(1.0, 1.0, 1.0, 0.0),
    )


class MaterialWindow(QWidget):
    def __init__(self, editor: Editor, settings: QSettings, effects: EffectRegistry, parent: QWidget | None = None,
                 offscreen: OffscreenRenderer | None = None) -> None:
        super().__init__(parent, Qt.WindowType.Tool)  # type: ignore[arg-type]  # PyQt6 6.12's stub types parent as Self
        self.offscreen = offscreen  # the editor window's headless renderer (thumbnails)

        self.setWindowTitle("Shading and material library")
        self.setObjectName("material-library")
        self.editor = editor
        self.settings = settings
        self.effects = effects
        folder = settings.value("library_folder")
        self.library = MaterialLibrary(self.effects, Path(folder) if folder else None)
        self.current: tuple[str, str] | None = None  # ("doc", material id) or ("lib", entry id)
        self.draft: Material | None = None
        self.draft_changed = False
        self._merge_key: tuple | None = None
        self._thumb_queue: list[QListWidgetItem] = []
        self._thumbs: dict[tuple, QIcon] = {}

        self.list = QListWidget()
        self.list.setViewMode(QListWidget.ViewMode.IconMode)
        self.list.setIconSize(QSize(THUMB_PX, THUMB_PX))
        self.list.setGridSize(GRID)
        self.list.setResizeMode(QListWidget.ResizeMode.Adjust)
        self.list.setMovement(QListWidget.Movement.Static)
        self.list.setWordWrap(True)
        self.list.setUniformItemSizes(True)
        self.list.setSpacing(0)
        self.list.setMinimumWidth(3 * GRID.width() + 28)  # three thumbnails across
        self.list.currentItemChanged.connect(self._chosen)
        self.list.itemDoubleClicked.connect(lambda _item: self.assign_to_selection())
        self.title = QLabel()
        self.title.setWordWrap(True)
        self.panel = ParamPanel()
        self.panel.gestureStarted.connect(self._begin_gesture)
        self.panel.gestureCancelled.connect(self._cancel_gesture)
        self.panel.paramEdited.connect(self.set_param)
        self.panel.textureChosen.connect(self._add_texture)
        scroll = QScrollArea()
        scroll.setWidget(self.panel)
        scroll.setWidgetResizable(True)
        self.assign_button = QPushButton("Assign to selection")
        self.assign_button.setToolTip("Give this material to the selected parts (copies a library material into the model)")
        self.assign_button.clicked.connect(self.assign_to_selection)
        self.save_button = QPushButton("Save as new material…")
        self.save_button.setToolTip("Store these values in the library folder as a new material")
        self.save_button.clicked.connect(self.save_as_new)
        self.folder_button = QPushButton("Library folder…")
        self.folder_button.setToolTip(f"Where your materials are kept: {self.library.folder}")
        self.folder_button.clicked.connect(self.choose_folder)
        buttons = QGridLayout()
        buttons.addWidget(self.assign_button, 0, 0)
        buttons.addWidget(self.save_button, 0, 1)
        buttons.addWidget(self.folder_button, 1, 1)
        self.update_button = self._button("Save", "Save these values into your material in the library", self.save_changes)
        self.rename_button = self._button("Rename…", "Give your library material a new name", self.rename)
        self.duplicate_button = self._button("Duplicate", "A copy of this material in your library, to change", self.duplicate)
        self.delete_button = self._button("Delete…", "Remove your material from the library (asks first)", self.delete)
        self.import_button = self._button("Import…", "Add a material file someone shared to your library", self.import_dialog)
        self.export_button = self._button("Export…", "Write this library material to a file to share", self.export_dialog)
        library_row = QGridLayout()  # two rows of three: the window stays narrow
        for index, button in enumerate((self.update_button, self.rename_button, self.duplicate_button,
                                        self.delete_button, self.import_button, self.export_button)):
            library_row.addWidget(button, index // 3, index % 3)
        left = QVBoxLayout()
        left.addWidget(self.list, 1)
        left.addLayout(library_row)
        right = QVBoxLayout()
        right.addWidget(self.title)
        right.addWidget(scroll, 1)
        right.addLayout(buttons)
        layout = QHBoxLayout(self)
        layout.addLayout(left, 1)
        layout.addLayout(right, 1)
        self.resize(900, 560)
        self._thumb_timer = QTimer(self)
        self._thumb_timer.setInterval(0)
        self._thumb_timer.timeout.connect(self._render_next_thumbnail)
        editor.changed.connect(self._document_changed)
        editor.documentReplaced.connect(self.reload)
        self.reload()

    def _button(self, text: str, tip: str, slot) -> QPushButton:
        button = QPushButton(text)
        button.setToolTip(tip)
        button.clicked.connect(slot)
        return button

    # the list ----------------------------------------------------------------------
    def reload(self) -> None:
        """Rebuild the list: the model's materials first, then the library."""
        keep = self.current
        self._thumb_queue = []
        self.list.blockSignals(True)
        self.list.clear()
        for material in self.editor.doc.materials.values():
            self._add_item(f"{material.name or material.id}\n(in model)", ("doc", material.id))
        for entry in self.library.entries():
            self._add_item(entry.name, ("lib", entry.id))
        self.list.blockSignals(False)
        for row in range(self.list.count()):
            if self.list.item(row).data(ROLE) == keep:
                self.list.setCurrentRow(row)
                break
        else:
            self.current = None
            self._show_current()
        self._thumb_timer.start()

    def _add_item(self, label: str, key: tuple[str, str]) -> None:
        item = QListWidgetItem(label)
        item.setData(ROLE, key)
        item.setToolTip(self._material_for(key).effect)
        item.setTextAlignment(Qt.AlignmentFlag.AlignHCenter | Qt.AlignmentFlag.AlignTop)
        item.setSizeHint(GRID)
        self.list.addItem(item)
        self._thumb_queue.append(item)

    def _material_for(self, key: tuple[str, str]) -> Material:
        kind, ident = key
        if kind == "doc":
            return self.editor.doc.materials[ident]
        if self.current == key and self.draft is not None:
            return self.draft
        return self.library.get(ident).to_material(ident)

    def _render_next_thumbnail(self) -> None:
        """One thumbnail per timer tick, so the window stays responsive while they render."""
        if self._thumb_queue:
            item = self._thumb_queue.pop(0)
            item.setIcon(self.thumbnail(self._material_for(item.data(ROLE))))
            return
        self._thumb_timer.stop()

    def thumbnail(self, material: Material) -> QIcon:
        """The material on the proxy sphere under the model's lights (cached by its values)."""
        from s25d.render.cpu.camera import Camera
        from s25d.render.renderer import render_image

        signature = (material.effect, repr(sorted(material.params.items())), repr(self.editor.doc.lights))
        if signature not in self._thumbs:
            camera = Camera((0.0, 0.0), THUMB_PX * THUMB_FILL / (2.0 * THUMB_RADIUS), THUMB_PX, THUMB_PX)
            sphere = sphere_document(material, self.editor.doc)
            if self.offscreen is not None:
                image = self.offscreen.image(sphere, 0.0, 0.0, THUMB_PX, THUMB_PX, camera=camera)
            else:  # a window of its own (no editor window's service): a renderer per thumbnail
                image = render_image(sphere, 0.0, 0.0, THUMB_PX, THUMB_PX, camera=camera, effects=self.effects)
            rgba = np.ascontiguousarray(image)
            qimage = QImage(rgba.tobytes(), THUMB_PX, THUMB_PX, 4 * THUMB_PX, QImage.Format.Format_RGBA8888).copy()
            pixmap: QPixmap = QPixmap.fromImage(qimage)
            icon = QIcon(pixmap)
            icon.addPixmap(pixmap, QIcon.Mode.Selected)  # no selection tint: the colours are the point
            self._thumbs[signature] = icon
        return self._thumbs[signature]

    # the panel ---------------------------------------------------------------------
    def _chosen(self, item: QListWidgetItem | None) -> None:
        self.current = item.data(ROLE) if item is not None else None
        self.draft = None
        self.draft_changed = False
        if self.current is not None and self.current[0] == "lib":
            self.draft = self._material_for(self.current)
        self._show_current()

    def _entry(self) -> LibraryEntry | None:
        if self.current is None or self.current[0] != "lib":
            return None
        return self.library.get(self.current[1])

    def _where(self) -> str:
        """What the chosen material is and what editing it does, for the title."""
        entry = self._entry()
        if entry is None:
            return "in this model: changes show on the model and can be undone"
        if entry.builtin:
            if self.draft_changed:
                return "<b>editing a copy</b> of the preset: Assign or Save as new keeps it"
            return "preset, read-only: changing it edits a copy"
        return "your material: <b>unsaved changes</b>, Save keeps them" if self.draft_changed else "your material"

    def _update_buttons(self) -> None:
        entry = self._entry()
        mine = entry is not None and not entry.builtin
        self.update_button.setEnabled(mine and self.draft_changed)
        self.rename_button.setEnabled(mine)
        self.delete_button.setEnabled(mine)
        self.duplicate_button.setEnabled(entry is not None)
        self.export_button.setEnabled(entry is not None)

    def _show_title(self) -> None:
        if self.current is None:
            return
        material = self._material_for(self.current)
        spec = self.effects.get(material.effect)
        self.title.setText(f"<b>{material.name or material.id}</b> — {spec.name if spec else material.effect}<br>{self._where()}")

    def _show_current(self) -> None:
        self._update_buttons()
        if self.current is None:
            self.title.setText("Choose a material")
            self.panel.build(None, {}, [], "Click a thumbnail to see its parameters; double-click to give it to the selected parts.")
            return
        material = self._material_for(self.current)
        spec = self.effects.get(material.effect)
        self._show_title()
        missing = f"The effect {material.effect} is not installed: this material draws in its fallback colour."
        self.panel.build(spec, material.params, sorted(self.editor.doc.assets), missing)

    def _begin_gesture(self) -> None:
        self._merge_key = ("param", self.editor.begin_gesture())

    def _cancel_gesture(self, name: str, value_before: object) -> None:
        """Esc during a slider drag: the drag's undo step goes (a draft gets its value back)."""
        if self.current is not None and self.current[0] == "doc":
            if self._merge_key is not None:
                self.editor.cancel_gesture(self._merge_key)
            self._refresh_values()
        elif self.draft is not None:
            self.draft.params[name] = value_before
        self._merge_key = None

    def set_param(self, name: str, value: object) -> None:
        """Change one parameter: live and undoable on a model material, in the draft otherwise."""
        if self.current is None:
            return
        kind, ident = self.current
        if kind == "lib" and self.draft is not None:
            self.draft.params[name] = value
            if not self.draft_changed:
                self.draft_changed = True
                entry = self._entry()
                item = self.list.currentItem()
                if item is not None:
                    item.setText(f"{entry.name}\n({'edited copy' if entry.builtin else 'unsaved'})")
                self._show_title()
                self._update_buttons()
            return
        params = dict(self.editor.doc.materials[ident].params)
        params[name] = value
        label = f"Change {name}"
        self.editor.push(SetValue(("materials", ident, "params"), params, label, self._merge_key))

    def _add_texture(self, name: str, asset: str, png: bytes) -> None:
        commands: list[Command] = [PutEntry(("assets",), asset, png, "Add texture")]
        if self.current is not None and self.current[0] == "doc":
            params = dict(self.editor.doc.materials[self.current[1]].params)
            params[name] = asset
            commands.append(SetValue(("materials", self.current[1], "params"), params, "Set texture"))
        elif self.draft is not None:
            self.draft.params[name] = asset
        self.editor.push(Compound(commands, label="Set texture"))
        self._show_current()

    def _document_changed(self) -> None:
        doc_ids = {key[1] for key in (self.list.item(r).data(ROLE) for r in range(self.list.count())) if key[0] == "doc"}
        if doc_ids != set(self.editor.doc.materials):
            self.reload()
            return
        if self.current is not None and self.current[0] == "doc":
            row = self.list.currentRow()
            self._refresh_values()
            item = self.list.item(row)
            if item is not None:
                self._thumb_queue.append(item)
            self._thumb_timer.start()

    def _refresh_values(self) -> None:
        if self.current is None:
            return
        material = self._material_for(self.current)
        for name, widget in self.panel.rows.items():
            value = material.params.get(name)
            if value is not None and hasattr(widget, "set_value"):
                widget.set_value(value)

    # actions -----------------------------------------------------------------------
    def assign_to_selection(self) -> bool:
        """Give the current material to the selected parts, as one undo step."""
        if self.current is None or not self.editor.selection:
            self.title.setText(self.title.text() + "<br><i>Select parts in the viewport first.</i>")
            return False
        kind, ident = self.current
        commands: list[Command] = []
        if kind == "lib":
            material = copy.deepcopy(self.draft or self._material_for(self.current))
            material.id = unique_id(ident.split(".")[-1].split(":")[-1], self.editor.doc.materials)
            commands.append(PutEntry(("materials",), material.id, material, "Add material"))
            ident = material.id
        for part_id in self.editor.selection:
            commands.append(SetValue(("parts", part_id, "material"), ident, "Assign material"))
        self.current = ("doc", ident)
        self.editor.push(Compound(commands, label="Assign material"))
        return True

    def save_as_new(self) -> bool:
        if self.current is None:
            return False
        material = self._material_for(self.current)
        name, ok = QInputDialog.getText(self, "Save as new material", "Name:", text=f"{material.name or material.id} (mine)")
        if not ok or not name.strip():
            return False
        try:
            entry = self.library.save_as_new(material, name.strip())
        except S25DError as error:
            QMessageBox.warning(self, "s25d", str(error).splitlines()[0])
            return False
        self.current = ("lib", entry.id)
        self.reload()
        return True

    def _library_call(self, work: Callable[[], T]) -> T | None:
        """Run one library operation; a problem is one line in a message box."""
        try:
            return work()
        except (S25DError, OSError) as error:
            QMessageBox.warning(self, "s25d", str(error).splitlines()[0])
            return None

    def _show_entry(self, entry_id: str) -> None:
        self.current = ("lib", entry_id)
        self.draft = None
        self.reload()

    def save_changes(self) -> bool:
        """Store the draft's values in the user material it was made from."""
        entry = self._entry()
        if entry is None or entry.builtin or self.draft is None:
            return False
        saved = self._library_call(lambda: self.library.update(entry.id, self.draft.params))
        if saved is not None:
            self._show_entry(entry.id)
        return saved is not None

    def rename(self) -> bool:
        entry = self._entry()
        if entry is None or entry.builtin:
            return False
        name, ok = QInputDialog.getText(self, "Rename material", "Name:", text=entry.name)
        if not ok:
            return False
        renamed = self._library_call(lambda: self.library.rename(entry.id, name))
        if renamed is not None:
            self._show_entry(entry.id)
        return renamed is not None

    def duplicate(self) -> bool:
        """A user copy of the chosen library material (with the draft's values, if changed)."""
        entry = self._entry()
        if entry is None:
            return False
        copied = self._library_call(lambda: self.library.duplicate(entry.id))
        if copied is None:
            return False
        draft = self.draft
        if self.draft_changed and draft is not None:
            self._library_call(lambda: self.library.update(copied.id, draft.params))
        self._show_entry(copied.id)
        return True

    def delete(self) -> bool:
        entry = self._entry()
        if entry is None or entry.builtin:
            return False
        answer = QMessageBox.question(
            self, "Delete material", f"Delete {entry.name!r} from your library? Its file is removed; models that use it keep their copy.",
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.Cancel, QMessageBox.StandardButton.Cancel,
        )
        if answer != QMessageBox.StandardButton.Yes:
            return False
        if self._library_call(lambda: self.library.delete(entry.id)) is None and entry.id in {e.id for e in self.library.entries()}:
            return False
        self.current = None
        self.reload()
        return True

    def import_dialog(self) -> bool:
        path, _ = QFileDialog.getOpenFileName(self, "Import a material", "", "s25d materials (*.json)")
        if not path:
            return False
        entry = self._library_call(lambda: self.library.import_file(Path(path)))
        if entry is not None:
            self._show_entry(entry.id)
        return entry is not None

    def export_dialog(self) -> bool:
        entry = self._entry()
        if entry is None:
            return False
        path, _ = QFileDialog.getSaveFileName(self, "Export material", f"{entry.name}.json", "s25d materials (*.json)")
        if not path:
            return False
        return self._library_call(lambda: self.library.export(entry.id, Path(path))) is not None

    def choose_folder(self) -> None:
        folder = QFileDialog.getExistingDirectory(self, "Library folder", str(self.library.folder))
        if folder:
            self.settings.setValue("library_folder", folder)
            self.library = MaterialLibrary(self.effects, Path(folder))
            self.folder_button.setToolTip(f"Where your materials are kept: {folder}")
            self.reload()
