"""SVG clip-path <-> part clips: a <use> of another shape or a copy of its outline (Inkscape's
Object > Clip > Set) imports as a clip, other clip paths are reported; export writes the same
construction, a round trip keeps inside, outside and nested clips, and Inkscape draws the export."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from scipy import ndimage

from s25d.cli.main import main
from s25d.io.svg_export import export_svg
from s25d.io.svg_import import import_svg_layers, import_svg_views
from s25d.model.document import Clip

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "render"))
from clip_faces import face

HEADER = '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="0 0 100 100">'
HEAD = '<circle id="head" cx="50" cy="50" r="30" fill="#eeccaa"/>'


def imported(tmp_path: Path, body: str):
    path = tmp_path / "front.svg"
    path.write_text(f"{HEADER}{body}</svg>", encoding="utf-8")
    doc = import_svg_views({(0.0, 0.0): path})
    return doc, doc.key_views[0].extras["svg"]["skipped"]


@pytest.mark.parametrize("href", ['href="#head"', 'xlink:href="#head"'])
def test_a_use_of_another_shape_clips_to_its_part(tmp_path, href):
    doc, skipped = imported(tmp_path, f'<defs><clipPath id="c"><use {href}/></clipPath></defs>{HEAD}'
                                      '<ellipse id="eye" cx="75" cy="45" rx="8" ry="10" fill="blue" clip-path="url(#c)"/>')
    assert doc.part("eye").clip == Clip("head", "inside") and doc.part("head").clip is None
    assert skipped == {}


def test_a_copy_of_the_outline_in_the_clipped_shapes_own_space_clips_to_that_shape(tmp_path):
    """As Inkscape writes it: the copy is in the user space of the clipped shape (here moved by
    its group's transform), as a path of arcs rather than the circle the head is."""
    copy = '<path d="M 76,48 A 30,30 0 0 1 46,78 A 30,30 0 0 1 16,48 A 30,30 0 0 1 46,18 A 30,30 0 0 1 76,48 Z"/>'
    doc, skipped = imported(tmp_path, f'<defs><clipPath id="c">{copy}</clipPath></defs>{HEAD}'
                                      '<g transform="translate(4,2)"><ellipse id="eye" cx="72" cy="45" rx="8" ry="10" '
                                      'fill="blue" style="clip-path:url(#c)"/></g>')
    assert doc.part("eye").clip == Clip("head") and skipped == {}


LAYERED = ('<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
           'viewBox="0 0 300 100">'
           '<g inkscape:groupmode="layer" inkscape:label="front" transform="translate(200,0)">'
           '<defs><clipPath id="c"><path d="M 76,48 A 30,30 0 0 1 46,78 A 30,30 0 0 1 16,48 A 30,30 0 0 1 46,18 '
           'A 30,30 0 0 1 76,48 Z"/></clipPath></defs>'
           '<circle id="head" inkscape:label="head" cx="50" cy="50" r="30" fill="#eeccaa"/>'
           '<g transform="translate(4,2)"><ellipse id="ellipse7" inkscape:label="eye" cx="72" cy="45" rx="8" ry="10" '
           'fill="blue" style="clip-path:url(#c)"/></g></g>'
           '<g inkscape:groupmode="layer" inkscape:label="side">'
           '<circle id="circle3" inkscape:label="head" cx="50" cy="50" r="30" fill="#eeccaa"/></g></svg>')


@pytest.mark.parametrize("origin", ["drawing-centre", "page-centre", "viewbox-centre"])
def test_a_clip_in_a_layer_off_the_page_centre_imports_at_every_origin(tmp_path, origin):
    """The copy of the head's outline is read in the clipped shape's user space (layer and group
    transforms) and compared with the head before either is moved to the chosen origin."""
    path = tmp_path / "cat.svg"
    path.write_text(LAYERED, encoding="utf-8")
    doc = import_svg_layers(path, origin)
    assert doc.part("eye").clip == Clip("head") and doc.part("head").clip is None
    assert all(view.extras["svg"]["skipped"] == {} for view in doc.key_views)


def test_a_clip_to_an_unnamed_shape_follows_its_part_id(tmp_path):
    """Shapes without a name get their part ids after matching (here the head's generated id is
    a name in the other view, so the head's part gets another); the clip names the head's part."""
    front, side = tmp_path / "front.svg", tmp_path / "side.svg"
    front.write_text(f'{HEADER}<defs><clipPath id="c"><use href="#circle4"/></clipPath></defs>'
                     '<circle id="circle4" cx="50" cy="50" r="30" fill="#eeccaa"/>'
                     '<ellipse id="eye" cx="75" cy="45" rx="8" ry="10" fill="blue" clip-path="url(#c)"/></svg>')
    side.write_text(f'{HEADER}<rect id="rect9" data-name="circle4" x="40" y="60" width="20" height="4" fill="red"/>'
                    '<ellipse id="eye" cx="75" cy="45" rx="4" ry="10" fill="blue"/></svg>')
    doc = import_svg_views({(0.0, 0.0): front, (0.0, 90.0): side})
    head = next(part for part in doc.parts if part.views.get("front") and
                part.views["front"].extras["svg"]["id"] == "circle4")
    assert head.id != "circle4" and doc.part("eye").clip == Clip(head.id)


@pytest.mark.parametrize("clip_path", [
    '<clipPath id="c"><rect x="0" y="0" width="60" height="100"/></clipPath>',  # matches no shape
    '<clipPath id="c"><circle cx="50" cy="50" r="31"/></clipPath>',  # near the head, not a copy
    '<clipPath id="c"><use href="#head"/><rect x="0" y="0" width="5" height="5"/></clipPath>',  # two children
    '<clipPath id="c"><use href="#nose"/></clipPath>',  # not a shape of the file
    '<clipPath id="c" clipPathUnits="objectBoundingBox"><use href="#head"/></clipPath>',
    '',  # no such clip path
])
def test_other_clip_paths_are_reported_and_the_shape_drawn_unclipped(tmp_path, clip_path):
    doc, skipped = imported(tmp_path, f'<defs>{clip_path}</defs>{HEAD}'
                                      '<ellipse id="eye" cx="75" cy="45" rx="8" ry="10" fill="blue" clip-path="url(#c)"/>')
    assert doc.part("eye").clip is None and skipped == {"clip-path": 1}


def test_clips_that_would_form_a_cycle_are_not_imported(tmp_path):
    doc, skipped = imported(tmp_path, '<defs><clipPath id="a"><use href="#eye"/></clipPath>'
                                      '<clipPath id="b"><use href="#head"/></clipPath></defs>'
                                      '<circle id="head" cx="50" cy="50" r="30" fill="#eeccaa" clip-path="url(#a)"/>'
                                      '<ellipse id="eye" cx="75" cy="45" rx="8" ry="10" fill="blue" clip-path="url(#b)"/>')
    assert [doc.part(i).clip for i in ("head", "eye")].count(None) >= 1 and skipped == {"clip-path": 1}


def clipped_face():
    return face(("head", "eye", "eye-left", "pupil"),
                {"eye": Clip("head"), "eye-left": Clip("head", "outside"), "pupil": Clip("eye")})


def test_export_round_trip_keeps_inside_outside_and_nested_clips(tmp_path):
    for yaw in (0, 40, 80):
        path = tmp_path / f"view{yaw}.svg"
        path.write_text(export_svg(clipped_face(), 0.0, yaw), encoding="utf-8")
        text = path.read_text()
        assert '<use href="#head"' in text and 'clip-rule="evenodd"' in text
        back = import_svg_views({(0.0, 0.0): path})
        assert {p.id: p.clip for p in back.parts} == {
            "head": None, "eye": Clip("head"), "eye-left": Clip("head", "outside"), "pupil": Clip("eye")}
        assert back.key_views[0].extras["svg"]["skipped"] == {}


def test_a_part_clipped_inside_an_absent_part_is_left_out_of_the_export():
    doc = clipped_face()
    doc.part("head").hidden = True
    text = export_svg(doc, 0.0, 0.0)
    assert 'id="eye"' not in text and 'id="pupil"' not in text and 'id="eye-left"' in text


def test_cli_notes_clip_paths_it_did_not_import(tmp_path, capsys):
    svg = tmp_path / "front.svg"
    svg.write_text(f'{HEADER}<defs><clipPath id="c"><rect width="9" height="9"/></clipPath></defs>{HEAD}'
                   '<ellipse id="eye" cx="75" cy="45" rx="8" ry="10" fill="blue" clip-path="url(#c)"/></svg>')
    assert main(["import-svg", str(tmp_path / "out.s25d"), "--view", f"0,0={svg}"]) == 0
    out = capsys.readouterr().out
    assert "not imported: 1 clip-path (a clip path imports as one <use> of another shape" in out
    assert "convert to paths" not in out


@pytest.mark.inkscape
def test_inkscape_clips_import_and_our_export_draws_the_same_in_inkscape(tmp_path):
    """Inkscape's own Object > Clip > Set (a copy of the head) imports as a clip; Inkscape draws
    our export with the eye cut at the head's outline as s25d does."""
    assert shutil.which("inkscape"), "Inkscape is not installed: run `make test-inkscape` (it installs the Debian package inkscape)"
    source = tmp_path / "in.svg"
    source.write_text(f'{HEADER}{HEAD}<g transform="translate(4,2)"><ellipse id="eye" cx="72" cy="45" rx="8" ry="10" '
                      'fill="#0000ff"/></g></svg>', encoding="utf-8")
    made = tmp_path / "clipped.svg"
    actions = f"select-by-id:head;duplicate;selection-top;select-by-id:eye;object-set-clip;export-plain-svg;" \
              f"export-filename:{made};export-do"
    subprocess.run(["inkscape", str(source), f"--actions={actions}"], check=True, capture_output=True, timeout=120)
    doc = import_svg_views({(0.0, 0.0): made})
    assert doc.part("eye").clip == Clip("head")
    drawn, plain, head = (inkscape_png(tmp_path, name, doc) for name, doc in (
        ("clipped", clipped_face()), ("unclipped", face(("head", "eye"))), ("head", face(("head",)))))
    assert blue(plain).sum() > blue(drawn).sum() > 0
    outside_head = ~ndimage.binary_dilation(head[..., 3] > 0, iterations=1)
    assert blue(plain)[outside_head].any() and not blue(drawn)[outside_head].any()


def blue(image: np.ndarray) -> np.ndarray:
    return (image[..., 3] > 0) & (image[..., 2] > 200) & (image[..., 0] < 80)


def inkscape_png(folder: Path, name: str, doc) -> np.ndarray:
    """``doc`` exported at yaw 45 and drawn by Inkscape, 300 pixels wide (all in one frame)."""
    for view in doc.key_views:
        view.extras["svg"] = {"viewBox": [0, 0, 80, 80]}
    svg, png = folder / f"{name}.svg", folder / f"{name}.png"
    svg.write_text(export_svg(doc, 0.0, 45.0), encoding="utf-8")
    subprocess.run(["inkscape", str(svg), "--export-type=png", f"--export-filename={png}", "-w", "300"],
                   check=True, capture_output=True, timeout=120)
    return np.asarray(Image.open(png).convert("RGBA")).astype(int)
