"""The docks (parts, key views, lights, properties) and the import/export commands."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtGui import QImage
from PyQt6.QtWidgets import QProgressDialog

from s25d.errors import S25DError
from s25d.ui import long_work
from s25d.ui.exports import parse_size
from ui_gestures import LEFT, drag, draw_square

pytestmark = pytest.mark.ui

ROOT = Path(__file__).resolve().parents[2]
SQUARE = [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)]


def test_parts_dock_renames_hides_locks_and_reorders_undoably(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    draw_square(qtbot, window, [QPoint(p.x() + 250, p.y()) for p in SQUARE])
    model = window.parts_dock.model
    first, second = (p.id for p in window.editor.doc.parts)
    assert model.index(0, 0).data() == "Shape 2"  # front-most first
    assert model.setData(model.index(0, 0), "Tail", Qt.ItemDataRole.EditRole)
    assert window.editor.doc.part(second).name == "Tail"
    assert model.setData(model.index(0, 1), Qt.CheckState.Unchecked.value, Qt.ItemDataRole.CheckStateRole)
    assert window.editor.doc.part(second).hidden
    assert model.setData(model.index(1, 2), Qt.CheckState.Checked.value, Qt.ItemDataRole.CheckStateRole)
    assert window.editor.doc.part(first).locked
    window.editor.select([first])
    qtbot.mouseClick(window.parts_dock.raise_button, LEFT)
    assert [p.id for p in window.editor.doc.parts] == [second, first]
    for _ in range(4):
        window.undo_action.trigger()
    assert [p.id for p in window.editor.doc.parts] == [first, second]
    assert not window.editor.doc.part(first).locked and not window.editor.doc.part(second).hidden
    assert window.editor.doc.part(second).name == "Shape 2"
    assert model.rowCount(model.index(0, 0)) == 1  # each part lists the key views it is drawn in


def test_key_views_dock_adds_here_jumps_and_deletes(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    dock = window.key_views_dock
    window.editor.set_orientation(0.0, 45.0)
    qtbot.mouseClick(dock.add_button, LEFT)
    here = window.editor.key_view_here()
    assert here is not None and here.id in window.editor.doc.parts[0].views
    dock.jump_to(0)
    assert (window.editor.pitch, window.editor.yaw) == (0.0, 0.0)
    dock.list.setCurrentIndex(dock.model.index(len(window.editor.doc.key_views) - 1))
    qtbot.mouseClick(dock.delete_button, LEFT)
    assert here.id not in [v.id for v in window.editor.doc.key_views]
    assert here.id not in window.editor.doc.parts[0].views
    window.undo_action.trigger()
    assert here.id in window.editor.doc.parts[0].views


def test_dragging_on_the_light_sphere_sets_the_direction_in_one_step(qtbot, window):
    sphere = window.lights_dock.sphere
    before = window.editor.doc.lights[0].direction
    center = QPoint(sphere.width() // 2, sphere.height() // 2)
    drag(qtbot, sphere, center, center + QPoint(-40, -20), steps=8)
    x, y, z = window.editor.doc.lights[0].direction
    assert x < -0.5 and y > 0.2 and z > 0 and abs(x * x + y * y + z * z - 1) < 1e-9
    assert window.editor.stack.count() == 1
    window.undo_action.trigger()
    assert window.editor.doc.lights[0].direction == before


def test_properties_fill_colour_applies_to_every_key_view(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    window.properties_dock._set_fill((0.1, 0.2, 0.3, 1.0))
    part = window.editor.doc.parts[0]
    assert all(view.fill == (0.1, 0.2, 0.3, 1.0) for view in part.views.values())
    assert window.properties_dock.fill_button.rgba == (0.1, 0.2, 0.3, 1.0)


def test_export_png_any_size_and_svg_then_import_it_as_a_key_view(qtbot, window, tmp_path):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    png = tmp_path / "bunny.png"
    window.exports.export_png(png, (160, 120))
    image = Image.open(png)
    assert image.size == (160, 120) and image.getextrema()[3][1] == 255  # something opaque was drawn
    from s25d.io.svg_export import export_svg

    svg = tmp_path / "front.svg"
    svg.write_text(export_svg(window.editor.doc, 0.0, 0.0), encoding="utf-8")
    window.editor.set_orientation(0.0, 30.0)
    views_before = len(window.editor.doc.key_views)
    assert window.exports.import_svg(svg)
    here = window.editor.key_view_here()
    assert here is not None and len(window.editor.doc.key_views) == views_before + 1
    assert len(window.editor.doc.parts) == 17  # shapes with part ids became those parts' drawings
    assert window.editor.stack.count() == 1


def test_turntable_shows_progress_and_can_be_cancelled(qtbot, window, tmp_path, monkeypatch):
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    shown: list[int] = []

    class CancelAtThirdFrame(QProgressDialog):
        def setValue(self, value: int) -> None:
            super().setValue(value)
            shown.append(value)
            if value >= 3:
                self.cancel()

    monkeypatch.setattr(long_work, "QProgressDialog", CancelAtThirdFrame)
    with pytest.raises(long_work.Cancelled):
        window.exports.export_turntable(tmp_path / "turn.gif", (48, 48), frames=12)
    assert 3 in shown and max(shown) < 12
    shown.clear()
    monkeypatch.setattr(long_work, "QProgressDialog", QProgressDialog)
    window.exports.export_turntable(tmp_path / "turn.gif", (48, 48), frames=4)
    assert Image.open(tmp_path / "turn.gif").n_frames == 4


def test_image_sizes_are_checked():
    assert parse_size("1024x768") == (1024, 768)
    assert parse_size(" 64 × 32 ") == (64, 32)
    with pytest.raises(S25DError, match="WIDTHxHEIGHT"):
        parse_size("big")
    with pytest.raises(S25DError, match="1 to 16384"):
        parse_size("0x10")


def test_export_normal_map_encodes_the_normal_field(qtbot, window, tmp_path):
    draw_square(qtbot, window, SQUARE)
    target = tmp_path / "normals.png"
    window.exports.export_png(target, (64, 64), mode="normals")
    pixels = np.asarray(Image.open(target).convert("RGBA")).astype(int)
    r, g, b, a = pixels[32, 32]
    assert a == 255 and b > 200 and abs(r - 128) < 40 and abs(g - 128) < 40  # the middle faces the viewer
    left = pixels[32, np.flatnonzero(pixels[32, :, 3] == 255)[0]]
    assert left[0] < 100  # the left rim leans left (x negative)


def test_properties_depth_in_this_key_view_or_auto(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    dock = window.properties_dock
    assert dock.depth_field.text() == "auto" and dock.depth_field.isEnabled()
    dock.depth_field.setValue(12.5)
    dock.depth_field.editingFinished.emit()
    assert window.editor.doc.parts[0].views["front"].depth == 12.5
    dock.depth_field.setValue(dock.depth_field.minimum())
    dock.depth_field.editingFinished.emit()
    assert window.editor.doc.parts[0].views["front"].depth is None
    window.editor.set_orientation(10.0, 10.0)
    assert not dock.depth_field.isEnabled()  # depth is set per key view


def test_dragging_a_part_in_the_tree_reorders_it(qtbot, window):
    for dx in (0, 120, 240):
        draw_square(qtbot, window, [QPoint(p.x() + dx - 150, p.y()) for p in SQUARE])
    a, b, c = (p.id for p in window.editor.doc.parts)  # tree shows c, b, a
    model = window.parts_dock.model
    data = model.mimeData([model.index(2, 0)])  # drag a (the back one) ...
    model.dropMimeData(data, Qt.DropAction.MoveAction, 0, 0, model.index(-1, -1))  # ... to the top
    assert [p.id for p in window.editor.doc.parts] == [b, c, a]
    data = model.mimeData([model.index(0, 0)])  # drag a (now in front) onto b's row: just above b
    model.dropMimeData(data, Qt.DropAction.MoveAction, -1, -1, model.index(2, 0))
    assert [model.index(r, 0).data() for r in range(3)] == ["Shape 3", "Shape 1", "Shape 2"]
    assert [p.id for p in window.editor.doc.parts] == [b, a, c]
    window.undo_action.trigger()
    assert [p.id for p in window.editor.doc.parts] == [b, c, a]


def test_properties_normal_field_is_one_undo_step_per_choice(qtbot, window):
    draw_square(qtbot, window, SQUARE)
    draw_square(qtbot, window, [QPoint(p.x() + 250, p.y()) for p in SQUARE])
    window.editor.select([p.id for p in window.editor.doc.parts])
    combo = window.properties_dock.field_combo
    assert combo.currentText() == "paper" and combo.isEnabled()
    steps = window.editor.stack.count()
    combo.setFocus()
    qtbot.keyClick(combo, Qt.Key.Key_Down)
    assert [p.normal_field for p in window.editor.doc.parts] == ["shape-aware", "shape-aware"]
    assert window.editor.stack.count() == steps + 1
    window.undo_action.trigger()
    assert [p.normal_field for p in window.editor.doc.parts] == ["paper", "paper"]
    assert combo.currentText() == "paper"
    window.redo_action.trigger()
    assert combo.currentText() == "shape-aware"


def test_the_lights_dock_toggles_shadows_in_one_undo_step(qtbot, window):
    dock = window.lights_dock
    assert not window.editor.doc.lights[0].cast_shadows and not dock.softness.isEnabled()
    qtbot.mouseClick(dock.shadows, LEFT)
    assert window.editor.doc.lights[0].cast_shadows and dock.softness.isEnabled()
    assert window.editor.stack.count() == 1
    dock.softness.setValue(0.8)
    dock.softness.editingFinished.emit()
    assert window.editor.doc.lights[0].shadow_softness == 0.8
    window.undo_action.trigger()
    assert window.editor.doc.lights[0].shadow_softness == 0.3 and window.editor.doc.lights[0].cast_shadows
    window.undo_action.trigger()
    assert not window.editor.doc.lights[0].cast_shadows and not dock.shadows.isChecked()


def test_the_viewport_shows_the_shadows_the_lights_dock_turns_on(qtbot, window):
    """As a user sees it: the bunny in the editor, its key light toggled to cast shadows."""
    assert window.files.open(ROOT / "samples" / "bunny.s25d")
    window.editor.set_orientation(0.0, 30.0)

    def shown() -> np.ndarray:
        image = window.viewport.grabFramebuffer().convertToFormat(QImage.Format.Format_RGB32)
        width, height = image.width(), image.height()
        data = np.frombuffer(image.constBits().asstring(image.sizeInBytes()), np.uint8)
        return data.reshape(height, image.bytesPerLine() // 4, 4)[:, :width, :3].astype(np.int16)

    before = shown()
    qtbot.mouseClick(window.lights_dock.shadows, LEFT)
    assert window.editor.doc.lights[0].cast_shadows
    after = shown()
    darker = (before - after).max(axis=-1)
    assert (darker > 20).sum() > 200, "some of the bunny is in shadow in the viewport"
    assert (after - before).max(axis=-1).mean() < 1.0, "shadows take light away (the odd edge pixel aside)"
    window.undo_action.trigger()
    assert np.array_equal(shown(), before), "undo takes the shadows away again"
