"""Rotations of the view sphere and the 3D anchors of parts (Rivers et al. 2010, sec. 4).

Convention (docs/FORMAT.md): a model point p appears in the view (pitch, yaw) at the
first two components of ``view_rotation(pitch, yaw) @ p``; the third, z', points toward
the viewer. Each part has a 2D anchor in every key view that holds it (the area centroid
of its outline unless the artist placed one); its 3D anchor is the least-squares point
whose projections best match those 2D anchors. A depth hint (PartView.depth) adds the
row "z' in that view = hint". Where the views leave a direction free (only a front
view), a tiny ridge term puts it at 0 (the minimum-norm solution).
"""
from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

from s25d.model.document import PartView
from s25d.model.geometry import centroid, flatten_path, signed_area

POLE_TOLERANCE_DEG = 1e-6
"""A key view this close to pitch +-90 is a pole view (top or bottom)."""


def view_rotation(pitch: float, yaw: float) -> np.ndarray:
    """Rx(pitch) @ Ry(yaw), degrees: written out with ``math`` (every frame asks for a few;
    the numpy products of 3x3 matrices cost ten times more)."""
    p, y = math.radians(pitch), math.radians(yaw)
    cp, sp, cy, sy = math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy, 0.0, sy], [sp * sy, cp, -sp * cy], [-cp * sy, sp, cp * cy]])


def is_pole(pitch: float) -> bool:
    """True for a top (+90) or bottom (-90) view, where yaw only turns the picture."""
    return abs(abs(pitch) - 90.0) <= POLE_TOLERANCE_DEG


def pole_roll_angle(pitch: float, drawn_yaw: float, yaw: float) -> float:
    """The angle (radians) of ``pole_roll``: the first column of
    ``view_rotation(pitch, yaw) @ view_rotation(pitch, drawn_yaw).T`` is
    (cos(yaw - drawn_yaw), sin(pitch) sin(yaw - drawn_yaw), ...)."""
    turn = math.radians(yaw - drawn_yaw)
    return math.atan2(math.sin(math.radians(pitch)) * math.sin(turn), math.cos(turn))


def pole_roll(pitch: float, drawn_yaw: float, yaw: float) -> np.ndarray:
    """The 2x2 in-plane rotation taking a pole drawing made at ``drawn_yaw`` to ``yaw``."""
    angle = pole_roll_angle(pitch, drawn_yaw, yaw)
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def view_anchor(view: PartView, polylines: Sequence[np.ndarray] | None = None) -> np.ndarray:
    """The 2D anchor of a part in one key view: the artist's, else the outline's centroid.

    The outline is the subpath of largest area (for fills) or all subpaths by length.
    """
    if view.anchor is not None:
        return np.asarray(view.anchor, dtype=np.float64)
    if polylines is None:
        polylines = [flatten_path(path) for path in view.paths]
    return outline_centroid(polylines, [path.closed for path in view.paths])


def outline_centroid(polylines: Sequence[np.ndarray], closed: Sequence[bool]) -> np.ndarray:
    """Centroid of the largest closed subpath, else the length-weighted centre of all."""
    closed_polys = [poly for poly, is_closed in zip(polylines, closed) if is_closed and len(poly) >= 3]
    if closed_polys:
        largest = max(closed_polys, key=lambda poly: abs(signed_area(poly)))
        if abs(signed_area(largest)) > 0:
            return centroid(largest, True)
    usable = [poly for poly in polylines if len(poly)]
    if not usable:
        return np.zeros(2)
    return centroid(np.vstack(usable), False)


def solve_anchor(observations: Iterable[tuple[float, float, np.ndarray, float | None]]) -> np.ndarray:
    """The least-squares 3D anchor from (pitch, yaw, anchor2d, depth hint or None) per view."""
    rows: list[np.ndarray] = []
    values: list[float] = []
    for pitch, yaw, anchor2d, depth in observations:
        rotation = view_rotation(pitch, yaw)
        rows.extend([rotation[0], rotation[1]])
        values.extend([float(anchor2d[0]), float(anchor2d[1])])
        if depth is not None:
            rows.append(rotation[2])
            values.append(float(depth))
    if not rows:
        return np.zeros(3)
    a = np.array(rows)
    normal = a.T @ a + RIDGE * np.eye(3)
    return _inverse3(normal) @ (a.T @ np.array(values))


def anchor_residuals(observations: Sequence[tuple[float, float, np.ndarray, float | None]]) -> tuple[np.ndarray, np.ndarray]:
    """The least-squares 3D anchor of (pitch, yaw, anchor2d, depth hint) observations and, per
    observation, the distance between its 2D anchor and the 3D anchor's projection there."""
    anchor = solve_anchor(observations)
    projected = [view_rotation(pitch, yaw)[:2] @ anchor for pitch, yaw, _, _ in observations]
    residuals = np.array([float(np.hypot(*(np.asarray(a2d, dtype=float) - p)))
                          for (_, _, a2d, _), p in zip(observations, projected)])
    return anchor, residuals


RIDGE = 1e-9
"""Tikhonov term of the anchor solve: a direction no view constrains goes to 0."""


def _inverse3(m: np.ndarray) -> np.ndarray:
    """Inverse of a 3x3 matrix by its adjugate (no LAPACK call, whose threads can stall)."""
    adjugate = np.array([
        [m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1], m[0, 2] * m[2, 1] - m[0, 1] * m[2, 2], m[0, 1] * m[1, 2] - m[0, 2] * m[1, 1]],
        [m[1, 2] * m[2, 0] - m[1, 0] * m[2, 2], m[0, 0] * m[2, 2] - m[0, 2] * m[2, 0], m[0, 2] * m[1, 0] - m[0, 0] * m[1, 2]],
        [m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0], m[0, 1] * m[2, 0] - m[0, 0] * m[2, 1], m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]],
    ])
    return adjugate / float(m[0] @ adjugate[:, 0])


def spans_depth(orientations: Iterable[tuple[float, float]]) -> bool:
    """True when views at these orientations pin down all three axes (not only front/back)."""
    rows = [view_rotation(p, y)[:2] for p, y in orientations]
    if not rows:
        return False
    a = np.vstack(rows)
    normal = a.T @ a / len(rows)
    return abs(float(_det3(normal))) > 1e-6


def _det3(m: np.ndarray) -> float:
    return float(m[0, 0] * (m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1]) - m[0, 1] * (m[1, 0] * m[2, 2] - m[1, 2] * m[2, 0])
                 + m[0, 2] * (m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0]))

