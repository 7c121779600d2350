"""Strokes: width, caps and joins, translucent without overlaps, in depth order with fills."""
from __future__ import annotations

import numpy as np
import pytest

from render_shapes import circle, document, rect, shape
from s25d.model.document import Stroke
from s25d.model.view import ShapeAt, ViewAt
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.polyline import inside, winding_numbers
from s25d.render.cpu.strokes import stroke_triangles
from s25d.render.renderer import render_view_image

CAM = Camera((0.0, 0.0), 1.0, 200, 160)


def covered(tris: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Whether each point lies in at least one triangle."""
    t = tris.reshape(-1, 3, 2)
    hits = np.zeros(len(points), dtype=bool)
    for a, b, c in t:
        w = winding_numbers(points, [np.array([a, b, c])])
        hits |= inside(w, "nonzero")
    return hits


@pytest.mark.parametrize("cap, beyond", [("butt", False), ("square", True), ("round", True)])
def test_caps_extend_past_the_end_or_not(cap, beyond):
    tris = stroke_triangles(np.array([[0.0, 0.0], [50.0, 0.0]]), False, 10.0, cap, "round")
    assert covered(tris, np.array([[25.0, 4.0]]))[0]
    assert not covered(tris, np.array([[25.0, 6.0]]))[0]
    assert covered(tris, np.array([[52.0, 0.5]]))[0] == beyond
    assert covered(tris, np.array([[54.0, 4.5]]))[0] == (cap == "square")


@pytest.mark.parametrize("join, tip", [("miter", True), ("bevel", False), ("round", False)])
def test_joins_fill_the_outer_corner(join, tip):
    corner = np.array([[0.0, 0.0], [40.0, 0.0], [40.0, 40.0]])
    tris = stroke_triangles(corner, False, 10.0, "butt", join)
    assert covered(tris, np.array([[42.0, -2.0]]))[0], "the outer corner near the joint is filled"
    assert covered(tris, np.array([[44.5, -4.5]]))[0] == tip, "only a miter reaches the square tip"


def test_miter_limit_falls_back_to_bevel():
    spike = np.array([[0.0, 0.0], [60.0, 0.0], [0.0, 3.0]])
    tris = stroke_triangles(spike, False, 10.0, "butt", "miter")
    assert np.abs(tris[:, 0]).max() < 70.0


@pytest.mark.gl
def test_translucent_stroke_has_no_dark_overlaps_and_follows_depth_order(gl):
    loop = np.array([[-60.0, -40.0], [60.0, 40.0], [60.0, -40.0], [-60.0, 40.0]])
    stroke_part = ShapeAt("s", [loop], [True], kind="stroke", stroke=Stroke(12.0, (0.0, 0.0, 1.0, 0.5), "round", "round"))
    front = shape("f", rect(-20, -20, 20, 20), fill=(1.0, 0.0, 0.0, 1.0))
    image = render_view_image(document(), ViewAt(0, 0, [stroke_part, front]), CAM, effects=[])
    crossing_a = image[CAM.height // 2 - 1 - 30, CAM.width // 2 + 45]
    alpha = image[..., 3]
    blue = (image[..., 2] > 200) & (image[..., 0] < 10)
    stroke_alpha = alpha[blue & (alpha > 0)]
    assert stroke_alpha.max() <= 128, "one layer of 50% everywhere, overlaps included"
    assert np.isin(stroke_alpha, (127, 128)).mean() > 0.6
    assert crossing_a[3] in (127, 128), "where the loop crosses itself"
    centre = image[CAM.height // 2, CAM.width // 2]
    assert tuple(centre) == (255, 0, 0, 255), "the later fill is in front of the stroke"


@pytest.mark.gl
def test_fill_with_outline_and_open_paths_are_stroked(gl):
    outlined = shape("c", circle(-40, 0, 30), fill=(1, 1, 1, 1), stroke=Stroke(6.0, (0, 0, 0, 1)))
    open_curve = ShapeAt("o", [np.array([[20.0, -30.0], [60.0, 30.0]])], [False], kind="fill")
    image = render_view_image(document(), ViewAt(0, 0, [outlined, open_curve]), CAM, effects=[])
    rim = image[CAM.height // 2 - 1, CAM.width // 2 - 40 + 30]
    assert tuple(rim[:3]) == (0, 0, 0) and rim[3] == 255
    assert tuple(image[CAM.height // 2 - 1, CAM.width // 2 - 40]) == (255, 255, 255, 255)
    mid = image[CAM.height // 2 - 1, CAM.width // 2 + 40]
    assert mid[3] > 100 and mid[0] < 60, "the open path is drawn as a stroke"


@pytest.mark.gl
def test_normal_maps_draw_strokes_flat_with_coverage(gl):
    """In a normal map a stroke is the flat normal (0, 0, 1), opaque where it covers (its own
    colour and opacity do not matter), over the fills behind it, anti-aliased at its edges."""
    line = ShapeAt("s", [np.array([[-80.0, -49.5], [80.0, -49.5]])], [False], kind="stroke",
                   stroke=Stroke(8.0, (1.0, 0.0, 0.0, 0.5), "butt", "round"))
    outlined = shape("c", circle(0, 20, 40), fill=(1, 1, 1, 1), stroke=Stroke(6.0, (0, 0, 0, 1)))
    image = render_view_image(document(), ViewAt(0, 0, [line, outlined]), CAM, effects=[], mode="normals", samples=1)
    on_line = image[CAM.height // 2 + 49, CAM.width // 2 - 40 : CAM.width // 2 + 40]
    assert np.all(np.abs(on_line.astype(int) - (128, 128, 255, 255)) <= 1)
    rim = image[CAM.height // 2 - 20 - 1, CAM.width // 2 + 40]  # on the circle's outline, at its right
    assert np.all(np.abs(rim.astype(int) - (128, 128, 255, 255)) <= 1), "the outline is flat over the fill's rim"
    inside_fill = image[CAM.height // 2 - 20 - 1, CAM.width // 2 + 25]
    assert inside_fill[3] == 255 and inside_fill[0] > 170, "the fill keeps its bulging normals inside the outline"
    column = image[:, CAM.width // 2 - 20, 3].astype(int)
    edge = column[CAM.height // 2 + 49 - 6 : CAM.height // 2 + 49 + 7]  # edges at y = -45.5 and -53.5
    assert np.sum((edge > 64) & (edge < 192)) == 2, f"half-covered pixels at both edges: {edge}"
    assert column[CAM.height // 2 + 49 + 8] == 0, "nothing below the stroke"


@pytest.mark.gl
@pytest.mark.parametrize("join, cap", [("miter", "butt"), ("bevel", "square"), ("round", "butt")])
def test_joins_and_ends_are_anti_aliased_like_supersampling(gl, join, cap):
    """Every edge of a stroke's outline (sides, miter and bevel joins, butt and square ends) has
    a fringe: one sample per pixel stays within a third of full coverage of a 4x4 supersampled
    image everywhere but at the inner crease and outer tip of the three sharp joints (a fringe
    knows the distance to one edge: a pixel just outside a concave corner is mostly covered, one
    just outside a sharp tip hardly at all), the mean
    error on the edges is small and the stroke's total coverage within 1%."""
    zigzag = np.array([[-80.0, -50.0], [-40.0, 50.3], [0.2, -50.0], [40.0, 50.0], [80.0, -50.0]])
    line = ShapeAt("z", [zigzag], [False], kind="stroke", stroke=Stroke(8.0, (0, 0, 0, 1), cap, join))
    one = render_view_image(document(), ViewAt(0, 0, [line]), CAM, effects=[], samples=1)[..., 3].astype(int)
    many = render_view_image(document(), ViewAt(0, 0, [line]), CAM, effects=[], samples=16)[..., 3].astype(int)
    error = np.abs(one - many)
    edge = (many > 0) & (many < 255) | (one > 0) & (one < 255)
    assert np.sum(error > 85) <= 6, np.argwhere(error > 85)
    assert error[edge].mean() < 10
    assert one.sum() == pytest.approx(many.sum(), rel=0.01)
