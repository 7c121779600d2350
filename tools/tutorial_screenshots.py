"""Retake the screenshots of the user guide's tutorial, "Your first 2.5D model", from the real window.

    xvfb-run -a -s "-screen 0 1600x1000x24" .venv/bin/python tools/tutorial_screenshots.py [FOLDER]

It plays the tutorial's steps as mouse and keyboard events (tests/ui/first_model.py, the same
steps the acceptance test plays) in a fresh editor window with its own settings, and writes
FOLDER/tutorial-*.png (default docs/images) after each step the guide shows. Run it again
whenever the window changes.
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "ui"))

WINDOW_SIZE = (1400, 860)


def main(argv: list[str]) -> int:
    from s25d.ui.app import configure_qt_gl

    configure_qt_gl()
    from PyQt6.QtCore import QSettings
    from PyQt6.QtTest import QTest
    from PyQt6.QtWidgets import QApplication
    from pytestqt.qt_compat import qt_api
    from pytestqt.qtbot import QtBot

    qt_api.set_qt_api("pyqt6")  # what pytest-qt does at start-up: its QtBot's event helpers need it

    from first_model import build_first_model
    from s25d.ui.main_window import MainWindow

    folder = Path(argv[0]) if argv else ROOT / "docs" / "images"
    folder.mkdir(parents=True, exist_ok=True)
    app = QApplication.instance() or QApplication(sys.argv[:1])
    scratch = Path(tempfile.mkdtemp(prefix="s25d-tutorial-"))
    window = MainWindow(QSettings(str(scratch / "settings.ini"), QSettings.Format.IniFormat), scratch / "recovery")
    window.resize(*WINDOW_SIZE)
    window.move(0, 0)
    window.show()
    QTest.qWait(1500)

    def shot(name: str) -> None:
        window.viewport.repaint()
        QTest.qWait(400)
        image = window.screen().grabWindow(0, 0, 0, window.frameGeometry().width(), window.frameGeometry().height())
        target = folder / f"{name}.png"
        image.save(str(target))
        print(f"wrote {target}")

    build_first_model(QtBot(None), window, shot)
    window.editor.stack.setClean()
    window.close()
    app.processEvents()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
