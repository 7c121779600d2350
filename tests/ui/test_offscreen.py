"""The window's headless renderer service: thumbnails and exports drawn with the window's own
effect registry (no plugin is loaded again), and the viewport's backdrop a render option."""
from __future__ import annotations

import io

import numpy as np
from PIL import Image
from PyQt6.QtCore import QPoint

from ui_gestures import draw_square

SQUARE = [QPoint(400, 300), QPoint(560, 300), QPoint(560, 460), QPoint(400, 460)]


def test_thumbnails_and_exports_share_the_windows_renderer_and_registry(qtbot, window, tmp_path, monkeypatch):
    import s25d.plugin_host.manager as manager

    def no_second_loading(*args, **kwargs):
        raise AssertionError("the plugins were loaded again")

    monkeypatch.setattr(manager, "load_effects", no_second_loading)
    draw_square(qtbot, window, SQUARE)
    assert window.offscreen.effects is window.effects
    png = window.files.thumbnail_png(window.editor.doc)
    renderer = window.offscreen.get()
    thumbnail = np.asarray(Image.open(io.BytesIO(png)))
    assert thumbnail.shape == (256, 256, 4) and thumbnail[..., 3].max() == 255, "the square is drawn"
    window.exports.export_png(tmp_path / "square.png", (64, 48))
    assert window.offscreen.get() is renderer, "one renderer for thumbnails and exports"
    exported = np.asarray(Image.open(tmp_path / "square.png"))
    assert exported.shape == (48, 64, 4) and exported[24, 32, 3] == 255


def test_the_viewport_backdrop_is_a_render_option_not_a_copy_of_the_document(qtbot, window, monkeypatch):
    from s25d.ui.viewport import BACKGROUND, over

    draw_square(qtbot, window, SQUARE)
    seen = []
    render = window.viewport.renderer.render

    def spy(doc, view, camera, **kwargs):
        seen.append((doc, kwargs.get("background")))
        return render(doc, view, camera, **kwargs)

    monkeypatch.setattr(window.viewport.renderer, "render", spy)
    window.viewport.grabFramebuffer()
    doc, background = seen[-1]
    assert doc is window.editor.doc, "the document itself is drawn"
    assert background == over(doc.background, BACKGROUND)
    assert window.editor.doc.background[3] == 0.0, "the document's own background is untouched"
