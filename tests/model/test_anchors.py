"""Rotations (the documented convention) and least-squares 3D anchors."""
from __future__ import annotations

import numpy as np
import pytest

from model_builders import ellipse_path
from s25d.model.anchors import pole_roll, solve_anchor, spans_depth, view_anchor, view_rotation
from s25d.model.document import PartView


def test_view_rotation_is_rx_times_ry():
    p, y = np.radians(30), np.radians(50)
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    rx = np.array([[1, 0, 0], [0, np.cos(p), -np.sin(p)], [0, np.sin(p), np.cos(p)]])
    np.testing.assert_allclose(view_rotation(30, 50), rx @ ry)


def test_convention_landmarks():
    top = view_rotation(90, 0) @ np.array([0.0, 1.0, 0.0])
    np.testing.assert_allclose(top, [0, 0, 1], atol=1e-12)  # seen from the top, +y comes toward the viewer
    side = view_rotation(0, 90) @ np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(side, [1, 0, 0], atol=1e-12)  # at yaw 90, +z appears on the right


def test_anchor_from_front_and_side():
    truth = np.array([1.5, -2.0, 3.0])
    observations = [(p, y, (view_rotation(p, y) @ truth)[:2], None) for p, y in ((0, 0), (0, 90), (90, 0))]
    np.testing.assert_allclose(solve_anchor(observations), truth, atol=1e-6)


def test_anchor_is_least_squares_over_inconsistent_views():
    # the front says x = 1; the back (x' = -x) says x = 3: the best fit is 2
    anchor = solve_anchor([(0, 0, np.array([1.0, 0.0]), None), (0, 180, np.array([-3.0, 0.0]), None)])
    assert anchor[0] == pytest.approx(2.0, abs=1e-6) and anchor[2] == pytest.approx(0.0, abs=1e-6)


def test_front_view_only_gives_zero_depth_unless_hinted():
    assert solve_anchor([(0, 0, np.array([1.0, 2.0]), None)])[2] == pytest.approx(0.0)
    assert solve_anchor([(0, 0, np.array([1.0, 2.0]), 4.0)])[2] == pytest.approx(4.0, abs=1e-6)


def test_spans_depth():
    assert not spans_depth([(0, 0), (0, 180)])
    assert spans_depth([(0, 0), (0, 90)])
    assert spans_depth([(0, 0), (90, 0)])


def test_view_anchor_is_the_centroid_unless_given():
    view = PartView([ellipse_path(2, 3, 4, 1)])
    np.testing.assert_allclose(view_anchor(view), [2, 3], atol=1e-6)
    view.anchor = (0.0, 1.0)
    np.testing.assert_allclose(view_anchor(view), [0, 1])


@pytest.mark.parametrize("pitch", [90, -90])
def test_pole_roll_matches_the_rotation(pitch):
    point = np.array([1.0, 0.5, -2.0])
    drawn = (view_rotation(pitch, 20) @ point)[:2]
    for yaw in (-170, -30, 0, 45, 179):
        np.testing.assert_allclose(pole_roll(pitch, 20, yaw) @ drawn, (view_rotation(pitch, yaw) @ point)[:2], atol=1e-12)
