"""Each document counts its own edits (``Document.revision``, kept by the commands) and keeps its
own interpolator: nothing about one document lives in process-wide state."""
from __future__ import annotations

import copy
import pickle

from model_builders import ellipse_path, ellipsoid_doc, three_views
from s25d.commands.operations import History, SetValue
from s25d.model.interpolate import interpolate_view, interpolator_for


def _doc():
    return ellipsoid_doc(three_views(), [("a", (0, 0, 0), (2, 2, 2))])


def test_a_command_counts_its_edit_in_its_own_document_only():
    edited, other = _doc(), _doc()
    history = History(edited)
    history.push(SetValue(("parts", "a", "views", "front", "paths"), [ellipse_path(0, 0, 6, 2)]))
    assert edited.revision == 1 and other.revision == 0
    history.undo()
    history.redo()
    assert edited.revision == 3 and other.revision == 0


def test_the_interpolator_lives_with_its_document_and_sees_its_edits():
    doc = _doc()
    interpolator = interpolator_for(doc)
    assert interpolator_for(doc) is interpolator
    before = interpolate_view(doc, 0, 0).shapes[0].bounds()
    SetValue(("parts", "a", "views", "front", "paths"), [ellipse_path(0, 0, 6, 2)]).apply(doc)
    after = interpolate_view(doc, 0, 0).shapes[0].bounds()
    assert interpolator_for(doc) is interpolator
    assert after != before, "the edit is seen through the revision"


def test_copies_of_a_document_derive_their_own_interpolator():
    doc = _doc()
    interpolator = interpolator_for(doc)
    for other in (copy.copy(doc), copy.deepcopy(doc), pickle.loads(pickle.dumps(doc))):
        theirs = interpolator_for(other)
        assert theirs is not interpolator and theirs.holds(other) and not theirs.holds(doc)
    assert interpolator_for(doc) is interpolator, "a shallow copy did not take the document's own"
    assert doc == copy.deepcopy(doc), "revision and derived values are not part of a document's value"
