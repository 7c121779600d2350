"""Merging a part into another: its drawings move over, or nothing changes (pure Python)."""
from __future__ import annotations

import copy

import pytest

from s25d.commands.operations import History
from s25d.commands.parts import MergeError, merge_part_command
from s25d.model.document import BezierPath, Document, KeyView, Part, PartView, ShadingConstraint

SQUARE = BezierPath.from_polyline([(0, 0), (1, 0), (1, 1), (0, 1)])


def doc() -> Document:
    return Document(
        key_views=[KeyView("front", name="Front"), KeyView("side", yaw=90.0, name="Left side")],
        parts=[
            Part("head", "Head", {"front": PartView([SQUARE.copy()], fill=(1, 0, 0, 1),
                                                   constraints=[ShadingConstraint("crease-1", SQUARE.copy())])}),
            Part("shape-2", "Shape 2", {"side": PartView([SQUARE.copy()], fill=(0, 0, 1, 1), material="m",
                                                        constraints=[ShadingConstraint("crease-1", SQUARE.copy())])}),
        ],
    )


def test_merge_moves_the_drawings_and_removes_the_part_and_undoes_exactly():
    d = doc()
    before = copy.deepcopy(d)
    history = History(d)
    history.push(merge_part_command(d, "shape-2", "head"))
    assert [p.id for p in d.parts] == ["head"]
    side = d.part("head").views["side"]
    assert side.fill == (1, 0, 0, 1) and side.material is None  # the target's colour and material
    assert side.constraints[0].id == "crease-1-2"  # ids stay unique within the part
    history.undo()
    assert d == before


@pytest.mark.parametrize("change, message", [
    (lambda d: d.part("shape-2").views.__setitem__("front", PartView([SQUARE.copy()])), "both are drawn in Front"),
    (lambda d: setattr(d.part("shape-2"), "kind", "stroke"), "is a curve"),
])
def test_merge_is_refused_with_one_sentence_and_no_change(change, message):
    d = doc()
    change(d)
    before = copy.deepcopy(d)
    with pytest.raises(MergeError, match=message):
        merge_part_command(d, "shape-2", "head")
    assert d == before
    with pytest.raises(MergeError):
        merge_part_command(d, "head", "head")
