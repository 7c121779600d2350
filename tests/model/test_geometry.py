"""Bézier flattening, arc-length resampling and start-point alignment."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model_builders import ellipse_path
from s25d.model.document import BezierPath
from s25d.model.geometry import align_closed, align_open, angle_table, best_cyclic_shift, centroid, cumulative_length, flatten_path, resample, signed_area


def test_flattened_circle_lies_on_the_circle():
    poly = flatten_path(ellipse_path(1.0, 2.0, 3.0, 3.0))
    assert np.hypot(poly[:, 0] - 1.0, poly[:, 1] - 2.0) == pytest.approx(3.0, rel=3e-4)
    assert not np.allclose(poly[0], poly[-1])  # closed polylines do not repeat their start


def test_open_path_keeps_both_ends():
    path = BezierPath.from_polyline([[0, 0], [1, 0], [1, 1]], closed=False)
    poly = flatten_path(path)
    np.testing.assert_allclose(poly[[0, -1]], [[0, 0], [1, 1]])


def test_resample_is_equally_spaced_by_arc_length():
    square = np.array([[0, 0], [4, 0], [4, 1], [0, 1]], dtype=float)
    points = resample(square, True, 20)
    steps = np.hypot(*np.diff(np.vstack([points, points[:1]]), axis=0).T)
    assert cumulative_length(square, True)[-1] == pytest.approx(10.0)
    assert steps.max() - steps.min() < 0.3  # corners cut chords slightly shorter
    open_points = resample(square, False, 8)
    np.testing.assert_allclose(open_points[[0, -1]], [[0, 0], [0, 1]])


def test_resample_offset_moves_the_start():
    circle = flatten_path(ellipse_path(0, 0, 1, 1))
    shifted = resample(circle, True, 64, offset=0.25)
    np.testing.assert_allclose(shifted[0], [0, 1], atol=1e-3)


def test_area_and_centroid():
    square = np.array([[0, 0], [2, 0], [2, 2], [0, 2]], dtype=float)
    assert signed_area(square) == pytest.approx(4.0)
    assert signed_area(square[::-1]) == pytest.approx(-4.0)
    np.testing.assert_allclose(centroid(square), [1, 1])
    np.testing.assert_allclose(centroid(np.array([[0, 0], [2, 0]], dtype=float), False), [1, 0])


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 127), st.floats(0.2, 0.8))
def test_best_cyclic_shift_finds_a_rotation(shift, fraction):
    circle = flatten_path(ellipse_path(0, 0, 3, 2))
    reference = resample(circle, True, 128)
    moved = resample(circle, True, 128, offset=(shift + fraction) / 128)
    found = best_cyclic_shift(reference, moved)
    assert ((found + shift + fraction) % 128) == pytest.approx(0.0, abs=0.3) or \
        ((found + shift + fraction) % 128) == pytest.approx(128.0, abs=0.3)


def test_align_closed_matches_start_points():
    reference = resample(flatten_path(ellipse_path(0, 0, 3, 2)), True, 64)
    other = flatten_path(ellipse_path(0, 0, 3.5, 2.5, start=2))
    aligned = align_closed(reference, other, 64)
    assert np.hypot(*(aligned - reference).T).max() < 0.6


def test_align_open_reverses_when_closer():
    reference = np.array([[0, 0], [1, 0], [2, 0]], dtype=float)
    np.testing.assert_allclose(align_open(reference, reference[::-1] + 0.1), reference + 0.1)


def test_angle_table_follows_polar_angle_either_way_round():
    ccw = resample(flatten_path(ellipse_path(0, 0, 4, 1)), True, 512)
    table, turn = angle_table(ccw, np.zeros(2), 8)
    assert turn == 1.0 and table[0] == 0 and table[-1] == pytest.approx(1.0)
    quarter = resample(ccw, True, 1, offset=table[2])[0]  # 90 degrees on from the start (angle 0)
    assert np.arctan2(quarter[1], quarter[0]) == pytest.approx(np.pi / 2, abs=0.02)
    _, turn_cw = angle_table(ccw[::-1].copy(), np.zeros(2), 8)
    assert turn_cw == -1.0


def test_smooth_through_passes_through_its_points_with_matching_tangents():
    import numpy as np

    from s25d.model.document import BezierPath

    t = np.linspace(0.0, 2.0 * np.pi, 10, endpoint=False)
    points = np.column_stack([3.0 * np.cos(t), np.sin(t)])
    for closed in (True, False):
        path = BezierPath.smooth_through(points, closed)
        assert np.allclose(path.points[0::3][: len(points)], points)
        assert len(path.segments()) == (len(points) if closed else len(points) - 1)
        anchors = path.points[0::3]
        inner = range(len(points)) if closed else range(1, len(points) - 1)
        for i in inner:
            before = anchors[i] - path.points[3 * i - 1]
            after = path.points[3 * i + 1] - anchors[i]
            assert abs(before[0] * after[1] - before[1] * after[0]) < 1e-12
            assert np.dot(before, after) > 0
