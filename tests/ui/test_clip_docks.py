"""Clipping in the editor: the Properties dock's "Clip to" list and mode, undoable, refusing
cycles; the Parts dock shows clipped parts indented toward their clip part."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QStyleOptionViewItem

from s25d.model.document import Clip
from s25d.ui.docks.parts import CLIP_DEPTH_ROLE, ClipIndentDelegate

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "render"))
from clip_faces import face

pytestmark = pytest.mark.ui


def choose(combo, data) -> None:
    """Pick the entry holding ``data`` as a user would (the signal the dock listens to)."""
    index = combo.findData(data) if not isinstance(data, str) or combo.findData(data) >= 0 else combo.findText(data)
    combo.setCurrentIndex(index)
    combo.activated.emit(index)


def test_clip_to_sets_the_clip_and_mode_undoably(qtbot, window):
    window.editor.replace_document(face(("head", "eye", "pupil")), None)
    dock = window.properties_dock
    window.editor.select(["eye"])
    assert not dock.clip_mode.isEnabled() and dock.clip_combo.currentData() is None
    choose(dock.clip_combo, "head")
    assert window.editor.doc.part("eye").clip == Clip("head", "inside")
    assert dock.clip_mode.isEnabled() and dock.clip_combo.currentData() == "head"
    dock.clip_mode.setCurrentText("outside")
    dock.clip_mode.activated.emit(1)
    assert window.editor.doc.part("eye").clip == Clip("head", "outside")
    window.undo_action.trigger()
    assert window.editor.doc.part("eye").clip == Clip("head", "inside")
    window.undo_action.trigger()
    assert window.editor.doc.part("eye").clip is None
    window.redo_action.trigger()
    assert window.editor.doc.part("eye").clip == Clip("head", "inside")
    choose(dock.clip_combo, None)
    assert window.editor.doc.part("eye").clip is None


def test_parts_that_would_close_a_cycle_cannot_be_chosen(qtbot, window):
    doc = face(("head", "eye", "pupil"), {"eye": Clip("head"), "pupil": Clip("eye")})
    window.editor.replace_document(doc, None)
    dock = window.properties_dock
    window.editor.select(["head"])
    items = {dock.clip_combo.itemData(i): dock.clip_combo.model().item(i) for i in range(dock.clip_combo.count())}
    assert set(items) == {None, "eye", "pupil"}
    assert not items["eye"].isEnabled() and "cycle: head -> eye -> head" in items["eye"].toolTip()
    assert not items["pupil"].isEnabled()
    choose(dock.clip_combo, "pupil")  # even if it got through, the command refuses it
    assert window.editor.doc.part("head").clip is None
    assert "cycle" in dock.summary.text()


def test_parts_dock_indents_clipped_parts(qtbot, window):
    doc = face(("head", "eye", "pupil"), {"eye": Clip("head"), "pupil": Clip("eye")})
    window.editor.replace_document(doc, None)
    model = window.parts_dock.model
    depths = {model.index(row, 0).data(): model.index(row, 0).data(CLIP_DEPTH_ROLE) for row in range(3)}
    assert depths == {"pupil": 2, "eye": 1, "head": 0}
    assert "only inside eye" in model.index(0, 0).data(Qt.ItemDataRole.ToolTipRole)
    delegate = window.parts_dock.tree.itemDelegateForColumn(0)
    assert isinstance(delegate, ClipIndentDelegate)
    rects = {}
    for row in range(3):
        index = model.index(row, 0)
        option = QStyleOptionViewItem()
        option.rect = window.parts_dock.tree.visualRect(index)
        delegate.initStyleOption(option, index)
        rects[index.data()] = (option.rect.left(), option.text)
    assert rects["pupil"][0] > rects["eye"][0] > rects["head"][0]
    assert rects["eye"][1].startswith("\u21b4 ") and rects["head"][1] == "head"
    window.editor.select(["eye"])
    window.delete_selection()
    assert window.editor.doc.part("pupil").clip is None
    assert model.index(0, 0).data(CLIP_DEPTH_ROLE) == 0
    window.undo_action.trigger()
    assert window.editor.doc.part("pupil").clip == Clip("eye")


def test_turning_a_big_model_asks_the_parts_dock_for_its_visible_rows_only(qtbot, window, monkeypatch):
    """Leaving a key view re-styles the names (italics for guesses); with a thousand parts the
    tree must not ask every row for its size, nor walk the clip chains once per row."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "model"))
    from model_builders import bunny_like
    from s25d.ui.docks.parts import PartsModel

    window.editor.replace_document(bunny_like(1000), None)
    qtbot.wait(50)
    calls = []
    original = PartsModel.data
    monkeypatch.setattr(PartsModel, "data", lambda self, *args: calls.append(1) or original(self, *args))
    window.editor.set_orientation(0.0, 30.0)
    qtbot.wait(50)
    window.parts_dock.tree.viewport().repaint()
    assert 0 < len(calls) < 2000, len(calls)
