"""Redraw: draw the selected part's outline anew in this key view only.

It draws like the pen (click, drag tangents, click the first point to close, Enter ends an
open curve). The finished curve replaces the selected part's paths in the key view here
(made there first between key views); the part keeps its id, name, colour, material and its
drawings in the other views, so the blend runs from the old views to this drawing (start
points and direction are matched by the interpolation, however the curve was drawn). Shift
held as the curve is finished adds it as one more subpath (a hole, a second piece) instead.
"""
from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QKeyEvent, QMouseEvent

from s25d.commands.operations import PutEntry
from s25d.model.document import PartView
from s25d.ui.tools.base import ToolHost, modifiers
from s25d.ui.tools.pen import PenTool


class RedrawTool(PenTool):
    name = "redraw"
    label = "Redraw"
    shortcut = "R"
    tooltip = (
        "Redraw (R): draw a new outline for the selected part in this key view only (it keeps its "
        "other views, colour and material); hold Shift as you finish it to add a subpath (a hole)"
    )

    def __init__(self, viewport: ToolHost) -> None:
        super().__init__(viewport)
        self.adding = False

    def press(self, event: QMouseEvent) -> None:
        if not self.anchors and self._target() is None:
            return
        self.adding = modifiers(event)[0]
        super().press(event)

    def key(self, event: QKeyEvent) -> bool:
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter):
            self.adding = modifiers(event)[0]
        return super().key(event)

    def _target(self) -> str | None:
        """The one selected part, or None with a word in the status bar."""
        selection = self.editor.selection
        if len(selection) != 1:
            self.viewport.status("Redraw: select the part to redraw first (one part)" if not selection
                                 else "Redraw: select one part only")
            return None
        return selection[0]

    def finish(self, closed: bool) -> None:
        """Put the curve in progress into the selected part at this key view (one undo step)."""
        part_id = self._target()
        if part_id is None:
            self.cancel()
            return
        doc = self.editor.doc
        part = doc.part(part_id)
        if part.kind == "fill" and not closed:
            self.viewport.status(f"Redraw: {part.name or part.id} is a filled shape: close its outline (click the first point)")
            return
        path = self.current_path(closed)
        adding = self.adding
        self.anchors, self.handles, self.dragging, self.adding = [], [], False, False

        def make(view_id: str) -> PutEntry:
            current = part.views.get(view_id)
            fill = next(iter(part.views.values())).fill if part.views else (0.8, 0.8, 0.8, 1.0)
            base = current if current is not None else PartView([], fill=fill)
            paths = [*(p.copy() for p in base.paths), path] if adding and current is not None else [path]
            redrawn = PartView(paths, visible=True, fill=base.fill, material=base.material, depth=base.depth,
                               anchor=None, constraints=list(base.constraints), extras=dict(base.extras))
            return PutEntry(("parts", part_id, "views"), view_id, redrawn, label="Add subpath" if adding else "Redraw")

        self.editor.edit_in_key_view(make)
        here = self.editor.key_view_here()
        where = here.name or here.id if here is not None else "this view"
        verb = "Added a subpath to" if adding else "Redrew"
        self.viewport.status(f"{verb} {part.name or part.id} in {where}; Shift+finish the next outline to add a hole")
        self.viewport.update()
