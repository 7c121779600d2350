"""New, Open, Save, Save As, recent files, autosave and crash recovery for the main window.

The modified state is the undo stack's clean state. Closing or opening another document
with unsaved changes asks first. While the document is modified it is written every minute
to a recovery file (beside a small JSON note naming the original file); a clean save or a
clean exit removes it, so a recovery file found at startup means the last session died.
"""
from __future__ import annotations

import io
import json
import time
from pathlib import Path

from PyQt6.QtCore import QObject, QSettings, QTimer
from PyQt6.QtWidgets import QFileDialog, QInputDialog, QMessageBox, QWidget

from s25d.effects.library import data_dir
from s25d.effects.params import material_messages
from s25d.errors import S25DError
from s25d.io.archive import load_document, remove_stale_temporaries, save_document, write_atomically
from s25d.model.document import Document
from s25d.model.interpolate import interpolator_for
from s25d.model.prepared import PreparationCancelled
from s25d.ui.editor_state import Editor, new_document
from s25d.ui.long_work import Cancelled, run_in_background, run_with_progress
from s25d.ui.offscreen import OffscreenRenderer
from s25d.ui.signals import signal

# import-svg --origin's choices (s25d.io.svg_import.ORIGINS), the default of --layers first.
LAYER_ORIGINS = [("drawing-centre", "Centre of each layer's shapes (the views side by side on one page)"),
                 ("viewbox-centre", "Centre of the viewBox (every view drawn round the page's middle)"),
                 ("page-centre", "Centre of the page")]

AUTOSAVE_INTERVAL_MS = 60_000
LARGE_MODEL_PARTS = 150
"""From this many parts, opening prepares the model under a progress window (about a second)."""
MAX_RECENT = 8
MODEL_FILTER = "s25d models (*.s25d)"
SVG_FILTER = "SVG drawings (*.svg)"
RECOVERY_NAME = "autosave.s25d"


def default_recovery_dir() -> Path:
    """``recovery/`` in s25d's data folder, beside the material library: ``S25D_DATA_DIR``
    moves both (``~/.local/share/s25d`` on Linux without it)."""
    return data_dir() / "recovery"


class FileController(QObject):
    """Files of one editor window: the commands of the File menu and the recovery file."""

    recentChanged = signal()
    message = signal(str)

    def __init__(self, window: QWidget, editor: Editor, settings: QSettings, offscreen: OffscreenRenderer,
                 recovery_dir: Path | None = None) -> None:
        super().__init__(window)  # type: ignore[arg-type]  # PyQt6 6.12's stub types parent as Self
        self.window = window
        self.offscreen = offscreen  # the window's headless renderer (thumbnails)
        self.editor = editor
        self.settings = settings
        self.recovery_dir = recovery_dir or default_recovery_dir()
        self.autosave_timer = QTimer(self)
        self.autosave_timer.setInterval(AUTOSAVE_INTERVAL_MS)
        self.autosave_timer.timeout.connect(self.autosave)
        self.autosave_timer.start()
        self.thumbnailer = self.thumbnail_png

    def thumbnail_png(self, doc: Document) -> bytes:
        """The file's thumbnail: the model at the current orientation, 256 px, as PNG bytes."""
        from PIL import Image

        from s25d.io.limits import THUMBNAIL_SIZE

        image = self.offscreen.image(doc, self.editor.pitch, self.editor.yaw, THUMBNAIL_SIZE, THUMBNAIL_SIZE)
        buffer = io.BytesIO()
        Image.fromarray(image, "RGBA").save(buffer, "PNG")
        return buffer.getvalue()

    # recent files ------------------------------------------------------------------
    def recent_files(self) -> list[str]:
        value = self.settings.value("recent_files", [])
        return [str(v) for v in (value if isinstance(value, list) else [value] if value else [])]

    def _remember(self, path: Path) -> None:
        entries = [str(path.resolve())] + [p for p in self.recent_files() if p != str(path.resolve())]
        self.settings.setValue("recent_files", entries[:MAX_RECENT])
        self.recentChanged.emit()

    # asking ------------------------------------------------------------------------
    def maybe_save(self) -> bool:
        """True when it is fine to drop the current document (saved, discarded or unmodified)."""
        if not self.editor.modified:
            return True
        name = self.editor.path.name if self.editor.path else "Untitled"
        answer = QMessageBox.question(
            self.window,
            "s25d",
            f"Save the changes to {name} before closing it?",
            QMessageBox.StandardButton.Save | QMessageBox.StandardButton.Discard | QMessageBox.StandardButton.Cancel,
            QMessageBox.StandardButton.Save,
        )
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard

    # commands ----------------------------------------------------------------------
    def new(self) -> bool:
        if not self.maybe_save():
            return False
        self.editor.replace_document(new_document(), None)
        return True

    def open_dialog(self) -> bool:
        folder = str(self.editor.path.parent) if self.editor.path else ""
        path, _ = QFileDialog.getOpenFileName(self.window, "Open model", folder, MODEL_FILTER)
        return bool(path) and self.open(Path(path))

    def open(self, path: Path, ask: bool = True) -> bool:
        """Open ``path``; a bad file is reported in one line and the current document kept."""
        if ask and not self.maybe_save():
            return False
        remove_stale_temporaries(path)  # what a save killed midway left beside it
        try:
            doc = run_in_background(self.window, f"Opening {Path(path).name}…", lambda: load_document(path))
        except S25DError as error:
            QMessageBox.warning(self.window, "s25d", str(error).splitlines()[0])
            return False
        if not self.prepare_for_editing(doc):
            return False
        self.editor.replace_document(doc, Path(path))
        self._remember(Path(path))
        self.discard_recovery()
        effects = getattr(self.window, "effects", None)
        warnings = material_messages(doc, effects.get, Path(path).name) if effects is not None else []
        more = f" (and {len(warnings) - 1} more)" if len(warnings) > 1 else ""
        self.message.emit(f"Opened {path}" + (f"; warning: {warnings[0]}{more}" if warnings else ""))
        return True

    def prepare_for_editing(self, doc: Document) -> bool:
        """Preprocess a large model for interpolation under a progress window, so the window
        never freezes for seconds at its first frame; False when the user cancelled."""
        if len(doc.parts) < LARGE_MODEL_PARTS:
            return True
        try:
            run_with_progress(self.window, f"Preparing {len(doc.parts)} parts…",
                              lambda progress: interpolator_for(doc).prepare(progress))
        except (Cancelled, PreparationCancelled):
            self.message.emit("Opening cancelled")
            return False
        return True

    def import_layers_dialog(self) -> bool:
        folder = str(self.editor.path.parent) if self.editor.path else ""
        path, _ = QFileDialog.getOpenFileName(self.window, "Import SVG layers as a new model", folder, SVG_FILTER)
        if not path:
            return False
        labels = [label for _, label in LAYER_ORIGINS]
        label, chosen = QInputDialog.getItem(self.window, "Import SVG layers", "Each layer's model origin (the point "
                                             "the model turns about):", labels, 0, False)
        if not chosen:
            return False
        return self.import_layers(Path(path), origin={text: origin for origin, text in LAYER_ORIGINS}[label])

    def import_layers(self, path: Path, ask: bool = True, origin: str = "drawing-centre") -> bool:
        """A new, unsaved model from one SVG whose top-level layers are the key views (as
        ``s25d import-svg --layers --origin ORIGIN``); a file that cannot be imported is one
        line, and the current model stays."""
        from s25d.io.svg_import import import_svg_layers
        from s25d.io.svg_report import anchor_warnings, matching_lines

        if ask and not self.maybe_save():
            return False
        try:
            doc = import_svg_layers(path, origin)
        except S25DError as error:
            QMessageBox.warning(self.window, "s25d", str(error).splitlines()[0])
            return False
        doc.name = doc.name or Path(path).stem
        if not self.prepare_for_editing(doc):
            return False
        self.editor.replace_document(doc, None)
        self.editor.stack.resetClean()  # imported, not saved yet
        unmatched = [line for line in matching_lines(doc) if line.startswith("unmatched")]
        warnings = anchor_warnings(doc)
        summary = f"Imported {Path(path).name}: {len(doc.key_views)} key views, {len(doc.parts)} parts"
        details = "; ".join(unmatched[:1] + warnings[:1])
        self.message.emit(summary + (f"; {details}" if details else ""))
        return True

    def save(self) -> bool:
        if self.editor.path is None:
            return self.save_as()
        return self.save_to(self.editor.path)

    def save_as(self) -> bool:
        start = str(self.editor.path or Path.home() / f"{self.editor.doc.name or 'untitled'}.s25d")
        path, _ = QFileDialog.getSaveFileName(self.window, "Save model as", start, MODEL_FILTER)
        if not path:
            return False
        target = Path(path) if path.endswith(".s25d") else Path(path + ".s25d")
        return self.save_to(target)

    def save_to(self, path: Path) -> bool:
        """Save to ``path``: the thumbnail drawn here (GL), the file written on a worker thread
        while the window keeps answering; a failure leaves the old file whole."""
        doc = self.editor.doc
        try:
            png = self.thumbnailer(doc) if self.thumbnailer is not None else None
            run_in_background(self.window, f"Saving {path.name}…",
                              lambda: save_document(doc, path, thumbnail=None if png is None else (lambda _doc: png)))
        except S25DError as error:
            QMessageBox.warning(self.window, "s25d", str(error).splitlines()[0])
            return False
        self.editor.path = path
        self.editor.stack.setClean()
        self._remember(path)
        self.discard_recovery()
        self.message.emit(f"Saved {path}")
        return True

    # recovery ----------------------------------------------------------------------
    @property
    def recovery_file(self) -> Path:
        return self.recovery_dir / RECOVERY_NAME

    @property
    def recovery_note(self) -> Path:
        return self.recovery_dir / "autosave.json"

    def autosave(self) -> bool:
        """Write the recovery file if the document has unsaved changes."""
        if not self.editor.modified:
            return False
        self.recovery_dir.mkdir(parents=True, exist_ok=True)
        try:
            save_document(self.editor.doc, self.recovery_file)
        except S25DError as error:
            self.message.emit(f"Autosave failed: {str(error).splitlines()[0]}")
            return False
        note = {"original": str(self.editor.path) if self.editor.path else None, "saved_at": time.time()}
        try:
            write_atomically(self.recovery_note, json.dumps(note).encode("utf-8"))
        except S25DError:
            pass  # the note only names the original file: the work itself is in the recovery file
        self.message.emit("Autosaved")
        return True

    def discard_recovery(self) -> None:
        for path in (self.recovery_file, self.recovery_note):
            path.unlink(missing_ok=True)

    def offer_recovery(self) -> bool:
        """After a crash: offer to reopen the autosaved work; True when it was recovered."""
        for path in (self.recovery_file, self.recovery_note):
            remove_stale_temporaries(path)
        if not self.recovery_file.exists():
            return False
        try:
            note = json.loads(self.recovery_note.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            note = {}
        original = note.get("original")
        if isinstance(original, str):
            remove_stale_temporaries(original)
        when = time.strftime("%Y-%m-%d %H:%M", time.localtime(note.get("saved_at", self.recovery_file.stat().st_mtime)))
        answer = QMessageBox.question(
            self.window,
            "s25d",
            f"s25d did not close properly. Recover the unsaved work on {original or 'an untitled model'} autosaved at {when}?",
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No,
            QMessageBox.StandardButton.Yes,
        )
        if answer != QMessageBox.StandardButton.Yes:
            self.discard_recovery()
            return False
        try:
            doc = load_document(self.recovery_file)
        except S25DError as error:
            QMessageBox.warning(self.window, "s25d", f"Cannot recover: {str(error).splitlines()[0]}")
            return False
        if not self.prepare_for_editing(doc):
            return False
        self.editor.replace_document(doc, Path(original) if original else None)
        self.editor.stack.resetClean()
        self.message.emit("Recovered unsaved work: save it to keep it")
        return True
