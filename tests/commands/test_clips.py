"""Clip commands: set and unset as one undo step, refused (nothing changed) for a missing part,
the part itself or a cycle; deleting a clip part unclips what was clipped to it, undoably."""
from __future__ import annotations

import copy

import pytest

from s25d.commands.clips import ClipRefused, delete_parts, set_clip
from s25d.io.document_json import document_from_json, document_to_json
from s25d.model.clips import clip_depth, clip_refusal
from s25d.model.document import Clip, Document, Part


def doc_of(*ids: str) -> Document:
    return Document(parts=[Part(part_id) for part_id in ids])


def test_set_clip_applies_and_reverts_exactly():
    doc = doc_of("head", "eye", "pupil")
    before = copy.deepcopy(doc)
    command = set_clip(doc, ["eye"], Clip("head"))
    command.apply(doc)
    assert doc.part("eye").clip == Clip("head", "inside")
    set_clip(doc, ["pupil"], Clip("eye", "outside")).apply(doc)
    assert clip_depth(doc, "pupil") == 2 and clip_depth(doc, "head") == 0
    command.revert(doc)
    assert doc.part("eye").clip is None
    doc.part("pupil").clip = None
    assert doc == before


@pytest.mark.parametrize("part_id, clip, why", [
    ("eye", Clip("nose"), "there is no part 'nose'"),
    ("eye", Clip("eye"), "cannot be clipped to itself"),
    ("head", Clip("pupil"), "cycle: head -> pupil -> eye -> head"),
])
def test_refused_clips_change_nothing(part_id, clip, why):
    doc = doc_of("head", "eye", "pupil")
    doc.part("eye").clip = Clip("head")
    doc.part("pupil").clip = Clip("eye")
    before = copy.deepcopy(doc)
    with pytest.raises(ClipRefused, match=why):
        set_clip(doc, [part_id], clip)
    assert doc == before
    assert why in clip_refusal(doc, part_id, clip)


def test_every_clip_the_command_allows_reads_back():
    doc = doc_of("head", "eye", "pupil", "hole")
    set_clip(doc, ["eye"], Clip("head")).apply(doc)
    set_clip(doc, ["pupil"], Clip("eye")).apply(doc)
    set_clip(doc, ["head"], Clip("hole", "outside")).apply(doc)
    data = document_to_json(doc)
    assert data["parts"][2]["clip"] == {"part": "eye", "mode": "inside"}
    assert document_from_json(data) == doc


def test_deleting_a_clip_part_unclips_its_parts_undoably():
    doc = doc_of("head", "eye", "pupil")
    doc.part("eye").clip = Clip("head")
    doc.part("pupil").clip = Clip("eye")
    before = copy.deepcopy(doc)
    command = delete_parts(doc, ["head"])
    command.apply(doc)
    assert [p.id for p in doc.parts] == ["eye", "pupil"] and doc.part("eye").clip is None
    assert doc.part("pupil").clip == Clip("eye")
    document_from_json(document_to_json(doc))  # still a valid file
    command.revert(doc)
    assert doc == before
    both = delete_parts(doc, ["head", "eye"])
    both.apply(doc)
    assert doc.part("pupil").clip is None
    both.revert(doc)
    assert doc == before


def test_merging_a_clip_part_moves_its_clips_to_the_part_it_is_merged_into():
    from s25d.commands.parts import merge_part_command
    from s25d.model.document import BezierPath, KeyView, PartView

    square = BezierPath.from_polyline([[0, 0], [10, 0], [10, 10], [0, 10]])
    doc = Document(key_views=[KeyView("front"), KeyView("side", yaw=90.0)])
    doc.parts = [Part("head", views={"front": PartView([square])}), Part("head-side", views={"side": PartView([square])}),
                 Part("eye", views={"front": PartView([square])}), Part("nose", views={"front": PartView([square])})]
    doc.part("eye").clip = Clip("head-side", "outside")
    doc.part("head").clip = Clip("head-side")  # would name itself once merged
    before = copy.deepcopy(doc)
    command = merge_part_command(doc, "head-side", "head")
    command.apply(doc)
    assert doc.part("eye").clip == Clip("head", "outside") and doc.part("head").clip is None
    document_from_json(document_to_json(doc))
    command.revert(doc)
    assert doc == before
