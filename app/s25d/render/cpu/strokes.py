"""Stroke geometry (CPU, numpy): triangles covering a polyline drawn with a width, caps and joins.

The triangles overlap freely (segment quads, join wedges or discs, caps); the stroke pass
writes them into the stencil as a union and covers them once with the stroke colour, so
translucent strokes have no darker overlaps. Widths are in pixels of the target.
"""
from __future__ import annotations

import numpy as np

MITER_LIMIT = 4.0  # as SVG's default stroke-miterlimit
ROUND_STEP_PX = 3.0  # arc length between the vertices of a round join or cap


def _disc_fans(centers: np.ndarray, radius: float) -> np.ndarray:
    """Triangle fans (K*n*3, 2) of discs of ``radius`` at ``centers``."""
    n = int(np.clip(np.ceil(2.0 * np.pi * radius / ROUND_STEP_PX), 8, 48))
    t = np.linspace(0.0, 2.0 * np.pi, n + 1)
    ring = np.column_stack([np.cos(t), np.sin(t)]) * radius
    tris = np.empty((len(centers), n, 3, 2))
    tris[:, :, 0] = centers[:, None, :]
    tris[:, :, 1] = centers[:, None, :] + ring[None, :-1]
    tris[:, :, 2] = centers[:, None, :] + ring[None, 1:]
    return tris.reshape(-1, 2)


def _quads(a: np.ndarray, b: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """Two triangles per segment a->b, offset by +-``offset`` (S, 2)."""
    p0, p1, p2, p3 = a - offset, a + offset, b + offset, b - offset
    return np.stack([p0, p1, p2, p0, p2, p3], axis=1).reshape(-1, 2)


def stroke_triangles(points: np.ndarray, closed: bool, width: float, cap: str = "round", join: str = "round") -> np.ndarray:
    """Triangles (T*3, 2) covering the stroke of a polyline (pixels)."""
    pts = np.asarray(points, dtype=np.float64)
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.any(np.abs(np.diff(pts, axis=0)) > 1e-9, axis=1)
    pts = pts[keep]
    hw = 0.5 * float(width)
    if hw <= 0.0 or len(pts) == 0:
        return np.zeros((0, 2))
    if len(pts) == 1:
        return _disc_fans(pts, hw) if cap == "round" else np.zeros((0, 2))
    a = pts if closed else pts[:-1]
    b = np.roll(pts, -1, axis=0) if closed else pts[1:]
    direction = b - a
    direction /= np.maximum(np.hypot(direction[:, 0], direction[:, 1]), 1e-12)[:, None]
    left = np.column_stack([-direction[:, 1], direction[:, 0]])
    a_ext, b_ext = a.copy(), b.copy()
    if not closed and cap == "square":
        a_ext[0] -= direction[0] * hw
        b_ext[-1] += direction[-1] * hw
    parts = [_quads(a_ext, b_ext, left * hw)]
    if closed:
        joints, d_in, d_out = pts, np.roll(direction, 1, axis=0), direction
        n_in, n_out = np.roll(left, 1, axis=0), left
    else:
        joints, d_in, d_out = pts[1:-1], direction[:-1], direction[1:]
        n_in, n_out = left[:-1], left[1:]
    if len(joints):
        parts.append(_joins(joints, d_in, d_out, n_in, n_out, hw, join))
    if not closed and cap == "round":
        parts.append(_disc_fans(np.vstack([pts[0], pts[-1]]), hw))
    return np.vstack(parts)


def _joins(p: np.ndarray, d_in: np.ndarray, d_out: np.ndarray, n_in: np.ndarray, n_out: np.ndarray, hw: float, join: str) -> np.ndarray:
    """Join geometry at interior vertices: discs (round) or outer wedges (bevel, miter)."""
    if join == "round":
        return _disc_fans(p, hw)
    turn = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    outer = np.where(turn > 0, -1.0, 1.0)[:, None]  # a left turn opens on the right
    e_in = p + n_in * hw * outer
    e_out = p + n_out * hw * outer
    bisector = n_in + n_out
    length = np.hypot(bisector[:, 0], bisector[:, 1])
    # The wedge's apex is pulled back into the stroke's body, so that it overlaps the segment
    # quads instead of meeting them edge to edge (rounded corners of float32 left a crack).
    apex = p - bisector / np.maximum(length, 1e-12)[:, None] * outer * (0.5 * hw)
    wedges = [np.stack([apex, e_in, e_out], axis=1)]
    if join == "miter":
        cos_half = np.clip(0.5 * length, 1e-9, 1.0)
        ok = (1.0 / cos_half <= MITER_LIMIT) & (length > 1e-9)
        tip = p + bisector / np.maximum(length, 1e-12)[:, None] * (hw / cos_half)[:, None] * outer
        wedges.append(np.stack([e_in, tip, e_out], axis=1)[ok])
    return np.vstack(wedges).reshape(-1, 2)
