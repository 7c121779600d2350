"""File ▸ Import SVG as key view, Export PNG / SVG / normal map / turntable / sprite sheets.

Renders go through the same headless renderer as the CLI (``render_image``) on a copy of
the document. The turntable and the sprite-sheet bake run frame by frame (cell by cell)
under a progress dialog with Cancel. A PNG or normal map is one render (not tiles: screen-space
effects see the final image's pixel coordinates), shown in steps of a batch of parts each, with
Cancel between them; only the PNG encoding of a big image, at the end, cannot be cancelled.
"""
from __future__ import annotations

import copy
import os
import re
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from PyQt6.QtCore import QCoreApplication, Qt
from PyQt6.QtWidgets import QDialog, QFileDialog, QInputDialog, QMenu, QMessageBox, QProgressDialog

from s25d.commands.operations import Command, Compound, InsertItem, PutEntry
from s25d.errors import S25DError
from s25d.model.ids import unique_id
from s25d.ui.editor_state import Editor
from s25d.ui.long_work import Cancelled, ProgressFn, run_with_progress

if TYPE_CHECKING:
    from s25d.export.bake import BakeOptions
    from s25d.render.renderer import Mode as ImageMode
    from s25d.ui.main_window import MainWindow
    from s25d.ui.viewport import Viewport

SIZE_PATTERN = re.compile(r"^\s*(\d+)\s*[x×, ]\s*(\d+)\s*$")
MAX_EXPORT_SIDE = 16384
BUSY_DIALOG_PIXELS = 1500 * 1000  # an export this big takes long enough to say so


def parse_size(text: str) -> tuple[int, int]:
    """"1024x768" -> (1024, 768); S25DError naming the field otherwise."""
    match = SIZE_PATTERN.match(text)
    if not match:
        raise S25DError(f"image size '{text}': write it as WIDTHxHEIGHT, e.g. 1024x768")
    width, height = int(match.group(1)), int(match.group(2))
    if not (1 <= width <= MAX_EXPORT_SIDE and 1 <= height <= MAX_EXPORT_SIDE):
        raise S25DError(f"image size '{text}': each side must be 1 to {MAX_EXPORT_SIDE} pixels")
    return width, height


class ExportActions:
    """The import and export commands of one window."""

    def __init__(self, window: MainWindow, editor: Editor, viewport: Viewport) -> None:
        self.window = window
        self.editor = editor
        self.viewport = viewport
        self.last_size = "1024x768"
        self.last_bake_folder = ""
        self.busy: QProgressDialog | None = None

    def add_to_menu(self, menu: QMenu) -> None:
        menu.addAction("&Import SVG as key view…", self.import_svg_dialog)
        menu.addAction("Import SVG &layers as a new model…", self.window.files.import_layers_dialog)
        export = menu.addMenu("&Export")
        export.addAction("&PNG image…", lambda: self.export_png_dialog("color"))
        export.addAction("&SVG of the current view…", self.export_svg_dialog)
        export.addAction("&Normal map…", lambda: self.export_png_dialog("normals"))
        export.addAction("&Turntable…", self.export_turntable_dialog)
        export.addAction("Sprite s&heets (colour, albedo, normal, depth)…", self.bake_dialog)

    def _fail(self, error: Exception) -> None:
        QMessageBox.warning(self.window, "s25d", str(error).splitlines()[0])

    # import ------------------------------------------------------------------------
    def import_svg_dialog(self) -> bool:
        path, _ = QFileDialog.getOpenFileName(self.window, "Import SVG as key view", "", "SVG drawings (*.svg)")
        return bool(path) and self.import_svg(Path(path))

    def import_svg(self, path: Path) -> bool:
        """Make the drawing the key view at the current orientation (one step).

        A shape whose name (label, data-name or an id that is not generated) is a part's id
        becomes that part's drawing in this view (export-svg labels each path with its part's
        id, so a view can be exported, redrawn elsewhere and brought back); any other shape
        becomes a new part.
        """
        from s25d.io.svg_import import import_svg_views

        try:
            imported = import_svg_views({(self.editor.pitch, self.editor.yaw): path})
        except S25DError as error:
            self._fail(error)
            return False
        source_view = imported.key_views[0].id
        existing = {part.id for part in self.editor.doc.parts}

        def make(view_id: str) -> Command:
            commands: list[Command] = []
            taken = set(existing)
            for part in imported.parts:
                if source_view not in part.views:
                    continue
                drawing = part.views[source_view]
                named = not drawing.extras.get("svg", {}).get("unnamed", False)
                if part.id in existing and named:
                    commands.append(PutEntry(("parts", part.id, "views"), view_id, drawing, "Import SVG"))
                    continue
                new = copy.deepcopy(part)
                new.id = unique_id(part.id, taken)  # an unnamed shape never takes over a part
                taken.add(new.id)
                new.views = {view_id: drawing}
                commands.append(InsertItem(("parts",), new, label="Import SVG"))
            return Compound(commands, label=f"Import {path.name}")

        self.editor.edit_in_key_view(make)
        self.viewport.fit_to_model()
        return True

    # exports -----------------------------------------------------------------------
    def _ask_size(self) -> tuple[int, int] | None:
        text, ok = QInputDialog.getText(self.window, "Image size", "Width x height in pixels:", text=self.last_size)
        if not ok:
            return None
        size = parse_size(text)
        self.last_size = text
        return size

    def _sized_export_dialog(self, title: str, filters: str, cancelled: str, export) -> bool:
        """Ask for a file and an image size, then run ``export(path, size)``; Cancel and errors
        end in the status bar and a one-line message, nothing raised to the caller."""
        path, _ = QFileDialog.getSaveFileName(self.window, title, "", filters)
        if not path:
            return False
        try:
            size = self._ask_size()
            if size is None:
                return False
            export(Path(path), size)
        except Cancelled:
            self.window.statusBar().showMessage(cancelled, 5000)
            return False
        except S25DError as error:
            self._fail(error)
            return False
        return True

    def export_png_dialog(self, mode: ImageMode) -> bool:
        title = "Export normal map" if mode == "normals" else "Export PNG"
        return self._sized_export_dialog(title, "PNG images (*.png)", "Export cancelled: nothing written",
                                         lambda path, size: self.export_png(path, size, mode))

    def export_png(self, path: Path, size: tuple[int, int], mode: ImageMode = "color") -> None:
        """Render the model at the current orientation into a PNG of ``size``, under a progress
        dialog (a step per batch of parts) whose Cancel stops it: Cancelled, nothing written. The
        file is written beside the old one and moved over it, so a failure leaves the old one."""
        from PIL import Image

        from s25d.render.renderer import RenderCancelled

        what = "normal map" if mode == "normals" else "image"
        doc = copy.deepcopy(self.editor.doc)
        pitch, yaw = self.editor.pitch, self.editor.yaw

        def work(progress: ProgressFn) -> np.ndarray | None:
            try:
                return self.window.offscreen.image(doc, pitch, yaw, size[0], size[1], mode=mode, progress=progress)
            except RenderCancelled:
                return None

        image = run_with_progress(self.window, f"Rendering the {size[0]}×{size[1]} {what}…", work)
        if image is None:
            raise Cancelled("export")
        self._busy(f"Writing {path.name}…", size)
        partial = path.with_name(f".{path.name}.partial")
        try:
            Image.fromarray(image, "RGBA").save(partial, format="PNG")
            os.replace(partial, path)
        except OSError as error:
            raise S25DError(f"{path}: cannot write: {error.strerror or error}") from None
        finally:
            partial.unlink(missing_ok=True)
            if self.busy is not None:
                self.busy.reset()
                self.busy.deleteLater()
                self.busy = None
        self.window.statusBar().showMessage(f"Exported {path}", 5000)

    def _busy(self, text: str, size: tuple[int, int]) -> None:
        """Show (or relabel) the busy dialog while a big image is encoded, and paint it before blocking."""
        if size[0] * size[1] < BUSY_DIALOG_PIXELS:
            return
        if self.busy is None:
            self.busy = QProgressDialog(text, "", 0, 0, self.window)
            self.busy.setWindowTitle("s25d")
            self.busy.setCancelButton(None)
            self.busy.setWindowModality(Qt.WindowModality.WindowModal)
            self.busy.setMinimumDuration(0)
            self.busy.show()
        self.busy.setLabelText(text)
        QCoreApplication.processEvents()

    def export_svg_dialog(self) -> bool:
        path, _ = QFileDialog.getSaveFileName(self.window, "Export SVG", "", "SVG drawings (*.svg)")
        if not path:
            return False
        from s25d.io.svg_export import export_svg

        Path(path).write_text(export_svg(self.editor.doc, self.editor.pitch, self.editor.yaw), encoding="utf-8")
        return True

    def export_turntable_dialog(self) -> bool:
        return self._sized_export_dialog("Export turntable", "Animations (*.gif *.png *.apng)", "Turntable cancelled",
                                         self.export_turntable)

    def export_turntable(self, path: Path, size: tuple[int, int], frames: int = 72) -> None:
        """Write the model turning once at the current pitch; Cancel stops it."""
        from s25d.export.turntable import TurntableOptions, render_turntable

        options = TurntableOptions(frames=frames, pitch=self.editor.pitch, start_yaw=self.editor.yaw, width=size[0], height=size[1])
        doc = copy.deepcopy(self.editor.doc)
        run_with_progress(self.window, "Rendering the turntable…", lambda progress: render_turntable(doc, path, options, progress))
        self.window.statusBar().showMessage(f"Exported {path}", 5000)

    def bake_dialog(self) -> bool:
        """Ask for the bake's options, then bake under a progress dialog (Cancel writes nothing)."""
        from s25d.ui.bake_dialog import BakeDialog

        name = self.editor.path.stem if self.editor.path else (self.editor.doc.name or "model")
        dialog = BakeDialog(name, self.last_bake_folder, self.window)
        while dialog.exec() == QDialog.DialogCode.Accepted:
            try:
                options, folder, stem = dialog.options(), dialog.folder(), dialog.name()
            except S25DError as error:
                self._fail(error)
                continue
            try:
                self.bake(folder, stem, options)
            except Cancelled:
                self.window.statusBar().showMessage("Sprite sheets cancelled: nothing written", 5000)
                return False
            except S25DError as error:
                self._fail(error)
                return False
            self.last_bake_folder = str(folder)
            return True
        return False

    def bake(self, folder: Path, name: str, options: BakeOptions) -> dict[str, Path]:
        """Write ``name``'s sheets and manifest into ``folder``; returns the files (Cancelled on Cancel)."""
        from s25d.export.bake import bake_document

        doc = copy.deepcopy(self.editor.doc)
        result = run_with_progress(
            self.window, "Baking sprite sheets…", lambda progress: bake_document(doc, folder, name, options, progress)
        )
        if result.cancelled:
            raise Cancelled("bake")
        assert result.manifest_path is not None, "a bake that was not cancelled writes its manifest"
        files = {**result.sheets, "manifest": result.manifest_path}
        self.window.statusBar().showMessage(f"Baked {len(result.sheets)} sheets into {folder}", 5000)
        return files
