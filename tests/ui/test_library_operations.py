"""The library window's operations (rename, duplicate, delete, import, export), presets edited as copies, the grid."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QFileDialog, QInputDialog, QMessageBox
from test_material_library import library_item

pytestmark = pytest.mark.ui

LEFT = Qt.MouseButton.LeftButton


@pytest.fixture
def library(window):
    window.library_action.trigger()
    return window.material_window


def answer_text(monkeypatch, text: str) -> None:
    monkeypatch.setattr(QInputDialog, "getText", staticmethod(lambda *a, **k: (text, True)))


def test_editing_a_preset_edits_a_labelled_copy(qtbot, library):
    item = library_item(library, "lib", "Red plastic")
    library.list.setCurrentItem(item)
    preset_id = item.data(Qt.ItemDataRole.UserRole)[1]
    before = dict(library.library.get(preset_id).params)
    assert "read-only" in library.title.text()
    assert not library.rename_button.isEnabled() and not library.delete_button.isEnabled()
    library.set_param("shininess", 3.0)
    assert "editing a copy" in library.title.text() and "edited copy" in item.text()
    assert library.library.get(preset_id).params == before  # the preset itself never changes
    qtbot.mouseClick(library.duplicate_button, LEFT)  # keeps the edited values
    copy = library_item(library, "lib", "Red plastic copy")
    assert library.list.currentItem() is copy
    assert library.panel.rows["shininess"].field.value() == pytest.approx(3.0)
    assert library.rename_button.isEnabled() and library.delete_button.isEnabled()


def test_rename_save_export_import_and_delete_a_user_material(qtbot, library, monkeypatch, tmp_path):
    library.list.setCurrentItem(library_item(library, "lib", "Matte white"))
    qtbot.mouseClick(library.duplicate_button, LEFT)
    answer_text(monkeypatch, "Chalk")
    qtbot.mouseClick(library.rename_button, LEFT)
    chalk = library_item(library, "lib", "Chalk")
    entry_id = chalk.data(Qt.ItemDataRole.UserRole)[1]
    assert library.library.get(entry_id).name == "Chalk"
    assert not library.update_button.isEnabled()
    library.set_param("shininess", 40.0)
    assert library.update_button.isEnabled() and "unsaved" in library.title.text()
    qtbot.mouseClick(library.update_button, LEFT)
    assert library.library.get(entry_id).params["shininess"] == pytest.approx(40.0)
    assert '"shininess": 40.0' in library.library.get(entry_id).path.read_text(encoding="utf-8")

    shared = tmp_path / "chalk.json"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", staticmethod(lambda *a, **k: (str(shared), "")))
    qtbot.mouseClick(library.export_button, LEFT)
    assert "Chalk" in shared.read_text(encoding="utf-8")

    asked: list[str] = []

    def refuse(parent, title, text, *args):
        asked.append(text)
        return QMessageBox.StandardButton.Cancel

    monkeypatch.setattr(QMessageBox, "question", staticmethod(refuse))
    qtbot.mouseClick(library.delete_button, LEFT)
    assert asked and "Chalk" in asked[0] and library.library.get(entry_id)  # still there
    monkeypatch.setattr(QMessageBox, "question", staticmethod(lambda *a: QMessageBox.StandardButton.Yes))
    qtbot.mouseClick(library.delete_button, LEFT)
    assert entry_id not in {e.id for e in library.library.entries()}
    with pytest.raises(AssertionError):
        library_item(library, "lib", "Chalk")

    monkeypatch.setattr(QFileDialog, "getOpenFileName", staticmethod(lambda *a, **k: (str(shared), "")))
    qtbot.mouseClick(library.import_button, LEFT)
    imported = library_item(library, "lib", "Chalk")
    assert library.list.currentItem() is imported
    assert library.panel.rows["shininess"].field.value() == pytest.approx(40.0)


def test_grid_cells_line_up_and_fur_is_a_furry_sphere(qtbot, library):
    qtbot.waitUntil(lambda: not library._thumb_timer.isActive(), timeout=30000)
    rects = [library.list.visualItemRect(library.list.item(row)) for row in range(library.list.count())]
    assert len({r.width() for r in rects}) == 1 and len({r.height() for r in rects}) == 1
    columns = sorted({r.x() for r in rects})
    assert len(columns) <= library.list.width() // rects[0].width()  # every row uses the same columns
    furs = [library.list.item(r) for r in range(library.list.count()) if library.list.item(r).toolTip() == "s25d.fur"]
    assert len(furs) >= 3
    for item in furs:
        image = item.icon().pixmap(72, 72).toImage()
        assert image.pixelColor(36, 36).alpha() == 255, item.text()
        corners = [image.pixelColor(x, y).alpha() for x in (2, 69) for y in (2, 69)]
        assert max(corners) == 0, item.text()  # round, not a square patch
