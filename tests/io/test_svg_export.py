"""SVG export and round trips: ids, order, conventions, styles; the CLI end to end."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
import svgelements as se

from s25d.cli.main import main
from s25d.io.archive import load_document
from s25d.io.svg_export import export_svg
from s25d.io.svg_import import import_svg_views
from s25d.model.geometry import flatten_path
from svg_raster import coverage, coverage_iou

DRAWING = """<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 80">
  <rect id="back" x="10" y="10" width="80" height="60" fill="#336699"/>
  <path id="donut" fill="#ffcc00" fill-rule="evenodd" d="M30,40 a15,15 0 1,0 30,0 a15,15 0 1,0 -30,0 Z M38,40 a7,7 0 1,0 14,0 a7,7 0 1,0 -14,0 Z"/>
  <circle id="eye" cx="75" cy="25" r="6" fill="#ffffff" fill-opacity="0.6" stroke="#000000" stroke-width="2"/>
  <path id="smile" d="M20,60 Q50,75 80,60" fill="none" stroke="#aa0000" stroke-width="3" stroke-linecap="round"/>
</svg>
"""


@pytest.fixture
def drawing(tmp_path) -> Path:
    path = tmp_path / "front.svg"
    path.write_text(DRAWING, encoding="utf-8")
    return path


def test_round_trip_keeps_ids_order_styles_and_look(drawing):
    doc = import_svg_views({(0.0, 0.0): drawing})
    text = export_svg(doc, 0.0, 0.0)
    svg = se.SVG.parse(io.StringIO(text))
    paths = [e for e in svg.elements() if isinstance(e, se.Path)]
    assert [p.id for p in paths] == ["back", "donut", "eye", "smile"]
    assert 'viewBox="-50 -40 100 80"' in text
    assert 'fill-rule="evenodd"' in text and 'stroke-linecap="round"' in text and 'fill-opacity="0.6"' in text
    assert coverage_iou(coverage(svg_path=str(drawing)), coverage(text)) >= 0.99


def test_reimporting_an_export_gives_the_same_model(drawing, tmp_path):
    doc = import_svg_views({(0.0, 0.0): drawing})
    exported = tmp_path / "again.svg"
    exported.write_text(export_svg(doc, 0.0, 0.0), encoding="utf-8")
    again = import_svg_views({(0.0, 0.0): exported})
    assert [p.id for p in again.parts] == [p.id for p in doc.parts]
    assert [p.kind for p in again.parts] == [p.kind for p in doc.parts]
    for a, b in zip(doc.parts, again.parts):
        box_a = np.vstack([flatten_path(p) for p in a.views["front"].paths])
        box_b = np.vstack([flatten_path(p) for p in b.views["again"].paths])
        np.testing.assert_allclose(box_a.min(0), box_b.min(0), atol=0.05)
        np.testing.assert_allclose(box_a.max(0), box_b.max(0), atol=0.05)
    text_a = export_svg(doc, 0.0, 0.0)
    assert coverage_iou(coverage(text_a), coverage(export_svg(again, 0.0, 0.0))) >= 0.995


def test_export_at_a_turned_view_moves_parts_to_their_rotated_anchors(drawing, tmp_path):
    doc = import_svg_views({(0.0, 0.0): drawing})
    front = _centres(export_svg(doc, 0.0, 0.0), tmp_path)
    turned = _centres(export_svg(doc, 0.0, 60.0), tmp_path)
    for part_id in front:  # anchors at z = 0: x shrinks by cos 60 about the origin, y stays
        (fx, fy), (tx, ty) = front[part_id], turned[part_id]
        assert tx == pytest.approx(fx * 0.5, abs=0.3) and ty == pytest.approx(fy, abs=0.3)


def _centres(text: str, folder: Path) -> dict[str, np.ndarray]:
    """Bounding-box centres (model coordinates) of each exported part, read back by the importer."""
    path = folder / "read_back.svg"
    path.write_text(text, encoding="utf-8")
    doc = import_svg_views({(0.0, 0.0): path})
    result = {}
    for part in doc.parts:
        points = np.vstack([flatten_path(p) for p in part.views["read_back"].paths])
        result[part.id] = (points.min(0) + points.max(0)) / 2
    return result


def test_cli_import_and_export_end_to_end(drawing, tmp_path, capsys):
    side = tmp_path / "side.svg"
    side.write_text(DRAWING.replace('cx="75"', 'cx="60"'), encoding="utf-8")
    model = tmp_path / "m.s25d"
    assert main(["import-svg", str(model), "--view", f"0,0={drawing}", "--view=0,90=" + str(side)]) == 0
    assert "2 key views, 4 parts" in capsys.readouterr().out
    doc = load_document(model)
    assert [kv.id for kv in doc.key_views] == ["front", "side"]
    out = tmp_path / "out.svg"
    assert main(["export-svg", str(model), "--pitch", "-20", "--yaw", "45", "-o", str(out)]) == 0
    assert set(_centres(out.read_text(), tmp_path)) == {"back", "donut", "eye", "smile"}


@pytest.mark.parametrize("argv, message", [
    (["import-svg", "OUT.s25d", "--view", "0,0"], "expected PITCH,YAW=FILE.svg"),
    (["import-svg", "OUT.s25d", "--view", "a,0=x.svg"], "must be numbers"),
    (["import-svg", "OUT.s25d", "--view=100,0=x.svg"], "pitch must lie in"),
    (["import-svg", "OUT.s25d", "--view", "0,0=x.svg", "--view", "0,0=y.svg"], "given twice"),
    (["import-svg", "OUT.s25d", "--view", "0,0=missing.svg"], "missing.svg: no such file"),
    (["export-svg", "missing.s25d", "-o", "x.svg"], "missing.s25d"),
    (["export-svg", "m.s25d", "--pitch", "95", "-o", "x.svg"], "--pitch"),
])
def test_cli_errors_are_one_line(argv, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    try:
        code = main(argv)
    except SystemExit as exit_info:  # argparse refused the option itself: "s25d export-svg: argument ..."
        code = exit_info.code
    assert code == 1
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and err.startswith(("s25d: ", f"s25d {argv[0]}: "))


def test_cli_notes_what_it_did_not_import(tmp_path, capsys):
    svg = tmp_path / "labelled.svg"
    svg.write_text(DRAWING.replace("</svg>", '<text x="1" y="1">label</text></svg>'), encoding="utf-8")
    assert main(["import-svg", str(tmp_path / "m.s25d"), "--view", f"0,0={svg}"]) == 0
    assert "note: labelled.svg: not imported: 1 text" in capsys.readouterr().out


def _commands(d: str) -> set[str]:
    return {c for c in d if c.isalpha()}


def test_export_writes_cubic_beziers_as_drawn_at_a_key_view(drawing):
    doc = import_svg_views({(0.0, 0.0): drawing})
    svg = se.SVG.parse(io.StringIO(export_svg(doc, 0.0, 0.0)), reify=False)
    paths = {e.id: e for e in svg.elements() if isinstance(e, se.Path)}
    for part in doc.parts:
        written = [seg for seg in paths[part.id] if isinstance(seg, se.CubicBezier)]
        assert len(written) == sum(path.segment_count for path in part.views["front"].paths)
        assert not any(isinstance(seg, se.Line) for seg in paths[part.id])


def test_export_between_views_fits_few_curves_close_to_the_blend(drawing, tmp_path):
    from s25d.model.interpolate import interpolate_view

    side = tmp_path / "side.svg"
    side.write_text(DRAWING.replace('cx="75"', 'cx="60"').replace('width="80"', 'width="50"'), encoding="utf-8")
    doc = import_svg_views({(0.0, 0.0): drawing, (0.0, 90.0): side})
    text = export_svg(doc, 10.0, 35.0)
    svg = se.SVG.parse(io.StringIO(text), reify=False)
    blended = {shape.part_id: shape for shape in interpolate_view(doc, 10.0, 35.0).shapes}
    for element in (e for e in svg.elements() if isinstance(e, se.Path)):
        assert _commands(element.d()) <= {"M", "C", "Z"}
        shape = blended[element.id]
        for sub, polyline, closed in zip(element.as_subpaths(), shape.paths, shape.closed):
            curves = [seg for seg in sub if isinstance(seg, se.CubicBezier)]
            assert 0 < len(curves) <= len(polyline) // 4  # far fewer curves than the blend's points
            sampled = np.array([(p.x, -p.y) for seg in curves for p in (seg.point(t) for t in np.linspace(0, 1, 9))])
            assert _distance_to_polyline(sampled, polyline, closed).max() < 0.1  # 5e-4 of the view, and then some


def _distance_to_polyline(points: np.ndarray, polyline: np.ndarray, closed: bool) -> np.ndarray:
    """Each point's distance to the nearest segment of a polyline."""
    a = polyline
    b = np.roll(polyline, -1, axis=0) if closed else polyline[1:]
    a = a if closed else a[:-1]
    ab = b - a
    t = np.clip(np.einsum("psd,sd->ps", points[:, None, :] - a[None], ab) / np.maximum((ab**2).sum(1), 1e-12), 0, 1)
    nearest = a[None] + t[..., None] * ab[None]
    return np.hypot(*(points[:, None, :] - nearest).transpose(2, 0, 1)).min(axis=1)


@pytest.mark.parametrize("page, expected", [
    ('width="210mm" height="297mm" viewBox="0 0 210 297"', ('width="210mm"', 'height="297mm"')),
    ('width="210mm" height="297mm" viewBox="0 0 793.7 1122.5"', ('width="210mm"', 'height="297mm"')),
    ('width="4in" height="2in" viewBox="0 0 400 200"', ('width="4in"', 'height="2in"')),
    ('viewBox="0 0 100 50"', ('width="100"', 'height="50"')),
])
def test_export_size_is_in_the_source_page_unit(tmp_path, page, expected):
    path = tmp_path / "page.svg"
    path.write_text(f'<svg xmlns="http://www.w3.org/2000/svg" {page}><circle id="c" cx="50" cy="25" r="10"/></svg>',
                    encoding="utf-8")
    text = export_svg(import_svg_views({(0.0, 0.0): path}), 0.0, 0.0)
    header = text.splitlines()[1]
    assert expected[0] in header and expected[1] in header
