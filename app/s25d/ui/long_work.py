"""Long work (exports, turntables, opening and saving big models) without freezing the window.

GL work runs in the GUI thread in chunks (``run_with_progress``): the export calls
``progress(done, total)`` after each frame, and the callback updates the dialog and lets Qt
process events (repaints, the Cancel button) before handing back. GL work must stay on the
thread of its context, so this is simpler and safer than a QThread; the callback makes the
headless context current again because a repaint of the viewport makes Qt's context current.

Work without GL or Qt (reading or writing a file) runs on a worker thread instead
(``run_in_background``) while the GUI thread keeps answering behind a modal busy window.
"""
from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any, TypeVar

from PyQt6.QtCore import QCoreApplication, Qt
from PyQt6.QtWidgets import QProgressDialog, QWidget

T = TypeVar("T")
ProgressFn = Callable[[int, int], bool]


class Cancelled(Exception):
    """The user pressed Cancel."""


def run_with_progress(parent: QWidget, title: str, work: Callable[[ProgressFn], T]) -> T:
    """Run ``work(progress)`` showing a modal progress dialog; raises Cancelled on Cancel."""
    from s25d.render.context import headless_context

    dialog = QProgressDialog(title, "Cancel", 0, 100, parent)
    dialog.setWindowTitle("s25d")
    dialog.setWindowModality(Qt.WindowModality.WindowModal)
    dialog.setMinimumDuration(300)
    dialog.setValue(0)

    def progress(done: int, total: int) -> bool:
        dialog.setMaximum(max(1, total))
        dialog.setValue(min(done, max(1, total)))
        QCoreApplication.processEvents()
        headless_context()
        return not dialog.wasCanceled()

    try:
        headless_context()
        result = work(progress)
        cancelled = dialog.wasCanceled()
    finally:
        dialog.reset()
        dialog.deleteLater()
    # The dialog off the screen and what queued meanwhile handled before the caller goes on, so
    # the work's last stretch and what follows it (a first frame) are two pauses, not one.
    QCoreApplication.processEvents()
    headless_context()
    if cancelled:
        raise Cancelled(title)
    return result


BUSY_POLL_S = 0.02


def run_in_background(parent: QWidget, title: str, work: Callable[[], T]) -> T:
    """Run ``work()`` (no GL, no Qt) on a worker thread; the window stays responsive behind a
    modal busy window, shown when the work takes longer than a moment. Re-raises its error."""
    outcome: dict[str, Any] = {}  # the work's result (a T) or the error it raised

    def run() -> None:
        try:
            outcome["result"] = work()
        except BaseException as error:  # noqa: BLE001 - handed to the GUI thread as it was
            outcome["error"] = error

    worker = threading.Thread(target=run, name="s25d-file-work", daemon=True)
    dialog = QProgressDialog(title, "", 0, 0, parent)
    dialog.setWindowTitle("s25d")
    dialog.setCancelButton(None)
    dialog.setWindowModality(Qt.WindowModality.WindowModal)
    dialog.setMinimumDuration(300)
    worker.start()
    try:
        while worker.is_alive():
            QCoreApplication.processEvents()
            worker.join(BUSY_POLL_S)
    finally:
        dialog.reset()
        dialog.deleteLater()
    if "error" in outcome:
        raise outcome["error"]
    result: T = outcome["result"]
    return result
