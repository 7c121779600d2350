"""The session that tests/ui/test_large_model.py runs in a child pytest, as users run the editor
(no per-call GL error checking): a 2,000-part model opens, orbits and saves; it prints the
longest time the window stopped answering in each step as one JSON line after STALLS_TAG."""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import pytest
from PyQt6.QtCore import QPoint, Qt, QTimer

from s25d.io.archive import load_document, save_document
from ui_gestures import NO_MODS, move_holding

pytestmark = [pytest.mark.ui]

ROOT = Path(__file__).resolve().parents[2]
PARTS = 2000
STALLS_TAG = "large-model stalls:"
ORBIT_STEPS = 12
MIDDLE = Qt.MouseButton.MiddleButton


class Heartbeat:
    """A timer that notes when the event loop ran; the longest gap is the longest freeze."""

    def __init__(self, interval_ms: int = 20) -> None:
        self.times: list[float] = []
        self.timer = QTimer()
        self.timer.setInterval(interval_ms)
        self.timer.timeout.connect(lambda: self.times.append(time.perf_counter()))

    def __enter__(self) -> Heartbeat:
        self.times = [time.perf_counter()]
        self.timer.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.timer.stop()
        self.times.append(time.perf_counter())

    @property
    def longest(self) -> float:
        return max(b - a for a, b in zip(self.times, self.times[1:]))


@pytest.mark.timeout(0)
def test_session(qtbot, window, tmp_path):
    sys.path.insert(0, str(ROOT / "tests" / "model"))
    from model_builders import bunny_like

    path = tmp_path / "big.s25d"
    save_document(bunny_like(PARTS), path)
    stalls = {}
    with Heartbeat() as beat:
        QTimer.singleShot(0, lambda: window.files.open(path, ask=False))
        qtbot.waitUntil(lambda: len(window.editor.doc.parts) == PARTS, timeout=300_000)
        window.viewport.repaint()
    stalls["open"] = beat.longest
    viewport = window.viewport
    with Heartbeat() as beat:
        drawn = viewport.frames_drawn
        centre = QPoint(viewport.width() // 2, viewport.height() // 2)
        qtbot.mousePress(viewport, MIDDLE, NO_MODS, centre)
        for step in range(1, ORBIT_STEPS + 1):  # a middle-button drag, one frame drawn per move
            move_holding(viewport, centre + QPoint(12 * step, 3 * step), MIDDLE)
            qtbot.waitUntil(lambda: viewport.frames_drawn > drawn, timeout=60_000)  # noqa: B023 - waited for here
            drawn = viewport.frames_drawn
        qtbot.mouseRelease(viewport, MIDDLE, NO_MODS, centre + QPoint(12 * ORBIT_STEPS, 3 * ORBIT_STEPS))
    stalls["orbit"] = beat.longest
    assert (window.editor.pitch, window.editor.yaw) != (0.0, 0.0)
    frame_ms = window.viewport.last_frame_ms
    with Heartbeat() as beat:
        QTimer.singleShot(0, lambda: window.files.save_to(tmp_path / "saved.s25d"))
        qtbot.waitUntil(lambda: (tmp_path / "saved.s25d").exists() and not window.editor.modified, timeout=300_000)
    stalls["save"] = beat.longest
    print(f"{PARTS} parts: longest stall (s) " + ", ".join(f"{k} {v:.2f}" for k, v in stalls.items())
          + f"; last frame {frame_ms:.0f} ms")
    assert len(load_document(tmp_path / "saved.s25d").parts) == PARTS
    print(STALLS_TAG, json.dumps(stalls))
