"""QUndoCommand over the Qt-free commands of ``s25d.commands``.

Every user action becomes one ``UndoCommand`` pushed on the editor's QUndoStack. A drag
gives each of its commands the same ``merge_key`` (a gesture id taken on mouse press), so
the stack merges the whole drag into one step through ``id()``/``mergeWith`` (Qt's
undoframework example); a drag that ends where it began marks itself obsolete and leaves
the stack; Esc during a drag cancels it (``cancel()``), which undoes it and drops it.
"""
from __future__ import annotations

from collections.abc import Callable, Hashable

from PyQt6.QtGui import QUndoCommand

from s25d.commands.operations import Command
from s25d.model.document import Document


class MergeIds:
    """Small ints for merge keys: QUndoCommand.id() must be an int, merge keys are any hashable."""

    def __init__(self) -> None:
        self._ids: dict[Hashable, int] = {}

    def id_for(self, key: Hashable | None) -> int:
        if key is None:
            return -1
        if key not in self._ids:
            self._ids[key] = len(self._ids) + 1
        return self._ids[key]


class UndoCommand(QUndoCommand):
    """One undo step that applies, reverts and merges an ``s25d.commands`` command.

    ``document`` returns the live document; ``changed`` is called after every apply and
    revert so the views redraw.
    """

    def __init__(
        self,
        command: Command,
        document: Callable[[], Document],
        changed: Callable[[], None],
        merge_ids: MergeIds,
    ) -> None:
        super().__init__(command.label or "Edit")
        self.command = command
        self._document = document
        self._changed = changed
        self._merge_id = merge_ids.id_for(command.merge_key)
        self._cancelled = False

    def id(self) -> int:
        return self._merge_id

    def redo(self) -> None:
        self.command.apply(self._document())
        if self.command.is_noop():
            self.setObsolete(True)
        self._changed()

    def undo(self) -> None:
        self.command.revert(self._document())
        if self._cancelled:
            self.setObsolete(True)
        self._changed()

    def mergeWith(self, other: QUndoCommand) -> bool:
        if not isinstance(other, UndoCommand) or other.id() != self.id():
            return False
        if not self.command.merge(other.command):
            return False
        self.setObsolete(self.command.is_noop())
        return True

    def cancel(self) -> None:
        """Mark this step to be dropped on its next undo (Esc during a drag)."""
        self._cancelled = True
