"""Curve geometry for interpolation: Bézier sampling, arc-length resampling, alignment.

Everything here is numpy on (N, 2) float64 arrays. A closed polyline never repeats its
first point at the end. Orientation is in model space (y up): a positive signed area is
counter-clockwise.
"""
from __future__ import annotations

import numpy as np

from s25d.model.document import BezierPath


def as_complex(points: np.ndarray) -> np.ndarray:
    """(..., N, 2) float64 points as (..., N) complex x + iy, sharing their memory when they are
    contiguous float64 (a turn is then one multiply, a distance one ``abs``)."""
    return np.ascontiguousarray(points, dtype=np.float64).view(np.complex128)[..., 0]

SAMPLES_PER_SEGMENT = 32
"""Points per cubic segment when a Bézier path is flattened before resampling."""

CIRCLE_K = 0.5522847498
"""Handle length, as a share of the radius, of the four cubic Bézier segments that draw a circle."""


def flatten_path(path: BezierPath, per_segment: int = SAMPLES_PER_SEGMENT) -> np.ndarray:
    """A dense polyline through a Bézier path (closed paths without the repeated start)."""
    segments = path.segments()
    if len(segments) == 0:
        return path.points.copy()
    t = np.linspace(0.0, 1.0, per_segment, endpoint=False)
    u = 1.0 - t
    basis = np.stack([u**3, 3 * u * u * t, 3 * u * t * t, t**3], axis=1)  # (S, 4)
    points = np.einsum("sk,nkd->nsd", basis, segments).reshape(-1, 2)
    if not path.closed:
        points = np.vstack([points, segments[-1, 3:4]])
    return points


def _edges(poly: np.ndarray, closed: bool) -> np.ndarray:
    return (np.roll(poly, -1, axis=0) - poly) if closed else np.diff(poly, axis=0)


def cumulative_length(poly: np.ndarray, closed: bool) -> np.ndarray:
    """Arc length at each vertex, with the total appended for closed polylines."""
    lengths = np.hypot(*_edges(poly, closed).T)
    return np.concatenate([[0.0], np.cumsum(lengths)])


def resample(poly: np.ndarray, closed: bool, count: int, offset: float = 0.0) -> np.ndarray:
    """``count`` points equally spaced by arc length.

    Closed: starting at arc-length fraction ``offset`` (any real, taken modulo 1).
    Open: from the first to the last point inclusive (``offset`` is ignored).
    """
    if len(poly) == 0:
        return np.zeros((count, 2))
    cum = cumulative_length(poly, closed)
    total = cum[-1]
    if total <= 1e-12 or len(poly) == 1:
        return np.repeat(poly[:1], count, axis=0)
    if closed:
        ring = np.vstack([poly, poly[:1]])
        targets = ((offset + np.arange(count) / count) % 1.0) * total
    else:
        ring = poly
        targets = np.linspace(0.0, total, count)
    x = np.interp(targets, cum, ring[:, 0])
    y = np.interp(targets, cum, ring[:, 1])
    return np.stack([x, y], axis=1)


def signed_area(poly: np.ndarray) -> float:
    """Shoelace area; positive for counter-clockwise (y up)."""
    if len(poly) < 3:
        return 0.0
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def centroid(poly: np.ndarray, closed: bool = True) -> np.ndarray:
    """Area centroid of a closed polyline; arc-length mean for open or degenerate ones."""
    if closed and len(poly) >= 3:
        x, y = poly[:, 0], poly[:, 1]
        xn, yn = np.roll(x, -1), np.roll(y, -1)
        cross = x * yn - xn * y
        area = 0.5 * cross.sum()
        if abs(area) > 1e-12 * max(1.0, float(np.ptp(poly, axis=0).max()) ** 2):
            return np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6.0 * area)
    if len(poly) == 0:
        return np.zeros(2)
    edges = _edges(poly, closed)
    lengths = np.hypot(*edges.T)
    if lengths.sum() <= 1e-12:
        return poly.mean(axis=0)
    mids = poly[: len(edges)] + 0.5 * edges
    return (mids * lengths[:, None]).sum(axis=0) / lengths.sum()


def best_cyclic_shift(reference: np.ndarray, points: np.ndarray) -> float:
    """The shift s (in samples, fractional) minimising sum |reference[k] - points[k + s]|^2.

    Both are closed, equally sampled by arc length with the same count. The circular
    cross-correlation is taken by FFT; a parabola through the best three refines it.
    """
    count = len(reference)
    ref = reference[:, 0] + 1j * reference[:, 1]
    pts = points[:, 0] + 1j * points[:, 1]
    correlation = np.fft.ifft(np.conj(np.fft.fft(ref)) * np.fft.fft(pts)).real
    best = int(np.argmax(correlation))
    left, mid, right = correlation[(best - 1) % count], correlation[best], correlation[(best + 1) % count]
    denominator = left - 2.0 * mid + right
    delta = 0.0 if abs(denominator) < 1e-15 else 0.5 * (left - right) / denominator
    return best + float(np.clip(delta, -0.5, 0.5))


def align_closed(reference: np.ndarray, dense: np.ndarray, count: int) -> np.ndarray:
    """``dense`` resampled to ``count`` points, its start chosen to lie closest to ``reference``."""
    coarse = resample(dense, True, count)
    shift = best_cyclic_shift(reference, coarse)
    return resample(dense, True, count, offset=shift / count)


def align_open(reference: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``points`` or its reverse, whichever lies closer to ``reference`` (same count)."""
    forward = float(np.sum((points - reference) ** 2))
    backward = float(np.sum((points[::-1] - reference) ** 2))
    return points if forward <= backward else points[::-1].copy()


def angle_table(dense: np.ndarray, center: np.ndarray, size: int) -> tuple[np.ndarray, float]:
    """Arc-length fraction at which a closed curve reaches each of ``size + 1`` polar angles.

    Returns (table, turn): entry k is for the angle ``alpha0 + turn*2*pi*k/size`` around
    ``center`` (alpha0: the angle of the curve's first point; turn: +1 if the curve runs
    counter-clockwise, -1 if clockwise), so the table runs from 0 to 1. Used to keep a top
    or bottom view's start point at a fixed screen direction while yaw turns its drawing.
    Where the curve does not wind once around ``center`` (not star-shaped), arc length
    stands in for angle.
    """
    cum = cumulative_length(dense, True)
    fractions = cum / cum[-1] if cum[-1] > 0 else np.linspace(0.0, 1.0, len(cum))
    rel = np.vstack([dense, dense[:1]]) - center
    angles = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    winding = angles[-1] - angles[0]
    turn = 1.0 if signed_area(dense) >= 0 else -1.0
    grid = np.linspace(0.0, 1.0, size + 1)
    if abs(abs(winding) - 2.0 * np.pi) > 0.5:
        return grid, turn
    turn = float(np.sign(winding))
    monotone = np.maximum.accumulate(turn * (angles - angles[0])) / (2.0 * np.pi)
    return np.interp(grid, monotone, fractions), turn
