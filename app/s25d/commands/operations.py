"""Document operations that an undo stack can invert exactly (pure Python, no Qt).

A command holds ids and plain values, never live widgets. ``apply(doc)`` changes the
document, ``revert(doc)`` restores it exactly. A drag is one undo step: commands with the
same non-None ``merge_key`` (the editor puts a gesture id in it) merge, keeping the first
old value and the last new one.

Targets are addressed by a *path* from the document: a tuple of steps, each one of
  * an attribute name of a dataclass (``"parts"``, ``"views"``, ``"fill"``),
  * an id inside a list of objects that have ``.id`` (parts, key views, lights, constraints),
  * a key of a dict (``PartView`` by key-view id, materials, material params),
  * an int index into a list (paths of a part view).
e.g. ``("parts", "ear-left", "views", "front", "fill")``.
"""
from __future__ import annotations

import copy
import functools
from collections.abc import Hashable
from dataclasses import dataclass, field
from typing import Any

from s25d.model.document import Document, note_edit

Path = tuple[Any, ...]


def _step(container: Any, key: Any) -> Any:
    if isinstance(container, dict):
        return container[key]
    if isinstance(container, list):
        if isinstance(key, int):
            return container[key]
        for item in container:
            if getattr(item, "id", None) == key:
                return item
        raise KeyError(key)
    return getattr(container, key)


def resolve(doc: Document, path: Path) -> Any:
    """The object at ``path``."""
    node: Any = doc
    for key in path:
        node = _step(node, key)
    return node


def _assign(container: Any, key: Any, value: Any) -> None:
    if isinstance(container, dict):
        container[key] = value
    elif isinstance(container, list):
        index = key if isinstance(key, int) else _index_of(container, key)
        container[index] = value
    else:
        setattr(container, key, value)


def _index_of(items: list, item_id: Any) -> int:
    for index, item in enumerate(items):
        if getattr(item, "id", None) == item_id:
            return index
    raise KeyError(item_id)


def _noting_edits(method: Any) -> Any:
    """``apply``/``revert`` that records the edit afterwards in the document's revision
    (model.document.note_edit), so that its interpolator looks for what changed before it
    draws again."""

    @functools.wraps(method)
    def run(self: Command, doc: Document) -> None:
        try:
            method(self, doc)
        finally:
            note_edit(doc)

    run.notes_edits = True  # type: ignore[attr-defined]
    return run


class Command:
    """Base of all operations; every subclass's ``apply`` and ``revert`` record the edit in the
    document's ``revision`` (``model.document.note_edit``) when they return."""

    label: str = ""
    merge_key: Hashable | None = None

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        for name in ("apply", "revert"):
            method = cls.__dict__.get(name)
            if method is not None and not getattr(method, "notes_edits", False):
                setattr(cls, name, _noting_edits(method))

    def apply(self, doc: Document) -> None:
        raise NotImplementedError

    def revert(self, doc: Document) -> None:
        raise NotImplementedError

    def merge(self, other: Command) -> bool:
        """Absorb ``other`` (applied after self); True when merged."""
        return False

    def is_noop(self) -> bool:
        """True when applying this command changed nothing (a net-zero drag)."""
        return False


@dataclass
class SetValue(Command):
    """Set the value at ``path`` (an attribute, dict entry or list slot)."""

    path: Path
    value: Any
    label: str = "Change"
    merge_key: Hashable | None = None
    old: Any = field(default=None, init=False)
    _captured: bool = field(default=False, init=False)

    def apply(self, doc: Document) -> None:
        parent = resolve(doc, self.path[:-1])
        if not self._captured:
            self.old = copy.deepcopy(_step(parent, self.path[-1]))
            self._captured = True
        _assign(parent, self.path[-1], copy.deepcopy(self.value))

    def revert(self, doc: Document) -> None:
        _assign(resolve(doc, self.path[:-1]), self.path[-1], copy.deepcopy(self.old))

    def merge(self, other: Command) -> bool:
        if not isinstance(other, SetValue) or other.path != self.path:
            return False
        if self.merge_key is None or other.merge_key != self.merge_key:
            return False
        self.value = copy.deepcopy(other.value)
        return True

    def is_noop(self) -> bool:
        return _equal(self.old, self.value)


def _equal(a: Any, b: Any) -> bool:
    try:
        result = a == b
        return bool(result) if not hasattr(result, "all") else bool(result.all())
    except (ValueError, TypeError):
        return False


@dataclass
class InsertItem(Command):
    """Insert ``item`` into the list at ``path`` at ``index`` (None: at the end)."""

    path: Path
    item: Any
    index: int | None = None
    label: str = "Add"

    def apply(self, doc: Document) -> None:
        items = resolve(doc, self.path)
        index = len(items) if self.index is None else self.index
        items.insert(index, copy.deepcopy(self.item))
        self._at = index

    def revert(self, doc: Document) -> None:
        del resolve(doc, self.path)[self._at]


@dataclass
class RemoveItem(Command):
    """Remove the item with id (or the int index) ``key`` from the list at ``path``."""

    path: Path
    key: Any
    label: str = "Delete"

    def apply(self, doc: Document) -> None:
        items = resolve(doc, self.path)
        self._at = self.key if isinstance(self.key, int) else _index_of(items, self.key)
        self._item = items.pop(self._at)

    def revert(self, doc: Document) -> None:
        resolve(doc, self.path).insert(self._at, self._item)


@dataclass
class MoveItem(Command):
    """Move the item with id ``key`` in the list at ``path`` to ``index``."""

    path: Path
    key: Any
    index: int
    label: str = "Reorder"

    def apply(self, doc: Document) -> None:
        items = resolve(doc, self.path)
        self._from = _index_of(items, self.key) if not isinstance(self.key, int) else self.key
        items.insert(self.index, items.pop(self._from))

    def revert(self, doc: Document) -> None:
        items = resolve(doc, self.path)
        items.insert(self._from, items.pop(self.index))

    def is_noop(self) -> bool:
        return getattr(self, "_from", None) == self.index


_MISSING = object()


@dataclass
class PutEntry(Command):
    """Set ``key`` of the dict at ``path`` to ``value``; ``value=None`` removes the entry."""

    path: Path
    key: Any
    value: Any
    label: str = "Change"

    def apply(self, doc: Document) -> None:
        entries = resolve(doc, self.path)
        self._old = entries.get(self.key, _MISSING)
        self._order = list(entries)
        if self.value is None:
            entries.pop(self.key, None)
        else:
            entries[self.key] = copy.deepcopy(self.value)

    def revert(self, doc: Document) -> None:
        """The entry back, in its place among the others (the file lists them in that order)."""
        entries = resolve(doc, self.path)
        if self._old is _MISSING:
            entries.pop(self.key, None)
            return
        entries[self.key] = self._old
        restored = dict(entries)
        entries.clear()
        entries.update((key, restored.pop(key)) for key in self._order if key in restored)
        entries.update(restored)


@dataclass
class Compound(Command):
    """Several commands as one undo step (applied in order, reverted in reverse)."""

    commands: list[Command]
    label: str = "Edit"
    merge_key: Hashable | None = None

    def apply(self, doc: Document) -> None:
        for command in self.commands:
            command.apply(doc)

    def revert(self, doc: Document) -> None:
        for command in reversed(self.commands):
            command.revert(doc)

    def merge(self, other: Command) -> bool:
        """Merge a compound of the same gesture whose commands merge pairwise (a multi-part drag)."""
        if not isinstance(other, Compound) or self.merge_key is None or other.merge_key != self.merge_key:
            return False
        pairs = list(zip(self.commands, other.commands))
        if len(self.commands) != len(other.commands) or not all(_mergeable(a, b) for a, b in pairs):
            return False
        return all([a.merge(b) for a, b in pairs])  # noqa: C419 - a list: every pair merges, none is skipped

    def is_noop(self) -> bool:
        return all(command.is_noop() for command in self.commands)


def _mergeable(a: Command, b: Command) -> bool:
    return (
        type(a) is type(b)
        and a.merge_key is not None
        and a.merge_key == b.merge_key
        and getattr(a, "path", None) == getattr(b, "path", None)
    )


class History:
    """A plain undo stack over commands (the editor uses QUndoStack via ui/undo_adapter.py)."""

    def __init__(self, doc: Document) -> None:
        self.doc = doc
        self.done: list[Command] = []
        self.undone: list[Command] = []

    def push(self, command: Command) -> None:
        command.apply(self.doc)
        self.undone.clear()
        if self.done and self.done[-1].merge(command):
            return
        self.done.append(command)

    def undo(self) -> None:
        command = self.done.pop()
        command.revert(self.doc)
        self.undone.append(command)

    def redo(self) -> None:
        command = self.undone.pop()
        command.apply(self.doc)
        self.done.append(command)
