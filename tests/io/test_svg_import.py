"""SVG import: conventions, shapes, transforms, holes, strokes, ids across views, errors."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from s25d.errors import S25DFormatError
from s25d.io.svg_import import import_svg_views
from s25d.model.geometry import flatten_path, signed_area

HEADER = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '


def _svg(folder: Path, name: str, body: str, box: str = 'viewBox="0 0 100 100"') -> Path:
    path = folder / name
    path.write_text(f"{HEADER}{box}>{body}</svg>", encoding="utf-8")
    return path


def test_origin_is_the_viewbox_centre_and_y_points_up(tmp_path):
    svg = _svg(tmp_path, "front.svg", '<rect id="r" x="60" y="10" width="20" height="10" fill="#ff0000"/>')
    doc = import_svg_views({(0.0, 0.0): svg})
    points = doc.parts[0].views["front"].paths[0].points
    assert points[:, 0].min() == pytest.approx(10) and points[:, 0].max() == pytest.approx(30)
    assert points[:, 1].min() == pytest.approx(30) and points[:, 1].max() == pytest.approx(40)
    assert doc.parts[0].views["front"].fill == pytest.approx((1, 0, 0, 1))
    assert doc.key_views[0].id == "front" and (doc.key_views[0].pitch, doc.key_views[0].yaw) == (0, 0)


def test_width_and_height_do_not_scale_user_units(tmp_path):
    svg = _svg(tmp_path, "v.svg", '<circle id="c" cx="50" cy="50" r="10" fill="#000"/>',
               'width="400" height="400" viewBox="0 0 100 100"')
    points = flatten_path(import_svg_views({(0.0, 0.0): svg}).parts[0].views["v"].paths[0])
    assert np.hypot(*points.T).max() == pytest.approx(10, rel=1e-3)


def test_transforms_are_applied(tmp_path):
    body = '<g transform="translate(50 50)"><rect id="r" x="0" y="0" width="10" height="10" ' \
           'transform="rotate(90)" fill="#000"/></g>'
    points = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).parts[0].views["v"].paths[0].points
    # rotate(90) maps (x, y) to (-y, x): the square spans x in [-10, 0], SVG y in [0, 10]
    assert points[:, 0].min() == pytest.approx(-10) and points[:, 0].max() == pytest.approx(0, abs=1e-9)
    assert points[:, 1].min() == pytest.approx(-10) and points[:, 1].max() == pytest.approx(0, abs=1e-9)


def test_basic_shapes_are_closed_open_paths_open(tmp_path):
    body = ('<ellipse id="e" cx="50" cy="50" rx="10" ry="5" fill="#000"/>'
            '<polygon id="pg" points="0,0 10,0 10,10" fill="#000"/>'
            '<polyline id="pl" points="0,0 10,0 10,10" fill="none" stroke="#000"/>'
            '<line id="ln" x1="0" y1="0" x2="5" y2="5" stroke="#000"/>'
            '<path id="open" d="M0,0 C10,0 10,10 20,10" fill="none" stroke="#00f" stroke-width="3"/>')
    doc = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)})
    closed = {p.id: p.views["v"].paths[0].closed for p in doc.parts}
    assert closed == {"e": True, "pg": True, "pl": False, "ln": False, "open": False}
    kinds = {p.id: p.kind for p in doc.parts}
    assert kinds["e"] == "fill" and kinds["open"] == "stroke"
    stroke = doc.part("open").stroke
    assert stroke.width == pytest.approx(3) and stroke.color == pytest.approx((0, 0, 1, 1))


def test_subpaths_stay_one_part_with_fill_rule(tmp_path):
    body = '<path id="ring" fill-rule="evenodd" fill="#000" d="M10,10 H90 V90 H10 Z M30,30 H70 V70 H30 Z"/>'
    part = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).parts[0]
    assert part.fill_rule == "evenodd" and len(part.views["v"].paths) == 2
    areas = [abs(signed_area(flatten_path(p))) for p in part.views["v"].paths]
    assert areas == pytest.approx([6400, 1600])


def test_fill_and_stroke_and_opacity(tmp_path):
    body = ('<g opacity="0.5"><circle id="c" cx="50" cy="50" r="10" fill="#00ff00" fill-opacity="0.5" '
            'stroke="#ff0000" stroke-width="2" stroke-dasharray="4 2" stroke-linecap="round"/></g>')
    part = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).parts[0]
    assert part.kind == "fill" and part.views["v"].fill == pytest.approx((0, 1, 0, 0.25), abs=0.01)
    assert part.stroke.color == pytest.approx((1, 0, 0, 0.5), abs=0.01)
    assert part.stroke.cap == "round" and part.stroke.extras["dasharray"] == pytest.approx([4, 2])


def test_parts_match_by_id_then_label_across_views(tmp_path):
    front = _svg(tmp_path, "front.svg", '<circle id="head" cx="50" cy="50" r="10" fill="#000"/>'
                 '<circle inkscape:label="eye" cx="45" cy="45" r="2" fill="#fff"/>')
    side = _svg(tmp_path, "side.svg", '<circle id="nose" cx="60" cy="50" r="3" fill="#000"/>'
                '<circle id="head" cx="50" cy="50" r="9" fill="#000"/>'
                '<circle inkscape:label="eye" cx="55" cy="45" r="1" fill="#fff"/>')
    doc = import_svg_views({(0.0, 0.0): front, (0.0, 90.0): side})
    assert [p.id for p in doc.parts] == ["nose", "head", "eye"]  # new ids go after their predecessor
    assert set(doc.part("head").views) == {"front", "side"}
    assert set(doc.part("nose").views) == {"side"}
    assert set(doc.part("eye").views) == {"front", "side"}


def test_invisible_and_unpainted_shapes_are_skipped(tmp_path):
    body = ('<circle id="a" cx="50" cy="50" r="10" fill="none"/>'
            '<circle id="b" cx="50" cy="50" r="10" fill="#000" display="none"/>'
            '<circle id="c" cx="50" cy="50" r="10" fill="#000" visibility="hidden"/>'
            '<defs><circle id="d" cx="1" cy="1" r="1" fill="#000"/></defs>'
            '<circle id="e" cx="50" cy="50" r="10" fill="#000"/>')
    assert [p.id for p in import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).parts] == ["e"]


@pytest.mark.parametrize("body, message", [
    ("", "no shapes"),
    ('<circle id="a" cx="1" cy="1" r="1" fill="none"/>', "no shapes"),
])
def test_unusable_drawings_give_one_line_errors(tmp_path, body, message):
    svg = _svg(tmp_path, "v.svg", body)
    with pytest.raises(S25DFormatError, match=message) as error:
        import_svg_views({(0.0, 0.0): svg})
    assert str(svg) in str(error.value) and "\n" not in str(error.value)


def test_unreadable_files_and_duplicate_views(tmp_path):
    broken = tmp_path / "broken.svg"
    broken.write_text("<svg", encoding="utf-8")
    with pytest.raises(S25DFormatError, match="broken.svg: not a readable SVG"):
        import_svg_views({(0.0, 0.0): broken})
    with pytest.raises(S25DFormatError, match="missing.svg: no such file"):
        import_svg_views({(0.0, 0.0): tmp_path / "missing.svg"})
    good = _svg(tmp_path, "v.svg", '<circle id="a" cx="1" cy="1" r="1" fill="#000"/>')
    with pytest.raises(S25DFormatError, match="given twice"):
        import_svg_views({(0.0, 180.0): good, (0.0, -180.0): good})
    with pytest.raises(S25DFormatError, match="given twice"):
        import_svg_views({(90.0, 0.0): good, (90.0, 45.0): good})
    with pytest.raises(S25DFormatError, match="pitch"):
        import_svg_views({(120.0, 0.0): good})


def test_gradient_paint_becomes_its_mean_colour(tmp_path):
    body = ('<defs><linearGradient id="base"><stop offset="0" stop-color="#ff0000"/>'
            '<stop offset="1" style="stop-color:#0000ff;stop-opacity:0.5"/></linearGradient>'
            '<linearGradient id="g" href="#base" x1="0" x2="1"/></defs>'
            '<rect id="r" x="10" y="10" width="50" height="50" fill="url(#g)"/>')
    part = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).parts[0]
    assert part.views["v"].fill == pytest.approx((0.5, 0.0, 0.5, 0.75))


def test_text_and_images_are_counted_as_not_imported(tmp_path):
    body = ('<text x="5" y="5">hi</text><text x="5" y="9">there</text><image href="x.png" width="4" height="4"/>'
            '<circle id="c" cx="50" cy="50" r="10" fill="#000"/>')
    doc = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)})
    assert doc.key_views[0].extras["svg"]["skipped"] == {"text": 2, "image": 1}
    assert [p.id for p in doc.parts] == ["c"]


def test_the_artists_name_wins_over_ids_and_generated_ids_never_match(tmp_path):
    front = _svg(tmp_path, "front.svg",
                 '<g inkscape:groupmode="layer" inkscape:label="Layer 1">'
                 '<circle id="path12" inkscape:label="head" cx="50" cy="50" r="10" fill="#000"/>'
                 '<circle id="ellipse3" data-name="nose" cx="50" cy="55" r="2" fill="#f00"/>'
                 '<circle id="path14" cx="20" cy="20" r="2" fill="#00f"/></g>')
    side = _svg(tmp_path, "side.svg",
                '<circle id="head" cx="40" cy="50" r="10" fill="#000"/>'
                '<circle id="path14" cx="70" cy="20" r="2" fill="#0f0"/>'
                '<circle id="path12" cx="60" cy="55" r="2" fill="#f00" data-name="nose"/>')
    doc = import_svg_views({(0.0, 0.0): front, (0.0, 90.0): side})
    assert set(doc.part("head").views) == {"front", "side"}  # label in one, artist's id in the other
    assert set(doc.part("nose").views) == {"front", "side"}  # data-name, as Illustrator writes it
    unnamed = [part for part in doc.parts if part.id not in ("head", "nose")]
    assert sorted((part.id, tuple(part.views)) for part in unnamed) == [("path14", ("front",)), ("path14-2", ("side",))]
    assert "Layer 1" not in [part.name for part in doc.parts]  # a layer's label is not its shapes' name


def test_a_named_group_of_unnamed_shapes_is_one_part(tmp_path):
    body = ('<g inkscape:label="eye"><circle cx="30" cy="30" r="5" fill="#000"/><circle cx="40" cy="30" r="3" fill="#000"/>'
            '<circle id="pupil" cx="30" cy="30" r="1" fill="#fff"/></g>'
            '<g id="brows"><path d="M 20 20 L 30 18" stroke="#000" fill="none"/><path d="M 35 18 L 45 20" stroke="#000" fill="none"/></g>')
    doc = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)})
    assert [part.id for part in doc.parts] == ["eye", "pupil", "brows"]
    assert len(doc.part("eye").views["v"].paths) == 2 and doc.part("eye").views["v"].extras["svg"]["shapes"] == 2
    assert doc.part("brows").kind == "stroke" and len(doc.part("brows").views["v"].paths) == 2


def test_a_named_group_keeps_each_paint_and_the_stacking_order(tmp_path):
    body = ('<g inkscape:label="eye"><circle cx="30" cy="30" r="5" fill="#fff"/><circle cx="30" cy="30" r="2" fill="#000"/>'
            '<circle cx="31" cy="29" r="0.5" fill="#fff"/></g>')
    doc = import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)})
    assert [(part.id, part.views["v"].fill[0]) for part in doc.parts] == [("eye", 1.0), ("eye-2", 0.0), ("eye-3", 1.0)]


@pytest.mark.parametrize("origin, centre", [
    ("viewbox-centre", (100.0, 50.0)),
    ("page-centre", (60.0, 40.0)),  # Inkscape's first page
    ("drawing-centre", (25.0, 20.0)),
])
def test_the_origin_is_where_asked(tmp_path, origin, centre):
    body = ('<inkscape:page x="0" y="0" width="120" height="80"/>'
            '<rect id="r" x="10" y="10" width="30" height="20" fill="#000"/>')
    svg = _svg(tmp_path, "v.svg", body, 'width="200" height="100" viewBox="0 0 200 100"')
    points = import_svg_views({(0.0, 0.0): svg}, origin).part("r").views["v"].paths[0].points
    assert points[:, 0].min() == pytest.approx(10 - centre[0]) and points[:, 1].max() == pytest.approx(centre[1] - 10)


def test_an_unknown_origin_is_refused(tmp_path):
    svg = _svg(tmp_path, "v.svg", '<circle id="c" cx="1" cy="1" r="1"/>')
    with pytest.raises(S25DFormatError, match="origin 'middle' is not one of"):
        import_svg_views({(0.0, 0.0): svg}, "middle")


def test_text_counts_once_however_many_tspans(tmp_path):
    body = ('<text x="5" y="5"><tspan>one</tspan><tspan>two</tspan></text><circle id="c" cx="50" cy="50" r="9"/>'
            '<g clip-path="url(#k)"><circle id="d" cx="50" cy="50" r="2"/></g><clipPath id="k"><rect width="9" height="9"/></clipPath>')
    assert import_svg_views({(0.0, 0.0): _svg(tmp_path, "v.svg", body)}).key_views[0].extras["svg"]["skipped"] == \
        {"text": 1, "clip-path": 1}


def test_layers_of_a_file_without_inkscape_layers_are_its_top_level_groups(tmp_path):
    from s25d.io.svg_import import import_svg_layers

    body = ('<g id="front" data-name="Front"><circle id="head" cx="50" cy="50" r="10"/></g>'
            '<g id="Left_side"><circle id="head" cx="40" cy="50" r="10"/></g>'
            '<g id="sketch" style="display:none"><circle cx="1" cy="1" r="1"/></g>')
    doc = import_svg_layers(_svg(tmp_path, "views.svg", body))
    assert [(kv.name, kv.yaw) for kv in doc.key_views] == [("Front", 0.0), ("Left_side", 90.0)]
    assert set(doc.part("head").views) == {"Front", "Left_side"}
