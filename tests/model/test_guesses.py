"""Guesses: the editor's view shows every part, those not drawn here as the blend of their own
drawn views; renders (no guesses) keep the fade rules."""
from __future__ import annotations

import numpy as np
import pytest

from model_builders import ellipse_path, ellipsoid_doc, ellipsoid_part, three_views
from s25d.model.document import Document, Part, PartView
from s25d.model.interpolate import Interpolator, interpolate_view


def front_and_side_doc() -> Document:
    """A head drawn in front and side, an ear drawn in front only, an empty top view."""
    views = three_views()
    head = ellipsoid_part("head", (0, 0, 0), (50, 40, 30), views[:2])
    ear = Part("ear", views={"front": PartView([ellipse_path(-40, 40, 8, 15)])})
    return Document(key_views=views, parts=[head, ear])


def shape(view, part_id):
    return next(s for s in view.shapes if s.part_id == part_id)


def test_renders_hide_a_part_at_a_key_view_where_it_is_not_drawn_and_guesses_show_it():
    doc = front_and_side_doc()
    assert {s.part_id for s in interpolate_view(doc, 90.0, 0.0).shapes} == set()
    guessed = interpolate_view(doc, 90.0, 0.0, guesses=True)
    assert {s.part_id: s.guess for s in guessed.shapes} == {"head": True, "ear": True}
    assert all(s.opacity == 1.0 for s in guessed.shapes)
    side = interpolate_view(doc, 0.0, 90.0, guesses=True)
    assert not shape(side, "head").guess and shape(side, "ear").guess


def test_at_a_key_view_without_it_a_guess_is_the_blend_of_its_own_views_alone():
    doc = front_and_side_doc()
    without_top = Document(key_views=doc.key_views[:2], parts=doc.parts)
    for pitch, yaw in [(90.0, 0.0), (90.0, 50.0), (0.0, 90.0)]:
        guess = shape(interpolate_view(doc, pitch, yaw, guesses=True), "head")
        plain = shape(interpolate_view(without_top, pitch, yaw), "head")
        np.testing.assert_allclose(guess.paths[0], plain.paths[0], atol=1e-9)


def test_a_part_drawn_in_one_view_keeps_its_shape_at_its_anchor():
    doc = front_and_side_doc()
    ear = shape(interpolate_view(doc, 0.0, 90.0, guesses=True), "ear").paths[0]
    width = ear[:, 0].max() - ear[:, 0].min()
    assert width == pytest.approx(16.0, rel=0.02)  # the front drawing's width, not squashed
    assert ear[:, 1].mean() == pytest.approx(40.0, abs=0.5)


def test_near_a_key_view_without_it_a_guess_is_shaped_as_a_render_shapes_it():
    doc = front_and_side_doc()
    render = shape(interpolate_view(doc, 45.0, 30.0), "head")
    guess = shape(interpolate_view(doc, 45.0, 30.0, guesses=True), "head")
    assert guess.guess and render.opacity < 1.0 and guess.opacity == 1.0
    np.testing.assert_array_equal(guess.paths[0], render.paths[0])


def test_without_guesses_nothing_changes():
    doc = ellipsoid_doc(three_views(), [("a", (0, 0, 0), (30, 20, 10)), ("b", (20, 10, 5), (5, 5, 5))])
    del doc.parts[1].views["top"]
    for pitch, yaw in [(0, 0), (45, 30), (90, 0), (10, 80)]:
        plain = interpolate_view(doc, pitch, yaw)
        assert all(not s.guess for s in plain.shapes)
        shown = interpolate_view(doc, pitch, yaw, guesses=True)
        for s in plain.shapes:
            if s.opacity == 1.0:
                np.testing.assert_array_equal(s.paths[0], shape(shown, s.part_id).paths[0])


def test_hidden_in_a_view_stays_hidden_in_the_editors_view():
    doc = front_and_side_doc()
    doc.part("head").views["side"].visible = False
    assert "head" not in {s.part_id for s in interpolate_view(doc, 0.0, 90.0, guesses=True).shapes}


def test_drawing_at_places_one_views_drawing_at_the_turned_anchor():
    doc = front_and_side_doc()
    interpolator = Interpolator(doc)
    side = interpolator.drawing_at("head", 1, 0.0, 0.0)
    assert len(side) == 1 and side[0][1]
    poly = side[0][0]
    assert poly[:, 0].max() - poly[:, 0].min() == pytest.approx(60.0, rel=0.02)  # the side drawing is 2 x 30 wide
    assert interpolator.drawing_at("ear", 1, 0.0, 0.0) == []
