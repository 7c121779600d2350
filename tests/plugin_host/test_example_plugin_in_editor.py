"""Plugins in the real editor: the installed example plugin's preset is in the material library
and shades the selected part (PLUGINS.md, step 6); a file whose effect is missing opens with a
warning and its material kept."""
from __future__ import annotations

import importlib
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from s25d.ui.app import configure_qt_gl

configure_qt_gl()  # before pytest-qt creates the QApplication (as tests/ui/conftest.py does)

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "samples" / "plugins" / "s25d-posterize"

pytestmark = pytest.mark.ui


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    source = tmp_path_factory.mktemp("posterize-ui") / "s25d-posterize"
    shutil.copytree(SAMPLE, source, ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q"]
    result = subprocess.run([*pip, "install", "--no-deps", "--no-build-isolation", str(source)],
                            capture_output=True, text=True, timeout=180)
    assert result.returncode == 0, result.stderr
    importlib.invalidate_caches()
    yield
    subprocess.run([*pip, "uninstall", "-y", "s25d-posterize"], capture_output=True, timeout=180)
    sys.modules.pop("s25d_posterize", None)


def test_the_plugin_preset_shades_a_part_in_the_editor(installed, qtbot, tmp_path, monkeypatch):
    from PyQt6.QtCore import QSettings

    from s25d.ui.main_window import MainWindow

    monkeypatch.setenv("S25D_DISABLE_PLUGINS", "")  # this test explicitly allows third-party plugins
    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path / "data"))
    window = MainWindow(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat), tmp_path / "recovery")
    qtbot.addWidget(window)
    window.resize(900, 700)
    window.show()
    qtbot.waitExposed(window)
    assert window.open_path(str(ROOT / "samples" / "bunny.s25d"))
    assert window.effects.get("s25d-posterize.posterize") is not None and window.effects.report == []
    window.show_material_library()
    library = window.material_window
    rows = [library.list.item(i) for i in range(library.list.count())]
    pop_art = next(item for item in rows if item.text() == "Pop art")
    assert pop_art.toolTip() == "s25d-posterize.posterize"
    window.editor.select(["body"])
    library.list.setCurrentItem(pop_art)
    assert library.assign_to_selection()
    body = window.editor.doc.part("body")
    assert window.editor.doc.materials[body.material].effect == "s25d-posterize.posterize"
    drawn = window.viewport.frames_drawn
    qtbot.waitUntil(lambda: window.viewport.frames_drawn > drawn, timeout=10000)
    assigned = body.material
    window.editor.stack.undo()  # back to the saved state, so closing asks nothing
    assert not window.editor.modified and window.editor.doc.part("body").material != assigned


def test_opening_a_file_with_a_missing_effect_warns_in_the_status_bar(qtbot, tmp_path, monkeypatch):
    from PyQt6.QtCore import QSettings

    from s25d.io.archive import load_document, save_document
    from s25d.model.document import Material
    from s25d.ui.main_window import MainWindow

    doc = load_document(ROOT / "samples" / "bunny.s25d")
    doc.materials["fur"] = Material("fur", "acme.hologram", "Hologram", {"flicker": 3}, "2.0.0", (0.9, 0.1, 0.1, 1.0))
    save_document(doc, tmp_path / "hologram.s25d")
    monkeypatch.setenv("S25D_DATA_DIR", str(tmp_path / "data"))
    window = MainWindow(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat), tmp_path / "recovery")
    qtbot.addWidget(window)
    window.show()
    qtbot.waitExposed(window)
    assert window.open_path(str(tmp_path / "hologram.s25d"))
    status = window.status_label.text()
    assert "warning: hologram.s25d: materials.fur: effect 'acme.hologram' is not installed" in status
    assert window.editor.doc.materials["fur"].params == {"flicker": 3}
