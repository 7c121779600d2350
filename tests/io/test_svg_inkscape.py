"""SVG import on files real Inkscape 1.2 wrote (tests/fixtures/inkscape, made by
tools/make_inkscape_fixtures.py): its generated ids, labels, groups, layers, transforms and
A4 pages. These tests only read the committed files; tests/io/test_inkscape_program.py runs
Inkscape itself (``make test-inkscape``)."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from s25d.cli.main import main
from s25d.errors import S25DFormatError
from s25d.io.archive import load_document
from s25d.io.svg_export import export_svg, view_to_svg
from s25d.io.svg_import import import_svg_layers, import_svg_views
from s25d.io.svg_names import is_generated_id
from s25d.io.svg_report import anchor_warnings, matching_lines
from s25d.model.interpolate import interpolate_view
from svg_raster import coverage, coverage_iou

FIXTURES = Path(__file__).resolve().parent.parent / "fixtures" / "inkscape"
VIEWS = {(0.0, 0.0): FIXTURES / "front.svg", (0.0, 90.0): FIXTURES / "side.svg", (90.0, 0.0): FIXTURES / "top.svg"}
NAMED = ["head", "ear-left", "ear-right", "eye-left", "eye-left-2", "eye-right", "eye-right-2", "nose"]


def _labels_by_id(path: Path) -> dict[str, str]:
    text = path.read_text(encoding="utf-8")
    return dict(re.findall(r'id="([^"]+)"\s+inkscape:label="([^"]+)"', text))


def test_the_fixtures_were_written_by_inkscape_and_reuse_its_ids_for_other_shapes():
    for path in VIEWS.values():
        assert 'xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"' in path.read_text(encoding="utf-8")
        assert 'width="210mm"' in path.read_text(encoding="utf-8")  # Inkscape's A4 page
    front, side, top = (_labels_by_id(path) for path in VIEWS.values())
    # The counters restart in every file: one generated id names different shapes.
    assert side["ellipse4"] == "head" and top["ellipse4"] == "ear-left"
    assert front["ellipse2"] == "head" and "ellipse2" not in side


def test_generated_ids_are_told_from_names():
    for generated in ("path12", "ellipse18", "rect-4", "g12", "path12-3-5", "layer1", "Layer_1", "XMLID_7_", "circle8"):
        assert is_generated_id(generated)
    for name in ("head", "ear-left", "eye_2", "nose", "pathway", "g-string"):
        assert not is_generated_id(name)


def test_shapes_match_by_label_not_by_inkscape_ids():
    doc = import_svg_views(VIEWS, "drawing-centre")
    parts = {part.id: part for part in doc.parts}
    assert [part.id for part in doc.parts if part.id in NAMED] == NAMED
    assert set(parts["head"].views) == {"front", "side", "top"}
    assert set(parts["nose"].views) == {"front", "side", "top"}
    assert set(parts["ear-right"].views) == {"front", "top"}  # not drawn in the left side view
    assert [part.views[v].extras["svg"]["id"] for part in [parts["head"]] for v in ("front", "side", "top")] == \
        ["ellipse2", "ellipse4", "ellipse2"]
    unnamed = [part for part in doc.parts if part.id not in NAMED]
    assert [(part.id, set(part.views)) for part in unnamed] == [("path18", {"front"})]  # the unlabelled whisker


def test_a_named_group_of_unnamed_pieces_is_one_part_per_paint():
    doc = import_svg_views(VIEWS, "drawing-centre")
    sclera, pupil = doc.part("eye-left"), doc.part("eye-left-2")
    assert sclera.views["front"].fill[:3] == pytest.approx((1.0, 1.0, 1.0))
    assert pupil.views["front"].fill[:3] == pytest.approx((0x20 / 255,) * 3)
    assert sclera.name == "eye-left" and len(sclera.views["side"].paths) == 1


def test_the_report_names_parts_views_and_unmatched_shapes():
    lines = matching_lines(import_svg_views(VIEWS, "drawing-centre"))
    assert "head: front, side, top" in lines and "ear-right: front, top" in lines
    assert any(line.startswith("unmatched in front: 'path18'") for line in lines)


def test_drawings_off_the_page_centre_warn_unless_the_drawing_centre_is_the_origin():
    warnings = anchor_warnings(import_svg_views(VIEWS))  # the default, viewbox-centre
    assert any("part 'head'" in line and "front" in line and "side" in line and "top" in line for line in warnings)
    assert anchor_warnings(import_svg_views(VIEWS, "drawing-centre")) == []
    assert anchor_warnings(import_svg_views(VIEWS, "page-centre")) != []  # one page, the same off-centre drawings


@pytest.mark.parametrize("view", list(VIEWS), ids=["front", "side", "top"])
def test_key_views_export_as_inkscape_drew_them_though_the_anchors_disagree(view):
    doc = import_svg_views(VIEWS)  # viewbox-centre: the page frames the drawing as in the file
    exported = export_svg(doc, *view)
    assert 'width="210mm" height="297mm"' in exported
    drawn = coverage(svg_path=str(VIEWS[view]))
    assert coverage_iou(drawn, coverage(exported)) >= 0.99
    # The interpolation itself (splines fitted to its outlines, not the drawn paths export writes here).
    assert coverage_iou(drawn, coverage(view_to_svg(doc, interpolate_view(doc, *view)))) >= 0.99


def test_layers_of_one_file_are_the_key_views():
    doc = import_svg_layers(FIXTURES / "cat-layers.svg")
    assert [(kv.name, kv.pitch, kv.yaw) for kv in doc.key_views] == [("front", 0, 0), ("side", 0, 90), ("top", 90, 0)]
    assert "sketch" not in [kv.name for kv in doc.key_views]  # the hidden layer is skipped
    assert [part.id for part in doc.parts if part.id in NAMED] == NAMED
    assert set(doc.part("head").views) == {"front", "side", "top"}
    assert anchor_warnings(doc) == []  # side by side on one page: each view about its drawing's centre


def test_a_layer_label_that_names_no_orientation_is_an_error_naming_it(tmp_path):
    text = (FIXTURES / "cat-layers.svg").read_text(encoding="utf-8")
    broken = tmp_path / "cat.svg"
    broken.write_text(text.replace('inkscape:label="top"', 'inkscape:label="overhead sketch"'), encoding="utf-8")
    with pytest.raises(S25DFormatError, match=r"cat.svg: layer 'overhead sketch' names no orientation"):
        import_svg_layers(broken)


def test_cli_layers_dry_run_prints_the_report_and_writes_nothing(tmp_path, capsys):
    model = tmp_path / "cat.s25d"
    assert main(["import-svg", str(model), "--layers", str(FIXTURES / "cat-layers.svg"), "--dry-run"]) == 0
    out = capsys.readouterr().out
    assert "  head: front, side, top" in out and "unmatched in front: 'path22'" in out and "nothing written" in out
    assert not model.exists()
    assert main(["import-svg", str(model), "--layers", str(FIXTURES / "cat-layers.svg")]) == 0
    assert len(load_document(model).key_views) == 3


def test_what_is_not_imported_is_named_once_each():
    doc = import_svg_views({(0.0, 0.0): FIXTURES / "not-imported.svg"})
    svg = doc.key_views[0].extras["svg"]
    assert svg["skipped"] == {"text": 1, "clip-path": 1, "mask": 1, "filter": 1}  # text + tspan: one text
    assert svg["gradients"] == 1
    assert doc.part("sky").views["not-imported"].fill == pytest.approx((0.5, 0.0, 0.5, 1.0))
