"""Plane geometry the editor's tools need: Bézier sampling, hit tests, orientation maths.

Pure numpy (no Qt), vectorised over points; everything in model units of the view plane
unless a name says ``screen``.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from s25d.model.document import BezierPath

SAMPLES_PER_SEGMENT = 24


def sample_path(path: BezierPath, per_segment: int = SAMPLES_PER_SEGMENT) -> np.ndarray:
    """A dense polyline (N, 2) along a cubic Bézier path (closed paths do not repeat p0)."""
    segments = path.segments()
    if len(segments) == 0:
        return path.points.copy()
    dense = np.matmul(_bezier_basis(per_segment), segments).reshape(-1, 2)  # (k, S, 2) flattened
    if not path.closed:
        dense = np.vstack([dense, segments[-1, 3][None, :]])
    return dense


@functools.lru_cache(maxsize=8)
def _bezier_basis(per_segment: int) -> np.ndarray:
    """The (S, 4) Bernstein weights at S parameters in [0, 1) (read-only: shared by every call)."""
    t = np.linspace(0.0, 1.0, per_segment, endpoint=False)[:, None]
    basis = np.hstack([(1 - t) ** 3, 3 * (1 - t) ** 2 * t, 3 * (1 - t) * t**2, t**3])
    basis.flags.writeable = False
    return basis


def point_in_polygons(point: tuple[float, float], polygons: list[np.ndarray], evenodd: bool = False) -> bool:
    """Whether ``point`` is inside the shape the closed polylines bound (non-zero or even-odd)."""
    px, py = point
    winding = 0
    crossings = 0
    for poly in polygons:
        if len(poly) < 3:
            continue
        a = poly
        b = np.roll(poly, -1, axis=0)
        upward = (a[:, 1] <= py) & (b[:, 1] > py)
        downward = (a[:, 1] > py) & (b[:, 1] <= py)
        cross = (b[:, 0] - a[:, 0]) * (py - a[:, 1]) - (px - a[:, 0]) * (b[:, 1] - a[:, 1])
        winding += int(np.count_nonzero(upward & (cross > 0))) - int(np.count_nonzero(downward & (cross < 0)))
        crossings += int(np.count_nonzero((upward & (cross > 0)) | (downward & (cross < 0))))
    return crossings % 2 == 1 if evenodd else winding != 0


def distance_to_polyline(point: tuple[float, float], polyline: np.ndarray, closed: bool) -> float:
    """The shortest distance from ``point`` to a polyline."""
    if len(polyline) == 0:
        return math.inf
    if len(polyline) == 1:
        return float(np.hypot(*(polyline[0] - point)))
    a = polyline if closed else polyline[:-1]
    b = np.roll(polyline, -1, axis=0) if closed else polyline[1:]
    p = np.asarray(point, dtype=np.float64)
    ab = b - a
    length2 = np.maximum((ab**2).sum(axis=1), 1e-18)
    t = np.clip(((p - a) * ab).sum(axis=1) / length2, 0.0, 1.0)
    nearest = a + ab * t[:, None]
    return float(np.sqrt(((nearest - p) ** 2).sum(axis=1)).min())


def view_rotation(pitch: float, yaw: float) -> np.ndarray:
    """Rx(pitch)·Ry(yaw), degrees: model space to view space (docs/DEVELOPING.md)."""
    p, y = math.radians(pitch), math.radians(yaw)
    rx = np.array([[1, 0, 0], [0, math.cos(p), -math.sin(p)], [0, math.sin(p), math.cos(p)]])
    ry = np.array([[math.cos(y), 0, math.sin(y)], [0, 1, 0], [-math.sin(y), 0, math.cos(y)]])
    return rx @ ry


def orientation_facing(direction: np.ndarray) -> tuple[float, float]:
    """The (pitch, yaw) at which the model-space ``direction`` points at the viewer (+z')."""
    dx, dy, dz = (float(v) for v in direction)
    yaw = math.degrees(math.atan2(-dx, dz)) if abs(dx) + abs(dz) > 1e-9 else 0.0
    pitch = math.degrees(math.atan2(dy, math.hypot(dx, dz)))
    return pitch, wrap_yaw(yaw)


def wrap_yaw(yaw: float) -> float:
    """``yaw`` in [-180, 180)."""
    return (yaw + 180.0) % 360.0 - 180.0


def clamp_pitch(pitch: float) -> float:
    return max(-90.0, min(90.0, pitch))


def constrain_to_axis(delta: tuple[float, float]) -> tuple[float, float]:
    """Shift-constrained drag: keep the larger of the two components."""
    dx, dy = delta
    return (dx, 0.0) if abs(dx) >= abs(dy) else (0.0, dy)
