"""Acceptance of multi-view authoring (issue 15): the tutorial's model built by events only in
the real window equals the same outlines imported with ``import-svg``, and its whole history
undoes to the empty model and redoes to the end."""
from __future__ import annotations

import numpy as np
import pytest

from first_model import NAMES, build_first_model
from s25d.io.archive import load_document
from s25d.io.document_json import document_to_json
from s25d.model.document import Document
from s25d.ui.editor_state import new_document

pytestmark = pytest.mark.ui

ORIENTATIONS = [(pitch, yaw) for pitch in (-30.0, 0.0, 25.0, 50.0, 75.0) for yaw in (-60.0, 20.0, 65.0, 120.0)]
"""Twenty orientations between and beyond the key views (0, 0), (0, 90) and (90, 0)."""
SIZE = 160


def svg_of_view(doc: Document, view_id: str) -> str:
    """The drawings of one key view as an SVG a user could have drawn (y down, origin at the
    viewBox centre, one unit a model unit), each shape named by its part's name."""
    shapes = []
    for part in doc.parts:
        part_view = part.views.get(view_id)
        if part_view is None or not part_view.visible:
            continue
        d = []
        for path in part_view.paths:
            points = path.points * [1.0, -1.0]
            d.append("M {:.6f},{:.6f}".format(*points[0]))
            for k in range(path.segment_count):
                c = [points[(3 * k + i) % len(points)] for i in (1, 2, 3)]
                d.append("C " + " ".join("{:.6f},{:.6f}".format(*p) for p in c))
            d.append("Z" if path.closed else "")
        shapes.append(f'<path id="{part.id}" inkscape:label="{part.name}" fill="#c08060" d="{" ".join(d)}"/>')
    return ('<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
            'width="400" height="400" viewBox="-200 -200 400 400">' + "".join(shapes) + "</svg>")


def silhouettes(doc: Document, other: Document) -> list[float]:
    """Silhouette IoU of two models at each of ORIENTATIONS, both framed by ``doc``'s view."""
    from s25d.plugin_host.manager import load_effects
    from s25d.render.context import headless_context
    from s25d.render.cpu.camera import fit_camera
    from s25d.render.renderer import Renderer, render_view_image, view_of

    headless_context()
    renderer = Renderer(load_effects(disable="third-party"), samples=1)
    scores = []
    try:
        for pitch, yaw in ORIENTATIONS:
            view = view_of(doc, pitch, yaw)
            camera = fit_camera(view, SIZE, SIZE)
            a = render_view_image(doc, view, camera, samples=1, renderer=renderer)[..., 3] > 127
            b = render_view_image(other, view_of(other, pitch, yaw), camera, samples=1, renderer=renderer)[..., 3] > 127
            scores.append(float((a & b).sum() / max((a | b).sum(), 1)))
    finally:
        renderer.release()
    return scores


def test_a_model_built_in_the_window_equals_its_outlines_imported(qtbot, window, tmp_path):
    from s25d.cli.main import main as cli

    build_first_model(qtbot, window)
    editor = window.editor
    assert window.files.save_to(tmp_path / "first.s25d")
    saved = load_document(tmp_path / "first.s25d")
    assert [part.name for part in saved.parts] == list(NAMES)
    views = {part.name: set(part.views) for part in saved.parts}
    assert views == {name: {"front", "left", "top"} for name in NAMES}
    right_ear = saved.parts[2]
    assert not right_ear.views["left"].visible and all(v.visible for k, v in right_ear.views.items() if k != "left")
    nose_side = np.vstack([p.points for p in saved.parts[3].views["left"].paths])
    assert nose_side[:, 0].mean() == pytest.approx(52.0, abs=3.0)  # moved out to the front there

    files = {}
    for view in saved.key_views:
        files[view.id] = tmp_path / f"{view.id}.svg"
        files[view.id].write_text(svg_of_view(saved, view.id), encoding="utf-8")
    args = ["import-svg", str(tmp_path / "imported.s25d")]
    for view in saved.key_views:
        args += ["--view", f"{view.pitch:g},{view.yaw:g}={files[view.id]}"]
    assert cli(args) == 0
    imported = load_document(tmp_path / "imported.s25d")
    assert len(imported.parts) == len(NAMES)
    scores = silhouettes(saved, imported)
    print(f"silhouette IoU, editor vs import-svg, over {len(scores)} orientations: min {min(scores):.4f}, "
          f"mean {np.mean(scores):.4f}")
    assert min(scores) >= 0.98, {o: s for o, s in zip(ORIENTATIONS, np.round(scores, 4).tolist()) if s < 0.999}

    end = document_to_json(editor.doc)
    while editor.stack.canUndo():
        editor.stack.undo()
    empty = new_document()
    assert document_to_json(editor.doc) == document_to_json(empty)
    while editor.stack.canRedo():
        editor.stack.redo()
    assert document_to_json(editor.doc) == end


def test_at_a_key_view_without_a_drawing_every_part_shows_and_redraw_keeps_the_count(qtbot, window):
    build_first_model(qtbot, window)
    editor = window.editor
    window.key_views_dock.preset_menu.actions()[2].trigger()  # Back: nothing is drawn there
    assert editor.key_view_here().name == "Back"
    shown = {outline.part_id for outline in window.viewport.outlines()}
    # Every part shows as its guess but the far ear, which is hidden in Left, the view nearest Back
    # that holds it: a guess keeps the visibility of the views that hold it.
    assert shown == {part.id for part in editor.doc.parts} - {editor.doc.parts[2].id}
    assert all(outline.guess for outline in window.viewport.outlines())
    count = len(editor.doc.parts)
    from first_model import HEAD_FRONT, _click_polygon

    editor.select([editor.doc.parts[0].id])
    _click_polygon(qtbot, window, HEAD_FRONT, "redraw")
    assert len(editor.doc.parts) == count and "back" in editor.doc.parts[0].views

