"""Cubic Bézier splines fitted to dense polylines, for SVG export between key views.

Schneider's algorithm ("An Algorithm for Automatically Fitting Digitized Curves", Graphics
Gems, 1990): the polyline is cut at its corners; each run gets one cubic by least squares
with its end tangents fixed, its parameters refined by Newton steps, and is split at the
point of largest error until every point lies within the tolerance. The result uses the
document's control-point convention (``BezierPath``: anchor, handle, handle, anchor...; a
closed path without its repeated start).
"""
from __future__ import annotations

import numpy as np

CORNER_DEGREES = 20.0
"""A turn sharper than this between two chords is a corner: the fit keeps it."""
MAX_DEPTH = 12
NEWTON_STEPS = 4


def _bezier(control: np.ndarray, t: np.ndarray) -> np.ndarray:
    s = 1.0 - t
    return (s**3)[:, None] * control[0] + (3 * s * s * t)[:, None] * control[1] \
        + (3 * s * t * t)[:, None] * control[2] + (t**3)[:, None] * control[3]


def _derivatives(control: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    s = 1.0 - t
    d1 = (3 * s * s)[:, None] * (control[1] - control[0]) + (6 * s * t)[:, None] * (control[2] - control[1]) \
        + (3 * t * t)[:, None] * (control[3] - control[2])
    d2 = (6 * s)[:, None] * (control[2] - 2 * control[1] + control[0]) + (6 * t)[:, None] * (control[3] - 2 * control[2] + control[1])
    return d1, d2


def _unit(vector: np.ndarray) -> np.ndarray:
    norm = float(np.hypot(*vector))
    return vector / norm if norm > 0 else vector


def _chord_parameters(points: np.ndarray) -> np.ndarray:
    lengths = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    return lengths / lengths[-1] if lengths[-1] > 0 else np.linspace(0.0, 1.0, len(points))


def _least_squares(points: np.ndarray, t: np.ndarray, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """The cubic through the run's ends with tangents ``left``/``right`` nearest the points."""
    p0, p3 = points[0], points[-1]
    s = 1.0 - t
    a1 = (3 * s * s * t)[:, None] * left
    a2 = (3 * s * t * t)[:, None] * right
    c = np.array([[np.sum(a1 * a1), np.sum(a1 * a2)], [np.sum(a1 * a2), np.sum(a2 * a2)]])
    rest = points - _bezier(np.array([p0, p0, p3, p3]), t)
    x = np.array([np.sum(a1 * rest), np.sum(a2 * rest)])
    det = c[0, 0] * c[1, 1] - c[0, 1] * c[1, 0]
    chord = float(np.hypot(*(p3 - p0)))
    alpha_l = (x[0] * c[1, 1] - c[0, 1] * x[1]) / det if abs(det) > 1e-12 else 0.0
    alpha_r = (c[0, 0] * x[1] - c[1, 0] * x[0]) / det if abs(det) > 1e-12 else 0.0
    if alpha_l < 1e-6 * chord or alpha_r < 1e-6 * chord:
        alpha_l = alpha_r = chord / 3.0
    return np.array([p0, p0 + left * alpha_l, p3 + right * alpha_r, p3])


def _newton(control: np.ndarray, points: np.ndarray, t: np.ndarray) -> np.ndarray:
    d1, d2 = _derivatives(control, t)
    diff = _bezier(control, t) - points
    numerator = np.sum(diff * d1, axis=1)
    denominator = np.sum(d1 * d1, axis=1) + np.sum(diff * d2, axis=1)
    step = np.divide(numerator, denominator, out=np.zeros_like(t), where=np.abs(denominator) > 1e-12)
    return np.clip(t - step, 0.0, 1.0)


def _fit_run(points: np.ndarray, left: np.ndarray, right: np.ndarray, tolerance: float, depth: int) -> list[np.ndarray]:
    """Cubics (each 4 control points) through one corner-free run of points."""
    if len(points) <= 2 or depth >= MAX_DEPTH:
        third = (points[-1] - points[0]) / 3.0
        return [np.array([points[0], points[0] + third, points[-1] - third, points[-1]])]
    t = _chord_parameters(points)
    control = _least_squares(points, t, left, right)
    for _ in range(NEWTON_STEPS):
        errors = np.hypot(*(_bezier(control, t) - points).T)
        if errors.max() <= tolerance:
            return [control]
        t = _newton(control, points, t)
        control = _least_squares(points, t, left, right)
    errors = np.hypot(*(_bezier(control, t) - points).T)
    if errors.max() <= tolerance:
        return [control]
    split = int(np.clip(np.argmax(errors), 1, len(points) - 2))
    centre = _unit(points[split - 1] - points[split + 1])
    return (_fit_run(points[:split + 1], left, centre, tolerance, depth + 1)
            + _fit_run(points[split:], -centre, right, tolerance, depth + 1))


def _corners(points: np.ndarray, closed: bool) -> list[int]:
    """Indices where the polyline turns sharper than ``CORNER_DEGREES``."""
    if len(points) < 3:
        return []
    before = points - np.roll(points, 1, axis=0)
    after = np.roll(points, -1, axis=0) - points
    cross = before[:, 0] * after[:, 1] - before[:, 1] * after[:, 0]
    dot = np.sum(before * after, axis=1)
    turn = np.degrees(np.abs(np.arctan2(cross, dot)))
    corners = np.flatnonzero(turn > CORNER_DEGREES)
    if not closed:
        corners = corners[(corners > 0) & (corners < len(points) - 1)]
    return corners.tolist()


def fit_path(points: np.ndarray, closed: bool, tolerance: float) -> np.ndarray:
    """Control points of a cubic spline within ``tolerance`` of every point of a polyline."""
    points = np.asarray(points, dtype=np.float64)
    if len(points) < 2:
        return points.copy()
    corners = _corners(points, closed)
    if closed:
        start = corners[0] if corners else 0
        points = np.vstack([np.roll(points, -start, axis=0), np.roll(points, -start, axis=0)[:1]])
        cuts = sorted({0, len(points) - 1, *[(c - start) % (len(points) - 1) for c in corners]})
    else:
        cuts = sorted({0, len(points) - 1, *corners})
    curves: list[np.ndarray] = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        run = points[a:b + 1]
        if b - a == 1 or float(np.ptp(run, axis=0).max()) == 0.0:
            curves.extend(_fit_run(run[[0, -1]], np.zeros(2), np.zeros(2), tolerance, MAX_DEPTH))
            continue
        left = _unit(run[1] - run[0])
        right = _unit(run[-2] - run[-1])
        curves.extend(_fit_run(run, left, right, tolerance, 0))
    control = [curves[0][0]] + [point for curve in curves for point in curve[1:]]
    result = np.array(control)
    return result[:-1] if closed else result
