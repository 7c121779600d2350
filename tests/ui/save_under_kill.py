"""A child editor process for tests/ui/test_kill_during_save.py.

    python save_under_kill.py save MODEL RECOVERY_DIR SETTINGS
        opens MODEL, then edits, autosaves and saves in a loop, printing each version it makes,
        until it is killed;
    python save_under_kill.py restart MODEL RECOVERY_DIR SETTINGS
        starts as the editor does after a crash (offering recovery, answered Yes) and prints
        what it found as JSON.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path


def main(mode: str, model: str, recovery: str, settings: str) -> None:
    from s25d.ui.app import configure_qt_gl

    configure_qt_gl()
    from PyQt6.QtCore import QSettings
    from PyQt6.QtWidgets import QApplication, QMessageBox

    from s25d.commands.operations import SetValue
    from s25d.ui.main_window import MainWindow

    app = QApplication(sys.argv[:1])  # noqa: F841 - the editor's application
    window = MainWindow(QSettings(settings, QSettings.Format.IniFormat), Path(recovery))
    if mode == "save":
        assert window.files.open(Path(model), ask=False)
        print("ready", flush=True)
        version = 0
        while True:
            version += 1
            window.editor.push(SetValue(("name",), f"version {version}", "Rename model"))
            print(f"version {version}", flush=True)
            window.files.autosave()
            window.files.save_to(Path(model))
    asked: list[str] = []

    def answer_yes(*args: object, **kwargs: object) -> QMessageBox.StandardButton:
        asked.append(str(args[2]))
        return QMessageBox.StandardButton.Yes

    QMessageBox.question = answer_yes  # type: ignore[method-assign]
    window.start(model)
    print(json.dumps({"asked": bool(asked), "name": window.editor.doc.name, "modified": window.editor.modified}),
          flush=True)
    window.editor.stack.setClean()


if __name__ == "__main__":
    main(*sys.argv[1:5])
