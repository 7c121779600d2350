"""The move tool: drag parts, or control points of the selected parts; Shift constrains.

A drag is one undo step (every mouse move pushes a command with the gesture's merge key;
the stack merges them). Dragging a point on the curve carries its two tangent handles.
Moving at an orientation that is not a key view first adds a key view there, and moving a
guess (a part not drawn in the key view here) first makes the guess its drawing there: the
setup and the drag are one undo step (a Qt undo macro), made at the first movement, so a
click that only selects changes nothing.
"""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QKeyEvent, QMouseEvent

from s25d.commands.operations import Command, Compound, SetValue
from s25d.model.document import BezierPath
from s25d.ui.geometry import constrain_to_axis
from s25d.ui.tools.base import HANDLE_PICK_PX, PART_PICK_PX, Tool, ToolHost, modifiers

PointRef = tuple[str, int, int]  # part id, path index, point index


def pick_control_point(viewport: ToolHost, x: float, y: float) -> PointRef | None:
    """The control point of a selected part (in the key view here) under pixel (x, y)."""
    editor = viewport.editor
    best: tuple[float, PointRef] | None = None
    for part_id in editor.selection:
        for path_index, path in enumerate(editor.paths_here(part_id)):
            screen = viewport.camera.to_screen(path.points)
            dist = np.hypot(screen[:, 0] - x, screen[:, 1] - y)
            i = int(np.argmin(dist)) if len(dist) else -1
            if i >= 0 and dist[i] <= HANDLE_PICK_PX and (best is None or dist[i] < best[0]):
                best = (float(dist[i]), (part_id, path_index, i))
    return None if best is None else best[1]


def moved_points(path: BezierPath, indices: set[int], delta: np.ndarray) -> BezierPath:
    """``path`` with the control points ``indices`` moved by ``delta``; anchors carry their handles."""
    points = path.points.copy()
    n = len(points)
    carried = set(indices)
    for i in indices:
        if i % 3 == 0:
            for j in (i - 1, i + 1):
                if 0 <= j < n or path.closed:
                    carried.add(j % n)
    for i in carried:
        points[i] += delta
    return BezierPath(points, path.closed)


class MoveTool(Tool):
    name = "move"
    label = "Move"
    shortcut = "M"
    tooltip = "Move (M): drag a part, or a control point of the selected part; Shift keeps the move horizontal or vertical; Esc cancels the drag"

    def __init__(self, viewport: ToolHost) -> None:
        super().__init__(viewport)
        self.merge_key: tuple | None = None
        self.start: tuple[float, float] = (0.0, 0.0)
        self.view_id = ""
        self.originals: dict[str, list[BezierPath]] = {}
        self.parts: list[str] = []
        self.points: dict[tuple[str, int], set[int]] = {}

    def press(self, event: QMouseEvent) -> None:
        pos = event.position()
        point = pick_control_point(self.viewport, pos.x(), pos.y())
        part_id = None
        if point is None:
            part_id = self.viewport.part_at(pos.x(), pos.y(), PART_PICK_PX)
            if part_id is None:
                self.editor.select([])
                return
            locked = self.editor.doc.part(part_id).locked
            if part_id not in self.editor.selection:
                self.editor.select([part_id])
            if locked:
                return
        self.start = self.model_pos(event)
        self.merge_key = ("move", self.editor.begin_gesture())
        self.points = {}
        if point is not None:
            chosen = self.editor.selected_points if point in self.editor.selected_points else {point}
            self.editor.select_points(set(chosen))
            for part_id_, path_index, index in chosen:
                self.points.setdefault((part_id_, path_index), set()).add(index)
            parts = {key[0] for key in self.points}
        else:
            parts = {pid for pid in self.editor.selection if not self.editor.doc.part(pid).locked}
        self.parts = sorted(parts)
        self.view_id = ""
        self.originals = {}

    def _set_up(self) -> bool:
        """At the first movement: make the key view or adopt the guesses (one macro with the
        drag), then take the paths to move. False when nothing here can move."""
        view_id, setup = self.editor.setup_commands(self.parts)
        if setup:
            self.editor.begin_macro("Move")
            self.editor.push(Compound(setup, label="Draw here" if self.editor.key_view_here() else "Add key view"))
        self.view_id = view_id
        doc = self.editor.doc
        self.originals = {
            pid: [path.copy() for path in doc.part(pid).views[view_id].paths]
            for pid in self.parts
            if view_id in doc.part(pid).views
        }
        return bool(self.originals)

    def move(self, event: QMouseEvent) -> None:
        if self.merge_key is None or not self.parts:
            return
        x, y = self.model_pos(event)
        delta = (x - self.start[0], y - self.start[1])
        shift, _ = modifiers(event)
        if shift:
            delta = constrain_to_axis(delta)
        if not self.originals and (delta == (0.0, 0.0) or not self._set_up()):
            return
        self.editor.push(self._command(np.array(delta)))

    def _command(self, delta: np.ndarray) -> Command:
        edits: list[Command] = []
        for part_id, paths in self.originals.items():
            if self.points:
                new_paths = [
                    moved_points(path, self.points.get((part_id, i), set()), delta) for i, path in enumerate(paths)
                ]
            else:
                new_paths = [BezierPath(path.points + delta, path.closed) for path in paths]
            edits.append(SetValue(("parts", part_id, "views", self.view_id, "paths"), new_paths, "Move", self.merge_key))
        label = "Move points" if self.points else "Move"
        return edits[0] if len(edits) == 1 else Compound(edits, label=label, merge_key=self.merge_key)

    def release(self, event: QMouseEvent) -> None:
        self.editor.end_macro()
        self.merge_key = None
        self.originals = {}
        self.parts = []

    def key(self, event: QKeyEvent) -> bool:
        if event.key() == Qt.Key.Key_Escape and self.merge_key is not None:
            self.editor.cancel_gesture(self.merge_key)
            self.merge_key = None
            self.originals = {}
            self.parts = []
            return True
        return False
