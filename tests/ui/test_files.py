"""Saving, reopening, the unsaved-changes question, autosave and crash recovery, materials."""
from __future__ import annotations

import io
import zipfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from PyQt6.QtCore import QMimeData, QPoint, QPointF, Qt, QUrl
from PyQt6.QtGui import QDragEnterEvent, QDropEvent
from PyQt6.QtWidgets import QApplication, QFileDialog, QInputDialog, QMessageBox

from s25d.io.archive import load_document
from s25d.io.svg_import import ORIGINS, import_svg_layers
from s25d.ui.files import LAYER_ORIGINS
from ui_gestures import LEFT, NO_MODS, draw_square

pytestmark = pytest.mark.ui

SQUARE = [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)]
Answer = QMessageBox.StandardButton


def answer_questions(monkeypatch, answer: QMessageBox.StandardButton) -> list[str]:
    asked: list[str] = []

    def question(parent, title, text, *args, **kwargs):
        asked.append(text)
        return answer

    monkeypatch.setattr(QMessageBox, "question", staticmethod(question))
    return asked


def choose_phong_and_change_a_parameter(qtbot, window) -> str:
    """In the material library: pick a Phong preset, assign it, then type a new shininess."""
    window.library_action.trigger()
    library = window.material_window
    rows = [library.list.item(r) for r in range(library.list.count())]
    phong = next(item for item in rows if item.data(Qt.ItemDataRole.UserRole)[0] == "lib" and "Red plastic" in item.text())
    library.list.setCurrentItem(phong)
    qtbot.mouseClick(library.assign_button, LEFT)
    material_id = window.editor.doc.parts[0].material
    assert material_id in window.editor.doc.materials
    assert window.editor.doc.materials[material_id].effect == "s25d.phong"
    row = library.panel.rows["shininess"]
    row.field.setValue(77.0)
    return material_id


def test_assign_material_change_parameter_save_reopen_compare(qtbot, window, tmp_path, monkeypatch):
    draw_square(qtbot, window, SQUARE)
    material_id = choose_phong_and_change_a_parameter(qtbot, window)
    assert window.editor.doc.materials[material_id].params["shininess"] == 77.0
    target = tmp_path / "drawn.s25d"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", staticmethod(lambda *a, **k: (str(target), "")))
    window.save_as_action.trigger()
    assert target.exists() and not window.editor.modified and not window.isWindowModified()
    with zipfile.ZipFile(target) as archive:  # the editor renders the file's thumbnail
        thumbnail = Image.open(io.BytesIO(archive.read("thumbnail.png")))
        assert thumbnail.size == (256, 256) and thumbnail.getextrema()[3][1] == 255
    saved = window.editor.doc
    window.new_action.trigger()
    assert window.editor.doc.parts == []
    assert window.files.open(target)
    reopened = window.editor.doc
    assert [p.id for p in reopened.parts] == [p.id for p in saved.parts]
    np.testing.assert_allclose(reopened.parts[0].views["front"].paths[0].points, saved.parts[0].views["front"].paths[0].points)
    assert reopened.parts[0].material == material_id
    assert reopened.materials[material_id].params["shininess"] == 77.0
    assert window.files.recent_files()[0] == str(target.resolve())
    assert window.recent_menu.actions()[0].text() == "drawn.s25d"


def test_parameter_slider_drag_is_one_undo_step(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    material_id = choose_phong_and_change_a_parameter(qtbot, window)
    steps = window.editor.stack.count()
    slider = window.material_window.panel.rows["specular"].slider
    slider.setSliderDown(True)
    slider.sliderPressed.emit()
    for position in (100, 300, 600):
        slider.setValue(position)
    slider.setSliderDown(False)
    assert window.editor.doc.materials[material_id].params["specular"] == pytest.approx(1.2)
    assert window.editor.stack.count() == steps + 1
    window.undo_action.trigger()
    assert window.editor.doc.materials[material_id].params.get("specular", 0.6) == 0.6


def test_unsaved_changes_are_asked_about(qtbot, window, monkeypatch):
    draw_square(qtbot, window, SQUARE)
    asked = answer_questions(monkeypatch, Answer.Cancel)
    window.new_action.trigger()
    assert len(asked) == 1 and "Save the changes" in asked[0]
    assert len(window.editor.doc.parts) == 1  # Cancel keeps the document
    window.close()
    assert window.isVisible() and len(asked) == 2  # and the window
    answer_questions(monkeypatch, Answer.Discard)
    window.new_action.trigger()
    assert window.editor.doc.parts == [] and not window.editor.modified


def test_opening_a_bad_file_says_so_in_one_line(qtbot, window, tmp_path, monkeypatch):
    bad = tmp_path / "broken.s25d"
    bad.write_bytes(b"not a zip")
    warnings: list[str] = []
    monkeypatch.setattr(QMessageBox, "warning", staticmethod(lambda parent, title, text: warnings.append(text)))
    assert not window.files.open(bad)
    assert len(warnings) == 1 and "broken.s25d" in warnings[0] and "\n" not in warnings[0]


def test_autosave_and_recovery_after_a_crash(qtbot, make_window, monkeypatch, tmp_path):
    first = make_window()
    draw_square(qtbot, first, SQUARE)
    first.files.autosave_timer.setInterval(50)
    qtbot.waitUntil(lambda: first.files.recovery_file.exists(), timeout=3000)
    drawn = first.editor.doc.parts[0].views["front"].paths[0].points.copy()
    # the process "dies": no close, so the recovery file stays; a new window starts
    asked = answer_questions(monkeypatch, Answer.Yes)
    second = make_window()
    second.start(None)
    assert len(asked) == 1 and "Recover" in asked[0]
    np.testing.assert_allclose(second.editor.doc.parts[0].views["front"].paths[0].points, drawn)
    assert second.editor.modified  # recovered work is not saved yet
    target = tmp_path / "kept.s25d"
    assert second.files.save_to(target)
    assert not second.files.recovery_file.exists()
    assert len(load_document(target).parts) == 1


@pytest.mark.parametrize("onto", ["window", "viewport"])
def test_dropping_a_model_file_opens_it(qtbot, window, onto):
    target = window if onto == "window" else window.viewport  # the viewport is a QWindow of its own
    bunny = Path(__file__).resolve().parents[2] / "samples" / "bunny.s25d"
    data = QMimeData()
    data.setUrls([QUrl.fromLocalFile(str(bunny))])
    enter = QDragEnterEvent(QPoint(300, 300), Qt.DropAction.CopyAction, data, Qt.MouseButton.LeftButton, NO_MODS)
    QApplication.sendEvent(target, enter)
    assert enter.isAccepted()
    drop = QDropEvent(QPointF(300, 300), Qt.DropAction.CopyAction, data, Qt.MouseButton.LeftButton, NO_MODS)
    QApplication.sendEvent(target, drop)
    assert window.editor.path == bunny and len(window.editor.doc.parts) == 17
    assert window.parts_dock.model.rowCount() == 17


def test_an_unexpected_error_is_reported_in_one_line_and_autosaves(qtbot, window, monkeypatch, capsys):
    from s25d.ui.app import error_hook

    draw_square(qtbot, window, SQUARE)
    shown: list[str] = []
    monkeypatch.setattr(QMessageBox, "critical", staticmethod(lambda parent, title, text: shown.append(text)))
    hook = error_hook(window)
    try:
        raise ValueError("bad thing\nsecond line")
    except ValueError as error:
        hook(ValueError, error, error.__traceback__)
    assert len(shown) == 1 and "ValueError: bad thing." in shown[0] and "autosaved" in shown[0]
    assert window.files.recovery_file.exists()
    assert "Traceback" in capsys.readouterr().err


def test_the_recovery_folder_follows_s25d_data_dir(monkeypatch, tmp_path):
    from s25d.effects.library import materials_dir
    from s25d.ui.files import default_recovery_dir

    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path / "data"))
    assert default_recovery_dir() == tmp_path / "data" / "recovery"
    assert default_recovery_dir().parent == materials_dir().parent, "beside the material library"
    monkeypatch.delenv("S25D_DATA_DIR")
    assert default_recovery_dir().parent == materials_dir().parent and default_recovery_dir().parent.name == "s25d"


def test_file_import_svg_layers_makes_a_new_unsaved_model(qtbot, window, monkeypatch):
    layers = Path(__file__).resolve().parents[1] / "fixtures" / "inkscape" / "cat-layers.svg"
    menu = next(action.menu() for action in window.menuBar().actions() if action.text() == "&File")
    item = next(action for action in menu.actions() if action.text() == "Import SVG &layers as a new model…")
    monkeypatch.setattr(QFileDialog, "getOpenFileName", staticmethod(lambda *args, **kwargs: (str(layers), "")))
    offered: list[list[str]] = []

    def first_origin(parent, title, label, items, current, editable):
        offered.append(list(items))
        return items[current], True

    monkeypatch.setattr(QInputDialog, "getItem", staticmethod(first_origin))
    item.trigger()
    doc = window.editor.doc
    assert len(offered) == 1 and len(offered[0]) == len(ORIGINS)  # asked once
    assert [origin for origin, _ in LAYER_ORIGINS] == sorted(ORIGINS, key=lambda o: o != "drawing-centre")
    assert [(kv.name, kv.pitch, kv.yaw) for kv in doc.key_views] == [("front", 0, 0), ("side", 0, 90), ("top", 90, 0)]
    assert set(doc.part("head").views) == {"front", "side", "top"}
    assert window.editor.modified and window.editor.path is None
    assert window.status_label.text().startswith("Imported cat-layers.svg: 3 key views, 9 parts; unmatched in front")


def test_file_import_svg_layers_takes_the_chosen_origin_or_imports_nothing(qtbot, window, monkeypatch):
    layers = Path(__file__).resolve().parents[1] / "fixtures" / "inkscape" / "cat-layers.svg"
    monkeypatch.setattr(QFileDialog, "getOpenFileName", staticmethod(lambda *args, **kwargs: (str(layers), "")))
    before = window.editor.doc
    monkeypatch.setattr(QInputDialog, "getItem", staticmethod(lambda parent, title, label, items, current, editable:
                                                               (items[current], False)))
    assert not window.files.import_layers_dialog() and window.editor.doc is before  # cancelled: nothing imported
    label = next(text for origin, text in LAYER_ORIGINS if origin == "viewbox-centre")
    monkeypatch.setattr(QInputDialog, "getItem", staticmethod(lambda *args: (label, True)))
    assert window.files.import_layers_dialog()

    def drawn(doc):  # every part's outlines in every view, relative to the origin chosen
        return {(part.id, view_id): np.round(np.concatenate([np.asarray(path.points) for path in view.paths]), 6).tobytes()
                for part in doc.parts for view_id, view in part.views.items()}

    assert drawn(window.editor.doc) == drawn(import_svg_layers(layers, "viewbox-centre"))
    assert drawn(window.editor.doc) != drawn(import_svg_layers(layers, "drawing-centre"))


def test_file_import_svg_layers_reports_a_bad_file_and_keeps_the_model(qtbot, window, monkeypatch, tmp_path):
    flat = tmp_path / "flat.svg"
    flat.write_text('<svg xmlns="http://www.w3.org/2000/svg"><circle r="3"/></svg>', encoding="utf-8")
    warned: list[str] = []
    monkeypatch.setattr(QMessageBox, "warning", staticmethod(lambda parent, title, text, *a: warned.append(text)))
    before = window.editor.doc
    assert not window.files.import_layers(flat, ask=False)
    assert window.editor.doc is before and warned == [f"{flat}: no visible top-level layers (one layer per key view, "
                                                      "labelled front, side...)"]
