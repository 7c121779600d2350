"""Seeded random actions on the real window (issue 23): no action raises or writes a document the
schema refuses, and the history undoes to the start, redoes to the end, and saves and reopens.

``make test`` plays SHORT_RUN actions in all, shared between the starting models, with fixed
seeds; ``make test-slow`` plays LONG_RUN on each with a fresh seed. ``S25D_ACTIONS_SEED`` replays a seed a failure printed.
"""
from __future__ import annotations

import json
import os
import random
import traceback
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from PyQt6.QtCore import QtMsgType

from random_actions import RandomUser
from s25d.io.archive import load_document
from s25d.io.document_json import document_to_json

pytestmark = pytest.mark.ui

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = jsonschema.Draft202012Validator(json.loads((ROOT / "formats" / "s25d.schema.json").read_text(encoding="utf-8")))
SHORT_RUN, LONG_RUN = 300, 5000
STARTS = {"empty": None, "bunny": ROOT / "samples" / "bunny.s25d"}


def play(qtbot, qtlog, window, tmp_path: Path, start: str, seed: int, count: int) -> None:
    """``count`` random actions from the model ``start``, checked after each and at the end."""
    if STARTS[start] is not None:
        assert window.files.open(STARTS[start], ask=False)
    user = RandomUser(qtbot, window, np.random.default_rng(seed), tmp_path)
    editor = window.editor
    replay = f"seed {seed} on {start} (replay: S25D_ACTIONS_SEED={seed})"
    states = {0: document_to_json(editor.doc)}  # the document at each place of the undo stack
    for index in range(count):
        with qtbot.captureExceptions() as raised:
            done = user.step()
        where = f"action {index + 1} ({done}), {replay}; the last ones: {user.log[-8:]}"
        assert not raised, f"{where}: {''.join(traceback.format_exception(*raised[0]))}"
        warnings = [r.message for r in qtlog.records if r.type in (QtMsgType.QtWarningMsg, QtMsgType.QtCriticalMsg)]
        assert not warnings, f"{where}: Qt warned: {warnings}"
        errors = [f"{'/'.join(map(str, e.path))}: {e.message}" for e in SCHEMA.iter_errors(document_to_json(editor.doc))]
        assert not errors, f"{where}: the document breaks the schema: {errors[:3]}"
        if done == "save and reopen":
            states = {}  # the history starts again at the reopened file
        states[editor.stack.index()] = document_to_json(editor.doc)
    end_json = document_to_json(editor.doc)
    stack = editor.stack
    end_index = stack.index()  # steps undone last stay redoable above it
    while stack.canUndo():
        stack.undo()
        assert stack.index() not in states or document_to_json(editor.doc) == states[stack.index()], (
            f"undoing '{stack.command(stack.index()).text()}' (step {stack.index() + 1}) does not give the document "
            f"before it back, {replay}")
    while stack.index() < end_index:
        stack.redo()
        assert stack.index() not in states or document_to_json(editor.doc) == states[stack.index()], (
            f"redoing '{stack.command(stack.index() - 1).text()}' (step {stack.index()}) does not give the "
            f"document after it back, {replay}")
    assert document_to_json(editor.doc) == end_json, f"redoing everything does not give the end back, {replay}"
    assert window.files.save_to(tmp_path / "end.s25d")
    assert document_to_json(load_document(tmp_path / "end.s25d")) == end_json, f"saved and reopened differs, {replay}"
    print(f"{count} random actions from {start} with seed {seed}: every check held")


def seed_for(default: int) -> int:
    return int(os.environ.get("S25D_ACTIONS_SEED", default))


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("start, seed", [("empty", 1), ("bunny", 2)])
def test_random_actions(qtbot, qtlog, window, tmp_path, start, seed):
    play(qtbot, qtlog, window, tmp_path, start, seed_for(seed), SHORT_RUN // len(STARTS))


@pytest.mark.slow
@pytest.mark.timeout(0)
@pytest.mark.parametrize("start", sorted(STARTS))
def test_many_random_actions(qtbot, qtlog, window, tmp_path, start):
    play(qtbot, qtlog, window, tmp_path, start, seed_for(random.SystemRandom().randrange(2**31)), LONG_RUN)
