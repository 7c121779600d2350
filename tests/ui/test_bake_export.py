"""File ▸ Export ▸ Sprite sheets (the bake, with its dialog, progress and Cancel) and the busy dialog of big PNGs."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QApplication, QDialogButtonBox, QProgressDialog

from s25d.errors import S25DError
from s25d.export.bake import BakeOptions
from s25d.ui import exports, long_work
from s25d.ui.bake_dialog import BakeDialog, parse_pitches

pytestmark = pytest.mark.ui

ROOT = Path(__file__).resolve().parents[2]


def export_menu_action(window, text: str):
    file_menu = next(a.menu() for a in window.menuBar().actions() if a.text() == "&File")
    export = next(a.menu() for a in file_menu.actions() if a.menu() is not None and a.text() == "&Export")
    return next(a for a in export.actions() if text in a.text())


def test_the_bake_dialog_writes_sheets_with_the_chosen_conventions(qtbot, window, tmp_path):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    answered: list[bool] = []

    def fill_in() -> None:
        dialog = QApplication.activeModalWidget()
        assert isinstance(dialog, BakeDialog)
        dialog.folder_edit.setText(str(tmp_path / "sheets"))
        dialog.yaws.setValue(4)
        dialog.width_spin.setValue(48)
        dialog.height_spin.setValue(40)
        dialog.maps["color"].setChecked(False)
        dialog.depth_bits.setCurrentIndex(dialog.depth_bits.findData(8))
        dialog.engine.setCurrentIndex(dialog.engine.findData("unity"))
        dialog.green.setCurrentIndex(dialog.green.findData("down"))
        dialog.findChild(QDialogButtonBox).button(QDialogButtonBox.StandardButton.Ok).click()
        answered.append(True)

    (tmp_path / "sheets").mkdir()
    QTimer.singleShot(50, fill_in)
    export_menu_action(window, "Sprite s&heets").trigger()
    assert answered
    tmp_path = tmp_path / "sheets"
    manifest = json.loads((tmp_path / "bunny.json").read_text(encoding="utf-8"))
    assert [d["yaw"] for d in manifest["directions"]] == [0, 90, 180, 270]
    assert manifest["normal_map"]["green"] == "down" and set(manifest["sheets"]) == {"albedo", "normal", "depth"}
    assert manifest["engine"] == "unity" and manifest["pivot_rule"] == "ground"  # the engine's, green chosen
    assert manifest["pivot"] == manifest["ground"]
    assert not (tmp_path / "bunny_color.png").exists()
    depth = Image.open(tmp_path / "bunny_depth.png")
    assert manifest["depth"]["bits"] == 8 and depth.mode == "L"  # the 8 bits chosen, not the default 16
    color = np.asarray(Image.open(tmp_path / "bunny_albedo.png"))
    assert color.shape[:2] == (manifest["size"]["h"], manifest["size"]["w"])
    for frame in manifest["frames"]:
        cell = color[frame["y"]:frame["y"] + frame["h"], frame["x"]:frame["x"] + frame["w"]]
        assert (frame["w"], frame["h"]) == (48, 40) and cell[..., 3].max() == 255  # the bunny is in every cell


def test_a_cancelled_bake_writes_nothing(qtbot, window, tmp_path, monkeypatch):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    shown: list[int] = []

    class CancelAtSecondCell(QProgressDialog):
        def setValue(self, value: int) -> None:
            super().setValue(value)
            shown.append(value)
            if value >= 2:
                self.cancel()

    monkeypatch.setattr(long_work, "QProgressDialog", CancelAtSecondCell)
    out = tmp_path / "sheets"
    out.mkdir()
    with pytest.raises(long_work.Cancelled):
        window.exports.bake(out, "bunny", BakeOptions(yaws=8, width=32, height=32))
    assert 2 in shown and max(shown) < 8
    assert list(out.iterdir()) == []


def test_bake_dialog_fields_are_checked(qtbot):
    assert parse_pitches("0, 30;-15") == (0.0, 30.0, -15.0)
    with pytest.raises(S25DError, match="pitches 'up'"):
        parse_pitches("up")
    dialog = BakeDialog("model")
    qtbot.addWidget(dialog)
    with pytest.raises(S25DError, match="folder"):
        dialog.folder()
    for box in dialog.maps.values():
        box.setChecked(False)
    with pytest.raises(S25DError, match="maps"):
        dialog.options()
    dialog.maps["normal"].setChecked(True)
    dialog.pitches.setText("0, 120")
    with pytest.raises(S25DError, match="120"):
        dialog.options()


def test_a_png_export_shows_its_progress_by_batches_then_a_busy_dialog_while_writing(qtbot, window, tmp_path, monkeypatch):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    labels: list[str] = []
    steps: list[tuple[int, int]] = []

    class Recording(QProgressDialog):
        def setLabelText(self, text: str) -> None:
            super().setLabelText(text)
            labels.append(text)
            assert self.isVisible()

    class Counting(QProgressDialog):
        def setValue(self, value: int) -> None:
            super().setValue(value)
            steps.append((value, self.maximum()))

    monkeypatch.setattr(exports, "QProgressDialog", Recording)
    monkeypatch.setattr(long_work, "QProgressDialog", Counting)
    monkeypatch.setattr(exports, "BUSY_DIALOG_PIXELS", 64 * 64)
    window.exports.export_png(tmp_path / "small.png", (32, 32))
    assert labels == []  # small: no busy dialog for the encoding
    steps.clear()
    window.exports.export_png(tmp_path / "big.png", (96, 64))
    assert labels == ["Writing big.png…"]
    assert window.exports.busy is None and Image.open(tmp_path / "big.png").size == (96, 64)
    batches = [value for value, total in steps if value > 0]
    assert len(batches) >= 4 and batches == sorted(batches), "one step per batch of parts, in order"
    assert not list(tmp_path.glob(".*partial")), "no partial file left beside the export"


def test_a_cancelled_png_export_writes_nothing_and_keeps_the_old_file(qtbot, window, tmp_path, monkeypatch):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    target = tmp_path / "shot.png"
    target.write_bytes(b"the old file")
    shown: list[int] = []

    class CancelAtSecondStep(QProgressDialog):
        def setValue(self, value: int) -> None:
            super().setValue(value)
            shown.append(value)
            if value >= 2:
                self.cancel()

    monkeypatch.setattr(long_work, "QProgressDialog", CancelAtSecondStep)
    with pytest.raises(long_work.Cancelled):
        window.exports.export_png(target, (400, 300))
    assert 2 in shown and target.read_bytes() == b"the old file"
    assert [p.name for p in tmp_path.glob("*shot.png*")] == ["shot.png"], "no partial file left"
    monkeypatch.setattr(long_work, "QProgressDialog", QProgressDialog)
    window.exports.export_png(target, (40, 30))  # the renderer and its context work on after a cancel
    assert Image.open(target).size == (40, 30)


def test_the_png_and_turntable_dialogs_ask_file_and_size_and_report_a_cancel(qtbot, window, tmp_path, monkeypatch):
    from PyQt6.QtWidgets import QFileDialog, QInputDialog

    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    target = tmp_path / "dialog.png"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", staticmethod(lambda *a, **k: (str(target), "")))
    monkeypatch.setattr(QInputDialog, "getText", staticmethod(lambda *a, **k: ("64x48", True)))
    assert window.exports.export_png_dialog("color") is True
    assert Image.open(target).size == (64, 48)

    class CancelAtOnce(QProgressDialog):
        def setValue(self, value: int) -> None:
            super().setValue(value)
            if value >= 1:
                self.cancel()

    monkeypatch.setattr(long_work, "QProgressDialog", CancelAtOnce)
    monkeypatch.setattr(QFileDialog, "getSaveFileName", staticmethod(lambda *a, **k: (str(tmp_path / "spin.gif"), "")))
    assert window.exports.export_turntable_dialog() is False
    assert window.statusBar().currentMessage() == "Turntable cancelled"
    assert not (tmp_path / "spin.gif").exists()
