"""Every operation inverts exactly, and drags merge into one step."""
import copy

import numpy as np

from s25d.commands.operations import Compound, History, InsertItem, MoveItem, PutEntry, RemoveItem, SetValue, resolve
from s25d.model.document import BezierPath, Document, KeyView, Material, Part, PartView


def make_doc() -> Document:
    doc = Document(key_views=[KeyView("front"), KeyView("side", yaw=90.0)])
    for name in ("body", "head", "tail"):
        square = BezierPath.from_polyline([[0, 0], [10, 0], [10, 10], [0, 10]])
        doc.parts.append(Part(name, views={"front": PartView([square])}))
    doc.materials["m"] = Material("m", "s25d.phong", params={"shininess": 20.0})
    return doc


def snapshot(doc: Document):
    return copy.deepcopy(doc)


def same(a: Document, b: Document) -> bool:
    return repr(a) == repr(b)


def test_each_operation_reverts_exactly():
    commands = [
        SetValue(("parts", "head", "views", "front", "fill"), (1.0, 0.0, 0.0, 1.0)),
        SetValue(("parts", "head", "views", "front", "paths", 0), BezierPath.from_polyline([[0, 0], [5, 5], [0, 5]])),
        InsertItem(("parts",), Part("ear"), index=1),
        RemoveItem(("parts",), "tail"),
        MoveItem(("parts",), "body", 2),
        PutEntry(("materials",), "n", Material("n", "s25d.gooch")),
        PutEntry(("materials",), "m", None),
        SetValue(("materials", "m", "params", "shininess"), 64.0),
        RemoveItem(("key_views",), "side"),
    ]
    for command in commands:
        doc = make_doc()
        before = snapshot(doc)
        command.apply(doc)
        assert not same(doc, before), command
        command.revert(doc)
        assert same(doc, before), command


def test_history_undo_redo_and_merge():
    doc = make_doc()
    before = snapshot(doc)
    history = History(doc)
    for x in np.linspace(0, 5, 6):
        history.push(SetValue(("parts", "head", "views", "front", "anchor"), (float(x), 0.0), merge_key="drag-1"))
    assert len(history.done) == 1
    assert resolve(doc, ("parts", "head", "views", "front", "anchor")) == (5.0, 0.0)
    history.push(Compound([InsertItem(("parts",), Part("ear")), MoveItem(("parts",), "ear", 0)]))
    assert doc.parts[0].id == "ear"
    history.undo()
    history.undo()
    assert same(doc, before)
    history.redo()
    history.redo()
    assert doc.parts[0].id == "ear" and doc.part("head").views["front"].anchor == (5.0, 0.0)


def test_net_zero_drag_is_noop():
    doc = make_doc()
    command = SetValue(("parts", "head", "name"), "")
    command.apply(doc)
    assert command.is_noop()


def test_put_entry_undo_puts_a_removed_entry_back_in_its_place():
    from s25d.model.document import Part, PartView

    doc = Document(key_views=[KeyView("front"), KeyView("side", yaw=90.0), KeyView("top", pitch=90.0)])
    doc.parts.append(Part("p", views={v: PartView([]) for v in ("front", "side", "top")}))
    command = PutEntry(("parts", "p", "views"), "side", None)
    command.apply(doc)
    assert list(doc.parts[0].views) == ["front", "top"]
    command.revert(doc)
    assert list(doc.parts[0].views) == ["front", "side", "top"]
