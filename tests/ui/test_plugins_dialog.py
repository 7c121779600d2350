"""Help ▸ Plugins and the status-bar warning: a plugin that failed to load, an effect that fails to compile."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import QPoint, Qt

from s25d.commands.operations import Compound, PutEntry, SetValue
from s25d.effects.spec import EffectSpec, Param
from s25d.model.document import Material
from s25d.plugin_host import hookimpl
from s25d.plugin_host.manager import load_effects
from ui_gestures import draw_square

pytestmark = pytest.mark.ui


class Raising:
    @hookimpl
    def s25d_register_effects(self):
        raise RuntimeError("no licence file")


class BadGLSL:
    @hookimpl
    def s25d_register_effects(self):
        return [EffectSpec(id="acme.typo", name="Typo", version="1.0.0", glsl_labels={"sphere": "typo.glsl"},
                           parameters=[Param("gain", "float", 1.0, min=0.0, max=1.0)],
                           sphere_glsl="vec4 effect_sphere(vec3 n, vec3 v) {\n    return vec4(n * p_gian, 1.0);\n}\n")]


@pytest.fixture
def broken_window(make_window, monkeypatch):
    plugins = [("acme-raising", Raising()), ("acme", BadGLSL())]
    monkeypatch.setattr("s25d.ui.main_window.load_effects", lambda: load_effects(disable="third-party", plugins=plugins))
    return make_window()


def rows(dialog, top: str) -> dict[str, list[str]]:
    parent = next(dialog.tree.topLevelItem(i) for i in range(dialog.tree.topLevelItemCount())
                  if dialog.tree.topLevelItem(i).text(0) == top)
    return {parent.child(i).text(1 if top == "Effects" else 0): [parent.child(i).text(c) for c in range(5)]
            for i in range(parent.childCount())}


def test_a_plugin_that_failed_and_an_effect_that_does_not_compile_are_shown(qtbot, broken_window):
    window = broken_window
    assert window.plugin_warning.isVisible() and "1 plugin problem" in window.plugin_warning.text()
    draw_square(qtbot, window, [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)])
    part_id = window.editor.doc.parts[0].id
    window.editor.push(Compound([PutEntry(("materials",), "typo", Material("typo", "acme.typo")),
                                 SetValue(("parts", part_id, "material"), "typo")]))
    qtbot.waitUntil(lambda: "2 plugin problems" in window.plugin_warning.text(), timeout=5000)
    assert "acme.typo" in window.status_label.text() and "typo.glsl:2" in window.status_label.text()
    window.plugins_action.trigger()
    dialog = window.plugins_dialog
    effects, plugins = rows(dialog, "Effects"), rows(dialog, "Plugins")
    assert effects["acme.typo"][4].startswith("disabled: ") and "p_gian" in effects["acme.typo"][4]
    assert effects["s25d.phong"][4] == "ok"
    assert "no licence file" in plugins["acme-raising"][4]
    assert plugins["acme"][4] == "ok"  # the plugin loaded; its effect is what failed
    assert "2 problems" in dialog.summary.text()
    dialog.close()


def test_compile_all_checks_every_effect(qtbot, broken_window):
    window = broken_window
    window.plugins_action.trigger()
    dialog = window.plugins_dialog
    assert rows(dialog, "Effects")["acme.typo"][4] == "ok"  # not drawn yet, so not compiled
    qtbot.mouseClick(dialog.compile_button, Qt.MouseButton.LeftButton)
    assert rows(dialog, "Effects")["acme.typo"][4].startswith("disabled: ")
    assert all(row[4] == "ok" for effect_id, row in rows(dialog, "Effects").items() if effect_id != "acme.typo")
    dialog.close()
    assert "2 plugin problems" in window.plugin_warning.text()
