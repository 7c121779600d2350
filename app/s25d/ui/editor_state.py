"""The document being edited, adapted to Qt: undo stack, selection, orientation, signals.

The model stays Qt-free; this QObject owns the one live ``Document`` and tells the views
what changed. Every edit is an ``s25d.commands`` command pushed through ``push`` (one
QUndoCommand per user action, see undo_adapter.py); the modified flag is the undo stack's
clean state.
"""
from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QObject
from PyQt6.QtGui import QUndoStack

from s25d.commands.operations import Command, Compound, InsertItem, PutEntry, SetValue
from s25d.model.anchors import is_pole, pole_roll
from s25d.model.document import BezierPath, Document, KeyView, PartView
from s25d.model.ids import unique_id
from s25d.model.interpolate import interpolate_view
from s25d.model.view import ViewAt
from s25d.ui.curves import curves_for_outline, smooth_path
from s25d.ui.geometry import clamp_pitch, wrap_yaw
from s25d.ui.signals import signal
from s25d.ui.undo_adapter import MergeIds, UndoCommand

KEY_VIEW_TOLERANCE_DEG = 0.5
MAX_CACHED_GUESSES = 256

EditFactory = Callable[[str], "Command | None"]


def new_document() -> Document:
    """An empty model with the Front key view only: the artist draws the front first, then adds
    the views to correct (Key views ▸ Add: Left side, Top...), where the parts show their guesses."""
    return Document(key_views=[KeyView("front", 0.0, 0.0, "Front")], name="Untitled")


class Editor(QObject):
    """One open document with its undo stack, selection and current orientation."""

    changed = signal()  # the document's content changed (edit, undo, redo)
    selectionChanged = signal()
    orientationChanged = signal()
    documentReplaced = signal()  # a new or opened document replaced the old one

    def __init__(self, doc: Document | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12's stub types parent as Self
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
        self._view_here: tuple[tuple, ViewAt] | None = None
        self._guesses: dict[tuple, list[BezierPath]] = {}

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
        self.revision += 1  # the interpolator sees what changed itself: every command records its edit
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

    def key_view_commands(self, include: Iterable[str] = ()) -> tuple[str, list[Command]]:
        """The key view to edit in here and the commands that create it if there is none.

        Editing at an orientation between key views makes a new key view there, holding
        every part as it looks now (2.5D cartoon modelling: the artist corrects an in-between),
        and the parts ``include`` (those being edited) as the editor shows them, guesses too.
        """
        here = self.key_view_here()
        if here is not None:
            return here.id, []
        view_id = unique_id(f"view-{round(self.pitch)}-{round(self.yaw)}", (v.id for v in self.doc.key_views))
        view = KeyView(view_id, self.pitch, self.yaw, f"View {round(self.pitch)}°, {round(self.yaw)}°")
        commands: list[Command] = [InsertItem(("key_views",), view, label="Add key view")]
        shapes = interpolate_view(self.doc, self.pitch, self.yaw).shapes
        shown = {shape.part_id for shape in shapes}
        shapes += [shape for shape in self.view_here().shapes if shape.part_id in set(include) - shown]
        for shape in shapes:
            part = self.doc.part(shape.part_id)
            paths = [smooth_path(poly, closed) for poly, closed in zip(shape.paths, shape.closed) if len(poly) >= 2]
            part_view = PartView(paths, fill=unit_rgba(shape.fill), material=None, depth=shape.depth)
            if part.kind == "fill" and not paths:
                continue
            commands.append(PutEntry(("parts", part.id, "views"), view_id, part_view, label="Add key view"))
        return view_id, commands

    def edit_in_key_view(self, make: EditFactory, adopt: Iterable[str] = ()) -> None:
        """Push ``make(view_id)`` as one step, creating the key view here first if needed and
        giving the parts ``adopt`` their guesses as drawings there first (``setup_commands``)."""
        view_id, setup = self.setup_commands(adopt)
        edit = make(view_id)
        if edit is None:
            return
        if setup:
            self.push(Compound([*setup, edit], label=edit.label))
            here = self.doc.key_view(view_id)
            self.set_orientation(here.pitch, here.yaw)
        else:
            self.push(edit)

    def setup_commands(self, adopt: Iterable[str] = ()) -> tuple[str, list[Command]]:
        """What must happen before the parts ``adopt`` can be edited here: the key view made
        (between key views), or their guesses made their drawings (at a key view)."""
        adopt = list(adopt)
        view_id, setup = self.key_view_commands(adopt)
        return view_id, setup or self.adopt_commands(adopt)

    def set_visible_here(self, part_ids: Iterable[str], visible: bool) -> bool:
        """Show or hide parts in the key view here only (one undo step; a guess is drawn here
        first, hidden). False when none of them can be (not shown here, nor drawn here)."""
        here = self.key_view_here()
        shown = {shape.part_id for shape in self.view_here().shapes}
        ids = [pid for pid in part_ids if pid in shown or (here is not None and here.id in self.doc.part(pid).views)]
        if not ids:
            return False
        label = "Show here" if visible else "Hide here"
        self.edit_in_key_view(
            lambda view_id: Compound([SetValue(("parts", pid, "views", view_id, "visible"), visible, label) for pid in ids],
                                     label=label),
            adopt=ids,
        )
        return True

    def visible_here(self, part_id: str) -> bool:
        """Whether the part shows at the key view here (not hidden in it); True between key views."""
        here = self.key_view_here()
        part_view = self.doc.part(part_id).views.get(here.id) if here is not None else None
        return part_view is None or part_view.visible

    # guesses -----------------------------------------------------------------------
    def view_here(self) -> ViewAt:
        """The model as the editor shows it here, cached per revision and orientation: at a key
        view every part, those not drawn there as their guesses (``interpolate_view(...,
        guesses=True)``); between key views what a render shows, fades included."""
        key = (self.revision, self.pitch, self.yaw, id(self.doc))
        if self._view_here is None or self._view_here[0] != key:
            guesses = self.key_view_here() is not None
            self._view_here = (key, interpolate_view(self.doc, self.pitch, self.yaw, guesses=guesses))
        return self._view_here[1]

    def is_drawn_here(self, part_id: str) -> bool:
        """The part has a drawing in the key view here."""
        here = self.key_view_here()
        part_view = self.doc.part(part_id).views.get(here.id) if here is not None else None
        return part_view is not None and any(len(path.points) >= 2 for path in part_view.paths)

    def guess_paths(self, part_id: str) -> list[BezierPath]:
        """At a key view where the part has no drawing, its guess there as editable curves in
        the key view's drawing coordinates (what adopting it would store); else []."""
        here = self.key_view_here()
        if here is None or self.is_drawn_here(part_id):
            return []
        shape = next((s for s in self.view_here().shapes if s.part_id == part_id and s.guess), None)
        if shape is None:
            return []
        to_drawing = self.drawing_roll()  # screen = roll @ drawing, so drawing rows = screen rows @ roll
        polylines = [poly @ to_drawing for poly in shape.paths]
        part = self.doc.part(part_id)
        # Fitting curves takes milliseconds: kept while the part and its guess here stay the same.
        key = (id(part), tuple(map(id, part.views.values())), tuple(p.tobytes() for p in polylines))
        if key not in self._guesses:
            if len(self._guesses) > MAX_CACHED_GUESSES:
                self._guesses.clear()
            self._guesses[key] = curves_for_outline(part, polylines, shape.closed)
        return self._guesses[key]

    def paths_here(self, part_id: str) -> list[BezierPath]:
        """The part's curves at the key view here: its drawing, else its guess; [] between key views."""
        here = self.key_view_here()
        if here is None:
            return []
        if self.is_drawn_here(part_id):
            return self.doc.part(part_id).views[here.id].paths
        return self.guess_paths(part_id)

    def adopt_commands(self, part_ids: Iterable[str], visible: bool = True) -> list[Command]:
        """At a key view: the commands that make each part's guess its drawing here (editing a
        guess adopts it, as in 2.5D Cartoon Models); parts drawn here already need none."""
        here = self.key_view_here()
        if here is None:
            return []
        commands: list[Command] = []
        for part_id in part_ids:
            paths = self.guess_paths(part_id)
            if not paths:
                continue
            part = self.doc.part(part_id)
            shape = next(s for s in self.view_here().shapes if s.part_id == part_id)
            material = shape.material if shape.material != part.material else None
            part_view = PartView([path.copy() for path in paths], visible=visible, fill=unit_rgba(shape.fill),
                                 material=material)
            commands.append(PutEntry(("parts", part_id, "views"), here.id, part_view, label="Draw here"))
        return commands


def unit_rgba(rgba: tuple) -> tuple[float, float, float, float]:
    """A blended colour made a file's colour: each channel in [0, 1] (a weighted sum of ones can
    round past 1 in its last bit, which the format refuses)."""
    r, g, b, a = (min(max(float(c), 0.0), 1.0) for c in rgba)
    return r, g, b, a
