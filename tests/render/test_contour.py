"""The CPU stage in numpy: outward normals whatever the winding, constraint orientation,
sampling by size on screen, and the segment integral measured against the point sum."""
from __future__ import annotations

import numpy as np
import pytest

from render_shapes import circle, rect, shape
from s25d.model.view import ConstraintAt
from s25d.render.cpu import contour
from s25d.render.cpu.camera import Camera
from s25d.render.cpu.polyline import decimate_for_screen, resample

CAM = Camera((0.0, 0.0), 1.0, 400, 400)
CENTRE = np.array([200.0, 200.0])


@pytest.mark.parametrize("clockwise", [False, True])
def test_outer_normals_point_out_whatever_the_winding(clockwise):
    samples = contour.contour_samples(shape("c", circle(0, 0, 100, 400, clockwise=clockwise)), CAM)
    a, mu = samples.segments[:, 0:2], samples.segments[:, 4:6]
    radial = (a - CENTRE) / np.linalg.norm(a - CENTRE, axis=1, keepdims=True)
    assert np.all((mu * radial).sum(axis=1) > 0.99)


@pytest.mark.parametrize("fill_rule, hole_clockwise", [("nonzero", True), ("evenodd", False), ("evenodd", True)])
def test_hole_normals_point_into_the_hole(fill_rule, hole_clockwise):
    part = shape("h", rect(-150, -150, 150, 150), circle(0, 0, 60, 300, clockwise=hole_clockwise), fill_rule=fill_rule)
    samples = contour.contour_samples(part, CAM)
    a, mu = samples.segments[:, 0:2], samples.segments[:, 4:6]
    hole = np.linalg.norm(a - CENTRE, axis=1) < 61
    towards_centre = (CENTRE - a[hole]) / np.linalg.norm(CENTRE - a[hole], axis=1, keepdims=True)
    assert np.all((mu[hole] * towards_centre).sum(axis=1) > 0.99)
    assert hole.sum() >= contour.MIN_SEGMENTS


def test_all_constraints_at_once_match_the_stroke_by_stroke_reference():
    """The batched constraint sampling (one interpolation for every stroke of the frame) gives
    the same points and normals as constraint_points stroke by stroke, single-point strokes,
    shapes without strokes and random zig-zags included."""
    from s25d.model.view import ShapeAt

    rng = np.random.default_rng(7)
    camera = Camera((0.3, -0.2), 250.0, 800, 600)
    for _ in range(30):
        shapes = []
        for k in range(int(rng.integers(1, 5))):
            strokes = [ConstraintAt(np.cumsum(rng.normal(size=(int(rng.integers(1, 40)), 2)) * 0.05, axis=0),
                                    str(rng.choice(["crease", "ridge"])), bool(rng.integers(0, 2)))
                       for _ in range(int(rng.integers(0, 4)))]
            shapes.append(ShapeAt(part_id=f"p{k}", paths=[], closed=[], kind="fill", fill_rule="nonzero",
                                  fill=(1, 1, 1, 1), stroke=None, material=None, depth=0.0, opacity=1.0,
                                  constraints=strokes))
        for one, got in zip(shapes, contour.constraint_points_many(shapes, camera, 3.0)):
            pieces = [contour.constraint_points(c, camera, 3.0) for c in one.constraints]
            want = np.vstack(pieces) if pieces else np.zeros((0, 4))
            assert got.shape == want.shape
            np.testing.assert_allclose(got, want, atol=1e-9)


def test_constraint_normals_right_for_a_crease_left_for_a_ridge_flip_swaps():
    up = np.array([[0.0, -50.0], [0.0, 50.0]])
    for kind, flip, sign in (("crease", False, 1), ("ridge", False, -1), ("crease", True, -1), ("ridge", True, 1)):
        points = contour.constraint_points(ConstraintAt(up, kind, flip), CAM)
        assert np.allclose(points[:, 2:4], [sign, 0.0])
        assert len(points) >= 100 / contour.CONSTRAINT_STEP_PX


def test_samples_follow_the_size_on_screen():
    small = contour.contour_samples(shape("c", circle(0, 0, 10, 400)), CAM)
    big = contour.contour_samples(shape("c", circle(0, 0, 150, 400)), CAM)
    zoomed = contour.contour_samples(shape("c", circle(0, 0, 10, 400)), Camera((0, 0), 15.0, 400, 400))
    assert len(small.segments) == contour.MIN_SEGMENTS
    assert len(big.segments) == contour.segment_count(2 * np.pi * 150) > 40
    assert len(zoomed.segments) == len(big.segments)


def test_decimation_keeps_corners_and_thins_straight_runs():
    square = np.vstack([np.linspace([0, 0], [100, 0], 200, endpoint=False), np.linspace([100, 0], [100, 100], 200, endpoint=False),
                        np.linspace([100, 100], [0, 100], 200, endpoint=False), np.linspace([0, 100], [0, 0], 200, endpoint=False)])
    kept = decimate_for_screen(square, True, 6.0)
    assert len(kept) < 100
    for corner in ([100, 0], [100, 100], [0, 100]):
        assert np.min(np.linalg.norm(kept - corner, axis=1)) < 1e-9


def field_errors(normals: np.ndarray, points: np.ndarray, radius: float) -> np.ndarray:
    rel = (points - CENTRE) / radius
    truth = np.column_stack([rel, np.sqrt(np.clip(1 - (rel**2).sum(1), 0, None))])
    return np.degrees(np.arccos(np.clip((normals * truth).sum(1), -1, 1)))


def test_segment_integral_beats_the_point_sum_with_a_fifth_of_the_samples():
    radius = 200.0
    rng = np.random.default_rng(5)
    angle, r = rng.uniform(0, 2 * np.pi, 4000), np.sqrt(rng.uniform(0, 1, 4000)) * (radius - 2.0)
    points = CENTRE + np.column_stack([np.cos(angle), np.sin(angle)]) * r[:, None]
    ring = CAM.to_pixels(circle(0, 0, radius, 2000))
    segments = contour.ContourSamples(np.zeros((0, 8)), np.zeros((0, 4)))
    coarse = resample(ring, True, 48)
    normals = contour.outward_normals([coarse], "nonzero")[0]
    segments.segments = np.hstack([coarse, np.roll(coarse, -1, 0), normals, np.roll(normals, -1, 0)])
    by_segments = field_errors(contour.normal_field(points, segments), points, radius)
    dense = resample(ring, True, 256)
    by_points = field_errors(contour.point_sum_field(points, dense, contour.outward_normals([dense], "nonzero")[0]), points, radius)
    assert np.percentile(by_segments, 99) < np.percentile(by_points, 99)
    assert by_segments.max() < by_points.max()
    assert by_segments.mean() < 0.1


def test_fill_fringe_strip_is_the_edge_quads_and_nothing_between_rings():
    """The fill fringe is one triangle strip over all rings: its triangles cover exactly the
    quads (inner_i, outer_i, outer_j, inner_j) of every ring edge, and the joins between rings
    add no area (a triangle bridging two rings would smear colour across a hole)."""
    from s25d.render.cpu.fringe import FLOATS, fill_fringes, fringe_strip_lengths, miter_normals
    from s25d.render.cpu.polyline import Rings

    outer = circle(0, 0, 120, 40)
    hole = circle(10, -5, 40, 17, clockwise=True)
    island = rect(-30, -30, -10, -12)
    rings = Rings.of([outer, hole, island])
    flips = np.array([False, True, False])
    width = 1.0
    strip = fill_fringes(rings, flips, np.zeros(3), width)
    assert strip.shape == (int(fringe_strip_lengths(rings.lengths).sum()), FLOATS)

    def area(a, b, c):
        return 0.5 * abs((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1]))

    xy = strip[:, :2]
    strip_area = area(xy[:-2], xy[1:-1], xy[2:]).sum()
    offsets = miter_normals(rings, flips)
    inner, outer_pts = rings.points - offsets * width, rings.points + offsets * width
    nxt = rings.next_index()
    quads = area(inner, outer_pts, outer_pts[nxt]) + area(inner, outer_pts[nxt], inner[nxt])
    np.testing.assert_allclose(strip_area, quads.sum(), rtol=1e-9)
    # Each ring's range draws alone: its first two vertices make degenerate triangles only.
    first = 0
    for length in fringe_strip_lengths(rings.lengths):
        part = xy[first:first + length]
        assert area(part[:1], part[1:2], part[2:3])[0] == pytest.approx(0.0, abs=1e-9)
        assert area(part[1:2], part[2:3], part[3:4])[0] == pytest.approx(0.0, abs=1e-9)
        first += length
