"""The document being edited, adapted to Qt: undo stack, selection, orientation, signals.

The model stays Qt-free; this QObject owns the one live ``Document`` and tells the views
what changed. Every edit is an ``s25d.commands`` command pushed through ``push`` (one
QUndoCommand per user action, see undo_adapter.py); the modified flag is the undo stack's
clean state.
"""
from __future__ import annotations

import itertools
from collections.abc import Callable
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QObject, pyqtSignal
from PyQt6.QtGui import QUndoStack

from s25d.commands.operations import Command, Compound, InsertItem, PutEntry
from s25d.model.document import BezierPath, Document, KeyView, PartView
from s25d.model.anchors import is_pole, pole_roll
from s25d.model.ids import unique_id
from s25d.model.interpolate import interpolate_view, invalidate
from s25d.ui.geometry import clamp_pitch, wrap_yaw
from s25d.ui.undo_adapter import MergeIds, UndoCommand

KEY_VIEW_TOLERANCE_DEG = 0.5
MAX_POINTS_FROM_INTERPOLATION = 48

EditFactory = Callable[[str], "Command | None"]


def new_document() -> Document:
    """An empty model with the three views artists usually draw: front, side and top.

    The side view is at yaw 90, where the model's left (-x, seen from the front) faces the
    viewer; its name says so, as the view cube does.
    """
    return Document(
        key_views=[
            KeyView("front", 0.0, 0.0, "Front"),
            KeyView("side", 0.0, 90.0, "Left side"),
            KeyView("top", 90.0, 0.0, "Top"),
        ],
        name="Untitled",
    )


class Editor(QObject):
    """One open document with its undo stack, selection and current orientation."""

    changed = pyqtSignal()  # the document's content changed (edit, undo, redo)
    selectionChanged = pyqtSignal()
    orientationChanged = pyqtSignal()
    documentReplaced = pyqtSignal()  # a new or opened document replaced the old one

    def __init__(self, doc: Document | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.doc = doc or new_document()
        self.path: Path | None = None
        self.stack = QUndoStack(self)
        self.merge_ids = MergeIds()
        self.revision = 0
        self.pitch = 0.0
        self.yaw = 0.0
        self.selection: list[str] = []
        self.selected_points: set[tuple[str, int, int]] = set()
        self._gestures = itertools.count(1)
        self._macro_open = False

    # edits -------------------------------------------------------------------------
    def push(self, command: Command) -> None:
        """Apply ``command`` as one undoable step."""
        self.stack.push(UndoCommand(command, lambda: self.doc, self._document_changed, self.merge_ids))

    def begin_gesture(self) -> int:
        """A fresh id for one mouse press: commands of one gesture merge into one step."""
        return next(self._gestures)

    def cancel_gesture(self, merge_key: object) -> bool:
        """Revert and drop the top step if it belongs to the gesture ``merge_key`` (Esc)."""
        if self._macro_open:
            self.end_macro()
            self.stack.undo()
            # an obsolete command is deleted, not applied, when the stack reaches it (Qt >= 5.9)
            self.stack.command(self.stack.index()).setObsolete(True)
            self.stack.redo()
            return True
        index = self.stack.index() - 1
        if index < 0:
            return False
        top = self.stack.command(index)
        if not isinstance(top, UndoCommand) or top.command.merge_key != merge_key:
            return False
        top.cancel()
        self.stack.undo()
        return True

    def begin_macro(self, label: str) -> None:
        """Group what follows (a key view made for a drag, then the drag) into one step."""
        self.stack.beginMacro(label)
        self._macro_open = True

    def end_macro(self) -> None:
        if self._macro_open:
            self.stack.endMacro()
            self._macro_open = False

    def _document_changed(self) -> None:
        self.revision += 1
        invalidate(self.doc)
        live = {part.id for part in self.doc.parts}
        if any(pid not in live for pid in self.selection):
            self.selection = [pid for pid in self.selection if pid in live]
            self.selected_points = {p for p in self.selected_points if p[0] in live}
            self.selectionChanged.emit()
        self.changed.emit()

    def replace_document(self, doc: Document, path: Path | None) -> None:
        """Start editing ``doc`` (New, Open, Recover): history cleared, nothing selected."""
        self.doc = doc
        self.path = path
        self.stack.clear()
        self.stack.setClean()
        self.merge_ids = MergeIds()
        self.selection = []
        self.selected_points = set()
        self.revision += 1
        if doc.key_views:
            first = doc.key_views[0]
            self.pitch, self.yaw = clamp_pitch(first.pitch), wrap_yaw(first.yaw)
        self.documentReplaced.emit()
        self.selectionChanged.emit()
        self.orientationChanged.emit()
        self.changed.emit()

    @property
    def modified(self) -> bool:
        return not self.stack.isClean()

    # selection ---------------------------------------------------------------------
    def select(self, part_ids: list[str]) -> None:
        if part_ids == self.selection:
            return
        self.selection = list(dict.fromkeys(part_ids))
        self.selected_points = {p for p in self.selected_points if p[0] in self.selection}
        self.selectionChanged.emit()

    def select_points(self, points: set[tuple[str, int, int]]) -> None:
        self.selected_points = set(points)
        self.selectionChanged.emit()

    # orientation -------------------------------------------------------------------
    def set_orientation(self, pitch: float, yaw: float) -> None:
        pitch, yaw = clamp_pitch(pitch), wrap_yaw(yaw)
        if (pitch, yaw) == (self.pitch, self.yaw):
            return
        self.pitch, self.yaw = pitch, yaw
        self.orientationChanged.emit()

    def key_view_here(self) -> KeyView | None:
        """The key view at the current orientation, if there is one.

        Compared as the model compares them (``s25d.model.view_weights``): at a pole (top,
        bottom) every yaw is the one pole view, its drawing turned in the picture's plane
        (``drawing_roll``); a second key view at the same pole would be ignored by the model.
        """
        for view in self.doc.key_views:
            if abs(view.pitch - self.pitch) <= KEY_VIEW_TOLERANCE_DEG and abs(wrap_yaw(view.yaw - self.yaw)) <= KEY_VIEW_TOLERANCE_DEG:
                return view
        if is_pole(self.pitch):
            for view in self.doc.key_views:
                if is_pole(view.pitch) and (view.pitch > 0) == (self.pitch > 0):
                    return view
        return None

    def drawing_roll(self) -> np.ndarray:
        """The 2x2 turn from the drawing of the key view here to the screen (identity off the poles)."""
        here = self.key_view_here()
        if here is None or not is_pole(here.pitch):
            return np.eye(2)
        return pole_roll(here.pitch, here.yaw, self.yaw)

    def key_view_commands(self) -> tuple[str, list[Command]]:
        """The key view to edit in here and the commands that create it if there is none.

        Editing at an orientation between key views makes a new key view there, holding
        every part as it looks now (2.5D cartoon modelling: the artist corrects an in-between).
        """
        here = self.key_view_here()
        if here is not None:
            return here.id, []
        view_id = unique_id(f"view-{round(self.pitch)}-{round(self.yaw)}", (v.id for v in self.doc.key_views))
        view = KeyView(view_id, self.pitch, self.yaw, f"View {round(self.pitch)}°, {round(self.yaw)}°")
        commands: list[Command] = [InsertItem(("key_views",), view, label="Add key view")]
        for shape in self._shapes_here():
            part = self.doc.part(shape.part_id)
            paths = [smooth_path(poly, closed) for poly, closed in zip(shape.paths, shape.closed) if len(poly) >= 2]
            part_view = PartView(paths, fill=shape.fill, material=None, depth=shape.depth)
            if part.kind == "fill" and not paths:
                continue
            commands.append(PutEntry(("parts", part.id, "views"), view_id, part_view, label="Add key view"))
        return view_id, commands

    def edit_in_key_view(self, make: EditFactory) -> None:
        """Push ``make(view_id)`` as one step, creating the key view here first if needed."""
        view_id, setup = self.key_view_commands()
        edit = make(view_id)
        if edit is None:
            return
        if setup:
            self.push(Compound([*setup, edit], label=edit.label))
            here = self.doc.key_view(view_id)
            self.set_orientation(here.pitch, here.yaw)
        else:
            self.push(edit)

    def _shapes_here(self) -> list:
        return interpolate_view(self.doc, self.pitch, self.yaw).shapes


def smooth_path(polyline: np.ndarray, closed: bool) -> BezierPath:
    """A key view's path drawn from an interpolated outline: the fewest anchors (from 8 up to
    MAX_POINTS_FROM_INTERPOLATION) whose smooth Catmull-Rom curve (``BezierPath.smooth_through``)
    stays within 1% of the outline's size of every outline point, so an artist gets a curve with
    few points and smooth tangents to edit, not a polygon. The anchors are spread evenly in arc
    length and turning together, so tips and tight bends get more of them than straight runs."""
    from s25d.model.geometry import flatten_path

    poly = np.asarray(polyline, dtype=np.float64)
    if len(poly) <= 8:
        return BezierPath.from_polyline(poly, closed)
    size = float(np.max(poly.max(axis=0) - poly.min(axis=0))) or 1.0
    tolerance = 0.01 * size
    ring = np.vstack([poly, poly[:1]]) if closed else poly
    edges = np.diff(ring, axis=0)
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    heading = np.arctan2(edges[:, 1], edges[:, 0])
    turns = np.abs(np.angle(np.exp(1j * np.diff(np.concatenate([heading, heading[:1]]) if closed else heading))))
    if not closed:
        turns = np.concatenate([turns, [0.0]])
    weight = lengths / max(lengths.sum(), 1e-12) + turns / max(turns.sum(), 1e-12)
    budget = np.concatenate([[0.0], np.cumsum(weight)])[: len(poly)]  # at each point, from the first
    total = budget[-1] + (weight[-1] if closed else 0.0)
    path = None
    for count in (8, 12, 16, 24, 32, MAX_POINTS_FROM_INTERPOLATION):
        count = min(count, len(poly))
        marks = np.linspace(0.0, total, count, endpoint=not closed)
        index = np.unique(np.minimum(np.searchsorted(budget, marks), len(poly) - 1))
        path = BezierPath.smooth_through(poly[index], closed)
        curve = flatten_path(path, 16)
        # the largest distance from an outline point to the curve (as a dense polyline)
        delta = poly[:, None, :] - curve[None, :, :]
        if float(np.sqrt((delta ** 2).sum(axis=2)).min(axis=1).max()) <= tolerance:
            break
    assert path is not None
    return path
