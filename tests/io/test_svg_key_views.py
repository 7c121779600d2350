"""Key views reproduce their drawings exactly, even where the views' anchors contradict each other.

Each part keeps its drawing's 2D offset from its fitted 3D anchor per key view; the offsets
blend between views. The drawings here put one part at positions no 3D point projects to.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from s25d.io.svg_export import export_svg, view_to_svg
from s25d.io.svg_import import import_svg_views
from s25d.io.svg_report import anchor_warnings
from s25d.model.interpolate import interpolate_view
from svg_raster import coverage, coverage_iou

MIN_IOU = 0.99
HEAD = '<ellipse inkscape:label="head" cx="{x}" cy="{y}" rx="30" ry="26" fill="#e0b080"/>'
EYE = '<circle inkscape:label="eye" cx="{x}" cy="{y}" r="6" fill="#202020"/>'
NOSE = '<path inkscape:label="nose" d="M {x} {y} c 8 4 8 12 0 16 c -4 -4 -4 -12 0 -16 z" fill="#c06040"/>'
VIEWS = {  # (pitch, yaw): positions of head, eye and nose; the eye's contradict each other
    (0.0, 0.0): ((100, 100), (88, 90), (100, 100)),
    (0.0, 90.0): ((100, 100), (125, 60), (128, 100)),
    (90.0, 0.0): ((100, 100), (140, 130), (100, 124)),
}


def _drawings(folder: Path) -> dict[tuple[float, float], Path]:
    files = {}
    for (pitch, yaw), (head, eye, nose) in VIEWS.items():
        path = folder / f"view_{int(pitch)}_{int(yaw)}.svg"
        path.write_text(
            '<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
            f'viewBox="0 0 200 200">{HEAD.format(x=head[0], y=head[1])}{NOSE.format(x=nose[0], y=nose[1])}'
            f'{EYE.format(x=eye[0], y=eye[1])}</svg>', encoding="utf-8")
        files[(pitch, yaw)] = path
    return files


@pytest.mark.parametrize("view", list(VIEWS), ids=["front", "side", "top"])
def test_each_key_view_interpolates_to_its_drawing(tmp_path, view):
    """The interpolated outlines themselves (splines fitted to them, not the drawn paths that
    export_svg writes at a key view) cover what the drawing covers."""
    files = _drawings(tmp_path)
    doc = import_svg_views(files)
    iou = coverage_iou(coverage(svg_path=str(files[view])), coverage(view_to_svg(doc, interpolate_view(doc, *view))))
    assert iou >= MIN_IOU


@pytest.mark.parametrize("view", list(VIEWS), ids=["front", "side", "top"])
def test_each_key_view_exports_as_its_drawing(tmp_path, view):
    files = _drawings(tmp_path)
    doc = import_svg_views(files)
    assert coverage_iou(coverage(svg_path=str(files[view])), coverage(export_svg(doc, *view))) >= MIN_IOU


def test_contradictory_anchors_are_warned_about_by_part_and_view(tmp_path):
    warnings = anchor_warnings(import_svg_views(_drawings(tmp_path)))
    assert len(warnings) == 1 and "part 'eye'" in warnings[0]
    assert all(name in warnings[0] for name in ("view_0_0", "view_0_90", "view_90_0"))


def test_between_views_the_offsets_blend_continuously(tmp_path):
    doc = import_svg_views(_drawings(tmp_path))
    previous = None
    worst = 0.0
    for yaw in np.linspace(0.0, 90.0, 181):
        eye = next(shape for shape in interpolate_view(doc, 20.0, float(yaw)).shapes if shape.part_id == "eye")
        centre = np.vstack(eye.paths).mean(axis=0)
        if previous is not None:
            worst = max(worst, float(np.hypot(*(centre - previous))))
        previous = centre
    assert worst < 1.0  # half a degree of yaw moves the eye by less than 1 unit (of a 200-unit drawing)
