"""Editable curves for an outline the model computed (an in-between or a guess).

A key view made between key views, or a guess adopted at a key view, becomes Bézier paths the
artist edits. Where the outline is one of the part's own drawings moved (a part drawn in one
view only, seen from another), those very curves are used, moved: the artist gets back the
points they drew. Otherwise the outline is fitted with few smooth anchors (``smooth_path``).
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from s25d.model.anchors import outline_centroid
from s25d.model.document import BezierPath, Part
from s25d.model.geometry import flatten_path
from s25d.ui.geometry import sample_path

MAX_POINTS_FROM_INTERPOLATION = 48
SAME_OUTLINE_TOLERANCE = 0.002
"""How close (a fraction of the outline's size) an outline must lie to a drawing to be that drawing."""


def curves_for_outline(part: Part, polylines: Sequence[np.ndarray], closed: Sequence[bool]) -> list[BezierPath]:
    """Curves for ``part``'s outline ``polylines``: one of its drawings moved, if the outline is
    that drawing moved, else smooth fits (see the module docstring)."""
    pairs = [(np.asarray(poly, dtype=np.float64), bool(c)) for poly, c in zip(polylines, closed) if len(poly) >= 2]
    if not pairs:
        return []
    for part_view in part.views.values():
        moved = _moved_drawing(part_view.paths, pairs)
        if moved is not None:
            return moved
    return [smooth_path(poly, c) for poly, c in pairs]


def _moved_drawing(paths: list[BezierPath], pairs: list[tuple[np.ndarray, bool]]) -> list[BezierPath] | None:
    """``paths`` moved onto the outline ``pairs`` if they are the same outline up to a move."""
    if len(paths) != len(pairs) or sorted(p.closed for p in paths) != sorted(c for _, c in pairs):
        return None
    outline = np.vstack([poly for poly, _ in pairs])
    dense = [sample_path(path) for path in paths]
    size = float(np.max(outline.max(axis=0) - outline.min(axis=0))) or 1.0
    offset = (outline_centroid([poly for poly, _ in pairs], [c for _, c in pairs])
              - outline_centroid(dense, [path.closed for path in paths]))
    tolerance = SAME_OUTLINE_TOLERANCE * size
    segments = [(d + offset, path.closed) for d, path in zip(dense, paths)]
    if _farthest(outline, segments) > tolerance:
        return None
    # The outline's samples cut the drawing's corners, by up to their spacing at a sharp one.
    spacing = max(float(np.max(np.hypot(*np.diff(poly, axis=0).T))) for poly, _ in pairs)
    if _farthest(np.vstack([d for d, _ in segments]), [(poly, c) for poly, c in pairs]) > tolerance + spacing:
        return None
    return [BezierPath(path.points + offset, path.closed) for path in paths]


def _farthest(points: np.ndarray, polylines: list[tuple[np.ndarray, bool]]) -> float:
    """The largest distance from any of ``points`` to the nearest of ``polylines``."""
    starts, ends = [], []
    for poly, is_closed in polylines:
        following = np.roll(poly, -1, axis=0) if is_closed else poly[1:]
        starts.append(poly if is_closed else poly[:-1])
        ends.append(following)
    a, b = np.vstack(starts), np.vstack(ends)
    edge = b - a
    length2 = np.maximum((edge * edge).sum(axis=1), 1e-300)
    t = np.clip(((points[:, None, :] - a[None]) * edge[None]).sum(axis=2) / length2[None], 0.0, 1.0)
    nearest = a[None] + t[:, :, None] * edge[None]
    return float(np.sqrt(((nearest - points[:, None, :]) ** 2).sum(axis=2)).min(axis=1).max())


def smooth_path(polyline: np.ndarray, closed: bool) -> BezierPath:
    """A key view's path drawn from an interpolated outline: the fewest anchors (from 8 up to
    MAX_POINTS_FROM_INTERPOLATION) whose smooth Catmull-Rom curve (``BezierPath.smooth_through``)
    stays within 1% of the outline's size of every outline point, so an artist gets a curve with
    few points and smooth tangents to edit, not a polygon. The anchors are spread evenly in arc
    length and turning together, so tips and tight bends get more of them than straight runs."""
    poly = np.asarray(polyline, dtype=np.float64)
    if len(poly) <= 8:
        return BezierPath.from_polyline(poly, closed)
    size = float(np.max(poly.max(axis=0) - poly.min(axis=0))) or 1.0
    tolerance = 0.01 * size
    ring = np.vstack([poly, poly[:1]]) if closed else poly
    edges = np.diff(ring, axis=0)
    lengths = np.hypot(edges[:, 0], edges[:, 1])
    heading = np.arctan2(edges[:, 1], edges[:, 0])
    turns = np.abs(np.angle(np.exp(1j * np.diff(np.concatenate([heading, heading[:1]]) if closed else heading))))
    if not closed:
        turns = np.concatenate([turns, [0.0]])
    weight = lengths / max(lengths.sum(), 1e-12) + turns / max(turns.sum(), 1e-12)
    budget = np.concatenate([[0.0], np.cumsum(weight)])[: len(poly)]  # at each point, from the first
    total = budget[-1] + (weight[-1] if closed else 0.0)
    path = None
    for count in (8, 12, 16, 24, 32, MAX_POINTS_FROM_INTERPOLATION):
        count = min(count, len(poly))
        marks = np.linspace(0.0, total, count, endpoint=not closed)
        index = np.unique(np.minimum(np.searchsorted(budget, marks), len(poly) - 1))
        path = BezierPath.smooth_through(poly[index], closed)
        curve = flatten_path(path, 16)
        # the largest distance from an outline point to the curve (as a dense polyline)
        delta = poly[:, None, :] - curve[None, :, :]
        if float(np.sqrt((delta ** 2).sum(axis=2)).min(axis=1).max()) <= tolerance:
            break
    assert path is not None
    return path
